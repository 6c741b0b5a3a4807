//! `deg cycle`'s JSON, table and CSV, and the f32 core against the f64 one.

use crate::{json, ok, CYCLE_KEYS};

#[test]
fn cycle_json_is_one_object_with_the_keys() {
    let v = json(&["cycle", "--format", "json", "-q"]);
    let o = v.as_object().expect("one object");
    assert_eq!(o.len(), CYCLE_KEYS.len() + 1, "{v}");
    for k in CYCLE_KEYS {
        assert!(o[k].is_f64(), "{k}");
    }
    let envelope = o["envelope"].as_object().expect("the failure margins");
    assert_eq!(envelope.len(), 5, "{v}");
    let de = o["e_out"].as_f64().unwrap() - o["e_in"].as_f64().unwrap();
    assert!((o["delta_e"].as_f64().unwrap() - de).abs() < 1e-12);
    let eta = o["eta"].as_f64().unwrap();
    assert!(eta > 0.5 && eta < 0.6, "η is a fraction: {eta}");
}

#[test]
fn cycle_table_and_csv_show_units() {
    let t = ok(&["cycle", "--duration", "11", "--window-start", "10", "-q"]);
    assert!(
        t.contains("kJ/m³") && t.contains("window  [10, 11] s"),
        "{t}"
    );
    let c = ok(&[
        "cycle",
        "--format",
        "csv",
        "--duration",
        "3",
        "--window-start",
        "2",
        "-q",
    ]);
    let lines: Vec<&str> = c.lines().collect();
    assert_eq!(lines[0], CYCLE_KEYS.join(","));
    assert_eq!(lines[1].split(',').count(), 10);
}

#[test]
fn f32_core_agrees_with_f64() {
    let args = ["cycle", "--format", "json", "--window-start", "20", "-q"];
    let a = json(&args);
    let b = json(&[&args[..], &["--precision", "f32"]].concat());
    let scale = a["e_in"].as_f64().unwrap();
    for k in CYCLE_KEYS {
        let (x, y) = (a[k].as_f64().unwrap(), b[k].as_f64().unwrap());
        // 0.1 % of the value, or 1e-4 of E_in for the small dissipations (D_D is the most
        // sensitive: a 0.6 % difference).
        let tolerance = 1e-3 * x.abs() + 1e-4 * scale;
        assert!((x - y).abs() <= tolerance, "{k}: f64 {x}, f32 {y}");
    }
}
