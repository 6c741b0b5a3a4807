//! The 201 s paper run (λo = 3, Λ = 0.5, f = 1 Hz, 1 kHz) for callgrind, through the host's
//! engine interface or through the core's own batch loop on the same inputs, so that the two
//! counts per step can be compared exactly:
//!
//! ```text
//! cargo build --release -p deg-sim --example profile_host_run
//! valgrind --tool=callgrind --toggle-collect='*profile_host_run::stepping*' \
//!     target/release/examples/profile_host_run [ve|hyp] [f32] [host|core] [unaccounted]
//! ```
//!
//! `host`: `deg_sim::simulation::run` with the window [200, 201] s sampled at every step, as
//! `deg cycle` asks for it (the excitation, its table, the tally, the samples and the run's
//! checks included). `core`: `Generator::run` over the same inputs (evaluated before, outside
//! the collected function) with the window reset at 200 s, the flags read and nothing else;
//! with `unaccounted`, its warm-up through `Generator::run_unaccounted` up to 198 s, as the
//! host's run does it for a request without cycles.
//! The collected function's instructions divided by 201 000 are the instructions per step.
use deg_core::{Flags, Generator, InitialState, Real, StepInput};
use deg_sim::engine::{Engine, Precision};
use deg_sim::model::{ModelSpec, PaperModel};
use deg_sim::progress::Progress;
use deg_sim::signal::{CosineExcitation, Excitation};
use deg_sim::simulation::{run, Grid, Request, StepRange};
use std::hint::black_box;

const STEPS: u64 = 201_000;
const WINDOW: u64 = 200_000;
const DT: f64 = 1e-3;

/// ΔE of the window through the host's engine interface, J.
#[inline(never)]
fn stepping_host(spec: &ModelSpec, drive: &CosineExcitation, precision: Precision) -> f64 {
    let request = Request {
        spec,
        excitation: drive,
        dt_s: DT,
        steps: STEPS,
        windows: vec![StepRange {
            start: WINDOW,
            end: STEPS,
        }],
        grids: vec![Grid {
            start: WINDOW,
            end: STEPS,
            every: 1,
        }],
        cycles: false,
    };
    let out = run(&request, Engine::Core, precision, 1e-8, &Progress::hidden()).expect("run");
    out.windows[0].delta_e()
}

/// The run's inputs as the host feeds them: steps 1 … `STEPS` at t = k·dt, the periodic part
/// read from the first period past the ramp.
fn inputs<T: Real>(drive: &CosineExcitation) -> Vec<StepInput<T>> {
    let period = drive.step_period(DT).expect("a whole period");
    (1..=STEPS)
        .map(|k| {
            let j = if k < period.from {
                k
            } else {
                period.from + (k - period.from) % period.steps
            };
            let t = j as f64 * DT;
            StepInput {
                stretch: T::from_f64(drive.stretch(t)),
                battery_v: T::from_f64(drive.battery_v(t)),
                dt_s: T::from_f64(DT),
            }
        })
        .collect()
}

/// ΔE of the window through the core's batch loop alone, J.
#[inline(never)]
fn stepping_core<T: Real, const N: usize>(
    g: &mut Generator<T, N>,
    inputs: &[StepInput<T>],
    unaccounted: bool,
) -> f64 {
    let (warm_up, window) = inputs.split_at(WINDOW as usize);
    let mut seen = Flags::NONE;
    // Two periods accounted before the window, as the host does (deg_sim's `warm_up`).
    let (warm_up, lead) = warm_up.split_at(if unaccounted {
        warm_up.len() - 2_000
    } else {
        0
    });
    g.run_unaccounted(warm_up.iter().copied(), |_, f| seen |= f);
    g.run(lead.iter().copied(), |_, f| seen |= f);
    g.reset_window();
    g.run(window.iter().copied(), |_, f| seen |= f);
    black_box(seen);
    g.window().delta_e().to_f64()
}

fn core_run<T: Real, const N: usize>(
    spec: &ModelSpec,
    drive: &CosineExcitation,
    unaccounted: bool,
) -> f64 {
    let inputs = inputs::<T>(drive);
    let initial = drive.stretch(0.0);
    let params = spec.to_params::<T, N>().expect("branch count");
    let mut g = Generator::new(params, InitialState::relaxed(T::from_f64(initial))).expect("model");
    stepping_core(&mut g, &inputs, unaccounted)
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let has = |a: &str| args.iter().any(|x| x == a);
    let model = if has("hyp") {
        PaperModel::Hyp
    } else {
        PaperModel::Ve
    };
    let precision = if has("f32") {
        Precision::F32
    } else {
        Precision::F64
    };
    let spec = ModelSpec::paper(model);
    let drive = CosineExcitation::paper(3.0, 0.5, 1.0, 1000.0);
    let u = has("unaccounted");
    let delta_e = match (has("core"), model, precision) {
        (false, ..) => stepping_host(&spec, &drive, precision),
        (true, PaperModel::Hyp, Precision::F64) => core_run::<f64, 0>(&spec, &drive, u),
        (true, PaperModel::Hyp, Precision::F32) => core_run::<f32, 0>(&spec, &drive, u),
        (true, _, Precision::F64) => core_run::<f64, 1>(&spec, &drive, u),
        (true, _, Precision::F32) => core_run::<f32, 1>(&spec, &drive, u),
    };
    println!("{delta_e:e}");
}
