//! Runs the fixed-step core on a [`Request`], dispatching at run time to the compiled branch
//! count N (0 … 8 Maxwell branches; 0 = HYP) and precision (f32, f64).
//!
//! The excitation is evaluated in f64 at the step ends t_k = k·dt (a trace through its PCHIP
//! interpolant) and rounded to the core's precision, a chunk of steps at a time. The inner loop
//! does no allocation except to store a requested sample or a closed cycle, builds a step's
//! full output only when a grid samples it, and touches the progress bar once per 16 384 steps.

use crate::balance::Scheme;
use crate::engine::Precision;
use crate::error::{HostError, InternalError};
use crate::progress::Progress;
use crate::record::Sample;
use crate::request::{Grid, Outcome, Request};
use deg_core::{Flags, Generator, InitialState, Margins, Real, StepInput, StepOutput};

/// The largest branch count the dispatcher supports.
pub const MAX_BRANCHES: usize = 8;

/// Status bits counted per step (everything but CONDUCTING and CYCLE_CLOSED, which are normal).
const COUNTED: u16 = !(Flags::CONDUCTING.bits() | Flags::CYCLE_CLOSED.bits());

const PROGRESS_STRIDE: u64 = 1 << 14;

/// Steps whose inputs are evaluated together before they are stepped.
const CHUNK: u64 = 256;

/// Runs the request on the core in `precision`.
pub fn run(
    request: &Request<'_>,
    precision: Precision,
    progress: &Progress,
) -> Result<Outcome, HostError> {
    request.check()?;
    crate::finite::check_scales(request.spec)?;
    let outcome = run_dispatched(request, precision, progress)?;
    crate::finite::check_outcome(&outcome, request.spec)?;
    crate::balance::check_outcome(&outcome, request.spec, Scheme::Core(precision))?;
    Ok(outcome)
}

/// [`run`] on the compiled (T, N) of the request's precision and branch count.
fn run_dispatched(
    request: &Request<'_>,
    precision: Precision,
    progress: &Progress,
) -> Result<Outcome, HostError> {
    macro_rules! dispatch {
        ($t:ty; $($n:literal)*) => {
            match request.spec.branches.len() {
                $($n => run_typed::<$t, $n>(request, progress),)*
                n => Err(HostError::TooManyBranches {
                    branches: n,
                    max: MAX_BRANCHES,
                }),
            }
        };
    }
    match precision {
        Precision::F64 => dispatch!(f64; 0 1 2 3 4 5 6 7 8),
        Precision::F32 => dispatch!(f32; 0 1 2 3 4 5 6 7 8),
    }
}

/// The window events as (step, is_start), ends before starts at the same step, and the first
/// one to handle (a window from t = 0 needs no start: the model's window starts empty).
fn window_events(request: &Request<'_>) -> (Vec<(u64, bool)>, usize) {
    let mut events: Vec<(u64, bool)> = request
        .windows
        .iter()
        .flat_map(|w| [(w.start, true), (w.end, false)])
        .collect();
    events.sort_by_key(|&(k, start)| (k, start));
    let first = events.iter().take_while(|&&e| e == (0, true)).count();
    (events, first)
}

/// The inputs of steps `first..=last` (the excitation at t = k·dt).
fn fill_inputs<T: Real>(
    inputs: &mut Vec<StepInput<T>>,
    request: &Request<'_>,
    (first, last): (u64, u64),
    dt: T,
) {
    let excitation = request.excitation;
    inputs.clear();
    inputs.extend((first..=last).map(|k| {
        let t = k as f64 * request.dt_s;
        StepInput {
            stretch: T::from_f64(excitation.stretch(t)),
            battery_v: T::from_f64(excitation.battery_v(t)),
            dt_s: dt,
        }
    }));
}

/// The run for one compiled (T, N): the inputs of a chunk of steps are evaluated first (the
/// excitation's arithmetic apart from the step's dependent chain), then the chunk goes through
/// [`Generator::run`], which builds a full output only for the steps a grid samples. Chunks end
/// at window events, which need the model between steps.
fn run_typed<T: Real, const N: usize>(
    request: &Request<'_>,
    progress: &Progress,
) -> Result<Outcome, HostError> {
    let params = request
        .spec
        .to_params::<T, N>()
        .ok_or(InternalError::BranchDispatch)?;
    let excitation = request.excitation;
    let mut initial = InitialState::relaxed(T::from_f64(excitation.stretch(0.0)));
    initial.battery_v = T::from_f64(excitation.battery_v(0.0));
    let mut model: Generator<T, N> = Generator::new(params, initial)?;

    let mut recorder = Recorder::new(&request.grids);
    recorder.offer(0, 0.0, &model.output_now(), &model.margins());
    let (events, mut next_event) = window_events(request);
    let mut windows = Vec::with_capacity(request.windows.len());
    let mut cycles = Vec::new();
    let mut flag_counts = [0u64; 16];
    let dt = T::from_f64(request.dt_s);
    let mut inputs = Vec::with_capacity(CHUNK as usize);
    progress.start(request.steps, "core");
    let mut first = 1;
    while first <= request.steps {
        let event_step = events.get(next_event).map_or(u64::MAX, |e| e.0);
        let last = (first + CHUNK - 1)
            .min(request.steps)
            .min(event_step.max(first));
        fill_inputs(&mut inputs, request, (first, last), dt);
        let mut k = first;
        model.run(inputs.iter().copied(), |g, flags| {
            let bits = flags.bits() & COUNTED;
            if bits != 0 {
                count_bits(&mut flag_counts, bits);
            }
            if request.cycles && flags.contains(Flags::CYCLE_CLOSED) {
                if let Some(c) = g.cycles().last() {
                    cycles.push(c.to_f64());
                }
            }
            if k >= recorder.next {
                recorder.offer(k, k as f64 * request.dt_s, &g.output_now(), &g.margins());
            }
            k += 1;
        });
        while next_event < events.len() && events[next_event].0 == last {
            if events[next_event].1 {
                model.reset_window();
            } else {
                windows.push(model.take_window().to_f64());
            }
            next_event += 1;
        }
        if last / PROGRESS_STRIDE != (first - 1) / PROGRESS_STRIDE {
            progress.set(last);
        }
        first = last + 1;
    }
    progress.finish();
    Ok(Outcome {
        samples: recorder.samples,
        windows,
        cycles,
        flag_counts,
        steps: request.steps,
    })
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{ModelSpec, PaperModel};
    use crate::request::StepRange;
    use crate::signal::CosineExcitation;

    fn request<'a>(spec: &'a ModelSpec, exc: &'a CosineExcitation, steps: u64) -> Request<'a> {
        Request {
            spec,
            excitation: exc,
            dt_s: 1e-3,
            steps,
            windows: vec![
                StepRange {
                    start: 0,
                    end: 1000,
                },
                StepRange {
                    start: 1000,
                    end: 2000,
                },
            ],
            grids: vec![
                Grid {
                    start: 0,
                    end: steps,
                    every: 500,
                },
                Grid {
                    start: 1990,
                    end: 2000,
                    every: 1,
                },
            ],
            cycles: true,
        }
    }

    #[test]
    fn matches_a_hand_written_loop() {
        let spec = ModelSpec::paper(PaperModel::Vc);
        let exc = CosineExcitation::paper(3.0, 0.5, 1.0, 1000.0);
        let out = run(
            &request(&spec, &exc, 3000),
            Precision::F64,
            &Progress::hidden(),
        )
        .unwrap();
        let p = spec.to_params::<f64, 1>().unwrap();
        let mut g: Generator<f64, 1> = Generator::new(p, InitialState::relaxed(2.5)).unwrap();
        use crate::signal::Excitation;
        for k in 1..=2000u64 {
            let t = k as f64 * 1e-3;
            g.step(StepInput {
                stretch: exc.stretch(t),
                battery_v: exc.battery_v(t),
                dt_s: 1e-3,
            });
            if k == 1000 {
                g.reset_window();
            }
        }
        assert_eq!(out.windows[1], g.window());
        assert_eq!(out.samples[0].len(), 7);
        assert_eq!(out.samples[1].len(), 11);
        assert_eq!(out.samples[1][10].t, 2.0);
        assert_eq!(out.samples[1][10].phi_c_v, g.output_now().phi_c_v);
        assert_eq!(
            out.cycles.len(),
            2,
            "minima at 1 s and 2 s close cycles 1 and 2"
        );
    }

    #[test]
    fn every_branch_count_and_precision_runs() {
        let exc = CosineExcitation::paper(3.0, 0.5, 1.0, 1000.0);
        for n in 0..=MAX_BRANCHES {
            let mut spec = ModelSpec::paper(PaperModel::Vc);
            spec.branches = vec![spec.branches[0]; n];
            for precision in [Precision::F32, Precision::F64] {
                let out = run(&request(&spec, &exc, 2000), precision, &Progress::hidden())
                    .unwrap_or_else(|e| panic!("N = {n}: {e}"));
                assert_eq!(out.samples[1][0].viscous_stretch.len(), n);
                assert!(out.windows[1].e_out > 0.0);
            }
        }
        let mut spec = ModelSpec::paper(PaperModel::Vc);
        spec.branches = vec![spec.branches[0]; MAX_BRANCHES + 1];
        assert!(run(
            &request(&spec, &exc, 2000),
            Precision::F64,
            &Progress::hidden()
        )
        .is_err());
    }
}
