//! The controller proper: record, predict, choose.

use super::decision::{ControlFlags, Decision, Prediction};
use super::drain::DrainGuard;
use super::envelope::StrokeEnvelope;
use super::memory::StretchMemory;
use super::search::highest_safe;
use super::settings::ControlSettings;
use crate::error::ParamError;
use crate::flags::Flags;
use crate::generator::Generator;
use crate::real::Real;
use crate::registry::ParamField;

/// A model-predictive priming-voltage controller with a memory of `M` stretch samples; the
/// breakdown strength is the model's own (its parameters' breakdown law).
///
/// Call [`Controller::observe`] after every control step with the model and the step's flags;
/// apply [`Controller::voltage`] as the battery voltage of the next step. Work per step: one
/// sample stored and one field ratio; per decision: at most
/// [`crate::max_replays`]`(candidates) × (M + 1)` model steps.
#[derive(Clone, Debug)]
pub struct Controller<T, const M: usize> {
    pub(super) settings: ControlSettings<T>,
    pub(super) memory: StretchMemory<T, M>,
    pub(super) envelope: StrokeEnvelope<T>,
    /// The decided priming voltage of the cycle in progress, V.
    pub(super) decided: T,
    /// The voltage to apply now, V: `decided`, lowered by the charge guard.
    pub(super) applied: T,
    /// The charge guard's cap Q_plan, C (zero: no cap).
    pub(super) charge_cap: T,
    pub(super) last_safe: T,
    /// Largest realised |E|/E_B of the cycle in progress.
    pub(super) cycle_ratio: T,
    pub(super) cycle_tension_lost: bool,
    pub(super) boundaries: u32,
    /// The load guard after the peak of the cycle in progress.
    pub(super) drain: DrainGuard,
    /// The model's own load, Ω, as seen while the guard did not act (the replays start at it).
    pub(super) base_load: T,
    /// The voltage the applied one moves towards, V: `decided`, or the crest revision's.
    pub(super) target: T,
    /// `true` once the cycle in progress was revised at its crest (or passed it).
    pub(super) revised: bool,
    /// Highest stretch of the cycle in progress.
    pub(super) cycle_high: T,
    /// The last closed cycle's rise from its start to its peak.
    pub(super) last_rise: T,
}

impl<T: Real, const M: usize> Controller<T, M> {
    /// A controller starting at `settings.initial_v` with the stretch at `stretch`.
    ///
    /// # Errors
    /// A [`ParamError`] naming the first invalid setting (or `control.memory` if M < 4 or odd).
    pub fn new(settings: ControlSettings<T>, stretch: T) -> Result<Self, ParamError> {
        settings.validate()?;
        if M < 4 || !M.is_multiple_of(2) {
            return Err(ParamError::new(
                ParamField::ControlMemory,
                None,
                T::from_u32(M as u32),
                "even and >= 4",
            ));
        }
        Ok(Controller {
            settings,
            memory: StretchMemory::new(stretch),
            envelope: StrokeEnvelope::new(settings.envelope_cycles),
            decided: settings.initial_v,
            applied: settings.initial_v,
            charge_cap: T::ZERO,
            last_safe: settings.initial_v,
            cycle_ratio: T::ZERO,
            cycle_tension_lost: false,
            boundaries: 0,
            drain: DrainGuard::default(),
            base_load: T::ZERO,
            target: settings.initial_v,
            revised: false,
            cycle_high: stretch,
            last_rise: T::ZERO,
        })
    }

    /// The priming voltage to apply now, V: the decided one, lowered by the charge guard.
    #[inline]
    pub fn voltage(&self) -> T {
        self.applied
    }

    /// The effective load to apply now, Ω: the drain load while the guard after the peak acts,
    /// `None` for the circuit's own.
    #[inline]
    pub fn load_ohm(&self) -> Option<T> {
        self.drain
            .draining()
            .then_some(self.settings.drain_load_ohm)
    }

    /// Sets `model`'s load for the next step ([`Generator::set_load`]): the drain load while
    /// the guard acts, the model's own otherwise (as this controller last saw it without the
    /// guard). Returns the load applied, Ω. Call it before every step, as
    /// [`Controller::voltage`] is applied.
    #[inline]
    pub fn apply_load<const N: usize>(&self, model: &mut Generator<T, N>) -> T {
        self.load_with(&self.drain, model)
    }

    /// Sets `model`'s load to what the guard `drain` asks for: the drain load while it drains,
    /// the base load otherwise. The loop and the replays both set their loads here, from the
    /// one guard ([`DrainGuard::observe`] decides when it latches and when it lets go).
    pub(super) fn load_with<const N: usize>(
        &self,
        drain: &DrainGuard,
        model: &mut Generator<T, N>,
    ) -> T {
        let load = if drain.draining() {
            self.settings.drain_load_ohm
        } else if self.base_load > T::ZERO {
            self.base_load
        } else {
            return model.params().circuit.rext_ohm;
        };
        if model.params().circuit.rext_ohm != load {
            // Both loads are valid: the drain load was checked with the settings, the base
            // load is the model's own; on an error the model keeps its load.
            let _ = model.set_load(load);
        }
        load
    }

    /// The priming voltage decided for the cycle in progress, V.
    #[inline]
    pub fn decided_voltage(&self) -> T {
        self.decided
    }

    /// The settings.
    pub fn settings(&self) -> &ControlSettings<T> {
        &self.settings
    }

    /// The stretch recorded since the last boundary.
    pub fn memory(&self) -> &StretchMemory<T, M> {
        &self.memory
    }

    /// |E|/E_B at the model's last step (its margins, docs/model.md §13).
    #[inline]
    pub fn field_ratio<const N: usize>(&self, model: &Generator<T, N>) -> T {
        model.margins().field_ratio
    }

    /// Records the step the model just took; at a cycle boundary (the step's flags hold
    /// [`Flags::CYCLE_CLOSED`]) decides the next cycle's voltage and returns the decision.
    pub fn observe<const N: usize>(
        &mut self,
        model: &Generator<T, N>,
        flags: Flags,
    ) -> Option<Decision<T>> {
        let previous = self.memory.latest();
        self.memory.push(model.stretch());
        self.cycle_high = self.cycle_high.max(model.stretch());
        self.cycle_ratio = self.cycle_ratio.max(self.field_ratio(model));
        self.cycle_tension_lost |= flags.contains(Flags::TENSION_LOST);
        if !self.drain.draining() {
            self.base_load = model.params().circuit.rext_ohm;
        }
        if !flags.contains(Flags::CYCLE_CLOSED) {
            let (fraction, field) = (self.settings.drain_fraction, self.drain_field());
            self.drain.observe(model, flags, fraction, field);
            let revision = self.past_crest(model, previous).then(|| self.revise(model));
            self.applied = self.guarded(model);
            return revision;
        }
        let decision = self.decide(model);
        self.decided = decision.voltage_v;
        self.target = decision.voltage_v;
        self.charge_cap = self.cap_of(&decision);
        self.applied = self.guarded(model);
        self.last_rise = self.memory.stroke().rise;
        (self.revised, self.cycle_high) = (false, model.stretch());
        self.memory.restart(model.stretch());
        let membrane_v = model.charge_c() / model.capacitance_f();
        self.drain.restart(membrane_v > decision.voltage_v);
        self.cycle_ratio = T::ZERO;
        self.cycle_tension_lost = false;
        Some(decision)
    }

    /// The charge guard's cap for the cycle `decision` opens: the plan's largest charge; when no
    /// candidate was safe, the lowest one's scaled by margin/ratio (the trough's field is
    /// proportional to the trapped charge); none without a trusted prediction.
    fn cap_of(&self, decision: &Decision<T>) -> T {
        let p = &decision.prediction;
        if !self.settings.charge_guard || !p.trusted {
            return T::ZERO;
        }
        if !decision.flags.contains(ControlFlags::NO_SAFE_CANDIDATE) {
            return p.max_charge_c;
        }
        let shrink = (self.settings.field_margin / p.max_field_ratio).min(T::ONE);
        p.max_charge_c * shrink
    }

    /// The charge guard: the priming voltage acts only while the diode conducts, and then the
    /// membrane charges towards Q = C(λ) φo (docs/model.md §4.4); applying at most Q_plan/C(λ)
    /// keeps the plate charge within the plan's largest when the wave stretches the membrane
    /// further than planned. Once the diode blocks, no voltage can take charge back.
    /// The applied voltage moves towards that goal at most `slew_v_per_s` a step.
    fn guarded<const N: usize>(&self, model: &Generator<T, N>) -> T {
        let membrane_v = model.charge_c() / model.capacitance_f();
        let target = self.after_drain(&self.drain, self.target, membrane_v);
        let goal = if self.charge_cap <= T::ZERO {
            target
        } else {
            target.min(self.charge_cap / model.capacitance_f())
        };
        self.settings
            .slewed(self.applied, goal, self.settings.step_s)
    }

    /// The voltage `raised` by the crest revision, once the guard `drain` has drained: back to
    /// the one decided at the boundary, and while it drains no higher than
    /// `FOLLOW_SHARE` × `membrane_v` (φC = Q/C, V; docs/model.md §4.4) nor lower than
    /// `voltage_min_v`. The battery so follows the membrane down: the diode stays blocked and
    /// the drain takes the charge below the decided voltage's C φo, where a battery held at
    /// φo would stop it (the loop and the revision's replay both apply it here).
    pub(super) fn after_drain(&self, drain: &DrainGuard, raised: T, membrane_v: T) -> T {
        if drain.draining() {
            let follow = membrane_v * T::from_f64(crate::control::drain::FOLLOW_SHARE);
            raised
                .min(self.decided)
                .min(follow)
                .max(self.settings.voltage_min_v)
        } else if drain.acted() {
            raised.min(self.decided)
        } else {
            raised
        }
    }

    /// The decision at a boundary, from the recording of the cycle that just closed.
    pub fn decide<const N: usize>(&mut self, model: &Generator<T, N>) -> Decision<T> {
        self.boundaries = self.boundaries.saturating_add(1);
        let previous_v = self.decided;
        if self.cycle_ratio <= self.settings.field_margin && !self.cycle_tension_lost {
            self.last_safe = previous_v;
        }
        let mut decision = Decision {
            voltage_v: previous_v,
            previous_v,
            ..Decision::default()
        };
        // The first boundary closes a recording that started before any cycle did.
        if self.boundaries == 1 {
            decision.flags = ControlFlags::NOT_READY;
            return decision;
        }
        self.envelope.push(self.memory.stroke());
        let (lo, hi) = self.ramp_window(previous_v);
        if self.memory.steps() < self.settings.min_cycle_steps as u64 || self.memory.overflowed() {
            return self.fall_back(decision, lo, hi);
        }
        let n = self.settings.candidates as u32;
        let search = highest_safe(lo, hi, n, |v| self.predict(model, v), |p| self.is_safe(p));
        decision.lookahead_steps = search.steps;
        match search.best {
            Some(p) => {
                decision.voltage_v = p.voltage_v;
                decision.prediction = p;
            }
            None if !search.any_trusted => return self.fall_back(decision, lo, hi),
            None => {
                decision.voltage_v = lo;
                decision.prediction = search.lowest;
                decision.flags = ControlFlags::NO_SAFE_CANDIDATE;
            }
        }
        decision.flags.0 |= self.ramp_flag(decision.voltage_v, lo, hi).0;
        decision
    }

    /// The field ratio at which the guard after the peak drains.
    pub(super) fn drain_field(&self) -> T {
        self.settings.field_margin * T::from_f64(crate::control::drain::FIELD_SHARE)
    }

    pub(super) fn is_safe(&self, p: &Prediction<T>) -> bool {
        p.trusted && p.tension_lost_steps == 0 && p.max_field_ratio <= self.settings.field_margin
    }

    /// The voltages reachable from `v` within the ramp limit and the voltage range.
    fn ramp_window(&self, v: T) -> (T, T) {
        let s = &self.settings;
        let lo = (v - s.ramp_v_per_cycle).max(s.voltage_min_v);
        let hi = (v + s.ramp_v_per_cycle).min(s.voltage_max_v);
        (lo.min(hi), hi)
    }

    fn fall_back(&self, mut decision: Decision<T>, lo: T, hi: T) -> Decision<T> {
        decision.voltage_v = self.last_safe.clamp_to(lo, hi);
        decision.flags = ControlFlags::FALLBACK;
        decision.flags.0 |= self.ramp_flag(decision.voltage_v, lo, hi).0;
        decision
    }

    fn ramp_flag(&self, v: T, lo: T, hi: T) -> ControlFlags {
        let s = &self.settings;
        let on_ramp = (v == hi && hi < s.voltage_max_v) || (v == lo && lo > s.voltage_min_v);
        if on_ramp {
            ControlFlags::RAMP_LIMITED
        } else {
            ControlFlags::NONE
        }
    }
}
