//! The fixed-timestep stepper: one call per control period.
//!
//! # Scheme (second order, fixed work per step)
//! With the step's end stretch λ1 known:
//! 1. **Viscous stretches**, one linearly implicit trapezoidal step per branch:
//!    λv1 = λv0 + h (f(λ0, λv0) + f(λ1, λv0)) / (2 − h ∂f/∂λv(λ1, λv0)),
//!    f the evolution law of [`Loading::viscous_rate`]. ∂f/∂λv < 0, so the denominator is ≥ 2.
//! 2. **Charge**, BDF2 (L-stable: Rs·C can be far below the step, e.g. 0.1 ms uniaxial) on
//!    dQ/dt = (v_N − Q/C)/Rs − Q/(C Ri) (docs/model.md §4), with C = C(λ1) exact. Its implicit
//!    update is linear in the node voltage: Q1 = α + β v_N. The first step, any step more
//!    than twice the previous one, a step at a kink or jump of the battery voltage, and the step
//!    after a jump in Q (|ΔQ| > |Q|/2) use backward Euler instead, so that the history never
//!    extrapolates across a discontinuity (the paper's ramp has two kinks: at 0 and at T/2).
//! 3. **Node**: KCL i_D = i_Rs + v_N/Rext with v_N = φo − φD becomes
//!    Is(e^x − 1) + G n vT x − K = 0, x = φD/(n vT), G = (1 − β/C)/Rs + 1/Rext,
//!    K = P/Rs + φo/Rext, P = φo(1 − β/C) − α/C; solved by [`crate::diode::solve`].
//!    The reported i_D is i_Rs + i_load, which satisfies the KCL exactly.
//! 4. **Energies**, trapezoidal in time on the node values of each power, so that the discrete
//!    circuit balance ΔE = E_C − D_D − D_Rs − D_Ri holds to rounding; W_mech = m V0 ½(S0 + S1)Δλ,
//!    D_v = V0 Σ ½(F0 + F1)Δλv with F = −∂W/∂λv. The node sums p0 + p1 are accumulated per
//!    block of steps and scaled by ½h once per block ([`crate::energy::EnergyScales`]).
//!
//! Each stage is one method of the `stages` module; [`Generator::advance`] runs them in order.
//!
//! # Cost
//! What a step does beyond the arithmetic of the scheme is kept off its path: the input range
//! test is one comparison chain (saturation and invalid inputs out of line), 1/λv is carried
//! from one step to the next, the diode's warm start is computed only when its Newton iteration
//! runs, the cycle detector's boundaries are out of line, and the full [`StepOutput`] is built
//! only when asked for ([`Generator::step`], [`Generator::output_now`]); [`Generator::advance`]
//! and [`Generator::run`] leave it unbuilt.
//!
//! Divisions are taken off the step where an identity gives the same quantity from what is
//! known (equal in exact arithmetic, so results move by rounding only): 1/C = H0/(ε0 L0²) ·
//! (1/ε_r) · 1/shape with 1/ε_r the denominator of eq. (32) over its numerator and
//! 1/shape = λ⁻⁴ (λ⁻¹ uniaxial); the electric stress −Q φC/(V0 λ) needs no ε_r; the flow rate
//! at the step's start is k λv0² F0 from the branch force the last step stored
//! ([`Loading::flow_per_force`]); the diode's bound c/b is c·(1/b) with 1/b from the stretch
//! alone, off the charge's loop-carried path; its Newton iteration divides once per iteration.
//! A VE step divides five times (1/λ, the viscous update and 1/λv1, 1/D, 1/b), against seven.

mod accounting;
mod derived;
mod failure;
mod load;
mod node;
mod open_cycle;
mod permittivity_track;
mod readout;
mod stages;
mod unaccounted;

use crate::compensated::Compensated;
use crate::cycle::{CycleHistory, CycleTracker};
use crate::error::ParamError;
use crate::flags::Flags;
use crate::loading::Kinematics;
use crate::output::{StepInput, StepOutput};
use crate::params::Params;
use crate::real::Real;
use crate::registry::ParamField;
use derived::Derived;

/// The state a model starts from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InitialState<T, const N: usize> {
    /// Stretch λ at t = 0.
    pub stretch: T,
    /// Viscous stretch λv of each branch at t = 0 (> 0).
    pub viscous_stretch: [T; N],
    /// Charge on the membrane, C.
    pub charge_c: T,
    /// Battery voltage at t = 0, V.
    pub battery_v: T,
}

impl<T: Real, const N: usize> InitialState<T, N> {
    /// Fully relaxed at `stretch` (λv = λ, docs/model.md §5), uncharged, battery at 0 V:
    /// the paper's initial condition with `stretch` = λmin.
    pub fn relaxed(stretch: T) -> Self {
        InitialState {
            stretch,
            viscous_stretch: [stretch; N],
            charge_c: T::ZERO,
            battery_v: T::ZERO,
        }
    }
}

/// Powers at a time node, W (p_c is the power absorbed by the membrane, φC dQ/dt).
#[derive(Clone, Copy, Debug, Default)]
struct Powers<T> {
    p_in: T,
    p_out: T,
    p_diode: T,
    p_rs: T,
    p_ri: T,
    p_c: T,
}

/// What the last step left that its [`StepOutput`] is built from, beside the state proper
/// (the rest of the output follows from these by the same operations the step did).
#[derive(Clone, Copy, Debug, Default)]
struct Latest<T> {
    battery_v: T,
    phi_d_v: T,
    /// 1/C at the step's end, 1/F.
    inv_capacitance: T,
    i_diode_a: T,
    stress_1_pa: T,
    stress_2_pa: T,
    flags: Flags,
    diode_iterations: u8,
    diode_residual: T,
}

/// A DEG in its circuit, advanced one fixed step per [`Generator::step`] call.
///
/// `T` is `f32` or `f64`, `N` the number of Maxwell branches (0 = HYP). No heap, no panics,
/// bounded work per step. The model keeps the last completed cycle ([`Generator::cycles`]);
/// a [`CycleHistory`] beside it keeps more.
#[derive(Clone, Debug)]
#[repr(C)]
pub struct Generator<T, const N: usize> {
    params: Params<T, N>,
    derived: Derived<T, N>,
    time: Compensated<T>,
    kin: Kinematics<T>,
    /// λv per branch, accumulated with compensation: at small dt its increments are far
    /// below one ulp of λv in f32.
    viscous_sum: [Compensated<T>; N],
    viscous_stretch: [T; N],
    /// 1/λv per branch, carried to the next step (its flow rule needs it at the old λv).
    inv_viscous_stretch: [T; N],
    viscous_force: [T; N],
    /// Q, accumulated with compensation for the same reason.
    charge: Compensated<T>,
    /// Q0 − Q−1, the previous step's charge increment (BDF2 history).
    charge_step_prev: T,
    /// φo1 − φo0 of the last step, V (to detect battery kinks).
    battery_step_prev: T,
    /// φD one step back, V (for the diode's warm start).
    phi_d_prev: T,
    /// (h, h_prev, w, b·h) of the last BDF2 coefficients: recomputed only when dt changes.
    bdf2_cache: (T, T, T, T),
    dt_prev: T,
    powers: Powers<T>,
    latest: Latest<T>,
    /// The output [`Generator::step`] returns a reference to.
    output: StepOutput<T, N>,
    /// E_B along the loading path, λ_R, the leakage law (docs/model.md §13).
    limits: failure::Limits<T>,
    /// The last step's leakage, i_Ri = G φC + i0 (constant when ohmic).
    leak: failure::Leak<T>,
    /// 1/E_B at the current stretch, 1/(V/m), updated incrementally (see `failure`).
    inv_strength: T,
    /// Steps since 1/E_B was last evaluated exactly.
    strength_age: u16,
    /// ln λ of the step that began the exact evaluation of 1/E_B (see `failure`).
    strength_log: T,
    /// k_el/k_mech at the current state (the stability margin is 1 − this).
    instability: T,
    /// atan of the electrostrictive permittivity's argument at the current state.
    permittivity_atan: permittivity_track::AtanTrack<T>,
    /// Last (`repr(C)`): its per-step fields lead it, its summaries and window sums, read at
    /// boundaries only, end the model beyond the Cortex-M4F's ±1 KiB load offset.
    cycles: CycleTracker<T>,
}

impl<T: Real, const N: usize> Generator<T, N> {
    /// Builds a model; every parameter and the initial state are checked, and the error names
    /// the first invalid field. The node equation is solved at t = 0 for consistent values.
    ///
    /// # Examples
    /// ```
    /// use deg_core::{Generator, InitialState, Params};
    /// let g = Generator::new(Params::<f64, 1>::paper_ve(), InitialState::relaxed(2.5)).unwrap();
    /// assert_eq!(g.output_now().stretch, 2.5);
    /// ```
    ///
    /// # Errors
    /// A [`ParamError`] naming the first field outside its range (the ranges of
    /// [`crate::registry`]), or the part of the initial state that is not acceptable (a stretch
    /// outside `[stretch_min, stretch_max]`, a viscous stretch ≤ 0, a non-finite charge, a
    /// battery voltage beyond `battery_max_v`).
    ///
    /// ```
    /// use deg_core::{Generator, InitialState, ParamField, Params};
    ///
    /// let bad = Params::<f64, 1>::paper_vc().with_rext(-1.0);
    /// let e = Generator::new(bad, InitialState::relaxed(2.5)).unwrap_err();
    /// assert_eq!(e.field, ParamField::CircuitRext);
    /// assert_eq!(e.name(), "circuit.rext_ohm");
    /// ```
    pub fn new(params: Params<T, N>, initial: InitialState<T, N>) -> Result<Self, ParamError> {
        params.validate()?;
        check_initial(&params, &initial)?;
        let derived = Derived::of(&params);
        let kin = params.loading.kinematics(initial.stretch);
        let volume = derived.volume;
        let limits = failure::Limits::of(&params);
        let mut model = Generator {
            params,
            derived,
            time: Compensated::new(),
            kin,
            viscous_sum: initial.viscous_stretch.map(Compensated::from_value),
            viscous_stretch: initial.viscous_stretch,
            inv_viscous_stretch: initial.viscous_stretch.map(|lv| T::ONE / lv),
            viscous_force: [T::ZERO; N],
            charge: Compensated::from_value(initial.charge_c),
            charge_step_prev: T::ZERO,
            bdf2_cache: (T::ZERO, T::ZERO, T::ZERO, T::ZERO),
            phi_d_prev: T::ZERO,
            battery_step_prev: T::ZERO,
            dt_prev: T::ZERO,
            powers: Powers::default(),
            latest: Latest::default(),
            output: StepOutput::zero(),
            cycles: CycleTracker::new(
                params.options.cycle_hysteresis,
                initial.stretch,
                volume,
                params.loading.loaded_directions(),
            )
            .with_rupture_stretch(params.options.rupture_stretch),
            limits,
            leak: failure::Leak::ohmic(&params),
            inv_strength: T::ZERO,
            strength_age: 0,
            strength_log: T::ZERO,
            instability: T::ZERO,
            permittivity_atan: permittivity_track::AtanTrack::default(),
        };
        model.refresh_strength(initial.stretch);
        model.start(&initial);
        model.output = model.output_now();
        Ok(model)
    }

    /// Advances one step to the input's end values and returns the state there.
    ///
    /// Inputs outside the limits of [`crate::Options`] are clamped and flagged
    /// [`Flags::INPUT_SATURATED`]; a NaN or infinite stretch or battery voltage holds the previous
    /// value and is flagged [`Flags::INPUT_INVALID`]; a dt that is ≤ 0 or not finite leaves the
    /// state untouched and returns the previous output with [`Flags::INPUT_INVALID`].
    ///
    /// The output is returned by reference (it is also [`Generator::output_now`] until the next
    /// call): copying it out costs ~100 instructions on a Cortex-M4F. Where only a few values or
    /// the flags are needed, [`Generator::advance`] skips building it.
    ///
    /// # Examples
    /// ```
    /// use deg_core::{Flags, Generator, InitialState, Params, StepInput};
    /// let mut g = Generator::new(Params::<f32, 1>::paper_ve(), InitialState::relaxed(2.5)).unwrap();
    /// let out = g.step(StepInput { stretch: 2.6, battery_v: 10.0, dt_s: 1e-3 });
    /// assert!(out.charge_c > 0.0 && !out.flags.contains(Flags::INPUT_INVALID));
    /// ```
    #[inline]
    pub fn step(&mut self, input: StepInput<T>) -> &StepOutput<T, N> {
        self.advance(input);
        self.output = self.output_now();
        &self.output
    }

    /// Advances one step like [`Generator::step`] without building its [`StepOutput`]: returns
    /// the step's flags; [`Generator::output_now`] builds the output when it is wanted.
    #[inline]
    pub fn advance(&mut self, input: StepInput<T>) -> Flags {
        let Some(accepted) = self.accept(input) else {
            return self.reject();
        };
        self.run_stages::<true>(&accepted)
    }

    /// Steps through `inputs`, calling `sink(self, flags)` after each step (read what is wanted
    /// there: [`Generator::output_now`], [`Generator::cycles`], …). The batch form of
    /// [`Generator::advance`] for hosts and look-ahead.
    ///
    /// # Examples
    /// ```
    /// use deg_core::{Flags, Generator, InitialState, PaperDrive, Params};
    /// let mut drive = PaperDrive::<f64>::paper(1000);
    /// let mut g = Generator::new(Params::<f64, 1>::paper_ve(), InitialState::relaxed(2.5)).unwrap();
    /// let mut closed = 0;
    /// g.run((0..2_500).map(|_| drive.next_input()), |_, flags| {
    ///     closed += flags.contains(Flags::CYCLE_CLOSED) as u32;
    /// });
    /// assert_eq!(closed, 2); // the minima at 1 s and 2 s; the one at 0 s opens the first cycle
    /// ```
    #[inline]
    pub fn run<I, F>(&mut self, inputs: I, mut sink: F)
    where
        I: IntoIterator<Item = StepInput<T>>,
        F: FnMut(&Self, Flags),
    {
        for input in inputs {
            let flags = self.advance(input);
            sink(self, flags);
        }
    }

    /// Steps through `inputs` like [`Generator::run`], building each step's output for `sink`.
    #[inline]
    pub fn run_outputs<I, F>(&mut self, inputs: I, mut sink: F)
    where
        I: IntoIterator<Item = StepInput<T>>,
        F: FnMut(&StepOutput<T, N>),
    {
        for input in inputs {
            sink(self.step(input));
        }
    }

    /// Steps through `inputs` like [`Generator::run`] and records every closed cycle in `history`.
    #[inline]
    pub fn run_with_history<I, const K: usize>(
        &mut self,
        inputs: I,
        history: &mut CycleHistory<T, K>,
    ) where
        I: IntoIterator<Item = StepInput<T>>,
    {
        self.run(inputs, |g, flags| history.record(flags, g.cycles()));
    }
}

/// The initial state's checks, naming the field.
fn check_initial<T: Real, const N: usize>(
    params: &Params<T, N>,
    initial: &InitialState<T, N>,
) -> Result<(), ParamError> {
    let o = &params.options;
    crate::error::within(
        ParamField::InitialStretch,
        initial.stretch,
        o.stretch_min.to_f64(),
        o.stretch_max.to_f64(),
        "within [options.stretch_min, options.stretch_max]",
    )?;
    for lv in initial.viscous_stretch {
        crate::error::positive(ParamField::InitialViscousStretch, lv)?;
    }
    if !initial.charge_c.is_finite() {
        return Err(ParamError::new(
            ParamField::InitialCharge,
            None,
            initial.charge_c,
            "finite",
        ));
    }
    crate::error::within(
        ParamField::InitialBattery,
        initial.battery_v,
        -o.battery_max_v.to_f64(),
        o.battery_max_v.to_f64(),
        "within +-options.battery_max_v",
    )?;
    Ok(())
}
