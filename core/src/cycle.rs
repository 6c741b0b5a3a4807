//! Online cycle metrics: cycle boundaries found in the stretch signal itself, the summary of
//! the last completed cycle, and (optionally, beside the model) the last K summaries in a
//! fixed-size [`CycleHistory`].
//!
//! A cycle runs from one minimum of λ to the next. A minimum counts once λ has risen more than
//! the hysteresis above it, and a new minimum can only start after λ has fallen more than the
//! hysteresis below the running maximum, so noise smaller than the hysteresis never splits a
//! cycle. Boundaries fall on samples: the increments up to and including the minimum sample
//! belong to the cycle that ends there. The stretch before the first detected minimum belongs
//! to no cycle.

mod history;
mod open;
mod partial;
mod restart;

pub use history::CycleHistory;
pub use open::OpenCycle;

use crate::energy::{Energies, EnergyAccumulator, EnergyScales};
use crate::real::Real;
use partial::Partial;

/// One completed cycle.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct CycleSummary<T> {
    /// Time of the opening minimum, s since the model started.
    pub start_s: T,
    /// Length of the cycle, s.
    pub duration_s: T,
    /// The cycle's energies, J.
    pub energies: Energies<T>,
    /// The smallest in-plane nominal stress min(S1, S2) over the cycle, Pa (< 0: wrinkling).
    pub min_stress_pa: T,
    /// Smallest and largest stretch of the cycle.
    pub stretch_min: T,
    /// Largest stretch of the cycle.
    pub stretch_max: T,
    /// Largest |true field| of the cycle, V/m (docs/model.md §13).
    pub max_field_v_per_m: T,
    /// Largest |E|/E_B of the cycle: breakdown at ≥ 1 (docs/model.md §13).
    pub max_field_ratio: T,
    /// Smallest voltage-controlled stability margin 1 − k_el/k_mech of the cycle: pull-in at
    /// ≤ 0 (docs/model.md §13).
    pub min_stability_margin: T,
    /// Largest λ/λ_R of the cycle: rupture at ≥ 1 (docs/model.md §13).
    pub max_stretch_ratio: T,
}

impl<T: Real> CycleSummary<T> {
    /// ΔE = E_out − E_in, J.
    pub fn delta_e(&self) -> T {
        self.energies.delta_e()
    }
    /// η = ΔE/(E_in + W_mech), a fraction.
    pub fn eta(&self) -> T {
        self.energies.eta()
    }
    /// The smallest in-plane stress of the cycle, Pa: the loss-of-tension margin (< 0: tension
    /// lost), the same value as [`CycleSummary::min_stress_pa`].
    pub fn min_tension_pa(&self) -> T {
        self.min_stress_pa
    }
    /// Every field widened to f64 (exact).
    pub fn to_f64(&self) -> CycleSummary<f64> {
        CycleSummary {
            start_s: self.start_s.to_f64(),
            duration_s: self.duration_s.to_f64(),
            energies: self.energies.to_f64(),
            min_stress_pa: self.min_stress_pa.to_f64(),
            stretch_min: self.stretch_min.to_f64(),
            stretch_max: self.stretch_max.to_f64(),
            max_field_v_per_m: self.max_field_v_per_m.to_f64(),
            max_field_ratio: self.max_field_ratio.to_f64(),
            min_stability_margin: self.min_stability_margin.to_f64(),
            max_stretch_ratio: self.max_stretch_ratio.to_f64(),
        }
    }
}

/// What one step's end state gives its cycle's extremes (docs/model.md §13).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StepExtremes<T> {
    /// min(S1, S2), Pa.
    pub min_stress_pa: T,
    /// |E|, V/m.
    pub field_v_per_m: T,
    /// |E|/E_B, dimensionless.
    pub field_ratio: T,
    /// k_el/k_mech, dimensionless (the stability margin is 1 − this).
    pub instability: T,
}

impl<T: Real> StepExtremes<T> {
    /// A state with only its stress known (the other extremes at 0).
    pub fn stress_only(min_stress_pa: T) -> Self {
        StepExtremes {
            min_stress_pa,
            field_v_per_m: T::ZERO,
            field_ratio: T::ZERO,
            instability: T::ZERO,
        }
    }
    pub(super) fn none() -> Self {
        StepExtremes {
            min_stress_pa: T::MAX,
            field_v_per_m: -T::MAX,
            field_ratio: -T::MAX,
            instability: -T::MAX,
        }
    }
    /// The worse of each: the smaller stress, the larger field and ratios.
    #[inline(always)]
    pub(super) fn worst(&self, o: &Self) -> Self {
        let mut worst = *self;
        worst.absorb(o);
        worst
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Phase {
    /// Waiting for λ to rise above the candidate minimum + hysteresis.
    SeekingMinimum,
    /// Waiting for λ to fall below the running maximum − hysteresis.
    SeekingMaximum,
}
/// The cycle detector: finds cycle boundaries, keeps the open cycle's sums, the energy window
/// and the summary of the last completed cycle. Keep more summaries in a [`CycleHistory`].
///
/// The fields the step touches come first, in declaration order (`repr(C)`), so that they sit
/// within the Cortex-M4F's ±1 KiB load offset of the model's base and need no address
/// arithmetic; the cycle's summaries and the window's sums, read at boundaries, follow.
#[derive(Clone, Debug)]
#[repr(C)]
pub struct CycleTracker<T> {
    /// Index of the current part, 0 or 1.
    open: usize,
    hysteresis: T,
    extreme: T,
    candidate_time: T,
    phase: Phase,
    /// The pending slot still holds the cycle that closed at the last boundary: its energies
    /// join `closed_since_mark` and the slot is emptied when the phase turns to seeking a
    /// minimum again (the first step that can write the pending part), so that the closing step
    /// does not carry that work too.
    settling: bool,
    /// A step joined the pending part since it was last emptied or became the current one
    /// (read on every new candidate minimum instead of the part's own emptiness).
    pending_used: bool,
    has_boundary: bool,
    /// ½V0 and ½mV0 (each step gives h; ½h is formed and kept per block).
    scales: EnergyScales<T>,
    /// The open cycle's two parts: `parts[open]` runs from the last boundary to the candidate
    /// minimum (the current part), `parts[open ^ 1]` after it (the pending part). A boundary
    /// turns the pending part into the current one by flipping `open`, not by copying it.
    parts: [Partial<T>; 2],
    /// λ_R, for the cycle's largest λ/λ_R.
    rupture_stretch: T,
    boundary_time: T,
    completed: u32,
    last: Option<CycleSummary<T>>,
    /// Energies of the cycles closed since the window mark.
    closed_since_mark: EnergyAccumulator<T>,
    /// What `current + pending` held at the mark (subtracted once, when that cycle closes;
    /// `None` once subtracted, so that a close without a mark in its cycle skips it).
    mark_offset: Option<EnergyAccumulator<T>>,
    /// The stretch before the first boundary, once that boundary is found ([`OpenCycle`]).
    head: Option<CycleSummary<T>>,
}

impl<T: Real> CycleTracker<T> {
    /// A detector with the given hysteresis (stretch units, > 0), starting at `stretch`, time 0,
    /// for a membrane of reference volume `volume_m3` loaded in `loaded_directions` (m in
    /// W_mech = m V0 ∫ S1 dλ, docs/model.md §6).
    pub fn new(hysteresis: T, stretch: T, volume_m3: T, loaded_directions: T) -> Self {
        let half = T::from_f64(0.5);
        Self {
            hysteresis,
            rupture_stretch: T::MAX,
            scales: EnergyScales {
                half_step_s: T::ZERO,
                half_volume_m3: half * volume_m3,
                half_mech_m3: half * loaded_directions * volume_m3,
            },
            phase: Phase::SeekingMinimum,
            extreme: stretch,
            candidate_time: T::ZERO,
            has_boundary: false,
            boundary_time: T::ZERO,
            parts: [Partial::empty(), Partial::empty()],
            open: 0,
            completed: 0,
            last: None,
            closed_since_mark: EnergyAccumulator::new(),
            mark_offset: None,
            settling: false,
            pending_used: false,
            head: None,
        }
    }

    /// The same detector with the rupture stretch λ_R (> 0) the cycles' largest λ/λ_R is
    /// measured against (without it, against the largest finite value).
    pub fn with_rupture_stretch(mut self, rupture_stretch: T) -> Self {
        self.rupture_stretch = rupture_stretch;
        self
    }

    /// The energies since the last [`CycleTracker::mark_window`] (or the start), J: the closed
    /// cycles since then plus the open one, less what the open one held at the mark. Keeping the
    /// window this way costs nothing per step.
    pub fn window(&self) -> Energies<T> {
        let (current, pending) = self.current_and_pending();
        let mut total = self.closed_since_mark;
        let mut offset = self.mark_offset.as_ref();
        // A cycle that closed on the last step and is not settled yet: what settling will do.
        let empty = Partial::empty();
        let pending = if self.settling {
            total.merge(&pending.energies);
            if let Some(o) = offset.take() {
                total.merge_negated(o);
            }
            &empty
        } else {
            pending
        };
        total.merge(&current.total());
        total.merge(&pending.total());
        if let Some(offset) = offset {
            total.merge_negated(offset);
        }
        total.value()
    }

    /// Starts a new energy window at the current sample.
    pub fn mark_window(&mut self) {
        self.settle();
        self.closed_since_mark = EnergyAccumulator::new();
        let (current, pending) = self.current_and_pending();
        let mut open = current.total();
        open.merge(&pending.total());
        self.mark_offset = Some(open);
    }

    /// Feeds the step of length `dt_s` that ended at `time` with stretch `stretch`, its unscaled
    /// energy increments (unscaled: multiplied by ½h and the volume once per block) and its smallest in-plane stress. Returns `true`
    /// if this sample closed a cycle (its summary is then [`CycleTracker::last`]).
    #[inline(always)]
    pub fn update(&mut self, time: T, dt_s: T, stretch: T, raw: Energies<T>, stress: T) -> bool {
        self.update_with(time, dt_s, stretch, raw, &StepExtremes::stress_only(stress))
    }

    /// [`CycleTracker::update`] with every extreme of the step's end state (its stress, field,
    /// breakdown and stability ratios).
    #[inline(always)]
    pub fn update_with(
        &mut self,
        time: T,
        dt_s: T,
        stretch: T,
        raw: Energies<T>,
        stress: &StepExtremes<T>,
    ) -> bool {
        // Which part the step joins: the pending one while λ is above the candidate minimum.
        let to_pending = match self.phase {
            Phase::SeekingMinimum => {
                if stretch <= self.extreme {
                    // A new candidate minimum: everything up to it belongs to the current cycle.
                    self.extreme = stretch;
                    self.candidate_time = time;
                    if self.pending_used {
                        self.absorb_pending();
                    }
                    false
                } else {
                    self.pending_used = true;
                    true
                }
            }
            Phase::SeekingMaximum => {
                self.extreme = self.extreme.max(stretch);
                if stretch < self.extreme - self.hysteresis {
                    self.phase = Phase::SeekingMinimum;
                    self.extreme = stretch;
                    self.candidate_time = time;
                    self.settle();
                }
                false
            }
        };
        let part = &mut self.parts[(self.open ^ to_pending as usize) & 1];
        part.add(raw, dt_s, &self.scales, stress, stretch);
        if to_pending && stretch > self.extreme + self.hysteresis {
            self.phase = Phase::SeekingMaximum;
            self.extreme = stretch;
            return self.close();
        }
        false
    }

    /// The current and the pending part.
    #[inline(always)]
    fn current_and_pending(&self) -> (&Partial<T>, &Partial<T>) {
        let [a, b] = &self.parts;
        if self.open == 0 {
            (a, b)
        } else {
            (b, a)
        }
    }

    /// A lower minimum after a rise below the hysteresis: the rise joins the current cycle.
    #[cold]
    #[inline(never)]
    fn absorb_pending(&mut self) {
        let [a, b] = &mut self.parts;
        let (current, pending) = if self.open == 0 { (a, b) } else { (b, a) };
        current.merge(pending);
        *pending = Partial::empty();
        self.pending_used = false;
    }

    /// Closes the cycle at the candidate minimum; `true` if it was a complete cycle (the
    /// stretch before the first boundary is none).
    #[cold]
    #[inline(never)]
    fn close(&mut self) -> bool {
        // The finished cycle is totalled in registers (its sums stored back) and read in place;
        // the pending part becomes the current one by the flip of `open`, and the finished one,
        // now in the pending slot, is merged into the window and emptied at the next maximum
        // (`settle`). Nothing is copied; the first boundary folds nothing unless there is a
        // head to keep.
        let finished = &mut self.parts[self.open & 1];
        let start = self.boundary_time;
        let had_boundary = self.has_boundary;
        self.has_boundary = true;
        self.boundary_time = self.candidate_time;
        if had_boundary {
            let energies = finished.fold_block();
            let (worst, stretch_max) = (finished.worst, finished.stretch_max);
            self.last = Some(CycleSummary {
                start_s: start,
                duration_s: self.candidate_time - start,
                energies,
                min_stress_pa: worst.min_stress_pa,
                stretch_min: finished.stretch_min,
                stretch_max,
                max_field_v_per_m: worst.field_v_per_m,
                max_field_ratio: worst.field_ratio,
                min_stability_margin: T::ONE - worst.instability,
                max_stretch_ratio: stretch_max / self.rupture_stretch,
            });
            self.completed = self.completed.saturating_add(1);
        } else {
            self.keep_head(start);
        }
        self.open ^= 1;
        self.settling = true;
        self.pending_used = false;
        had_boundary
    }

    /// The rest of a boundary, at the next maximum: the closed cycle's energies join the window
    /// (less the mark's offset if the mark fell in that cycle), and its slot is emptied to be
    /// the pending part. Nothing to do unless a cycle closed since.
    #[cold]
    #[inline(never)]
    fn settle(&mut self) {
        if !self.settling {
            return;
        }
        self.settling = false;
        let closed = &mut self.parts[(self.open ^ 1) & 1];
        self.closed_since_mark.merge(&closed.energies);
        if let Some(offset) = &self.mark_offset {
            self.closed_since_mark.merge_negated(offset);
        }
        self.mark_offset = None;
        *closed = Partial::empty();
    }

    /// Number of cycles completed since the start.
    pub fn completed(&self) -> u32 {
        self.completed
    }

    /// The most recent completed cycle.
    pub fn last(&self) -> Option<&CycleSummary<T>> {
        self.last.as_ref()
    }
}
