//! What a sweep writes: the quantities a column or a heat map shows, the CSV and the heat
//! map.

use super::{Point, PointResult, SweepAxis};
use deg_scenario::settings::Engine;
use deg_sim::choice::Choice;
use deg_sim::failure::ENVELOPE_KEYS;
use deg_sim::number::{number, row};

deg_sim::choice! {
    /// What a heat map or a column shows.
    #[derive(Clone, Copy, Debug, PartialEq, Eq)]
    pub enum Quantity {
        /// η = ΔE/(E_in + W_mech), in % on the map.
        Eta = "eta",
        /// ΔE = E_out − E_in, kJ/m³.
        DeltaE = "delta-e",
        /// E_in, kJ/m³.
        EIn = "e-in",
        /// E_out, kJ/m³.
        EOut = "e-out",
        /// W_mech, kJ/m³.
        WMech = "w-mech",
        /// E_C, kJ/m³.
        EC = "ec",
        /// D_v (viscous), kJ/m³.
        DViscous = "d-viscous",
        /// D_Ri (leakage), kJ/m³.
        DRi = "d-ri",
        /// D_D (diode), kJ/m³.
        DDiode = "d-diode",
        /// D_Rs (electrodes), kJ/m³.
        DRs = "d-rs",
        /// min(S1, S2) over the window, kPa.
        MinStress = "min-stress",
        /// The largest |true field| over the window, MV/m (docs/model.md §13).
        MaxField = "max_field_v_per_m",
        /// The largest E/E_B over the window (breakdown at 1).
        MaxFieldRatio = "max_field_ratio",
        /// The smallest min(S1, S2) over the window, kPa (the failure report's name).
        MinTension = "min_tension_pa",
        /// The smallest stability margin over the window (pull-in at 0).
        MinStabilityMargin = "min_stability_margin",
        /// The largest λ/λ_R over the window (rupture at 1).
        MaxStretchRatio = "max_stretch_ratio",
    }
}

impl Quantity {
    /// The value to draw (η in %, stress in kPa, energies in kJ/m³).
    pub fn of(self, r: &PointResult) -> f64 {
        let m = &r.metrics;
        match self {
            Quantity::Eta => 100.0 * m.eta,
            Quantity::DeltaE => m.delta_e,
            Quantity::EIn => m.e_in,
            Quantity::EOut => m.e_out,
            Quantity::WMech => m.w_mech,
            Quantity::EC => m.e_c,
            Quantity::DViscous => m.d_viscous,
            Quantity::DRi => m.d_ri,
            Quantity::DDiode => m.d_diode,
            Quantity::DRs => m.d_rs,
            Quantity::MinStress => 1e-3 * r.min_stress_pa,
            Quantity::MaxField => 1e-6 * r.envelope.max_field_v_per_m,
            Quantity::MaxFieldRatio => r.envelope.max_field_ratio,
            Quantity::MinTension => 1e-3 * r.envelope.min_tension_pa,
            Quantity::MinStabilityMargin => r.envelope.min_stability_margin,
            Quantity::MaxStretchRatio => r.envelope.max_stretch_ratio,
        }
    }

    /// Label with unit.
    pub fn label(self) -> &'static str {
        match self {
            Quantity::Eta => "η [%]",
            Quantity::DeltaE => "ΔE/V0 [kJ/m³]",
            Quantity::EIn => "E_in/V0 [kJ/m³]",
            Quantity::EOut => "E_out/V0 [kJ/m³]",
            Quantity::WMech => "W_mech/V0 [kJ/m³]",
            Quantity::EC => "E_C/V0 [kJ/m³]",
            Quantity::DViscous => "D_v/V0 [kJ/m³]",
            Quantity::DRi => "D_Ri/V0 [kJ/m³]",
            Quantity::DDiode => "D_D/V0 [kJ/m³]",
            Quantity::DRs => "D_Rs/V0 [kJ/m³]",
            Quantity::MinStress => "min S [kPa]",
            Quantity::MaxField => "max E [MV/m]",
            Quantity::MaxFieldRatio => "max E/E_B [-]",
            Quantity::MinTension => "min(S1, S2) [kPa]",
            Quantity::MinStabilityMargin => "min stability margin [-]",
            Quantity::MaxStretchRatio => "max λ/λ_R [-]",
        }
    }

    /// The name used in file names.
    pub fn name(self) -> String {
        Choice::name(self).to_string()
    }
}

/// The CSV of a sweep: the swept parameters, the metrics (kJ/m³, η a fraction),
/// min_stress_pa, the window and the engine, and the error of a failed point.
pub fn csv(points: &[Point], x: &SweepAxis, y: Option<&SweepAxis>) -> String {
    use std::fmt::Write as _;
    let mut s = String::new();
    s.push_str(&x.param.column());
    if let Some(a) = y {
        let _ = write!(s, ",{}", a.param.column());
    }
    for k in deg_sim::report::KEYS {
        let _ = write!(s, ",{k}");
    }
    s.push_str(",min_stress_pa");
    for k in ENVELOPE_KEYS {
        let _ = write!(s, ",{k}");
    }
    s.push_str(",window_start_s,window_end_s,engine,error\n");
    for p in points {
        s.push_str(&number(p.x));
        if let Some(v) = p.y {
            let _ = write!(s, ",{}", number(v));
        }
        match &p.result {
            Ok(r) => {
                let _ = write!(s, ",{}", row(r.metrics.values()));
                let engine = match r.engine {
                    Engine::Core => "core",
                    Engine::Reference => "reference",
                };
                let _ = write!(s, ",{}", number(r.min_stress_pa));
                let _ = write!(s, ",{}", row(r.envelope.values()));
                let _ = writeln!(s, ",{},{engine},", row([r.window_s.0, r.window_s.1]));
            }
            Err(e) => {
                for _ in 0..deg_sim::report::KEYS.len() + ENVELOPE_KEYS.len() + 4 {
                    s.push(',');
                }
                let _ = writeln!(s, ",\"{}\"", e.to_string().replace('"', "'"));
            }
        }
    }
    s
}

/// The heat map of `quantity` over a two-parameter sweep.
pub fn heat_map(
    points: &[Point],
    x: &SweepAxis,
    y: &SweepAxis,
    quantity: Quantity,
    title: &str,
) -> deg_plot::heatmap::HeatMap {
    use deg_plot::figure::Axis;
    // Nodes must ascend for the cells and contours: sort the axes' values, look points up.
    let mut xs = x.values.clone();
    xs.sort_by(f64::total_cmp);
    xs.dedup();
    let mut ys = y.values.clone();
    ys.sort_by(f64::total_cmp);
    ys.dedup();
    let value = |xv: f64, yv: f64| {
        points
            .iter()
            .find(|p| p.x == xv && p.y == Some(yv))
            .and_then(|p| p.result.as_ref().ok())
            .map_or(f64::NAN, |r| quantity.of(r))
    };
    let z = ys
        .iter()
        .map(|&yv| xs.iter().map(|&xv| value(xv, yv)).collect())
        .collect();
    let axis = |a: &SweepAxis, v: &[f64]| {
        let r = (v[0], v[v.len() - 1]);
        if a.log {
            Axis::log(&a.param.label(), r)
        } else {
            Axis::linear(&a.param.label(), r)
        }
    };
    deg_plot::heatmap::HeatMap {
        title: title.into(),
        x: axis(x, &xs),
        y: axis(y, &ys),
        xs,
        ys,
        z,
        z_label: quantity.label().into(),
        color_range: None,
        levels: None,
        size: (950, 700),
    }
}
