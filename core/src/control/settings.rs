//! The controller's settings, checked when it is built.

use super::envelope::MAX_ENVELOPE_CYCLES;
use crate::error::{positive, within, ParamError};
use crate::real::Real;
use crate::registry::ParamField;

/// Most candidate voltages a decision chooses from: with a memory of M samples a decision
/// replays at most [`crate::max_replays`]`(candidates)` of them (7 for 33), each of at most
/// M + 1 model steps.
pub const MAX_CANDIDATES: u8 = 33;

/// What the controller may choose and what it must respect.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ControlSettings<T> {
    /// Largest accepted predicted peak E/E_B over the coming cycle (default 0.6).
    pub field_margin: T,
    /// Lowest priming voltage, V (≥ 0).
    pub voltage_min_v: T,
    /// Highest priming voltage, V (> voltage_min_v).
    pub voltage_max_v: T,
    /// Largest change of the priming voltage from one cycle to the next, V (> 0).
    pub ramp_v_per_cycle: T,
    /// The priming voltage before the first decision, V (within [min, max]).
    pub initial_v: T,
    /// Candidates per decision, evenly spaced over the ramp window (2 ..= [`MAX_CANDIDATES`]).
    pub candidates: u8,
    /// The control loop's step, s (> 0): the replay's step is this times the memory's stride.
    pub step_s: T,
    /// Safety factor on the planned fall (> 0): the replay falls from its peak by this times the
    /// fall to the lowest trough of the last `envelope_cycles` cycles (1 with one cycle = the
    /// last cycle repeats).
    pub stroke_scale: T,
    /// Cycles whose lowest trough the replay plans for (1 ..= [`MAX_ENVELOPE_CYCLES`]).
    pub envelope_cycles: u8,
    /// Within a cycle, cap the plate charge at the planned cycle's largest (lowers the applied
    /// voltage to Q_plan/C(λ) when the wave stretches the membrane further than planned).
    pub charge_guard: bool,
    /// Fewest control steps a recorded cycle must span to be trusted (≥ 1).
    pub min_cycle_steps: u32,
    /// The effective load the guard after the peak switches to, Ω (the range of
    /// `circuit.rext_ohm`): a switched converter drawing the trapped charge faster.
    pub drain_load_ohm: T,
    /// The share of the mechanical stress the electrical stress εE² may take after the peak
    /// before the guard switches to `drain_load_ohm` (in [0, 1); 0: no guard).
    pub drain_fraction: T,
    /// Revise the voltage once the crest of the wave under way has passed (the first fall
    /// after the stretch rose half the last cycle's rise): the crest is then known, only the
    /// trough is not, and a voltage up to `ramp_v_per_cycle` above the decided one tops the
    /// membrane's charge up while its capacitance is largest.
    pub crest_revision: bool,
    /// Fastest change of the applied voltage, V/s (> 0): a step ΔV charges the membrane through
    /// Rs and loses ½ C ΔV² (docs/model.md §4); a ramp over a time t ≫ Rs·C (≈ 3 ms) loses
    /// about C ΔV² Rs C / t.
    pub slew_v_per_s: T,
}

impl<T: Real> ControlSettings<T> {
    /// Margin 0.6, 0.1–10 kV, 1 kV per cycle, 17 candidates, start at 1 kV, 1 ms steps, the
    /// rise to the highest crest and the fall to the lowest trough of the last 16 cycles
    /// (unscaled), the charge guard on, cycles of at least 100 steps, and the guard after the
    /// peak switching to 10 MΩ when the electrical stress reaches 95 % of the mechanical one or
    /// the field the margin, the crest revision on, and the applied voltage slewed at most
    /// 1 MV/s (1 kV a 1 ms step: a step of the ramp window at once; slower ramps harvested
    /// less on the design seeds, docs/control.md).
    pub fn default_for_step(step_s: T) -> Self {
        ControlSettings {
            field_margin: T::from_f64(0.6),
            voltage_min_v: T::from_f64(100.0),
            voltage_max_v: T::from_f64(10.0e3),
            ramp_v_per_cycle: T::from_f64(1000.0),
            initial_v: T::from_f64(1000.0),
            candidates: 17,
            step_s,
            stroke_scale: T::ONE,
            envelope_cycles: 16,
            charge_guard: true,
            min_cycle_steps: 100,
            drain_load_ohm: T::from_f64(10.0e6),
            drain_fraction: T::from_f64(0.95),
            crest_revision: true,
            slew_v_per_s: T::from_f64(1.0e6),
        }
    }

    /// `from` moved towards `to` by at most `slew_v_per_s` × `dt_s`, V.
    #[inline]
    pub fn slewed(&self, from: T, to: T, dt_s: T) -> T {
        let most = self.slew_v_per_s * dt_s;
        to.clamp_to(from - most, from + most)
    }

    /// Checks every field, naming the first invalid one.
    ///
    /// # Errors
    /// A [`ParamError`] naming the field out of range.
    pub fn validate(&self) -> Result<(), ParamError> {
        within(
            ParamField::ControlFieldMargin,
            self.field_margin,
            f64::MIN_POSITIVE,
            1.0,
            "in (0, 1]",
        )?;
        within(
            ParamField::ControlVoltageMin,
            self.voltage_min_v,
            0.0,
            f64::MAX,
            "finite and >= 0",
        )?;
        within(
            ParamField::ControlVoltageMax,
            self.voltage_max_v,
            self.voltage_min_v.to_f64() + f64::MIN_POSITIVE,
            f64::MAX,
            "finite and > control.voltage_min_v",
        )?;
        positive(ParamField::ControlRamp, self.ramp_v_per_cycle)?;
        within(
            ParamField::ControlInitial,
            self.initial_v,
            self.voltage_min_v.to_f64(),
            self.voltage_max_v.to_f64(),
            "within [control.voltage_min_v, control.voltage_max_v]",
        )?;
        within(
            ParamField::ControlCandidates,
            T::from_u32(self.candidates as u32),
            2.0,
            MAX_CANDIDATES as f64,
            "in 2..=33",
        )?;
        positive(ParamField::ControlStep, self.step_s)?;
        positive(ParamField::ControlStrokeScale, self.stroke_scale)?;
        within(
            ParamField::ControlEnvelopeCycles,
            T::from_u32(self.envelope_cycles as u32),
            1.0,
            MAX_ENVELOPE_CYCLES as f64,
            "in 1..=16",
        )?;
        within(
            ParamField::ControlMinCycleSteps,
            T::from_u32(self.min_cycle_steps),
            1.0,
            f64::MAX,
            ">= 1",
        )?;
        positive(ParamField::ControlSlew, self.slew_v_per_s)?;
        self.validate_guard()
    }

    /// The load guard's settings: a drain load in the range of `circuit.rext_ohm`, a share in
    /// [0, 1).
    fn validate_guard(&self) -> Result<(), ParamError> {
        let load = ParamField::CircuitRext.range();
        if let Some(range) = load.filter(|r| !r.contains(self.drain_load_ohm.to_f64())) {
            return Err(ParamError::new(
                ParamField::ControlDrainLoad,
                None,
                self.drain_load_ohm,
                range.expected,
            ));
        }
        within(
            ParamField::ControlDrainFraction,
            self.drain_fraction,
            0.0,
            1.0 - f64::EPSILON,
            "in [0, 1)",
        )?;
        Ok(())
    }
}
