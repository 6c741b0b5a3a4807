//! The 8 × 8 (f, Rext) sweep of `benches/host_runs.rs` (`sweep/core/8x8`) once, on one thread,
//! for callgrind: its instruction count is that of the bench's iteration on any number of
//! threads (the points are independent), and points × steps over it give the work per step.
//!
//! ```text
//! cargo build --release -p deg-sim --example profile_sweep
//! valgrind --tool=callgrind target/release/examples/profile_sweep
//! ```
use deg_sim::engine::{Engine, Precision};
use deg_sim::model::{ModelSpec, PaperModel};
use deg_sim::progress::Progress;
use deg_sim::signal::CosineExcitation;
use deg_sim::simulation::{run, Request, StepRange};

/// Steps per cycle, and the grid's side.
const SPC: u64 = 1000;
const N: usize = 8;

/// ΔE of the cycle [200, 200 + T] s of VC at (f, Rext), J, and the steps it took.
fn cycle(f: f64, rext_ohm: f64) -> (f64, u64) {
    let mut spec = ModelSpec::paper(PaperModel::Vc);
    spec.circuit.rext_ohm = rext_ohm;
    let drive = CosineExcitation::paper(3.0, 0.5, f, 1000.0);
    let start = (200.0 * f).round() as u64 * SPC;
    let request = Request {
        spec: &spec,
        excitation: &drive,
        dt_s: 1.0 / (f * SPC as f64),
        steps: start + SPC,
        windows: vec![StepRange {
            start,
            end: start + SPC,
        }],
        grids: vec![],
        cycles: false,
    };
    let out = run(
        &request,
        Engine::Core,
        Precision::F64,
        1e-8,
        &Progress::hidden(),
    )
    .expect("run");
    (out.windows[0].delta_e(), request.steps)
}

fn main() {
    let u = |k: usize| k as f64 / (N - 1) as f64;
    let (mut delta_e, mut steps) = (0.0, 0);
    for i in 0..N {
        for j in 0..N {
            let (d, s) = cycle(0.1 * 10f64.powf(u(i)), 1e7 * 1e3f64.powf(u(j)));
            delta_e += d;
            steps += s;
        }
    }
    println!("{} points, {steps} steps, sum of ΔE {delta_e:e} J", N * N);
}
