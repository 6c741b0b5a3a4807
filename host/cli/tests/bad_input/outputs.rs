//! Output paths that cannot be written, and outputs that would replace an input.

use crate::{fails, listing, setup};

/// The directory of --out must exist; the check comes before the run (no warning of the
/// run's status bits is printed: it never ran).
#[test]
fn out_directory_missing() {
    let dir = tempfile::tempdir().unwrap();
    let err = fails(
        dir.path(),
        &[
            "cycle",
            "--duration",
            "2",
            "--window-start",
            "1",
            "--out",
            "nodir/x.json",
        ],
        1,
        &["deg: error: cannot write nodir/x.json: directory nodir does not exist"],
        &[],
    );
    assert_eq!(err.lines().count(), 1, "checked before the run: {err}");
}

#[test]
fn out_is_a_directory() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::create_dir(dir.path().join("d")).unwrap();
    fails(
        dir.path(),
        &["run", "--duration", "1", "--out", "d"],
        1,
        &["deg: error: cannot write d: that names a directory (expected a file name, e.g. d/out.csv)"],
        &["d"],
    );
    assert!(listing(&dir.path().join("d")).is_empty());
}

#[test]
fn out_under_a_file() {
    let dir = setup(&[("f", b"x")]);
    fails(
        dir.path(),
        &["run", "--duration", "1", "--out", "f/x.csv"],
        1,
        &["deg: error: cannot write f/x.csv: f is not a directory"],
        &["f"],
    );
}

#[cfg(target_os = "linux")]
#[test]
fn out_unwritable() {
    // /proc takes no new file, even for root (a chmod'ed directory would not stop root).
    let dir = tempfile::tempdir().unwrap();
    fails(
        dir.path(),
        &["run", "--duration", "1", "--out", "/proc/deg-bad-input.csv"],
        1,
        &["deg: error: cannot write /proc/deg-bad-input.csv: directory /proc is read-only"],
        &[],
    );
}

/// A plot that cannot be written stops the run before the --out file is written: both
/// outputs or neither.
#[test]
fn plot_prefix_in_a_missing_directory_writes_no_out_either() {
    let dir = tempfile::tempdir().unwrap();
    fails(
        dir.path(),
        &[
            "run",
            "--duration",
            "1",
            "--out",
            "run.csv",
            "--plot",
            "nodir/run",
        ],
        1,
        &["deg: error: cannot write nodir/run-timeseries.svg: directory nodir does not exist"],
        &[],
    );
}

#[test]
fn plot_directory_under_a_file() {
    let dir = setup(&[("f", b"x")]);
    fails(
        dir.path(),
        &[
            "run",
            "--duration",
            "1",
            "--out",
            "run.csv",
            "--plot",
            "f/figs/",
        ],
        1,
        &["deg: error: cannot create plot directory f/figs/: f is not a directory"],
        &["f"],
    );
}

/// An output that would replace an input is refused before anything is read or written.
#[test]
fn out_that_is_the_trace() {
    let trace: &[u8] = b"time_s,stretch\n0,2.5\n1,2.6\n";
    let dir = setup(&[("t.csv", trace)]);
    fails(
        dir.path(),
        &["replay", "t.csv", "--out", "./t.csv"],
        2,
        &["deg: usage error: --out ./t.csv: that is the input file t.csv, which the output would replace"],
        &["t.csv"],
    );
    assert_eq!(std::fs::read(dir.path().join("t.csv")).unwrap(), trace);
}

#[test]
fn out_that_is_the_scenario() {
    let dir = setup(&[("s.toml", b"model = \"hyp\"\n")]);
    fails(
        dir.path(),
        &["cycle", "--scenario", "s.toml", "--out", "s.toml"],
        2,
        &["deg: usage error: --out s.toml: that is the input file s.toml"],
        &["s.toml"],
    );
}

#[test]
fn calibration_out_that_is_the_data() {
    let dir = setup(&[("cal.csv", b"stretch,eps_r\n1,6\n")]);
    fails(
        dir.path(),
        &[
            "calibrate",
            "permittivity",
            "--data",
            "cal.csv",
            "--out",
            "cal.csv",
        ],
        2,
        &["deg: usage error: --out cal.csv: that is the input file cal.csv"],
        &["cal.csv"],
    );
}
