//! An axis of a chart: its label, its range in data units and whether it is logarithmic, and
//! the tick positions plotters draws ([`Ticked`]).
//!
//! A logarithmic axis is drawn as a linear axis in log10 of the value, with its ticks at the
//! decades (labelled with the value itself) and light grid lines at 2…9 × each decade; every
//! figure therefore has the same coordinate type.

use crate::ticks::{decade_label, tick_labels};
use deg_sim::number::significant;
use plotters::coord::ranged1d::{DefaultFormatting, KeyPointHint, Ranged};

/// One axis: its label (with the unit), its range in data units and whether it is logarithmic.
#[derive(Clone, Debug, PartialEq)]
pub struct Axis {
    /// Label with unit, e.g. "f \[Hz\]".
    pub label: String,
    /// Logarithmic (base 10).
    pub log: bool,
    /// Range in data units (for a log axis both > 0).
    pub range: (f64, f64),
}

impl Axis {
    /// A linear axis over `range`.
    pub fn linear(label: &str, range: (f64, f64)) -> Self {
        Axis {
            label: label.into(),
            log: false,
            range,
        }
    }

    /// A logarithmic axis over `range` (both ends > 0).
    pub fn log(label: &str, range: (f64, f64)) -> Self {
        Axis {
            label: label.into(),
            log: true,
            range,
        }
    }

    /// A linear axis over the finite values, padded by 5 % (a flat set gets a unit span).
    pub fn fit(label: &str, values: impl Iterator<Item = f64>) -> Self {
        Axis::linear(label, padded_range(values))
    }

    /// The drawing coordinate of a data value (log10 for a log axis).
    pub fn to_coord(&self, v: f64) -> f64 {
        if self.log {
            v.log10()
        } else {
            v
        }
    }

    /// The range in drawing coordinates.
    pub fn coord_range(&self) -> (f64, f64) {
        (self.to_coord(self.range.0), self.to_coord(self.range.1))
    }

    /// The coordinate spec: decades (log) or about 8 round values (linear) as ticks.
    pub fn spec(&self) -> Ticked {
        let (a, b) = self.coord_range();
        let (lo, hi) = (a.min(b), a.max(b));
        if self.log {
            let ticks: Vec<f64> = ((lo - 1e-9).ceil() as i64..=(hi + 1e-9).floor() as i64)
                .map(|k| k as f64)
                .collect();
            let light: Vec<f64> = ((lo.floor() as i64)..=(hi.ceil() as i64))
                .flat_map(|k| (2..10).map(move |m| k as f64 + (m as f64).log10()))
                .filter(|c| *c > lo && *c < hi)
                .collect();
            Ticked {
                range: a..b,
                bold: ticks,
                light,
            }
        } else {
            Ticked {
                range: a..b,
                bold: nice_ticks(lo, hi, 8),
                light: vec![],
            }
        }
    }

    /// The labels of the labelled ticks ([`Ticked::bold`] of [`Axis::spec`]), in order:
    /// decades on a log axis, else the fewest digits that tell the ticks apart
    /// ([`tick_labels`]).
    pub fn tick_labels(&self) -> Vec<String> {
        let ticks = self.spec().bold;
        if self.log {
            ticks
                .iter()
                .map(|c| decade_label(c.round() as i64))
                .collect()
        } else {
            tick_labels(&ticks)
        }
    }

    /// The tick label of a drawing coordinate (one of the labelled ticks; another coordinate
    /// gets six significant digits).
    pub fn tick_label(&self, c: f64) -> String {
        let ticks = self.spec().bold;
        match ticks.iter().position(|t| *t == c) {
            Some(i) => self.tick_labels().swap_remove(i),
            None if self.log => significant(10f64.powf(c), 6),
            None => significant(c, 6),
        }
    }
}

/// A linear coordinate in f64 with given tick positions (bold: labelled grid lines; light:
/// unlabelled ones).
#[derive(Clone, Debug)]
pub struct Ticked {
    /// The range in drawing coordinates.
    pub range: std::ops::Range<f64>,
    /// Labelled ticks.
    pub bold: Vec<f64>,
    /// Light grid lines.
    pub light: Vec<f64>,
}

impl Ranged for Ticked {
    type FormatOption = DefaultFormatting;
    type ValueType = f64;

    fn map(&self, value: &f64, limit: (i32, i32)) -> i32 {
        let (a, b) = (self.range.start, self.range.end);
        let t = if b != a { (value - a) / (b - a) } else { 0.5 };
        limit.0 + (t * (limit.1 - limit.0) as f64).round() as i32
    }

    fn key_points<Hint: KeyPointHint>(&self, hint: Hint) -> Vec<f64> {
        if hint.weight().allow_light_points() {
            self.light.clone()
        } else {
            self.bold.clone()
        }
    }

    fn range(&self) -> std::ops::Range<f64> {
        self.range.clone()
    }
}

/// About `n` round tick values (1, 2, 2.5, 5 × 10^k steps) inside [lo, hi].
pub fn nice_ticks(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    if hi.is_nan() || lo.is_nan() || hi <= lo || !lo.is_finite() || !hi.is_finite() {
        return vec![lo];
    }
    let raw = (hi - lo) / n.max(1) as f64;
    let mag = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 2.5, 5.0, 10.0]
        .iter()
        .map(|m| m * mag)
        .find(|s| *s >= raw)
        .unwrap_or(10.0 * mag);
    // A range end that is a multiple of the step keeps its tick despite rounding (0.7 / 0.1).
    let first = (lo / step - 1e-9).ceil() as i64;
    let last = (hi / step + 1e-9).floor() as i64;
    let mut ticks: Vec<f64> = (first..=last)
        .map(|k| {
            let v = k as f64 * step;
            if v.abs() < 1e-12 * step {
                0.0
            } else {
                v
            }
        })
        .collect();
    // Below the spacing of f64 near the range, neighbouring multiples coincide.
    ticks.dedup();
    ticks
}

/// The range of the finite values, padded by 5 % on each side.
pub fn padded_range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
        if v.is_finite() {
            (a.min(v), b.max(v))
        } else {
            (a, b)
        }
    });
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    let pad = if hi > lo {
        0.05 * (hi - lo)
    } else {
        0.5 * lo.abs().max(1e-12)
    };
    (lo - pad, hi + pad)
}

/// The range of positive finite values for a log axis, widened by 10 % (factor) on each side.
pub fn log_range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = values.fold((f64::INFINITY, 0.0_f64), |(a, b), v| {
        if v.is_finite() && v > 0.0 {
            (a.min(v), b.max(v))
        } else {
            (a, b)
        }
    });
    if !lo.is_finite() {
        return (0.1, 10.0);
    }
    if hi <= lo {
        return (lo / 2.0, lo * 2.0);
    }
    (lo / 1.1, hi * 1.1)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_and_labels() {
        assert_eq!(
            nice_ticks(0.0, 10.0, 5),
            vec![0.0, 2.0, 4.0, 6.0, 8.0, 10.0]
        );
        let a = Axis::log("R [GΩ]", (1e-3, 1e3));
        assert_eq!(a.tick_label(-3.0), "0.001");
        assert_eq!(a.tick_label(3.0), "1000");
        assert_eq!(Axis::log("x", (1.0, 1e6)).tick_label(6.0), "1e6");
    }
}
