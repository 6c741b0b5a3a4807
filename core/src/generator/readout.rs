//! What can be read from a model between steps: the output built on demand, the flags, the
//! energy window, the cycles and the stored energies.

use super::Generator;
use crate::cycle::CycleTracker;
use crate::energy::Energies;
use crate::flags::Flags;
use crate::loading::{equilibrium_energy, Loading};
use crate::output::StepOutput;
use crate::params::Params;
use crate::real::Real;

impl<T: Real, const N: usize> Generator<T, N> {
    /// The output of the last step (or of t = 0), built from the model's state.
    #[inline]
    pub fn output_now(&self) -> StepOutput<T, N> {
        let d = &self.derived;
        let l = &self.latest;
        let charge = self.charge.value();
        let phi_c = charge * self.inv_capacitance;
        let node_v = l.battery_v - l.phi_d_v;
        let i_load = node_v * d.inv_rext;
        StepOutput {
            time_s: self.time.value(),
            stretch: self.kin.stretch,
            battery_v: l.battery_v,
            phi_c_v: phi_c,
            node_v,
            phi_d_v: l.phi_d_v,
            charge_c: charge,
            capacitance_f: T::ONE / self.inv_capacitance,
            i_diode_a: l.i_diode_a,
            i_rs_a: l.i_diode_a - i_load,
            i_load_a: i_load,
            i_ri_a: self.leak.current(phi_c),
            stress_1_pa: l.stress_1_pa,
            stress_2_pa: l.stress_2_pa,
            viscous_stretch: self.viscous_stretch,
            field_v_per_m: phi_c * d.inv_h0 * self.kin.inv_thickness_stretch,
            flags: l.flags,
            diode_iterations: l.diode_iterations,
            diode_residual: l.diode_residual,
        }
    }

    /// The stored output rebuilt from the state (at t = 0 and for a rejected step; a step
    /// writes its own): out of line, so that the step carries one copy of the output's code.
    #[inline(never)]
    pub(super) fn rebuild_output(&mut self) {
        self.latest = self.output_now();
    }

    /// The stretch λ of the last step (after saturation).
    #[inline]
    pub fn stretch(&self) -> T {
        self.kin.stretch
    }

    /// The true field of the last step E = φC/(H0 λ3), V/m (docs/model.md §3), without building the
    /// whole output.
    #[inline]
    pub fn field_v_per_m(&self) -> T {
        self.charge.value()
            * self.inv_capacitance
            * self.derived.inv_h0
            * self.kin.inv_thickness_stretch
    }

    /// The plate charge Q of the last step, C (docs/model.md §4.4).
    #[inline]
    pub fn charge_c(&self) -> T {
        self.charge.value()
    }

    /// The membrane's capacitance C(λ) of the last step, F (docs/model.md §3.3).
    #[inline]
    pub fn capacitance_f(&self) -> T {
        T::ONE / self.inv_capacitance
    }

    /// The membrane's current thickness h = H0 λ3, m.
    #[inline]
    pub fn thickness_m(&self) -> T {
        self.params.geometry.thickness_m / self.kin.inv_thickness_stretch
    }

    /// The flags of the last step.
    #[inline]
    pub fn flags(&self) -> Flags {
        self.latest.flags
    }

    /// Time since the model started, s.
    #[inline]
    pub fn time_s(&self) -> T {
        self.time.value()
    }

    /// The parameters the model was built with.
    pub fn params(&self) -> &Params<T, N> {
        &self.params
    }

    /// Energies since the model started or since the last [`Generator::reset_window`], J.
    pub fn window(&self) -> Energies<T> {
        self.cycles.window()
    }

    /// Starts a new energy window.
    pub fn reset_window(&mut self) {
        self.cycles.mark_window();
    }

    /// Returns the window's energies and starts a new window.
    pub fn take_window(&mut self) -> Energies<T> {
        let e = self.window();
        self.reset_window();
        e
    }

    /// The cycle detector and the last completed cycle.
    pub fn cycles(&self) -> &CycleTracker<T> {
        &self.cycles
    }

    /// Stored mechanical (elastic + branch) energy V0·W_mech-part at the current state, J.
    pub fn stored_mechanical_energy_j(&self) -> T {
        let loading: Loading = self.params.loading;
        let mut w = equilibrium_energy(self.params.material.shear_modulus_pa, &self.kin);
        for (&bm, &l) in self.derived.beta_mu.iter().zip(self.viscous_stretch.iter()) {
            w += loading.branch_energy(bm, &self.kin, l);
        }
        self.derived.volume * w
    }

    /// Electrostatic energy of the membrane ½ Q²/C, J.
    pub fn electrostatic_energy_j(&self) -> T {
        let q = self.charge.value();
        T::from_f64(0.5) * q * q * self.inv_capacitance
    }

    /// Reference volume V0, m³ (divide energies by it, and by 1e3, for kJ/m³).
    pub fn volume_m3(&self) -> T {
        self.derived.volume
    }
}
