//! The last K cycle summaries, kept beside a model.

use super::{CycleSummary, CycleTracker};
use crate::real::Real;
use heapless::Deque;

/// The last `K` (≥ 1) cycle summaries, oldest first, kept beside a model (no heap): feed it with
/// [`CycleHistory::record`] after a step flagged [`crate::Flags::CYCLE_CLOSED`], or let
/// [`crate::Generator::run_with_history`] do it.
#[derive(Clone, Debug, Default)]
pub struct CycleHistory<T, const K: usize> {
    /// A `Deque` rather than `HistoryBuf`: its writes have no bounds-check panic path.
    summaries: Deque<CycleSummary<T>, K>,
}

impl<T: Real, const K: usize> CycleHistory<T, K> {
    /// Empty.
    pub fn new() -> Self {
        Self {
            summaries: Deque::new(),
        }
    }

    /// Appends `summary`, dropping the oldest when `K` are kept already.
    pub fn push(&mut self, summary: CycleSummary<T>) {
        if self.summaries.is_full() {
            self.summaries.pop_front();
        }
        // Cannot fail: there is room now.
        let _ = self.summaries.push_back(summary);
    }

    /// Appends the tracker's last cycle if a step with `flags` closed one.
    #[inline]
    pub fn record(&mut self, flags: crate::Flags, tracker: &CycleTracker<T>) {
        if flags.contains(crate::Flags::CYCLE_CLOSED) {
            if let Some(summary) = tracker.last() {
                self.push(*summary);
            }
        }
    }

    /// The most recent summary.
    pub fn last(&self) -> Option<&CycleSummary<T>> {
        self.summaries.back()
    }

    /// The stored summaries, oldest first (at most `K`).
    pub fn iter(&self) -> impl Iterator<Item = &CycleSummary<T>> {
        self.summaries.iter()
    }

    /// Number of summaries stored (≤ `K`).
    pub fn len(&self) -> usize {
        self.summaries.len()
    }

    /// `true` if none is stored.
    pub fn is_empty(&self) -> bool {
        self.summaries.is_empty()
    }
}
