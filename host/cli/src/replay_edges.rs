//! A trace's unfinished edges as partial cycle rows (docs/replay.md, "Partial cycles"): the
//! stretch before the detector's first minimum, when the trace does not start at one, and the
//! stretch after its last minimum, when the trace ends mid-cycle. Each is reported as a row
//! with `partial: true` (numbered in order with the whole cycles, marked `*` in tables), never
//! as a full cycle, and never with an η.

use deg_core::CycleSummary;
use deg_sim::record::Sample;
use deg_sim::report::{summary_from_samples, CycleRow};
use deg_sim::simulation::{Grid, Outcome, StepRange};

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

/// The partial rows of a core run of `steps` steps whose whole cycles from step `from` on are
/// `whole`, read from the model at the run's end ([`Outcome::head`], [`Outcome::open_cycle`]):
/// the stretch before the first minimum when the rows start at the trace's start, and the cycle
/// in progress after the last minimum. Without a whole cycle, from the trace's start, the two
/// are one row; with `--window-start` past the last minimum, the cycle in progress is the row
/// only if it opens at or after it. Edges shorter than two steps are none, as in [`spans`].
pub fn core_edge_rows(
    outcome: &Outcome,
    whole: &[StepRange],
    from: u64,
    dt: f64,
    volume: f64,
) -> Vec<CycleRow> {
    let long = |c: &&CycleSummary<f64>| (c.duration_s / dt).round() >= 2.0;
    let head = outcome.head.as_ref().filter(|_| from == 0);
    let open = outcome.open_cycle.as_ref();
    let edges: Vec<CycleSummary<f64>> = if !whole.is_empty() {
        head.filter(long)
            .into_iter()
            .chain(open.filter(long))
            .copied()
            .collect()
    } else if from == 0 {
        let joined = match (head, open) {
            (Some(h), Some(o)) => Some(joined(h, o)),
            (h, o) => h.or(o).copied(),
        };
        joined.iter().filter(long).copied().collect()
    } else {
        let opens_after = |c: &&CycleSummary<f64>| (c.start_s / dt).round() >= from as f64;
        open.filter(opens_after)
            .filter(long)
            .copied()
            .into_iter()
            .collect()
    };
    edges
        .iter()
        .map(|c| CycleRow::new(0, &on_the_grid(c, dt), volume).judged(true, false))
        .collect()
}

/// `c` with its start and end on the step grid k·dt, as the windows' rows have them (the
/// model's clock, compensated in its precision, differs from k·dt in f32).
fn on_the_grid(c: &CycleSummary<f64>, dt: f64) -> CycleSummary<f64> {
    let step = |t: f64| (t / dt).round() as u64;
    let range = StepRange {
        start: step(c.start_s),
        end: step(c.start_s + c.duration_s),
    };
    let (t0, t1) = range.times(dt);
    CycleSummary {
        start_s: t0,
        duration_s: t1 - t0,
        ..*c
    }
}

/// The stretch `a` and the one `b` that follows it as one partial summary: the energies summed,
/// the worse of each extreme.
fn joined(a: &CycleSummary<f64>, b: &CycleSummary<f64>) -> CycleSummary<f64> {
    let mut energies = a.energies;
    energies.accumulate(&b.energies);
    CycleSummary {
        start_s: a.start_s,
        duration_s: b.start_s + b.duration_s - a.start_s,
        energies,
        min_stress_pa: a.min_stress_pa.min(b.min_stress_pa),
        stretch_min: a.stretch_min.min(b.stretch_min),
        stretch_max: a.stretch_max.max(b.stretch_max),
        max_field_v_per_m: a.max_field_v_per_m.max(b.max_field_v_per_m),
        max_field_ratio: a.max_field_ratio.max(b.max_field_ratio),
        min_stability_margin: a.min_stability_margin.min(b.min_stability_margin),
        max_stretch_ratio: a.max_stretch_ratio.max(b.max_stretch_ratio),
    }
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
