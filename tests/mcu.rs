//! The core on an emulated Cortex-M4F: the firmware in `firmware/` built for
//! thumbv7em-none-eabihf and run under QEMU (mps2-an386), checked against the host.
//!
//! - [`paper_case_is_bit_identical_to_the_host`]: the `paper` image (VE, f32, the paper's case,
//!   201 000 steps) gives the same hash of every step's output, the same cycle count, the same
//!   last cycle and the same [200, 201] s window, bit for bit, as the same loop on the host.
//! - [`instructions_per_step_within_budget`]: instructions per `step` for HYP, VC and VE in f32
//!   (average and largest over the 201 000 steps), counted exactly with `-icount shift=7`.
//! - [`stack_per_step_within_budget`]: stack a step uses (painted stack), ≤ 512 B.
//! - [`core_flash_within_budget`]: flash the model takes in the image, within its budget (the
//!   16 KiB target printed).
//! - [`control_loop_example_runs`]: the docs' control-loop image runs and passes.
//! - [`controller_in_the_loop_is_bit_identical_and_within_budget`]: the `controller` image
//!   (the harvesting controller choosing the priming voltage for 300 cycles of a generated
//!   sea) is bit-identical to the host's run of the same loop ([`host_controlled_case`]), and
//!   a decision takes at most [`DECISION_BUDGET`] instructions.
//!
//! They need qemu-system-arm, the thumbv7em-none-eabihf target and a firmware build, so they
//! are ignored by default: `scripts/mcu-check` sets everything up and runs them.
//!
//! This file shares no code with the firmware except deg-core itself: the host's loop in
//! [`host_paper_case`] is a copy of the one in firmware/src/bin/paper.rs, statement for
//! statement, and must stay so.

use std::collections::BTreeMap;
use std::fs::{self, File};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::OnceLock;

use deg_core::{Energies, Flags, Generator, InitialState, PaperDrive, Params, HASH_SEED};

/// Instruction budgets per f32 step, (model, average, largest single step): the figures
/// measured with rustc 1.95.0 and QEMU 10.0.2 on the step with the failure margins and the
/// cycle boundary without copies (`budget` image: HYP 580.0 / 1250, VC 692.9 / 1366, VE
/// 757.9 / 1267; BENCHMARKS.md has the figures before) plus 3 % on the average and 5 % on the
/// largest step, rounded up. They guard against regressions; lower them when the core gets
/// faster.
const INSTRUCTION_BUDGETS: [(&str, u32, u32); 3] =
    [("HYP", 598, 1313), ("VC", 714, 1435), ("VE", 781, 1331)];

/// The performance targets for an f32 step with its output, instructions on average
/// (BENCHMARKS.md says how far they are). Printed, not asserted.
const TARGETS: [(&str, u32); 3] = [("HYP", 330), ("VC", 420), ("VE", 450)];

/// Stack one step may use, bytes (measured: 304 B HYP, 328 B VC and VE).
const STACK_BUDGET: usize = 512;

/// Flash the model may take in the image, bytes: the measured 18 304 B of the step with the
/// failure margins, its accumulator merges out of line (21 640 B before them) plus 5 %. The
/// target of 16 KiB ([`FLASH_TARGET`]) is not met: printed, not asserted (BENCHMARKS.md says
/// where the bytes go).
const FLASH_BUDGET: usize = 19_220;

/// The flash target for the model, bytes.
const FLASH_TARGET: usize = 16 * 1024;

/// Limit on one QEMU run, s (the longest, `budget`, takes ~4 s).
const QEMU_TIMEOUT_S: u32 = 120;

// ---------------------------------------------------------------------------------------------
// The host side of the paper's case: a copy of firmware/src/bin/paper.rs's loop.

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

// ---------------------------------------------------------------------------------------------
// Building and running the firmware.

fn firmware_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("firmware")
}

fn target_dir() -> PathBuf {
    firmware_dir().join("target")
}

fn image(name: &str) -> PathBuf {
    target_dir()
        .join("thumbv7em-none-eabihf")
        .join("release")
        .join(name)
}

/// Builds every firmware image once per test run (release, LTO), in firmware/'s own workspace
/// with its own target dir and .cargo/config.toml.
fn build_firmware() {
    static BUILT: OnceLock<Result<(), String>> = OnceLock::new();
    let result = BUILT.get_or_init(|| {
        let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
        let mut cmd = Command::new(cargo);
        cmd.current_dir(firmware_dir())
            .args(["build", "--release", "--bins"])
            .env("CARGO_TARGET_DIR", target_dir())
            .stdin(Stdio::null());
        // What the test's own build used must not leak into the firmware's.
        for var in [
            "RUSTFLAGS",
            "CARGO_ENCODED_RUSTFLAGS",
            "CARGO_BUILD_RUSTFLAGS",
            "CARGO_BUILD_TARGET",
            "CARGO_BUILD_TARGET_DIR",
            "RUSTC_WRAPPER",
            "RUSTC_WORKSPACE_WRAPPER",
        ] {
            cmd.env_remove(var);
        }
        let status = cmd.status().map_err(|e| format!("cannot run cargo: {e}"))?;
        if status.success() {
            Ok(())
        } else {
            Err(format!(
                "firmware build failed ({status}); needs `rustup target add thumbv7em-none-eabihf`"
            ))
        }
    });
    if let Err(e) = result {
        panic!("{e}");
    }
}

/// What a QEMU run printed and its exit status.
struct Run {
    status: i32,
    output: String,
}

/// Runs an image under QEMU (with the instruction counter when `icount`), output to a file
/// under firmware/target/mcu/, bounded by `timeout`.
fn qemu(name: &str, icount: bool) -> Run {
    build_firmware();
    let log_dir = target_dir().join("mcu");
    fs::create_dir_all(&log_dir).expect("create firmware/target/mcu");
    let log = log_dir.join(format!("{name}.out"));
    let file = File::create(&log).expect("create the QEMU log");
    let mut cmd = Command::new("timeout");
    cmd.args([
        "--kill-after=5",
        &QEMU_TIMEOUT_S.to_string(),
        "qemu-system-arm",
    ])
    .args(["-machine", "mps2-an386", "-cpu", "cortex-m4", "-nographic"])
    .args(["-semihosting-config", "enable=on,target=native"]);
    if icount {
        cmd.args(["-icount", "shift=7"]);
    }
    cmd.arg("-kernel")
        .arg(image(name))
        .stdin(Stdio::null())
        .stdout(file.try_clone().expect("clone the log handle"))
        .stderr(file);
    let status = cmd
        .status()
        .unwrap_or_else(|e| panic!("cannot run timeout/qemu-system-arm: {e}"));
    let output = fs::read_to_string(&log).expect("read the QEMU log");
    let status = status.code().unwrap_or(-1);
    assert_ne!(
        status, 124,
        "QEMU ran {name} for more than {QEMU_TIMEOUT_S} s; output:\n{output}"
    );
    Run { status, output }
}

/// The `paper` run, once per test process.
fn paper_run() -> &'static Run {
    static RUN: OnceLock<Run> = OnceLock::new();
    RUN.get_or_init(|| qemu("paper", false))
}

/// The `budget` run (with `-icount shift=7`), once per test process.
fn budget_run() -> &'static Run {
    static RUN: OnceLock<Run> = OnceLock::new();
    RUN.get_or_init(|| qemu("budget", true))
}

// ---------------------------------------------------------------------------------------------
// Parsing the firmware's `key=value` lines.

/// Every `key=value` of the output; a line that starts with a bare word (`last_cycle …`)
/// prefixes its keys with it (`last_cycle.start_s`).
fn records(output: &str) -> BTreeMap<String, String> {
    let mut map = BTreeMap::new();
    for line in output.lines() {
        let mut tokens = line.split_whitespace().peekable();
        let prefix = match tokens.peek() {
            Some(t) if !t.contains('=') => {
                let p = format!("{t}.");
                tokens.next();
                p
            }
            _ => String::new(),
        };
        for token in tokens {
            if let Some((k, v)) = token.split_once('=') {
                map.insert(format!("{prefix}{k}"), v.trim_end_matches(',').to_string());
            }
        }
    }
    map
}

/// The `key=value` pairs of the first line that has all of `selector` and the key `has`.
fn line_with(
    output: &str,
    selector: &[(&str, &str)],
    has: &str,
) -> Option<BTreeMap<String, String>> {
    output
        .lines()
        .map(|line| {
            line.split_whitespace()
                .filter_map(|t| t.split_once('='))
                .map(|(k, v)| (k.to_string(), v.to_string()))
                .collect::<BTreeMap<_, _>>()
        })
        .find(|m| {
            m.contains_key(has)
                && selector
                    .iter()
                    .all(|(k, v)| m.get(*k).map(String::as_str) == Some(*v))
        })
}

fn get<'a>(map: &'a BTreeMap<String, String>, key: &str, output: &str) -> &'a str {
    map.get(key)
        .unwrap_or_else(|| panic!("no `{key}` in the firmware's output:\n{output}"))
}

fn hex(s: &str) -> u64 {
    u64::from_str_radix(s.trim_start_matches("0x"), 16)
        .unwrap_or_else(|e| panic!("`{s}` is not a hex number: {e}"))
}

fn number(s: &str) -> u64 {
    s.parse()
        .unwrap_or_else(|e| panic!("`{s}` is not a number: {e}"))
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

// ---------------------------------------------------------------------------------------------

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
    let mut mismatches = Vec::new();
    let mut check = |what: &str, mcu_value: u64, host_value: u64| {
        if mcu_value != host_value {
            mismatches.push(format!("{what}: MCU {mcu_value:#x}, host {host_value:#x}"));
        }
    };
    check("hash", mcu_hash, host.hash);
    check(
        "cycles",
        number(get(&mcu, "cycles", out)),
        host.cycles as u64,
    );
    check(
        "flags_seen",
        hex(get(&mcu, "flags_seen", out)),
        host.seen.bits() as u64,
    );
    check(
        "diode_iterations_max",
        number(get(&mcu, "diode_iterations_max", out)),
        host.iterations_max as u64,
    );
    check(
        "diode_iterations_total",
        number(get(&mcu, "diode_iterations_total", out)),
        host.iterations_total as u64,
    );
    check(
        "volume_m3",
        hex(get(&mcu, "volume_m3", out)),
        host.volume_bits as u64,
    );
    let c = &host.last;
    for (key, bits) in [
        ("start_s", c.start_s.to_bits()),
        ("duration_s", c.duration_s.to_bits()),
        ("min_stress_pa", c.min_stress_pa.to_bits()),
        ("stretch_min", c.stretch_min.to_bits()),
        ("stretch_max", c.stretch_max.to_bits()),
    ] {
        let k = format!("last_cycle.{key}");
        check(&k, hex(get(&mcu, &k, out)), bits as u64);
    }
    for (key, bits) in energy_bits(&c.energies) {
        let k = format!("last_cycle_energies.{key}");
        check(&k, hex(get(&mcu, &k, out)), bits as u64);
    }
    check(
        "last_cycle_eta",
        hex(get(&mcu, "last_cycle_eta", out)),
        c.eta().to_bits() as u64,
    );
    for (key, bits) in energy_bits(&host.window) {
        let k = format!("window_200_201.{key}");
        check(&k, hex(get(&mcu, &k, out)), bits as u64);
    }
    check(
        "window_200_201_eta",
        hex(get(&mcu, "window_200_201_eta", out)),
        host.window.eta().to_bits() as u64,
    );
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

#[test]
#[ignore = "needs QEMU and the thumbv7em target: run scripts/mcu-check"]
fn instructions_per_step_within_budget() {
    let run = budget_run();
    let out = &run.output;
    assert_eq!(run.status, 0, "the budget image failed:\n{out}");
    let cal =
        line_with(out, &[], "nop100").unwrap_or_else(|| panic!("no calibration line:\n{out}"));
    assert_eq!(
        get(&cal, "exact", out),
        "true",
        "the instruction counter is not exact (QEMU without -icount shift=7?):\n{out}"
    );
    let mut summary = Vec::new();
    let mut over = Vec::new();
    for (model, avg_budget, max_budget) in INSTRUCTION_BUDGETS {
        let m = line_with(out, &[("model", model)], "instructions_avg")
            .unwrap_or_else(|| panic!("no line for model {model}:\n{out}"));
        let total = number(get(&m, "instructions_total", out));
        let steps = number(get(&m, "steps", out));
        let max = number(get(&m, "instructions_max", out));
        let avg = total as f64 / steps as f64;
        println!(
            "MCU instructions per step {model}: avg {avg:.1} (budget {avg_budget}), max {max} (budget {max_budget}) at step {}, diode iterations {} total, {} max",
            get(&m, "max_at_step", out),
            get(&m, "diode_iterations_total", out),
            get(&m, "max_diode_iterations", out),
        );
        summary.push(format!("{model}={}", avg.round() as u64));
        if avg > avg_budget as f64 {
            over.push(format!("{model} average {avg:.1} > {avg_budget}"));
        }
        if max > max_budget as u64 {
            over.push(format!("{model} largest {max} > {max_budget}"));
        }
        if let Some(lean) = line_with(out, &[("advance", model)], "instructions_avg") {
            let total = number(get(&lean, "instructions_total", out));
            println!(
                "MCU instructions per advance (no output built) {model}: avg {:.1}, max {}",
                total as f64 / steps as f64,
                get(&lean, "instructions_max", out),
            );
        }
        if let Some(&(_, target)) = TARGETS.iter().find(|(m, _)| *m == model) {
            let met = if avg <= target as f64 {
                "met"
            } else {
                "NOT met"
            };
            println!("MCU target: f32 {model} step <= {target} instructions: {met} ({avg:.1})");
        }
    }
    for line in out.lines().filter(|l| l.starts_with("piece=")) {
        println!("MCU {line}");
    }
    // scripts/mcu-check reads this line.
    println!("MCU_INSTRUCTIONS_AVG {}", summary.join(" "));
    assert!(over.is_empty(), "over budget: {}", over.join("; "));
}

#[test]
#[ignore = "needs QEMU and the thumbv7em target: run scripts/mcu-check"]
fn stack_per_step_within_budget() {
    let run = budget_run();
    let out = &run.output;
    assert_eq!(run.status, 0, "the budget image failed:\n{out}");
    for (model, _, _) in INSTRUCTION_BUDGETS {
        let m = line_with(out, &[("model", model)], "stack_bytes")
            .unwrap_or_else(|| panic!("no line for model {model}:\n{out}"));
        let stack = number(get(&m, "stack_bytes", out)) as usize;
        println!("MCU stack per step {model}: {stack} B (budget {STACK_BUDGET} B)");
        assert_eq!(get(&m, "stack_saturated", out), "false", "{out}");
        assert!(
            stack <= STACK_BUDGET,
            "{model}: a step uses {stack} B of stack, over {STACK_BUDGET} B"
        );
    }
}

/// Flash an image occupies: the sizes of its sections that are stored in flash, i.e. allocated
/// and with contents (`.vector_table`, `.text`, `.rodata`, and `.data`'s load image; not
/// `.bss`/`.uninit`, nor the debug sections). Same figure as the sum of those rows of
/// `llvm-size -A`.
fn flash_bytes(elf: &Path) -> usize {
    let bytes = fs::read(elf).unwrap_or_else(|e| panic!("read {}: {e}", elf.display()));
    assert_eq!(
        &bytes[..4],
        b"\x7fELF",
        "{} is not an ELF file",
        elf.display()
    );
    assert_eq!(bytes[4], 1, "expected a 32-bit ELF");
    assert_eq!(bytes[5], 1, "expected a little-endian ELF");
    let u16_at = |o: usize| u16::from_le_bytes([bytes[o], bytes[o + 1]]) as usize;
    let u32_at = |o: usize| u32::from_le_bytes(bytes[o..o + 4].try_into().unwrap()) as usize;
    let (shoff, shentsize, shnum) = (u32_at(0x20), u16_at(0x2e), u16_at(0x30));
    const SHF_ALLOC: usize = 0x2;
    const SHT_NOBITS: usize = 8;
    (0..shnum)
        .map(|i| shoff + i * shentsize)
        .filter(|&h| u32_at(h + 8) & SHF_ALLOC != 0 && u32_at(h + 4) != SHT_NOBITS)
        .map(|h| u32_at(h + 20))
        .sum()
}

/// The core's flash is measured by difference, since with LTO the model is inlined into the
/// firmware's `main` and no symbol sizes can be attributed to deg-core:
/// - `paper`: the paper's case (drive, model, hash, output);
/// - `drive`: the same program with the model taken out (drive, hash and output kept);
/// - `baseline`: the same output with no deg-core at all.
///
/// flash(model) = flash(paper) − flash(drive) is what the model (Generator::new and step,
/// cycle detector, energy windows, and the libm and compiler-builtins routines they pull in)
/// adds to a firmware; flash(drive) − flash(baseline) is the paper's excitation `PaperDrive`
/// (its cosf works in soft-float f64) and the output hash, which a board's firmware does not
/// need. The budget applies to the model. For comparison the `control` image (the docs'
/// control loop, which prints less than `baseline`) is printed too: how much the model takes
/// depends a little on how LTO inlines it into its caller.
#[test]
#[ignore = "needs QEMU and the thumbv7em target: run scripts/mcu-check"]
fn core_flash_within_budget() {
    build_firmware();
    let paper = flash_bytes(&image("paper"));
    let drive = flash_bytes(&image("drive"));
    let baseline = flash_bytes(&image("baseline"));
    let control = flash_bytes(&image("control"));
    let model = paper - drive;
    println!(
        "MCU flash: paper image {paper} B, drive image {drive} B, baseline image {baseline} B; \
         model {model} B (budget {FLASH_BUDGET} B), drive and hash {} B, all of deg-core {} B; \
         control-loop image {control} B ({} B over baseline)",
        drive - baseline,
        paper - baseline,
        control.saturating_sub(baseline)
    );
    let met = if model <= FLASH_TARGET {
        "met"
    } else {
        "NOT met"
    };
    println!("MCU target: model flash <= {FLASH_TARGET} B: {met} ({model} B)");
    assert!(
        model <= FLASH_BUDGET,
        "the model takes {model} B of flash, over {FLASH_BUDGET} B"
    );
}

#[test]
#[ignore = "needs QEMU and the thumbv7em target: run scripts/mcu-check"]
fn control_loop_example_runs() {
    let run = qemu("control", false);
    let out = &run.output;
    assert_eq!(run.status, 0, "the control image failed:\n{out}");
    assert_eq!(
        out.lines().filter(|l| l.starts_with("cycle=")).count(),
        4,
        "{out}"
    );
    assert!(out.contains("result=pass"), "{out}");
}

// ---------------------------------------------------------------------------------------------
// The harvesting controller in the loop: a copy of firmware/src/bin/controller.rs's loop.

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
    let pairs = [
        (
            "controller.steps",
            number(get(&mcu, "controller.steps", out)),
            host.steps as u64,
        ),
        (
            "controller.cycles",
            number(get(&mcu, "controller.cycles", out)),
            host.cycles as u64,
        ),
        (
            "controller.decisions",
            number(get(&mcu, "controller.decisions", out)),
            host.decisions as u64,
        ),
        (
            "controller.hash",
            hex(get(&mcu, "controller.hash", out)),
            host.hash,
        ),
        (
            "controller.flags_seen",
            hex(get(&mcu, "controller.flags_seen", out)),
            host.seen.bits() as u64,
        ),
        (
            "energies.e_in_j",
            hex(get(&mcu, "energies.e_in_j", out)),
            host.window.e_in.to_bits() as u64,
        ),
        (
            "energies.e_out_j",
            hex(get(&mcu, "energies.e_out_j", out)),
            host.window.e_out.to_bits() as u64,
        ),
    ];
    let mismatches: Vec<String> = pairs
        .iter()
        .filter(|(_, m, h)| m != h)
        .map(|(k, m, h)| format!("{k}: MCU {m:#x}, host {h:#x}"))
        .collect();
    let decision_max = number(get(&mcu, "decision.instructions_max", out));
    let decision_mean = number(get(&mcu, "decision.instructions_mean", out));
    let flash = flash_bytes(&image("controller"));
    let over_baseline = flash.saturating_sub(flash_bytes(&image("baseline")));
    println!(
        "MCU controller (VE f32, sea seed 5, {} cycles, {} decisions, {} steps): hash {:#018x} on the MCU and the host; dE {:.4} J",
        host.cycles, host.decisions, host.steps, host.hash, host.window.delta_e()
    );
    println!(
        "MCU controller: instructions per decision largest {decision_max} (budget {DECISION_BUDGET}, decision {}, {} look-ahead steps at most), mean {decision_mean}; per control step (advance + observe) largest {}, mean {}; decision stack {} B; image flash {flash} B ({over_baseline} B over baseline)",
        get(&mcu, "decision.max_at", out),
        get(&mcu, "decision.lookahead_steps_max", out),
        get(&mcu, "step.instructions_max", out),
        get(&mcu, "step.instructions_mean", out),
        get(&mcu, "stack.decision_bytes", out),
    );
    // scripts/mcu-check reads this line.
    println!("MCU_CONTROLLER_DECISION max={decision_max} mean={decision_mean}");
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
