//! Values for flags: numbers as a user may type them (valid, at a range's bounds, out of
//! range, with SI prefixes, malformed), the registry's rows at and beyond their bounds, and
//! cheap pools for the settings that decide how much work a run does.

use super::rng::Rng;
use deg_scenario::registry;
use deg_sim::core::{Bound, Kind, Shape};

/// Number texts that are not plain decimals, or not numbers at all.
const ODD: &[&str] = &[
    "",
    " ",
    "nan",
    "NaN",
    "-nan",
    "inf",
    "-inf",
    "+inf",
    "Infinity",
    "-Infinity",
    "1e309",
    "-1e309",
    "1e308",
    "-1e308",
    "1e-320",
    "5e-324",
    "0",
    "-0",
    "+0",
    "1e",
    "e5",
    "1..2",
    "0x10",
    "1_000",
    "1,5",
    "+3",
    ".5",
    "5.",
    "1k5",
    "kk",
    "k",
    "1 k",
    "1µ",
    "1u",
    "1M",
    "1m",
    "1G",
    "1T",
    "1P",
    "1E",
    "1p",
    "1n",
    "1f",
    "3a",
    "10meg",
    "--1",
    "-",
    "½",
    "１",
    "1e-9999",
    "1e9999",
    "99999999999999999999999999",
    "4294967296",
    "-4294967297",
    "18446744073709551616",
    "0.1G",
    "100M",
    "70k",
    "25m",
    "0.1u",
    "-5k",
    "abc",
    "true",
    "[1]",
    "1;2",
    "null",
];

/// Prefixes of the SI parser's accepted set, and some it should refuse.
const PREFIXES: &[&str] = &[
    "", "", "", "k", "M", "G", "T", "m", "u", "µ", "n", "p", "x", "K",
];

/// A number as text: mostly plain, at any magnitude and sign, sometimes odd.
pub fn number(rng: &mut Rng) -> String {
    if rng.tame && rng.percent(97) {
        return plain(rng);
    }
    match rng.below(10) {
        0 | 1 => rng.pick(ODD).to_string(),
        2 => format!("{}{}", rng.below(1000), rng.pick(PREFIXES)),
        3 => format!("-{}", plain(rng)),
        4 => format!(
            "{:e}",
            rng.uniform(-1.0, 1.0) * 10f64.powi(rng.below(80) as i32 - 40)
        ),
        _ => plain(rng),
    }
}

fn plain(rng: &mut Rng) -> String {
    let x = rng.uniform(0.0, 10.0) * 10f64.powi(rng.below(9) as i32 - 4);
    match rng.below(3) {
        0 => format!("{x}"),
        1 => format!("{x:.3}"),
        _ => format!("{}", x.round()),
    }
}

/// A bound's value moved a little (`nudge` of its magnitude) to either side of it.
fn around(rng: &mut Rng, x: f64) -> String {
    let step = if x == 0.0 { 1e-9 } else { x.abs() * 1e-9 };
    let v = match rng.below(4) {
        0 => x,
        1 => x + step,
        2 => x - step,
        _ => x * rng.pick(&[10.0, 0.1, 1e3, 1e-3, -1.0]),
    };
    format!("{v}")
}

fn bound_value(b: Bound) -> Option<f64> {
    match b {
        Bound::Inclusive(x) | Bound::Exclusive(x) => Some(x),
        Bound::Unbounded => None,
    }
}

/// A value for a registry row: its default scaled, its bounds and just past them, or any
/// number; a list for a list row.
pub fn registry_value(rng: &mut Rng, flag: &str) -> Option<String> {
    let p = registry::all().find(|p| p.flag == flag)?;
    if rng.tame && rng.percent(97) {
        return Some(tame_value(rng, &p.kind));
    }
    Some(match p.kind {
        Kind::Real {
            default,
            range,
            shape,
        } => {
            let one = |rng: &mut Rng| {
                let near = match rng.below(6) {
                    0 => bound_value(range.lo),
                    1 => bound_value(range.hi),
                    2 | 3 if !default.is_empty() => Some(*rng.pick(default)),
                    _ => None,
                };
                match near {
                    Some(x) => around(rng, x),
                    None => number(rng),
                }
            };
            match shape {
                Shape::Scalar => one(rng),
                _ => {
                    let n = rng.pick(&[1, 1, 2, 3, 5, 9]).to_owned();
                    let items: Vec<String> = (0..n).map(|_| one(rng)).collect();
                    let sep = if rng.percent(5) { ",," } else { "," };
                    items.join(sep)
                }
            }
        }
        Kind::Count { default, min, max } => match rng.below(6) {
            0 => format!("{min}"),
            1 => format!("{max}"),
            2 => format!("{}", u64::from(max) + 1),
            3 => format!("{default}"),
            4 => format!("{}", i64::from(min) - 1),
            _ => number(rng),
        },
        Kind::Choice { names, .. } => choice(rng, names),
    })
}

/// A valid value of a row: its default scaled by up to 2 either way when that stays in
/// range, else the default; a choice's name.
fn tame_value(rng: &mut Rng, kind: &Kind) -> String {
    match *kind {
        Kind::Real { default, range, .. } => {
            let d = default.first().copied().unwrap_or(1.0);
            let x = d * rng.uniform(0.5, 2.0);
            let x = if range.contains(x) { x } else { d };
            format!("{x}")
        }
        Kind::Count { default, min, max } => {
            let n = (default as f64 * rng.uniform(0.5, 2.0)) as u32;
            format!("{}", n.clamp(min, max))
        }
        Kind::Choice { names, .. } => rng.pick(names).to_string(),
    }
}

/// One of `names`, or a near miss of one.
pub fn choice(rng: &mut Rng, names: &[&str]) -> String {
    let name = rng.pick(names).to_string();
    if rng.tame && rng.percent(97) {
        return name;
    }
    match rng.below(12) {
        0 => name.to_uppercase(),
        1 => format!("{name}x"),
        2 => name.chars().skip(1).collect(),
        3 => String::new(),
        _ => name,
    }
}

/// Cheap values of the settings that decide a run's work, keyed by flag: a case run in
/// process draws from these (the work is bounded; the point is the input space). The first
/// five are valid; the rest, drawn now and then, are not, so that the refusal paths run too.
pub fn cheap(flag: &str) -> Option<&'static [&'static str]> {
    Some(match flag {
        "window-start" => &["0", "0.5", "1", "2", "0.25", "-1", "nan", "1e-3", "inf"],
        "duration" => &["0.1", "0.5", "1", "2", "1.5", "0", "-1", "0.01", "3", "inf"],
        "steps-per-cycle" => &["10", "20", "50", "64", "100", "1", "2", "0", "-3", "5"],
        "dt" => &[
            "1e-3", "0.01", "0.05", "2m", "5m", "0", "-1e-3", "0.2", "1", "nan",
        ],
        "frequency" => &["0.2", "0.5", "1", "2", "5", "20", "0", "-1", "0.1", "nan"],
        "rtol" => &["1e-3", "1e-4", "1e-2", "1e-5", "1e-3", "0", "-1", "1"],
        "warmup" => &["0", "0.5", "1", "2", "1.5", "-1", "nan"],
        "tol" => &["0.1", "0.05", "0.2", "0.1", "0.3", "0", "-0.1", "1"],
        "intervals" => &["4", "16", "64", "8", "32", "0", "1", "2", "-1"],
        "sample" => &["0.01", "0.05", "0.1", "10m", "0.02", "0", "-0.01", "1"],
        "cadence" => &["1", "2", "0.5", "1.5", "3", "0", "-1", "100"],
        "every" => &["1", "5", "10", "2", "3", "0", "-1", "1000000"],
        "from" => &["0", "0.5", "0.1", "1", "0", "-1", "1e9", "nan"],
        // Every value refused: a valid grid runs the whole paper (seconds), not a soak's case.
        "map-grid" => &["2x2", "1x1", "2x3", "201x3", "3x", "0x0", "2x", "x", "3x2"],
        "branches" => &["1", "2", "1", "3", "2", "0", "-1"],
        "ramp" => &["0", "0.5", "1", "0.25", "1e-9", "-1"],
        // The reference solver's cost has no bound on stiff cases (a tiny Rext).
        "engine" => &["core", "core", "core", "core", "core", "reference", "cor"],
        _ => return None,
    })
}

/// The work flags a case in process always gives for the command at `path` (with a trace
/// or not), so that neither a default nor a preset nor a scenario file asks for a long run.
pub fn bounding(path: &[&str], with_trace: bool) -> &'static [&'static str] {
    match path {
        ["run"] => &["duration", "steps-per-cycle"],
        ["replay"] | ["compare"] | ["control"] if with_trace => &["dt", "rtol"],
        ["cycle"] | ["envelope"] | ["sweep"] | ["compare"] => {
            &["window-start", "steps-per-cycle", "rtol", "intervals"]
        }
        ["lambda-max"] => &["warmup", "steps-per-cycle", "tol", "rtol", "engine"],
        ["trace", _] => &["duration", "sample"],
        ["paper"] => &["map-grid"],
        _ => &[],
    }
}
