//! The cycle tracker: boundaries at minima of the stretch, hysteresis against noise, energies
//! of a cycle = the increments between its boundaries, and the bounded history beside it.
use crate::cycle::{CycleHistory, CycleSummary, CycleTracker};
use crate::energy::Energies;
use crate::flags::Flags;

/// Sample spacing of the synthetic stretch signals, s.
const DT: f64 = 0.01;

/// Raw (unscaled) increments whose E_out is `e_out` J once the tracker scales them by ½h.
fn increment(e_out: f64) -> Energies<f64> {
    Energies {
        e_out: e_out / (0.5 * DT),
        ..Energies::default()
    }
}

/// λ = 3 − 0.5 cos 2πt sampled at 100 Hz for 5.5 s, with ±0.004 noise (below the 0.01
/// hysteresis): minima at t = 0, 1, …, 5 give 5 cycles of 1 s, each holding exactly the
/// increments of its own samples.
#[test]
fn minima_close_cycles_of_one_period_and_noise_does_not_split_them() {
    let mut t = CycleTracker::new(0.01, 2.5, 1.0, 2.0);
    let mut history: CycleHistory<f64, 3> = CycleHistory::new();
    let mut closed = 0;
    for k in 1..=550u32 {
        let time = k as f64 * DT;
        let noise = if k % 2 == 0 { 0.004 } else { -0.004 };
        let stretch = 3.0 - 0.5 * libm::cos(2.0 * core::f64::consts::PI * time) + noise;
        // One unit of E_out per sample: a cycle's E_out counts its samples.
        if t.update(time, DT, stretch, increment(1.0), 0.0) {
            closed += 1;
            let c = *t.last().expect("a closed cycle has a summary");
            assert!((c.duration_s - 1.0).abs() <= 0.05, "{c:?}");
            assert!((c.energies.e_out - 100.0).abs() <= 5.0, "{c:?}");
            assert!(c.stretch_min < 2.52 && c.stretch_max > 3.48, "{c:?}");
            history.push(c);
        }
    }
    assert_eq!(closed, 5);
    assert_eq!(t.completed(), 5);
    // Only the last three are kept, oldest first.
    let starts: heapless::Vec<f64, 3> = history.iter().map(|c| c.start_s).collect();
    assert_eq!(starts.len(), 3);
    assert!(starts.windows(2).all(|w| w[1] > w[0]));
    assert_eq!(t.last().map(|c| c.start_s), starts.last().copied());
}

/// The window is every increment since the mark, whatever cycle it falls in.
#[test]
fn window_counts_every_increment_since_the_mark() {
    let mut t = CycleTracker::new(0.01, 2.5, 1.0, 2.0);
    let mut fed = 0.0;
    for k in 1..=250u32 {
        let time = k as f64 * DT;
        if k == 120 {
            t.mark_window();
            fed = 0.0;
        }
        let stretch = 3.0 - 0.5 * libm::cos(2.0 * core::f64::consts::PI * time);
        let e = 0.5 + (k % 7) as f64;
        t.update(time, DT, stretch, increment(e), 0.0);
        fed += e;
    }
    assert!(
        (t.window().e_out - fed).abs() <= 1e-12 * fed,
        "{} vs {fed}",
        t.window().e_out
    );
    assert_eq!(
        t.completed(),
        2,
        "the minima at t = 1 and 2 close [0, 1] and [1, 2]"
    );
}

fn summary(start_s: f64) -> CycleSummary<f64> {
    CycleSummary {
        start_s,
        ..CycleSummary::default()
    }
}

#[test]
fn history_keeps_the_last_k_oldest_first() {
    let mut h = CycleHistory::<f64, 3>::new();
    for k in 0..5 {
        h.push(summary(k as f64));
    }
    let starts: heapless::Vec<f64, 3> = h.iter().map(|c| c.start_s).collect();
    assert_eq!(starts.as_slice(), &[2.0, 3.0, 4.0]);
    assert_eq!(h.last().map(|c| c.start_s), Some(4.0));
    assert_eq!(h.len(), 3);
}

/// Unit increments every step: each window total is the sum of its steps' scaled
/// increments, across a change of the step length (which starts a new block).
#[test]
fn blocks_scale_each_step_by_its_own_length() {
    let volume = 2.0e-5;
    let mut t = CycleTracker::<f64>::new(0.01, 1.0, volume, 2.0);
    let one = Energies {
        e_in: 1.0,
        e_out: 1.0,
        e_c: 1.0,
        d_diode: 1.0,
        d_rs: 1.0,
        d_ri: 1.0,
        d_viscous: 1.0,
        w_mech: 1.0,
    };
    let mut time = 0.0;
    for k in 0..50 {
        let dt = if k < 37 { 1.0e-3 } else { 4.0e-3 };
        time += dt;
        // A falling stretch: always a new candidate minimum, no cycle closes.
        assert!(!t.update(time, dt, 1.0 - 1e-3 * k as f64, one, 0.0));
    }
    let w = t.window();
    let h_sum = 0.5 * (37.0 * 1.0e-3 + 13.0 * 4.0e-3);
    assert!((w.e_in - h_sum).abs() < 1e-15);
    assert!((w.e_c + h_sum).abs() < 1e-15, "E_C is −½h Σ p_C");
    assert!((w.d_viscous - 50.0 * 0.5 * volume).abs() < 1e-18);
    assert!(
        (w.w_mech - 50.0 * volume).abs() < 1e-18,
        "½ m V0 per step, m = 2"
    );
    assert_eq!(t.completed(), 0);
    let mut h = CycleHistory::<f64, 2>::new();
    h.record(Flags::CYCLE_CLOSED, &t);
    assert!(h.is_empty(), "no cycle closed, nothing to record");
}
