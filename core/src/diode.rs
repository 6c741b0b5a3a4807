//! The algebraic part of the circuit: the diode's KCL at node N, solved for the diode voltage.
//!
//! With the implicit charge update the node equation becomes one scalar equation in the
//! normalised diode voltage x = φD/(n vT) (see [`crate::Generator`] for how a, b, c arise):
//!
//! f(x) = a·E(x) + b·x − c = 0,  a = Is > 0 (A), b = G·n·vT > 0 (A), c (A),
//!
//! with E the tabulated exponential. f is strictly increasing and convex, so the root is
//! unique. Solving for x rather than for the node voltage keeps the diode current accurate in
//! f32 (docs/model.md §9).
//!
//! The iteration is Newton's, on whichever of two equivalent forms is nearly linear at the
//! current iterate, so that it converges in a few steps from any start:
//! - where the exponential dominates the slope (c − b·x > b, i.e. a·e^x > b near the root),
//!   on the log form g(x) = x − ln((c − b·x)/a) = 0, whose curvature b²/(c − b·x)² is < 1 there;
//!   f = (c − b·x)(e^g − 1), so |g| bounds the relative residual and no exponential is needed;
//! - elsewhere (the linear term dominates) on f itself, with the tabulated exponential.
//!
//! Both forms are increasing and convex, so from the right of the root Newton never overshoots;
//! every iterate is kept inside the bracket [lo, hi] known so far (hi starts at c/b, where
//! f = a·E > 0), by bisection when a step would leave it.
//!
//! At most [`MAX_ITERATIONS`] iterations; stops when the relative residual
//! |f| / (a·E + |b·x| + |c|) is below [`residual_tolerance`].

use crate::exp_table;
use crate::real::Real;

/// The fixed bound on Newton iterations per step.
pub const MAX_ITERATIONS: u8 = 16;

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
    /// Iterations used (each one evaluation of the tabulated exponential or of a logarithm;
    /// 0 when deep reverse bias gives the root in closed form).
    pub iterations: u8,
    /// Relative residual |f| / (a·E + |b·x| + |c|) at the returned x.
    pub residual: T,
    /// `true` if the residual met [`residual_tolerance`] within [`MAX_ITERATIONS`].
    pub converged: bool,
    /// The exponential term a·E(x) at the returned x, A (the diode's forward current): exact
    /// in relative terms even where the linear terms nearly cancel.
    pub exp_term: T,
}

/// Solves a·E(x) + b·x − c = 0 for x, starting from `guess` (e.g. the previous step's root).
///
/// Requires a > 0, b > 0 and finite c (the caller guarantees them); never panics, never NaN
/// for finite inputs. (The step calls [`solve_given_inverse`], which computes its guess only
/// when the iteration runs; this form is for the tests and the firmware's per-piece counts.)
#[cfg(any(test, feature = "internals"))]
pub fn solve<T: Real>(a: T, b: T, c: T, guess: T) -> DiodeSolution<T> {
    solve_from(a, b, c, || guess)
}

/// [`solve`] with the start computed by `guess` only when an iteration needs it (in deep
/// reverse bias, the usual state, the root is found in closed form first).
#[cfg(any(test, feature = "internals"))]
#[inline]
pub fn solve_from<T: Real>(a: T, b: T, c: T, guess: impl FnOnce() -> T) -> DiodeSolution<T> {
    solve_given_inverse(a, b, T::ONE / b, c, guess)
}

/// [`solve_from`] with `inv_b` = 1/b given: the bound c/b is then c·(1/b), a product, so a
/// caller whose b is known before c (the step: b follows from the stretch, c from the charge)
/// keeps the division off the path from c to the root.
#[inline]
pub fn solve_given_inverse<T: Real>(
    a: T,
    b: T,
    inv_b: T,
    c: T,
    guess: impl FnOnce() -> T,
) -> DiodeSolution<T> {
    let upper = c * inv_b;
    if let Some(root) = closed_form(a, c, upper) {
        return root;
    }
    iterate(a, b, c, upper, guess())
}

/// Deep reverse bias (the diode's usual state): at x = c/b < −60 the exponential term is
/// a·e^x < a·e^−60 = a·8.76e-27, so if that is below tol·|c| the root is c/b within the
/// tolerance and no iteration is needed (reported as 0 iterations, residual 0).
#[inline]
fn closed_form<T: Real>(a: T, c: T, upper: T) -> Option<DiodeSolution<T>> {
    if upper < T::from_f64(-60.0)
        && a * T::from_f64(8.76e-27) <= residual_tolerance::<T>() * c.abs()
    {
        Some(DiodeSolution {
            x: upper,
            iterations: 0,
            residual: T::ZERO,
            converged: true,
            exp_term: T::ZERO,
        })
    } else {
        None
    }
}

/// The bracketed Newton iteration from `guess`, `upper` = c/b. One division per iteration
/// (the Newton step); the convergence test is multiplied out (|f| ≤ tol·scale) and the
/// reported residual divided once, at the end.
#[inline(never)]
fn iterate<T: Real>(a: T, b: T, c: T, upper: T, guess: T) -> DiodeSolution<T> {
    let tol = residual_tolerance::<T>();
    let inv_a = T::ONE / a;
    // Deep in reverse bias the root is c/b to within e^−40: start there and stop at once.
    let mut x = if upper < T::from_f64(-40.0) {
        upper
    } else {
        start(a, b, c, inv_a, upper, guess)
    };
    let mut bracket = Bracket::below(upper);
    let mut log_form_usable = true;
    let mut iteration: u8 = 0;
    loop {
        iteration += 1;
        let e = evaluate(a, b, c, inv_a, x, log_form_usable);
        // |f|/scale ≤ tol, multiplied out; scale = 0 (f = 0 at x = 0, c = 0) is converged.
        let converged = e.misfit <= tol * e.scale;
        if converged || iteration >= MAX_ITERATIONS {
            return e.solution(x, iteration, converged);
        }
        if e.log_form && e.step.abs() <= T::from_f64(8.0) * T::EPSILON * x.abs().max(T::ONE) {
            // g cannot resolve further (f32 near its precision): finish on f.
            log_form_usable = false;
        }
        x = bracket.next(x, e.right_of_root, e.step);
    }
}

/// One evaluation of the node equation at x: on the log form where the exponential dominates
/// (and `log_form_usable`), else on f with the tabulated exponential.
#[inline(always)]
fn evaluate<T: Real>(a: T, b: T, c: T, inv_a: T, x: T, log_form_usable: bool) -> Evaluation<T> {
    let headroom = c - b * x;
    // The log form where the exponential dominates near x. Below x = −30 the exponential
    // is below 1e-13 of any admissible slope b (a ≤ 1e-5 A, b ≥ 2.5e-15 A), and g would lose
    // its absolute accuracy (eps·|x|).
    if log_form_usable && headroom > b && x > T::from_f64(-30.0) {
        // g = x − ln(headroom/a), g' = 1 + b/headroom; f = headroom (e^g − 1), f > 0 ⇔ g > 0,
        // and a·e^x = headroom·e^g ≈ headroom (1 + g); |f|/scale ≈ |g|·headroom/scale.
        let g = x - (headroom * inv_a).ln_positive();
        Evaluation {
            log_form: true,
            right_of_root: g > T::ZERO,
            step: g * headroom / (headroom + b),
            misfit: g.abs() * headroom,
            scale: headroom + (b * x).abs() + c.abs(),
            exp_term: headroom * (T::ONE + g),
        }
    } else {
        let (e, de) = exp_table::exp_with_derivative(x);
        let ae = a * e;
        let f = ae + b * x - c;
        Evaluation {
            log_form: false,
            right_of_root: f > T::ZERO,
            step: f / (a * de + b),
            misfit: f.abs(),
            scale: ae + (b * x).abs() + c.abs(),
            exp_term: ae,
        }
    }
}

/// What one evaluation gives: the side of the root, the Newton step x − x_next, the residual
/// as misfit and scale (|f| and the sum of the magnitudes of the terms of f, A) and a·E(x) (A).
struct Evaluation<T> {
    log_form: bool,
    right_of_root: bool,
    step: T,
    misfit: T,
    scale: T,
    exp_term: T,
}

impl<T: Real> Evaluation<T> {
    /// The solution at x with its relative residual misfit/scale (0 where the scale is 0).
    #[inline(always)]
    fn solution(&self, x: T, iterations: u8, converged: bool) -> DiodeSolution<T> {
        DiodeSolution {
            x,
            iterations,
            residual: if self.scale > T::ZERO {
                self.misfit / self.scale
            } else {
                T::ZERO
            },
            converged,
            exp_term: self.exp_term,
        }
    }
}

/// The bracket [lo, hi] around the root known so far; hi starts at the analytic bound c/b,
/// which is not an evaluated point.
struct Bracket<T> {
    lo: T,
    hi: T,
    hi_evaluated: bool,
}

impl<T: Real> Bracket<T> {
    /// (−MAX, upper].
    #[inline(always)]
    fn below(upper: T) -> Self {
        Self {
            lo: -T::MAX,
            hi: upper,
            hi_evaluated: false,
        }
    }

    /// Narrows the bracket by the evaluated x and returns the next iterate: the Newton step
    /// x − `step` where it stays inside, else the midpoint (or, with no finite lower bound yet,
    /// a step far left that stays finite). A Newton step beyond the unevaluated c/b lands on it.
    #[inline(always)]
    fn next(&mut self, x: T, right_of_root: bool, step: T) -> T {
        if right_of_root {
            self.hi = x;
            self.hi_evaluated = true;
        } else {
            self.lo = x;
        }
        let next = x - step;
        if next >= self.hi && !self.hi_evaluated {
            self.hi
        } else if !(next > self.lo && next < self.hi) {
            if self.lo > -T::MAX {
                T::from_f64(0.5) * (self.lo + self.hi)
            } else {
                self.hi - (self.hi.abs() + T::ONE)
            }
        } else {
            next
        }
    }
}

/// Where [`iterate`] starts: the warm start `guess` where it lies left of a closed-form bound
/// on the root, else that bound, so that a step on which the diode starts or stops conducting
/// (its warm start extrapolated from the other regime) starts next to the root.
///
/// The bound is the root of the linearised equation, x_lin = (c − a)/(a + b): e^x ≥ 1 + x gives
/// f(x_lin) = a·(e^x_lin − 1 − x_lin) ≥ 0, so the root is ≤ x_lin, and close to it where x is
/// small. Where x_lin > 1 and c > a, ln(c/a) bounds the root too (a·e^x = c − b·x < c for
/// x > 0) and is the closer one where the exponential carries the current. Both only choose the
/// start; the bracket stays (−MAX, c/b].
#[inline]
fn start<T: Real>(a: T, b: T, c: T, inv_a: T, upper: T, guess: T) -> T {
    let bound = ((c - a) / (a + b)).min(upper);
    if guess < bound {
        guess.max(-T::MAX)
    } else if bound > T::ONE && c > a {
        bound.min((c * inv_a).ln_positive())
    } else {
        bound
    }
}
