//! The detector started again mid-run, after steps it did not see (a model advanced without
//! its accounting: [`crate::Generator::run_unaccounted`]).

use super::CycleTracker;
use crate::real::Real;

impl<T: Real> CycleTracker<T> {
    /// Starts the detector again at `stretch`, time `time_s` (s since the model started), as a
    /// new detector starts at a model's t = 0: no boundary, no completed cycle, an empty window;
    /// the stretch up to the next detected minimum becomes the head ([`CycleTracker::head`]).
    /// The hysteresis, the energy scales and λ_R are kept.
    pub fn restart(&mut self, time_s: T, stretch: T) {
        let mut fresh = CycleTracker {
            scales: self.scales,
            ..CycleTracker::new(self.hysteresis, stretch, T::ONE, T::ONE)
        }
        .with_rupture_stretch(self.rupture_stretch);
        fresh.candidate_time = time_s;
        fresh.boundary_time = time_s;
        *self = fresh;
    }
}
