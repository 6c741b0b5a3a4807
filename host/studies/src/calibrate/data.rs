//! Reading and validating calibration data (CSV with a header row).
//!
//! - Tensile tests: columns `strain_rate_per_s` (δ̇, 1/s, > 0), `time_s` (t, s, ≥ 0, strictly
//!   increasing within each strain rate) or instead `stretch` (λ ≥ 1, strictly increasing; then
//!   t = ln(λ)/δ̇), and `nominal_stress_pa` (S1, Pa). Rows of different strain rates may be in any
//!   order; a test is all rows with the same δ̇. If both `time_s` and `stretch` are present,
//!   `time_s` is used.
//! - Permittivity: columns `stretch` (equibiaxial λ > 0) and `eps_r` (ε_r > 0).
//!
//! Other columns are ignored. Lines starting with `#` are comments; blank lines are skipped.
//! Errors name the file and the 1-based physical line (the header is line 1 unless comments
//! precede it).

use deg_sim::error::HostError;
use std::io::Read;
use std::path::{Path, PathBuf};

use super::table::{column, find, number, read_table, unique, Table};
use super::tensile::time_at;

/// One constant-strain-rate test.
#[derive(Clone, Debug, PartialEq)]
pub struct TensileCurve {
    /// δ̇ in 1/s.
    pub strain_rate_per_s: f64,
    /// Sample times in s, strictly increasing.
    pub time_s: Vec<f64>,
    /// Measured nominal stress S1 in Pa.
    pub stress_pa: Vec<f64>,
    /// The file line of each sample.
    pub lines: Vec<usize>,
}

/// All tensile tests of one file.
#[derive(Clone, Debug, PartialEq)]
pub struct TensileData {
    /// The file read.
    pub path: PathBuf,
    /// One curve per distinct strain rate, in order of first appearance.
    pub curves: Vec<TensileCurve>,
    /// Line of the last data row (1 if none).
    pub last_line: usize,
}

impl TensileData {
    /// Number of samples over all curves.
    pub fn points(&self) -> usize {
        self.curves.iter().map(|c| c.time_s.len()).sum()
    }
}

/// Equibiaxial permittivity measurements.
#[derive(Clone, Debug, PartialEq)]
pub struct PermittivityData {
    /// The file read.
    pub path: PathBuf,
    /// Equibiaxial stretch λ.
    pub stretch: Vec<f64>,
    /// Measured relative permittivity ε_r.
    pub eps_r: Vec<f64>,
    /// The file line of each sample.
    pub lines: Vec<usize>,
    /// Line of the last data row (1 if none).
    pub last_line: usize,
}

const TENSILE_COLUMNS: &str = "strain_rate_per_s, time_s (or stretch), nominal_stress_pa";

/// Reads tensile tests from `path` (`-`: standard input), lines bounded as a trace's.
pub fn read_tensile(path: &Path) -> Result<TensileData, HostError> {
    let bytes = deg_scenario::input::read_lines(path, "data file")?;
    parse_tensile(path, bytes.as_slice())
}

/// Parses tensile tests from `reader`; `path` names the source in errors.
pub fn parse_tensile(path: &Path, reader: impl Read) -> Result<TensileData, HostError> {
    let t = read_table(path, reader)?;
    unique(
        path,
        &t,
        &[
            "strain_rate_per_s",
            "time_s",
            "stretch",
            "nominal_stress_pa",
        ],
    )?;
    let i_rate = column(path, &t, "strain_rate_per_s", TENSILE_COLUMNS)?;
    let i_stress = column(path, &t, "nominal_stress_pa", TENSILE_COLUMNS)?;
    let (i_x, by_time) = time_or_stretch(path, &t)?;
    let x_name = if by_time { "time_s" } else { "stretch" };
    let mut curves: Vec<TensileCurve> = Vec::new();
    let mut last_line = t.header_line;
    for (line, rec) in &t.rows {
        let line = *line;
        last_line = line;
        let rate = number(path, line, rec, i_rate, "strain_rate_per_s")?;
        let x = number(path, line, rec, i_x, x_name)?;
        let s = number(path, line, rec, i_stress, "nominal_stress_pa")?;
        let time = sample_time(path, line, rate, (x, by_time))?;
        let curve = curve_at(&mut curves, rate);
        if let (Some(&prev), Some(&prev_line)) = (curve.time_s.last(), curve.lines.last()) {
            if time <= prev {
                let what = format!("{x_name} = {x}");
                return Err(HostError::input(
                    path,
                    Some(line),
                    format!(
                        "{what} does not increase within strain rate {rate} 1/s (previous \
                         sample of this rate at line {prev_line})"
                    ),
                ));
            }
        }
        curve.time_s.push(time);
        curve.stress_pa.push(s);
        curve.lines.push(line);
    }
    if curves.is_empty() {
        return Err(HostError::input(
            path,
            Some(t.header_line),
            "no data rows after the header",
        ));
    }
    Ok(TensileData {
        path: path.to_path_buf(),
        curves,
        last_line,
    })
}

/// The column of the sample's abscissa and whether it is `time_s` (else `stretch`): `time_s`
/// if both are present.
fn time_or_stretch(path: &Path, t: &Table) -> Result<(usize, bool), HostError> {
    match (find(t, "time_s"), find(t, "stretch")) {
        (Some(i), _) => Ok((i, true)),
        (None, Some(i)) => Ok((i, false)),
        (None, None) => Err(HostError::input(
            path,
            Some(t.header_line),
            format!(
                "missing column `time_s` or `stretch` (header has: {}; expected columns: \
                 {TENSILE_COLUMNS})",
                t.header.join(", ")
            ),
        )),
    }
}

/// The time of a tensile sample at `line`: `x` itself (`by_time`) or the time at which the
/// stretch `x` is reached at the strain rate, s; checks the rate, the time and the stretch.
fn sample_time(
    path: &Path,
    line: usize,
    rate: f64,
    (x, by_time): (f64, bool),
) -> Result<f64, HostError> {
    if rate <= 0.0 {
        return Err(HostError::input(
            path,
            Some(line),
            format!("column `strain_rate_per_s`: {rate} must be > 0 (a stretching test)"),
        ));
    }
    Ok(if by_time {
        if x < 0.0 {
            return Err(HostError::input(
                path,
                Some(line),
                format!("column `time_s`: {x} must be ≥ 0 (the test starts at t = 0)"),
            ));
        }
        x
    } else {
        if x < 1.0 {
            return Err(HostError::input(
                path,
                Some(line),
                format!("column `stretch`: {x} must be ≥ 1 (λ = exp(δ̇ t) starts at 1 and grows)"),
            ));
        }
        let t = time_at(rate, x);
        if !t.is_finite() {
            return Err(HostError::input(
                path,
                Some(line),
                format!(
                    "column `stretch`: {x} at strain rate {rate:e} 1/s is reached at \
                     t = ln(λ)/δ̇ = {t} s (expected a finite time: check the strain rate's unit)"
                ),
            ));
        }
        t
    })
}

/// The curve of strain rate `rate` (a new one if it is the first sample of that rate).
fn curve_at(curves: &mut Vec<TensileCurve>, rate: f64) -> &mut TensileCurve {
    match curves.iter().position(|c| c.strain_rate_per_s == rate) {
        Some(i) => &mut curves[i],
        None => {
            curves.push(TensileCurve {
                strain_rate_per_s: rate,
                time_s: Vec::new(),
                stress_pa: Vec::new(),
                lines: Vec::new(),
            });
            curves.last_mut().expect("just pushed")
        }
    }
}

/// Reads permittivity measurements from `path` (`-`: standard input), lines bounded as a
/// trace's.
pub fn read_permittivity(path: &Path) -> Result<PermittivityData, HostError> {
    let bytes = deg_scenario::input::read_lines(path, "data file")?;
    parse_permittivity(path, bytes.as_slice())
}

/// Parses permittivity measurements from `reader`; `path` names the source in errors.
pub fn parse_permittivity(path: &Path, reader: impl Read) -> Result<PermittivityData, HostError> {
    const COLS: &str = "stretch, eps_r";
    let t = read_table(path, reader)?;
    unique(path, &t, &["stretch", "eps_r"])?;
    let i_l = column(path, &t, "stretch", COLS)?;
    let i_e = column(path, &t, "eps_r", COLS)?;
    let mut d = PermittivityData {
        path: path.to_path_buf(),
        stretch: Vec::new(),
        eps_r: Vec::new(),
        lines: Vec::new(),
        last_line: t.header_line,
    };
    for (line, rec) in &t.rows {
        let line = *line;
        d.last_line = line;
        let l = number(path, line, rec, i_l, "stretch")?;
        let e = number(path, line, rec, i_e, "eps_r")?;
        if l <= 0.0 {
            return Err(HostError::input(
                path,
                Some(line),
                format!("column `stretch`: {l} must be > 0"),
            ));
        }
        if e <= 0.0 {
            return Err(HostError::input(
                path,
                Some(line),
                format!("column `eps_r`: {e} must be > 0"),
            ));
        }
        d.stretch.push(l);
        d.eps_r.push(e);
        d.lines.push(line);
    }
    if d.stretch.is_empty() {
        return Err(HostError::input(
            path,
            Some(t.header_line),
            "no data rows after the header",
        ));
    }
    Ok(d)
}

#[cfg(test)]
#[path = "data_tests.rs"]
mod tests;
