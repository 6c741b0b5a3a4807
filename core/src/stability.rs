//! Electromechanical (pull-in) stability of the membrane: the tangent stiffness dS1/dλ under
//! a held voltage (docs/model.md §13).
//!
//! **Which electrical condition.** In the harvesting circuit the membrane sits behind Rs
//! (Rs·C ≈ 3 ms) on a node that the battery holds through the diode whenever it conducts, and
//! that Rext·C ≈ 5 s discharges slowly otherwise: on the time scale of a snap-through (the
//! film's inertia, milliseconds) the voltage φC is what stays fixed, not the charge. A fixed
//! voltage is also the worst case: under a fixed charge the ideal membrane is stable at every
//! stretch (Zhao and Suo, APL 91 (2007) 061921; Koh, Zhao, Suo, APL 94 (2009) 262902 bound the
//! generator's states by the voltage-controlled instability for the same reason). So the margin
//! is that of the voltage-controlled membrane.
//!
//! With the nominal stress of docs/model.md §5, S1(λ, φC) = S_mech(λ, λv) − ε φC²/H0² e(λ),
//! e = λ³ (equibiaxial) or 1 (uniaxial), at fixed λv (the branches cannot flow during a snap):
//!
//! - k_mech = ∂S_mech/∂λ: equibiaxial μ(1 + 5λ⁻⁶) + Σ βμ(1/λv² + 5λv⁴/λ⁶),
//!   uniaxial μ(1 + 2λ⁻³) + Σ βμ(1/λv² + 2λv/λ³), always > 0;
//! - k_el = ε φC²/H0² e′(λ): equibiaxial 3ε φC²/H0² λ², uniaxial 0;
//! - margin = (k_mech − k_el)/k_mech = 1 − k_el/k_mech: 1 uncharged, 0 at the onset of pull-in
//!   (the peak of S1 over λ at fixed φC), negative beyond.
//!
//! ε is taken at the current state and its change with λ is neglected: for the electrostrictive
//! fit ε falls with stretch, which only adds stiffness, so the margin errs on the safe side.
//! Under the paper's uniaxial kinematics the electrical nominal stress does not change with λ at
//! fixed φC, so the margin is 1 there: that model cannot show pull-in.

use crate::loading::{Kinematics, Loading};
use crate::real::Real;

/// k_mech = ∂S_mech/∂λ at fixed λv, Pa (`mu`, `beta_mu` in Pa; see the module doc).
#[inline]
pub fn mechanical_tangent<T: Real, const N: usize>(
    loading: Loading,
    mu: T,
    beta_mu: &[T; N],
    kin: &Kinematics<T>,
    viscous_stretch: &[T; N],
) -> T {
    let inv = viscous_stretch.map(|lv| T::ONE / lv);
    mechanical_tangent_given_inverse(loading, mu, beta_mu, kin, viscous_stretch, &inv)
}

/// [`mechanical_tangent`] with 1/λv given (the step carries it).
#[inline]
pub fn mechanical_tangent_given_inverse<T: Real, const N: usize>(
    loading: Loading,
    mu: T,
    beta_mu: &[T; N],
    kin: &Kinematics<T>,
    viscous_stretch: &[T; N],
    inv_viscous_stretch: &[T; N],
) -> T {
    let five = T::from_f64(5.0);
    let two = T::from_f64(2.0);
    // λ⁻⁶ (equibiaxial: inv_pow = λ⁻⁴) or λ⁻³ (uniaxial: inv_pow = λ⁻²).
    let (tail, weight) = match loading {
        Loading::Equibiaxial => (kin.inv_pow * kin.inv_stretch * kin.inv_stretch, five),
        Loading::Uniaxial => (kin.inv_pow * kin.inv_stretch, two),
    };
    let mut k = mu * (T::ONE + weight * tail);
    for ((&bm, &lv), &inv_lv) in beta_mu
        .iter()
        .zip(viscous_stretch.iter())
        .zip(inv_viscous_stretch.iter())
    {
        // βμ(1/λv² + 5λv⁴/λ⁶) or βμ(1/λv² + 2λv/λ³).
        let lv_pow = match loading {
            Loading::Equibiaxial => {
                let lv2 = lv * lv;
                lv2 * lv2
            }
            Loading::Uniaxial => lv,
        };
        k += bm * (inv_lv * inv_lv + weight * lv_pow * tail);
    }
    k
}

/// k_el = ε φC²/H0² e′(λ), Pa (ε in F/m, φC in V, 1/H0² in 1/m²): equibiaxial 3ε φC²/H0² λ²,
/// uniaxial 0.
#[inline]
pub fn electrical_tangent<T: Real>(
    loading: Loading,
    eps: T,
    phi_c: T,
    inv_h0_sq: T,
    kin: &Kinematics<T>,
) -> T {
    match loading {
        Loading::Equibiaxial => T::from_f64(3.0) * eps * phi_c * phi_c * inv_h0_sq * kin.stretch_sq,
        Loading::Uniaxial => T::ZERO,
    }
}

/// [`electrical_tangent`] from the charge instead of the permittivity, Pa: with C = ε L0²/H0 ·
/// λ⁴ and Q = C φC (docs/model.md §3), 3ε φC²/H0² λ² = 3 Q φC/(V0 λ²), V0 = L0² H0 (equal in
/// exact arithmetic; no ε, no division). `charge_times_phi_c_per_v0` = Q φC/V0 in J/m³, the
/// quantity the electric stress is made of ([`Loading::electric_stress_from_charge`]).
#[inline]
pub fn electrical_tangent_from_charge<T: Real>(
    loading: Loading,
    charge_times_phi_c_per_v0: T,
    kin: &Kinematics<T>,
) -> T {
    match loading {
        Loading::Equibiaxial => {
            T::from_f64(3.0) * charge_times_phi_c_per_v0 * kin.inv_stretch * kin.inv_stretch
        }
        Loading::Uniaxial => T::ZERO,
    }
}

/// 1 − k_el/k_mech, dimensionless (k_mech > 0).
#[inline]
pub fn stability_margin<T: Real>(mechanical: T, electrical: T) -> T {
    T::ONE - electrical / mechanical
}

#[cfg(test)]
mod tests {
    use super::*;

    const MU: f64 = 0.02746e6;
    const EPS: f64 = 6.4 * 8.854e-12;
    const H0: f64 = 1.0e-3;

    /// S1 of the hyperelastic membrane at fixed φC (docs/model.md §5).
    fn stress(loading: Loading, l: f64, phi: f64) -> f64 {
        let k = loading.kinematics(l);
        loading.equilibrium_stress(MU, &k) + loading.electric_stress(EPS, phi, 1.0 / (H0 * H0), &k)
    }

    fn margin(l: f64, phi: f64) -> f64 {
        let k = Loading::Equibiaxial.kinematics(l);
        stability_margin(
            mechanical_tangent::<f64, 0>(Loading::Equibiaxial, MU, &[], &k, &[]),
            electrical_tangent(Loading::Equibiaxial, EPS, phi, 1.0 / (H0 * H0), &k),
        )
    }

    /// By hand: λ = 2, φ = 1 kV: k_mech = μ(1 + 5/64), k_el = 3 ε (1e6)² 4.
    #[test]
    fn margin_by_hand() {
        let by_hand = 1.0 - 3.0 * EPS * 1.0e12 * 4.0 / (MU * (1.0 + 5.0 / 64.0));
        assert!((margin(2.0, 1.0e3) - by_hand).abs() < 1e-14);
        assert_eq!(margin(2.0, 0.0), 1.0);
    }

    /// The margin's root in λ is where S1(λ) at fixed φC peaks, found by a golden-section
    /// search on S1 alone.
    #[test]
    fn margin_vanishes_at_the_peak_of_the_stress() {
        let phi = 2.5e3;
        // Bisection on the margin (positive at small λ, negative at large λ).
        let (mut lo, mut hi) = (1.0, 10.0);
        assert!(margin(lo, phi) > 0.0 && margin(hi, phi) < 0.0);
        for _ in 0..100 {
            let mid = 0.5 * (lo + hi);
            if margin(mid, phi) > 0.0 {
                lo = mid
            } else {
                hi = mid
            }
        }
        let root = 0.5 * (lo + hi);
        let g = 0.5 * (5f64.sqrt() - 1.0);
        let (mut a, mut b) = (1.0, 10.0);
        for _ in 0..200 {
            let c = b - g * (b - a);
            let d = a + g * (b - a);
            if stress(Loading::Equibiaxial, c, phi) > stress(Loading::Equibiaxial, d, phi) {
                b = d
            } else {
                a = c
            }
        }
        let peak = 0.5 * (a + b);
        assert!(
            (root - peak).abs() < 1e-6,
            "margin root {root}, stress peak {peak}"
        );
    }

    /// The charge form of k_el is the permittivity form: at λ = 2.7, φC = 1.8 kV on a
    /// 0.1 m × 0.1 m × 1 mm film, Q = C φC with C = ε L0²/H0 λ⁴.
    #[test]
    fn electrical_tangent_from_the_charge_is_the_permittivity_form() {
        let (side, l, phi): (f64, f64, f64) = (0.1, 2.7, 1.8e3);
        let k = Loading::Equibiaxial.kinematics(l);
        let charge = EPS * side * side / H0 * l.powi(4) * phi;
        let q_phi = charge * phi / (side * side * H0);
        let from_charge = electrical_tangent_from_charge(Loading::Equibiaxial, q_phi, &k);
        let from_eps = electrical_tangent(Loading::Equibiaxial, EPS, phi, 1.0 / (H0 * H0), &k);
        assert!(
            (from_charge / from_eps - 1.0).abs() < 1e-14,
            "{from_charge} vs {from_eps}"
        );
        let u = Loading::Uniaxial.kinematics(l);
        assert_eq!(
            electrical_tangent_from_charge(Loading::Uniaxial, q_phi, &u),
            0.0
        );
    }

    /// The branch tangent is the derivative of the branch stress (central difference).
    #[test]
    fn branch_tangent_is_the_stress_derivative() {
        for loading in [Loading::Equibiaxial, Loading::Uniaxial] {
            let (bm, lv, l, d) = (0.04e6, 2.6, 3.1, 1e-5);
            let s = |x: f64| {
                let k = loading.kinematics(x);
                loading.equilibrium_stress(MU, &k) + loading.branch_stress(bm, &k, lv)
            };
            let fd = (s(l + d) - s(l - d)) / (2.0 * d);
            let k = loading.kinematics(l);
            let t = mechanical_tangent(loading, MU, &[bm], &k, &[lv]);
            assert!((t / fd - 1.0).abs() < 1e-8, "{loading:?}: {t} vs {fd}");
        }
    }
}
