//! Nelder–Mead minimisation (argmin) with restarts, and the linearised covariance of a
//! least-squares estimate.
//!
//! The paper minimises the L2 error by "a simplex search method, i.e. the Nelder–Mead
//! algorithm" (section 4). Nelder–Mead can stall on a degenerate simplex; it is therefore
//! restarted from its best vertex with a fresh simplex until a restart improves the cost by
//! less than a relative 1e-12 (at most [`MAX_RUNS`] runs), the usual remedy (Lagarias et al.
//! 1998; Numerical Recipes §10.5).

use argmin::core::{CostFunction, Error as ArgminError, Executor, State};
use argmin::solver::neldermead::NelderMead;
use deg_sim::error::{FitError, HostError};
use nalgebra::DMatrix;

/// Most Nelder–Mead runs (one plus restarts).
pub const MAX_RUNS: usize = 6;

/// The result of a minimisation.
#[derive(Clone, Debug, PartialEq)]
pub struct Minimum {
    /// The best point.
    pub x: Vec<f64>,
    /// Its cost.
    pub cost: f64,
    /// Cost evaluations used.
    pub evaluations: u64,
}

struct Objective<'a, F: Fn(&[f64]) -> f64>(&'a F);

impl<F: Fn(&[f64]) -> f64> CostFunction for Objective<'_, F> {
    type Param = Vec<f64>;
    type Output = f64;
    fn cost(&self, p: &Vec<f64>) -> Result<f64, ArgminError> {
        // Non-finite costs (rejected parameters) become a huge finite one, so that the
        // simplex ordering and the standard-deviation stopping test stay well defined.
        let c = (self.0)(p);
        Ok(if c.is_finite() { c } else { 1e100 })
    }
}

/// The most cost evaluations [`minimize`] makes for `parameters` unknowns, as an estimate of
/// the fit's work before it starts: [`MAX_RUNS`] runs of at most 400·(n+1) iterations, each
/// about one evaluation, and n + 1 for each starting simplex.
pub fn max_evaluations(parameters: usize) -> f64 {
    let n = parameters as f64;
    MAX_RUNS as f64 * (400.0 * (n + 1.0) + n + 1.0)
}

/// Minimises `f` from `x0` with initial simplex x0, x0 + step_i e_i. Each run stops when the
/// standard deviation of the simplex's costs falls below `1e-13 · f(x0)` or after
/// 400·(n+1) iterations.
pub fn minimize<F: Fn(&[f64]) -> f64>(
    f: &F,
    x0: &[f64],
    step: &[f64],
) -> Result<Minimum, HostError> {
    let n = x0.len();
    let scale = f(x0);
    let sd_tol = if scale.is_finite() && scale > 0.0 {
        1e-13 * scale
    } else {
        1e-13
    };
    let mut best = Minimum {
        x: x0.to_vec(),
        cost: if scale.is_finite() { scale } else { 1e100 },
        evaluations: 1,
    };
    for run in 0..MAX_RUNS {
        let mut simplex = vec![best.x.clone()];
        for i in 0..n {
            let mut v = best.x.clone();
            // Alternate the direction on restarts so that a stalled simplex is not rebuilt
            // on the same side.
            v[i] += if run % 2 == 0 { step[i] } else { -step[i] };
            simplex.push(v);
        }
        let solver = NelderMead::new(simplex)
            .with_sd_tolerance(sd_tol)
            .map_err(|e| FitError::OptimizerSetup {
                reason: e.to_string(),
            })?;
        let res = Executor::new(Objective(f), solver)
            .configure(|s| s.max_iters(400 * (n as u64 + 1)).counting(true))
            .run()
            .map_err(|e| FitError::Optimizer {
                reason: e.to_string(),
            })?;
        let evals: u64 = res.state().get_func_counts().values().sum();
        best.evaluations += evals;
        let cost = res.state().get_best_cost();
        let x = res.state().get_best_param().cloned();
        let previous = best.cost;
        if let Some(x) = x {
            if cost < best.cost {
                best.cost = cost;
                best.x = x;
            }
        }
        if run > 0 && previous - best.cost <= 1e-12 * previous.abs() {
            break;
        }
    }
    Ok(best)
}

/// Central-difference Jacobian of a residual vector function at `x` (step `h` in every
/// coordinate); `None` if a residual evaluation fails.
pub fn jacobian<R: Fn(&[f64]) -> Option<Vec<f64>>>(
    residuals: &R,
    x: &[f64],
    h: f64,
) -> Option<DMatrix<f64>> {
    let r0 = residuals(x)?;
    let mut j = DMatrix::zeros(r0.len(), x.len());
    for c in 0..x.len() {
        let mut xp = x.to_vec();
        let mut xm = x.to_vec();
        xp[c] += h;
        xm[c] -= h;
        let rp = residuals(&xp)?;
        let rm = residuals(&xm)?;
        for r in 0..r0.len() {
            j[(r, c)] = (rp[r] - rm[r]) / (2.0 * h);
        }
    }
    Some(j)
}

/// Linearised covariance of a least-squares estimate with residual Jacobian `j` (rows =
/// samples) and per-sample noise variances `var` (sandwich form, exact for unweighted least
/// squares with independent noise): (JᵀJ)⁻¹ Jᵀ diag(var) J (JᵀJ)⁻¹. With `var` all equal to
/// s² = SSR/(n − p) it is the textbook s²(JᵀJ)⁻¹. `None` if JᵀJ is singular.
pub fn covariance(j: &DMatrix<f64>, var: &[f64]) -> Option<DMatrix<f64>> {
    let jtj = j.transpose() * j;
    let inv = jtj.try_inverse()?;
    let mut meat = DMatrix::zeros(j.ncols(), j.ncols());
    for (r, &v) in var.iter().enumerate() {
        let row = j.row(r);
        meat += row.transpose() * row * v;
    }
    Some(&inv * meat * &inv)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_rosenbrock_minimum() {
        let f = |x: &[f64]| (1.0 - x[0]).powi(2) + 100.0 * (x[1] - x[0] * x[0]).powi(2);
        let m = minimize(&f, &[-1.2, 1.0], &[0.5, 0.5]).unwrap();
        assert!(
            (m.x[0] - 1.0).abs() < 1e-5 && (m.x[1] - 1.0).abs() < 1e-5,
            "{m:?}"
        );
    }

    #[test]
    fn covariance_of_a_line_fit() {
        // y = a + b x at x = 0, 1, 2 with unit variance: cov = (XᵀX)⁻¹.
        let j = DMatrix::from_row_slice(3, 2, &[1.0, 0.0, 1.0, 1.0, 1.0, 2.0]);
        let c = covariance(&j, &[1.0; 3]).unwrap();
        let want = (j.transpose() * &j).try_inverse().unwrap();
        assert!((c - want).norm() < 1e-12);
    }
}
