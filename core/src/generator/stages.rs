//! The stages of [`Generator::advance`], in the order of the scheme in the module docs of
//! `generator`: the input checks, 1. the viscous stretches, 2. the charge update, 3. the node,
//! 4. stresses, energies, cycles and the state shift.

use super::accounting::powers_of;
use super::node::Node;
use super::{Generator, InitialState, Latest};
use crate::flags::Flags;
use crate::loading::Kinematics;
use crate::output::StepInput;
use crate::params::StressForm;
use crate::permittivity::VACUUM_PERMITTIVITY;
use crate::real::Real;

/// A step's inputs after the range checks: the step length h (s), the end stretch λ1 and the
/// end battery voltage φo1 (V), and the flags the checks raised.
pub(super) struct Accepted<T> {
    pub(super) h: T,
    pub(super) stretch: T,
    pub(super) battery: T,
    pub(super) flags: Flags,
}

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
    /// The inputs if they are in range (the usual case: one chain of comparisons); otherwise
    /// clamped or held and flagged, or `None` for a dt that is ≤ 0 or not finite.
    #[inline(always)]
    pub(super) fn accept(&self, input: StepInput<T>) -> Option<Accepted<T>> {
        let o = &self.params.options;
        let StepInput {
            stretch,
            battery_v,
            dt_s,
        } = input;
        // NaN fails every comparison, so it takes the slow path too.
        if dt_s > T::ZERO
            && dt_s <= o.dt_max_s
            && stretch >= o.stretch_min
            && stretch <= o.stretch_max
            && battery_v.abs() <= o.battery_max_v
        {
            Some(Accepted {
                h: dt_s,
                stretch,
                battery: battery_v,
                flags: Flags::NONE,
            })
        } else {
            self.accept_out_of_range(input)
        }
    }

    #[cold]
    #[inline(never)]
    fn accept_out_of_range(&self, input: StepInput<T>) -> Option<Accepted<T>> {
        let o = &self.params.options;
        if !(input.dt_s > T::ZERO && input.dt_s.is_finite()) {
            return None;
        }
        let mut flags = Flags::NONE;
        let h = if input.dt_s > o.dt_max_s {
            flags |= Flags::INPUT_SATURATED;
            o.dt_max_s
        } else {
            input.dt_s
        };
        let (lo, hi) = (o.stretch_min, o.stretch_max);
        let stretch = sanitize(input.stretch, self.kin.stretch, lo, hi, &mut flags);
        let (lo, hi) = (-o.battery_max_v, o.battery_max_v);
        let battery = sanitize(input.battery_v, self.latest.battery_v, lo, hi, &mut flags);
        Some(Accepted {
            h,
            stretch,
            battery,
            flags,
        })
    }

    /// A step with an unusable dt: nothing moves; the last output is flagged INPUT_INVALID.
    #[cold]
    #[inline(never)]
    pub(super) fn reject(&mut self) -> Flags {
        let flags = &mut self.latest.flags;
        *flags = (*flags & !Flags::CYCLE_CLOSED) | Flags::INPUT_INVALID;
        *flags
    }

    /// The four stages of one step from accepted inputs; returns the step's flags. Without
    /// `ACCOUNTED` stage 4 skips the energies and the cycle detector and keeps only what the next
    /// step needs ([`Generator::carry`]).
    #[inline(always)]
    pub(super) fn run_stages<const ACCOUNTED: bool>(&mut self, a: &Accepted<T>) -> Flags {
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
        self.latest = Latest {
            battery_v: a.battery,
            phi_d_v: node.phi_d,
            inv_capacitance: inv_cap,
            i_diode_a: node.i_diode,
            stress_1_pa: s1,
            stress_2_pa: s2,
            flags,
            diode_iterations: node.solution.iterations,
            diode_residual: node.solution.residual,
        };
        flags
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
        if h != self.bdf2_cache.0 || self.dt_prev != self.bdf2_cache.1 {
            let (w, b) = bdf2_coefficients(h, self.dt_prev);
            self.bdf2_cache = (h, self.dt_prev, w, b * h);
        }
        // At a kink or jump of the battery voltage (its step changed by more than the mean of
        // the two steps), or after a jump in Q (the last step moved Q by more than half of
        // itself), BDF2's history would extrapolate what came before and overshoot (by 30 %
        // after a 0 → 4 kV → 0 battery pulse); restart with backward Euler.
        let battery_step = battery - self.latest.battery_v;
        let battery_kink = (battery_step - self.battery_step_prev).abs()
            > T::from_f64(0.5) * (battery_step.abs() + self.battery_step_prev.abs());
        let restart =
            battery_kink || self.charge_step_prev.abs() > T::from_f64(0.5) * charge0.abs();
        let (history_weight, bh) = if restart {
            (T::ZERO, h)
        } else {
            (self.bdf2_cache.2, self.bdf2_cache.3)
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
        for (((f, &bm), &l), &inv) in out
            .iter_mut()
            .zip(self.derived.beta_mu.iter())
            .zip(lv.iter())
            .zip(inv_lv.iter())
        {
            *f = self
                .params
                .loading
                .viscous_force_given_inverse(bm, kin, l, inv);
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
            s1,
            s2,
        );
        self.latest = Latest {
            battery_v: battery,
            phi_d_v: node.phi_d,
            inv_capacitance: inv_cap,
            i_diode_a: node.i_diode,
            stress_1_pa: s1,
            stress_2_pa: s2,
            flags,
            diode_iterations: node.solution.iterations,
            diode_residual: node.solution.residual,
        };
    }
}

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

/// `value` clamped to [lo, hi] (flag SATURATED), or `previous` if it is not finite (flag INVALID).
#[inline]
fn sanitize<T: Real>(value: T, previous: T, lo: T, hi: T, flags: &mut Flags) -> T {
    if !value.is_finite() {
        *flags |= Flags::INPUT_INVALID;
        previous
    } else if value < lo || value > hi {
        *flags |= Flags::INPUT_SATURATED;
        value.clamp_to(lo, hi)
    } else {
        value
    }
}
