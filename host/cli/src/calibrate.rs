//! `deg calibrate`: the subcommands and their outputs (the fits are
//! [`deg_studies::calibrate`]).

use deg_scenario::preflight::{check_work, Work};
use deg_sim::output::{self, check_not_input};
use deg_sim::HostError;
use deg_studies::calibrate::optimize::max_evaluations;
use deg_studies::calibrate::report;
use deg_studies::calibrate::{data, mechanical, permittivity, plot, synth};
use std::path::{Path, PathBuf};

/// Output format of a fit on stdout.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    /// A human-readable table.
    Table,
    /// One JSON object.
    Json,
}

// The `deg calibrate` subcommands. Not a doc comment: clap would make it the parent's about over
// the variant's in `Command`, whose flags are built deferred.
#[derive(Clone, Debug, PartialEq, clap::Subcommand)]
pub enum CalibrateCommand {
    /// Fit μ and N Maxwell branches (β, Γ̇) to uniaxial tensile tests at constant strain rates
    /// (λ = exp(δ̇ t)); CSV columns strain_rate_per_s, time_s (or stretch), nominal_stress_pa.
    #[command(allow_negative_numbers = true)]
    Mechanical {
        /// The tensile data (CSV with a header row).
        #[arg(long, value_name = "FILE.csv")]
        data: PathBuf,
        /// Number of Maxwell branches (0 = hyperelastic, μ only).
        #[arg(
            long,
            value_name = "N",
            default_value_t = 1,
            allow_negative_numbers = true
        )]
        branches: usize,
        /// Write the fitted material as a scenario TOML fragment ([material]).
        #[arg(long, value_name = "material.toml")]
        out: Option<PathBuf>,
        /// Plot data against fit to PATH.svg and PATH.png.
        #[arg(long, value_name = "PATH")]
        plot: Option<PathBuf>,
        /// Output format on stdout.
        #[arg(long, value_enum, default_value_t = Format::Table)]
        format: Format,
    },
    /// Fit α0..α3 of ε_r(I1) = A/(α0 + α1 atan(α2 + α3 (I1 − 3))), I1 = 2λ² + λ⁻⁴, to the
    /// permittivity at equibiaxial stretches; CSV columns stretch, eps_r.
    #[command(allow_negative_numbers = true)]
    Permittivity {
        /// The permittivity data (CSV with a header row).
        #[arg(long, value_name = "FILE.csv")]
        data: PathBuf,
        /// A, held fixed: (A, α0, α1) are determined only up to a common factor. Default: the
        /// paper's 4.67636, so that α0..α3 compare with its Table 2.
        #[arg(long, value_name = "A", default_value_t = permittivity::PAPER_A, allow_hyphen_values = true)]
        a: f64,
        /// Write the fitted law as a scenario TOML fragment ([permittivity]).
        #[arg(long, value_name = "permittivity.toml")]
        out: Option<PathBuf>,
        /// Plot data against fit to PATH.svg and PATH.png.
        #[arg(long, value_name = "PATH")]
        plot: Option<PathBuf>,
        /// Output format on stdout.
        #[arg(long, value_enum, default_value_t = Format::Table)]
        format: Format,
    },
    /// Regenerate the synthetic data sets (tensile.csv, permittivity.csv) into DIR.
    #[command(hide = true, allow_negative_numbers = true)]
    Synth {
        /// Target directory.
        #[arg(long, value_name = "DIR", default_value = "data/synthetic")]
        out_dir: PathBuf,
    },
}

/// A fit that fails on the data names the data file.
fn of_data(e: HostError, data: &std::path::Path) -> HostError {
    match e {
        HostError::Fit(fit) => HostError::input(data, None, fit.to_string()),
        other => other,
    }
}

/// Runs a `deg calibrate` subcommand: reads and checks the data, fits, then writes every
/// output file (or none, on any error) and prints the fit on stdout.
pub fn run(cmd: &CalibrateCommand) -> Result<(), HostError> {
    let text = render(cmd)?;
    print!("{text}");
    Ok(())
}

/// Does what [`run`] does, returning the stdout text instead of printing it.
pub fn render(cmd: &CalibrateCommand) -> Result<String, HostError> {
    match cmd {
        CalibrateCommand::Mechanical {
            data,
            branches,
            out,
            plot,
            format,
        } => render_mechanical(data, *branches, (out.as_deref(), plot.as_deref()), *format),
        CalibrateCommand::Permittivity {
            data,
            a,
            out,
            plot,
            format,
        } => render_permittivity(data, *a, (out.as_deref(), plot.as_deref()), *format),
        CalibrateCommand::Synth { out_dir } => {
            let t = out_dir.join("tensile.csv");
            let p = out_dir.join("permittivity.csv");
            write_text(
                &t,
                synth::tensile_csv(&synth::tensile_samples(1.0)).as_bytes(),
            )?;
            write_text(
                &p,
                synth::permittivity_csv(&synth::permittivity_samples(1.0)).as_bytes(),
            )?;
            Ok(format!("wrote {} and {}\n", t.display(), p.display()))
        }
    }
}

/// The output files of a fit: the scenario TOML fragment and the plots' base path.
type Outputs<'a> = (Option<&'a Path>, Option<&'a Path>);

/// `deg calibrate mechanical`.
fn render_mechanical(
    data: &Path,
    branches: usize,
    (out, plot): Outputs<'_>,
    format: Format,
) -> Result<String, HostError> {
    if branches > mechanical::MAX_BRANCHES {
        return Err(HostError::Usage(format!(
            "--branches {branches}: at most {} branches",
            mechanical::MAX_BRANCHES
        )));
    }
    check_not_input(out, &[data])?;
    let d = data::read_tensile(data)?;
    // Each evaluation integrates every sample's branches: about 2 core steps per sample and
    // model term (the synthetic 120 samples at 1 and 3 branches, 551 and 5212 evaluations).
    let terms = d.points() as f64 * (1.0 + branches as f64);
    check_fit(
        max_evaluations(1 + 2 * branches),
        2.0 * terms,
        "the mechanical fit",
        "use fewer samples or --branches",
    )?;
    let fit = mechanical::fit(&d, branches).map_err(|e| of_data(e, data))?;
    if let Some(p) = out {
        write_text(p, report::mechanical_toml(&fit, &d).as_bytes())?;
    }
    if let Some(p) = plot {
        plot::write_plots(p, &plot::mechanical_figure(&fit, &d))?;
    }
    Ok(match format {
        Format::Table => report::mechanical_table(&fit, &d),
        Format::Json => report::mechanical_json(&fit) + "\n",
    })
}

/// `deg calibrate permittivity`.
fn render_permittivity(
    data: &Path,
    a: f64,
    (out, plot): Outputs<'_>,
    format: Format,
) -> Result<String, HostError> {
    if !(a.is_finite() && a > 0.0) {
        return Err(HostError::Usage(format!(
            "--a {a}: must be a finite number > 0"
        )));
    }
    check_not_input(out, &[data])?;
    let d = data::read_permittivity(data)?;
    check_fit(
        max_evaluations(4),
        d.stretch.len() as f64,
        "the permittivity fit",
        "use fewer samples",
    )?;
    let fit = permittivity::fit(&d, a).map_err(|e| of_data(e, data))?;
    if let Some(p) = out {
        write_text(p, report::permittivity_toml(&fit, &d).as_bytes())?;
    }
    if let Some(p) = plot {
        plot::write_plots(p, &plot::permittivity_figure(&fit, &d))?;
    }
    Ok(match format {
        Format::Table => report::permittivity_table(&fit, &d),
        Format::Json => report::permittivity_json(&fit) + "\n",
    })
}

/// A fit's work before it starts: at most `evaluations` evaluations of `steps` core steps
/// each ([`max_evaluations`]).
fn check_fit(evaluations: f64, steps: f64, what: &str, change: &str) -> Result<(), HostError> {
    check_work(&Work::runs(
        steps,
        evaluations,
        format!("{what}'s up to {evaluations} evaluations of the model at every sample"),
        change,
    ))
}

/// Writes `text` to `path` (committed with the command's other outputs).
fn write_text(path: &std::path::Path, text: &[u8]) -> Result<(), HostError> {
    output::write_file(path, |w| w.write_all(text))
}
