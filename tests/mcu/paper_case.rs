//! The paper's case on the MCU and on the host: the host side is a copy of
//! firmware/src/bin/paper.rs's loop, statement for statement, and must stay so.

use std::collections::BTreeMap;

use deg_core::{Energies, Flags, Generator, InitialState, PaperDrive, Params, HASH_SEED};

use crate::firmware::paper_run;
use crate::records::{get, hex, number, records};

const STEPS_PER_CYCLE: u32 = 1000;
const STEPS: u32 = 201_000;
const WINDOW_START_STEP: u32 = 200_000;

/// What the paper's case gives on this machine through deg-core in f32.
struct HostRun {
    hash: u64,
    cycles: u32,
    seen: Flags,
    iterations_max: u8,
    iterations_total: u32,
    volume_bits: u32,
    last: deg_core::CycleSummary<f32>,
    window: Energies<f32>,
}

fn host_paper_case() -> HostRun {
    let mut drive = PaperDrive::<f32>::paper(STEPS_PER_CYCLE);
    let mut model: Generator<f32, 1> = Generator::new(
        Params::paper_ve(),
        InitialState::relaxed(drive.initial_stretch()),
    )
    .expect("the paper's parameters are valid");

    // Statement for statement the loop of firmware/src/bin/paper.rs.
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

    HostRun {
        hash,
        cycles: model.cycles().completed(),
        seen,
        iterations_max,
        iterations_total,
        volume_bits: model.volume_m3().to_bits(),
        last: *model.cycles().last().expect("200 cycles closed"),
        window: model.window(),
    }
}

fn energy_bits(e: &Energies<f32>) -> [(&'static str, u32); 8] {
    [
        ("e_in_j", e.e_in.to_bits()),
        ("e_out_j", e.e_out.to_bits()),
        ("e_c_j", e.e_c.to_bits()),
        ("d_diode_j", e.d_diode.to_bits()),
        ("d_rs_j", e.d_rs.to_bits()),
        ("d_ri_j", e.d_ri.to_bits()),
        ("d_viscous_j", e.d_viscous.to_bits()),
        ("w_mech_j", e.w_mech.to_bits()),
    ]
}

/// Every figure of the image's output that must equal the host's, as (key, MCU, host).
fn compared(mcu: &BTreeMap<String, String>, out: &str, host: &HostRun) -> Vec<(String, u64, u64)> {
    let mut pairs = Vec::new();
    let mut hex_of = |key: String, host_value: u64| {
        let mcu_value = hex(get(mcu, &key, out));
        pairs.push((key, mcu_value, host_value));
    };
    hex_of("hash".into(), host.hash);
    hex_of("flags_seen".into(), host.seen.bits() as u64);
    hex_of("volume_m3".into(), host.volume_bits as u64);
    let c = &host.last;
    for (key, bits) in [
        ("start_s", c.start_s.to_bits()),
        ("duration_s", c.duration_s.to_bits()),
        ("min_stress_pa", c.min_stress_pa.to_bits()),
        ("stretch_min", c.stretch_min.to_bits()),
        ("stretch_max", c.stretch_max.to_bits()),
    ] {
        hex_of(format!("last_cycle.{key}"), bits as u64);
    }
    for (key, bits) in energy_bits(&c.energies) {
        hex_of(format!("last_cycle_energies.{key}"), bits as u64);
    }
    hex_of("last_cycle_eta".into(), c.eta().to_bits() as u64);
    for (key, bits) in energy_bits(&host.window) {
        hex_of(format!("window_200_201.{key}"), bits as u64);
    }
    hex_of(
        "window_200_201_eta".into(),
        host.window.eta().to_bits() as u64,
    );
    for (key, host_value) in [
        ("cycles", host.cycles as u64),
        ("diode_iterations_max", host.iterations_max as u64),
        ("diode_iterations_total", host.iterations_total as u64),
    ] {
        pairs.push((key.into(), number(get(mcu, key, out)), host_value));
    }
    pairs
}

#[test]
#[ignore = "needs QEMU and the thumbv7em target: run scripts/mcu-check"]
fn paper_case_is_bit_identical_to_the_host() {
    let run = paper_run();
    let out = &run.output;
    assert_eq!(run.status, 0, "the paper image failed:\n{out}");
    let mcu = records(out);
    assert_eq!(get(&mcu, "result", out), "pass", "{out}");
    let host = host_paper_case();

    let mcu_hash = hex(get(&mcu, "hash", out));
    println!(
        "MCU paper case (VE f32, 201000 steps): hash {mcu_hash:#018x} on the MCU, {:#018x} on the host",
        host.hash
    );
    let mismatches: Vec<String> = compared(&mcu, out, &host)
        .iter()
        .filter(|(_, m, h)| m != h)
        .map(|(what, m, h)| format!("{what}: MCU {m:#x}, host {h:#x}"))
        .collect();
    let w = host
        .window
        .scaled(1.0e-3 / f32::from_bits(host.volume_bits));
    println!(
        "MCU paper case: cycles {}, cycle [200, 201] s: E_in {:.4} kJ/m3, E_out {:.4} kJ/m3, W_mech {:.4} kJ/m3, eta {:.3} %",
        host.cycles,
        w.e_in,
        w.e_out,
        w.w_mech,
        100.0 * host.window.eta()
    );
    assert!(
        mismatches.is_empty(),
        "the MCU and the host differ:\n{}\nMCU output:\n{out}",
        mismatches.join("\n")
    );
}
