//! `deg envelope`: the operating envelope of the scenario's material and geometry, its maximal
//! energy per cycle, and the scenario's cycle in it (docs/model.md §13).

use super::args::ScenarioArgs;
use super::failure_report::{warn_crossed, window_envelope};
use super::{emit, json_text, note, print_warnings, ReportFormat};
use clap::Args;
use deg_plot::figure;
use deg_scenario::case::Case;
use deg_sim::error::{HostError, OutputError};
use deg_sim::failure::CycleEnvelope;
use deg_sim::number::{derived, number};
use deg_sim::progress::Progress;
use deg_sim::report::CycleMetrics;
use deg_studies::envelope::{mode_name, CyclePath, EnvelopeRegion};
use serde::Serialize;
use std::fmt::Write as _;
use std::path::PathBuf;

const AFTER: &str = "The envelope is the region of states (λ, Φ) a quasi-static cycle of the \
membrane may visit: below the voltage at which tension is lost, pull-in starts (voltage \
controlled) or the true field reaches the breakdown strength, and at stretches up to the rupture \
stretch (Koh, Zhao, Suo, APL 94 (2009) 262902). Its area in the charge–voltage plane, ∮ Ẽ dD̃ \
per reference volume, is the most energy one cycle can convert (kJ/m³). It uses the material's \
equilibrium modulus μ (the Maxwell branches relaxed), the permittivity, the reference thickness, \
the loading and the failure limits. The scenario's cycle is the window [--window-start, + 1/f] \
as `deg cycle` runs it; its converted energy is −∮ Ẽ dD̃ over the window's states.

`--format json` prints {max_energy_kj_per_m3, rupture_stretch, intervals, modes: [{mode, \
stretch_from, stretch_to}], cycle: {window_start_s, window_end_s, converted_kj_per_m3, e_c_kj_per_m3, \
delta_e_kj_per_m3, fraction, envelope: {…}}, boundary: [{stretch, voltage_v, \
nominal_field_v_per_m, nominal_charge_c_per_m2, mode}]} (boundary: 65 of the points).

Examples:
  deg envelope                                the paper's VC case at 1 Hz
  deg envelope --preset cycle-hyp-1hz --plot figures/
  deg envelope --model hyp --format json --intervals 16384";

// Arguments of `deg envelope`. Not a doc comment: clap would make it the help's about over the
// variant's in `Command`, whose flags are built deferred.
#[derive(Args, Debug)]
#[command(after_help = AFTER)]
pub struct EnvelopeArgs {
    /// The scenario (its material, geometry, limits and the cycle drawn in the envelope).
    #[command(flatten)]
    pub scenario: ScenarioArgs,
    /// Boundary intervals of the envelope's area (16 … 1048576; error O(1/N²)).
    #[arg(
        long,
        value_name = "N",
        default_value_t = 4096,
        help_heading = "Output"
    )]
    pub intervals: u32,
    /// Report format.
    #[arg(long, value_enum, default_value = "table", help_heading = "Output")]
    pub format: ReportFormat,
    /// Write the report to this file (atomically) instead of stdout.
    #[arg(long, value_name = "PATH", help_heading = "Output")]
    pub out: Option<PathBuf>,
    /// Draw the envelope with the cycle as DIR/envelope.svg and DIR/envelope.png.
    #[arg(long, value_name = "DIR", help_heading = "Output")]
    pub plot: Option<PathBuf>,
}

#[derive(Serialize)]
struct ModeJson {
    mode: &'static str,
    stretch_from: f64,
    stretch_to: f64,
}

#[derive(Serialize)]
struct CycleJson {
    window_start_s: f64,
    window_end_s: f64,
    converted_kj_per_m3: f64,
    e_c_kj_per_m3: f64,
    delta_e_kj_per_m3: f64,
    fraction: f64,
    envelope: CycleEnvelope,
}

#[derive(Serialize)]
struct PointJson {
    stretch: f64,
    voltage_v: f64,
    nominal_field_v_per_m: f64,
    nominal_charge_c_per_m2: f64,
    mode: &'static str,
}

#[derive(Serialize)]
struct Report {
    max_energy_kj_per_m3: f64,
    rupture_stretch: f64,
    intervals: u32,
    modes: Vec<ModeJson>,
    cycle: CycleJson,
    boundary: Vec<PointJson>,
}

/// Runs `deg envelope`.
pub fn execute(a: &EnvelopeArgs) -> Result<(), HostError> {
    let case = Case::cosine(&a.scenario.settings()?)?;
    let window = case.window()?;
    super::run::check_outputs(a.out.as_deref(), None)?;
    if let Some(dir) = a.plot.as_deref().filter(|d| d.exists() && !d.is_dir()) {
        return Err(HostError::Usage(format!(
            "--plot {}: not a directory (the figures are DIR/envelope.svg and .png)",
            dir.display()
        )));
    }
    deg_sim::output::check_not_input(a.out.as_deref(), &a.scenario.inputs())?;
    let sc = &case.scenario;
    let region = EnvelopeRegion::new(&sc.spec, a.intervals)?;
    let outcome = case.run_window(&Progress::stderr())?;
    print_warnings(&case, &outcome);
    let (t0, t1) = window.times(case.dt_s());
    let margins = window_envelope(&outcome.samples[0])
        .ok_or_else(|| HostError::from(deg_sim::error::InternalError::EmptyWindow))?;
    warn_crossed(
        &margins,
        &format!("the window [{}, {}] s", derived(t0), derived(t1)),
    );
    let path = CyclePath::new(&sc.spec, &outcome.samples[0]);
    let metrics = CycleMetrics::from_energies(&outcome.windows[0], sc.spec.volume_m3());
    let report = report(&region, &path, &metrics, margins, (t0, t1));
    deg_sim::finite::check_report(&report, "deg envelope's report", Some(&sc.spec))?;
    let text = match a.format {
        ReportFormat::Json => json_text(&report)?,
        _ => table(&report, &sc.model_summary()),
    };
    emit(a.out.as_deref(), &text)?;
    if let Some(dir) = &a.plot {
        std::fs::create_dir_all(dir).map_err(|source| OutputError::PlotDirectory {
            path: dir.clone(),
            source,
        })?;
        let label = format!("cycle [{}, {}] s", derived(t0), derived(t1));
        let title = format!("operating envelope, {}", sc.model_summary());
        let panels = deg_studies::envelope::figure(&title, &region, Some((&path, &label)));
        for f in figure::write(dir, "envelope", &panels)? {
            note(&format!("wrote {}", f.display()));
        }
    }
    Ok(())
}

fn report(
    region: &EnvelopeRegion,
    path: &CyclePath,
    metrics: &CycleMetrics,
    margins: CycleEnvelope,
    (t0, t1): (f64, f64),
) -> Report {
    let stride = (region.boundary.len() / 64).max(1);
    let boundary = region
        .boundary
        .iter()
        .enumerate()
        .filter(|(i, _)| i % stride == 0 || *i + 1 == region.boundary.len())
        .map(|(_, p)| PointJson {
            stretch: p.stretch,
            voltage_v: p.voltage_v,
            nominal_field_v_per_m: p.nominal_field_v_per_m,
            nominal_charge_c_per_m2: p.nominal_charge_c_per_m2,
            mode: mode_name(p.mode),
        })
        .collect();
    Report {
        max_energy_kj_per_m3: region.max_energy_j_per_m3 * 1e-3,
        rupture_stretch: region.rupture_stretch,
        intervals: region.intervals,
        modes: region
            .modes
            .iter()
            .map(|m| ModeJson {
                mode: mode_name(m.mode),
                stretch_from: m.stretch_from,
                stretch_to: m.stretch_to,
            })
            .collect(),
        cycle: CycleJson {
            window_start_s: t0,
            window_end_s: t1,
            converted_kj_per_m3: path.converted_j_per_m3 * 1e-3,
            e_c_kj_per_m3: metrics.e_c,
            delta_e_kj_per_m3: metrics.delta_e,
            fraction: path.fraction_of(region.max_energy_j_per_m3),
            envelope: margins,
        },
        boundary,
    }
}

fn table(r: &Report, model: &str) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "model   {model}");
    let _ = writeln!(
        s,
        "operating envelope (quasi-static, λ from 1 to λ_R = {}):",
        number(r.rupture_stretch)
    );
    for m in &r.modes {
        let _ = writeln!(
            s,
            "  {:<13} λ in [{:.4}, {:.4}]",
            m.mode, m.stretch_from, m.stretch_to
        );
    }
    let _ = writeln!(
        s,
        "maximal energy per cycle   {:>10.4} kJ/m³  ({} boundary intervals)",
        r.max_energy_kj_per_m3, r.intervals
    );
    let c = &r.cycle;
    let _ = writeln!(
        s,
        "cycle [{}, {}] s:",
        derived(c.window_start_s),
        derived(c.window_end_s)
    );
    let _ = writeln!(
        s,
        "  converted −∮ Ẽ dD̃      {:>10.4} kJ/m³",
        c.converted_kj_per_m3
    );
    let _ = writeln!(
        s,
        "  E_C (membrane → circuit) {:>10.4} kJ/m³",
        c.e_c_kj_per_m3
    );
    let _ = writeln!(
        s,
        "  ΔE (net harvested)      {:>10.4} kJ/m³",
        c.delta_e_kj_per_m3
    );
    let _ = writeln!(
        s,
        "  fraction of the envelope {:>10.4} %",
        c.fraction * 100.0
    );
    let mut lines = String::new();
    super::failure_report::envelope_lines(&mut lines, &c.envelope);
    s.push_str(&lines);
    s
}
