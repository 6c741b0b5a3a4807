//! Steps without the energy accounting, for a stretch of a run whose energies nobody reads: the
//! warm-up before a host's window of one cycle (200 periods before `deg cycle`'s 201st).
//!
//! # What an unaccounted step skips
//! Stage 4's energy part (docs/model.md §6): the trapezoidal increments of the six node powers,
//! of the viscous dissipation V0 Σ ½(F0 + F1)Δλv and of W_mech = m V0 ½(S0 + S1)Δλ, and the
//! cycle detector (its boundaries, summaries and energy window). It never raises
//! [`Flags::CYCLE_CLOSED`].
//!
//! # What it keeps
//! Everything a later step reads, computed by the same operations in the same order as an
//! accounted step, so that the state after it is bit-identical:
//! - the state proper: λ, λv and 1/λv, Q and its BDF2 history, φD, the battery's last step, the
//!   time t (s, compensated);
//! - the branch forces F = −∂W/∂λv (J/m³), which the next step's viscous update reads
//!   (k λv0² F0, [`crate::Loading::flow_per_force`]);
//! - the node powers (W), which the next accounted step's trapezoids start from;
//! - the failure tracks (1/E_B along the loading path, the stability ratio k_el/k_mech, the
//!   permittivity's atan) and every status flag on the step that raises it: a warm-up that
//!   crosses a limit still says so.
//!
//! # The cycle detector afterwards
//! After the stretch the detector restarts at the state reached ([`CycleTracker::restart`]):
//! the steps it did not see belong to no cycle and to no window. Once it has seen λ fall by the
//! hysteresis below a maximum and then rise by it above the following minimum (a periodic drive
//! of a larger swing does both within two periods of the restart), its open parts hold exactly
//! the steps since that minimum, as those of a detector that saw every step do: from then on
//! windows, cycles and their summaries are bit-identical to a fully accounted run's. Only the
//! count of completed cycles and the head (the restart up to that minimum) differ.
//!
//! [`CycleTracker::restart`]: crate::CycleTracker::restart

use super::accounting::powers_of;
use super::node::Node;
use super::stages::Accepted;
use super::Generator;
use crate::flags::Flags;
use crate::loading::Kinematics;
use crate::output::StepInput;
use crate::real::Real;

impl<T: Real, const N: usize> Generator<T, N> {
    /// Steps through `inputs` like [`Generator::run`], calling `sink(self, flags)` after each
    /// step, without the energy accounting (see the module docs of `generator::unaccounted`:
    /// the state, the failure tracks and the status flags are those of accounted steps;
    /// CYCLE_CLOSED is never raised). After the last step the cycle detector restarts there:
    /// the window is empty and the steps taken belong to no cycle. No input, no change.
    ///
    /// # Examples
    /// ```
    /// use deg_core::{Flags, Generator, InitialState, PaperDrive, Params};
    /// let mut drive = PaperDrive::<f64>::paper(1000);
    /// let params = Params::<f64, 1>::paper_ve();
    /// let mut warm = Generator::new(params, InitialState::relaxed(2.5)).unwrap();
    /// let mut full = warm.clone();
    /// let inputs: Vec<_> = (0..5_000).map(|_| drive.next_input()).collect();
    /// // Two periods unaccounted, then two accounted so that the restarted cycle detector sees
    /// // a fall and a rise of the stretch; from there a window reads as in a fully accounted run.
    /// warm.run_unaccounted(inputs[..2_000].iter().copied(), |_, _| {});
    /// full.run(inputs[..2_000].iter().copied(), |_, _| {});
    /// for model in [&mut warm, &mut full] {
    ///     model.run(inputs[2_000..4_000].iter().copied(), |_, _| {});
    ///     model.reset_window();
    ///     model.run(inputs[4_000..].iter().copied(), |_, _| {});
    /// }
    /// assert_eq!(warm.output_now(), full.output_now());
    /// assert_eq!(warm.window(), full.window());
    /// ```
    pub fn run_unaccounted<I, F>(&mut self, inputs: I, mut sink: F)
    where
        I: IntoIterator<Item = StepInput<T>>,
        F: FnMut(&Self, Flags),
    {
        let mut stepped = false;
        for input in inputs {
            let flags = match self.accept(input) {
                Some(accepted) => self.run_stages::<false, false>(&accepted),
                None => self.reject(),
            };
            sink(self, flags);
            stepped = true;
        }
        if stepped {
            self.cycles.restart(self.time.value(), self.kin.stretch);
        }
    }

    /// Stage 4 of an unaccounted step: what the next step reads of the energy part, the branch
    /// forces at the step's end (J/m³), the node powers (W) and the time (s).
    #[inline(always)]
    pub(super) fn carry(
        &mut self,
        a: &Accepted<T>,
        kin1: &Kinematics<T>,
        lv1: &[T; N],
        inv_lv1: &[T; N],
        node: &Node<T>,
    ) {
        self.viscous_force = self.forces(kin1, lv1, inv_lv1);
        self.powers = powers_of(node, a.battery, self.params.circuit.rs_ohm);
        self.time.add(a.h);
    }
}
