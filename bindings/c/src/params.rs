//! `deg_params_t` to and from the core's `Params`: the paper's models, and the checks of the
//! fields the core cannot see (the enumerations and the branch count).

use crate::types::*;
use deg_core::{
    Branch, Circuit, Diode, DiodeLaw, Geometry, InitialState, Loading, Material, Options,
    ParamError, ParamField, Params, Permittivity, Real, StressForm,
};

/// The paper's λmin = λo − Λ = 3 − 0.5, where its runs start relaxed.
const PAPER_INITIAL_STRETCH: f64 = 2.5;

/// The C parameters of a core model (f64, as the paper's constants are written).
pub(crate) fn from_core<const N: usize>(p: &Params<f64, N>) -> DegParams {
    let (permittivity, relative, a, alpha) = match p.permittivity {
        Permittivity::Constant { relative } => (DEG_PERMITTIVITY_CONSTANT, relative, 0.0, [0.0; 4]),
        Permittivity::Electrostrictive { a, alpha } => {
            (DEG_PERMITTIVITY_ELECTROSTRICTIVE, 0.0, a, alpha)
        }
    };
    let mut beta = [0.0; DEG_MAX_BRANCHES];
    let mut gamma = [0.0; DEG_MAX_BRANCHES];
    for ((b, g), branch) in beta
        .iter_mut()
        .zip(gamma.iter_mut())
        .zip(p.material.branches.iter())
    {
        *b = branch.beta;
        *g = branch.gamma_dot_per_pa_s;
    }
    let c = &p.circuit;
    let o = &p.options;
    DegParams {
        side_m: p.geometry.side_m,
        thickness_m: p.geometry.thickness_m,
        shear_modulus_pa: p.material.shear_modulus_pa,
        branch_count: N as u32,
        beta,
        gamma_dot_per_pa_s: gamma,
        permittivity,
        relative_permittivity: relative,
        permittivity_a: a,
        permittivity_alpha: alpha,
        loading: match p.loading {
            Loading::Equibiaxial => DEG_LOADING_EQUIBIAXIAL,
            Loading::Uniaxial => DEG_LOADING_UNIAXIAL,
        },
        rs_ohm: c.rs_ohm,
        ri_ohm: c.ri_ohm,
        rext_ohm: c.rext_ohm,
        diode_saturation_current_a: c.diode.saturation_current_a,
        diode_ideality: c.diode.ideality,
        diode_thermal_voltage_v: c.diode.thermal_voltage_v,
        diode_law: match c.diode.law {
            DiodeLaw::Shockley => DEG_DIODE_SHOCKLEY,
            DiodeLaw::NoReverse => DEG_DIODE_NO_REVERSE,
        },
        stress_form: match o.stress_form {
            StressForm::Substituted => DEG_STRESS_SUBSTITUTED,
            StressForm::Consistent => DEG_STRESS_CONSISTENT,
        },
        field_threshold_v_per_m: o.field_threshold_v_per_m,
        cycle_hysteresis: o.cycle_hysteresis,
        stretch_min: o.stretch_min,
        stretch_max: o.stretch_max,
        battery_max_v: o.battery_max_v,
        dt_max_s: o.dt_max_s,
        initial_stretch: PAPER_INITIAL_STRETCH,
    }
}

/// The paper's model `model`, or `None` for an unknown code.
pub(crate) fn paper(model: DegModel) -> Option<DegParams> {
    match model {
        DEG_MODEL_HYP => Some(from_core(&Params::<f64, 0>::paper_hyp())),
        DEG_MODEL_VC => Some(from_core(&Params::<f64, 1>::paper_vc())),
        DEG_MODEL_VE => Some(from_core(&Params::<f64, 1>::paper_ve())),
        _ => None,
    }
}

/// An enumeration field whose value is none of its codes.
fn bad_code(field: ParamField, value: u32, expected: &'static str) -> ParamError {
    ParamError::new(field, None, value as f64, expected)
}

/// The core's permittivity law from its C code and constants.
fn permittivity_from_c<T: Real>(p: &DegParams) -> Result<Permittivity<T>, ParamError> {
    let t = T::from_f64;
    match p.permittivity {
        DEG_PERMITTIVITY_CONSTANT => Ok(Permittivity::Constant {
            relative: t(p.relative_permittivity),
        }),
        DEG_PERMITTIVITY_ELECTROSTRICTIVE => Ok(Permittivity::Electrostrictive {
            a: t(p.permittivity_a),
            alpha: p.permittivity_alpha.map(t),
        }),
        v => Err(bad_code(
            ParamField::PermittivityLaw,
            v,
            "0 (constant) or 1 (electrostrictive)",
        )),
    }
}

/// The core's loading from its C code.
fn loading_from_c(code: DegLoading) -> Result<Loading, ParamError> {
    match code {
        DEG_LOADING_EQUIBIAXIAL => Ok(Loading::Equibiaxial),
        DEG_LOADING_UNIAXIAL => Ok(Loading::Uniaxial),
        v => Err(bad_code(
            ParamField::Loading,
            v,
            "0 (equibiaxial) or 1 (uniaxial)",
        )),
    }
}

/// The core's diode law from its C code.
fn diode_law_from_c(code: DegDiodeLaw) -> Result<DiodeLaw, ParamError> {
    match code {
        DEG_DIODE_SHOCKLEY => Ok(DiodeLaw::Shockley),
        DEG_DIODE_NO_REVERSE => Ok(DiodeLaw::NoReverse),
        v => Err(bad_code(
            ParamField::DiodeLaw,
            v,
            "0 (shockley) or 1 (no-reverse)",
        )),
    }
}

/// The core's stress form from its C code.
fn stress_form_from_c(code: DegStressForm) -> Result<StressForm, ParamError> {
    match code {
        DEG_STRESS_SUBSTITUTED => Ok(StressForm::Substituted),
        DEG_STRESS_CONSISTENT => Ok(StressForm::Consistent),
        v => Err(bad_code(
            ParamField::StressForm,
            v,
            "0 (substituted) or 1 (consistent)",
        )),
    }
}

/// The first `N` viscous branches of the C arrays.
fn branches_from_c<T: Real, const N: usize>(p: &DegParams) -> [Branch<T>; N] {
    let t = T::from_f64;
    let mut branches = [Branch {
        beta: T::ZERO,
        gamma_dot_per_pa_s: T::ZERO,
    }; N];
    for ((b, beta), gamma) in branches
        .iter_mut()
        .zip(p.beta.iter())
        .zip(p.gamma_dot_per_pa_s.iter())
    {
        b.beta = t(*beta);
        b.gamma_dot_per_pa_s = t(*gamma);
    }
    branches
}

/// The core's circuit from the C resistances and diode constants.
fn circuit_from_c<T: Real>(p: &DegParams, law: DiodeLaw) -> Circuit<T> {
    let t = T::from_f64;
    Circuit {
        rs_ohm: t(p.rs_ohm),
        ri_ohm: t(p.ri_ohm),
        rext_ohm: t(p.rext_ohm),
        diode: Diode {
            saturation_current_a: t(p.diode_saturation_current_a),
            ideality: t(p.diode_ideality),
            thermal_voltage_v: t(p.diode_thermal_voltage_v),
            law,
        },
    }
}

/// The core's options from the C limits.
fn options_from_c<T: Real>(p: &DegParams, stress_form: StressForm) -> Options<T> {
    let t = T::from_f64;
    // A limit the C struct does not carry (yet) takes the core's default, so that a row
    // added to the registry does not need this ABI to change at the same time.
    #[allow(clippy::needless_update)]
    Options {
        stress_form,
        field_threshold_v_per_m: t(p.field_threshold_v_per_m),
        cycle_hysteresis: t(p.cycle_hysteresis),
        stretch_min: t(p.stretch_min),
        stretch_max: t(p.stretch_max),
        battery_max_v: t(p.battery_max_v),
        dt_max_s: t(p.dt_max_s),
        // The limits this struct does not carry (the wrinkle stress, the failure limits,
        // the leakage law) take the core's defaults.
        ..Options::default()
    }
}

/// The core's parameters and initial state for `N` branches (`p.branch_count` must be `N`);
/// the enumeration codes checked here, every number by the core's constructor. Values are
/// rounded with `Real::from_f64`, as the core's own presets are, so that
/// `deg_params_default` gives the same bits as `Params::<f32, _>::paper_ve()`.
pub(crate) fn to_core<T: Real, const N: usize>(
    p: &DegParams,
) -> Result<(Params<T, N>, InitialState<T, N>), ParamError> {
    let t = T::from_f64;
    let permittivity = permittivity_from_c(p)?;
    let loading = loading_from_c(p.loading)?;
    let law = diode_law_from_c(p.diode_law)?;
    let stress_form = stress_form_from_c(p.stress_form)?;
    let params = Params {
        geometry: Geometry {
            side_m: t(p.side_m),
            thickness_m: t(p.thickness_m),
        },
        material: Material {
            shear_modulus_pa: t(p.shear_modulus_pa),
            branches: branches_from_c(p),
        },
        permittivity,
        loading,
        circuit: circuit_from_c(p, law),
        options: options_from_c(p, stress_form),
    };
    Ok((params, InitialState::relaxed(t(p.initial_stretch))))
}
