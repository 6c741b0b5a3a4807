//! The tests that need the reference solver (host/sim/src/reference): `deg compare`, and
//! `deg replay` with the reference engine.

use crate::{json, repo, status, CYCLE_KEYS};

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
