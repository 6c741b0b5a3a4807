//! The harvesting controller in the loop: the host side is a copy of
//! firmware/src/bin/controller.rs's loop.

use std::collections::BTreeMap;

use deg_core::{Energies, Flags, Generator, InitialState, Params, HASH_SEED};

use crate::firmware::{image, qemu};
use crate::flash::flash_bytes;
use crate::records::{get, hex, number, records};

/// Largest instructions a control decision may take (docs/control.md: ≈ 12 ms of a 168 MHz
/// M4F, once per wave).
const DECISION_BUDGET: u32 = 2_000_000;

/// What the controller image's loop gives on the host, through deg-core in f32.
struct HostControlled {
    steps: u32,
    cycles: u32,
    decisions: u32,
    hash: u64,
    seen: Flags,
    window: Energies<f32>,
}

/// FNV-1a of a 32-bit word into `h` (as the image's `mix`).
fn mix(mut h: u64, word: u32) -> u64 {
    for byte in word.to_le_bytes() {
        h ^= byte as u64;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

fn host_controlled_case() -> HostControlled {
    use deg_core::{Breakdown, ControlSettings, Controller, Sea, SeaSettings, StepInput};
    const DT_S: f32 = 1.0e-3;
    const CYCLES: u32 = 300;
    const MAX_STEPS: u32 = 3_600_000;
    let mut sea = Sea::<f32, 16>::new(SeaSettings::default(), 5, DT_S as f64);
    let mut params = Params::<f32, 1>::paper_ve();
    params.options.breakdown = Breakdown::constant(100.0e6);
    let settings = ControlSettings::default_for_step(DT_S);
    let stretch0 = sea.stretch();
    let mut model = Generator::new(params, InitialState::relaxed(stretch0)).expect("valid");
    let mut control = Controller::<f32, 128>::new(settings, stretch0).expect("valid");

    // Statement for statement the loop of firmware/src/bin/controller.rs, less its counters.
    let mut hash = HASH_SEED;
    let mut seen = Flags::NONE;
    let (mut steps, mut decisions) = (0u32, 0u32);
    while model.cycles().completed() < CYCLES && steps < MAX_STEPS {
        let load = control.apply_load(&mut model);
        let battery_v = control.voltage();
        let input = StepInput {
            stretch: sea.advance(),
            battery_v,
            dt_s: DT_S,
        };
        let flags = model.advance(input);
        let boundary = flags.contains(Flags::CYCLE_CLOSED);
        let decision = control.observe(&model, flags);
        steps += 1;
        seen |= flags;
        hash = mix(mix(hash, battery_v.to_bits()), flags.bits() as u32);
        hash = mix(hash, load.to_bits());
        if let Some(d) = decision {
            decisions += 1;
            hash = mix(mix(hash, d.voltage_v.to_bits()), d.flags.0 as u32);
            hash = mix(hash, d.lookahead_steps);
        }
        if boundary {
            if let Some(c) = model.cycles().last() {
                hash = mix(
                    mix(hash, c.energies.e_in.to_bits()),
                    c.energies.e_out.to_bits(),
                );
            }
        }
    }
    HostControlled {
        steps,
        cycles: model.cycles().completed(),
        decisions,
        hash,
        seen,
        window: model.window(),
    }
}

/// The figures the image prints that must equal the host's, as (key, MCU, host).
fn compared(
    mcu: &BTreeMap<String, String>,
    out: &str,
    host: &HostControlled,
) -> [(&'static str, u64, u64); 7] {
    let read = |key: &str| get(mcu, key, out);
    [
        (
            "controller.steps",
            number(read("controller.steps")),
            host.steps as u64,
        ),
        (
            "controller.cycles",
            number(read("controller.cycles")),
            host.cycles as u64,
        ),
        (
            "controller.decisions",
            number(read("controller.decisions")),
            host.decisions as u64,
        ),
        ("controller.hash", hex(read("controller.hash")), host.hash),
        (
            "controller.flags_seen",
            hex(read("controller.flags_seen")),
            host.seen.bits() as u64,
        ),
        (
            "energies.e_in_j",
            hex(read("energies.e_in_j")),
            host.window.e_in.to_bits() as u64,
        ),
        (
            "energies.e_out_j",
            hex(read("energies.e_out_j")),
            host.window.e_out.to_bits() as u64,
        ),
    ]
}

/// Prints the run's figures and the line `scripts/mcu-check` reads; returns the largest and
/// the mean instructions of a decision.
fn print_figures(mcu: &BTreeMap<String, String>, out: &str, host: &HostControlled) -> (u64, u64) {
    let decision_max = number(get(mcu, "decision.instructions_max", out));
    let decision_mean = number(get(mcu, "decision.instructions_mean", out));
    let flash = flash_bytes(&image("controller"));
    let over_baseline = flash.saturating_sub(flash_bytes(&image("baseline")));
    println!(
        "MCU controller (VE f32, sea seed 5, {} cycles, {} decisions, {} steps): hash {:#018x} on the MCU and the host; dE {:.4} J",
        host.cycles, host.decisions, host.steps, host.hash, host.window.delta_e()
    );
    println!(
        "MCU controller: instructions per decision largest {decision_max} (budget {DECISION_BUDGET}, decision {}, {} look-ahead steps at most), mean {decision_mean}; per control step (advance + observe) largest {}, mean {}; decision stack {} B; image flash {flash} B ({over_baseline} B over baseline)",
        get(mcu, "decision.max_at", out),
        get(mcu, "decision.lookahead_steps_max", out),
        get(mcu, "step.instructions_max", out),
        get(mcu, "step.instructions_mean", out),
        get(mcu, "stack.decision_bytes", out),
    );
    // scripts/mcu-check reads this line.
    println!("MCU_CONTROLLER_DECISION max={decision_max} mean={decision_mean}");
    (decision_max, decision_mean)
}

/// The `controller` image: 300 cycles of a generated sea with the controller choosing the
/// priming voltage at every boundary, bit-identical to the host (the hash of every applied
/// voltage, flag, decision and cycle energy; the run's E_in and E_out), a decision within
/// [`DECISION_BUDGET`] instructions; prints the figures `scripts/mcu-check` reports.
#[test]
#[ignore = "needs QEMU and the thumbv7em target: run scripts/mcu-check"]
fn controller_in_the_loop_is_bit_identical_and_within_budget() {
    let run = qemu("controller", true);
    let out = &run.output;
    assert_eq!(run.status, 0, "the controller image failed:\n{out}");
    let mcu = records(out);
    assert_eq!(get(&mcu, "calibration.exact", out), "true", "{out}");
    assert_eq!(get(&mcu, "result", out), "pass", "{out}");
    let host = host_controlled_case();
    let mismatches: Vec<String> = compared(&mcu, out, &host)
        .iter()
        .filter(|(_, m, h)| m != h)
        .map(|(k, m, h)| format!("{k}: MCU {m:#x}, host {h:#x}"))
        .collect();
    let (decision_max, _) = print_figures(&mcu, out, &host);
    assert!(
        mismatches.is_empty(),
        "the MCU and the host differ:\n{}\nMCU output:\n{out}",
        mismatches.join("\n")
    );
    assert!(
        decision_max <= DECISION_BUDGET as u64,
        "a decision took {decision_max} instructions, over {DECISION_BUDGET}"
    );
}
