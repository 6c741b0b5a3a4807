//! What the deg firmware images share: semihosting exit with a status, an exact instruction
//! counter (SysTick under QEMU's `-icount`), and stack painting.
//!
//! This crate deliberately does not use deg-core: the `baseline` image is built from it alone,
//! so that the core's flash is the size of the `paper` image minus the size of `baseline`.
//!
//! # Counting instructions
//! QEMU models no cycles (DWT's cycle counter reads 0), but with `-icount shift=7` every guest
//! instruction advances virtual time by 2^7 ns = 128 ns, and SysTick on the mps2-an386's 25 MHz
//! core clock counts 40 ns ticks, so 3.2 ticks per instruction. The number of instructions
//! between two reads of SysTick is round(ticks / 3.2) minus the reads' own cost; this is exact
//! and repeatable. SysTick is 24 bits wide: a region must stay under ~5 M instructions.
//! Without `-icount` SysTick follows host time: [`InstructionCounter::calibrated`] detects that.
//!
//! On silicon, instructions are not cycles (VDIV/VSQRT take 14 cycles, loads 2, branches
//! 1–3): use DWT.CYCCNT there. The counts here are for budgets and regressions.
#![no_std]

use core::arch::asm;
use cortex_m::peripheral::syst::SystClkSource;
use cortex_m::peripheral::SYST;

/// The exit status of a run that passed.
pub const PASS: u32 = 0;
/// The exit status of a run whose result is wrong (a check failed).
pub const FAIL: u32 = 1;
/// The exit status of a run that could not start (e.g. invalid parameters).
pub const SETUP_ERROR: u32 = 2;

/// Ends the program with `code` as QEMU's exit status (semihosting SYS_EXIT_EXTENDED,
/// ADP_Stopped_ApplicationExit with the code as subcode; `debug::exit` knows only 0 and 1).
pub fn exit(code: u32) -> ! {
    const SYS_EXIT_EXTENDED: usize = 0x20;
    const ADP_STOPPED_APPLICATION_EXIT: usize = 0x2_0026;
    let block = [ADP_STOPPED_APPLICATION_EXIT, code as usize];
    // SAFETY: a valid semihosting call with a valid parameter block.
    unsafe {
        cortex_m_semihosting::syscall(SYS_EXIT_EXTENDED, &block);
    }
    loop {
        cortex_m::asm::nop();
    }
}

/// SysTick mask: the counter is 24 bits wide.
const SYSTICK_MASK: u32 = 0x00FF_FFFF;

/// Instructions between two SysTick reads, under QEMU's `-icount shift=7`.
pub struct InstructionCounter {
    _syst: SYST,
    /// Instructions counted by an empty region (the second read itself).
    empty: u32,
    /// Ticks that 100 NOPs gave (should be 320 ± 1).
    nop100_ticks: u32,
}

impl InstructionCounter {
    /// Starts SysTick free-running on the core clock and calibrates the empty region.
    pub fn new(mut syst: SYST) -> Self {
        syst.disable_interrupt();
        syst.set_clock_source(SystClkSource::Core);
        syst.set_reload(SYSTICK_MASK);
        syst.clear_current();
        syst.enable_counter();
        let mut counter = InstructionCounter {
            _syst: syst,
            empty: 0,
            nop100_ticks: 0,
        };
        let mut empty = u32::MAX;
        for _ in 0..16 {
            let t0 = Self::now();
            let t1 = Self::now();
            empty = empty.min(Self::to_instructions(ticks(t0, t1)));
        }
        counter.empty = empty;
        let t0 = Self::now();
        nop100();
        let t1 = Self::now();
        counter.nop100_ticks = ticks(t0, t1);
        counter
    }

    /// The raw SysTick value (counts down).
    #[inline(always)]
    pub fn now() -> u32 {
        SYST::get_current()
    }

    /// Net instructions between two reads `start` and `end` of [`InstructionCounter::now`].
    #[inline(always)]
    pub fn between(&self, start: u32, end: u32) -> u32 {
        Self::to_instructions(ticks(start, end)).saturating_sub(self.empty)
    }

    /// round(ticks / 3.2).
    #[inline(always)]
    fn to_instructions(ticks: u32) -> u32 {
        (ticks * 5 + 8) / 16
    }

    /// Instructions the empty region counts (subtracted by [`InstructionCounter::between`]).
    pub fn empty_region(&self) -> u32 {
        self.empty
    }

    /// Ticks for 100 NOPs in an inline-asm block (320 ± 1 under `-icount shift=7`).
    pub fn nop100_ticks(&self) -> u32 {
        self.nop100_ticks
    }

    /// Net instructions counted for 100 NOPs: exactly 100 when the counter is exact.
    pub fn nop100_instructions(&self) -> u32 {
        Self::to_instructions(self.nop100_ticks).saturating_sub(self.empty)
    }

    /// `true` when 100 NOPs count as exactly 100 instructions (QEMU runs with `-icount shift=7`).
    pub fn calibrated(&self) -> bool {
        self.nop100_instructions() == 100
    }
}

/// SysTick ticks elapsed from `start` to `end` (it counts down, modulo 2^24).
#[inline(always)]
fn ticks(start: u32, end: u32) -> u32 {
    start.wrapping_sub(end) & SYSTICK_MASK
}

#[inline(always)]
fn nop100() {
    // SAFETY: NOPs only.
    unsafe {
        asm!(
            ".rept 100",
            "nop",
            ".endr",
            options(nomem, nostack, preserves_flags)
        );
    }
}

/// The word cortex-m-rt's `paint-stack` fills the stack with at reset.
pub const STACK_PAINT: u32 = 0xCCCC_CCCC;

extern "C" {
    /// Lowest address of the stack (cortex-m-rt's link.x: end of statically allocated RAM).
    static _stack_end: u32;
    /// Highest address of the stack (its initial SP).
    static _stack_start: u32;
}

fn stack_end() -> usize {
    (&raw const _stack_end) as usize
}

fn stack_start() -> usize {
    (&raw const _stack_start) as usize
}

/// A painted stretch of free stack just below the stack pointer of the code that painted it.
///
/// Code called after [`StackMark::paint`], whose frames lie below that stack pointer, scrubs
/// the paint; [`StackMark::used`] finds how deep it went.
#[derive(Clone, Copy, Debug)]
pub struct StackMark {
    sp: usize,
    start: usize,
}

impl StackMark {
    /// Paints the `depth` bytes below the current stack pointer (at most down to the end of
    /// the stack) with [`STACK_PAINT`], in registers only, so that the painting itself touches
    /// no stack.
    #[inline(always)]
    pub fn paint(depth: usize) -> StackMark {
        let sp: usize;
        // SAFETY: reads SP only.
        unsafe {
            asm!("mov {}, sp", out(reg) sp, options(nomem, nostack, preserves_flags));
        }
        let start = sp.saturating_sub(depth & !3).max(stack_end());
        // SAFETY: writes only the words in [start, sp), which no live frame uses (no interrupt
        // handler runs: SysTick's interrupt stays disabled).
        unsafe {
            asm!(
                "2:",
                "cmp {p}, {end}",
                "bhs 3f",
                "str {v}, [{p}], #4",
                "b 2b",
                "3:",
                p = inout(reg) start => _,
                end = in(reg) sp,
                v = in(reg) STACK_PAINT,
                options(nostack)
            );
        }
        StackMark { sp, start }
    }

    /// Bytes below the mark's stack pointer used since it was painted; equal to the painted
    /// depth when all of it was used (then the true figure may be larger).
    pub fn used(&self) -> usize {
        self.sp - lowest_scrubbed(self.start, self.sp)
    }

    /// Bytes painted: [`StackMark::used`] cannot report more.
    pub fn depth(&self) -> usize {
        self.sp - self.start
    }
}

/// Lowest address in [from, limit) whose paint was scrubbed (limit if none).
fn lowest_scrubbed(from: usize, limit: usize) -> usize {
    let mut p = from;
    while p < limit {
        // SAFETY: an aligned word of the stack region.
        if unsafe { core::ptr::read_volatile(p as *const u32) } != STACK_PAINT {
            return p;
        }
        p += 4;
    }
    limit
}

/// Bytes of stack the whole program used so far (against the paint of the reset handler).
pub fn stack_used_total() -> usize {
    stack_start() - lowest_scrubbed(stack_end(), stack_start())
}

/// Size of the stack region, bytes.
pub fn stack_size() -> usize {
    stack_start() - stack_end()
}
