//! Output of a fit: a text table, JSON, and a TOML material/permittivity file in the scenario
//! format (host/scenario/src/scenario_file.rs: `[material]` with `mu_pa`, `beta = [..]`,
//! `gamma_dot_per_pa_s = [..]`; `[permittivity]` with `a`, `alpha = [α0, α1, α2, α3]`). The
//! files are written by `deg_sim::output`, with the run's other outputs.

use super::data::{PermittivityData, TensileData};
use super::mechanical::MechanicalFit;
use super::permittivity::PermittivityFit;
use serde::Serialize;
use std::fmt::Write as _;

/// JSON of one branch.
#[derive(Serialize)]
struct BranchJson {
    beta: f64,
    gamma_dot_per_pa_s: f64,
    tau_s: f64,
}

/// JSON of a mechanical fit: {"mu_pa", "branches": [{"beta", "gamma_dot_per_pa_s", "tau_s"}],
/// "residual"} (residual = the paper's L2 error in Pa).
#[derive(Serialize)]
struct MechanicalJson {
    mu_pa: f64,
    branches: Vec<BranchJson>,
    residual: f64,
}

/// JSON of a permittivity fit: {"a", "alpha0".."alpha3", "residual"}.
#[derive(Serialize)]
struct PermittivityJson {
    a: f64,
    alpha0: f64,
    alpha1: f64,
    alpha2: f64,
    alpha3: f64,
    residual: f64,
}

/// The mechanical fit as JSON (one line).
pub fn mechanical_json(fit: &MechanicalFit) -> String {
    let taus = fit.relaxation_times_s();
    let j = MechanicalJson {
        mu_pa: fit.shear_modulus_pa,
        branches: fit
            .branches
            .iter()
            .zip(taus)
            .map(|(b, tau_s)| BranchJson {
                beta: b.beta,
                gamma_dot_per_pa_s: b.gamma_dot_per_pa_s,
                tau_s,
            })
            .collect(),
        residual: fit.residual_pa,
    };
    serde_json::to_string(&j).unwrap_or_default()
}

/// The permittivity fit as JSON (one line).
pub fn permittivity_json(fit: &PermittivityFit) -> String {
    let [alpha0, alpha1, alpha2, alpha3] = fit.alpha;
    serde_json::to_string(&PermittivityJson {
        a: fit.a,
        alpha0,
        alpha1,
        alpha2,
        alpha3,
        residual: fit.residual,
    })
    .unwrap_or_default()
}

fn pct(sd_ln: Option<f64>) -> String {
    match sd_ln {
        Some(s) => format!("± {:.2} %", 100.0 * s),
        None => "± ?".to_string(),
    }
}

/// The mechanical fit as a text table.
pub fn mechanical_table(fit: &MechanicalFit, data: &TensileData) -> String {
    let mut s = String::new();
    let rates: Vec<String> = data
        .curves
        .iter()
        .map(|c| format!("{}", c.strain_rate_per_s))
        .collect();
    let _ = writeln!(
        s,
        "Mechanical fit of {} ({} samples; strain rates {} 1/s), {} Maxwell branch{}",
        data.path.display(),
        fit.points,
        rates.join(", "),
        fit.branches.len(),
        if fit.branches.len() == 1 { "" } else { "es" }
    );
    let se = fit.std_err_ln.as_ref();
    let _ = writeln!(
        s,
        "  mu          = {:<14.6e} Pa          {}",
        fit.shear_modulus_pa,
        pct(se.map(|e| e.ln_mu))
    );
    branch_rows(&mut s, fit);
    let _ = writeln!(
        s,
        "  residual    = {:.6e} Pa (L2 error, paper sec. 4); RMS {:.6e} Pa",
        fit.residual_pa, fit.rms_pa
    );
    let _ = writeln!(
        s,
        "  (± : linearised standard errors, uniform noise assumed; Nelder–Mead, {} evaluations)",
        fit.evaluations
    );
    s
}

/// The mechanical fit's rows for each branch: β, Γ̇ and τ with their standard errors.
fn branch_rows(s: &mut String, fit: &MechanicalFit) {
    let se = fit.std_err_ln.as_ref();
    for (i, (b, tau)) in fit
        .branches
        .iter()
        .zip(fit.relaxation_times_s())
        .enumerate()
    {
        let e = se.map(|e| e.branches[i]);
        let _ = writeln!(s, "  branch {}:", i + 1);
        let _ = writeln!(
            s,
            "    beta      = {:<14.6e}             {}",
            b.beta,
            pct(e.map(|e| e[0]))
        );
        let _ = writeln!(
            s,
            "    Gamma_dot = {:<14.6e} 1/(s Pa)    {}",
            b.gamma_dot_per_pa_s,
            pct(e.map(|e| e[1]))
        );
        let _ = writeln!(
            s,
            "    tau       = {:<14.6e} s           {}   (tau = 2/(beta mu Gamma_dot))",
            tau,
            pct(e.map(|e| e[2]))
        );
    }
}

/// The permittivity fit as a text table.
pub fn permittivity_table(fit: &PermittivityFit, data: &PermittivityData) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "Permittivity fit of {} ({} samples), eps_r = A/(a0 + a1 atan(a2 + a3 (I1 - 3))), \
         I1 = 2 l^2 + l^-4",
        data.path.display(),
        fit.points
    );
    let _ = writeln!(
        s,
        "  A      = {:<12.6}  (held fixed: A, a0, a1 are determined only up to a common factor)",
        fit.a
    );
    for i in 0..4 {
        let e = match fit.std_err {
            Some(e) => format!("± {:.2e}", e[i]),
            None => "± ?".to_string(),
        };
        let _ = writeln!(s, "  alpha{i} = {:<12.6}  {e}", fit.alpha[i]);
    }
    let _ = writeln!(
        s,
        "  residual = {:.6e} (L2 error); RMS {:.6e}",
        fit.residual, fit.rms
    );
    let _ = writeln!(
        s,
        "  eps_r(l = 1) = {:.4}; alpha0 - |alpha1| pi/2 = {:.4} (> 0 required)",
        super::permittivity::eps_r(fit.a, fit.alpha, 1.0),
        fit.alpha[0] - fit.alpha[1].abs() * std::f64::consts::FRAC_PI_2
    );
    let _ = writeln!(
        s,
        "  (± : linearised standard errors at fixed A, uniform noise assumed; Nelder–Mead, {} \
         evaluations)",
        fit.evaluations
    );
    s
}

/// Shortest round-trip decimal of a float, always with a '.' or an exponent (a TOML float).
fn toml_float(x: f64) -> String {
    format!("{x:?}")
}

fn toml_list(v: impl Iterator<Item = f64>) -> String {
    let items: Vec<String> = v.map(toml_float).collect();
    format!("[{}]", items.join(", "))
}

/// The mechanical fit as a scenario TOML fragment (`[material]`).
pub fn mechanical_toml(fit: &MechanicalFit, data: &TensileData) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "# Material fitted by `deg calibrate mechanical` to {} ({} samples, L2 residual {:.6e} Pa).",
        data.path.display(),
        fit.points,
        fit.residual_pa
    );
    let taus: Vec<String> = fit
        .relaxation_times_s()
        .iter()
        .map(|t| format!("{t:.4} s"))
        .collect();
    let _ = writeln!(
        s,
        "# Relaxation times tau = 2/(beta mu Gamma_dot): {}",
        if taus.is_empty() {
            "none (hyperelastic)".to_string()
        } else {
            taus.join(", ")
        }
    );
    s.push_str("[material]\n");
    let _ = writeln!(s, "mu_pa = {}", toml_float(fit.shear_modulus_pa));
    let _ = writeln!(
        s,
        "beta = {}",
        toml_list(fit.branches.iter().map(|b| b.beta))
    );
    let _ = writeln!(
        s,
        "gamma_dot_per_pa_s = {}",
        toml_list(fit.branches.iter().map(|b| b.gamma_dot_per_pa_s))
    );
    s
}

/// The permittivity fit as a scenario TOML fragment (`[permittivity]`).
pub fn permittivity_toml(fit: &PermittivityFit, data: &PermittivityData) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "# Permittivity eps_r(I1) = a/(alpha0 + alpha1 atan(alpha2 + alpha3 (I1 - 3))) fitted by \
         `deg calibrate permittivity` to {} ({} samples, L2 residual {:.6e}).",
        data.path.display(),
        fit.points,
        fit.residual
    );
    s.push_str("[permittivity]\n");
    let _ = writeln!(s, "a = {}", toml_float(fit.a));
    let _ = writeln!(s, "alpha = {}", toml_list(fit.alpha.iter().copied()));
    s
}
