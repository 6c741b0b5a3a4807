//! `deg lambda-max`: the largest stretch amplitude with S1 ≥ 0 over a stabilised cycle
//! (Table 4, docs/model.md §7).

use super::args::{number_pair, si_number, ScenarioArgs};
use super::{emit, json_text, ReportFormat};
use crate::choice::choice;
use clap::Args;
use deg_scenario::preflight::{check_work, reference_work, Work};
use deg_scenario::scenario::{resolve, DriveKind, Scenario};
use deg_scenario::settings::{Engine, Origin, RunField};
use deg_sim::error::HostError;
use deg_studies::lambda_max::{
    self, Config, EvolutionLaw, LambdaMax, Sampling, StressMeasure, ViscousStart,
};
use deg_studies::paper::published;
use serde::Serialize;
use std::fmt::Write as _;
use std::path::PathBuf;

const AFTER: &str = "Λmax is the largest Λ in λ(t) = λo − Λ cos(2π f t) for which the in-plane \
nominal stress min(S1, S2), electrical term included, stays >= 0 over a stabilised cycle \
(docs/model.md §7). Stabilised: the drive runs for --warmup (default 12 τ, τ = 2/(βμΓ̇) = 45.0 s for \
VHB-4910, rounded up to whole periods) and the cycle centred on the next minimum of λ is sampled \
at every grid step (dt = T/--steps-per-cycle) with a parabolic refinement of the minimum; the \
change of the minimum over the last 5 τ and Aitken's estimate of what is still to come (from the \
cycles 10 τ and 5 τ before) are reported. Λ is bracketed by \
Brent's method until the bracket is narrower than --tol. The defaults are the paper's: model VC, \
Rext = 0.1 GΩ, f = 1 Hz; the engine defaults to the reference solver here.

Examples:
  deg lambda-max --lambda-o 3
  deg lambda-max --lambda-o 1.8 --frequency 0.1 --diode no-reverse --format json
  deg lambda-max --lambda-o 4 --engine core --steps-per-cycle 400 --stress mechanical";

// Arguments of `deg lambda-max`. Not a doc comment: clap would make it the help's about over the
// variant's in `Command`, whose flags are built deferred.
#[derive(Args, Debug)]
#[command(after_help = AFTER)]
pub struct LambdaMaxArgs {
    /// The scenario (--amplitude does not apply: it is what is searched).
    #[command(flatten)]
    pub scenario: ScenarioArgs,
    /// Width of the final bracket on Λ [–].
    #[arg(long, value_name = "X", default_value = "1e-4", value_parser = si_number, allow_hyphen_values = true, help_heading = "Search")]
    pub tol: f64,
    /// Warm-up before the sampled cycle [s] (default 12 τ of the slowest branch; 200 s without
    /// branches).
    #[arg(long, value_name = "S", value_parser = si_number, allow_hyphen_values = true, help_heading = "Search")]
    pub warmup: Option<f64>,
    /// The stress that must stay >= 0: total (with the electrical term) or its mechanical part.
    #[arg(long, value_parser = choice::<StressMeasure>(), default_value = "total", help_heading = "Search")]
    pub stress: StressMeasure,
    /// Evolution law of λv for the stress: derived (eq. (27), what deg integrates),
    /// printed (eq. (45), a misprint) or linear (λ̇v = (λ − λv)/τ); the last two
    /// re-integrated over the run (docs/model.md §5).
    #[arg(long, value_parser = choice::<EvolutionLaw>(), default_value = "derived", help_heading = "Search")]
    pub evolution_law: EvolutionLaw,
    /// λv(0): relaxed (= λmin, the paper's) or mean (= λo; re-integrated over the run).
    #[arg(long, value_parser = choice::<ViscousStart>(), default_value = "relaxed", help_heading = "Search")]
    pub viscous_start: ViscousStart,
    /// Where the stress must stay >= 0: the stabilised cycle, or every step of the run from
    /// t = 0 (the transient included).
    #[arg(long, value_parser = choice::<Sampling>(), default_value = "cycle", help_heading = "Search")]
    pub sampling: Sampling,
    /// Initial bracket on Λ, `LO,HI` or `[LO,HI]` (default min(0.05, (λo − 1)/10), λo − 1.001).
    #[arg(long, value_name = "LO,HI", value_parser = number_pair, allow_hyphen_values = true, help_heading = "Search")]
    pub bracket: Option<(f64, f64)>,
    /// Report format.
    #[arg(long, value_enum, default_value = "table", help_heading = "Output")]
    pub format: ReportFormat,
    /// Write the report to this file (atomically) instead of stdout.
    #[arg(long, value_name = "PATH", help_heading = "Output")]
    pub out: Option<PathBuf>,
}

/// The scenario of a Λmax search: the flags' case with the engine defaulting to the reference.
pub fn scenario(args: &ScenarioArgs) -> Result<Scenario, HostError> {
    if args.flag_layer().is_set(RunField::Amplitude) {
        return Err(HostError::Usage(
            "--amplitude: deg lambda-max searches the amplitude".into(),
        ));
    }
    let mut s = args.settings()?;
    if !s.is_set(RunField::Engine) {
        s.set_choice(RunField::Engine, Engine::Reference, Origin::Default);
    }
    resolve(&s, DriveKind::Cosine)
}

#[derive(Serialize)]
struct Report<'a> {
    lambda_o: f64,
    frequency_hz: f64,
    rext_ohm: f64,
    diode: &'static str,
    engine: &'static str,
    model: String,
    #[serde(flatten)]
    result: &'a LambdaMax,
    paper: Option<f64>,
    rel_diff: Option<f64>,
}

/// Runs `deg lambda-max`.
pub fn execute(a: &LambdaMaxArgs) -> Result<(), HostError> {
    super::run::check_outputs(a.out.as_deref(), None)?;
    let sc = scenario(&a.scenario)?;
    let cfg = Config {
        warmup_s: a.warmup,
        tol: a.tol,
        measure: a.stress,
        bracket: a.bracket,
        law: a.evolution_law,
        start: a.viscous_start,
        sampling: a.sampling,
        ..Config::default()
    };
    if let Some(w) = a.warmup {
        if w.is_nan() || w < 0.0 {
            return Err(HostError::Usage(format!("--warmup {w}: expected >= 0 s")));
        }
    }
    check_search(&sc, &cfg)?;
    if let Some(w) = sc.resolution_note()? {
        super::note(&format!("warning: {w}"));
    }
    let r = lambda_max::lambda_max(&sc, &cfg)?;
    let paper = published::lambda_max(sc.drive.mean);
    let engine = match sc.engine {
        Engine::Core => "core",
        Engine::Reference => "reference",
    };
    let diode = match sc.spec.circuit.diode.law {
        deg_core::DiodeLaw::Shockley => "shockley",
        deg_core::DiodeLaw::NoReverse => "no-reverse",
    };
    let text = match a.format {
        ReportFormat::Json => json_text(&Report {
            lambda_o: sc.drive.mean,
            frequency_hz: sc.drive.frequency_hz,
            rext_ohm: sc.spec.circuit.rext_ohm,
            diode,
            engine,
            model: sc.model_summary(),
            result: &r,
            paper,
            rel_diff: paper.map(|p| (r.lambda_max - p) / p),
        })?,
        _ => table(&sc, &r, paper, engine, a.evolution_law, a.sampling),
    };
    emit(a.out.as_deref(), &text)
}

/// The search's work before it starts: each evaluation runs the warm-up and two periods, and
/// Brent's method needs about as many evaluations as bisection, 2 + log2(width / tol), at
/// most the configured maximum.
fn check_search(sc: &Scenario, cfg: &Config) -> Result<(), HostError> {
    let (lo, hi) = cfg
        .bracket
        .unwrap_or_else(|| lambda_max::default_bracket(sc.drive.mean));
    let evaluations =
        (2.0 + ((hi - lo) / cfg.tol).log2().ceil().max(0.0)).min(cfg.max_evaluations as f64);
    let span_s = lambda_max::warmup_s(sc, cfg) + 2.0 * sc.period_s();
    let (steps, how, change) = match sc.engine {
        Engine::Core => (
            span_s / sc.dt_s,
            String::new(),
            "lower --warmup, widen --tol, narrow --bracket or lengthen --dt",
        ),
        Engine::Reference => {
            let (work, how) = reference_work(span_s / sc.period_s(), sc.rtol);
            (
                work,
                format!(" {how}"),
                "lower --warmup, widen --tol, narrow --bracket or loosen --rtol",
            )
        }
    };
    if !(evaluations.is_finite() && steps.is_finite()) {
        return Ok(()); // a bad --tol, --warmup or bracket is the search's own error
    }
    check_work(&Work::runs(
        steps,
        evaluations,
        format!("the search's {evaluations} evaluations (warm-up and two periods each{how})"),
        change,
    ))
}

/// The model, drive and engine of the search.
fn setup_lines(s: &mut String, sc: &Scenario, engine: &str) {
    let _ = writeln!(s, "model   {}", sc.model_summary());
    let _ = writeln!(
        s,
        "drive   λ = {} − Λ cos(2π·{} Hz·t), φo ramped to {} V over {} s",
        sc.drive.mean,
        sc.drive.frequency_hz,
        sc.drive.battery_v,
        deg_sim::number::number(sc.drive.ramp_s)
    );
    let _ = writeln!(
        s,
        "engine  {engine}{}",
        match sc.engine {
            Engine::Core => format!(", dt = {} s", deg_sim::number::number(sc.dt_s)),
            Engine::Reference => format!(
                ", rtol = {:e}, sampled every {} s",
                sc.rtol,
                deg_sim::number::number(sc.dt_s)
            ),
        }
    );
}

/// What the search measured, over which samples, with which evolution law.
fn method_lines(s: &mut String, r: &LambdaMax, law: EvolutionLaw, sampling: Sampling) {
    let measure = match r.measure {
        StressMeasure::Total => "min(S1, S2), total (electrical term included)",
        StressMeasure::Mechanical => "min(S1, S2), mechanical part only",
    };
    let over = match sampling {
        Sampling::Cycle => "the cycle centred on t = warm-up",
        Sampling::History => "every step from t = 0 to the end of the cycle after the warm-up",
    };
    let _ = writeln!(s, "stress  {measure} >= 0 over {over}");
    match law {
        EvolutionLaw::Derived => {}
        EvolutionLaw::Printed => {
            let _ = writeln!(
                s,
                "law     λv from the printed eq. (45), a misprint (docs/model.md §5)"
            );
        }
        EvolutionLaw::Linear => {
            let _ = writeln!(
                s,
                "law     λv from the linear law λ̇v = (λ − λv)/τ, τ = 2/(βμΓ̇) (docs/model.md §5)"
            );
        }
    }
    let _ = writeln!(
        s,
        "stable  warm-up {} s{}; at Λ = {:.5} min S moved {:.2e} (in Λ) over the last 5 τ, estimated residual {:.1e}",
        deg_sim::number::derived(r.warmup_s),
        if r.tau_s > 0.0 {
            format!(" = {:.1} τ (τ = 2/(βμΓ̇) = {:.2} s)", r.warmup_s / r.tau_s, r.tau_s)
        } else {
            String::new()
        },
        r.bracket.0,
        r.drift_lambda.abs(),
        r.residual_lambda.abs()
    );
}

fn table(
    sc: &Scenario,
    r: &LambdaMax,
    paper: Option<f64>,
    engine: &str,
    law: EvolutionLaw,
    sampling: Sampling,
) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "Λmax = {:.4}  (final bracket [{:.5}, {:.5}], tolerance {:e} on Λ)",
        r.lambda_max, r.bracket.0, r.bracket.1, r.tol
    );
    if let Some(p) = paper {
        let _ = writeln!(
            s,
            "paper (Table 4, λo = {}): {p:.2}; deg − paper = {:+.2} %",
            sc.drive.mean,
            100.0 * (r.lambda_max - p) / p
        );
    }
    setup_lines(&mut s, sc, engine);
    method_lines(&mut s, r, law, sampling);
    let _ = writeln!(s);
    let _ = writeln!(s, "{:>10} {:>14} {:>12}", "Λ", "min S [kPa]", "at t [s]");
    for p in &r.evaluations {
        let _ = writeln!(
            s,
            "{:>10.6} {:>14.6} {:>12.4}",
            p.amplitude,
            p.min_stress_pa * 1e-3,
            p.min_time_s
        );
    }
    s
}
