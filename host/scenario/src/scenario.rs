//! A resolved scenario: the model ([`ModelSpec`]), the paper's cosine drive and the run
//! settings, from the merged [`Settings`] layers. Every value is checked here, against the
//! core's own ranges, and a bad one is reported at its origin (flag or file:line:column).

use crate::composed::{branches, permittivity};
use crate::registry::{RunField, Setting};
use crate::settings::{Engine, Origin, Precision, Published, Settings, Sourced, Value};
#[allow(unused_imports)] // for the docs' links
use deg_core::Params;
use deg_core::{Choice, PaperModel, ParamError, ParamField};
use deg_sim::error::HostError;
use deg_sim::model::ModelSpec;
use deg_sim::signal::CosineExcitation;

/// Default load resistance Rext, Ω (the paper's tables: 0.1 GΩ).
pub const DEFAULT_REXT_OHM: f64 = 0.1e9;
/// Default steps per excitation period.
pub const DEFAULT_STEPS_PER_CYCLE: u32 = 1000;
/// Default start of the energy window for the cosine drive, s (the paper's 200 s).
pub const DEFAULT_WINDOW_START_S: f64 = 200.0;
/// Default core time step for a trace, s.
pub const DEFAULT_TRACE_DT_S: f64 = 1.0e-3;
/// Default relative tolerance of the reference solver.
pub const DEFAULT_RTOL: f64 = 1.0e-8;

/// What drives the run: the paper's cosine, or a replayed trace (which changes the defaults:
/// dt = 1 ms, window start 0, duration = the trace's span).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DriveKind {
    /// λ = λo − Λ cos(2π f t).
    Cosine,
    /// A recorded trace.
    Trace,
}

/// Everything a run needs, resolved and checked (SI units).
#[derive(Clone, Debug, PartialEq)]
pub struct Scenario {
    /// Free-text description (from the scenario file).
    pub description: Option<String>,
    /// The paper's numbers for this case, if the file gives them.
    pub published: Option<Published>,
    /// The base model.
    pub model: PaperModel,
    /// The model.
    pub spec: ModelSpec,
    /// The cosine drive (for a trace, its battery voltage and ramp are used when the trace
    /// has no `battery_v` column).
    pub drive: CosineExcitation,
    /// Core time step, s.
    pub dt_s: f64,
    /// Steps per excitation period, if the step was given that way.
    pub steps_per_cycle: Option<u32>,
    /// Start of the energy window, s.
    pub window_start_s: f64,
    /// Simulated time, s (`None`: to the end of the window, or of the trace).
    pub duration_s: Option<f64>,
    /// Which solver.
    pub engine: Engine,
    /// Core precision.
    pub precision: Precision,
    /// Reference relative tolerance.
    pub rtol: f64,
    /// Whether the engine was set by a flag (so commands that run both can reject it).
    pub engine_from_flag: bool,
}

impl Scenario {
    /// The excitation period T = 1/f, s.
    pub fn period_s(&self) -> f64 {
        1.0 / self.drive.frequency_hz
    }

    /// One line naming the model and circuit (no drive).
    pub fn model_summary(&self) -> String {
        let model = self.model.name().to_uppercase();
        let loading = self.spec.loading.name();
        let diode = self.spec.circuit.diode.law.name();
        let n = self.spec.branches.len();
        format!(
            "{model} ({n} Maxwell branch{}), {loading}, Rext = {:e} Ω, diode {diode}",
            if n == 1 { "" } else { "es" },
            self.spec.circuit.rext_ohm,
        )
    }

    /// One line naming the case with the cosine drive, e.g. for table headers and plot titles.
    pub fn summary(&self) -> String {
        format!(
            "{}, λo = {}, Λ = {}, f = {} Hz, φo = {} V",
            self.model_summary(),
            self.drive.mean,
            self.drive.amplitude,
            self.drive.frequency_hz,
            self.drive.battery_v,
        )
    }
}

fn or<T: Clone>(slot: &Option<Sourced<T>>, default: T) -> Sourced<T> {
    slot.clone()
        .unwrap_or_else(|| Sourced::new(default, Origin::Default))
}

/// A choice of the model, or `default` if no layer gives it.
fn choice_or<E: Choice>(s: &Settings, field: ParamField, default: E) -> Sourced<E> {
    or(&s.choice(field), default)
}

/// A real drive or run setting, or its row's default.
fn run_real(s: &Settings, field: RunField) -> Sourced<f64> {
    let default = match field.param().kind {
        deg_core::Kind::Real { default, .. } => default.first().copied(),
        _ => None,
    };
    or(&s.real(field), default.unwrap_or(f64::NAN))
}

fn require(
    v: &Sourced<f64>,
    key: &str,
    ok: impl Fn(f64) -> bool,
    expected: &str,
) -> Result<f64, HostError> {
    if v.value.is_finite() && ok(v.value) {
        Ok(v.value)
    } else {
        Err(v.origin.error(format!(
            "{key} = {}: expected {expected}",
            deg_sim::number::number(v.value)
        )))
    }
}

/// `v` checked against the range of its row in [`RUN_PARAMS`](crate::registry::RUN_PARAMS).
fn require_run(v: &Sourced<f64>, field: RunField) -> Result<f64, HostError> {
    let p = field.param();
    let range = p.range().copied().unwrap_or(deg_core::Range::FINITE);
    require(v, p.key, |x| range.contains(x), range.expected)
}

/// The origin of the highest layer among `origins` (the first of equals; the default if none).
fn highest(origins: &[Option<&Origin>]) -> Origin {
    let mut best: Option<&Origin> = None;
    for o in origins.iter().flatten() {
        if best.is_none_or(|b| o.rank() > b.rank()) {
            best = Some(o);
        }
    }
    best.cloned().unwrap_or(Origin::Default)
}

/// Which of two exclusive settings wins.
enum Either<A, B> {
    First(Sourced<A>),
    Second(Sourced<B>),
}

/// The higher-ranked of two settings that exclude each other; an error if both are set in
/// the same layer.
fn pick<A, B>(
    a: Option<Sourced<A>>,
    b: Option<Sourced<B>>,
    names: (&str, &str),
) -> Result<Option<Either<A, B>>, HostError> {
    use Either::{First, Second};
    match (a, b) {
        (Some(x), Some(y)) if x.origin.rank() == y.origin.rank() => Err(y
            .origin
            .error(format!("give either {} or {}, not both", names.0, names.1))),
        (Some(x), Some(y)) => Ok(Some(if x.origin.rank() > y.origin.rank() {
            First(x)
        } else {
            Second(y)
        })),
        (Some(x), None) => Ok(Some(First(x))),
        (None, Some(y)) => Ok(Some(Second(y))),
        (None, None) => Ok(None),
    }
}

/// Resolves merged settings into a checked scenario.
pub fn resolve(s: &Settings, kind: DriveKind) -> Result<Scenario, HostError> {
    let model = choice_or(s, ParamField::Model, PaperModel::Vc).value;
    let spec = model_spec(s, model)?;
    let drive = drive(s, kind, &spec)?;
    let (dt_s, steps_per_cycle) = time_step(s, kind, drive.frequency_hz, &spec)?;
    let default_start = match kind {
        DriveKind::Cosine => DEFAULT_WINDOW_START_S,
        DriveKind::Trace => 0.0,
    };
    let window_start_s = require_run(
        &or(&s.real(RunField::WindowStart), default_start),
        RunField::WindowStart,
    )?;
    let duration_s = match s.real(RunField::Duration) {
        Some(d) => Some(require_run(&d, RunField::Duration)?),
        None => None,
    };
    let rtol = require_run(&run_real(s, RunField::Rtol), RunField::Rtol)?;
    let (engine, precision) = engine(s)?;
    Ok(Scenario {
        description: s.description.as_ref().map(|d| d.value.clone()),
        published: s.published.as_ref().map(|p| p.value.clone()),
        model,
        spec,
        drive,
        dt_s,
        steps_per_cycle,
        window_start_s,
        duration_s,
        engine,
        precision,
        rtol,
        engine_from_flag: matches!(s.origin(RunField::Engine), Some(Origin::Flag(_))),
    })
}

/// The settings the host combines by its own rules rather than one field each: the base
/// model (it picks the constructor), the branch lists (their lengths set the branch count) and
/// the permittivity law with its coefficients (which exclude each other).
const COMPOSED: [ParamField; 7] = [
    ParamField::Model,
    ParamField::BranchBeta,
    ParamField::BranchGammaDot,
    ParamField::PermittivityLaw,
    ParamField::PermittivityRelative,
    ParamField::PermittivityA,
    ParamField::PermittivityAlpha,
];

/// The model: the base model's, with every other setting of the model's registry applied to
/// its field ([`Params::set_real`], [`Params::set_choice`]), then checked by the core.
fn model_spec(s: &Settings, model: PaperModel) -> Result<ModelSpec, HostError> {
    let mut spec = ModelSpec::paper(model);
    let mut bare = spec.bare();
    for (setting, v) in s.iter() {
        let Setting::Model(field) = setting else {
            continue;
        };
        if COMPOSED.contains(&field) {
            continue;
        }
        let applied = match &v.value {
            Value::Real(x) => bare.set_real(field, 0, *x),
            Value::List(list) => list
                .iter()
                .enumerate()
                .try_for_each(|(i, x)| bare.set_real(field, i, *x)),
            Value::Choice(name) => bare.set_choice(field, name),
            Value::Count(n) => bare.set_real(field, 0, f64::from(*n)),
        };
        applied.map_err(|e| v.origin.error(format!("{}: {e}", setting.key())))?;
    }
    spec.set_bare(&bare);
    spec.branches = branches(s, &spec.branches)?;
    spec.permittivity = permittivity(s, spec.permittivity)?;
    validate_with_core(&spec, s)?;
    Ok(spec)
}

/// The cosine drive, checked (for a trace, its battery voltage and ramp).
fn drive(s: &Settings, kind: DriveKind, spec: &ModelSpec) -> Result<CosineExcitation, HostError> {
    let (mean, amplitude) = stretch(s, kind, spec)?;
    let frequency_hz = require_run(&run_real(s, RunField::Frequency), RunField::Frequency)?;
    let battery_v = battery(s, spec)?;
    let ramp_s = match s.real(RunField::Ramp) {
        Some(r) => require_run(&r, RunField::Ramp)?,
        None => 0.5 / frequency_hz,
    };
    Ok(CosineExcitation {
        mean,
        amplitude,
        frequency_hz,
        battery_v,
        ramp_s,
    })
}

/// λo and Λ, checked against their ranges and (for the cosine) the accepted stretch range.
fn stretch(s: &Settings, kind: DriveKind, spec: &ModelSpec) -> Result<(f64, f64), HostError> {
    let lambda_o = run_real(s, RunField::LambdaO);
    let amplitude = run_real(s, RunField::Amplitude);
    if kind == DriveKind::Trace {
        // The trace gives λ(t): a cosine's mean and amplitude on the command line would be
        // silently ignored.
        for field in [RunField::LambdaO, RunField::Amplitude] {
            if let Some(Origin::Flag(name)) = s.origin(field) {
                return Err(HostError::Usage(format!(
                    "{name}: does not apply to a trace (the trace gives the stretch; of the \
                     drive flags only --battery, --ramp and --frequency, for the ramp's \
                     default T/2, apply)"
                )));
            }
        }
    }
    let mean = require_run(&lambda_o, RunField::LambdaO)?;
    let amp = require_run(&amplitude, RunField::Amplitude)?;
    let (lo, hi) = (spec.options.stretch_min, spec.options.stretch_max);
    if kind == DriveKind::Cosine && (mean - amp < lo || mean + amp > hi) {
        // Blame the value given last (highest layer): the drive's, or a limit's.
        let culprit = highest(&[
            Some(&amplitude.origin),
            Some(&lambda_o.origin),
            s.origin(ParamField::StretchMin),
            s.origin(ParamField::StretchMax),
        ]);
        return Err(culprit.error(format!(
            "the stretch λo ± Λ = {} ± {} leaves the accepted range [{lo}, {hi}] \
             (options.stretch_min/stretch_max)",
            deg_sim::number::number(mean),
            deg_sim::number::number(amp)
        )));
    }
    Ok((mean, amp))
}

/// φo, within ±options.battery_max_v (blaming the limit when it was given later).
fn battery(s: &Settings, spec: &ModelSpec) -> Result<f64, HostError> {
    let mut battery = run_real(s, RunField::Battery);
    let bmax = spec.options.battery_max_v;
    if let Some(limit) = s.origin(ParamField::BatteryMax) {
        if battery.value.abs() > bmax && limit.rank() > battery.origin.rank() {
            battery.origin = limit.clone(); // the limit, given later, is the culprit
        }
    }
    require(
        &battery,
        "drive.battery_v",
        |x| x.abs() <= bmax,
        &format!("|φo| <= options.battery_max_v = {bmax} V (--battery-max)"),
    )
}

/// The core's time step and the steps per cycle it came from, if it did; within
/// options.dt_max_s.
fn time_step(
    s: &Settings,
    kind: DriveKind,
    frequency: f64,
    spec: &ModelSpec,
) -> Result<(f64, Option<u32>), HostError> {
    let dt_choice = pick(
        s.real(RunField::Dt),
        s.count(RunField::StepsPerCycle),
        ("dt_s (--dt)", "steps_per_cycle"),
    )?;
    let (dt_s, steps_per_cycle) =
        match (dt_choice, kind) {
            (Some(Either::First(dt)), _) => (require_run(&dt, RunField::Dt)?, None),
            (Some(Either::Second(n)), DriveKind::Cosine) => {
                if n.value < 2 {
                    return Err(n.origin.error(format!(
                        "run.steps_per_cycle = {}: expected at least 2",
                        n.value
                    )));
                }
                (1.0 / (frequency * f64::from(n.value)), Some(n.value))
            }
            (Some(Either::Second(n)), DriveKind::Trace) => return Err(n.origin.error(
                "steps per cycle need the cosine drive; give the time step dt_s (--dt) for a trace",
            )),
            (None, DriveKind::Cosine) => (
                1.0 / (frequency * f64::from(DEFAULT_STEPS_PER_CYCLE)),
                Some(DEFAULT_STEPS_PER_CYCLE),
            ),
            (None, DriveKind::Trace) => (DEFAULT_TRACE_DT_S, None),
        };
    if dt_s > spec.options.dt_max_s {
        let origin = highest(&[
            s.origin(RunField::Dt),
            s.origin(RunField::StepsPerCycle),
            // dt = 1/(f·N) for the cosine drive
            s.origin(RunField::Frequency)
                .filter(|_| kind == DriveKind::Cosine),
            s.origin(ParamField::DtMax),
        ]);
        return Err(origin.error(format!(
            "time step {} s exceeds options.dt_max_s = {} s (raise --dt-max or shorten the step)",
            deg_sim::number::number(dt_s),
            spec.options.dt_max_s
        )));
    }
    Ok((dt_s, steps_per_cycle))
}

/// The engine and the core's precision (the reference solver is f64 only).
fn engine(s: &Settings) -> Result<(Engine, Precision), HostError> {
    let engine = or(&s.choice(RunField::Engine), Engine::Core);
    let precision = or(&s.choice(RunField::Precision), Precision::F64);
    if engine.value == Engine::Reference && precision.value == Precision::F32 {
        // Only the core has a precision: the reference solver is f64.
        let origin = if engine.origin.rank() > precision.origin.rank() {
            &engine.origin
        } else {
            &precision.origin
        };
        return Err(origin.error(
            "the reference solver (run.engine = reference, --engine reference) computes in f64 \
             only; run.precision = f32 (--precision f32) applies to the core: drop one of them",
        ));
    }
    Ok((engine.value, precision.value))
}

/// Runs the core's own parameter checks and reports a failure at the setting it came from.
fn validate_with_core(spec: &ModelSpec, s: &Settings) -> Result<(), HostError> {
    spec.bare().validate().map_err(|e| at_setting(e, s))?;
    for b in &spec.branches {
        deg_core::Material::<f64, 1> {
            shear_modulus_pa: spec.shear_modulus_pa,
            branches: [*b],
        }
        .validate()
        .map_err(|e| at_setting(e, s))?;
    }
    Ok(())
}

/// Where the setting behind `field` was given: its own slot, else the choice its value came
/// from (the permittivity law, the base model), else the built-in default.
fn setting_origin(field: ParamField, s: &Settings) -> Origin {
    use ParamField as F;
    let given = |f: ParamField| s.origin(f).cloned();
    let model = || given(F::Model);
    let law = || given(F::PermittivityLaw).or_else(model);
    let origin = match field {
        F::BranchBeta | F::BranchGammaDot => given(field).or_else(model),
        F::PermittivityRelative | F::PermittivityA | F::PermittivityAlpha => {
            given(field).or_else(law)
        }
        F::PermittivityLaw => law(),
        // Every other field is its own setting; the initial state is never given (the host
        // starts from the relaxed state), so it reports at the default.
        _ => given(field),
    };
    origin.unwrap_or(Origin::Default)
}

fn at_setting(e: ParamError, s: &Settings) -> HostError {
    setting_origin(e.field, s).error(format!(
        "{} = {}: expected {}",
        e.name(),
        deg_sim::number::number(e.value),
        e.expected
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    use deg_core::{DiodeLaw, ParamField as F, Permittivity};

    fn flag(field: impl Into<Setting>, v: impl Into<Value>, name: &'static str) -> Settings {
        Settings::default().with(field, v, Origin::Flag(name))
    }

    #[test]
    fn defaults_are_the_papers_case() {
        let sc = resolve(&Settings::default(), DriveKind::Cosine).unwrap();
        assert_eq!(sc.drive.mean, 3.0);
        assert_eq!(sc.drive.amplitude, 0.5);
        assert_eq!(sc.drive.frequency_hz, 1.0);
        assert_eq!(sc.drive.ramp_s, 0.5);
        assert_eq!(sc.spec.circuit.rext_ohm, 1e8);
        assert!((sc.dt_s - 1e-3).abs() < 1e-18);
        assert_eq!(sc.window_start_s, 200.0);
        assert_eq!(sc.spec.circuit.diode.law, DiodeLaw::Shockley);
        assert_eq!(sc.spec.branches.len(), 1);
    }

    #[test]
    fn bad_flag_value_is_a_usage_error_naming_the_flag() {
        let s = flag(F::CircuitRext, -1.0, "--rext");
        let e = resolve(&s, DriveKind::Cosine).unwrap_err();
        assert_eq!(e.exit_code(), 2);
        assert!(e.to_string().contains("--rext"), "{e}");
        assert!(e.to_string().contains("circuit.rext_ohm"), "{e}");
    }

    #[test]
    fn flag_step_beats_file_steps_per_cycle() {
        let s = flag(RunField::Dt, 2e-3, "--dt").with(
            RunField::StepsPerCycle,
            500u32,
            Origin::File {
                path: "f.toml".into(),
                line: 1,
                column: 1,
            },
        );
        let sc = resolve(&s, DriveKind::Cosine).unwrap();
        assert_eq!(sc.dt_s, 2e-3);
        assert_eq!(sc.steps_per_cycle, None);
    }

    #[test]
    fn branch_lists_broadcast_and_mismatch() {
        let s = flag(F::BranchBeta, vec![1.0, 2.0], "--beta");
        let sc = resolve(&s, DriveKind::Cosine).unwrap();
        assert_eq!(sc.spec.branches.len(), 2);
        assert_eq!(sc.spec.branches[1].gamma_dot_per_pa_s, 1.10174e-6);
        let s = flag(F::BranchBeta, vec![1.0, 2.0], "--beta").overlay(flag(
            F::BranchGammaDot,
            vec![1e-6, 2e-6, 3e-6],
            "--gamma-dot",
        ));
        assert!(resolve(&s, DriveKind::Cosine).is_err());
        let mut s = flag(F::BranchBeta, vec![1.0], "--beta");
        s.set_choice(F::Model, PaperModel::Hyp, Origin::Flag("--model"));
        assert!(resolve(&s, DriveKind::Cosine).is_err());
        let s = flag(F::BranchBeta, Vec::<f64>::new(), "--beta");
        let sc = resolve(&s, DriveKind::Cosine).unwrap();
        assert!(
            sc.spec.branches.is_empty(),
            "an empty list alone removes the branches"
        );
    }

    #[test]
    fn permittivity_choices() {
        let mut s = flag(F::PermittivityRelative, 4.0, "--eps-r");
        s.set_choice(F::Model, PaperModel::Ve, Origin::Flag("--model"));
        let sc = resolve(&s, DriveKind::Cosine).unwrap();
        assert_eq!(
            sc.spec.permittivity,
            Permittivity::Constant { relative: 4.0 }
        );
        let s = flag(
            F::PermittivityAlpha,
            vec![1.0, 0.1, 0.0, 0.0],
            "--eps-alpha",
        );
        let sc = resolve(&s, DriveKind::Cosine).unwrap();
        assert!(sc.spec.permittivity.is_electrostrictive());
        let s = flag(F::PermittivityAlpha, vec![1.0, 0.1], "--eps-alpha");
        assert!(resolve(&s, DriveKind::Cosine).is_err());
    }

    #[test]
    fn stretch_range_is_checked() {
        let s = flag(RunField::Amplitude, 3.0, "--amplitude");
        let e = resolve(&s, DriveKind::Cosine).unwrap_err();
        assert!(e.to_string().starts_with("usage error: --amplitude"), "{e}");
    }
}
