//! `deg compare [TRACE.csv]`: the core against the reference on the same case.

use super::args::{si_number, ScenarioArgs};
use super::replay::detect_cycles;
use super::replay_edges::{spans, Span};
use super::run::{draw_plots, engine_label};
use super::{emit, json_text, print_warnings, Format};
use clap::Args;
use deg_plot::plot::Series;
use deg_scenario::case::{cycle_windows, Case, Drive};
use deg_scenario::preflight::{check_work, rounded, Work};
use deg_sim::core_run;
use deg_sim::error::{CompareError, HostError};
use deg_sim::number::{derived, number};
use deg_sim::progress::Progress;
use deg_sim::record::Sample;
use deg_sim::report::{format_metric, KEYS, LABELS};
use deg_sim::simulation::{self, Grid, Outcome, Request, StepRange};
use deg_studies::compare::{compare, Comparison};
use deg_studies::compare_envelope::{envelope_pairs, EnvelopePair};

/// `deg compare --format json`: the comparison, then `"envelope"`, the failure margins of each
/// compared cycle on both engines.
#[derive(serde::Serialize)]
struct CompareJson<'a> {
    #[serde(flatten)]
    cmp: &'a Comparison,
    envelope: &'a [EnvelopePair],
}
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

const AFTER: &str = "Per cycle: |core − ref|/|ref| of every energy and of η (an energy whose \
reference value is below 1e-9 of the cycle's |E_in| + |E_out| + |W_mech|, such as D_v of HYP, is \
divided by that floor). Waveforms: max|core − ref| / max|ref| of φC, Q and S1 over the compared \
interval, at every core step. The case is the scenario's window [--window-start, + 1/f], or for a \
trace every cycle the core's detector finds after --window-start (errors: the largest over the \
cycles; a trace's partial edges are compared apart). `--format json` prints {\"cycle\": {e_in, …, eta}, \"waveform\": {phi_c, charge, \
stress_1}, \"max_rel_err\": x}.

Examples:
  deg compare --window-start 10                     VC, 1 Hz, cycle [10, 11] s
  deg compare --preset cycle-ve-1hz --max-rel-err 1e-3
  deg compare data/sample-trace.csv --format json
  deg compare --precision f32 --plot cmp/";

// Arguments of `deg compare`. Not a doc comment: clap would make it the help's about over the
// variant's in `Command`, whose flags are built deferred.
#[derive(Args, Debug)]
#[command(after_help = AFTER)]
pub struct CompareArgs {
    /// Compare on this trace (CSV: time_s, stretch[, battery_v]) instead of the cosine drive.
    #[arg(value_name = "TRACE.csv")]
    pub trace: Option<PathBuf>,
    /// The scenario (--engine does not apply: both run).
    #[command(flatten)]
    pub scenario: ScenarioArgs,
    /// Report format.
    #[arg(long, value_enum, default_value = "table", help_heading = "Output")]
    pub format: Format,
    /// Write the report to this file (atomically) instead of stdout.
    #[arg(long, value_name = "PATH", help_heading = "Output")]
    pub out: Option<PathBuf>,
    /// Overlay core and reference (time series over the compared interval, loops of its last
    /// cycle), SVG and PNG, into DIR/ or as PREFIX-NAME.
    #[arg(long, value_name = "DIR_OR_PREFIX", help_heading = "Output")]
    pub plot: Option<PathBuf>,
    /// Exit with status 1 if the largest relative error exceeds this [–] (the report is
    /// printed first).
    #[arg(long, value_name = "X", value_parser = si_number, allow_hyphen_values = true, help_heading = "Output")]
    pub max_rel_err: Option<f64>,
}

/// Runs `deg compare`.
pub fn execute(a: &CompareArgs) -> Result<(), HostError> {
    let case = compared_case(a)?;
    let steps = case.steps()?;
    check_work(&compare_work(&case, steps))?;
    check_args(a)?;
    let dt = case.dt_s();
    let progress = Progress::stderr();
    let spans = compared_windows(&case, steps, &progress)?;
    let windows: Vec<StepRange> = spans.iter().map(|s| s.range).collect();
    let (core, reference) = run_both(&case, steps, &windows, &progress)?;
    let windows_s: Vec<(f64, f64)> = windows.iter().map(|w| w.times(dt)).collect();
    let cmp = compare(
        &windows_s,
        &core.windows,
        &reference.windows,
        &core.samples[0],
        &reference.samples[0],
        case.scenario.spec.volume_m3(),
    )?
    .with_partial(&spans.iter().map(|s| s.partial).collect::<Vec<_>>());
    let last_whole = spans.iter().rev().find(|s| !s.partial).map(|s| s.range);
    if let (Some(target), Some(last)) = (&a.plot, last_whole.or(windows.last().copied())) {
        let span = last.times(dt);
        plot_both(target, &case, span, &core.samples[0], &reference.samples[0])?;
    }
    let margins = envelope_pairs(&windows_s, &core.samples[0], &reference.samples[0]);
    let text = match a.format {
        Format::Json => json_text(&CompareJson {
            cmp: &cmp,
            envelope: &margins,
        })?,
        Format::Csv => csv(&cmp),
        Format::Table => {
            let mut t = table(&case, &cmp, reference.steps);
            super::failure_report::pair_lines(&mut t, &margins);
            t
        }
    };
    emit(a.out.as_deref(), &text)?;
    match a.max_rel_err {
        Some(limit) if cmp.max_rel_err.is_nan() || cmp.max_rel_err > limit => {
            Err(CompareError::Tolerance {
                max_rel_err: cmp.max_rel_err,
                limit,
            }
            .into())
        }
        _ => Ok(()),
    }
}

/// The case to compare: a trace or the cosine drive, without an --engine (both run).
fn compared_case(a: &CompareArgs) -> Result<Case, HostError> {
    let settings = a.scenario.settings()?;
    let case = match &a.trace {
        Some(path) => Case::trace(&settings, path)?,
        None => Case::cosine(&settings)?,
    };
    if case.scenario.engine_from_flag {
        return Err(HostError::Usage(
            "--engine: deg compare runs both the core and the reference".into(),
        ));
    }
    Ok(case)
}

/// Both engines' work before either starts: the core's run (twice on a trace, whose cycles
/// are detected by a first run) and the reference over the same span.
fn compare_work(case: &Case, steps: u64) -> Work {
    let core_runs = match case.drive {
        Drive::Trace(_) => 2.0,
        Drive::Cosine(_) => 1.0,
    };
    let steps = steps as f64;
    let (reference, how) = case.reference_work(steps);
    Work::run(
        core_runs * steps + reference,
        format!(
            "the comparison ({core_runs} core run(s) of {} steps, then the run {how})",
            rounded(steps)
        ),
        "shorten --duration (or the trace), lower --window-start, lengthen --dt or loosen --rtol",
    )
}

/// The core and the reference over the compared cycles, sampled at every core step.
fn run_both(
    case: &Case,
    steps: u64,
    windows: &[StepRange],
    progress: &Progress,
) -> Result<(Outcome, Outcome), HostError> {
    let sc = &case.scenario;
    let (Some(first), Some(last)) = (windows.first(), windows.last()) else {
        return Err(CompareError::NoCycle {
            after_s: sc.window_start_s,
            hysteresis: sc.spec.options.cycle_hysteresis,
        }
        .into());
    };
    let request = Request {
        spec: &sc.spec,
        excitation: case.excitation(),
        dt_s: case.dt_s(),
        steps,
        windows: windows.to_vec(),
        grids: vec![Grid {
            start: first.start,
            end: last.end,
            every: 1,
        }],
        cycles: false,
    };
    let core = core_run::run(&request, sc.precision, progress)?;
    print_warnings(case, &core);
    let reference = simulation::run_reference(&request, sc.rtol, progress)?;
    Ok((core, reference))
}

/// Checks --max-rel-err and the outputs before the run.
fn check_args(a: &CompareArgs) -> Result<(), HostError> {
    if let Some(x) = a.max_rel_err {
        if x < 0.0 {
            return Err(HostError::Usage(format!(
                "--max-rel-err {x}: expected a relative error >= 0"
            )));
        }
    }
    super::run::check_outputs(a.out.as_deref(), a.plot.as_deref())?;
    let mut inputs = a.scenario.inputs();
    inputs.extend(a.trace.as_deref());
    deg_sim::output::check_not_input(a.out.as_deref(), &inputs)
}

/// The windows compared: the cosine's energy window, or a trace's detected cycles with its
/// unfinished edges as partial windows.
fn compared_windows(case: &Case, steps: u64, progress: &Progress) -> Result<Vec<Span>, HostError> {
    Ok(match case.drive {
        Drive::Trace(_) => {
            let cycles = detect_cycles(case, steps, progress)?;
            let from = case.window_start_step();
            spans(&cycle_windows(&cycles, case.dt_s(), from), from, steps)
        }
        Drive::Cosine(_) => vec![Span {
            range: case.window()?,
            partial: false,
        }],
    })
}

/// Draws the core's and the reference's time series, and their loops over [t0, t1].
fn plot_both(
    target: &Path,
    case: &Case,
    (t0, t1): (f64, f64),
    core: &[Sample],
    reference: &[Sample],
) -> Result<(), HostError> {
    let dt = case.dt_s();
    let in_last = |v: &[Sample]| -> Vec<Sample> {
        v.iter()
            .filter(|s| s.t >= t0 - 0.5 * dt && s.t <= t1 + 0.5 * dt)
            .cloned()
            .collect()
    };
    let (core_loop, ref_loop) = (in_last(core), in_last(reference));
    let core_label = engine_label(case);
    draw_plots(
        target,
        case,
        &[
            Series {
                label: &core_label,
                samples: core,
            },
            Series {
                label: "reference",
                samples: reference,
            },
        ],
        &[
            Series {
                label: &core_label,
                samples: &core_loop,
            },
            Series {
                label: "reference",
                samples: &ref_loop,
            },
        ],
    )
}

fn csv(cmp: &Comparison) -> String {
    let mut s = String::from("group,quantity,rel_err\n");
    for (k, v) in KEYS.iter().zip(cmp.cycle.values()) {
        let _ = writeln!(s, "cycle,{k},{v}");
    }
    let w = &cmp.waveform;
    for (k, v) in [
        ("phi_c", w.phi_c),
        ("charge", w.charge),
        ("stress_1", w.stress_1),
    ] {
        let _ = writeln!(s, "waveform,{k},{v}");
    }
    let _ = writeln!(s, "max,max_rel_err,{}", cmp.max_rel_err);
    s
}

fn table(case: &Case, cmp: &Comparison, reference_steps: u64) -> String {
    let sc = &case.scenario;
    let mut s = String::new();
    let n = cmp.cycles.len();
    let (t0, t1) = match (cmp.cycles.first(), cmp.cycles.last()) {
        (Some(f), Some(l)) => (f.window_s.0, l.window_s.1),
        _ => (0.0, 0.0),
    };
    let _ = writeln!(s, "model      {}", sc.model_summary());
    let _ = writeln!(s, "drive      {}", case.drive_label());
    let _ = writeln!(
        s,
        "engines    {} (dt = {} s) against the reference (rtol = {:e}, {reference_steps} steps)",
        engine_label(case),
        number(sc.dt_s),
        sc.rtol
    );
    let (t0, t1) = (derived(t0), derived(t1));
    let partial = cmp.cycles.iter().filter(|c| c.partial).count();
    let of_which = if partial > 0 {
        format!(" ({partial} partial, marked *)")
    } else {
        String::new()
    };
    let _ = writeln!(s, "compared   {n} cycle(s){of_which} in [{t0}, {t1}] s\n");
    let _ = writeln!(
        s,
        "{:<8} {:<6} {:>12} {:>12} {:>10} {:>6}",
        "quantity", "unit", "core", "reference", "rel. error", "cycle"
    );
    let any_whole = cmp.cycles.iter().any(|c| !c.partial);
    error_rows(&mut s, cmp, any_whole);
    let w = &cmp.waveform;
    let _ = writeln!(
        s,
        "\nwaveforms: max|core − ref| / max|ref| over [{t0}, {t1}] s"
    );
    for (name, v) in [("φC", w.phi_c), ("Q", w.charge), ("S1", w.stress_1)] {
        let _ = writeln!(s, "{name:<8} {v:>10.2e}");
    }
    if n > 1 {
        let _ = writeln!(
            s,
            "\n(each row: the cycle, numbered from the first compared, where that quantity's error is largest)"
        );
    }
    partial_lines(&mut s, cmp, any_whole);
    let _ = writeln!(s, "\nmax relative error: {:.3e}", cmp.max_rel_err);
    s
}

/// One row per quantity: its largest error over the whole cycles, with the core's and the
/// reference's values in the cycle it comes from, and that cycle.
fn error_rows(s: &mut String, cmp: &Comparison, any_whole: bool) {
    let values = |c: &deg_sim::report::CycleMetrics| c.values();
    for (i, ((symbol, _, unit), err)) in LABELS.iter().zip(cmp.cycle.values()).enumerate() {
        // The cycle where this quantity's error is largest: core, reference and error of a
        // row all come from it, and the row names it (a whole one, as `cmp.cycle` is).
        let worst = cmp
            .cycles
            .iter()
            .enumerate()
            .filter(|(_, c)| !c.partial || !any_whole)
            .max_by(|a, b| a.1.rel_err.values()[i].total_cmp(&b.1.rel_err.values()[i]));
        let Some((k, w)) = worst else { continue };
        let (c, r) = (values(&w.core)[i], values(&w.reference)[i]);
        let _ = writeln!(
            s,
            "{symbol:<8} {unit:<6} {:>12} {:>12} {err:>10.2e} {:>6}",
            format_metric(i, c),
            format_metric(i, r),
            format!("{}{}", k + 1, if w.partial { "*" } else { "" })
        );
    }
}

/// The partial edges' largest error each, apart (they are not in the errors above while a
/// whole cycle is).
fn partial_lines(s: &mut String, cmp: &Comparison, any_whole: bool) {
    if !any_whole {
        return;
    }
    for (k, c) in cmp.cycles.iter().enumerate().filter(|(_, c)| c.partial) {
        let errors = c.rel_err.values();
        let (i, e) = errors
            .iter()
            .enumerate()
            .fold((0, 0.0f64), |a, (i, &e)| if e > a.1 { (i, e) } else { a });
        let (t0, t1) = (derived(c.window_s.0), derived(c.window_s.1));
        let _ = writeln!(
            s,
            "partial  {}* [{t0}, {t1}] s: largest error {e:.2e} ({}), not in the errors above",
            k + 1,
            LABELS[i].0
        );
    }
}
