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

pub use crate::csv_lines::Lines;
use crate::csv_lines::{listed, read_error};
use crate::trace_rows::Rows;
use deg_sim::error::HostError;
#[allow(unused_imports)] // for the docs' links
use deg_sim::signal::Pchip;
use deg_sim::signal::TraceExcitation;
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

/// Reads (`-`: standard input, lines bounded by [`crate::preflight::MAX_LINE_BYTES`]) and
/// validates `path`. Without a `battery_v` column the battery follows `ramp`
/// = (φo in V, ramp duration in s).
pub fn read(path: &Path, limits: &TraceLimits, ramp: (f64, f64)) -> Result<Trace, HostError> {
    let bytes = crate::input::read_lines(path, "trace")?;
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
    let (header, header_line) = header_of(path, &mut reader, &mut lines)?;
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
                    listed(header.iter(), ",")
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

/// The header row of a trace and its line.
fn header_of(
    path: &Path,
    reader: &mut csv::Reader<&[u8]>,
    lines: &mut Lines<'_>,
) -> Result<(csv::StringRecord, usize), HostError> {
    let header = reader
        .headers()
        .map_err(|e| {
            HostError::input(
                path,
                Some(lines.of(e.position())),
                format!(
                    "cannot read the header row: {}",
                    read_error(&e, &csv::StringRecord::new())
                ),
            )
        })?
        .clone();
    let line = lines.of(header.position());
    Ok((header, line))
}

/// The columns of a trace, by index in its header.
pub(crate) struct Columns {
    pub(crate) time: usize,
    pub(crate) stretch: usize,
    pub(crate) battery: Option<usize>,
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
                    listed(found, ", ")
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
                listed(ignored, ", ")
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
