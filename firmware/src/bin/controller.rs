//! The harvesting controller in the loop (docs/control.md): the VE model (f32, constant
//! breakdown strength 100 MV/m) stepped every 1 ms on a generated sea ([`Sea`], 16 components,
//! seed 5) until 300 cycles have closed, the priming voltage chosen at each cycle boundary by
//! `Controller<f32, 128>` with its default settings. Run under QEMU with `-icount shift=7`
//! (see the crate docs); without it the calibration line says `exact=false` and the image
//! exits with status 1.
//!
//! What is counted: per control step, `Generator::advance` plus `Controller::observe` on the
//! steps without a decision; per decision, `Controller::observe` at a boundary or at a crest
//! revision (the replays of every candidate). The stack is that of a boundary's decision
//! (painted below the loop before each one).
//!
//! Output, one `key=value` record a line:
//! - `calibration empty_region=… nop100=… exact=…`
//! - `controller steps=… cycles=… decisions=… hash=… flags_seen=…`: the FNV-1a hash of every
//!   step's applied voltage and flags, every decision's voltage, flags and look-ahead steps,
//!   and every closed cycle's E_in and E_out (bits);
//! - `energies e_in_j=… e_out_j=…`: the whole run's window (bits);
//! - `decision instructions_max=… instructions_mean=… max_at=… lookahead_steps_max=…`;
//! - `step instructions_max=… instructions_mean=…`;
//! - `stack decision_bytes=… saturated=…`.
//!
//! tests/mcu/controller.rs runs the same loop on the host, statement for statement, and compares.
#![no_std]
#![no_main]

use cortex_m_rt::entry;
use cortex_m_semihosting::hprintln;
use deg_core::{
    Breakdown, ControlSettings, Controller, Decision, Flags, Generator, InitialState, Params, Sea,
    SeaSettings, StepInput, HASH_SEED,
};
use deg_firmware::{exit, InstructionCounter, StackMark, FAIL, PASS, SETUP_ERROR};
use panic_semihosting as _;

/// Control step, s.
const DT_S: f32 = 1.0e-3;
/// Cycles to run.
const CYCLES: u32 = 300;
/// Bound on the steps (an hour of sea), should the cycle detector close fewer cycles.
const MAX_STEPS: u32 = 3_600_000;
/// Seed of the sea (not one of the design seeds of docs/control.md).
const SEED: u64 = 5;
/// Stretch samples the controller keeps of a cycle (as `deg control`).
const MEMORY: usize = 128;
/// Bytes of stack painted below the loop before a decision.
const PAINT_DEPTH: usize = 32 * 1024;

/// One observation, not inlined into the loop, so that its whole frame (the model's copy of
/// each replay) lies below the loop's stack pointer and is measured.
#[inline(never)]
fn observe_once(
    control: &mut Controller<f32, MEMORY>,
    model: &Generator<f32, 1>,
    flags: Flags,
) -> Option<Decision<f32>> {
    control.observe(model, flags)
}

/// FNV-1a of a 32-bit word into `h`.
fn mix(mut h: u64, word: u32) -> u64 {
    for byte in word.to_le_bytes() {
        h ^= byte as u64;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

/// The instruction and stack figures of the loop, apart from what the host repeats.
struct Counts {
    decision_max: u32,
    decision_total: u64,
    decision_max_at: u32,
    lookahead_max: u32,
    step_max: u32,
    step_total: u64,
    stack: usize,
    saturated: bool,
}

impl Counts {
    const NONE: Counts = Counts {
        decision_max: 0,
        decision_total: 0,
        decision_max_at: 0,
        lookahead_max: 0,
        step_max: 0,
        step_total: 0,
        stack: 0,
        saturated: false,
    };

    /// A decision (the `decisions`-th) that took `observe` instructions.
    fn decision(&mut self, d: &Decision<f32>, observe: u32, decisions: u32) {
        self.decision_total += observe as u64;
        if observe > self.decision_max {
            (self.decision_max, self.decision_max_at) = (observe, decisions);
        }
        self.lookahead_max = self.lookahead_max.max(d.lookahead_steps);
    }

    /// A control step without a decision that took `instructions`.
    fn plain_step(&mut self, instructions: u32) {
        self.step_max = self.step_max.max(instructions);
        self.step_total += instructions as u64;
    }

    /// The stack a decision used, read from its mark.
    fn stack_of(&mut self, mark: StackMark) {
        self.stack = self.stack.max(mark.used());
        self.saturated |= mark.used() >= mark.depth();
    }
}

/// What the loop leaves: the figures the host compares and the counts it does not.
struct Run {
    steps: u32,
    decisions: u32,
    hash: u64,
    seen: Flags,
    counts: Counts,
}

impl Run {
    const START: Run = Run {
        steps: 0,
        decisions: 0,
        hash: HASH_SEED,
        seen: Flags::NONE,
        counts: Counts::NONE,
    };
}

#[entry]
fn main() -> ! {
    let core = cortex_m::Peripherals::take().expect("first take");
    let counter = InstructionCounter::new(core.SYST);
    hprintln!(
        "calibration empty_region={} nop100={} exact={}",
        counter.empty_region(),
        counter.nop100_instructions(),
        counter.calibrated()
    );
    let mut sea = Sea::<f32, 16>::new(SeaSettings::default(), SEED, DT_S as f64);
    let mut params = Params::<f32, 1>::paper_ve();
    params.options.breakdown = Breakdown::constant(100.0e6);
    let settings = ControlSettings::default_for_step(DT_S);
    let stretch0 = sea.stretch();
    let model = Generator::new(params, InitialState::relaxed(stretch0));
    let control = Controller::<f32, MEMORY>::new(settings, stretch0);
    let (mut model, mut control) = match (model, control) {
        (Ok(m), Ok(c)) => (m, c),
        (Err(e), _) | (_, Err(e)) => {
            hprintln!("error=invalid parameter {}", e.name());
            exit(SETUP_ERROR)
        }
    };
    let run = run_loop(&counter, &mut sea, &mut model, &mut control);
    let ok = report(&run, &model) && counter.calibrated();
    hprintln!("result={}", if ok { "pass" } else { "fail" });
    exit(if ok { PASS } else { FAIL })
}

/// The control loop that tests/mcu/controller.rs repeats on the host, statement for
/// statement, with the counters around `advance` and `observe`.
fn run_loop(
    counter: &InstructionCounter,
    sea: &mut Sea<f32, 16>,
    model: &mut Generator<f32, 1>,
    control: &mut Controller<f32, MEMORY>,
) -> Run {
    let mut run = Run::START;
    while model.cycles().completed() < CYCLES && run.steps < MAX_STEPS {
        let load = control.apply_load(model);
        let battery_v = control.voltage();
        let input = StepInput {
            stretch: sea.advance(),
            battery_v,
            dt_s: DT_S,
        };
        let t0 = InstructionCounter::now();
        let flags = model.advance(input);
        let t1 = InstructionCounter::now();
        let boundary = flags.contains(Flags::CYCLE_CLOSED);
        let mark = if boundary {
            Some(StackMark::paint(PAINT_DEPTH))
        } else {
            None
        };
        let t2 = InstructionCounter::now();
        let decision = observe_once(control, model, flags);
        let t3 = InstructionCounter::now();
        run.steps += 1;
        run.seen |= flags;
        run.hash = mix(mix(run.hash, battery_v.to_bits()), flags.bits() as u32);
        run.hash = mix(run.hash, load.to_bits());
        let advance = counter.between(t0, t1);
        let observe = counter.between(t2, t3);
        if let Some(mark) = mark {
            run.counts.stack_of(mark);
        }
        match decision {
            Some(d) => {
                run.decisions += 1;
                run.counts.decision(&d, observe, run.decisions);
                run.hash = mix(mix(run.hash, d.voltage_v.to_bits()), d.flags.0 as u32);
                run.hash = mix(run.hash, d.lookahead_steps);
            }
            None => run.counts.plain_step(advance + observe),
        }
        if boundary {
            if let Some(c) = model.cycles().last() {
                run.hash = mix(
                    mix(run.hash, c.energies.e_in.to_bits()),
                    c.energies.e_out.to_bits(),
                );
            }
        }
    }
    run
}

/// Prints the records of the crate docs; true when the run closed its cycles on an unsaturated
/// stack.
fn report(run: &Run, model: &Generator<f32, 1>) -> bool {
    let cycles = model.cycles().completed();
    hprintln!(
        "controller steps={} cycles={} decisions={} hash={:#018x} flags_seen={:#06x}",
        run.steps,
        cycles,
        run.decisions,
        run.hash,
        run.seen.bits()
    );
    let e = model.window();
    hprintln!(
        "energies e_in_j={:#010x} e_out_j={:#010x}",
        e.e_in.to_bits(),
        e.e_out.to_bits()
    );
    let c = &run.counts;
    let plain_steps = (run.steps - run.decisions).max(1) as u64;
    hprintln!(
        "decision instructions_max={} instructions_mean={} max_at={} lookahead_steps_max={}",
        c.decision_max,
        c.decision_total / run.decisions.max(1) as u64,
        c.decision_max_at,
        c.lookahead_max
    );
    hprintln!(
        "step instructions_max={} instructions_mean={}",
        c.step_max,
        (c.step_total + plain_steps / 2) / plain_steps
    );
    hprintln!("stack decision_bytes={} saturated={}", c.stack, c.saturated);
    cycles == CYCLES && !c.saturated
}
