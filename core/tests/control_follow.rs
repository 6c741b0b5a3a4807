//! The battery follows the membrane down while the load guard drains: the diode stays blocked
//! and the drain takes the charge below the decided voltage's.

use deg_core::{ControlSettings, Controller, Flags, Generator, InitialState, StepInput};

mod support;
use support::{deep_drive as drive, params, STEP_S};

/// On `drive` with the decided voltage held at 4 kV (a ramp of 1 V a cycle, no room above
/// for a revision) and the lowest voltage 100 V: while the drain load applies the diode never
/// conducts, the applied voltage goes below the decided one, and no step loses tension.
#[test]
fn while_the_guard_drains_the_battery_follows_the_membrane_below_the_decided_voltage() {
    let s = ControlSettings {
        voltage_min_v: 100.0,
        voltage_max_v: 4000.0,
        initial_v: 4000.0,
        ramp_v_per_cycle: 1.0,
        ..ControlSettings::default_for_step(STEP_S)
    };
    let mut g = Generator::new(params(), InitialState::relaxed(drive(0.0))).unwrap();
    let mut c = Controller::<f64, 128>::new(s, drive(0.0)).unwrap();
    let (mut lost, mut drained, mut conducting_while_drained) = (0u32, 0u32, 0u32);
    let mut lowest_while_drained = f64::INFINITY;
    for k in 1..=(40.0 / STEP_S) as u64 {
        let load = c.apply_load(&mut g);
        let battery_v = c.voltage();
        let input = StepInput {
            stretch: drive(k as f64 * STEP_S),
            battery_v,
            dt_s: STEP_S,
        };
        let flags = g.advance(input);
        lost += flags.contains(Flags::TENSION_LOST) as u32;
        if load == s.drain_load_ohm {
            drained += 1;
            conducting_while_drained += flags.contains(Flags::CONDUCTING) as u32;
            lowest_while_drained = lowest_while_drained.min(battery_v);
            assert!(battery_v >= s.voltage_min_v, "step {k}: {battery_v} V");
        }
        c.observe(&g, flags);
        assert!(
            c.decided_voltage() >= 3990.0,
            "step {k}: {}",
            c.decided_voltage()
        );
    }
    println!(
        "drained {drained} steps, lowest battery {lowest_while_drained:.0} V, conducting {conducting_while_drained}, tension lost {lost}"
    );
    assert!(drained > 1000, "{drained}");
    assert_eq!(conducting_while_drained, 0);
    assert!(
        lowest_while_drained < 0.9 * 3990.0,
        "{lowest_while_drained}"
    );
    assert_eq!(lost, 0);
}
