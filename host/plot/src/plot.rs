//! Figures of a run, each as SVG and PNG: the time series (λ, φC and v_N, Q, S1), the
//! λ–S1 loop and the Q–(φC + φRs) loop (the paper's charge–voltage plane, φRs = Rs·i_Rs).
//! Several series (core and reference) are overlaid with a legend. Axes carry units.
//!
//! Text is rendered by plotters' `ttf` feature (font-kit → fontconfig → DejaVu Sans on Debian);
//! files are written through [`crate::files`], with the run's other outputs.

use crate::figure::Paint;
use crate::files;
pub use crate::naming::{check_target, target_paths};
use deg_sim::error::{DrawError, HostError};
use deg_sim::record::Sample;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::{Path, PathBuf};

/// Most points drawn per series in a time-series panel (longer series are decimated).
pub const MAX_POINTS: usize = 4000;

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

const COLORS: [RGBColor; 4] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
];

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

fn decimate(samples: &[Sample]) -> impl Iterator<Item = &Sample> {
    let stride = samples.len().div_ceil(MAX_POINTS).max(1);
    samples.iter().step_by(stride)
}

fn range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
        if v.is_finite() {
            (a.min(v), b.max(v))
        } else {
            (a, b)
        }
    });
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    let pad = if hi > lo {
        0.05 * (hi - lo)
    } else {
        0.5 * lo.abs().max(1e-12)
    };
    (lo - pad, hi + pad)
}

/// A line chart of y(x) for each series, with a legend when there are several.
#[allow(clippy::too_many_arguments)]
fn chart<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    caption: &str,
    x_label: &str,
    y_label: &str,
    series: &[Series<'_>],
    x: &dyn Fn(&Sample) -> f64,
    y: &dyn Fn(&Sample) -> f64,
    decimated: bool,
) -> DrawResult {
    let pick = |s: &Series<'_>| -> Vec<(f64, f64)> {
        if decimated {
            decimate(s.samples).map(|p| (x(p), y(p))).collect()
        } else {
            s.samples.iter().map(|p| (x(p), y(p))).collect()
        }
    };
    let lines: Vec<Vec<(f64, f64)>> = series.iter().map(pick).collect();
    let (x0, x1) = range(lines.iter().flatten().map(|p| p.0));
    let (y0, y1) = range(lines.iter().flatten().map(|p| p.1));
    let mut ctx = ChartBuilder::on(area)
        .caption(caption, ("sans-serif", 20))
        .margin(10)
        .x_label_area_size(40)
        .y_label_area_size(70)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(DrawError::from_backend)?;
    ctx.configure_mesh()
        .x_desc(x_label)
        .y_desc(y_label)
        .label_style(("sans-serif", 14))
        .axis_desc_style(("sans-serif", 16))
        .draw()
        .map_err(DrawError::from_backend)?;
    for (i, (s, pts)) in series.iter().zip(lines).enumerate() {
        let color = COLORS[i % COLORS.len()];
        let style = ShapeStyle::from(&color).stroke_width(if i == 0 { 2 } else { 1 });
        ctx.draw_series(LineSeries::new(pts, style))
            .map_err(DrawError::from_backend)?
            .label(s.label)
            .legend(move |(lx, ly)| PathElement::new(vec![(lx, ly), (lx + 20, ly)], color));
    }
    if series.len() > 1 {
        ctx.configure_series_labels()
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .label_font(("sans-serif", 14))
            .draw()
            .map_err(DrawError::from_backend)?;
    }
    Ok(())
}

fn timeseries<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, f: &Figures<'_>) -> DrawResult {
    let root = root
        .titled(&f.title, ("sans-serif", 18))
        .map_err(DrawError::from_backend)?;
    let panels = root.split_evenly((5, 1));
    let t = |s: &Sample| s.t;
    let ts = &f.timeseries;
    chart(
        &panels[0],
        "stretch",
        "t [s]",
        "λ [–]",
        ts,
        &t,
        &|s| s.stretch,
        true,
    )?;
    chart(
        &panels[1],
        "membrane voltage φC",
        "t [s]",
        "φC [kV]",
        ts,
        &t,
        &|s| s.phi_c_v * 1e-3,
        true,
    )?;
    chart(
        &panels[2],
        "node (load) voltage v_N",
        "t [s]",
        "v_N [kV]",
        ts,
        &t,
        &|s| s.node_v * 1e-3,
        true,
    )?;
    chart(
        &panels[3],
        "charge",
        "t [s]",
        "Q [µC]",
        ts,
        &t,
        &|s| s.charge_c * 1e6,
        true,
    )?;
    chart(
        &panels[4],
        "nominal stress",
        "t [s]",
        "S1 [kPa]",
        ts,
        &t,
        &|s| s.stress_1_pa * 1e-3,
        true,
    )
}

fn stress_loop<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, f: &Figures<'_>) -> DrawResult {
    let caption = format!("λ–S1 loop, {}", f.cycle_label);
    chart(
        root,
        &caption,
        "λ [–]",
        "S1 [kPa]",
        &f.cycle,
        &|s| s.stretch,
        &|s| s.stress_1_pa * 1e-3,
        false,
    )
}

fn charge_loop<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, f: &Figures<'_>) -> DrawResult {
    let caption = format!("Q–(φC + φRs) loop, {}", f.cycle_label);
    let rs = f.rs_ohm;
    chart(
        root,
        &caption,
        "φC + φRs [kV]",
        "Q [µC]",
        &f.cycle,
        &move |s| (s.phi_c_v + rs * s.i_rs_a) * 1e-3,
        &|s| s.charge_c * 1e6,
        false,
    )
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
