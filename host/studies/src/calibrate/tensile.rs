//! Forward model of a uniaxial tensile test at constant true strain rate (paper section 4.1,
//! docs/model.md §2, §5): no electric field, λ(t) = exp(δ̇ t) (paper eq. (29) and the stretch
//! below it), one internal variable λv per Maxwell branch with λv(0) = 1 (unstretched, relaxed).
//!
//! - Nominal stress in Pa, eq. (48) with φC = 0:
//!   S1 = μ(λ − λ⁻²) + Σα βα μ (λ/λvα² − λvα/λ²).
//! - Evolution, eq. (49) = docs/model.md §5 uniaxial:
//!   λ̇vα = (βα μ Γ̇α / 6)(λ²/λvα − λvα²/λ), in 1/s.
//!
//! Both formulas come from deg-core ([`Loading::equilibrium_stress`],
//! [`Loading::branch_stress`], [`Loading::viscous_rate`]), so that the calibrated material is
//! the one the generator model uses.
//!
//! The λv are integrated with the Dormand–Prince 5(4) embedded Runge–Kutta pair (FSAL), with a
//! mixed error test |err| ≤ atol + rtol·|λv| per branch and the standard step controller; every
//! step ends exactly on the requested sample times. With the default [`Tolerance`]
//! (rtol = 1e-10, atol = 1e-12) the global error in λv is below 1e-9 (and the stress error below
//! 1e-9 relative) over the paper's test durations; `tests::integrator_accuracy` measures it
//! against a run at rtol = 1e-13 and `tests::small_strain_linear_solution` checks the small-strain
//! limit τ = 2/(βμΓ̇) against the closed-form linear solution.

use deg_core::{Branch, Loading, Real};

/// Error tolerances of the λv integration (dimensionless, λv ≈ 1…10).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tolerance {
    /// Relative tolerance per step.
    pub rtol: f64,
    /// Absolute tolerance per step.
    pub atol: f64,
    /// Give up after this many steps (parameters so stiff that the explicit pair crawls).
    pub max_steps: usize,
}

impl Default for Tolerance {
    fn default() -> Self {
        Tolerance {
            rtol: 1e-10,
            atol: 1e-12,
            max_steps: 200_000,
        }
    }
}

/// The integration could not finish: too many steps or a non-finite state (the parameters
/// are unphysical for this data; the fit treats it as a rejected point).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IntegrationFailure {
    /// Time reached, s.
    pub time_s: f64,
}

/// Stretch λ(t) = exp(δ̇ t) of the constant-strain-rate test (paper, below eq. (29));
/// δ̇ in 1/s, t in s. libm's exp (through deg-core), for bit-identical results on every host.
#[inline]
pub fn stretch_at(strain_rate_per_s: f64, time_s: f64) -> f64 {
    Real::exp(strain_rate_per_s * time_s)
}

/// Time at which the test reaches stretch λ: t = ln(λ)/δ̇ in s.
#[inline]
pub fn time_at(strain_rate_per_s: f64, stretch: f64) -> f64 {
    Real::ln(stretch) / strain_rate_per_s
}

/// Uniaxial nominal stress S1 in Pa at stretch `stretch` with viscous stretches `lv`
/// (eq. (48), φC = 0), μ in Pa.
pub fn stress(shear_modulus_pa: f64, branches: &[Branch<f64>], stretch: f64, lv: &[f64]) -> f64 {
    let kin = Loading::Uniaxial.kinematics(stretch);
    let mut s = Loading::Uniaxial.equilibrium_stress(shear_modulus_pa, &kin);
    for (b, &l) in branches.iter().zip(lv) {
        s += Loading::Uniaxial.branch_stress(b.beta * shear_modulus_pa, &kin, l);
    }
    s
}

/// dλv/dt of every branch at time t (1/s), eq. (49).
fn rates(rate_coef: &[f64], strain_rate: f64, t: f64, lv: &[f64], out: &mut [f64]) {
    let kin = Loading::Uniaxial.kinematics(stretch_at(strain_rate, t));
    for ((o, &c), &l) in out.iter_mut().zip(rate_coef).zip(lv) {
        *o = Loading::Uniaxial.viscous_rate(c, &kin, l).0;
    }
}

// Dormand–Prince 5(4) tableau (Dormand & Prince 1980; Hairer, Nørsett, Wanner, Table II.5.2).
const C: [f64; 7] = [0.0, 0.2, 0.3, 0.8, 8.0 / 9.0, 1.0, 1.0];
const A: [[f64; 6]; 7] = [
    [0.0; 6],
    [0.2, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [
        19372.0 / 6561.0,
        -25360.0 / 2187.0,
        64448.0 / 6561.0,
        -212.0 / 729.0,
        0.0,
        0.0,
    ],
    [
        9017.0 / 3168.0,
        -355.0 / 33.0,
        46732.0 / 5247.0,
        49.0 / 176.0,
        -5103.0 / 18656.0,
        0.0,
    ],
    [
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
    ],
];
/// 5th-order weights minus 4th-order weights: the local error estimate.
const E: [f64; 7] = [
    71.0 / 57600.0,
    0.0,
    -71.0 / 16695.0,
    71.0 / 1920.0,
    -17253.0 / 339200.0,
    22.0 / 525.0,
    -1.0 / 40.0,
];

/// The stages of one Dormand–Prince step and its 5th-order solution.
struct Stages {
    k: Vec<Vec<f64>>,
    stage: Vec<f64>,
    y_new: Vec<f64>,
}

impl Stages {
    /// One trial step of size `h` from (`t`, `y`) with `k[0]` = the rates at `y`: fills the
    /// stages and `y_new`, returns the error norm (≤ 1: accept).
    fn trial(
        &mut self,
        (coef, strain_rate_per_s): (&[f64], f64),
        (t, h): (f64, f64),
        y: &[f64],
        tol: Tolerance,
    ) -> f64 {
        let n = y.len();
        let k = &mut self.k;
        for s in 1..7 {
            for j in 0..n {
                let mut acc = y[j];
                for (r, a) in A[s].iter().enumerate().take(s) {
                    acc += h * a * k[r][j];
                }
                self.stage[j] = acc;
            }
            rates(
                coef,
                strain_rate_per_s,
                t + C[s] * h,
                &self.stage,
                &mut k[s],
            );
        }
        // Stage 7 is evaluated at the 5th-order solution (FSAL): y_new = stage of row 6.
        for j in 0..n {
            let mut acc = y[j];
            for (r, a) in A[6].iter().enumerate() {
                acc += h * a * k[r][j];
            }
            self.y_new[j] = acc;
        }
        let mut err = 0.0_f64;
        for j in 0..n {
            let mut e = 0.0;
            for (r, w) in E.iter().enumerate() {
                e += w * k[r][j];
            }
            let scale = tol.atol + tol.rtol * y[j].abs().max(self.y_new[j].abs());
            err = err.max((h * e).abs() / scale);
        }
        err
    }
}

/// Viscous stretches λvα at the sample times `times_s` (s, non-decreasing, ≥ 0) of a test at
/// strain rate δ̇ (1/s), starting from λv(0) = 1. Row i holds the N branch values at `times_s[i]`.
pub fn viscous_stretches(
    shear_modulus_pa: f64,
    branches: &[Branch<f64>],
    strain_rate_per_s: f64,
    times_s: &[f64],
    tol: Tolerance,
) -> Result<Vec<Vec<f64>>, IntegrationFailure> {
    let n = branches.len();
    let coef: Vec<f64> = branches
        .iter()
        .map(|b| b.beta * shear_modulus_pa * b.gamma_dot_per_pa_s)
        .collect();
    let mut out = Vec::with_capacity(times_s.len());
    let mut y = vec![1.0; n];
    let mut t = 0.0;
    if n == 0 {
        return Ok(vec![Vec::new(); times_s.len()]);
    }
    // Initial step: a fraction of the fastest relaxation time, τ = 2/(βμΓ̇).
    let fastest = coef.iter().fold(0.0_f64, |m, &c| m.max(c));
    let mut h = if fastest > 0.0 { 0.01 / fastest } else { 1.0 };
    let mut work = Stages {
        k: vec![vec![0.0; n]; 7],
        stage: vec![0.0; n],
        y_new: vec![0.0; n],
    };
    rates(&coef, strain_rate_per_s, t, &y, &mut work.k[0]);
    let mut steps = 0usize;
    for &t_out in times_s {
        while t < t_out {
            if steps >= tol.max_steps || !h.is_finite() || h <= 0.0 {
                return Err(IntegrationFailure { time_s: t });
            }
            steps += 1;
            let last = t + h >= t_out;
            let h_step = if last { t_out - t } else { h };
            let err = work.trial((&coef, strain_rate_per_s), (t, h_step), &y, tol);
            if !err.is_finite() || work.y_new.iter().any(|v| !v.is_finite() || *v <= 0.0) {
                h *= 0.1;
                continue;
            }
            let factor = step_factor(err);
            if err <= 1.0 {
                t = if last { t_out } else { t + h_step };
                y.copy_from_slice(&work.y_new);
                let (first, rest) = work.k.split_at_mut(1);
                first[0].copy_from_slice(&rest[5]);
                h = accepted_step(h, h_step, factor, last);
            } else {
                h = h_step * factor.min(1.0);
            }
        }
        out.push(y.clone());
    }
    Ok(out)
}

/// The step-size factor after a trial step with error `err` (scaled so that ≤ 1 is
/// accepted): 0.9 err^(−1/5) within [0.2, 5], and 5 for an exact step.
fn step_factor(err: f64) -> f64 {
    if err == 0.0 {
        5.0
    } else {
        (0.9 * err.powf(-0.2)).clamp(0.2, 5.0)
    }
}

/// The step proposed after an accepted step of `h_step` grown by `factor`, `h` the step that
/// was proposed: a final step clipped (`last`) to land on the output time does not shrink the
/// step that the controller proposes.
fn accepted_step(h: f64, h_step: f64, factor: f64, last: bool) -> f64 {
    if !last || h_step >= h {
        h_step * factor
    } else {
        h.max(h_step * factor)
    }
}

/// Nominal stress S1 in Pa (eq. (48)) at the sample times `times_s` of a test at strain
/// rate δ̇ (1/s), for μ in Pa and the given branches.
pub fn nominal_stress(
    shear_modulus_pa: f64,
    branches: &[Branch<f64>],
    strain_rate_per_s: f64,
    times_s: &[f64],
    tol: Tolerance,
) -> Result<Vec<f64>, IntegrationFailure> {
    let lv = viscous_stretches(shear_modulus_pa, branches, strain_rate_per_s, times_s, tol)?;
    Ok(times_s
        .iter()
        .zip(&lv)
        .map(|(&t, l)| {
            stress(
                shear_modulus_pa,
                branches,
                stretch_at(strain_rate_per_s, t),
                l,
            )
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use deg_core::{PAPER_BETA, PAPER_GAMMA_DOT_PER_PA_S, PAPER_SHEAR_MODULUS_PA};

    fn paper() -> (f64, Vec<Branch<f64>>) {
        (
            PAPER_SHEAR_MODULUS_PA,
            vec![Branch {
                beta: PAPER_BETA,
                gamma_dot_per_pa_s: PAPER_GAMMA_DOT_PER_PA_S,
            }],
        )
    }

    /// Default tolerance against rtol = 1e-13: λv and S agree to < 1e-9 (relative) at the three
    /// paper strain rates up to λ = 5.
    #[test]
    fn integrator_accuracy() {
        let (mu, br) = paper();
        for rate in [7e-3, 1.5e-2, 3e-2] {
            let t_end = time_at(rate, 5.0);
            let times: Vec<f64> = (1..=50).map(|i| t_end * i as f64 / 50.0).collect();
            let tight = Tolerance {
                rtol: 1e-13,
                atol: 1e-15,
                max_steps: 10_000_000,
            };
            let a = viscous_stretches(mu, &br, rate, &times, Tolerance::default()).unwrap();
            let b = viscous_stretches(mu, &br, rate, &times, tight).unwrap();
            for (x, y) in a.iter().zip(&b) {
                assert!((x[0] - y[0]).abs() < 1e-9 * y[0], "{} vs {}", x[0], y[0]);
            }
            let sa = nominal_stress(mu, &br, rate, &times, Tolerance::default()).unwrap();
            let sb = nominal_stress(mu, &br, rate, &times, tight).unwrap();
            for (x, y) in sa.iter().zip(&sb) {
                assert!((x - y).abs() < 1e-9 * y.abs(), "{x} vs {y}");
            }
        }
    }

    /// Small strain ε = δ̇t ≪ 1: the evolution law linearises to ε̇v = (ε − εv)/τ with
    /// τ = 2/(βμΓ̇) (docs/model.md §5), whose solution for ε = δ̇t is
    /// εv = δ̇(t − τ(1 − e^(−t/τ))). With δ̇ = 1e-6 1/s the nonlinear terms are O(ε²) ≈ 1e-8 of ε.
    #[test]
    fn small_strain_linear_solution() {
        let (mu, br) = paper();
        let tau = br[0].relaxation_time_s(mu);
        let rate = 1e-6;
        let times: Vec<f64> = (1..=20).map(|i| 10.0 * i as f64).collect();
        let lv = viscous_stretches(mu, &br, rate, &times, Tolerance::default()).unwrap();
        for (&t, l) in times.iter().zip(&lv) {
            let exact = rate * (t - tau * (1.0 - (-t / tau).exp()));
            let got = l[0] - 1.0;
            assert!(
                (got - exact).abs() < 1e-3 * exact,
                "t = {t}: {got} vs {exact}"
            );
        }
    }

    /// Without branches the stress is the neo-Hookean μ(λ − λ⁻²); at t = 0 it is zero.
    #[test]
    fn hyperelastic_and_initial_state() {
        let s = nominal_stress(1e4, &[], 0.01, &[0.0, 100.0], Tolerance::default()).unwrap();
        assert_eq!(s[0], 0.0);
        let l = 1.0_f64.exp();
        assert!((s[1] - 1e4 * (l - 1.0 / (l * l))).abs() < 1e-9);
        let (mu, br) = paper();
        let s = nominal_stress(mu, &br, 0.01, &[0.0], Tolerance::default()).unwrap();
        assert!(s[0].abs() < 1e-9);
    }

    /// Absurdly stiff parameters fail cleanly instead of looping.
    #[test]
    fn stiff_parameters_fail() {
        let br = [Branch {
            beta: 1.0,
            gamma_dot_per_pa_s: 1e3,
        }];
        let tol = Tolerance {
            max_steps: 1000,
            ..Tolerance::default()
        };
        assert!(nominal_stress(1e5, &br, 0.01, &[100.0], tol).is_err());
    }
}
