//! `Generator::step` writes its output from the values the step has in hand; this checks that
//! it is bit for bit the output `Generator::output_now` rebuilds from the state after
//! `Generator::advance`, on usual, saturated and rejected inputs, both loadings, f32 and f64.

use deg_core::{Generator, InitialState, Loading, PaperDrive, Params, Real, StepInput, StepOutput};

/// Every field's bits (NaN-safe equality).
fn bits<T: Real, const N: usize>(o: &StepOutput<T, N>) -> Vec<u64> {
    let mut v = vec![
        o.time_s.to_bits_u64(),
        o.stretch.to_bits_u64(),
        o.battery_v.to_bits_u64(),
        o.phi_c_v.to_bits_u64(),
        o.node_v.to_bits_u64(),
        o.phi_d_v.to_bits_u64(),
        o.charge_c.to_bits_u64(),
        o.capacitance_f.to_bits_u64(),
        o.i_diode_a.to_bits_u64(),
        o.i_rs_a.to_bits_u64(),
        o.i_load_a.to_bits_u64(),
        o.i_ri_a.to_bits_u64(),
        o.stress_1_pa.to_bits_u64(),
        o.stress_2_pa.to_bits_u64(),
        o.field_v_per_m.to_bits_u64(),
        o.flags.bits() as u64,
        o.diode_iterations as u64,
        o.diode_residual.to_bits_u64(),
    ];
    v.extend(o.viscous_stretch.iter().map(|l| l.to_bits_u64()));
    v
}

/// The paper's drive over `steps`, with a saturated stretch, an invalid dt and a NaN battery
/// voltage mixed in.
fn inputs<T: Real>(steps: u32) -> Vec<StepInput<T>> {
    let mut drive = PaperDrive::<T>::paper(200);
    (0..steps)
        .map(|i| {
            let mut input = drive.next_input();
            match i % 97 {
                13 => input.stretch = T::from_f64(100.0),
                29 => input.dt_s = T::ZERO,
                61 => input.battery_v = T::from_f64(f64::NAN),
                _ => {}
            }
            input
        })
        .collect()
}

fn same_outputs<T: Real, const N: usize>(params: Params<T, N>) {
    let drive = PaperDrive::<T>::paper(200);
    let initial = InitialState::relaxed(drive.initial_stretch());
    let mut stepped = Generator::new(params, initial).unwrap();
    let mut advanced = stepped.clone();
    for (i, input) in inputs::<T>(2_000).into_iter().enumerate() {
        let out = bits(stepped.step(input));
        let flags = advanced.advance(input);
        let rebuilt = advanced.output_now();
        assert_eq!(out, bits(&rebuilt), "step {i}");
        assert_eq!(flags, rebuilt.flags, "step {i}");
        assert_eq!(bits(&stepped.output_now()), out, "step {i}");
    }
}

#[test]
fn step_writes_the_output_output_now_rebuilds() {
    for loading in [Loading::Equibiaxial, Loading::Uniaxial] {
        same_outputs(Params::<f64, 0>::paper_hyp().with_loading(loading));
        same_outputs(Params::<f64, 1>::paper_ve().with_loading(loading));
        same_outputs(Params::<f32, 0>::paper_hyp().with_loading(loading));
        same_outputs(Params::<f32, 1>::paper_vc().with_loading(loading));
        same_outputs(Params::<f32, 1>::paper_ve().with_loading(loading));
    }
}
