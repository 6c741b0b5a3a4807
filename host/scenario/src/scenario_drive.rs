//! The drive and run settings of a scenario: the cosine's stretch, frequency, battery and
//! ramp, the time step, the engine; each checked against its row's range and the model's
//! limits, a bad value reported at the highest layer that gave it.

use crate::registry::RunField;
use crate::scenario::{
    highest, or, pick, require, require_run, run_real, DriveKind, Either, DEFAULT_STEPS_PER_CYCLE,
    DEFAULT_TRACE_DT_S,
};
use crate::settings::{Engine, Precision, Settings};
use deg_core::ParamField;
use deg_sim::error::HostError;
use deg_sim::model::ModelSpec;
use deg_sim::signal::CosineExcitation;

/// The cosine drive, checked (for a trace, its battery voltage and ramp).
pub(crate) fn drive(
    s: &Settings,
    kind: DriveKind,
    spec: &ModelSpec,
) -> Result<CosineExcitation, HostError> {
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
pub(crate) fn time_step(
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
pub(crate) fn engine(s: &Settings) -> Result<(Engine, Precision), HostError> {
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
