//! What the controller's test files share: the control step, the model they control and the
//! stretches that drive it. Each test binary uses a part of it.
#![allow(dead_code)]

use deg_core::{Breakdown, Params};

/// The control loop's step, s.
pub const STEP_S: f64 = 1e-3;

/// The constant breakdown strength the tests judge the field by, V/m.
pub const E_B: f64 = 100.0e6;

/// The paper's VE model with a constant breakdown strength E_B.
pub fn params() -> Params<f64, 1> {
    let mut p = Params::<f64, 1>::paper_ve();
    p.options.breakdown = Breakdown::constant(E_B);
    p
}

/// λ = 3 − a(t) cos(2π t/T): a steady cosine when `beat` = 0, else a stroke that swells and
/// ebbs between 0.5 ∓ `beat` over 37 s.
pub fn beating_drive(t: f64, period_s: f64, beat: f64) -> f64 {
    let a = 0.5 + beat * (core::f64::consts::TAU * t / 37.0).sin();
    3.0 - a * (core::f64::consts::TAU * t / period_s).cos()
}

/// λ = 3 − 0.6 cos(2π t/4 s): a deep, slow stroke.
pub fn deep_drive(t: f64) -> f64 {
    3.0 - 0.6 * (core::f64::consts::TAU * t / 4.0).cos()
}
