//! The harvesting controller: bounded work, fallback, ramp limit, determinism, and the error of
//! its one-cycle prediction.

use deg_core::{max_replays, StretchMemory};
use deg_core::{
    ControlFlags, ControlSettings, Controller, Decision, Generator, InitialState, StepInput,
};

mod support;
use support::{beating_drive as drive, params, STEP_S};

const M: usize = 64;

type Ctl = Controller<f64, M>;

/// Runs `seconds` of `stretch(t)` with the controller in the loop; returns its decisions at the
/// boundaries (not the crest revisions, core/tests/control_crest.rs) with the realised ΔE and
/// peak E/E_B of the cycle each decision was made for.
fn run(
    settings: ControlSettings<f64>,
    seconds: f64,
    stretch: impl Fn(f64) -> f64,
) -> Vec<(Decision<f64>, f64, f64)> {
    let params = params();
    let mut g = Generator::new(params, InitialState::relaxed(stretch(0.0))).unwrap();
    let mut c: Ctl = Controller::new(settings, stretch(0.0)).unwrap();
    let mut out: Vec<(Decision<f64>, f64, f64)> = Vec::new();
    let mut peak = 0.0f64;
    for k in 1..=(seconds / STEP_S) as u64 {
        c.apply_load(&mut g);
        let input = StepInput {
            stretch: stretch(k as f64 * STEP_S),
            battery_v: c.voltage(),
            dt_s: STEP_S,
        };
        let flags = g.advance(input);
        peak = peak.max(c.field_ratio(&g));
        let decision = c.observe(&g, flags);
        if let Some(d) = decision.filter(|d| !d.flags.contains(ControlFlags::REVISED)) {
            let realised = g.cycles().last().unwrap().delta_e();
            if let Some(last) = out.last_mut() {
                (last.1, last.2) = (realised, peak);
            }
            out.push((d, f64::NAN, f64::NAN));
            peak = 0.0;
        }
    }
    out.pop();
    out
}

#[test]
fn a_decision_replays_at_most_max_replays_times_memory_plus_one_steps() {
    let s = ControlSettings::default_for_step(STEP_S);
    // Periods of 2 s and 9 s: 2 000 and 9 000 control steps per cycle into 64 samples.
    for period in [2.0, 9.0] {
        let decisions = run(s, 12.0 * period, |t| drive(t, period, 0.2));
        assert!(decisions.len() >= 9, "{}", decisions.len());
        for (d, _, _) in &decisions[1..] {
            assert!(d.lookahead_steps > 0);
            assert!(
                d.lookahead_steps <= max_replays(s.candidates) * (M as u32 + 1),
                "{d:?}"
            );
        }
    }
}

#[test]
fn the_voltage_never_moves_more_than_the_ramp_limit_per_cycle() {
    let s = ControlSettings {
        ramp_v_per_cycle: 300.0,
        initial_v: 200.0,
        ..ControlSettings::default_for_step(STEP_S)
    };
    let decisions = run(s, 40.0, |t| drive(t, 2.0, 0.2));
    for (d, _, _) in &decisions {
        assert!((d.voltage_v - d.previous_v).abs() <= 300.0 + 1e-9, "{d:?}");
    }
    // From 200 V the safe voltage lies kilovolts above: the first decisions climb the ramp.
    let second = &decisions[1].0;
    assert!(
        second.flags.contains(ControlFlags::RAMP_LIMITED),
        "{second:?}"
    );
    assert_eq!(second.voltage_v, 500.0);
}

#[test]
fn the_first_boundary_holds_the_voltage_as_not_ready() {
    let s = ControlSettings::default_for_step(STEP_S);
    let decisions = run(s, 6.0, |t| drive(t, 2.0, 0.0));
    let first = &decisions[0].0;
    assert_eq!(first.flags, ControlFlags::NOT_READY);
    assert_eq!(first.voltage_v, s.initial_v);
    assert_eq!(first.lookahead_steps, 0);
}

#[test]
fn an_untrusted_prediction_falls_back_to_the_last_safe_voltage() {
    // Cycles shorter than the settings trust: every decision after the first falls back, and
    // the voltage stays at the last one whose realised cycle was safe (the initial one).
    let short = ControlSettings {
        min_cycle_steps: 5_000,
        ..ControlSettings::default_for_step(STEP_S)
    };
    for (d, _, _) in &run(short, 12.0, |t| drive(t, 2.0, 0.0))[1..] {
        assert!(d.flags.contains(ControlFlags::FALLBACK), "{d:?}");
        assert_eq!(d.voltage_v, short.initial_v);
    }
    // A replay stroke scaled past the core's stretch limit saturates its inputs: untrusted.
    let saturating = ControlSettings {
        stroke_scale: 40.0,
        ..ControlSettings::default_for_step(STEP_S)
    };
    for (d, _, _) in &run(saturating, 12.0, |t| drive(t, 2.0, 0.0))[1..] {
        assert!(d.flags.contains(ControlFlags::FALLBACK), "{d:?}");
        assert_eq!(d.voltage_v, saturating.initial_v);
    }
}

#[test]
fn decisions_are_deterministic_bit_for_bit() {
    let s = ControlSettings::default_for_step(STEP_S);
    let bits = |r: Vec<(Decision<f64>, f64, f64)>| -> Vec<u64> {
        r.iter()
            .flat_map(|(d, _, _)| [d.voltage_v.to_bits(), d.prediction.delta_e_j.to_bits()])
            .collect()
    };
    let a = bits(run(s, 30.0, |t| drive(t, 2.0, 0.2)));
    let b = bits(run(s, 30.0, |t| drive(t, 2.0, 0.2)));
    assert!(a.len() > 20);
    assert_eq!(a, b);
}

#[test]
fn the_memory_keeps_samples_on_its_stride_when_it_compacts() {
    let mut m: StretchMemory<f64, 8> = StretchMemory::new(0.0);
    for k in 1..=1000u32 {
        m.push(k as f64);
    }
    // A full buffer halves (stride 1 → 2 → … → 128 after the 512th step): 1000 steps into 8
    // slots leave samples every 128 steps up to 896 and a tail of 104 steps.
    assert_eq!(m.stride(), 128);
    assert_eq!(
        m.samples(),
        &[128.0, 256.0, 384.0, 512.0, 640.0, 768.0, 896.0]
    );
    assert_eq!(m.tail_steps(), 104);
    assert_eq!(m.steps(), 1000);
    assert_eq!(m.latest(), 1000.0);
}

#[test]
fn on_a_steady_cosine_the_prediction_matches_the_realised_cycle() {
    // A repeating drive, planned as the last cycle repeated (one cycle of envelope): what remains is the error of the coarse replay (64 samples a cycle instead of
    // 2 000 steps) and of the state's drift from one cycle to the next.
    // The guard after the peak is off: it latches at a replay step (~31 ms) where the loop
    // latches at a 1 ms step, an error of its own (docs/control.md). The crest revision is off:
    // it changes the cycle the boundary's replay predicted (its own replay's error is in
    // core/tests/control_crest.rs).
    let s = ControlSettings {
        stroke_scale: 1.0,
        envelope_cycles: 1,
        drain_fraction: 0.0,
        crest_revision: false,
        ..ControlSettings::default_for_step(STEP_S)
    };
    let decisions = run(s, 60.0, |t| drive(t, 2.0, 0.0));
    let mut worst = (0.0f64, 0.0f64);
    for (d, realised_e, realised_peak) in &decisions[10..] {
        let p = d.prediction;
        let e = (p.delta_e_j - realised_e).abs() / realised_e.abs();
        let f = (p.max_field_ratio - realised_peak).abs() / realised_peak;
        worst = (worst.0.max(e), worst.1.max(f));
    }
    println!(
        "steady cosine, worst relative error: dE {:.3e}, peak field {:.3e}",
        worst.0, worst.1
    );
    assert!(worst.0 < 0.02 && worst.1 < 0.01, "{worst:?}");
}

#[test]
fn the_charge_guard_keeps_the_charge_within_the_plan_when_a_wave_outgrows_it() {
    // Ten small cycles, then one a third larger: the plan (the last cycle's rise) is exceeded,
    // the guard lowers the applied voltage and the plate charge stays at the plan's largest.
    let stretch =
        |t: f64| 3.0 - if t < 20.0 { 0.3 } else { 0.4 } * (core::f64::consts::PI * t).cos();
    let s = ControlSettings::default_for_step(STEP_S);
    let params = params();
    let mut g = Generator::new(params, InitialState::relaxed(stretch(0.0))).unwrap();
    let mut c: Ctl = Controller::new(s, stretch(0.0)).unwrap();
    let (mut planned, mut largest, mut lowered) = (0.0f64, 0.0f64, false);
    for k in 1..=(24.0 / STEP_S) as u64 {
        let t = k as f64 * STEP_S;
        c.apply_load(&mut g);
        let input = StepInput {
            stretch: stretch(t),
            battery_v: c.voltage(),
            dt_s: STEP_S,
        };
        let flags = g.advance(input);
        let decision = c.observe(&g, flags);
        if let Some(d) = decision.filter(|_| (19.0..21.0).contains(&t)) {
            planned = d.prediction.max_charge_c;
        }
        if (21.0..22.0).contains(&t) {
            largest = largest.max(g.charge_c());
            lowered |= c.voltage() < c.decided_voltage();
        }
    }
    assert!(planned > 0.0 && lowered, "{planned} {lowered}");
    assert!(largest <= planned * 1.001, "{largest} > {planned}");
}
