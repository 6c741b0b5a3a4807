//! The load as a lever after the peak: `Generator::set_load` and the controller's guard that
//! switches to the drain load during the fall.

use deg_core::{
    ControlSettings, Controller, Flags, Generator, InitialState, ParamField, StepInput,
};

mod support;
use support::{deep_drive as drive, params, STEP_S};

#[test]
fn a_load_set_before_the_first_step_runs_as_one_built_with_it() {
    let at = InitialState::relaxed(drive(0.0));
    let mut switched = Generator::new(params(), at).unwrap();
    switched.set_load(20.0e6).unwrap();
    let mut built = Generator::new(params().with_rext(20.0e6), at).unwrap();
    for k in 1..=4000u32 {
        let input = StepInput {
            stretch: drive(k as f64 * STEP_S),
            battery_v: 2000.0,
            dt_s: STEP_S,
        };
        let (a, b) = (*switched.step(input), *built.step(input));
        assert_eq!(a.hash_into(0), b.hash_into(0), "step {k}");
    }
    assert_eq!(
        switched.window().e_out.to_bits(),
        built.window().e_out.to_bits()
    );
}

#[test]
fn an_invalid_load_is_refused_naming_the_field_and_changes_nothing() {
    let mut g = Generator::new(params(), InitialState::relaxed(3.0)).unwrap();
    for bad in [-1.0, 0.0, f64::NAN, f64::INFINITY] {
        let e = g.set_load(bad).unwrap_err();
        assert_eq!(e.field, ParamField::CircuitRext, "{bad}");
        assert_eq!(g.params().circuit.rext_ohm, 0.1e9);
    }
}

#[test]
fn the_guards_settings_are_checked_naming_them() {
    let d = ControlSettings::default_for_step(STEP_S);
    let load = ControlSettings {
        drain_load_ohm: -5.0,
        ..d
    };
    let e = Controller::<f64, 64>::new(load, 3.0).unwrap_err();
    assert_eq!(e.name(), "control.drain_load_ohm");
    for fraction in [-0.1, 1.0, f64::NAN] {
        let s = ControlSettings {
            drain_fraction: fraction,
            ..d
        };
        let e = Controller::<f64, 64>::new(s, 3.0).unwrap_err();
        assert_eq!(e.name(), "control.drain_fraction", "{fraction}");
    }
}

/// Steps with tension lost, steps run at the drain load, and whether the drain load ever
/// applied while the diode conducted, on `drive` with the voltage held near a voltage.
fn held_at(volts: f64, drain_fraction: f64) -> (u32, u32, u32) {
    let s = ControlSettings {
        voltage_min_v: volts - 100.0,
        voltage_max_v: volts,
        initial_v: volts,
        drain_fraction,
        ..ControlSettings::default_for_step(STEP_S)
    };
    let mut g = Generator::new(params(), InitialState::relaxed(drive(0.0))).unwrap();
    let mut c = Controller::<f64, 128>::new(s, drive(0.0)).unwrap();
    let (mut lost, mut drained, mut drained_while_conducting) = (0, 0, 0);
    for k in 1..=(40.0 / STEP_S) as u64 {
        let load = c.apply_load(&mut g);
        let input = StepInput {
            stretch: drive(k as f64 * STEP_S),
            battery_v: c.voltage(),
            dt_s: STEP_S,
        };
        let flags = g.advance(input);
        lost += flags.contains(Flags::TENSION_LOST) as u32;
        let draining = load == s.drain_load_ohm;
        drained += draining as u32;
        drained_while_conducting += (draining && flags.contains(Flags::CONDUCTING)) as u32;
        c.observe(&g, flags);
    }
    (lost, drained, drained_while_conducting)
}

#[test]
fn the_guard_after_the_peak_keeps_the_tension_a_held_voltage_loses() {
    let f = ControlSettings::<f64>::default_for_step(STEP_S).drain_fraction;
    let (without, with) = (held_at(4000.0, 0.0), held_at(4000.0, f));
    println!("held near 4 kV: without the guard {without:?}, with it {with:?}");
    assert!(without.0 > 1000 && without.1 == 0, "{without:?}");
    assert_eq!(with.0, 0, "{with:?}");
    // The drain is released at the first step the diode conducts again (at most one step a
    // cycle: the battery would otherwise feed the drain load directly).
    assert!(with.1 > 0 && with.2 <= 10, "{with:?}");
}
