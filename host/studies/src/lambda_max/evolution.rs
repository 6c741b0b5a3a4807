//! The evolution laws of λv the stress can be evaluated with, and the re-integration of λv
//! under a law other than the run's.

use deg_core::Loading;
use deg_sim::model::ModelSpec;
use deg_sim::record::Sample;
use deg_sim::signal::Excitation;
use serde::Serialize;

deg_sim::choice! {
    /// Which evolution law of λv the stress is evaluated with.
    #[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
    #[serde(rename_all = "kebab-case")]
    pub enum EvolutionLaw {
        /// The law derived from the tensor law eq. (27), as the core and the reference
        /// integrate it (docs/model.md §5; the default).
        Derived = "derived",
        /// The equibiaxial law as printed, eq. (45) (a misprint, docs/model.md §5), for
        /// the investigation of Table 4: λv is re-integrated from λv(0) = λmin with it (RK4,
        /// step dt) and the branch stress recomputed, while the circuit's state is the run's. This is
        /// exact because the circuit does not depend on λv (C and ε depend on λ only). Uniaxially the
        /// printed law is the derived one.
        Printed = "printed",
        /// The small-strain (linear) law λ̇v = (λ − λv)/τ, τ = 2/(βμΓ̇) the derived law's
        /// relaxation time (docs/model.md §5), re-integrated on top of the run like the printed law; an
        /// alternative reading of Table 4.
        Linear = "linear",
    }
}

impl EvolutionLaw {
    /// dλv/dt in 1/s of one branch at stretch λ = `stretch` and viscous stretch λv = `lv`,
    /// `rate` = βμΓ̇ in 1/s: the derived law of the core (`Loading::viscous_rate`), the printed
    /// one ([`printed_rate`], equibiaxial; uniaxially the derived one), or the linear
    /// (βμΓ̇/2)(λ − λv) = (λ − λv)/τ.
    pub fn rate(self, loading: Loading, rate: f64, stretch: f64, lv: f64) -> f64 {
        match (self, loading) {
            (EvolutionLaw::Printed, Loading::Equibiaxial) => printed_rate(rate, stretch, lv),
            (EvolutionLaw::Linear, _) => 0.5 * rate * (stretch - lv),
            _ => {
                loading
                    .viscous_rate(rate, &loading.kinematics(stretch), lv)
                    .0
            }
        }
    }

    /// `true` if the law is the one the run integrated (nothing to re-integrate).
    pub fn is_runs(self, loading: Loading) -> bool {
        match self {
            EvolutionLaw::Derived => true,
            EvolutionLaw::Printed => loading == Loading::Uniaxial,
            EvolutionLaw::Linear => false,
        }
    }
}

/// The printed equibiaxial evolution law eq. (45), dλv/dt in 1/s with `rate` =
/// βμΓ̇ in 1/s: 2 Γ̇βμ λv [λ²/(2λv²) − ⅓(λ²/λv² + λv²/(2λ²))] = (βμΓ̇/3) λv (λ²/λv² − λv²/λ²).
pub fn printed_rate(rate: f64, stretch: f64, lv: f64) -> f64 {
    let a = stretch * stretch / (lv * lv);
    2.0 * rate * lv * (0.5 * a - (a + 1.0 / (2.0 * a)) / 3.0)
}

/// Replaces λv in the samples (any order, any number of grids) by its integral under `law`
/// from λv(0) = `lv0` with RK4 at step `dt` (landing on every sample time), and shifts S1 and
/// S2 by the change of the branch stress (S2 = S1 equibiaxially; uniaxially S2 = 0 is the
/// traction-free lateral direction and stays). The electrical term is untouched: the circuit
/// does not depend on λv (C and ε depend on λ alone).
pub fn reintegrate(
    spec: &ModelSpec,
    drive: &dyn Excitation,
    dt: f64,
    grids: &mut [Vec<Sample>],
    law: EvolutionLaw,
    lv0: f64,
) {
    let mu = spec.shear_modulus_pa;
    let loading = spec.loading;
    let rates: Vec<f64> = spec
        .branches
        .iter()
        .map(|b| b.beta * mu * b.gamma_dot_per_pa_s)
        .collect();
    let mut all: Vec<(f64, usize, usize)> = grids
        .iter()
        .enumerate()
        .flat_map(|(g, v)| v.iter().enumerate().map(move |(i, s)| (s.t, g, i)))
        .collect();
    all.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut t = 0.0;
    let mut lv = vec![lv0; rates.len()];
    let f = |t: f64, lv: f64, rate: f64| law.rate(loading, rate, drive.stretch(t), lv);
    for (ts, g, i) in all {
        while t < ts - 1e-12 * ts.max(1.0) {
            let h = dt.min(ts - t);
            for (v, &r) in lv.iter_mut().zip(&rates) {
                let k1 = f(t, *v, r);
                let k2 = f(t + 0.5 * h, *v + 0.5 * h * k1, r);
                let k3 = f(t + 0.5 * h, *v + 0.5 * h * k2, r);
                let k4 = f(t + h, *v + h * k3, r);
                *v += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
            }
            t += h;
        }
        let s = &mut grids[g][i];
        let k = loading.kinematics(s.stretch);
        let old: f64 = spec
            .branches
            .iter()
            .zip(&s.viscous_stretch)
            .map(|(b, &v)| loading.branch_stress(b.beta * mu, &k, v))
            .sum();
        let new: f64 = spec
            .branches
            .iter()
            .zip(&lv)
            .map(|(b, &v)| loading.branch_stress(b.beta * mu, &k, v))
            .sum();
        s.stress_1_pa += new - old;
        if loading == Loading::Equibiaxial {
            s.stress_2_pa += new - old;
        }
        s.viscous_stretch = lv.clone();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn printed_law_is_its_simplified_form() {
        for (l, v) in [(3.0, 2.5), (2.0, 2.7), (3.7, 3.7)] {
            let simple = (1.0 / 3.0) * v * (l * l / (v * v) - v * v / (l * l));
            assert!((printed_rate(1.0, l, v) - simple).abs() < 1e-12, "{l} {v}");
        }
        // Small-strain relaxation time 1/((4/3) βμΓ̇): 17 s for VHB-4910 (docs/model.md §5).
        let rate = 1.46846 * 27460.0 * 1.10174e-6;
        let h = 1e-6;
        let slope =
            (printed_rate(rate, 3.0, 3.0 + h) - printed_rate(rate, 3.0, 3.0 - h)) / (2.0 * h);
        assert!((-1.0 / slope - 16.8).abs() < 0.2, "{}", -1.0 / slope);
    }
}
