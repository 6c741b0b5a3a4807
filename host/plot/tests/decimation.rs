//! Decimating a long series to its min/max envelope per pixel column keeps, in every column,
//! exactly the signal's extremes: a fast oscillation under a slow envelope is drawn as its
//! envelope, not as a beat pattern.

use deg_plot::figure::{column, envelope};
use std::f64::consts::TAU;

/// 200 000 samples over 10 s of a 997 Hz carrier under a 0.2 Hz envelope.
fn signal() -> Vec<(f64, f64)> {
    let n = 200_000;
    (0..n)
        .map(|i| {
            let t = 10.0 * i as f64 / (n - 1) as f64;
            let a = 1.0 + 0.5 * (TAU * 0.2 * t).sin();
            (t, a * (TAU * 997.0 * t).sin())
        })
        .collect()
}

/// (min, max) of y per column.
fn extremes(points: &[(f64, f64)], span: (f64, f64), columns: usize) -> Vec<(f64, f64)> {
    let mut out = vec![(f64::INFINITY, f64::NEG_INFINITY); columns];
    for &(x, y) in points {
        let c = &mut out[column(x, span, columns)];
        *c = (c.0.min(y), c.1.max(y));
    }
    out
}

#[test]
fn the_envelope_keeps_every_columns_extremes() {
    let s = signal();
    let columns = 800;
    let drawn = envelope(&s, columns);
    assert!(drawn.len() <= 4 * columns, "{} points", drawn.len());
    let span = (0.0, 10.0);
    let want = extremes(&s, span, columns);
    let got = extremes(&drawn, span, columns);
    assert_eq!(got, want);
    // The drawn points are samples of the signal, in order.
    assert!(drawn.windows(2).all(|w| w[1].0 > w[0].0));
    // The extremes follow the slow envelope 1 ± 0.5 (the carrier's peaks are resolved to
    // within its sampling: 20 000 samples/s of a 997 Hz sine reach 0.9999 of its peak).
    for (c, (lo, hi)) in got.iter().enumerate() {
        let t = (c as f64 + 0.5) * 10.0 / columns as f64;
        let a = 1.0 + 0.5 * (TAU * 0.2 * t).sin();
        assert!(
            (hi - a).abs() < 0.02 && (lo + a).abs() < 0.02,
            "column {c}: {lo} {hi} vs ±{a}"
        );
    }
}

#[test]
fn every_kth_point_would_alias() {
    // The decimation this replaced: every k-th point to at most 4000. Its per-column extremes
    // miss the envelope by far, which the test above would catch.
    let s = signal();
    let stride = s.len().div_ceil(4000);
    let strided: Vec<(f64, f64)> = s.iter().copied().step_by(stride).collect();
    let columns = 800;
    let got = extremes(&strided, (0.0, 10.0), columns);
    let want = extremes(&s, (0.0, 10.0), columns);
    let worst = got
        .iter()
        .zip(&want)
        .map(|(g, w)| (g.1 - w.1).abs().max((g.0 - w.0).abs()))
        .fold(0.0, f64::max);
    assert!(worst > 0.5, "strided worst miss {worst}");
}

#[test]
fn short_series_and_loops_are_kept_whole() {
    let short: Vec<(f64, f64)> = (0..100).map(|i| (i as f64, (i as f64).sin())).collect();
    assert_eq!(envelope(&short, 50), short);
    let lp: Vec<(f64, f64)> = (0..10_000)
        .map(|i| {
            let p = TAU * i as f64 / 10_000.0;
            (p.cos(), p.sin())
        })
        .collect();
    assert_eq!(envelope(&lp, 100), lp);
}
