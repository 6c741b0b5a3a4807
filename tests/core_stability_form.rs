//! The step's stability ratio k_el/k_mech, which it forms from its own S1
//! (λ² k_mech = λ S1 + Q φC/V0 + 6λ⁻⁴(μ + Σ βμ λv⁴), docs/model.md §13), against the tangent
//! form of `deg_core::mechanical_tangent` evaluated on the step's end state, along a paper cycle
//! and across pull-in.

use deg_core::{
    mechanical_tangent, Flags, Generator, InitialState, Loading, Params, StepInput, StressForm,
};

/// 1 − k_el/k_mech by the tangent form at the model's current state: k_mech of
/// [`mechanical_tangent`], k_el = 3 Q φC/(V0 λ²).
fn tangent_margin<const N: usize>(g: &Generator<f64, N>) -> f64 {
    let p = g.params();
    let out = g.output_now();
    let mu = p.material.shear_modulus_pa;
    let beta_mu = p.material.branches.map(|b| b.beta * mu);
    let k = p.loading.kinematics(out.stretch);
    let k_mech = mechanical_tangent(p.loading, mu, &beta_mu, &k, &out.viscous_stretch);
    let q_phi = out.charge_c * out.phi_c_v / g.volume_m3();
    let k_el = 3.0 * q_phi / (out.stretch * out.stretch);
    1.0 - k_el / k_mech
}

/// Drives `g` over `steps` steps of the paper's stretch cycle (λo = 3, Λ = 0.5, 1 Hz, 1 ms) at
/// `battery` V and returns the largest difference of the two margins, relative to k_el/k_mech,
/// and whether any step was flagged UNSTABLE.
fn worst_difference<const N: usize>(
    g: &mut Generator<f64, N>,
    battery: f64,
    steps: u32,
) -> (f64, bool) {
    let mut worst = 0.0f64;
    let mut unstable = false;
    for i in 1..=steps {
        let t = f64::from(i) * 1e-3;
        let stretch = 3.0 + 0.5 * (2.0 * core::f64::consts::PI * t).cos();
        let out = g.step(StepInput {
            stretch,
            battery_v: battery,
            dt_s: 1e-3,
        });
        unstable |= out.flags.contains(Flags::UNSTABLE);
        let step_margin = g.margins().stability_margin;
        let by_tangent = tangent_margin(g);
        let scale = (1.0 - by_tangent).abs().max(1e-3);
        worst = worst.max((step_margin - by_tangent).abs() / scale);
    }
    (worst, unstable)
}

/// The two forms agree to rounding on the paper's VE and HYP models at the paper's 1 kV and at
/// a battery beyond pull-in (where the ratio passes 1 and the flag fires).
#[test]
fn the_step_form_is_the_tangent_form() {
    for battery in [1.0e3, 6.0e3] {
        let mut ve =
            Generator::new(Params::<f64, 1>::paper_ve(), InitialState::relaxed(3.5)).unwrap();
        let (d_ve, _) = worst_difference(&mut ve, battery, 3000);
        let mut hyp =
            Generator::new(Params::<f64, 0>::paper_hyp(), InitialState::relaxed(3.5)).unwrap();
        let (d_hyp, unstable) = worst_difference(&mut hyp, battery, 3000);
        println!("battery {battery} V: VE {d_ve:.2e}, HYP {d_hyp:.2e}, UNSTABLE seen {unstable}");
        assert!(
            d_ve < 1e-12 && d_hyp < 1e-12,
            "VE {d_ve:.2e}, HYP {d_hyp:.2e}"
        );
        if battery > 5.0e3 {
            assert!(unstable, "the 6 kV run should cross pull-in");
        }
    }
}

/// The consistent stress form (whose S1 carries the electrostriction term) and the uniaxial
/// loading (k_el = 0) keep their own forms: the same margins as the tangent form.
#[test]
fn the_other_forms_keep_the_tangent_form() {
    let mut consistent = Params::<f64, 1>::paper_ve();
    consistent.options.stress_form = StressForm::Consistent;
    let mut g = Generator::new(consistent, InitialState::relaxed(3.5)).unwrap();
    let (d, _) = worst_difference(&mut g, 1.0e3, 2000);
    assert!(d < 1e-12, "consistent: {d:.2e}");
    let mut uniaxial = Params::<f64, 1>::paper_ve();
    uniaxial.loading = Loading::Uniaxial;
    let mut g = Generator::new(uniaxial, InitialState::relaxed(3.5)).unwrap();
    worst_difference(&mut g, 1.0e3, 200);
    assert_eq!(g.margins().stability_margin, 1.0);
}
