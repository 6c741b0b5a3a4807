//! Shared helpers for the workspace's integration tests and benches (the root package `deg`).

use deg_core::{CosineStretch, Energies, Flags, Generator, InitialState, PaperDrive, Params, Real};

/// The paper's drive (λo − Λ cos 2πft, 1 kV ramp over T/2) at `steps_per_cycle`.
pub fn paper_drive<T: Real>(
    lambda_o: f64,
    amplitude: f64,
    frequency_hz: f64,
    steps_per_cycle: u32,
) -> PaperDrive<T> {
    PaperDrive::new(
        CosineStretch {
            mean: T::from_f64(lambda_o),
            amplitude: T::from_f64(amplitude),
            frequency_hz: T::from_f64(frequency_hz),
        },
        T::from_f64(1000.0),
        steps_per_cycle,
    )
}

/// Runs the core on the paper's drive for `warm_cycles` cycles, then returns the energies of the
/// next cycle in kJ/m³ per V0 (f64), i.e. the window [warm_cycles·T, (warm_cycles + 1)·T].
pub fn core_cycle<T: Real, const N: usize>(
    params: Params<T, N>,
    lambda_o: f64,
    amplitude: f64,
    frequency_hz: f64,
    steps_per_cycle: u32,
    warm_cycles: u32,
) -> Energies<f64> {
    let mut drive = paper_drive::<T>(lambda_o, amplitude, frequency_hz, steps_per_cycle);
    let mut g: Generator<T, N> =
        Generator::new(params, InitialState::relaxed(drive.initial_stretch()))
            .expect("valid parameters");
    let mut step = |g: &mut Generator<T, N>| {
        let out = g.step(drive.next_input());
        assert!(
            !out.flags.contains(Flags::DIODE_NOT_CONVERGED),
            "diode not converged at t = {} s ({steps_per_cycle} steps per cycle): {out:?}",
            out.time_s.to_f64()
        );
    };
    for _ in 0..warm_cycles as u64 * steps_per_cycle as u64 {
        step(&mut g);
    }
    g.reset_window();
    for _ in 0..steps_per_cycle {
        step(&mut g);
    }
    g.window()
        .scaled(T::from_f64(1e-3) / g.volume_m3())
        .to_f64()
}

/// |a − b| / |b|.
pub fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

pub mod ngspice;
