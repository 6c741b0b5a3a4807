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

use deg_core::Loading;
use deg_scenario::scenario::Scenario;
use deg_sim::error::{HostError, SearchError};
use deg_sim::model::ModelSpec;
use deg_sim::progress::Progress;
use deg_sim::record::Sample;
use deg_sim::signal::{CosineExcitation, Excitation};
use deg_sim::simulation::{self, Grid, Request};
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
    /// Which evolution law of λv the stress is evaluated with.
    #[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
    #[serde(rename_all = "kebab-case")]
    pub enum EvolutionLaw {
        /// The law derived from the tensor law eq. (27), as the core and the reference
        /// integrate it (docs/model.md §5; the default).
        Derived = "derived",
        /// The equibiaxial law as printed, eq. (45) (a misprint, docs/model.md §5), for
        /// the investigation of Table 4: λv is re-integrated from λv(0) = λmin with it (RK4,
        /// step dt) and the branch stress recomputed, while the circuit's state is the run's. This is
        /// exact because the circuit does not depend on λv (C and ε depend on λ only). Uniaxially the
        /// printed law is the derived one.
        Printed = "printed",
        /// The small-strain (linear) law λ̇v = (λ − λv)/τ, τ = 2/(βμΓ̇) the derived law's
        /// relaxation time (docs/model.md §5), re-integrated on top of the run like the printed law; an
        /// alternative reading of Table 4.
        Linear = "linear",
    }
}

impl EvolutionLaw {
    /// dλv/dt in 1/s of one branch at stretch λ = `stretch` and viscous stretch λv = `lv`,
    /// `rate` = βμΓ̇ in 1/s: the derived law of the core (`Loading::viscous_rate`), the printed
    /// one ([`printed_rate`], equibiaxial; uniaxially the derived one), or the linear
    /// (βμΓ̇/2)(λ − λv) = (λ − λv)/τ.
    pub fn rate(self, loading: Loading, rate: f64, stretch: f64, lv: f64) -> f64 {
        match (self, loading) {
            (EvolutionLaw::Printed, Loading::Equibiaxial) => printed_rate(rate, stretch, lv),
            (EvolutionLaw::Linear, _) => 0.5 * rate * (stretch - lv),
            _ => {
                loading
                    .viscous_rate(rate, &loading.kinematics(stretch), lv)
                    .0
            }
        }
    }

    /// `true` if the law is the one the run integrated (nothing to re-integrate).
    pub fn is_runs(self, loading: Loading) -> bool {
        match self {
            EvolutionLaw::Derived => true,
            EvolutionLaw::Printed => loading == Loading::Uniaxial,
            EvolutionLaw::Linear => false,
        }
    }
}

/// The printed equibiaxial evolution law eq. (45), dλv/dt in 1/s with `rate` =
/// βμΓ̇ in 1/s: 2 Γ̇βμ λv [λ²/(2λv²) − ⅓(λ²/λv² + λv²/(2λ²))] = (βμΓ̇/3) λv (λ²/λv² − λv²/λ²).
pub fn printed_rate(rate: f64, stretch: f64, lv: f64) -> f64 {
    let a = stretch * stretch / (lv * lv);
    2.0 * rate * lv * (0.5 * a - (a + 1.0 / (2.0 * a)) / 3.0)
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

/// τ = 2/(βμΓ̇) of the slowest branch, s (docs/model.md §5); 0 without branches.
pub fn relaxation_time_s(scenario: &Scenario) -> f64 {
    let mu = scenario.spec.shear_modulus_pa;
    scenario
        .spec
        .branches
        .iter()
        .map(|b| 2.0 / (b.beta * mu * b.gamma_dot_per_pa_s))
        // A branch with β = 0 carries no stress and one with Γ̇ = 0 never relaxes: neither
        // sets a warm-up, and τ = ∞ would reach the report.
        .filter(|tau| tau.is_finite())
        .fold(0.0, f64::max)
}

/// The warm-up: the configured one, or 12 τ (200 s without branches), in whole periods.
pub fn warmup_s(scenario: &Scenario, cfg: &Config) -> f64 {
    let period = scenario.period_s();
    let tau = relaxation_time_s(scenario);
    let w = cfg
        .warmup_s
        .unwrap_or(if tau > 0.0 { WARMUP_TAUS * tau } else { 200.0 });
    (w / period).ceil().max(1.0) * period
}

/// The mechanical part of S1: equilibrium + branches (docs/model.md §5), Pa.
fn mechanical_stress(scenario: &Scenario, s: &Sample) -> f64 {
    let spec = &scenario.spec;
    let loading: Loading = spec.loading;
    let k = loading.kinematics(s.stretch);
    let mu = spec.shear_modulus_pa;
    let branches: f64 = spec
        .branches
        .iter()
        .zip(&s.viscous_stretch)
        .map(|(b, &lv)| loading.branch_stress(b.beta * mu, &k, lv))
        .sum();
    loading.equilibrium_stress(mu, &k) + branches
}

/// The minimum of the measure over samples, refined by a parabola through the smallest
/// sample and its neighbours; (value, time).
fn sampled_minimum(values: &[(f64, f64)]) -> (f64, f64) {
    let Some((k, _)) = values
        .iter()
        .enumerate()
        .min_by(|a, b| a.1 .1.total_cmp(&b.1 .1))
    else {
        return (f64::NAN, f64::NAN);
    };
    let (t1, y1) = values[k];
    if k == 0 || k + 1 >= values.len() {
        return (y1, t1);
    }
    let (t0, y0) = values[k - 1];
    let (t2, y2) = values[k + 1];
    let h = t1 - t0;
    let denom = y0 - 2.0 * y1 + y2;
    if denom.is_nan() || denom <= 0.0 || (t2 - t1 - h).abs() > 1e-9 * h.abs() {
        return (y1, t1);
    }
    let shift = 0.5 * (y0 - y2) / denom; // in units of h, within [−1/2, 1/2]
    (y1 - 0.25 * (y0 - y2) * shift, t1 + shift * h)
}

/// The sampled cycle `last` and the cycles 5τ and 10τ before it (whole periods), for the
/// drift and its decay.
fn drift_grids(last: Grid, tau: f64, period: f64, dt: f64) -> Vec<Grid> {
    let back = ((5.0 * tau / period).round() * period / dt).round() as u64;
    let per_cycle = last.end - last.start;
    let mut grids = vec![last];
    for k in 1..=2u64 {
        if tau > 0.0 && back > 0 && last.start >= k * back {
            grids.push(Grid {
                start: last.start - k * back,
                end: last.start - k * back + per_cycle,
                every: 1,
            });
        }
    }
    grids
}

/// The sample grids of a probe: the cycle [W − T/2, W + T/2] (returned first, also alone)
/// and, by `cfg.sampling`, the cycles 5τ and 10τ before it or the whole run from t = 0.
fn probe_grids(scenario: &Scenario, cfg: &Config, w: f64) -> (Grid, Vec<Grid>) {
    let (period, dt) = (scenario.period_s(), scenario.dt_s);
    let tau = relaxation_time_s(scenario);
    let per_cycle = (period / dt).round().max(2.0) as u64;
    let centre = (w / dt).round() as u64;
    let start = centre.saturating_sub(per_cycle / 2);
    let last = Grid {
        start,
        end: start + per_cycle,
        every: 1,
    };
    let grids = match cfg.sampling {
        Sampling::Cycle => drift_grids(last, tau, period, dt),
        Sampling::History => vec![Grid {
            start: 0,
            end: last.end,
            every: 1,
        }],
    };
    (last, grids)
}

/// The drift of the minimum stress still to come after the warm-up W, Pa, from the drift
/// over the last 5τ (`drift_pa`) and the minima 5τ and 10τ before W (`earlier`).
fn remaining_drift(drift_pa: f64, earlier: &[f64]) -> f64 {
    // Aitken: with d1 = g(W − 10τ) − g(W − 5τ), d2 = g(W − 5τ) − g(W) and the ratio r = d2/d1
    // of a geometric approach, what is left after W is d2·r/(1 − r). Without the third cycle,
    // or if the drift is not decaying (r outside [0, 1/2]), the drift itself is the bound.
    match earlier.get(1) {
        Some(&m2) => {
            let d1 = m2 - earlier[0];
            let r = drift_pa / d1;
            if d1 != 0.0 && (0.0..=0.5).contains(&r) {
                drift_pa * r / (1.0 - r)
            } else {
                drift_pa
            }
        }
        None => drift_pa,
    }
}

/// g(Λ): runs the scenario's model at amplitude Λ (the rest of its drive as given) through
/// the warm-up and samples the cycle [W − T/2, W + T/2] and the one 5τ before.
pub fn probe(scenario: &Scenario, amplitude: f64, cfg: &Config) -> Result<Probe, HostError> {
    let drive = CosineExcitation {
        amplitude,
        ..scenario.drive
    };
    let dt = scenario.dt_s;
    let w = warmup_s(scenario, cfg);
    let (last, grids) = probe_grids(scenario, cfg, w);
    let request = Request {
        spec: &scenario.spec,
        excitation: &drive,
        dt_s: dt,
        steps: last.end,
        windows: vec![],
        grids,
        cycles: false,
    };
    let outcome = simulation::run(
        &request,
        scenario.engine,
        scenario.precision,
        scenario.rtol,
        &Progress::hidden(),
    )?;
    let mut samples = outcome.samples;
    let lv0 = match cfg.start {
        ViscousStart::Relaxed => drive.stretch(0.0),
        ViscousStart::Mean => drive.mean,
    };
    if !cfg.law.is_runs(scenario.spec.loading) || cfg.start != ViscousStart::Relaxed {
        reintegrate(&scenario.spec, &drive, dt, &mut samples, cfg.law, lv0);
    }
    let measure = |samples: &[Sample]| -> (f64, f64) {
        let values: Vec<(f64, f64)> = samples
            .iter()
            .map(|s| {
                let v = match cfg.measure {
                    StressMeasure::Total => s.stress_1_pa.min(s.stress_2_pa),
                    StressMeasure::Mechanical => mechanical_stress(scenario, s),
                };
                (s.t, v)
            })
            .collect();
        sampled_minimum(&values)
    };
    let (min_stress_pa, min_time_s) = measure(&samples[0]);
    let earlier: Vec<f64> = samples[1..].iter().map(|s| measure(s).0).collect();
    let drift_pa = earlier.first().map_or(0.0, |m| m - min_stress_pa);
    let residual_pa = remaining_drift(drift_pa, &earlier);
    if !min_stress_pa.is_finite() {
        return Err(SearchError::StressNotFinite { amplitude }.into());
    }
    Ok(Probe {
        amplitude,
        min_stress_pa,
        min_time_s,
        drift_pa,
        residual_pa,
    })
}

/// Replaces λv in the samples (any order, any number of grids) by its integral under `law`
/// from λv(0) = `lv0` with RK4 at step `dt` (landing on every sample time), and shifts S1 and
/// S2 by the change of the branch stress (S2 = S1 equibiaxially; uniaxially S2 = 0 is the
/// traction-free lateral direction and stays). The electrical term is untouched: the circuit
/// does not depend on λv (C and ε depend on λ alone).
pub fn reintegrate(
    spec: &ModelSpec,
    drive: &dyn Excitation,
    dt: f64,
    grids: &mut [Vec<Sample>],
    law: EvolutionLaw,
    lv0: f64,
) {
    let mu = spec.shear_modulus_pa;
    let loading = spec.loading;
    let rates: Vec<f64> = spec
        .branches
        .iter()
        .map(|b| b.beta * mu * b.gamma_dot_per_pa_s)
        .collect();
    let mut all: Vec<(f64, usize, usize)> = grids
        .iter()
        .enumerate()
        .flat_map(|(g, v)| v.iter().enumerate().map(move |(i, s)| (s.t, g, i)))
        .collect();
    all.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut t = 0.0;
    let mut lv = vec![lv0; rates.len()];
    let f = |t: f64, lv: f64, rate: f64| law.rate(loading, rate, drive.stretch(t), lv);
    for (ts, g, i) in all {
        while t < ts - 1e-12 * ts.max(1.0) {
            let h = dt.min(ts - t);
            for (v, &r) in lv.iter_mut().zip(&rates) {
                let k1 = f(t, *v, r);
                let k2 = f(t + 0.5 * h, *v + 0.5 * h * k1, r);
                let k3 = f(t + 0.5 * h, *v + 0.5 * h * k2, r);
                let k4 = f(t + h, *v + h * k3, r);
                *v += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
            }
            t += h;
        }
        let s = &mut grids[g][i];
        let k = loading.kinematics(s.stretch);
        let old: f64 = spec
            .branches
            .iter()
            .zip(&s.viscous_stretch)
            .map(|(b, &v)| loading.branch_stress(b.beta * mu, &k, v))
            .sum();
        let new: f64 = spec
            .branches
            .iter()
            .zip(&lv)
            .map(|(b, &v)| loading.branch_stress(b.beta * mu, &k, v))
            .sum();
        s.stress_1_pa += new - old;
        if loading == Loading::Equibiaxial {
            s.stress_2_pa += new - old;
        }
        s.viscous_stretch = lv.clone();
    }
}

/// The default initial bracket for mean stretch λo (> 1).
pub fn default_bracket(lambda_o: f64) -> (f64, f64) {
    ((0.1 * (lambda_o - 1.0)).min(0.05), lambda_o - 1.0 - 1e-3)
}

/// Searches Λmax for the scenario (its amplitude is ignored).
pub fn lambda_max(scenario: &Scenario, cfg: &Config) -> Result<LambdaMax, HostError> {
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

/// One end of a bracket: (x, g(x)).
pub type Bound = (f64, f64);

/// Brent's zero finder (Brent 1973; the form of Numerical Recipes' zbrent) on g with
/// g(a) ≥ 0 > g(b): returns the final bracket as ((lo, g(lo)), (hi, g(hi))) with g(lo) ≥ 0 >
/// g(hi) and |hi − lo| ≤ tol.
pub fn brent(
    g: &mut impl FnMut(f64) -> Result<f64, HostError>,
    (mut a, mut fa): (f64, f64),
    (mut b, mut fb): (f64, f64),
    tol: f64,
) -> Result<(Bound, Bound), HostError> {
    let pos = |v: f64| v >= 0.0;
    let (mut c, mut fc) = (b, fb);
    let (mut d, mut e) = (b - a, b - a);
    loop {
        if pos(fb) == pos(fc) {
            c = a;
            fc = fa;
            d = b - a;
            e = d;
        }
        if fc.abs() < fb.abs() {
            a = b;
            b = c;
            c = a;
            fa = fb;
            fb = fc;
            fc = fa;
        }
        // Half the tolerance per side, so the bracket [b, c] ends up narrower than `tol`.
        let tol1 = 2.0 * f64::EPSILON * b.abs() + 0.25 * tol;
        let xm = 0.5 * (c - b);
        if xm.abs() <= tol1 {
            return Ok(if pos(fb) {
                ((b, fb), (c, fc))
            } else {
                ((c, fc), (b, fb))
            });
        }
        if e.abs() >= tol1 && fa.abs() > fb.abs() {
            let s = fb / fa;
            let (mut p, mut q);
            if a == c {
                p = 2.0 * xm * s;
                q = 1.0 - s;
            } else {
                let qq = fa / fc;
                let r = fb / fc;
                p = s * (2.0 * xm * qq * (qq - r) - (b - a) * (r - 1.0));
                q = (qq - 1.0) * (r - 1.0) * (s - 1.0);
            }
            if p > 0.0 {
                q = -q;
            }
            p = p.abs();
            let min1 = 3.0 * xm * q - (tol1 * q).abs();
            let min2 = (e * q).abs();
            if 2.0 * p < min1.min(min2) {
                e = d;
                d = p / q;
            } else {
                d = xm;
                e = d;
            }
        } else {
            d = xm;
            e = d;
        }
        a = b;
        fa = fb;
        b += if d.abs() > tol1 { d } else { tol1.copysign(xm) };
        fb = g(b)?;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn brent_brackets_a_known_zero() {
        let mut calls = 0;
        let mut g = |x: f64| -> Result<f64, HostError> {
            calls += 1;
            Ok(0.7 - x + 0.3 * (0.7 - x).powi(3))
        };
        let (fa, fb) = (g(0.05).unwrap(), g(1.9).unwrap());
        let ((lo, glo), (hi, ghi)) = brent(&mut g, (0.05, fa), (1.9, fb), 1e-6).unwrap();
        assert!(glo >= 0.0 && ghi < 0.0);
        assert!(
            lo <= 0.7 + 1e-12 && hi > 0.7 - 1e-12 && hi - lo <= 1e-6,
            "{lo} {hi}"
        );
        assert!(calls < 15, "{calls} evaluations");
    }

    #[test]
    fn printed_law_is_its_simplified_form() {
        for (l, v) in [(3.0, 2.5), (2.0, 2.7), (3.7, 3.7)] {
            let simple = (1.0 / 3.0) * v * (l * l / (v * v) - v * v / (l * l));
            assert!((printed_rate(1.0, l, v) - simple).abs() < 1e-12, "{l} {v}");
        }
        // Small-strain relaxation time 1/((4/3) βμΓ̇): 17 s for VHB-4910 (docs/model.md §5).
        let rate = 1.46846 * 27460.0 * 1.10174e-6;
        let h = 1e-6;
        let slope =
            (printed_rate(rate, 3.0, 3.0 + h) - printed_rate(rate, 3.0, 3.0 - h)) / (2.0 * h);
        assert!((-1.0 / slope - 16.8).abs() < 0.2, "{}", -1.0 / slope);
    }

    #[test]
    fn parabola_refines_the_sampled_minimum() {
        let v: Vec<(f64, f64)> = (0..11)
            .map(|k| {
                let t = k as f64 * 0.1;
                (t, (t - 0.537).powi(2) - 1.0)
            })
            .collect();
        let (m, t) = sampled_minimum(&v);
        assert!((m + 1.0).abs() < 1e-12 && (t - 0.537).abs() < 1e-12);
    }
}
