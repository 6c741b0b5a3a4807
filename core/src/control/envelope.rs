//! The highest crests and lowest troughs of the last few cycles: what the controller plans the
//! coming one for.

use crate::real::Real;

/// Most cycles an envelope can cover.
pub const MAX_ENVELOPE_CYCLES: u8 = 16;

/// The shape of one recorded cycle's stroke, in stretch (dimensionless).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Stroke<T> {
    /// Rise from the cycle's start to its peak, λ_peak − λ(start).
    pub rise: T,
    /// Fall from the peak to the lowest stretch after it, λ_peak − λ_trough.
    pub fall: T,
    /// The lowest stretch after the peak, λ_trough.
    pub trough: T,
    /// Index of the peak sample in the recording.
    pub peak: usize,
}

/// The troughs λ_trough and crests λ_peak of the last `cycles` recorded cycles (a ring of at
/// most [`MAX_ENVELOPE_CYCLES`]), their lowest and highest.
///
/// The danger of a cycle lies at its trough: the charge taken at the peak is trapped once the
/// diode blocks, and the field E ∝ Q/λ² (docs/model.md §3) and the electrical stress that
/// takes the tension away grow as the membrane contracts. The next trough is not known; the
/// lowest of the last few is the controller's guess of how deep it may go. The crest sets how
/// much charge the cycle takes: the highest of the last few is the guess of how far the
/// membrane will stretch, so that the charge guard does not cut a large wave short.
#[derive(Clone, Copy, Debug)]
pub struct StrokeEnvelope<T> {
    troughs: [T; MAX_ENVELOPE_CYCLES as usize],
    crests: [T; MAX_ENVELOPE_CYCLES as usize],
    cycles: u8,
    next: u8,
    filled: u8,
}

impl<T: Real> StrokeEnvelope<T> {
    /// An empty envelope over the last `cycles` cycles (1 ..= [`MAX_ENVELOPE_CYCLES`],
    /// clamped).
    pub fn new(cycles: u8) -> Self {
        StrokeEnvelope {
            troughs: [T::ZERO; MAX_ENVELOPE_CYCLES as usize],
            crests: [T::ZERO; MAX_ENVELOPE_CYCLES as usize],
            cycles: cycles.clamp(1, MAX_ENVELOPE_CYCLES),
            next: 0,
            filled: 0,
        }
    }

    /// Records a closed cycle's stroke, dropping the oldest beyond `cycles`.
    pub fn push(&mut self, stroke: Stroke<T>) {
        if let Some(t) = self.troughs.get_mut(self.next as usize) {
            *t = stroke.trough;
        }
        if let Some(c) = self.crests.get_mut(self.next as usize) {
            *c = stroke.trough + stroke.fall;
        }
        self.next = (self.next + 1) % self.cycles;
        self.filled = (self.filled + 1).min(self.cycles);
    }

    /// The lowest trough recorded (`None` when empty).
    pub fn lowest(&self) -> Option<T> {
        let mut seen = self.troughs.iter().take(self.filled as usize).copied();
        let first = seen.next()?;
        Some(seen.fold(first, |a, b| a.min(b)))
    }

    /// The highest crest λ_peak = λ_trough + fall recorded (`None` when empty).
    pub fn highest(&self) -> Option<T> {
        let mut seen = self.crests.iter().take(self.filled as usize).copied();
        let first = seen.next()?;
        Some(seen.fold(first, |a, b| a.max(b)))
    }
}
