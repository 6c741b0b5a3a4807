//! Sweeps split over machines: `deg sweep … --shard K/N` computes the K-th of N disjoint,
//! contiguous parts of the grid (in the order the full sweep writes its rows), and
//! `deg sweep merge PARTS… --out FILE` joins the parts into exactly the file the unsharded
//! sweep writes.
//!
//! A part is the sweep's CSV (its header and its rows) after one line that names it:
//! `# deg sweep part K/N: rows A..B of P, sweep FINGERPRINT`, A..B the 0-based half-open range
//! of its rows, FINGERPRINT a hash of the resolved base case and the axes, so that parts of
//! different sweeps are never joined. The merge checks that every part 1..N is there once, of
//! the same sweep, with its rows, before it writes anything.

use super::SweepAxis;
use deg_scenario::scenario::Scenario;
use deg_sim::error::HostError;
use std::ops::Range;
use std::path::{Path, PathBuf};

/// The K-th (1-based) of N parts of a grid.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Shard {
    /// K, 1 ≤ K ≤ N (a Slurm array task id).
    pub index: usize,
    /// N ≥ 1.
    pub count: usize,
}

const PREFIX: &str = "# deg sweep part ";

/// A `--shard` value that is not `K/N` with 1 ≤ K ≤ N ≤ 10⁶ (the text given).
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("`{0}`: expected K/N with 1 <= K <= N (the K-th of N parts), e.g. 3/16")]
pub struct ShardError(pub String);

impl Shard {
    /// Parses `K/N` with 1 ≤ K ≤ N ≤ 10⁶.
    pub fn parse(text: &str) -> Result<Shard, ShardError> {
        let bad = || ShardError(text.to_string());
        let (k, n) = text.split_once('/').ok_or_else(bad)?;
        let num = |s: &str| s.trim().parse::<usize>().ok();
        match (num(k), num(n)) {
            (Some(index), Some(count)) if index >= 1 && index <= count && count <= 1_000_000 => {
                Ok(Shard { index, count })
            }
            _ => Err(bad()),
        }
    }

    /// The rows of this part among `points` rows: [⌊(K−1)P/N⌋, ⌊KP/N⌋).
    pub fn rows(&self, points: usize) -> Range<usize> {
        let at = |k: usize| (k as u128 * points as u128 / self.count as u128) as usize;
        at(self.index - 1)..at(self.index)
    }

    /// The line that opens a part's file.
    pub fn label(&self, points: usize, fingerprint: u64) -> String {
        let r = self.rows(points);
        format!(
            "{PREFIX}{}/{}: rows {}..{} of {points}, sweep {fingerprint:016x}",
            self.index, self.count, r.start, r.end
        )
    }
}

/// A hash (FNV-1a) of what defines a sweep's rows: the resolved base case and the axes.
pub fn fingerprint(base: &Scenario, x: &SweepAxis, y: Option<&SweepAxis>) -> u64 {
    let text = format!("{base:?}|{x:?}|{y:?}");
    text.bytes().fold(0xcbf2_9ce4_8422_2325, |h, b| {
        (h ^ b as u64).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

/// What a part's first line says.
struct Label {
    shard: Shard,
    rows: Range<usize>,
    points: usize,
    fingerprint: String,
}

fn parse_label(line: &str) -> Option<Label> {
    let rest = line.strip_prefix(PREFIX)?;
    let (shard, rest) = rest.split_once(": rows ")?;
    let (range, rest) = rest.split_once(" of ")?;
    let (points, fingerprint) = rest.split_once(", sweep ")?;
    let (a, b) = range.split_once("..")?;
    Some(Label {
        shard: Shard::parse(shard).ok()?,
        rows: a.parse().ok()?..b.parse().ok()?,
        points: points.parse().ok()?,
        fingerprint: fingerprint.trim().to_string(),
    })
}

/// A part read: its label and its lines after the first (the header, then the rows).
type Part<'a> = (Label, &'a PathBuf, Vec<&'a str>);

fn bad(p: &Path, line: usize, m: String) -> HostError {
    HostError::input(p, Some(line), m)
}

/// Reads one part: its label line and as many lines as the label says.
fn read_part<'a>(path: &'a PathBuf, text: &'a str) -> Result<Part<'a>, HostError> {
    let mut lines = text.lines();
    let label = lines.next().and_then(parse_label).ok_or_else(|| {
        bad(
            path,
            1,
            format!("not a part of a sweep: expected a first line `{PREFIX}K/N: …` as `deg sweep --shard K/N` writes"),
        )
    })?;
    let rows: Vec<&str> = lines.collect();
    let expected = label.rows.len() + 1;
    if rows.len() != expected {
        return Err(bad(
            path,
            rows.len() + 1,
            format!(
                "part {}/{} has {} lines after its first, expected a header and {} rows \
                 (a truncated or edited part?)",
                label.shard.index,
                label.shard.count,
                rows.len(),
                label.rows.len()
            ),
        ));
    }
    check_finite_cells(path, &rows)?;
    Ok((label, path, rows))
}

/// Every cell of a part that reads as a number is finite (docs/errors.md, "Numbers that leave
/// deg"): an edited or foreign part must not carry a NaN or ∞ into the merged sweep. Line
/// numbers count the part's first line as 1, so its header is line 2.
fn check_finite_cells(path: &Path, rows: &[&str]) -> Result<(), HostError> {
    for (k, row) in rows.iter().enumerate().skip(1) {
        for (column, cell) in row.split(',').enumerate() {
            let cell = cell.trim();
            if cell.parse::<f64>().is_ok_and(|x| !x.is_finite()) {
                return Err(bad(
                    path,
                    k + 2,
                    format!(
                        "column {} reads `{cell}`: a sweep's numbers are finite (a failed point \
                         carries its error instead), so this part was not written by deg sweep \
                         or was edited",
                        column + 1
                    ),
                ));
            }
        }
    }
    Ok(())
}

/// Every part is of the first one's sweep: the same N, number of rows, fingerprint and header.
fn check_same_sweep(found: &[Part]) -> Result<(), HostError> {
    let Some((first, first_path, first_rows)) = found.first() else {
        return Err(HostError::Usage("sweep merge: no parts given".into()));
    };
    for (label, path, rows) in &found[1..] {
        let same = label.shard.count == first.shard.count
            && label.points == first.points
            && label.fingerprint == first.fingerprint
            && rows[0] == first_rows[0];
        if !same {
            return Err(bad(
                path,
                1,
                format!(
                    "this part is of another sweep than {} (parts of one sweep share N, the \
                     number of rows, the fingerprint and the header)",
                    first_path.display()
                ),
            ));
        }
    }
    Ok(())
}

/// Every part 1 … `count` is given exactly once.
fn check_complete(found: &[Part], count: usize) -> Result<(), HostError> {
    for k in 1..=count {
        let hits: Vec<&PathBuf> = found
            .iter()
            .filter(|(l, _, _)| l.shard.index == k)
            .map(|(_, p, _)| *p)
            .collect();
        match hits.as_slice() {
            [_] => {}
            [] => {
                return Err(HostError::Usage(format!(
                "sweep merge: part {k}/{count} is missing (run `deg sweep … --shard {k}/{count}`)"
            )))
            }
            [a, b, ..] => {
                return Err(HostError::Usage(format!(
                    "sweep merge: part {k}/{count} is given twice: {} and {}",
                    a.display(),
                    b.display()
                )))
            }
        }
    }
    Ok(())
}

/// Joins parts (path, text) into the full sweep's CSV, or says which part is missing,
/// repeated, truncated or of another sweep.
pub fn merge(parts: &[(PathBuf, String)]) -> Result<String, HostError> {
    let mut found = parts
        .iter()
        .map(|(path, text)| read_part(path, text))
        .collect::<Result<Vec<Part>, HostError>>()?;
    check_same_sweep(&found)?;
    let (count, header) = (found[0].0.shard.count, found[0].2[0]);
    found.sort_by_key(|(l, _, _)| l.shard.index);
    check_complete(&found, count)?;
    let mut out = String::new();
    out.push_str(header);
    out.push('\n');
    for (_, _, rows) in &found {
        for row in &rows[1..] {
            out.push_str(row);
            out.push('\n');
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parts_cover_the_grid_once_in_order() {
        for points in [0, 1, 7, 16, 1000] {
            for count in 1..=9 {
                let mut next = 0;
                for index in 1..=count {
                    let r = Shard { index, count }.rows(points);
                    assert_eq!(r.start, next);
                    next = r.end;
                }
                assert_eq!(next, points);
            }
        }
        assert_eq!(
            Shard::parse("3/16"),
            Ok(Shard {
                index: 3,
                count: 16
            })
        );
        for bad in ["0/4", "5/4", "3", "a/b", "1/0", "-1/4"] {
            assert!(Shard::parse(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn labels_read_back() {
        let s = Shard { index: 2, count: 3 };
        let l = parse_label(&s.label(10, 0xabc)).unwrap();
        assert_eq!((l.shard, l.rows, l.points), (s, 3..6, 10));
        assert_eq!(l.fingerprint, "0000000000000abc");
    }

    #[test]
    fn a_part_carrying_a_non_finite_number_is_refused_at_its_line() {
        let s = Shard { index: 1, count: 1 };
        let good = format!("{}\nx,eta\n1,0.25\n2,0.5\n", s.label(2, 7));
        assert!(merge(&[(PathBuf::from("p.csv"), good.clone())]).is_ok());
        for bad_cell in ["nan", "NaN", "inf", "-inf", "infinity"] {
            let text = good.replace("0.5", bad_cell);
            let e = merge(&[(PathBuf::from("p.csv"), text)])
                .unwrap_err()
                .to_string();
            assert!(
                e.contains("p.csv:4") && e.contains(&format!("column 2 reads `{bad_cell}`")),
                "{e}"
            );
        }
    }
}
