//! A proof, checked by the linker, that `Generator::step` and `Generator::run_unaccounted`
//! have no panic path: `#[no_panic]`
//! (the no-panic crate) turns any reachable panic (or unwind) in the wrapped function into a
//! link error. It needs whole-program optimisation so that calls into libm are known not to
//! unwind, hence its own profile and feature (CI runs it):
//!
//! `cargo test -p deg-core --profile nopanic --features no-panic-proof --test no_panic`
//!
//! Without the feature the same steps run as an ordinary test. The proof found, and led to
//! removing, the one panic path there was: heapless `HistoryBuf::write`'s bounds check.
use deg_core::{Flags, Generator, InitialState, Params, StepInput, StepOutput};

macro_rules! proven {
    ($name:ident, $t:ty, $n:literal) => {
        #[cfg_attr(feature = "no-panic-proof", no_panic::no_panic)]
        #[inline(never)]
        fn $name(g: &mut Generator<$t, $n>, input: StepInput<$t>) -> StepOutput<$t, $n> {
            *g.step(input)
        }
    };
}

/// The same proof for steps without the energy accounting, a batch of them at a time.
macro_rules! proven_unaccounted {
    ($name:ident, $t:ty, $n:literal) => {
        #[cfg_attr(feature = "no-panic-proof", no_panic::no_panic)]
        #[inline(never)]
        fn $name(g: &mut Generator<$t, $n>, inputs: &[StepInput<$t>; 4]) -> Flags {
            let mut seen = Flags::NONE;
            g.run_unaccounted(inputs.iter().copied(), |_, flags| seen |= flags);
            seen
        }
    };
}

proven_unaccounted!(unaccounted_f32_branch, f32, 1);
proven_unaccounted!(unaccounted_f64_hyp, f64, 0);
proven_unaccounted!(unaccounted_f64_branch, f64, 1);

proven!(step_f32_hyp, f32, 0);
proven!(step_f32_branch, f32, 1);
proven!(step_f64_hyp, f64, 0);
proven!(step_f64_branch, f64, 1);
proven!(step_f64_four, f64, 4);

#[test]
fn step_has_no_panic_path() {
    let mut a = Generator::new(Params::<f32, 0>::paper_hyp(), InitialState::relaxed(2.5)).unwrap();
    let mut b = Generator::new(Params::<f32, 1>::paper_ve(), InitialState::relaxed(2.5)).unwrap();
    let mut c = Generator::new(Params::<f64, 0>::paper_hyp(), InitialState::relaxed(2.5)).unwrap();
    let mut d = Generator::new(Params::<f64, 1>::paper_vc(), InitialState::relaxed(2.5)).unwrap();
    let four = deg_core::Material {
        shear_modulus_pa: 27_460.0,
        branches: [deg_core::Branch {
            beta: 0.4,
            gamma_dot_per_pa_s: 1e-6,
        }; 4],
    };
    let p4 = Params::paper_with(four, deg_core::Permittivity::paper_quasi_static());
    let mut e = Generator::new(p4, InitialState::relaxed(2.5)).unwrap();
    let i32 = StepInput {
        stretch: 2.6f32,
        battery_v: 100.0,
        dt_s: 1e-3,
    };
    let i64 = StepInput {
        stretch: 2.6f64,
        battery_v: 100.0,
        dt_s: 1e-3,
    };
    assert!(step_f32_hyp(&mut a, i32).phi_c_v.is_finite());
    assert!(step_f32_branch(&mut b, i32).phi_c_v.is_finite());
    assert!(step_f64_hyp(&mut c, i64).phi_c_v.is_finite());
    assert!(step_f64_branch(&mut d, i64).phi_c_v.is_finite());
    assert!(step_f64_four(&mut e, i64).phi_c_v.is_finite());
    let flags = unaccounted_f32_branch(&mut b, &[i32; 4]);
    assert!(!flags.contains(Flags::INPUT_INVALID) && b.output_now().phi_c_v.is_finite());
    let flags = unaccounted_f64_hyp(&mut c, &[i64; 4]);
    // One step before and four unaccounted, 1 ms each: the compensated time is 5 ms to within an
    // ulp (8.7e-19 s); the bound only asks that every step advanced it (one missing is 1e-3 off).
    assert!(!flags.contains(Flags::CYCLE_CLOSED) && (c.time_s() - 5e-3).abs() < 1e-15);
    let flags = unaccounted_f64_branch(&mut d, &[i64; 4]);
    assert!(!flags.contains(Flags::INPUT_INVALID) && d.output_now().phi_c_v.is_finite());
}
