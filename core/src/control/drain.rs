//! The load guard after the peak: once the diode has stopped conducting, no priming voltage can
//! take charge back, but a switched converter can draw it faster through a lower effective
//! load, at a lower voltage, before a deep trough compresses the film.

use crate::flags::Flags;
use crate::generator::Generator;
use crate::real::Real;

/// Whether the load is switched to the drain load for the rest of the cycle in progress.
///
/// The membrane loses its tension when the electrical (Maxwell) stress εE² exceeds the
/// mechanical one (docs/model.md §5): min(S1, S2) = S_mech − εE² < 0. With the charge Q
/// trapped after the peak, E = Q/(εA) grows as the area A shrinks towards the trough, so the
/// electrical share εE²/S_mech rises steeply through the fall. The guard latches the drain
/// load when that share reaches `fraction` (or the field ratio `field_margin`) after the diode
/// has conducted and stopped (the fall under way), and releases it when the diode conducts
/// again or at the cycle boundary, before the battery acts again (a low load while the diode
/// conducts draws the battery's current straight to ground).
/// εE² = 2U/V with U = ½Q²/C the electrostatic energy and V the (constant) volume.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct DrainGuard {
    conducted: bool,
    draining: bool,
    /// The drain brought the membrane down to the battery and the diode conducts again: the
    /// drain load would now draw the battery's current straight to ground, so it is released
    /// for the rest of the cycle.
    released: bool,
}

impl DrainGuard {
    /// Counts the step `model` just took (its `flags`); `true` while the drain load applies.
    #[inline]
    pub fn observe<T: Real, const N: usize>(
        &mut self,
        model: &Generator<T, N>,
        flags: Flags,
        fraction: T,
        field_margin: T,
    ) -> bool {
        let conducting = flags.contains(Flags::CONDUCTING);
        self.conducted |= conducting;
        if self.draining && conducting {
            (self.draining, self.released) = (false, true);
        }
        if self.draining || self.released || !self.conducted || conducting || fraction <= T::ZERO {
            return self.draining;
        }
        let margins = model.margins();
        let electrical = T::from_f64(2.0) * model.electrostatic_energy_j() / model.volume_m3();
        let mechanical = margins.min_tension_pa + electrical;
        self.draining = electrical >= fraction * mechanical || margins.field_ratio >= field_margin;
        self.draining
    }

    /// `true` while the drain load applies.
    #[inline]
    pub fn draining(&self) -> bool {
        self.draining
    }

    /// `true` once the guard has drained in the cycle in progress (draining or let go).
    #[inline]
    pub fn acted(&self) -> bool {
        self.draining || self.released
    }

    /// A new cycle: the normal load, until the diode has conducted and stopped again, or at
    /// once when `armed`: a boundary that leaves the membrane above the new voltage (a cycle
    /// closed on a dip near a crest, after a revision topped the charge up) opens a cycle in
    /// which the diode may never conduct, and the guard must still see the fall.
    #[inline]
    pub fn restart(&mut self, armed: bool) {
        *self = DrainGuard {
            conducted: armed,
            ..DrainGuard::default()
        };
    }
}

/// The share of the field margin at which the guard drains (a field still growing after the
/// peak, E ∝ Q/A, is one the plan did not foresee).
pub(crate) const FIELD_SHARE: f64 = 1.0;

/// The share of the membrane's voltage φC the battery follows while the guard drains: below
/// the node voltage φC·Rext/(Rext + Rs) (docs/model.md §4.1), so that the diode stays blocked
/// (φD = φo − v_N < 0) with room for the slew's lag of a step, and the drain takes the membrane
/// below the voltage decided at the boundary instead of the battery holding it there.
pub(crate) const FOLLOW_SHARE: f64 = 0.9;
