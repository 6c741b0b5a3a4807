//! The rule for numbers that leave deg (docs/errors.md, "Numbers that leave deg"): every
//! number deg prints or writes is finite, or the command fails (exit status 1) naming the
//! quantity, where it arose and the model's parameters that set its scales. One module, three
//! gates:
//!
//! - before a run, [`check_scales`]: the combined quantities that every energy and field is
//!   scaled by (the reference volume V0 = L0²H0 and the reference capacitance
//!   C0 = ε0 εr L0²/H0, docs/model.md §2–§3) must be normal f64 numbers whose inverse is also
//!   finite; parameters that pass their ranges one by one but not together are refused here,
//!   naming the fields;
//! - after a run, [`check_outcome`]: the engine's samples, windows and cycles (SI) are finite;
//! - at the output edge, [`check_report`]: any serde value a command prints, in whatever
//!   format, is walked for its first non-finite number.

use crate::finite_walk::first_non_finite;
use crate::model::{ModelSpec, PaperModel};
use crate::number::{derived, number};
use crate::request::Outcome;
use crate::timeseries;
use deg_core::{CycleSummary, Energies, ParamField, VACUUM_PERMITTIVITY};
use serde::Serialize;

/// The smallest and largest magnitude accepted for V0 and C0: numbers whose square and
/// inverse square are normal f64 numbers (a step multiplies and divides by them and by
/// energies of their size).
pub const SCALE_RANGE: (f64, f64) = (1e-150, 1e150);

/// A number that would have left deg but is not finite, or parameters that cannot give
/// finite numbers together.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum NumbersError {
    /// A quantity of a run or report that is NaN or ±∞.
    #[error(
        "{quantity} is {} in {place} (every number deg writes is finite, so this is refused \
         rather than written). The model's parameters: {parameters}. Each passes its own range; together they \
         leave the range of f64 arithmetic or of the model (docs/errors.md, \"Numbers that leave deg\")",
        number(*value)
    )]
    NonFinite {
        /// The quantity (a column, a JSON key path).
        quantity: String,
        /// Its value.
        value: f64,
        /// Where: "the window [2, 3] s", "the sample at t = 1.5 s", "deg sweep's point".
        place: String,
        /// The parameters that set the run's scales, `--flag value unit`.
        parameters: String,
    },
    /// A window's or cycle's energies whose circuit balance does not close
    /// ([`crate::balance`]): a term was lost, so the energies and η would be wrong.
    #[error(
        "the energy balance does not close in {place}: ΔE − (E_C − D_D − D_Rs − D_Ri) = {} J \
         against terms of {} J, a relative residual of {} above {engine}'s tolerance {} \
         (docs/errors.md, \"Numbers that leave deg\"), so the energies and η are refused rather \
         than written. A term was lost to rounding or to an unconverged node solve: with these \
         parameters a sum rounds to one of its terms (a diode saturation current far above the \
         circuit's currents, so that Is + i rounds to Is and the diode current and E_in come out 0). \
         The model's parameters: {parameters}",
        derived(*residual_j),
        derived(*scale_j),
        derived(*relative),
        derived(*tolerance)
    )]
    Unbalanced {
        /// Where: "the energy window 1", "the cycle starting at 3 s".
        place: String,
        /// The residual, J.
        residual_j: f64,
        /// The size of the balance's terms, J.
        scale_j: f64,
        /// |residual| / scale.
        relative: f64,
        /// The engine's tolerance on `relative`.
        tolerance: f64,
        /// The engine ("the core in f64").
        engine: &'static str,
        /// The parameters that set the run's scales, `--flag value unit`.
        parameters: String,
    },
    /// Parameters whose combination is out of f64's range before any step.
    #[error(
        "{fields} give {quantity} = {} {unit}, outside [{:e}, {:e}]: each passes its own \
         range but together they are out of the range deg computes in (docs/errors.md, \"Numbers \
         that leave deg\")",
        derived(*value),
        SCALE_RANGE.0,
        SCALE_RANGE.1
    )]
    Scales {
        /// The fields, `geometry.side_m = 1e200 and geometry.thickness_m = 0.001`.
        fields: String,
        /// The combined quantity.
        quantity: &'static str,
        /// Its value.
        value: f64,
        /// Its unit.
        unit: &'static str,
    },
}

/// The fields that set a run's scales, as the registry names them: the ones listed in an
/// error when they differ from the paper's (all of them when none does).
const SCALE_FIELDS: [ParamField; 9] = [
    ParamField::GeometrySide,
    ParamField::GeometryThickness,
    ParamField::ShearModulus,
    ParamField::PermittivityRelative,
    ParamField::CircuitRs,
    ParamField::CircuitRi,
    ParamField::CircuitRext,
    ParamField::DiodeSaturationCurrent,
    ParamField::BatteryMax,
];

/// `--flag value unit` of each scalar parameter of `spec` that differs from the paper's VC
/// model (the scale fields if none differs).
pub fn parameters(spec: &ModelSpec) -> String {
    let strip = |s: &ModelSpec| {
        let mut s = s.clone();
        s.branches.clear();
        s.to_params::<f64, 0>()
    };
    let (Some(p), Some(paper)) = (strip(spec), strip(&ModelSpec::paper(PaperModel::Vc))) else {
        return String::from("(not available)");
    };
    let listed = |fields: &[ParamField], all: bool| -> Vec<String> {
        fields
            .iter()
            .filter(|f| f.shape() == Some(deg_core::Shape::Scalar))
            .filter_map(|&f| {
                let v = p.real(f, 0)?;
                let row = f.param()?;
                (all || paper.real(f, 0) != Some(v))
                    .then(|| format!("--{} {} {}", row.flag, number(v), row.unit))
            })
            .collect()
    };
    let changed = listed(ParamField::ALL, false);
    let shown = if changed.is_empty() {
        listed(&SCALE_FIELDS, true)
    } else {
        changed
    };
    shown.join(", ")
}

/// Refuses a model whose reference volume V0 = L0²H0 (m³) or reference capacitance
/// C0 = ε0 εr L0²/H0 (F, εr at the reference state) is outside [`SCALE_RANGE`]: every energy
/// is reported per V0 and every voltage divides a charge by C, so outside this range a run
/// can only return 0, ∞ or NaN.
pub fn check_scales(spec: &ModelSpec) -> Result<(), NumbersError> {
    let g = &spec.geometry;
    let in_range = |x: f64| x.is_finite() && (SCALE_RANGE.0..=SCALE_RANGE.1).contains(&x.abs());
    let v0 = g.volume_m3();
    if !in_range(v0) {
        return Err(NumbersError::Scales {
            fields: format!(
                "geometry.side_m = {} and geometry.thickness_m = {}",
                number(g.side_m),
                number(g.thickness_m)
            ),
            quantity: "the reference volume V0 = L0²H0",
            value: v0,
            unit: "m³",
        });
    }
    // εr at the reference state (I1 = 3, docs/model.md §3).
    let eps_r = spec.permittivity.relative(3.0);
    let c0 = VACUUM_PERMITTIVITY * eps_r * g.side_m * g.side_m / g.thickness_m;
    if !in_range(c0) {
        return Err(NumbersError::Scales {
            fields: format!(
                "geometry.side_m = {}, geometry.thickness_m = {} and the permittivity (εr = {})",
                number(g.side_m),
                number(g.thickness_m),
                number(eps_r)
            ),
            quantity: "the reference capacitance C0 = ε0 εr L0²/H0",
            value: c0,
            unit: "F",
        });
    }
    Ok(())
}

/// The names and values of an energy set (J), as [`Energies`]' fields are named.
fn energy_cells(e: &Energies<f64>) -> [(&'static str, f64); 8] {
    [
        ("e_in", e.e_in),
        ("e_out", e.e_out),
        ("e_c", e.e_c),
        ("d_diode", e.d_diode),
        ("d_rs", e.d_rs),
        ("d_ri", e.d_ri),
        ("d_viscous", e.d_viscous),
        ("w_mech", e.w_mech),
    ]
}

/// The names and values of a cycle summary (SI).
fn cycle_cells(c: &CycleSummary<f64>) -> impl Iterator<Item = (&'static str, f64)> {
    [
        ("start_s", c.start_s),
        ("duration_s", c.duration_s),
        ("min_stress_pa", c.min_stress_pa),
        ("stretch_min", c.stretch_min),
        ("stretch_max", c.stretch_max),
        ("max_field_v_per_m", c.max_field_v_per_m),
        ("max_field_ratio", c.max_field_ratio),
        ("min_stability_margin", c.min_stability_margin),
        ("max_stretch_ratio", c.max_stretch_ratio),
    ]
    .into_iter()
    .chain(energy_cells(&c.energies))
}

fn non_finite(
    spec: &ModelSpec,
    quantity: &str,
    value: f64,
    place: impl FnOnce() -> String,
) -> NumbersError {
    NumbersError::NonFinite {
        quantity: quantity.to_string(),
        value,
        place: place(),
        parameters: parameters(spec),
    }
}

/// Checks everything a run returns (windows, cycles, samples, then the unfinished cycles) for
/// NaN and ±∞.
pub fn check_outcome(outcome: &Outcome, spec: &ModelSpec) -> Result<(), NumbersError> {
    for (i, w) in outcome.windows.iter().enumerate() {
        if let Some((name, v)) = energy_cells(w).into_iter().find(|c| !c.1.is_finite()) {
            let q = format!("the energy {name} (J)");
            return Err(non_finite(spec, &q, v, || {
                format!("the energy window {}", i + 1)
            }));
        }
    }
    for c in &outcome.cycles {
        if let Some((name, v)) = cycle_cells(c).find(|c| !c.1.is_finite()) {
            return Err(non_finite(spec, name, v, || {
                format!("the cycle starting at {} s", derived(c.start_s))
            }));
        }
    }
    let header = timeseries::header(spec.branches.len());
    let names: Vec<&str> = header.split(',').collect();
    for s in outcome.samples.iter().flatten() {
        // One pass without the names, which are looked up only for a sample that fails.
        let finite = s
            .columns()
            .chain(margin_cells(&s.margins).map(|c| c.1))
            .all(f64::is_finite);
        if finite {
            continue;
        }
        let bad = s
            .columns()
            .enumerate()
            .map(|(i, v)| (names.get(i).copied().unwrap_or("lambda_v"), v))
            .chain(margin_cells(&s.margins))
            .find(|c| !c.1.is_finite());
        if let Some((name, v)) = bad {
            return Err(non_finite(spec, name, v, || {
                format!("the state at t = {} s", derived(s.t))
            }));
        }
    }
    // The unfinished cycles last: a state that is not finite is named before the sums over it.
    for c in outcome.head.iter().chain(&outcome.open_cycle) {
        if let Some((name, v)) = cycle_cells(c).find(|c| !c.1.is_finite()) {
            return Err(non_finite(spec, name, v, || {
                format!("the partial cycle starting at {} s", derived(c.start_s))
            }));
        }
    }
    Ok(())
}

/// A state's failure margins by name (docs/model.md §13).
fn margin_cells(m: &deg_core::Margins<f64>) -> [(&'static str, f64); 5] {
    [
        ("field_v_per_m", m.field_v_per_m),
        ("field_ratio", m.field_ratio),
        ("min_tension_pa", m.min_tension_pa),
        ("stability_margin", m.stability_margin),
        ("stretch_ratio", m.stretch_ratio),
    ]
}

/// Checks a report (any serde value a command prints, in any format) for its first NaN or ±∞;
/// `place` says which report, `spec` gives the parameters named in the error.
pub fn check_report<T: Serialize + ?Sized>(
    report: &T,
    place: &str,
    spec: Option<&ModelSpec>,
) -> Result<(), NumbersError> {
    match first_non_finite(report) {
        None => Ok(()),
        Some(found) => Err(NumbersError::NonFinite {
            quantity: found.path,
            value: found.value,
            place: place.to_string(),
            parameters: spec.map_or_else(|| "(see the command line)".into(), parameters),
        }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scales_refuse_combinations_and_name_the_fields() {
        let mut spec = ModelSpec::paper(PaperModel::Vc);
        assert!(check_scales(&spec).is_ok());
        spec.geometry.side_m = 1e200;
        let e = check_scales(&spec).unwrap_err().to_string();
        assert!(e.contains("geometry.side_m = 1e200"), "{e}");
        assert!(e.contains("V0"), "{e}");
        spec.geometry.side_m = 1e-80;
        let e = check_scales(&spec).unwrap_err().to_string();
        assert!(e.contains("V0") || e.contains("C0"), "{e}");
        let mut thin = ModelSpec::paper(PaperModel::Vc);
        thin.geometry.thickness_m = 1e-300;
        let e = check_scales(&thin).unwrap_err().to_string();
        assert!(e.contains("C0") || e.contains("V0"), "{e}");
    }

    #[test]
    fn parameters_name_what_differs_from_the_paper() {
        let mut spec = ModelSpec::paper(PaperModel::Vc);
        let all = parameters(&spec);
        assert!(
            all.contains("--side 0.1 m") && all.contains("--rext"),
            "{all}"
        );
        spec.circuit.rs_ohm = 5.0;
        assert_eq!(parameters(&spec), "--rs 5 Ω");
    }

    #[test]
    fn an_outcome_with_a_nan_names_the_quantity_and_time() {
        let spec = ModelSpec::paper(PaperModel::Vc);
        let mut outcome = Outcome {
            samples: vec![vec![crate::record::Sample {
                t: 1.5,
                ..Default::default()
            }]],
            windows: vec![Energies::default()],
            cycles: vec![],
            flag_counts: [0; 16],
            steps: 1,
            ..Default::default()
        };
        assert!(check_outcome(&outcome, &spec).is_ok());
        outcome.samples[0][0].phi_c_v = f64::NAN;
        let e = check_outcome(&outcome, &spec).unwrap_err().to_string();
        assert!(
            e.starts_with("phi_c_v is NaN in the state at t = 1.5 s"),
            "{e}"
        );
        outcome.windows[0].w_mech = f64::INFINITY;
        let e = check_outcome(&outcome, &spec).unwrap_err().to_string();
        assert!(e.starts_with("the energy w_mech (J) is inf"), "{e}");
    }
}
