//! Physical bounds of the registry's rows, refused before any step and naming the field.

use crate::{bad_flags, bad_scenario};

/// A saturation current past the largest a rectifier has (1 A, the registry row's doc) is
/// refused by flag and by scenario key, where it used to run and fail the energy balance.
#[test]
fn a_diode_saturation_current_past_one_ampere() {
    let expected = "circuit.diode.saturation_current_a = 1e300: expected in (0, 1] A";
    bad_flags(
        &["cycle", "--diode-is", "1e300"],
        &[&format!("deg: usage error: --diode-is: {expected}")],
    );
    let err = bad_scenario(b"[circuit]\ndiode_is_a = 1e300\n", &[expected]);
    assert!(!err.contains("energy balance"), "{err}");
}
