//! The core's inputs on the step grid t_k = k·dt: the excitation evaluated in f64 at each step
//! end and rounded to the core's precision, a chunk of steps at a time, or read from a table of
//! one period when the excitation has one on the grid ([`Excitation::step_period`]), so that a
//! periodic drive costs one evaluation per step of its first period only.

use crate::signal::Excitation;
use deg_core::{Real, StepInput};

/// Steps whose inputs are evaluated together before they are stepped (without a table).
const CHUNK: u64 = 256;

/// The inputs of a run, handed out a chunk at a time.
pub(crate) struct StepInputs<'a, T: Real> {
    excitation: &'a dyn Excitation,
    dt_s: f64,
    /// The inputs of steps `from` … `from + table.len() − 1` (empty without a period).
    table: Vec<StepInput<T>>,
    /// The first tabulated step (u64::MAX without a table).
    from: u64,
    /// The last chunk evaluated without the table.
    scratch: Vec<StepInput<T>>,
}

impl<'a, T: Real> StepInputs<'a, T> {
    /// The inputs of a run of `steps` steps of `dt_s` seconds. A period is tabulated only when
    /// the run goes past its first repetition (otherwise each input is needed once anyway).
    pub(crate) fn new(excitation: &'a dyn Excitation, dt_s: f64, steps: u64) -> Self {
        let mut inputs = StepInputs {
            excitation,
            dt_s,
            table: Vec::new(),
            from: u64::MAX,
            scratch: Vec::with_capacity(CHUNK as usize),
        };
        if let Some(p) = excitation.step_period(dt_s) {
            if p.from.saturating_add(p.steps) < steps {
                inputs.table = (p.from..p.from + p.steps).map(|k| inputs.at(k)).collect();
                inputs.from = p.from;
            }
        }
        inputs
    }

    /// The input of step k: the excitation at t = k·dt, rounded to T.
    pub(crate) fn at(&self, k: u64) -> StepInput<T> {
        evaluate(self.excitation, self.dt_s, k)
    }

    /// The inputs of steps `first`, `first` + 1, … up to `last` at most (≥ `first`): at least
    /// one, fewer where the table wraps or a chunk ends.
    pub(crate) fn chunk(&mut self, first: u64, last: u64) -> &[StepInput<T>] {
        if first >= self.from {
            let period = self.table.len() as u64;
            let i = (first - self.from) % period;
            let len = (last - first + 1).min(period - i);
            return &self.table[i as usize..(i + len) as usize];
        }
        let last = last.min(first + CHUNK - 1).min(self.from - 1);
        let (excitation, dt_s) = (self.excitation, self.dt_s);
        self.scratch.clear();
        self.scratch
            .extend((first..=last).map(|k| evaluate(excitation, dt_s, k)));
        &self.scratch
    }
}

impl<T: Real> StepInputs<'_, T> {
    /// The tabulated period: its first step, its length in steps and the stretch's swing
    /// max − min over it; `None` without a table.
    pub(crate) fn period_swing(&self) -> Option<(u64, u64, T)> {
        let first = self.table.first()?;
        let (lo, hi) = self
            .table
            .iter()
            .fold((first.stretch, first.stretch), |(lo, hi), i| {
                (lo.min(i.stretch), hi.max(i.stretch))
            });
        Some((self.from, self.table.len() as u64, hi - lo))
    }
}

fn evaluate<T: Real>(excitation: &dyn Excitation, dt_s: f64, k: u64) -> StepInput<T> {
    let t = k as f64 * dt_s;
    StepInput {
        stretch: T::from_f64(excitation.stretch(t)),
        battery_v: T::from_f64(excitation.battery_v(t)),
        dt_s: T::from_f64(dt_s),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::signal::CosineExcitation;

    fn all(inputs: &mut StepInputs<'_, f64>, steps: u64) -> Vec<StepInput<f64>> {
        let mut out = vec![inputs.at(0)];
        while (out.len() as u64) <= steps {
            let first = out.len() as u64;
            out.extend_from_slice(inputs.chunk(first, steps));
        }
        out
    }

    #[test]
    fn the_table_repeats_the_first_period_and_differs_from_the_cosine_by_rounding() {
        let drive = CosineExcitation::paper(3.0, 0.5, 1.0, 1000.0);
        let steps = 201_000;
        let p = drive.step_period(1e-3).unwrap();
        assert_eq!((p.steps, p.from), (1000, 500));
        let tabulated = all(&mut StepInputs::new(&drive, 1e-3, steps), steps);
        assert_eq!(tabulated.len(), steps as usize + 1);
        let mut worst: f64 = 0.0;
        for (k, input) in tabulated.iter().enumerate() {
            let direct: StepInput<f64> = evaluate(&drive, 1e-3, k as u64);
            if k < 1500 {
                assert_eq!(*input, direct, "step {k} is evaluated, not read");
            } else {
                let period = &tabulated[500 + (k - 500) % 1000];
                assert_eq!(input, period, "step {k}");
                assert_eq!(input.battery_v, direct.battery_v);
                worst = worst.max((input.stretch - direct.stretch).abs());
            }
        }
        // 2π·f·t near t = 201 s carries ~2.8e-13 rad of rounding, times Λ = 0.5.
        assert!(worst > 0.0 && worst < 1e-12, "{worst:e}");
    }

    #[test]
    fn a_drive_without_a_whole_period_is_evaluated_at_every_step() {
        let drive = CosineExcitation::paper(3.0, 0.5, 0.7, 1000.0);
        assert_eq!(drive.step_period(1e-3), None);
        let mut inputs = StepInputs::<f64>::new(&drive, 1e-3, 10_000);
        for (first, got) in [(1, 256), (9_900, 101)] {
            let chunk = inputs.chunk(first, 10_000).to_vec();
            assert_eq!(chunk.len(), got);
            for (i, input) in chunk.iter().enumerate() {
                assert_eq!(*input, evaluate(&drive, 1e-3, first + i as u64));
            }
        }
    }
}
