//! `deg control TRACE.csv`: replay a stretch trace with the priming voltage chosen in the loop
//! (the core's model-predictive controller, or a constant voltage) and judge the run by the
//! failure rule.

use super::{emit, json_text, note, Format};
use crate::choice::choice;
use clap::{Args, ValueEnum};
use deg_core::{BreakdownLaw, ControlSettings, Params};
use deg_plot::figure::{self, Line, LineChart, Panels, Stroke, COLORS};
use deg_scenario::si::si_number;
use deg_scenario::trace::{self, TraceLimits};
use deg_sim::control_run::{run_recorded, ControlPoint, ControlTotals, Strategy};
use deg_sim::error::{HostError, OutputError};
use rows::{rows_csv, table};
use serde::Serialize;
use std::path::PathBuf;

mod rows;

const AFTER: &str = "The model is the paper's viscoelastic electrostrictive one (VE, λo and \
Rext as in Table 3) with the core's breakdown law (or --breakdown, --breakdown-strength); the core steps at --dt through the trace's monotone cubic interpolant. A \
battery_v column is ignored (with a warning): the controller or --battery sets the voltage.

The failure rule: breakdown_steps (steps with E >= E_B) = 0, max_field_ratio <= 1.05 × \
--margin, tension_lost_steps (negative in-plane stress) <= 0.1 % of the steps; the table \
says whether the run passes. JSON holds the totals (energies in J for the model's membrane), \
the table and CSV one row per cycle with the chosen voltage. See docs/control.md.

Examples:
  deg trace waves --seed 11 --duration 600 --out waves.csv
  deg control waves.csv
  deg control waves.csv --strategy fixed --battery 3k --format json
  deg control waves.csv --breakdown constant --breakdown-strength 100M
  deg control waves.csv --plot figs/";

/// How the priming voltage is chosen.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum StrategyArg {
    /// The model-predictive controller.
    Mpc,
    /// A constant voltage (--battery).
    Fixed,
}

// Arguments of `deg control`. Not a doc comment: clap would make it the help's about over the
// variant's in `Command`, whose flags are built deferred.
#[derive(Args, Debug)]
#[command(after_help = AFTER)]
pub struct ControlArgs {
    /// The trace (CSV: time_s, stretch).
    #[arg(value_name = "TRACE.csv")]
    pub trace: PathBuf,
    /// How the priming voltage is chosen.
    #[arg(long, value_enum, default_value = "mpc")]
    pub strategy: StrategyArg,
    /// The constant priming voltage of --strategy fixed; the first voltage of mpc [V].
    #[arg(long, value_name = "V", value_parser = si_number)]
    pub battery: Option<f64>,
    /// Largest predicted E/E_B the controller accepts (the rule allows 1.05 × this).
    #[arg(long, value_name = "RATIO", value_parser = si_number, default_value = "0.6")]
    pub margin: f64,
    /// The breakdown law (the core's default: Huang et al.'s thickness–stretch fit,
    /// docs/model.md §13).
    #[arg(long, value_parser = choice::<BreakdownLaw>())]
    pub breakdown: Option<BreakdownLaw>,
    /// The law's strength a: the constant law's E_B, the thickness–stretch law's E_B at
    /// h = h_ref and λ = 1 [V/m].
    #[arg(long, value_name = "V_PER_M", value_parser = si_number)]
    pub breakdown_strength: Option<f64>,
    /// Control and core step [s].
    #[arg(long, value_name = "S", value_parser = si_number, default_value = "1m")]
    pub dt: f64,
    /// Draw stretch, voltage, field ratio and harvested energy against time (SVG and PNG)
    /// into DIR.
    #[arg(long, value_name = "DIR")]
    pub plot: Option<PathBuf>,
    /// Format of the report on stdout.
    #[arg(long, value_enum, default_value = "table")]
    pub format: Format,
}

/// The JSON report: the totals the failure rule judges.
#[derive(Debug, Serialize)]
struct Report {
    strategy: &'static str,
    cycles: u32,
    e_in_j: f64,
    e_out_j: f64,
    delta_e_j: f64,
    max_field_ratio: f64,
    breakdown_steps: u64,
    tension_lost_steps: u64,
}

/// Runs `deg control`.
pub fn execute(a: &ControlArgs) -> Result<(), HostError> {
    let (strategy, settings) = check(a)?;
    // The plot directory is created once the run has succeeded; only its place is checked now.
    if let Some(dir) = a.plot.as_deref().filter(|d| d.exists() && !d.is_dir()) {
        return Err(OutputError::PlotDirectoryTaken {
            path: dir.to_path_buf(),
            dir: dir.to_path_buf(),
        }
        .into());
    }
    let limits = TraceLimits {
        stretch_min: 0.2,
        stretch_max: 20.0,
        battery_max_v: f64::MAX,
    };
    let trace = trace::read(&a.trace, &limits, (0.0, 0.0))?;
    let (t, y) = trace.excitation.stretch.samples();
    let coarse = deg_scenario::preflight::check_replay(t, y, a.dt)?;
    for w in coarse.iter().chain(&trace.warnings) {
        note(&format!("warning: {w}"));
    }
    if trace.excitation.battery.is_some() {
        note("warning: the trace's battery_v column is ignored (the controller sets the voltage)");
    }
    let stretch = |t: f64| trace.excitation.stretch.value(t);
    let every = ((trace.span_s / a.dt) as u64 / 4000).max(1);
    let mut params = Params::<f64, 1>::paper_ve();
    let breakdown = &mut params.options.breakdown;
    breakdown.law = a.breakdown.unwrap_or(breakdown.law);
    breakdown.strength_v_per_m = a.breakdown_strength.unwrap_or(breakdown.strength_v_per_m);
    let run = (strategy, settings);
    let (totals, rows, points) = run_recorded(params, stretch, trace.span_s, run, every)
        .map_err(|e| HostError::Usage(e.to_string()))?;
    if let Some(dir) = &a.plot {
        std::fs::create_dir_all(dir).map_err(|source| OutputError::PlotDirectory {
            path: dir.clone(),
            source,
        })?;
        for file in plot(dir, &points, strategy)? {
            note(&format!("wrote {}", file.display()));
        }
    }
    deg_sim::finite::check_report(
        &(report(strategy, &totals), &rows),
        "deg control's report",
        None,
    )?;
    let text = match a.format {
        Format::Json => json_text(&report(strategy, &totals))?,
        Format::Csv => rows_csv(&rows),
        Format::Table => table(strategy, a.margin, &totals, &rows),
    };
    emit(None, &text)
}

/// The strategy and the controller's settings from the flags, or the flag that is wrong.
fn check(a: &ControlArgs) -> Result<(Strategy, ControlSettings<f64>), HostError> {
    let usage = |flag: &str, v: f64, expected: &str| {
        HostError::Usage(format!("--{flag} must be {expected}, got {v}"))
    };
    if !(a.dt > 0.0 && a.dt <= 0.1) {
        return Err(usage("dt", a.dt, "in (0, 0.1] s"));
    }
    if !(a.margin > 0.0 && a.margin <= 1.0) {
        return Err(usage("margin", a.margin, "in (0, 1]"));
    }
    if let Some(e_b) = a.breakdown_strength.filter(|e| e.is_nan() || *e <= 0.0) {
        return Err(usage("breakdown-strength", e_b, "> 0"));
    }
    let mut settings = ControlSettings {
        field_margin: a.margin,
        ..ControlSettings::default_for_step(a.dt)
    };
    let range = settings.voltage_min_v..=settings.voltage_max_v;
    let strategy = match (a.strategy, a.battery) {
        (_, Some(v)) if !range.contains(&v) => {
            return Err(usage("battery", v, "within [100, 10000] V"));
        }
        (StrategyArg::Fixed, None) => {
            return Err(HostError::Usage(
                "--strategy fixed needs --battery V".into(),
            ));
        }
        (StrategyArg::Fixed, Some(v)) => Strategy::Fixed(v),
        (StrategyArg::Mpc, v) => {
            settings.initial_v = v.unwrap_or(settings.initial_v);
            Strategy::Mpc
        }
    };
    Ok((strategy, settings))
}

fn report(strategy: Strategy, t: &ControlTotals) -> Report {
    Report {
        strategy: strategy.name(),
        cycles: t.cycles,
        e_in_j: t.e_in_j,
        e_out_j: t.e_out_j,
        delta_e_j: t.delta_e_j,
        max_field_ratio: t.max_field_ratio,
        breakdown_steps: t.breakdown_steps,
        tension_lost_steps: t.tension_lost_steps,
    }
}

fn plot(
    dir: &std::path::Path,
    points: &[ControlPoint],
    strategy: Strategy,
) -> Result<Vec<PathBuf>, HostError> {
    let chart = |title: &str, label: &str, y: fn(&ControlPoint) -> f64| {
        let line = Line {
            label: strategy.name().into(),
            points: points.iter().map(|p| (p.time_s, y(p))).collect(),
            color: COLORS[0],
            stroke: Stroke::Solid,
            markers: false,
        };
        LineChart::fitted(title, "t [s]", false, label, false, vec![line])
    };
    let panels = Panels {
        title: format!("deg control ({})", strategy.name()),
        charts: vec![
            chart("stretch", "λ [–]", |p| p.stretch),
            chart("priming voltage", "φo [V]", |p| p.voltage_v),
            chart("field ratio", "E/E_B [–]", |p| p.field_ratio),
            chart("harvested energy", "ΔE [J]", |p| p.delta_e_j),
        ],
        grid: (4, 1),
        size: (1000, 1400),
    };
    figure::write(dir, "control", &panels)
}
