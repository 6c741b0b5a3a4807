//! The one rule for settings that have no effect on a run, applied by [`without_effect`]:
//!
//! - given as a **flag** (or a Python keyword), such a setting is **refused**: the user asked
//!   for something this run cannot do, and saying nothing would let them believe it was done;
//! - from a **preset or a scenario file**, it is **ignored with one warning** naming the keys
//!   and where they came from: layers are shared between runs, so a preset supplies the material
//!   and the circuit to a trace, whose stretch replaces the preset's cosine drive (with a
//!   trace, a preset's drive and run timing are dropped, whatever their effect).
//!
//! The settings without effect, by drive (docs/cli.md, "Settings without effect"):
//! - a trace gives λ(t): `drive.lambda_o`, `drive.amplitude` and `run.steps_per_cycle` (a
//!   trace has no period) have none;
//! - a trace with a `battery_v` column gives φo(t): `drive.battery_v`, `drive.ramp_s` and
//!   `drive.frequency_hz` have none; without it, `drive.frequency_hz` only sets the ramp's
//!   default duration T/2, so it has none when `drive.ramp_s` is given.

use crate::registry::{RunField, Setting};
use crate::settings::{Origin, Settings};
use deg_sim::error::HostError;

/// What drives the run, as far as the rule needs to know.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Driven {
    /// The paper's cosine: every drive setting has an effect.
    Cosine,
    /// A trace; `battery`: it has a `battery_v` column.
    Trace {
        /// The trace gives φo(t).
        battery: bool,
    },
}

/// The settings without effect under `driven`, each with why.
fn idle(s: &Settings, driven: Driven) -> Vec<(RunField, &'static str)> {
    let Driven::Trace { battery } = driven else {
        return Vec::new();
    };
    let mut idle = vec![
        (RunField::LambdaO, "the trace gives the stretch"),
        (RunField::Amplitude, "the trace gives the stretch"),
        (
            RunField::StepsPerCycle,
            "a trace has no period; give the time step --dt",
        ),
    ];
    if battery {
        let why = "the trace's battery_v column gives the battery voltage";
        idle.extend([
            (RunField::Battery, why),
            (RunField::Ramp, why),
            (RunField::Frequency, why),
        ]);
    } else if s.is_set(RunField::Ramp) {
        idle.push((
            RunField::Frequency,
            "with a trace the frequency only sets the ramp's default T/2, and --ramp is given",
        ));
    }
    idle
}

/// Applies the rule: an error for the first setting without effect given as a flag; else the
/// settings with those from presets and files removed, and the warning that names them.
pub fn without_effect(
    s: &Settings,
    driven: Driven,
) -> Result<(Settings, Option<String>), HostError> {
    let mut kept = s.clone();
    let mut ignored: Vec<String> = Vec::new();
    if let Driven::Trace { .. } = driven {
        ignored.extend(preset_drive(&mut kept));
    }
    for (field, why) in idle(s, driven) {
        let Some(origin) = kept.origin(field).cloned() else {
            continue;
        };
        let key = Setting::Run(field).key();
        match origin {
            Origin::Flag(_) => {
                return Err(origin.error(format!("{key}: has no effect on this run ({why})")))
            }
            Origin::Default => {}
            Origin::Preset(_) | Origin::File { .. } => {
                ignored.push(format!("{key} ({why}; from {})", place(&origin)));
                kept.unset(field);
            }
        }
    }
    let warning = (!ignored.is_empty())
        .then(|| format!("ignoring settings without effect: {}", ignored.join("; ")));
    Ok((kept, warning))
}

/// The drive and run timing of a preset, dropped for a trace: a preset is one of the paper's
/// cosine cases, so with a trace it supplies the material and the circuit only.
fn preset_drive(kept: &mut Settings) -> Option<String> {
    use RunField as R;
    let mut keys = Vec::new();
    let mut name = String::new();
    for field in [
        R::LambdaO,
        R::Amplitude,
        R::Frequency,
        R::Battery,
        R::Ramp,
        R::Dt,
        R::StepsPerCycle,
        R::WindowStart,
        R::Duration,
    ] {
        if let Some(Origin::Preset(n)) = kept.origin(field) {
            name.clone_from(n);
            keys.push(Setting::Run(field).key());
            kept.unset(field);
        }
    }
    (!keys.is_empty()).then(|| {
        format!(
            "{} (preset `{name}` is a cosine case: with a trace it gives the material and the \
             circuit)",
            keys.join(", ")
        )
    })
}

fn place(origin: &Origin) -> String {
    match origin {
        Origin::Preset(name) => format!("preset `{name}`"),
        Origin::File { path, line, column } => format!("{}:{line}:{column}", path.display()),
        Origin::Flag(name) => (*name).to_string(),
        Origin::Default => "the defaults".into(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn file() -> Origin {
        Origin::File {
            path: "case.toml".into(),
            line: 3,
            column: 1,
        }
    }

    #[test]
    fn a_flag_without_effect_is_refused() {
        let s = Settings::default().with(RunField::Amplitude, 0.3, Origin::Flag("--amplitude"));
        let e = without_effect(&s, Driven::Trace { battery: false }).unwrap_err();
        assert_eq!(e.exit_code(), 2);
        assert!(
            e.to_string()
                .contains("--amplitude: drive.amplitude: has no effect"),
            "{e}"
        );
        assert!(without_effect(&s, Driven::Cosine).is_ok());
    }

    #[test]
    fn a_file_or_preset_value_without_effect_is_ignored_with_a_warning() {
        let s = Settings::default()
            .with(RunField::StepsPerCycle, 1000u32, Origin::Preset("p".into()))
            .with(RunField::WindowStart, 200.0, Origin::Preset("p".into()))
            .with(RunField::Battery, 500.0, file());
        let (kept, w) = without_effect(&s, Driven::Trace { battery: true }).unwrap();
        assert!(!kept.is_set(RunField::StepsPerCycle) && !kept.is_set(RunField::Battery));
        assert!(!kept.is_set(RunField::WindowStart));
        let w = w.unwrap();
        assert!(
            w.contains("run.steps_per_cycle, run.window_start_s (preset `p`"),
            "{w}"
        );
        assert!(
            w.contains("drive.battery_v") && w.contains("case.toml:3:1"),
            "{w}"
        );
        // Without a battery column the battery has an effect and is kept.
        let (kept, _) = without_effect(&s, Driven::Trace { battery: false }).unwrap();
        assert!(kept.is_set(RunField::Battery));
    }

    #[test]
    fn frequency_with_a_given_ramp_has_no_effect_on_a_trace() {
        let s = Settings::default()
            .with(RunField::Ramp, 0.2, Origin::Flag("--ramp"))
            .with(RunField::Frequency, 2.0, Origin::Flag("--frequency"));
        assert!(without_effect(&s, Driven::Trace { battery: false }).is_err());
        let s = Settings::default().with(RunField::Frequency, 2.0, Origin::Flag("--frequency"));
        assert!(without_effect(&s, Driven::Trace { battery: false }).is_ok());
    }
}
