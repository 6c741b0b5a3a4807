//! The firmware's sea ([`Sea`]) and the bound of a decision's search ([`max_replays`]).

use deg_core::{max_replays, Sea, SeaSettings};

const DT_S: f64 = 1e-3;

/// Mean and standard deviation of `n` steps of `sea`.
fn moments<const K: usize>(sea: &mut Sea<f64, K>, n: u32) -> (f64, f64) {
    let (mut sum, mut sum2) = (0.0, 0.0);
    for _ in 0..n {
        let x = sea.advance();
        sum += x;
        sum2 += x * x;
    }
    let mean = sum / n as f64;
    (mean, (sum2 / n as f64 - mean * mean).sqrt())
}

#[test]
fn a_sea_is_a_function_of_its_seed() {
    let mut a = Sea::<f32, 16>::new(SeaSettings::default(), 5, DT_S);
    let mut b = Sea::<f32, 16>::new(SeaSettings::default(), 5, DT_S);
    let mut c = Sea::<f32, 16>::new(SeaSettings::default(), 6, DT_S);
    let mut differs = false;
    for _ in 0..10_000 {
        let (x, y, z) = (a.advance(), b.advance(), c.advance());
        assert_eq!(x.to_bits(), y.to_bits());
        differs |= x != z;
    }
    assert!(differs);
    assert_eq!(a.steps(), 10_000);
}

/// Over 10 minutes the stretch keeps within λo ± A, and its mean and spread are those asked for:
/// λo within 0.05 (16 components over 600 s average a sea of 6 s waves only so far), and the
/// standard deviation below σ = 0.25 (tanh compresses the large excursions) but above 0.8 σ.
#[test]
fn a_sea_keeps_its_mean_spread_and_limit() {
    let s = SeaSettings::default();
    let mut sea = Sea::<f64, 16>::new(s, 5, DT_S);
    let (mean, std) = moments(&mut sea, 600_000);
    assert!((mean - s.mean_stretch).abs() < 0.05, "mean {mean}");
    assert!(std < s.stroke_std && std > 0.8 * s.stroke_std, "std {std}");
    let mut sea = Sea::<f64, 16>::new(s, 5, DT_S);
    for _ in 0..600_000 {
        assert!((sea.advance() - s.mean_stretch).abs() < s.stroke_limit);
    }
}

/// The f32 sea the firmware runs follows the f64 one: the phasors' rounding moves the trace by
/// less than 0.02 in stretch over 10 minutes of 1 ms steps (the stroke spans about ±0.7).
#[test]
fn the_f32_sea_follows_the_f64_one() {
    let mut lo = Sea::<f32, 16>::new(SeaSettings::default(), 5, DT_S);
    let mut hi = Sea::<f64, 16>::new(SeaSettings::default(), 5, DT_S);
    let mut worst = 0.0f64;
    for _ in 0..600_000 {
        worst = worst.max((lo.advance() as f64 - hi.advance()).abs());
    }
    println!("largest |λ_f32 − λ_f64| over 600 s: {worst:.2e}");
    assert!(worst < 0.02, "{worst}");
}

#[test]
fn a_search_replays_two_bounds_then_bisects() {
    assert_eq!(max_replays(2), 2);
    assert_eq!(max_replays(3), 3);
    assert_eq!(max_replays(17), 6);
    assert_eq!(max_replays(33), 7);
}
