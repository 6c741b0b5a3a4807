//! The cycle in progress, read between steps: what the detector has summed since its last
//! boundary (or since the start, before the first one). Reading it costs the step nothing: it
//! totals the open sums when asked, and is meant to be read at the end of a run, where a trace
//! that stops mid-cycle leaves an unfinished cycle.

use super::{CycleSummary, CycleTracker, StepExtremes};
use crate::energy::{Energies, EnergyAccumulator};
use crate::real::Real;

/// The open cycle: everything the detector has summed since its last boundary, up to the last
/// step fed to it. Not a whole cycle: its energies are not a cycle's and its η is not eq. (41)'s.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OpenCycle<T> {
    /// Time of the opening boundary (the last detected minimum), s; 0 before the first one.
    pub start_s: T,
    /// `true` if it opens at a detected minimum, `false` if no boundary was found yet (then it
    /// runs from the start).
    pub opens_at_minimum: bool,
    /// The energies since the opening boundary, J.
    pub energies: Energies<T>,
    /// The worst step extremes since then (see [`StepExtremes`]); a part without steps holds
    /// the neutral values (stress `T::MAX`, the others `-T::MAX`).
    pub extremes: StepExtremes<T>,
    /// The smallest stretch since then (`T::MAX` without steps).
    pub stretch_min: T,
    /// The largest stretch since then (`-T::MAX` without steps).
    pub stretch_max: T,
    /// λ_R, that [`OpenCycle::summary`] measures the largest λ/λ_R against.
    rupture_stretch: T,
}

impl<T: Real> OpenCycle<T> {
    /// `true` if no step was summed since the opening boundary.
    pub fn is_empty(&self) -> bool {
        self.stretch_min > self.stretch_max
    }

    /// The open cycle as a partial [`CycleSummary`] that ends at `end_s` (s, the time of the
    /// last step fed to the detector).
    pub fn summary(&self, end_s: T) -> CycleSummary<T> {
        let x = &self.extremes;
        CycleSummary {
            start_s: self.start_s,
            duration_s: end_s - self.start_s,
            energies: self.energies,
            min_stress_pa: x.min_stress_pa,
            stretch_min: self.stretch_min,
            stretch_max: self.stretch_max,
            max_field_v_per_m: x.field_v_per_m,
            max_field_ratio: x.field_ratio,
            min_stability_margin: T::ONE - x.instability,
            max_stretch_ratio: self.stretch_max / self.rupture_stretch,
        }
    }
}

impl<T: Real> CycleTracker<T> {
    /// The cycle in progress: its energies so far (compensated totals of its parts), extremes,
    /// stretch range and start. A read at the end of a run; the step does not keep it.
    pub fn open_cycle(&self) -> OpenCycle<T> {
        let (current, pending) = self.current_and_pending();
        let mut energies: EnergyAccumulator<T> = current.total();
        let mut extremes = current.worst;
        let mut stretch_min = current.stretch_min;
        let mut stretch_max = current.stretch_max;
        // While settling, the pending slot still holds the cycle that just closed, not steps of
        // this one.
        if !self.settling {
            energies.merge(&pending.total());
            extremes = extremes.worst(&pending.worst);
            stretch_min = stretch_min.min(pending.stretch_min);
            stretch_max = stretch_max.max(pending.stretch_max);
        }
        OpenCycle {
            start_s: self.boundary_time,
            opens_at_minimum: self.has_boundary,
            energies: energies.value(),
            extremes,
            stretch_min,
            stretch_max,
            rupture_stretch: self.rupture_stretch,
        }
    }

    /// The stretch before the first detected minimum, from the detector's start (t = 0, or its
    /// [`CycleTracker::restart`]) to that minimum, as a partial
    /// summary: `None` until the first boundary is found, and when the detector started at a
    /// minimum (no step before it). Kept once, at the first boundary, off the step's path.
    pub fn head(&self) -> Option<&CycleSummary<T>> {
        self.head.as_ref()
    }

    /// At the first boundary: keeps the part it closed as the head (its block folded into its
    /// sums, as a closed cycle's is; an empty part has nothing to fold).
    pub(super) fn keep_head(&mut self, start_s: T) {
        let part = &mut self.parts[self.open & 1];
        if part.is_empty() {
            return;
        }
        // Rare (once a run, or once after a restart): the out-of-line total rather than a
        // second inlined fold (flash).
        part.energies = part.total();
        let energies = part.energies.value();
        let part = &self.parts[self.open & 1];
        let head = OpenCycle {
            start_s,
            opens_at_minimum: false,
            energies,
            extremes: part.worst,
            stretch_min: part.stretch_min,
            stretch_max: part.stretch_max,
            rupture_stretch: self.rupture_stretch,
        };
        self.head = Some(head.summary(self.boundary_time));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Sample spacing, s.
    const DT: f64 = 0.01;

    /// λ = 3 + 0.5 cos 2πt at 100 Hz: a fall from the start to the first minimum at t = 0.5 (the
    /// head, samples 1 … 50), minima at 0.5, 1.5, 2.5. Each sample feeds E_out = 1 J and a stress
    /// of −k, so the energies count samples and the smallest stress names the last one.
    fn feed(t: &mut CycleTracker<f64>, k: u32) {
        let time = k as f64 * DT;
        let stretch = 3.0 + 0.5 * libm::cos(2.0 * core::f64::consts::PI * time);
        let raw = Energies {
            e_out: 1.0 / (0.5 * DT),
            ..Energies::default()
        };
        t.update(time, DT, stretch, raw, -(k as f64));
    }

    fn tracker() -> CycleTracker<f64> {
        CycleTracker::new(0.01, 3.5, 1.0, 2.0).with_rupture_stretch(7.0)
    }

    #[test]
    fn the_open_cycle_holds_the_steps_since_the_last_minimum() {
        let mut t = tracker();
        for k in 1..=280 {
            feed(&mut t, k);
        }
        // Still settling the cycle closed on the rise after t = 2.5: samples 251 … 280 are open.
        let open = t.open_cycle();
        let lambda = |k: u32| 3.0 + 0.5 * libm::cos(2.0 * core::f64::consts::PI * k as f64 * DT);
        assert!(open.opens_at_minimum);
        assert!((open.start_s - 2.5).abs() < 1e-12, "{open:?}");
        assert!((open.energies.e_out - 30.0).abs() < 1e-9, "{open:?}");
        assert_eq!(open.extremes.min_stress_pa, -280.0);
        assert_eq!(open.stretch_min, lambda(251));
        assert_eq!(open.stretch_max, lambda(280));
        let s = open.summary(2.8);
        assert!((s.duration_s - 0.3).abs() < 1e-12);
        assert_eq!(s.max_stretch_ratio, lambda(280) / 7.0);
        // Past the maximum at t = 3 and settled: samples 251 … 330.
        for k in 281..=330 {
            feed(&mut t, k);
        }
        let open = t.open_cycle();
        assert!((open.energies.e_out - 80.0).abs() < 1e-9, "{open:?}");
        let max = (251..=330).map(lambda).fold(f64::MIN, f64::max);
        assert_eq!(open.stretch_max, max);
        assert_eq!(open.extremes.min_stress_pa, -330.0);
        let last = t.last().expect("two cycles closed");
        assert!((last.start_s - 1.5).abs() < 1e-12, "{last:?}");
    }

    #[test]
    fn the_head_is_the_fall_before_the_first_minimum() {
        let mut t = tracker();
        feed(&mut t, 1);
        let open = t.open_cycle();
        assert!(!open.opens_at_minimum && open.start_s == 0.0 && !open.is_empty());
        assert_eq!(t.head(), None);
        for k in 2..=100 {
            feed(&mut t, k);
        }
        let head = *t.head().expect("the first minimum is found");
        assert_eq!(head.start_s, 0.0);
        assert!((head.duration_s - 0.5).abs() < 1e-12, "{head:?}");
        assert!((head.energies.e_out - 50.0).abs() < 1e-9, "{head:?}");
        assert_eq!(head.min_stress_pa, -50.0);
        assert_eq!(head.stretch_min, 2.5);
        assert_eq!(t.completed(), 0);
        // A detector that starts at a minimum has no head.
        let mut t = CycleTracker::new(0.01, 2.5, 1.0, 2.0);
        for k in 1..=100 {
            let time = k as f64 * DT;
            let stretch = 3.0 - 0.5 * libm::cos(2.0 * core::f64::consts::PI * time);
            t.update(time, DT, stretch, Energies::default(), 0.0);
        }
        assert_eq!(t.head(), None);
    }
}
