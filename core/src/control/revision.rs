//! The crest revision: once the crest of the wave under way has passed, its height is known and
//! only its trough is not, so the voltage decided at the boundary (planned for the highest
//! crest of the last cycles) can be raised for the wave actually under way.

use super::controller::Controller;
use super::decision::{ControlFlags, Decision, Prediction};
use super::replay::UNTRUSTED;
use super::search::highest_safe;
use crate::flags::Flags;
use crate::generator::Generator;
use crate::output::StepInput;
use crate::real::Real;

impl<T: Real, const M: usize> Controller<T, M> {
    /// `true` at the step the crest of the cycle in progress is passed, once a cycle: the
    /// first step whose stretch falls (below `previous`, the stretch of the step before) after
    /// the stretch rose at least half the last cycle's rise since the boundary. A smaller wave
    /// is not revised (its voltage stays the decided one).
    pub(super) fn past_crest<const N: usize>(
        &mut self,
        model: &Generator<T, N>,
        previous: T,
    ) -> bool {
        if !self.settings.crest_revision || self.revised || self.boundaries < 2 {
            return false;
        }
        let half = self.last_rise * T::from_f64(0.5);
        let risen = self.cycle_high - self.memory.origin();
        if model.stretch() >= previous || risen < half || risen <= T::ZERO {
            return false;
        }
        self.revised = true;
        true
    }

    /// The revision at the crest: the highest voltage within `ramp_v_per_cycle` above the
    /// decided one whose replay of the fall keeps the limits (the bisection of the boundary's
    /// decision, at most [`crate::max_replays`] replays of at most M + 1 steps). The target
    /// voltage and the charge guard's cap follow the chosen replay; when none above the decided
    /// voltage is safe, both stay.
    pub(super) fn revise<const N: usize>(&mut self, model: &Generator<T, N>) -> Decision<T> {
        let s = &self.settings;
        let (lo, hi) = (
            self.decided,
            (self.decided + s.ramp_v_per_cycle).min(s.voltage_max_v),
        );
        let mut decision = Decision {
            voltage_v: self.target,
            previous_v: self.decided,
            flags: ControlFlags::REVISED,
            ..Decision::default()
        };
        if hi <= lo {
            return decision;
        }
        let n = s.candidates as u32;
        let search = highest_safe(
            lo,
            hi,
            n,
            |v| self.predict_fall(model, v),
            |p| self.is_safe(p),
        );
        decision.lookahead_steps = search.steps;
        decision.prediction = search.lowest;
        if let Some(p) = search.best.filter(|p| p.voltage_v > self.target) {
            self.target = p.voltage_v;
            if self.settings.charge_guard {
                self.charge_cap = self.charge_cap.max(p.max_charge_c);
            }
            decision.voltage_v = p.voltage_v;
            decision.prediction = p;
        }
        decision
    }

    /// The replay of the fall from the crest just passed at priming voltage `voltage_v`, on a
    /// copy of `model` with the loop's load guard: the cycle's own rise mirrored (the recorded
    /// samples in reverse, at the memory's step), scaled from the crest to the lowest trough of
    /// the envelope (no higher than the cycle's start).
    pub(super) fn predict_fall<const N: usize>(
        &self,
        model: &Generator<T, N>,
        voltage_v: T,
    ) -> Prediction<T> {
        let mut copy = model.clone();
        copy.reset_window();
        let mut drain = self.drain;
        self.load_with(&drain, &mut copy);
        let mem = &self.memory;
        let crest = model.stretch();
        let origin = mem.origin();
        let trough = self.envelope.lowest().unwrap_or(origin).min(origin);
        let span = crest - origin;
        let gain = if span > T::from_f64(1e-9) {
            (crest - trough) / span
        } else {
            T::ONE
        };
        let dt = self.settings.step_s * T::from_u32(mem.stride());
        let mut p = Prediction {
            voltage_v,
            trusted: true,
            ..Prediction::default()
        };
        let samples = mem.samples().iter().rev().copied().chain(Some(origin));
        let mut battery_v = self.applied;
        for sample in samples {
            let membrane_v = copy.charge_c() / copy.capacitance_f();
            let goal = self.after_drain(&drain, voltage_v, membrane_v);
            battery_v = self.settings.slewed(battery_v, goal, dt);
            let input = StepInput {
                stretch: crest - gain * (crest - sample).max(T::ZERO),
                battery_v,
                dt_s: dt,
            };
            let flags = copy.advance(input);
            self.replay_drain(&mut drain, &mut copy, flags);
            p.steps += 1;
            p.trusted &= flags.bits() & UNTRUSTED.bits() == 0;
            p.tension_lost_steps += flags.contains(Flags::TENSION_LOST) as u32;
            p.max_field_ratio = p.max_field_ratio.max(self.field_ratio(&copy));
            p.max_charge_c = p.max_charge_c.max(copy.charge_c());
        }
        p.delta_e_j = copy.window().delta_e();
        p.stored_change_j = copy.electrostatic_energy_j() - model.electrostatic_energy_j();
        p.trusted &= p.delta_e_j.is_finite() && p.max_field_ratio.is_finite();
        p
    }
}
