//! The constants a model derives once from its parameters (inverses and products the step
//! would otherwise recompute).

use crate::circuit::DiodeLaw;
use crate::params::Params;
use crate::permittivity::VACUUM_PERMITTIVITY;
use crate::real::Real;

/// Constants derived once from the parameters.
#[derive(Clone, Copy, Debug)]
pub(super) struct Derived<T, const N: usize> {
    /// H0/(ε0 L0² · scale), 1/F, with `scale` the numerator of ε_r
    /// ([`crate::Permittivity::scale`]): 1/C = this · (scale/ε_r) · 1/shape.
    pub(super) inv_capacitance_scale: T,
    pub(super) inv_h0: T,
    pub(super) inv_h0_sq: T,
    pub(super) volume: T,
    /// 1/V0, 1/m³.
    pub(super) inv_volume: T,
    pub(super) inv_rs: T,
    pub(super) inv_ri: T,
    pub(super) inv_rext: T,
    /// Rs/Ri.
    pub(super) rs_over_ri: T,
    /// n vT, V.
    pub(super) n_vt: T,
    /// 1/(n vT), 1/V.
    pub(super) inv_n_vt: T,
    /// Is added to K for the Shockley law's −1 term, A.
    pub(super) reverse_offset: T,
    pub(super) beta_mu: [T; N],
    /// [`crate::Loading`]'s factor of βμ in the branch force (2βμ equibiaxial, βμ uniaxial), Pa.
    pub(super) force_scale: [T; N],
    /// βμΓ̇, 1/s.
    pub(super) viscous_rate: [T; N],
    /// k of λ̇v = k λv² F ([`crate::Loading::flow_per_force`]), 1/(s·Pa).
    pub(super) flow_per_force: [T; N],
}

impl<T: Real, const N: usize> Derived<T, N> {
    pub(super) fn of(params: &Params<T, N>) -> Self {
        let g = &params.geometry;
        let c = &params.circuit;
        let mu = params.material.shear_modulus_pa;
        let mut beta_mu = [T::ZERO; N];
        let mut viscous_rate = [T::ZERO; N];
        let mut flow_per_force = [T::ZERO; N];
        for (((bm, rate), k), b) in beta_mu
            .iter_mut()
            .zip(viscous_rate.iter_mut())
            .zip(flow_per_force.iter_mut())
            .zip(params.material.branches.iter())
        {
            *bm = b.beta * mu;
            *rate = b.beta * mu * b.gamma_dot_per_pa_s;
            *k = params.loading.flow_per_force(b.gamma_dot_per_pa_s);
        }
        let inv_ri = T::ONE / c.ri_ohm;
        Derived {
            inv_capacitance_scale: g.thickness_m
                / (T::from_f64(VACUUM_PERMITTIVITY)
                    * g.side_m
                    * g.side_m
                    * params.permittivity.scale()),
            inv_h0: T::ONE / g.thickness_m,
            inv_h0_sq: T::ONE / (g.thickness_m * g.thickness_m),
            volume: g.volume_m3(),
            inv_volume: T::ONE / g.volume_m3(),
            inv_rs: T::ONE / c.rs_ohm,
            inv_ri,
            inv_rext: T::ONE / c.rext_ohm,
            rs_over_ri: c.rs_ohm * inv_ri,
            n_vt: c.diode.ideality * c.diode.thermal_voltage_v,
            inv_n_vt: T::ONE / (c.diode.ideality * c.diode.thermal_voltage_v),
            reverse_offset: match c.diode.law {
                DiodeLaw::Shockley => c.diode.saturation_current_a,
                DiodeLaw::NoReverse => T::ZERO,
            },
            beta_mu,
            force_scale: beta_mu.map(|bm| params.loading.force_factor::<T>() * bm),
            viscous_rate,
            flow_per_force,
        }
    }
}
