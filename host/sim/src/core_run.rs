//! Runs the fixed-step core on a [`Request`], dispatching at run time to the compiled branch
//! count N (0 … 8 Maxwell branches; 0 = HYP) and precision (f32, f64).
//!
//! The excitation is evaluated in f64 at the step ends t_k = k·dt (a trace through its PCHIP
//! interpolant) and rounded to the core's precision, a chunk of steps at a time, or read from a
//! table of one period when it has one on the grid ([`crate::signal::StepPeriod`]). The inner
//! loop does no allocation except to store a requested sample or a closed cycle, builds a step's
//! full output only when a grid samples it, and touches the progress bar once per 16 384 steps.

use crate::balance::Scheme;
pub use crate::core_tally::sample;
use crate::core_tally::Tally;
use crate::engine::Precision;
use crate::error::{HostError, InternalError};
use crate::progress::Progress;
use crate::request::{Outcome, Request};
use crate::step_inputs::StepInputs;
use deg_core::{Energies, Generator, InitialState, Real};

/// The largest branch count the dispatcher supports.
pub const MAX_BRANCHES: usize = 8;

const PROGRESS_STRIDE: u64 = 1 << 14;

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

/// The window events as (step, is_start), ends before starts at the same step, from the first
/// one to handle (a window from t = 0 needs no start: the model's window starts empty).
struct WindowEvents {
    events: Vec<(u64, bool)>,
    next: usize,
}

impl WindowEvents {
    fn new(request: &Request<'_>) -> Self {
        let mut events: Vec<(u64, bool)> = request
            .windows
            .iter()
            .flat_map(|w| [(w.start, true), (w.end, false)])
            .collect();
        events.sort_by_key(|&(k, start)| (k, start));
        let next = events.iter().take_while(|&&e| e == (0, true)).count();
        WindowEvents { events, next }
    }

    /// The step after which the next event happens (u64::MAX when none is left).
    fn next_step(&self) -> u64 {
        self.events.get(self.next).map_or(u64::MAX, |e| e.0)
    }

    /// Starts or closes the windows whose events fall on step `k`, the model just past it.
    fn handle<T: Real, const N: usize>(
        &mut self,
        k: u64,
        model: &mut Generator<T, N>,
        windows: &mut Vec<Energies<f64>>,
    ) {
        while let Some(&(_, start)) = self.events.get(self.next).filter(|e| e.0 == k) {
            if start {
                model.reset_window();
            } else {
                windows.push(model.take_window().to_f64());
            }
            self.next += 1;
        }
    }
}

/// The run for one compiled (T, N): the inputs of a chunk of steps are evaluated first (the
/// excitation's arithmetic apart from the step's dependent chain) or read from the drive's table
/// of one period ([`StepInputs`]), then the chunk goes through [`Generator::run`], or through
/// [`Generator::run_unaccounted`] in a warm-up whose energies nobody reads (`warm_up`). Chunks end at
/// window events and at the steps a grid samples, which need the model between steps, so a full
/// output is built only for a sampled step and the step loop tests no step against the grids.
fn run_typed<T: Real, const N: usize>(
    request: &Request<'_>,
    progress: &Progress,
) -> Result<Outcome, HostError> {
    let params = request
        .spec
        .to_params::<T, N>()
        .ok_or(InternalError::BranchDispatch)?;
    let mut inputs = StepInputs::<T>::new(request.excitation, request.dt_s, request.steps);
    let start = inputs.at(0);
    let mut initial = InitialState::relaxed(start.stretch);
    initial.battery_v = start.battery_v;
    let mut model: Generator<T, N> = Generator::new(params, initial)?;
    let mut tally = Tally::new(request);
    tally.start(&model);
    let mut events = WindowEvents::new(request);
    let mut windows = Vec::with_capacity(request.windows.len());
    progress.start(request.steps, "core");
    let hysteresis = model.params().options.cycle_hysteresis;
    let warm = crate::warm_up::unaccounted_steps(request, inputs.period_swing(), hysteresis);
    let mut first = 1;
    while first <= request.steps {
        let warm_end = if first <= warm { warm } else { u64::MAX };
        let stop = events
            .next_step()
            .min(tally.next_sample())
            .min(warm_end)
            .max(first);
        let chunk = inputs.chunk(first, request.steps.min(stop));
        let last = first + chunk.len() as u64 - 1;
        if last <= warm {
            model.run_unaccounted(chunk.iter().copied(), |g, flags| tally.step(g, flags));
        } else {
            model.run(chunk.iter().copied(), |g, flags| tally.step(g, flags));
        }
        tally.sample(last, &model);
        events.handle(last, &mut model, &mut windows);
        if last / PROGRESS_STRIDE != (first - 1) / PROGRESS_STRIDE {
            progress.set(last);
        }
        first = last + 1;
    }
    progress.finish();
    Ok(tally.outcome(&model, windows, request.steps))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{ModelSpec, PaperModel};
    use crate::request::{Grid, StepRange};
    use crate::signal::CosineExcitation;
    use deg_core::StepInput;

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
        // The drive's table of one period from the ramp's end on (steps 500 … 1499).
        assert_eq!(
            exc.step_period(1e-3),
            Some(crate::signal::StepPeriod {
                steps: 1000,
                from: 500
            })
        );
        for k in 1..=2000u64 {
            let t = (if k < 500 { k } else { 500 + (k - 500) % 1000 }) as f64 * 1e-3;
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
