//! The per-cycle rows' rules (docs/model.md §6.6): η only where defined, partial first
//! cycles, sagging batteries, one list of cells for JSON, CSV and the table.

use deg_core::{CycleSummary, Energies};
use deg_sim::cycle_row::{battery_sags, cycles_csv, cycles_table, summary_from_samples, CycleRow};


fn summary(e_in: f64, w_mech: f64, e_c: f64, start_s: f64) -> CycleSummary<f64> {
    let energies = Energies {
        e_in,
        e_out: e_in + 0.5 * w_mech,
        e_c,
        w_mech,
        ..Energies::default()
    };
    let mut c = summary_from_samples(start_s, start_s + 1.0, energies, [].iter());
    c.stretch_min = 2.5;
    c
}

#[test]
fn eta_only_where_defined() {
    let whole = CycleRow::new(1, &summary(1e-3, 2e-3, 2e-3, 1.0), 1e-3);
    assert!((whole.delta_u).abs() < 1e-12);
    assert_eq!(whole.eta(), Some(whole.metrics.eta));
    assert_eq!(whole.judged(true, false).eta(), None, "partial");
    assert_eq!(whole.judged(false, true).eta(), None, "sagging battery");
    let no_work = CycleRow::new(2, &summary(1e-3, -1e-4, -1e-4, 1.0), 1e-3);
    assert_eq!(no_work.eta(), None, "W_mech <= 0");
    let no_input = CycleRow::new(3, &summary(0.0, 2e-3, 2e-3, 1.0), 1e-3);
    assert_eq!(no_input.eta(), None, "E_in <= 0");
    let storing = CycleRow::new(4, &summary(1e-3, 2e-3, 1e-3, 1.0), 1e-3);
    assert!(
        (storing.delta_u - 1e-3).abs() < 1e-12,
        "{}",
        storing.delta_u
    );
    assert_eq!(storing.eta(), None, "ΔU not small");
}

#[test]
fn one_list_of_cells_for_json_csv_and_the_table() {
    let row = CycleRow::new(1, &summary(1e-3, 2e-3, 2e-3, 0.0), 1e-3).judged(true, false);
    let json = serde_json::to_value(row).unwrap();
    assert_eq!(json["eta"], serde_json::Value::Null);
    assert_eq!(json["partial"], true);
    let keys: Vec<&String> = json.as_object().unwrap().keys().collect();
    let csv = cycles_csv(&[row]);
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(header.len(), keys.len());
    let cells: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(cells.len(), header.len());
    let eta = header.iter().position(|&h| h == "eta").unwrap();
    assert_eq!(cells[eta], "");
    let table = cycles_table(&[row]);
    assert!(table.contains("1*") && table.contains('—'), "{table}");
}

#[test]
fn partial_first_cycles_and_sagging_batteries() {
    let c = CycleRow::new(1, &summary(1e-3, 2e-3, 2e-3, 0.0), 1e-3);
    assert!(c.opens_on_a_rise(2.8, 0.01, 1e-3), "starts on a rise");
    assert!(
        !c.opens_on_a_rise(2.505, 0.01, 1e-3),
        "starts at its minimum"
    );
    let later = CycleRow::new(2, &summary(1e-3, 2e-3, 2e-3, 3.0), 1e-3);
    assert!(
        !later.opens_on_a_rise(2.8, 0.01, 1e-3),
        "a later cycle is whole"
    );
    assert!(!battery_sags(|_| 1000.0, (0.0, 1.0), 1e-3));
    assert!(battery_sags(|t| 1000.0 - 50.0 * t, (0.0, 1.0), 1e-3));
    assert!(!battery_sags(|t| 1000.0 - 5.0 * t, (0.0, 1.0), 1e-3));
    assert!(
        battery_sags(|t| (2.0 * t).min(1.0) * 1000.0, (0.0, 1.0), 1e-3),
        "a ramp"
    );
}
