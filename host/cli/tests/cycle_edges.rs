//! A trace's per-cycle rows (docs/replay.md, "Partial cycles"; docs/model.md §6.6): its
//! unfinished edges are partial rows, never whole cycles; η is the consumed-energy efficiency
//! where defined; every row closes the energy balance; `deg run --engine reference` warns per
//! cycle as the core does.

mod support;

use serde_json::Value;
use std::path::{Path, PathBuf};
use support::{deg, deg_json};

fn sample() -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../data/sample-trace.csv")
        .to_str()
        .unwrap()
        .to_string()
}

/// 3.3 s of the paper's stretch from phase `phase` rad, sampled every 2 ms.
fn trace(dir: &Path, phase: f64) -> PathBuf {
    let mut s = String::from("time_s,stretch\n");
    for i in 0..=1650 {
        let t = i as f64 * 0.002;
        let l = 3.0 - 0.5 * (std::f64::consts::TAU * t + phase).cos();
        s.push_str(&format!("{t},{l}\n"));
    }
    let p = dir.join(format!("trace-{phase}.csv"));
    std::fs::write(&p, s).unwrap();
    p
}

fn rows(args: &[&str]) -> Vec<Value> {
    let mut all = vec!["replay"];
    all.extend(args);
    all.extend(["--format", "json", "-q"]);
    deg_json(&all).as_array().unwrap().clone()
}

fn f(r: &Value, k: &str) -> f64 {
    r[k].as_f64().unwrap_or_else(|| panic!("{k} in {r}"))
}

/// The rows tile the trace: each starts where the previous ended, numbered 1, 2, ….
fn assert_tiles(rows: &[Value], end_s: f64, dt: f64) {
    let mut t = 0.0;
    for (i, r) in rows.iter().enumerate() {
        assert_eq!(r["cycle"], i as u64 + 1, "{r}");
        assert!((f(r, "start_s") - t).abs() < 0.5 * dt, "gap before {r}");
        t = f(r, "start_s") + f(r, "duration_s");
    }
    assert!(
        (t - end_s).abs() < dt,
        "rows end at {t}, the trace at {end_s}"
    );
}

#[test]
fn the_sample_traces_last_unfinished_cycle_is_a_partial_row() {
    let rows = rows(&[&sample()]);
    let (first, last) = (&rows[0], rows.last().unwrap());
    assert_eq!(first["partial"], true, "the 9 ms before the first minimum");
    assert_eq!(last["partial"], true, "the rise after the last minimum");
    assert!(first["eta"].is_null() && last["eta"].is_null());
    assert!(f(last, "duration_s") < 1.0, "{last}");
    assert_tiles(&rows, 59.992, 1e-3);
    let whole: Vec<&Value> = rows.iter().filter(|r| r["partial"] == false).collect();
    assert_eq!(whole.len(), rows.len() - 2);
    for r in &whole {
        let d = f(r, "duration_s");
        assert!(d > 0.9 && d < 1.1, "a whole cycle of about 1 s: {r}");
    }
}

#[test]
fn a_trace_begun_on_a_fall_has_partial_edges_on_both_engines() {
    let dir = tempfile::tempdir().unwrap();
    // From its maximum: the first minimum is at 0.5 s, the last at 2.5 s, the trace ends at 3.3.
    let p = trace(dir.path(), std::f64::consts::PI);
    let core = rows(&[p.to_str().unwrap()]);
    let partial: Vec<bool> = core.iter().map(|r| r["partial"] == true).collect();
    assert_eq!(partial, [true, false, false, true], "{core:?}");
    assert!((f(&core[1], "start_s") - 0.5).abs() < 2e-3, "{}", core[1]);
    assert!((f(&core[3], "start_s") - 2.5).abs() < 2e-3, "{}", core[3]);
    assert_tiles(&core, 3.3, 1e-3);
    let reference = rows(&[p.to_str().unwrap(), "--engine", "reference"]);
    assert_eq!(core.len(), reference.len());
    for (c, r) in core.iter().zip(&reference) {
        assert_eq!(c["partial"], r["partial"]);
        assert_eq!(c["start_s"], r["start_s"]);
        for k in ["e_out", "w_mech", "delta_u"] {
            let (x, y) = (f(c, k), f(r, k));
            assert!(
                (x - y).abs() <= 2e-2 * y.abs().max(1e-3),
                "{k}: core {x}, reference {y}"
            );
        }
    }
    // Begun at its minimum: no partial head, and still a partial tail.
    let at_minimum = rows(&[trace(dir.path(), 0.0).to_str().unwrap()]);
    assert_eq!(at_minimum[0]["partial"], false);
    assert_eq!(at_minimum.last().unwrap()["partial"], true);
}

#[test]
fn every_row_closes_the_energy_balance_and_eta_is_on_the_consumed_energy() {
    for r in rows(&[&sample()]) {
        let spent = f(&r, "e_in") + f(&r, "w_mech") - f(&r, "delta_u");
        let out = ["e_out", "d_diode", "d_rs", "d_ri", "d_viscous"]
            .iter()
            .map(|k| f(&r, k))
            .sum::<f64>();
        let scale = f(&r, "e_in").abs() + f(&r, "w_mech").abs() + f(&r, "e_out").abs();
        assert!((spent - out).abs() <= 1e-12 * scale, "{r}");
        assert!(f(&r, "balance_residual").abs() <= 1e-12 * scale, "{r}");
        if let Some(eta) = r["eta"].as_f64() {
            let expected = f(&r, "delta_e") / out;
            assert!((eta - expected).abs() < 1e-12, "{r}");
        }
    }
}

#[test]
fn the_sample_traces_steady_cycles_have_an_eta() {
    let rows = rows(&[&sample()]);
    // The battery ramps over the first seconds: those cycles have none; after it, every whole
    // cycle's |ΔU| is within half of E_in + W_mech (at most 16 % on this trace).
    let late: Vec<&Value> = rows
        .iter()
        .filter(|r| r["partial"] == false && f(r, "start_s") > 10.0)
        .collect();
    assert!(late.len() >= 48, "{}", late.len());
    for r in late {
        let eta = r["eta"].as_f64().unwrap_or_else(|| panic!("no η: {r}"));
        assert!(eta > 0.4 && eta < 0.65, "{r}");
        let stored = f(r, "delta_u").abs() / (f(r, "e_in") + f(r, "w_mech"));
        assert!(stored < 0.2, "{r}");
    }
}

#[test]
fn compare_trace_marks_the_partial_edges_and_keeps_them_out_of_the_errors() {
    let dir = tempfile::tempdir().unwrap();
    let p = trace(dir.path(), std::f64::consts::PI);
    let out = deg(&["compare", p.to_str().unwrap(), "-q"]);
    let table = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "{table}");
    assert!(
        table.contains("4 cycle(s) (2 partial, marked *)"),
        "{table}"
    );
    assert!(table.contains("partial  1* [0, 0.5] s") || table.contains("partial  1* [0,"));
    assert!(table.contains("partial  4* [2.5"), "{table}");
    // The error rows name whole cycles only.
    for line in table
        .lines()
        .skip_while(|l| !l.starts_with("quantity"))
        .skip(1)
    {
        if line.is_empty() {
            break;
        }
        assert!(!line.ends_with('*'), "{line}");
    }
}

#[test]
fn run_on_the_reference_warns_per_cycle_as_the_core_does() {
    let args = [
        "run",
        "--duration",
        "3",
        "--battery",
        "20k",
        "--every",
        "1000",
    ];
    let warnings = |engine: &str| {
        let mut all = args.to_vec();
        all.extend(["--engine", engine]);
        let out = deg(&all);
        let err = String::from_utf8_lossy(&out.stderr).to_string();
        assert!(out.status.success(), "{err}");
        let lines: Vec<String> = err
            .lines()
            .filter(|l| l.contains("crossed a failure limit"))
            .map(String::from)
            .collect();
        lines
    };
    let core = warnings("core");
    assert!(!core.is_empty());
    assert!(core
        .iter()
        .any(|l| l.contains("(crossed in 2 of 2 cycles)")));
    assert_eq!(warnings("reference"), core);
}

#[test]
fn energies_that_do_not_balance_fail_every_command() {
    let dir = tempfile::tempdir().unwrap();
    let s = trace(dir.path(), 0.0).to_str().unwrap().to_string();
    // The largest saturation current allowed, 1 A, on a 1 V battery: the diode's currents are
    // below what Is + i resolves, so its current and E_in come out 0.
    let weak = ["--diode-is", "1", "--battery", "1"];
    for args in [
        vec!["cycle", "--format", "json"],
        vec!["run", "--duration", "3"],
        vec!["replay", &s],
        vec!["compare", "--window-start", "2"],
    ] {
        let args = [&args[..], &weak[..]].concat();
        let out = deg(&args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{args:?}: {err}");
        assert!(
            err.contains("the energy balance does not close") && err.contains("--diode-is 1 A"),
            "{args:?}: {err}"
        );
        assert!(out.stdout.is_empty(), "{args:?}: wrote output");
    }
}

#[test]
fn a_sweep_point_whose_balance_does_not_close_fails_alone() {
    let out = deg(&[
        "sweep",
        "--x",
        "diode-is=1e-7,1",
        "--battery",
        "1",
        "--window-start",
        "2",
        "--format",
        "csv",
    ]);
    let err = String::from_utf8_lossy(&out.stderr);
    let csv = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(
        err.contains("--diode-is 1 A") && err.contains("energy balance"),
        "{err}"
    );
    assert_eq!(csv.lines().count(), 3, "{csv}");
}
