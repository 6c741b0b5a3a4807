//! The analytic derivatives: the Jacobians against finite differences, the stress against the
//! stored energy.

use super::*;

/// A few states of the paper's run: blocking, conducting, at rest, reverse.
fn probe_states(c: &Constants) -> Vec<(f64, Vec<f64>)> {
    let n = c.nstates();
    let mut out = vec![];
    for (t, q, lv) in [
        (200.25, 4.0e-5, 2.9),
        (200.75, 5.5e-5, 3.1),
        (0.1, 1e-7, 2.5),
        (200.5, 9.0e-5, 3.4),
    ] {
        let mut y = vec![lv; n];
        y[CHARGE] = q;
        out.push((t, y));
    }
    out
}

#[test]
fn jacobians_match_finite_differences() {
    let exc = CosineExcitation::paper(3.0, 0.5, 1.0, 1000.0);
    for (model, loading, form) in [
        (
            PaperModel::Vc,
            Loading::Equibiaxial,
            StressForm::Substituted,
        ),
        (PaperModel::Ve, Loading::Equibiaxial, StressForm::Consistent),
        (PaperModel::Ve, Loading::Uniaxial, StressForm::Consistent),
        (PaperModel::Hyp, Loading::Uniaxial, StressForm::Substituted),
    ] {
        for law in [DiodeLaw::NoReverse, DiodeLaw::Shockley] {
            let mut spec = paper_spec(model, law);
            spec.loading = loading;
            spec.options.stress_form = form;
            let eq = rhs::Equations {
                c: Constants::new(&spec).unwrap(),
                excitation: &exc,
                limits: crate::failure::PathLimits::new(&spec),
            };
            let label = format!("{model:?} {loading:?} {law:?}");
            for (t, y) in probe_states(&eq.c) {
                for j in 0..eq.c.nstates() {
                    assert_jacobian_column_matches(&eq, &label, t, &y, j);
                }
            }
        }
    }
}

/// Asserts that column `j` of the analytic Jacobians of the right-hand side and of the powers
/// at (t, y) matches the central difference with step h = 1e-6·|y_j|: to 1e-5 of the analytic
/// entry plus 1e-9 of the function's own size over |y_j|.
fn assert_jacobian_column_matches(
    eq: &rhs::Equations<'_>,
    label: &str,
    t: f64,
    y: &[f64],
    j: usize,
) {
    let n = y.len();
    let mut v = vec![0.0; n];
    v[j] = 1.0;
    let h = 1e-6 * y[j].abs();
    let (mut yp, mut ym) = (y.to_vec(), y.to_vec());
    yp[j] += h;
    ym[j] -= h;
    let check = |name: &str, an: &[f64], fp: &[f64], fm: &[f64], scale: &[f64]| {
        for i in 0..an.len() {
            let fd = (fp[i] - fm[i]) / (2.0 * h);
            let err = (fd - an[i]).abs();
            assert!(
                err <= 1e-5 * an[i].abs() + 1e-9 * scale[i] / y[j].abs(),
                "{label} t={t} {name}[{i}]/y[{j}]: analytic {} fd {fd}",
                an[i]
            );
        }
    };
    let (mut an, mut fp, mut fm, mut f0) = (vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    eq.jac_mul(y, t, &v, &mut an);
    eq.rhs(&yp, t, &mut fp);
    eq.rhs(&ym, t, &mut fm);
    eq.rhs(y, t, &mut f0);
    let scale: Vec<f64> = f0.iter().map(|x| x.abs()).collect();
    check("rhs", &an, &fp, &fm, &scale);
    let (mut an, mut fp, mut fm, mut f0) = ([0.0; NOUT], [0.0; NOUT], [0.0; NOUT], [0.0; NOUT]);
    eq.powers_jac_mul(y, t, &v, &mut an);
    eq.powers(&yp, t, &mut fp);
    eq.powers(&ym, t, &mut fm);
    eq.powers(y, t, &mut f0);
    let scale: Vec<f64> = f0.iter().map(|x| x.abs()).collect();
    check("powers", &an, &fp, &fm, &scale);
}

#[test]
fn mechanical_stress_is_the_energy_derivative() {
    // The split of W_mech (quadrature.rs) rests on m (S_eq + Σ S_br) = ∂W_s/∂λ and
    // ∂W_s/∂λv = −F (eq. (19)): check both for the core's formulas.
    for loading in [Loading::Equibiaxial, Loading::Uniaxial] {
        let mut spec = paper_spec(PaperModel::Vc, DiodeLaw::NoReverse);
        spec.loading = loading;
        let c = Constants::new(&spec).unwrap();
        for (stretch, lv) in [(3.0, 2.6), (2.5, 3.2), (10.0, 9.0)] {
            let w = |l: f64, v: f64| mechanics::stored_energy_density(&c, l, &[v]);
            let h = 1e-6;
            let dw_dl = (w(stretch + h, lv) - w(stretch - h, lv)) / (2.0 * h);
            let dw_dv = (w(stretch, lv + h) - w(stretch, lv - h)) / (2.0 * h);
            let kin = loading.kinematics(stretch);
            let s = loading.equilibrium_stress(c.mu, &kin)
                + loading.branch_stress(c.beta_mu[0], &kin, lv);
            let f = loading.viscous_force(c.beta_mu[0], &kin, lv);
            let m = c.loaded_directions;
            assert!(
                rel(m * s, dw_dl) < 1e-7,
                "{loading:?} {stretch} {lv}: {s} {dw_dl}"
            );
            assert!(
                rel(-f, dw_dv) < 1e-6,
                "{loading:?} {stretch} {lv}: {f} {dw_dv}"
            );
        }
    }
}
