//! Compensated (Kahan) summation, so that long runs of tiny energy increments keep their
//! digits in f32 (docs/model.md §9): the error stays near one rounding of the total instead of
//! growing with the number of terms.

use crate::real::Real;

/// A running sum with a correction term; [`Compensated::value`] is the compensated total.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Compensated<T> {
    sum: T,
    /// Minus the low-order part lost so far.
    correction: T,
}

impl<T: Real> Compensated<T> {
    /// Zero.
    #[inline]
    pub fn new() -> Self {
        Self {
            sum: T::ZERO,
            correction: T::ZERO,
        }
    }

    /// A sum that starts at `x`.
    #[inline]
    pub fn from_value(x: T) -> Self {
        Self {
            sum: x,
            correction: T::ZERO,
        }
    }

    /// Adds `x` (Kahan's update; Rust never reassociates it away).
    #[inline]
    pub fn add(&mut self, x: T) {
        let y = x - self.correction;
        let t = self.sum + y;
        self.correction = (t - self.sum) - y;
        self.sum = t;
    }

    /// Adds `sign` (±1) times `other`, its low part too: `other`'s sum, then its correction
    /// subtracted, each multiplied by `sign` (products with ±1 are exact).
    #[inline]
    pub fn merge_signed(&mut self, other: &Self, sign: T) {
        self.add(sign * other.sum);
        self.add(-(sign * other.correction));
    }

    /// Flips the sign of the sum.
    #[cfg(test)]
    pub fn negate(&mut self) {
        self.sum = -self.sum;
        self.correction = -self.correction;
    }

    /// The total.
    #[inline]
    pub fn value(&self) -> T {
        self.sum - self.correction
    }
}
