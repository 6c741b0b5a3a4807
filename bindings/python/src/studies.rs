//! `deg.cycle`, `deg.replay` and the points of `deg.sweep`: the host's cases, run as the
//! command line runs them, with the GIL released.

use crate::convert::{columns, host_error, to_python};
use crate::kwargs::{self, Group};
use deg_host::failure_report::{window_envelope, CycleJson};
use deg_host::replay::replay_case;
use deg_scenario::case::Case;
use deg_scenario::scenario::{resolve, DriveKind, Scenario};
use deg_scenario::settings::Settings;
use deg_scenario::trace::{self, TraceLimits};
use deg_sim::progress::Progress;
use deg_sim::report::CycleMetrics;
use deg_sim::request::Grid;
use deg_sim::HostError;
use deg_studies::sweep::{evaluate, PointResult};
use numpy::{AllowTypeChange, PyArrayLike1};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use rayon::prelude::*;
use std::path::Path;

const ALL: &[Group] = &[Group::Model, Group::Drive, Group::Run];

/// cycle(preset=None, **params) -> dict
///
/// The energies of one cycle of the cosine drive, exactly `deg cycle --format json`: the
/// window [window_start_s, window_start_s + 1/f] (default [200, 201] s) on the engine
/// (`engine="core"` or `"reference"`). Keys e_in, e_out, delta_e, e_c, d_diode, d_rs, d_ri,
/// d_viscous, w_mech (kJ/m³ per reference volume V0) and eta (a fraction). `preset` is one
/// of `deg presets` (a row of the paper's tables); `params` override it by name.
#[pyfunction]
#[pyo3(signature = (preset = None, **params))]
pub fn cycle<'py>(
    py: Python<'py>,
    preset: Option<&str>,
    params: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyAny>> {
    let settings = kwargs::settings(preset, params, ALL)?;
    let (metrics, envelope) = py
        .detach(|| -> Result<_, HostError> {
            let case = Case::cosine(&settings)?;
            let outcome = case.run_window(&Progress::hidden())?;
            let metrics =
                CycleMetrics::from_energies(&outcome.windows[0], case.scenario.spec.volume_m3());
            let envelope = window_envelope(&outcome.samples[0])
                .ok_or(deg_sim::error::InternalError::EmptyWindow)?;
            Ok((metrics, envelope))
        })
        .map_err(host_error)?;
    // The same object as `deg cycle --format json`: the metrics, then "envelope".
    to_python(
        py,
        &CycleJson {
            metrics: &metrics,
            envelope,
        },
    )
}

/// The trace CSV text of the arrays, read back by the host's trace reader so that a trace
/// given as arrays is checked exactly as a file is. `{}` prints the shortest text that reads
/// back to the same f64.
fn trace_text(times: &[f64], stretch: &[f64], battery: Option<&[f64]>) -> String {
    let mut text = String::from(if battery.is_some() {
        "time_s,stretch,battery_v\n"
    } else {
        "time_s,stretch\n"
    });
    for (k, (t, s)) in times.iter().zip(stretch).enumerate() {
        text.push_str(&format!("{t},{s}"));
        if let Some(b) = battery {
            text.push_str(&format!(",{}", b[k]));
        }
        text.push('\n');
    }
    text
}

/// A trace error at CSV line n is about sample n − 2 (the header is line 1).
fn at_sample(e: HostError) -> PyErr {
    match e {
        HostError::Input {
            line: Some(l),
            message,
            ..
        } if l >= 2 => PyValueError::new_err(format!("sample {}: {message}", l - 2)),
        other => host_error(other),
    }
}

type Samples<'py> = PyArrayLike1<'py, f64, AllowTypeChange>;

/// The sample times [s] of `len` samples: uniform from t = 0 every `dt_s`, or `times_s`;
/// exactly one of the two must be given.
fn sample_times(
    len: usize,
    dt_s: Option<f64>,
    times_s: Option<&Samples<'_>>,
) -> PyResult<Vec<f64>> {
    match (dt_s, times_s) {
        (Some(dt), None) if dt.is_finite() && dt > 0.0 => {
            Ok((0..len).map(|k| k as f64 * dt).collect())
        }
        (Some(dt), None) => Err(PyValueError::new_err(format!(
            "dt_s = {dt}: expected the samples' spacing in s, finite and > 0"
        ))),
        (None, Some(t)) => Ok(t.as_array().to_vec()),
        _ => Err(PyValueError::new_err(
            "give either dt_s (uniform samples from t = 0) or times_s, not both",
        )),
    }
}

/// The times and the battery voltages (if given) have one value per stretch sample.
fn check_sample_counts(
    stretch_len: usize,
    times_len: usize,
    battery: Option<&[f64]>,
) -> PyResult<()> {
    for (name, len) in [
        ("times_s", times_len),
        ("battery_v", battery.map_or(stretch_len, <[f64]>::len)),
    ] {
        if len != stretch_len {
            return Err(PyValueError::new_err(format!(
                "{name} has {len} samples but stretch has {stretch_len}: expected one per sample"
            )));
        }
    }
    Ok(())
}

/// The replay case of the recorded trace, parsed and checked as `deg replay` parses a file
/// (its limits and battery ramp from `scenario`).
fn trace_case(
    scenario: Scenario,
    times: &[f64],
    stretch: &[f64],
    battery: Option<&[f64]>,
) -> PyResult<Case> {
    let o = &scenario.spec.options;
    let limits = TraceLimits {
        stretch_min: o.stretch_min,
        stretch_max: o.stretch_max,
        battery_max_v: o.battery_max_v,
    };
    let text = trace_text(times, stretch, battery);
    let ramp = (scenario.drive.battery_v, scenario.drive.ramp_s);
    let trace =
        trace::parse(Path::new("stretch"), text.as_bytes(), &limits, ramp).map_err(at_sample)?;
    // The same floor as `deg replay`: a trace sampled far more coarsely than its cycles is
    // refused; the warning above the floor is not raised in Python.
    let (t, y) = trace.excitation.stretch.samples();
    let notes = deg_scenario::preflight::trace_resolution(t, y, scenario.dt_s)
        .map_err(host_error)?
        .into_iter()
        .collect();
    Ok(Case {
        scenario,
        drive: deg_scenario::case::Drive::Trace(trace),
        notes,
    })
}

/// replay(stretch, dt_s=None, times_s=None, battery_v=None, **params) -> dict
///
/// `deg replay` of a recorded stretch, on the core or (`engine="reference"`) the reference: `stretch` [–] sampled every `dt_s` [s] from t = 0, or
/// at `times_s` [s]; `battery_v` [V] per sample (else the battery ramps to `battery_v` of the
/// params over `ramp_s`). The core steps at its `dt_s` setting (default 1 ms) through the
/// trace's monotone cubic interpolant. Returns {"series": the columns of the time series
/// from t = 0 (as `deg run`), "cycles": the detected cycles as `deg replay --format json`}.
#[pyfunction]
#[pyo3(signature = (stretch, dt_s = None, times_s = None, battery_v = None, **params))]
pub fn replay<'py>(
    py: Python<'py>,
    stretch: Samples<'py>,
    dt_s: Option<f64>,
    times_s: Option<Samples<'py>>,
    battery_v: Option<Samples<'py>>,
    params: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    let settings = kwargs::settings(None, params, ALL)?;
    let stretch = stretch.as_array().to_vec();
    let times = sample_times(stretch.len(), dt_s, times_s.as_ref())?;
    let battery = battery_v.map(|b| b.as_array().to_vec());
    check_sample_counts(stretch.len(), times.len(), battery.as_deref())?;
    let scenario = resolve(&settings, DriveKind::Trace).map_err(host_error)?;
    let case = trace_case(scenario, &times, &stretch, battery.as_deref())?;
    let steps = case.steps().map_err(host_error)?;
    let grid = Grid {
        start: 0,
        end: steps,
        every: 1,
    };
    let (outcome, rows, _) = py
        .detach(|| replay_case(&case, steps, vec![grid], &Progress::hidden()))
        .map_err(host_error)?;
    let cycles = PyList::empty(py);
    for row in &rows {
        cycles.append(to_python(py, row)?)?;
    }
    let out = PyDict::new(py);
    out.set_item(
        "series",
        columns(py, &outcome.samples[0], case.scenario.spec.branches.len())?,
    )?;
    out.set_item("cycles", cycles)?;
    Ok(out)
}

fn point_dict<'py>(py: Python<'py>, r: &PointResult) -> PyResult<Bound<'py, PyAny>> {
    let d = to_python(py, &r.metrics)?;
    d.set_item("min_stress_pa", r.min_stress_pa)?;
    Ok(d)
}

/// The settings of every point (its dict on top of `params`), each resolved as `deg cycle`
/// would, so that a bad value fails before anything runs, naming the point.
fn point_settings(
    points: &[Bound<'_, PyDict>],
    preset: Option<&str>,
    params: Option<&Bound<'_, PyDict>>,
) -> PyResult<Vec<Settings>> {
    let base = kwargs::settings(preset, params, ALL)?;
    let mut cases = Vec::with_capacity(points.len());
    for (i, p) in points.iter().enumerate() {
        let top = kwargs::settings(None, Some(p), ALL)?;
        let s = base.clone().overlay(top);
        Case::cosine(&s)
            .and_then(|c| c.window())
            .map_err(|e| PyValueError::new_err(format!("point {i} ({p}): {}", host_error(e))))?;
        cases.push(s);
    }
    Ok(cases)
}

/// check_points(points, preset=None, **params) -> None
///
/// Resolves every point of a sweep without running it: ValueError naming the first bad one.
#[pyfunction]
#[pyo3(signature = (points, preset = None, **params))]
pub fn check_points(
    points: Vec<Bound<'_, PyDict>>,
    preset: Option<&str>,
    params: Option<&Bound<'_, PyDict>>,
) -> PyResult<()> {
    point_settings(&points, preset, params).map(|_| ())
}

/// sweep_points(points, threads=None, preset=None, **params) -> list[dict]
///
/// `deg.sweep`'s work: one `deg cycle` case per dict of `points` (its settings on top of
/// `params`), run in parallel on `threads` threads (default: every core), the GIL released.
/// Each result has the keys of `cycle` and min_stress_pa (min(S1, S2) over the window, Pa).
/// Every point is resolved before any runs, so a bad value fails at once naming the point.
#[pyfunction]
#[pyo3(signature = (points, threads = None, preset = None, **params))]
pub fn sweep_points<'py>(
    py: Python<'py>,
    points: Vec<Bound<'py, PyDict>>,
    threads: Option<usize>,
    preset: Option<&str>,
    params: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyList>> {
    let cases = point_settings(&points, preset, params)?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads.unwrap_or(0))
        .build()
        .map_err(|e| PyValueError::new_err(format!("threads: {e}")))?;
    let results: Vec<Result<PointResult, HostError>> =
        py.detach(|| pool.install(|| cases.par_iter().map(evaluate).collect()));
    let out = PyList::empty(py);
    for r in results {
        out.append(point_dict(py, &r.map_err(host_error)?)?)?;
    }
    Ok(out)
}
