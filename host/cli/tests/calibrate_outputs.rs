//! `deg calibrate`'s outputs through its library functions: JSON keys, the scenario TOML
//! fragments and plots, and bad-data errors without partial outputs.

use deg_host::calibrate::{render, CalibrateCommand, Format};
use deg_sim::HostError;
use deg_studies::calibrate::data::read_tensile;
use deg_studies::calibrate::mechanical;
use deg_studies::calibrate::permittivity::PAPER_A;
use std::path::{Path, PathBuf};

fn synthetic(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../data/synthetic")
        .join(name)
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

fn mech(
    data: PathBuf,
    out: Option<PathBuf>,
    plot: Option<PathBuf>,
    format: Format,
) -> CalibrateCommand {
    CalibrateCommand::Mechanical {
        data,
        branches: 1,
        out,
        plot,
        format,
    }
}

/// JSON has the documented keys; the TOML is the scenario format's `[material]` table and
/// round-trips the fitted numbers exactly; `--plot` writes PATH.svg and PATH.png.
#[test]
fn outputs_json_toml_and_plots() {
    let dir = tempfile::tempdir().unwrap();
    let toml_path = dir.path().join("material.toml");
    let plot = dir.path().join("fit.svg");
    let json = render(&mech(
        synthetic("tensile.csv"),
        Some(toml_path.clone()),
        Some(plot),
        Format::Json,
    ))
    .unwrap();
    let v: serde_json::Value = serde_json::from_str(&json).unwrap();
    let keys: Vec<&String> = v.as_object().unwrap().keys().collect();
    assert_eq!(keys.len(), 3, "{json}");
    let mu = v["mu_pa"].as_f64().unwrap();
    let b = &v["branches"][0];
    let (beta, gamma, tau) = (
        b["beta"].as_f64().unwrap(),
        b["gamma_dot_per_pa_s"].as_f64().unwrap(),
        b["tau_s"].as_f64().unwrap(),
    );
    assert!(v["residual"].as_f64().unwrap() > 0.0);
    assert!(rel(tau, 2.0 / (beta * mu * gamma)) < 1e-12);
    assert!((tau - 45.0).abs() < 5.0);

    mechanical_toml_round_trips(&toml_path, (mu, beta, gamma));

    let svg = std::fs::read_to_string(dir.path().join("fit.svg")).unwrap();
    assert!(svg.contains("<svg"));
    let png = std::fs::read(dir.path().join("fit.png")).unwrap();
    assert_eq!(&png[1..4], b"PNG");
    // Nothing else left behind (no temporary files).
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 3);

    let table = render(&mech(synthetic("tensile.csv"), None, None, Format::Table)).unwrap();
    assert!(
        table.contains("tau") && table.contains("residual"),
        "{table}"
    );

    permittivity_outputs(dir.path());
}

/// The mechanical fit's `[material]` TOML at `path` holds the fitted numbers exactly, and
/// the JSON's (μ, β, Γ̇) match them to 1e-15.
fn mechanical_toml_round_trips(toml_path: &Path, (mu, beta, gamma): (f64, f64, f64)) {
    #[derive(serde::Deserialize)]
    #[serde(deny_unknown_fields)]
    struct Doc {
        material: Mat,
    }
    #[derive(serde::Deserialize)]
    #[serde(deny_unknown_fields)]
    struct Mat {
        mu_pa: f64,
        beta: Vec<f64>,
        gamma_dot_per_pa_s: Vec<f64>,
    }
    let doc: Doc = toml::from_str(&std::fs::read_to_string(toml_path).unwrap()).unwrap();
    // Exact round trip of the fitted numbers through the TOML (serde_json's default float
    // parser may be 1 ulp off, so the JSON is compared to 1e-15).
    let fit = mechanical::fit(&read_tensile(&synthetic("tensile.csv")).unwrap(), 1).unwrap();
    assert_eq!(doc.material.mu_pa, fit.shear_modulus_pa);
    assert_eq!(doc.material.beta, vec![fit.branches[0].beta]);
    assert_eq!(
        doc.material.gamma_dot_per_pa_s,
        vec![fit.branches[0].gamma_dot_per_pa_s]
    );
    assert!(rel(mu, fit.shear_modulus_pa) < 1e-15 && rel(beta, fit.branches[0].beta) < 1e-15);
    assert!(rel(gamma, fit.branches[0].gamma_dot_per_pa_s) < 1e-15);
}

/// The permittivity fit's JSON keys, its `[permittivity]` TOML and its plots, in `dir`.
fn permittivity_outputs(dir: &Path) {
    let ptoml = dir.join("perm.toml");
    let json = render(&CalibrateCommand::Permittivity {
        data: synthetic("permittivity.csv"),
        a: PAPER_A,
        out: Some(ptoml.clone()),
        plot: Some(dir.join("perm")),
        format: Format::Json,
    })
    .unwrap();
    let v: serde_json::Value = serde_json::from_str(&json).unwrap();
    let mut keys: Vec<&str> = v.as_object().unwrap().keys().map(|k| k.as_str()).collect();
    keys.sort();
    assert_eq!(
        keys,
        ["a", "alpha0", "alpha1", "alpha2", "alpha3", "residual"]
    );
    #[derive(serde::Deserialize)]
    #[serde(deny_unknown_fields)]
    struct PDoc {
        permittivity: Perm,
    }
    #[derive(serde::Deserialize)]
    #[serde(deny_unknown_fields)]
    struct Perm {
        a: f64,
        alpha: Vec<f64>,
    }
    let doc: PDoc = toml::from_str(&std::fs::read_to_string(&ptoml).unwrap()).unwrap();
    assert_eq!(doc.permittivity.a, PAPER_A);
    assert!(rel(doc.permittivity.alpha[3], v["alpha3"].as_f64().unwrap()) < 1e-15);
    assert!(dir.join("perm.svg").exists() && dir.join("perm.png").exists());
}

fn expect_input_error(e: HostError, path: &Path, line: usize, needle: &str) {
    assert_eq!(e.exit_code(), 1);
    let text = e.to_string();
    let want = format!("{}:{line}:", path.display());
    assert!(
        text.starts_with(&want),
        "{text:?} does not start with {want:?}"
    );
    assert!(text.contains(needle), "{text:?} lacks {needle:?}");
}

/// Bad data: file:line error, exit status 1, and neither the TOML nor the plots are written.
#[test]
fn bad_data_errors_and_no_partial_output() {
    let dir = tempfile::tempdir().unwrap();
    let h = "strain_rate_per_s,time_s,nominal_stress_pa\n";
    let cases = [
        (
            format!("{h}0.01,1,100\n0.01,2,200\n0.01,3,300\n"),
            4,
            "too few data points",
        ),
        (
            format!("{h}0.01,1,100\n0.01,2,200\n0.02,1,300\n0.01,2,300\n"),
            5,
            "does not increase",
        ),
        (format!("{h}0.01,1,100\n0.01,2,NaN\n"), 3, "finite"),
        (
            "strain_rate_per_s,time_s\n0.01,1\n".to_string(),
            1,
            "missing column `nominal_stress_pa`",
        ),
    ];
    for (i, (text, line, needle)) in cases.iter().enumerate() {
        let data = dir.path().join(format!("bad{i}.csv"));
        std::fs::write(&data, text).unwrap();
        let out = dir.path().join(format!("m{i}.toml"));
        let plot = dir.path().join(format!("p{i}"));
        let e = render(&mech(
            data.clone(),
            Some(out.clone()),
            Some(plot.clone()),
            Format::Json,
        ))
        .unwrap_err();
        expect_input_error(e, &data, *line, needle);
        assert!(
            !out.exists()
                && !plot.with_extension("svg").exists()
                && !plot.with_extension("png").exists()
        );
    }
    // Only the inputs remain in the directory.
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), cases.len());
}

/// Bad permittivity data: file:line error, exit status 1, and the TOML is not written.
#[test]
fn bad_permittivity_data_write_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let data = dir.path().join("perm.csv");
    std::fs::write(&data, "stretch,eps_r\n1,6.2\n2,5.9\n3,5.0\n").unwrap();
    let out = dir.path().join("perm.toml");
    let e = render(&CalibrateCommand::Permittivity {
        data: data.clone(),
        a: PAPER_A,
        out: Some(out.clone()),
        plot: None,
        format: Format::Table,
    })
    .unwrap_err();
    expect_input_error(e, &data, 4, "too few data points");
    assert!(!out.exists());
    // Only the input remains in the directory.
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
}

/// A usage error (too many branches) exits with 2.
#[test]
fn too_many_branches_is_a_usage_error() {
    let e = render(&CalibrateCommand::Mechanical {
        data: synthetic("tensile.csv"),
        branches: 99,
        out: None,
        plot: None,
        format: Format::Table,
    })
    .unwrap_err();
    assert_eq!(e.exit_code(), 2);
}
