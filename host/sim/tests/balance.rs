//! The energy-balance rule (docs/errors.md, "Numbers that leave deg"): a window's circuit
//! balance closes to its scheme's tolerance or the run fails.

use deg_core::Energies;
use deg_sim::balance::{tolerance, Balance, Scheme, TOLERANCE_FACTOR};
use deg_sim::Precision;

/// The paper's cycle in kJ/m³ (`deg cycle --format json`, main): a balance that closes.
fn paper_cycle() -> Energies<f64> {
    Energies {
        e_in: 1.9061826523807888,
        e_out: 4.359188052074336,
        e_c: 2.4874530894042985,
        d_diode: 0.00939022797379213,
        d_rs: 0.02069481184463948,
        d_ri: 0.00436264989232136,
        d_viscous: 0.15947071584628011,
        w_mech: 2.650599799428768,
    }
}

#[test]
fn the_paper_cycle_closes_on_every_scheme() {
    let b = Balance::of(&paper_cycle());
    assert!(b.relative() < 1e-15, "{b:?}");
    for scheme in [
        Scheme::Core(Precision::F64),
        Scheme::Core(Precision::F32),
        Scheme::Reference,
    ] {
        assert!(b.closes(scheme), "{scheme:?}: {b:?}");
    }
}

#[test]
fn a_lost_term_does_not_close() {
    // `deg cycle --diode-is 1e300` before the rule: Is + the node current rounds to Is, so the
    // diode current, E_in and D_D come out 0 while the load and the membrane still exchange
    // energy: ΔE = 1.0 against E_C − D_D − D_Rs − D_Ri = −49.2.
    let lost = Energies {
        e_in: 0.0,
        e_out: 0.9999999999999998,
        e_c: -46.25017141074108,
        d_diode: 0.0,
        d_rs: 0.0007000000000000002,
        d_ri: 2.9448365150670934,
        d_viscous: 0.15947071584628011,
        w_mech: 38.52332078638232,
    };
    let b = Balance::of(&lost);
    assert!((b.residual - 50.195).abs() < 1e-3, "{b:?}");
    assert!(b.relative() > 0.9, "{b:?}");
    assert!(!b.closes(Scheme::Core(Precision::F32)));
    assert!(!b.closes(Scheme::Reference));
}

#[test]
fn the_tolerance_follows_the_precision() {
    let f64_tol = tolerance(Scheme::Core(Precision::F64));
    let f32_tol = tolerance(Scheme::Core(Precision::F32));
    assert_eq!(f64_tol, TOLERANCE_FACTOR * 1e-13);
    assert_eq!(f32_tol, TOLERANCE_FACTOR * 4e-6);
    assert_eq!(tolerance(Scheme::Reference), f64_tol);
    // A residual of 1e-6 of the terms: f32 rounding, not f64's.
    let mut e = paper_cycle();
    e.e_out += 1e-6 * Balance::of(&e).scale;
    let b = Balance::of(&e);
    assert!(b.closes(Scheme::Core(Precision::F32)), "{b:?}");
    assert!(!b.closes(Scheme::Core(Precision::F64)), "{b:?}");
}

#[test]
fn an_empty_window_closes() {
    let b = Balance::of(&Energies::default());
    assert_eq!((b.residual, b.scale, b.relative()), (0.0, 0.0, 0.0));
    assert!(b.closes(Scheme::Core(Precision::F64)));
}
