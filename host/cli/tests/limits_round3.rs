//! Limits before work, the remaining commands: the reference solver's cost, `deg compare`'s two
//! runs, `deg trace`'s rows and strides, calibration fits, and the calibration and sweep-part
//! readers' bounded lines. Every refusal is checked to come before any step (exit 2, the
//! estimate, the limit and what to change, nothing on stdout, no output file); no test does the
//! work it refuses.

mod support;

use std::io::Write;
use std::path::Path;
use std::process::{Command, Stdio};
use support::deg_in;

/// A refusal: exit 2, every `needles` in stderr, nothing on stdout, and (when given) no file
/// at `out`.
fn refused(out: &std::process::Output, needles: &[&str], file: Option<&Path>) -> String {
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    assert_eq!(out.status.code(), Some(2), "{err}");
    for n in needles {
        assert!(err.contains(n), "missing `{n}` in: {err}");
    }
    assert!(out.stdout.is_empty(), "no report on a refusal");
    if let Some(f) = file {
        assert!(!f.exists(), "{} written on a refusal", f.display());
    }
    err
}

/// A request refused before any work: `args` run in the test's directory, refused with every
/// one of `needles` ([`refused`]), and the output `out` (relative to that directory) not written.
struct Refusal<'a> {
    args: &'a [&'a str],
    needles: &'a [&'a str],
    out: Option<&'a str>,
}

/// Runs every case of `cases` in `dir` and checks its refusal.
fn refuse_all(dir: &Path, cases: &[Refusal]) {
    for c in cases {
        let out = deg_in(dir, c.args);
        refused(&out, c.needles, c.out.map(|f| dir.join(f)).as_deref());
    }
}

/// [`refuse_all`] in a fresh directory.
fn refuse(cases: &[Refusal]) {
    refuse_all(tempfile::tempdir().unwrap().path(), cases);
}

/// An input error: exit 1, `path:line:` and every `needles` in stderr, nothing on stdout.
fn input_error(out: &std::process::Output, at: &str, needles: &[&str]) -> String {
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(err.contains(at), "missing `{at}` in: {err}");
    for n in needles {
        assert!(err.contains(n), "missing `{n}` in: {err}");
    }
    assert!(out.stdout.is_empty());
    assert!(
        err.len() < 600,
        "the message does not echo the input: {err}"
    );
    err
}

#[test]
fn a_long_run_on_the_reference_is_refused_by_its_solver_steps() {
    refuse(&[
        // 4·10⁵ s at 20 steps per cycle is 8·10⁶ core steps, within the limit on the core; the
        // reference's 1.04·10⁸ solver steps at 11 core steps each are not.
        Refusal {
            args: &[
                "run",
                "--engine",
                "reference",
                "--duration",
                "400000",
                "--steps-per-cycle",
                "20",
                "--out",
                "r.csv",
            ],
            needles: &[
                "on the reference (1.04e8 solver steps at rtol 1e-8, 11 core steps each)",
                "would take 1.14e9 core steps",
                "loosen --rtol",
                "--force",
            ],
            out: Some("r.csv"),
        },
        // `deg cycle` far out on the reference, the same estimate.
        Refusal {
            args: &["cycle", "--engine", "reference", "--window-start", "400000"],
            needles: &["solver steps", "limit of 1e9"],
            out: None,
        },
    ]);
}

#[test]
fn a_tighter_rtol_raises_the_reference_estimate() {
    // 2·10⁵ periods: 5.2·10⁷ solver steps at 1e-8 (within the limit, not run here), ×4.25 at
    // 1e-12 (past it).
    refuse(&[Refusal {
        args: &[
            "cycle",
            "--engine",
            "reference",
            "--window-start",
            "200000",
            "--rtol",
            "1e-12",
        ],
        needles: &["2.21e8 solver steps at rtol 1e-12"],
        out: None,
    }]);
}

#[test]
fn a_sweep_on_the_reference_counts_its_solver_steps_per_point() {
    // 2000 points of 201 periods: 4.02·10⁸ core steps on the core, 1.15·10⁹ on the reference.
    refuse(&[Refusal {
        args: &[
            "sweep",
            "--engine",
            "reference",
            "--x",
            "rext=1M:1T:2000:log",
            "--out",
            "s.csv",
        ],
        needles: &["the sweep's 2000 points", "1.15e9 core steps"],
        out: Some("s.csv"),
    }]);
}

#[test]
fn compare_counts_the_core_and_the_reference() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("t.csv"),
        "time_s,stretch\n0,2.5\n0.5,3.5\n1,2.5\n1.5,3.5\n2,2.5\n",
    )
    .unwrap();
    refuse_all(
        dir.path(),
        &[
            Refusal {
                args: &[
                    "compare",
                    "--window-start",
                    "400000",
                    "--steps-per-cycle",
                    "20",
                    "--out",
                    "c.json",
                ],
                needles: &[
                    "the comparison (1 core run(s) of 8000000 steps, then the run on the reference",
                    "1.15e9 core steps",
                ],
                out: Some("c.json"),
            },
            // On a trace the core runs twice (the cycles are detected first): 2 × 6.7·10⁸ steps.
            Refusal {
                args: &["compare", "t.csv", "--dt", "3e-9"],
                needles: &["2 core run(s) of 6.67e8 steps", "limit of 1e9"],
                out: None,
            },
        ],
    );
}

#[test]
fn trace_rows_and_strides_are_estimated() {
    refuse(&[
        // 8·10⁷ rows at 13 core steps each: past the work limit, lifted by --force (not run).
        Refusal {
            args: &[
                "trace",
                "waves",
                "--duration",
                "1e6",
                "--sample",
                "0.0125",
                "--out",
                "w.csv",
            ],
            needles: &[
                "the waves trace (8e7 rows at 13 core steps each)",
                "--force",
            ],
            out: Some("w.csv"),
        },
        // Past 10⁸ rows, even with --force.
        Refusal {
            args: &[
                "--force",
                "trace",
                "heel",
                "--duration",
                "2e6",
                "--out",
                "w.csv",
            ],
            needles: &["2e8 rows", "even with --force"],
            out: Some("w.csv"),
        },
        // A cadence that asks for 10⁹ strides before the first row.
        Refusal {
            args: &[
                "--force",
                "trace",
                "heel",
                "--duration",
                "100",
                "--cadence",
                "1e7",
                "--out",
                "w.csv",
            ],
            needles: &["1e9 strides", "lower --cadence"],
            out: Some("w.csv"),
        },
    ]);
}

/// A tensile data file of `rows` samples at one strain rate.
fn tensile_rows(rows: usize) -> String {
    let mut text = String::from("strain_rate_per_s,time_s,nominal_stress_pa\n");
    for i in 1..=rows {
        text.push_str(&format!("0.01,{i},{}\n", 1000 + i));
    }
    text
}

#[test]
fn a_fit_past_the_limit_is_refused_before_its_first_evaluation() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("t.csv"), tensile_rows(100_000)).unwrap();
    let mut text = String::from("stretch,eps_r\n");
    for i in 0..100_000 {
        text.push_str(&format!("{},{}\n", 1.0 + i as f64 * 1e-5, 6.0));
    }
    std::fs::write(dir.path().join("p.csv"), text).unwrap();
    refuse_all(
        dir.path(),
        &[
            Refusal {
                args: &[
                    "calibrate",
                    "mechanical",
                    "--data",
                    "t.csv",
                    "--out",
                    "m.toml",
                ],
                needles: &[
                    "the mechanical fit's up to 9624 evaluations",
                    "use fewer samples or --branches",
                    "--force",
                ],
                out: Some("m.toml"),
            },
            Refusal {
                args: &[
                    "calibrate",
                    "permittivity",
                    "--data",
                    "p.csv",
                    "--plot",
                    "p",
                ],
                needles: &["the permittivity fit's up to 12030 evaluations", "1.2e9"],
                out: Some("p.svg"),
            },
        ],
    );
}

#[test]
fn calibration_data_lines_are_bounded_and_errors_name_file_line_and_column() {
    let dir = tempfile::tempdir().unwrap();
    let fit = |data: &str| deg_in(dir.path(), &["calibrate", "mechanical", "--data", data]);
    // A long line after a good header: refused at its line, not echoed.
    let mut text = tensile_rows(3).into_bytes();
    text.extend(std::iter::repeat_n(b'7', 70_000));
    std::fs::write(dir.path().join("long.csv"), &text).unwrap();
    input_error(&fit("long.csv"), "long.csv:5:", &["longer than 64 KiB"]);
    // A file with no newline at all: the header line itself.
    std::fs::write(dir.path().join("one.csv"), vec![b'x'; 200_000]).unwrap();
    input_error(&fit("one.csv"), "one.csv:1:", &["longer than 64 KiB"]);
    // Invalid UTF-8 in a field names its column.
    let mut bad = b"strain_rate_per_s,time_s,nominal_stress_pa\n0.01,1,".to_vec();
    bad.extend_from_slice(b"\xff\xfe\n");
    std::fs::write(dir.path().join("utf.csv"), &bad).unwrap();
    input_error(
        &fit("utf.csv"),
        "utf.csv:2:",
        &["column `nominal_stress_pa`", "UTF-8"],
    );
    // A directory is not data.
    std::fs::create_dir(dir.path().join("d.csv")).unwrap();
    let out = fit("d.csv");
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("Is a directory"));
}

#[test]
fn calibration_data_read_from_standard_input() {
    let data = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../data/synthetic/permittivity.csv");
    let mut child = Command::new(support::DEG)
        .args([
            "calibrate",
            "permittivity",
            "--data",
            "-",
            "--format",
            "json",
        ])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let text = std::fs::read(data).unwrap();
    child.stdin.take().unwrap().write_all(&text).unwrap();
    let out = child.wait_with_output().unwrap();
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(v["alpha0"].as_f64().unwrap().is_finite());
}

#[test]
fn a_sweep_part_with_a_long_line_is_refused_at_its_line() {
    let dir = tempfile::tempdir().unwrap();
    let mut text = b"# deg sweep\n".to_vec();
    text.extend(std::iter::repeat_n(b'1', 70_000));
    std::fs::write(dir.path().join("a.csv"), &text).unwrap();
    let out = deg_in(dir.path(), &["sweep", "merge", "a.csv", "--out", "m.csv"]);
    input_error(&out, "a.csv:2:", &["longer than 64 KiB"]);
    assert!(!dir.path().join("m.csv").exists());
}

#[test]
fn paper_is_held_against_its_own_limit() {
    refuse(&[
        // 20× the default steps per cycle: the curves alone take about 4.9e9 core steps, past
        // deg paper's own 2.5e9 (its defaults, 1.07e9 and 1.63e9 with --out, fit under it).
        Refusal {
            args: &["paper", "--steps-per-cycle", "4000"],
            needles: &[
                "deg paper's runs would take",
                "limit of 2.5e9",
                "lower --map-grid or --steps-per-cycle",
                "--force",
            ],
            out: None,
        },
        Refusal {
            args: &["paper", "--out", "maps", "--map-grid", "60x60"],
            needles: &["the η maps' 32400 points", "limit of 2.5e9"],
            out: Some("maps"),
        },
    ]);
}
