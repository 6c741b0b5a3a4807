//! Everything a reproduction computes, registered once with a typed handle per kind of job,
//! then computed in one batch ([`Registry::compute`]) and read back through the handles.

use super::cases::PaperCase;
use super::error::PaperError;
use super::plan::{Plan, Slot};
use super::{evaluate, sample_loops, search_lambda, sign_change, LambdaSpec, LoopSpec};
use super::{Root, RootSpec};
use crate::lambda_max::LambdaMax;
use crate::sweep::PointResult;
use deg_scenario::preflight::reference_work;
use deg_scenario::settings::Engine;
use deg_sim::progress::Progress;
use deg_sim::record::Sample;

macro_rules! handle {
    ($name:ident, $what:literal) => {
        #[doc = concat!("A registered ", $what, ": its place in the [`Registry`].")]
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
        pub struct $name(usize);
    };
}

handle!(RunId, "one-window case");
handle!(RootId, "sign-change search");
handle!(LambdaId, "Λmax search");
handle!(LoopId, "run sampled over several cycles");

/// Everything to compute, with a slot for each result.
#[derive(Default)]
pub struct Registry {
    runs: Vec<(PaperCase, Slot<PointResult>)>,
    roots: Vec<(RootSpec, Slot<Root>)>,
    lambdas: Vec<(LambdaSpec, Slot<LambdaMax>)>,
    loops: Vec<(LoopSpec, Slot<Vec<Vec<Sample>>>)>,
}

impl Registry {
    /// Registers a case (once; an equal case returns the same handle).
    pub fn run(&mut self, case: PaperCase) -> RunId {
        if let Some(i) = self.runs.iter().position(|(c, _)| *c == case) {
            return RunId(i);
        }
        self.runs.push((case, Slot::new()));
        RunId(self.runs.len() - 1)
    }

    /// Registers a sign-change search.
    pub fn root(&mut self, spec: RootSpec) -> RootId {
        self.roots.push((spec, Slot::new()));
        RootId(self.roots.len() - 1)
    }

    /// Registers a Λmax search (once; an equal search returns the same handle).
    pub fn lambda(&mut self, spec: LambdaSpec) -> LambdaId {
        if let Some(i) = self.lambdas.iter().position(|(c, _)| *c == spec) {
            return LambdaId(i);
        }
        self.lambdas.push((spec, Slot::new()));
        LambdaId(self.lambdas.len() - 1)
    }

    /// Registers sampled loops.
    pub fn loops(&mut self, spec: LoopSpec) -> LoopId {
        self.loops.push((spec, Slot::new()));
        LoopId(self.loops.len() - 1)
    }

    /// The case of run `id`.
    pub fn case(&self, id: RunId) -> &PaperCase {
        &self.runs[id.0].0
    }

    /// The result of run `id`.
    pub fn result(&self, id: RunId) -> Result<&PointResult, PaperError> {
        self.runs[id.0].1.get()
    }

    /// The spec of search `id`.
    pub fn root_spec(&self, id: RootId) -> &RootSpec {
        &self.roots[id.0].0
    }

    /// The result of search `id`.
    pub fn root_result(&self, id: RootId) -> Result<&Root, PaperError> {
        self.roots[id.0].1.get()
    }

    /// The spec of search `id`.
    pub fn lambda_spec(&self, id: LambdaId) -> &LambdaSpec {
        &self.lambdas[id.0].0
    }

    /// The result of search `id`.
    pub fn lambda_result(&self, id: LambdaId) -> Result<&LambdaMax, PaperError> {
        self.lambdas[id.0].1.get()
    }

    /// The spec of loops `id`.
    pub fn loop_spec(&self, id: LoopId) -> &LoopSpec {
        &self.loops[id.0].0
    }

    /// The samples of loops `id`, one list per cycle.
    pub fn loop_result(&self, id: LoopId) -> Result<&Vec<Vec<Sample>>, PaperError> {
        self.loops[id.0].1.get()
    }

    /// Computes everything registered, on all cores, longest first.
    pub fn compute(&self, progress: &Progress) {
        self.plan().run(progress, "paper");
    }

    /// The estimated work of everything registered, in core steps (checked before
    /// [`Registry::compute`] against the work limit, [`deg_scenario::preflight::check_work`]).
    pub fn work(&self) -> f64 {
        self.plan().total_cost()
    }

    /// Every registered job with its estimated work in core steps: a sign-change search runs
    /// its case about 14 times, a Λmax search about 11 evaluations, a loop run two windows.
    fn plan(&self) -> Plan<'_> {
        let mut plan = Plan::new();
        for (case, slot) in &self.runs {
            plan.add(run_cost(case), move || slot.set(evaluate(case)));
        }
        for (spec, slot) in &self.roots {
            plan.add(14.0 * run_cost(&spec.case), move || {
                slot.set(sign_change(spec))
            });
        }
        for (spec, slot) in &self.lambdas {
            plan.add(11.0 * lambda_eval_cost(spec), move || {
                slot.set(search_lambda(spec))
            });
        }
        for (spec, slot) in &self.loops {
            plan.add(2.0 * run_cost(&spec.case), move || {
                slot.set(sample_loops(spec))
            });
        }
        plan
    }
}

/// Estimated work of a case, in core steps ([`deg_scenario::preflight`]'s measures: the core's
/// steps, or the reference's solver steps at their cost in core steps).
fn run_cost(case: &PaperCase) -> f64 {
    let cycles = (case.window_start() + 1.0 / case.frequency_hz) * case.frequency_hz;
    match case.engine {
        Engine::Reference => reference_work(cycles, case.rtol).0,
        Engine::Core => cycles * case.steps_per_cycle as f64,
    }
}

/// Estimated work of one evaluation of a Λmax search (the warm-up and one cycle), core steps
/// (the reference at its default rtol, 1e-8).
fn lambda_eval_cost(spec: &LambdaSpec) -> f64 {
    let warm = spec.warmup_s.unwrap_or(541.0) + 1.0 / spec.frequency_hz;
    let periods = warm * spec.frequency_hz;
    match spec.engine {
        Engine::Reference => reference_work(periods, 1.0e-8).0,
        Engine::Core => periods * spec.steps_per_cycle as f64,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::paper::{figures, rows, Options};
    use deg_scenario::preflight::PAPER_WORK_LIMIT_STEPS;

    #[test]
    fn the_paper_s_work_is_estimated_before_any_run() {
        let opts = Options::default();
        let mut reg = Registry::default();
        let _ = rows::register(&mut reg, &opts);
        let comparison = reg.work();
        // The comparison alone (no --out): the reference's tables and the core's curves, more
        // than the paper's one 201 s run on the reference.
        assert!(comparison > 201.0 * 260.0 * 11.0, "{comparison}");
        let with_out = Options {
            out: Some("figures".into()),
            ..Options::default()
        };
        let _ = figures::register(&mut reg, &with_out);
        let all = reg.work();
        eprintln!("deg paper: {comparison:e} core steps, {all:e} with --out");
        assert!(all > comparison, "{all}");
        // The defaults fit the paper's own limit, with --out too; finer curves cost more, in
        // proportion to the steps per cycle, and 20× finer ones are past it.
        assert!(all < PAPER_WORK_LIMIT_STEPS, "{all}");
        let mut fine = Registry::default();
        let finer = Options {
            steps_per_cycle: 4000,
            ..Options::default()
        };
        let _ = rows::register(&mut fine, &finer);
        assert!(fine.work() > PAPER_WORK_LIMIT_STEPS, "{}", fine.work());
    }
}
