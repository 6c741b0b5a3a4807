//! Samples and windows: consistent with the circuit and with runs that stop there, additive
//! over adjacent windows, and the initial state at zero duration.

use super::*;

#[test]
fn samples_are_consistent_with_the_circuit_and_the_stops() {
    let spec = paper_spec(PaperModel::Ve, DiodeLaw::Shockley);
    let exc = CosineExcitation::paper(3.0, 0.5, 1.0, 1000.0);
    let times = vec![3.3, 0.0, 0.5, 1.25, 2.0, 4.0, 0.77];
    let config = ReferenceConfig {
        rtol: 1e-9,
        t_end: 4.0,
        windows: vec![(1.0, 2.0)],
        sample_times: times.clone(),
    };
    let r = simulate(&spec, &exc, &config).unwrap();
    assert_eq!(r.samples.len(), times.len());
    let c = Constants::new(&spec).unwrap();
    for (s, &t) in r.samples.iter().zip(&times) {
        assert_eq!(s.t, t);
        assert_eq!(s.stretch, exc.stretch(t));
        assert_eq!(s.battery_v, exc.battery_v(t));
        assert_eq!(s.flags, 0);
        assert_eq!(s.viscous_stretch.len(), 1);
        // KCL at N and the capacitor's voltage.
        let kcl = s.i_diode_a - s.i_rs_a - s.i_load_a;
        assert!(kcl.abs() <= 1e-12 * s.i_diode_a.abs().max(s.i_load_a.abs()).max(1e-12));
        assert!((s.i_rs_a * c.rs - (s.node_v - s.phi_c_v)).abs() < 1e-9 * s.node_v.abs().max(1.0));
        assert!(rel(s.phi_c_v * s.capacitance_f, s.charge_c) < 1e-14 || s.charge_c == 0.0);
    }
    assert_eq!(r.samples[1].charge_c, 0.0);
    assert_eq!(r.samples[1].viscous_stretch[0], 2.5);
    // An interpolated sample agrees with a run that stops there.
    for &t in &[0.77, 3.3] {
        let stop = simulate(
            &spec,
            &exc,
            &ReferenceConfig {
                rtol: 1e-9,
                t_end: t,
                windows: vec![],
                sample_times: vec![t],
            },
        )
        .unwrap();
        let i = times.iter().position(|&x| x == t).unwrap();
        let (a, b) = (&r.samples[i], &stop.samples[0]);
        assert!(
            rel(a.charge_c, b.charge_c) < 1e-6,
            "t = {t}: {} vs {}",
            a.charge_c,
            b.charge_c
        );
        assert!(
            rel(a.viscous_stretch[0], b.viscous_stretch[0]) < 1e-8,
            "t = {t}"
        );
    }
}

#[test]
fn windows_are_differences_of_the_same_run() {
    // Energies are additive over adjacent windows, and a window starting at 0 is fine.
    let spec = paper_spec(PaperModel::Vc, DiodeLaw::NoReverse);
    let exc = CosineExcitation::paper(3.0, 0.5, 1.0, 1000.0);
    let r = simulate(
        &spec,
        &exc,
        &ReferenceConfig {
            rtol: 1e-8,
            t_end: 3.0,
            windows: vec![(0.0, 3.0), (0.0, 1.5), (1.5, 3.0)],
            sample_times: vec![],
        },
    )
    .unwrap();
    let [all, a, b] = [r.windows[0], r.windows[1], r.windows[2]];
    for (x, y, z) in [
        (all.e_in, a.e_in, b.e_in),
        (all.e_out, a.e_out, b.e_out),
        (all.w_mech, a.w_mech, b.w_mech),
        (all.d_viscous, a.d_viscous, b.d_viscous),
    ] {
        assert!((x - (y + z)).abs() <= 1e-13 * x.abs(), "{x} vs {y} + {z}");
    }
    assert!(r.steps > 0 && r.statistics.steps == r.steps);
}

#[test]
fn zero_duration_returns_the_initial_state() {
    let spec = paper_spec(PaperModel::Vc, DiodeLaw::NoReverse);
    let exc = CosineExcitation::paper(3.0, 0.5, 1.0, 1000.0);
    let r = simulate(
        &spec,
        &exc,
        &ReferenceConfig {
            t_end: 0.0,
            sample_times: vec![0.0],
            ..Default::default()
        },
    )
    .unwrap();
    assert_eq!(r.steps, 0);
    assert_eq!(r.samples[0].charge_c, 0.0);
    assert_eq!(r.samples[0].viscous_stretch, vec![2.5]);
}
