//! Contour lines by marching squares on the nodes of a grid, with linear interpolation along the
//! cell edges (in drawing coordinates); a saddle cell is resolved by the mean of its four
//! corners. Cells with a value that is not finite break the contours.

/// A contour segment in drawing coordinates.
pub type Segment = ((f64, f64), (f64, f64));

/// The marching-squares segments of the level `c` over nodes (`cx`, `cy`) (drawing
/// coordinates) with values `z[j][i]`.
pub fn contour(cx: &[f64], cy: &[f64], z: &[Vec<f64>], c: f64) -> Vec<Segment> {
    let mut out = vec![];
    for j in 0..cy.len().saturating_sub(1) {
        for i in 0..cx.len().saturating_sub(1) {
            let corners = [
                (cx[i], cy[j], z[j][i]),
                (cx[i + 1], cy[j], z[j][i + 1]),
                (cx[i + 1], cy[j + 1], z[j + 1][i + 1]),
                (cx[i], cy[j + 1], z[j + 1][i]),
            ];
            if corners.iter().any(|p| !p.2.is_finite()) {
                continue;
            }
            let above = corners.map(|p| p.2 >= c);
            // Crossing on edge k (corner k → corner k+1), if any.
            let cross = |k: usize| -> Option<(f64, f64)> {
                let (a, b) = (corners[k], corners[(k + 1) % 4]);
                if above[k] == above[(k + 1) % 4] {
                    return None;
                }
                let t = (c - a.2) / (b.2 - a.2);
                Some((a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1)))
            };
            let e: Vec<(usize, (f64, f64))> =
                (0..4).filter_map(|k| cross(k).map(|p| (k, p))).collect();
            match e.len() {
                2 => out.push((e[0].1, e[1].1)),
                4 => {
                    let centre = corners.iter().map(|p| p.2).sum::<f64>() / 4.0;
                    let p = |k: usize| e[k].1;
                    if (centre >= c) == above[0] {
                        // The region of corner 0 joins corner 2 through the centre: the
                        // contours cut off corners 1 (edges 0, 1) and 3 (edges 2, 3).
                        out.push((p(0), p(1)));
                        out.push((p(2), p(3)));
                    } else {
                        out.push((p(3), p(0)));
                        out.push((p(1), p(2)));
                    }
                }
                _ => {}
            }
        }
    }
    out
}

/// Cell edges in drawing coordinates: halfway between nodes, half a step beyond the ends.
pub fn edges(c: &[f64]) -> Vec<f64> {
    let n = c.len();
    if n == 0 {
        return vec![0.0, 1.0];
    }
    if n == 1 {
        return vec![c[0] - 0.5, c[0] + 0.5];
    }
    let mut e = Vec::with_capacity(n + 1);
    e.push(c[0] - 0.5 * (c[1] - c[0]));
    for k in 0..n - 1 {
        e.push(0.5 * (c[k] + c[k + 1]));
    }
    e.push(c[n - 1] + 0.5 * (c[n - 1] - c[n - 2]));
    e
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn contour_of_a_plane_is_a_straight_line() {
        // z = x + y on a 3 × 3 grid: the level 2 runs from (2, 0) to (0, 2).
        let c = [0.0, 1.0, 2.0];
        let z: Vec<Vec<f64>> = c
            .iter()
            .map(|&y| c.iter().map(|&x| x + y).collect())
            .collect();
        let segs = contour(&c, &c, &z, 1.5);
        assert!(!segs.is_empty());
        for (a, b) in segs {
            assert!((a.0 + a.1 - 1.5).abs() < 1e-12 && (b.0 + b.1 - 1.5).abs() < 1e-12);
        }
    }

    #[test]
    fn saddle_gives_two_segments_and_nan_cells_none() {
        let c = [0.0, 1.0];
        let z = vec![vec![1.0, -1.0], vec![-1.0, 1.0]];
        assert_eq!(contour(&c, &c, &z, 0.0).len(), 2);
        let z = vec![vec![1.0, f64::NAN], vec![-1.0, 1.0]];
        assert!(contour(&c, &c, &z, 0.0).is_empty());
    }
}
