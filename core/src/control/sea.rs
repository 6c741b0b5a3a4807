//! An irregular sea a microcontroller can generate step by step: the stretch trace the
//! controller's firmware image runs on, the same on the host and on the MCU bit for bit.

use crate::real::Real;

/// The settings of a generated sea (the spectrum of `deg trace waves`, docs/control.md).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SeaSettings {
    /// Mean stretch λo.
    pub mean_stretch: f64,
    /// Peak period Tp of the spectrum, s (> 0).
    pub peak_period_s: f64,
    /// Shortest wave period kept, s (> 0).
    pub period_min_s: f64,
    /// Longest wave period kept, s (> `period_min_s`).
    pub period_max_s: f64,
    /// Standard deviation of the linear sum, in stretch (> 0).
    pub stroke_std: f64,
    /// Largest excursion from λo, the soft limit A (> 0).
    pub stroke_limit: f64,
}

impl Default for SeaSettings {
    /// λo = 3, Tp = 6 s, periods 2–10 s, σ = 0.25, A = 0.8: stroke amplitudes between about 0.1
    /// and 0.7 from wave to wave.
    fn default() -> Self {
        SeaSettings {
            mean_stretch: 3.0,
            peak_period_s: 6.0,
            period_min_s: 2.0,
            period_max_s: 10.0,
            stroke_std: 0.25,
            stroke_limit: 0.8,
        }
    }
}

/// SplitMix64 (Steele, Lea, Flood, OOPSLA 2014): advances `state` and returns a uniform number
/// in [0, 1). Written out because a seed must give the same sea on every platform and in every
/// version, which the `rand` crate does not promise for its generators' streams.
pub fn splitmix_uniform(state: &mut u64) -> f64 {
    *state = state.wrapping_add(0x9e37_79b9_7f4a_7c15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^= z >> 31;
    (z >> 11) as f64 / (1u64 << 53) as f64
}

/// A sea of `K` spectral components sampled every `dt_s`.
///
/// A Pierson–Moskowitz spectrum S(ω) ∝ ω⁻⁵ exp(−5/4 (ωp/ω)⁴) (Pierson & Moskowitz,
/// J. Geophys. Res. 69 (1964) 5181; ω in rad/s), cut to the band of periods and split into `K`
/// equal bins; each bin contributes a cosine at a random frequency within it and a random
/// phase, of amplitude √(2 S(ω) Δω), the sum x(t) scaled to the standard deviation σ and
/// mapped to λ(t) = λo + A tanh(x/A). The components are built in f64 with libm (the same
/// bits everywhere); each step then rotates every component's phasor (cos θ, sin θ) by
/// (cos ωΔt, sin ωΔt): 4 multiplications and 2 additions, no cosine per step. Rounding moves
/// a phasor by about an ulp per step: with 16 components and 1 ms steps the f32 trace keeps
/// within 0.008 in stretch of the f64 one over 600 s (core/tests/control_sea.rs). It is not the
/// trace of `deg trace waves` (64 components, summed in f64 from the time).
#[derive(Clone, Copy, Debug)]
pub struct Sea<T, const K: usize> {
    amplitude: [T; K],
    phasor: [(T, T); K],
    rotation: [(T, T); K],
    mean: T,
    limit: T,
    step: u64,
}

impl<T: Real, const K: usize> Sea<T, K> {
    /// The sea of `seed`, at time 0, stepped by `dt_s` s.
    pub fn new(settings: SeaSettings, seed: u64, dt_s: f64) -> Self {
        use core::f64::consts::TAU;
        let mut rng = seed;
        let wp = TAU / settings.peak_period_s;
        let (w_lo, w_hi) = (TAU / settings.period_max_s, TAU / settings.period_min_s);
        let dw = (w_hi - w_lo) / K.max(1) as f64;
        let mut raw = [(0.0f64, 0.0f64, 0.0f64); K];
        let mut variance = 0.0;
        for (i, c) in raw.iter_mut().enumerate() {
            let w = w_lo + (i as f64 + splitmix_uniform(&mut rng)) * dw;
            let s = libm::pow(w, -5.0) * libm::exp(-1.25 * libm::pow(wp / w, 4.0));
            let a = libm::sqrt(2.0 * s * dw);
            *c = (a, w, TAU * splitmix_uniform(&mut rng));
            variance += 0.5 * a * a;
        }
        let scale = if variance > 0.0 {
            settings.stroke_std / libm::sqrt(variance)
        } else {
            0.0
        };
        let mut sea = Sea {
            amplitude: [T::ZERO; K],
            phasor: [(T::ONE, T::ZERO); K],
            rotation: [(T::ONE, T::ZERO); K],
            mean: T::from_f64(settings.mean_stretch),
            limit: T::from_f64(settings.stroke_limit),
            step: 0,
        };
        for (i, &(a, w, p)) in raw.iter().enumerate() {
            sea.amplitude[i] = T::from_f64(a * scale);
            sea.phasor[i] = (T::from_f64(libm::cos(p)), T::from_f64(libm::sin(p)));
            let turn = w * dt_s;
            sea.rotation[i] = (T::from_f64(libm::cos(turn)), T::from_f64(libm::sin(turn)));
        }
        sea
    }

    /// λ now: λo + A tanh(x/A), tanh y = 1 − 2/(e^{2y} + 1) (saturates to ±1 without NaN).
    pub fn stretch(&self) -> T {
        let mut x = T::ZERO;
        for (a, p) in self.amplitude.iter().zip(self.phasor.iter()) {
            x += *a * p.0;
        }
        let two = T::from_f64(2.0);
        let tanh = T::ONE - two / ((two * x / self.limit).exp() + T::ONE);
        self.mean + self.limit * tanh
    }

    /// Advances by one step and returns λ at its end.
    pub fn advance(&mut self) -> T {
        for (p, r) in self.phasor.iter_mut().zip(self.rotation.iter()) {
            *p = (p.0 * r.0 - p.1 * r.1, p.1 * r.0 + p.0 * r.1);
        }
        self.step = self.step.saturating_add(1);
        self.stretch()
    }

    /// Steps taken.
    pub fn steps(&self) -> u64 {
        self.step
    }
}
