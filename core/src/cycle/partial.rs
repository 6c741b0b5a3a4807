//! The open cycle's sums: energies in blocks of steps, the extremes, the stretch range.

use super::StepExtremes;
use crate::energy::{Energies, EnergyAccumulator, EnergyScales};
use crate::real::Real;

/// Steps summed plainly before their block joins the compensated sums: a block of 16 loses at
/// most ~16 roundings of its own size, and the compensated add runs once per block, not per step.
const BLOCK: u32 = 16;

/// Per-cycle accumulation of what happened since the opening boundary.
/// The per-step fields first (`repr(C)`), the compensated sums of the flushed blocks last.
#[derive(Clone, Copy, Debug, Default)]
#[repr(C)]
pub(super) struct Partial<T> {
    /// Unscaled increments of the open block (see [`EnergyScales`]), all of one step length.
    pub(super) block: Energies<T>,
    /// The step length h of the open block, s (compared each step; its ½h is in the scales).
    pub(super) block_step_s: T,
    /// The factors of the open block.
    pub(super) block_scales: EnergyScales<T>,
    /// Steps in the open block (a full word: no narrowing on the step's path).
    pub(super) block_len: u32,
    pub(super) worst: StepExtremes<T>,
    pub(super) stretch_min: T,
    pub(super) stretch_max: T,
    pub(super) energies: EnergyAccumulator<T>,
}

impl<T: Real> Partial<T> {
    pub(super) fn empty() -> Self {
        Self {
            energies: EnergyAccumulator::new(),
            block: Energies::default(),
            block_step_s: T::ZERO,
            block_scales: EnergyScales::default(),
            block_len: 0,
            worst: StepExtremes::none(),
            stretch_min: T::MAX,
            stretch_max: -T::MAX,
        }
    }
    #[inline(always)]
    pub(super) fn add(
        &mut self,
        raw: Energies<T>,
        step_s: T,
        scales: &EnergyScales<T>,
        x: &StepExtremes<T>,
        stretch: T,
    ) {
        if self.block_step_s != step_s {
            self.start_block(step_s, scales);
        }
        self.block.accumulate(&raw);
        self.block_len += 1;
        if self.block_len >= BLOCK {
            self.flush();
        }
        self.worst.absorb(x);
        lower_to(&mut self.stretch_min, stretch);
        raise_to(&mut self.stretch_max, stretch);
    }
    /// Closes the open block and starts one with a new step length (rare: dt changed).
    #[cold]
    #[inline(never)]
    fn start_block(&mut self, step_s: T, scales: &EnergyScales<T>) {
        if self.block_len > 0 {
            self.flush();
        }
        self.block_step_s = step_s;
        self.block_scales = EnergyScales {
            half_step_s: T::from_f64(0.5) * step_s,
            ..*scales
        };
    }
    /// Scales the open block into the compensated sums.
    #[inline(never)]
    fn flush(&mut self) {
        self.energies.add(&self.block_scales.apply(&self.block));
        self.block = Energies::default();
        self.block_len = 0;
    }
    /// Folds the open block into the compensated sums, which then hold the part's total (the
    /// block is left as it is: the part is closed and only emptied after this), and returns
    /// their value in J: the operations of [`Partial::total`] and its value, in registers.
    #[inline(always)]
    pub(super) fn fold_block(&mut self) -> Energies<T> {
        let mut e = self.energies;
        e.add(&self.block_scales.apply(&self.block));
        self.energies = e;
        e.value()
    }
    /// The compensated total, the open block included.
    #[inline(never)]
    pub(super) fn total(&self) -> EnergyAccumulator<T> {
        let mut e = self.energies;
        e.add(&self.block_scales.apply(&self.block));
        e
    }
    pub(super) fn is_empty(&self) -> bool {
        self.worst.min_stress_pa == T::MAX
    }
    pub(super) fn merge(&mut self, o: &Self) {
        self.energies.merge(&o.total());
        self.worst = self.worst.worst(&o.worst);
        self.stretch_min = self.stretch_min.min(o.stretch_min);
        self.stretch_max = self.stretch_max.max(o.stretch_max);
    }
}

impl<T: Real> StepExtremes<T> {
    /// Makes each extreme the worse of its own and `o`'s (the smaller stress, the larger field
    /// and ratios, by [`Real::min`]/[`Real::max`]'s rule), storing only what changes: the one
    /// rule for a step joining its part and for parts merging.
    #[inline(always)]
    pub(super) fn absorb(&mut self, o: &Self) {
        lower_to(&mut self.min_stress_pa, o.min_stress_pa);
        raise_to(&mut self.field_v_per_m, o.field_v_per_m);
        raise_to(&mut self.field_ratio, o.field_ratio);
        raise_to(&mut self.instability, o.instability);
    }
}

/// `*slot = slot.min(x)` ([`Real::min`]: `x` unless `*slot < x`), written as a store that only
/// a new extreme makes: most steps set none, and a skipped store is cheaper than a select. The
/// negated comparison is meant: a NaN `*slot` takes `x`, as `Real::min` gives it.
#[allow(clippy::neg_cmp_op_on_partial_ord)]
#[inline(always)]
fn lower_to<T: Real>(slot: &mut T, x: T) {
    if !(*slot < x) {
        *slot = x;
    }
}

/// `*slot = slot.max(x)` ([`Real::max`]: `x` unless `*slot > x`), stored only when it changes.
#[allow(clippy::neg_cmp_op_on_partial_ord)]
#[inline(always)]
fn raise_to<T: Real>(slot: &mut T, x: T) {
    if !(*slot > x) {
        *slot = x;
    }
}
