//! Homogeneous incompressible kinematics of the membrane and the formulas that depend on
//! the loading mode (docs/model.md §2, §5).
//!
//! The prescribed stretch λ is the in-plane stretch λ1 (and λ2 for equibiaxial loading):
//! - equibiaxial: λ1 = λ2 = λ, λ3 = λ⁻², I1 = 2λ² + λ⁻⁴, A/H ∝ λ1λ2/λ3 = λ⁴;
//! - uniaxial (the paper's simplification): λ1 = λ, λ2 = λ3 = λ^(−1/2), I1 = λ² + 2/λ, A/H ∝ λ.
//!
//! Stresses are nominal (first Piola–Kirchhoff) in Pa; energies are per reference volume in J/m³.

use crate::real::Real;

crate::choice! {
    /// How the membrane is stretched.
    #[derive(Clone, Copy, Debug, PartialEq, Eq)]
    pub enum Loading {
        /// λ1 = λ2 = λ (the paper's main case, eq. (44)).
        Equibiaxial = "equibiaxial",
        /// λ1 = λ, λ2 = λ3 = λ^(−1/2) (eq. (48)).
        Uniaxial = "uniaxial",
    }
}

/// Powers of the stretch that the formulas share, computed once per step.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Kinematics<T> {
    /// λ, the prescribed in-plane stretch (dimensionless).
    pub stretch: T,
    /// λ².
    pub stretch_sq: T,
    /// λ⁻¹.
    pub inv_stretch: T,
    /// λ⁻⁴ (equibiaxial) or λ⁻² (uniaxial): the factor of the equilibrium stress' second term.
    pub inv_pow: T,
    /// I1 = tr C.
    pub i1: T,
    /// dI1/dλ along the loading path.
    pub di1_dstretch: T,
    /// λ1λ2/λ3: the capacitance's shape factor, C = ε L0²/H0 · shape.
    pub shape: T,
    /// 1/shape = λ3/(λ1λ2): λ⁻⁴ (equibiaxial) or λ⁻¹ (uniaxial), so that 1/C needs no division.
    pub inv_shape: T,
    /// 1/λ3: true field E = (φC/H0)/λ3.
    pub inv_thickness_stretch: T,
}

impl Loading {
    /// The stretch-dependent quantities at in-plane stretch `stretch` (> 0).
    #[inline]
    pub fn kinematics<T: Real>(self, stretch: T) -> Kinematics<T> {
        let inv = T::ONE / stretch;
        let sq = stretch * stretch;
        let two = T::from_f64(2.0);
        match self {
            Loading::Equibiaxial => {
                let inv_sq = inv * inv;
                let inv4 = inv_sq * inv_sq;
                Kinematics {
                    stretch,
                    stretch_sq: sq,
                    inv_stretch: inv,
                    inv_pow: inv4,
                    i1: two * sq + inv4,
                    // d/dλ (2λ² + λ⁻⁴) = 4λ − 4λ⁻⁵
                    di1_dstretch: T::from_f64(4.0) * (stretch - inv4 * inv),
                    shape: sq * sq,
                    inv_shape: inv4,
                    inv_thickness_stretch: sq,
                }
            }
            Loading::Uniaxial => {
                let inv_sq = inv * inv;
                Kinematics {
                    stretch,
                    stretch_sq: sq,
                    inv_stretch: inv,
                    inv_pow: inv_sq,
                    i1: sq + two * inv,
                    // d/dλ (λ² + 2λ⁻¹) = 2λ − 2λ⁻²
                    di1_dstretch: two * (stretch - inv_sq),
                    shape: stretch,
                    inv_shape: inv,
                    inv_thickness_stretch: stretch.sqrt(),
                }
            }
        }
    }

    /// Number of in-plane directions the source does work in: W_mech = m V0 ∫ S1 dλ (docs/model.md §6).
    #[inline]
    pub fn loaded_directions<T: Real>(self) -> T {
        match self {
            Loading::Equibiaxial => T::from_f64(2.0),
            Loading::Uniaxial => T::ONE,
        }
    }

    /// Equilibrium (neo-Hookean) nominal stress in Pa, μ in Pa:
    /// equibiaxial μ(λ − λ⁻⁵), uniaxial μ(λ − λ⁻²) (eqs. (44), (48)).
    #[inline]
    pub fn equilibrium_stress<T: Real>(self, mu: T, k: &Kinematics<T>) -> T {
        match self {
            Loading::Equibiaxial => mu * (k.stretch - k.inv_pow * k.inv_stretch),
            Loading::Uniaxial => mu * (k.stretch - k.inv_pow),
        }
    }

    /// Nominal stress of one Maxwell branch in Pa, `beta_mu` = βμ in Pa, `lv` = λv:
    /// equibiaxial βμ(λ/λv² − λv⁴/λ⁵), uniaxial βμ(λ/λv² − λv/λ²).
    #[inline]
    pub fn branch_stress<T: Real>(self, beta_mu: T, k: &Kinematics<T>, lv: T) -> T {
        self.branch_stress_given_inverse(beta_mu, k, lv, T::ONE / lv)
    }

    /// [`Loading::branch_stress`] with `inv_lv` = 1/λv given (the stepper carries it).
    #[inline]
    pub(crate) fn branch_stress_given_inverse<T: Real>(
        self,
        beta_mu: T,
        k: &Kinematics<T>,
        lv: T,
        inv_lv: T,
    ) -> T {
        let elastic = k.stretch * inv_lv * inv_lv;
        match self {
            Loading::Equibiaxial => {
                let lv2 = lv * lv;
                beta_mu * (elastic - lv2 * lv2 * k.inv_pow * k.inv_stretch)
            }
            Loading::Uniaxial => beta_mu * (elastic - lv * k.inv_pow),
        }
    }

    /// Electrical part of the in-plane nominal stress S1 in Pa, with ε in F/m substituted as
    /// it stands (the paper's reading, docs/model.md §5), φC in V, H0 in m:
    /// equibiaxial −ε φC²/H0² λ³, uniaxial −ε φC²/H0².
    #[inline]
    pub fn electric_stress<T: Real>(self, eps: T, phi_c: T, inv_h0_sq: T, k: &Kinematics<T>) -> T {
        let e0_sq = phi_c * phi_c * inv_h0_sq;
        match self {
            Loading::Equibiaxial => -eps * e0_sq * k.stretch_sq * k.stretch,
            Loading::Uniaxial => -eps * e0_sq,
        }
    }

    /// [`Loading::electric_stress`] from the charge instead of the permittivity, Pa: with
    /// C = ε L0²/H0 · shape and Q = C φC, ε φC²/H0² · λ³ (equibiaxial, shape λ⁴) and ε φC²/H0²
    /// (uniaxial, shape λ) both equal Q φC/(V0 λ), V0 = L0² H0. `charge_times_phi_c_per_v0` =
    /// Q φC/V0 in J/m³.
    #[inline]
    pub fn electric_stress_from_charge<T: Real>(
        self,
        charge_times_phi_c_per_v0: T,
        k: &Kinematics<T>,
    ) -> T {
        -charge_times_phi_c_per_v0 * k.inv_stretch
    }

    /// [`Loading::second_stress`] from the charge, Pa: S1 equibiaxial; uniaxial
    /// −ε φC²/H0² λ^(3/2) = −Q φC/V0 · λ^(1/2) (as in [`Loading::electric_stress_from_charge`]).
    #[inline]
    pub fn second_stress_from_charge<T: Real>(
        self,
        s1: T,
        charge_times_phi_c_per_v0: T,
        k: &Kinematics<T>,
    ) -> T {
        match self {
            Loading::Equibiaxial => s1,
            Loading::Uniaxial => -charge_times_phi_c_per_v0 * k.inv_thickness_stretch,
        }
    }

    /// The term that makes the electrostrictive stress energy-consistent (docs/model.md §5):
    /// −½ I5 (dε/dI1)(dI1/dλ) / m, I5 = φC² shape / H0², `deps_di1` in F/m.
    #[inline]
    pub fn electrostriction_stress<T: Real>(
        self,
        deps_di1: T,
        phi_c: T,
        inv_h0_sq: T,
        k: &Kinematics<T>,
    ) -> T {
        let i5 = phi_c * phi_c * inv_h0_sq * k.shape;
        -T::from_f64(0.5) * i5 * deps_di1 * k.di1_dstretch / self.loaded_directions::<T>()
    }

    /// The second in-plane nominal stress S2 in Pa. Equibiaxial: S2 = S1. Uniaxial: the lateral
    /// traction −ε φC²/H0² λ^(3/2) that the paper's constraint λ2 = λ3 needs once a field is on
    /// (it vanishes at φC = 0). The paper leaves it out of W_mech; deg reports it.
    #[inline]
    pub fn second_stress<T: Real>(
        self,
        s1: T,
        eps: T,
        phi_c: T,
        inv_h0_sq: T,
        k: &Kinematics<T>,
    ) -> T {
        match self {
            Loading::Equibiaxial => s1,
            Loading::Uniaxial => {
                -eps * phi_c * phi_c * inv_h0_sq * k.stretch * k.inv_thickness_stretch
            }
        }
    }

    /// dλv/dt of one branch in 1/s and its derivative with respect to λv, from the tensor law
    /// eq. (27) (docs/model.md §5, the derived form; the printed eq. (45) is
    /// a misprint). `rate` = βμΓ̇ in 1/s:
    /// - equibiaxial: λ̇v = (βμΓ̇/12)(λ²/λv − λv⁵/λ⁴);
    /// - uniaxial:    λ̇v = (βμΓ̇/6)(λ²/λv − λv²/λ).
    ///
    /// Small-strain relaxation time τ = 2/(βμΓ̇) in both modes.
    #[inline]
    pub fn viscous_rate<T: Real>(self, rate: T, k: &Kinematics<T>, lv: T) -> (T, T) {
        self.viscous_rate_given_inverse(rate, k, lv, T::ONE / lv)
    }

    /// [`Loading::viscous_rate`] with `inv_lv` = 1/λv given (the stepper carries it).
    #[inline]
    pub(crate) fn viscous_rate_given_inverse<T: Real>(
        self,
        rate: T,
        k: &Kinematics<T>,
        lv: T,
        inv_lv: T,
    ) -> (T, T) {
        let a = k.stretch_sq * inv_lv;
        match self {
            Loading::Equibiaxial => {
                let c = rate * T::from_f64(1.0 / 12.0);
                let lv2 = lv * lv;
                let lv4 = lv2 * lv2;
                let b = lv4 * k.inv_pow;
                (c * (a - b * lv), -c * (a * inv_lv + T::from_f64(5.0) * b))
            }
            Loading::Uniaxial => {
                let c = rate * T::from_f64(1.0 / 6.0);
                let b = lv * k.inv_stretch;
                (c * (a - b * lv), -c * (a * inv_lv + T::from_f64(2.0) * b))
            }
        }
    }

    /// The factor k of λ̇v = k·λv²·F that turns a branch's force F = −∂W/∂λv (J/m³) into its
    /// flow rate (1/s), `gamma_dot` = Γ̇ in 1/(s·Pa): from [`Loading::viscous_rate`] and
    /// [`Loading::viscous_force`], k = Γ̇/24 equibiaxial, Γ̇/6 uniaxial.
    #[inline]
    pub fn flow_per_force<T: Real>(self, gamma_dot: T) -> T {
        match self {
            Loading::Equibiaxial => gamma_dot * T::from_f64(1.0 / 24.0),
            Loading::Uniaxial => gamma_dot * T::from_f64(1.0 / 6.0),
        }
    }

    /// The thermodynamic force −∂W/∂λv of one branch in J/m³ (`beta_mu` in Pa), so that the
    /// viscous dissipation rate is D_v = force · λ̇v ≥ 0 (docs/model.md §5):
    /// equibiaxial 2βμ(λ²/λv² − λv⁴/λ⁴)/λv, uniaxial βμ(λ²/λv² − λv/λ)/λv.
    #[inline]
    pub fn viscous_force<T: Real>(self, beta_mu: T, k: &Kinematics<T>, lv: T) -> T {
        self.viscous_force_given_inverse(beta_mu, k, lv, T::ONE / lv)
    }

    /// [`Loading::viscous_force`] with `inv_lv` = 1/λv given (the stepper carries it).
    #[inline]
    pub(crate) fn viscous_force_given_inverse<T: Real>(
        self,
        beta_mu: T,
        k: &Kinematics<T>,
        lv: T,
        inv_lv: T,
    ) -> T {
        self.viscous_force_scaled(self.force_factor::<T>() * beta_mu, k, lv, inv_lv)
    }

    /// The factor of βμ in [`Loading::viscous_force`]: 2 equibiaxial, 1 uniaxial.
    #[inline]
    pub(crate) fn force_factor<T: Real>(self) -> T {
        match self {
            Loading::Equibiaxial => T::from_f64(2.0),
            Loading::Uniaxial => T::ONE,
        }
    }

    /// [`Loading::viscous_force_given_inverse`] with `scale` = [`Loading::force_factor`]·βμ (Pa)
    /// given (the stepper derives it once; doubling is exact, so the same bits).
    #[inline]
    pub(crate) fn viscous_force_scaled<T: Real>(
        self,
        scale: T,
        k: &Kinematics<T>,
        lv: T,
        inv_lv: T,
    ) -> T {
        let a = k.stretch_sq * inv_lv * inv_lv;
        let relaxed = match self {
            Loading::Equibiaxial => {
                let lv2 = lv * lv;
                lv2 * lv2 * k.inv_pow
            }
            Loading::Uniaxial => lv * k.inv_stretch,
        };
        scale * (a - relaxed) * inv_lv
    }

    /// Stored energy of one branch per reference volume in J/m³: βμ/2 (tr(C Cv⁻¹) − 3),
    /// tr = 2λ²/λv² + λv⁴/λ⁴ (equibiaxial) or λ²/λv² + 2λv/λ (uniaxial) (eq. (19)).
    #[inline]
    pub fn branch_energy<T: Real>(self, beta_mu: T, k: &Kinematics<T>, lv: T) -> T {
        let inv_lv = T::ONE / lv;
        let a = k.stretch_sq * inv_lv * inv_lv;
        let two = T::from_f64(2.0);
        let trace = match self {
            Loading::Equibiaxial => {
                let lv2 = lv * lv;
                two * a + lv2 * lv2 * k.inv_pow
            }
            Loading::Uniaxial => a + two * lv * k.inv_stretch,
        };
        T::from_f64(0.5) * beta_mu * (trace - T::from_f64(3.0))
    }
}

/// Equilibrium stored energy per reference volume in J/m³: μ/2 (I1 − 3) (eq. (19)).
#[inline]
pub fn equilibrium_energy<T: Real>(mu: T, k: &Kinematics<T>) -> T {
    T::from_f64(0.5) * mu * (k.i1 - T::from_f64(3.0))
}
