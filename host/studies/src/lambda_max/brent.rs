//! Brent's zero finder on g(Λ), over a bracket with g(lo) ≥ 0 > g(hi).

use deg_sim::error::HostError;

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
        (d, e) = next_step((a, fa), (b, fb), (c, fc), xm, tol1, (d, e));
        a = b;
        fa = fb;
        b += if d.abs() > tol1 { d } else { tol1.copysign(xm) };
        fb = g(b)?;
    }
}

/// Brent's next step from b and the step before it, (d, e): inverse quadratic interpolation
/// through a, b and c (the secant when a = c) where the last steps shrank fast enough and
/// the interpolant stays well inside the bracket [b, c], bisection (xm = (c − b)/2) otherwise.
fn next_step(
    (a, fa): Bound,
    (b, fb): Bound,
    (c, fc): Bound,
    xm: f64,
    tol1: f64,
    (d, e): (f64, f64),
) -> (f64, f64) {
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
            (p / q, d)
        } else {
            (xm, xm)
        }
    } else {
        (xm, xm)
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
}
