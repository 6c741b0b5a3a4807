//! Λmax, the largest stretch amplitude without wrinkling (the paper's Table 4,
//! docs/model.md §7): the largest Λ for which the in-plane nominal stress stays ≥ 0 over a
//! stabilised cycle of λ(t) = λo − Λ cos(2π f t).
//!
//! # Method
//! - **The measure** g(Λ) = min over one stabilised cycle of min(S1, S2), Pa: the total stress
//!   of eq. (44)/(48) with its electrical term (docs/model.md §5), or, with
//!   [`StressMeasure::Mechanical`], its purely mechanical part μ(λ − λ⁻⁵) + Σ βμ(λ/λv² −
//!   λv⁴/λ⁵) (equibiaxial; uniaxial μ(λ − λ⁻²) + Σ βμ(λ/λv² − λv/λ²)).
//! - **Stabilised**: the drive runs for a warm-up of W = 12 τ (rounded up to whole periods),
//!   τ = 2/(βμΓ̇) the small-strain relaxation time of the slowest branch (docs/model.md §5;
//!   45.0 s for VHB-4910, so W ≈ 540 s; 200 s for a model without branches). The cycle sampled
//!   is [W − T/2, W + T/2], centred on a minimum of λ. The viscous state approaches its
//!   periodic orbit geometrically; the same run also samples the cycles 5τ and 10τ earlier:
//!   the change of g over the last 5τ ([`Probe::drift_pa`]) and Aitken's estimate of what is
//!   left after W ([`Probe::residual_pa`]) are reported, also in units of Λ. On the paper's VC
//!   case the drift decays with τ_eff ≈ 40 s, so after 12 τ the residual is ~1e-7 in Λ.
//! - **Sampling**: every step of the grid (dt = T/steps-per-cycle, default T/1000) over the
//!   cycle; the minimum is refined by the parabola through the smallest sample and its two
//!   neighbours.
//! - **Bracketing**: Brent's method (inverse quadratic interpolation safeguarded by
//!   bisection) on g(Λ) over [Λ_lo, Λ_hi] with g(Λ_lo) ≥ 0 > g(Λ_hi), default
//!   [min(0.05, (λo − 1)/10), λo − 1 − 10⁻³] (at λmin = λo − Λ → 1 the equilibrium stress
//!   vanishes and the relaxing branch pulls the film into compression). It stops when the
//!   bracket is narrower than the tolerance (default 10⁻⁴ in Λ); Λmax is the linear
//!   interpolation of g's zero inside the final bracket.

mod brent;
mod evolution;
mod probe;

pub use brent::{brent, Bound};
pub use evolution::{printed_rate, reintegrate, EvolutionLaw};
pub use probe::{probe, relaxation_time_s, warmup_s};

use deg_scenario::scenario::Scenario;
use deg_sim::error::{HostError, SearchError};
use serde::Serialize;

deg_sim::choice! {
    /// Which stress must stay ≥ 0.
    #[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
    #[serde(rename_all = "kebab-case")]
    pub enum StressMeasure {
        /// The total nominal stress, electrical term included (docs/model.md §7, the default).
        Total = "total",
        /// The mechanical part only (equilibrium + branches), for comparison.
        Mechanical = "mechanical",
    }
}

deg_sim::choice! {
    /// The viscous stretch at t = 0.
    #[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
    #[serde(rename_all = "kebab-case")]
    pub enum ViscousStart {
        /// λv(0) = λmin = λ(0): the prestretch fully relaxed (docs/model.md §7, the paper's).
        Relaxed = "relaxed",
        /// λv(0) = λo, the mean stretch: an alternative reading of Table 4 (λv
        /// re-integrated on top of the run, exact for the same reason as the printed law).
        Mean = "mean",
    }
}

deg_sim::choice! {
    /// Over which part of the run the stress must stay ≥ 0.
    #[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
    #[serde(rename_all = "kebab-case")]
    pub enum Sampling {
        /// The stabilised cycle centred on t = warm-up (docs/model.md §7, the default).
        Cycle = "cycle",
        /// Every step from t = 0 to the end of that cycle (the transient included).
        History = "history",
    }
}

/// How Λmax is searched.
#[derive(Clone, Debug, PartialEq)]
pub struct Config {
    /// Warm-up before the sampled cycle, s (`None`: 12 τ, see the module doc).
    pub warmup_s: Option<f64>,
    /// Width of the final bracket in Λ (default 1e-4).
    pub tol: f64,
    /// The stress that must stay ≥ 0.
    pub measure: StressMeasure,
    /// Initial bracket (`None`: the default of the module doc).
    pub bracket: Option<(f64, f64)>,
    /// Most evaluations of g.
    pub max_evaluations: usize,
    /// The evolution law the stress is evaluated with.
    pub law: EvolutionLaw,
    /// λv(0).
    pub start: ViscousStart,
    /// The stabilised cycle or the whole history.
    pub sampling: Sampling,
}

impl Default for Config {
    fn default() -> Self {
        Config {
            warmup_s: None,
            tol: 1e-4,
            measure: StressMeasure::Total,
            bracket: None,
            max_evaluations: 60,
            law: EvolutionLaw::Derived,
            start: ViscousStart::Relaxed,
            sampling: Sampling::Cycle,
        }
    }
}

/// g(Λ) at one amplitude.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Probe {
    /// Λ.
    pub amplitude: f64,
    /// min(S1, S2) over the sampled cycle, Pa.
    pub min_stress_pa: f64,
    /// When it occurred, s.
    pub min_time_s: f64,
    /// g over the cycle 5τ before, minus g: the drift still under way (Pa); 0 if the warm-up
    /// is shorter than 5τ or the model has no branches.
    pub drift_pa: f64,
    /// The estimated change of g still to come after the warm-up, Pa (Aitken's estimate from
    /// the cycles 10τ and 5τ before, bounded by `drift_pa` when the drift is not clearly
    /// decaying).
    pub residual_pa: f64,
}

/// The result of a search.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct LambdaMax {
    /// Λmax: the zero of g interpolated inside the final bracket.
    pub lambda_max: f64,
    /// Final bracket [lo, hi], g(lo) ≥ 0 > g(hi).
    pub bracket: (f64, f64),
    /// The tolerance asked for (bracket width), in Λ.
    pub tol: f64,
    /// Warm-up used, s.
    pub warmup_s: f64,
    /// Relaxation time τ = 2/(βμΓ̇) of the slowest branch with a finite one, s (0 without).
    pub tau_s: f64,
    /// The stress measure.
    pub measure: StressMeasure,
    /// The drift of g over the last 5τ at the bracket's lower end expressed in Λ:
    /// drift / |dg/dΛ| (the slope of the final bracket's secant).
    pub drift_lambda: f64,
    /// The estimated change of Λmax still to come after the warm-up (Aitken), in Λ.
    pub residual_lambda: f64,
    /// Every evaluation, in order.
    pub evaluations: Vec<Probe>,
}

/// The default warm-up in relaxation times τ. Measured on the paper's VC case (λo = 3, 1 Hz):
/// the drift of g decays with τ_eff ≈ 40 s, and Λmax after 10, 12, 15 and 20 τ agrees to 1e-5.
pub const WARMUP_TAUS: f64 = 12.0;

/// The default initial bracket for mean stretch λo (> 1).
pub fn default_bracket(lambda_o: f64) -> (f64, f64) {
    ((0.1 * (lambda_o - 1.0)).min(0.05), lambda_o - 1.0 - 1e-3)
}

/// Searches Λmax for the scenario (its amplitude is ignored).
pub fn lambda_max(scenario: &Scenario, cfg: &Config) -> Result<LambdaMax, HostError> {
    let (a, b) = checked_bracket(scenario, cfg)?;
    let mut evaluations = Vec::new();
    let mut g = |x: f64| -> Result<f64, HostError> {
        if evaluations.len() >= cfg.max_evaluations {
            return Err(SearchError::NoConvergence {
                evaluations: cfg.max_evaluations,
            }
            .into());
        }
        let p = probe(scenario, x, cfg)?;
        evaluations.push(p);
        Ok(p.min_stress_pa)
    };
    let (fa, fb) = (g(a)?, g(b)?);
    if fa < 0.0 {
        return Err(SearchError::BelowBracket {
            lower: a,
            stress_pa: fa,
        }
        .into());
    }
    if fb >= 0.0 {
        return Err(SearchError::AboveBracket {
            upper: b,
            stress_pa: fb,
        }
        .into());
    }
    let ((lo, glo), (hi, ghi)) = brent(&mut g, (a, fa), (b, fb), cfg.tol)?;
    let lambda_max = lo + glo * (hi - lo) / (glo - ghi);
    let slope = (glo - ghi) / (hi - lo);
    let at_lo = evaluations.iter().find(|p| p.amplitude == lo);
    let drift = at_lo.map_or(0.0, |p| p.drift_pa);
    let residual = at_lo.map_or(0.0, |p| p.residual_pa);
    Ok(LambdaMax {
        lambda_max,
        bracket: (lo, hi),
        tol: cfg.tol,
        warmup_s: warmup_s(scenario, cfg),
        tau_s: relaxation_time_s(scenario),
        measure: cfg.measure,
        drift_lambda: drift / slope,
        residual_lambda: residual / slope,
        evaluations,
    })
}

/// The initial bracket of the search, the configured one or the default, after checking
/// that λo > 1, the tolerance is positive and 0 < lo < hi < λo.
fn checked_bracket(scenario: &Scenario, cfg: &Config) -> Result<(f64, f64), HostError> {
    let lambda_o = scenario.drive.mean;
    if lambda_o.is_nan() || lambda_o <= 1.0 + 2e-3 {
        return Err(HostError::Usage(format!(
            "--lambda-o {lambda_o}: Λmax needs a mean stretch λo > 1 (at λmin <= 1 the film is slack)"
        )));
    }
    if !(cfg.tol > 0.0 && cfg.tol.is_finite()) {
        return Err(HostError::Usage(format!(
            "--tol {}: expected a tolerance > 0",
            cfg.tol
        )));
    }
    let (a, b) = cfg.bracket.unwrap_or_else(|| default_bracket(lambda_o));
    if !(0.0 < a && a < b && b < lambda_o) {
        return Err(HostError::Usage(format!(
            "bracket [{a}, {b}]: expected 0 < lo < hi < λo = {lambda_o}"
        )));
    }
    Ok((a, b))
}
