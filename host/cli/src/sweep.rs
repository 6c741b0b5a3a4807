//! `deg sweep`: one cycle's metrics over a grid of one or two parameters, in parallel.

use super::args::ScenarioArgs;
use super::{emit, json_text, note};
use crate::choice::choice;
use clap::{Args, Subcommand, ValueEnum};
use deg_plot::figure;
use deg_plot::plot::target_paths;
use deg_sim::error::HostError;
use deg_sim::progress::Progress;
use deg_studies::sweep::shard::{self, Shard};
use deg_studies::sweep::{self, parse_axis, Quantity, SweepAxis};
use serde::Serialize;
use std::path::PathBuf;

const AFTER: &str = "Every point is a `deg cycle` case: the scenario (preset, files, flags) with \
the swept parameters set on top, run on its engine over its window [--window-start, + 1/f]. Points \
run in parallel (all cores; RAYON_NUM_THREADS limits them).

Axes: NAME=START:STOP:N[:log] (N points, geometric with :log) or NAME=V1,V2,... (numbers take SI \
prefixes). NAME is the flag of any setting that takes one number (frequency, rext, amplitude, \
lambda-o, battery, mu, eps-r, diode-is, window-start, …: the scenario flags below without their \
dashes; the CSV column's name or the scenario key also works), SI units.

Output (CSV, one row per point, x fastest): the swept values, e_in, e_out, delta_e, e_c, d_diode, \
d_rs, d_ri, d_viscous, w_mech (kJ/m³ per V0), eta (a fraction), min_stress_pa (min(S1, S2) over \
the window, Pa), max_field_v_per_m (V/m), max_field_ratio, min_tension_pa (Pa), \
min_stability_margin, max_stretch_ratio (the failure margins over the window, docs/model.md \
§13; --quantity/--metric maps each by that name), window_start_s, window_end_s, engine, error (a failed point's message; its \
values are empty and the exit status is 1). `--format json` prints the same as an array of \
objects.

On a cluster: `--shard K/N` computes the K-th of N disjoint parts of the grid (CSV only, \
no plot), e.g. one per task of a job array, and `deg sweep merge PARTS... --out FILE` joins them \
into exactly the file the whole sweep writes (see docs/scale.md).

Examples:
  deg sweep --x frequency=0.1:10:13:log --y rext=1M:1T:25:log --model ve --steps-per-cycle 200 \\
            --out eta-ve.csv --plot maps/
  deg sweep --x amplitude=0.1:0.9:17 --y lambda-o=1.8,2,3,4 --quantity min-stress --plot maps/
  deg sweep --x rext=1M:1T:31:log --diode no-reverse
  deg sweep --x rext=1M:1T:31:log --shard 2/8 --out part-2.csv
  deg sweep merge part-*.csv --out sweep.csv";

/// Report format of a sweep.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum SweepFormat {
    /// Comma-separated values with a header row.
    Csv,
    /// A JSON array of objects.
    Json,
}

// Arguments of `deg sweep`. Not a doc comment: clap would make it the help's about over the
// variant's in `Command`, whose flags are built deferred.
#[derive(Args, Debug)]
#[command(
    after_help = AFTER,
    args_conflicts_with_subcommands = true,
    subcommand_negates_reqs = true
)]
pub struct SweepArgs {
    /// `merge`: join the parts of a split sweep.
    #[command(subcommand)]
    pub command: Option<SweepCommand>,
    /// The first swept parameter: NAME=START:STOP:N[:log] or NAME=V1,V2,...
    #[arg(long, value_name = "AXIS", value_parser = parse_axis, required = true, help_heading = "Sweep")]
    pub x: Option<SweepAxis>,
    /// The second swept parameter (optional; the heat map needs it).
    #[arg(long, value_name = "AXIS", value_parser = parse_axis, help_heading = "Sweep")]
    pub y: Option<SweepAxis>,
    /// The scenario every point starts from.
    #[command(flatten)]
    pub scenario: ScenarioArgs,
    /// What the heat map (or, for one axis, the line chart) shows.
    #[arg(long, visible_alias = "metric", value_parser = choice::<Quantity>(), default_value = "eta", help_heading = "Output")]
    pub quantity: Quantity,
    /// Report format.
    #[arg(long, value_enum, default_value = "csv", help_heading = "Output")]
    pub format: SweepFormat,
    /// Write the report to this file (atomically) instead of stdout.
    #[arg(long, value_name = "PATH", help_heading = "Output")]
    pub out: Option<PathBuf>,
    /// Draw the heat map with contour lines (two axes) or the curve (one axis) of --quantity,
    /// SVG and PNG, into DIR/ (as sweep-QUANTITY) or as PREFIX-sweep-QUANTITY.
    #[arg(long, value_name = "DIR_OR_PREFIX", help_heading = "Output")]
    pub plot: Option<PathBuf>,
    /// Compute only the K-th of N disjoint parts of the grid (1 <= K <= N; CSV, no plot);
    /// `deg sweep merge` joins the parts into the whole sweep's file.
    #[arg(long, value_name = "K/N", value_parser = Shard::parse, help_heading = "Sweep")]
    pub shard: Option<Shard>,
}

// The subcommands of `deg sweep`. Not a doc comment: clap would make it the parent's about over
// the variant's in `Command`, whose flags are built deferred.
#[derive(Subcommand, Debug)]
pub enum SweepCommand {
    /// Join the parts written by `deg sweep ... --shard K/N` (all N of them, in any order)
    /// into exactly the CSV the unsplit sweep writes.
    #[command(allow_negative_numbers = true)]
    Merge(MergeArgs),
}

/// Arguments of `deg sweep merge`.
#[derive(Args, Debug)]
pub struct MergeArgs {
    /// The part files.
    #[arg(value_name = "PART", required = true)]
    pub parts: Vec<PathBuf>,
    /// Write the joined sweep to this file (atomically) instead of stdout.
    #[arg(long, value_name = "PATH")]
    pub out: Option<PathBuf>,
}

/// Runs `deg sweep merge`.
fn merge(m: &MergeArgs) -> Result<(), HostError> {
    super::run::check_outputs(m.out.as_deref(), None)?;
    let inputs: Vec<&std::path::Path> = m.parts.iter().map(|p| p.as_path()).collect();
    deg_sim::output::check_not_input(m.out.as_deref(), &inputs)?;
    let mut parts = Vec::with_capacity(m.parts.len());
    for p in &m.parts {
        let bytes = deg_scenario::input::read_lines(p, "sweep part")?;
        let text = String::from_utf8(bytes).map_err(|e| {
            HostError::input(
                p,
                None,
                format!(
                    "cannot read the sweep part: invalid UTF-8 at byte {}",
                    e.utf8_error().valid_up_to()
                ),
            )
        })?;
        parts.push((p.clone(), text));
    }
    emit(m.out.as_deref(), &shard::merge(&parts)?)
}

#[derive(Serialize)]
struct JsonPoint {
    x: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    y: Option<f64>,
    #[serde(flatten)]
    metrics: Option<deg_sim::report::CycleMetrics>,
    min_stress_pa: Option<f64>,
    envelope: Option<deg_sim::failure::CycleEnvelope>,
    engine: Option<&'static str>,
    error: Option<String>,
}

/// Runs `deg sweep`.
pub fn execute(a: &SweepArgs) -> Result<(), HostError> {
    if let Some(SweepCommand::Merge(m)) = &a.command {
        return merge(m);
    }
    let x = check_args(a)?;
    super::run::check_outputs(a.out.as_deref(), a.plot.as_deref())?;
    let base = a.scenario.settings()?;
    let case = deg_scenario::case::Case::cosine(&base)?;
    let rows = a.shard.map(|s| s.rows(sweep::point_count(x, a.y.as_ref())));
    // At the base case's steps, before every point is resolved (a grid of 10⁹ points is
    // refused here, not after resolving them all).
    let count = rows
        .as_ref()
        .map_or(sweep::point_count(x, a.y.as_ref()), |r| r.len());
    sweep::check_work(case.cost()?, count)?;
    let points = sweep::run_rows(&base, x, a.y.as_ref(), rows, &Progress::stderr())?;
    emit(a.out.as_deref(), &report(a, x, &points, &case)?)?;
    if let Some(plot) = &a.plot {
        draw(a, x, &points, &case, plot)?;
    }
    finish(a, x, &points)
}

/// The swept axis `--x`, after checking the combination of flags.
fn check_args(a: &SweepArgs) -> Result<&SweepAxis, HostError> {
    let x =
        a.x.as_ref()
            .ok_or_else(|| HostError::Usage("--x: the first swept parameter is required".into()))?;
    if let Some(shard) = &a.shard {
        if a.format != SweepFormat::Csv || a.plot.is_some() {
            return Err(HostError::Usage(format!(
                "--shard {}/{}: a part is written as CSV without a plot (merge the parts, \
                 then plot); drop --format json and --plot",
                shard.index, shard.count
            )));
        }
    }
    if let Some(y) = &a.y {
        if y.param == x.param {
            return Err(HostError::Usage(format!(
                "--y: {} is already swept by --x",
                y.param.name()
            )));
        }
    }
    Ok(x)
}

/// The report in `--format` (a shard's CSV with its label line first).
fn report(
    a: &SweepArgs,
    x: &SweepAxis,
    points: &[sweep::Point],
    case: &deg_scenario::case::Case,
) -> Result<String, HostError> {
    Ok(match a.format {
        SweepFormat::Csv => {
            let table = sweep::csv(points, x, a.y.as_ref());
            match a.shard {
                Some(s) => {
                    let print = shard::fingerprint(&case.scenario, x, a.y.as_ref());
                    let label = s.label(sweep::point_count(x, a.y.as_ref()), print);
                    format!("{label}\n{table}")
                }
                None => table,
            }
        }
        SweepFormat::Json => {
            let rows: Vec<JsonPoint> = points
                .iter()
                .map(|p| JsonPoint {
                    x: p.x,
                    y: p.y,
                    metrics: p.result.as_ref().ok().map(|r| r.metrics),
                    min_stress_pa: p.result.as_ref().ok().map(|r| r.min_stress_pa),
                    envelope: p.result.as_ref().ok().map(|r| r.envelope),
                    engine: p.result.as_ref().ok().map(|r| match r.engine {
                        deg_scenario::settings::Engine::Core => "core",
                        deg_scenario::settings::Engine::Reference => "reference",
                    }),
                    error: p.result.as_ref().err().map(|e| e.to_string()),
                })
                .collect();
            json_text(&rows)?
        }
    })
}

/// Draws the sweep under `plot`: a heat map over (x, y), else a line over x.
fn draw(
    a: &SweepArgs,
    x: &SweepAxis,
    points: &[sweep::Point],
    case: &deg_scenario::case::Case,
    plot: &std::path::Path,
) -> Result<(), HostError> {
    let title = format!(
        "{} over {}{}",
        a.quantity.label(),
        x.param.name(),
        a.y.as_ref()
            .map_or(String::new(), |y| format!(" and {}", y.param.name()))
    );
    let caption = format!("{title}; {}", case.scenario.model_summary());
    let name = format!("sweep-{}", a.quantity.name());
    let (svg, _) = target_paths(plot, &name)?;
    let dir = svg.parent().map(|d| d.to_path_buf()).unwrap_or_default();
    let stem = svg
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or(name);
    let files = match &a.y {
        Some(y) => {
            let map = sweep::heat_map(points, x, y, a.quantity, &caption);
            figure::write(&dir, &stem, &map)?
        }
        None => {
            let pts: Vec<(f64, f64)> = points
                .iter()
                .map(|p| {
                    let v = p.result.as_ref().map_or(f64::NAN, |r| a.quantity.of(r));
                    (p.x, v)
                })
                .collect();
            let line = figure::Line {
                label: a.quantity.label().into(),
                points: pts,
                color: figure::COLORS[0],
                stroke: figure::Stroke::Solid,
                markers: true,
            };
            let label = a.quantity.label();
            let lines = vec![line];
            let mut chart =
                figure::LineChart::fitted(&caption, &x.param.label(), x.log, label, false, lines);
            chart.zero_line = true;
            figure::write(&dir, &stem, &chart)?
        }
    };
    for f in files {
        note(&format!("wrote {}", f.display()));
    }
    Ok(())
}

/// Reports each distinct warning once and every failed point; fails if a point failed.
fn finish(a: &SweepArgs, x: &SweepAxis, points: &[sweep::Point]) -> Result<(), HostError> {
    let failed: Vec<String> = points
        .iter()
        .filter_map(|p| {
            p.result.as_ref().err().map(|e| match p.y {
                Some(y) => format!(
                    "{} = {}, {} = {}: {e}",
                    x.param.name(),
                    deg_sim::number::number(p.x),
                    a.y.as_ref().map_or("", |a| a.param.name()),
                    deg_sim::number::number(y)
                ),
                None => format!("{} = {}: {e}", x.param.name(), deg_sim::number::number(p.x)),
            })
        })
        .collect();
    let mut warned = std::collections::BTreeSet::new();
    for p in points {
        if let Ok(r) = &p.result {
            for w in &r.warnings {
                if warned.insert(w.split(';').next().unwrap_or(w).to_string()) {
                    note(&format!("warning (at least one point): {w}"));
                }
            }
        }
    }
    if failed.is_empty() {
        Ok(())
    } else {
        for f in &failed {
            note(&format!("failed: {f}"));
        }
        Err(HostError::PointsFailed {
            failed: failed.len(),
            total: points.len(),
        })
    }
}
