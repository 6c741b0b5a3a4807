//! What a run is asked for and what it returns, the same for both engines.
//!
//! Time is discretised on the core's grid t_k = k·dt (k = 0 … steps): energy windows and
//! sample grids are ranges of step indices, so that the core and the reference integrate and
//! report exactly the same intervals and times.

use crate::error::{HostError, InternalError};
use crate::model::ModelSpec;
use crate::record::Sample;
use crate::signal::Excitation;
use deg_core::{CycleSummary, Energies};

/// Steps `start` … `end` of the grid, as an energy window: the energy of the steps that end at
/// `start + 1` … `end`, i.e. over [start·dt, end·dt].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StepRange {
    /// First step index (the window's start time is start·dt).
    pub start: u64,
    /// Last step index.
    pub end: u64,
}

impl StepRange {
    /// [start·dt, end·dt] in s.
    pub fn times(&self, dt_s: f64) -> (f64, f64) {
        (self.start as f64 * dt_s, self.end as f64 * dt_s)
    }
}

/// Record the state at every `every`-th step index from `start` to `end` (inclusive).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Grid {
    /// First step index recorded.
    pub start: u64,
    /// Last step index that may be recorded.
    pub end: u64,
    /// Stride, ≥ 1.
    pub every: u64,
}

impl Grid {
    /// The step indices of the grid.
    pub fn indices(&self) -> impl Iterator<Item = u64> {
        let every = self.every.max(1);
        (self.start..=self.end).step_by(every as usize)
    }

    /// The number of samples.
    pub fn len(&self) -> usize {
        if self.end < self.start {
            0
        } else {
            ((self.end - self.start) / self.every.max(1) + 1) as usize
        }
    }

    /// `true` if the grid has no sample.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// The most samples a run may keep in memory over all its grids: 2·10^7 (about 3 GB; the
/// time series of the default run has 201 001).
pub const MAX_SAMPLES: u64 = 20_000_000;

/// A run to do.
pub struct Request<'a> {
    /// The model.
    pub spec: &'a ModelSpec,
    /// λ(t) and φo(t).
    pub excitation: &'a dyn Excitation,
    /// Core time step, s (the grid's spacing for both engines).
    pub dt_s: f64,
    /// Number of steps: the run covers [0, steps·dt].
    pub steps: u64,
    /// Energy windows, ascending and not overlapping.
    pub windows: Vec<StepRange>,
    /// Sample grids (one sample list each).
    pub grids: Vec<Grid>,
    /// Collect the core's per-cycle summaries (core engine only).
    pub cycles: bool,
}

/// What a run returned (SI units).
#[derive(Clone, Debug, Default)]
pub struct Outcome {
    /// The samples of each grid of the request.
    pub samples: Vec<Vec<Sample>>,
    /// The energies of each window of the request, J.
    pub windows: Vec<Energies<f64>>,
    /// The cycles the core's detector closed (core engine, if asked), J.
    pub cycles: Vec<CycleSummary<f64>>,
    /// The stretch before the detector's first minimum, as a partial summary, read from the
    /// core at the end of the run (core engine, with `cycles`; `None` when the run started at a
    /// minimum or found none), J.
    pub head: Option<CycleSummary<f64>>,
    /// The cycle in progress at the end of the run, as a partial summary from its opening
    /// minimum (t = 0 if none was found) to the last step (core engine, with `cycles`), J.
    pub open_cycle: Option<CycleSummary<f64>>,
    /// Steps with each status bit set (index = bit number; core engine only).
    pub flag_counts: [u64; 16],
    /// Steps taken (core) or accepted solver steps (reference).
    pub steps: u64,
}

impl Request<'_> {
    /// Checks the windows and grids against the run length.
    pub fn check(&self) -> Result<(), HostError> {
        let mut previous_end = 0;
        for (i, w) in self.windows.iter().enumerate() {
            if w.end <= w.start || w.end > self.steps || (i > 0 && w.start < previous_end) {
                return Err(InternalError::Window {
                    index: i,
                    start: w.start,
                    end: w.end,
                    steps: self.steps,
                }
                .into());
            }
            previous_end = w.end;
        }
        if self.grids.iter().any(|g| g.every == 0) {
            return Err(InternalError::GridStride.into());
        }
        let kept: u64 = self
            .grids
            .iter()
            .map(|g| {
                let end = g.end.min(self.steps);
                if end < g.start {
                    0
                } else {
                    (end - g.start) / g.every + 1
                }
            })
            .fold(0, u64::saturating_add);
        if kept > MAX_SAMPLES {
            return Err(HostError::Usage(format!(
                "the run would keep {kept} samples in memory, more than the {MAX_SAMPLES} \
                 allowed: keep fewer with --every N or --from S, or shorten --duration or \
                 lengthen --dt"
            )));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grid_counts() {
        let g = Grid {
            start: 10,
            end: 20,
            every: 5,
        };
        assert_eq!(g.indices().collect::<Vec<_>>(), vec![10, 15, 20]);
        assert_eq!(g.len(), 3);
        let g = Grid {
            start: 0,
            end: 9,
            every: 4,
        };
        assert_eq!(g.len(), 3);
    }
}
