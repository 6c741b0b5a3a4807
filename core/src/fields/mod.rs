//! The rows of the parameter registry (see [`crate::registry`]): one entry per setting of a
//! model, from which the [`ParamField`] enum, the [`PARAMS`] table and the accessors
//! [`Params::real`], [`Params::set_real`], [`Params::choice`] and [`Params::set_choice`] are
//! generated. A new parameter is one entry here (and its physics).

use crate::breakdown::BreakdownLaw;
use crate::choice::{Choice, UnknownChoice};
use crate::leakage::LeakageLaw;
use crate::params::{PaperModel, Params, StressForm};
use crate::permittivity::{Permittivity, PermittivityLaw};
use crate::real::Real;
use crate::registry::Bound;
use crate::registry::{AccessError, Kind, Param, Range, Shape};
use crate::{DiodeLaw, Loading};

#[macro_use]
mod generate;

/// A and the α's of the permittivity, made electrostrictive (the paper's quasi-static fit) if
/// it was constant.
fn electrostrictive<T: Real>(p: &mut Permittivity<T>) -> Option<(&mut T, &mut [T; 4])> {
    if let Permittivity::Constant { .. } = p {
        *p = Permittivity::paper_quasi_static();
    }
    match p {
        Permittivity::Electrostrictive { a, alpha } => Some((a, alpha)),
        Permittivity::Constant { .. } => None,
    }
}

fn coefficients<T: Real>(p: &Permittivity<T>) -> Option<(T, [T; 4])> {
    match *p {
        Permittivity::Electrostrictive { a, alpha } => Some((a, alpha)),
        Permittivity::Constant { .. } => None,
    }
}

fields! {
    reals {
        GeometrySide {
            name: "geometry.side_m", key: "geometry.side_m", flag: "side", group: "Model",
            symbol: "L0", unit: "m", doc: "Membrane side L0 (paper section 5: 100 mm).",
            default: [0.1], range: Range::POSITIVE, shape: Shape::Scalar,
            get: |p, _| Some(p.geometry.side_m),
            set: |p, _, v| p.geometry.side_m = v,
        }
        GeometryThickness {
            name: "geometry.thickness_m", key: "geometry.thickness_m", flag: "thickness",
            group: "Model", symbol: "H0", unit: "m",
            doc: "Membrane thickness H0 (paper section 5: 1 mm).",
            default: [1.0e-3], range: Range::POSITIVE, shape: Shape::Scalar,
            get: |p, _| Some(p.geometry.thickness_m),
            set: |p, _, v| p.geometry.thickness_m = v,
        }
        ShearModulus {
            name: "material.shear_modulus_pa", key: "material.mu_pa", flag: "mu", group: "Model",
            symbol: "μ", unit: "Pa", doc: "Neo-Hookean shear modulus μ (paper Table 1).",
            default: [crate::material::PAPER_SHEAR_MODULUS_PA], range: Range::POSITIVE,
            shape: Shape::Scalar,
            get: |p, _| Some(p.material.shear_modulus_pa),
            set: |p, _, v| p.material.shear_modulus_pa = v,
        }
        BranchBeta {
            name: "material.branches[].beta", key: "material.beta", flag: "beta", group: "Model",
            symbol: "β", unit: "–",
            doc: "Stiffness of each Maxwell branch relative to μ (paper Table 1).",
            default: [crate::material::PAPER_BETA], range: Range::NON_NEGATIVE,
            shape: Shape::PerBranch,
            get: |p, i| p.material.branches.get(i).map(|b| b.beta),
            set: |p, i, v| p.material.branches.get_mut(i)?.beta = v,
        }
        BranchGammaDot {
            name: "material.branches[].gamma_dot_per_pa_s", key: "material.gamma_dot_per_pa_s",
            flag: "gamma-dot", group: "Model", symbol: "Γ̇", unit: "1/(s·Pa)",
            doc: "Viscosity parameter of each branch, eq. (27) (paper Table 1).",
            default: [crate::material::PAPER_GAMMA_DOT_PER_PA_S], range: Range::POSITIVE,
            shape: Shape::PerBranch,
            get: |p, i| p.material.branches.get(i).map(|b| b.gamma_dot_per_pa_s),
            set: |p, i, v| p.material.branches.get_mut(i)?.gamma_dot_per_pa_s = v,
        }
        PermittivityRelative {
            name: "permittivity.relative", key: "permittivity.relative", flag: "eps-r",
            group: "Model", symbol: "ε_r", unit: "–",
            doc: "Constant relative permittivity (paper section 5: 6.4).",
            default: [6.4], range: Range::POSITIVE, shape: Shape::Scalar,
            get: |p, _| match p.permittivity {
                Permittivity::Constant { relative } => Some(relative),
                Permittivity::Electrostrictive { .. } => None,
            },
            set: |p, _, v| p.permittivity = Permittivity::Constant { relative: v },
        }
        PermittivityA {
            name: "permittivity.a", key: "permittivity.a", flag: "eps-a", group: "Model",
            symbol: "A", unit: "–",
            doc: "A of the electrostrictive ε_r(I1) = A/(α0 + α1 atan(α2 + α3 (I1 − 3))), eq. (32).",
            default: [4.67636], range: Range::POSITIVE, shape: Shape::Scalar,
            get: |p, _| coefficients(&p.permittivity).map(|(a, _)| a),
            set: |p, _, v| *electrostrictive(&mut p.permittivity)?.0 = v,
        }
        PermittivityAlpha {
            name: "permittivity.alpha", key: "permittivity.alpha", flag: "eps-alpha",
            group: "Model", symbol: "α0..α3", unit: "–",
            doc: "α0, α1, α2, α3 of the electrostrictive ε_r(I1), eq. (32); α0 > |α1|·π/2.",
            default: [0.85362, -0.18891, 0.62074, -0.07079], range: Range::FINITE,
            shape: Shape::List(4),
            get: |p, i| coefficients(&p.permittivity).and_then(|(_, alpha)| alpha.get(i).copied()),
            set: |p, i, v| *electrostrictive(&mut p.permittivity)?.1.get_mut(i)? = v,
        }
        CircuitRs {
            name: "circuit.rs_ohm", key: "circuit.rs_ohm", flag: "rs", group: "Circuit",
            symbol: "Rs", unit: "Ω", doc: "Electrode and wiring resistance (paper: 70 kΩ).",
            default: [70.0e3], range: Range::POSITIVE, shape: Shape::Scalar,
            get: |p, _| Some(p.circuit.rs_ohm),
            set: |p, _, v| p.circuit.rs_ohm = v,
        }
        CircuitRi {
            name: "circuit.ri_ohm", key: "circuit.ri_ohm", flag: "ri", group: "Circuit",
            symbol: "Ri", unit: "Ω", doc: "Leakage resistance of the film (paper: 100 GΩ).",
            default: [100.0e9], range: Range::POSITIVE, shape: Shape::Scalar,
            get: |p, _| Some(p.circuit.ri_ohm),
            set: |p, _, v| p.circuit.ri_ohm = v,
        }
        CircuitRext {
            name: "circuit.rext_ohm", key: "circuit.rext_ohm", flag: "rext", group: "Circuit",
            symbol: "Rext", unit: "Ω", doc: "Load resistance (paper: 0.1 GΩ in the tables).",
            default: [0.1e9], range: Range::POSITIVE, shape: Shape::Scalar,
            get: |p, _| Some(p.circuit.rext_ohm),
            set: |p, _, v| p.circuit.rext_ohm = v,
        }
        DiodeSaturationCurrent {
            name: "circuit.diode.saturation_current_a", key: "circuit.diode_is_a",
            flag: "diode-is", group: "Circuit", symbol: "Is", unit: "A",
            doc: "Diode saturation current (paper's NTE517 estimate: 0.1 µA). At most 1 A: \
                  silicon junction rectifiers have Is of 1e-15 … 1e-8 A, and Schottky ones, by \
                  thermionic emission Is = A A** T² exp(−φB/vT) (Sze & Ng, Physics of \
                  Semiconductor Devices, 3rd ed., §3.4; A** ≈ 110 A/(cm² K²) on n-Si), about \
                  0.04 A for 1 cm² at a low 0.5 eV barrier and 300 K. Beyond, the node solve \
                  cannot resolve the circuit's current beside Is: Is + i rounds to Is once i < \
                  ε·Is (2.2e-16·Is in f64, 1.2e-7·Is in f32), and the diode's current and E_in \
                  come out 0.",
            default: [0.1e-6],
            range: Range { lo: Bound::Exclusive(0.0), hi: Bound::Inclusive(1.0), expected: "in (0, 1] A" },
            shape: Shape::Scalar,
            get: |p, _| Some(p.circuit.diode.saturation_current_a),
            set: |p, _, v| p.circuit.diode.saturation_current_a = v,
        }
        DiodeIdeality {
            name: "circuit.diode.ideality", key: "circuit.diode_n", flag: "diode-n",
            group: "Circuit", symbol: "n", unit: "–", doc: "Diode ideality factor (paper: 1).",
            default: [1.0], range: Range::POSITIVE, shape: Shape::Scalar,
            get: |p, _| Some(p.circuit.diode.ideality),
            set: |p, _, v| p.circuit.diode.ideality = v,
        }
        DiodeThermalVoltage {
            name: "circuit.diode.thermal_voltage_v", key: "circuit.diode_vt_v", flag: "diode-vt",
            group: "Circuit", symbol: "vT", unit: "V", doc: "Diode thermal voltage (paper: 25 mV).",
            default: [25.0e-3], range: Range::POSITIVE, shape: Shape::Scalar,
            get: |p, _| Some(p.circuit.diode.thermal_voltage_v),
            set: |p, _, v| p.circuit.diode.thermal_voltage_v = v,
        }
        FieldThreshold {
            name: "options.field_threshold_v_per_m", key: "options.field_threshold_v_per_m",
            flag: "field-threshold", group: "Limits", symbol: "E_high", unit: "V/m",
            doc: "True field above which FIELD_HIGH is set and the field-activated leakage starts (E_t: where ohmic leakage stops holding).",
            default: [20.0e6], range: Range::POSITIVE, shape: Shape::Scalar,
            get: |p, _| Some(p.options.field_threshold_v_per_m),
            set: |p, _, v| p.options.field_threshold_v_per_m = v,
        }
        CycleHysteresis {
            name: "options.cycle_hysteresis", key: "options.cycle_hysteresis", flag: "hysteresis",
            group: "Limits", symbol: "Δλ", unit: "–",
            doc: "Hysteresis of the cycle detector (minima of λ), in stretch.",
            default: [0.01], range: Range::POSITIVE, shape: Shape::Scalar,
            get: |p, _| Some(p.options.cycle_hysteresis),
            set: |p, _, v| p.options.cycle_hysteresis = v,
        }
        StretchMin {
            name: "options.stretch_min", key: "options.stretch_min", flag: "stretch-min",
            group: "Limits", symbol: "λ_min", unit: "–",
            doc: "Smallest accepted stretch (smaller inputs are saturated and flagged).",
            default: [0.2], range: Range::closed(1.0e-3, 1.0, "in [0.001, 1]"),
            shape: Shape::Scalar,
            get: |p, _| Some(p.options.stretch_min),
            set: |p, _, v| p.options.stretch_min = v,
        }
        StretchMax {
            name: "options.stretch_max", key: "options.stretch_max", flag: "stretch-max",
            group: "Limits", symbol: "λ_max", unit: "–",
            doc: "Largest accepted stretch (larger inputs are saturated and flagged).",
            default: [20.0], range: Range::closed(1.0, 1.0e3, "in [1, 1000]"),
            shape: Shape::Scalar,
            get: |p, _| Some(p.options.stretch_max),
            set: |p, _, v| p.options.stretch_max = v,
        }
        BatteryMax {
            name: "options.battery_max_v", key: "options.battery_max_v", flag: "battery-max",
            group: "Limits", symbol: "|φo|_max", unit: "V",
            doc: "Largest accepted |battery voltage| (larger inputs are saturated and flagged).",
            default: [100.0e3], range: Range::closed(1.0e-3, 1.0e7, "in [1 mV, 10 MV]"),
            shape: Shape::Scalar,
            get: |p, _| Some(p.options.battery_max_v),
            set: |p, _, v| p.options.battery_max_v = v,
        }
        DtMax {
            name: "options.dt_max_s", key: "options.dt_max_s", flag: "dt-max", group: "Limits",
            symbol: "dt_max", unit: "s",
            doc: "Largest accepted time step (longer steps are saturated and flagged).",
            default: [1.0], range: Range::closed(1.0e-9, 1.0e3, "in [1 ns, 1000 s]"),
            shape: Shape::Scalar,
            get: |p, _| Some(p.options.dt_max_s),
            set: |p, _, v| p.options.dt_max_s = v,
        }
        WrinkleStress {
            name: "options.wrinkle_stress_pa", key: "options.wrinkle_stress_pa",
            flag: "wrinkle-stress", group: "Limits", symbol: "S_w", unit: "Pa",
            doc: "In-plane nominal stress below which WRINKLING is set (0: a membrane wrinkles once a principal stress is compressive, docs/model.md §7.4).",
            default: [0.0], range: Range::FINITE, shape: Shape::Scalar,
            get: |p, _| Some(p.options.wrinkle_stress_pa),
            set: |p, _, v| p.options.wrinkle_stress_pa = v,
        }
        BreakdownStrength {
            name: "options.breakdown.strength_v_per_m", key: "options.breakdown_strength_v_per_m",
            flag: "breakdown-strength", group: "Limits", symbol: "E_B0", unit: "V/m",
            doc: "Breakdown strength at h = 1 mm and λ = 1 (the constant law's E_B); Huang et al., APL 101 (2012) 122905: 51 MV/m (docs/model.md §13).",
            default: [51.0e6], range: Range::POSITIVE, shape: Shape::Scalar,
            get: |p, _| Some(p.options.breakdown.strength_v_per_m),
            set: |p, _, v| p.options.breakdown.strength_v_per_m = v,
        }
        BreakdownThicknessExponent {
            name: "options.breakdown.thickness_exponent",
            key: "options.breakdown_thickness_exponent", flag: "breakdown-m", group: "Limits",
            symbol: "m", unit: "–",
            doc: "Exponent of h/(1 mm) in the thickness-stretch breakdown law (Huang et al.: −0.25).",
            default: [-0.25], range: Range::closed(-2.0, 2.0, "in [-2, 2]"), shape: Shape::Scalar,
            get: |p, _| Some(p.options.breakdown.thickness_exponent),
            set: |p, _, v| p.options.breakdown.thickness_exponent = v,
        }
        BreakdownStretchExponent {
            name: "options.breakdown.stretch_exponent", key: "options.breakdown_stretch_exponent",
            flag: "breakdown-n", group: "Limits", symbol: "n", unit: "–",
            doc: "Exponent of λ in the thickness-stretch breakdown law (Huang et al.: 0.63).",
            default: [0.63], range: Range::closed(-2.0, 2.0, "in [-2, 2]"), shape: Shape::Scalar,
            get: |p, _| Some(p.options.breakdown.stretch_exponent),
            set: |p, _, v| p.options.breakdown.stretch_exponent = v,
        }
        RuptureStretch {
            name: "options.rupture_stretch", key: "options.rupture_stretch",
            flag: "rupture-stretch", group: "Limits", symbol: "λ_R", unit: "–",
            doc: "In-plane stretch at which the film ruptures (RUPTURE); 6 is an assumption, not from the paper (docs/model.md §13).",
            default: [6.0],
            range: Range { lo: Bound::Exclusive(1.0), hi: Bound::Inclusive(1.0e3), expected: "in (1, 1000]" },
            shape: Shape::Scalar,
            get: |p, _| Some(p.options.rupture_stretch),
            set: |p, _, v| p.options.rupture_stretch = v,
        }
        LeakageScale {
            name: "options.leakage.scale_v_per_m", key: "circuit.leakage_scale_v_per_m",
            flag: "leakage-scale", group: "Circuit", symbol: "E_L", unit: "V/m",
            doc: "Field that divides the field-activated Ri by e; Foo et al., JAP 111 (2012) 094107: 40 MV/m (docs/model.md §13).",
            default: [40.0e6], range: Range::POSITIVE, shape: Shape::Scalar,
            get: |p, _| Some(p.options.leakage.scale_v_per_m),
            set: |p, _, v| p.options.leakage.scale_v_per_m = v,
        }
    }
    choices {
        Model: PaperModel {
            name: "model", key: "model", flag: "model", group: "Model",
            doc: "The paper's base model: material branches and permittivity (section 5).",
            default: "vc",
            get: |_| None,
            set: |_, _| return Err(AccessError::NotAField),
        }
        Loading: Loading {
            name: "loading", key: "loading", flag: "loading", group: "Model",
            doc: "Loading mode: λ1 = λ2 = λ, or λ1 = λ with λ2 = λ3 = λ^(−1/2) (docs/model.md §2).",
            default: "equibiaxial",
            get: |p| Some(p.loading),
            set: |p, v| p.loading = v,
        }
        PermittivityLaw: PermittivityLaw {
            name: "permittivity.law", key: "permittivity.preset", flag: "permittivity",
            group: "Model",
            doc: "Named permittivity law: constant ε_r, or the electrostrictive fit at 1e-3 Hz or 200 kHz (docs/model.md §3).",
            default: "constant",
            get: |p| PermittivityLaw::of(&p.permittivity),
            set: |p, v| p.permittivity = v.permittivity(),
        }
        StressForm: StressForm {
            name: "options.stress_form", key: "options.stress_form", flag: "stress-form",
            group: "Model",
            doc: "Electrical stress when ε depends on λ: the paper's substituted form, or the energy-consistent one (docs/model.md §5).",
            default: "substituted",
            get: |p| Some(p.options.stress_form),
            set: |p, v| p.options.stress_form = v,
        }
        BreakdownLaw: BreakdownLaw {
            name: "options.breakdown.law", key: "options.breakdown", flag: "breakdown",
            group: "Limits",
            doc: "Breakdown law: thickness-stretch E_B = E_B0 (h/1 mm)^m λ^n (Huang et al. 2012), or constant E_B0 (docs/model.md §13).",
            default: "thickness-stretch",
            get: |p| Some(p.options.breakdown.law),
            set: |p, v| p.options.breakdown.law = v,
        }
        LeakageLaw: LeakageLaw {
            name: "options.leakage.law", key: "circuit.leakage", flag: "leakage", group: "Circuit",
            doc: "Leakage law: ohmic Ri, or field-activated Ri exp(−max(0, |E| − E_high)/E_L) (Foo et al. 2012; docs/model.md §13).",
            default: "ohmic",
            get: |p| Some(p.options.leakage.law),
            set: |p, v| p.options.leakage.law = v,
        }
        DiodeLaw: DiodeLaw {
            name: "circuit.diode.law", key: "circuit.diode", flag: "diode", group: "Circuit",
            doc: "Diode law: shockley i = Is(e^(φD/nvT) − 1), or no-reverse without the −1 (docs/model.md §4).",
            default: "shockley",
            get: |p| Some(p.circuit.diode.law),
            set: |p, v| p.circuit.diode.law = v,
        }
    }
    initial {
        InitialStretch = "initial.stretch": "Initial stretch λ(0).",
        InitialViscousStretch = "initial.viscous_stretch[]": "Initial viscous stretch of each branch.",
        InitialCharge = "initial.charge_c": "Initial charge Q(0), C.",
        InitialBattery = "initial.battery_v": "Initial battery voltage φo(0), V.",
        ControlFieldMargin = "control.field_margin": "Controller: largest accepted predicted peak E/E_B.",
        ControlVoltageMin = "control.voltage_min_v": "Controller: lowest priming voltage, V.",
        ControlVoltageMax = "control.voltage_max_v": "Controller: highest priming voltage, V.",
        ControlRamp = "control.ramp_v_per_cycle": "Controller: largest voltage change per cycle, V.",
        ControlInitial = "control.initial_v": "Controller: priming voltage before the first decision, V.",
        ControlCandidates = "control.candidates": "Controller: candidate voltages per decision.",
        ControlStep = "control.step_s": "Controller: the control loop's step, s.",
        ControlStrokeScale = "control.stroke_scale": "Controller: factor on the predicted stroke.",
        ControlEnvelopeCycles = "control.envelope_cycles": "Controller: cycles whose largest stroke it plans for.",
        ControlMinCycleSteps = "control.min_cycle_steps": "Controller: fewest steps of a trusted cycle.",
        ControlMemory = "control.memory": "Controller: samples of its stretch memory.",
        ControlDrainLoad = "control.drain_load_ohm": "Controller: the load the guard after the peak switches to, Ω.",
        ControlDrainFraction = "control.drain_fraction": "Controller: share of the mechanical stress at which the guard drains.",
        ControlSlew = "control.slew_v_per_s": "Controller: fastest change of the applied voltage, V/s.",
    }
}
