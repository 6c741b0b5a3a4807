//! Online cycle metrics: cycle boundaries found in the stretch signal itself, and the last K
//! cycle summaries in a fixed-size history.
//!
//! A cycle runs from one minimum of λ to the next. A minimum counts once λ has risen more than
//! the hysteresis above it, and a new minimum can only start after λ has fallen more than the
//! hysteresis below the running maximum, so noise smaller than the hysteresis never splits a
//! cycle. Boundaries fall on samples: the increments up to and including the minimum sample
//! belong to the cycle that ends there. The stretch before the first detected minimum belongs
//! to no cycle.

use crate::energy::{Energies, EnergyAccumulator};
use crate::real::Real;
use heapless::Deque;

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
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Phase {
    /// Waiting for λ to rise above the candidate minimum + hysteresis.
    SeekingMinimum,
    /// Waiting for λ to fall below the running maximum − hysteresis.
    SeekingMaximum,
}

/// Steps summed plainly before their block joins the compensated sums: a block of 16 loses at
/// most ~16 roundings of its own size, and the compensated add runs once per block, not per step.
const BLOCK: u8 = 16;

/// Per-cycle accumulation of what happened since the opening boundary.
#[derive(Clone, Copy, Debug, Default)]
struct Partial<T> {
    energies: EnergyAccumulator<T>,
    block: Energies<T>,
    block_len: u8,
    min_stress: T,
    stretch_min: T,
    stretch_max: T,
}

impl<T: Real> Partial<T> {
    fn empty() -> Self {
        Self {
            energies: EnergyAccumulator::new(),
            block: Energies::default(),
            block_len: 0,
            min_stress: T::MAX,
            stretch_min: T::MAX,
            stretch_max: -T::MAX,
        }
    }
    #[inline]
    fn add(&mut self, d: &Energies<T>, stress: T, stretch: T) {
        self.block.accumulate(d);
        self.block_len += 1;
        if self.block_len >= BLOCK {
            self.energies.add(&self.block);
            self.block = Energies::default();
            self.block_len = 0;
        }
        self.min_stress = self.min_stress.min(stress);
        self.stretch_min = self.stretch_min.min(stretch);
        self.stretch_max = self.stretch_max.max(stretch);
    }
    /// The compensated total, the open block included.
    fn total(&self) -> EnergyAccumulator<T> {
        let mut e = self.energies;
        e.add(&self.block);
        e
    }
    fn is_empty(&self) -> bool {
        self.min_stress == T::MAX
    }
    fn merge(&mut self, o: &Self) {
        self.energies.merge(&o.total());
        self.min_stress = self.min_stress.min(o.min_stress);
        self.stretch_min = self.stretch_min.min(o.stretch_min);
        self.stretch_max = self.stretch_max.max(o.stretch_max);
    }
}

/// The cycle detector and the history of the last `K` cycles.
#[derive(Clone, Debug)]
pub struct CycleTracker<T, const K: usize> {
    hysteresis: T,
    phase: Phase,
    extreme: T,
    candidate_time: T,
    has_boundary: bool,
    boundary_time: T,
    /// From the last boundary to the candidate minimum.
    current: Partial<T>,
    /// After the candidate minimum.
    pending: Partial<T>,
    completed: u32,
    /// The last K summaries, oldest first. A `Deque` rather than `HistoryBuf`: its writes have
    /// no bounds-check panic path (checked by the no-panic test).
    history: Deque<CycleSummary<T>, K>,
    /// Energies of the cycles closed since the window mark.
    closed_since_mark: EnergyAccumulator<T>,
    /// What `current + pending` held at the mark (subtracted once, when that cycle closes).
    mark_offset: EnergyAccumulator<T>,
}

impl<T: Real, const K: usize> CycleTracker<T, K> {
    /// A detector with the given hysteresis (stretch units, > 0), starting at `stretch`, time 0.
    pub fn new(hysteresis: T, stretch: T) -> Self {
        Self {
            hysteresis,
            phase: Phase::SeekingMinimum,
            extreme: stretch,
            candidate_time: T::ZERO,
            has_boundary: false,
            boundary_time: T::ZERO,
            current: Partial::empty(),
            pending: Partial::empty(),
            completed: 0,
            history: Deque::new(),
            closed_since_mark: EnergyAccumulator::new(),
            mark_offset: EnergyAccumulator::new(),
        }
    }

    /// The energies since the last [`CycleTracker::mark_window`] (or the start), J: the closed
    /// cycles since then plus the open one, less what the open one held at the mark. Keeping the
    /// window this way costs nothing per step.
    pub fn window(&self) -> Energies<T> {
        let mut total = self.closed_since_mark;
        total.merge(&self.current.total());
        total.merge(&self.pending.total());
        total.merge_negated(&self.mark_offset);
        total.value()
    }

    /// Starts a new energy window at the current sample.
    pub fn mark_window(&mut self) {
        self.closed_since_mark = EnergyAccumulator::new();
        let mut open = self.current.total();
        open.merge(&self.pending.total());
        self.mark_offset = open;
    }

    /// Feeds the step that ended at `time` with stretch `stretch`, its energy increments and its
    /// smallest in-plane stress. Returns the summary of a cycle that this sample closed.
    pub fn update(
        &mut self,
        time: T,
        stretch: T,
        increments: &Energies<T>,
        stress: T,
    ) -> Option<CycleSummary<T>> {
        match self.phase {
            Phase::SeekingMinimum => {
                if stretch <= self.extreme {
                    // A new candidate minimum: everything up to it belongs to the current cycle.
                    self.extreme = stretch;
                    self.candidate_time = time;
                    if !self.pending.is_empty() {
                        let pending = core::mem::replace(&mut self.pending, Partial::empty());
                        self.current.merge(&pending);
                    }
                    self.current.add(increments, stress, stretch);
                    None
                } else {
                    self.pending.add(increments, stress, stretch);
                    if stretch > self.extreme + self.hysteresis {
                        self.phase = Phase::SeekingMaximum;
                        self.extreme = stretch;
                        self.close()
                    } else {
                        None
                    }
                }
            }
            Phase::SeekingMaximum => {
                self.extreme = self.extreme.max(stretch);
                if stretch < self.extreme - self.hysteresis {
                    self.phase = Phase::SeekingMinimum;
                    self.extreme = stretch;
                    self.candidate_time = time;
                }
                self.current.add(increments, stress, stretch);
                None
            }
        }
    }

    /// Closes the cycle at the candidate minimum.
    fn close(&mut self) -> Option<CycleSummary<T>> {
        let finished = core::mem::replace(&mut self.current, self.pending);
        self.pending = Partial::empty();
        let finished_total = finished.total();
        self.closed_since_mark.merge(&finished_total);
        self.closed_since_mark.merge_negated(&self.mark_offset);
        self.mark_offset = EnergyAccumulator::new();
        let start = self.boundary_time;
        let had_boundary = self.has_boundary;
        self.has_boundary = true;
        self.boundary_time = self.candidate_time;
        if !had_boundary {
            return None;
        }
        let summary = CycleSummary {
            start_s: start,
            duration_s: self.candidate_time - start,
            energies: finished_total.value(),
            min_stress_pa: finished.min_stress,
            stretch_min: finished.stretch_min,
            stretch_max: finished.stretch_max,
        };
        self.completed = self.completed.saturating_add(1);
        if self.history.is_full() {
            self.history.pop_front();
        }
        // Cannot fail: there is room now (and with K = 0 nothing is kept).
        let _ = self.history.push_back(summary);
        Some(summary)
    }

    /// Number of cycles completed since the start.
    pub fn completed(&self) -> u32 {
        self.completed
    }

    /// The most recent completed cycle.
    pub fn last(&self) -> Option<&CycleSummary<T>> {
        self.history.back()
    }

    /// The stored cycles, oldest first (at most `K`).
    pub fn history(&self) -> impl Iterator<Item = &CycleSummary<T>> {
        self.history.iter()
    }
}
