//! The `paper` image with the model taken out, for measuring the model's flash by difference:
//! the same drive (`PaperDrive`, with its cosf), loop, hash and output lines, but each step's
//! output is filled from its input instead of computed by `Generator::step`, and the model's
//! results are opaque numbers.
//!
//! flash(model) = flash(paper) − flash(drive); flash(drive and hash) = flash(drive) −
//! flash(baseline). Run it and it prints the hash of the inputs alone.
#![no_std]
#![no_main]

use core::hint::black_box;
use cortex_m_rt::entry;
use cortex_m_semihosting::hprintln;
use deg_core::{Flags, PaperDrive, StepOutput, HASH_SEED};
use deg_firmware::{exit, stack_used_total, FAIL, PASS, SETUP_ERROR};
use panic_semihosting as _;

const STEPS_PER_CYCLE: u32 = 1000;
const STEPS: u32 = 201_000;
const WINDOW_START_STEP: u32 = 200_000;

#[entry]
fn main() -> ! {
    hprintln!("deg-firmware paper: VE f32 equibiaxial, steps={}", STEPS);
    let mut drive = PaperDrive::<f32>::paper(STEPS_PER_CYCLE);
    if black_box(drive.initial_stretch()) < 0.0 {
        hprintln!("error=invalid parameter {}", black_box("field"));
        exit(SETUP_ERROR)
    }
    let mut hash = HASH_SEED;
    let mut seen = Flags::NONE;
    let mut iterations_max: u8 = 0;
    let mut iterations_total: u32 = 0;
    for step in 0..STEPS {
        if step == WINDOW_START_STEP {
            black_box(step);
        }
        let input = drive.next_input();
        let out = StepOutput::<f32, 1> {
            time_s: input.dt_s,
            stretch: input.stretch,
            battery_v: input.battery_v,
            phi_c_v: 0.0,
            node_v: 0.0,
            phi_d_v: 0.0,
            charge_c: 0.0,
            capacitance_f: 0.0,
            i_diode_a: 0.0,
            i_rs_a: 0.0,
            i_load_a: 0.0,
            i_ri_a: 0.0,
            stress_1_pa: 0.0,
            stress_2_pa: 0.0,
            viscous_stretch: [input.stretch],
            field_v_per_m: 0.0,
            flags: Flags::from_bits(black_box(0)),
            diode_iterations: black_box(1),
            diode_residual: 0.0,
        };
        hash = out.hash_into(hash);
        seen |= out.flags;
        iterations_max = iterations_max.max(out.diode_iterations);
        iterations_total += out.diode_iterations as u32;
    }
    let ok = report(hash, seen, iterations_max, iterations_total);
    hprintln!("stack_total_bytes={}", stack_used_total());
    hprintln!("result={}", if ok { "pass" } else { "fail" });
    exit(if ok { PASS } else { FAIL })
}

/// The `paper` image's `report` with opaque numbers in place of the model's results.
fn report(hash: u64, seen: Flags, iterations_max: u8, iterations_total: u32) -> bool {
    let word = || black_box(0u32);
    let cycles = word();
    hprintln!("hash={:#018x}", hash);
    hprintln!("cycles={}", cycles);
    hprintln!("flags_seen={:#06x}", seen.bits());
    hprintln!(
        "diode_iterations_max={} diode_iterations_total={}",
        iterations_max,
        iterations_total
    );
    hprintln!("volume_m3={:#010x}", word());
    let mut ok = cycles == 200;
    if black_box(true) {
        hprintln!(
            "last_cycle start_s={:#010x} duration_s={:#010x} min_stress_pa={:#010x} stretch_min={:#010x} stretch_max={:#010x}",
            word(),
            word(),
            word(),
            word(),
            word()
        );
        print_energies("last_cycle_energies", &[word(); 8]);
        hprintln!("last_cycle_eta={:#010x}", word());
        ok &= word() == 0;
    } else {
        hprintln!("last_cycle=none");
        ok = false;
    }
    print_energies("window_200_201", &[word(); 8]);
    hprintln!("window_200_201_eta={:#010x}", word());
    ok
}

#[inline(never)]
fn print_energies(name: &str, e: &[u32; 8]) {
    hprintln!(
        "{} e_in_j={:#010x} e_out_j={:#010x} e_c_j={:#010x} d_diode_j={:#010x} d_rs_j={:#010x} d_ri_j={:#010x} d_viscous_j={:#010x} w_mech_j={:#010x}",
        name,
        e[0],
        e[1],
        e[2],
        e[3],
        e[4],
        e[5],
        e[6],
        e[7]
    );
}
