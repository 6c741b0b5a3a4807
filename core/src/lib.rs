//! # deg-core: a dielectric elastomer generator in its harvesting circuit, one step at a time
//!
//! A `no_std`, allocation-free, panic-free model of the soft DEG of Bortot, Denzer, Menzel and
//! Gei (IJSS 2016), as specified in `docs/model.md`: a VHB-4910 membrane
//! (neo-Hookean + N Maxwell branches, constant or electrostrictive permittivity, equibiaxial or
//! uniaxial stretch) primed by a battery through a Shockley diode, with electrode resistance
//! Rs, leakage Ri and a load Rext.
//!
//! ## The equations (SI units)
//! - Capacitance (docs/model.md §3): C = ε0 ε_r(I1) L0²/H0 · λ1λ2/λ3 (λ⁴ equibiaxial, λ uniaxial).
//! - Circuit (§4): dQ/dt = (v_N − Q/C)/Rs − Q/(C Ri); KCL at the node
//!   Is(e^(φD/(n vT)) − 1) = (v_N − Q/C)/Rs + v_N/Rext, φD = φo − v_N.
//! - Stress (§5), equibiaxial: S = μ(λ − λ⁻⁵) + Σ βμ(λ/λv² − λv⁴/λ⁵) − ε φC²/H0² λ³;
//!   uniaxial: S1 = μ(λ − λ⁻²) + Σ βμ(λ/λv² − λv/λ²) − ε φC²/H0².
//! - Viscous flow (§5): λ̇v = (βμΓ̇/12)(λ²/λv − λv⁵/λ⁴) equibiaxial, (βμΓ̇/6)(λ²/λv − λv²/λ)
//!   uniaxial; τ = 2/(βμΓ̇) ≈ 45 s.
//! - Energies (§6): E_in, E_out, E_C, D_D, D_Rs, D_Ri, D_v, W_mech; η = ΔE/(E_in + W_mech).
//!
//! [`Generator`] documents the discrete scheme (BDF2 charge, linearly implicit trapezoidal
//! viscous update, bracketed Newton diode solve on a tabulated exponential (docs/model.md §9),
//! trapezoidal energy quadrature that closes the circuit balance to rounding).
//!
//! ## In a control loop
//! ```
//! use deg_core::{Generator, InitialState, Params, PaperDrive, Flags};
//!
//! // The paper's VE model (1 Maxwell branch), f32 as on a Cortex-M4F.
//! let params = Params::<f32, 1>::paper_ve();
//! let mut drive = PaperDrive::<f32>::paper(1000); // λ = 3 − 0.5 cos 2πt, 1 kV ramp, dt = 1 ms
//! let mut deg: Generator<f32, 1> =
//!     Generator::new(params, InitialState::relaxed(drive.initial_stretch())).expect("valid");
//! for _ in 0..5_000 {
//!     let input = drive.next_input(); // in firmware: the measured stretch and battery voltage
//!     let out = deg.step(input);
//!     if out.flags.contains(Flags::WRINKLING) { /* e.g. reduce the stroke */ }
//!     if out.flags.contains(Flags::CYCLE_CLOSED) {
//!         let cycle = deg.cycles().last().expect("just closed");
//!         let _eta = cycle.eta(); // efficiency of the cycle, a fraction
//!     }
//! }
//! assert_eq!(deg.cycles().completed(), 4); // the first minimum (t = 0) opens the first cycle
//! let e = deg.take_window(); // energies since start, J; per-volume: / deg.volume_m3()
//! assert!(e.e_out > 0.0 && e.circuit_imbalance().abs() < 1e-6 * e.e_out);
//! ```
//!
//! ## Settings by name
//! [`registry`] lists every parameter once (path, scenario key, flag, unit, default, range) and
//! gives read/write access to [`Params`] by [`ParamField`]; the choices ([`Loading`],
//! [`DiodeLaw`], [`StressForm`], [`PermittivityLaw`], [`PaperModel`]) parse from and print as
//! their names ([`Choice`]), and with the `serde` feature (de)serialise as them.
//!
//! ## Numbers
//! Generic over [`Real`] (`f32`, `f64`); transcendentals from `libm`, so that host and MCU give
//! identical bits. The `micromath` feature swaps the f32 `atan` (electrostrictive permittivity)
//! and `ln` (the diode's log-form Newton step) for micromath's faster approximations. Measured
//! on the paper's VE case, cycle [200, 201] s, against f64: ΔE −0.13 %, W_mech −0.03 %,
//! η −0.10 % (plain f32 with libm: within 2e-5); `core/tests/micromath.rs` holds it to 0.2 %.
#![no_std]
#![deny(missing_docs)]
#![forbid(unsafe_code)]

#[cfg(test)]
extern crate std;

mod breakdown;
mod choice;
mod circuit;
mod compensated;
mod control;
mod cycle;
mod diode;
mod energy;
mod envelope;
mod error;
mod exp_table;
mod fields;
mod flags;
mod generator;
mod leakage;
mod loading;
mod margins;
mod material;
mod output;
mod params;
mod permittivity;
mod real;
pub mod registry;
mod source;
mod stability;
#[cfg(test)]
mod tests;

/// The pieces a step is made of, for measuring them one by one (the firmware's instruction
/// counts). Behind the `internals` feature; no stability promise.
#[cfg(feature = "internals")]
#[doc(hidden)]
pub mod internals {
    pub use crate::diode::{residual_tolerance, solve, DiodeSolution, MAX_ITERATIONS};
    pub use crate::exp_table::{exp_with_derivative, X_MAX, X_MIN};
}

pub use breakdown::{Breakdown, BreakdownLaw, BreakdownStrength, REFERENCE_THICKNESS_M};
pub use choice::{write_name_list, Choice, UnknownChoice};
pub use circuit::{Circuit, Diode, DiodeLaw};
pub use control::{
    max_replays, splitmix_uniform, ControlFlags, ControlSettings, Controller, Decision, Prediction,
    Sea, SeaSettings, StretchMemory, Stroke, StrokeEnvelope, MAX_CANDIDATES, MAX_ENVELOPE_CYCLES,
};
pub use cycle::{CycleHistory, CycleSummary, CycleTracker, OpenCycle, StepExtremes};
pub use energy::Energies;
pub use envelope::{BoundaryPoint, Envelope, FailureMode};
pub use error::ParamError;
pub use flags::Flags;
pub use generator::{Generator, InitialState};
pub use leakage::{Leakage, LeakageLaw};
pub use loading::{equilibrium_energy, Kinematics, Loading};
pub use margins::Margins;
pub use material::{
    Branch, Material, PAPER_BETA, PAPER_GAMMA_DOT_PER_PA_S, PAPER_SHEAR_MODULUS_PA,
};
pub use output::{StepInput, StepOutput, HASH_SEED};
pub use params::{Geometry, Options, PaperModel, Params, StressForm};
pub use permittivity::{Permittivity, PermittivityLaw, VACUUM_PERMITTIVITY};
pub use real::Real;
pub use registry::{AccessError, Bound, Kind, Param, ParamField, Range, Shape, PARAMS};
#[cfg(feature = "serde")]
#[doc(hidden)]
pub use serde as __serde;
pub use source::{BatteryRamp, CosineStretch, PaperDrive};
pub use stability::{electrical_tangent, mechanical_tangent, stability_margin};
