//! The scalar type the model is generic over: `f32` (the MCU) or `f64` (the host).
//!
//! Every transcendental goes through `libm` (or, for `f32` with the `micromath` feature,
//! through micromath), never through `std`, so that host and Cortex-M4F give the same bits.
//! Rust neither contracts `a * b + c` into an FMA nor reassociates, so the arithmetic
//! itself is deterministic on both targets.

use core::fmt::Debug;
use core::ops::{Add, AddAssign, Div, Mul, MulAssign, Neg, Sub, SubAssign};

pub(crate) mod sealed {
    /// What the crate needs of a scalar beyond [`super::Real`]'s public functions: the nodes
    /// of the tabulated exponential, implemented beside the table (`exp_table.rs`). Private,
    /// so no type outside the crate can be a [`super::Real`].
    pub trait Sealed: Sized {
        /// The node 2^(j/64) of the tabulated exponential, j in 0..=64 (1 outside).
        fn exp2_node(j: usize) -> Self;
        /// ln2/64 split as (hi, lo) with few bits in hi, for exact range reduction.
        fn ln2_64_split() -> (Self, Self);
    }

    /// Shortcuts the step takes on its usual path: the natural logarithm with the library's
    /// tests for zero, negatives, subnormals, ∞ and NaN behind one range test (the diode's
    /// Newton iteration, `diode.rs`), and range tests on the raw
    /// bits (positive IEEE values order as their bits do), one integer comparison each instead
    /// of one or two floating-point ones.
    pub trait Shortcuts: Sized {
        /// ln x, bit-identical to the library's logarithm for every x; fastest for positive
        /// normal x, the diode iteration's arguments (see `ln_positive_f32`).
        fn ln_positive(self) -> Self;
        /// `0 < self <= hi` for a finite `hi` > 0 (false for NaN).
        fn positive_at_most(self, hi: Self) -> bool;
        /// `lo <= self <= hi` for finite 0 < `lo` <= `hi` (false for NaN).
        fn within_positive(self, lo: Self, hi: Self) -> bool;
        /// `|self| <= max` for a finite `max` >= 0 (false for NaN).
        fn abs_at_most(self, max: Self) -> bool;
    }
}

/// A real scalar: IEEE binary32 or binary64 with the few functions the model needs.
///
/// Sealed: implemented for `f32` and `f64` only (the model's accuracy and bit-identity claims
/// are made for those two).
pub trait Real:
    sealed::Sealed
    + sealed::Shortcuts
    + Copy
    + Debug
    + Default
    + PartialOrd
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + AddAssign
    + SubAssign
    + MulAssign
{
    /// 0.
    const ZERO: Self;
    /// 1.
    const ONE: Self;
    /// Machine epsilon (the gap between 1 and the next value).
    const EPSILON: Self;
    /// The largest finite value.
    const MAX: Self;
    /// Nearest value of an `f64` (exact for `f64`).
    fn from_f64(x: f64) -> Self;
    /// Widened to `f64` (exact).
    fn to_f64(self) -> f64;
    /// Nearest value of an integer count.
    fn from_u32(n: u32) -> Self;
    /// Nearest value of a signed integer.
    fn from_i32(n: i32) -> Self;
    /// |x|.
    fn abs(self) -> Self;
    /// √x.
    fn sqrt(self) -> Self;
    /// atan(x), in rad.
    fn atan(self) -> Self;
    /// cos(x), x in rad.
    fn cos(self) -> Self;
    /// Natural logarithm.
    fn ln(self) -> Self;
    /// e^x (library quality; the diode uses a tabulated exponential instead, docs/model.md §9).
    fn exp(self) -> Self;
    /// ⌊x⌋.
    fn floor(self) -> Self;
    /// ⌊x⌋ as an integer, saturating at the `i32` range (NaN gives 0).
    fn floor_i32(self) -> i32;
    /// 2^k for k in the normal exponent range (k is clamped to it).
    fn pow2i(k: i32) -> Self;
    /// `true` unless NaN or ±∞.
    fn is_finite(self) -> bool;
    /// The raw IEEE bits, widened to 64 bits (for hashing outputs).
    fn to_bits_u64(self) -> u64;

    /// The smaller of two values; a NaN in `self` yields `other`.
    #[inline]
    fn min(self, other: Self) -> Self {
        if self < other {
            self
        } else {
            other
        }
    }
    /// The larger of two values; a NaN in `self` yields `other`.
    #[inline]
    fn max(self, other: Self) -> Self {
        if self > other {
            self
        } else {
            other
        }
    }
    /// `self` limited to `[lo, hi]`; NaN yields `lo`.
    #[inline]
    fn clamp_to(self, lo: Self, hi: Self) -> Self {
        if self > hi {
            hi
        } else if self >= lo {
            self
        } else {
            lo
        }
    }
}

impl Real for f64 {
    const ZERO: Self = 0.0;
    const ONE: Self = 1.0;
    const EPSILON: Self = f64::EPSILON;
    const MAX: Self = f64::MAX;
    #[inline]
    fn from_f64(x: f64) -> Self {
        x
    }
    #[inline]
    fn to_f64(self) -> f64 {
        self
    }
    #[inline]
    fn from_u32(n: u32) -> Self {
        n as f64
    }
    #[inline]
    fn from_i32(n: i32) -> Self {
        n as f64
    }
    #[inline]
    fn abs(self) -> Self {
        libm::fabs(self)
    }
    #[inline]
    fn sqrt(self) -> Self {
        libm::sqrt(self)
    }
    #[inline]
    fn atan(self) -> Self {
        libm::atan(self)
    }
    #[inline]
    fn cos(self) -> Self {
        libm::cos(self)
    }
    #[inline]
    fn ln(self) -> Self {
        libm::log(self)
    }
    #[inline]
    fn exp(self) -> Self {
        libm::exp(self)
    }
    #[inline]
    fn floor(self) -> Self {
        libm::floor(self)
    }
    #[inline]
    fn floor_i32(self) -> i32 {
        // A saturating cast (truncation) corrected for negatives: no libm call on the hot path.
        let t = self as i32;
        if (t as f64) > self {
            t - 1
        } else {
            t
        }
    }
    #[inline]
    fn pow2i(k: i32) -> Self {
        let biased = (k.clamp(-1022, 1023) + 1023) as u64;
        f64::from_bits(biased << 52)
    }
    #[inline]
    fn is_finite(self) -> bool {
        f64::is_finite(self)
    }
    #[inline]
    fn to_bits_u64(self) -> u64 {
        self.to_bits()
    }
}

impl Real for f32 {
    const ZERO: Self = 0.0;
    const ONE: Self = 1.0;
    const EPSILON: Self = f32::EPSILON;
    const MAX: Self = f32::MAX;
    #[inline]
    fn from_f64(x: f64) -> Self {
        x as f32
    }
    #[inline]
    fn to_f64(self) -> f64 {
        self as f64
    }
    #[inline]
    fn from_u32(n: u32) -> Self {
        n as f32
    }
    #[inline]
    fn from_i32(n: i32) -> Self {
        n as f32
    }
    #[inline]
    fn abs(self) -> Self {
        libm::fabsf(self)
    }
    #[inline]
    fn sqrt(self) -> Self {
        libm::sqrtf(self)
    }
    #[inline]
    fn atan(self) -> Self {
        #[cfg(feature = "micromath")]
        {
            micromath::F32Ext::atan(self)
        }
        #[cfg(not(feature = "micromath"))]
        {
            libm::atanf(self)
        }
    }
    #[inline]
    fn cos(self) -> Self {
        libm::cosf(self)
    }
    #[inline]
    fn ln(self) -> Self {
        #[cfg(feature = "micromath")]
        {
            micromath::F32Ext::ln(self)
        }
        #[cfg(not(feature = "micromath"))]
        {
            libm::logf(self)
        }
    }
    #[inline]
    fn exp(self) -> Self {
        libm::expf(self)
    }
    #[inline]
    fn floor(self) -> Self {
        libm::floorf(self)
    }
    #[inline]
    fn floor_i32(self) -> i32 {
        let t = self as i32;
        if (t as f32) > self {
            t - 1
        } else {
            t
        }
    }
    #[inline]
    fn pow2i(k: i32) -> Self {
        let biased = (k.clamp(-126, 127) + 127) as u32;
        f32::from_bits(biased << 23)
    }
    #[inline]
    fn is_finite(self) -> bool {
        f32::is_finite(self)
    }
    #[inline]
    fn to_bits_u64(self) -> u64 {
        self.to_bits() as u64
    }
}

/// The bit-pattern range tests of [`sealed::Shortcuts`] for one precision: for non-negative
/// IEEE values (sign bit clear) the order of the bits as unsigned integers is the order of the
/// values, +∞ above every finite value and NaN above +∞; a set sign bit puts a negative value
/// (and −0, and a negative NaN) above them all.
macro_rules! bit_range_tests {
    () => {
        #[inline]
        fn positive_at_most(self, hi: Self) -> bool {
            // 0 and −0 wrap to the top; above hi (negatives, NaN included) stays above hi − 1.
            self.to_bits().wrapping_sub(1) < hi.to_bits()
        }
        #[inline]
        fn within_positive(self, lo: Self, hi: Self) -> bool {
            // Below lo wraps to the top; a negative value, bits ≥ the sign bit > hi's, stays
            // above hi − lo after subtracting lo.
            let lo = lo.to_bits();
            self.to_bits().wrapping_sub(lo) <= hi.to_bits().wrapping_sub(lo)
        }
        #[inline]
        fn abs_at_most(self, max: Self) -> bool {
            // The sign bit shifted out: 2|x|'s bits against 2·max's.
            self.to_bits() << 1 <= max.to_bits() << 1
        }
    };
}

impl sealed::Shortcuts for f64 {
    #[inline]
    fn ln_positive(self) -> Self {
        // libm's log is inlined into the iteration as it is on x86; nothing to gain here.
        libm::log(self)
    }
    bit_range_tests!();
}

impl sealed::Shortcuts for f32 {
    #[inline]
    fn ln_positive(self) -> Self {
        #[cfg(feature = "micromath")]
        {
            micromath::F32Ext::ln(self)
        }
        #[cfg(not(feature = "micromath"))]
        {
            ln_positive_f32(self)
        }
    }
    bit_range_tests!();
}

/// ln x, bit-identical to `libm::logf` for every f32 x. Positive normal arguments
/// (2⁻¹²⁶ ≤ x < ∞) take `logf`'s algorithm (FreeBSD's e_logf.c: x = 2ᵏ·m with m in
/// [√2/2, √2), ln m from s = (m−1)/(m+1) and a degree-8 odd polynomial in s) with the same
/// operations in the same order, behind one unsigned comparison of the bits; everything else
/// (zero, negatives, subnormals, ∞, NaN) goes to `libm::logf` itself, out of the usual path.
/// `core/src/tests/ln_positive.rs` compares the two on a sample of every binade and on every
/// value near the algorithm's seams.
///
/// Why a copy of libm's function: on the Cortex-M4F `logf` is inlined into the diode's Newton
/// iteration, and its special-case branches cost ≈ 13 instructions of each iteration the
/// conducting steps run (up to three per step: the largest single step of the VE model); the
/// one range test here costs two. The iteration's arguments, (c − b·x)/a with c − b·x > b and
/// c/a with c > a, are positive normal for the paper's diodes, but the registry lets Is and
/// the conductances range widely, so the other cases must stay exact too.
// The algorithm and constants below are libm 0.2.16's `logf` (MIT OR Apache-2.0), from
// FreeBSD's /usr/src/lib/msun/src/e_logf.c, whose notice is kept as it asks:
// ====================================================
// Copyright (C) 1993 by Sun Microsystems, Inc. All rights reserved.
//
// Developed at SunPro, a Sun Microsystems, Inc. business.
// Permission to use, copy, modify, and distribute this
// software is freely granted, provided that this notice
// is preserved.
// ====================================================
// Conversion to float by Ian Lance Taylor, Cygnus Support, ian@cygnus.com.
#[cfg(not(feature = "micromath"))]
#[inline]
#[allow(clippy::excessive_precision)]
fn ln_positive_f32(x: f32) -> f32 {
    // libm's constants as it writes them (the same f32 values).
    const LN2_HI: f32 = 6.9313812256e-01; // 0x3f317180
    const LN2_LO: f32 = 9.0580006145e-06; // 0x3717f7d1
    const LG1: f32 = 0.66666662693; // 0xaaaaaa.0p-24
    const LG2: f32 = 0.40000972152; // 0xccce13.0p-25
    const LG3: f32 = 0.28498786688; // 0x91e9ee.0p-25
    const LG4: f32 = 0.24279078841; // 0xf89e26.0p-26

    // Reduce x into [√2/2, √2): the exponent k and the mantissa m = x·2⁻ᵏ.
    // Positive normal: the bits lie in [0x0080_0000, 0x7f7f_ffff].
    if x.to_bits().wrapping_sub(0x0080_0000) >= 0x7f00_0000 {
        return libm::logf(x);
    }
    let ix = x.to_bits().wrapping_add(0x3f80_0000 - 0x3f35_04f3);
    let k = ((ix >> 23) as i32) - 0x7f;
    let m = f32::from_bits((ix & 0x007f_ffff) + 0x3f35_04f3);
    let f = m - 1.;
    let s = f / (2. + f);
    let z = s * s;
    let w = z * z;
    let t1 = w * (LG2 + w * LG4);
    let t2 = z * (LG1 + w * LG3);
    let r = t2 + t1;
    let hfsq = 0.5 * f * f;
    let dk = k as f32;
    s * (hfsq + r) + dk * LN2_LO - hfsq + f + dk * LN2_HI
}
