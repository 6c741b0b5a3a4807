//! The CSV table under both calibration readers: a header row and data rows, each with its
//! physical line, and the lookups of columns and numbers in it.

use deg_scenario::csv_lines::read_error;
use deg_scenario::trace::Lines;
use deg_sim::error::HostError;
use std::io::Read;
use std::path::Path;

/// A parsed CSV table: header names, the header's line, and rows with their lines.
pub(super) struct Table {
    pub(super) header: Vec<String>,
    pub(super) header_line: usize,
    pub(super) rows: Vec<(usize, csv::StringRecord)>,
}

pub(super) fn csv_error(
    path: &Path,
    e: &csv::Error,
    header: &csv::StringRecord,
    lines: &mut Lines<'_>,
) -> HostError {
    let line = e.position().map(|p| lines.of(Some(p)));
    let message = match e.kind() {
        csv::ErrorKind::UnequalLengths {
            expected_len, len, ..
        } => format!("row has {len} fields, the header has {expected_len}"),
        _ => read_error(e, header),
    };
    HostError::input(path, line, message)
}

/// Reads a table from `reader` through the bounded line reader of the traces
/// ([`deg_scenario::input::read_lines_from`]: a line longer than 64 KiB is refused at its
/// line, not read whole).
pub(super) fn read_table(path: &Path, reader: impl Read) -> Result<Table, HostError> {
    let bytes = deg_scenario::input::read_lines_from(path, reader, "data file")?;
    let mut lines = Lines::new(&bytes, true);
    let mut rdr = csv::ReaderBuilder::new()
        .has_headers(false)
        .comment(Some(b'#'))
        .trim(csv::Trim::All)
        .flexible(false)
        .from_reader(bytes.as_slice());
    let mut header: Option<(usize, csv::StringRecord)> = None;
    let mut rows = Vec::new();
    let no_header = csv::StringRecord::new();
    for rec in rdr.records() {
        let names = header.as_ref().map_or(&no_header, |h| &h.1);
        let rec = rec.map_err(|e| csv_error(path, &e, names, &mut lines))?;
        let line = lines.of(rec.position());
        if header.is_none() {
            header = Some((line, rec));
        } else {
            rows.push((line, rec));
        }
    }
    let Some((header_line, header)) = header else {
        return Err(HostError::input(
            path,
            Some(1),
            "empty file: expected a header row naming the columns",
        ));
    };
    Ok(Table {
        header: header.iter().map(|s| s.to_string()).collect(),
        header_line,
        rows,
    })
}

pub(super) fn column(
    path: &Path,
    t: &Table,
    name: &str,
    expected: &str,
) -> Result<usize, HostError> {
    find(t, name).ok_or_else(|| {
        HostError::input(
            path,
            Some(t.header_line),
            format!(
                "missing column `{name}` (header has: {}; expected columns: {expected})",
                t.header.join(", ")
            ),
        )
    })
}

pub(super) fn find(t: &Table, name: &str) -> Option<usize> {
    t.header.iter().position(|h| h == name)
}

/// A column this reader uses may appear only once (which one would be meant?).
pub(super) fn unique(path: &Path, t: &Table, names: &[&str]) -> Result<(), HostError> {
    for name in names {
        let n = t.header.iter().filter(|h| h == name).count();
        if n > 1 {
            return Err(HostError::input(
                path,
                Some(t.header_line),
                format!("column `{name}` appears {n} times (expected each column once)"),
            ));
        }
    }
    Ok(())
}

/// A finite number from field `idx` of a row.
pub(super) fn number(
    path: &Path,
    line: usize,
    rec: &csv::StringRecord,
    idx: usize,
    name: &str,
) -> Result<f64, HostError> {
    let field = rec.get(idx).unwrap_or("");
    let v: f64 = field.parse().map_err(|_| {
        HostError::input(
            path,
            Some(line),
            format!("column `{name}`: `{field}` is not a number"),
        )
    })?;
    if !v.is_finite() {
        return Err(HostError::input(
            path,
            Some(line),
            format!("column `{name}`: {field} is not a finite number"),
        ));
    }
    Ok(v)
}
