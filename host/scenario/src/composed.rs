//! The settings the host combines by its own rules rather than one registry field each: the
//! Maxwell branches (two lists whose lengths set the branch count) and the permittivity (a
//! named law, a constant ε_r or electrostrictive coefficients, which exclude each other).

use crate::settings::{Origin, Settings, Sourced};
use deg_core::{Branch, ParamField, Permittivity, PermittivityLaw};
use deg_sim::error::HostError;

/// The Maxwell branches: the model's, with β and Γ̇ replaced by the given lists. A list of
/// one value is repeated for every branch of the other list; an empty list alone removes
/// every branch.
pub(crate) fn branches(s: &Settings, base: &[Branch<f64>]) -> Result<Vec<Branch<f64>>, HostError> {
    let s_beta = s.list(ParamField::BranchBeta);
    let s_gamma = s.list(ParamField::BranchGammaDot);
    let base_beta: Vec<f64> = base.iter().map(|b| b.beta).collect();
    let base_gamma: Vec<f64> = base.iter().map(|b| b.gamma_dot_per_pa_s).collect();
    let beta = s_beta.as_ref().map_or(&base_beta, |v| &v.value);
    let gamma = s_gamma.as_ref().map_or(&base_gamma, |v| &v.value);
    // An explicitly empty list removes every branch (the other list, if not given, is the
    // model's and does not count).
    let explicit_empty =
        |slot: &Option<Sourced<Vec<f64>>>| slot.as_ref().is_some_and(|v| v.value.is_empty());
    let given = |slot: &Option<Sourced<Vec<f64>>>| slot.is_some();
    if (explicit_empty(&s_beta) && !given(&s_gamma))
        || (explicit_empty(&s_gamma) && !given(&s_beta))
    {
        return Ok(vec![]);
    }
    if beta.is_empty() != gamma.is_empty() {
        let origin = s_beta
            .as_ref()
            .or(s_gamma.as_ref())
            .map(|v| v.origin.clone())
            .unwrap_or(Origin::Default);
        return Err(origin.error(
            "give both β (--beta) and Γ̇ (--gamma-dot): the base model (HYP) has no branch to take the other from",
        ));
    }
    let longest = [&s_beta, &s_gamma]
        .into_iter()
        .flatten()
        .max_by_key(|v| v.value.len());
    if let Some(list) = longest {
        if list.value.len() > deg_sim::core_run::MAX_BRANCHES {
            return Err(list.origin.error(format!(
                "{} values: the core is compiled for 0 … {} Maxwell branches (one β and one Γ̇ \
                 per branch)",
                list.value.len(),
                deg_sim::core_run::MAX_BRANCHES
            )));
        }
    }
    let n = branch_count(beta.len(), gamma.len(), &s_beta, &s_gamma)?;
    let at = |v: &[f64], i: usize| if v.len() == 1 { v[0] } else { v[i] };
    Ok((0..n)
        .map(|i| Branch {
            beta: at(beta, i),
            gamma_dot_per_pa_s: at(gamma, i),
        })
        .collect())
}

/// The number of branches from the lengths of the β and Γ̇ lists: equal lengths, or a list of
/// one value repeated for every branch of the other.
fn branch_count(
    beta: usize,
    gamma: usize,
    s_beta: &Option<Sourced<Vec<f64>>>,
    s_gamma: &Option<Sourced<Vec<f64>>>,
) -> Result<usize, HostError> {
    match (beta, gamma) {
        (a, b) if a == b => Ok(a),
        (a, 1) => Ok(a),
        (1, b) => Ok(b),
        (a, b) => {
            let origin = [s_beta, s_gamma]
                .into_iter()
                .flatten()
                .map(|v| &v.origin)
                .max_by_key(|o| o.rank())
                .cloned()
                .unwrap_or(Origin::Default);
            Err(origin.error(format!(
                "{a} values of β but {b} of Γ̇: give one Γ̇ per branch (or one for all)"
            )))
        }
    }
}

/// The permittivity: the model's, a named law, a constant ε_r, or electrostrictive
/// coefficients (which start from the quasi-static fit when the base law is constant).
pub(crate) fn permittivity(
    s: &Settings,
    base: Permittivity<f64>,
) -> Result<Permittivity<f64>, HostError> {
    let law = s.choice::<PermittivityLaw>(ParamField::PermittivityLaw);
    let eps_r = s.real(ParamField::PermittivityRelative);
    let eps_a = s.real(ParamField::PermittivityA);
    let eps_alpha = s.list(ParamField::PermittivityAlpha);
    let mut p = match &law {
        Some(c) => c.value.permittivity(),
        None => base,
    };
    let electro = eps_a.is_some() || eps_alpha.is_some();
    match (&eps_r, electro) {
        (Some(r), true) => {
            return Err(r.origin.error(
                "a constant ε_r (--eps-r) and electrostrictive coefficients (--eps-a/--eps-alpha) exclude each other",
            ))
        }
        (Some(r), false) => {
            if let Some(c) = &law {
                if c.value != PermittivityLaw::Constant && c.origin.rank() >= r.origin.rank() {
                    return Err(r.origin.error(
                        "ε_r (--eps-r) sets a constant permittivity, but the permittivity law chosen is electrostrictive",
                    ));
                }
            }
            p = Permittivity::Constant { relative: r.value };
        }
        (None, true) => p = electrostrictive(p, law.is_some(), &eps_a, &eps_alpha)?,
        (None, false) => {}
    }
    Ok(p)
}

/// Electrostrictive coefficients given over the permittivity `p`: they replace the a and α of
/// `p`, or of the quasi-static fit when `p` is constant and no law was chosen (a chosen
/// constant law refuses them).
fn electrostrictive(
    p: Permittivity<f64>,
    law_chosen: bool,
    eps_a: &Option<Sourced<f64>>,
    eps_alpha: &Option<Sourced<Vec<f64>>>,
) -> Result<Permittivity<f64>, HostError> {
    let (mut a, mut alpha) = match p {
        Permittivity::Electrostrictive { a, alpha } => (a, alpha),
        Permittivity::Constant { .. } => {
            if law_chosen {
                let o = match (eps_a, eps_alpha) {
                    (Some(v), _) => v.origin.clone(),
                    (None, Some(v)) => v.origin.clone(),
                    (None, None) => Origin::Default,
                };
                return Err(o.error(
                    "electrostrictive coefficients given, but the permittivity law chosen is constant",
                ));
            }
            match Permittivity::paper_quasi_static() {
                Permittivity::Electrostrictive { a, alpha } => (a, alpha),
                Permittivity::Constant { .. } => unreachable!("the fit is electrostrictive"),
            }
        }
    };
    if let Some(v) = eps_a {
        a = v.value;
    }
    if let Some(v) = eps_alpha {
        alpha = v.value.as_slice().try_into().map_err(|_| {
            v.origin.error(format!(
                "{} values given: expected the 4 coefficients α0, α1, α2, α3",
                v.value.len()
            ))
        })?;
    }
    Ok(Permittivity::Electrostrictive { a, alpha })
}
