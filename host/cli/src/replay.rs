//! `deg replay TRACE.csv`: drive the model with a recorded stretch; time series and cycles.

use super::args::ScenarioArgs;
use super::replay_edges;
use super::run::{draw_plots, engine_label, series_grid, write_series, SeriesArgs};
use super::{emit, json_text, print_warnings, Format};
use clap::Args;
use deg_core::CycleSummary;
use deg_plot::plot::Series;
use deg_scenario::case::{cycle_windows, Case};
use deg_scenario::settings::Engine;
use deg_sim::core_run;
use deg_sim::cycle_row::battery_sags;
use deg_sim::error::HostError;
use deg_sim::progress::Progress;
use deg_sim::record::Sample;
use deg_sim::report::{cycles_csv, cycles_table, CycleRow};
use deg_sim::simulation::{self, Grid, Outcome, Request, StepRange};
use std::path::{Path, PathBuf};

const AFTER: &str = "Trace format: CSV with a header row; columns time_s [s] and stretch [–], \
optionally battery_v [V] (else the battery ramps to --battery over --ramp). Values finite, time \
strictly increasing, stretch within [--stretch-min, --stretch-max] (default [0.2, 20]), at least \
2 rows. Time is measured from the first row.

The core steps at its fixed --dt (default 1 ms) through the monotone cubic (PCHIP, \
Fritsch–Carlson) interpolant of the trace: C¹, exact at the samples, no overshoot between them. \
The reference integrates the same interpolant. Cycles are found by the core's detector (from \
one minimum of λ to the next, --hysteresis 0.01); those starting at or after --window-start \
(default 0) are reported, energies in kJ/m³ per V0.

Examples:
  deg replay data/sample-trace.csv
  deg replay data/sample-trace.csv --out replay.csv --every 10 --plot figs/
  deg replay my-trace.csv --model ve --dt 0.5m --format json";

// Arguments of `deg replay`. Not a doc comment: clap would make it the help's about over the
// variant's in `Command`, whose flags are built deferred.
#[derive(Args, Debug)]
#[command(after_help = AFTER)]
pub struct ReplayArgs {
    /// The trace (CSV: time_s, stretch[, battery_v]).
    #[arg(value_name = "TRACE.csv")]
    pub trace: PathBuf,
    /// The model and run settings (the drive flags other than --battery/--ramp do not apply).
    #[command(flatten)]
    pub scenario: ScenarioArgs,
    /// Write the time series (CSV, as `deg run`) to this file (atomically).
    #[arg(long, value_name = "PATH", help_heading = "Output")]
    pub out: Option<PathBuf>,
    /// Which steps of the time series are written.
    #[command(flatten)]
    pub series: SeriesArgs,
    /// Format of the cycle table on stdout.
    #[arg(long, value_enum, default_value = "table", help_heading = "Output")]
    pub format: Format,
    /// Draw the time series and the loops of the last cycle (SVG and PNG) into DIR/ or as
    /// PREFIX-NAME.
    #[arg(long, value_name = "DIR_OR_PREFIX", help_heading = "Output")]
    pub plot: Option<PathBuf>,
}

/// Detects the trace's cycles with the core (no samples).
pub fn detect_cycles(
    case: &Case,
    steps: u64,
    progress: &Progress,
) -> Result<Vec<CycleSummary<f64>>, HostError> {
    let sc = &case.scenario;
    let request = Request {
        spec: &sc.spec,
        excitation: case.excitation(),
        dt_s: case.dt_s(),
        steps,
        windows: vec![],
        grids: vec![],
        cycles: true,
    };
    Ok(core_run::run(&request, sc.precision, progress)?.cycles)
}

/// A replay's run: its outcome, the cycle rows and (reference only) the dense samples of the
/// cycles.
pub type Replayed = (Outcome, Vec<CycleRow>, Option<Vec<Sample>>);

/// Runs `deg replay`.
pub fn execute(a: &ReplayArgs) -> Result<(), HostError> {
    let case = Case::trace(&a.scenario.settings()?, &a.trace)?;
    let steps = case.steps()?;
    super::run::check_outputs(a.out.as_deref(), a.plot.as_deref())?;
    let mut inputs = a.scenario.inputs();
    inputs.push(&a.trace);
    deg_sim::output::check_not_input(a.out.as_deref(), &inputs)?;
    let sc = &case.scenario;
    let progress = Progress::stderr();
    let mut grids = Vec::new();
    if a.out.is_some() || a.plot.is_some() {
        grids.push(series_grid(&a.series, case.dt_s(), steps)?);
    }
    let (outcome, rows, cycle_samples) = replay_case(&case, steps, grids, &progress)?;
    print_warnings(&case, &outcome);
    let spans: Vec<_> = rows
        .iter()
        .map(|r| (r.cycle, r.start_s, r.start_s + r.duration_s, r.envelope))
        .collect();
    super::run::warn_envelopes(&spans);
    if let Some(out) = &a.out {
        write_series(Some(out), &outcome.samples[0], sc.spec.branches.len())?;
    }
    if let Some(target) = &a.plot {
        plot_replay(
            target,
            &case,
            &outcome.samples[0],
            &rows,
            cycle_samples.as_deref(),
        )?;
    }
    deg_sim::finite::check_report(&rows, "deg replay's cycles", Some(&sc.spec))?;
    let text = match a.format {
        Format::Json => json_text(&rows)?,
        Format::Csv => cycles_csv(&rows),
        Format::Table => cycles_report(&case, &rows, steps),
    };
    emit(None, &text)
}

/// The time series on `grids`, the cycle rows (from --window-start on) and, for the reference,
/// its dense samples over the cycles: the work of `deg replay` on either engine (the core
/// detects the cycles; the reference integrates the core's cycle windows).
pub fn replay_case(
    case: &Case,
    steps: u64,
    grids: Vec<Grid>,
    progress: &Progress,
) -> Result<Replayed, HostError> {
    match case.scenario.engine {
        Engine::Core => replay_core(case, steps, grids, progress),
        Engine::Reference => replay_reference(case, steps, grids, progress),
    }
}

/// The core's run of the trace: its detector's cycles from --window-start on, and the trace's
/// unfinished edges as partial rows, read from the model at the run's end.
fn replay_core(
    case: &Case,
    steps: u64,
    grids: Vec<Grid>,
    progress: &Progress,
) -> Result<Replayed, HostError> {
    let sc = &case.scenario;
    let dt = case.dt_s();
    let from = case.window_start_step();
    let request = Request {
        spec: &sc.spec,
        excitation: case.excitation(),
        dt_s: dt,
        steps,
        windows: vec![],
        grids,
        cycles: true,
    };
    let outcome = core_run::run(&request, sc.precision, progress)?;
    let volume = sc.spec.volume_m3();
    let mut rows: Vec<CycleRow> = outcome
        .cycles
        .iter()
        .filter(|c| (c.start_s / dt).round() as u64 >= from)
        .map(|c| CycleRow::new(0, c, volume))
        .collect();
    let whole = cycle_windows(&outcome.cycles, dt, from);
    rows.extend(replay_edges::core_edge_rows(
        &outcome, &whole, from, dt, volume,
    ));
    Ok((
        outcome,
        judge_rows(case, replay_edges::numbered(rows)),
        None,
    ))
}

/// The reference's run of the trace over the cycles the core's detector finds and the trace's
/// unfinished edges, sampled densely over them.
fn replay_reference(
    case: &Case,
    steps: u64,
    mut grids: Vec<Grid>,
    progress: &Progress,
) -> Result<Replayed, HostError> {
    let sc = &case.scenario;
    let dt = case.dt_s();
    let cycles = detect_cycles(case, steps, progress)?;
    let from = case.window_start_step();
    let spans = replay_edges::spans(&cycle_windows(&cycles, dt, from), from, steps);
    let windows: Vec<StepRange> = spans.iter().map(|s| s.range).collect();
    let dense = match (windows.first(), windows.last()) {
        (Some(f), Some(l)) => Some(replay_edges::dense(StepRange {
            start: f.start,
            end: l.end,
        })),
        _ => None,
    };
    grids.extend(dense);
    let request = Request {
        spec: &sc.spec,
        excitation: case.excitation(),
        dt_s: dt,
        steps,
        windows: windows.clone(),
        grids,
        cycles: false,
    };
    let outcome = simulation::run_reference(&request, sc.rtol, progress)?;
    let dense_samples = if dense.is_some() {
        outcome.samples.last().cloned()
    } else {
        None
    };
    let samples = dense_samples.as_deref().unwrap_or(&[]);
    let volume = sc.spec.volume_m3();
    let rows = spans
        .iter()
        .zip(&outcome.windows)
        .map(|(s, e)| replay_edges::row(s.range, *e, samples, dt, volume, s.partial))
        .collect();
    let rows = judge_rows(case, replay_edges::numbered(rows));
    Ok((outcome, rows, dense_samples))
}

/// The rows judged against the case's drive: the first one partial if the trace began on a
/// rise, each one's battery steady or not (docs/model.md §6.6, η's domain).
pub fn judge_rows(case: &Case, rows: Vec<CycleRow>) -> Vec<CycleRow> {
    let exc = case.excitation();
    let dt = case.dt_s();
    let hysteresis = case.scenario.spec.options.cycle_hysteresis;
    let at_start = exc.stretch(0.0);
    rows.into_iter()
        .map(|r| {
            let partial = r.partial || r.opens_on_a_rise(at_start, hysteresis, dt);
            let span = (r.start_s, r.start_s + r.duration_s);
            let sags = battery_sags(|t| exc.battery_v(t), span, dt);
            r.judged(partial, sags)
        })
        .collect()
}

/// Draws the time series and the loops of the last whole cycle (of the whole series if none).
fn plot_replay(
    target: &Path,
    case: &Case,
    series: &[Sample],
    rows: &[CycleRow],
    cycle_samples: Option<&[Sample]>,
) -> Result<(), HostError> {
    let dt = case.dt_s();
    let last = rows
        .iter()
        .rev()
        .find(|r| !r.partial)
        .map(|r| (r.start_s, r.start_s + r.duration_s));
    let source: &[Sample] = cycle_samples.unwrap_or(series);
    let cycle: Vec<Sample> = match last {
        Some((t0, t1)) => source
            .iter()
            .filter(|s| s.t >= t0 - 0.5 * dt && s.t <= t1 + 0.5 * dt)
            .cloned()
            .collect(),
        None => series.to_vec(),
    };
    let label = engine_label(case);
    draw_plots(
        target,
        case,
        &[Series {
            label: &label,
            samples: series,
        }],
        &[Series {
            label: &label,
            samples: &cycle,
        }],
    )
}

/// The table of `deg replay`: the drive, model and engine, then the cycles.
fn cycles_report(case: &Case, rows: &[CycleRow], steps: u64) -> String {
    let sc = &case.scenario;
    let mut t = format!(
        "drive   {}\nmodel   {}\nengine  {}, dt = {} s, {steps} steps\n\n",
        case.drive_label(),
        sc.model_summary(),
        engine_label(case),
        deg_sim::number::number(case.dt_s())
    );
    if rows.is_empty() {
        t.push_str(&format!(
            "no complete cycle detected after {} s (a cycle runs from one minimum of λ to the next; hysteresis {})\n",
            sc.window_start_s, sc.spec.options.cycle_hysteresis
        ));
    } else {
        t.push_str(&cycles_table(rows));
    }
    t
}
