//! Accuracy of the core on the paper's case (λo = 3, Λ = 0.5, Rext = 0.1 GΩ, f = 1 Hz, cycle
//! [200, 201] s): against a converged solution, and its observed order.
//!
//! "Converged" is the core itself at 32 000 steps per cycle in f64, whose own error is below 1e-8
//! by the order-2 behaviour shown here (the ratio test). The host's reference solver checks the
//! same numbers independently in `host/tests`.
use deg::core_cycle;
use deg_core::{Energies, Loading, Params, Real};

const SPC: u32 = 1000;
const FINE: u32 = 32_000;

fn check<const N: usize>(name: &str, p64: Params<f64, N>, p32: Params<f32, N>)
where
    Params<f64, N>: Copy,
{
    let fine = core_cycle(p64, 3.0, 0.5, 1.0, FINE, 200);
    let e64 = core_cycle(p64, 3.0, 0.5, 1.0, SPC, 200);
    let e32 = core_cycle(p32, 3.0, 0.5, 1.0, SPC, 200);
    // Relative errors, except where a quantity is a tiny net of large flows: uniaxial, E_in ≈
    // E_out ≈ 1 kJ/m³ while ΔE ≈ −1e-3, and HYP's W_mech ≈ 2e-5 is the area of a loop whose
    // sides are ~0.1 kJ/m³ of elastic work. There the error is measured against 1 % of the
    // energy invested (E_in + W_mech), the scale on which η = ΔE/(E_in + W_mech) sees it. f32
    // resolves HYP uniaxial W_mech only to ~9 % of itself (2e-6 of the invested energy): its
    // ~1 mV noise on a 1 kV φC is the loop's width. Every other case is a plain relative error.
    let floor = 0.01 * (fine.e_in + fine.w_mech);
    let err = |e: &Energies<f64>| {
        [
            (e.delta_e() - fine.delta_e()).abs() / fine.delta_e().abs().max(floor),
            (e.w_mech - fine.w_mech).abs() / fine.w_mech.abs().max(floor),
            (e.eta() - fine.eta()).abs() / fine.eta().abs().max(0.01),
        ]
    };
    let (a, b) = (err(&e64), err(&e32));
    println!("{name}: f64 {a:?}  f32 {b:?}");
    for (q, (x, y)) in ["delta_e", "w_mech", "eta"]
        .iter()
        .zip(a.iter().zip(b.iter()))
    {
        assert!(*x <= 1e-3, "{name} f64 {q}: relative error {x:.3e} > 0.1 %");
        assert!(*y <= 5e-3, "{name} f32 {q}: relative error {y:.3e} > 0.5 %");
    }
}

fn both<T: Real>(ld: Loading) -> (Params<T, 0>, Params<T, 1>, Params<T, 1>) {
    (
        Params::paper_hyp().with_loading(ld),
        Params::paper_vc().with_loading(ld),
        Params::paper_ve().with_loading(ld),
    )
}

#[test]
fn thousand_steps_per_cycle_are_within_tolerance_of_converged() {
    for ld in [Loading::Equibiaxial, Loading::Uniaxial] {
        let (h64, c64, v64) = both::<f64>(ld);
        let (h32, c32, v32) = both::<f32>(ld);
        check(&format!("HYP {ld:?}"), h64, h32);
        check(&format!("VC {ld:?}"), c64, c32);
        check(&format!("VE {ld:?}"), v64, v32);
    }
}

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
