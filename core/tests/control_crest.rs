//! The crest revision: once the crest of the wave under way has passed, the controller raises
//! the voltage decided at the boundary where the replay of the fall allows it; and the slew of
//! the applied voltage. Bounded work, the ramp limit, determinism, the slew limit and the
//! error of the fall's prediction.

use deg_core::{
    max_replays, ControlFlags, ControlSettings, Controller, Decision, Generator, InitialState,
    StepInput,
};

mod support;
use support::{beating_drive as drive, params, STEP_S};

const M: usize = 64;

/// One crest revision and what followed it until the boundary: the realised ΔE + Δ(½Q²/C) of
/// the fall (J, the objective the revision predicted) and its peak E/E_B.
struct Revised {
    decision: Decision<f64>,
    realised_objective_j: f64,
    realised_peak: f64,
}

/// Runs `seconds` of `stretch(t)` with the controller in the loop; returns every revision with
/// what its fall realised, and the applied voltages step by step.
fn run(s: ControlSettings<f64>, seconds: f64, stretch: impl Fn(f64) -> f64) -> Run {
    let mut g = Generator::new(params(), InitialState::relaxed(stretch(0.0))).unwrap();
    let mut c: Controller<f64, M> = Controller::new(s, stretch(0.0)).unwrap();
    let mut out = Run::default();
    let mut open: Option<(Decision<f64>, f64, f64)> = None;
    let mut peak = 0.0f64;
    for k in 1..=(seconds / STEP_S) as u64 {
        c.apply_load(&mut g);
        out.applied.push(c.voltage());
        let input = StepInput {
            stretch: stretch(k as f64 * STEP_S),
            battery_v: c.voltage(),
            dt_s: STEP_S,
        };
        let flags = g.advance(input);
        peak = peak.max(c.field_ratio(&g));
        let objective = g.window().delta_e() + g.electrostatic_energy_j();
        match c.observe(&g, flags) {
            Some(d) if d.flags.contains(ControlFlags::REVISED) => {
                open = Some((d, objective, g.electrostatic_energy_j()));
                peak = c.field_ratio(&g);
            }
            Some(d) => {
                out.boundaries.push(d);
                if let Some((decision, start, _)) = open.take() {
                    out.revisions.push(Revised {
                        decision,
                        realised_objective_j: objective - start,
                        realised_peak: peak,
                    });
                }
            }
            None => {}
        }
    }
    out
}

#[derive(Default)]
struct Run {
    revisions: Vec<Revised>,
    boundaries: Vec<Decision<f64>>,
    applied: Vec<f64>,
}

#[test]
fn a_revision_replays_at_most_max_replays_times_memory_plus_one_steps() {
    let s = ControlSettings::default_for_step(STEP_S);
    for period in [2.0, 9.0] {
        let r = run(s, 12.0 * period, |t| drive(t, period, 0.2));
        assert!(r.revisions.len() >= 8, "{}", r.revisions.len());
        for v in &r.revisions {
            assert!(
                v.decision.lookahead_steps <= max_replays(s.candidates) * (M as u32 + 1),
                "{:?}",
                v.decision
            );
        }
    }
}

#[test]
fn a_revision_only_raises_and_by_at_most_the_ramp_limit() {
    let s = ControlSettings {
        ramp_v_per_cycle: 300.0,
        ..ControlSettings::default_for_step(STEP_S)
    };
    let r = run(s, 60.0, |t| drive(t, 2.0, 0.2));
    let mut raised = 0;
    for v in &r.revisions {
        let d = v.decision;
        assert!(d.voltage_v >= d.previous_v, "{d:?}");
        assert!(d.voltage_v <= d.previous_v + 300.0 + 1e-9, "{d:?}");
        raised += (d.voltage_v > d.previous_v) as u32;
    }
    // The beat's smaller waves allow more than the plan of the highest crest.
    assert!(raised >= 5, "{raised} of {}", r.revisions.len());
}

#[test]
fn revisions_are_deterministic_bit_for_bit() {
    let s = ControlSettings::default_for_step(STEP_S);
    let bits = |r: Run| -> Vec<u64> {
        let revised = r.revisions.iter().map(|v| v.decision);
        revised
            .chain(r.boundaries)
            .flat_map(|d| [d.voltage_v.to_bits(), d.prediction.delta_e_j.to_bits()])
            .chain(r.applied.iter().map(|v| v.to_bits()))
            .collect()
    };
    let a = bits(run(s, 30.0, |t| drive(t, 2.0, 0.2)));
    let b = bits(run(s, 30.0, |t| drive(t, 2.0, 0.2)));
    assert!(a.len() > 30_000);
    assert_eq!(a, b);
}

#[test]
fn the_applied_voltage_moves_at_most_the_slew_a_step() {
    let s = ControlSettings {
        slew_v_per_s: 20.0e3,
        ..ControlSettings::default_for_step(STEP_S)
    };
    let r = run(s, 30.0, |t| drive(t, 2.0, 0.2));
    let most = 20.0e3 * STEP_S * (1.0 + 1e-12);
    let steps = r.applied.windows(2).map(|w| (w[1] - w[0]).abs());
    assert!(steps.clone().all(|d| d <= most));
    // It does move that fast: from 1 kV to the decided voltages kilovolts above.
    assert!(steps.fold(0.0f64, f64::max) >= 0.999 * most);
}

#[test]
fn the_slew_is_checked_naming_it() {
    let s = ControlSettings {
        slew_v_per_s: 0.0,
        ..ControlSettings::default_for_step(STEP_S)
    };
    let err = Controller::<f64, M>::new(s, 3.0).unwrap_err();
    assert!(err.to_string().contains("control.slew_v_per_s"), "{err}");
}

#[test]
fn on_a_steady_cosine_the_fall_is_predicted() {
    // A repeating drive: the fall replayed as the rise mirrored (64 samples a cycle at most,
    // ~31 ms steps) against the realised fall at 1 ms, with the guard after the peak off (it
    // latches at a replay step, an error of its own). Bounds: 2 % of ΔE + Δ(½Q²/C), 1 % of the
    // peak field.
    let s = ControlSettings {
        envelope_cycles: 1,
        drain_fraction: 0.0,
        ..ControlSettings::default_for_step(STEP_S)
    };
    let r = run(s, 60.0, |t| drive(t, 2.0, 0.0));
    let mut worst = (0.0f64, 0.0f64);
    for v in &r.revisions[10..] {
        let p = v.decision.prediction;
        let e = (p.objective() - v.realised_objective_j).abs() / v.realised_objective_j.abs();
        let f = (p.max_field_ratio - v.realised_peak).abs() / v.realised_peak;
        worst = (worst.0.max(e), worst.1.max(f));
    }
    println!(
        "steady cosine, the fall's worst relative error: objective {:.3e}, peak field {:.3e}",
        worst.0, worst.1
    );
    assert!(worst.0 < 0.02 && worst.1 < 0.01, "{worst:?}");
}
