//! `deg paper`: every published number of the paper beside deg's, and the paper's figures.

use super::{emit, json_text, note};
use clap::{Args, ValueEnum};
use deg_scenario::preflight::{check_work, Work, PAPER_WORK_LIMIT_STEPS};
use deg_sim::error::HostError;
use deg_sim::model::PaperModel;
use deg_sim::output;
use deg_sim::progress::Progress;
use deg_studies::paper::{self, rows, Options};
use std::fmt::Write as _;
use std::path::PathBuf;

const AFTER: &str = "Every number of docs/model.md §8 (Tables 3, \
5 and 4, the equal-capacitance efficiencies, the efficiency \
differences, the sign change of η at high Rext, the change of η over f, the dissipations) with \
the paper's value, deg's, the relative difference (deg − paper)/paper, the engine and the reading \
(diode law, window). Alternative readings follow their row (marked ↳; `primary: false` in JSON) \
and state their difference to it. Tables come from the reference solver; the η maps and curves \
from the core (checked against the reference at five points of every map, reported on stderr and \
in DIR/data/core-check.csv). docs/paper-reproduction.md explains every deviation.

With --out DIR: comparison.{txt,json,csv}, the figures as SVG and PNG (loops-0.1hz, loops-1hz, \
dissipation-vs-f, eta-map-{hyp,vc,ve}-{0.50,0.25,0.10}, eta-vs-f-1gohm, eta-vs-rext-1hz[-shockley], \
eta-vs-f-lambda-o, eta-vs-f-uniaxial) and their data as CSV under DIR/data/. Without --out only the \
comparison is computed (no maps, no figures).

`--format json` prints an array of rows {table, case, quantity, unit, paper, deg, rel_diff, engine, \
reading, primary, note, command}: η and its differences in % (pp), energies in kJ/m³, Rext in GΩ.

Examples:
  deg paper --out out/paper            everything (about 1–2 minutes on 2 cores)
  deg paper --format json > rows.json  the comparison only";

/// Report format of `deg paper`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum PaperFormat {
    /// Aligned text, grouped by table.
    Table,
    /// A JSON array of rows.
    Json,
    /// CSV, one row per compared number.
    Csv,
    /// Markdown tables (as in docs/paper-reproduction.md).
    Markdown,
}

// Arguments of `deg paper`. Not a doc comment: clap would make it the help's about over the
// variant's in `Command`, whose flags are built deferred.
#[derive(Args, Debug)]
#[command(after_help = AFTER)]
pub struct PaperArgs {
    /// Write the comparison, the figures and their data into this directory (created).
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Report format on stdout.
    #[arg(long, value_enum, default_value = "table")]
    pub format: PaperFormat,
    /// Core steps per period for the η maps and curves (the core's error on η at 200 is
    /// below 0.02 percentage points, docs/paper-reproduction.md).
    #[arg(long, value_name = "N", default_value_t = 200, value_parser = clap::value_parser!(u32).range(20..=100_000))]
    pub steps_per_cycle: u32,
    /// Map grid: points in f (0.1 … 10 Hz) x points in Rext (1 MΩ … 1 TΩ), geometric.
    #[arg(long, value_name = "NFxNR", default_value = "13x25", value_parser = parse_grid)]
    pub map_grid: (usize, usize),
}

fn parse_grid(text: &str) -> Result<(usize, usize), String> {
    let (a, b) = text
        .split_once(['x', 'X'])
        .ok_or_else(|| format!("`{text}`: expected NFxNR, e.g. 13x25"))?;
    let parse = |s: &str| -> Result<usize, String> {
        s.trim()
            .parse::<usize>()
            .ok()
            .filter(|n| (3..=200).contains(n))
            .ok_or_else(|| format!("`{s}`: expected an integer in 3 … 200"))
    };
    Ok((parse(a)?, parse(b)?))
}

/// The η maps' work before they start, against `deg paper`'s own limit (the part that grows
/// with --map-grid and --steps-per-cycle, checked before the output directory is created): 9 maps of NF × NR points on the core, each run over the window
/// [200, 201] s at its frequency, (200 f + 1)·N steps, f geometric over 0.1 … 10 Hz.
fn check_maps(opts: &Options) -> Result<(), HostError> {
    let (nf, nr) = opts.map_grid;
    let n = f64::from(opts.steps_per_cycle);
    let f = paper::geometric(0.1, 10.0, nf);
    let mean = f.iter().map(|f| (200.0 * f + 1.0) * n).sum::<f64>() / f.len().max(1) as f64;
    let points = 9 * nf * nr;
    check_work(
        &Work::runs(
            mean,
            points as f64,
            format!("the η maps' {points} points ({nf}x{nr} each)"),
            "lower --map-grid or --steps-per-cycle",
        )
        .within(PAPER_WORK_LIMIT_STEPS),
    )
}

/// Runs `deg paper`.
pub fn execute(a: &PaperArgs) -> Result<(), HostError> {
    let started = std::time::Instant::now();
    let opts = Options {
        out: a.out.clone(),
        steps_per_cycle: a.steps_per_cycle,
        map_grid: a.map_grid,
        ..Options::default()
    };
    if opts.out.is_some() {
        check_maps(&opts)?;
    }
    let r = paper::reproduce(&opts, &Progress::stderr())?;
    deg_sim::finite::check_report(&r.rows, "deg paper's comparison", None)?;
    let table = format!(
        "Bortot, Denzer, Menzel & Gei (IJSS 2016) reproduced by deg: paper vs deg, rel diff = (deg − paper)/paper\n{}",
        rows::text_table(&r.rows)
    );
    if let Some(dir) = &a.out {
        for (name, text) in [
            ("comparison.txt", table.clone()),
            ("comparison.json", json_text(&r.rows)?),
            ("comparison.csv", rows::csv(&r.rows)),
        ] {
            let path = dir.join(name);
            output::write_file(&path, |w| w.write_all(text.as_bytes()))?;
        }
        note(&format!(
            "wrote comparison.{{txt,json,csv}} and {} figure and data files to {}",
            r.files.len(),
            dir.display()
        ));
    }
    core_check_note(&r.core_check, a.steps_per_cycle);
    note(&format!(
        "computed in {:.1} s ({:.1} s in total)",
        r.compute_s,
        started.elapsed().as_secs_f64()
    ));
    let text = match a.format {
        PaperFormat::Table => table,
        PaperFormat::Json => json_text(&r.rows)?,
        PaperFormat::Csv => rows::csv(&r.rows),
        PaperFormat::Markdown => rows::markdown(&r.rows),
    };
    emit(None, &text)
}

/// The note on the maps' check against the reference: the largest |Δη| over the checked points.
fn core_check_note(check: &[(PaperModel, f64, f64, f64, f64, f64)], steps_per_cycle: u32) {
    if check.is_empty() {
        return;
    }
    let worst = check.iter().map(|c| (c.4 - c.5).abs()).fold(0.0, f64::max);
    let mut s = format!(
        "core check: η of the maps ({steps_per_cycle} steps/cycle) against the reference at {} points: max |Δη| = {:.4} pp",
        check.len(),
        worst
    );
    if worst.is_nan() {
        let _ = write!(s, " (a run failed)");
    }
    note(&s);
}
