//! Figures of a run, each as SVG and PNG: the time series (λ, φC and v_N, Q, S1), the
//! λ–S1 loop and the Q–(φC + φRs) loop (the paper's charge–voltage plane, φRs = Rs·i_Rs).
//! Several series (core and reference) are overlaid with a legend. Axes carry units.
//!
//! Text is rendered by plotters' `ttf` feature (font-kit → fontconfig → DejaVu Sans on Debian);
//! files are written through [`crate::files`], with the run's other outputs.

use crate::figure::{self, Line, LineChart, Paint, Stroke, COLORS};
use crate::files;
pub use crate::naming::{check_target, target_paths};
use deg_sim::error::{DrawError, HostError};
use deg_sim::record::Sample;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::{Path, PathBuf};

/// One line of a figure.
#[derive(Clone, Copy)]
pub struct Series<'a> {
    /// Legend label ("core", "reference").
    pub label: &'a str,
    /// The samples (time-ordered).
    pub samples: &'a [Sample],
}

/// What to draw.
pub struct Figures<'a> {
    /// Title line (the scenario).
    pub title: String,
    /// The time series, one per engine.
    pub timeseries: Vec<Series<'a>>,
    /// The cycle drawn as loops, one per engine.
    pub cycle: Vec<Series<'a>>,
    /// What the loop cycle is, e.g. "cycle [200, 201] s".
    pub cycle_label: String,
    /// Rs, Ω (for φRs = Rs·i_Rs).
    pub rs_ohm: f64,
}

type DrawResult = Result<(), DrawError>;

/// Draws every figure under `arg` (written with the run's other outputs); returns the files.
pub fn draw(arg: &Path, figures: &Figures<'_>) -> Result<Vec<PathBuf>, HostError> {
    let mut written = Vec::new();
    let jobs = [
        ("timeseries", (1000, 1100), Figure::TimeSeries),
        ("stress-loop", (800, 650), Figure::StressLoop),
        ("charge-loop", (800, 650), Figure::ChargeLoop),
    ];
    for (name, size, which) in jobs {
        let (svg, png) = target_paths(arg, name)?;
        let job = Job {
            which,
            size,
            figures,
        };
        files::write_svg_png(&svg, &png, &job)?;
        written.extend([svg, png]);
    }
    Ok(written)
}

/// One figure of a run, as something to paint.
struct Job<'a> {
    which: Figure,
    size: (u32, u32),
    figures: &'a Figures<'a>,
}

impl Paint for Job<'_> {
    fn paint<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult {
        paint(self.which, root, self.figures)
    }
    fn size(&self) -> (u32, u32) {
        self.size
    }
}

#[derive(Clone, Copy)]
enum Figure {
    TimeSeries,
    StressLoop,
    ChargeLoop,
}

fn paint<DB: DrawingBackend>(
    which: Figure,
    root: &DrawingArea<DB, Shift>,
    f: &Figures<'_>,
) -> DrawResult {
    match which {
        Figure::TimeSeries => timeseries(root, f),
        Figure::StressLoop => stress_loop(root, f),
        Figure::ChargeLoop => charge_loop(root, f),
    }
}

/// A line chart of y(x) for each series, with a legend beside it when there are several (long
/// series are decimated to their envelope per pixel column by [`figure::draw_lines`]).
fn chart<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    (caption, x_label, y_label): (&str, &str, &str),
    series: &[Series<'_>],
    x: &dyn Fn(&Sample) -> f64,
    y: &dyn Fn(&Sample) -> f64,
) -> DrawResult {
    let lines = series
        .iter()
        .enumerate()
        .map(|(i, s)| Line {
            label: s.label.to_string(),
            points: s.samples.iter().map(|p| (x(p), y(p))).collect(),
            color: COLORS[i % COLORS.len()],
            stroke: Stroke::Solid,
            markers: false,
        })
        .collect();
    let c = LineChart::fitted(caption, x_label, false, y_label, false, lines);
    figure::paint_lines(area, &c)
}

/// One panel of the time-series figure: what it shows, in which unit.
#[derive(Clone, Copy)]
pub struct Panel {
    /// Caption naming the quantity and its symbol.
    pub title: &'static str,
    /// Vertical axis: the symbol and the unit it is drawn in.
    pub label: &'static str,
    /// The value drawn, in that unit.
    pub value: fn(&Sample) -> f64,
}

/// The panels of the time-series figure, top to bottom (against t in s).
pub const TIME_SERIES: [Panel; 5] = [
    Panel {
        title: "stretch λ",
        label: "λ [–]",
        value: |s| s.stretch,
    },
    Panel {
        title: "membrane voltage φC",
        label: "φC [kV]",
        value: |s| s.phi_c_v * 1e-3,
    },
    Panel {
        title: "node (load) voltage v_N",
        label: "v_N [kV]",
        value: |s| s.node_v * 1e-3,
    },
    Panel {
        title: "charge Q",
        label: "Q [µC]",
        value: |s| s.charge_c * 1e6,
    },
    Panel {
        title: "nominal stress S1",
        label: "S1 [kPa]",
        value: |s| s.stress_1_pa * 1e-3,
    },
];

fn timeseries<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, f: &Figures<'_>) -> DrawResult {
    let root = root
        .titled(&f.title, ("sans-serif", 18))
        .map_err(DrawError::from_backend)?;
    let areas = root.split_evenly((TIME_SERIES.len(), 1));
    for (area, p) in areas.iter().zip(TIME_SERIES) {
        let labels = (p.title, "t [s]", p.label);
        chart(area, labels, &f.timeseries, &|s| s.t, &p.value)?;
    }
    Ok(())
}

fn stress_loop<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, f: &Figures<'_>) -> DrawResult {
    let caption = format!("λ–S1 loop, {}", f.cycle_label);
    let labels = (caption.as_str(), "λ [–]", "S1 [kPa]");
    let stress = |s: &Sample| s.stress_1_pa * 1e-3;
    chart(root, labels, &f.cycle, &|s| s.stretch, &stress)
}

fn charge_loop<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, f: &Figures<'_>) -> DrawResult {
    let caption = format!("Q–(φC + φRs) loop, {}", f.cycle_label);
    let labels = (caption.as_str(), "φC + φRs [kV]", "Q [µC]");
    let rs = f.rs_ohm;
    let voltage = move |s: &Sample| (s.phi_c_v + rs * s.i_rs_a) * 1e-3;
    chart(root, labels, &f.cycle, &voltage, &|s| s.charge_c * 1e6)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn directory_or_prefix() {
        let dir = tempfile::tempdir().unwrap();
        let (svg, png) = target_paths(dir.path(), "timeseries").unwrap();
        assert_eq!(svg, dir.path().join("timeseries.svg"));
        assert_eq!(png, dir.path().join("timeseries.png"));
        let (svg, _) = target_paths(&dir.path().join("run1"), "charge-loop").unwrap();
        assert_eq!(svg, dir.path().join("run1-charge-loop.svg"));
    }

    #[test]
    fn draws_svg_and_png_with_text() {
        let dir = tempfile::tempdir().unwrap();
        let samples: Vec<Sample> = (0..200)
            .map(|i| {
                let t = i as f64 * 0.01;
                Sample {
                    t,
                    stretch: 3.0 - 0.5 * (std::f64::consts::TAU * t).cos(),
                    phi_c_v: 1000.0 + 500.0 * t,
                    charge_c: 4e-5,
                    stress_1_pa: 1e4 * t,
                    ..Sample::default()
                }
            })
            .collect();
        let s = [Series {
            label: "core",
            samples: &samples,
        }];
        let figures = Figures {
            title: "test".into(),
            timeseries: s.to_vec(),
            cycle: s.to_vec(),
            cycle_label: "cycle [0, 2] s".into(),
            rs_ohm: 7e4,
        };
        let files = draw(&dir.path().join("p"), &figures).unwrap();
        assert_eq!(files.len(), 6);
        for f in &files {
            assert!(
                std::fs::metadata(f).unwrap().len() > 1000,
                "{}",
                f.display()
            );
        }
        let svg = std::fs::read_to_string(dir.path().join("p-stress-loop.svg")).unwrap();
        assert!(svg.contains("S1 [kPa]"), "axis label in the SVG");
    }
}
