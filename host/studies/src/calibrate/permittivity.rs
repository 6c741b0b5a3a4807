//! Fit of the electrostrictive permittivity law, eq. (32) (docs/model.md §3), to
//! relative permittivities measured at equibiaxial stretches (paper section 4.2, Fig. 4,
//! Table 2):
//!
//! ε_r(I1) = A / (α0 + α1 atan(α2 + α3 (I1 − 3))),   I1 = 2λ² + λ⁻⁴ (equibiaxial, docs/model.md §2),
//!
//! all parameters dimensionless. Cost: the L2 error √(Σ (ε_exp − ε_sim)²), minimised by
//! Nelder–Mead as in the paper.
//!
//! Two exact symmetries make the five parameters non-identifiable, whatever the data:
//! - scale: (A, α0, α1) → c·(A, α0, α1) leaves ε_r unchanged, so A is a gauge. The fit holds
//!   A at a given value (default the paper's 4.67636, so that the numbers compare with Table
//!   2) and fits α0..α3; any A gives the same ε_r(I1);
//! - sign: atan is odd, so (α1, α2, α3) → −(α1, α2, α3) is the same law. The reported fit has
//!   α1 ≤ 0, as the paper's.
//!
//! The validity constraint α0 > |α1|π/2 (the denominator never vanishes; enforced by deg-core's
//! `Permittivity::validate`) is built into the parametrisation:
//! y = (ln(α0 − |α1|π/2), α1, α2, α3). Start: on a grid of (α2, α3), (α0, α1) from the linear
//! least-squares fit of A/ε_exp ≈ α0 + α1 atan(·) weighted by ε_exp² (first-order equivalent
//! to the ε error); the best admissible grid point starts Nelder–Mead.

use super::data::PermittivityData;
use super::optimize::{covariance, jacobian, minimize};
use deg_core::{Loading, Permittivity};
use deg_sim::error::{FitError, HostError};
use std::f64::consts::FRAC_PI_2;

/// The paper's A for the 1e-3 Hz set (Table 2), the default gauge.
pub const PAPER_A: f64 = 4.67636;

/// A fitted permittivity law.
#[derive(Clone, Debug, PartialEq)]
pub struct PermittivityFit {
    /// A (the gauge, as given).
    pub a: f64,
    /// α0..α3.
    pub alpha: [f64; 4],
    /// L2 error √(Σ Δε_r²) (dimensionless).
    pub residual: f64,
    /// Root-mean-square residual.
    pub rms: f64,
    /// Samples used.
    pub points: usize,
    /// Standard errors of α0..α3 at the given A, from s²(JᵀJ)⁻¹ (s² = SSR/(n − 4), uniform
    /// noise assumed); `None` if not identifiable from the data.
    pub std_err: Option<[f64; 4]>,
    /// Cost evaluations used.
    pub evaluations: u64,
}

impl PermittivityFit {
    /// The law as deg-core's type.
    pub fn permittivity(&self) -> Permittivity<f64> {
        Permittivity::Electrostrictive {
            a: self.a,
            alpha: self.alpha,
        }
    }
}

/// First invariant I1 = 2λ² + λ⁻⁴ of an equibiaxial stretch λ (docs/model.md §2).
pub fn equibiaxial_i1(stretch: f64) -> f64 {
    Loading::Equibiaxial.kinematics(stretch).i1
}

/// ε_r at equibiaxial stretch λ (eq. (32)).
pub fn eps_r(a: f64, alpha: [f64; 4], stretch: f64) -> f64 {
    Permittivity::Electrostrictive { a, alpha }
        .relative_with_derivative(equibiaxial_i1(stretch))
        .0
}

fn unpack(y: &[f64]) -> [f64; 4] {
    [y[0].exp() + y[1].abs() * FRAC_PI_2, y[1], y[2], y[3]]
}

/// Residuals ε_exp − ε_sim.
pub fn residuals(data: &PermittivityData, a: f64, alpha: [f64; 4]) -> Vec<f64> {
    data.stretch
        .iter()
        .zip(&data.eps_r)
        .map(|(&l, &e)| e - eps_r(a, alpha, l))
        .collect()
}

fn l2(r: &[f64]) -> f64 {
    r.iter().map(|v| v * v).sum::<f64>().sqrt()
}

/// The weighted linear fit of (α0, α1) at fixed (α2, α3): minimises Σ w² (z − α0 − α1 t)²
/// with z = A/ε, t = atan(α2 + α3 x), w = ε²/A; `None` when singular.
fn linear_alphas(x: &[f64], eps_r: &[f64], a: f64, (a2, a3): (f64, f64)) -> Option<(f64, f64)> {
    let (mut s00, mut s01, mut s11, mut r0, mut r1) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for (&xi, &e) in x.iter().zip(eps_r) {
        let t = (a2 + a3 * xi).atan();
        let z = a / e;
        let w2 = (e * e / a).powi(2);
        s00 += w2;
        s01 += w2 * t;
        s11 += w2 * t * t;
        r0 += w2 * z;
        r1 += w2 * z * t;
    }
    let det = s00 * s11 - s01 * s01;
    if det.abs() <= 1e-300 {
        return None;
    }
    Some(((r0 * s11 - r1 * s01) / det, (s00 * r1 - s01 * r0) / det))
}

/// The best start of the simplex on a grid over (α2, α3 < 0), each point with the linear fit
/// of (α0, α1), as (cost, packed parameters); `None` if no point is admissible.
fn starting_point(
    data: &PermittivityData,
    a: f64,
    x: &[f64],
    x_max: f64,
    cost: &dyn Fn(&[f64]) -> f64,
) -> Option<(f64, Vec<f64>)> {
    let mut best: Option<(f64, Vec<f64>)> = None;
    for s in [0.3, 1.0, 3.0, 10.0] {
        for a2 in [-3.0, -2.0, -1.0, -0.5, 0.0, 0.5, 1.0, 2.0, 3.0] {
            let a3 = -s / x_max;
            let Some((a0, a1)) = linear_alphas(x, &data.eps_r, a, (a2, a3)) else {
                continue;
            };
            let margin = a0 - a1.abs() * FRAC_PI_2;
            if margin.is_nan() || margin <= 0.0 {
                continue;
            }
            let y = vec![margin.ln(), a1, a2, a3];
            let c = cost(&y);
            if c.is_finite() && best.as_ref().is_none_or(|(b, _)| c < *b) {
                best = Some((c, y));
            }
        }
    }
    best
}

/// Fits α0..α3 with A held at `a` (> 0).
pub fn fit(data: &PermittivityData, a: f64) -> Result<PermittivityFit, HostError> {
    let n = data.stretch.len();
    let distinct = distinct_invariants(data, a)?;
    let x_max = distinct.last().copied().unwrap_or(3.0) - 3.0;
    let x_max = if x_max > 0.0 { x_max } else { 1.0 };
    let x: Vec<f64> = data
        .stretch
        .iter()
        .map(|&l| equibiaxial_i1(l) - 3.0)
        .collect();
    let cost = |y: &[f64]| {
        if !y.iter().all(|v| v.is_finite()) {
            return f64::INFINITY;
        }
        l2(&residuals(data, a, unpack(y)))
    };

    let best = starting_point(data, a, &x, x_max, &cost);
    let Some((_, y0)) = best else {
        return Err(FitError::PermittivityStart.into());
    };
    let a0_scale = unpack(&y0)[0];
    let step = [0.3, 0.1 * a0_scale, 0.5, 0.5 / x_max];
    let m = minimize(&cost, &y0, &step)?;
    let mut alpha = unpack(&m.x);
    if alpha[1] > 0.0 {
        alpha = [alpha[0], -alpha[1], -alpha[2], -alpha[3]];
    }
    let fit_law = Permittivity::Electrostrictive { a, alpha };
    fit_law.validate()?;
    let r = residuals(data, a, alpha);
    let residual = l2(&r);
    let s2 = residual * residual / (n - 4) as f64;
    let std_err = alpha_covariance(data, a, alpha, &vec![s2; n]).and_then(|c| {
        let sd = [0, 1, 2, 3].map(|i| c[(i, i)].max(0.0).sqrt());
        sd.iter().all(|v| v.is_finite()).then_some(sd)
    });
    Ok(PermittivityFit {
        a,
        alpha,
        residual,
        rms: (residual * residual / n as f64).sqrt(),
        points: n,
        std_err,
        evaluations: m.evaluations,
    })
}

/// The distinct values of I1 = 2λ² + λ⁻⁴ over the samples, ascending, after checking that A
/// (`a`) is finite and positive and that there are at least 5 samples at 4 distinct stretches
/// for the 4 coefficients.
fn distinct_invariants(data: &PermittivityData, a: f64) -> Result<Vec<f64>, HostError> {
    if !(a.is_finite() && a > 0.0) {
        return Err(HostError::Usage(format!(
            "--a {a}: must be a finite number > 0"
        )));
    }
    let mut distinct: Vec<f64> = data.stretch.iter().map(|&l| equibiaxial_i1(l)).collect();
    distinct.sort_by(f64::total_cmp);
    distinct.dedup_by(|x, y| (*x - *y).abs() <= 1e-12 * y.abs());
    let n = data.stretch.len();
    if n <= 4 || distinct.len() < 4 {
        return Err(HostError::input(
            &data.path,
            Some(data.last_line),
            format!(
                "too few data points: {n} samples at {} distinct stretches for 4 parameters \
                 (α0..α3, A fixed); need at least 5 samples at 4 distinct stretches",
                distinct.len()
            ),
        ));
    }
    Ok(distinct)
}

/// Linearised covariance of α0..α3 (A fixed) at `alpha` for independent noise of variance
/// `var[i]` on sample i.
pub fn alpha_covariance(
    data: &PermittivityData,
    a: f64,
    alpha: [f64; 4],
    var: &[f64],
) -> Option<nalgebra::DMatrix<f64>> {
    let r = |p: &[f64]| Some(residuals(data, a, [p[0], p[1], p[2], p[3]]));
    let j = jacobian(&r, &alpha, 1e-6)?;
    covariance(&j, var)
}
