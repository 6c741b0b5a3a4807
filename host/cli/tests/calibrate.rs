//! `deg calibrate` through its library functions: the synthetic data, parameter recovery, the
//! relaxation time, output formats, and bad-data errors without partial outputs.

use deg_sim::core::{Branch, Permittivity};
use deg_sim::core::{PAPER_BETA, PAPER_GAMMA_DOT_PER_PA_S, PAPER_SHEAR_MODULUS_PA};
use deg_studies::calibrate::data::{parse_permittivity, parse_tensile, read_tensile, TensileData};
use deg_studies::calibrate::mechanical::{self, pack};
use deg_studies::calibrate::permittivity::{self, alpha_covariance, PAPER_A};
use deg_studies::calibrate::synth::{self, PERMITTIVITY_NOISE};
use deg_studies::calibrate::tensile;
use std::path::{Path, PathBuf};

const PAPER_ALPHA: [f64; 4] = [0.85362, -0.18891, 0.62074, -0.07079];

fn synthetic(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../data/synthetic")
        .join(name)
}

fn paper_branch() -> Branch<f64> {
    Branch {
        beta: PAPER_BETA,
        gamma_dot_per_pa_s: PAPER_GAMMA_DOT_PER_PA_S,
    }
}

/// The committed files are exactly what the seeded generator writes (`deg calibrate synth`).
#[test]
fn synthetic_files_match_the_generator() {
    let t = std::fs::read_to_string(synthetic("tensile.csv")).unwrap();
    assert_eq!(t, synth::tensile_csv(&synth::tensile_samples(1.0)));
    let p = std::fs::read_to_string(synthetic("permittivity.csv")).unwrap();
    assert_eq!(
        p,
        synth::permittivity_csv(&synth::permittivity_samples(1.0))
    );
    assert!(t.starts_with("# SYNTHETIC") && p.starts_with("# SYNTHETIC"));
}

/// Paper eq. (31): τ = 2/(βμΓ̇) ≈ 45 s for Table 1 ("approximately equal to
/// 45 seconds"; 45.02 s exactly).
#[test]
fn paper_parameters_give_tau_45_s() {
    let tau = paper_branch().relaxation_time_s(PAPER_SHEAR_MODULUS_PA);
    assert!((tau - 45.0).abs() < 0.1, "τ = {tau} s");
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// Noise-free data (the generator with noise 0; stresses rounded to 0.01 Pa, 1e-7 of the
/// stress) must give back the paper's parameters to the optimiser's precision: this checks the
/// forward model, the log parametrisation and Nelder–Mead with its restarts, not statistics.
#[test]
fn exact_tensile_data_recover_the_paper_parameters() {
    let csv = synth::tensile_csv(&synth::tensile_samples(0.0));
    let d = parse_tensile(Path::new("exact.csv"), csv.as_bytes()).unwrap();
    let fit = mechanical::fit(&d, 1).unwrap();
    let b = fit.branches[0];
    assert!(
        rel(fit.shear_modulus_pa, PAPER_SHEAR_MODULUS_PA) < 1e-5,
        "{fit:?}"
    );
    assert!(rel(b.beta, PAPER_BETA) < 1e-5, "{fit:?}");
    assert!(
        rel(b.gamma_dot_per_pa_s, PAPER_GAMMA_DOT_PER_PA_S) < 1e-5,
        "{fit:?}"
    );
    assert!(
        rel(
            fit.relaxation_times_s()[0],
            2.0 / (PAPER_BETA * PAPER_SHEAR_MODULUS_PA * PAPER_GAMMA_DOT_PER_PA_S)
        ) < 1e-5
    );
    assert!(fit.rms_pa < 0.1, "rms {} Pa", fit.rms_pa);
}

/// The noisy synthetic tensile data (σ_i = 0.01|S_i| + 200 Pa, independent Gaussian, seed
/// 20160401) recover the paper's μ, β, Γ̇ and τ within 4 standard deviations of the estimator.
///
/// Why 4σ is the tolerance the noise justifies: to first order in the noise, the least-squares
/// estimate of the log parameters x is x_true + (JᵀJ)⁻¹Jᵀε, a Gaussian with covariance
/// (JᵀJ)⁻¹ Jᵀ diag(σ_i²) J (JᵀJ)⁻¹, where J = ∂S_sim/∂x at the true parameters is the
/// sensitivity of the model stress (computed here by central differences). So |x̂ − x| ≤ 4σ_x
/// fails with probability 6e-5 per parameter for an honest fit, and the bound scales with the
/// noise level instead of being tuned to the one seed. The σ_x themselves are asserted small
/// (μ, β < 2 %, Γ̇, τ < 5 %), so that the test is not vacuous; the measured errors are in
/// docs/calibration.md. The fit's L2 error must also be no larger than the true parameters'
/// (Nelder–Mead found the minimum, not just a point near the truth).
#[test]
fn noisy_tensile_data_recover_the_paper_parameters_within_the_noise() {
    let d = read_tensile(&synthetic("tensile.csv")).unwrap();
    let fit = mechanical::fit(&d, 1).unwrap();
    let x_true = pack(PAPER_SHEAR_MODULUS_PA, &[paper_branch()]);
    let x_fit = pack(fit.shear_modulus_pa, &fit.branches);
    let var = noise_variances(&d);
    let cov = mechanical::log_covariance(&d, &x_true, &var).unwrap();
    // ln τ = ln 2 − (ln μ + ln β + ln Γ̇): variance = Σ of the 3×3 covariance block.
    let var_tau: f64 = (0..3)
        .flat_map(|i| (0..3).map(move |k| (i, k)))
        .map(|(i, k)| cov[(i, k)])
        .sum();
    let sd = [
        cov[(0, 0)].sqrt(),
        cov[(1, 1)].sqrt(),
        cov[(2, 2)].sqrt(),
        var_tau.sqrt(),
    ];
    let err = [
        x_fit[0] - x_true[0],
        x_fit[1] - x_true[1],
        x_fit[2] - x_true[2],
        -(x_fit[0] + x_fit[1] + x_fit[2]) + (x_true[0] + x_true[1] + x_true[2]),
    ];
    within_4_sigma(
        &["ln μ", "ln β", "ln Γ̇", "ln τ"],
        &err,
        &sd,
        &[0.02, 0.02, 0.05, 0.05],
    );
    let (mu, b) = (PAPER_SHEAR_MODULUS_PA, vec![paper_branch()]);
    let r_true: f64 = mechanical::residuals(&d, mu, &b)
        .unwrap()
        .iter()
        .map(|r| r * r)
        .sum::<f64>()
        .sqrt();
    assert!(
        fit.residual_pa <= r_true * (1.0 + 1e-9),
        "{} > {}",
        fit.residual_pa,
        r_true
    );
    // The reported τ is eq. (31) of the reported parameters.
    let b = fit.branches[0];
    assert!(
        rel(
            fit.relaxation_times_s()[0],
            2.0 / (b.beta * fit.shear_modulus_pa * b.gamma_dot_per_pa_s)
        ) < 1e-12
    );
}

/// Each estimate's error is within 4σ, and each σ below its limit (so the bound means something).
fn within_4_sigma(names: &[&str], err: &[f64], sd: &[f64], limits: &[f64]) {
    for i in 0..names.len() {
        eprintln!("{}: error {:+.4}, σ {:.4}", names[i], err[i], sd[i]);
        assert!(
            sd[i] < limits[i],
            "{}: σ = {} is not small",
            names[i],
            sd[i]
        );
        assert!(
            err[i].abs() <= 4.0 * sd[i],
            "{}: error {} > 4σ = {}",
            names[i],
            err[i],
            4.0 * sd[i]
        );
    }
}

/// σ_i² of each sample of `d` (curve by curve) from the generator's noise model.
fn noise_variances(d: &TensileData) -> Vec<f64> {
    let samples = synth::tensile_samples(1.0);
    d.curves
        .iter()
        .flat_map(|c| c.time_s.iter().map(move |&t| (c.strain_rate_per_s, t)))
        .map(|(rate, t)| {
            let s = samples
                .iter()
                .find(|s| s.strain_rate_per_s == rate && (s.time_s - t).abs() < 1e-9)
                .expect("a sample of the generator");
            s.sigma_pa * s.sigma_pa
        })
        .collect()
}

/// More branches never fit worse (the models are nested), and N = 0 fits μ alone.
#[test]
fn more_branches_fit_at_least_as_well() {
    let d = read_tensile(&synthetic("tensile.csv")).unwrap();
    let r0 = mechanical::fit(&d, 0).unwrap();
    let r1 = mechanical::fit(&d, 1).unwrap();
    let r2 = mechanical::fit(&d, 2).unwrap();
    assert!(r0.branches.is_empty());
    assert!(r1.residual_pa < 0.5 * r0.residual_pa);
    assert!(r2.residual_pa <= r1.residual_pa * (1.0 + 1e-9));
    let taus = r2.relaxation_times_s();
    assert!(taus[0] <= taus[1], "branches sorted by τ: {taus:?}");
}

/// Noise-free permittivity data give back the paper's α0..α3 (A held at the paper's value).
#[test]
fn exact_permittivity_data_recover_the_paper_law() {
    let csv = synth::permittivity_csv(&synth::permittivity_samples(0.0));
    let d = parse_permittivity(Path::new("exact.csv"), csv.as_bytes()).unwrap();
    let fit = permittivity::fit(&d, PAPER_A).unwrap();
    for (got, want) in fit.alpha.iter().zip(PAPER_ALPHA) {
        assert!(rel(*got, want) < 1e-4, "{:?}", fit.alpha);
    }
    assert!(fit.rms < 1e-5);
}

/// The noisy synthetic permittivity (σ = 0.02 absolute, independent Gaussian, seed 20160402)
/// recovers α0..α3 within 4σ of the estimator, with A held at the paper's 4.67636.
///
/// The argument is the one of the tensile test: to first order the estimate is Gaussian about
/// the truth with covariance σ²(JᵀJ)⁻¹, J = ∂ε_r/∂α at the paper's law over the 31 stretches;
/// 4σ fails with probability 6e-5 per parameter. α2 and α3 are the weakly determined ones
/// (the atan's shift and scale trade off over I1 ∈ [3, 32]); their σ is asserted below 15 %
/// and 10 % of the value, α0, α1 below 1 % and 8 %, so that the bound means something.
#[test]
fn noisy_permittivity_recovers_the_paper_law_within_the_noise() {
    let d = parse_permittivity(
        &synthetic("permittivity.csv"),
        std::fs::read(synthetic("permittivity.csv"))
            .unwrap()
            .as_slice(),
    )
    .unwrap();
    let fit = permittivity::fit(&d, PAPER_A).unwrap();
    let var = vec![PERMITTIVITY_NOISE * PERMITTIVITY_NOISE; d.stretch.len()];
    let cov = alpha_covariance(&d, PAPER_A, PAPER_ALPHA, &var).unwrap();
    let limits = [0.01, 0.08, 0.15, 0.10];
    for i in 0..4 {
        let sd = cov[(i, i)].sqrt();
        let err = fit.alpha[i] - PAPER_ALPHA[i];
        eprintln!(
            "α{i}: {} (true {}), error {err:+.5}, σ {sd:.5}",
            fit.alpha[i], PAPER_ALPHA[i]
        );
        assert!(sd < limits[i] * PAPER_ALPHA[i].abs(), "α{i}: σ = {sd}");
        assert!(
            err.abs() <= 4.0 * sd,
            "α{i}: error {err} > 4σ = {}",
            4.0 * sd
        );
    }
    let law = fit.permittivity();
    law.validate().unwrap();
    assert!(fit.alpha[1] <= 0.0, "sign convention α1 ≤ 0");
    let r_true: f64 = permittivity::residuals(&d, PAPER_A, PAPER_ALPHA)
        .iter()
        .map(|r| r * r)
        .sum::<f64>()
        .sqrt();
    assert!(fit.residual <= r_true * (1.0 + 1e-9));
}

/// A is a gauge: fitting with another A gives the same ε_r(λ) (α0, α1 scaled with A, α2, α3
/// unchanged) and the same residual.
#[test]
fn permittivity_gauge_a_changes_nothing_observable() {
    let csv = std::fs::read_to_string(synthetic("permittivity.csv")).unwrap();
    let d = parse_permittivity(Path::new("p.csv"), csv.as_bytes()).unwrap();
    let f1 = permittivity::fit(&d, PAPER_A).unwrap();
    let f2 = permittivity::fit(&d, 1.0).unwrap();
    assert!(
        rel(f2.residual, f1.residual) < 1e-6,
        "{} vs {}",
        f2.residual,
        f1.residual
    );
    for l in [1.0, 2.0, 3.0, 4.0] {
        let e1 = permittivity::eps_r(f1.a, f1.alpha, l);
        let e2 = permittivity::eps_r(f2.a, f2.alpha, l);
        assert!(rel(e1, e2) < 1e-5, "λ = {l}: {e1} vs {e2}");
    }
    assert!(rel(f2.alpha[0] * PAPER_A, f1.alpha[0]) < 1e-4);
    // The core's law and the paper's table agree on the quasi-static ε_r at λ = 1.
    let (e, _) = Permittivity::<f64>::paper_quasi_static().relative_with_derivative(3.0);
    assert!((e - 6.246).abs() < 1e-3);
}

/// A stretch column instead of time: the same fit (t = ln λ / δ̇).
#[test]
fn stretch_column_is_equivalent_to_time() {
    let samples = synth::tensile_samples(0.0);
    let mut csv = String::from("strain_rate_per_s,stretch,nominal_stress_pa\n");
    for s in &samples {
        csv.push_str(&format!(
            "{},{:.17},{}\n",
            s.strain_rate_per_s,
            synth::sample_stretch(s),
            s.stress_pa
        ));
    }
    let d = parse_tensile(Path::new("s.csv"), csv.as_bytes()).unwrap();
    let fit = mechanical::fit(&d, 1).unwrap();
    assert!(rel(fit.shear_modulus_pa, PAPER_SHEAR_MODULUS_PA) < 1e-5);
    assert!(rel(fit.relaxation_times_s()[0], 45.018) < 1e-3);
}

/// The start heuristics are not tuned to the paper's values: exact data of other materials
/// (a stiff fast one, a soft slow one, one strain rate only) and the paper's 200 kHz
/// permittivity set are recovered as well.
#[test]
fn other_materials_are_recovered_from_exact_data() {
    for (mu, beta, tau, rates) in [
        (1e5, 3.0, 8.0, vec![7e-3, 1.5e-2, 3e-2]),
        (1e4, 0.3, 300.0, vec![7e-3, 1.5e-2, 3e-2]),
        (5e5, 10.0, 2.0, vec![1e-2]),
    ] {
        let b = Branch {
            beta,
            gamma_dot_per_pa_s: 2.0 / (beta * mu * tau),
        };
        let mut csv = String::from("strain_rate_per_s,time_s,nominal_stress_pa\n");
        for &r in &rates {
            let t_end = tensile::time_at(r, 4.0);
            let ts: Vec<f64> = (1..=30).map(|i| t_end * i as f64 / 30.0).collect();
            let s =
                tensile::nominal_stress(mu, &[b], r, &ts, tensile::Tolerance::default()).unwrap();
            for (t, s) in ts.iter().zip(s) {
                csv.push_str(&format!("{r},{t:?},{s:?}\n"));
            }
        }
        let d = parse_tensile(Path::new("x.csv"), csv.as_bytes()).unwrap();
        let f = mechanical::fit(&d, 1).unwrap();
        assert!(rel(f.shear_modulus_pa, mu) < 1e-5, "{f:?}");
        assert!(rel(f.branches[0].beta, beta) < 1e-5, "{f:?}");
        assert!(rel(f.relaxation_times_s()[0], tau) < 1e-5, "{f:?}");
    }
    let Permittivity::Electrostrictive { a, alpha } = Permittivity::<f64>::paper_200khz() else {
        unreachable!("electrostrictive")
    };
    let mut csv = String::from("stretch,eps_r\n");
    for i in 0..=30 {
        let l = 1.0 + 0.1 * i as f64;
        csv.push_str(&format!("{l:?},{:?}\n", permittivity::eps_r(a, alpha, l)));
    }
    let d = parse_permittivity(Path::new("p.csv"), csv.as_bytes()).unwrap();
    let f = permittivity::fit(&d, a).unwrap();
    for (got, want) in f.alpha.iter().zip(alpha) {
        assert!(rel(*got, want) < 1e-6, "{:?} vs {alpha:?}", f.alpha);
    }
}
