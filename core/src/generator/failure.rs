//! The step's failure-mode work (docs/model.md §13): the field-activated leakage of stage 2
//! and, in stage 4, the breakdown ratio, the stability ratio, the four flags and what the
//! cycle's extremes take from the step.

use super::Generator;
use crate::breakdown::{log_stretch, INCREMENT_MAX, REFRESH_STEPS};
use crate::cycle::StepExtremes;
use crate::flags::Flags;
use crate::leakage::LeakageLaw;
use crate::loading::Kinematics;
use crate::margins::Margins;
use crate::params::Params;
use crate::real::Real;
use crate::stability;

use super::node::Node;
use crate::loading::Loading;
use crate::params::StressForm;

/// The step's leakage, i_Ri = G φC1 + i0 (G in S, i0 in A), and Rs·G: ohmic G = 1/Ri, i0 = 0.
#[derive(Clone, Copy, Debug, Default)]
pub(super) struct Leak<T> {
    pub(super) conductance: T,
    pub(super) offset: T,
    pub(super) rs_conductance: T,
}

impl<T: Real> Leak<T> {
    /// The ohmic leakage of `params`.
    pub(super) fn ohmic<const N: usize>(params: &Params<T, N>) -> Self {
        let inv_ri = T::ONE / params.circuit.ri_ohm;
        Leak {
            conductance: inv_ri,
            offset: T::ZERO,
            rs_conductance: params.circuit.rs_ohm * inv_ri,
        }
    }

    /// i_Ri at membrane voltage `phi_c` (V), A.
    #[inline(always)]
    pub(super) fn current(&self, phi_c: T) -> T {
        phi_c * self.conductance + self.offset
    }
}

/// The failure limits prepared once per model: E_B = c λ^p along the loading path (λ_R and the
/// leakage law are read from the options, so the model holds each once).
#[derive(Clone, Copy, Debug)]
pub(super) struct Limits<T> {
    pub(super) breakdown: crate::breakdown::BreakdownStrength<T>,
}

impl<T: Real> Limits<T> {
    pub(super) fn of<const N: usize>(params: &Params<T, N>) -> Self {
        Limits {
            breakdown: params
                .options
                .breakdown
                .along(params.loading, params.geometry.thickness_m),
        }
    }
}

impl<T: Real, const N: usize> Generator<T, N> {
    /// Stage 2's leakage for a step ending at `kin1` with 1/C1 = `inv_cap`: kept ohmic, or
    /// Ri(E) linearized about the field the step reaches at constant charge.
    #[inline(always)]
    pub(super) fn prepare_leak(&mut self, inv_cap: T, kin1: &Kinematics<T>) {
        if self.params.options.leakage.law == LeakageLaw::FieldActivated {
            self.leak = self.field_activated_leak(self.charge.value() * inv_cap, kin1);
        }
    }

    /// Ri(E) linearized about φ* = Q0/C1 (V), so that the charge update stays linear and second
    /// order: i_Ri ≈ φ* g(E*)/Ri0 + (g + E* g′)(φC1 − φ*)/Ri0, g = Ri0/Ri(E).
    #[inline(never)]
    pub(super) fn field_activated_leak(&self, phi_star: T, kin1: &Kinematics<T>) -> Leak<T> {
        let d = &self.derived;
        let o = &self.params.options;
        let field = phi_star * d.inv_h0 * kin1.inv_thickness_stretch;
        let (g, slope) = o
            .leakage
            .conductance_factor_with_slope(field, o.field_threshold_v_per_m);
        // d(φ g(E(φ)))/dφ = g + E g′ ≥ g (g′ has the sign of E).
        let tangent = g + field * slope;
        Leak {
            conductance: d.inv_ri * tangent,
            offset: d.inv_ri * phi_star * (g - tangent),
            rs_conductance: d.rs_over_ri * tangent,
        }
    }

    /// Stage 4's failure work at the step's end: |E|/E_B with 1/E_B carried by
    /// [`Generator::breakdown_update`], k_el/k_mech of [`crate::stability`] in the form of
    /// [`Generator::instability_from_stress`], the state flags of [`Generator::state_flags`]
    /// and the values the cycle's extremes take. `q_phi` is Q φC/V0 (J/m³), `field` the true
    /// field (V/m), `s1`, `s2` the in-plane stresses (Pa).
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    pub(super) fn failure_step(
        &mut self,
        kin0: &Kinematics<T>,
        kin1: &Kinematics<T>,
        (lv1, inv_lv1): (&[T; N], &[T; N]),
        node: &Node<T>,
        q_phi: T,
        field: T,
        (s1, s2): (T, T),
    ) -> (StepExtremes<T>, Flags) {
        let field = field.abs();
        let field_ratio = field * self.breakdown_update(kin0, kin1);
        let instability = self.instability_from_stress(kin1, lv1, inv_lv1, q_phi, s1);
        self.instability = instability;
        let min_stress = s1.min(s2);
        let extremes = StepExtremes {
            min_stress_pa: min_stress,
            field_v_per_m: field,
            field_ratio,
            instability,
        };
        let flags = self.state_flags(
            node.phi_d,
            field,
            field_ratio,
            instability,
            kin1.stretch,
            (s1, s2, min_stress),
        );
        (extremes, flags)
    }

    /// The state flags of a step's end (`min_stress` = min(S1, S2)): CONDUCTING (φD > 0) and
    /// FIELD_HIGH (|E| above the threshold), which the paper's runs raise on many steps, directly; the failure modes
    /// (WRINKLING = TENSION_LOST, BREAKDOWN, UNSTABLE, RUPTURE) by one chain of comparisons
    /// that is true inside every limit, and by [`Generator::limit_flags`] out of line only
    /// where it is not (the same comparisons, so a flag still fires on the step that crosses).
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    pub(super) fn state_flags(
        &self,
        phi_d: T,
        field: T,
        field_ratio: T,
        instability: T,
        stretch: T,
        (s1, s2, min_stress): (T, T, T),
    ) -> Flags {
        let o = &self.params.options;
        let mut flags = Flags::NONE;
        if phi_d > T::ZERO {
            flags |= Flags::CONDUCTING;
        }
        if field > o.field_threshold_v_per_m {
            flags |= Flags::FIELD_HIGH;
        }
        // NaN fails every comparison, so it takes the slow path too. One test of min(S1, S2)
        // (the value the cycle's extremes take) stands for the two stresses': it is below the
        // wrinkle stress whenever S1 or S2 is, so a crossing still reaches `limit_flags`.
        if !(field_ratio < T::ONE
            && instability < T::ONE
            && stretch < self.params.options.rupture_stretch
            && min_stress >= o.wrinkle_stress_pa)
        {
            flags |= self.limit_flags(&StateValues {
                field_ratio,
                instability,
                stretch,
                s1,
                s2,
            });
        }
        flags
    }

    /// WRINKLING (S1 or S2 below the wrinkle stress), BREAKDOWN (|E|/E_B ≥ 1), UNSTABLE
    /// (k_el/k_mech ≥ 1) and RUPTURE (λ ≥ λ_R).
    #[cold]
    #[inline(never)]
    fn limit_flags(&self, v: &StateValues<T>) -> Flags {
        let o = &self.params.options;
        let mut f = Flags::NONE;
        if v.s1 < o.wrinkle_stress_pa || v.s2 < o.wrinkle_stress_pa {
            f |= Flags::WRINKLING;
        }
        if v.field_ratio >= T::ONE {
            f |= Flags::BREAKDOWN;
        }
        if v.instability >= T::ONE {
            f |= Flags::UNSTABLE;
        }
        if v.stretch >= self.params.options.rupture_stretch {
            f |= Flags::RUPTURE;
        }
        f
    }

    /// 1/E_B at the step's end stretch, updated from the last step's by the binomial series of
    /// [`crate::breakdown::BreakdownStrength::inverse_ratio`] (a few multiplications instead of
    /// a logarithm and an exponential); evaluated exactly every
    /// [`crate::breakdown::REFRESH_STEPS`] steps (see [`Generator::refresh_strength_step`]) and
    /// after any stretch change beyond [`crate::breakdown::INCREMENT_MAX`], so the error stays
    /// below 1e-4 relative.
    #[inline(always)]
    fn breakdown_update(&mut self, kin0: &Kinematics<T>, kin1: &Kinematics<T>) -> T {
        let r = (kin1.stretch - kin0.stretch) * kin0.inv_stretch;
        if self.strength_age < REFRESH_STEPS && r.abs() <= T::from_f64(INCREMENT_MAX) {
            self.strength_age += 1;
            self.inv_strength *= self.limits.breakdown.inverse_ratio(r);
        } else {
            self.refresh_strength_step(kin1.stretch, r);
        }
        self.inv_strength
    }

    /// The exact evaluation of 1/E_B, spread over two steps so that neither carries a
    /// logarithm and an exponential together (the step that does would be the largest of a
    /// run whenever it falls on a Newton step): the first takes ln λ1 and carries 1/E_B by the
    /// series as usual, the next sets 1/E_B(λ0) = 1/(c e^(p ln λ0)) from it and carries that
    /// over its own step by the series. A jump (|r| beyond the series' range) is evaluated
    /// at once.
    #[cold]
    #[inline(never)]
    fn refresh_strength_step(&mut self, stretch: T, r: T) {
        let breakdown = self.limits.breakdown;
        let in_range = r.abs() <= T::from_f64(INCREMENT_MAX);
        if in_range && self.strength_age == REFRESH_STEPS {
            self.strength_log = log_stretch(stretch);
            self.strength_age += 1;
            self.inv_strength *= breakdown.inverse_ratio(r);
        } else if in_range {
            self.strength_age = 0;
            let exact = T::ONE / breakdown.at_log(self.strength_log);
            self.inv_strength = exact * breakdown.inverse_ratio(r);
        } else {
            self.refresh_strength(stretch);
        }
    }

    /// 1/E_B at `stretch` exactly, 1/(V/m).
    #[cold]
    #[inline(never)]
    pub(super) fn refresh_strength(&mut self, stretch: T) {
        self.strength_age = 0;
        self.inv_strength = T::ONE / self.limits.breakdown.at(stretch);
    }

    /// k_el/k_mech ([`crate::stability`]) at Q φC/V0 = `q_phi` (J/m³) and λv given with 1/λv: 1
    /// at the onset of pull-in. k_el comes from the charge the step already has
    /// ([`stability::electrical_tangent_from_charge`]: 3 Q φC/(V0 λ²)), which needs neither
    /// ε_r(I1) nor a division.
    #[inline(never)]
    pub(super) fn instability_at(
        &self,
        kin: &Kinematics<T>,
        lv: &[T; N],
        inv_lv: &[T; N],
        q_phi: T,
    ) -> T {
        let d = &self.derived;
        let loading = self.params.loading;
        let mu = self.params.material.shear_modulus_pa;
        let k_mech =
            stability::mechanical_tangent_given_inverse(loading, mu, &d.beta_mu, kin, lv, inv_lv);
        let k_el = stability::electrical_tangent_from_charge(loading, q_phi, kin);
        k_el / k_mech
    }

    /// k_el/k_mech of [`Generator::instability_at`] from the step's S1 (Pa): with the
    /// equibiaxial stresses of docs/model.md §5, S_mech = μ(λ − λ⁻⁵) + Σ βμ(λ/λv² − λv⁴/λ⁵) and
    /// k_mech of [`crate::stability`], λ² k_mech = λ S_mech + 6λ⁻⁴(μ + Σ βμ λv⁴), and with
    /// S1 = S_mech − Q φC/(V0 λ), λ² k_el = 3 Q φC/V0, so
    ///
    /// k_el/k_mech = 3 q / (λ S1 + q + 6λ⁻⁴(μ + Σ βμ λv⁴)), q = Q φC/V0 (J/m³):
    ///
    /// equal in exact arithmetic, in eleven operations (no 1/λv², no λ⁻⁶). 0 uniaxial (k_el = 0).
    /// The consistent stress form's S1 holds the electrostriction term too, so it keeps the
    /// tangent form.
    #[inline(always)]
    fn instability_from_stress(
        &self,
        kin: &Kinematics<T>,
        lv: &[T; N],
        inv_lv: &[T; N],
        q_phi: T,
        s1: T,
    ) -> T {
        if self.params.options.stress_form == StressForm::Consistent {
            return self.instability_at(kin, lv, inv_lv, q_phi);
        }
        match self.params.loading {
            Loading::Uniaxial => T::ZERO,
            Loading::Equibiaxial => {
                let mut relaxed = self.params.material.shear_modulus_pa;
                for (&bm, &l) in self.derived.beta_mu.iter().zip(lv.iter()) {
                    let l2 = l * l;
                    relaxed += bm * (l2 * l2);
                }
                let tangent = kin.stretch * s1 + q_phi + T::from_f64(6.0) * kin.inv_pow * relaxed;
                T::from_f64(3.0) * q_phi / tangent
            }
        }
    }

    /// The margins of the last step's end state to each failure mode (docs/model.md §13),
    /// with the same values the step's flags were set from.
    ///
    /// # Examples
    /// ```
    /// use deg_core::{Generator, InitialState, Params, StepInput};
    ///
    /// let mut g = Generator::new(Params::<f64, 1>::paper_vc(), InitialState::relaxed(3.0)).unwrap();
    /// g.step(StepInput { stretch: 3.0, battery_v: 1000.0, dt_s: 1e-3 });
    /// let m = g.margins();
    /// assert!(m.field_ratio > 0.0 && m.field_ratio < 1.0);
    /// assert!(m.stability_margin > 0.0 && m.stability_margin <= 1.0);
    /// assert_eq!(m.stretch_ratio, 0.5); // λ/λ_R = 3/6
    /// assert!(m.flags().is_empty());
    /// ```
    pub fn margins(&self) -> Margins<T> {
        let l = &self.latest;
        let phi_c = self.charge.value() * self.inv_capacitance;
        let field = (phi_c * self.derived.inv_h0 * self.kin.inv_thickness_stretch).abs();
        Margins {
            field_v_per_m: field,
            field_ratio: field * self.inv_strength,
            min_tension_pa: l.stress_1_pa.min(l.stress_2_pa),
            stability_margin: T::ONE - self.instability,
            stretch_ratio: self.kin.stretch / self.params.options.rupture_stretch,
        }
    }
}

/// The step's end-state values the failure flags are set from.
struct StateValues<T> {
    /// |E|/E_B.
    field_ratio: T,
    /// k_el/k_mech.
    instability: T,
    /// λ.
    stretch: T,
    /// S1 and S2, Pa.
    s1: T,
    s2: T,
}
