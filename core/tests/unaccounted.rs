//! `Generator::run_unaccounted` leaves what is read afterwards bit-identical to a fully
//! accounted run: every output, the status flags on every step, and the windows and cycles once
//! the restarted cycle detector has seen a fall and a rise (two periods), in f32 and f64, for
//! HYP, VC and VE, equibiaxial and uniaxial. Compared through `Debug`, which prints the shortest
//! form that reads back to the same bits (so 0.0 and −0.0 differ, as they should here).
use deg_core::{Flags, Generator, InitialState, Loading, Params, Real, StepInput};

/// Steps per period of the drive λ = 3 − 0.5 cos 2πt (1 Hz), the battery ramped over T/2.
const PERIOD: usize = 400;
/// Periods run in all.
const PERIODS: usize = 9;

/// The inputs of the drive with final battery voltage `battery_v`, step 1 to the run's end;
/// `saturate` puts one stretch above the limits into the warm-up.
fn inputs<T: Real>(battery_v: f64, saturate: bool) -> Vec<StepInput<T>> {
    let dt = 1.0 / PERIOD as f64;
    (1..=PERIOD * PERIODS)
        .map(|k| {
            let t = k as f64 * dt;
            let phase = 2.0 * core::f64::consts::PI * (k % PERIOD) as f64 / PERIOD as f64;
            let stretch = if saturate && k == 777 {
                1e3
            } else {
                3.0 - 0.5 * libm::cos(phase)
            };
            StepInput {
                stretch: T::from_f64(stretch),
                battery_v: T::from_f64(battery_v * (2.0 * t).min(1.0)),
                dt_s: T::from_f64(dt),
            }
        })
        .collect()
}

/// What a run shows after each step: its output and its flags, printed.
type Trace = Vec<(String, Flags)>;

/// Runs `inputs` on `g`, steps `pre + 1` … `warm` unaccounted when `unaccounted`; marks a
/// window at each of `marks` (steps) and returns the trace, the windows read at each mark and at
/// the end, and the last cycle's summary after each closure past the warm-up.
fn run<T: Real, const N: usize>(
    mut g: Generator<T, N>,
    inputs: &[StepInput<T>],
    (pre, warm, unaccounted): (usize, usize, bool),
    marks: &[usize],
) -> (Trace, Vec<String>, Vec<String>) {
    let mut trace = Vec::new();
    // The output's flags are the step's, compared apart.
    let record = |trace: &mut Trace, g: &Generator<T, N>, flags: Flags| {
        let mut out = g.output_now();
        assert_eq!(out.flags, flags);
        out.flags = Flags::NONE;
        trace.push((format!("{out:?}"), flags));
    };
    g.run(inputs[..pre].iter().copied(), |g, f| {
        record(&mut trace, g, f)
    });
    if unaccounted {
        g.run_unaccounted(inputs[pre..warm].iter().copied(), |g, f| {
            record(&mut trace, g, f)
        });
        let head_start = g.time_s();
        g.run(inputs[warm..warm + PERIOD].iter().copied(), |g, f| {
            record(&mut trace, g, f)
        });
        // The restarted detector's head runs from the restart to the first minimum after it;
        // there is none when it restarts on the rise (the restart counts as that minimum).
        match g.head_cycle() {
            Some(head) => {
                assert_eq!(head.start_s, head_start);
                assert!(head.duration_s > T::ZERO && head.duration_s <= T::ONE);
            }
            None => assert!(
                warm % PERIOD < PERIOD / 2,
                "no head after a restart at {warm}"
            ),
        }
    } else {
        g.run(inputs[pre..warm + PERIOD].iter().copied(), |g, f| {
            record(&mut trace, g, f)
        });
    }
    let (mut windows, mut cycles) = (Vec::new(), Vec::new());
    for (k, input) in inputs.iter().enumerate().skip(warm + PERIOD) {
        let flags = g.advance(*input);
        record(&mut trace, &g, flags);
        if flags.contains(Flags::CYCLE_CLOSED) {
            cycles.push(format!("{:?}", g.cycles().last()));
        }
        if marks.contains(&(k + 1)) {
            windows.push(format!("{:?}", g.take_window()));
        }
    }
    windows.push(format!("{:?}", g.window()));
    (trace, windows, cycles)
}

/// The two runs compared, warm-ups ending mid-rise, at a minimum and mid-fall.
fn check<T: Real, const N: usize>(params: Params<T, N>, battery_v: f64, label: &str) -> Flags {
    let saturate = battery_v > 2000.0;
    let inputs = inputs::<T>(battery_v, saturate);
    let model = Generator::new(params, InitialState::relaxed(T::from_f64(2.5))).unwrap();
    let mut seen = Flags::NONE;
    // Warm-ups from the start ending mid-rise and at a minimum, and one after accounted steps
    // ending mid-fall.
    for (pre, warm) in [
        (0, 3 * PERIOD + 97),
        (0, 4 * PERIOD),
        (2 * PERIOD + 50, 4 * PERIOD + 300),
    ] {
        let sync = warm + 2 * PERIOD;
        let marks = [sync, sync + PERIOD, sync + PERIOD + 133];
        let full = run(model.clone(), &inputs, (pre, warm, false), &marks);
        let part = run(model.clone(), &inputs, (pre, warm, true), &marks);
        for (k, ((a, fa), (b, fb))) in full.0.iter().zip(part.0.iter()).enumerate() {
            assert_eq!(a, b, "{label}, warm-up {warm}: output of step {}", k + 1);
            // The restarted detector's first boundary opens its head, not a cycle.
            let mask = if k < sync {
                !Flags::CYCLE_CLOSED
            } else {
                Flags::from_bits(!0)
            };
            assert_eq!(
                *fa & mask,
                *fb & mask,
                "{label}, warm-up {warm}: flags of step {}",
                k + 1
            );
            assert!(k < pre || k >= warm || !fb.contains(Flags::CYCLE_CLOSED));
            seen |= *fb;
        }
        // The first window read runs from the start, or from the restart: a mark only.
        assert_eq!(full.1[1..], part.1[1..], "{label}, warm-up {warm}: windows");
        // The cycles closed since one period after the warm-up: the same.
        assert_eq!(full.2, part.2, "{label}, warm-up {warm}: cycles");
        assert!(
            part.2.len() >= 3,
            "{label}: {} cycles compared",
            part.2.len()
        );
        assert!(!part.1[1].contains("e_in: 0.0,"), "{label}: {}", part.1[1]);
    }
    seen
}

fn every_model<T: Real>(loading: Loading, battery_v: f64) -> Flags {
    let name = |m: &str| {
        format!(
            "{m} {loading:?} {battery_v} V {}",
            core::any::type_name::<T>()
        )
    };
    check(
        Params::<T, 0>::paper_hyp().with_loading(loading),
        battery_v,
        &name("HYP"),
    ) | check(
        Params::<T, 1>::paper_vc().with_loading(loading),
        battery_v,
        &name("VC"),
    ) | check(
        Params::<T, 1>::paper_ve().with_loading(loading),
        battery_v,
        &name("VE"),
    )
}

#[test]
fn a_window_after_an_unaccounted_warm_up_is_the_fully_accounted_runs() {
    for loading in [Loading::Equibiaxial, Loading::Uniaxial] {
        for battery_v in [1000.0, 6000.0] {
            let seen =
                every_model::<f64>(loading, battery_v) | every_model::<f32>(loading, battery_v);
            assert!(
                seen.contains(Flags::CONDUCTING),
                "{loading:?} {battery_v} V: {seen}"
            );
            if battery_v > 2000.0 {
                // The warm-ups' limits are reported on the same steps as the accounted run's.
                assert!(seen.contains(Flags::INPUT_SATURATED), "{loading:?}: {seen}");
                assert!(!(seen & Flags::FAILURES).is_empty(), "{loading:?}: {seen}");
            }
        }
    }
}
