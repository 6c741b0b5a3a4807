//! Where a wide line is broken so that its joins stay near the line.
//!
//! plotters strokes a path wider than one pixel as one polygon whose corners are the
//! intersections of the edges offset by half the width w/2 (`polygonize` in plotters-backend).
//! At a vertex of interior angle θ both corners lie w/2 / sin(θ/2) from the vertex; the outer
//! one is capped at 4 · w/2, the inner one is not. A line that turns back almost on itself (a
//! dip narrower than a pixel column, kept by [`crate::decimate::envelope`]) so puts its inner
//! corner up to hundreds of pixels past the turn, out of its panel. Broken at such a vertex,
//! the two pieces end square there instead.

use std::ops::Range;

/// The sharpest turn kept as a join: sin(θ/2) ≥ 1/4, so that the inner corner stays within
/// 4 · w/2 of the vertex, the bound plotters keeps for the outer one. In terms of the interior
/// angle, cos θ ≤ 1 − 2 · (1/4)² = 7/8.
const MAX_COS_INTERIOR: f64 = 7.0 / 8.0;

/// The index ranges of `pixels` (a path in backend pixels) to stroke as separate paths:
/// consecutive ranges share the vertex where the path is broken, at every turn sharper than
/// [`MAX_COS_INTERIOR`]. Repeated pixels are skipped when the turns are measured, as plotters
/// skips them when it strokes the path.
pub fn pieces(pixels: &[(i32, i32)]) -> Vec<Range<usize>> {
    let mut distinct: Vec<usize> = Vec::with_capacity(pixels.len());
    for (i, p) in pixels.iter().enumerate() {
        if distinct.last().is_none_or(|&j| pixels[j] != *p) {
            distinct.push(i);
        }
    }
    let mut out = vec![];
    let mut start = 0;
    for w in distinct.windows(3) {
        if sharp(pixels[w[0]], pixels[w[1]], pixels[w[2]]) {
            out.push(start..w[1] + 1);
            start = w[1];
        }
    }
    out.push(start..pixels.len());
    out
}

/// Whether the path a → b → c turns at b by more than [`MAX_COS_INTERIOR`] allows (a, b, c
/// distinct neighbours).
fn sharp(a: (i32, i32), b: (i32, i32), c: (i32, i32)) -> bool {
    let u = (f64::from(a.0 - b.0), f64::from(a.1 - b.1));
    let v = (f64::from(c.0 - b.0), f64::from(c.1 - b.1));
    let dot = u.0 * v.0 + u.1 * v.1;
    dot > MAX_COS_INTERIOR * u.0.hypot(u.1) * v.0.hypot(v.1)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn broken_at_a_turn_back_only() {
        // A right angle and a straight run are kept; the turn back at index 3 is broken.
        let path = [
            (0, 0),
            (10, 0),
            (10, 10),
            (10, 200),
            (11, 10),
            (11, 10),
            (30, 10),
        ];
        assert_eq!(pieces(&path), vec![0..4, 3..7]);
        assert_eq!(pieces(&path[..3]), vec![0..3]);
        assert_eq!(pieces(&[]), vec![0..0]);
    }
}
