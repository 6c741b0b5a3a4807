//! The excitation a run is driven by: the stretch λ(t) and the battery voltage φo(t).
//!
//! Both engines see the same signal: the core samples it at its step ends, the reference
//! integrates it continuously (and stops exactly at its [`Excitation::breakpoints`]).

/// A prescribed stretch and battery voltage as functions of time (s).
pub trait Excitation: Sync {
    /// λ(t), dimensionless.
    fn stretch(&self, t: f64) -> f64;
    /// dλ/dt at t, 1/s.
    fn stretch_rate(&self, t: f64) -> f64;
    /// φo(t), V.
    fn battery_v(&self, t: f64) -> f64;
    /// Times in (0, t_end) where the signal's first derivative jumps (the battery ramp's end),
    /// ascending. An ODE solver should stop there.
    fn breakpoints(&self, t_end: f64) -> Vec<f64>;
    /// The period of the signal sampled at the step ends t_k = k·dt, if it has one that a host
    /// may tabulate instead of evaluating the signal at every step (None: it has none).
    fn step_period(&self, _dt_s: f64) -> Option<StepPeriod> {
        None
    }
}

/// The signal's period on the step grid t_k = k·dt: from step `from` on, step k has the values
/// of step k − `steps`, the phase 2π·(k mod `steps`)/`steps` being reduced exactly instead of
/// through the rounding of k·dt and 2π·f·t (the two differ by that rounding only, a few ulp of
/// the phase after a thousand periods).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StepPeriod {
    /// Steps per period, ≥ 2.
    pub steps: u64,
    /// The first step of the periodic part (the battery ramp is over by then).
    pub from: u64,
}

/// The longest period [`CosineExcitation::step_period`] offers: a table of 2^16 inputs
/// (1.5 MiB in f64) is the most a run fills in place of as many cosines per period.
pub const MAX_PERIOD_STEPS: u64 = 1 << 16;

/// The paper's drive: λ = λo − Λ cos(2π f t) and a battery ramp 0 → φo over `ramp_s`
/// (the paper's T/2) (docs/model.md §4, §7).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CosineExcitation {
    /// λo.
    pub mean: f64,
    /// Λ.
    pub amplitude: f64,
    /// f, Hz.
    pub frequency_hz: f64,
    /// Final battery voltage φo, V.
    pub battery_v: f64,
    /// Ramp duration, s (the paper: T/2 = 1/(2f)).
    pub ramp_s: f64,
}

impl CosineExcitation {
    /// The paper's drive with ramp T/2.
    pub fn paper(mean: f64, amplitude: f64, frequency_hz: f64, battery_v: f64) -> Self {
        CosineExcitation {
            mean,
            amplitude,
            frequency_hz,
            battery_v,
            ramp_s: 0.5 / frequency_hz,
        }
    }
}

impl Excitation for CosineExcitation {
    fn stretch(&self, t: f64) -> f64 {
        self.mean - self.amplitude * (std::f64::consts::TAU * self.frequency_hz * t).cos()
    }
    fn stretch_rate(&self, t: f64) -> f64 {
        let w = std::f64::consts::TAU * self.frequency_hz;
        self.amplitude * w * (w * t).sin()
    }
    fn battery_v(&self, t: f64) -> f64 {
        ramp(self.battery_v, self.ramp_s, t)
    }
    fn breakpoints(&self, t_end: f64) -> Vec<f64> {
        if self.ramp_s > 0.0 && self.ramp_s < t_end {
            vec![self.ramp_s]
        } else {
            vec![]
        }
    }
    /// Periodic on the grid when a cycle is a whole number N of steps to rounding
    /// (|N·f·dt − 1| ≤ 4 ε, as for dt = 1/(f·N)), from the first step with t_k ≥ the ramp's end.
    fn step_period(&self, dt_s: f64) -> Option<StepPeriod> {
        let cycles_per_step = self.frequency_hz * dt_s;
        let n = (1.0 / cycles_per_step).round();
        let whole = (n * cycles_per_step - 1.0).abs() <= 4.0 * f64::EPSILON;
        let ramp_steps = (self.ramp_s / dt_s).ceil(); // NaN is outside the range below
        if !whole
            || !(2.0..=MAX_PERIOD_STEPS as f64).contains(&n)
            || !(f64::NEG_INFINITY..1e15).contains(&ramp_steps)
        {
            return None;
        }
        // The first k with k·dt ≥ ramp_s as `ramp` rounds it (ceil is off by one at most).
        let mut from = (ramp_steps.max(0.0) as u64).saturating_sub(1);
        while (from as f64 * dt_s) < self.ramp_s {
            from += 1;
        }
        Some(StepPeriod {
            steps: n as u64,
            from,
        })
    }
}

/// φo·min(1, t/ramp) (eq. (3)), 0 before t = 0.
pub fn ramp(voltage: f64, ramp_s: f64, t: f64) -> f64 {
    if t >= ramp_s {
        voltage
    } else if t <= 0.0 {
        0.0
    } else {
        voltage * t / ramp_s
    }
}

/// A monotone piecewise-cubic Hermite interpolant (PCHIP, Fritsch–Carlson): C¹, exact at the
/// samples, no overshoot between them (a stretch never leaves the range its neighbours span).
/// Constant extrapolation outside the samples. Hand-written (≈ 50 lines) because no well-kept
/// crate offers a monotone cubic for plain slices.
#[derive(Clone, Debug, PartialEq)]
pub struct Pchip {
    t: Vec<f64>,
    y: Vec<f64>,
    slope: Vec<f64>,
}

impl Pchip {
    /// Builds the interpolant; `t` strictly increasing, same length as `y`, at least 2 points
    /// (the trace reader checks this).
    pub fn new(t: Vec<f64>, y: Vec<f64>) -> Self {
        let n = t.len();
        let mut slope = vec![0.0; n];
        if n >= 2 {
            let h: Vec<f64> = t.windows(2).map(|w| w[1] - w[0]).collect();
            let d: Vec<f64> = (0..n - 1).map(|i| (y[i + 1] - y[i]) / h[i]).collect();
            for i in 1..n - 1 {
                if d[i - 1] * d[i] > 0.0 {
                    // The weighted harmonic mean (w1 + w2)/(w1/d[i−1] + w2/d[i]) with
                    // w1 = 2h[i] + h[i−1], w2 = h[i] + 2h[i−1], in terms of the share
                    // a = h[i]/(h[i−1] + h[i]) so that no sum of steps can overflow.
                    let a = 1.0 / (1.0 + h[i - 1] / h[i]);
                    let m = 3.0 / ((1.0 + a) / d[i - 1] + (2.0 - a) / d[i]);
                    slope[i] = if m.is_finite() { m } else { 0.0 };
                }
            }
            slope[0] = end_slope(
                h[0],
                h.get(1).copied().unwrap_or(h[0]),
                d[0],
                d.get(1).copied().unwrap_or(d[0]),
            );
            slope[n - 1] = end_slope(
                h[n - 2],
                if n > 2 { h[n - 3] } else { h[n - 2] },
                d[n - 2],
                if n > 2 { d[n - 3] } else { d[n - 2] },
            );
        }
        Pchip { t, y, slope }
    }

    fn segment(&self, x: f64) -> Option<usize> {
        let n = self.t.len();
        // Written so that NaN is outside too: a NaN time would find no segment below it.
        if n < 2 || !(x > self.t[0] && x < self.t[n - 1]) {
            return None;
        }
        Some(self.t.partition_point(|&ti| ti <= x) - 1)
    }

    /// The value at `x`.
    pub fn value(&self, x: f64) -> f64 {
        match self.segment(x) {
            None => {
                if x.is_nan() {
                    x
                } else if x <= self.t[0] {
                    self.y[0]
                } else {
                    self.y[self.y.len() - 1]
                }
            }
            Some(i) => {
                let h = self.t[i + 1] - self.t[i];
                let s = (x - self.t[i]) / h;
                let (h00, h10, h01, h11) = (
                    (1.0 + 2.0 * s) * (1.0 - s) * (1.0 - s),
                    s * (1.0 - s) * (1.0 - s),
                    s * s * (3.0 - 2.0 * s),
                    s * s * (s - 1.0),
                );
                h00 * self.y[i]
                    + h10 * h * self.slope[i]
                    + h01 * self.y[i + 1]
                    + h11 * h * self.slope[i + 1]
            }
        }
    }

    /// The derivative at `x` (0 outside the samples).
    pub fn derivative(&self, x: f64) -> f64 {
        match self.segment(x) {
            None if x.is_nan() => x,
            None => 0.0,
            Some(i) => {
                let h = self.t[i + 1] - self.t[i];
                let s = (x - self.t[i]) / h;
                let d00 = 6.0 * s * (s - 1.0) / h;
                let d10 = (1.0 - s) * (1.0 - 3.0 * s);
                let d11 = s * (3.0 * s - 2.0);
                // d00·y[i] + d01·y[i+1] with d01 = −d00, as one difference (each product alone
                // can overflow on a very short segment).
                d00 * (self.y[i] - self.y[i + 1]) + d10 * self.slope[i] + d11 * self.slope[i + 1]
            }
        }
    }

    /// The sample times and values.
    pub fn samples(&self) -> (&[f64], &[f64]) {
        (&self.t, &self.y)
    }

    /// First and last sample times.
    pub fn span(&self) -> (f64, f64) {
        (self.t[0], self.t[self.t.len() - 1])
    }
}

/// The three-point end slope of Fritsch–Carlson, limited to keep monotonicity.
fn end_slope(h0: f64, h1: f64, d0: f64, d1: f64) -> f64 {
    // ((2h0 + h1)·d0 − h0·d1)/(h0 + h1), as d0 + w·(d0 − d1) with w = h0/(h0 + h1) ≤ 1: the
    // products of a long step and a steep slope would overflow.
    let w = 1.0 / (1.0 + h1 / h0);
    let m = d0 + w * d0 - w * d1;
    let m = if m * d0 <= 0.0 {
        0.0
    } else if d0 * d1 <= 0.0 && m.abs() > 3.0 * d0.abs() {
        3.0 * d0
    } else {
        m
    };
    if m.is_finite() {
        m
    } else {
        d0 // the secant: finite, and monotone
    }
}

/// A recorded stretch trace (and optionally the battery voltage), interpolated by [`Pchip`].
/// Without a battery column the paper's ramp is used.
#[derive(Clone, Debug, PartialEq)]
pub struct TraceExcitation {
    /// λ(t).
    pub stretch: Pchip,
    /// φo(t) from the trace, if it had a `battery_v` column.
    pub battery: Option<Pchip>,
    /// The ramp used without a battery column: (φo, ramp_s).
    pub ramp: (f64, f64),
}

impl Excitation for TraceExcitation {
    fn stretch(&self, t: f64) -> f64 {
        self.stretch.value(t)
    }
    fn stretch_rate(&self, t: f64) -> f64 {
        self.stretch.derivative(t)
    }
    fn battery_v(&self, t: f64) -> f64 {
        match &self.battery {
            Some(b) => b.value(t),
            None => ramp(self.ramp.0, self.ramp.1, t),
        }
    }
    fn breakpoints(&self, t_end: f64) -> Vec<f64> {
        if self.battery.is_none() && self.ramp.1 > 0.0 && self.ramp.1 < t_end {
            vec![self.ramp.1]
        } else {
            vec![]
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pchip_at_a_nan_time_is_nan_not_a_panic() {
        // A failing solver can ask for the trace at t = NaN; that found no segment and indexed
        // below the first sample.
        let p = Pchip::new(vec![0.0, 1.0, 2.0], vec![3.0, 3.5, 3.0]);
        assert!(p.value(f64::NAN).is_nan());
        assert!(p.derivative(f64::NAN).is_nan());
        assert_eq!(p.value(-1.0), 3.0);
        assert_eq!(p.derivative(5.0), 0.0);
    }

    #[test]
    fn pchip_reproduces_samples_and_stays_monotone() {
        let t: Vec<f64> = (0..20).map(|i| i as f64 * 0.1).collect();
        let y: Vec<f64> = t
            .iter()
            .map(|&x| if x < 1.0 { 1.0 } else { 1.0 + (x - 1.0) })
            .collect();
        let p = Pchip::new(t.clone(), y.clone());
        for (ti, yi) in t.iter().zip(&y) {
            assert!((p.value(*ti) - yi).abs() < 1e-12);
        }
        let mut prev = p.value(0.0);
        for k in 1..2000 {
            let v = p.value(k as f64 * 0.001);
            assert!(v >= prev - 1e-15, "PCHIP overshoots at {k}");
            prev = v;
        }
    }

    #[test]
    fn pchip_derivative_matches_finite_difference() {
        let t: Vec<f64> = (0..50).map(|i| i as f64 * 0.05).collect();
        let y: Vec<f64> = t.iter().map(|&x| 3.0 - 0.5 * (6.0 * x).cos()).collect();
        let p = Pchip::new(t, y);
        for k in 1..200 {
            let x = 0.013 + k as f64 * 0.01;
            let fd = (p.value(x + 1e-6) - p.value(x - 1e-6)) / 2e-6;
            assert!(
                (fd - p.derivative(x)).abs() < 1e-5 * (1.0 + fd.abs()),
                "at {x}"
            );
        }
    }
}
