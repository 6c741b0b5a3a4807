//! Generated stretch traces: an irregular sea and a walker's heel strikes.
//!
//! **Waves.** A Pierson–Moskowitz spectrum in angular frequency ω (rad/s),
//! S(ω) ∝ ω⁻⁵ exp(−5/4 (ωp/ω)⁴) (Pierson & Moskowitz, J. Geophys. Res. 69 (1964) 5181, in its
//! peak-frequency form), is cut to the band of wave periods [period_min_s, period_max_s] and
//! split into `components` equal bins; each bin contributes a cosine at a random frequency
//! within it and a random phase, of amplitude √(2 S(ω) Δω). The sum x(t) is scaled so that its
//! standard deviation is `stroke_std` (stretch), and mapped to stretch around λo through a
//! soft limit, λ(t) = λo + A tanh(x/A), A = `stroke_limit`, so that no excursion exceeds A (a
//! harvester's end stops). With the defaults (λo = 3, Tp = 6 s, periods 2–10 s, σ = 0.25,
//! A = 0.8) the stroke amplitude varies from wave to wave between about 0.1 and 0.7, the
//! envelope of a narrow-band sea being Rayleigh distributed.
//!
//! **Heel strikes.** One stride every `1/cadence` s (jittered ±10 %): the stretch rises from λo
//! by the stride's amplitude (uniform in [0.6, 1] × `stroke_limit`) in the first 15 % of the
//! stride (a raised cosine), holds, and falls back in the next 25 %.
//!
//! The random numbers come from the core's SplitMix64 ([`deg_core::splitmix_uniform`]), so that
//! a seed gives the same trace on every platform and in every version. The firmware's sea
//! ([`deg_core::Sea`]) draws from the same spectrum with fewer components, stepped by phasors.

use deg_core::{splitmix_uniform as uniform, SeaSettings};
use std::f64::consts::TAU;

/// The settings of a generated wave trace: the sea's spectrum and mapping
/// ([`SeaSettings`], shared with the firmware's [`deg_core::Sea`]) and the number of
/// spectral components summed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WaveSettings {
    /// The spectrum, its band of periods and the mapping to stretch.
    pub sea: SeaSettings,
    /// Number of spectral components.
    pub components: usize,
}

impl Default for WaveSettings {
    /// The core's default sea ([`SeaSettings::default`]) in 64 components.
    fn default() -> Self {
        WaveSettings {
            sea: SeaSettings::default(),
            components: 64,
        }
    }
}

/// A sea state: the stretch as a function of time.
#[derive(Clone, Debug, PartialEq)]
pub struct Waves {
    settings: WaveSettings,
    /// (amplitude, ω in rad/s, phase in rad) of each component, amplitudes already scaled.
    components: Vec<(f64, f64, f64)>,
}

impl Waves {
    /// The sea of `seed`.
    pub fn new(settings: WaveSettings, seed: u64) -> Self {
        let mut rng = seed;
        let sea = settings.sea;
        let wp = TAU / sea.peak_period_s;
        let (w_lo, w_hi) = (TAU / sea.period_max_s, TAU / sea.period_min_s);
        let n = settings.components.max(1);
        let dw = (w_hi - w_lo) / n as f64;
        let mut components: Vec<(f64, f64, f64)> = (0..n)
            .map(|i| {
                let w = w_lo + (i as f64 + uniform(&mut rng)) * dw;
                let s = w.powi(-5) * (-1.25 * (wp / w).powi(4)).exp();
                ((2.0 * s * dw).sqrt(), w, TAU * uniform(&mut rng))
            })
            .collect();
        let variance: f64 = components.iter().map(|c| 0.5 * c.0 * c.0).sum();
        let scale = sea.stroke_std / variance.sqrt();
        for c in &mut components {
            c.0 *= scale;
        }
        Waves {
            settings,
            components,
        }
    }

    /// λ at time `t_s`.
    pub fn stretch_at(&self, t_s: f64) -> f64 {
        let x: f64 = self
            .components
            .iter()
            .map(|&(a, w, p)| a * (w * t_s + p).cos())
            .sum();
        let sea = &self.settings.sea;
        let lim = sea.stroke_limit;
        sea.mean_stretch + lim * (x / lim).tanh()
    }
}

/// A walker's heel strikes: the stretch as a function of time.
#[derive(Clone, Debug, PartialEq)]
pub struct HeelStrikes {
    mean_stretch: f64,
    /// (start s, duration s, amplitude) of each stride.
    strides: Vec<(f64, f64, f64)>,
}

impl HeelStrikes {
    /// Strides of `seed` over `duration_s` at `cadence_hz`, amplitudes up to `stroke_limit`.
    pub fn new(
        seed: u64,
        duration_s: f64,
        mean_stretch: f64,
        cadence_hz: f64,
        stroke_limit: f64,
    ) -> Self {
        let mut rng = seed;
        let mut strides = Vec::new();
        let mut t = 0.0;
        while t < duration_s {
            let period = (1.0 + 0.2 * (uniform(&mut rng) - 0.5)) / cadence_hz;
            let amplitude = stroke_limit * (0.6 + 0.4 * uniform(&mut rng));
            strides.push((t, period, amplitude));
            t += period;
        }
        HeelStrikes {
            mean_stretch,
            strides,
        }
    }

    /// λ at time `t_s`.
    pub fn stretch_at(&self, t_s: f64) -> f64 {
        let i = self
            .strides
            .partition_point(|s| s.0 <= t_s)
            .saturating_sub(1);
        let Some(&(start, period, amplitude)) = self.strides.get(i) else {
            return self.mean_stretch;
        };
        let phase = ((t_s - start) / period).clamp(0.0, 1.0);
        let raised = |u: f64| 0.5 - 0.5 * (std::f64::consts::PI * u.clamp(0.0, 1.0)).cos();
        let shape = if phase < 0.15 {
            raised(phase / 0.15)
        } else if phase < 0.5 {
            1.0
        } else {
            1.0 - raised((phase - 0.5) / 0.25)
        };
        self.mean_stretch + amplitude * shape
    }
}
