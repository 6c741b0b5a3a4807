//! The 201 s paper run (λo = 3, Λ = 0.5, f = 1 Hz, Rext = 0.1 GΩ, VE, 1 kHz) through the host's
//! engine interface (`deg_sim::simulation::run`: the excitation in f64 through its trait object
//! for the first period, then read from its table of one period; the window [200, 201] s), as
//! the least CPU time of 15 runs, so that a loaded machine's waiting for a CPU is not counted
//! (the criterion bench `host_runs` gives the mean):
//! `cargo run --release -p deg-sim --example time_host_run`
use deg_sim::engine::{Engine, Precision};
use deg_sim::model::{ModelSpec, PaperModel};
use deg_sim::progress::Progress;
use deg_sim::signal::CosineExcitation;
use deg_sim::simulation::{run, Request, StepRange};
use std::hint::black_box;

const RUNS: usize = 15;

/// This thread's time on a CPU so far, s (Linux: /proc/thread-self/schedstat).
fn cpu_time() -> f64 {
    let s = std::fs::read_to_string("/proc/thread-self/schedstat").expect("schedstat");
    let ns: f64 = s
        .split_whitespace()
        .next()
        .and_then(|n| n.parse().ok())
        .expect("ns");
    ns * 1e-9
}

/// ΔE of the window [200, 201] s of the 201 s run, J.
fn paper_run(model: PaperModel, precision: Precision) -> f64 {
    let spec = ModelSpec::paper(model);
    let drive = CosineExcitation::paper(3.0, 0.5, 1.0, 1000.0);
    let request = Request {
        spec: &spec,
        excitation: &drive,
        dt_s: 1e-3,
        steps: 201_000,
        windows: vec![StepRange {
            start: 200_000,
            end: 201_000,
        }],
        grids: vec![],
        cycles: false,
    };
    let out = run(&request, Engine::Core, precision, 1e-8, &Progress::hidden()).expect("run");
    out.windows[0].delta_e()
}

fn main() {
    for (name, model, precision) in [
        ("VE f64", PaperModel::Ve, Precision::F64),
        ("VE f32", PaperModel::Ve, Precision::F32),
        ("HYP f64", PaperModel::Hyp, Precision::F64),
    ] {
        let least = (0..RUNS)
            .map(|_| {
                let t0 = cpu_time();
                black_box(paper_run(model, precision));
                cpu_time() - t0
            })
            .fold(f64::MAX, f64::min);
        println!(
            "201 s paper run through the host's engine interface, {name} 1 kHz (CPU time): {:.1} ms",
            least * 1e3
        );
    }
}
