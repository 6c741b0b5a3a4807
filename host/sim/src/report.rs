//! Per-cycle metrics at the output edge: energies per reference volume in kJ/m³ (the paper's
//! unit), η a fraction; and their table, CSV and JSON forms. Everything upstream is SI (J).

use crate::failure::{CycleEnvelope, ENVELOPE_KEYS};
use crate::number::{decimals, number};
use crate::record::Sample;
use deg_core::{CycleSummary, Energies};
use serde::Serialize;
use std::fmt::Write as _;

/// The names of the metrics, in output order (the JSON keys of `deg cycle`).
pub const KEYS: [&str; 10] = [
    "e_in",
    "e_out",
    "delta_e",
    "e_c",
    "d_diode",
    "d_rs",
    "d_ri",
    "d_viscous",
    "w_mech",
    "eta",
];

/// Symbol, meaning and unit of each metric, as the table prints them.
pub const LABELS: [(&str, &str, &str); 10] = [
    ("E_in", "energy from the battery", "kJ/m³"),
    ("E_out", "energy into the load Rext", "kJ/m³"),
    ("ΔE", "net harvested E_out − E_in", "kJ/m³"),
    ("E_C", "membrane → circuit", "kJ/m³"),
    ("D_D", "diode dissipation", "kJ/m³"),
    ("D_Rs", "electrode dissipation", "kJ/m³"),
    ("D_Ri", "leakage dissipation", "kJ/m³"),
    ("D_v", "viscous dissipation", "kJ/m³"),
    ("W_mech", "mechanical work in", "kJ/m³"),
    ("η", "ΔE/(E_in + W_mech)", "%"),
];

/// The metrics of one cycle or window: energies in kJ/m³ per reference volume V0, η a fraction.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct CycleMetrics {
    /// E_in, kJ/m³.
    pub e_in: f64,
    /// E_out, kJ/m³.
    pub e_out: f64,
    /// ΔE = E_out − E_in, kJ/m³.
    pub delta_e: f64,
    /// E_C, kJ/m³.
    pub e_c: f64,
    /// D_D, kJ/m³.
    pub d_diode: f64,
    /// D_Rs, kJ/m³.
    pub d_rs: f64,
    /// D_Ri, kJ/m³.
    pub d_ri: f64,
    /// D_v, kJ/m³.
    pub d_viscous: f64,
    /// W_mech, kJ/m³.
    pub w_mech: f64,
    /// η = ΔE/(E_in + W_mech), a fraction.
    pub eta: f64,
}

impl CycleMetrics {
    /// From energies in J and the reference volume in m³.
    pub fn from_energies(e: &Energies<f64>, volume_m3: f64) -> Self {
        let k = e.scaled(1e-3 / volume_m3);
        CycleMetrics {
            e_in: k.e_in,
            e_out: k.e_out,
            delta_e: k.delta_e(),
            e_c: k.e_c,
            d_diode: k.d_diode,
            d_rs: k.d_rs,
            d_ri: k.d_ri,
            d_viscous: k.d_viscous,
            w_mech: k.w_mech,
            eta: e.eta(),
        }
    }

    /// The values in [`KEYS`] order.
    pub fn values(&self) -> [f64; 10] {
        [
            self.e_in,
            self.e_out,
            self.delta_e,
            self.e_c,
            self.d_diode,
            self.d_rs,
            self.d_ri,
            self.d_viscous,
            self.w_mech,
            self.eta,
        ]
    }

    /// From values in [`KEYS`] order.
    pub fn from_values(v: [f64; 10]) -> Self {
        CycleMetrics {
            e_in: v[0],
            e_out: v[1],
            delta_e: v[2],
            e_c: v[3],
            d_diode: v[4],
            d_rs: v[5],
            d_ri: v[6],
            d_viscous: v[7],
            w_mech: v[8],
            eta: v[9],
        }
    }

    /// The circuit balance residual ΔE − (E_C − D_D − D_Rs − D_Ri), kJ/m³.
    pub fn circuit_imbalance(&self) -> f64 {
        self.delta_e - (self.e_c - self.d_diode - self.d_rs - self.d_ri)
    }
}

/// One detected cycle of a run, for `deg replay`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct CycleRow {
    /// 1-based cycle number.
    pub cycle: usize,
    /// Start (the opening minimum of λ), s.
    pub start_s: f64,
    /// Length, s.
    pub duration_s: f64,
    /// The energies.
    #[serde(flatten)]
    pub metrics: CycleMetrics,
    /// Smallest in-plane nominal stress over the cycle, Pa (< 0: wrinkling).
    pub min_stress_pa: f64,
    /// Smallest stretch of the cycle.
    pub stretch_min: f64,
    /// Largest stretch of the cycle.
    pub stretch_max: f64,
    /// The worst margin of each failure mode over the cycle (docs/model.md §13).
    #[serde(flatten)]
    pub envelope: CycleEnvelope,
}

impl CycleRow {
    /// A cycle summary (J) as a row (kJ/m³).
    pub fn new(cycle: usize, c: &CycleSummary<f64>, volume_m3: f64) -> Self {
        CycleRow {
            cycle,
            start_s: c.start_s,
            duration_s: c.duration_s,
            metrics: CycleMetrics::from_energies(&c.energies, volume_m3),
            min_stress_pa: c.min_stress_pa,
            stretch_min: c.stretch_min,
            stretch_max: c.stretch_max,
            envelope: CycleEnvelope::from_summary(c),
        }
    }
}

/// A cycle summary for the window [t0, t1] s with energies `energies` (J) and the extremes
/// of `samples` (the reference's, which has no detector of its own).
pub fn summary_from_samples<'a>(
    t0: f64,
    t1: f64,
    energies: Energies<f64>,
    samples: impl Iterator<Item = &'a Sample>,
) -> CycleSummary<f64> {
    let mut c = CycleSummary {
        start_s: t0,
        duration_s: t1 - t0,
        energies,
        min_stress_pa: f64::INFINITY,
        stretch_min: f64::INFINITY,
        stretch_max: f64::NEG_INFINITY,
        max_field_v_per_m: f64::NEG_INFINITY,
        max_field_ratio: f64::NEG_INFINITY,
        min_stability_margin: f64::INFINITY,
        max_stretch_ratio: f64::NEG_INFINITY,
    };
    for s in samples {
        let m = &s.margins;
        c.min_stress_pa = c.min_stress_pa.min(s.stress_1_pa.min(s.stress_2_pa));
        c.stretch_min = c.stretch_min.min(s.stretch);
        c.stretch_max = c.stretch_max.max(s.stretch);
        c.max_field_v_per_m = c.max_field_v_per_m.max(m.field_v_per_m);
        c.max_field_ratio = c.max_field_ratio.max(m.field_ratio);
        c.min_stability_margin = c.min_stability_margin.min(m.stability_margin);
        c.max_stretch_ratio = c.max_stretch_ratio.max(m.stretch_ratio);
    }
    c
}

/// The CSV header of [`cycles_csv`].
pub fn cycles_csv_header() -> String {
    format!(
        "cycle,start_s,duration_s,{},min_stress_pa,stretch_min,stretch_max,{}",
        KEYS.join(","),
        ENVELOPE_KEYS[..2].join(",") + "," + &ENVELOPE_KEYS[3..].join(",")
    )
}

/// Cycles as CSV (energies kJ/m³, η a fraction, stress Pa).
pub fn cycles_csv(rows: &[CycleRow]) -> String {
    let mut s = cycles_csv_header();
    s.push('\n');
    for r in rows {
        let _ = write!(s, "{},{},{}", r.cycle, r.start_s, r.duration_s);
        for v in r.metrics.values() {
            let _ = write!(s, ",{v}");
        }
        let _ = write!(
            s,
            ",{},{},{}",
            r.min_stress_pa, r.stretch_min, r.stretch_max
        );
        let e = &r.envelope;
        let _ = writeln!(
            s,
            ",{},{},{},{}",
            e.max_field_v_per_m, e.max_field_ratio, e.min_stability_margin, e.max_stretch_ratio
        );
    }
    s
}

/// Cycles as an aligned table with units.
pub fn cycles_table(rows: &[CycleRow]) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "{:>5} {:>9} {:>7} {:>9} {:>9} {:>9} {:>9} {:>9} {:>8} {:>10} {:>7} {:>7}{ENVELOPE_HEADER}",
        "cycle",
        "start",
        "T",
        "E_in",
        "E_out",
        "ΔE",
        "W_mech",
        "D_v",
        "η",
        "min S",
        "λ_min",
        "λ_max"
    );
    let _ = writeln!(
        s,
        "{:>5} {:>9} {:>7} {:>9} {:>9} {:>9} {:>9} {:>9} {:>8} {:>10} {:>7} {:>7}{ENVELOPE_UNITS}",
        "",
        "[s]",
        "[s]",
        "[kJ/m³]",
        "[kJ/m³]",
        "[kJ/m³]",
        "[kJ/m³]",
        "[kJ/m³]",
        "[%]",
        "[kPa]",
        "",
        ""
    );
    for r in rows {
        let m = &r.metrics;
        let e = &r.envelope;
        let _ = writeln!(
            s,
            "{:>5} {:>9.3} {:>7.3} {:>9.4} {:>9.4} {:>9.4} {:>9.4} {:>9.4} {:>8.3} {:>10.3} {:>7.4} {:>7.4} {:>8.3} {:>9.4} {:>7.4} {:>9.4}",
            r.cycle,
            r.start_s,
            r.duration_s,
            m.e_in,
            m.e_out,
            m.delta_e,
            m.w_mech,
            m.d_viscous,
            m.eta * 100.0,
            r.min_stress_pa * 1e-3,
            r.stretch_min,
            r.stretch_max,
            e.max_field_v_per_m * 1e-6,
            e.max_field_ratio,
            e.min_stability_margin,
            e.max_stretch_ratio
        );
    }
    s
}

/// The failure columns of [`cycles_table`] (min S is already a column).
const ENVELOPE_HEADER: &str = "    max E max E/E_B   min k max λ/λ_R";
const ENVELOPE_UNITS: &str = "   [MV/m]       [-]     [-]       [-]";

/// One metrics set as a two-line CSV (header of [`KEYS`], values).
pub fn metrics_csv(m: &CycleMetrics) -> String {
    let values: Vec<String> = m.values().iter().map(|&v| number(v)).collect();
    format!("{}\n{}\n", KEYS.join(","), values.join(","))
}

/// The value column of a metrics table: energies with 4 decimals, η in %.
pub fn format_metric(index: usize, value: f64) -> String {
    if index == 9 {
        decimals(value * 100.0, 3)
    } else {
        decimals(value, 4)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn per_volume_and_eta() {
        let e = Energies {
            e_in: 0.02,
            e_out: 0.05,
            w_mech: 0.03,
            ..Energies::default()
        };
        let m = CycleMetrics::from_energies(&e, 1e-5);
        assert!((m.e_in - 2.0).abs() < 1e-12);
        assert!((m.delta_e - 3.0).abs() < 1e-12);
        assert!((m.eta - 0.6).abs() < 1e-12);
        let json = serde_json::to_value(m).unwrap();
        let keys: Vec<&String> = json.as_object().unwrap().keys().collect();
        assert_eq!(keys.len(), 10);
        for k in KEYS {
            assert!(json.get(k).is_some(), "{k}");
        }
        assert_eq!(CycleMetrics::from_values(m.values()), m);
    }
}
