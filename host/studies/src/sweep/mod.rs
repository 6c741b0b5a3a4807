//! Many cases at once: one cycle's metrics for every point of a grid over one or two
//! parameters, computed in parallel (rayon) with a progress bar.
//!
//! Each point is an ordinary `deg cycle` case: the base settings (defaults ← preset ← files ←
//! flags) with the swept parameters set on top, resolved and checked like a flag, and run on
//! the scenario's engine over its energy window [window_start, window_start + 1/f] (docs/model.md
//! §6–7). The metrics are those of [`CycleMetrics`] (kJ/m³ per V0, η a fraction) plus the
//! smallest in-plane nominal stress over the window, min(S1, S2) in Pa (sampled at every core
//! step of the window; the reference is sampled at the same times).

mod axis;
mod axis_error;
mod outputs;
pub mod shard;

pub use axis::{parse_axis, spaced, Param, SweepAxis};
pub use axis_error::AxisError;
pub use outputs::{csv, heat_map, Quantity};

use deg_scenario::case::Case;
use deg_scenario::preflight;
use deg_scenario::settings::{Engine, Settings};
use deg_sim::error::HostError;
use deg_sim::failure::CycleEnvelope;
use deg_sim::progress::Progress;
use deg_sim::report::CycleMetrics;
use rayon::prelude::*;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;

/// One case's results (SI inside; metrics at the output edge in kJ/m³).
#[derive(Clone, Debug, PartialEq)]
pub struct PointResult {
    /// The window's metrics: kJ/m³ per V0, η a fraction.
    pub metrics: CycleMetrics,
    /// min(S1, S2) over the window, Pa (< 0: wrinkling).
    pub min_stress_pa: f64,
    /// The worst margin of each failure mode over the window (docs/model.md §13), SI.
    pub envelope: CycleEnvelope,
    /// The energy window, s.
    pub window_s: (f64, f64),
    /// The engine that ran it.
    pub engine: Engine,
    /// Warnings (the core's notable status bits).
    pub warnings: Vec<String>,
}

/// Runs one case (`deg cycle` on these settings) and returns its window's metrics and the
/// smallest in-plane stress over the window.
pub fn evaluate(settings: &Settings) -> Result<PointResult, HostError> {
    let case = Case::cosine(settings)?;
    let window = case.window()?;
    let sc = &case.scenario;
    let outcome = case.run_window(&Progress::hidden())?;
    let min_stress_pa = outcome.samples[0]
        .iter()
        .map(|s| s.stress_1_pa.min(s.stress_2_pa))
        .fold(f64::INFINITY, f64::min);
    let envelope = CycleEnvelope::from_samples(outcome.samples[0].get(1..).unwrap_or(&[]))
        .ok_or_else(|| HostError::from(deg_sim::error::InternalError::EmptyWindow))?;
    let metrics = CycleMetrics::from_energies(&outcome.windows[0], sc.spec.volume_m3());
    deg_sim::finite::check_report(
        &(&metrics, &envelope, min_stress_pa),
        "the point's window",
        Some(&sc.spec),
    )?;
    Ok(PointResult {
        metrics,
        min_stress_pa,
        envelope,
        window_s: window.times(case.dt_s()),
        engine: sc.engine,
        warnings: case.warnings(&outcome),
    })
}

/// `f` over `items` in parallel, in order, with a bar of `items.len()` steps labelled `label`.
pub fn par_map<T: Sync, R: Send>(
    items: &[T],
    progress: &Progress,
    label: &'static str,
    f: impl Fn(&T) -> R + Sync,
) -> Vec<R> {
    let done = AtomicU64::new(0);
    progress.start(items.len() as u64, label);
    let out = items
        .par_iter()
        .map(|item| {
            let r = f(item);
            progress.set(done.fetch_add(1, Ordering::Relaxed) + 1);
            r
        })
        .collect();
    progress.finish();
    out
}

/// One grid point of a sweep.
#[derive(Clone, Debug)]
pub struct Point {
    /// The x value (SI).
    pub x: f64,
    /// The y value (SI), if the sweep has a second axis.
    pub y: Option<f64>,
    /// The case's result, or why it failed.
    pub result: Result<PointResult, Arc<HostError>>,
}

/// Runs `base` with every combination of the axes' values (x varies fastest). The base case
/// and the first point are checked before the parallel run, so that a bad setting is a usage
/// error rather than a grid of failures.
pub fn run(
    base: &Settings,
    x: &SweepAxis,
    y: Option<&SweepAxis>,
    progress: &Progress,
) -> Result<Vec<Point>, HostError> {
    run_rows(base, x, y, None, progress)
}

/// The number of points of the grid.
pub fn point_count(x: &SweepAxis, y: Option<&SweepAxis>) -> usize {
    x.values.len() * y.map_or(1, |a| a.values.len())
}

/// [`run`] of the points `rows` only (indices in the order `run` returns them; all if
/// `None`). Every point of the grid is still checked first, so each part of a split sweep
/// fails the same way.
pub fn run_rows(
    base: &Settings,
    x: &SweepAxis,
    y: Option<&SweepAxis>,
    rows: Option<std::ops::Range<usize>>,
    progress: &Progress,
) -> Result<Vec<Point>, HostError> {
    let ys: Vec<Option<f64>> = match y {
        Some(a) => a.values.iter().map(|&v| Some(v)).collect(),
        None => vec![None],
    };
    let points: Vec<(f64, Option<f64>)> = ys
        .iter()
        .flat_map(|&yv| x.values.iter().map(move |&xv| (xv, yv)))
        .collect();
    let settings_of = |&(xv, yv): &(f64, Option<f64>)| {
        let mut s = base.clone();
        x.param.apply(&mut s, xv, "--x");
        if let (Some(a), Some(v)) = (y, yv) {
            a.param.apply(&mut s, v, "--y");
        }
        s
    };
    // Every point must resolve (values in range, windows inside the runs) before anything
    // runs, and the points to run must fit the work limit.
    let mut steps = Vec::with_capacity(points.len());
    for p in &points {
        let case = Case::cosine(&settings_of(p))?;
        case.window()?;
        steps.push(case.cost()?);
    }
    let (points, steps) = match rows {
        Some(r) => (points[r.clone()].to_vec(), &steps[r]),
        None => (points, &steps[..]),
    };
    check_work(
        steps.iter().sum::<f64>() / steps.len().max(1) as f64,
        steps.len(),
    )?;
    let results = par_map(&points, progress, "sweep", |p| {
        evaluate(&settings_of(p)).map_err(Arc::new)
    });
    Ok(points
        .into_iter()
        .zip(results)
        .map(|((x, y), result)| Point { x, y, result })
        .collect())
}

/// A sweep's work, `points` points of `steps_per_point` core steps on average, checked against
/// the limit ([`preflight::check_work`]).
pub fn check_work(steps_per_point: f64, points: usize) -> Result<(), HostError> {
    preflight::check_work(&preflight::Work::runs(
        steps_per_point,
        points as f64,
        format!("the sweep's {points} points"),
        "use fewer points in --x/--y, lower --window-start, or split it with --shard",
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use deg_scenario::settings::{Origin, RunField};

    #[test]
    fn a_small_sweep_runs_in_parallel_and_writes_csv() {
        let base = Settings::default()
            .with(
                RunField::StepsPerCycle,
                100u32,
                Origin::Flag("--steps-per-cycle"),
            )
            .with(RunField::WindowStart, 5.0, Origin::Flag("--window-start"));
        let x = parse_axis("frequency=1,2").unwrap();
        let y = parse_axis("rext=0.1G,1G").unwrap();
        let points = run(&base, &x, Some(&y), &Progress::hidden()).unwrap();
        assert_eq!(points.len(), 4);
        assert_eq!((points[1].x, points[1].y), (2.0, Some(1e8)));
        for p in &points {
            let r = p.result.as_ref().unwrap();
            assert!(r.metrics.e_out > 0.0 && r.min_stress_pa.is_finite());
        }
        let text = csv(&points, &x, Some(&y));
        assert_eq!(text.lines().count(), 5);
        assert!(text.starts_with("frequency_hz,rext_ohm,e_in,"));
        let map = heat_map(&points, &x, &y, Quantity::Eta, "t");
        assert_eq!(map.z.len(), 2);
        assert!(map.z[1][0].is_finite());
    }

    #[test]
    fn a_bad_value_is_a_usage_error_at_the_axis() {
        let x = parse_axis("rext=-1,1G").unwrap();
        let e = run(&Settings::default(), &x, None, &Progress::hidden()).unwrap_err();
        assert_eq!(e.exit_code(), 2, "{e}");
        assert!(e.to_string().contains("--x"), "{e}");
    }
}
