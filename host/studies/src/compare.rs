//! Core against reference on the same windows and sample times.
//!
//! - Per cycle: the relative error |core − ref| / |ref| of every energy and of η. An energy
//!   whose reference value is below 1e-9 of the cycle's energy scale (|E_in| + |E_out| +
//!   |W_mech|), such as D_v of the hyperelastic model (exactly 0), is divided by that floor
//!   instead, so that 0 against 1e-20 does not read as a 100 % error.
//! - Over time: for φC, Q and S1, max |core − ref| / max |ref| over the compared interval.
//!
//! With several cycles (a trace), each quantity's error is the largest over the whole cycles;
//! a trace's partial edges are compared and kept, marked, but not in that largest error.

use deg_core::Energies;
use deg_sim::error::{CompareError, HostError};
use deg_sim::record::Sample;
use deg_sim::report::CycleMetrics;
use serde::Serialize;

/// Relative floor of energy denominators (see the module docs).
pub const ENERGY_FLOOR: f64 = 1e-9;

/// Normalised maximum errors of the waveforms.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct WaveformErrors {
    /// Membrane voltage φC.
    pub phi_c: f64,
    /// Charge Q.
    pub charge: f64,
    /// Nominal stress S1.
    pub stress_1: f64,
}

/// One compared cycle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CycleComparison {
    /// Window start and end, s.
    pub window_s: (f64, f64),
    /// The core's metrics (kJ/m³, η fraction).
    pub core: CycleMetrics,
    /// The reference's metrics.
    pub reference: CycleMetrics,
    /// Relative error of each metric.
    pub rel_err: CycleMetrics,
    /// Not a whole cycle: a trace's stretch before its first detected minimum or after its
    /// last (set by the caller, which knows the windows; `false` from [`compare`]).
    pub partial: bool,
}

/// The result of a comparison; its JSON form is `{"cycle": {…}, "waveform": {…},
/// "max_rel_err": x}`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Comparison {
    /// Largest relative error of each metric over the cycles.
    pub cycle: CycleMetrics,
    /// Normalised maximum waveform errors.
    pub waveform: WaveformErrors,
    /// The largest of all the above.
    pub max_rel_err: f64,
    /// Each cycle (not in the JSON).
    #[serde(skip)]
    pub cycles: Vec<CycleComparison>,
}

/// Relative errors of every metric of one window.
pub fn energy_errors(core: &Energies<f64>, reference: &Energies<f64>) -> CycleMetrics {
    let c = CycleMetrics::from_energies(core, 1.0);
    let r = CycleMetrics::from_energies(reference, 1.0);
    let scale = r.e_in.abs() + r.e_out.abs() + r.w_mech.abs();
    let floor = ENERGY_FLOOR * scale;
    let (cv, rv) = (c.values(), r.values());
    let mut err = [0.0; 10];
    for i in 0..10 {
        let denominator = if i == 9 {
            rv[i].abs().max(ENERGY_FLOOR)
        } else {
            rv[i].abs().max(floor)
        };
        let diff = (cv[i] - rv[i]).abs();
        err[i] = if diff == 0.0 { 0.0 } else { diff / denominator };
    }
    CycleMetrics::from_values(err)
}

/// max |core − ref| / max |ref| of a quantity.
fn normalised_max(core: &[Sample], reference: &[Sample], q: impl Fn(&Sample) -> f64) -> f64 {
    let mut diff: f64 = 0.0;
    let mut scale: f64 = 0.0;
    for (c, r) in core.iter().zip(reference) {
        diff = diff.max((q(c) - q(r)).abs());
        scale = scale.max(q(r).abs());
    }
    if diff == 0.0 {
        0.0
    } else if scale > 0.0 {
        diff / scale
    } else {
        f64::INFINITY
    }
}

/// Waveform errors of two sample lists taken at the same times.
pub fn waveform_errors(core: &[Sample], reference: &[Sample]) -> Result<WaveformErrors, HostError> {
    if core.len() != reference.len() {
        return Err(CompareError::SampleCount {
            core: core.len(),
            reference: reference.len(),
        }
        .into());
    }
    if let Some((c, r)) = core
        .iter()
        .zip(reference)
        .find(|(c, r)| (c.t - r.t).abs() > 1e-9 * (1.0 + c.t.abs()))
    {
        return Err(CompareError::SampleTimes {
            core_t_s: c.t,
            reference_t_s: r.t,
        }
        .into());
    }
    Ok(WaveformErrors {
        phi_c: normalised_max(core, reference, |s| s.phi_c_v),
        charge: normalised_max(core, reference, |s| s.charge_c),
        stress_1: normalised_max(core, reference, |s| s.stress_1_pa),
    })
}

/// Compares windows (J) and samples; `windows_s` are the windows' times.
pub fn compare(
    windows_s: &[(f64, f64)],
    core: &[Energies<f64>],
    reference: &[Energies<f64>],
    core_samples: &[Sample],
    reference_samples: &[Sample],
    volume_m3: f64,
) -> Result<Comparison, HostError> {
    if core.len() != reference.len() || core.len() != windows_s.len() {
        return Err(CompareError::WindowCount {
            core: core.len(),
            reference: reference.len(),
        }
        .into());
    }
    let cycles: Vec<CycleComparison> = windows_s
        .iter()
        .zip(core.iter().zip(reference))
        .map(|(w, (c, r))| CycleComparison {
            window_s: *w,
            core: CycleMetrics::from_energies(c, volume_m3),
            reference: CycleMetrics::from_energies(r, volume_m3),
            rel_err: energy_errors(c, r),
            partial: false,
        })
        .collect();
    let waveform = waveform_errors(core_samples, reference_samples)?;
    let (cycle, max_rel_err) = summary(&cycles, &waveform);
    Ok(Comparison {
        cycle,
        waveform,
        max_rel_err,
        cycles,
    })
}

/// The largest error of each metric over the whole cycles (over all, if none is whole), and
/// the largest of those and the waveforms'.
fn summary(cycles: &[CycleComparison], waveform: &WaveformErrors) -> (CycleMetrics, f64) {
    let any_whole = cycles.iter().any(|c| !c.partial);
    let mut worst = [0.0f64; 10];
    for c in cycles.iter().filter(|c| !c.partial || !any_whole) {
        for (w, e) in worst.iter_mut().zip(c.rel_err.values()) {
            *w = w.max(e);
        }
    }
    let max_rel_err = worst
        .iter()
        .chain([waveform.phi_c, waveform.charge, waveform.stress_1].iter())
        .fold(0.0f64, |a, &b| a.max(b));
    (CycleMetrics::from_values(worst), max_rel_err)
}

impl Comparison {
    /// The same comparison with the cycles' `partial` flags (a trace's unfinished edges, in
    /// cycle order): the summary errors and `max_rel_err` are then the whole cycles' (a
    /// fragment of a few steps at a trace's start holds energies too small to bound the
    /// engines' agreement on a cycle); the partial ones stay in `cycles`, marked.
    pub fn with_partial(mut self, partial: &[bool]) -> Self {
        for (c, &p) in self.cycles.iter_mut().zip(partial) {
            c.partial = p;
        }
        (self.cycle, self.max_rel_err) = summary(&self.cycles, &self.waveform);
        self
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn relative_errors_with_a_floor_for_zeros() {
        let r = Energies {
            e_in: 1.0,
            e_out: 2.0,
            w_mech: 1.0,
            ..Energies::default()
        };
        let mut c = r;
        c.e_in = 1.01;
        c.d_viscous = 1e-20;
        let e = energy_errors(&c, &r);
        assert!((e.e_in - 0.01).abs() < 1e-12);
        assert!(e.d_viscous < 1e-10, "zero reference value uses the floor");
        assert_eq!(e.e_out, 0.0);
        assert!(e.eta > 0.0);
    }

    #[test]
    fn waveform_error_is_normalised_by_the_reference_peak() {
        let mk = |t: f64, phi: f64| Sample {
            t,
            phi_c_v: phi,
            charge_c: 1.0,
            stress_1_pa: 1.0,
            ..Sample::default()
        };
        let r = vec![mk(0.0, 100.0), mk(1.0, -200.0)];
        let c = vec![mk(0.0, 101.0), mk(1.0, -198.0)];
        let w = waveform_errors(&c, &r).unwrap();
        assert!((w.phi_c - 0.01).abs() < 1e-12);
        assert_eq!(w.charge, 0.0);
        assert!(waveform_errors(&c[..1], &r).is_err());
    }

    #[test]
    fn json_shape() {
        let r = Energies {
            e_in: 1.0,
            e_out: 2.0,
            w_mech: 1.0,
            ..Energies::default()
        };
        let cmp = compare(&[(0.0, 1.0)], &[r], &[r], &[], &[], 1e-5).unwrap();
        let v = serde_json::to_value(&cmp).unwrap();
        let o = v.as_object().unwrap();
        assert_eq!(o.len(), 3);
        assert_eq!(o["cycle"].as_object().unwrap().len(), 10);
        assert_eq!(o["waveform"].as_object().unwrap().len(), 3);
        assert_eq!(o["max_rel_err"], 0.0);
    }
}
