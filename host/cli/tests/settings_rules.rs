//! One rule for settings without effect (a flag is refused, a preset's or a file's value is
//! ignored with a warning), presets with traces, and the flags' syntax: lambda-max's bracket,
//! negative numbers, did-you-mean for flags, subcommands, presets and scenario keys.

mod support;

use support::{deg, deg_in};

fn stderr(out: &std::process::Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// A directory with a short trace without (`t.csv`) and with (`tb.csv`) a battery column.
fn traces() -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    let mut plain = String::from("time_s,stretch\n");
    let mut battery = String::from("time_s,stretch,battery_v\n");
    for i in 0..=300 {
        let t = f64::from(i) / 100.0;
        let l = 3.0 - 0.5 * (std::f64::consts::TAU * t).cos();
        plain.push_str(&format!("{t},{l}\n"));
        battery.push_str(&format!("{t},{l},800\n"));
    }
    std::fs::write(dir.path().join("t.csv"), plain).unwrap();
    std::fs::write(dir.path().join("tb.csv"), battery).unwrap();
    dir
}

fn usage_error(out: &std::process::Output, needle: &str) {
    assert_eq!(out.status.code(), Some(2), "{}", stderr(out));
    assert!(
        stderr(out).contains(needle),
        "missing `{needle}` in {}",
        stderr(out)
    );
}

#[test]
fn flags_without_effect_on_a_trace_are_refused() {
    let dir = traces();
    let cases: [(&[&str], &str); 5] = [
        (
            &["replay", "t.csv", "--amplitude", "0.3"],
            "--amplitude: drive.amplitude: has no effect",
        ),
        (
            &["replay", "t.csv", "--lambda-o", "2"],
            "--lambda-o: drive.lambda_o: has no effect",
        ),
        (
            &["replay", "t.csv", "--steps-per-cycle", "100"],
            "a trace has no period",
        ),
        (
            &["replay", "tb.csv", "--battery", "500"],
            "the trace's battery_v column",
        ),
        (
            &["replay", "t.csv", "--ramp", "0.2", "--frequency", "2"],
            "--ramp is given",
        ),
    ];
    for (args, needle) in cases {
        usage_error(&deg_in(dir.path(), args), needle);
    }
    // With effect they are accepted: a battery without the column, a frequency for the ramp.
    for args in [
        &["replay", "t.csv", "--battery", "500", "-q"][..],
        &["replay", "t.csv", "--frequency", "2", "-q"],
    ] {
        let out = deg_in(dir.path(), args);
        assert!(out.status.success(), "{args:?}: {}", stderr(&out));
    }
}

#[test]
fn file_values_without_effect_are_ignored_with_a_warning() {
    let dir = traces();
    std::fs::write(
        dir.path().join("case.toml"),
        "[drive]\namplitude = 0.3\nbattery_v = 500.0\n[circuit]\nrext_ohm = 1e9\n",
    )
    .unwrap();
    let out = deg_in(dir.path(), &["replay", "tb.csv", "--scenario", "case.toml"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let err = stderr(&out);
    assert!(
        err.contains("ignoring settings without effect: drive.amplitude"),
        "{err}"
    );
    assert!(err.contains("case.toml:2:1"), "{err}");
    assert!(err.contains("drive.battery_v"), "{err}");
}

#[test]
fn presets_combine_with_traces() {
    let dir = traces();
    let out = deg_in(
        dir.path(),
        &[
            "replay",
            "t.csv",
            "--preset",
            "cycle-ve-1hz",
            "--format",
            "json",
        ],
    );
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(
        stderr(&out).contains("preset `cycle-ve-1hz` is a cosine case"),
        "{}",
        stderr(&out)
    );
    // The preset's model (VE) drives the trace: its cycles differ from the default VC's.
    let vc = deg_in(dir.path(), &["replay", "t.csv", "--format", "json"]);
    assert!(vc.status.success(), "{}", stderr(&vc));
    let ve: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let vc: serde_json::Value = serde_json::from_slice(&vc.stdout).unwrap();
    assert_ne!(ve[0]["e_in"], vc[0]["e_in"], "{ve} {vc}");
}

#[test]
fn lambda_max_bracket_takes_its_documented_forms() {
    // A bad --tol fails after parsing, before any evaluation: the bracket was accepted.
    for bracket in ["0.1,0.5", "[0.1,0.5]", "[0.1, 0.5]"] {
        let out = deg(&["lambda-max", "--bracket", bracket, "--tol", "-1"]);
        usage_error(&out, "--tol -1: expected a tolerance > 0");
    }
    let out = deg(&["lambda-max", "--bracket", "0.1"]);
    usage_error(&out, "expected two numbers LO,HI (or [LO,HI])");
}

#[test]
fn negative_numbers_are_values() {
    for args in [
        &["cycle", "--battery", "-800", "--window-start", "2", "-q"][..],
        &["cycle", "--battery=-800", "--window-start", "2", "-q"],
    ] {
        let out = deg(args);
        assert!(out.status.success(), "{args:?}: {}", stderr(&out));
    }
    // Out of range, a negative is refused by the range, not taken for a flag.
    usage_error(&deg(&["cycle", "--rext", "-1"]), "circuit.rext_ohm = -1");
    usage_error(&deg(&["cycle", "--steps-per-cycle", "-5"]), "-5");
}

#[test]
fn misspellings_get_a_did_you_mean() {
    usage_error(
        &deg(&["cycle", "--preset", "cycle-vc-1h"]),
        "(did you mean `cycle-vc-1hz`?)",
    );
    usage_error(
        &deg(&["cycle", "--rextt", "1"]),
        "a similar argument exists: '--rext'",
    );
    usage_error(&deg(&["cylce"]), "a similar subcommand exists: 'cycle'");
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("c.toml"), "[circuit]\nrextt = 1e9\n").unwrap();
    let out = deg_in(dir.path(), &["cycle", "--scenario", "c.toml"]);
    assert!(
        stderr(&out).contains("(did you mean `rext_ohm`?)"),
        "{}",
        stderr(&out)
    );
}
