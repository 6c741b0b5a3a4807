//! `deg run`: simulate the scenario and write its time series.

use super::args::{si_number, ScenarioArgs};
use super::print_warnings;
use clap::{Args, ValueEnum};
use deg_plot::plot::{self, Figures, Series};
use deg_scenario::case::Case;
use deg_sim::error::HostError;
use deg_sim::failure::CycleEnvelope;
use deg_sim::number::derived;
use deg_sim::output;
use deg_sim::progress::Progress;
use deg_sim::record::Sample;
use deg_sim::simulation::{self, Grid, Request, StepRange};
use deg_sim::timeseries;
use std::path::{Path, PathBuf};

const AFTER: &str = "Output columns (SI): t_s, stretch, battery_v, phi_c_v, node_v, charge_c, \
capacitance_f, i_diode_a, i_rs_a, i_load_a, stress_1_pa, stress_2_pa, lambda_v_1..N, \
field_v_per_m, field_ratio, stability_margin, stretch_ratio (the failure margins, docs/model.md \
§13; a cycle that crosses a limit is named in a warning on stderr), flags \
(core status bits: 1 CONDUCTING, 2 FIELD_HIGH, 4 WRINKLING, 8 INPUT_SATURATED, 16 INPUT_INVALID, \
32 DIODE_NOT_CONVERGED, 64 VISCOUS_SATURATED, 128 CYCLE_CLOSED; 0 for the reference).

Examples:
  deg run --out run.csv                           201 s of the paper's case, every 1 ms step
  deg run --every 100 --from 190 --out tail.csv   the last 11 s, every 0.1 s
  deg run --duration 20 --every 10 --plot figs/   figures in figs/ (SVG and PNG)
  deg run --engine reference --duration 5 --every 10";

/// Time-series format.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum SeriesFormat {
    /// CSV with a header row.
    Csv,
}

// Arguments of `deg run`. Not a doc comment: clap would make it the help's about over the
// variant's in `Command`, whose flags are built deferred.
#[derive(Args, Debug)]
#[command(after_help = AFTER)]
pub struct RunArgs {
    /// The scenario.
    #[command(flatten)]
    pub scenario: ScenarioArgs,
    /// Write the time series to this file (atomically) instead of stdout.
    #[arg(long, value_name = "PATH", help_heading = "Output")]
    pub out: Option<PathBuf>,
    /// Which steps are written.
    #[command(flatten)]
    pub series: SeriesArgs,
    /// Time-series format.
    #[arg(long, value_enum, default_value = "csv", help_heading = "Output")]
    pub format: SeriesFormat,
    /// Draw the time series, the λ–S1 loop and the Q–(φC+φRs) loop of the window (or of the
    /// last period) as SVG and PNG: into DIR/ (ending in `/` or existing) or as PREFIX-NAME.
    #[arg(long, value_name = "DIR_OR_PREFIX", help_heading = "Output")]
    pub plot: Option<PathBuf>,
}

// The time-series flags of `deg run` and `deg replay`: which steps are written. Not a doc
// comment: clap would make it the help's about over the variant's in `Command`, whose flags
// are built deferred.
#[derive(Args, Debug)]
pub struct SeriesArgs {
    /// Keep every N-th step of the time series only (decimation; 1 = every step).
    #[arg(long, value_name = "N", default_value_t = 1, value_parser = clap::value_parser!(u64).range(1..), allow_negative_numbers = true, help_heading = "Output")]
    pub every: u64,
    /// Write time-series samples from this time on [s] (default 0).
    #[arg(long, value_name = "S", value_parser = si_number, allow_hyphen_values = true, help_heading = "Output")]
    pub from: Option<f64>,
}

/// The grid of the written series: every `every`-th step from `from` s to the end.
pub fn series_grid(series: &SeriesArgs, dt: f64, steps: u64) -> Result<Grid, HostError> {
    let every = series.every;
    let from = series.from.unwrap_or(0.0);
    if from.is_nan() || from < 0.0 {
        return Err(HostError::Usage(format!(
            "--from {from}: expected a time >= 0 s"
        )));
    }
    let start = (from / dt * (1.0 - 1e-12)).ceil() as u64;
    if start > steps {
        return Err(HostError::Usage(format!(
            "--from {} s is after the end of the run ({} s)",
            deg_sim::number::number(from),
            deg_sim::number::derived(steps as f64 * dt)
        )));
    }
    Ok(Grid {
        start,
        end: steps,
        every,
    })
}

/// Checks that the output file (`--out`) and the figures (`--plot`) can be written, before
/// the run, so that a long run does not end in "cannot write" and one output is not written
/// while the other fails.
pub fn check_outputs(out: Option<&Path>, plot: Option<&Path>) -> Result<(), HostError> {
    if let Some(p) = out {
        output::check_writable(p)?;
    }
    if let Some(p) = plot {
        plot::check_target(p)?;
    }
    Ok(())
}

/// The cycle drawn as loops: the energy window if the run contains it, else the last period.
pub fn loop_range(case: &Case, steps: u64) -> StepRange {
    match case.nominal_window() {
        Some(w) if w.end <= steps => w,
        Some(w) => {
            let len = w.end - w.start;
            StepRange {
                start: steps.saturating_sub(len),
                end: steps,
            }
        }
        None => StepRange {
            start: 0,
            end: steps,
        },
    }
}

/// Draws `series` (time series) and `cycle` (loops) under `target` and lists the files on
/// stderr.
pub fn draw_plots(
    target: &Path,
    case: &Case,
    series: &[Series<'_>],
    cycle: &[Series<'_>],
) -> Result<(), HostError> {
    let (a, b) = match cycle.first().map(|s| s.samples) {
        Some([first, .., last]) => (first.t, last.t),
        _ => (0.0, 0.0),
    };
    let figures = Figures {
        title: case.summary(),
        timeseries: series.to_vec(),
        cycle: cycle.to_vec(),
        cycle_label: format!("cycle [{}, {}] s", derived(a), derived(b)),
        rs_ohm: case.scenario.spec.circuit.rs_ohm,
    };
    for f in plot::draw(target, &figures)? {
        super::note(&format!("wrote {}", f.display()));
    }
    Ok(())
}

/// Writes samples as the time-series CSV to `out` or stdout.
pub fn write_series(
    out: Option<&Path>,
    samples: &[Sample],
    branches: usize,
) -> Result<(), HostError> {
    output::write_output(out, |w| timeseries::write_csv(w, samples, branches))
}

/// Runs `deg run`.
pub fn execute(a: &RunArgs) -> Result<(), HostError> {
    let case = Case::cosine(&a.scenario.settings()?)?;
    let steps = case.steps()?;
    check_outputs(a.out.as_deref(), a.plot.as_deref())?;
    output::check_not_input(a.out.as_deref(), &a.scenario.inputs())?;
    let dt = case.dt_s();
    let mut grids = vec![series_grid(&a.series, dt, steps)?];
    let loops = loop_range(&case, steps);
    if a.plot.is_some() {
        grids.push(Grid {
            start: loops.start,
            end: loops.end,
            every: 1,
        });
    }
    let sc = &case.scenario;
    let request = Request {
        spec: &sc.spec,
        excitation: case.excitation(),
        dt_s: dt,
        steps,
        windows: whole_run_window(&case, steps),
        grids,
        cycles: true,
    };
    let progress = Progress::stderr();
    let outcome = simulation::run(&request, sc.engine, sc.precision, sc.rtol, &progress)?;
    print_warnings(&case, &outcome);
    warn_cycles(&run_cycles(
        &case,
        steps,
        outcome.cycles.clone(),
        &progress,
    )?);
    write_series(
        a.out.as_deref(),
        &outcome.samples[0],
        sc.spec.branches.len(),
    )?;
    if let Some(target) = &a.plot {
        let label = engine_label(&case);
        draw_plots(
            target,
            &case,
            &[Series {
                label: &label,
                samples: &outcome.samples[0],
            }],
            &[Series {
                label: &label,
                samples: &outcome.samples[1],
            }],
        )?;
    }
    Ok(())
}

/// On the reference, one energy window over the whole run, so that the reference's own
/// energies go through the balance check (the core checks its detected cycles; the reference has
/// no detector). It adds no stop to the solver: the run starts at 0 and stops at its end anyway,
/// so the time series is the same.
fn whole_run_window(case: &Case, steps: u64) -> Vec<StepRange> {
    match case.scenario.engine {
        deg_scenario::settings::Engine::Core => vec![],
        deg_scenario::settings::Engine::Reference => vec![StepRange {
            start: 0,
            end: steps,
        }],
    }
}

/// The cycles a run's per-cycle warnings read, on either engine: the core's detector's
/// (`detected` on the core; the reference has no detector, so its run is followed by the core's
/// over the same drive, whose cycles the warnings then name).
pub fn run_cycles(
    case: &Case,
    steps: u64,
    detected: Vec<deg_core::CycleSummary<f64>>,
    progress: &Progress,
) -> Result<Vec<deg_core::CycleSummary<f64>>, HostError> {
    match case.scenario.engine {
        deg_scenario::settings::Engine::Core => Ok(detected),
        deg_scenario::settings::Engine::Reference => {
            super::replay::detect_cycles(case, steps, progress)
        }
    }
}

/// A warning on stderr for every limit the detected cycles crossed (the core's per-cycle
/// envelope, docs/model.md §13): the first cycle that crossed it, with how many did.
pub fn warn_cycles(cycles: &[deg_core::CycleSummary<f64>]) {
    let spans: Vec<(usize, f64, f64, CycleEnvelope)> = cycles
        .iter()
        .enumerate()
        .map(|(i, c)| {
            let e = CycleEnvelope::from_summary(c);
            (i + 1, c.start_s, c.start_s + c.duration_s, e)
        })
        .collect();
    warn_envelopes(&spans);
}

/// [`warn_cycles`] for (cycle number, start s, end s, envelope) of each cycle.
pub fn warn_envelopes(cycles: &[(usize, f64, f64, CycleEnvelope)]) {
    let mut seen: Vec<(String, usize)> = Vec::new();
    for (n, t0, t1, envelope) in cycles {
        let span = format!("cycle {n} [{}, {}] s", derived(*t0), derived(*t1));
        for w in envelope.warnings(&span) {
            let flag = w.split(':').next().unwrap_or("").to_string();
            match seen.iter_mut().find(|s| s.0.starts_with(&flag)) {
                Some(s) => s.1 += 1,
                None => seen.push((w, 1)),
            }
        }
    }
    for (w, n) in seen {
        super::note(&format!(
            "warning: {w} (crossed in {n} of {} cycles)",
            cycles.len()
        ));
    }
}

/// "core (f64)" or "reference".
pub fn engine_label(case: &Case) -> String {
    match case.scenario.engine {
        deg_scenario::settings::Engine::Core => {
            format!("core ({:?})", case.scenario.precision).to_lowercase()
        }
        deg_scenario::settings::Engine::Reference => "reference".into(),
    }
}
