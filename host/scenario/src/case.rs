//! A case to simulate: a resolved [`Scenario`] with the paper's cosine drive or a replayed
//! [`Trace`], and how it maps onto the core's time grid t_k = k·dt (run length, energy window).

use crate::effect::{without_effect, Driven};
use crate::preflight::{check_work, reference_work, rounded, trace_resolution, Work};
use crate::scenario::{resolve, DriveKind, Scenario};
use crate::settings::Settings;
use crate::trace::{self, Trace, TraceLimits};
use deg_core::CycleSummary;
use deg_sim::engine::Engine;
use deg_sim::error::{HostError, InternalError};
use deg_sim::number::{derived, number};
use deg_sim::progress::Progress;
use deg_sim::signal::{CosineExcitation, Excitation};
use deg_sim::simulation::{self, Grid, Outcome, Request, StepRange};
use std::path::Path;

/// What drives a case, λ(t) and φo(t): one of the ways they can be given.
#[derive(Clone, Debug, PartialEq)]
pub enum Drive {
    /// λ = λo − Λ cos(2π f t), φo ramped to the battery voltage (the scenario's drive).
    Cosine(CosineExcitation),
    /// A replayed recording through its interpolant.
    Trace(Trace),
}

impl Drive {
    /// Which kind of drive this is (the scenario's defaults depend on it).
    pub fn kind(&self) -> DriveKind {
        match self {
            Drive::Cosine(_) => DriveKind::Cosine,
            Drive::Trace(_) => DriveKind::Trace,
        }
    }

    /// λ(t) and φo(t).
    pub fn excitation(&self) -> &dyn Excitation {
        match self {
            Drive::Cosine(c) => c,
            Drive::Trace(t) => &t.excitation,
        }
    }
}

/// A scenario and what drives it.
pub struct Case {
    /// The model and run settings.
    pub scenario: Scenario,
    /// The drive.
    pub drive: Drive,
    /// What the checks before the run found worth telling (an under-resolved step).
    pub notes: Vec<String>,
}

impl Case {
    /// Runs the case to the end of its window on its engine, with the window's energies and
    /// every step of the window sampled (`deg cycle`, a sweep point, the paper's rows).
    pub fn run_window(&self, progress: &Progress) -> Result<Outcome, HostError> {
        let window = self.window()?;
        let sc = &self.scenario;
        let request = Request {
            spec: &sc.spec,
            excitation: self.excitation(),
            dt_s: self.dt_s(),
            steps: self.steps()?,
            windows: vec![window],
            grids: vec![Grid {
                start: window.start,
                end: window.end,
                every: 1,
            }],
            cycles: false,
        };
        simulation::run(&request, sc.engine, sc.precision, sc.rtol, progress)
    }

    /// The scenario's cosine drive.
    pub fn cosine(settings: &Settings) -> Result<Case, HostError> {
        let scenario = resolve(settings, DriveKind::Cosine)?;
        let note = scenario.resolution_note()?;
        Ok(Case {
            drive: Drive::Cosine(scenario.drive),
            scenario,
            notes: note.into_iter().collect(),
        })
    }

    /// A trace file; its values are checked against the scenario's limits, and without a
    /// `battery_v` column the battery ramps to --battery over --ramp.
    pub fn trace(settings: &Settings, path: &Path) -> Result<Case, HostError> {
        // The settings without effect on any trace go first (a preset's steps per cycle must
        // not stop its material from driving a trace); those that depend on the trace's
        // columns once it is read.
        let (cleaned, _) = without_effect(settings, Driven::Trace { battery: false })?;
        let scenario = resolve(&cleaned, DriveKind::Trace)?;
        let o = &scenario.spec.options;
        let limits = TraceLimits {
            stretch_min: o.stretch_min,
            stretch_max: o.stretch_max,
            battery_max_v: o.battery_max_v,
        };
        let ramp = (scenario.drive.battery_v, scenario.drive.ramp_s);
        let trace = trace::read(path, &limits, ramp)?;
        let battery = trace.excitation.battery.is_some();
        let (_, ignored) = without_effect(settings, Driven::Trace { battery })?;
        let (t, y) = trace.excitation.stretch.samples();
        let note = trace_resolution(t, y, scenario.dt_s)?;
        Ok(Case {
            scenario,
            drive: Drive::Trace(trace),
            notes: ignored.into_iter().chain(note).collect(),
        })
    }

    /// λ(t) and φo(t).
    pub fn excitation(&self) -> &dyn Excitation {
        self.drive.excitation()
    }

    /// The core time step, s.
    pub fn dt_s(&self) -> f64 {
        self.scenario.dt_s
    }

    /// The cosine drive's energy window [start, start + T] on the grid (None for a trace).
    pub fn nominal_window(&self) -> Option<StepRange> {
        if let Drive::Trace(_) = self.drive {
            return None;
        }
        let dt = self.dt_s();
        // Saturating conversions: a huge window is caught by `steps` (the work limit).
        let start = (self.scenario.window_start_s / dt).round() as u64;
        let len = ((self.scenario.period_s() / dt).round() as u64).max(1);
        Some(StepRange {
            start,
            end: start.saturating_add(len),
        })
    }

    /// The number of steps of the run: at least 1, within the work limit of one run
    /// ([`check_work`]: 10⁹ steps unless `--force`).
    pub fn steps(&self) -> Result<u64, HostError> {
        let dt = self.dt_s();
        let (d, steps) = match (&self.drive, self.scenario.duration_s) {
            (Drive::Trace(t), duration) => {
                let d = duration.unwrap_or(t.span_s);
                if d > t.span_s * (1.0 + 1e-12) + 0.5 * dt {
                    return Err(HostError::Usage(format!(
                        "--duration {} s is longer than the trace {} ({} s from its first row)",
                        number(d),
                        t.path.display(),
                        number(t.span_s)
                    )));
                }
                let start = self.scenario.window_start_s;
                if start >= d {
                    return Err(HostError::Usage(format!(
                        "--window-start {} s is not before the end of the run on the trace {} \
                         ({} s): no cycle can start there; lower --window-start",
                        number(start),
                        t.path.display(),
                        number(d)
                    )));
                }
                (d, (d / dt * (1.0 + 1e-12)).floor())
            }
            (Drive::Cosine(_), Some(d)) => (d, (d / dt).round()),
            (Drive::Cosine(_), None) => {
                // To the end of the window (in f64: a huge window start must not wrap).
                let start = (self.scenario.window_start_s / dt).round();
                let end = start + (self.scenario.period_s() / dt).round().max(1.0);
                (end * dt, end)
            }
        };
        if steps < 1.0 {
            return Err(HostError::Usage(format!(
                "the run ({} s) is shorter than one time step ({} s): lengthen --duration or \
                 shorten --dt",
                number(d),
                number(dt)
            )));
        }
        check_work(&Work::run(
            steps,
            format!("the run ({} s at dt = {} s)", rounded(d), number(dt)),
            "shorten --duration (or the trace), lower --window-start or lengthen --dt",
        ))?;
        if self.scenario.engine == Engine::Reference {
            self.check_reference(steps, d)?;
        }
        Ok(steps as u64)
    }

    /// The reference's work over `steps` steps (`duration_s`) against the limit; on a trace the
    /// core's cycle detector runs first (replay), and counts too.
    fn check_reference(&self, steps: f64, duration_s: f64) -> Result<(), HostError> {
        let (work, how) = self.reference_work(steps);
        let detector = match self.drive {
            Drive::Trace(_) => steps,
            Drive::Cosine(_) => 0.0,
        };
        check_work(&Work::run(
            work + detector,
            format!("the run ({} s) {how}", rounded(duration_s)),
            "shorten --duration (or the trace), lower --window-start or loosen --rtol",
        ))
    }

    /// The run's work on its engine, in core steps (checked by [`Case::steps`]): its steps on
    /// the core; on the reference, the solver's steps over its periods
    /// ([`crate::preflight::reference_work`]). What a sweep adds up over its points.
    pub fn cost(&self) -> Result<f64, HostError> {
        let steps = self.steps()? as f64;
        Ok(match self.scenario.engine {
            Engine::Core => steps,
            Engine::Reference => self.reference_work(steps).0,
        })
    }

    /// The reference solver's work over `steps` steps of the run at the scenario's rtol, in
    /// core steps, and how it was counted.
    pub fn reference_work(&self, steps: f64) -> (f64, String) {
        reference_work(self.periods(steps), self.scenario.rtol)
    }

    /// The drive's periods over `steps` steps: f·t for the cosine; for a trace, its cycles
    /// ([`crate::trace_features::cycles`]) in proportion to the part of it the run covers.
    pub fn periods(&self, steps: f64) -> f64 {
        let run_s = steps * self.dt_s();
        match &self.drive {
            Drive::Cosine(_) => run_s / self.scenario.period_s(),
            Drive::Trace(trace) => {
                let (t, y) = trace.excitation.stretch.samples();
                let part = if trace.span_s > 0.0 {
                    (run_s / trace.span_s).min(1.0)
                } else {
                    1.0
                };
                crate::trace_features::cycles(t, y) * part
            }
        }
    }

    /// The energy window, checked to lie inside the run.
    pub fn window(&self) -> Result<StepRange, HostError> {
        let w = self.nominal_window().ok_or(InternalError::TraceWindow)?;
        let steps = self.steps()?;
        if w.end > steps {
            let dt = self.dt_s();
            let (a, b) = w.times(dt);
            return Err(HostError::Usage(format!(
                "the energy window [{}, {}] s ends after the run ({} s): lengthen --duration or lower --window-start",
                derived(a),
                derived(b),
                derived(steps as f64 * dt)
            )));
        }
        Ok(w)
    }

    /// The first step at or after --window-start (for a trace's cycles).
    pub fn window_start_step(&self) -> u64 {
        (self.scenario.window_start_s / self.dt_s()).ceil() as u64
    }

    /// One line naming the model and its drive (the cosine's parameters, or the trace).
    pub fn summary(&self) -> String {
        match &self.drive {
            Drive::Trace(t) => format!(
                "{}, trace {}",
                self.scenario.model_summary(),
                t.path.display()
            ),
            Drive::Cosine(_) => self.scenario.summary(),
        }
    }

    /// A label of the drive: "cosine" or the trace's path.
    pub fn drive_label(&self) -> String {
        match &self.drive {
            Drive::Trace(t) => format!(
                "trace {} ({} rows, {} s)",
                t.path.display(),
                t.rows,
                derived(t.span_s)
            ),
            Drive::Cosine(c) => format!(
                "λ = {} − {} cos(2π·{} Hz·t), φo ramped to {} V over {} s",
                c.mean,
                c.amplitude,
                c.frequency_hz,
                c.battery_v,
                number(c.ramp_s)
            ),
        }
    }

    /// Things to tell the user: the trace's warnings and the core's notable status bits.
    pub fn warnings(&self, outcome: &Outcome) -> Vec<String> {
        let mut w = self.notes.clone();
        if let Drive::Trace(t) = &self.drive {
            w.extend(t.warnings.iter().cloned());
        }
        let o = &self.scenario.spec.options;
        let notes: [(usize, String); 6] = [
            (1, format!("FIELD_HIGH: the true field exceeded {:e} V/m, where the ohmic leakage model stops holding", o.field_threshold_v_per_m)),
            (2, "WRINKLING: an in-plane nominal stress was negative (the membrane would wrinkle)".into()),
            (3, format!("INPUT_SATURATED: an input left the core's limits (stretch [{}, {}], |φo| <= {} V, dt <= {} s) and was clamped", o.stretch_min, o.stretch_max, o.battery_max_v, o.dt_max_s)),
            (4, "INPUT_INVALID: an input was not finite and the previous value was held".into()),
            (5, "DIODE_NOT_CONVERGED: the diode iteration stopped above its tolerance (its best iterate was used)".into()),
            (6, "VISCOUS_SATURATED: a viscous stretch would have changed by more than a factor 2 in one step and was limited (shorten --dt)".into()),
        ];
        for (bit, text) in notes {
            let n = outcome.flag_counts[bit];
            if n > 0 {
                w.push(format!("{text}; in {n} of {} steps", outcome.steps));
            }
        }
        w
    }
}

/// The step ranges of the detected cycles that start at or after step `from`.
pub fn cycle_windows(cycles: &[CycleSummary<f64>], dt_s: f64, from: u64) -> Vec<StepRange> {
    cycles
        .iter()
        .map(|c| StepRange {
            start: (c.start_s / dt_s).round() as u64,
            end: ((c.start_s + c.duration_s) / dt_s).round() as u64,
        })
        .filter(|w| w.start >= from && w.end > w.start)
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::settings::{Origin, RunField};

    #[test]
    fn default_run_ends_with_the_window() {
        let case = Case::cosine(&Settings::default()).unwrap();
        let w = case.window().unwrap();
        assert_eq!((w.start, w.end), (200_000, 201_000));
        assert_eq!(case.steps().unwrap(), 201_000);
    }

    #[test]
    fn short_duration_excludes_the_window() {
        let s = Settings::default().with(RunField::Duration, 10.0, Origin::Flag("--duration"));
        let case = Case::cosine(&s).unwrap();
        assert_eq!(case.steps().unwrap(), 10_000);
        let e = case.window().unwrap_err();
        assert_eq!(e.exit_code(), 2);
    }
}
