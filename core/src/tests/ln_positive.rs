//! The f32 logarithm the diode's iteration uses (`real.rs`, `ln_positive`) against
//! `libm::logf`: its own algorithm on positive normal arguments, libm's for the rest.

#[cfg(not(feature = "micromath"))]
use crate::real::sealed::Shortcuts;

/// Bit-identical to libm's logf (error bound 0 ulp) at every `stride`-th positive normal f32.
#[cfg(not(feature = "micromath"))]
fn assert_identical_from(first: u32, last: u32, stride: usize) -> u32 {
    let mut checked = 0;
    for bits in (first..=last).step_by(stride) {
        let x = f32::from_bits(bits);
        let ours = x.ln_positive();
        let reference = libm::logf(x);
        assert_eq!(
            ours.to_bits(),
            reference.to_bits(),
            "ln({x:e}) = {ours:e}, libm logf {reference:e}"
        );
        checked += 1;
    }
    checked
}

#[test]
#[cfg(not(feature = "micromath"))]
fn f32_ln_positive_is_libm_logf_over_the_positive_normal_range() {
    // From the smallest normal (2^-126) to the largest finite value, a sample of ≈ 4 million.
    let checked = assert_identical_from(0x0080_0000, 0x7f7f_ffff, 509);
    assert!(checked > 4_000_000, "{checked}");
    assert_identical_from(0x7f7f_ffff, 0x7f7f_ffff, 1);
}

#[test]
#[cfg(not(feature = "micromath"))]
fn f32_ln_positive_is_libm_logf_at_every_value_near_its_seams() {
    // Every value within 2^17 ulps of 1 (where libm returns 0 by a test the copy drops), of
    // √2/2 and √2 (where the mantissa's reduction switches binade) and of the range the
    // iteration reaches (≥ 2.5e-10, arguments up to ≈ 1e12 in the paper's case).
    for centre in [
        1.0_f32,
        core::f32::consts::FRAC_1_SQRT_2,
        core::f32::consts::SQRT_2,
    ] {
        let bits = centre.to_bits();
        assert_identical_from(bits - (1 << 17), bits + (1 << 17), 1);
    }
    assert_identical_from(2.5e-10_f32.to_bits(), 1.0e12_f32.to_bits(), 7);
    assert_eq!(1.0_f32.ln_positive().to_bits(), 0.0_f32.to_bits());
}

#[test]
#[cfg(not(feature = "micromath"))]
fn f32_ln_positive_is_libm_logf_outside_the_positive_normal_range() {
    // Zero, negatives, subnormals, ∞ and NaN take libm's own path: the same bits (NaN as NaN).
    let specials = [
        0.0_f32,
        -0.0,
        -1.0,
        f32::MIN,
        f32::from_bits(1),
        f32::from_bits(0x007f_ffff),
        f32::INFINITY,
        f32::NEG_INFINITY,
    ];
    for x in specials {
        assert_eq!(
            x.ln_positive().to_bits(),
            libm::logf(x).to_bits(),
            "ln({x:e})"
        );
    }
    assert!(f32::NAN.ln_positive().is_nan());
    // Every value near the smallest normal, on both sides of the range test.
    assert_identical_from(0x007f_0000, 0x0081_0000, 1);
}
