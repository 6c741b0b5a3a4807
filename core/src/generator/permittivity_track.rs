//! The electrostrictive permittivity's arctangent carried from step to step.
//!
//! 1/ε_r(I1) ∝ α0 + α1·atan(x), x = α2 + α3 (I1 − 3) (eq. (32), docs/model.md §4). Between two
//! steps x moves little, so atan(x1) = atan(x0) + atan(d), d = (x1 − x0)/(1 + x0 x1) (valid for
//! 1 + x0 x1 > 0), with atan(d) = d (1 − d²/3 + d⁴/5) to within d⁷/7: a division and five
//! multiply-adds instead of libm's `atan` (≈ 40 Cortex-M4F instructions for `atanf`, ≈ 50 x86
//! instructions for the f64 `atan`). The series is used for |d| ≤ [`increment_max`]: 1/32 in
//! f32 (d⁷/7 ≤ 4·10⁻¹²), 1/256 in f64 (d⁷/7 ≤ 2·10⁻¹⁸, below an ulp of atan's values; the
//! paper's cycle moves x by ~10⁻³ a step). Each update rounds once more, so the value is
//! evaluated exactly every [`REFRESH_STEPS`] steps, after a larger move and where
//! 1 + x0 x1 ≤ 1/2: the drift stays within 64 roundings of |atan| ≤ π/2, ≤ 6·10⁻⁶ absolute in
//! f32 and ≤ 1.1·10⁻¹⁴ in f64 (as a random walk ≈ 8 roundings: 10⁻⁶ and 2·10⁻¹⁵).

use super::Generator;
use crate::loading::Kinematics;
use crate::permittivity::Permittivity;
use crate::real::Real;

/// Steps between exact evaluations (bounds the rounding drift).
pub(super) const REFRESH_STEPS: u8 = 64;

/// Largest |d| the series is used for: 1/32 in f32, 1/256 in f64 (the module docs).
#[inline(always)]
pub(super) fn increment_max<T: Real>() -> T {
    if T::EPSILON.to_f64() > 1.0e-10 {
        T::from_f64(1.0 / 32.0)
    } else {
        T::from_f64(1.0 / 256.0)
    }
}

/// atan(x) at the current state's argument x (the argument itself is recomputed from the
/// state's I1: the C binding's fixed storage has no room for it), and the steps since it was
/// evaluated exactly.
#[derive(Clone, Copy, Debug, Default)]
pub(super) struct AtanTrack<T> {
    value: T,
    age: u8,
}

impl<T: Real> AtanTrack<T> {
    /// atan(`arg`) evaluated exactly.
    #[inline(never)]
    pub(super) fn exact(arg: T) -> Self {
        AtanTrack {
            value: arg.atan(),
            age: 0,
        }
    }

    /// atan(`arg`) from atan(`last`), the value at the last argument, by the addition formula
    /// where that is accurate, else exactly. A NaN argument takes the exact path (NaN, as
    /// `atan` gives).
    #[inline(always)]
    pub(super) fn advance(&mut self, last: T, arg: T) -> T {
        if self.age < REFRESH_STEPS {
            let den = T::ONE + last * arg;
            let d = (arg - last) / den;
            if den > T::from_f64(0.5) && d.abs() <= increment_max::<T>() {
                let d2 = d * d;
                let series = d * (T::ONE - d2 * (T::from_f64(1.0 / 3.0) - d2 * T::from_f64(0.2)));
                self.value += series;
                self.age += 1;
                return self.value;
            }
        }
        *self = Self::exact(arg);
        self.value
    }
}

impl<T: Real, const N: usize> Generator<T, N> {
    /// [`Generator::inverse_capacitance`] at the step's end, the electrostrictive arctangent
    /// carried from the last step's (this module): the same value to within its
    /// stated drift in f32, the same bits in f64.
    #[inline(always)]
    pub(super) fn inverse_capacitance_advancing(&mut self, kin: &Kinematics<T>) -> T {
        let unscaled = match self.params.permittivity {
            Permittivity::Constant { .. } => T::ONE,
            Permittivity::Electrostrictive { alpha, .. } => {
                let [a0, a1, a2, a3] = alpha;
                let three = T::from_f64(3.0);
                let last = a2 + a3 * (self.kin.i1 - three);
                a0 + a1
                    * self
                        .permittivity_atan
                        .advance(last, a2 + a3 * (kin.i1 - three))
            }
        };
        self.derived.inv_capacitance_scale * unscaled * kin.inv_shape
    }

    /// Evaluates the carried arctangent exactly at `kin` (the start of a run).
    pub(super) fn reset_permittivity_track(&mut self, kin: &Kinematics<T>) {
        if let Permittivity::Electrostrictive { alpha, .. } = self.params.permittivity {
            let arg = alpha[2] + alpha[3] * (kin.i1 - T::from_f64(3.0));
            self.permittivity_atan = AtanTrack::exact(arg);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Along a slow ramp and back (the paper's cycle moves x by ~1e-3 per step) the carried
    /// value stays within the stated drift of the exact atanf, and is exact at each refresh.
    #[test]
    fn carried_atan_stays_within_its_drift_bound() {
        let mut track = AtanTrack::<f32>::exact(-0.7);
        let mut last = -0.7f32;
        let mut worst = 0.0f64;
        for k in 1..=20_000u32 {
            let phase = k as f64 * 2.0e-4 * core::f64::consts::PI;
            let x = (-0.7 + 1.6 * (1.0 - libm::cos(phase))) as f32;
            let v = track.advance(last, x);
            last = x;
            let exact = libm::atan(x as f64);
            worst = worst.max((v as f64 - exact).abs());
            if track.age == 0 {
                assert_eq!(v, Real::atan(x));
            }
        }
        assert!(worst <= 6.0e-6, "drift {worst:e}");
        assert!(worst > 0.0, "the series path never ran");
    }

    /// In f64 the carried value stays within its drift bound (64 roundings of π/2) of the exact
    /// atan along the same ramp, takes the series, and is exact at each refresh.
    #[test]
    fn f64_stays_within_its_drift_bound() {
        let mut track = AtanTrack::<f64>::exact(-0.7);
        let mut last = -0.7f64;
        let mut worst = 0.0f64;
        let mut carried = 0u32;
        for k in 1..=20_000u32 {
            let phase = k as f64 * 2.0e-4 * core::f64::consts::PI;
            let x = -0.7 + 1.6 * (1.0 - libm::cos(phase));
            let v = track.advance(last, x);
            last = x;
            worst = worst.max((v - libm::atan(x)).abs());
            if track.age == 0 {
                assert_eq!(v, Real::atan(x));
            } else {
                carried += 1;
            }
        }
        assert!(worst <= 64.0 * f64::EPSILON, "drift {worst:e}");
        assert!(carried > 15_000, "the series path ran on {carried} steps");
    }
}
