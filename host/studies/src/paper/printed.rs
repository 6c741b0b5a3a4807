//! The printed evolution law eq. (45) applied on top of a run, for the
//! investigation of the deviations (docs/model.md §5 calls it a misprint; deg integrates the law
//! derived from eq. (27)).
//!
//! The circuit does not depend on λv (C and ε depend on λ alone), so E_in, E_out, ΔE and the
//! electrical part of the stress are those of the run; only the branch stress changes. λv is
//! re-integrated from λv(0) = λmin with the printed law ([`crate::lambda_max::reintegrate`]), and over the
//! window (docs/model.md §6, equibiaxial, m = 2)
//! - W_mech(printed) = W_mech + m V0 ∫ Σ [S_br(λ, λv,printed) − S_br(λ, λv)] λ̇ dt,
//! - D_v(printed) = V0 ∫ Σ F(λ, λv,printed) λ̇v,printed dt, F = −∂W/∂λv,
//! - η = ΔE / (E_in + W_mech(printed)),
//!
//! by the trapezoidal rule on every step of the window (1000 per period by default; the error
//! is ~1e-6 relative). Uniaxially the printed law is the derived one and nothing changes.

use super::cases::PaperCase;
use crate::lambda_max::{reintegrate, EvolutionLaw};
use crate::sweep::PointResult;
use deg_scenario::case::Case;
use deg_sim::error::HostError;
use deg_sim::model::ModelSpec;
use deg_sim::progress::Progress;
use deg_sim::record::Sample;
use deg_sim::report::CycleMetrics;
use deg_sim::signal::Excitation;

/// The case's window metrics with λv following the printed law.
pub fn evaluate(case: &PaperCase) -> Result<PointResult, HostError> {
    let c = Case::cosine(&case.settings())?;
    let window = c.window()?;
    let dt = c.dt_s();
    let sc = &c.scenario;
    let spec = &sc.spec;
    let outcome = c.run_window(&Progress::hidden())?;
    let v0 = spec.volume_m3();
    let mut metrics = CycleMetrics::from_energies(&outcome.windows[0], v0);
    let original = outcome.samples[0].clone();
    let mut grids = vec![original.clone()];
    let law = case.law;
    if !law.is_runs(spec.loading) && !spec.branches.is_empty() {
        let exc = c.excitation();
        reintegrate(spec, exc, dt, &mut grids, law, exc.stretch(0.0));
        let (dw, dv) = printed_changes(spec, exc, law, &original, &grids[0]);
        let to_kj = 1e-3 / v0;
        metrics.w_mech += dw * to_kj;
        metrics.d_viscous = dv * to_kj;
        let invested = metrics.e_in + metrics.w_mech;
        metrics.eta = if invested != 0.0 {
            metrics.delta_e / invested
        } else {
            0.0
        };
    }
    let min_stress_pa = grids[0]
        .iter()
        .map(|s| s.stress_1_pa.min(s.stress_2_pa))
        .fold(f64::INFINITY, f64::min);
    let envelope = deg_sim::failure::CycleEnvelope::from_samples(grids[0].get(1..).unwrap_or(&[]))
        .ok_or_else(|| HostError::from(deg_sim::error::InternalError::EmptyWindow))?;
    Ok(PointResult {
        metrics,
        min_stress_pa,
        envelope,
        window_s: window.times(dt),
        engine: sc.engine,
        warnings: c.warnings(&outcome),
    })
}

/// The changes the printed law makes over the window, J: to W_mech, m V0 ∫ ΔS_br λ̇ dt, and
/// D_v itself, V0 ∫ Σ F λ̇v dt, by the trapezoidal rule on the samples (`original` the run's,
/// `printed` with λv re-integrated under `law`).
fn printed_changes(
    spec: &ModelSpec,
    exc: &dyn Excitation,
    law: EvolutionLaw,
    original: &[Sample],
    printed: &[Sample],
) -> (f64, f64) {
    let v0 = spec.volume_m3();
    let mu = spec.shear_modulus_pa;
    let loading = spec.loading;
    let m: f64 = loading.loaded_directions();
    // Integrands at each sample: m V0 ΔS λ̇ and V0 Σ F λ̇v (W).
    let power = |k: usize| -> (f64, f64) {
        let (a, b) = (&original[k], &printed[k]);
        let rate = exc.stretch_rate(b.t);
        let kin = loading.kinematics(b.stretch);
        let dv: f64 = spec
            .branches
            .iter()
            .zip(&b.viscous_stretch)
            .map(|(br, &lv)| {
                let bm = br.beta * mu;
                loading.viscous_force(bm, &kin, lv)
                    * law.rate(loading, bm * br.gamma_dot_per_pa_s, b.stretch, lv)
            })
            .sum();
        (m * v0 * (b.stress_1_pa - a.stress_1_pa) * rate, v0 * dv)
    };
    let (mut dw, mut dv) = (0.0, 0.0);
    for k in 1..original.len() {
        let h = original[k].t - original[k - 1].t;
        let (p0, q0) = power(k - 1);
        let (p1, q1) = power(k);
        dw += 0.5 * h * (p0 + p1);
        dv += 0.5 * h * (q0 + q1);
    }
    (dw, dv)
}
