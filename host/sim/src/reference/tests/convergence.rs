//! The reference converges: coarse against fine tolerances, and its integration methods
//! against each other.

use super::*;

#[test]
fn converges_on_the_paper_case() {
    // rtol 1e-8 against 1e-10: per-cycle energies agree to 1e-6.
    for model in [PaperModel::Hyp, PaperModel::Vc, PaperModel::Ve] {
        let spec = paper_spec(model, DiodeLaw::NoReverse);
        let coarse = paper_run(&spec, 3.0, 0.5, 1.0, 1e-8);
        let fine = paper_run(&spec, 3.0, 0.5, 1.0, 1e-10);
        assert_converged(
            &format!("{model:?}"),
            &coarse.windows[0],
            &fine.windows[0],
            1e-6,
            false,
        );
    }
}

#[test]
fn converges_uniaxial() {
    // The paper's uniaxial equal-capacitance case (λo = 10.621, Λ = 2.34, Rext = 1 GΩ), VC.
    // ΔE and E_C are a fifth of E_in here: they are held to 1e-6 of the invested energy.
    let mut spec = paper_spec(PaperModel::Vc, DiodeLaw::NoReverse);
    spec.loading = Loading::Uniaxial;
    spec.circuit.rext_ohm = 1e9;
    let coarse = paper_run(&spec, 10.621, 2.34, 1.0, 1e-8);
    let fine = paper_run(&spec, 10.621, 2.34, 1.0, 1e-10);
    assert_converged(
        "VC uniaxial",
        &coarse.windows[0],
        &fine.windows[0],
        1e-6,
        true,
    );
}

#[test]
fn integration_methods_agree() {
    let spec = paper_spec(PaperModel::Vc, DiodeLaw::NoReverse);
    let exc = CosineExcitation::paper(3.0, 0.5, 1.0, 1000.0);
    let config = ReferenceConfig {
        rtol: 1e-9,
        t_end: 10.0,
        windows: vec![(9.0, 10.0)],
        sample_times: vec![10.0],
    };
    let bdf = simulate(&spec, &exc, &config).unwrap();
    for method in [Method::Esdirk34, Method::TrBdf2] {
        let other = simulate_with(
            &spec,
            &exc,
            &config,
            &SolverOptions {
                method,
                ..Default::default()
            },
        )
        .unwrap();
        let (a, b) = (&other.windows[0], &bdf.windows[0]);
        assert_converged(&format!("{method:?}"), a, b, 2e-5, false);
        assert!(rel(other.samples[0].charge_c, bdf.samples[0].charge_c) < 1e-6);
    }
}
