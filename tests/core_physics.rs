//! Physics invariants of the core: relaxation time, stresses as energy derivatives, energy
//! balances (docs/model.md §5, §6).
use deg::paper_drive;
use deg_core::equilibrium_energy;
use deg_core::{
    Generator, InitialState, Loading, Params, Permittivity, StepInput, StressForm,
    VACUUM_PERMITTIVITY,
};

/// λv relaxes towards a held λ with τ = 2/(βμΓ̇) = 45.02 s (docs/model.md §5), within 0.5 %, in
/// both loading modes, from a small initial mismatch.
#[test]
fn small_strain_relaxation_time_is_45_s() {
    let tau_expected: f64 = 2.0 / (1.46846 * 0.02746e6 * 1.10174e-6);
    assert!((tau_expected - 45.02).abs() < 0.01);
    for loading in [Loading::Equibiaxial, Loading::Uniaxial] {
        for stretch in [1.5, 3.0] {
            let p = Params::<f64, 1>::paper_vc().with_loading(loading);
            let mut init = InitialState::relaxed(stretch);
            init.viscous_stretch = [stretch * (1.0 - 1e-4)];
            let mut g: Generator<f64, 1> = Generator::new(p, init).unwrap();
            let dt = 0.01;
            let gap0 = stretch - init.viscous_stretch[0];
            let mut gap_t = gap0;
            for _ in 0..9000 {
                let out = g.step(StepInput {
                    stretch,
                    battery_v: 0.0,
                    dt_s: dt,
                });
                gap_t = stretch - out.viscous_stretch[0];
            }
            let tau = 90.0 / (gap0 / gap_t).ln();
            println!("{loading:?} λ = {stretch}: τ = {tau:.3} s");
            assert!(
                ((tau - tau_expected) / tau_expected).abs() < 5e-3,
                "τ = {tau}"
            );
        }
    }
}

/// Central difference of f at x.
fn derivative(f: impl Fn(f64) -> f64, x: f64) -> f64 {
    let h = 1e-5 * x.abs().max(1.0);
    (f(x + h) - f(x - h)) / (2.0 * h)
}

fn close(a: f64, b: f64, what: &str) {
    assert!(
        (a - b).abs() <= 1e-6 * b.abs().max(1.0),
        "{what}: {a} vs {b}"
    );
}

/// m·S_eq = dU_eq/dλ, m·S_branch = ∂U_b/∂λ and force = −∂U_b/∂λv at λ = `l`, λv = `lv`, for
/// the moduli μ = `mu` and βμ = `beta_mu` (Pa).
fn check_mechanical_stresses(loading: Loading, mu: f64, beta_mu: f64, l: f64, lv: f64) {
    let m: f64 = loading.loaded_directions();
    let k = loading.kinematics(l);
    let u_eq = |x: f64| equilibrium_energy(mu, &loading.kinematics(x));
    close(
        m * loading.equilibrium_stress(mu, &k),
        derivative(u_eq, l),
        "S_eq",
    );
    let u_b = |x: f64, v: f64| loading.branch_energy(beta_mu, &loading.kinematics(x), v);
    close(
        m * loading.branch_stress(beta_mu, &k, lv),
        derivative(|x| u_b(x, lv), l),
        "S_branch",
    );
    close(
        loading.viscous_force(beta_mu, &k, lv),
        -derivative(|v| u_b(l, v), lv),
        "viscous force",
    );
}

/// The electrical stress along the loading path at λ = `l` equals −(1/m) ∂/∂λ of the co-energy
/// ½ ε φ² shape/H0² at fixed φ = `phi` (V), 1/H0² = `inv_h0_sq` (1/m²): for a constant ε and
/// for the electrostrictive `ve` with the consistent term.
fn check_electric_stresses(
    loading: Loading,
    ve: &Permittivity<f64>,
    phi: f64,
    inv_h0_sq: f64,
    l: f64,
) {
    let m: f64 = loading.loaded_directions();
    let k = loading.kinematics(l);
    // Electrical: co-energy per reference volume ½ ε φ² shape / H0².
    let eps = 6.4 * VACUUM_PERMITTIVITY;
    let co = |x: f64, e: f64| 0.5 * e * phi * phi * inv_h0_sq * loading.kinematics(x).shape;
    let s_el = loading.electric_stress(eps, phi, inv_h0_sq, &k);
    let s2 = loading.second_stress(s_el, eps, phi, inv_h0_sq, &k);
    let path = match loading {
        Loading::Equibiaxial => m * s_el,
        // λ2 = λ^(-1/2): dλ2/dλ = −½ λ^(-3/2)
        Loading::Uniaxial => s_el + s2 * (-0.5 * l.powf(-1.5)),
    };
    close(path, -derivative(|x| co(x, eps), l), "S_electric");
    // Electrostrictive, consistent form.
    let eps_of =
        |x: f64| VACUUM_PERMITTIVITY * ve.relative_with_derivative(loading.kinematics(x).i1).0;
    let (er, der) = ve.relative_with_derivative(k.i1);
    let e = VACUUM_PERMITTIVITY * er;
    let s_c = loading.electric_stress(e, phi, inv_h0_sq, &k)
        + loading.electrostriction_stress(VACUUM_PERMITTIVITY * der, phi, inv_h0_sq, &k);
    let s2c = loading.second_stress(s_c, e, phi, inv_h0_sq, &k);
    let path_c = match loading {
        Loading::Equibiaxial => m * s_c,
        Loading::Uniaxial => s_c + s2c * (-0.5 * l.powf(-1.5)),
    };
    close(
        path_c,
        -derivative(|x| co(x, eps_of(x)), l),
        "S_electrostrictive",
    );
}

/// m·S_eq = dU_eq/dλ, m·S_branch = ∂U_b/∂λ, force = −∂U_b/∂λv, and the electrical stress equals
/// −(1/m) ∂/∂λ of the electrostatic co-energy ½ ε φ² shape/H0² at fixed φ (constant ε, and
/// electrostrictive with the consistent term). Uniaxial: S1 + S2 dλ2/dλ is the path derivative.
#[test]
fn stresses_are_derivatives_of_the_stored_energy() {
    let (mu, beta_mu) = (27_460.0, 1.46846 * 27_460.0);
    let (phi, inv_h0_sq) = (1234.0, 1.0e6);
    let ve = Permittivity::<f64>::paper_quasi_static();
    for loading in [Loading::Equibiaxial, Loading::Uniaxial] {
        for &l in &[1.2, 2.5, 3.0, 4.1] {
            for &lv in &[1.1, 2.7, 3.3] {
                check_mechanical_stresses(loading, mu, beta_mu, l, lv);
                check_electric_stresses(loading, &ve, phi, inv_h0_sq, l);
            }
        }
    }
}

struct Balance {
    circuit: f64,
    mechanical: f64,
    e_in: f64,
    w_mech: f64,
}

/// Runs 201 cycles of the paper's case and returns, for the last cycle, the circuit imbalance
/// ΔE − (E_C − D_D − D_Rs − D_Ri) relative to E_in, and the mechanical imbalance
/// W_mech − (E_C + D_v + Δ(U_mech + ½Q²/C)) relative to W_mech.
fn balance<const N: usize>(params: Params<f64, N>, spc: u32) -> Balance {
    let mut drive = paper_drive::<f64>(3.0, 0.5, 1.0, spc);
    let mut g: Generator<f64, N> =
        Generator::new(params, InitialState::relaxed(drive.initial_stretch())).unwrap();
    for _ in 0..200 * spc {
        g.step(drive.next_input());
    }
    g.reset_window();
    let stored0 = g.stored_mechanical_energy_j() + g.electrostatic_energy_j();
    for _ in 0..spc {
        g.step(drive.next_input());
    }
    let stored1 = g.stored_mechanical_energy_j() + g.electrostatic_energy_j();
    let e = g.window();
    Balance {
        circuit: e.circuit_imbalance() / e.e_in,
        mechanical: (e.w_mech - (e.e_c + e.d_viscous + stored1 - stored0)) / e.w_mech,
        e_in: e.e_in,
        w_mech: e.w_mech,
    }
}

#[test]
fn circuit_balance_closes_to_rounding() {
    for loading in [Loading::Equibiaxial, Loading::Uniaxial] {
        for b in [
            balance(Params::paper_vc().with_loading(loading), 1000),
            balance(Params::paper_ve().with_loading(loading), 1000),
        ] {
            println!(
                "{loading:?}: circuit imbalance {:.2e} of E_in {:.3e} J",
                b.circuit, b.e_in
            );
            assert!(b.circuit.abs() <= 1e-9);
        }
    }
}

/// W_mech = E_C + D_v + Δ(stored) holds for HYP and VC (to the scheme's O(h²): ≤ 1e-4 at 1000
/// steps per cycle, ≤ 1e-5 at 4000), and for VE only with the consistent stress; the paper's
/// substituted VE stress misses ~5–10 % (docs/model.md §5), which is reported, not hidden.
#[test]
fn mechanical_balance_holds_except_for_substituted_electrostriction() {
    for spc in [1000, 4000] {
        let tol = if spc == 1000 { 1e-4 } else { 1e-5 };
        let hyp = balance(Params::paper_hyp(), spc);
        let vc = balance(Params::paper_vc(), spc);
        let mut ve_c = Params::<f64, 1>::paper_ve();
        ve_c.options.stress_form = StressForm::Consistent;
        let ve_consistent = balance(ve_c, spc);
        let ve_substituted = balance(Params::paper_ve(), spc);
        println!(
            "{spc}: HYP {:.2e} VC {:.2e} VE consistent {:.2e} VE substituted {:.3} (W_mech {:.4e} J)",
            hyp.mechanical, vc.mechanical, ve_consistent.mechanical, ve_substituted.mechanical, ve_substituted.w_mech
        );
        assert!(hyp.mechanical.abs() <= tol);
        assert!(vc.mechanical.abs() <= tol);
        assert!(ve_consistent.mechanical.abs() <= tol);
        assert!(ve_substituted.mechanical.abs() > 0.02);
    }
}
