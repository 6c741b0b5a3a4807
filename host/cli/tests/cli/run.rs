//! `deg run`'s decimated series and its plots.

use crate::{files_in, ok};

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
