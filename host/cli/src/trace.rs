//! `deg trace waves|heel`: write a generated stretch trace (the CSV `deg replay` and
//! `deg control` read).

use super::emit;
use clap::{Args, Subcommand};
use deg_scenario::preflight;
use deg_scenario::si::si_number;
use deg_scenario::waves::{HeelStrikes, WaveSettings, Waves};
use deg_sim::error::HostError;
use std::path::PathBuf;

const AFTER: &str = "Waves: a Pierson–Moskowitz spectrum (peak period 6 s) cut to wave periods \
2–10 s, 64 random-phase components, standard deviation 0.25 in stretch, mapped around λo = 3 \
through a soft limit of ±0.8 (docs/control.md). Heel strikes: one stride per 1/cadence s \
(jittered ±10 %), amplitudes 0.6–1 × 0.8 above λo = 3. Columns time_s, stretch; one row \
every --sample s.

Examples:
  deg trace waves --seed 11 --duration 600 --out waves-11.csv
  deg trace heel --seed 3 --duration 60 --out walk.csv";

// `deg trace`: which kind of trace. Not a doc comment: clap would make it the parent's about over
// the variant's in `Command`, whose flags are built deferred.
#[derive(Debug, Subcommand)]
pub enum TraceCommand {
    /// An irregular sea (Pierson–Moskowitz spectrum) mapped to stretch.
    #[command(allow_negative_numbers = true)]
    Waves(TraceArgs),
    /// A walker's heel strikes.
    #[command(allow_negative_numbers = true)]
    Heel(HeelArgs),
}

/// Arguments every generated trace takes.
#[derive(Args, Debug)]
#[command(after_help = AFTER)]
pub struct TraceArgs {
    /// The random seed (the same seed gives the same trace, bit for bit).
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Length of the trace [s].
    #[arg(long, value_name = "S", value_parser = si_number)]
    pub duration: f64,
    /// Time between rows [s].
    #[arg(long, value_name = "S", value_parser = si_number, default_value = "10m")]
    pub sample: f64,
    /// Write the trace to this file (atomically); stdout without it.
    #[arg(long, value_name = "PATH")]
    pub out: Option<PathBuf>,
}

/// Arguments of `deg trace heel`.
#[derive(Args, Debug)]
pub struct HeelArgs {
    /// Seed, duration, sampling and output.
    #[command(flatten)]
    pub trace: TraceArgs,
    /// Strides per second [Hz].
    #[arg(long, value_name = "HZ", value_parser = si_number, default_value = "1")]
    pub cadence: f64,
}

/// Runs `deg trace`.
pub fn execute(command: &TraceCommand) -> Result<(), HostError> {
    match command {
        TraceCommand::Waves(a) => {
            check(a)?;
            preflight::check_trace(
                a.duration / a.sample + 1.0,
                0.0,
                preflight::WAVE_ROW_COST,
                "the waves trace",
            )?;
            let waves = Waves::new(WaveSettings::default(), a.seed);
            write(a, |t| waves.stretch_at(t))
        }
        TraceCommand::Heel(h) => {
            check(&h.trace)?;
            if !(h.cadence.is_finite() && h.cadence > 0.0) {
                return Err(HostError::Usage(format!(
                    "--cadence must be finite and > 0, got {}",
                    h.cadence
                )));
            }
            let a = &h.trace;
            preflight::check_trace(
                a.duration / a.sample + 1.0,
                a.duration * h.cadence,
                preflight::HEEL_ROW_COST,
                "the heel-strike trace",
            )?;
            let strides = HeelStrikes::new(a.seed, a.duration, 3.0, h.cadence, 0.8);
            write(a, |t| strides.stretch_at(t))
        }
    }
}

fn check(a: &TraceArgs) -> Result<(), HostError> {
    if !(a.duration.is_finite() && a.duration > 0.0) {
        return Err(HostError::Usage(format!(
            "--duration must be finite and > 0, got {}",
            a.duration
        )));
    }
    if !(a.sample.is_finite() && a.sample > 0.0 && a.sample <= a.duration) {
        return Err(HostError::Usage(format!(
            "--sample must be finite, > 0 and at most --duration, got {}",
            a.sample
        )));
    }
    Ok(())
}

fn write(a: &TraceArgs, stretch: impl Fn(f64) -> f64) -> Result<(), HostError> {
    let rows = (a.duration / a.sample).round() as u64;
    let mut text = String::from("time_s,stretch\n");
    for k in 0..=rows {
        let t = k as f64 * a.sample;
        text.push_str(&format!("{t},{}\n", stretch(t)));
    }
    emit(a.out.as_deref(), &text)
}
