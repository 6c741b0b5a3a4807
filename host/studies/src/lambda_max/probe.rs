//! g(Λ) at one amplitude: the warm-up, the sampled cycle and its minimum, and the drift of
//! that minimum still under way.

use super::{reintegrate, Config, Probe, Sampling, StressMeasure, ViscousStart, WARMUP_TAUS};
use deg_core::Loading;
use deg_scenario::scenario::Scenario;
use deg_sim::error::{HostError, SearchError};
use deg_sim::progress::Progress;
use deg_sim::record::Sample;
use deg_sim::signal::{CosineExcitation, Excitation};
use deg_sim::simulation::{self, Grid, Request};

/// τ = 2/(βμΓ̇) of the slowest branch, s (docs/model.md §5); 0 without branches.
pub fn relaxation_time_s(scenario: &Scenario) -> f64 {
    let mu = scenario.spec.shear_modulus_pa;
    scenario
        .spec
        .branches
        .iter()
        .map(|b| 2.0 / (b.beta * mu * b.gamma_dot_per_pa_s))
        // A branch with β = 0 carries no stress and one with Γ̇ = 0 never relaxes: neither
        // sets a warm-up, and τ = ∞ would reach the report.
        .filter(|tau| tau.is_finite())
        .fold(0.0, f64::max)
}

/// The warm-up: the configured one, or 12 τ (200 s without branches), in whole periods.
pub fn warmup_s(scenario: &Scenario, cfg: &Config) -> f64 {
    let period = scenario.period_s();
    let tau = relaxation_time_s(scenario);
    let w = cfg
        .warmup_s
        .unwrap_or(if tau > 0.0 { WARMUP_TAUS * tau } else { 200.0 });
    (w / period).ceil().max(1.0) * period
}

/// The mechanical part of S1: equilibrium + branches (docs/model.md §5), Pa.
fn mechanical_stress(scenario: &Scenario, s: &Sample) -> f64 {
    let spec = &scenario.spec;
    let loading: Loading = spec.loading;
    let k = loading.kinematics(s.stretch);
    let mu = spec.shear_modulus_pa;
    let branches: f64 = spec
        .branches
        .iter()
        .zip(&s.viscous_stretch)
        .map(|(b, &lv)| loading.branch_stress(b.beta * mu, &k, lv))
        .sum();
    loading.equilibrium_stress(mu, &k) + branches
}

/// The minimum of the measure over samples, refined by a parabola through the smallest
/// sample and its neighbours; (value, time).
fn sampled_minimum(values: &[(f64, f64)]) -> (f64, f64) {
    let Some((k, _)) = values
        .iter()
        .enumerate()
        .min_by(|a, b| a.1 .1.total_cmp(&b.1 .1))
    else {
        return (f64::NAN, f64::NAN);
    };
    let (t1, y1) = values[k];
    if k == 0 || k + 1 >= values.len() {
        return (y1, t1);
    }
    let (t0, y0) = values[k - 1];
    let (t2, y2) = values[k + 1];
    let h = t1 - t0;
    let denom = y0 - 2.0 * y1 + y2;
    if denom.is_nan() || denom <= 0.0 || (t2 - t1 - h).abs() > 1e-9 * h.abs() {
        return (y1, t1);
    }
    let shift = 0.5 * (y0 - y2) / denom; // in units of h, within [−1/2, 1/2]
    (y1 - 0.25 * (y0 - y2) * shift, t1 + shift * h)
}

/// The sampled cycle `last` and the cycles 5τ and 10τ before it (whole periods), for the
/// drift and its decay.
fn drift_grids(last: Grid, tau: f64, period: f64, dt: f64) -> Vec<Grid> {
    let back = ((5.0 * tau / period).round() * period / dt).round() as u64;
    let per_cycle = last.end - last.start;
    let mut grids = vec![last];
    for k in 1..=2u64 {
        if tau > 0.0 && back > 0 && last.start >= k * back {
            grids.push(Grid {
                start: last.start - k * back,
                end: last.start - k * back + per_cycle,
                every: 1,
            });
        }
    }
    grids
}

/// The sample grids of a probe: the cycle [W − T/2, W + T/2] (returned first, also alone)
/// and, by `cfg.sampling`, the cycles 5τ and 10τ before it or the whole run from t = 0.
fn probe_grids(scenario: &Scenario, cfg: &Config, w: f64) -> (Grid, Vec<Grid>) {
    let (period, dt) = (scenario.period_s(), scenario.dt_s);
    let tau = relaxation_time_s(scenario);
    let per_cycle = (period / dt).round().max(2.0) as u64;
    let centre = (w / dt).round() as u64;
    let start = centre.saturating_sub(per_cycle / 2);
    let last = Grid {
        start,
        end: start + per_cycle,
        every: 1,
    };
    let grids = match cfg.sampling {
        Sampling::Cycle => drift_grids(last, tau, period, dt),
        Sampling::History => vec![Grid {
            start: 0,
            end: last.end,
            every: 1,
        }],
    };
    (last, grids)
}

/// The drift of the minimum stress still to come after the warm-up W, Pa, from the drift
/// over the last 5τ (`drift_pa`) and the minima 5τ and 10τ before W (`earlier`).
fn remaining_drift(drift_pa: f64, earlier: &[f64]) -> f64 {
    // Aitken: with d1 = g(W − 10τ) − g(W − 5τ), d2 = g(W − 5τ) − g(W) and the ratio r = d2/d1
    // of a geometric approach, what is left after W is d2·r/(1 − r). Without the third cycle,
    // or if the drift is not decaying (r outside [0, 1/2]), the drift itself is the bound.
    match earlier.get(1) {
        Some(&m2) => {
            let d1 = m2 - earlier[0];
            let r = drift_pa / d1;
            if d1 != 0.0 && (0.0..=0.5).contains(&r) {
                drift_pa * r / (1.0 - r)
            } else {
                drift_pa
            }
        }
        None => drift_pa,
    }
}

/// g(Λ): runs the scenario's model at amplitude Λ (the rest of its drive as given) through
/// the warm-up and samples the cycle [W − T/2, W + T/2] and the one 5τ before.
pub fn probe(scenario: &Scenario, amplitude: f64, cfg: &Config) -> Result<Probe, HostError> {
    let drive = CosineExcitation {
        amplitude,
        ..scenario.drive
    };
    let dt = scenario.dt_s;
    let w = warmup_s(scenario, cfg);
    let (last, grids) = probe_grids(scenario, cfg, w);
    let request = Request {
        spec: &scenario.spec,
        excitation: &drive,
        dt_s: dt,
        steps: last.end,
        windows: vec![],
        grids,
        cycles: false,
    };
    let outcome = simulation::run(
        &request,
        scenario.engine,
        scenario.precision,
        scenario.rtol,
        &Progress::hidden(),
    )?;
    let mut samples = outcome.samples;
    let lv0 = match cfg.start {
        ViscousStart::Relaxed => drive.stretch(0.0),
        ViscousStart::Mean => drive.mean,
    };
    if !cfg.law.is_runs(scenario.spec.loading) || cfg.start != ViscousStart::Relaxed {
        reintegrate(&scenario.spec, &drive, dt, &mut samples, cfg.law, lv0);
    }
    let measure = |samples: &[Sample]| -> (f64, f64) {
        let values: Vec<(f64, f64)> = samples
            .iter()
            .map(|s| {
                let v = match cfg.measure {
                    StressMeasure::Total => s.stress_1_pa.min(s.stress_2_pa),
                    StressMeasure::Mechanical => mechanical_stress(scenario, s),
                };
                (s.t, v)
            })
            .collect();
        sampled_minimum(&values)
    };
    let (min_stress_pa, min_time_s) = measure(&samples[0]);
    let earlier: Vec<f64> = samples[1..].iter().map(|s| measure(s).0).collect();
    let drift_pa = earlier.first().map_or(0.0, |m| m - min_stress_pa);
    let residual_pa = remaining_drift(drift_pa, &earlier);
    if !min_stress_pa.is_finite() {
        return Err(SearchError::StressNotFinite { amplitude }.into());
    }
    Ok(Probe {
        amplitude,
        min_stress_pa,
        min_time_s,
        drift_pa,
        residual_pa,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parabola_refines_the_sampled_minimum() {
        let v: Vec<(f64, f64)> = (0..11)
            .map(|k| {
                let t = k as f64 * 0.1;
                (t, (t - 0.537).powi(2) - 1.0)
            })
            .collect();
        let (m, t) = sampled_minimum(&v);
        assert!((m + 1.0).abs() < 1e-12 && (t - 0.537).abs() < 1e-12);
    }
}
