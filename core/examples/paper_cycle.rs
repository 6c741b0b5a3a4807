//! Runs the paper's case (λo = 3, Λ = 0.5, Rext = 0.1 GΩ) to 201 s and prints the cycle
//! [200, 201] s for HYP, VC and VE in kJ/m³, with the core only.
//!
//! `cargo run --release -p deg-core --example paper_cycle -- [steps_per_cycle] [frequency_hz]`
use deg_core::{
    CosineStretch, DiodeLaw, Generator, InitialState, Loading, PaperDrive, Params, Real,
};

fn run<T: Real, const N: usize>(p: Params<T, N>, spc: u32, f: f64) -> [f64; 6] {
    let mut drive = PaperDrive::<T>::new(
        CosineStretch {
            mean: T::from_f64(3.0),
            amplitude: T::from_f64(0.5),
            frequency_hz: T::from_f64(f),
        },
        T::from_f64(1000.0),
        spc,
    );
    let mut g: Generator<T, N, 4> =
        Generator::new(p, InitialState::relaxed(drive.initial_stretch())).unwrap();
    let cycles = (200.0 * f).round() as u64;
    for _ in 0..cycles * spc as u64 {
        g.step(drive.next_input());
    }
    g.reset_window();
    for _ in 0..spc {
        g.step(drive.next_input());
    }
    let e = g.window().scaled(T::from_f64(1e-3) / g.volume_m3());
    [
        e.delta_e().to_f64(),
        e.w_mech.to_f64(),
        e.eta().to_f64() * 100.0,
        e.circuit_imbalance().to_f64(),
        e.e_in.to_f64(),
        e.e_out.to_f64(),
    ]
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let spc: u32 = args.get(1).map(|s| s.parse().unwrap()).unwrap_or(1000);
    let f: f64 = args.get(2).map(|s| s.parse().unwrap()).unwrap_or(1.0);
    let uni = args.get(3).is_some();
    let ld = if uni {
        Loading::Uniaxial
    } else {
        Loading::Equibiaxial
    };
    for law in [DiodeLaw::NoReverse, DiodeLaw::Shockley] {
        println!("{law:?} spc={spc} f={f}");
        println!(
            " HYP f64 {:?}",
            run::<f64, 0>(
                Params::paper_hyp().with_diode_law(law).with_loading(ld),
                spc,
                f
            )
        );
        println!(
            " VC  f64 {:?}",
            run::<f64, 1>(
                Params::paper_vc().with_diode_law(law).with_loading(ld),
                spc,
                f
            )
        );
        println!(
            " VE  f64 {:?}",
            run::<f64, 1>(
                Params::paper_ve().with_diode_law(law).with_loading(ld),
                spc,
                f
            )
        );
        println!(
            " VE  f32 {:?}",
            run::<f32, 1>(
                Params::paper_ve().with_diode_law(law).with_loading(ld),
                spc,
                f
            )
        );
    }
}
