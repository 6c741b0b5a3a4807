//! The η curves on the core: over f at 1 GΩ and over Rext at 1 Hz (Fig. 9), over f for
//! λo = 1.8 and 3 (Fig. 10) and uniaxially (Fig. 11).

use super::super::cases::{diode_name, model_name, PaperCase};
use super::super::{geometric, Options, Registry, RunId, AMPLITUDES, MODELS};
use super::{amplitude_color, core_case, eta_axis, eta_of, stroke, Written};
use deg_plot::figure::{Axis, Line, LineChart, Stroke, COLORS};
use deg_scenario::settings::DiodeLaw;
use deg_sim::error::HostError;
use deg_sim::model::PaperModel;
use std::fmt::Write as _;

/// A curve: label parts and runs along its abscissa.
#[derive(Clone, Debug)]
struct Curve {
    model: PaperModel,
    lambda_o: f64,
    amplitude: f64,
    diode: DiodeLaw,
    runs: Vec<RunId>,
}

/// Handles of the curves and their abscissae.
#[derive(Clone, Debug, Default)]
pub struct CurveIds {
    eta_f: Vec<Curve>,
    eta_r: Vec<Curve>,
    lambda_o: Vec<Curve>,
    uniaxial: Vec<Curve>,
    f: Vec<f64>,
    rext: Vec<f64>,
}

/// What a curve is taken over, and its case's settings.
#[derive(Clone, Copy, Debug)]
struct CurveSpec {
    model: PaperModel,
    lambda_o: f64,
    amplitude: f64,
    uniaxial: bool,
    diode: DiodeLaw,
    over_f: bool,
}

/// Registers the runs of one curve: over f at 1 GΩ, or over Rext at 1 Hz.
fn curve(reg: &mut Registry, opts: &Options, ids: &CurveIds, s: CurveSpec) -> Curve {
    let xs = if s.over_f { &ids.f } else { &ids.rext };
    let runs = xs
        .iter()
        .map(|&x| {
            let at = if s.over_f { (x, 1e9) } else { (1.0, x) };
            reg.run(PaperCase {
                lambda_o: s.lambda_o,
                uniaxial: s.uniaxial,
                ..core_case(opts, s.model, s.amplitude, at, s.diode)
            })
        })
        .collect();
    Curve {
        model: s.model,
        lambda_o: s.lambda_o,
        amplitude: s.amplitude,
        diode: s.diode,
        runs,
    }
}

/// Registers every curve.
pub fn register(reg: &mut Registry, opts: &Options) -> CurveIds {
    let mut ids = CurveIds {
        f: geometric(0.1, 10.0, opts.curve_points.0),
        rext: geometric(1e6, 1e12, opts.curve_points.1),
        ..CurveIds::default()
    };
    let nr = DiodeLaw::NoReverse;
    for model in MODELS {
        let base = CurveSpec {
            model,
            lambda_o: 3.0,
            amplitude: 0.5,
            uniaxial: false,
            diode: nr,
            over_f: true,
        };
        for &amplitude in &AMPLITUDES {
            let c = curve(reg, opts, &ids, CurveSpec { amplitude, ..base });
            ids.eta_f.push(c);
            for diode in [nr, DiodeLaw::Shockley] {
                let s = CurveSpec {
                    amplitude,
                    diode,
                    over_f: false,
                    ..base
                };
                let c = curve(reg, opts, &ids, s);
                ids.eta_r.push(c);
            }
        }
        for &amplitude in &AMPLITUDES[..2] {
            let s = CurveSpec {
                amplitude,
                uniaxial: true,
                ..base
            };
            let c = curve(reg, opts, &ids, s);
            ids.uniaxial.push(c);
        }
    }
    for (lambda_o, amplitude) in [(1.8, 0.1), (1.8, 0.25), (3.0, 0.1), (3.0, 0.25), (3.0, 0.5)] {
        let s = CurveSpec {
            model: PaperModel::Vc,
            lambda_o,
            amplitude,
            uniaxial: false,
            diode: nr,
            over_f: true,
        };
        let c = curve(reg, opts, &ids, s);
        ids.lambda_o.push(c);
    }
    ids
}

/// How a chart's curves are read and styled.
#[derive(Clone, Copy, Debug)]
struct Style {
    over_f: bool,
    uniaxial: bool,
    /// Colour by curve and dash λo < 2 (the λo figure), else colour by Λ and dash by model.
    color_by_lo: bool,
}

/// The lines of one chart; their points go to `csv` under the chart's `name`.
fn lines(
    reg: &Registry,
    ids: &CurveIds,
    (name, curves, style): (&str, &[&Curve], Style),
    csv: &mut String,
) -> Vec<Line> {
    let xs = if style.over_f { &ids.f } else { &ids.rext };
    let loading = if style.uniaxial {
        "uniaxial"
    } else {
        "equibiaxial"
    };
    let mut out = Vec::new();
    for (k, c) in curves.iter().enumerate() {
        let points: Vec<(f64, f64)> = xs
            .iter()
            .zip(&c.runs)
            .map(|(&x, &i)| (if style.over_f { x } else { x * 1e-9 }, eta_of(reg, i)))
            .collect();
        for (&x, &(_, eta)) in xs.iter().zip(&points) {
            let (f, r) = if style.over_f { (x, 1e9) } else { (1.0, x) };
            let _ = writeln!(
                csv,
                "{name},{},{loading},{},{},{},{}",
                model_name(c.model),
                c.lambda_o,
                c.amplitude,
                diode_name(c.diode),
                deg_sim::number::row([f, r, eta / 100.0])
            );
        }
        out.push(Line {
            label: if style.color_by_lo {
                format!("λo = {}, Λ = {}", c.lambda_o, c.amplitude)
            } else {
                format!("{} Λ = {}", model_name(c.model), c.amplitude)
            },
            points,
            color: if style.color_by_lo {
                COLORS[k % COLORS.len()]
            } else {
                amplitude_color(c.amplitude)
            },
            stroke: if style.color_by_lo && c.lambda_o < 2.0 {
                Stroke::Dashed
            } else {
                stroke(c.model)
            },
            markers: false,
        });
    }
    out
}

/// The charts: file name, title, curves and style.
fn charts<'a>(ids: &'a CurveIds, core: &str) -> Vec<(String, String, Vec<&'a Curve>, Style)> {
    let over_f = Style {
        over_f: true,
        uniaxial: false,
        color_by_lo: false,
    };
    let all = |c: &'a [Curve]| c.iter().collect::<Vec<_>>();
    let mut out = vec![(
        "eta-vs-f-1gohm".to_string(),
        format!("η over f at Rext = 1 GΩ: λo = 3, equibiaxial; HYP dashed, VC solid, VE dotted ({core}, no-reverse)"),
        all(&ids.eta_f),
        over_f,
    )];
    for d in [DiodeLaw::NoReverse, DiodeLaw::Shockley] {
        let name = match d {
            DiodeLaw::NoReverse => "eta-vs-rext-1hz",
            DiodeLaw::Shockley => "eta-vs-rext-1hz-shockley",
        };
        out.push((
            name.to_string(),
            format!(
                "η over Rext at f = 1 Hz: λo = 3, equibiaxial; HYP dashed, VC solid, VE dotted ({core}, {})",
                diode_name(d)
            ),
            ids.eta_r.iter().filter(|c| c.diode == d).collect(),
            Style {
                over_f: false,
                ..over_f
            },
        ));
    }
    out.push((
        "eta-vs-f-lambda-o".into(),
        format!("η over f: VC, Rext = 1 GΩ, λo = 1.8 (dashed) and 3 (solid) ({core}, no-reverse)"),
        all(&ids.lambda_o),
        Style {
            color_by_lo: true,
            ..over_f
        },
    ));
    out.push((
        "eta-vs-f-uniaxial".into(),
        format!("η over f, uniaxial: λo = 3, Rext = 1 GΩ; HYP dashed, VC solid, VE dotted ({core}, no-reverse)"),
        all(&ids.uniaxial),
        Style {
            uniaxial: true,
            ..over_f
        },
    ));
    out
}

/// Draws every curve chart, with all their points in data/eta-curves.csv.
pub fn draw(
    reg: &Registry,
    ids: &CurveIds,
    core: &str,
    out: &mut Written,
) -> Result<(), HostError> {
    let mut csv =
        String::from("figure,model,loading,lambda_o,amplitude,diode,frequency_hz,rext_ohm,eta\n");
    let mut drawn = Vec::new();
    for (name, title, curves, style) in charts(ids, core) {
        let lines = lines(reg, ids, (&name, &curves, style), &mut csv);
        drawn.push((name, title, lines, style.over_f));
    }
    out.data("eta-curves.csv", &csv)?;
    for (name, title, lines, over_f) in drawn {
        let x = if over_f {
            Axis::log("f [Hz]", (0.1, 10.0))
        } else {
            Axis::log("Rext [GΩ]", (1e-3, 1e3))
        };
        let chart = LineChart {
            title,
            x,
            y: eta_axis(&lines),
            lines,
            zero_line: true,
            size: (1000, 700),
        };
        out.figure(&name, &chart)?;
    }
    Ok(())
}
