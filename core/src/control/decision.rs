//! What a decision reports: the chosen voltage, its prediction and how it was made.

use crate::real::Real;

/// Status bits of a decision.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct ControlFlags(pub u8);

impl ControlFlags {
    /// No flag: the best safe candidate was taken.
    pub const NONE: ControlFlags = ControlFlags(0);
    /// No full cycle recorded yet: the voltage was held.
    pub const NOT_READY: ControlFlags = ControlFlags(1 << 0);
    /// The prediction was not trusted (cycle too short or too long, or every replay flagged
    /// invalid input, saturation or an unconverged diode): the last safe voltage, within the
    /// ramp limit, was taken.
    pub const FALLBACK: ControlFlags = ControlFlags(1 << 1);
    /// Every trusted candidate broke a limit: the lowest voltage of the ramp window was taken.
    pub const NO_SAFE_CANDIDATE: ControlFlags = ControlFlags(1 << 2);
    /// The choice lies on the ramp limit (not on the voltage range's own bound).
    pub const RAMP_LIMITED: ControlFlags = ControlFlags(1 << 3);
    /// A revision once the crest of the wave under way has passed, not a decision at a
    /// boundary: `voltage_v` tops up the one decided at the boundary (`previous_v`).
    pub const REVISED: ControlFlags = ControlFlags(1 << 4);

    /// `true` if every bit of `other` is set.
    #[inline]
    pub fn contains(self, other: ControlFlags) -> bool {
        self.0 & other.0 == other.0
    }
}

/// What a replay of the coming cycle at one voltage predicts.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Prediction<T> {
    /// The candidate priming voltage, V.
    pub voltage_v: T,
    /// Predicted ΔE = E_out − E_in over the cycle, J.
    pub delta_e_j: T,
    /// Predicted change of the energy stored in the membrane's field ½Q²/C over the cycle, J:
    /// raising the voltage charges the membrane from the battery (E_in) and that energy is
    /// still there at the cycle's end, so the choice maximises ΔE + this, not ΔE alone.
    pub stored_change_j: T,
    /// Predicted largest |E|/E_B over the cycle.
    pub max_field_ratio: T,
    /// Predicted largest plate charge over the cycle, C (what the charge guard caps).
    pub max_charge_c: T,
    /// Replay steps that flagged a loss of tension (a negative in-plane stress).
    pub tension_lost_steps: u32,
    /// Model steps the replay took.
    pub steps: u32,
    /// `false` when a replay step flagged invalid or saturated input or an unconverged diode,
    /// or ΔE is not finite.
    pub trusted: bool,
}

impl<T: Real> Prediction<T> {
    /// What a decision maximises: ΔE + the change of the stored field energy, J.
    pub fn objective(&self) -> T {
        self.delta_e_j + self.stored_change_j
    }
}

/// A decision at a cycle boundary.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Decision<T> {
    /// The priming voltage for the coming cycle, V.
    pub voltage_v: T,
    /// The voltage of the cycle that just closed, V.
    pub previous_v: T,
    /// The chosen candidate's prediction (all zero when none was made).
    pub prediction: Prediction<T>,
    /// Model steps of all replays of this decision (its work).
    pub lookahead_steps: u32,
    /// How the choice was made.
    pub flags: ControlFlags,
}
