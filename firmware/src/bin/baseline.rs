//! The `paper` image without deg-core, for measuring the core's flash by difference: the same
//! runtime, panic handler, semihosting output and exit, the same lines printed with the same
//! formats, but every value is an opaque number instead of a model's result.
//!
//! flash(core) = flash(paper) − flash(baseline), where flash(image) is the size of the sections
//! that occupy flash (.vector_table, .text, .rodata and the load image of .data).
#![no_std]
#![no_main]

use core::hint::black_box;
use cortex_m_rt::entry;
use cortex_m_semihosting::hprintln;
use deg_firmware::{exit, stack_used_total, FAIL, PASS, SETUP_ERROR};
use panic_semihosting as _;

const STEPS: u32 = 201_000;

#[entry]
fn main() -> ! {
    hprintln!("deg-firmware paper: VE f32 equibiaxial, steps={}", STEPS);
    if black_box(false) {
        hprintln!("error=invalid parameter {}", black_box("field"));
        exit(SETUP_ERROR)
    }
    let word = || black_box(0u32);
    let hash = black_box(0u64);
    let cycles = word();
    hprintln!("hash={:#018x}", hash);
    hprintln!("cycles={}", cycles);
    hprintln!("flags_seen={:#06x}", black_box(0u16));
    hprintln!(
        "diode_iterations_max={} diode_iterations_total={}",
        black_box(0u8),
        word()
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
    hprintln!("stack_total_bytes={}", stack_used_total());
    hprintln!("result={}", if ok { "pass" } else { "fail" });
    exit(if ok { PASS } else { FAIL })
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
