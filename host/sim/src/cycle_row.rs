//! The detected cycles of a run as rows (`deg replay`, `deg run --cycles`, `deg compare TRACE`):
//! energies per reference volume in kJ/m³, the cycle's extremes and failure margins; their
//! CSV, JSON and table forms.

use crate::failure::{CycleEnvelope, ENVELOPE_KEYS};
use crate::number::{decimals, number};
use crate::record::Sample;
use crate::report::{CycleMetrics, KEYS};
use deg_core::{CycleSummary, Energies};
use serde::Serialize;
use std::fmt::Write as _;

/// The largest |ΔU| against E_in + W_mech for which a cycle's η is reported (docs/model.md
/// §6.6). η is the consumed-energy efficiency ΔE/(E_in + W_mech − ΔU), which is exact for a
/// cycle that leaves ΔU stored in the film and equals eq. (41) on a closed one; it and eq. (41)
/// differ by the factor 1 − ΔU/(E_in + W_mech), i.e. by η·|ΔU|/(E_in + W_mech). Past one half,
/// that reading difference exceeds half of η itself: most of the invested energy is still in
/// the film, the cycle is a loading or unloading transient rather than a conversion cycle, and
/// no efficiency describes it.
pub const STORED_ENERGY_TOLERANCE: f64 = 0.5;

/// The largest variation of the battery voltage over a cycle, against its largest |φo|, for
/// which η is reported (a sagging or ramping battery changes the invested energy's meaning).
pub const BATTERY_SAG_TOLERANCE: f64 = 0.01;

/// One detected cycle of a run, for `deg replay`, `deg run --cycles` and `deg compare TRACE`.
/// Its JSON object, CSV row and table line are the same list of cells ([`CycleRow::cells`]):
/// `cycle, partial, start_s, duration_s, e_in … w_mech, eta, delta_u, balance_residual, min_stress_pa,
/// stretch_min, stretch_max` and the envelope's keys; an η that is not defined is `null` in
/// JSON, an empty cell in CSV and `—` in the table.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CycleRow {
    /// 1-based cycle number.
    pub cycle: usize,
    /// A cycle that is not whole: a trace's stretch before its first detected minimum (or a
    /// first cycle that opens above it) or after its last one (docs/replay.md, "Partial
    /// cycles").
    pub partial: bool,
    /// Start (the opening minimum of λ), s.
    pub start_s: f64,
    /// Length, s.
    pub duration_s: f64,
    /// The energies (kJ/m³); `metrics.eta` is eq. (41)'s ΔE/(E_in + W_mech), not reported:
    /// the row's η is [`CycleRow::eta`].
    pub metrics: CycleMetrics,
    /// ΔU = W_mech − E_C − D_v, kJ/m³: the change of the energy stored in the film (elastic,
    /// viscous branches and electrostatic) across the cycle, from the membrane's balance
    /// (docs/model.md §6.6).
    pub delta_u: f64,
    /// The circuit balance's residual ΔE − (E_C − D_D − D_Rs − D_Ri), kJ/m³ (docs/model.md
    /// §6.2): rounding only, since a run whose balance does not close fails
    /// ([`crate::balance`]).
    pub balance_residual: f64,
    /// The battery voltage varied over the cycle by more than [`BATTERY_SAG_TOLERANCE`].
    pub battery_sags: bool,
    /// Smallest in-plane nominal stress over the cycle, Pa (< 0: wrinkling).
    pub min_stress_pa: f64,
    /// Smallest stretch of the cycle.
    pub stretch_min: f64,
    /// Largest stretch of the cycle.
    pub stretch_max: f64,
    /// The worst margin of each failure mode over the cycle (docs/model.md §13).
    pub envelope: CycleEnvelope,
}

/// One cell of a cycle row.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Cell {
    /// A count.
    Count(usize),
    /// A yes/no.
    Flag(bool),
    /// A number.
    Number(f64),
    /// A quantity that is not defined for this row (η outside its domain).
    Undefined,
}

impl Serialize for Cell {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match *self {
            Cell::Count(n) => s.serialize_u64(n as u64),
            Cell::Flag(b) => s.serialize_bool(b),
            Cell::Number(x) => s.serialize_f64(x),
            Cell::Undefined => s.serialize_none(),
        }
    }
}

impl CycleRow {
    /// A cycle summary (J) as a row (kJ/m³): whole, with a steady battery.
    pub fn new(cycle: usize, c: &CycleSummary<f64>, volume_m3: f64) -> Self {
        let metrics = CycleMetrics::from_energies(&c.energies, volume_m3);
        CycleRow {
            cycle,
            partial: false,
            start_s: c.start_s,
            duration_s: c.duration_s,
            metrics,
            delta_u: metrics.w_mech - metrics.e_c - metrics.d_viscous,
            balance_residual: crate::balance::Balance::of(&c.energies).residual * 1e-3 / volume_m3,
            battery_sags: false,
            min_stress_pa: c.min_stress_pa,
            stretch_min: c.stretch_min,
            stretch_max: c.stretch_max,
            envelope: CycleEnvelope::from_summary(c),
        }
    }

    /// The same row judged against its run: partial (see [`CycleRow::opens_on_a_rise`]) and whether the
    /// battery sagged over it (see [`battery_sags`]).
    pub fn judged(mut self, partial: bool, battery_sags: bool) -> Self {
        self.partial = partial;
        self.battery_sags = battery_sags;
        self
    }

    /// η = ΔE/(E_in + W_mech − ΔU), the fraction of the energy the cycle consumed (put out to
    /// the load or dissipated: E_in + W_mech − ΔU = E_out + D_D + D_Rs + D_Ri + D_v by the
    /// balance) that it harvested, where it is defined (docs/model.md §6.6): a whole cycle,
    /// W_mech > 0, E_in > 0, |ΔU| ≤ [`STORED_ENERGY_TOLERANCE`]·(E_in + W_mech) and a steady
    /// battery. On a closed cycle (ΔU = 0) it is eq. (41).
    pub fn eta(&self) -> Option<f64> {
        let m = &self.metrics;
        let invested = m.e_in + m.w_mech;
        let consumed = invested - self.delta_u;
        let defined = !self.partial
            && !self.battery_sags
            && m.w_mech > 0.0
            && m.e_in > 0.0
            && consumed > 0.0
            && self.delta_u.abs() <= STORED_ENERGY_TOLERANCE * invested;
        defined.then(|| m.delta_e / consumed)
    }

    /// Whether this is a trace's partial first cycle: it opens at the trace's start
    /// (t ≤ dt/2), and the stretch there, `stretch_at_start`, lies above the cycle's smallest
    /// stretch by more than the detector's `hysteresis` (the trace began on a rise, not at a
    /// minimum).
    pub fn opens_on_a_rise(&self, stretch_at_start: f64, hysteresis: f64, dt_s: f64) -> bool {
        self.start_s <= 0.5 * dt_s && stretch_at_start > self.stretch_min + hysteresis
    }

    /// The row's cells, named, in output order (the JSON keys, the CSV header).
    pub fn cells(&self) -> Vec<(&'static str, Cell)> {
        let mut cells = vec![
            ("cycle", Cell::Count(self.cycle)),
            ("partial", Cell::Flag(self.partial)),
            ("start_s", Cell::Number(self.start_s)),
            ("duration_s", Cell::Number(self.duration_s)),
        ];
        let values = self.metrics.values();
        cells.extend(
            KEYS[..9]
                .iter()
                .zip(values)
                .map(|(&k, v)| (k, Cell::Number(v))),
        );
        cells.push(("eta", self.eta().map_or(Cell::Undefined, Cell::Number)));
        cells.push(("delta_u", Cell::Number(self.delta_u)));
        cells.push(("balance_residual", Cell::Number(self.balance_residual)));
        cells.push(("min_stress_pa", Cell::Number(self.min_stress_pa)));
        cells.push(("stretch_min", Cell::Number(self.stretch_min)));
        cells.push(("stretch_max", Cell::Number(self.stretch_max)));
        let e = self.envelope.values();
        for (i, (&k, v)) in ENVELOPE_KEYS.iter().zip(e).enumerate() {
            // min_tension_pa is min_stress_pa, already a cell.
            if i != 2 {
                cells.push((k, Cell::Number(v)));
            }
        }
        cells
    }
}

impl Serialize for CycleRow {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let cells = self.cells();
        let mut map = s.serialize_map(Some(cells.len()))?;
        for (k, v) in &cells {
            map.serialize_entry(k, v)?;
        }
        map.end()
    }
}

/// Whether the battery voltage `battery_v(t)` varies over [t0, t1] (sampled every `dt_s`) by
/// more than [`BATTERY_SAG_TOLERANCE`] of its largest magnitude there.
pub fn battery_sags(battery_v: impl Fn(f64) -> f64, (t0, t1): (f64, f64), dt_s: f64) -> bool {
    let n = ((t1 - t0) / dt_s).round().max(1.0) as u64;
    let (mut lo, mut hi, mut peak) = (f64::INFINITY, f64::NEG_INFINITY, 0.0f64);
    for k in 0..=n {
        let v = battery_v(t0 + (t1 - t0) * k as f64 / n as f64);
        lo = lo.min(v);
        hi = hi.max(v);
        peak = peak.max(v.abs());
    }
    hi - lo > BATTERY_SAG_TOLERANCE * peak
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

/// The CSV header of [`cycles_csv`]: the names of [`CycleRow::cells`].
pub fn cycles_csv_header() -> String {
    let row = CycleRow::new(
        0,
        &summary_from_samples(0.0, 0.0, Energies::default(), [].iter()),
        1.0,
    );
    let names: Vec<&str> = row.cells().iter().map(|c| c.0).collect();
    names.join(",")
}

/// Cycles as CSV (energies kJ/m³, η a fraction, stress Pa): the cells of each row, an
/// undefined η as an empty cell, `partial` as `true`/`false`.
pub fn cycles_csv(rows: &[CycleRow]) -> String {
    let mut s = cycles_csv_header();
    s.push('\n');
    for r in rows {
        let cells: Vec<String> = r
            .cells()
            .iter()
            .map(|(_, c)| match c {
                Cell::Count(n) => n.to_string(),
                Cell::Flag(b) => b.to_string(),
                Cell::Number(x) => number(*x),
                Cell::Undefined => String::new(),
            })
            .collect();
        s.push_str(&cells.join(","));
        s.push('\n');
    }
    s
}

/// Cycles as an aligned table with units; a partial cycle's number is marked `*`, an
/// undefined η is `—`.
pub fn cycles_table(rows: &[CycleRow]) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "{:>5} {:>9} {:>7} {:>9} {:>9} {:>9} {:>9} {:>9} {:>8} {:>9} {:>10} {:>7} {:>7}{ENVELOPE_HEADER}",
        "cycle", "start", "T", "E_in", "E_out", "ΔE", "W_mech", "D_v", "η", "ΔU", "min S", "λ_min",
        "λ_max"
    );
    let _ = writeln!(
        s,
        "{:>5} {:>9} {:>7} {:>9} {:>9} {:>9} {:>9} {:>9} {:>8} {:>9} {:>10} {:>7} {:>7}{ENVELOPE_UNITS}",
        "", "[s]", "[s]", "[kJ/m³]", "[kJ/m³]", "[kJ/m³]", "[kJ/m³]", "[kJ/m³]", "[%]", "[kJ/m³]",
        "[kPa]", "", ""
    );
    for r in rows {
        table_line(&mut s, r);
    }
    s.push_str(
        "η = ΔE/(E_in + W_mech − ΔU): eq. (41) with the energy left stored in the film (ΔU) not \
         counted as spent; eq. (41) itself on a closed cycle (docs/model.md §6.6)\n",
    );
    if rows.iter().any(|r| r.partial) {
        s.push_str("* partial cycle (docs/replay.md, \"Partial cycles\")\n");
    }
    if rows.iter().any(|r| r.eta().is_none()) {
        s.push_str(
            "η — : not defined for this cycle (partial, W_mech or E_in <= 0, |ΔU| above half of \
             E_in + W_mech, or a varying battery; docs/model.md §6.6)\n",
        );
    }
    s
}

fn table_line(s: &mut String, r: &CycleRow) {
    let m = &r.metrics;
    let e = &r.envelope;
    let cycle = format!("{}{}", r.cycle, if r.partial { "*" } else { "" });
    let eta = r.eta().map_or("—".to_string(), |x| decimals(x * 100.0, 3));
    let d = decimals;
    let _ = writeln!(
        s,
        "{cycle:>5} {:>9} {:>7} {:>9} {:>9} {:>9} {:>9} {:>9} {eta:>8} {:>9} {:>10} {:>7} {:>7} {:>8} {:>9} {:>7} {:>9}",
        d(r.start_s, 3),
        d(r.duration_s, 3),
        d(m.e_in, 4),
        d(m.e_out, 4),
        d(m.delta_e, 4),
        d(m.w_mech, 4),
        d(m.d_viscous, 4),
        d(r.delta_u, 4),
        d(r.min_stress_pa * 1e-3, 3),
        d(r.stretch_min, 4),
        d(r.stretch_max, 4),
        d(e.max_field_v_per_m * 1e-6, 3),
        d(e.max_field_ratio, 4),
        d(e.min_stability_margin, 4),
        d(e.max_stretch_ratio, 4)
    );
}

/// The failure columns of [`cycles_table`] (min S is already a column).
const ENVELOPE_HEADER: &str = "    max E max E/E_B   min k max λ/λ_R";
const ENVELOPE_UNITS: &str = "   [MV/m]       [-]     [-]       [-]";
