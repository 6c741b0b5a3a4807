//! The detected cycles of a run as rows (`deg replay`, `deg run --cycles`, `deg compare TRACE`):
//! energies per reference volume in kJ/m³, the cycle's extremes and failure margins; their
//! CSV, JSON and table forms.

use crate::failure::{CycleEnvelope, ENVELOPE_KEYS};
use crate::record::Sample;
use crate::report::{CycleMetrics, KEYS};
use deg_core::{CycleSummary, Energies};
use serde::Serialize;
use std::fmt::Write as _;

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
