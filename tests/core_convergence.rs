//! Observed convergence order of the core on the paper's case (λo = 3, Λ = 0.5, Rext = 0.1 GΩ,
//! f = 1 Hz, cycle [200, 201] s), against the core itself at 64 000 steps per cycle in f64:
//! self-convergence, because the reference's own error (~1e-7 at rtol 1e-10) would blur the
//! ratios at 8000 steps per cycle. The accuracy at the default step against the independent
//! reference is `tests/core_vs_reference.rs`.
use deg::core_cycle;
use deg_core::{Loading, Params};

/// Order 2, shown two ways against 64 000 steps per cycle:
/// - halving the step divides the error by ≥ 3.5 on 2000 → 4000 → 8000 steps per cycle;
/// - the error constant e/h² stays within a factor 2 from 500 to 8000 steps per cycle.
///
/// Between 500 and 2000 steps per cycle the W_mech and E_C error constants scatter by ±25 %
/// from one step size to the next (VE: e/h² = 14.3, 10.6, 15.5 at 500, 1000, 2000), so a single
/// halving there can show a ratio of 2.7 although e/h² stays bounded: the diode switches at
/// instants that fall anywhere inside a step, and a kink inside a step leaves an O(h²) local
/// error whose constant depends on where. ΔE, E_in and E_out are smooth in h throughout.
#[test]
fn observed_order_is_at_least_two() {
    for ld in [Loading::Equibiaxial, Loading::Uniaxial] {
        for (name, p) in [
            ("VC", Params::<f64, 1>::paper_vc().with_loading(ld)),
            ("VE", Params::<f64, 1>::paper_ve().with_loading(ld)),
        ] {
            let fine = core_cycle(p, 3.0, 0.5, 1.0, 64_000, 200);
            let steps = [500u32, 1000, 2000, 4000, 8000];
            let errs: Vec<[f64; 3]> = steps
                .iter()
                .map(|&spc| {
                    let e = core_cycle(p, 3.0, 0.5, 1.0, spc, 200);
                    [
                        (e.delta_e() - fine.delta_e()).abs(),
                        (e.w_mech - fine.w_mech).abs(),
                        (e.eta() - fine.eta()).abs(),
                    ]
                })
                .collect();
            for (k, q) in ["delta_e", "w_mech", "eta"].iter().enumerate() {
                for pair in errs[2..].windows(2) {
                    let ratio = pair[0][k] / pair[1][k];
                    println!("{name} {ld:?} {q}: ratio {ratio:.2}");
                    assert!(
                        ratio >= 3.5,
                        "{name} {ld:?} {q}: error ratio {ratio:.2} < 3.5 ({:.3e} -> {:.3e})",
                        pair[0][k],
                        pair[1][k]
                    );
                }
                let constants: Vec<f64> = steps
                    .iter()
                    .zip(&errs)
                    .map(|(&spc, e)| e[k] * (spc as f64).powi(2))
                    .collect();
                let max = constants.iter().cloned().fold(f64::MIN, f64::max);
                let min = constants.iter().cloned().fold(f64::MAX, f64::min);
                println!("{name} {ld:?} {q}: e/h^2 {constants:?}");
                assert!(
                    max <= 2.0 * min,
                    "{name} {ld:?} {q}: e/h^2 not bounded: {constants:?}"
                );
            }
        }
    }
}
