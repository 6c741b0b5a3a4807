//! A trace's unfinished edges as partial cycle rows (docs/replay.md, "Partial cycles"): the
//! stretch before the detector's first minimum, when the trace does not start at one, and the
//! stretch after its last minimum, when the trace ends mid-cycle. Each is reported as a row
//! with `partial: true` (numbered in order with the whole cycles, marked `*` in tables), never
//! as a full cycle, and never with an η.

use deg_scenario::case::Case;
use deg_sim::core_run;
use deg_sim::error::HostError;
use deg_sim::progress::Progress;
use deg_sim::record::Sample;
use deg_sim::report::{summary_from_samples, CycleRow};
use deg_sim::simulation::{Grid, Request, StepRange};

/// The most samples an edge keeps for its extremes (a longer edge is sampled every k-th step).
pub const EDGE_SAMPLES: u64 = 100_000;

/// A window a trace's rows cover and whether it is a partial edge.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Span {
    /// The steps.
    pub range: StepRange,
    /// Not a whole cycle: before the first detected minimum or after the last.
    pub partial: bool,
}

/// The spans of a trace of `steps` steps whose detected cycles (from step `from` on) are
/// `cycles`: a head before the first one when the rows start at the trace's start (`from` = 0)
/// and the first minimum is later, the cycles, and a tail after the last one. Without any cycle,
/// the whole of [from, steps] is one partial span. Edges shorter than two steps are none.
pub fn spans(cycles: &[StepRange], from: u64, steps: u64) -> Vec<Span> {
    let edge = |start: u64, end: u64| {
        (end >= start + 2).then_some(Span {
            range: StepRange { start, end },
            partial: true,
        })
    };
    let (Some(first), Some(last)) = (cycles.first(), cycles.last()) else {
        return edge(from, steps).into_iter().collect();
    };
    let head = if from == 0 {
        edge(0, first.start)
    } else {
        None
    };
    let whole = cycles.iter().map(|&range| Span {
        range,
        partial: false,
    });
    head.into_iter()
        .chain(whole)
        .chain(edge(last.end, steps))
        .collect()
}

/// A grid over `range` of at most [`EDGE_SAMPLES`] samples.
pub fn dense(range: StepRange) -> Grid {
    let len = range.end - range.start;
    Grid {
        start: range.start,
        end: range.end,
        every: (len / EDGE_SAMPLES).max(1),
    }
}

/// The rows of the partial `spans` on the core: one more run of the trace with an energy
/// window and a grid over each (the core's detector keeps no open cycle to read at the end).
pub fn core_edge_rows(
    case: &Case,
    steps: u64,
    spans: &[Span],
    progress: &Progress,
) -> Result<Vec<CycleRow>, HostError> {
    let edges: Vec<StepRange> = spans
        .iter()
        .filter(|s| s.partial)
        .map(|s| s.range)
        .collect();
    if edges.is_empty() {
        return Ok(vec![]);
    }
    let sc = &case.scenario;
    let request = Request {
        spec: &sc.spec,
        excitation: case.excitation(),
        dt_s: case.dt_s(),
        steps,
        windows: edges.clone(),
        grids: edges.iter().map(|&r| dense(r)).collect(),
        cycles: false,
    };
    let outcome = core_run::run(&request, sc.precision, progress)?;
    let volume = sc.spec.volume_m3();
    Ok(edges
        .iter()
        .zip(&outcome.windows)
        .zip(&outcome.samples)
        .map(|((r, e), samples)| row(*r, *e, samples, case.dt_s(), volume, true))
        .collect())
}

/// The row of the window `range` with energies `energies` (J) and the extremes of the
/// `samples` inside it.
pub fn row(
    range: StepRange,
    energies: deg_core::Energies<f64>,
    samples: &[Sample],
    dt: f64,
    volume: f64,
    partial: bool,
) -> CycleRow {
    let (t0, t1) = range.times(dt);
    let inside = samples
        .iter()
        .filter(|s| s.t >= t0 - 0.5 * dt && s.t <= t1 + 0.5 * dt);
    let summary = summary_from_samples(t0, t1, energies, inside);
    CycleRow::new(0, &summary, volume).judged(partial, false)
}

/// The rows in time order, numbered from 1.
pub fn numbered(mut rows: Vec<CycleRow>) -> Vec<CycleRow> {
    rows.sort_by(|a, b| a.start_s.total_cmp(&b.start_s));
    for (i, r) in rows.iter_mut().enumerate() {
        r.cycle = i + 1;
    }
    rows
}
