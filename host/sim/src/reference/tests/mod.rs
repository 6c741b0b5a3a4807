//! Tests of the reference solver: convergence, the paper's tables (docs/model.md §8), the energy
//! balances (§6), the analytic Jacobians, samples and configuration, one module each; the
//! helpers they share are here.

mod balances;
mod convergence;
mod derivatives;
mod paper_tables;
mod robustness;
mod samples;

use super::constants::{Constants, CHARGE};
use super::quadrature::NOUT;
use super::*;
use crate::model::PaperModel;
use crate::signal::CosineExcitation;
use deg_core::{DiodeLaw, Loading, StressForm};

fn paper_spec(model: PaperModel, law: DiodeLaw) -> ModelSpec {
    let mut spec = ModelSpec::paper(model);
    spec.circuit.diode.law = law;
    spec
}

/// The paper's cycle "after 200 s": window [200, 200 + T] (docs/model.md §7).
fn paper_window(f: f64) -> (f64, f64) {
    (200.0, 200.0 + 1.0 / f)
}

/// Runs the paper's drive (λo, Λ, f, 1 kV) over the paper's window.
fn paper_run(spec: &ModelSpec, mean: f64, amplitude: f64, f: f64, rtol: f64) -> ReferenceResult {
    let window = paper_window(f);
    let exc = CosineExcitation::paper(mean, amplitude, f, 1000.0);
    simulate(
        spec,
        &exc,
        &ReferenceConfig {
            rtol,
            t_end: window.1,
            windows: vec![window],
            sample_times: vec![],
        },
    )
    .expect("reference run")
}

/// J → kJ/m³ per V0 (docs/model.md §1).
fn per_volume(spec: &ModelSpec, e: &Energies<f64>) -> Energies<f64> {
    e.scaled(1e-3 / spec.volume_m3())
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// Asserts that two solutions of the same window agree: the energy flows (E_in, E_out,
/// W_mech, D_v, D_Ri) to `tol` of their own values; the net ΔE and E_C to `tol` of their own
/// values too, or, with `net_to_invested`, of the invested energy E_in + W_mech (for cases
/// where they are a small difference of large flows); the diode and electrode losses to `tol`
/// of the invested energy and 20 `tol` of their own. Those two are ill-conditioned in the
/// state: i_Rs·Rs is v_N − φC, a few volts out of a kilovolt while the diode conducts, so a
/// relative error δ of φC becomes ≈ 2φC/(i_Rs Rs)·δ ≈ 60δ in D_Rs (and likewise in D_D),
/// while they are 1e-2 and 1e-4 of the energy that flows.
fn assert_converged(
    label: &str,
    coarse: &Energies<f64>,
    fine: &Energies<f64>,
    tol: f64,
    net_to_invested: bool,
) {
    let invested = fine.e_in + fine.w_mech;
    let check = |name: &str, a: f64, b: f64, scale: f64| {
        let r = (a - b).abs() / scale;
        assert!(r <= tol, "{label} {name}: {a} vs {b} ({r:e} of {scale})");
    };
    for (name, a, b) in [
        ("E_in", coarse.e_in, fine.e_in),
        ("E_out", coarse.e_out, fine.e_out),
        ("W_mech", coarse.w_mech, fine.w_mech),
        ("D_Ri", coarse.d_ri, fine.d_ri),
    ] {
        check(name, a, b, b.abs());
    }
    if fine.d_viscous != 0.0 {
        check("D_v", coarse.d_viscous, fine.d_viscous, fine.d_viscous);
    }
    for (name, a, b) in [
        ("dE", coarse.delta_e(), fine.delta_e()),
        ("E_C", coarse.e_c, fine.e_c),
    ] {
        check(name, a, b, if net_to_invested { invested } else { b.abs() });
    }
    for (name, a, b) in [
        ("D_D", coarse.d_diode, fine.d_diode),
        ("D_Rs", coarse.d_rs, fine.d_rs),
    ] {
        check(name, a, b, invested);
        assert!(rel(a, b) <= 20.0 * tol, "{label} {name}: {a} vs {b}");
    }
}
