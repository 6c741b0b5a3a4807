//! A run shaped like `deg cycle`'s, for profilers: 200 periods of warm-up and one read as a
//! window, at 1 kHz, the warm-up accounted or not (`Generator::run_unaccounted`), so that the
//! two instruction counts give what the accounting costs a step. (`deg cycle` itself accounts
//! the last two periods of its warm-up as well, so that the window is bit-identical.)
//! `cargo build --release -p deg-core --example profile_warm_up && valgrind --tool=callgrind target/release/examples/profile_warm_up [unaccounted] [f32] [hyp|vc|ve]`
use deg_core::{Generator, InitialState, PaperDrive, Params, Real, StepInput};

const WARM_UP: usize = 200_000;
const WINDOW: usize = 1_000;

fn run<T: Real, const N: usize>(params: Params<T, N>, unaccounted: bool) -> f64 {
    let mut drive = PaperDrive::<T>::paper(1000);
    let initial = InitialState::relaxed(drive.initial_stretch());
    let mut g = Generator::new(params, initial).unwrap();
    let inputs: Vec<StepInput<T>> = (0..WARM_UP + WINDOW).map(|_| drive.next_input()).collect();
    let (warm, window) = inputs.split_at(WARM_UP);
    let mut flags = deg_core::Flags::NONE;
    if unaccounted {
        g.run_unaccounted(warm.iter().copied(), |_, f| flags |= f);
    } else {
        g.run(warm.iter().copied(), |_, f| flags |= f);
    }
    g.reset_window();
    g.run(window.iter().copied(), |_, f| flags |= f);
    eprintln!("flags seen: {flags}");
    g.window().eta().to_f64()
}

fn model<T: Real>(name: &str, unaccounted: bool) -> f64 {
    match name {
        "hyp" => run(Params::<T, 0>::paper_hyp(), unaccounted),
        "vc" => run(Params::<T, 1>::paper_vc(), unaccounted),
        _ => run(Params::<T, 1>::paper_ve(), unaccounted),
    }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let has = |a: &str| args.iter().any(|x| x == a);
    let name = ["hyp", "vc"].into_iter().find(|m| has(m)).unwrap_or("ve");
    let eta = if has("f32") {
        model::<f32>(name, has("unaccounted"))
    } else {
        model::<f64>(name, has("unaccounted"))
    };
    println!("{eta}");
}
