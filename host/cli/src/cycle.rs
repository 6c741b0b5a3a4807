//! `deg cycle`: the energies of the window [--window-start, --window-start + 1/f].

use super::args::ScenarioArgs;
use super::failure_report::{envelope_lines, warn_crossed, window_envelope, CycleJson};
use super::{emit, json_text, print_warnings, Format};
use clap::Args;
use deg_scenario::case::Case;
use deg_scenario::scenario::Scenario;
use deg_scenario::settings::{Engine, Published};
use deg_sim::error::HostError;
use deg_sim::number::{derived, number};
use deg_sim::progress::Progress;
use deg_sim::record::Sample;
use deg_sim::report::{format_metric, metrics_csv, CycleMetrics, KEYS, LABELS};
use std::fmt::Write as _;
use std::path::PathBuf;

const AFTER: &str = "Energies are per reference volume V0 = L0²H0, in kJ/m³ (the paper's unit); \
η = ΔE/(E_in + W_mech) is a fraction in JSON and CSV, in % in the table. `--format json` prints \
one object with the keys e_in, e_out, delta_e, e_c, d_diode, d_rs, d_ri, d_viscous, w_mech, eta \
and \"envelope\": the worst margin of each failure mode over the window (max_field_v_per_m in \
V/m, max_field_ratio = E/E_B, min_tension_pa in Pa, min_stability_margin, max_stretch_ratio = \
λ/λ_R; docs/model.md §13). A window that crosses a limit still reports, with a warning.

Examples:
  deg cycle                                   VC, 1 Hz, window [200, 201] s
  deg cycle --preset cycle-ve-0.1hz           a row of the paper's table, with its numbers
  deg cycle --model hyp --rext 1G --format json
  deg cycle --window-start 1000 --duration 1001   a viscously stabilised cycle";

// Arguments of `deg cycle`. Not a doc comment: clap would make it the help's about over the
// variant's in `Command`, whose flags are built deferred.
#[derive(Args, Debug)]
#[command(after_help = AFTER)]
pub struct CycleArgs {
    /// The scenario.
    #[command(flatten)]
    pub scenario: ScenarioArgs,
    /// Report format.
    #[arg(long, value_enum, default_value = "table", help_heading = "Output")]
    pub format: Format,
    /// Write the report to this file (atomically) instead of stdout.
    #[arg(long, value_name = "PATH", help_heading = "Output")]
    pub out: Option<PathBuf>,
}

/// Extremes over the window's samples.
struct Extremes {
    min_s1: f64,
    min_s2: f64,
    max_field: f64,
}

fn extremes(samples: &[Sample], thickness_m: f64, loading: deg_core::Loading) -> Extremes {
    let mut e = Extremes {
        min_s1: f64::INFINITY,
        min_s2: f64::INFINITY,
        max_field: 0.0,
    };
    for s in samples {
        e.min_s1 = e.min_s1.min(s.stress_1_pa);
        e.min_s2 = e.min_s2.min(s.stress_2_pa);
        let inv_l3 = match loading {
            deg_core::Loading::Equibiaxial => s.stretch * s.stretch,
            deg_core::Loading::Uniaxial => s.stretch.sqrt(),
        };
        e.max_field = e.max_field.max((s.phi_c_v / thickness_m * inv_l3).abs());
    }
    e
}

fn published_value(p: &Published, index: usize) -> Option<f64> {
    match KEYS[index] {
        "e_in" => p.e_in,
        "e_out" => p.e_out,
        "delta_e" => p.delta_e,
        "w_mech" => p.w_mech,
        "eta" => p.eta,
        _ => None,
    }
}

/// Runs `deg cycle`.
pub fn execute(a: &CycleArgs) -> Result<(), HostError> {
    let case = Case::cosine(&a.scenario.settings()?)?;
    let window = case.window()?;
    let steps = case.steps()?;
    super::run::check_outputs(a.out.as_deref(), None)?;
    deg_sim::output::check_not_input(a.out.as_deref(), &a.scenario.inputs())?;
    let sc = &case.scenario;
    let outcome = case.run_window(&Progress::stderr())?;
    print_warnings(&case, &outcome);
    let metrics = CycleMetrics::from_energies(&outcome.windows[0], sc.spec.volume_m3());
    let envelope = window_envelope(&outcome.samples[0])
        .ok_or_else(|| HostError::from(deg_sim::error::InternalError::EmptyWindow))?;
    let (t0, t1) = window.times(case.dt_s());
    warn_crossed(
        &envelope,
        &format!("the window [{}, {}] s", derived(t0), derived(t1)),
    );
    let report = CycleJson {
        metrics: &metrics,
        envelope,
    };
    deg_sim::finite::check_report(&report, "deg cycle's window", Some(&sc.spec))?;
    let text = match a.format {
        Format::Json => json_text(&report)?,
        Format::Csv => metrics_csv(&metrics),
        Format::Table => {
            let ext = extremes(
                &outcome.samples[0],
                sc.spec.geometry.thickness_m,
                sc.spec.loading,
            );
            let mut t = table(&case, (t0, t1), steps, &metrics, &ext);
            envelope_lines(&mut t, &envelope);
            t
        }
    };
    emit(a.out.as_deref(), &text)
}

fn table(
    case: &Case,
    (t0, t1): (f64, f64),
    steps: u64,
    m: &CycleMetrics,
    ext: &Extremes,
) -> String {
    let sc = &case.scenario;
    let mut s = String::new();
    if let Some(d) = &sc.description {
        let _ = writeln!(s, "{d}");
    }
    let _ = writeln!(s, "model   {}", sc.model_summary());
    let _ = writeln!(s, "drive   {}", case.drive_label());
    let _ = writeln!(s, "engine  {}", engine_line(sc, steps));
    let _ = writeln!(s, "window  [{}, {}] s", derived(t0), derived(t1));
    let _ = writeln!(s);
    let published = sc.published.as_ref();
    metric_rows(&mut s, m, published);
    let _ = writeln!(s);
    let _ = writeln!(
        s,
        "circuit balance ΔE − (E_C − D_D − D_Rs − D_Ri) = {:.3e} kJ/m³",
        m.circuit_imbalance()
    );
    let _ = writeln!(
        s,
        "min S1 = {:.4} kPa, min S2 = {:.4} kPa over the window{}",
        ext.min_s1 * 1e-3,
        ext.min_s2 * 1e-3,
        if ext.min_s1.min(ext.min_s2) < 0.0 {
            " (negative: wrinkling)"
        } else {
            ""
        }
    );
    let _ = writeln!(s, "max |true field| = {:.4} MV/m", ext.max_field * 1e-6);
    if let Some(l) = published.and_then(|p| p.lambda_max) {
        let _ = writeln!(
            s,
            "paper: Λmax = {l} (the largest Λ with S1 >= 0 over a stabilised cycle); this run: Λ = {}",
            sc.drive.amplitude
        );
    }
    if let Some(src) = published.and_then(|p| p.source.as_ref()) {
        let _ = writeln!(s, "paper values: {src}, Bortot et al. 2016");
    }
    s
}

/// The engine, its step or tolerance, and the run's length.
fn engine_line(sc: &Scenario, steps: u64) -> String {
    match sc.engine {
        Engine::Core => format!(
            "core {:?}, dt = {} s{}, {steps} steps",
            sc.precision,
            number(sc.dt_s),
            sc.steps_per_cycle
                .map_or(String::new(), |n| format!(" ({n} per cycle)"))
        )
        .replace("F64", "f64")
        .replace("F32", "f32"),
        Engine::Reference => format!(
            "reference, rtol = {:e}, sampled every {} s",
            sc.rtol,
            number(sc.dt_s)
        ),
    }
}

/// The metrics with their units, beside the paper's values if the scenario gives them.
fn metric_rows(s: &mut String, m: &CycleMetrics, published: Option<&Published>) {
    let has_paper = published.is_some_and(|p| (0..10).any(|i| published_value(p, i).is_some()));
    let _ = write!(
        s,
        "{:<8} {:<28} {:>10}  {:<6}",
        "quantity", "", "value", "unit"
    );
    if has_paper {
        let _ = write!(s, " {:>9}", "paper");
    }
    s.push('\n');
    for (i, ((symbol, meaning, unit), v)) in LABELS.iter().zip(m.values()).enumerate() {
        let _ = write!(
            s,
            "{symbol:<8} {meaning:<28} {:>10}  {unit:<6}",
            format_metric(i, v)
        );
        if let Some(p) = published.and_then(|p| published_value(p, i)) {
            let _ = write!(
                s,
                " {:>9}",
                if i == 9 {
                    format!("{:.2}", p * 100.0)
                } else {
                    format!("{p}")
                }
            );
        }
        s.push('\n');
    }
}
