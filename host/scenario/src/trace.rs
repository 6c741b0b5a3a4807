//! Recorded stretch traces: a CSV file with a header row naming the columns `time_s` (s),
//! `stretch` (λ, dimensionless) and optionally `battery_v` (φo, V), in any order; other
//! columns are ignored (with a warning). Every value must be a finite number, time must
//! increase strictly, the stretch must lie within the core's limits
//! [options.stretch_min, options.stretch_max] (default [0.2, 20]) and |battery_v| within
//! options.battery_max_v; at least 2 data rows. Errors name `file:line` (1-based, the header is
//! line 1) and the column. A UTF-8 byte-order mark and CRLF (Windows) line endings are accepted.
//!
//! Both engines see the trace through the same monotone cubic interpolant ([`Pchip`]): the core
//! samples it at its fixed step, the reference integrates it. Time is measured from the first
//! row (a trace whose first time is t0 runs as if it started at 0).

use deg_sim::error::HostError;
use deg_sim::number::number;
use deg_sim::signal::{Pchip, TraceExcitation};
use std::path::{Path, PathBuf};

/// What a trace's values must satisfy.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TraceLimits {
    /// Smallest accepted stretch.
    pub stretch_min: f64,
    /// Largest accepted stretch.
    pub stretch_max: f64,
    /// Largest accepted |battery voltage|, V.
    pub battery_max_v: f64,
}

/// A validated trace.
#[derive(Clone, Debug, PartialEq)]
pub struct Trace {
    /// The file it came from.
    pub path: PathBuf,
    /// The interpolated excitation (time shifted to start at 0).
    pub excitation: TraceExcitation,
    /// Number of data rows.
    pub rows: usize,
    /// Time of the first row in the file, s (subtracted from every time).
    pub time_offset_s: f64,
    /// Last time minus first time, s.
    pub span_s: f64,
    /// Things worth telling the user that are not errors (ignored columns).
    pub warnings: Vec<String>,
}

const REQUIRED: [&str; 2] = ["time_s", "stretch"];
const OPTIONAL: &str = "battery_v";

/// Reads and validates `path`. Without a `battery_v` column the battery follows `ramp`
/// = (φo in V, ramp duration in s).
pub fn read(path: &Path, limits: &TraceLimits, ramp: (f64, f64)) -> Result<Trace, HostError> {
    let bytes = std::fs::read(path).map_err(|e| HostError::Input {
        path: path.to_path_buf(),
        line: None,
        column: None,
        message: format!("cannot read the trace: {e}"),
    })?;
    parse(path, &bytes, limits, ramp)
}

/// Validates trace CSV text (`path` is used in error messages only).
pub fn parse(
    path: &Path,
    bytes: &[u8],
    limits: &TraceLimits,
    ramp: (f64, f64),
) -> Result<Trace, HostError> {
    let err = |line: usize, message: String| HostError::input(path, Some(line), message);
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(true)
        .flexible(true)
        .trim(csv::Trim::All)
        .from_reader(bytes);
    let mut lines = Lines::new(bytes, false);
    let header = reader
        .headers()
        .map_err(|e| {
            err(
                lines.of(e.position()),
                format!(
                    "cannot read the header row: {}",
                    read_error(&e, &csv::StringRecord::new())
                ),
            )
        })?
        .clone();
    let header_line = lines.of(header.position());
    let (columns, warnings) = Columns::of(path, &header, header_line)?;
    let mut rows = Rows::default();
    let mut record = csv::StringRecord::new();
    let mut last_line = header_line;
    loop {
        let more = match reader.read_record(&mut record) {
            Ok(more) => more,
            Err(e) => return Err(err(lines.of(e.position()), read_error(&e, &header))),
        };
        if !more {
            break;
        }
        let line = lines.of(record.position());
        last_line = line;
        if record.len() == 1 && record[0].is_empty() {
            continue; // a blank line
        }
        if record.len() != header.len() {
            return Err(err(
                line,
                format!(
                    "{} fields, but the header names {}: expected one value per column ({})",
                    record.len(),
                    header.len(),
                    header.iter().collect::<Vec<_>>().join(",")
                ),
            ));
        }
        rows.push(&record, &columns, limits)
            .map_err(|m| err(line, m))?;
    }
    if rows.time.len() < 2 {
        return Err(err(
            last_line,
            format!(
                "{} data row(s) at the end of the file: a trace needs at least 2 (after the \
                 header {})",
                rows.time.len(),
                REQUIRED.join(",")
            ),
        ));
    }
    Ok(rows.into_trace(path, columns.battery.is_some(), ramp, warnings))
}

/// The columns of a trace, by index in its header.
struct Columns {
    time: usize,
    stretch: usize,
    battery: Option<usize>,
}

impl Columns {
    /// The columns named by `header` (at `header_line`), and a warning for ignored ones.
    fn of(
        path: &Path,
        header: &csv::StringRecord,
        header_line: usize,
    ) -> Result<(Columns, Vec<String>), HostError> {
        let err = |message: String| HostError::input(path, Some(header_line), message);
        let expected = "a header row `time_s,stretch` with an optional `battery_v` column";
        if header.iter().all(str::is_empty) {
            return Err(err(format!("the file is empty: expected {expected}")));
        }
        let find = |name: &str| -> Result<Option<usize>, HostError> {
            let hits: Vec<usize> = (0..header.len()).filter(|&i| &header[i] == name).collect();
            match hits.as_slice() {
                [] => Ok(None),
                [i] => Ok(Some(*i)),
                _ => Err(err(format!("column `{name}` appears {} times", hits.len()))),
            }
        };
        let mut required = [0usize; 2];
        for (slot, name) in required.iter_mut().zip(REQUIRED) {
            *slot = find(name)?.ok_or_else(|| {
                let found: Vec<&str> = header.iter().collect();
                err(format!(
                    "missing column `{name}` (the header has: {}); expected {expected}",
                    found.join(", ")
                ))
            })?;
        }
        let [time, stretch] = required;
        let battery = find(OPTIONAL)?;
        let ignored: Vec<&str> = header
            .iter()
            .filter(|h| !REQUIRED.contains(h) && *h != OPTIONAL)
            .collect();
        let mut warnings = Vec::new();
        if !ignored.is_empty() {
            warnings.push(format!(
                "{}: ignoring column(s) {} (a trace uses time_s, stretch, battery_v)",
                path.display(),
                ignored.join(", ")
            ));
        }
        let columns = Columns {
            time,
            stretch,
            battery,
        };
        Ok((columns, warnings))
    }
}

/// The rows read so far, in file time.
#[derive(Default)]
struct Rows {
    time: Vec<f64>,
    stretch: Vec<f64>,
    battery: Vec<f64>,
}

impl Rows {
    /// Checks one record and appends it; the error is the message for its line.
    fn push(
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
    fn into_trace(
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

/// The physical (1-based) line of each record of a CSV text. The csv crate's own line numbers
/// are those of where reading the record began, which lags behind after blank lines, comment
/// lines and CRLF line ends; its byte offsets are right up to the skipped bytes, which this
/// skips again (line ends, blank lines, `#` comment lines if the reader takes comments, and a
/// leading byte-order mark).
pub struct Lines<'a> {
    bytes: &'a [u8],
    comments: bool,
    /// A byte offset at a line start and its line.
    at: usize,
    line: usize,
}

impl<'a> Lines<'a> {
    /// Lines of `bytes`; `comments`: the reader skips lines starting with `#`.
    pub fn new(bytes: &'a [u8], comments: bool) -> Self {
        Lines {
            bytes,
            comments,
            at: 0,
            line: 1,
        }
    }

    /// The line of the record (or error) whose reading began at `position`.
    pub fn of(&mut self, position: Option<&csv::Position>) -> usize {
        let Some(p) = position else { return self.line };
        let b = self.bytes;
        let mut i = usize::try_from(p.byte()).unwrap_or(usize::MAX).min(b.len());
        if i < 3 && b.starts_with(b"\xef\xbb\xbf") {
            i = 3;
        }
        loop {
            let line_start =
                i == 0 || i == 3 && b.starts_with(b"\xef\xbb\xbf") || b[i - 1] == b'\n';
            match b.get(i) {
                Some(b'\r' | b'\n') => i += 1,
                Some(b'#') if self.comments && line_start => {
                    i = b[i..]
                        .iter()
                        .position(|&c| c == b'\n')
                        .map_or(b.len(), |n| i + n + 1);
                }
                _ => break,
            }
        }
        if i < self.at {
            (self.at, self.line) = (0, 1);
        }
        self.line += b[self.at..i].iter().filter(|&&c| c == b'\n').count();
        self.at = i;
        self.line
    }
}

/// A field as it is quoted in an error: control characters escaped, at most 40 characters.
fn shown(text: &str) -> String {
    let escaped: String = text.escape_debug().collect();
    match escaped.char_indices().nth(40) {
        Some((i, _)) => format!("{}…", &escaped[..i]),
        None => escaped,
    }
}

/// What a CSV reading error means, naming the column when known.
fn read_error(e: &csv::Error, header: &csv::StringRecord) -> String {
    match e.kind() {
        csv::ErrorKind::Utf8 { err, .. } => {
            let field = err.field();
            match header.get(field) {
                Some(name) => format!(
                    "column `{}`: invalid UTF-8 (expected a text file in UTF-8)",
                    shown(name)
                ),
                None => format!(
                    "field {}: invalid UTF-8 (expected a text file in UTF-8)",
                    field + 1
                ),
            }
        }
        csv::ErrorKind::Io(io) => format!("cannot read: {io}"),
        _ => format!("unreadable row: {e}"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use deg_sim::signal::Excitation;

    const LIMITS: TraceLimits = TraceLimits {
        stretch_min: 0.2,
        stretch_max: 20.0,
        battery_max_v: 1e5,
    };

    fn parse_str(text: &str) -> Result<Trace, HostError> {
        parse(Path::new("t.csv"), text.as_bytes(), &LIMITS, (1000.0, 0.5))
    }

    fn message(text: &str) -> String {
        parse_str(text).unwrap_err().to_string()
    }

    #[test]
    fn reads_a_trace_with_battery() {
        let t =
            parse_str("time_s,stretch,battery_v\n1.0,2.5,0\n1.5,3.0,500\n2.0,3.5,1000\n").unwrap();
        assert_eq!(t.rows, 3);
        assert_eq!(t.time_offset_s, 1.0);
        assert_eq!(t.span_s, 1.0);
        assert_eq!(t.excitation.stretch(0.5), 3.0);
        assert_eq!(t.excitation.battery_v(1.0), 1000.0);
    }

    #[test]
    fn columns_in_any_order_and_extra_ones_warned() {
        let t = parse_str("note,stretch,time_s\na,2.5,0\nb,2.6,1\n").unwrap();
        assert_eq!(t.excitation.battery, None);
        assert_eq!(t.warnings.len(), 1);
    }

    #[test]
    fn nan_is_reported_at_its_line_and_column() {
        let m = message("time_s,stretch\n0,2.5\n0.1,2.6\n0.2,2.7\n0.3,NaN\n");
        assert!(m.starts_with("t.csv:5: column `stretch`"), "{m}");
    }

    #[test]
    fn non_increasing_time() {
        let m = message("time_s,stretch\n0,2.5\n0.1,2.6\n0.1,2.7\n");
        assert!(m.starts_with("t.csv:4: column `time_s`"), "{m}");
        assert!(m.contains("increase strictly"), "{m}");
    }

    #[test]
    fn missing_column_and_too_few_rows() {
        let m = message("time_s,lambda\n0,2.5\n1,2.6\n");
        assert!(m.starts_with("t.csv:1: missing column `stretch`"), "{m}");
        let m = message("time_s,stretch\n0,2.5\n");
        assert!(m.contains("at least 2"), "{m}");
        let m = message("");
        assert!(m.contains("empty"), "{m}");
    }

    #[test]
    fn lines_are_physical_after_blank_lines_and_crlf() {
        // The csv crate's own line numbers lag after blank lines and CRLF line ends.
        let m = message("time_s,stretch\r\n0,2.5\r\n1,x\r\n");
        assert!(m.starts_with("t.csv:3: column `stretch`: `x`"), "{m}");
        let m = message("\n\ntime_s,stretch\n\n0,2.5\n\n\n1,x\n");
        assert!(m.starts_with("t.csv:8: column `stretch`: `x`"), "{m}");
        let m = message("\u{feff}time_s,stretch\r\n\r\n0,2.5\r\n1,2.6,3\r\n");
        assert!(m.starts_with("t.csv:4: 3 fields"), "{m}");
        let m = message("\n\ntime_s,lambda\n0,1\n");
        assert!(m.starts_with("t.csv:3: missing column `stretch`"), "{m}");
    }

    /// Accepted traces give a finite interpolant within the samples' range everywhere, even
    /// with steps of wildly different lengths (a tiny step beside a huge one).
    #[test]
    fn interpolant_is_finite_for_extreme_steps() {
        for text in [
            "time_s,stretch\n0,2\n1e-300,2.5\n1e13,2.6\n",
            "time_s,stretch\n0,2.6\n1e13,2.5\n1.0000000000001e13,2\n",
            "time_s,stretch\n0,2\n1e-300,20\n2e-300,0.2\n1e13,20\n",
        ] {
            let Ok(t) = parse_str(text) else { continue };
            for i in 0..=1000 {
                let x = t.span_s * f64::from(i) / 1000.0;
                for x in [x, x * 1e-300, 0.5e-300 * f64::from(i)] {
                    let l = t.excitation.stretch(x);
                    assert!((0.2..=20.0).contains(&l), "{text:?}: stretch({x}) = {l}");
                    let r = t.excitation.stretch_rate(x);
                    assert!(r.is_finite(), "{text:?}: stretch_rate({x}) = {r}");
                }
            }
        }
    }

    #[test]
    fn limits_and_field_counts() {
        assert!(message("time_s,stretch\n0,2.5\n1,-1\n").starts_with("t.csv:3:"));
        assert!(message("time_s,stretch\n0,2.5\n1,25\n").contains("outside the core's limits"));
        assert!(message("time_s,stretch\n0,2.5\n1\n").starts_with("t.csv:3: 1 fields"));
        assert!(message("time_s,stretch\n0,abc\n1,2\n").contains("`abc` is not a number"));
    }
}
