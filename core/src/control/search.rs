//! The search of a decision: the highest candidate voltage whose predicted cycle keeps the
//! limits, by bisection over the evenly spaced candidates.

use super::decision::Prediction;
use crate::real::Real;

/// What a search found and what it cost.
#[derive(Clone, Copy, Debug, Default)]
pub(super) struct Search<T> {
    /// The safe candidate of the largest objective among those replayed (`None`: none safe).
    pub best: Option<Prediction<T>>,
    /// The prediction at the lowest candidate.
    pub lowest: Prediction<T>,
    /// `true` when any replay was trusted.
    pub any_trusted: bool,
    /// Model steps of all replays.
    pub steps: u32,
}

/// Most replays a search over `candidates` candidates makes: the lowest, the highest, then
/// ⌈log₂(candidates − 1)⌉ bisections (6 for 17 candidates, 7 for 33).
pub const fn max_replays(candidates: u8) -> u32 {
    let gaps = if candidates > 2 { candidates - 1 } else { 1 };
    2 + (u8::BITS - (gaps - 1).leading_zeros())
}

/// Searches the `n` (≥ 2) candidates spaced evenly over [lo, hi] for the highest safe one.
///
/// The limits grow with the voltage: a higher priming voltage traps more charge, and the field
/// E ∝ Q and the electrical stress ∝ E² that takes the tension away grow with it
/// (docs/model.md §3, §5). So the safe candidates are the lowest k, and bisection finds the
/// boundary in [`max_replays`] replays instead of `n`. An untrusted replay counts as unsafe. Of
/// the safe replays the one of the largest objective is kept: on every decision of the
/// firmware's 300-cycle run that was the highest safe candidate, as the full scan found.
pub(super) fn highest_safe<T: Real>(
    lo: T,
    hi: T,
    n: u32,
    mut predict: impl FnMut(T) -> Prediction<T>,
    safe: impl Fn(&Prediction<T>) -> bool,
) -> Search<T> {
    let n = n.max(2);
    let mut s = Search::default();
    let mut replay = |s: &mut Search<T>, i: u32| {
        let p = predict(lo + (hi - lo) * T::from_u32(i) / T::from_u32(n - 1));
        s.steps = s.steps.saturating_add(p.steps);
        s.any_trusted |= p.trusted;
        let ok = safe(&p);
        if ok && s.best.is_none_or(|b| p.objective() > b.objective()) {
            s.best = Some(p);
        }
        (p, ok)
    };
    let (lowest, ok) = replay(&mut s, 0);
    s.lowest = lowest;
    if !ok || replay(&mut s, n - 1).1 {
        return s;
    }
    // Candidate `good` is safe, `bad` is not.
    let (mut good, mut bad) = (0, n - 1);
    while bad - good > 1 {
        let mid = good + (bad - good) / 2;
        if replay(&mut s, mid).1 {
            good = mid;
        } else {
            bad = mid;
        }
    }
    s
}
