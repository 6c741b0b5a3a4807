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
pub mod number;
pub mod plan;
pub mod printed;
pub mod published;
mod registry;
pub mod rows;
pub mod table;

pub use error::PaperError;
pub use registry::{LambdaId, LoopId, Registry, RootId, RunId};

use crate::lambda_max::{
    self, Config as LambdaConfig, EvolutionLaw, LambdaMax, Sampling, StressMeasure, ViscousStart,
};
use crate::sweep::{self, PointResult};
use cases::PaperCase;
use deg_scenario::scenario::{resolve, DriveKind};
use deg_scenario::settings::{DiodeLaw, Engine};
use deg_sim::error::{HostError, OutputError, SearchError};
use deg_sim::model::PaperModel;
use deg_sim::progress::Progress;
use deg_sim::record::Sample;
use deg_sim::simulation::{self, Grid, Request};
use serde::Serialize;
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

/// A search of the Rext at which η changes sign (η > 0 below, < 0 above).
#[derive(Clone, Debug, PartialEq)]
pub struct RootSpec {
    /// The case (its Rext is searched).
    pub case: PaperCase,
    /// Bracket on Rext, Ω.
    pub bracket: (f64, f64),
    /// Width of the final bracket in log10(Rext).
    pub tol_log10: f64,
}

/// Where η = 0.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Root {
    /// Rext at η = 0 (log-linear interpolation inside the final bracket), Ω.
    pub rext_ohm: f64,
    /// Final bracket, Ω: η ≥ 0 at the first, < 0 at the second.
    pub bracket: (f64, f64),
    /// Evaluations of η.
    pub evaluations: usize,
}

/// A Λmax search of Table 4's kind.
#[derive(Clone, Debug, PartialEq)]
pub struct LambdaSpec {
    /// λo.
    pub lambda_o: f64,
    /// f, Hz.
    pub frequency_hz: f64,
    /// Diode law.
    pub diode: DiodeLaw,
    /// Warm-up, s (`None`: 12 τ).
    pub warmup_s: Option<f64>,
    /// Total or mechanical stress.
    pub measure: StressMeasure,
    /// Width of the final bracket.
    pub tol: f64,
    /// Evolution law of λv.
    pub law: EvolutionLaw,
    /// λv(0).
    pub start: ViscousStart,
    /// The stabilised cycle or the whole history.
    pub sampling: Sampling,
    /// The reference (rtol 1e-8) or the core (f64 at the given steps per period).
    pub engine: Engine,
    /// The core's steps per period.
    pub steps_per_cycle: u32,
}

impl LambdaSpec {
    /// The reading, e.g. "no-reverse diode, stabilised (warm-up 12 τ), total stress".
    pub fn reading(&self) -> String {
        format!(
            "{} diode, {}, {} stress, f = {} Hz{}",
            cases::diode_name(self.diode),
            match self.warmup_s {
                None => "stabilised cycle (warm-up 12 τ ≈ 540 s)".to_string(),
                Some(w) => format!("cycle after {} s (not stabilised)", cases::fmt_time(w)),
            },
            match self.measure {
                StressMeasure::Total => "total",
                StressMeasure::Mechanical => "mechanical-only",
            },
            cases::fmt_time(self.frequency_hz),
            match self.law {
                EvolutionLaw::Derived => "",
                EvolutionLaw::Printed => ", printed evolution law",
                EvolutionLaw::Linear => ", linear evolution law λ̇v = (λ − λv)/τ",
            }
        ) + match (self.start, self.sampling) {
            (ViscousStart::Relaxed, Sampling::Cycle) => "",
            (ViscousStart::Mean, Sampling::Cycle) => ", λv(0) = λo",
            (ViscousStart::Relaxed, Sampling::History) => ", minimum over the whole run from t = 0",
            (ViscousStart::Mean, Sampling::History) => {
                ", λv(0) = λo, minimum over the whole run from t = 0"
            }
        }
    }

    /// The case the search runs: VC, Rext = 0.1 GΩ, on the reference (rtol 1e-8) or the core.
    pub fn case(&self) -> PaperCase {
        let case = PaperCase {
            lambda_o: self.lambda_o,
            frequency_hz: self.frequency_hz,
            diode: self.diode,
            rtol: 1e-8,
            ..PaperCase::table(PaperModel::Vc)
        };
        match self.engine {
            Engine::Reference => case,
            Engine::Core => case.on_core(self.steps_per_cycle),
        }
    }

    /// `deg lambda-max` with these settings.
    pub fn command(&self) -> String {
        let mut c = format!(
            "deg lambda-max --lambda-o {} --frequency {} --diode {}",
            self.lambda_o,
            self.frequency_hz,
            cases::diode_name(self.diode)
        );
        if let Some(w) = self.warmup_s {
            c.push_str(&format!(" --warmup {w}"));
        }
        if self.measure == StressMeasure::Mechanical {
            c.push_str(" --stress mechanical");
        }
        match self.law {
            EvolutionLaw::Derived => {}
            EvolutionLaw::Printed => c.push_str(" --evolution-law printed"),
            EvolutionLaw::Linear => c.push_str(" --evolution-law linear"),
        }
        if self.start == ViscousStart::Mean {
            c.push_str(" --viscous-start mean");
        }
        if self.sampling == Sampling::History {
            c.push_str(" --sampling history");
        }
        if self.engine == Engine::Core {
            c.push_str(&format!(
                " --engine core --steps-per-cycle {}",
                self.steps_per_cycle
            ));
        }
        c
    }
}

/// A run sampled over several cycles (the loop figures).
#[derive(Clone, Debug, PartialEq)]
pub struct LoopSpec {
    /// The case.
    pub case: PaperCase,
    /// Cycle starts, s after the battery's full charge at T/2.
    pub starts_s: Vec<f64>,
    /// Samples per cycle.
    pub samples: u64,
}

/// One case's window metrics: `deg cycle` on its settings, or with the printed evolution law
/// applied on top ([`printed`]).
pub fn evaluate(case: &PaperCase) -> Result<PointResult, HostError> {
    if case.law != EvolutionLaw::Derived {
        printed::evaluate(case)
    } else {
        sweep::evaluate(&case.settings())
    }
}

/// The Rext where η changes sign: Brent's method on log10(Rext) (lambda_max::brent).
pub fn sign_change(spec: &RootSpec) -> Result<Root, HostError> {
    let mut evaluations = 0;
    let mut eta = |log_r: f64| -> Result<f64, HostError> {
        evaluations += 1;
        let case = PaperCase {
            rext_ohm: 10f64.powf(log_r),
            ..spec.case.clone()
        };
        Ok(sweep::evaluate(&case.settings())?.metrics.eta)
    };
    let (a, b) = (spec.bracket.0.log10(), spec.bracket.1.log10());
    let (fa, fb) = (eta(a)?, eta(b)?);
    if !(fa >= 0.0 && fb < 0.0) {
        return Err(SearchError::NoSignChange {
            lo_ohm: spec.bracket.0,
            hi_ohm: spec.bracket.1,
            eta_lo: fa,
            eta_hi: fb,
        }
        .into());
    }
    let ((lo, glo), (hi, ghi)) = lambda_max::brent(&mut eta, (a, fa), (b, fb), spec.tol_log10)?;
    let root = lo + glo * (hi - lo) / (glo - ghi);
    Ok(Root {
        rext_ohm: 10f64.powf(root),
        bracket: (10f64.powf(lo), 10f64.powf(hi)),
        evaluations,
    })
}

/// Runs a Λmax search.
pub fn search_lambda(spec: &LambdaSpec) -> Result<LambdaMax, HostError> {
    let scenario = resolve(&spec.case().settings(), DriveKind::Cosine)?;
    lambda_max::lambda_max(
        &scenario,
        &LambdaConfig {
            warmup_s: spec.warmup_s,
            tol: spec.tol,
            measure: spec.measure,
            law: spec.law,
            start: spec.start,
            sampling: spec.sampling,
            ..LambdaConfig::default()
        },
    )
}

/// Samples the cycles [T/2 + t_i, T/2 + t_i + T] of a case (t_i counted from the battery's
/// full charge at T/2, as in the paper's loop figures).
pub fn sample_loops(spec: &LoopSpec) -> Result<Vec<Vec<Sample>>, HostError> {
    let case = deg_scenario::case::Case::cosine(&spec.case.settings())?;
    let dt = case.dt_s();
    let period = case.scenario.period_s();
    let per_cycle = (period / dt).round() as u64;
    let every = (per_cycle / spec.samples.max(1)).max(1);
    let grids: Vec<Grid> = spec
        .starts_s
        .iter()
        .map(|&ti| {
            let start = ((0.5 * period + ti) / dt).round() as u64;
            Grid {
                start,
                end: start + per_cycle,
                every,
            }
        })
        .collect();
    let steps = grids.iter().map(|g| g.end).max().unwrap_or(1);
    let sc = &case.scenario;
    let request = Request {
        spec: &sc.spec,
        excitation: case.excitation(),
        dt_s: dt,
        steps,
        windows: vec![],
        grids,
        cycles: false,
    };
    Ok(simulation::run(
        &request,
        sc.engine,
        sc.precision,
        sc.rtol,
        &Progress::hidden(),
    )?
    .samples)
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
