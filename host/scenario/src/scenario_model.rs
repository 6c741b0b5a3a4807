//! The model of a scenario: the base model's parameters with every setting of the model's
//! registry applied, then checked by the core, a failure reported at the setting it came from.

use crate::composed::{branches, permittivity};
use crate::registry::Setting;
use crate::settings::{Origin, Settings, Value};
#[allow(unused_imports)] // for the docs' links
use deg_core::Params;
use deg_core::{PaperModel, ParamError, ParamField};
use deg_sim::error::HostError;
use deg_sim::model::ModelSpec;

/// The settings the host combines by its own rules rather than one field each: the base
/// model (it picks the constructor), the branch lists (their lengths set the branch count) and
/// the permittivity law with its coefficients (which exclude each other).
const COMPOSED: [ParamField; 7] = [
    ParamField::Model,
    ParamField::BranchBeta,
    ParamField::BranchGammaDot,
    ParamField::PermittivityLaw,
    ParamField::PermittivityRelative,
    ParamField::PermittivityA,
    ParamField::PermittivityAlpha,
];

/// The model: the base model's, with every other setting of the model's registry applied to
/// its field ([`Params::set_real`], [`Params::set_choice`]), then checked by the core.
pub(crate) fn model_spec(s: &Settings, model: PaperModel) -> Result<ModelSpec, HostError> {
    let mut spec = ModelSpec::paper(model);
    let mut bare = spec.bare();
    for (setting, v) in s.iter() {
        let Setting::Model(field) = setting else {
            continue;
        };
        if COMPOSED.contains(&field) {
            continue;
        }
        let applied = match &v.value {
            Value::Real(x) => bare.set_real(field, 0, *x),
            Value::List(list) => list
                .iter()
                .enumerate()
                .try_for_each(|(i, x)| bare.set_real(field, i, *x)),
            Value::Choice(name) => bare.set_choice(field, name),
            Value::Count(n) => bare.set_real(field, 0, f64::from(*n)),
        };
        applied.map_err(|e| v.origin.error(format!("{}: {e}", setting.key())))?;
    }
    spec.set_bare(&bare);
    spec.branches = branches(s, &spec.branches)?;
    spec.permittivity = permittivity(s, spec.permittivity)?;
    validate_with_core(&spec, s)?;
    Ok(spec)
}

/// Runs the core's own parameter checks and reports a failure at the setting it came from.
fn validate_with_core(spec: &ModelSpec, s: &Settings) -> Result<(), HostError> {
    spec.bare().validate().map_err(|e| at_setting(e, s))?;
    for b in &spec.branches {
        deg_core::Material::<f64, 1> {
            shear_modulus_pa: spec.shear_modulus_pa,
            branches: [*b],
        }
        .validate()
        .map_err(|e| at_setting(e, s))?;
    }
    Ok(())
}

/// Where the setting behind `field` was given: its own slot, else the choice its value came
/// from (the permittivity law, the base model), else the built-in default.
fn setting_origin(field: ParamField, s: &Settings) -> Origin {
    use ParamField as F;
    let given = |f: ParamField| s.origin(f).cloned();
    let model = || given(F::Model);
    let law = || given(F::PermittivityLaw).or_else(model);
    let origin = match field {
        F::BranchBeta | F::BranchGammaDot => given(field).or_else(model),
        F::PermittivityRelative | F::PermittivityA | F::PermittivityAlpha => {
            given(field).or_else(law)
        }
        F::PermittivityLaw => law(),
        // Every other field is its own setting; the initial state is never given (the host
        // starts from the relaxed state), so it reports at the default.
        _ => given(field),
    };
    origin.unwrap_or(Origin::Default)
}

fn at_setting(e: ParamError, s: &Settings) -> HostError {
    setting_origin(e.field, s).error(format!(
        "{} = {}: expected {}",
        e.name(),
        deg_sim::number::number(e.value),
        e.expected
    ))
}
