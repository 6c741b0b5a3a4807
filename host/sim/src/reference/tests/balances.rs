//! The energy balances (docs/model.md §6): the circuit identity and the mechanical balance.

use super::*;

#[test]
fn circuit_identity_closes() {
    // ΔE = E_C − D_D − D_Rs − D_Ri (docs/model.md §6), to rounding: the powers satisfy it pointwise.
    for model in [PaperModel::Hyp, PaperModel::Ve] {
        for law in [DiodeLaw::NoReverse, DiodeLaw::Shockley] {
            let spec = paper_spec(model, law);
            let r = paper_run(&spec, 3.0, 0.5, 1.0, 1e-8);
            let e = &r.windows[0];
            let imbalance = e.circuit_imbalance() / e.e_out;
            assert!(imbalance.abs() < 1e-10, "{model:?} {law:?}: {imbalance:e}");
        }
    }
}

/// W_mech − (E_C + D_v + Δ(stored mechanical + ½Q²/C)) over the window, relative to W_mech.
fn mechanical_imbalance(r: &ReferenceResult) -> f64 {
    let e = &r.windows[0];
    let d = &r.details[0];
    let stored =
        (d.stored_mech_j.1 - d.stored_mech_j.0) + (d.electrostatic_j.1 - d.electrostatic_j.0);
    (e.w_mech - (e.e_c + e.d_viscous + stored)) / e.w_mech
}

#[test]
fn mechanical_balance_holds_for_hyp_and_vc() {
    // docs/model.md §6: W_mech = E_C + D_v + Δ(stored mechanical + electrostatic). The reported
    // W_mech takes the mechanical terms as exact differentials (quadrature.rs), so this checks
    // the electrical work m V0 ∫ S_el λ̇ dt against E_C + Δ(½Q²/C); the direct quadrature of
    // m V0 ∫ S1 λ̇ dt checks the split.
    for model in [PaperModel::Hyp, PaperModel::Vc] {
        let spec = paper_spec(model, DiodeLaw::NoReverse);
        let r = paper_run(&spec, 3.0, 0.5, 1.0, 1e-10);
        let imbalance = mechanical_imbalance(&r);
        assert!(imbalance.abs() < 1e-7, "{model:?}: {imbalance:e}");
        let direct = r.details[0].w_mech_direct;
        let w = r.windows[0].w_mech;
        assert!(rel(direct, w) < 1e-6, "{model:?}: direct {direct} vs {w}");
    }
}

#[test]
fn ve_balance_needs_the_consistent_stress() {
    // docs/model.md §5: the substituted VE stress misses the electrical work by about 10 % at the
    // paper's 1 Hz case; the consistent one closes the balance.
    let mut spec = paper_spec(PaperModel::Ve, DiodeLaw::NoReverse);
    let substituted = mechanical_imbalance(&paper_run(&spec, 3.0, 0.5, 1.0, 1e-8));
    assert!((0.05..0.15).contains(&substituted), "{substituted:e}");
    spec.options.stress_form = StressForm::Consistent;
    let consistent = mechanical_imbalance(&paper_run(&spec, 3.0, 0.5, 1.0, 1e-10));
    assert!(consistent.abs() < 1e-7, "{consistent:e}");
}
