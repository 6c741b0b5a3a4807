//! The algebraic part of the circuit: the diode's KCL at node N, solved for the diode voltage.
//!
//! With the implicit charge update the node equation becomes one scalar equation in the
//! normalised diode voltage x = φD/(n vT) (see [`crate::Generator`] for how a, b, c arise):
//!
//! f(x) = a·E(x) + b·x − c = 0,  a = Is > 0 (A), b = G·n·vT > 0 (A), c (A),
//!
//! with E the tabulated exponential. f is strictly increasing and convex, so the root is
//! unique. Solving for x rather than for the node voltage keeps the diode current accurate in
//! f32 (MODEL.md §9).
//!
//! The iteration is Newton's, safeguarded so that it cannot diverge:
//! - from the right of the root (f > 0) Newton on a convex increasing f moves left and never
//!   overshoots;
//! - from the left it overshoots once; when that overshoot is large the step is replaced by
//!   x* = ln((c − b·x)/a), which also lies right of the root (there a·e^x* = c − b·x ≥ c − b·root)
//!   and is close to it when the exponential dominates;
//! - every iterate is kept inside the bracket [lo, hi] known so far, by bisection if needed.
//!
//! At most [`MAX_ITERATIONS`] iterations; stops when the relative residual
//! |f| / (a·E + |b·x| + |c|) is below [`residual_tolerance`].

use crate::exp_table;
use crate::real::Real;

/// The fixed bound on Newton iterations per step.
pub const MAX_ITERATIONS: u8 = 24;

/// The relative residual at which the iteration stops: 1e-13 in f64, 4e-6 in f32 (a few
/// rounding errors of the terms of f, which is what f32 can resolve).
#[inline]
pub fn residual_tolerance<T: Real>() -> T {
    if T::EPSILON.to_f64() < 1.0e-10 {
        T::from_f64(1.0e-13)
    } else {
        T::from_f64(4.0e-6)
    }
}

/// The root of the node equation and how it was reached.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct DiodeSolution<T> {
    /// x = φD/(n vT) at the root.
    pub x: T,
    /// Iterations used (each one evaluation of the tabulated exponential).
    pub iterations: u8,
    /// Relative residual |f| / (a·E + |b·x| + |c|) at the returned x.
    pub residual: T,
    /// `true` if the residual met [`residual_tolerance`] within [`MAX_ITERATIONS`].
    pub converged: bool,
}

/// Solves a·E(x) + b·x − c = 0 for x, starting from `guess` (the previous step's root).
///
/// Requires a > 0, b > 0 and finite c (the caller guarantees them); never panics, never NaN
/// for finite inputs.
pub fn solve<T: Real>(a: T, b: T, c: T, guess: T) -> DiodeSolution<T> {
    let tol = residual_tolerance::<T>();
    // Bracket: f(c/b) = a·E(c/b) > 0, so the root is below c/b; f(x) ≤ 0 for x ≤ (c − a·E(c/b))/b.
    let upper = c / b;
    let mut hi = upper;
    let mut lo = -T::MAX;
    // Deep in reverse bias the root is c/b to within e^−40: start there and stop at once.
    let mut x = if upper < T::from_f64(-40.0) {
        upper
    } else {
        guess.clamp_to(-T::MAX, upper)
    };
    let mut best = DiodeSolution {
        x,
        iterations: 0,
        residual: T::MAX,
        converged: false,
    };
    let mut iteration: u8 = 0;
    while iteration < MAX_ITERATIONS {
        iteration += 1;
        let (e, de) = exp_table::exp_with_derivative(x);
        let ae = a * e;
        let f = ae + b * x - c;
        let scale = ae + (b * x).abs() + c.abs();
        let residual = if scale > T::ZERO {
            f.abs() / scale
        } else {
            T::ZERO
        };
        best = DiodeSolution {
            x,
            iterations: iteration,
            residual,
            converged: residual <= tol,
        };
        if best.converged {
            break;
        }
        if f > T::ZERO {
            hi = x;
        } else {
            lo = x;
        }
        let mut next = x - f / (a * de + b);
        if f < T::ZERO && next - x > T::from_f64(2.0) {
            let headroom = c - b * x;
            if headroom > T::ZERO {
                next = next.min((headroom / a).ln());
            }
        }
        if !(next > lo && next < hi) {
            next = if lo > -T::MAX {
                T::from_f64(0.5) * (lo + hi)
            } else {
                // No finite lower bound yet: step far left but stay finite.
                hi - (hi.abs() + T::ONE)
            };
        }
        x = next;
    }
    best
}
