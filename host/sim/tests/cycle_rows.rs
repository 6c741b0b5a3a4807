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
    let closed = whole.eta().expect("a closed cycle has an η");
    assert!(
        (closed - whole.metrics.eta).abs() < 1e-12,
        "a closed cycle's η is eq. (41): {closed} against {}",
        whole.metrics.eta
    );
    assert_eq!(whole.judged(true, false).eta(), None, "partial");
    assert_eq!(whole.judged(false, true).eta(), None, "sagging battery");
    let no_work = CycleRow::new(2, &summary(1e-3, -1e-4, -1e-4, 1.0), 1e-3);
    assert_eq!(no_work.eta(), None, "W_mech <= 0");
    let no_input = CycleRow::new(3, &summary(0.0, 2e-3, 2e-3, 1.0), 1e-3);
    assert_eq!(no_input.eta(), None, "E_in <= 0");
}

#[test]
fn eta_counts_the_energy_left_stored_as_not_spent() {
    // E_in 1, W_mech 2, E_C 1 (J): ΔU = W_mech − E_C − D_v = 1 stays in the film, a third of
    // the invested 3; ΔE = E_out − E_in = 1. Consumed: 3 − 1 = 2, so η = 1/2, where eq. (41)
    // would give 1/3.
    let storing = CycleRow::new(4, &summary(1e-3, 2e-3, 1e-3, 1.0), 1e-3);
    assert!(
        (storing.delta_u - 1e-3).abs() < 1e-12,
        "{}",
        storing.delta_u
    );
    let eta = storing
        .eta()
        .expect("a third of the input stored: η defined");
    assert!((eta - 0.5).abs() < 1e-12, "{eta}");
    // Releasing stored energy (ΔU = −1 of the invested 3): consumed 4, ΔE 1, η = 1/4.
    let releasing = CycleRow::new(5, &summary(1e-3, 2e-3, 3e-3, 1.0), 1e-3);
    let eta = releasing.eta().expect("a third released: η defined");
    assert!((eta - 0.25).abs() < 1e-12, "{eta}");
    // More than half of the input left in the film (ΔU = 1.8 of 3): a transient, no η.
    let transient = CycleRow::new(6, &summary(1e-3, 2e-3, 0.2e-3, 1.0), 1e-3);
    assert_eq!(transient.eta(), None, "ΔU above half of E_in + W_mech");
    // Exactly at the bound (ΔU = 1.5 of 3): still defined.
    let at_bound = CycleRow::new(7, &summary(1e-3, 2e-3, 0.5e-3, 1.0), 1e-3);
    assert!(at_bound.eta().is_some(), "|ΔU| = half of E_in + W_mech");
}

#[test]
fn rows_carry_the_balance_residual() {
    // The test's energies: ΔE = ½ W_mech, E_C as given, no dissipation, so the residual is
    // ΔE − E_C (kJ/m³ per 1e-3 m³: J × 1).
    let row = CycleRow::new(1, &summary(1e-3, 2e-3, 1e-3, 1.0), 1e-3);
    assert!(
        row.balance_residual.abs() < 1e-15,
        "{}",
        row.balance_residual
    );
    let off = CycleRow::new(2, &summary(1e-3, 2e-3, 0.25e-3, 1.0), 1e-3);
    assert!(
        (off.balance_residual - 0.75e-3).abs() < 1e-15,
        "{}",
        off.balance_residual
    );
    let json = serde_json::to_value(off).unwrap();
    assert!(json["balance_residual"].is_number(), "{json}");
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
