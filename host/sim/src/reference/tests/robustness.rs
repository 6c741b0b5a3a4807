//! Refused configurations, and runs that must finish: the corners of the paper's parameter
//! range and a recorded trace.

use super::*;

#[test]
fn rejects_bad_configurations() {
    let spec = paper_spec(PaperModel::Vc, DiodeLaw::NoReverse);
    let exc = CosineExcitation::paper(3.0, 0.5, 1.0, 1000.0);
    let base = ReferenceConfig {
        t_end: 2.0,
        ..Default::default()
    };
    for bad in [
        ReferenceConfig {
            rtol: 0.0,
            ..base.clone()
        },
        ReferenceConfig {
            t_end: f64::NAN,
            ..base.clone()
        },
        ReferenceConfig {
            windows: vec![(1.0, 3.0)],
            ..base.clone()
        },
        ReferenceConfig {
            windows: vec![(1.0, 1.0)],
            ..base.clone()
        },
        ReferenceConfig {
            sample_times: vec![-1.0],
            ..base.clone()
        },
    ] {
        assert!(simulate(&spec, &exc, &bad).is_err(), "{bad:?}");
    }
    let mut broken = spec.clone();
    broken.circuit.rs_ohm = -1.0;
    assert!(simulate(&broken, &exc, &base).is_err());
    let too_few = SolverOptions {
        max_steps: 10,
        ..Default::default()
    };
    assert!(simulate_with(&spec, &exc, &base, &too_few).is_err());
}

#[test]
fn robust_over_the_papers_parameter_range() {
    // The corners of the paper's η(f, Rext) surfaces (docs/model.md §8: f 0.1…10 Hz, Rext 1 MΩ…
    // 1 TΩ), both loadings and diode laws, three periods each: the solver must finish and the
    // circuit identity close.
    for (model, loading, mean, amplitude) in [
        (PaperModel::Ve, Loading::Equibiaxial, 3.0, 0.5),
        (PaperModel::Vc, Loading::Equibiaxial, 1.8, 0.1),
        (PaperModel::Hyp, Loading::Uniaxial, 10.621, 2.34),
    ] {
        for f in [0.1, 10.0] {
            for rext in [1e6, 1e12] {
                for law in [DiodeLaw::NoReverse, DiodeLaw::Shockley] {
                    let mut spec = paper_spec(model, law);
                    spec.loading = loading;
                    spec.circuit.rext_ohm = rext;
                    let exc = CosineExcitation::paper(mean, amplitude, f, 1000.0);
                    let t = 1.0 / f;
                    let r = simulate(
                        &spec,
                        &exc,
                        &ReferenceConfig {
                            rtol: 1e-8,
                            t_end: 3.0 * t,
                            windows: vec![(2.0 * t, 3.0 * t)],
                            sample_times: vec![],
                        },
                    )
                    .unwrap_or_else(|e| panic!("{model:?} {loading:?} {f} {rext} {law:?}: {e}"));
                    let e = &r.windows[0];
                    let scale = e.e_in.abs() + e.e_out.abs() + e.w_mech.abs();
                    assert!(
                        e.circuit_imbalance().abs() <= 1e-10 * scale,
                        "{model:?} {loading:?} {f} {rext} {law:?}: {e:?}"
                    );
                }
            }
        }
    }
}

#[test]
fn runs_on_a_recorded_trace() {
    // A 1 kHz trace of the paper's drive (PCHIP-interpolated, C¹ only): the solver copes with
    // its knots and lands within the interpolation error of the analytic drive.
    use crate::signal::{Pchip, TraceExcitation};
    let exc = CosineExcitation::paper(3.0, 0.5, 1.0, 1000.0);
    let t: Vec<f64> = (0..=20_000).map(|i| i as f64 * 1e-3).collect();
    let y: Vec<f64> = t.iter().map(|&t| exc.stretch(t)).collect();
    let trace = TraceExcitation {
        stretch: Pchip::new(t, y),
        battery: None,
        ramp: (1000.0, 0.5),
    };
    let spec = paper_spec(PaperModel::Vc, DiodeLaw::NoReverse);
    let config = ReferenceConfig {
        rtol: 1e-8,
        t_end: 20.0,
        windows: vec![(19.0, 20.0)],
        sample_times: vec![],
    };
    let a = simulate(&spec, &trace, &config).unwrap();
    let b = simulate(&spec, &exc, &config).unwrap();
    let (a, b) = (&a.windows[0], &b.windows[0]);
    assert!(rel(a.e_in, b.e_in) < 1e-4, "{} {}", a.e_in, b.e_in);
    assert!(rel(a.e_out, b.e_out) < 1e-4, "{} {}", a.e_out, b.e_out);
    assert!(rel(a.w_mech, b.w_mech) < 1e-4, "{} {}", a.w_mech, b.w_mech);
}
