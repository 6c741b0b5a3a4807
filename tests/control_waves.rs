//! The harvesting controller on generated wave traces against the best constant voltage.

use deg_core::{Breakdown, ControlSettings, Params};
use deg_scenario::waves::{WaveSettings, Waves};
use deg_sim::control_run::{
    best_fixed, best_fixed_bisected, run_controlled, ControlTotals, CycleRow, Strategy,
};

const E_B: f64 = 100.0e6;
const STEP_S: f64 = 1e-3;

fn settings() -> ControlSettings<f64> {
    ControlSettings::default_for_step(STEP_S)
}

/// The paper's VE model with a constant breakdown strength of 100 MV/m.
fn params() -> Params<f64, 1> {
    let mut p = Params::<f64, 1>::paper_ve();
    p.options.breakdown = Breakdown::constant(E_B);
    p
}

fn grid() -> Vec<f64> {
    (1..=40).map(|i| 125.0 * i as f64).collect()
}

/// The controller's totals, the best constant voltage and its totals, and the prediction's
/// error over the cycles it predicted: mean |ΔE|, mean |E/E_B|, largest under-prediction of
/// E/E_B.
fn compare(
    seed: u64,
    duration_s: f64,
    s: ControlSettings<f64>,
) -> (ControlTotals, f64, ControlTotals, (f64, f64, f64)) {
    let waves = Waves::new(WaveSettings::default(), seed);
    let at = |t: f64| waves.stretch_at(t);
    let params = params();
    let (mpc, rows) = run_controlled(params, at, duration_s, Strategy::Mpc, s).unwrap();
    let predicted: Vec<&CycleRow> = rows
        .iter()
        .filter(|r| r.predicted_max_field_ratio > 0.0)
        .collect();
    let n = predicted.len().max(1) as f64;
    let error = predicted.iter().fold((0.0, 0.0, 0.0f64), |e, r| {
        let field = r.max_field_ratio - r.predicted_max_field_ratio;
        (
            e.0 + (r.delta_e_j - r.predicted_delta_e_j).abs() / n,
            e.1 + field.abs() / n,
            e.2.max(field),
        )
    });
    let (v, fixed) = best_fixed_bisected(params, at, duration_s, s, &grid()).unwrap();
    (mpc, v, fixed, error)
}

/// On a short trace of a seed no setting was chosen for, the controller in the loop keeps the
/// failure rule.
#[test]
fn the_controller_keeps_the_failure_rule_on_a_short_wave_trace() {
    let waves = Waves::new(WaveSettings::default(), 7);
    let params = params();
    let s = settings();
    let (mpc, rows) =
        run_controlled(params, |t| waves.stretch_at(t), 60.0, Strategy::Mpc, s).unwrap();
    assert!(mpc.cycles >= 8, "{mpc:?}");
    assert_eq!(rows.len() as u32, mpc.cycles);
    assert!(mpc.passes(s.field_margin), "{mpc:?}");
}

/// A seed gives the same trace bit for bit; another seed a different one.
#[test]
fn a_wave_trace_is_a_function_of_its_seed() {
    let a = Waves::new(WaveSettings::default(), 3);
    let b = Waves::new(WaveSettings::default(), 3);
    let c = Waves::new(WaveSettings::default(), 4);
    let ts = (0..1000).map(|k| k as f64 * 0.37);
    for t in ts {
        assert_eq!(a.stretch_at(t).to_bits(), b.stretch_at(t).to_bits());
        assert!((a.stretch_at(t) - 3.0).abs() < 0.8);
    }
    assert_ne!(a.stretch_at(1.0), c.stretch_at(1.0));
}

/// The best constant voltage found by bisection is the full scan's, on a short trace of a seed
/// no setting was chosen for.
#[test]
fn the_bisected_constant_voltage_is_the_full_scans() {
    let waves = Waves::new(WaveSettings::default(), 7);
    let at = |t: f64| waves.stretch_at(t);
    let (s, grid) = (settings(), grid());
    let full = best_fixed(params(), at, 60.0, s, &grid).unwrap();
    let bisected = best_fixed_bisected(params(), at, 60.0, s, &grid).unwrap();
    assert!(
        full.0 > grid[0] && full.0 < grid[grid.len() - 1],
        "{full:?}"
    );
    assert_eq!(full.0, bisected.0);
    assert_eq!(full.1, bisected.1);
}

/// The measurement of docs/control.md (10-minute traces; not run in CI): the seeds the
/// design was tried on (11–14) and seeds picked after it (21–24),
/// `cargo test --release --test control_waves -- --ignored --nocapture ratio_per_seed`.
#[test]
#[ignore]
fn ratio_per_seed() {
    report(settings(), &[11, 12, 13, 14, 21, 22, 23, 24]);
}

/// The seeds the design is tried on (11–14), for a change in design,
/// `cargo test --release --test control_waves -- --ignored --nocapture ratio_per_design_seed`.
#[test]
#[ignore]
fn ratio_per_design_seed() {
    report(settings(), &[11, 12, 13, 14]);
}

/// The same on seeds no design step has seen (31–34),
/// `cargo test --release --test control_waves -- --ignored --nocapture ratio_per_held_out_seed`.
#[test]
#[ignore]
fn ratio_per_held_out_seed() {
    report(settings(), &[31, 32, 33, 34]);
}

/// Seeds picked after the guard after the peak was designed (41–44), run once,
/// `cargo test --release --test control_waves -- --ignored --nocapture ratio_per_new_seed`.
#[test]
#[ignore]
fn ratio_per_new_seed() {
    report(settings(), &[41, 42, 43, 44]);
}

/// The controller alone on the design seeds (11–14), for iterating on its design: the best
/// constant voltages do not depend on it (`ratio_per_design_seed` measures them), on the sea
/// of the traces (σ = 0.25) and on a rougher one (σ = 0.28, deeper troughs than any design
/// seed's): the margin asked of a design is that it passes on both,
/// `cargo test --release --test control_waves -- --ignored --nocapture mpc_per_design_seed`.
#[test]
#[ignore]
fn mpc_per_design_seed() {
    let s = settings();
    for stroke_std in [0.25, 0.28] {
        let mut sea = WaveSettings::default();
        sea.sea.stroke_std = stroke_std;
        for seed in [11, 12, 13, 14] {
            let waves = Waves::new(sea, seed);
            let at = |t: f64| waves.stretch_at(t);
            let (mpc, _) = run_controlled(params(), at, 600.0, Strategy::Mpc, s).unwrap();
            println!(
                "sigma {stroke_std} seed {seed}: mpc dE {:.6} J (passes {}, max E/E_B {:.4}, tension lost {})",
                mpc.delta_e_j,
                mpc.passes(s.field_margin),
                mpc.max_field_ratio,
                mpc.tension_lost_steps
            );
        }
    }
}

/// Seeds picked after the crest revision was designed (51–54), run once,
/// `cargo test --release --test control_waves -- --ignored --nocapture ratio_per_fresh_seed`.
#[test]
#[ignore]
fn ratio_per_fresh_seed() {
    report(settings(), &[51, 52, 53, 54]);
}

/// Seeds picked after the voltage's return once the guard drains was designed (61–64), run
/// once,
/// `cargo test --release --test control_waves -- --ignored --nocapture ratio_per_unseen_seed`.
#[test]
#[ignore]
fn ratio_per_unseen_seed() {
    report(settings(), &[61, 62, 63, 64]);
}

/// The design seeds without the guard after the peak, the plan's fall × 1.15, no crest revision and a
/// ramp of 500 V as before the guard (a
/// sensitivity, not a setting),
/// `cargo test --release --test control_waves -- --ignored --nocapture without_the_guard`.
#[test]
#[ignore]
fn ratio_per_design_seed_without_the_guard() {
    let s = ControlSettings {
        stroke_scale: 1.15,
        drain_fraction: 0.0,
        crest_revision: false,
        ramp_v_per_cycle: 500.0,
        ..settings()
    };
    report(s, &[11, 12, 13, 14]);
}

/// Seeds picked after the battery's follow of the membrane while the guard drains and the
/// guard armed at a boundary above the new voltage were designed (71–74, 81–84), run once,
/// `cargo test --release --test control_waves -- --ignored --nocapture ratio_per_final_seed`.
#[test]
#[ignore]
fn ratio_per_final_seed() {
    report(settings(), &[71, 72, 73, 74, 81, 82, 83, 84]);
}

fn report(s: ControlSettings<f64>, seeds: &[u64]) {
    for &seed in seeds {
        let (mpc, v, fixed, error) = compare(seed, 600.0, s);
        println!(
            "seed {seed}: mpc dE {:.3} J (passes {}, max E/E_B {:.3}, tension lost {}), best fixed {v} V dE {:.3} J (max E/E_B {:.3}), ratio {:.3}; prediction error mean |dE| {:.4} J, mean |E/E_B| {:.4}, largest E/E_B under-prediction {:.4}",
            mpc.delta_e_j, mpc.passes(s.field_margin), mpc.max_field_ratio, mpc.tension_lost_steps,
            fixed.delta_e_j, fixed.max_field_ratio, mpc.delta_e_j / fixed.delta_e_j,
            error.0, error.1, error.2
        );
    }
}
