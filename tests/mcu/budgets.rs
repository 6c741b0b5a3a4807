//! Instructions and stack per step, from the `budget` image counted under `-icount shift=7`.

use crate::firmware::budget_run;
use crate::records::{get, line_with, number};

/// Instruction budgets per f32 step, (model, average, largest single step): the figures last
/// measured (rustc 1.95.0, QEMU 10.0.2; `budget` image: HYP 505.1 / 969, VC 603.4 / 1071,
/// VE 657.1 / 1066, before the logarithm's range test added ≈ 1; BENCHMARKS.md) plus 3 % on the average and 5 % on the largest step, rounded
/// up. The counts are exact, so the margin is for the toolchain, not for noise; they guard
/// against regressions: lower them when the core gets faster, never raise them to pass.
const INSTRUCTION_BUDGETS: [(&str, u32, u32); 3] =
    [("HYP", 521, 1018), ("VC", 622, 1125), ("VE", 677, 1120)];

/// The performance targets for an f32 step with its output, instructions on average
/// (BENCHMARKS.md says how far they are). Printed, not asserted.
const TARGETS: [(&str, u32); 3] = [("HYP", 330), ("VC", 420), ("VE", 450)];

/// Stack one step may use, bytes (measured: 320 B HYP, 336 B VC and VE).
const STACK_BUDGET: usize = 512;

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
