//! The jobs a reproduction registers and runs in one batch ([`super::plan`]): one case's
//! window metrics, the Rext where η changes sign, a Λmax search of Table 4's kind, and a run
//! sampled over several cycles for the loop figures.

use super::cases::{self, PaperCase};
use super::printed;
use crate::lambda_max::{
    self, Config as LambdaConfig, EvolutionLaw, LambdaMax, Sampling, StressMeasure, ViscousStart,
};
use crate::sweep::{self, PointResult};
use deg_scenario::scenario::{resolve, DriveKind};
use deg_scenario::settings::{DiodeLaw, Engine};
use deg_sim::error::{HostError, SearchError};
use deg_sim::model::PaperModel;
use deg_sim::progress::Progress;
use deg_sim::record::Sample;
use deg_sim::simulation::{self, Grid, Request};
use serde::Serialize;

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
