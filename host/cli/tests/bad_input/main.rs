//! Bad input, end to end: every malformed input the `deg` command can be given —
//! trace CSV, scenario TOML, calibration CSV, flags and their combinations, output paths —
//! ends with a message that says where (file:line[:column], or the flag) and what was
//! expected, exit status 2 for a usage error and 1 for a failure at run time, no panic, and no
//! output file, not even a hidden temporary one. One module per kind of input; numeric edge
//! cases of the kind the fuzz targets (fuzz/, scripts/fuzz) explore, and every crash or hang
//! the fuzzer finds, are in `numeric_edges`. Error messages: docs/errors.md.

#[path = "../support/mod.rs"]
mod support;

mod bounds;
mod calibration;
mod flags;
mod numeric_edges;
mod outputs;
mod scenario;
mod trace;

use std::path::Path;

struct Outcome {
    code: i32,
    stdout: String,
    stderr: String,
}

/// Runs `deg args` in `dir`.
fn deg(dir: &Path, args: &[&str]) -> Outcome {
    let o = support::deg_in(dir, args);
    let out = Outcome {
        code: o.status.code().unwrap_or(-1),
        stdout: String::from_utf8_lossy(&o.stdout).into_owned(),
        stderr: String::from_utf8_lossy(&o.stderr).into_owned(),
    };
    assert!(
        !out.stderr.contains("panicked"),
        "deg {args:?} panicked: {}",
        out.stderr
    );
    out
}

/// Every entry of `dir`, hidden ones included, sorted.
fn listing(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

/// A fresh directory holding `files` (name, bytes).
fn setup(files: &[(&str, &[u8])]) -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    for (name, bytes) in files {
        std::fs::write(dir.path().join(name), bytes).unwrap();
    }
    dir
}

/// Runs `deg args` in `dir` and checks the exit status, that stderr contains every needle, and
/// that the directory holds exactly `left` afterwards (no output, no `.part` file).
fn fails(dir: &Path, args: &[&str], code: i32, needles: &[&str], left: &[&str]) -> String {
    let o = deg(dir, args);
    assert_eq!(o.code, code, "deg {args:?}: {}", o.stderr);
    for n in needles {
        assert!(
            o.stderr.contains(n),
            "deg {args:?}: `{n}` not in: {}",
            o.stderr
        );
    }
    let mut left: Vec<String> = left.iter().map(|s| s.to_string()).collect();
    left.sort();
    assert_eq!(listing(dir), left, "deg {args:?} left files behind");
    o.stderr
}

/// `deg replay bad.csv --out out.csv` on the trace `text`: exit 1, the needles, nothing written.
fn bad_trace(text: &[u8], needles: &[&str]) -> String {
    let dir = setup(&[("bad.csv", text)]);
    fails(
        dir.path(),
        &["replay", "bad.csv", "--out", "out.csv", "--plot", "figs/"],
        1,
        needles,
        &["bad.csv"],
    )
}

/// `deg cycle --scenario s.toml --out out.json` on the scenario `text`: exit 1, the needles.
fn bad_scenario(text: &[u8], needles: &[&str]) -> String {
    let dir = setup(&[("s.toml", text)]);
    fails(
        dir.path(),
        &["cycle", "--scenario", "s.toml", "--out", "out.json"],
        1,
        needles,
        &["s.toml"],
    )
}

/// `deg ARGS --out out.csv` with flags only: exit 2, the needles, nothing written.
fn bad_flags(args: &[&str], needles: &[&str]) -> String {
    let dir = tempfile::tempdir().unwrap();
    let mut all: Vec<&str> = args.to_vec();
    all.extend(["--out", "out.csv"]);
    fails(dir.path(), &all, 2, needles, &[])
}

/// `deg calibrate KIND --data cal.csv --out fit.toml --plot fit` on `text`: exit 1, the needles,
/// nothing written.
fn bad_calibration(kind: &str, text: &[u8], needles: &[&str]) -> String {
    let dir = setup(&[("cal.csv", text)]);
    fails(
        dir.path(),
        &[
            "calibrate",
            kind,
            "--data",
            "cal.csv",
            "--out",
            "fit.toml",
            "--plot",
            "fit",
        ],
        1,
        needles,
        &["cal.csv"],
    )
}

const TENSILE: &str = "strain_rate_per_s,time_s,nominal_stress_pa\n";
