//! Tick labels: the fewest significant digits that tell every tick of an axis apart and read
//! back to its value, written by deg's number formatter ([`deg_sim::number`]), so that a narrow
//! range such as [1.0000001, 1.0000002] is labelled 1.0000001, 1.00000012, … and never
//! "1.00 1.00 1.00".

use deg_sim::number::{number, significant};

/// A label per tick (ticks ascending): the smallest number of significant digits (1 to 17)
/// at which the labels are distinct and each reads back within 10⁻⁶ of a tick step of its
/// tick (which also drops the float noise of k × step).
pub fn tick_labels(ticks: &[f64]) -> Vec<String> {
    let step = ticks
        .windows(2)
        .map(|w| (w[1] - w[0]).abs())
        .filter(|d| *d > 0.0)
        .fold(f64::INFINITY, f64::min);
    let step = if step.is_finite() {
        step
    } else {
        ticks
            .first()
            .map_or(1.0, |t| t.abs().max(f64::MIN_POSITIVE))
    };
    for digits in 1..=17 {
        let labels: Vec<String> = ticks.iter().map(|&t| significant(t, digits)).collect();
        let close = ticks
            .iter()
            .zip(&labels)
            .all(|(t, l)| l.parse::<f64>().is_ok_and(|v| (v - t).abs() <= 1e-6 * step));
        if close && distinct(&labels) {
            return labels;
        }
    }
    ticks.iter().map(|&t| number(t)).collect()
}

fn distinct(labels: &[String]) -> bool {
    labels.windows(2).all(|w| w[0] != w[1])
}

/// The label of the decade 10^k on a logarithmic axis: the value itself from 0.001 to 1000,
/// `1ek` beyond (compact where the plain value would be long).
pub fn decade_label(k: i64) -> String {
    if (-3..=3).contains(&k) {
        significant(10f64.powi(k as i32), 1)
    } else {
        format!("1e{k}")
    }
}
