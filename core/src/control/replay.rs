//! The boundary's replay of the coming cycle: the last cycle's shape, planned from the present
//! stretch to the envelope's highest crest and lowest trough, run at one candidate voltage on a
//! copy of the model with the loop's load guard.

use super::controller::Controller;
use super::decision::Prediction;
use super::drain::DrainGuard;
use crate::flags::Flags;
use crate::generator::Generator;
use crate::output::StepInput;
use crate::real::Real;

impl<T: Real, const M: usize> Controller<T, M> {
    /// The replay of the coming cycle at priming voltage `voltage_v`, on a copy of `model`.
    pub fn predict<const N: usize>(&self, model: &Generator<T, N>, voltage_v: T) -> Prediction<T> {
        let mut copy = model.clone();
        copy.reset_window();
        // The base load is valid: it is the model's own (checked when the model was built).
        let _ = copy.set_load(self.base_load);
        let mut drain = DrainGuard::default();
        let mem = &self.memory;
        let now = model.stretch();
        let plan = self.plan();
        let origin = mem.origin();
        let dt = self.settings.step_s * T::from_u32(mem.stride());
        let mut p = Prediction {
            voltage_v,
            trusted: true,
            ..Prediction::default()
        };
        let tail = (mem.tail_steps() > 0).then(|| {
            (
                mem.latest(),
                self.settings.step_s * T::from_u32(mem.tail_steps()),
            )
        });
        let steps = mem.samples().iter().map(|&s| (s, dt)).chain(tail);
        let mut acting = false;
        let mut battery_v = self.applied;
        for (i, (sample, dt_s)) in steps.enumerate() {
            let planned = if i <= plan.peak {
                plan.rise_gain * (sample - origin)
            } else {
                plan.rise_gain * (plan.peak_stretch - origin)
                    - plan.fall_gain * (plan.peak_stretch - sample)
            };
            battery_v = self.settings.slewed(battery_v, voltage_v, dt_s);
            let input = StepInput {
                stretch: now + planned,
                battery_v,
                dt_s,
            };
            let flags = copy.advance(input);
            self.replay_drain(&mut drain, &mut copy, flags);
            p.steps += 1;
            p.trusted &= flags.bits() & UNTRUSTED.bits() == 0;
            // Until the diode first conducts the battery does not act: the cycle in progress
            // ends as it would at any candidate, and judging it would judge none of them.
            acting |= flags.contains(Flags::CONDUCTING);
            if !acting {
                continue;
            }
            p.tension_lost_steps += flags.contains(Flags::TENSION_LOST) as u32;
            p.max_field_ratio = p.max_field_ratio.max(self.field_ratio(&copy));
            p.max_charge_c = p.max_charge_c.max(copy.charge_c());
        }
        p.delta_e_j = copy.window().delta_e();
        p.stored_change_j = copy.electrostatic_energy_j() - model.electrostatic_energy_j();
        p.trusted &= p.delta_e_j.is_finite() && p.max_field_ratio.is_finite();
        p
    }

    /// The coming cycle's plan: the last cycle's shape from the present stretch, its rise
    /// stretched to reach the highest crest of the envelope and its fall to `stroke_scale`
    /// times the fall to the lowest trough of the envelope (neither less than the last
    /// cycle's own). Planning the last crest only, the charge guard (which caps the charge at
    /// the plan's) cut every larger wave short: on the design seeds that harvested 0.49–0.96 of
    /// the best constant voltage, against 0.72–1.21 with the highest crest (docs/control.md).
    fn plan(&self) -> Plan<T> {
        let last = self.memory.stroke();
        let tiny = T::from_f64(1e-9);
        let peak_stretch = self.memory.origin() + last.rise;
        let highest = self.envelope.highest().unwrap_or(last.trough + last.fall);
        let rise = last.rise.max(highest - self.memory.latest());
        let rise_gain = if last.rise > tiny {
            rise / last.rise
        } else {
            T::ONE
        };
        let planned_peak = self.memory.latest() + rise_gain * last.rise;
        let lowest = self.envelope.lowest().unwrap_or(last.trough);
        let fall = self.settings.stroke_scale * last.fall.max(planned_peak - lowest);
        let fall_gain = if last.fall > tiny {
            fall / last.fall
        } else {
            self.settings.stroke_scale
        };
        Plan {
            peak: last.peak,
            peak_stretch,
            rise_gain,
            fall_gain,
        }
    }

    /// The load guard in a replay, as in the loop: the guard observes the step `copy` just
    /// took, and the copy's load for its next step follows the guard (the drain load once it
    /// latches, the base load again when it lets go as the diode conducts again).
    pub(super) fn replay_drain<const N: usize>(
        &self,
        drain: &mut DrainGuard,
        copy: &mut Generator<T, N>,
        flags: Flags,
    ) {
        let (fraction, field) = (self.settings.drain_fraction, self.drain_field());
        drain.observe(copy, flags, fraction, field);
        self.load_with(drain, copy);
    }
}

/// A replay step flagged with any of these is not trusted.
pub(super) const UNTRUSTED: Flags = Flags::from_bits(
    Flags::INPUT_INVALID.bits() | Flags::INPUT_SATURATED.bits() | Flags::DIODE_NOT_CONVERGED.bits(),
);

/// How the recorded cycle maps onto the planned one: samples up to `peak` rise by `rise_gain`
/// times theirs, the rest fall from the planned peak by `fall_gain` times theirs.
#[derive(Clone, Copy, Debug)]
struct Plan<T> {
    peak: usize,
    peak_stretch: T,
    rise_gain: T,
    fall_gain: T,
}
