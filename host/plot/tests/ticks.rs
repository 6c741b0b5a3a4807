//! Tick labels tell every tick apart, also on ranges far narrower than their magnitude, and
//! carry no float noise.

use deg_plot::figure::{nice_ticks, tick_labels, Axis};

fn distinct(labels: &[String]) -> bool {
    labels.windows(2).all(|w| w[0] != w[1])
}

#[test]
fn a_narrow_range_gets_distinct_labels() {
    let axis = Axis::linear("x", (1.0000001, 1.0000002));
    let labels = axis.tick_labels();
    assert!(labels.len() >= 3, "{labels:?}");
    assert!(distinct(&labels), "{labels:?}");
    assert_eq!(labels[0], "1.0000001");
    assert_eq!(labels[1], "1.00000012");
    for (l, t) in labels.iter().zip(axis.spec().bold) {
        assert!((l.parse::<f64>().unwrap() - t).abs() < 1e-14, "{l} for {t}");
    }
}

#[test]
fn round_ranges_read_as_before() {
    let ticks = nice_ticks(0.0, 10.0, 5);
    assert_eq!(tick_labels(&ticks), ["0", "2", "4", "6", "8", "10"]);
    let ticks = nice_ticks(0.0, 1.0, 4);
    assert_eq!(tick_labels(&ticks), ["0", "0.25", "0.5", "0.75", "1"]);
    // 0.1 × k carries float noise (0.30000000000000004): the labels do not.
    let ticks = nice_ticks(0.0, 0.7, 7);
    assert_eq!(
        tick_labels(&ticks),
        ["0", "0.1", "0.2", "0.3", "0.4", "0.5", "0.6", "0.7"]
    );
}

#[test]
fn large_and_small_magnitudes_use_exponents() {
    let ticks = nice_ticks(1.2e8, 2.0e8, 4);
    let labels = tick_labels(&ticks);
    assert_eq!(labels, ["1.2e8", "1.4e8", "1.6e8", "1.8e8", "2e8"]);
    let ticks = nice_ticks(-3e-6, 3e-6, 6);
    let labels = tick_labels(&ticks);
    assert!(distinct(&labels), "{labels:?}");
    assert!(labels.contains(&"0".to_string()) && labels.contains(&"1e-6".to_string()));
}

#[test]
fn many_narrow_ranges_stay_distinct() {
    for k in 0..200 {
        let centre = 10f64.powf(-6.0 + 0.07 * k as f64) * if k % 2 == 0 { 1.0 } else { -1.0 };
        for rel in [1e-3, 1e-7, 1e-11, 1e-14] {
            let half = centre.abs() * rel;
            let axis = Axis::linear("x", (centre - half, centre + half));
            let labels = axis.tick_labels();
            assert!(distinct(&labels), "{centre} ± {half}: {labels:?}");
        }
    }
}

#[test]
fn log_axes_label_decades() {
    let a = Axis::log("R [GΩ]", (1e-3, 1e3));
    assert_eq!(
        a.tick_labels(),
        ["0.001", "0.01", "0.1", "1", "10", "100", "1000"]
    );
    assert_eq!(Axis::log("x", (1.0, 1e6)).tick_label(6.0), "1e6");
}
