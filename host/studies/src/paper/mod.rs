//! The paper reproduction: every published number of docs/model.md §8 beside deg's, with
//! the relative difference, the engine and the reading (diode law, window) that produced it,
//! and the paper's figures (loops, dissipations, η maps and curves).
//!
//! # Engines
//! Every tabulated number comes from the reference solver (adaptive BDF, rtol 1e-10 for the
//! energy tables, 1e-8 for the searches of Λmax and of the sign change of η). The η(f, Rext)
//! maps and the η curves come from the core (f64, 200 steps per period by default), whose
//! error against the reference is measured on every run at five points of every map and
//! reported ([`Reproduction::core_check`]); quantities read off the curves (the change of η
//! over f, the range of the efficiency differences over f) say so in their engine.
//!
//! # Readings
//! The paper's own: the cycle after 200 s (docs/model.md §7; [200, 200 + T] at the tables' 0.1 and
//! 1 Hz, at other f the cycle from the first minimum of λ at or after 200 s,
//! [`cases::PaperCase::window_start`]), derived evolution law, substituted VE stress (§5), the diode without reverse current for the energy tables and the Shockley law
//! for the equal-capacitance efficiencies (§4). Each row names its reading; rows marked
//! alternative (`primary: false`) recompute it under another one (the other diode law, the
//! stabilised window [900, 900 + T], the consistent stress, …) so that every deviation from
//! the paper is backed by a number deg computes.
//!
//! # Work
//! Everything is registered first ([`Registry`]), then computed in one batch on all cores,
//! longest jobs first ([`plan`]), then turned into rows and figures.

pub mod cases;
pub mod equal_cap;
mod error;
pub mod figures;
mod jobs;
pub mod number;
pub mod plan;
pub mod printed;
pub mod published;
mod registry;
pub mod rows;
pub mod table;

pub use error::PaperError;
pub use jobs::{
    evaluate, sample_loops, search_lambda, sign_change, LambdaSpec, LoopSpec, Root, RootSpec,
};
pub use registry::{LambdaId, LoopId, Registry, RootId, RunId};

use crate::sweep;
use deg_sim::error::{HostError, OutputError};
use deg_sim::model::PaperModel;
use deg_sim::progress::Progress;
use std::path::PathBuf;

/// What `deg paper` computes.
#[derive(Clone, Debug, PartialEq)]
pub struct Options {
    /// Write figures and data files here (`None`: the comparison only, no maps or figures).
    pub out: Option<PathBuf>,
    /// Core steps per period for the maps and curves.
    pub steps_per_cycle: u32,
    /// Map grid: points in f (0.1 … 10 Hz) and in Rext (1 MΩ … 1 TΩ), both geometric.
    pub map_grid: (usize, usize),
    /// Points of the η curves over f (0.1 … 10 Hz) and over Rext (1 MΩ … 1 TΩ).
    pub curve_points: (usize, usize),
    /// Width of the final bracket of the Λmax searches.
    pub lambda_tol: f64,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            out: None,
            steps_per_cycle: 200,
            map_grid: (13, 25),
            curve_points: (25, 31),
            lambda_tol: 1e-4,
        }
    }
}

/// The amplitudes of the maps and curves (paper: Λ = 0.5, 0.25, 0.1).
pub const AMPLITUDES: [f64; 3] = [0.5, 0.25, 0.1];
/// The models in the paper's order.
pub const MODELS: [PaperModel; 3] = [PaperModel::Hyp, PaperModel::Vc, PaperModel::Ve];

/// `n` geometric values from `a` to `b`.
pub fn geometric(a: f64, b: f64, n: usize) -> Vec<f64> {
    sweep::spaced(a, b, n, true)
}

/// What a reproduction produced.
#[derive(Clone, Debug, Default)]
pub struct Reproduction {
    /// The comparison rows, in the order of docs/model.md §8.
    pub rows: Vec<rows::Row>,
    /// The core against the reference at the map check points: (model, Λ, f, Rext, η_core,
    /// η_ref), η in %.
    pub core_check: Vec<(PaperModel, f64, f64, f64, f64, f64)>,
    /// Files written.
    pub files: Vec<PathBuf>,
    /// Wall time of the computations, s.
    pub compute_s: f64,
}

/// The work of `deg paper` before any run, `work` core steps for everything registered (the
/// tables on the reference, the curves and with `--out` the maps on the core), held against its
/// own limit, [`deg_scenario::preflight::PAPER_WORK_LIMIT_STEPS`]: its fixed defaults alone
/// exceed the shared one.
fn check_work(work: f64) -> Result<(), HostError> {
    use deg_scenario::preflight::{self, Work, PAPER_WORK_LIMIT_STEPS};
    preflight::check_work(
        &Work::run(
            work,
            "deg paper's runs",
            "lower --map-grid or --steps-per-cycle",
        )
        .within(PAPER_WORK_LIMIT_STEPS),
    )
}

/// Computes the comparison (and with `opts.out` the figures and data files).
pub fn reproduce(opts: &Options, progress: &Progress) -> Result<Reproduction, HostError> {
    if let Some(dir) = &opts.out {
        std::fs::create_dir_all(dir).map_err(|source| OutputError::CreateDirectory {
            path: dir.clone(),
            source,
        })?;
        // Fail now, not after the run, if nothing can be written there.
        deg_sim::output::check_writable(&dir.join("comparison.txt"))?;
    }
    let mut reg = Registry::default();
    let row_ids = rows::register(&mut reg, opts);
    let figure_ids = opts.out.as_ref().map(|_| figures::register(&mut reg, opts));
    check_work(reg.work())?;
    let started = std::time::Instant::now();
    reg.compute(progress);
    let compute_s = started.elapsed().as_secs_f64();
    let rows = rows::build(&reg, &row_ids, opts);
    let mut out = Reproduction {
        rows,
        compute_s,
        ..Reproduction::default()
    };
    if let (Some(dir), Some(ids)) = (&opts.out, &figure_ids) {
        out.core_check = figures::core_check(&reg, ids);
        out.files = figures::draw(&reg, ids, dir, opts)?;
    }
    Ok(out)
}
