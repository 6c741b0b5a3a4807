//! The paper's case on the Cortex-M4F, in f32: model VE, equibiaxial, λo = 3, Λ = 0.5, f = 1 Hz,
//! Rext = 0.1 GΩ, 1 kV battery ramped over T/2, dt = 1 ms, 201 s = 201 000 steps.
//!
//! Every step's output is folded into an FNV-1a hash (`StepOutput::hash_into`), which
//! tests/mcu/ compares with the same loop run on the host. The energy window is restarted at
//! t = 200 s, so the window at the end is the paper's cycle [200, 201] s.
//!
//! Prints `key=value` lines, floats as their IEEE bit patterns (`{}` of an f32 would cost
//! ~30 KiB of flash), and exits with status 0 when every check passed, 1 when one failed
//! (a flag in `BAD_FLAGS` was seen, the cycle count or the last cycle's length is wrong),
//! 2 when the model could not be built.
#![no_std]
#![no_main]

use cortex_m_rt::entry;
use cortex_m_semihosting::hprintln;
use deg_core::{Flags, Generator, InitialState, PaperDrive, Params, HASH_SEED};
use deg_firmware::{exit, stack_used_total, FAIL, PASS, SETUP_ERROR};
use panic_semihosting as _;

/// Steps per cycle of the drive (dt = 1 ms at f = 1 Hz).
const STEPS_PER_CYCLE: u32 = 1000;
/// 201 s.
const STEPS: u32 = 201_000;
/// The step after which the window restarts (t = 200 s).
const WINDOW_START_STEP: u32 = 200_000;
/// Cycles completed after 201 s: the minima at t = 1..200 s each close one (the minimum at
/// t = 0 opens the first; the one at t = 201 s is only confirmed after the run ends).
const CYCLES_EXPECTED: u32 = 200;
/// Flags that must never appear in the paper's case.
const BAD_FLAGS: Flags = Flags::from_bits(
    Flags::DIODE_NOT_CONVERGED.bits()
        | Flags::INPUT_INVALID.bits()
        | Flags::INPUT_SATURATED.bits()
        | Flags::VISCOUS_SATURATED.bits(),
);

#[entry]
fn main() -> ! {
    hprintln!("deg-firmware paper: VE f32 equibiaxial, steps={}", STEPS);
    let mut drive = PaperDrive::<f32>::paper(STEPS_PER_CYCLE);
    let mut model: Generator<f32, 1> = match Generator::new(
        Params::paper_ve(),
        InitialState::relaxed(drive.initial_stretch()),
    ) {
        Ok(model) => model,
        Err(e) => {
            hprintln!("error=invalid parameter {}", e.name());
            exit(SETUP_ERROR)
        }
    };

    // The loop that tests/mcu/ repeats on the host, statement for statement.
    let mut hash = HASH_SEED;
    let mut seen = Flags::NONE;
    let mut iterations_max: u8 = 0;
    let mut iterations_total: u32 = 0;
    for step in 0..STEPS {
        if step == WINDOW_START_STEP {
            model.reset_window();
        }
        let out = model.step(drive.next_input());
        hash = out.hash_into(hash);
        seen |= out.flags;
        iterations_max = iterations_max.max(out.diode_iterations);
        iterations_total += out.diode_iterations as u32;
    }

    let ok = report(&model, hash, seen, iterations_max, iterations_total);
    hprintln!("stack_total_bytes={}", stack_used_total());
    hprintln!("result={}", if ok { "pass" } else { "fail" });
    exit(if ok { PASS } else { FAIL })
}

/// Prints the run's records (the crate docs' lines from `hash` to the window's η); true when
/// no flag of [`BAD_FLAGS`] was seen and the cycles are the paper's.
fn report(
    model: &Generator<f32, 1>,
    hash: u64,
    seen: Flags,
    iterations_max: u8,
    iterations_total: u32,
) -> bool {
    let cycles = model.cycles().completed();
    hprintln!("hash={:#018x}", hash);
    hprintln!("cycles={}", cycles);
    hprintln!("flags_seen={:#06x}", seen.bits());
    hprintln!(
        "diode_iterations_max={} diode_iterations_total={}",
        iterations_max,
        iterations_total
    );
    hprintln!("volume_m3={:#010x}", model.volume_m3().to_bits());
    let mut ok = seen.bits() & BAD_FLAGS.bits() == 0 && cycles == CYCLES_EXPECTED;
    match model.cycles().last() {
        Some(c) => {
            hprintln!(
                "last_cycle start_s={:#010x} duration_s={:#010x} min_stress_pa={:#010x} stretch_min={:#010x} stretch_max={:#010x}",
                c.start_s.to_bits(),
                c.duration_s.to_bits(),
                c.min_stress_pa.to_bits(),
                c.stretch_min.to_bits(),
                c.stretch_max.to_bits()
            );
            print_energies("last_cycle_energies", &c.energies);
            hprintln!("last_cycle_eta={:#010x}", c.eta().to_bits());
            ok &= (c.duration_s - 1.0) * (c.duration_s - 1.0) < 1.0e-4;
        }
        None => {
            hprintln!("last_cycle=none");
            ok = false;
        }
    }
    let window = model.window();
    print_energies("window_200_201", &window);
    hprintln!("window_200_201_eta={:#010x}", window.eta().to_bits());
    ok
}

#[inline(never)]
fn print_energies(name: &str, e: &deg_core::Energies<f32>) {
    hprintln!(
        "{} e_in_j={:#010x} e_out_j={:#010x} e_c_j={:#010x} d_diode_j={:#010x} d_rs_j={:#010x} d_ri_j={:#010x} d_viscous_j={:#010x} w_mech_j={:#010x}",
        name,
        e.e_in.to_bits(),
        e.e_out.to_bits(),
        e.e_c.to_bits(),
        e.d_diode.to_bits(),
        e.d_rs.to_bits(),
        e.d_ri.to_bits(),
        e.d_viscous.to_bits(),
        e.w_mech.to_bits()
    );
}
