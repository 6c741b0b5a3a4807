//! The data rows of a trace as they are read: each value checked (finite, time strictly
//! increasing, stretch and battery within the core's limits, no step too steep for the
//! interpolant) and appended, then shifted to start at t = 0 and interpolated.

use crate::csv_lines::shown;
use crate::trace::{Columns, Trace, TraceLimits};
use deg_sim::number::number;
use deg_sim::signal::{Pchip, TraceExcitation};
use std::path::Path;

/// The rows read so far, in file time.
#[derive(Default)]
pub(crate) struct Rows {
    pub(crate) time: Vec<f64>,
    stretch: Vec<f64>,
    battery: Vec<f64>,
}

impl Rows {
    /// Checks one record and appends it; the error is the message for its line.
    pub(crate) fn push(
        &mut self,
        record: &csv::StringRecord,
        columns: &Columns,
        limits: &TraceLimits,
    ) -> Result<(), String> {
        let value = |col: usize, name: &str, unit: &str| -> Result<f64, String> {
            let raw = &record[col];
            let text = shown(raw);
            let v: f64 = raw.parse().map_err(|_| {
                format!("column `{name}`: `{text}` is not a number (expected {unit})")
            })?;
            if v.is_finite() {
                Ok(v)
            } else {
                Err(format!(
                    "column `{name}`: `{text}` is not finite (expected {unit})"
                ))
            }
        };
        let t = value(columns.time, "time_s", "a time in s")?;
        self.check_time(t)?;
        let l = value(columns.stretch, "stretch", "a stretch λ > 0")?;
        check_stretch(l, limits)?;
        steep(&self.time, &self.stretch, t, l, "stretch", "")?;
        if let Some(col) = columns.battery {
            let b = value(col, "battery_v", "a voltage in V")?;
            if b.abs() > limits.battery_max_v {
                return Err(format!(
                    "column `battery_v`: |{}| V exceeds options.battery_max_v = {} V (flag --battery-max)",
                    number(b),
                    limits.battery_max_v
                ));
            }
            steep(&self.time, &self.battery, t, b, "battery_v", " V")?;
            self.battery.push(b);
        }
        self.time.push(t);
        self.stretch.push(l);
        Ok(())
    }

    /// Time must increase strictly, also once the first time is subtracted.
    fn check_time(&self, t: f64) -> Result<(), String> {
        let Some(&prev) = self.time.last() else {
            return Ok(());
        };
        if t <= prev {
            return Err(format!(
                "column `time_s`: {} s is not after the previous row's {} s \
                 (time must increase strictly)",
                number(t),
                number(prev)
            ));
        }
        // Times are measured from the first row: the difference must still increase.
        let t0 = self.time[0];
        if t - t0 <= prev - t0 || !(t - t0).is_finite() {
            return Err(format!(
                "column `time_s`: {t:e} s cannot be told from the previous row's {prev:e} \
                 s once the first time {t0:e} s is subtracted (expected times whose \
                 span and steps are representable: rescale the time column)"
            ));
        }
        Ok(())
    }

    /// The trace: times shifted to start at 0, the interpolants of stretch and battery.
    pub(crate) fn into_trace(
        self,
        path: &Path,
        has_battery: bool,
        ramp: (f64, f64),
        warnings: Vec<String>,
    ) -> Trace {
        let t0 = self.time[0];
        let span_s = self.time[self.time.len() - 1] - t0;
        let shifted: Vec<f64> = self.time.iter().map(|t| t - t0).collect();
        let rows = shifted.len();
        let excitation = TraceExcitation {
            stretch: Pchip::new(shifted.clone(), self.stretch),
            battery: has_battery.then(|| Pchip::new(shifted, self.battery)),
            ramp,
        };
        Trace {
            path: path.to_path_buf(),
            excitation,
            rows,
            time_offset_s: t0,
            span_s,
            warnings,
        }
    }
}

/// A stretch must be positive and within the core's limits.
fn check_stretch(l: f64, limits: &TraceLimits) -> Result<(), String> {
    if l <= 0.0 {
        return Err(format!(
            "column `stretch`: {} is not > 0 (a stretch is positive)",
            number(l)
        ));
    }
    if l < limits.stretch_min || l > limits.stretch_max {
        return Err(format!(
            "column `stretch`: {} is outside the core's limits [{}, {}] \
             (options.stretch_min/stretch_max, flags --stretch-min/--stretch-max)",
            number(l),
            limits.stretch_min,
            limits.stretch_max
        ));
    }
    Ok(())
}

/// The largest rate of change between two rows (far beyond anything physical; the
/// interpolant's arithmetic stays finite below it).
const MAX_RATE: f64 = 1e300;

/// The rate of change between the previous row and this one must be finite (a step of a
/// few ulps between two times whose values differ overflows the interpolant's slopes).
fn steep(
    time: &[f64],
    values: &[f64],
    t: f64,
    v: f64,
    name: &str,
    unit: &str,
) -> Result<(), String> {
    let (Some(&t0), Some(&t_prev), Some(&v_prev)) = (time.first(), time.last(), values.last())
    else {
        return Ok(());
    };
    let h = (t - t0) - (t_prev - t0); // the step the interpolant sees
    let rate = (v - v_prev) / h;
    // The interpolant's slopes and derivative are small multiples of this rate.
    if rate.abs() <= MAX_RATE {
        Ok(())
    } else {
        Err(format!(
            "column `{name}`: the change from {}{unit} to {}{unit} in {h:e} s since \
             the previous row is too steep to interpolate (expected a rate of change below \
             {MAX_RATE:e}{unit} per s)",
            number(v_prev),
            number(v)
        ))
    }
}
