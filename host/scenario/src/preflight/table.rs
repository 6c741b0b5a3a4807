//! The table of docs/cli.md's "Limits before work": per command, what is estimated and the
//! limit it is held against, with the limits read from this module's constants (deg-host's
//! `limits_table` test keeps the docs' copy equal to it).

use super::{HARD_LIMIT_STEPS, MAX_TRACE_ROWS, PAPER_WORK_LIMIT_STEPS, WORK_LIMIT_STEPS};

/// The limit of a row: none, the shared one (with the one-run bound), the shared one alone,
/// a command's own, or the shared one with the trace's row bound.
#[derive(Clone, Copy)]
enum Limit {
    None,
    SharedAndRun,
    Shared,
    Own(f64),
    SharedAndRows,
}

/// (commands, what is estimated, limit).
const ROWS: &[(&str, &str, Limit)] = &[
    (
        "`run`, `cycle`, `envelope`",
        "the run's core steps; on `--engine reference` also its solver steps × 11",
        Limit::SharedAndRun,
    ),
    (
        "`replay`",
        "the replay's steps (span / --dt); on the reference its solver steps × 11 + the core's cycle detection",
        Limit::SharedAndRun,
    ),
    ("`control`", "the replay's steps (span / --dt)", Limit::SharedAndRun),
    (
        "`compare [TRACE]`",
        "the core's run (two on a trace: detection, then the compared run) + the reference's solver steps × 11",
        Limit::SharedAndRun,
    ),
    (
        "`sweep`",
        "points × the steps of a point (× 11 per solver step on the reference), at the base case, then at every point's own",
        Limit::Shared,
    ),
    (
        "`lambda-max`",
        "evaluations (2 + log2(bracket width / --tol), at most 60) × the warm-up and two periods, in core steps or solver steps × 11",
        Limit::Shared,
    ),
    (
        "`paper`",
        "with `--out`, first the 9 η maps of NF × NR points of (200 f + 1)·N steps; then every registered run (the tables on the reference, the curves and maps on the core): 1.07·10⁹ core steps at the defaults, 1.63·10⁹ with `--out`",
        Limit::Own(PAPER_WORK_LIMIT_STEPS),
    ),
    (
        "`trace waves`, `trace heel`",
        "rows (duration / sample) × 13 or 4, + strides (duration × cadence)",
        Limit::SharedAndRows,
    ),
    (
        "`calibrate mechanical`, `permittivity`",
        "at most 6·(400·(n+1) + n + 1) evaluations × samples × (1 + branches) × 2 (× 1 for the permittivity)",
        Limit::Shared,
    ),
    (
        "`presets`, `sweep merge`",
        "nothing to run (their inputs are bounded)",
        Limit::None,
    ),
];

/// `x` as docs/cli.md writes a limit: 10⁹, 2.5·10⁹.
fn power(x: f64) -> String {
    let exponent = x.log10().floor();
    let mantissa = x / 10f64.powf(exponent);
    let digits: String = format!("{exponent}")
        .chars()
        .map(|c| match c {
            '-' => '⁻',
            d => ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'][d as usize - '0' as usize],
        })
        .collect();
    if (mantissa - 1.0).abs() < 1e-12 {
        format!("10{digits}")
    } else {
        format!("{}·10{digits}", deg_sim::number::significant(mantissa, 3))
    }
}

/// The markdown table of docs/cli.md's "Limits before work", from this module's constants.
pub fn limits_table() -> String {
    let shared = format!("{} (`--force`)", power(WORK_LIMIT_STEPS));
    let mut s = String::from("| command | what is estimated | limit |\n|---|---|---|\n");
    for (commands, estimate, limit) in ROWS {
        let limit = match limit {
            Limit::None => "–".to_string(),
            Limit::SharedAndRun => format!("{shared}, {} a run", power(HARD_LIMIT_STEPS)),
            Limit::Shared => shared.clone(),
            Limit::Own(steps) => format!(
                "{} (`--force`): its own, since its defaults alone exceed {}",
                power(*steps),
                power(WORK_LIMIT_STEPS)
            ),
            Limit::SharedAndRows => {
                format!("{shared}; {} rows or strides", power(MAX_TRACE_ROWS))
            }
        };
        s.push_str(&format!("| {commands} | {estimate} | {limit} |\n"));
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn limits_are_written_as_the_docs_write_them() {
        assert_eq!(power(1e9), "10⁹");
        assert_eq!(power(1e12), "10¹²");
        assert_eq!(power(2.5e9), "2.5·10⁹");
    }
}
