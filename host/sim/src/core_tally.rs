//! What the core's run keeps of each step: the status bits counted, the closed cycles, and the
//! samples of each grid (a step's full output is built only when a grid samples it).

use crate::record::Sample;
use crate::request::{Grid, Outcome, Request};
use deg_core::{CycleSummary, Energies, Flags, Generator, Margins, Real, StepOutput};

/// Status bits counted per step (everything but CONDUCTING and CYCLE_CLOSED, which are normal).
const COUNTED: u16 = !(Flags::CONDUCTING.bits() | Flags::CYCLE_CLOSED.bits());

/// The per-step bookkeeping of a core run.
pub(crate) struct Tally {
    recorder: Recorder,
    want_cycles: bool,
    /// The bits that make a step need more than the test: COUNTED, and CYCLE_CLOSED when the
    /// cycles are wanted.
    watched: u16,
    cycles: Vec<CycleSummary<f64>>,
    flag_counts: [u64; 16],
    dt_s: f64,
}

impl Tally {
    pub(crate) fn new(request: &Request<'_>) -> Self {
        Tally {
            recorder: Recorder::new(&request.grids),
            want_cycles: request.cycles,
            watched: if request.cycles {
                COUNTED | Flags::CYCLE_CLOSED.bits()
            } else {
                COUNTED
            },
            cycles: Vec::new(),
            flag_counts: [0; 16],
            dt_s: request.dt_s,
        }
    }

    /// Offers the initial state (step 0) to the grids.
    pub(crate) fn start<T: Real, const N: usize>(&mut self, g: &Generator<T, N>) {
        self.recorder.offer(0, 0.0, &g.output_now(), &g.margins());
    }

    /// Counts the flags of a step and keeps the cycle it closed, the model just past it. The
    /// samples are the caller's ([`Tally::next_sample`], [`Tally::sample`]), so that the step
    /// loop does not test each step against the grids.
    #[inline]
    pub(crate) fn step<T: Real, const N: usize>(&mut self, g: &Generator<T, N>, flags: Flags) {
        // One test on the usual step: no counted bit, no cycle closed that is wanted.
        if flags.bits() & self.watched != 0 {
            self.rare_step(g, flags);
        }
    }

    #[inline(never)]
    fn rare_step<T: Real, const N: usize>(&mut self, g: &Generator<T, N>, flags: Flags) {
        count_bits(&mut self.flag_counts, flags.bits() & COUNTED);
        if self.want_cycles && flags.contains(Flags::CYCLE_CLOSED) {
            if let Some(c) = g.cycles().last() {
                self.cycles.push(c.to_f64());
            }
        }
    }

    /// The next step a grid samples (u64::MAX when none is left).
    pub(crate) fn next_sample(&self) -> u64 {
        self.recorder.next
    }

    /// Offers step `k`, the model just past it, to the grids.
    pub(crate) fn sample<T: Real, const N: usize>(&mut self, k: u64, g: &Generator<T, N>) {
        if k >= self.recorder.next {
            let t = k as f64 * self.dt_s;
            self.recorder.offer(k, t, &g.output_now(), &g.margins());
        }
    }

    /// The outcome of a run of `steps` steps with the windows' energies, and (if cycles were
    /// asked for) the model's unfinished cycles read at its end.
    pub(crate) fn outcome<T: Real, const N: usize>(
        self,
        g: &Generator<T, N>,
        windows: Vec<Energies<f64>>,
        steps: u64,
    ) -> Outcome {
        let unfinished =
            |c: Option<CycleSummary<T>>| c.filter(|_| self.want_cycles).map(|c| c.to_f64());
        Outcome {
            samples: self.recorder.samples,
            windows,
            head: unfinished(g.head_cycle()),
            open_cycle: unfinished(g.open_cycle()),
            cycles: self.cycles,
            flag_counts: self.flag_counts,
            steps,
        }
    }
}

#[inline]
fn count_bits(counts: &mut [u64; 16], mut bits: u16) {
    while bits != 0 {
        counts[bits.trailing_zeros() as usize] += 1;
        bits &= bits - 1;
    }
}

/// Collects the samples of each grid.
struct Recorder {
    grids: Vec<Grid>,
    /// Next step index per grid (u64::MAX when done).
    pending: Vec<u64>,
    /// The smallest of `pending`.
    next: u64,
    samples: Vec<Vec<Sample>>,
}

impl Recorder {
    fn new(grids: &[Grid]) -> Self {
        let pending: Vec<u64> = grids.iter().map(|g| g.start).collect();
        Recorder {
            grids: grids.to_vec(),
            next: pending.iter().copied().min().unwrap_or(u64::MAX),
            pending,
            samples: grids.iter().map(|g| Vec::with_capacity(g.len())).collect(),
        }
    }

    fn offer<T: Real, const N: usize>(
        &mut self,
        k: u64,
        t: f64,
        out: &StepOutput<T, N>,
        margins: &Margins<T>,
    ) {
        if k < self.next {
            return;
        }
        for ((g, pending), samples) in self
            .grids
            .iter()
            .zip(self.pending.iter_mut())
            .zip(self.samples.iter_mut())
        {
            if k == *pending {
                samples.push(sample(t, out, margins));
                *pending = match k.checked_add(g.every) {
                    Some(n) if n <= g.end => n,
                    _ => u64::MAX,
                };
            }
        }
        self.next = self.pending.iter().copied().min().unwrap_or(u64::MAX);
    }
}

/// A core output and the state's failure margins ([`Generator::margins`]) as a [`Sample`] at
/// time `t` (s; the grid time, exact in f64).
pub fn sample<T: Real, const N: usize>(
    t: f64,
    o: &StepOutput<T, N>,
    margins: &Margins<T>,
) -> Sample {
    Sample {
        t,
        stretch: o.stretch.to_f64(),
        battery_v: o.battery_v.to_f64(),
        phi_c_v: o.phi_c_v.to_f64(),
        node_v: o.node_v.to_f64(),
        charge_c: o.charge_c.to_f64(),
        capacitance_f: o.capacitance_f.to_f64(),
        i_diode_a: o.i_diode_a.to_f64(),
        i_load_a: o.i_load_a.to_f64(),
        i_rs_a: o.i_rs_a.to_f64(),
        stress_1_pa: o.stress_1_pa.to_f64(),
        stress_2_pa: o.stress_2_pa.to_f64(),
        viscous_stretch: o.viscous_stretch.iter().map(|v| v.to_f64()).collect(),
        margins: crate::failure::widen_margins(margins),
        flags: o.flags.bits(),
    }
}
