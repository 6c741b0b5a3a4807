//! End-to-end tests of the `deg` binary: exit statuses, error messages with file:line[:column],
//! no partial output files, the JSON shapes of `cycle`, `replay` and `compare`, and the paper's
//! tables reproduced through the shipped scenario files.

use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::Output;
use support::deg;

mod support;

fn repo(path: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .join(path)
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn ok(args: &[&str]) -> String {
    let o = deg(args);
    assert_eq!(o.status.code(), Some(0), "deg {args:?}: {}", stderr(&o));
    stdout(&o)
}

fn json(args: &[&str]) -> Value {
    let text = ok(args);
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("deg {args:?}: {e}: {text}"))
}

fn status(args: &[&str]) -> (i32, String) {
    let o = deg(args);
    (o.status.code().unwrap_or(-1), stderr(&o))
}

fn files_in(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

const CYCLE_KEYS: [&str; 10] = [
    "e_in",
    "e_out",
    "delta_e",
    "e_c",
    "d_diode",
    "d_rs",
    "d_ri",
    "d_viscous",
    "w_mech",
    "eta",
];

#[test]
fn help_states_units_defaults_and_commands() {
    let top = ok(&["--help"]);
    for c in ["run", "cycle", "replay", "compare", "presets", "calibrate"] {
        assert!(top.contains(c), "{c} in deg --help");
    }
    let cycle = ok(&["cycle", "--help"]);
    for unit in ["[Ω]", "[Hz]", "[V]", "[s]", "[Pa]", "kJ/m³"] {
        assert!(cycle.contains(unit), "{unit} in deg cycle --help");
    }
    assert!(
        cycle.contains("default: shockley"),
        "the default diode law is stated"
    );
    assert!(ok(&["replay", "--help"]).contains("PCHIP"));
}

#[test]
fn usage_errors_exit_2() {
    let (code, _) = status(&["cycle", "--no-such-flag"]);
    assert_eq!(code, 2);
    let (code, err) = status(&["cycle", "--rext", "-5"]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("--rext") && err.contains("circuit.rext_ohm"),
        "{err}"
    );
    let (code, err) = status(&["cycle", "--frequency", "fast"]);
    assert_eq!(code, 2, "{err}");
    let (code, _) = status(&["cycle", "--dt", "1m", "--steps-per-cycle", "100"]);
    assert_eq!(code, 2);
    let (code, err) = status(&["cycle", "--duration", "100"]);
    assert_eq!(code, 2, "window after the run: {err}");
    let (code, err) = status(&["cycle", "--preset", "no-such-case"]);
    assert_eq!(code, 2);
    assert!(err.contains("cycle-vc-1hz"), "lists the presets: {err}");
}

#[test]
fn cycle_json_is_one_object_with_the_keys() {
    let v = json(&["cycle", "--format", "json", "-q"]);
    let o = v.as_object().expect("one object");
    assert_eq!(o.len(), CYCLE_KEYS.len() + 1, "{v}");
    for k in CYCLE_KEYS {
        assert!(o[k].is_f64(), "{k}");
    }
    let envelope = o["envelope"].as_object().expect("the failure margins");
    assert_eq!(envelope.len(), 5, "{v}");
    let de = o["e_out"].as_f64().unwrap() - o["e_in"].as_f64().unwrap();
    assert!((o["delta_e"].as_f64().unwrap() - de).abs() < 1e-12);
    let eta = o["eta"].as_f64().unwrap();
    assert!(eta > 0.5 && eta < 0.6, "η is a fraction: {eta}");
}

#[test]
fn cycle_table_and_csv_show_units() {
    let t = ok(&["cycle", "--duration", "11", "--window-start", "10", "-q"]);
    assert!(
        t.contains("kJ/m³") && t.contains("window  [10, 11] s"),
        "{t}"
    );
    let c = ok(&[
        "cycle",
        "--format",
        "csv",
        "--duration",
        "3",
        "--window-start",
        "2",
        "-q",
    ]);
    let lines: Vec<&str> = c.lines().collect();
    assert_eq!(lines[0], CYCLE_KEYS.join(","));
    assert_eq!(lines[1].split(',').count(), 10);
}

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

#[test]
fn run_writes_the_decimated_series() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run.csv");
    ok(&[
        "run",
        "--duration",
        "2",
        "--every",
        "100",
        "--out",
        out.to_str().unwrap(),
        "-q",
    ]);
    let text = std::fs::read_to_string(&out).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 1 + 21, "header + t = 0, 0.1, …, 2 s");
    let header: Vec<&str> = lines[0].split(',').collect();
    assert_eq!(header[0], "t_s");
    assert!(header.contains(&"lambda_v_1") && header.last() == Some(&"flags"));
    assert!(lines.iter().all(|l| l.split(',').count() == header.len()));
    assert_eq!(lines[21].split(',').next(), Some("2"));
    let stdout_series = ok(&[
        "run",
        "--duration",
        "1",
        "--every",
        "500",
        "--from",
        "0.5",
        "-q",
    ]);
    assert_eq!(stdout_series.lines().count(), 1 + 2, "t = 0.5 and 1 s");
}

#[test]
fn run_plots_svg_and_png() {
    let dir = tempfile::tempdir().unwrap();
    let plots = dir.path().join("figs/");
    ok(&[
        "run",
        "--duration",
        "2",
        "--every",
        "50",
        "--plot",
        plots.to_str().unwrap(),
        "-q",
    ]);
    let files = files_in(&plots);
    assert_eq!(files.len(), 6, "{files:?}");
    for f in &files {
        let bytes = std::fs::read(plots.join(f)).unwrap();
        if f.ends_with(".png") {
            assert_eq!(&bytes[1..4], b"PNG", "{f}");
        } else {
            assert!(String::from_utf8_lossy(&bytes).contains("<svg"), "{f}");
        }
    }
}

#[test]
fn replay_of_the_sample_trace() {
    let trace = repo("data/sample-trace.csv");
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("replay.csv");
    let v = json(&[
        "replay",
        trace.to_str().unwrap(),
        "--format",
        "json",
        "--out",
        out.to_str().unwrap(),
        "--every",
        "100",
        "-q",
    ]);
    let cycles = v.as_array().expect("an array of cycles");
    assert!(
        cycles.len() >= 55,
        "60 s at about 1 Hz: {} cycles",
        cycles.len()
    );
    for c in cycles.iter().filter(|c| c["partial"] == false) {
        for k in CYCLE_KEYS
            .iter()
            .chain(&["cycle", "start_s", "duration_s", "min_stress_pa"])
        {
            assert!(c.get(*k).is_some(), "{k}");
        }
        let d = c["duration_s"].as_f64().unwrap();
        assert!(d > 0.9 && d < 1.1, "cycle length {d}");
    }
    let last = &cycles[cycles.len() - 2];
    assert!(last["eta"].as_f64().unwrap() > 0.3, "a harvesting cycle");
    let rows = std::fs::read_to_string(&out).unwrap().lines().count();
    assert_eq!(rows, 1 + 600, "59.99 s at 1 ms, every 100th step");
}

fn bad_trace(dir: &Path, text: &str) -> (i32, String, PathBuf) {
    let trace = dir.join("bad.csv");
    std::fs::write(&trace, text).unwrap();
    let out = dir.join("out.csv");
    let (code, err) = status(&[
        "replay",
        trace.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    (code, err, out)
}

#[test]
fn replay_nan_at_line_5_fails_without_output() {
    let dir = tempfile::tempdir().unwrap();
    let (code, err, out) = bad_trace(
        dir.path(),
        "time_s,stretch\n0,2.5\n0.1,2.6\n0.2,2.7\n0.3,NaN\n0.4,2.8\n",
    );
    assert_eq!(code, 1, "{err}");
    assert!(
        err.contains("bad.csv:5") && err.contains("`stretch`"),
        "{err}"
    );
    assert!(!out.exists());
    assert_eq!(
        files_in(dir.path()),
        vec!["bad.csv"],
        "no partial or temporary file"
    );
}

#[test]
fn replay_rejects_bad_traces_with_their_line() {
    let dir = tempfile::tempdir().unwrap();
    let (code, err, out) = bad_trace(dir.path(), "time_s,stretch\n0,2.5\n0.1,2.6\n0.1,2.7\n");
    assert_eq!(code, 1);
    assert!(
        err.contains("bad.csv:4") && err.contains("increase strictly"),
        "{err}"
    );
    assert!(!out.exists());
    let (code, err, _) = bad_trace(dir.path(), "time_s,lambda\n0,2.5\n0.1,2.6\n");
    assert_eq!(code, 1);
    assert!(
        err.contains("bad.csv:1") && err.contains("missing column `stretch`"),
        "{err}"
    );
    let (code, err, _) = bad_trace(dir.path(), "time_s,stretch\n0,2.5\n0.1,25\n");
    assert_eq!(code, 1);
    assert!(err.contains("bad.csv:3") && err.contains("limits"), "{err}");
    let (code, err, _) = bad_trace(dir.path(), "time_s,stretch\n0,2.5\n");
    assert_eq!(code, 1);
    assert!(err.contains("at least 2"), "{err}");
    let (code, err) = status(&["replay", "/nonexistent/trace.csv"]);
    assert_eq!(code, 1);
    assert!(err.contains("/nonexistent/trace.csv"), "{err}");
    let trace = repo("data/sample-trace.csv");
    let (code, err) = status(&[
        "replay",
        trace.to_str().unwrap(),
        "--steps-per-cycle",
        "100",
    ]);
    assert_eq!(code, 2, "steps per cycle need the cosine drive: {err}");
}

#[test]
fn f32_core_agrees_with_f64() {
    let args = ["cycle", "--format", "json", "--window-start", "20", "-q"];
    let a = json(&args);
    let b = json(&[&args[..], &["--precision", "f32"]].concat());
    let scale = a["e_in"].as_f64().unwrap();
    for k in CYCLE_KEYS {
        let (x, y) = (a[k].as_f64().unwrap(), b[k].as_f64().unwrap());
        // 0.1 % of the value, or 1e-4 of E_in for the small dissipations (D_D is the most
        // sensitive: a 0.6 % difference).
        let tolerance = 1e-3 * x.abs() + 1e-4 * scale;
        assert!((x - y).abs() <= tolerance, "{k}: f64 {x}, f32 {y}");
    }
}

#[test]
fn presets_are_listed() {
    let text = ok(&["presets"]);
    assert_eq!(
        text.lines().filter(|l| l.starts_with("  ")).count(),
        files_in(&repo("scenarios")).len()
    );
}

// The tests below need the reference solver (host/sim/src/reference).

#[test]
fn compare_json_shape_and_accuracy() {
    let v = json(&["compare", "--window-start", "3", "--format", "json", "-q"]);
    let o = v.as_object().unwrap();
    assert_eq!(o.len(), 4, "{v}");
    assert_eq!(
        o["envelope"].as_array().map(Vec::len),
        Some(1),
        "one compared cycle"
    );
    let cycle = o["cycle"].as_object().unwrap();
    assert_eq!(cycle.len(), 10);
    for k in CYCLE_KEYS {
        assert!(cycle[k].as_f64().unwrap() >= 0.0, "{k}");
    }
    let waveform = o["waveform"].as_object().unwrap();
    for k in ["phi_c", "charge", "stress_1"] {
        assert!(waveform[k].as_f64().unwrap() < 1e-2, "{k}");
    }
    let max = o["max_rel_err"].as_f64().unwrap();
    assert!(
        max > 0.0 && max < 1e-2,
        "core at 1000 steps per cycle: {max}"
    );
}

#[test]
fn compare_threshold_sets_the_exit_status() {
    let (code, err) = status(&[
        "compare",
        "--window-start",
        "2",
        "--max-rel-err",
        "1e-12",
        "-q",
    ]);
    assert_eq!(code, 1, "{err}");
    assert!(err.contains("exceeds --max-rel-err"), "{err}");
    let (code, err) = status(&[
        "compare",
        "--window-start",
        "2",
        "--max-rel-err",
        "0.1",
        "-q",
    ]);
    assert_eq!(code, 0, "{err}");
    let (code, _) = status(&["compare", "--engine", "core"]);
    assert_eq!(code, 2, "compare runs both engines");
}

#[test]
fn compare_on_a_trace() {
    let trace = repo("data/sample-trace.csv");
    let v = json(&[
        "compare",
        trace.to_str().unwrap(),
        "--duration",
        "8",
        "--format",
        "json",
        "-q",
    ]);
    assert_eq!(v["cycle"].as_object().unwrap().len(), 10);
    assert!(v["max_rel_err"].as_f64().unwrap() < 1e-2, "{v}");
}

#[test]
fn replay_with_the_reference_uses_the_cores_cycles() {
    let trace = repo("data/sample-trace.csv");
    let t = trace.to_str().unwrap();
    let core = json(&["replay", t, "--duration", "6", "--format", "json", "-q"]);
    let reference = json(&[
        "replay",
        t,
        "--duration",
        "6",
        "--engine",
        "reference",
        "--format",
        "json",
        "-q",
    ]);
    let (c, r) = (core.as_array().unwrap(), reference.as_array().unwrap());
    assert_eq!(c.len(), r.len());
    for (a, b) in c.iter().zip(r) {
        assert_eq!(a["start_s"], b["start_s"]);
        let (x, y) = (a["e_out"].as_f64().unwrap(), b["e_out"].as_f64().unwrap());
        assert!(
            (x - y).abs() < 1e-2 * x.abs(),
            "E_out core {x}, reference {y}"
        );
    }
}
