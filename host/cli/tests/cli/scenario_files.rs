//! Scenario files: the paper's energy tables through the shipped files, their layering under
//! flags, and TOML errors at line and column.

use crate::{files_in, json, repo, status};

/// Within 1 % of the paper, or half a unit of its last printed digit (docs/model.md §8).
fn close_to_paper(computed: f64, published: f64, last_digit: f64) -> bool {
    (computed - published).abs() <= (0.01 * published.abs()).max(0.5 * last_digit)
}

#[test]
fn scenario_files_reproduce_the_papers_energy_tables() {
    let scenarios = repo("scenarios");
    let mut checked = 0;
    for name in files_in(&scenarios) {
        if !(name.starts_with("cycle-") || name.starts_with("amplitude-")) {
            continue;
        }
        let path = scenarios.join(&name);
        let file: toml::Value = toml::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
        let published = file["published"].as_table().unwrap();
        let v = json(&[
            "cycle",
            "--scenario",
            path.to_str().unwrap(),
            "--format",
            "json",
            "-q",
        ]);
        for (key, value) in published {
            let Some(p) = value.as_float() else { continue };
            let c = v[key.as_str()].as_f64().unwrap();
            let digit = if key == "eta" { 1e-4 } else { 1e-3 };
            assert!(
                close_to_paper(c, p, digit),
                "{name}: {key} = {c}, paper {p}"
            );
            checked += 1;
        }
    }
    assert!(checked >= 6 * 3 + 3 * 5, "checked {checked} numbers");
}

#[test]
fn flags_override_the_scenario_file() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("s.toml");
    std::fs::write(
        &file,
        "model = \"hyp\"\n[circuit]\nrext_ohm = 1e9\n[run]\nwindow_start_s = 5.0\n",
    )
    .unwrap();
    let f = file.to_str().unwrap();
    let from_file = json(&["cycle", "--scenario", f, "--format", "json", "-q"]);
    let overridden = json(&[
        "cycle",
        "--scenario",
        f,
        "--rext",
        "100M",
        "--format",
        "json",
        "-q",
    ]);
    let by_flags = json(&[
        "cycle",
        "--model",
        "hyp",
        "--window-start",
        "5",
        "--format",
        "json",
        "-q",
    ]);
    assert_eq!(overridden, by_flags);
    assert_ne!(from_file, by_flags);
    assert_eq!(
        from_file["d_viscous"].as_f64(),
        Some(0.0),
        "HYP has no branch"
    );
}

#[test]
fn scenario_files_layer_in_order() {
    let dir = tempfile::tempdir().unwrap();
    let case = dir.path().join("case.toml");
    let material = dir.path().join("material.toml");
    std::fs::write(
        &case,
        "[material]\nmu_pa = 30e3\n[run]\nwindow_start_s = 4.0\n",
    )
    .unwrap();
    std::fs::write(&material, "[material]\nmu_pa = 25e3\n").unwrap();
    let (c, m) = (case.to_str().unwrap(), material.to_str().unwrap());
    let layered = json(&[
        "cycle",
        "--scenario",
        c,
        "--scenario",
        m,
        "--format",
        "json",
        "-q",
    ]);
    let flags = json(&[
        "cycle",
        "--mu",
        "25k",
        "--window-start",
        "4",
        "--format",
        "json",
        "-q",
    ]);
    assert_eq!(
        layered, flags,
        "the later file's mu wins, the earlier file's window stays"
    );
}

#[test]
fn bad_toml_is_reported_at_line_and_column() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("bad.toml");
    std::fs::write(&file, "model = \"vc\"\n[circuit]\nrextt = 1e9\n").unwrap();
    let (code, err) = status(&["cycle", "--scenario", file.to_str().unwrap()]);
    assert_eq!(code, 1, "{err}");
    assert!(err.contains("bad.toml:3:1"), "{err}");
    assert!(
        err.contains("unknown field `rextt`") && err.contains("rext_ohm"),
        "{err}"
    );

    std::fs::write(&file, "[drive]\nfrequency_hz = \"fast\"\n").unwrap();
    let (code, err) = status(&["cycle", "--scenario", file.to_str().unwrap()]);
    assert_eq!(code, 1);
    assert!(err.contains("bad.toml:2:16"), "{err}");

    std::fs::write(&file, "[circuit]\nrs_ohm = -70e3\n").unwrap();
    let (code, err) = status(&["cycle", "--scenario", file.to_str().unwrap()]);
    assert_eq!(code, 1);
    assert!(
        err.contains("bad.toml:2:10") && err.contains("circuit.rs_ohm"),
        "{err}"
    );

    std::fs::write(&file, "loading = \"biaxial\"\n").unwrap();
    let (_, err) = status(&["cycle", "--scenario", file.to_str().unwrap()]);
    assert!(
        err.contains("bad.toml:1:11") && err.contains("`uniaxial`"),
        "{err}"
    );
}
