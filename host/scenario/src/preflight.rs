//! The checks of a request before any work: how much work it asks for, whether its time step
//! resolves the drive, and how large an input may be. Every limit of the host is stated here,
//! once; docs/cli.md ("Limits before work") quotes them.
//!
//! A command estimates its work as core steps (steps per run × runs: models, sweep points,
//! search evaluations) and calls [`check_work`] before it starts; past [`WORK_LIMIT_STEPS`]
//! the request is refused with the estimate, the limit and what to change, unless `--force`
//! ([`set_force`]) was given. The time step is judged by [`resolution`]; input sizes by
//! [`MAX_LINE_BYTES`] and [`MAX_SCENARIO_BYTES`], which `--force` does not lift.

use deg_sim::error::HostError;
use deg_sim::number::number;
use std::sync::atomic::{AtomicBool, Ordering};

/// The most core steps a command does without `--force`: 10⁹, one to two minutes of the core
/// on one core of the build machine (70–130 ns per step, BENCHMARKS.md). The paper's case
/// takes 2.01·10⁵ steps; a default `deg paper` about 10⁸.
pub const WORK_LIMIT_STEPS: f64 = 1.0e9;

/// The most core steps one run may take even with `--force`: 10¹² (a step counter in f64 stays
/// exact and the run's clock t = k·dt keeps 4 significant digits of dt).
pub const HARD_LIMIT_STEPS: f64 = 1.0e12;

/// The measured error constant of η: |Δη| ≈ C / N² with N the core steps per excitation
/// period, C = 7.1 (η as a fraction). Source: docs/model.md §10.8 (order 2) and
/// `tests/core_convergence.rs`, whose e·N² for η is 6.78–7.06 (VC, equibiaxial), 5.20–5.89 (VE)
/// and 3.8·10⁻⁴ (uniaxial) for N = 500 … 8000 against N = 64 000; C is the largest. Below
/// N = 500 the formula is an extrapolation of the measured order.
pub const ETA_ERROR_CONSTANT: f64 = 7.1;

/// An estimated |Δη| above this (0.1 percentage points) is a warning: N < 85 steps per cycle.
pub const ETA_ERROR_WARNING: f64 = 1.0e-3;

/// Fewer core steps per excitation period (or per shortest cycle of a trace) than this is
/// refused unless `--force`: 20, where the estimate C/N² is already 1.8 percentage points and
/// the step is far outside the measured range; a handful of steps gives η above 100 %.
pub const STEPS_PER_CYCLE_FLOOR: f64 = 20.0;

/// The longest line of a trace or data file read, bytes (64 KiB; a header names a few
/// columns): a file with no newline is refused after this many bytes, not read whole.
pub const MAX_LINE_BYTES: usize = 64 * 1024;

/// The largest scenario file (TOML) read, bytes (1 MiB; the presets are under 2 KiB).
pub const MAX_SCENARIO_BYTES: u64 = 1024 * 1024;

static FORCE: AtomicBool = AtomicBool::new(false);

/// Lifts the work limit and the resolution floor for this process (the global `--force`).
pub fn set_force(on: bool) {
    FORCE.store(on, Ordering::Relaxed);
}

/// Whether `--force` was given.
pub fn forced() -> bool {
    FORCE.load(Ordering::Relaxed)
}

/// A command's work, estimated before it starts.
#[derive(Clone, Debug, PartialEq)]
pub struct Work {
    /// Core steps of one run (the time integrated over dt).
    pub steps_per_run: f64,
    /// How many runs: models × points × evaluations.
    pub runs: f64,
    /// The request, for the message ("the run (5 s at dt = 0.001 s)", "the sweep's 400
    /// points of 201000 steps").
    pub what: String,
    /// What to change to ask for less ("use fewer points in --x/--y").
    pub change: String,
}

impl Work {
    /// One run of `steps` core steps.
    pub fn run(steps: f64, what: impl Into<String>, change: impl Into<String>) -> Work {
        Work::runs(steps, 1.0, what, change)
    }

    /// `runs` runs of `steps` core steps each.
    pub fn runs(steps: f64, runs: f64, what: impl Into<String>, change: impl Into<String>) -> Work {
        Work {
            steps_per_run: steps,
            runs,
            what: what.into(),
            change: change.into(),
        }
    }

    /// The total in core steps.
    pub fn total(&self) -> f64 {
        self.steps_per_run * self.runs
    }
}

/// `x` to three significant digits, for an estimate in a message (the host's one number rule,
/// [`deg_sim::number`]).
pub fn rounded(x: f64) -> String {
    deg_sim::number::significant(x, 3)
}

/// Refuses `work` past [`WORK_LIMIT_STEPS`] (unless `--force`) or past [`HARD_LIMIT_STEPS`]
/// per run, naming the estimate, the limit and what to change.
pub fn check_work(work: &Work) -> Result<(), HostError> {
    let total = work.total();
    // Written so that NaN fails too.
    if work.steps_per_run.is_nan() || work.steps_per_run > HARD_LIMIT_STEPS {
        return Err(HostError::Usage(format!(
            "{} would take {} core steps{}, more than the {HARD_LIMIT_STEPS:e} any run may \
             take, even with --force: {}",
            work.what,
            rounded(work.steps_per_run),
            if work.runs == 1.0 { "" } else { " per run" },
            work.change
        )));
    }
    if total <= WORK_LIMIT_STEPS || forced() {
        return Ok(());
    }
    Err(HostError::Usage(format!(
        "{} would take {} core steps, more than the limit of {WORK_LIMIT_STEPS:e} (about {} \
         min of the core at 100 ns per step): {}, or give --force to run it anyway",
        work.what,
        rounded(total),
        rounded(total * 1.0e-7 / 60.0),
        work.change
    )))
}

/// A replay of a trace spanning `span_s` at the step `dt_s`: its work, and its resolution
/// against the trace's shortest cycle ([`crate::trace_features`]); the warning, if any.
pub fn check_replay(t: &[f64], y: &[f64], dt_s: f64) -> Result<Option<String>, HostError> {
    let span = t.last().copied().unwrap_or(0.0) - t.first().copied().unwrap_or(0.0);
    check_work(&Work::run(
        span / dt_s,
        format!(
            "the replay ({} s at dt = {} s)",
            rounded(span),
            number(dt_s)
        ),
        "shorten the trace or lengthen --dt",
    ))?;
    trace_resolution(t, y, dt_s)
}

/// The resolution of a replay at `dt_s` against the trace's shortest cycle
/// ([`crate::trace_features`]); nothing to judge when the trace is shorter than one step (the
/// run's own check refuses it).
pub fn trace_resolution(t: &[f64], y: &[f64], dt_s: f64) -> Result<Option<String>, HostError> {
    let span = t.last().copied().unwrap_or(0.0) - t.first().copied().unwrap_or(0.0);
    if span.is_nan() || span < dt_s {
        return Ok(None);
    }
    match crate::trace_features::shortest_cycle_s(t, y) {
        Some(cycle) => resolution(
            cycle / dt_s,
            &format!("the trace's shortest cycle ({} s)", rounded(cycle)),
            "shorten --dt",
        ),
        None => Ok(None),
    }
}

/// The estimated |Δη| of the core at `steps_per_cycle` steps per period (see
/// [`ETA_ERROR_CONSTANT`]).
pub fn eta_error(steps_per_cycle: f64) -> f64 {
    ETA_ERROR_CONSTANT / (steps_per_cycle * steps_per_cycle)
}

/// Judges a time step against the cycle it must resolve: `steps_per_cycle` core steps per
/// period (for a trace, per its shortest cycle), `what` the cycle ("the 1 Hz drive").
/// `change`: the flags that refine the step. `Ok(Some(warning))` when the estimated η error
/// exceeds [`ETA_ERROR_WARNING`]; an error below [`STEPS_PER_CYCLE_FLOOR`] unless `--force`.
pub fn resolution(
    steps_per_cycle: f64,
    what: &str,
    change: &str,
) -> Result<Option<String>, HostError> {
    let err = eta_error(steps_per_cycle);
    let text = format!(
        "{} core steps per cycle of {what}: the estimated error of η is ±{} percentage \
         points (|Δη| ≈ {ETA_ERROR_CONSTANT}/N², docs/model.md §10.8)",
        rounded(steps_per_cycle),
        rounded(100.0 * err)
    );
    if steps_per_cycle < STEPS_PER_CYCLE_FLOOR && !forced() {
        return Err(HostError::Usage(format!(
            "{text}; fewer than {STEPS_PER_CYCLE_FLOOR} steps per cycle are refused: \
             {change}, or give --force to run it anyway"
        )));
    }
    Ok((err > ETA_ERROR_WARNING).then(|| format!("{text}; {change} for a closer result")))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_error_estimate_is_the_measured_constant_over_n_squared() {
        assert_eq!(eta_error(1000.0), 7.1e-6);
        assert!((eta_error(20.0) - 0.01775).abs() < 1e-12);
        // 85 steps per cycle is the first without a warning.
        assert!(eta_error(85.0) <= ETA_ERROR_WARNING && eta_error(84.0) > ETA_ERROR_WARNING);
    }

    #[test]
    fn resolution_warns_then_refuses() {
        assert_eq!(resolution(1000.0, "the drive", "x").unwrap(), None);
        let w = resolution(50.0, "the drive", "x").unwrap().unwrap();
        assert!(w.contains("±0.284 percentage points"), "{w}");
        let e = resolution(5.0, "the drive", "x").unwrap_err();
        assert_eq!(e.exit_code(), 2);
        assert!(e.to_string().contains("--force"), "{e}");
    }

    #[test]
    fn work_past_the_limit_names_estimate_limit_and_change() {
        assert!(check_work(&Work::run(2.01e5, "the run", "x")).is_ok());
        let e = check_work(&Work::runs(2.01e5, 1e5, "the sweep", "use fewer points"))
            .unwrap_err()
            .to_string();
        assert!(e.contains("2.01e10 core steps"), "{e}");
        assert!(e.contains("limit of 1e9"), "{e}");
        assert!(e.contains("use fewer points, or give --force"), "{e}");
        assert!(check_work(&Work::run(f64::INFINITY, "the run", "x")).is_err());
        assert!(check_work(&Work::run(f64::NAN, "the run", "x")).is_err());
    }

    #[test]
    fn rounding_keeps_three_digits() {
        assert_eq!(rounded(4.990000000000009), "4.99");
        assert_eq!(rounded(201_000.4), "201000");
        assert_eq!(rounded(2.0123e10), "2.01e10");
        assert_eq!(rounded(0.28398), "0.284");
    }
}
