//! Limits before work: a request past the work limit or below the resolution floor is refused
//! before any step (exit 2, the estimate, the limit and what to change, no output written), and
//! inputs are bounded. No test here does the work it refuses: each refusal is checked to leave
//! no output behind, and the runs that do go ahead are a few thousand steps.

mod support;

use std::io::Write;
use std::process::{Command, Stdio};
use support::{deg, deg_in, DEG};

fn stderr(out: &std::process::Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// A refusal: exit 2, every `needles` in stderr, nothing on stdout.
fn refused(out: &std::process::Output, needles: &[&str]) -> String {
    let err = stderr(out);
    assert_eq!(out.status.code(), Some(2), "{err}");
    for n in needles {
        assert!(err.contains(n), "missing `{n}` in: {err}");
    }
    assert!(out.stdout.is_empty(), "no report on a refusal");
    err
}

/// A 1 Hz cosine trace over `seconds`, sampled every 10 ms.
fn cosine_trace(seconds: u32) -> String {
    let mut text = String::from("time_s,stretch\n");
    for i in 0..=seconds * 100 {
        let t = f64::from(i) / 100.0;
        let l = 3.0 - 0.5 * (std::f64::consts::TAU * t).cos();
        text.push_str(&format!("{t},{l}\n"));
    }
    text
}

#[test]
fn a_long_run_is_refused_with_its_estimate_unless_forced_within_the_hard_limit() {
    let dir = tempfile::tempdir().unwrap();
    let out = deg_in(
        dir.path(),
        &[
            "run",
            "--duration",
            "3000",
            "--steps-per-cycle",
            "1000000",
            "--out",
            "r.csv",
        ],
    );
    refused(
        &out,
        &[
            "3e9 core steps",
            "limit of 1e9",
            "shorten --duration",
            "--force",
        ],
    );
    assert!(!dir.path().join("r.csv").exists());
    // Past 10^12 steps, --force does not help.
    let out = deg(&["cycle", "--duration", "1e300", "--force"]);
    refused(&out, &["1e303 core steps", "even with --force"]);
}

#[test]
fn a_far_window_is_work_too() {
    let out = deg(&["cycle", "--window-start", "1e7"]);
    refused(&out, &["1e10 core steps", "lower --window-start"]);
}

#[test]
fn a_huge_sweep_is_refused_before_its_points_are_resolved() {
    let dir = tempfile::tempdir().unwrap();
    let out = deg_in(
        dir.path(),
        &[
            "sweep",
            "--x",
            "rext=1M:1T:10000:log",
            "--y",
            "frequency=0.1:10:1000",
            "--out",
            "s.csv",
        ],
    );
    refused(
        &out,
        &[
            "the sweep's 10000000 points",
            "2.01e12 core steps",
            "--shard",
        ],
    );
    assert!(!dir.path().join("s.csv").exists());
}

#[test]
fn a_long_search_and_large_maps_are_refused() {
    let out = deg(&["lambda-max", "--warmup", "1e6"]);
    refused(&out, &["the search's", "evaluations", "lower --warmup"]);
    let dir = tempfile::tempdir().unwrap();
    let maps = dir.path().join("paper");
    let out = deg(&[
        "paper",
        "--out",
        maps.to_str().unwrap(),
        "--map-grid",
        "200x200",
    ]);
    refused(&out, &["360000 points", "lower --map-grid"]);
    assert!(!maps.exists(), "nothing is created before the refusal");
}

#[test]
fn a_long_trace_is_refused_before_its_replay() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("t.csv"), "time_s,stretch\n0,2.5\n1e7,2.6\n").unwrap();
    let out = deg_in(dir.path(), &["replay", "t.csv", "--out", "o.csv"]);
    refused(
        &out,
        &[
            "the run (1e7 s at dt = 0.001 s)",
            "1e10 core steps",
            "shorten --duration (or the trace)",
        ],
    );
    assert!(!dir.path().join("o.csv").exists());
}

#[test]
fn too_few_steps_per_cycle_are_refused_warned_or_forced() {
    let quick = ["--window-start", "2", "-q"];
    let out = deg(&[&["cycle", "--steps-per-cycle", "5"][..], &quick].concat());
    refused(
        &out,
        &[
            "5 core steps per cycle",
            "±28.4 percentage points",
            "7.1/N²",
            "fewer than 20",
        ],
    );
    let out = deg(&[
        "cycle",
        "--steps-per-cycle",
        "5",
        "--window-start",
        "2",
        "--force",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(
        stderr(&out).contains("warning: 5 core steps per cycle"),
        "{}",
        stderr(&out)
    );
    let out = deg(&["cycle", "--steps-per-cycle", "50", "--window-start", "2"]);
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(
        stderr(&out).contains("±0.284 percentage points"),
        "{}",
        stderr(&out)
    );
    let out = deg(&["cycle", "--steps-per-cycle", "100", "--window-start", "2"]);
    assert!(
        !stderr(&out).contains("percentage points"),
        "{}",
        stderr(&out)
    );
}

#[test]
fn a_trace_replayed_at_a_coarse_step_is_judged_by_its_shortest_cycle() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("t.csv"), cosine_trace(5)).unwrap();
    let out = deg_in(
        dir.path(),
        &["replay", "t.csv", "--dt", "0.1", "--out", "o.csv"],
    );
    refused(&out, &["the trace's shortest cycle (1 s)", "shorten --dt"]);
    assert!(!dir.path().join("o.csv").exists());
    let out = deg_in(
        dir.path(),
        &["replay", "t.csv", "--dt", "0.02", "--out", "o.csv"],
    );
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(
        stderr(&out).contains("50 core steps per cycle"),
        "{}",
        stderr(&out)
    );
    let out = deg_in(dir.path(), &["replay", "t.csv", "--out", "o.csv"]);
    assert!(
        !stderr(&out).contains("steps per cycle"),
        "{}",
        stderr(&out)
    );
}

#[test]
fn a_line_without_end_and_a_huge_header_are_not_echoed() {
    let dir = tempfile::tempdir().unwrap();
    let mut one_line = b"time_s,".to_vec();
    one_line.extend(std::iter::repeat_n(b'9', 1 << 20));
    std::fs::write(dir.path().join("n.csv"), &one_line).unwrap();
    let out = deg_in(dir.path(), &["replay", "n.csv"]);
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(
        err.contains("n.csv:1: the line is longer than 64 KiB"),
        "{err}"
    );
    assert!(err.len() < 400, "{} bytes of error", err.len());
    let header: Vec<String> = (0..2000).map(|i| format!("column{i}")).collect();
    std::fs::write(dir.path().join("w.csv"), header.join(",") + "\n").unwrap();
    let out = deg_in(dir.path(), &["replay", "w.csv"]);
    let err = stderr(&out);
    assert!(err.contains("… (1992 more)"), "{err}");
    assert!(err.len() < 600, "{} bytes of error", err.len());
}

#[test]
fn a_scenario_file_is_bounded() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("big.toml"), vec![b'#'; (1 << 20) + 1]).unwrap();
    let out = deg_in(dir.path(), &["cycle", "--scenario", "big.toml"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(
        stderr(&out).contains("larger than 1 MiB"),
        "{}",
        stderr(&out)
    );
}

/// `-` reads the trace or a scenario file from standard input.
#[test]
fn inputs_read_standard_input() {
    let run = |args: &[&str], input: &str| {
        let mut child = Command::new(DEG)
            .args(args)
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        child
            .stdin
            .take()
            .unwrap()
            .write_all(input.as_bytes())
            .unwrap();
        child.wait_with_output().unwrap()
    };
    let out = run(&["replay", "-", "--format", "json", "-q"], &cosine_trace(3));
    assert!(out.status.success(), "{}", stderr(&out));
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(json.is_object() || json.is_array(), "{json}");
    let toml = "[circuit]\nrext_ohm = 1e9\n[run]\nwindow_start_s = 2.0\n";
    let out = run(
        &["cycle", "--scenario", "-", "--format", "json", "-q"],
        toml,
    );
    assert!(out.status.success(), "{}", stderr(&out));
}
