//! A run with the priming voltage chosen in the loop: the core's [`Controller`] (model
//! predictive) or a constant voltage (the paper's fixed battery), on a stretch given as a
//! function of time, with the totals the failure rule judges and one row per cycle.

use deg_core::{
    ControlSettings, Controller, CycleSummary, Decision, Flags, Generator, InitialState,
    ParamError, Params, StepInput,
};

/// Samples of stretch the controller keeps of a cycle.
pub const MEMORY: usize = 128;

/// How the priming voltage is chosen.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Strategy {
    /// The model-predictive controller.
    Mpc,
    /// A constant voltage, V.
    Fixed(f64),
}

impl Strategy {
    /// The strategy's name in reports: `mpc` or `fixed`.
    pub fn name(&self) -> &'static str {
        match self {
            Strategy::Mpc => "mpc",
            Strategy::Fixed(_) => "fixed",
        }
    }
}

/// Totals of a run, the keys of `deg control`'s JSON; energies in J for the model's membrane.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ControlTotals {
    /// Completed cycles.
    pub cycles: u32,
    /// Energy from the battery, J.
    pub e_in_j: f64,
    /// Energy into the load, J.
    pub e_out_j: f64,
    /// ΔE = E_out − E_in, J.
    pub delta_e_j: f64,
    /// Largest |E|/E_B of the run.
    pub max_field_ratio: f64,
    /// Steps with |E| ≥ E_B.
    pub breakdown_steps: u64,
    /// Steps with a negative in-plane stress (the membrane lost its tension).
    pub tension_lost_steps: u64,
    /// Steps of the run.
    pub steps: u64,
}

impl ControlTotals {
    /// The failure rule: no breakdown, max E/E_B ≤ 1.05 × `margin`, tension lost in at most
    /// 0.1 % of the steps.
    pub fn passes(&self, margin: f64) -> bool {
        self.breakdown_steps == 0
            && self.max_field_ratio <= Self::field_ratio_limit(margin)
            && self.tension_lost_steps as f64 <= self.tension_lost_limit()
    }

    /// The rule's bound on max E/E_B for a field margin `margin`: 1.05 × `margin`.
    pub fn field_ratio_limit(margin: f64) -> f64 {
        1.05 * margin
    }

    /// The rule's bound on the steps with tension lost: 0.1 % of the run's steps.
    pub fn tension_lost_limit(&self) -> f64 {
        1e-3 * self.steps as f64
    }

    /// Counts one step of field ratio `ratio` (breakdown when ≥ 1), with the tension `lost` or
    /// not.
    fn count(&mut self, ratio: f64, lost: bool) {
        self.max_field_ratio = self.max_field_ratio.max(ratio);
        self.breakdown_steps += (ratio >= 1.0) as u64;
        self.tension_lost_steps += lost as u64;
    }

    /// Takes the cycles and the energies of the run's end from `model`.
    fn close<const N: usize>(&mut self, model: &Generator<f64, N>) {
        let e = model.window();
        self.cycles = model.cycles().completed();
        self.e_in_j = e.e_in;
        self.e_out_j = e.e_out;
        self.delta_e_j = e.delta_e();
    }
}

/// One completed cycle.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize)]
pub struct CycleRow {
    /// Start of the cycle (its opening minimum), s.
    pub start_s: f64,
    /// Length, s.
    pub duration_s: f64,
    /// Priming voltage applied at the cycle's end, V.
    pub voltage_v: f64,
    /// Realised ΔE of the cycle, J.
    pub delta_e_j: f64,
    /// Realised largest |E|/E_B of the cycle.
    pub max_field_ratio: f64,
    /// Steps of the cycle with a negative in-plane stress.
    pub tension_lost_steps: u64,
    /// Smallest priming voltage applied in the cycle (below `voltage_v` when the charge guard
    /// acted), V.
    pub min_applied_v: f64,
    /// Stretch range of the cycle (min, max).
    pub stretch_range: (f64, f64),
    /// What the controller predicted for it (0 without a prediction), J.
    pub predicted_delta_e_j: f64,
    /// The predicted largest |E|/E_B (0 without a prediction).
    pub predicted_max_field_ratio: f64,
    /// The decision's flags that chose the voltage (`deg_core::ControlFlags` bits).
    pub control_flags: u8,
    /// Model steps the decision replayed.
    pub lookahead_steps: u32,
}

/// One recorded step of a controlled run (for plots).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ControlPoint {
    /// Time, s.
    pub time_s: f64,
    /// Stretch λ.
    pub stretch: f64,
    /// The priming voltage applied, V.
    pub voltage_v: f64,
    /// |E|/E_B.
    pub field_ratio: f64,
    /// ΔE = E_out − E_in since the start, J.
    pub delta_e_j: f64,
}

impl ControlPoint {
    /// The point of `model` at `time_s`, with `voltage_v` applied and field ratio `ratio`.
    fn of<const N: usize>(
        model: &Generator<f64, N>,
        time_s: f64,
        voltage_v: f64,
        ratio: f64,
    ) -> Self {
        ControlPoint {
            time_s,
            stretch: model.stretch(),
            voltage_v,
            field_ratio: ratio,
            delta_e_j: model.window().delta_e(),
        }
    }
}

/// Runs `params` for `duration_s` at step `settings.step_s` on `stretch(t)`, with the voltage
/// of `strategy`; the field ratio E/E_B is the model's own (the breakdown law of `params`).
///
/// # Errors
/// The core's [`ParamError`] when the parameters or settings are invalid.
pub fn run_controlled<const N: usize>(
    params: Params<f64, N>,
    stretch: impl Fn(f64) -> f64,
    duration_s: f64,
    strategy: Strategy,
    settings: ControlSettings<f64>,
) -> Result<(ControlTotals, Vec<CycleRow>), ParamError> {
    let run = (strategy, settings);
    let (totals, rows, _) = run_recorded(params, stretch, duration_s, run, 0)?;
    Ok((totals, rows))
}

/// What one cycle of a controlled run gathers until the cycle detector closes it.
struct CycleTally {
    max_field_ratio: f64,
    tension_lost_steps: u64,
    min_applied_v: f64,
    stretch_range: (f64, f64),
}

impl CycleTally {
    fn new() -> Self {
        CycleTally {
            max_field_ratio: 0.0,
            tension_lost_steps: 0,
            min_applied_v: f64::INFINITY,
            stretch_range: (f64::INFINITY, f64::NEG_INFINITY),
        }
    }

    fn add(&mut self, field_ratio: f64, tension_lost: bool, battery_v: f64, stretch: f64) {
        self.max_field_ratio = self.max_field_ratio.max(field_ratio);
        self.tension_lost_steps += tension_lost as u64;
        self.min_applied_v = self.min_applied_v.min(battery_v);
        self.stretch_range = (
            self.stretch_range.0.min(stretch),
            self.stretch_range.1.max(stretch),
        );
    }

    /// The row of the cycle `c` that closed with `voltage_v` applied, beside what the decision
    /// `pending` that chose its voltage predicted.
    fn row(&self, c: &CycleSummary<f64>, voltage_v: f64, pending: &Decision<f64>) -> CycleRow {
        CycleRow {
            start_s: c.start_s,
            duration_s: c.duration_s,
            voltage_v,
            delta_e_j: c.delta_e(),
            max_field_ratio: self.max_field_ratio,
            tension_lost_steps: self.tension_lost_steps,
            min_applied_v: self.min_applied_v,
            stretch_range: self.stretch_range,
            predicted_delta_e_j: pending.prediction.delta_e_j,
            predicted_max_field_ratio: pending.prediction.max_field_ratio,
            control_flags: pending.flags.0,
            lookahead_steps: pending.lookahead_steps,
        }
    }
}

/// The model relaxed at `stretch0` and the controller of `run`, its first voltage the
/// strategy's own (clamped to the settings' range).
#[allow(clippy::type_complexity)]
fn start<const N: usize>(
    params: Params<f64, N>,
    stretch0: f64,
    run: &(Strategy, ControlSettings<f64>),
) -> Result<(Generator<f64, N>, Controller<f64, MEMORY>), ParamError> {
    let (strategy, settings) = *run;
    let initial = match strategy {
        Strategy::Mpc => settings.initial_v,
        Strategy::Fixed(v) => v,
    };
    let settings = ControlSettings {
        initial_v: initial.clamp(settings.voltage_min_v, settings.voltage_max_v),
        ..settings
    };
    let model = Generator::new(params, InitialState::relaxed(stretch0))?;
    Ok((model, Controller::new(settings, stretch0)?))
}

/// [`run_controlled`] with `run` = (strategy, settings), also recording every
/// `every`-th step (none when 0).
///
/// # Errors
/// The core's [`ParamError`] when the parameters or settings are invalid.
pub fn run_recorded<const N: usize>(
    params: Params<f64, N>,
    stretch: impl Fn(f64) -> f64,
    duration_s: f64,
    run: (Strategy, ControlSettings<f64>),
    every: u64,
) -> Result<(ControlTotals, Vec<CycleRow>, Vec<ControlPoint>), ParamError> {
    let (mut model, mut control) = start(params, stretch(0.0), &run)?;
    let strategy = run.0;
    let h = run.1.step_s;
    let steps = (duration_s / h).round() as u64;
    let mut totals = ControlTotals {
        steps,
        ..ControlTotals::default()
    };
    let (mut rows, mut points) = (Vec::new(), Vec::new());
    let mut tally = CycleTally::new();
    let mut pending = Decision::default();
    for k in 1..=steps {
        let battery_v = match strategy {
            Strategy::Mpc => {
                control.apply_load(&mut model);
                control.voltage()
            }
            Strategy::Fixed(v) => v,
        };
        let input = StepInput {
            stretch: stretch(k as f64 * h),
            battery_v,
            dt_s: h,
        };
        let flags = model.advance(input);
        let ratio = model.margins().field_ratio;
        let lost = flags.contains(Flags::TENSION_LOST);
        totals.count(ratio, lost);
        tally.add(ratio, lost, battery_v, model.stretch());
        if every > 0 && k % every == 0 {
            points.push(ControlPoint::of(&model, k as f64 * h, battery_v, ratio));
        }
        let decision = match strategy {
            Strategy::Mpc => control.observe(&model, flags),
            Strategy::Fixed(_) => None,
        };
        if flags.contains(Flags::CYCLE_CLOSED) {
            if let Some(c) = model.cycles().last() {
                rows.push(tally.row(c, battery_v, &pending));
            }
            tally = CycleTally::new();
            pending = decision.unwrap_or_default();
        }
    }
    totals.close(&model);
    Ok((totals, rows, points))
}

/// The best constant voltage on the grid `voltages` that passes the failure rule, with its
/// totals (`None` if none passes).
pub fn best_fixed<const N: usize>(
    params: Params<f64, N>,
    stretch: impl Fn(f64) -> f64 + Sync,
    duration_s: f64,
    settings: ControlSettings<f64>,
    voltages: &[f64],
) -> Option<(f64, ControlTotals)> {
    let margin = settings.field_margin;
    voltages
        .iter()
        .filter_map(|&v| {
            let strategy = Strategy::Fixed(v);
            let (t, _) = run_controlled(params, &stretch, duration_s, strategy, settings).ok()?;
            t.passes(margin).then_some((v, t))
        })
        .max_by(|a, b| a.1.delta_e_j.total_cmp(&b.1.delta_e_j))
}

/// [`best_fixed`] by bisection over the ascending grid `voltages`: the highest voltage that
/// passes the rule, in ⌈log₂ n⌉ + 2 runs instead of n. It assumes what a constant voltage
/// shows: a higher voltage traps more charge, so the field and the electrical stress that take
/// the tension away grow with it (the voltages that pass are the lowest k), and ΔE grows with
/// it among those that pass. `tests/control_waves.rs` checks it against the full scan.
pub fn best_fixed_bisected<const N: usize>(
    params: Params<f64, N>,
    stretch: impl Fn(f64) -> f64 + Sync,
    duration_s: f64,
    settings: ControlSettings<f64>,
    voltages: &[f64],
) -> Option<(f64, ControlTotals)> {
    let margin = settings.field_margin;
    let run = |i: usize| {
        let v = *voltages.get(i)?;
        let (t, _) =
            run_controlled(params, &stretch, duration_s, Strategy::Fixed(v), settings).ok()?;
        t.passes(margin).then_some((v, t))
    };
    let mut best = run(0)?;
    let last = voltages.len() - 1;
    if let Some(top) = run(last) {
        return Some(top);
    }
    // Voltage `good` passes, `bad` does not.
    let (mut good, mut bad) = (0, last);
    while bad - good > 1 {
        let mid = good + (bad - good) / 2;
        match run(mid) {
            Some(found) => (good, best) = (mid, found),
            None => bad = mid,
        }
    }
    Some(best)
}
