//! Decimation of a long series for drawing: per pixel column, the first, lowest, highest and
//! last point, in their order along the series, so the drawn line keeps the envelope of the
//! signal in every column (taking every k-th point instead aliases a fast oscillation into a
//! beat pattern that is not in the signal).

/// The column of `x` among `columns` equal columns over [x0, x1] (0 … columns − 1).
pub fn column(x: f64, (x0, x1): (f64, f64), columns: usize) -> usize {
    if x1 <= x0 || columns <= 1 {
        return 0;
    }
    let c = ((x - x0) / (x1 - x0) * columns as f64).floor();
    (c.max(0.0) as usize).min(columns - 1)
}

/// The points of `points` (finite, x non-decreasing) that keep its min/max envelope over
/// `columns` pixel columns: at most four per column. A series with at most four points per
/// column, or whose x decreases somewhere (a loop), is returned whole.
pub fn envelope(points: &[(f64, f64)], columns: usize) -> Vec<(f64, f64)> {
    let columns = columns.max(1);
    let monotone = points.windows(2).all(|w| w[1].0 >= w[0].0);
    if points.len() <= 4 * columns || !monotone {
        return points.to_vec();
    }
    let span = (points[0].0, points[points.len() - 1].0);
    let mut kept: Vec<usize> = Vec::with_capacity(4 * columns);
    let mut start = 0;
    while start < points.len() {
        let c = column(points[start].0, span, columns);
        let mut end = start + 1;
        while end < points.len() && column(points[end].0, span, columns) == c {
            end += 1;
        }
        keep_extremes(&points[start..end], start, &mut kept);
        start = end;
    }
    kept.iter().map(|&i| points[i]).collect()
}

/// Appends the indices (offset by `base`) of the first, lowest, highest and last point of
/// `run`, in order and without repeats.
fn keep_extremes(run: &[(f64, f64)], base: usize, out: &mut Vec<usize>) {
    let mut lo = 0;
    let mut hi = 0;
    for (i, p) in run.iter().enumerate() {
        if p.1 < run[lo].1 {
            lo = i;
        }
        if p.1 > run[hi].1 {
            hi = i;
        }
    }
    let mut picks = [0, lo.min(hi), lo.max(hi), run.len() - 1];
    picks.sort_unstable();
    let mut last = None;
    for i in picks {
        if last != Some(i) {
            out.push(base + i);
            last = Some(i);
        }
    }
}
