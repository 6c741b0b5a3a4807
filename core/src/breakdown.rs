//! Electrical breakdown: the strength E_B of the film against the true field E = φC/h
//! (docs/model.md §13).
//!
//! The default law is the fit of Huang, Shian, Diebold, Suo, Clarke, "The thickness and stretch
//! dependence of the electrical breakdown strength of an acrylic dielectric elastomer",
//! Appl. Phys. Lett. 101 (2012) 122905, measured on VHB sheets stretched equibiaxially:
//!
//! E_B = 51 MV/m · (h / 1 mm)^(−0.25) · λ^0.63,
//!
//! h the deformed thickness and λ the in-plane stretch. The publication states the fit with E_B
//! in MV/m (= V/µm) and h in mm: a 1 mm unstretched VHB 4910 sheet then has 51 MV/m, within the
//! range reported for unstretched VHB, while h in µm would give 9 MV/m, far below it. The fit
//! covers equibiaxial stretches of about 1 to 5 and thicknesses of tens of µm to 1 mm; outside
//! that it is an extrapolation. Under the paper's uniaxial kinematics deg applies it with λ = λ1,
//! which the measurement did not cover (stated in docs/model.md §13).

use crate::loading::Loading;

/// h_ref = 1 mm, the thickness unit of the fit: a reference thickness other than 1 mm is the
/// same law with a = a′ (1 mm/h_ref′)^m, so it is no parameter of its own.
pub const REFERENCE_THICKNESS_M: f64 = 1.0e-3;
use crate::real::Real;

crate::choice! {
    /// Which breakdown law [`Breakdown`] applies.
    #[derive(Clone, Copy, Debug, PartialEq, Eq)]
    pub enum BreakdownLaw {
        /// E_B = a · (h/h_ref)^m · λ^n (Huang et al., APL 101 (2012) 122905: a = 51 MV/m,
        /// h_ref = 1 mm, m = −0.25, n = 0.63; the default).
        ThicknessStretch = "thickness-stretch",
        /// E_B = a, independent of the deformation.
        Constant = "constant",
    }
}

/// The breakdown strength of the film: the law and its constants (docs/model.md §13).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Breakdown<T> {
    /// Which law.
    pub law: BreakdownLaw,
    /// a, the strength at h = [`REFERENCE_THICKNESS_M`] and λ = 1 (the constant law's E_B),
    /// V/m (> 0).
    pub strength_v_per_m: T,
    /// m, the thickness exponent, dimensionless, in [−2, 2].
    pub thickness_exponent: T,
    /// n, the stretch exponent, dimensionless, in [−2, 2].
    pub stretch_exponent: T,
}

impl<T: Real> Default for Breakdown<T> {
    /// [`Breakdown::huang_vhb`].
    fn default() -> Self {
        Self::huang_vhb()
    }
}

impl<T: Real> Breakdown<T> {
    /// Huang et al., APL 101 (2012) 122905: E_B = 51 MV/m · (h/1 mm)^−0.25 · λ^0.63.
    pub fn huang_vhb() -> Self {
        Breakdown {
            law: BreakdownLaw::ThicknessStretch,
            strength_v_per_m: T::from_f64(51.0e6),
            thickness_exponent: T::from_f64(-0.25),
            stretch_exponent: T::from_f64(0.63),
        }
    }

    /// A constant strength E_B in V/m (the other constants at Huang et al.'s values, unused).
    pub fn constant(strength_v_per_m: T) -> Self {
        Breakdown {
            law: BreakdownLaw::Constant,
            strength_v_per_m,
            ..Self::huang_vhb()
        }
    }

    /// The same law in another precision (nearest values).
    pub fn cast<U: Real>(&self) -> Breakdown<U> {
        let c = |x: T| U::from_f64(x.to_f64());
        Breakdown {
            law: self.law,
            strength_v_per_m: c(self.strength_v_per_m),
            thickness_exponent: c(self.thickness_exponent),
            stretch_exponent: c(self.stretch_exponent),
        }
    }

    /// E_B in V/m at deformed thickness `thickness_m` (m, > 0) and in-plane stretch `stretch`
    /// (> 0), with the tabulated exponential of docs/model.md §9 (≤ 1e-9 relative in f64).
    pub fn strength_at(&self, thickness_m: T, stretch: T) -> T {
        match self.law {
            BreakdownLaw::Constant => self.strength_v_per_m,
            BreakdownLaw::ThicknessStretch => {
                let h = thickness_m * T::from_f64(1.0 / REFERENCE_THICKNESS_M);
                self.strength_v_per_m
                    * power(h, self.thickness_exponent)
                    * power(stretch, self.stretch_exponent)
            }
        }
    }

    /// The law along a loading path of a membrane of reference thickness `h0_m` (m): with
    /// h = H0 λ3 and λ3 = λ^q (q = −2 equibiaxial, −½ uniaxial),
    /// E_B = a (H0/h_ref)^m λ^(q m + n) = c λ^p.
    pub fn along(&self, loading: Loading, h0_m: T) -> BreakdownStrength<T> {
        match self.law {
            BreakdownLaw::Constant => BreakdownStrength::new(self.strength_v_per_m, T::ZERO),
            BreakdownLaw::ThicknessStretch => {
                let q = match loading {
                    Loading::Equibiaxial => T::from_f64(-2.0),
                    Loading::Uniaxial => T::from_f64(-0.5),
                };
                let ratio = h0_m * T::from_f64(1.0 / REFERENCE_THICKNESS_M);
                let scale = power(ratio, self.thickness_exponent);
                BreakdownStrength::new(
                    self.strength_v_per_m * scale,
                    q * self.thickness_exponent + self.stretch_exponent,
                )
            }
        }
    }
}

/// ln λ for λ > 0, the first half of [`BreakdownStrength::at`] (libm's logarithm).
#[inline(never)]
pub fn log_stretch<T: Real>(stretch: T) -> T {
    stretch.ln()
}

/// x^p = e^(p ln x) for x > 0, with the tabulated exponential of docs/model.md §9 (≤ 3e-7
/// relative in f32, 1e-9 in f64). One copy, off the step's path: the breakdown law's powers
/// are evaluated at construction and at the step's occasional refresh of 1/E_B.
#[inline(never)]
fn power<T: Real>(x: T, p: T) -> T {
    crate::exp_table::exp(p * log_stretch(x))
}

/// The largest relative stretch change |λ1/λ0 − 1| of one step that
/// [`BreakdownStrength::inverse_ratio`] takes; a larger one (a jump) is evaluated exactly.
pub const INCREMENT_MAX: f64 = 1.0 / 128.0;
/// Steps between exact evaluations of 1/E_B in the step, which bounds the rounding drift of the
/// incremental update (≤ 1024 roundings, ≤ 6e-5 relative in f32).
pub const REFRESH_STEPS: u16 = 1024;

/// E_B = c λ^p along one loading path (see [`Breakdown::along`]), prepared once per model.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BreakdownStrength<T> {
    /// c, V/m.
    pub coefficient_v_per_m: T,
    /// p, dimensionless (0 for a constant strength).
    pub exponent: T,
    /// (q, (q − 1)/2, (q − 2)/3) with q = −p: the binomial series of (1 + r)^q.
    series: (T, T, T),
}

impl<T: Real> BreakdownStrength<T> {
    /// E_B = c λ^p.
    pub fn new(coefficient_v_per_m: T, exponent: T) -> Self {
        let q = -exponent;
        BreakdownStrength {
            coefficient_v_per_m,
            exponent,
            series: (
                q,
                (q - T::ONE) * T::from_f64(0.5),
                (q - T::from_f64(2.0)) * T::from_f64(1.0 / 3.0),
            ),
        }
    }

    /// E_B in V/m at in-plane stretch `stretch` (> 0): c · exp(p ln λ), the exponential from
    /// the tabulated one (docs/model.md §9) (≤ 3e-7 relative in f32, 1e-9 in f64).
    #[inline]
    pub fn at(&self, stretch: T) -> T {
        self.at_log(log_stretch(stretch))
    }

    /// E_B in V/m at `log_stretch` = ln λ: c · exp(p ln λ), the second half
    /// of [`BreakdownStrength::at`], so that the step can take the logarithm and the
    /// exponential on two steps (the same operations: `at(λ) == at_log(log_stretch(λ))`).
    #[inline(never)]
    pub fn at_log(&self, log_stretch: T) -> T {
        if self.exponent == T::ZERO {
            self.coefficient_v_per_m
        } else {
            self.coefficient_v_per_m * crate::exp_table::exp(self.exponent * log_stretch)
        }
    }

    /// E_B(λ0)/E_B(λ1) = (λ1/λ0)^(−p) for r = λ1/λ0 − 1, |r| ≤ `INCREMENT_MAX` (1/128): the binomial
    /// series 1 + q r (1 + (q − 1)/2 · r (1 + (q − 2)/3 · r)), q = −p, to r³. The first omitted
    /// term, C(q, 4) r⁴, is below 5e-7 for |p| ≤ 6 at the largest r and below 1e-12 at the
    /// paper's r ≈ 1e-3. Exactly 1 for a constant strength.
    #[inline(always)]
    pub fn inverse_ratio(&self, r: T) -> T {
        let (q, k2, k3) = self.series;
        T::ONE + q * r * (T::ONE + k2 * r * (T::ONE + k3 * r))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Huang's law by hand: h = 1 mm / 3² = 0.111 mm, λ = 3:
    /// 51e6 · (1/9)^−0.25 · 3^0.63 = 51e6 · √3 · 1.99795817 = 176.4888 MV/m.
    #[test]
    fn huang_law_by_hand() {
        let law = Breakdown::<f64>::huang_vhb();
        let h = 1.0e-3 / 9.0;
        let by_hand = 51.0e6 * 9f64.powf(0.25) * 3f64.powf(0.63);
        let got = law.strength_at(h, 3.0);
        assert!((got / by_hand - 1.0).abs() < 2e-9, "{got} vs {by_hand}");
        assert!((got / 176.488_817_8e6 - 1.0).abs() < 1e-9, "{got}");
    }

    #[test]
    fn along_the_path_is_the_law() {
        let law = Breakdown::<f64>::huang_vhb();
        for (loading, thickness_stretch) in
            [(Loading::Equibiaxial, -2.0), (Loading::Uniaxial, -0.5)]
        {
            let path = law.along(loading, 1.0e-3);
            for l in [1.0f64, 1.7, 3.0, 5.5] {
                let direct = law.strength_at(1.0e-3 * l.powf(thickness_stretch), l);
                let rel = (path.at(l) / direct - 1.0).abs();
                assert!(rel < 1e-8, "{loading:?} λ = {l}: {rel}");
            }
        }
        // Equibiaxial: p = 2·0.25 + 0.63 = 1.13.
        assert!((law.along(Loading::Equibiaxial, 1e-3).exponent - 1.13).abs() < 1e-15);
    }

    #[test]
    fn constant_law_is_constant_and_f32_agrees() {
        let c = Breakdown::constant(30.0e6f32);
        assert_eq!(c.along(Loading::Equibiaxial, 1e-3).at(4.0), 30.0e6);
        assert_eq!(c.strength_at(1e-5, 4.0), 30.0e6);
        let p32 = Breakdown::<f32>::huang_vhb().along(Loading::Equibiaxial, 1e-3);
        let p64 = Breakdown::<f64>::huang_vhb().along(Loading::Equibiaxial, 1e-3);
        let rel = (f64::from(p32.at(3.0)) / p64.at(3.0) - 1.0).abs();
        assert!(rel < 2e-6, "{rel}");
    }

    /// The incremental update against the exact ratio, over a slow cosine and its sign change.
    #[test]
    fn incremental_update_follows_the_exact_strength() {
        let steep = Breakdown {
            strength_v_per_m: 1.0e7,
            thickness_exponent: 2.0,
            stretch_exponent: 2.0,
            ..Breakdown::<f64>::huang_vhb()
        };
        for law in [Breakdown::<f64>::huang_vhb(), steep] {
            let b = law.along(Loading::Equibiaxial, 1.0e-3);
            let stretch =
                |i: u32| 3.0 - 0.5 * (f64::from(i) * 2.0 * core::f64::consts::PI / 1000.0).cos();
            let mut inv = 1.0 / b.at(stretch(0));
            let mut worst = 0.0f64;
            for i in 1..1000 {
                let (l0, l1) = (stretch(i - 1), stretch(i));
                let r = (l1 - l0) / l0;
                assert!(r.abs() <= INCREMENT_MAX);
                inv *= b.inverse_ratio(r);
                worst = worst.max((inv * b.at(l1) - 1.0).abs());
            }
            assert!(worst < 1e-8, "{law:?}: {worst:.2e}");
        }
        let c = Breakdown::constant(3.0e7f64).along(Loading::Uniaxial, 1e-3);
        assert_eq!(c.inverse_ratio(0.007), 1.0);
    }
}
