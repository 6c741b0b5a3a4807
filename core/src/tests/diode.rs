//! The diode's node equation converges within its iteration bound to its stated residual over
//! the whole operating envelope: battery 0…10 kV, Rext 1 MΩ…10 TΩ, dt 1 µs…10 ms, λ 1…10,
//! both diode laws, f32 and f64 (property test over whole models, and over the raw equation).
use crate::diode::{residual_tolerance, solve, MAX_ITERATIONS};
use crate::{DiodeLaw, Flags, Generator, InitialState, Loading, Params, Real, StepInput};
use proptest::prelude::*;

fn log_uniform(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
    (lo.ln()..hi.ln()).prop_map(f64::exp)
}

/// Builds the VE model with the drawn circuit, steps it through a stretch and battery change
/// drawn from the envelope, and checks every step's diode solve.
fn steps_converge<T: Real>(
    battery: f64,
    rext: f64,
    dt: f64,
    lambda0: f64,
    lambda1: f64,
    uniaxial: bool,
    no_reverse: bool,
) -> Result<(), TestCaseError> {
    let law = if no_reverse {
        DiodeLaw::NoReverse
    } else {
        DiodeLaw::Shockley
    };
    let loading = if uniaxial {
        Loading::Uniaxial
    } else {
        Loading::Equibiaxial
    };
    let params = Params::<T, 1>::paper_ve()
        .with_rext(T::from_f64(rext))
        .with_diode_law(law)
        .with_loading(loading);
    let mut g: Generator<T, 1> =
        Generator::new(params, InitialState::relaxed(T::from_f64(lambda0))).unwrap();
    let tol = residual_tolerance::<T>();
    for k in 1..=40u32 {
        // Battery switched on at once (the hardest start), stretch moving to lambda1 and back.
        let frac = (k as f64 / 20.0).min(2.0 - k as f64 / 20.0);
        let input = StepInput {
            stretch: T::from_f64(lambda0 + (lambda1 - lambda0) * frac),
            battery_v: T::from_f64(battery),
            dt_s: T::from_f64(dt),
        };
        let out = g.step(input);
        prop_assert!(
            !out.flags.contains(Flags::DIODE_NOT_CONVERGED),
            "step {k}: not converged, residual {:e} after {} iterations",
            out.diode_residual.to_f64(),
            out.diode_iterations
        );
        prop_assert!(out.diode_residual <= tol);
        prop_assert!(out.diode_iterations <= MAX_ITERATIONS);
        prop_assert!(out.phi_c_v.is_finite() && out.i_diode_a.is_finite());
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn models_converge_f64(
        battery in 0.0f64..10_000.0, rext in log_uniform(1e6, 1e13), dt in log_uniform(1e-6, 1e-2),
        l0 in 1.0f64..10.0, l1 in 1.0f64..10.0, uni: bool, nr: bool,
    ) {
        steps_converge::<f64>(battery, rext, dt, l0, l1, uni, nr)?;
    }

    #[test]
    fn models_converge_f32(
        battery in 0.0f64..10_000.0, rext in log_uniform(1e6, 1e13), dt in log_uniform(1e-6, 1e-2),
        l0 in 1.0f64..10.0, l1 in 1.0f64..10.0, uni: bool, nr: bool,
    ) {
        steps_converge::<f32>(battery, rext, dt, l0, l1, uni, nr)?;
    }

    /// The raw equation a·E(x) + b·x = c from any start: a = Is ∈ [1e-12, 1e-5] A,
    /// b ∈ [1e-16, 1] A, c ∈ ±1 A, guesses anywhere in ±1e3 (|φD| ≤ 25 V) or far out, within
    /// 12 iterations (three quarters of the bound).
    #[test]
    fn equation_converges_from_any_guess(
        a in log_uniform(1e-12, 1e-5), b in log_uniform(1e-16, 1.0), c_mag in log_uniform(1e-14, 1.0),
        positive: bool, near in -1e3f64..1e3, far in -1e7f64..1e7, use_far in 0u8..4,
    ) {
        let c = if positive { c_mag } else { -c_mag };
        let guess = if use_far == 0 { far } else { near };
        let s = solve(a, b, c, guess);
        prop_assert!(s.converged && s.iterations <= 12, "{s:?}");
        let s32 = solve(a as f32, b as f32, c as f32, guess as f32);
        prop_assert!(s32.converged && s32.iterations <= 12, "{s32:?}");
    }
}
