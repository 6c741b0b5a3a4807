//! The rule for energies that do not balance (docs/errors.md, "Numbers that leave deg"): every
//! energy window and cycle a run returns satisfies the circuit's energy balance
//! (docs/model.md §6.2),
//!
//! r = ΔE − (E_C − D_D − D_Rs − D_Ri) = (E_out + D_D + D_Rs + D_Ri) − (E_in + E_C), in J,
//!
//! to within [`tolerance`] of the size of its terms, or the run fails naming the window, the
//! residual and the parameters. Together with the membrane's balance W_mech = E_C + D_v + ΔU
//! (§6.5, which defines the stored-energy change ΔU of a cycle row) it is the whole energy
//! balance W_mech + E_in = E_out + ΔU + D_D + D_Rs + D_Ri + D_v: every energy a run reports is
//! one of its terms, so a residual beyond rounding means a term was lost (to rounding, an
//! unconverged node solve, or an overflow) and η from them is wrong.

use crate::finite::{parameters, NumbersError};
use crate::model::ModelSpec;
use crate::number::derived;
use crate::request::Outcome;
use crate::Precision;
use deg_core::Energies;

/// Which scheme computed the energies: the tolerance follows from its node solve.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Scheme {
    /// The fixed-step core in the given precision.
    Core(Precision),
    /// The reference solver (f64).
    Reference,
}

/// The node solve's relative residual (core/src/diode.rs, `residual_tolerance`): the circuit's
/// powers satisfy the identity of docs/model.md §6.2 pointwise to it, and the trapezoidal rule
/// is linear, so a window's energies satisfy it to the same relative size (§10.6).
const NODE_RESIDUAL: [(Precision, f64); 2] = [(Precision::F64, 1e-13), (Precision::F32, 4e-6)];

/// How far past the node solve's residual a window's balance may go: 100, for the rounding of
/// the compensated sums and the kJ/m³ scaling. Measured on the paper's cases (the 15 presets of
/// `deg cycle --preset P`, each in f64 and f32): at most 1.6·10⁻¹⁶ (f64) and 4.4·10⁻⁸ (f32)
/// of [`Balance::scale`], 10⁻⁵ and 10⁻⁴ of the tolerance.
pub const TOLERANCE_FACTOR: f64 = 100.0;

/// The largest relative residual |r| / [`Balance::scale`] accepted from `scheme`:
/// [`TOLERANCE_FACTOR`] × the node solve's residual (10⁻¹¹ in f64, 4·10⁻⁴ in f32). The
/// reference solves the node exactly and integrates the powers as quadrature states with one
/// linear formula (§11.3): its balance closes to rounding, held to the f64 core's bound.
pub fn tolerance(scheme: Scheme) -> f64 {
    let precision = match scheme {
        Scheme::Core(p) => p,
        Scheme::Reference => Precision::F64,
    };
    let node = NODE_RESIDUAL
        .iter()
        .find(|(p, _)| *p == precision)
        .map_or(NODE_RESIDUAL[1].1, |(_, t)| *t);
    TOLERANCE_FACTOR * node
}

/// The circuit's balance over one window or cycle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Balance {
    /// r = ΔE − (E_C − D_D − D_Rs − D_Ri), in the energies' unit.
    pub residual: f64,
    /// The size of its terms, E_in + E_out + |E_C| + D_D + D_Rs + D_Ri (never negative).
    pub scale: f64,
}

impl Balance {
    /// The balance of `e`.
    pub fn of(e: &Energies<f64>) -> Self {
        Balance {
            residual: e.circuit_imbalance(),
            scale: e.e_in.abs()
                + e.e_out.abs()
                + e.e_c.abs()
                + e.d_diode.abs()
                + e.d_rs.abs()
                + e.d_ri.abs(),
        }
    }

    /// |r| / scale (0 when every term is 0).
    pub fn relative(&self) -> f64 {
        if self.scale > 0.0 {
            self.residual.abs() / self.scale
        } else {
            self.residual.abs()
        }
    }

    /// Whether the balance closes within `scheme`'s [`tolerance`].
    pub fn closes(&self, scheme: Scheme) -> bool {
        self.relative() <= tolerance(scheme)
    }
}

/// Checks every window and cycle of `outcome` (J) against the balance; the first one that does
/// not close is an error naming it.
pub fn check_outcome(
    outcome: &Outcome,
    spec: &ModelSpec,
    scheme: Scheme,
) -> Result<(), NumbersError> {
    let windows = outcome
        .windows
        .iter()
        .enumerate()
        .map(|(i, w)| (w, format!("the energy window {}", i + 1)));
    let cycles = outcome.cycles.iter().map(|c| {
        (
            &c.energies,
            format!("the cycle starting at {} s", derived(c.start_s)),
        )
    });
    let partial = outcome.head.iter().chain(&outcome.open_cycle).map(|c| {
        (
            &c.energies,
            format!("the partial cycle starting at {} s", derived(c.start_s)),
        )
    });
    for (e, place) in windows.chain(cycles).chain(partial) {
        let b = Balance::of(e);
        if !b.closes(scheme) {
            return Err(unbalanced(b, place, spec, scheme));
        }
    }
    Ok(())
}

fn unbalanced(b: Balance, place: String, spec: &ModelSpec, scheme: Scheme) -> NumbersError {
    let engine = match scheme {
        Scheme::Core(Precision::F64) => "the core in f64",
        Scheme::Core(Precision::F32) => "the core in f32",
        Scheme::Reference => "the reference solver",
    };
    NumbersError::Unbalanced {
        place,
        residual_j: b.residual,
        scale_j: b.scale,
        relative: b.relative(),
        tolerance: tolerance(scheme),
        engine,
        parameters: parameters(spec),
    }
}
