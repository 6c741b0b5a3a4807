//! `deg replay` of the sample trace, and bad traces failing at their line without output.

use crate::{files_in, json, repo, status, CYCLE_KEYS};
use std::path::{Path, PathBuf};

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
