//! The stages of [`Generator::advance`], in the order of the scheme in the module docs of
//! `generator`: 1. the viscous stretches, 2. the charge update, 3. the node, 4. stresses,
//! energies, cycles and the state shift (the input checks before them are in `input`).

pub(super) use super::input::Accepted;

use super::accounting::powers_of;
use super::node::Node;
use super::{Generator, InitialState};
use crate::flags::Flags;
use crate::loading::Kinematics;
use crate::params::StressForm;
use crate::permittivity::VACUUM_PERMITTIVITY;
use crate::real::Real;

/// Stage 2's implicit charge update Q1 = α + β v_N (C, C/V), with `keep` = 1 − β/C in accurate
/// form, the BDF2 history term w (Q0 − Q−1) (C), b·h (s) and the battery's step φo1 − φo0 (V).
pub(super) struct ChargeUpdate<T> {
    pub(super) alpha: T,
    pub(super) beta: T,
    pub(super) keep: T,
    pub(super) history: T,
    pub(super) bh: T,
    pub(super) battery_step: T,
}

impl<T: Real, const N: usize> Generator<T, N> {
    /// The four stages of one step from accepted inputs; returns the step's flags. Without
    /// `ACCOUNTED` stage 4 skips the energies and the cycle detector and keeps only what the next
    /// step needs ([`Generator::carry`]). With `OUTPUT` the step also writes its
    /// [`crate::StepOutput`] from the values it has in hand (the same operations as
    /// [`Generator::output_now`], so the same bits), instead of rebuilding them afterwards from
    /// the state.
    #[inline(always)]
    pub(super) fn run_stages<const ACCOUNTED: bool, const OUTPUT: bool>(
        &mut self,
        a: &Accepted<T>,
    ) -> Flags {
        let mut flags = a.flags;
        let kin0 = self.kin;
        let kin1 = self.params.loading.kinematics(a.stretch);
        // 1. Viscous stretches.
        let (lv1, inv_lv1) = self.viscous_update(a.h, &kin1, &mut flags);
        // 2. Charge: the implicit update at C(λ1) exact.
        let inv_cap = self.inverse_capacitance_advancing(&kin1);
        self.prepare_leak(inv_cap, &kin1);
        let update = self.charge_update(a.h, a.battery, inv_cap);
        // 3. Node, and the charge from the BDF2 relation.
        let node = self.node_update(&update, inv_cap, a, &mut flags);
        // 4. Stresses, energies, cycles; the state moves to t1.
        let q_phi = node.charge * node.phi_c * self.derived.inv_volume;
        let (s1, s2) = self.stresses(&kin1, &lv1, &inv_lv1, q_phi, node.phi_c);
        let field = self.field(&node, &kin1);
        if OUTPUT {
            self.write_output(&kin1, &lv1, &node, inv_cap, field);
        }
        let viscous = (&lv1, &inv_lv1);
        let (extremes, state) =
            self.failure_step(&kin0, &kin1, viscous, &node, q_phi, field, (s1, s2));
        if ACCOUNTED {
            flags |= self.account(a, &kin0, &kin1, &lv1, &inv_lv1, s1, &extremes, &node);
        } else {
            self.carry(a, &kin1, &lv1, &inv_lv1, &node);
        }
        flags |= state;
        self.shift(a, kin1, lv1, inv_lv1, &update, &node);
        self.set_latest(a.battery, &node, inv_cap, (s1, s2), flags);
        if OUTPUT {
            self.latest.time_s = self.time.value();
        }
        flags
    }

    /// What every step leaves in [`Generator::latest`] for the next step and the readers.
    #[inline(always)]
    fn set_latest(
        &mut self,
        battery: T,
        node: &Node<T>,
        inv_cap: T,
        (s1, s2): (T, T),
        flags: Flags,
    ) {
        self.inv_capacitance = inv_cap;
        let l = &mut self.latest;
        l.battery_v = battery;
        l.phi_d_v = node.phi_d;
        l.i_diode_a = node.i_diode;
        l.stress_1_pa = s1;
        l.stress_2_pa = s2;
        l.flags = flags;
        l.diode_iterations = node.solution.iterations;
        l.diode_residual = node.solution.residual;
    }

    /// The part of the step's output that only [`Generator::step`] writes, from the step's own
    /// values: φC, v_N, the currents and E as the node and the field computed them (the rest,
    /// which the accounting still reads as the last step's, is written after it).
    #[inline(always)]
    fn write_output(
        &mut self,
        kin1: &Kinematics<T>,
        lv1: &[T; N],
        node: &Node<T>,
        inv_cap: T,
        field: T,
    ) {
        let o = &mut self.latest;
        o.stretch = kin1.stretch;
        o.phi_c_v = node.phi_c;
        o.node_v = node.node_v;
        o.charge_c = node.charge;
        o.capacitance_f = T::ONE / inv_cap;
        o.i_rs_a = node.i_rs;
        o.i_load_a = node.i_load;
        o.i_ri_a = node.i_ri;
        o.viscous_stretch = *lv1;
        o.field_v_per_m = field;
    }

    /// Stage 1: λv1 = λv0 + h (f(λ0, λv0) + f(λ1, λv0)) / (2 − h ∂f/∂λv(λ1, λv0)) per branch,
    /// the change limited to [−λv0/2, λv0] (flagged; one range test on the usual path, NaN
    /// clamped to −λv0/2 unflagged). f(λ0, λv0) = k λv0² F0 from the force the last step stored
    /// ([`crate::Loading::flow_per_force`]). Returns λv1 and 1/λv1.
    #[inline(always)]
    fn viscous_update(
        &mut self,
        h: T,
        kin1: &Kinematics<T>,
        flags: &mut Flags,
    ) -> ([T; N], [T; N]) {
        let loading = self.params.loading;
        let d = &self.derived;
        let mut lv1 = self.viscous_stretch;
        let mut inv_lv1 = self.inv_viscous_stretch;
        for ((((new, inv_new), sum), (&rate, &k)), ((&old, &inv_old), &force0)) in lv1
            .iter_mut()
            .zip(inv_lv1.iter_mut())
            .zip(self.viscous_sum.iter_mut())
            .zip(d.viscous_rate.iter().zip(d.flow_per_force.iter()))
            .zip(
                self.viscous_stretch
                    .iter()
                    .zip(self.inv_viscous_stretch.iter())
                    .zip(self.viscous_force.iter()),
            )
        {
            let f0 = k * old * old * force0;
            let (f1, df1) = loading.viscous_rate_given_inverse(rate, kin1, old, inv_old);
            let change = h * (f0 + f1) / (T::from_f64(2.0) - h * df1);
            let lo = -T::from_f64(0.5) * old;
            let change = if change >= lo && change <= old {
                change
            } else {
                if change < lo || change > old {
                    *flags |= Flags::VISCOUS_SATURATED;
                }
                change.clamp_to(lo, old)
            };
            sum.add(change);
            *new = sum.value();
            *inv_new = T::ONE / *new;
        }
        (lv1, inv_lv1)
    }

    /// 1/C(λ) in 1/F, free of divisions: C = ε0 ε_r L0²/H0 · shape (docs/model.md §3, §4),
    /// so 1/C = H0/(ε0 L0² · scale) · (scale/ε_r) · 1/shape with ε_r's numerator `scale`
    /// folded into the constant and 1/shape = λ⁻⁴ (equibiaxial) or λ⁻¹ (uniaxial).
    #[inline(always)]
    pub(super) fn inverse_capacitance(&self, kin: &Kinematics<T>) -> T {
        let p = &self.params.permittivity;
        self.derived.inv_capacitance_scale * p.inverse_relative_unscaled(kin.i1) * kin.inv_shape
    }

    /// Stage 2: BDF2 (or backward Euler at a restart) on dQ/dt = (v_N − Q/C)/Rs − Q/(C Ri),
    /// linear in the node voltage: Q1 = α + β v_N.
    #[inline(always)]
    fn charge_update(&mut self, h: T, battery: T, inv_cap: T) -> ChargeUpdate<T> {
        let charge0 = self.charge.value();
        let (weight, bh_bdf2) = if h == self.dt_prev {
            // A constant step (the usual case): ω = 1, so w = 1/3 and b = 2/3, as
            // bdf2_coefficients computes them to the bit; only b·h is formed.
            let (w, b) = EQUAL_STEP_BDF2;
            (T::from_f64(w), T::from_f64(b) * h)
        } else {
            if h != self.bdf2_cache.0 || self.dt_prev != self.bdf2_cache.1 {
                let (w, b) = bdf2_coefficients(h, self.dt_prev);
                self.bdf2_cache = (h, self.dt_prev, w, b * h);
            }
            (self.bdf2_cache.2, self.bdf2_cache.3)
        };
        // At a kink or jump of the battery voltage (its step changed by more than the mean of
        // the two steps), or after a jump in Q (the last step moved Q by more than half of
        // itself), BDF2's history would extrapolate what came before and overshoot (by 30 %
        // after a 0 → 4 kV → 0 battery pulse); restart with backward Euler.
        // An unchanged step (a constant or linearly ramped battery, the usual case) is no kink:
        // the test below is then 0 > (non-negative), decided by one comparison instead.
        let battery_step = battery - self.latest.battery_v;
        let battery_kink = battery_step != self.battery_step_prev
            && (battery_step - self.battery_step_prev).abs()
                > T::from_f64(0.5) * (battery_step.abs() + self.battery_step_prev.abs());
        let restart =
            battery_kink || self.charge_step_prev.abs() > T::from_f64(0.5) * charge0.abs();
        let (history_weight, bh) = if restart {
            (T::ZERO, h)
        } else {
            (weight, bh_bdf2)
        };
        // r = b h/(Rs C); D = 1 + b h κ/C = 1 + r (1 + Rs/Ri); β = b h/(Rs D) and
        // 1 − β/C = (1 + r Rs/Ri)/D, written so that no 1 − (nearly 1) is formed: a stiff step
        // (r ≫ 1) would otherwise lose log10(r) digits of the charging current in f32.
        let r = bh * self.derived.inv_rs * inv_cap;
        // With i_Ri = G φC1 + i0 (docs/model.md §13) Rs/Ri is Rs·G and α loses b h i0.
        let rho = self.leak.rs_conductance;
        let inv_denom = T::ONE / (T::ONE + r * (T::ONE + rho));
        let history = history_weight * self.charge_step_prev;
        ChargeUpdate {
            alpha: (charge0 + history - bh * self.leak.offset) * inv_denom,
            beta: bh * self.derived.inv_rs * inv_denom,
            keep: (T::ONE + r * rho) * inv_denom,
            history,
            bh,
            battery_step,
        }
    }

    /// S1 and S2 in Pa at the given state (docs/model.md §5), the electric part from
    /// `q_phi` = Q φC/V0 (J/m³): −Q φC/(V0 λ) ([`crate::Loading::electric_stress_from_charge`]);
    /// φC (V) for the consistent form's electrostriction term.
    #[inline(always)]
    fn stresses(
        &self,
        kin: &Kinematics<T>,
        lv: &[T; N],
        inv_lv: &[T; N],
        q_phi: T,
        phi_c: T,
    ) -> (T, T) {
        let loading = self.params.loading;
        let d = &self.derived;
        let mut s1 = loading.equilibrium_stress(self.params.material.shear_modulus_pa, kin);
        for ((&bm, &l), &inv) in d.beta_mu.iter().zip(lv.iter()).zip(inv_lv.iter()) {
            s1 += loading.branch_stress_given_inverse(bm, kin, l, inv);
        }
        s1 += loading.electric_stress_from_charge(q_phi, kin);
        if self.params.options.stress_form == StressForm::Consistent {
            s1 += self.electrostriction_stress(kin, phi_c);
        }
        let s2 = loading.second_stress_from_charge(s1, q_phi, kin);
        (s1, s2)
    }

    /// The consistent stress form's electrostriction term, Pa
    /// ([`crate::Loading::electrostriction_stress`] with dε/dI1 at the state).
    #[inline(never)]
    fn electrostriction_stress(&self, kin: &Kinematics<T>, phi_c: T) -> T {
        let (_, deps_r) = self.params.permittivity.relative_with_derivative(kin.i1);
        let eps0 = T::from_f64(VACUUM_PERMITTIVITY);
        self.params.loading.electrostriction_stress(
            eps0 * deps_r,
            phi_c,
            self.derived.inv_h0_sq,
            kin,
        )
    }

    /// −∂W/∂λv per branch, J/m³.
    #[inline(always)]
    pub(super) fn forces(&self, kin: &Kinematics<T>, lv: &[T; N], inv_lv: &[T; N]) -> [T; N] {
        let mut out = [T::ZERO; N];
        for (((f, &scale), &l), &inv) in out
            .iter_mut()
            .zip(self.derived.force_scale.iter())
            .zip(lv.iter())
            .zip(inv_lv.iter())
        {
            *f = self.params.loading.viscous_force_scaled(scale, kin, l, inv);
        }
        out
    }

    /// The true field φC/(H0 λ3), V/m.
    #[inline(always)]
    fn field(&self, node: &Node<T>, kin: &Kinematics<T>) -> T {
        node.phi_c * self.derived.inv_h0 * kin.inv_thickness_stretch
    }

    /// The state moves to the end of the step.
    #[inline(always)]
    fn shift(
        &mut self,
        a: &Accepted<T>,
        kin1: Kinematics<T>,
        lv1: [T; N],
        inv_lv1: [T; N],
        u: &ChargeUpdate<T>,
        node: &Node<T>,
    ) {
        self.charge_step_prev = node.charge_step;
        self.battery_step_prev = u.battery_step;
        self.phi_d_prev = self.latest.phi_d_v;
        self.dt_prev = a.h;
        self.kin = kin1;
        self.viscous_stretch = lv1;
        self.inv_viscous_stretch = inv_lv1;
    }

    /// t = 0: the algebraic constraint alone (Q fixed: α = Q0, β = 0), the forces, stresses and
    /// powers the first step's trapezoids start from.
    pub(super) fn start(&mut self, initial: &InitialState<T, N>) {
        let kin = self.kin;
        self.reset_permittivity_track(&kin);
        let inv_cap = self.inverse_capacitance(&kin);
        let battery = initial.battery_v;
        self.prepare_leak(inv_cap, &kin);
        let node = self.solve_node(initial.charge_c, T::ZERO, T::ONE, inv_cap, battery, || {
            T::ZERO
        });
        let (lv, inv_lv) = (self.viscous_stretch, self.inv_viscous_stretch);
        self.viscous_force = self.forces(&kin, &lv, &inv_lv);
        let q_phi = node.charge * node.phi_c * self.derived.inv_volume;
        let (s1, s2) = self.stresses(&kin, &lv, &inv_lv, q_phi, node.phi_c);
        self.powers = powers_of(&node, battery, self.params.circuit.rs_ohm);
        let field = self.field(&node, &kin);
        self.instability = self.instability_at(&kin, &lv, &inv_lv, q_phi);
        let (ratio, unstable) = (field.abs() * self.inv_strength, self.instability);
        let flags = self.state_flags(
            node.phi_d,
            field.abs(),
            ratio,
            unstable,
            kin.stretch,
            (s1, s2, s1.min(s2)),
        );
        self.set_latest(battery, &node, inv_cap, (s1, s2), flags);
    }
}

/// [`bdf2_coefficients`] at ω = 1: (w, b) = (1/3, 2/3). Each is the same in f32 and f64 as
/// the function's own operations give (1/(1 + 2) rounded, and twice it, exact), tested below.
const EQUAL_STEP_BDF2: (f64, f64) = (1.0 / 3.0, 2.0 / 3.0);

/// Weights of the variable-step BDF2 formula Q1 = Q0 + w (Q0 − Q−1) + b h Q̇1, for step ratio
/// ω = h/h_prev: w = ω²/(1 + 2ω), b = (1 + ω)/(1 + 2ω). Backward Euler (w = 0, b = 1) when there
/// is no previous step or ω > 2 (BDF2 is zero-stable only for ω < 1 + √2).
#[inline]
fn bdf2_coefficients<T: Real>(h: T, h_prev: T) -> (T, T) {
    if h_prev > T::ZERO && h <= T::from_f64(2.0) * h_prev {
        let w = h / h_prev;
        let inv = T::ONE / (T::ONE + T::from_f64(2.0) * w);
        (w * w * inv, (T::ONE + w) * inv)
    } else {
        (T::ZERO, T::ONE)
    }
}

#[cfg(test)]
mod tests {
    use super::{bdf2_coefficients, EQUAL_STEP_BDF2};
    use crate::real::Real;

    fn equal_step_weights_are_the_formulas<T: Real>() {
        let (w, b) = EQUAL_STEP_BDF2;
        for h in [1.0e-9, 1.0e-4, 1.0e-3, 0.1, 1.0, 3.0, 1.0e3] {
            let h = T::from_f64(h);
            let (w_h, b_h) = bdf2_coefficients(h, h);
            assert_eq!(w_h.to_bits_u64(), T::from_f64(w).to_bits_u64());
            let bh = (T::from_f64(b) * h).to_bits_u64();
            assert_eq!((b_h * h).to_bits_u64(), bh, "{h:?}");
        }
    }

    #[test]
    fn equal_step_bdf2_weights_are_the_formulas_bits_in_both_precisions() {
        equal_step_weights_are_the_formulas::<f32>();
        equal_step_weights_are_the_formulas::<f64>();
    }
}
