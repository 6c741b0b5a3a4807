//! The `deg` command line: `run`, `cycle`, `replay`, `compare`, `presets`, `calibrate`.
//!
//! Exit status: 0 success; 2 usage errors (bad flags or values, clap's own errors included);
//! 1 failures at run time (bad file content, solver failure, `compare --max-rel-err` exceeded,
//! an output that cannot be written); 130 after SIGINT and 143 after SIGTERM (no output
//! written, temporary files removed).

// The flags' doc comments are clap's help text, which writes units as "[Pa]", "[s]": plain
// text for the terminal, not intra-doc links.
#![allow(rustdoc::broken_intra_doc_links)]

pub mod args;
pub mod calibrate;
pub mod choice;
pub mod compare;
pub mod control;
pub mod cycle;
pub mod envelope;
pub mod failure_report;
pub mod lambda_max;
pub mod paper;
pub mod presets;
pub mod replay;
pub mod replay_edges;
pub mod run;
pub mod sweep;
pub mod trace;

use clap::{CommandFactory, FromArgMatches, Parser, Subcommand, ValueEnum};
use deg_scenario::case::Case;
use deg_sim::error::{HostError, OutputError};
use deg_sim::output;
use deg_sim::simulation::Outcome;
use std::path::Path;
use std::sync::atomic::{AtomicBool, Ordering};

const ABOUT: &str = "A soft dielectric elastomer generator in its harvesting circuit \
(Bortot, Denzer, Menzel & Gei, IJSS 2016): simulate, replay traces, compare the fixed-step \
core with the reference solver.";

const LONG_ABOUT: &str = "A soft dielectric elastomer generator in its harvesting circuit \
(Bortot, Denzer, Menzel & Gei, IJSS 2016): simulate, replay traces, compare the fixed-step \
core with the reference solver.

Units are SI on input and in time series (s, Hz, V, A, C, F, Ω, Pa, m); energies are reported \
per reference volume V0 in kJ/m³, as in the paper, and η as a fraction (JSON, CSV) or in % \
(tables). Numbers on the command line accept SI prefixes: 100M, 0.1G, 70k, 25m, 0.1u.

Defaults are the paper's case: model VC, λ = 3 − 0.5 cos(2π·1 Hz·t), battery 1 kV reached by a \
ramp over T/2, Rext = 0.1 GΩ, equibiaxial, 1000 core steps per cycle, energy window \
[200, 201] s, Shockley diode (the physical law; --diode no-reverse reproduces the paper's \
tables, see docs/model.md §4).

Settings are layered: built-in defaults ← --preset ← --scenario FILE ← flags.";

const EXAMPLES: &str = "Examples:
  deg cycle                                  the paper's VC case, 1 Hz, window [200, 201] s
  deg cycle --preset cycle-vc-1hz            Table 3, VC row
  deg cycle --model ve --frequency 0.1 --format json
  deg run --duration 5 --every 10 --out run.csv --plot plots/
  deg replay data/sample-trace.csv --out replay.csv
  deg compare --window-start 10 --max-rel-err 1e-3
  deg presets

Exit status: 0 success, 2 usage error, 1 failure at run time, 130/143 after SIGINT/SIGTERM.
Documentation: docs/cli.md";

/// The `deg` command.
#[derive(Debug, Parser)]
#[command(
    name = "deg",
    version,
    about = ABOUT,
    long_about = LONG_ABOUT,
    after_help = EXAMPLES,
    allow_negative_numbers = true
)]
pub struct Cli {
    /// Do not print warnings (status bits such as FIELD_HIGH, ignored trace columns) or the
    /// names of the plot files written.
    #[arg(short, long, global = true)]
    pub quiet: bool,
    /// Run a request past the work limit (10^9 core steps) or below the resolution floor (20
    /// steps per cycle), which are otherwise refused before any work (docs/cli.md, "Limits
    /// before work"). Input size limits stay.
    #[arg(long, global = true)]
    pub force: bool,
    /// The subcommand.
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands. Each one's flags are added only when it is built (`defer`): parsing builds
/// the one the command line names, so a process does not build the flags of the other eleven
/// (each flattens the scenario's registry flags). A negative number is a value on every command
/// (a flag's range, not the parser, refuses `--margin -0.5`): the setting is on each variant,
/// here and in the nested subcommands, since a deferred command's own subcommands do not exist
/// before it is built.
// Parsed once per process: the variants' sizes (a sweep's axes beside a bare command) cost
// nothing worth an indirection.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Subcommand)]
#[command(defer = true)]
pub enum Command {
    /// Simulate and write the time series as CSV (t, λ, φo, φC, v_N, Q, C, currents, S1, S2,
    /// λv, flags); optionally plot it.
    #[command(allow_negative_numbers = true)]
    Run(run::RunArgs),
    /// The energies of one cycle, the window [--window-start, + 1/f], in kJ/m³ and η.
    #[command(allow_negative_numbers = true)]
    Cycle(cycle::CycleArgs),
    /// Replay a recorded stretch trace (CSV): time series and the detected cycles.
    #[command(allow_negative_numbers = true)]
    Replay(replay::ReplayArgs),
    /// Run the core and the reference on the same case and report their differences.
    #[command(allow_negative_numbers = true)]
    Compare(compare::CompareArgs),
    /// List the built-in scenarios (the paper's cases) for --preset.
    #[command(allow_negative_numbers = true)]
    Presets,
    /// Reproduce the paper: every published number beside deg's, and the figures.
    #[command(allow_negative_numbers = true)]
    Paper(paper::PaperArgs),
    /// One cycle's metrics over a grid of one or two parameters, in parallel; CSV and heat map.
    #[command(allow_negative_numbers = true)]
    Sweep(sweep::SweepArgs),
    /// The largest amplitude Λ with S1 >= 0 over a stabilised cycle (Table 4).
    #[command(allow_negative_numbers = true)]
    LambdaMax(lambda_max::LambdaMaxArgs),
    /// The operating envelope bounded by the failure modes, its maximal energy per cycle and
    /// the fraction of it the scenario's cycle converts.
    #[command(allow_negative_numbers = true)]
    Envelope(envelope::EnvelopeArgs),
    /// Replay a trace with the priming voltage chosen in the loop; judge it by the failure rule.
    #[command(allow_negative_numbers = true)]
    Control(control::ControlArgs),
    /// Write a generated stretch trace (waves, heel strikes).
    #[command(allow_negative_numbers = true)]
    Trace {
        /// Which trace.
        #[command(subcommand)]
        command: trace::TraceCommand,
    },
    /// Fit material parameters to test data.
    #[command(allow_negative_numbers = true)]
    Calibrate {
        /// What to fit.
        #[command(subcommand)]
        command: calibrate::CalibrateCommand,
    },
}

/// How a report is printed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Format {
    /// Aligned text with units.
    Table,
    /// Comma-separated values with a header row.
    Csv,
    /// JSON.
    Json,
}

/// How a report without rows is printed (`deg lambda-max`, `deg envelope`): no CSV, so that
/// --help lists only the formats the command writes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum ReportFormat {
    /// Aligned text with units.
    Table,
    /// JSON.
    Json,
}

/// `deg`'s command-line grammar, the same tree for the binary and for in-process callers. Its
/// subcommands' flags are deferred ([`Command`]): parsing builds what it needs, and a caller
/// that inspects the tree calls [`clap::Command::build`] first.
pub fn command() -> clap::Command {
    Cli::command()
}

/// Parses the command line, runs it and returns the exit status (clap exits by itself,
/// with status 2, on a usage error it detects, and 0 for --help and --version). The command's
/// outputs are one transaction: they all appear when it succeeds, none when it fails or is
/// interrupted (SIGINT exits with 130, SIGTERM with 143).
pub fn main() -> i32 {
    let cli = Cli::from_arg_matches(&command().get_matches()).unwrap_or_else(|e| e.exit());
    if let Err(e) = output::remove_temporaries_on_signal() {
        note(&format!(
            "warning: SIGINT/SIGTERM would leave temporary files: {e}"
        ));
    }
    match run(&cli) {
        Ok(()) => 0,
        Err(e) => {
            eprintln!("deg: {e}");
            if e.exit_code() == 2 {
                eprintln!("For more information, try '--help'.");
            }
            e.exit_code()
        }
    }
}

/// Runs a parsed command line as `main` does, less the parsing, the process-wide set-up and
/// the printing of the error: the quiet and force flags, then the subcommand as one output
/// transaction. The CLI soak (`host/cli/tests/soak/`) calls it in process.
pub fn run(cli: &Cli) -> Result<(), HostError> {
    QUIET.store(cli.quiet, Ordering::Relaxed);
    deg_scenario::preflight::set_force(cli.force);
    output::transaction(|| execute(&cli.command))
}

/// Runs one subcommand.
pub fn execute(command: &Command) -> Result<(), HostError> {
    match command {
        Command::Run(a) => run::execute(a),
        Command::Cycle(a) => cycle::execute(a),
        Command::Replay(a) => replay::execute(a),
        Command::Compare(a) => compare::execute(a),
        Command::Presets => presets::execute(),
        Command::Paper(a) => paper::execute(a),
        Command::Sweep(a) => sweep::execute(a),
        Command::LambdaMax(a) => lambda_max::execute(a),
        Command::Envelope(a) => envelope::execute(a),
        Command::Calibrate { command } => calibrate::run(command),
        Command::Control(a) => control::execute(a),
        Command::Trace { command } => trace::execute(command),
    }
}

static QUIET: AtomicBool = AtomicBool::new(false);

/// Prints a note to stderr unless --quiet.
pub fn note(text: &str) {
    if !QUIET.load(Ordering::Relaxed) {
        eprintln!("deg: {text}");
    }
}

/// Prints the case's warnings to stderr (unless --quiet).
pub fn print_warnings(case: &Case, outcome: &Outcome) {
    for w in case.warnings(outcome) {
        note(&format!("warning: {w}"));
    }
}

/// Writes a report to `out` (`-` or `None`: stdout), without trailing blanks on its lines.
pub fn emit(out: Option<&Path>, text: &str) -> Result<(), HostError> {
    let mut clean = String::with_capacity(text.len());
    for line in text.lines() {
        clean.push_str(line.trim_end());
        clean.push('\n');
    }
    output::write_output(out, |w| w.write_all(clean.as_bytes()))
}

/// Formats a JSON value with a trailing newline; a value holding a NaN or ±∞ is refused
/// ([`deg_sim::finite`]: serde_json would write it as `null`).
pub fn json_text<T: serde::Serialize>(value: &T) -> Result<String, HostError> {
    deg_sim::finite::check_report(value, "the JSON report", None)?;
    serde_json::to_string_pretty(value)
        .map(|s| s + "\n")
        .map_err(|e| OutputError::Json(e).into())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_command_line_is_consistent() {
        command().debug_assert();
    }
}
