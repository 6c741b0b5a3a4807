//! Numbers that leave deg are finite (docs/errors.md, "Numbers that leave deg"): parameters
//! that pass their ranges one by one but not together are refused before the run naming the
//! fields, or the run fails naming the quantity and the parameters; never a NaN, inf or null
//! in an output, never an output file written. And the per-cycle rows of a trace: partial
//! cycles flagged, η only where defined.

mod support;

use support::deg;

/// A short case: window [2, 2 + T], 100 steps per period.
const QUICK: [&str; 4] = ["--window-start", "2", "--steps-per-cycle", "100"];

/// `deg ARGS --out FILE` fails with exit 1, its message holds every needle, no file is written.
fn refused(args: &[&str], needles: &[&str]) {
    let dir = tempfile::tempdir().unwrap();
    let out_path = dir.path().join("out.txt");
    let mut all: Vec<&str> = args.to_vec();
    all.extend(["--out", out_path.to_str().unwrap(), "-q"]);
    let out = deg(&all);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{args:?}: {err}");
    for n in needles {
        assert!(err.contains(n), "{args:?}: missing {n:?} in {err}");
    }
    assert!(!out_path.exists(), "{args:?}: an output was written");
    assert!(!err.contains("NaN kJ") && !err.contains("null"), "{err}");
}

#[test]
fn cycle_refuses_geometry_out_of_range_together() {
    for (flags, field) in [
        (["--side", "1e200"], "geometry.side_m = 1e200"),
        (["--side", "1e-200"], "geometry.side_m = 1e-200"),
        (["--thickness", "1e-300"], "geometry.thickness_m = 1e-300"),
        (["--thickness", "1e308"], "geometry.thickness_m = 1e308"),
    ] {
        let mut args = vec!["cycle", "--format", "json"];
        args.extend(flags);
        args.extend(QUICK);
        refused(
            &args,
            &[field, "reference volume V0", "Numbers that leave deg"],
        );
    }
}

#[test]
fn cycle_fails_naming_the_quantity_and_the_parameter() {
    for (flags, needles) in [
        (vec!["--rext", "1e-300"], vec!["is NaN", "--rext 1e-300 Ω"]),
        // In f32 a leakage of 1e-40 Ω is below the smallest normal number; the energies come out
        // NaN. (A diode of n = 1e-9 used to serve here; the diode's bounded Newton start now
        // solves it to finite numbers that close the energy balance.)
        (
            vec!["--ri", "1e-40", "--precision", "f32"],
            vec!["is NaN", "--ri 1e-40 Ω"],
        ),
    ] {
        for format in ["json", "csv", "table"] {
            let mut args = vec!["cycle", "--format", format];
            args.extend(flags.iter().copied());
            args.extend(&QUICK[..2]);
            if !flags.contains(&"--steps-per-cycle") {
                args.extend(&QUICK[2..]);
            }
            refused(&args, &needles);
        }
    }
}

#[test]
fn run_fails_on_a_state_that_is_not_finite() {
    refused(
        &[
            "run",
            "--steps-per-cycle",
            "64",
            "--ri",
            "5e-324",
            "--ramp",
            "0",
            "--duration",
            "1",
        ],
        &["phi_c_v is NaN in the state at t = ", "--ri 5e-324 Ω"],
    );
    refused(
        &["run", "--side", "1e200", "--duration", "1"],
        &["geometry.side_m = 1e200"],
    );
}

#[test]
fn a_sweep_point_that_is_not_finite_is_a_failed_point() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("s.csv");
    let mut args = vec![
        "sweep",
        "--x",
        "rext=1e-300,1e8",
        "--out",
        csv.to_str().unwrap(),
    ];
    args.extend(QUICK);
    let out = deg(&args);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(err.contains("failed: rext = 1e-300: error: "), "{err}");
    assert!(err.contains("1 of 2 points failed"), "{err}");
    // The failed point is a row that names its error, never a NaN cell.
    let text = std::fs::read_to_string(&csv).unwrap();
    assert!(
        text.contains("is NaN") && text.contains("--rext 1e-300"),
        "{text}"
    );
    assert!(!text.contains(",NaN") && !text.contains(",nan"), "{text}");
}

/// A trace of the paper's stretch from phase `phase` rad, 3 s sampled every 2 ms.
fn trace(dir: &std::path::Path, phase: f64) -> std::path::PathBuf {
    let mut s = String::from("time_s,stretch\n");
    for i in 0..=1500 {
        let t = i as f64 * 0.002;
        let l = 3.0 - 0.5 * (2.0 * std::f64::consts::PI * t + phase).cos();
        s.push_str(&format!("{t},{l}\n"));
    }
    let p = dir.join(format!("trace-{phase}.csv"));
    std::fs::write(&p, s).unwrap();
    p
}

fn replay_json(path: &std::path::Path) -> Vec<serde_json::Value> {
    let out = deg(&["replay", path.to_str().unwrap(), "--format", "json", "-q"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice::<serde_json::Value>(&out.stdout)
        .unwrap()
        .as_array()
        .unwrap()
        .clone()
}

#[test]
fn a_trace_begun_on_a_rise_has_a_partial_first_cycle_without_eta() {
    let dir = tempfile::tempdir().unwrap();
    let rows = replay_json(&trace(dir.path(), 1.0));
    assert!(rows.len() >= 3, "{rows:?}");
    assert_eq!(rows[0]["partial"], true);
    assert_eq!(rows[0]["start_s"], 0.0);
    assert!(rows[0]["eta"].is_null());
    let (tail, whole_rows) = rows[1..].split_last().unwrap();
    for r in whole_rows {
        assert_eq!(r["partial"], false, "{r}");
        assert!(r["delta_u"].as_f64().unwrap().is_finite());
    }
    assert_eq!(tail["partial"], true, "the trace ends mid-cycle: {tail}");
    // Begun at its minimum: the first cycle is whole (its η is still undefined while the
    // battery ramps up).
    let whole = replay_json(&trace(dir.path(), 0.0));
    assert_eq!(whole[0]["partial"], false);
    assert!(
        whole[0]["eta"].is_null(),
        "the battery ramps over the first cycle"
    );
    let last = &whole[whole.len() - 2];
    assert!(
        last["eta"].as_f64().is_some(),
        "a steady cycle has η: {last}"
    );
}

#[test]
fn eta_is_blank_in_csv_and_a_dash_in_the_table_where_undefined() {
    let dir = tempfile::tempdir().unwrap();
    let p = trace(dir.path(), 1.0);
    let out = deg(&["replay", p.to_str().unwrap(), "--format", "csv", "-q"]);
    let text = String::from_utf8_lossy(&out.stdout).to_string();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let eta = header.iter().position(|&h| h == "eta").unwrap();
    let first: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(first[1], "true");
    assert_eq!(first[eta], "");
    let out = deg(&["replay", p.to_str().unwrap(), "-q"]);
    let table = String::from_utf8_lossy(&out.stdout);
    assert!(table.contains("   1*") && table.contains('—'), "{table}");
}

#[test]
fn run_names_the_cycles_that_cross_a_limit() {
    let out = deg(&[
        "run",
        "--duration",
        "3",
        "--battery",
        "20k",
        "--every",
        "1000",
    ]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{err}");
    assert!(
        err.contains("BREAKDOWN: cycle 1 [0, 1] s crossed a failure limit")
            && err.contains("(crossed in 2 of 2 cycles)"),
        "{err}"
    );
    let csv = String::from_utf8_lossy(&out.stdout);
    let header = csv.lines().next().unwrap();
    assert!(
        header
            .ends_with("lambda_v_1,field_v_per_m,field_ratio,stability_margin,stretch_ratio,flags"),
        "{header}"
    );
    let quiet = deg(&["run", "--duration", "3", "--every", "1000"]);
    assert!(!String::from_utf8_lossy(&quiet.stderr).contains("crossed a failure limit"));
}
