//! The rules for output paths (docs/errors.md, "Outputs"), tried on the `deg` binary: what an
//! `--out` or `--plot` may name, and that the outputs of a run appear together or not at all
//! (a full disk simulated by the `DEG_TEST_WRITE_LIMIT` hook). Links, devices, modes and
//! signals: outputs_unix.rs.

mod output_support;

use output_support::*;
use std::fs;
use std::process::Command;

#[test]
fn a_directory_is_refused_as_the_file() {
    let dir = tempfile::tempdir().unwrap();
    fs::create_dir(dir.path().join("d")).unwrap();
    refused(
        &run_in(dir.path(), &["--out", "d"]),
        1,
        &["d: that names a directory"],
    );
    refused(
        &run_in(dir.path(), &["--out", "new/"]),
        1,
        &["names a directory"],
    );
    assert_eq!(names(dir.path()), ["d"]);
    assert!(names(&dir.path().join("d")).is_empty());
}

#[test]
fn a_missing_directory_is_named() {
    let dir = tempfile::tempdir().unwrap();
    let out = run_in(dir.path(), &["--out", "no/such/x.csv"]);
    refused(&out, 1, &["directory no/such does not exist"]);
    assert!(names(dir.path()).is_empty());
}

#[test]
fn standard_output_is_dash() {
    let dir = tempfile::tempdir().unwrap();
    let out = run_in(dir.path(), &["--out", "-"]);
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(String::from_utf8_lossy(&out.stdout).starts_with("t_s,stretch,"));
    assert!(names(dir.path()).is_empty(), "no file named -");
}

#[test]
fn a_long_name_is_said_to_be_too_long() {
    let dir = tempfile::tempdir().unwrap();
    let long = "a".repeat(300);
    refused(
        &run_in(dir.path(), &["--out", &long]),
        1,
        &["file name is too long", "300 bytes"],
    );
    assert!(names(dir.path()).is_empty());
    // A name just under the limit works: its temporary file's name is shortened to fit.
    let near = format!("{}.csv", "b".repeat(250));
    let out = run_in(dir.path(), &["--out", &near]);
    assert!(out.status.success(), "{}", stderr(&out));
    assert_eq!(names(dir.path()), std::slice::from_ref(&near));
    assert!(is_csv(&dir.path().join(&near)));
}

#[test]
fn writing_the_input_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    fs::write(dir.path().join("s.toml"), "# no settings\n").unwrap();
    let out = run_in(dir.path(), &["--scenario", "s.toml", "--out", "s.toml"]);
    refused(&out, 2, &["that is the input file"]);
    assert_eq!(
        fs::read_to_string(dir.path().join("s.toml")).unwrap(),
        "# no settings\n"
    );
}

#[test]
fn a_plot_name_with_an_extension_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    for name in ["fig.png", "fig.svg", "plots/run.v2", "-"] {
        let out = run_in(dir.path(), &["--out", "x.csv", "--plot", name]);
        refused(
            &out,
            2,
            &["--plot", "give a directory", "without an extension"],
        );
    }
    assert!(
        names(dir.path()).is_empty(),
        "nothing written, x.csv neither"
    );
}

#[test]
fn a_plot_prefix_gives_distinct_names() {
    let dir = tempfile::tempdir().unwrap();
    let out = run_in(dir.path(), &["--out", "x.csv", "--plot", "fig"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let mut want: Vec<String> = ["timeseries", "stress-loop", "charge-loop"]
        .iter()
        .flat_map(|f| [format!("fig-{f}.png"), format!("fig-{f}.svg")])
        .collect();
    want.push("x.csv".into());
    want.sort();
    assert_eq!(names(dir.path()), want);
}

#[test]
fn two_outputs_of_one_run_on_one_file_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let out = run_in(
        dir.path(),
        &["--out", "fig-timeseries.svg", "--plot", "fig"],
    );
    refused(
        &out,
        1,
        &[
            "fig-timeseries.svg",
            "two outputs of this run name the same file",
        ],
    );
    assert!(names(dir.path()).is_empty());
}

/// A full disk at `limit` bytes: the run fails with the system's message and no output (nor
/// temporary file) appears; an existing output keeps its old content.
fn full_disk_leaves_nothing(limit: u64) {
    let dir = tempfile::tempdir().unwrap();
    fs::write(dir.path().join("x.csv"), "old\n").unwrap();
    let out = run_with_env(dir.path(), &["--out", "x.csv", "--plot", "p/"], Some(limit));
    refused(&out, 1, &["cannot write", "No space left on device"]);
    // The figures' directory is created once the CSV is complete, and stays, empty.
    let left = names(dir.path());
    assert!(
        left == ["x.csv"] || left == ["p", "x.csv"],
        "{limit}: {left:?}"
    );
    if left.len() == 2 {
        assert!(
            names(&dir.path().join("p")).is_empty(),
            "{limit}: no figure"
        );
    }
    assert_eq!(
        fs::read_to_string(dir.path().join("x.csv")).unwrap(),
        "old\n"
    );
}

#[test]
fn a_full_disk_during_a_later_output_leaves_no_output() {
    // How much the run writes in all, and its CSV alone, with no limit.
    let dir = tempfile::tempdir().unwrap();
    let out = run_in(dir.path(), &["--out", "x.csv", "--plot", "p/"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let csv = fs::metadata(dir.path().join("x.csv")).unwrap().len();
    let figures: u64 = fs::read_dir(dir.path().join("p"))
        .unwrap()
        .map(|e| e.unwrap().metadata().unwrap().len())
        .sum();
    assert!(csv > 10_000 && figures > 10_000, "{csv} {figures}");
    // The disk fills in the CSV, in the first figure, in the last one.
    for limit in [0, csv / 2, csv + 10, csv + figures - 10] {
        full_disk_leaves_nothing(limit);
    }
}

#[test]
fn a_full_disk_in_a_single_output_leaves_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let out = run_with_env(dir.path(), &["--out", "x.csv"], Some(1000));
    refused(&out, 1, &["cannot write x.csv", "No space left on device"]);
    assert!(names(dir.path()).is_empty());
}

#[test]
fn a_verdict_on_complete_outputs_keeps_them() {
    // compare --max-rel-err exceeded: exit 1, and the report asked for is written.
    let dir = tempfile::tempdir().unwrap();
    let out = Command::new(DEG)
        .args([
            "compare",
            "--window-start",
            "2",
            "--max-rel-err",
            "1e-12",
            "-q",
        ])
        .args(["--out", "cmp.txt"])
        .current_dir(dir.path())
        .output()
        .unwrap();
    refused(&out, 1, &["exceeds --max-rel-err"]);
    assert_eq!(names(dir.path()), ["cmp.txt"]);
    assert!(fs::metadata(dir.path().join("cmp.txt")).unwrap().len() > 100);
}

#[test]
fn a_failed_control_run_creates_no_plot_directory() {
    let dir = tempfile::tempdir().unwrap();
    fs::write(dir.path().join("t.csv"), "time_s\n0\n1\n").unwrap();
    let out = Command::new(DEG)
        .args(["control", "t.csv", "--plot", "figs/"])
        .current_dir(dir.path())
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1), "{}", stderr(&out));
    assert_eq!(names(dir.path()), ["t.csv"]);
}
