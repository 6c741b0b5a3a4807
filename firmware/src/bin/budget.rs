//! Instruction and stack budgets of `Generator::step` in f32, for the paper's models HYP, VC
//! and VE on the paper's case (equibiaxial, λ = 3 − 0.5 cos 2πt, 1 kV ramp, dt = 1 ms), every
//! step of 201 s. Run under QEMU with `-icount shift=7` (see the crate docs); without it the
//! calibration line says `exact=false` and the image exits with status 1.
//!
//! What is counted: a call of `step` through a non-inlined function, from the call to the
//! return with the output written, i.e. what one control period costs a caller. The stack is
//! the deepest point below the caller's stack pointer that any step reached (painted stack).
//!
//! Output, one `key=value` record a line:
//! - `calibration empty_region=… nop100_ticks=… nop100=… exact=…`
//! - `model=VE steps=… instructions_total=… instructions_avg=… instructions_max=… max_at_step=…
//!   max_diode_iterations=… diode_iterations_total=… stack_bytes=… flags_seen=…`
//! - `advance=VE steps=… instructions_total=… instructions_avg=… instructions_max=… same_flags=…`:
//!   the same steps through `Generator::advance` (no output built) on a copy of the model;
//! - `model=VE diode_iterations=k steps=… instructions_total=… instructions_max=…`: the same
//!   steps grouped by their Newton iteration count, which gives the cost of one iteration;
//! - `piece=… instructions=…`: single calls of the pieces a step is made of (call included),
//!   to see where the time goes.
#![no_std]
#![no_main]

use core::hint::black_box;
use cortex_m_rt::entry;
use cortex_m_semihosting::hprintln;
use deg_core::{
    internals, Flags, Generator, InitialState, Loading, PaperDrive, Params, Permittivity, Real,
    StepInput, StepOutput,
};
use deg_firmware::{exit, InstructionCounter, StackMark, FAIL, PASS};
use panic_semihosting as _;

const STEPS_PER_CYCLE: u32 = 1000;
/// 201 s, as the paper's case.
const STEPS: u32 = 201_000;
/// Bytes of stack painted below the measuring loop (far more than a step needs).
const PAINT_DEPTH: usize = 4096;
/// Bins of the per-iteration breakdown (the diode solve stops at `MAX_ITERATIONS`).
const BINS: usize = internals::MAX_ITERATIONS as usize + 1;

#[entry]
fn main() -> ! {
    let core = cortex_m::Peripherals::take().expect("first take");
    let counter = InstructionCounter::new(core.SYST);
    hprintln!(
        "calibration empty_region={} nop100_ticks={} nop100={} exact={}",
        counter.empty_region(),
        counter.nop100_ticks(),
        counter.nop100_instructions(),
        counter.calibrated()
    );
    let mut ok = counter.calibrated();
    ok &= run("HYP", Params::<f32, 0>::paper_hyp(), &counter);
    ok &= run("VC", Params::<f32, 1>::paper_vc(), &counter);
    ok &= run("VE", Params::<f32, 1>::paper_ve(), &counter);
    pieces(&counter);
    hprintln!("result={}", if ok { "pass" } else { "fail" });
    exit(if ok { PASS } else { FAIL })
}

/// One step, not inlined into the measuring loop, so that its whole frame lies below the
/// loop's stack pointer and the count is that of a call.
#[inline(never)]
fn step_once<const N: usize>(
    model: &mut Generator<f32, N>,
    input: StepInput<f32>,
) -> &StepOutput<f32, N> {
    model.step(input)
}

/// One step without building its output (what a controller that reads only the flags or a few
/// values pays), likewise not inlined.
#[inline(never)]
fn advance_once<const N: usize>(model: &mut Generator<f32, N>, input: StepInput<f32>) -> Flags {
    model.advance(input)
}

#[derive(Clone, Copy, Default)]
struct Bin {
    steps: u32,
    total: u64,
    max: u32,
}

/// What the measuring loop gathers of one model's steps: through `step` (with the
/// per-iteration bins), through `advance` on the second model, and the painted stack.
struct Tally {
    total: u64,
    max: u32,
    max_at: u32,
    max_iterations: u8,
    iterations_total: u32,
    seen: Flags,
    bins: [Bin; BINS],
    lean_total: u64,
    lean_max: u32,
    ok_lean: bool,
    stack: usize,
    stack_saturated: bool,
}

impl Tally {
    const NONE: Tally = Tally {
        total: 0,
        max: 0,
        max_at: 0,
        max_iterations: 0,
        iterations_total: 0,
        seen: Flags::NONE,
        bins: [Bin {
            steps: 0,
            total: 0,
            max: 0,
        }; BINS],
        lean_total: 0,
        lean_max: 0,
        ok_lean: true,
        stack: 0,
        stack_saturated: false,
    };

    /// Step `step` through `step`: `n` instructions, `k` Newton iterations, its flags.
    fn step(&mut self, step: u32, n: u32, k: u8, flags: Flags) {
        self.total += n as u64;
        if n > self.max {
            self.max = n;
            self.max_at = step;
        }
        self.max_iterations = self.max_iterations.max(k);
        self.iterations_total += k as u32;
        self.seen |= flags;
        let bin = &mut self.bins[(k as usize).min(BINS - 1)];
        bin.steps += 1;
        bin.total += n as u64;
        bin.max = bin.max.max(n);
    }

    /// The same step through `advance`: `n` instructions, whether its flags were the same.
    fn lean(&mut self, n: u32, same_flags: bool) {
        self.lean_total += n as u64;
        self.lean_max = self.lean_max.max(n);
        self.ok_lean &= same_flags;
    }

    /// The stack a block of steps used, read from its mark.
    fn stack_of(&mut self, mark: StackMark) {
        let used = mark.used();
        self.stack = self.stack.max(used);
        self.stack_saturated |= used >= mark.depth();
    }

    /// Prints the model's records (crate docs); true when no bad flag was seen, the stack
    /// was not saturated and `advance` gave `step`'s flags.
    fn report(&self, name: &str) -> bool {
        hprintln!(
            "model={} steps={} instructions_total={} instructions_avg={} instructions_max={} max_at_step={} max_diode_iterations={} diode_iterations_total={} stack_bytes={} stack_saturated={} flags_seen={:#06x}",
            name,
            STEPS,
            self.total,
            (self.total + STEPS as u64 / 2) / STEPS as u64,
            self.max,
            self.max_at,
            self.max_iterations,
            self.iterations_total,
            self.stack,
            self.stack_saturated,
            self.seen.bits()
        );
        hprintln!(
            "advance={} steps={} instructions_total={} instructions_avg={} instructions_max={} same_flags={}",
            name,
            STEPS,
            self.lean_total,
            (self.lean_total + STEPS as u64 / 2) / STEPS as u64,
            self.lean_max,
            self.ok_lean
        );
        for (k, bin) in self.bins.iter().enumerate() {
            if bin.steps > 0 {
                hprintln!(
                    "model={} diode_iterations={} steps={} instructions_total={} instructions_max={}",
                    name,
                    k,
                    bin.steps,
                    bin.total,
                    bin.max
                );
            }
        }
        let bad = Flags::DIODE_NOT_CONVERGED.bits()
            | Flags::INPUT_INVALID.bits()
            | Flags::INPUT_SATURATED.bits();
        self.seen.bits() & bad == 0 && !self.stack_saturated && self.ok_lean
    }
}

fn run<const N: usize>(name: &str, params: Params<f32, N>, counter: &InstructionCounter) -> bool {
    let mut drive = PaperDrive::<f32>::paper(STEPS_PER_CYCLE);
    let mut model: Generator<f32, N> =
        match Generator::new(params, InitialState::relaxed(drive.initial_stretch())) {
            Ok(model) => model,
            Err(e) => {
                hprintln!("model={} error=invalid parameter {}", name, e.name());
                return false;
            }
        };
    // The same steps through `advance`, on a second model (bit-identical state).
    let mut lean = model.clone();
    let mut tally = Tally::NONE;
    // A cycle's inputs are made first, so that only the steps run on the painted stack (the
    // drive's cosf, with its soft-float f64, has a deeper frame than a step).
    let mut inputs = [StepInput::<f32>::default(); STEPS_PER_CYCLE as usize];
    let mut step: u32 = 0;
    while step < STEPS {
        for input in inputs.iter_mut() {
            *input = drive.next_input();
        }
        let mark = StackMark::paint(PAINT_DEPTH);
        for &input in inputs.iter() {
            let t0 = InstructionCounter::now();
            let out = step_once(&mut model, input);
            let t1 = InstructionCounter::now();
            let out_flags = out.flags;
            tally.step(
                step,
                counter.between(t0, t1),
                out.diode_iterations,
                out_flags,
            );
            let t0 = InstructionCounter::now();
            let flags = advance_once(&mut lean, input);
            let t1 = InstructionCounter::now();
            tally.lean(counter.between(t0, t1), flags == out_flags);
            step += 1;
        }
        tally.stack_of(mark);
    }
    tally.report(name)
}

/// Counts one call of `f(arg)`; `f` goes through `black_box`, so the call is opaque and stays
/// between the two reads of the counter.
#[inline(always)]
fn count<A, R>(counter: &InstructionCounter, f: fn(A) -> R, arg: A) -> u32 {
    let f = black_box(f);
    let arg = black_box(arg);
    let t0 = InstructionCounter::now();
    let r = f(arg);
    let t1 = InstructionCounter::now();
    black_box(r);
    counter.between(t0, t1)
}

fn empty_call(x: f32) -> f32 {
    x
}
fn atan(x: f32) -> f32 {
    x.atan()
}
fn ln(x: f32) -> f32 {
    x.ln()
}
fn sqrt(x: f32) -> f32 {
    Real::sqrt(x)
}
fn cos(x: f32) -> f32 {
    Real::cos(x)
}
fn divide((a, b): (f32, f32)) -> f32 {
    a / b
}
fn table_exp(x: f32) -> (f32, f32) {
    internals::exp_with_derivative(x)
}
fn permittivity(i1: f32) -> (f32, f32) {
    black_box(Permittivity::<f32>::paper_quasi_static()).relative_with_derivative(i1)
}
fn kinematics(stretch: f32) -> deg_core::Kinematics<f32> {
    Loading::Equibiaxial.kinematics(stretch)
}
fn viscous_rate((k, lv): (&deg_core::Kinematics<f32>, f32)) -> (f32, f32) {
    Loading::Equibiaxial.viscous_rate(0.0225, k, lv)
}
fn next_input(d: &mut PaperDrive<f32>) -> StepInput<f32> {
    d.next_input()
}

/// Single calls of the pieces of a step, with arguments typical of the paper's case. Each
/// count includes a call and return (`empty_call`).
fn pieces(counter: &InstructionCounter) {
    let report = |name: &str, n: u32| hprintln!("piece={} instructions={}", name, n);
    report("empty_call", count(counter, empty_call, -0.3));
    report("atanf", count(counter, atan, -0.3));
    report("logf", count(counter, ln, 2.7));
    report("sqrtf", count(counter, sqrt, 2.7));
    report("cosf", count(counter, cos, 2.7));
    report("f32_div", count(counter, divide, (2.7, -0.3)));
    report("exp_table", count(counter, table_exp, 1.5));
    report("permittivity_ve", count(counter, permittivity, 12.0));
    report("kinematics_equibiaxial", count(counter, kinematics, 3.0));
    let k = Loading::Equibiaxial.kinematics(3.0f32);
    report("viscous_rate", count(counter, viscous_rate, (&k, 2.9)));
    let mut d = PaperDrive::<f32>::paper(STEPS_PER_CYCLE);
    report("drive_next_input", count(counter, next_input, &mut d));
}
