//! The time scale of a trace's features, estimated from its own samples before any run: the
//! shortest cycle of its stretch, so that a replay's time step can be judged against it
//! ([`crate::preflight::resolution`]) as a cosine's step is judged against its period.
//!
//! The swings of λ are found with a hysteresis of [`SWING_FRACTION`] of the trace's range (a
//! turning point counts once λ has moved back by that much, so sampling noise is not a
//! feature). A cycle is estimated two ways and the shorter one kept: the time between two
//! turning points of the same kind (minimum to minimum, maximum to maximum), and twice the time
//! of one swing (minimum to maximum or back), which also sees a single fast rise.

/// The hysteresis of a swing, as a fraction of the trace's stretch range max λ − min λ.
pub const SWING_FRACTION: f64 = 0.1;

/// The shortest cycle of the samples `(t, λ)` in s (one monotone ramp is half a cycle), or
/// `None` when λ has no swing (constant).
pub fn shortest_cycle_s(t: &[f64], y: &[f64]) -> Option<f64> {
    let turns = turning_points(t, y);
    let same_kind = turns.windows(3).map(|w| w[2] - w[0]);
    let one_swing = turns.windows(2).map(|w| 2.0 * (w[1] - w[0]));
    same_kind
        .chain(one_swing)
        .filter(|d| *d > 0.0)
        .min_by(f64::total_cmp)
}

/// How many cycles of λ the samples `(t, λ)` hold: half the swings between turning points,
/// rounded up (a first swing from a start that is no turning point counts), at least 1: what
/// the reference solver's work grows with, as a cosine's with its periods.
pub fn cycles(t: &[f64], y: &[f64]) -> f64 {
    let swings = turning_points(t, y).len().saturating_sub(1);
    (swings as f64 / 2.0).ceil().max(1.0)
}

/// The times of λ's turning points, alternating minima and maxima, each the extreme sample of
/// its swing; the first and last samples count when a swing leaves or reaches them.
fn turning_points(t: &[f64], y: &[f64]) -> Vec<f64> {
    let (lo, hi) = y
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    let band = SWING_FRACTION * (hi - lo);
    if band.is_nan() || band <= 0.0 || t.len() != y.len() {
        return Vec::new();
    }
    let mut turns = Vec::new();
    // The extreme of the swing under way (index), and its direction: +1 rising, −1 falling,
    // 0 not yet known.
    let (mut extreme, mut direction) = (0usize, 0i8);
    let mut start = 0usize; // the lowest or highest sample before the first swing
    for i in 1..y.len() {
        match direction {
            0 => {
                if (y[i] - y[start]).abs() >= band {
                    direction = if y[i] > y[start] { 1 } else { -1 };
                    turns.push(t[start]);
                    extreme = i;
                } else if (y[i] - y[0]).abs() > (y[start] - y[0]).abs() {
                    start = i;
                }
            }
            d => {
                let further = if d > 0 {
                    y[i] > y[extreme]
                } else {
                    y[i] < y[extreme]
                };
                if further {
                    extreme = i;
                } else if (y[extreme] - y[i]).abs() >= band {
                    turns.push(t[extreme]);
                    direction = -d;
                    extreme = i;
                }
            }
        }
    }
    if direction != 0 {
        turns.push(t[extreme]);
    }
    turns
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cosine(period: f64, rows: usize, span: f64) -> (Vec<f64>, Vec<f64>) {
        let t: Vec<f64> = (0..rows)
            .map(|i| span * i as f64 / (rows - 1) as f64)
            .collect();
        let y = t
            .iter()
            .map(|x| 3.0 - 0.5 * (std::f64::consts::TAU * x / period).cos())
            .collect();
        (t, y)
    }

    #[test]
    fn a_cosine_gives_its_period() {
        let (t, y) = cosine(2.0, 2001, 20.0);
        let c = shortest_cycle_s(&t, &y).unwrap();
        assert!((c - 2.0).abs() < 0.02, "{c}");
        // 10 periods: 20 swings from the first minimum to the last.
        assert_eq!(cycles(&t, &y), 10.0);
        assert_eq!(cycles(&t[..2], &[3.0, 3.0]), 1.0, "no swing is one cycle");
    }

    #[test]
    fn noise_below_the_hysteresis_is_no_feature() {
        let (t, mut y) = cosine(5.0, 5001, 50.0);
        for (i, v) in y.iter_mut().enumerate() {
            *v += if i % 2 == 0 { 0.02 } else { -0.02 }; // 2 % of the range, every sample
        }
        let c = shortest_cycle_s(&t, &y).unwrap();
        assert!((c - 5.0).abs() < 0.1, "{c}");
    }

    #[test]
    fn a_fast_rise_is_seen_and_a_ramp_has_no_cycle() {
        // Rise over 0.1 s, then a slow fall over 1.9 s.
        let t = [0.0, 0.1, 2.0, 2.1, 4.0];
        let y = [2.0, 3.0, 2.0, 3.0, 2.0];
        assert!((shortest_cycle_s(&t, &y).unwrap() - 0.2).abs() < 1e-12);
        // One ramp is half a cycle of its span.
        assert_eq!(
            shortest_cycle_s(&[0.0, 1.0, 2.0], &[2.0, 2.5, 3.0]),
            Some(4.0)
        );
        assert_eq!(shortest_cycle_s(&[0.0, 1.0], &[2.0, 2.0]), None);
    }
}
