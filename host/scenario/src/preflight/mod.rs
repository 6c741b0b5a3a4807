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

mod table;

pub use table::limits_table;

/// The most core steps a command does without `--force`: 10⁹, one to two minutes of the core
/// on one core of the build machine (70–130 ns per step, BENCHMARKS.md). The paper's case
/// takes 2.01·10⁵ steps. A command whose fixed defaults need more has a limit of its own
/// ([`PAPER_WORK_LIMIT_STEPS`]), given with [`Work::within`].
pub const WORK_LIMIT_STEPS: f64 = 1.0e9;

/// `deg paper`'s own limit without `--force`: 2.5·10⁹ core steps. Its reproduction is fixed
/// (every published number: the tables' 201 s runs on the reference, the η curves, with `--out`
/// the 9 η maps): 1.07·10⁹ core steps at its defaults and 1.63·10⁹ with `--out`, more than
/// [`WORK_LIMIT_STEPS`]. The limit holds the defaults with `--out` and about half again for a
/// finer `--map-grid` or `--steps-per-cycle` (two to four minutes on two cores).
pub const PAPER_WORK_LIMIT_STEPS: f64 = 2.5e9;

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

/// Solver steps of the reference per period of the drive at rtol 1e-8: 260 (the paper's 201 s
/// run at 1 Hz takes about 52 000 BDF steps, `deg_sim::reference`). A trace's period is one of
/// its cycles ([`crate::trace_features::cycles`]).
pub const REFERENCE_STEPS_PER_PERIOD: f64 = 260.0;

/// How the reference's steps grow as rtol tightens: ∝ (rtol / 1e-8)^−0.157 (52 000 steps at
/// 1e-8, 107 000 at 1e-10 on the paper's run: ln(107/52)/ln(100) = 0.157).
pub const REFERENCE_RTOL_EXPONENT: f64 = 0.157;

/// The cost of one step of the reference solver in core steps: 11, the ratio of their CPU
/// times per step, measured with the release build (`/usr/bin/time`, user time):
/// `deg cycle --preset cycle-vc-1hz --window-start 2000` takes 0.20 s on the core (2.0·10⁶
/// steps, 0.10 µs each) and 0.56 s with `--engine reference` (about 5.2·10⁵ solver steps,
/// 1.08 µs each); with `--rext 1e-9`, a stiff circuit that stops at the solver's maximum of
/// 10⁷ steps, 12.6 s (1.26 µs each). A stiff circuit takes more steps per period than the
/// estimate, which is made for the paper's circuit.
pub const REFERENCE_STEP_COST: f64 = 11.0;

/// The most rows (and heel strides) `deg trace` makes, even with `--force`: 10⁸ (about 3 GB
/// of CSV, held in memory until the file is committed whole).
pub const MAX_TRACE_ROWS: f64 = 1.0e8;

/// The cost of one row of `deg trace waves` in core steps: 13 (64 cosines and the CSV text;
/// `deg trace waves --duration 10000`, 10⁶ rows, takes 1.32 s of user time in the release
/// build, against 0.10 µs per core step).
pub const WAVE_ROW_COST: f64 = 13.0;

/// The cost of one row of `deg trace heel` in core steps: 4 (`deg trace heel --duration
/// 10000`, 10⁶ rows, 0.42 s of user time). Each stride costs about one more.
pub const HEEL_ROW_COST: f64 = 4.0;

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
    /// The most core steps allowed without `--force`: [`WORK_LIMIT_STEPS`] unless the
    /// command has its own ([`Work::within`]).
    pub limit: f64,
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
            limit: WORK_LIMIT_STEPS,
        }
    }

    /// The same work held against the command's own limit `steps` (one of this module's
    /// constants, listed in [`limits_table`]).
    pub fn within(self, steps: f64) -> Work {
        Work {
            limit: steps,
            ..self
        }
    }

    /// The total in core steps.
    pub fn total(&self) -> f64 {
        self.steps_per_run * self.runs
    }
}

/// The reference solver's steps over `periods` periods of its drive at `rtol`
/// ([`REFERENCE_STEPS_PER_PERIOD`], [`REFERENCE_RTOL_EXPONENT`]). What the run would take: the
/// solver itself gives up at 10⁷ steps (`deg_sim::reference::SolverOptions::max_steps`).
pub fn reference_solver_steps(periods: f64, rtol: f64) -> f64 {
    REFERENCE_STEPS_PER_PERIOD * periods.max(1.0) * (rtol / 1.0e-8).powf(-REFERENCE_RTOL_EXPONENT)
}

/// The reference solver's work over `periods` periods at `rtol`, in core steps, and the words
/// that say how it was counted ("on the reference (2.6e4 solver steps at rtol 1e-8, 12 core
/// steps each)").
pub fn reference_work(periods: f64, rtol: f64) -> (f64, String) {
    let solver = reference_solver_steps(periods, rtol);
    (
        solver * REFERENCE_STEP_COST,
        format!(
            "on the reference ({} solver steps at rtol {}, {} core steps each)",
            rounded(solver),
            number(rtol),
            REFERENCE_STEP_COST
        ),
    )
}

/// `x` to three significant digits, for an estimate in a message (the host's one number rule,
/// [`deg_sim::number`]).
pub fn rounded(x: f64) -> String {
    deg_sim::number::significant(x, 3)
}

/// Refuses `work` past its limit ([`WORK_LIMIT_STEPS`] or its command's own; unless `--force`) or past [`HARD_LIMIT_STEPS`]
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
    if total <= work.limit || forced() {
        return Ok(());
    }
    Err(HostError::Usage(format!(
        "{} would take {} core steps, more than the limit of {:e} (about {} \
         min of the core at 100 ns per step): {}, or give --force to run it anyway",
        work.what,
        rounded(total),
        work.limit,
        rounded(total * 1.0e-7 / 60.0),
        work.change
    )))
}

/// A generated trace of `rows` rows at `row_cost` core steps each, built from `strides`
/// strides (0 for waves): refused past [`MAX_TRACE_ROWS`] always, and past the work limit
/// unless `--force`. `what`: "the waves trace".
pub fn check_trace(rows: f64, strides: f64, row_cost: f64, what: &str) -> Result<(), HostError> {
    let change = "shorten --duration or lengthen --sample";
    // Written so that NaN fails too.
    if !(rows <= MAX_TRACE_ROWS && strides <= MAX_TRACE_ROWS) {
        let (count, unit, change) = if rows > MAX_TRACE_ROWS || rows.is_nan() {
            (rows, "rows", change)
        } else {
            (strides, "strides", "shorten --duration or lower --cadence")
        };
        return Err(HostError::Usage(format!(
            "{what} would have {} {unit}, more than the {MAX_TRACE_ROWS:e} a trace may have, \
             even with --force: {change}",
            rounded(count)
        )));
    }
    check_work(&Work::run(
        rows * row_cost + strides,
        format!(
            "{what} ({} rows at {row_cost} core steps each)",
            rounded(rows)
        ),
        change,
    ))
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
    fn the_reference_estimate_is_its_measured_steps_and_rtol_order() {
        // The paper's 201 periods: about 52 000 solver steps at 1e-8, 107 000 at 1e-10.
        let at_8 = reference_solver_steps(201.0, 1e-8);
        assert!((at_8 - 52_260.0).abs() < 1e-6, "{at_8}");
        let at_10 = reference_solver_steps(201.0, 1e-10);
        assert!((at_10 / 107_000.0 - 1.0).abs() < 0.01, "{at_10}");
        let (work, how) = reference_work(201.0, 1e-8);
        assert_eq!(work, 52_260.0 * REFERENCE_STEP_COST);
        assert!(
            how.contains("52300 solver steps at rtol 1e-8, 11 core steps each"),
            "{how}"
        );
        // A bad rtol is NaN, and NaN work is refused.
        assert!(check_work(&Work::run(reference_work(1.0, f64::NAN).0, "r", "x")).is_err());
    }

    #[test]
    fn a_trace_is_refused_past_its_rows_or_its_work() {
        assert!(check_trace(1e6, 0.0, WAVE_ROW_COST, "the waves trace").is_ok());
        let e = check_trace(8e7, 0.0, WAVE_ROW_COST, "the waves trace").unwrap_err();
        assert!(
            e.to_string().contains("8e7 rows at 13 core steps each"),
            "{e}"
        );
        let e = check_trace(2e8, 0.0, HEEL_ROW_COST, "t")
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("2e8 rows") && e.contains("even with --force"),
            "{e}"
        );
        let e = check_trace(1e4, 1e9, HEEL_ROW_COST, "t")
            .unwrap_err()
            .to_string();
        assert!(e.contains("1e9 strides") && e.contains("--cadence"), "{e}");
        assert!(check_trace(f64::NAN, 0.0, 1.0, "t").is_err());
    }

    #[test]
    fn rounding_keeps_three_digits() {
        assert_eq!(rounded(4.990000000000009), "4.99");
        assert_eq!(rounded(201_000.4), "201000");
        assert_eq!(rounded(2.0123e10), "2.01e10");
        assert_eq!(rounded(0.28398), "0.284");
    }
}
