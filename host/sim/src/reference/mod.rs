//! The high-accuracy reference: an adaptive implicit f64 solver (diffsol) of docs/model.md §4–6,
//! independent of the core's time stepping, diode table and Newton iteration (it shares only
//! the core's pure constitutive formulas: kinematics, stresses, viscous flow, permittivity).
//!
//! # Formulation
//! An index-1 ODE in y = [Q, λv_1 … λv_N] (rhs.rs): the node voltage is eliminated by solving
//! the KCL at N exactly for the diode voltage φD at every evaluation, with the exact
//! exponential and a Newton iteration bracketed by closed-form bounds (node.rs). The Jacobian
//! is analytic (and diagonal). The energy integrals of docs/model.md §6 are quadrature states
//! integrated by the solver with its own formula (quadrature.rs); W_mech takes its purely
//! mechanical terms as exact differentials of the stored energy. The drive's breakpoints (the
//! battery ramp's kink at T/2) and the ends of every energy window are stop points; after a
//! kink the multistep history restarts (driver.rs). The sample times are interpolated with the
//! solver's own dense output.
//!
//! Why not the DAE with the KCL as algebraic equation: the solver's Newton iteration would
//! then move φD freely, and an iterate far forward overflows eˣ (docs/model.md §9); eliminating it
//! with a solve that cannot leave its bracket keeps every evaluation finite, and the ODE has
//! only Q and λv as states.
//!
//! # Tolerances
//! The error test is diffsol's weighted RMS norm with `rtol` and an absolute tolerance of
//! `atol` × the state's natural scale: for Q the largest C(λ)|φo| of the drive over the run,
//! for λv one. The quadrature states are in the error test with a purely absolute tolerance,
//! `rtol` × the run's energy scale (see [`SolverOptions::quadrature_error_control`]).
//!
//! # Accuracy and cost (measured; the tests hold them)
//! The paper's 201 s run (f = 1 Hz, window [200, 201] s, equibiaxial) at rtol 1e-8 takes about
//! 52 000 BDF steps and 35–40 ms of CPU in release; at 1e-10 about 107 000 steps and
//! 65–80 ms. Against rtol 1e-12 the per-cycle E_in, E_out, ΔE, E_C, W_mech, D_v, D_Ri are
//! within 6e-7 at rtol 1e-8 and 2e-8 at 1e-10; D_D and D_Rs, ill-conditioned in the state
//! (see the tests), within 5e-6 and 3e-7. The circuit identity closes to 1e-12.

mod circuit;
mod constants;
mod driver;
mod margins;
mod mechanics;
mod node;
mod quadrature;
mod rhs;
#[cfg(test)]
mod tests;

use crate::error::HostError;
pub use crate::error::ReferenceError;
use crate::model::ModelSpec;
use crate::record::Sample;
use crate::signal::Excitation;
use deg_core::Energies;
use diffsol::{
    NalgebraContext, NalgebraLU, NalgebraMat, NalgebraVec, OdeBuilder, OdeEquationsImplicit,
    OdeSolverProblem,
};

use constants::Constants;
use rhs::Equations;

/// The integration method (all diffsol's, adaptive, implicit, L-stable or nearly so).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Method {
    /// Variable-order (1–5) BDF with a Newton iteration (the default).
    #[default]
    Bdf,
    /// ESDIRK of order 3 with an embedded order-2 error estimate (4 stages).
    Esdirk34,
    /// TR-BDF2, order 2.
    TrBdf2,
}

/// Tolerances and what to report.
#[derive(Clone, Debug, PartialEq)]
pub struct ReferenceConfig {
    /// Relative tolerance of the adaptive solver (default 1e-8).
    pub rtol: f64,
    /// Integrate from t = 0 to `t_end`, s.
    pub t_end: f64,
    /// Energy windows [start, end] in s (each inside [0, t_end]); the solver stops exactly at
    /// their ends.
    pub windows: Vec<(f64, f64)>,
    /// Times in [0, t_end] at which to report the state (ascending; any order is accepted and
    /// the samples come back in the order given).
    pub sample_times: Vec<f64>,
}

impl Default for ReferenceConfig {
    fn default() -> Self {
        ReferenceConfig {
            rtol: 1e-8,
            t_end: 0.0,
            windows: vec![],
            sample_times: vec![],
        }
    }
}

/// How the solver works, beyond [`ReferenceConfig`] (for [`simulate_with`]).
///
/// Build it with `..Default::default()`: fields may be added.
#[derive(Clone, Debug, PartialEq)]
pub struct SolverOptions {
    /// Absolute tolerance as a fraction of each state's natural scale (see the module doc);
    /// `None` uses `rtol`.
    pub atol: Option<f64>,
    /// The integration method (default BDF).
    pub method: Method,
    /// Most accepted steps before giving up (default 10 million).
    pub max_steps: usize,
    /// Put the quadrature states into the error test too, with an absolute tolerance of
    /// `rtol` × the run's energy scale (see `scales`) and no relative one (default `true`; `false`
    /// lets Q and λv alone choose the steps, which leaves W_mech's electrical part and E_in
    /// about 1e-6…1e-4 off at rtol 1e-8).
    pub quadrature_error_control: bool,
}

impl Default for SolverOptions {
    fn default() -> Self {
        SolverOptions {
            atol: None,
            method: Method::Bdf,
            max_steps: 10_000_000,
            quadrature_error_control: true,
        }
    }
}

/// The solver's work.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct SolverStatistics {
    /// Accepted steps.
    pub steps: usize,
    /// Steps rejected by the error test.
    pub error_test_failures: usize,
    /// Newton iterations of the implicit stages.
    pub newton_iterations: usize,
    /// Newton convergence failures.
    pub newton_failures: usize,
    /// Jacobian evaluations and LU factorisations.
    pub linear_solver_setups: usize,
}

/// Per-window quantities beyond [`Energies`], for balances and checks.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct WindowDetail {
    /// W_mech = m V0 ∫ S1 λ̇ dt integrated as it stands, J. The reported W_mech uses the
    /// exact differential of the stored energy for the mechanical terms (quadrature.rs);
    /// the two agree to the quadrature error of this one, ~1e-5 relative at rtol 1e-8.
    pub w_mech_direct: f64,
    /// Stored mechanical energy V0 W_s(λ, λv) at the window's start and end, J (eq. (19)).
    pub stored_mech_j: (f64, f64),
    /// Electrostatic energy ½Q²/C at the window's start and end, J.
    pub electrostatic_j: (f64, f64),
}

/// What the reference computed.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ReferenceResult {
    /// Energies of each window of the config, J, in the order given.
    pub windows: Vec<Energies<f64>>,
    /// The state at each sample time.
    pub samples: Vec<Sample>,
    /// Accepted solver steps.
    pub steps: usize,
    /// The solver's work in detail.
    pub statistics: SolverStatistics,
    /// Per-window extras, in the order of `windows`.
    pub details: Vec<WindowDetail>,
}

/// Integrates the model from the relaxed, uncharged state λv(0) = λ(0), Q(0) = 0, with the
/// default [`SolverOptions`].
pub fn simulate(
    spec: &ModelSpec,
    excitation: &dyn Excitation,
    config: &ReferenceConfig,
) -> Result<ReferenceResult, HostError> {
    simulate_with(spec, excitation, config, &SolverOptions::default())
}

/// [`simulate`] with the given solver options.
pub fn simulate_with(
    spec: &ModelSpec,
    excitation: &dyn Excitation,
    config: &ReferenceConfig,
    options: &SolverOptions,
) -> Result<ReferenceResult, HostError> {
    check_config(config, options)?;
    let eq = Equations {
        c: Constants::new(spec)?,
        excitation,
        limits: crate::failure::PathLimits::new(spec),
    };
    let kinks = excitation.breakpoints(config.t_end);
    let stops = driver::plan_stops(config.t_end, &kinks, &config.windows);
    if stops.is_empty() {
        // t_end = 0: nothing to integrate.
        return Ok(at_rest(&eq, config));
    }

    let (charge_scale, energy_scale) = scales(&eq, config.t_end, &kinks);
    let n = eq.c.nstates();
    let atol = state_atol(n, config, options, charge_scale);
    let builder = OdeBuilder::<NalgebraMat<f64>>::new()
        .t0(0.0)
        .h0(1e-6 * config.t_end.min(1.0))
        .rtol(config.rtol)
        .atol(atol)
        .rhs_implicit(
            |x: &[f64], _p: &[f64], t: f64, y: &mut [f64]| eq.rhs(x, t, y),
            |x: &[f64], _p: &[f64], t: f64, v: &[f64], y: &mut [f64]| eq.jac_mul(x, t, v, y),
        )
        .init(
            |_p: &[f64], t: f64, y: &mut [f64]| eq.initial_state(t, y),
            n,
        )
        .out_implicit(
            |x: &[f64], _p: &[f64], t: f64, y: &mut [f64]| eq.powers(x, t, y),
            |x: &[f64], _p: &[f64], t: f64, v: &[f64], y: &mut [f64]| eq.powers_jac_mul(x, t, v, y),
            quadrature::NOUT,
        )
        .integrate_out(true);
    let builder = if options.quadrature_error_control {
        builder
            .out_rtol(0.0)
            .out_atol(quadrature_atol(config.rtol * energy_scale))
    } else {
        builder.turn_off_output_error_control()
    };
    let mut problem = builder.build().map_err(solver_error)?;
    problem.ode_options.max_number_timesteps = options.max_steps;
    let run = integrate_by(&problem, options.method, &eq, &stops, config)?;
    Ok(ReferenceResult {
        windows: run.windows,
        samples: run.samples,
        steps: run.statistics.steps,
        statistics: run.statistics,
        details: run.details,
    })
}

/// Integrates `problem` with `method` through `stops`, collecting the energies of the
/// config's windows and its samples.
fn integrate_by<Eqn>(
    problem: &OdeSolverProblem<Eqn>,
    method: Method,
    eq: &Equations<'_>,
    stops: &[driver::Stop],
    config: &ReferenceConfig,
) -> Result<driver::Run, HostError>
where
    Eqn: OdeEquationsImplicit<
        T = f64,
        V = NalgebraVec<f64>,
        M = NalgebraMat<f64>,
        C = NalgebraContext,
    >,
{
    type Ls = NalgebraLU<f64>;
    match method {
        Method::Bdf => {
            let solver = problem.bdf::<Ls>().map_err(solver_error)?;
            driver::integrate(solver, eq, stops, &config.windows, &config.sample_times)
        }
        Method::Esdirk34 => {
            let solver = problem.esdirk34::<Ls>().map_err(solver_error)?;
            driver::integrate(solver, eq, stops, &config.windows, &config.sample_times)
        }
        Method::TrBdf2 => {
            let solver = problem.tr_bdf2::<Ls>().map_err(solver_error)?;
            driver::integrate(solver, eq, stops, &config.windows, &config.sample_times)
        }
    }
}

/// The result of a run of length 0: the initial state at every sample time, no energies.
fn at_rest(eq: &Equations<'_>, config: &ReferenceConfig) -> ReferenceResult {
    let mut y0 = vec![0.0; eq.c.nstates()];
    eq.initial_state(0.0, &mut y0);
    ReferenceResult {
        windows: vec![Energies::default(); config.windows.len()],
        samples: config
            .sample_times
            .iter()
            .map(|&t| driver::sample(eq, t, &y0))
            .collect(),
        steps: 0,
        statistics: SolverStatistics::default(),
        details: vec![WindowDetail::default(); config.windows.len()],
    }
}

/// The states' absolute tolerances: `options.atol` (by default the rtol) for each λv, and for
/// Q that times the run's charge scale (C).
fn state_atol(
    n: usize,
    config: &ReferenceConfig,
    options: &SolverOptions,
    charge_scale: f64,
) -> Vec<f64> {
    let atol_factor = options.atol.unwrap_or(config.rtol);
    let mut atol = vec![atol_factor; n];
    atol[constants::CHARGE] = atol_factor * charge_scale;
    atol
}

/// The quadrature states' absolute tolerances, J: a purely absolute test, since the states
/// accumulate over the whole run and a relative one would loosen as they grow (after 200
/// cycles, 200-fold). The direct W_mech swings by joules: it is kept out of the test (a huge
/// atol).
fn quadrature_atol(energy_atol_j: f64) -> [f64; quadrature::NOUT] {
    let mut out_atol = [energy_atol_j; quadrature::NOUT];
    out_atol[quadrature::W_MECH_DIRECT] = f64::MAX / 4.0;
    out_atol
}

fn solver_error(e: diffsol::DiffsolError) -> HostError {
    ReferenceError::Setup(e).into()
}

/// Rejects tolerances, times and windows that make no sense.
fn check_config(config: &ReferenceConfig, options: &SolverOptions) -> Result<(), HostError> {
    let bad = |m: String| Err(HostError::from(ReferenceError::Invalid(m)));
    if !(config.rtol > 0.0 && config.rtol < 0.1) {
        return bad(format!("rtol = {} must be in (0, 0.1)", config.rtol));
    }
    if let Some(a) = options.atol {
        if !(a > 0.0 && a.is_finite()) {
            return bad(format!("atol = {a} must be positive"));
        }
    }
    if !(config.t_end >= 0.0 && config.t_end.is_finite()) {
        return bad(format!("t_end = {} must be >= 0 and finite", config.t_end));
    }
    for &(a, b) in &config.windows {
        if !(0.0 <= a && a < b && b <= config.t_end) {
            return bad(format!(
                "window [{a}, {b}] must satisfy 0 <= start < end <= t_end = {}",
                config.t_end
            ));
        }
    }
    for &t in &config.sample_times {
        if !(0.0..=config.t_end).contains(&t) {
            return bad(format!(
                "sample time {t} outside [0, t_end = {}]",
                config.t_end
            ));
        }
    }
    Ok(())
}

/// The natural scales of the run, from the drive sampled on a fine grid and at its
/// breakpoints: the charge scale max C(λ)|φo| (C, at least that of 1 V) and the energy scale
/// max φo² · (max C − min C) (J), the energy a charge pump of this swing moves per cycle, which
/// is within a few times E_in for the paper's cases (e.g. 3.3 E_in equibiaxial, 2.2 E_in for
/// the uniaxial equal-capacitance case). Without a capacitance swing or a battery the energy
/// scale falls back to max C φo², then to V0 μ.
fn scales(eq: &Equations<'_>, t_end: f64, kinks: &[f64]) -> (f64, f64) {
    const POINTS: usize = 4096;
    let (mut charge, mut v_max, mut c_max, mut c_min) = (0.0_f64, 0.0_f64, 0.0_f64, f64::MAX);
    let mut stored = 0.0_f64;
    let times = (0..=POINTS)
        .map(|i| t_end * i as f64 / POINTS as f64)
        .chain(kinks.iter().copied());
    for t in times {
        let cap = eq.c.capacitance(eq.excitation.stretch(t));
        let v = eq.excitation.battery_v(t).abs();
        charge = charge.max(cap * v);
        stored = stored.max(cap * v * v);
        v_max = v_max.max(v);
        c_max = c_max.max(cap);
        c_min = c_min.min(cap);
    }
    let pump = v_max * v_max * (c_max - c_min);
    let mech = eq.c.volume * eq.c.mu;
    let energy = if pump > 1e-6 * stored {
        pump
    } else if stored > 1e-12 * mech {
        stored
    } else {
        mech
    };
    (charge.max(c_max), energy)
}
