//! Data-versus-fit plots (plotters, SVG and PNG), as the paper's Figs. 3 and
//! 4: dots for the data, lines for the fitted model.

use super::data::{PermittivityData, TensileData};
use super::mechanical::MechanicalFit;
use super::permittivity::{eps_r, PermittivityFit};
use super::tensile::{nominal_stress, stretch_at, Tolerance};
use deg_plot::figure::{Line, LineChart, Paint, Stroke, COLORS};
use deg_sim::error::{DrawError, HostError};
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::{Path, PathBuf};

/// One data set and its model curve.
pub struct Series {
    /// Legend text.
    pub label: String,
    /// Measured (x, y).
    pub points: Vec<(f64, f64)>,
    /// Model (x, y), densely sampled.
    pub curve: Vec<(f64, f64)>,
}

/// A figure: title, axis labels, series.
pub struct Figure {
    /// Caption.
    pub title: String,
    /// x-axis label.
    pub x_label: String,
    /// y-axis label.
    pub y_label: String,
    /// The series.
    pub series: Vec<Series>,
}

const SIZE: (u32, u32) = (900, 600);

/// The mechanical figure: S1 \[kPa\] against λ, one colour per strain rate.
pub fn mechanical_figure(fit: &MechanicalFit, data: &TensileData) -> Figure {
    let series = data
        .curves
        .iter()
        .map(|c| {
            let rate = c.strain_rate_per_s;
            let points = c
                .time_s
                .iter()
                .zip(&c.stress_pa)
                .map(|(&t, &s)| (stretch_at(rate, t), s / 1e3))
                .collect();
            let t_end = c.time_s.last().copied().unwrap_or(0.0);
            let times: Vec<f64> = (0..=200).map(|i| t_end * i as f64 / 200.0).collect();
            let curve = nominal_stress(
                fit.shear_modulus_pa,
                &fit.branches,
                rate,
                &times,
                Tolerance::default(),
            )
            .map(|s| {
                times
                    .iter()
                    .zip(s)
                    .map(|(&t, s)| (stretch_at(rate, t), s / 1e3))
                    .collect()
            })
            .unwrap_or_default();
            Series {
                label: format!("strain rate {rate} 1/s"),
                points,
                curve,
            }
        })
        .collect();
    Figure {
        title: format!(
            "Uniaxial tension: data (dots) and fit (lines), {} branch(es)",
            fit.branches.len()
        ),
        x_label: "stretch λ [–]".into(),
        y_label: "nominal stress S1 [kPa]".into(),
        series,
    }
}

/// The permittivity figure: ε_r against the equibiaxial stretch λ.
pub fn permittivity_figure(fit: &PermittivityFit, data: &PermittivityData) -> Figure {
    let points: Vec<(f64, f64)> = data
        .stretch
        .iter()
        .zip(&data.eps_r)
        .map(|(&l, &e)| (l, e))
        .collect();
    let lo = data.stretch.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = data
        .stretch
        .iter()
        .copied()
        .fold(f64::NEG_INFINITY, f64::max);
    let curve = (0..=200)
        .map(|i| {
            let l = lo + (hi - lo) * i as f64 / 200.0;
            (l, eps_r(fit.a, fit.alpha, l))
        })
        .collect();
    Figure {
        title: "Relative permittivity at equibiaxial stretch: data (dots) and fit (line)".into(),
        x_label: "equibiaxial stretch λ [–]".into(),
        y_label: "relative permittivity ε_r [–]".into(),
        series: vec![Series {
            label: "eq. (32)".into(),
            points,
            curve,
        }],
    }
}

/// The figure as a deg-plot line chart: per series its data as dots (labelled) and its model
/// curve as a line of the same colour; the legend goes beside the plot, off the data.
fn chart(fig: &Figure) -> LineChart {
    let lines = fig
        .series
        .iter()
        .enumerate()
        .flat_map(|(i, s)| {
            let color = COLORS[i % COLORS.len()];
            let line = |label: &str, points: &[(f64, f64)], stroke| Line {
                label: label.into(),
                points: points.to_vec(),
                color,
                stroke,
                markers: false,
            };
            [
                line(&s.label, &s.points, Stroke::Points),
                line("", &s.curve, Stroke::Solid),
            ]
        })
        .collect();
    let mut c = LineChart::fitted(&fig.title, &fig.x_label, false, &fig.y_label, false, lines);
    c.size = SIZE;
    c
}

fn draw<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, fig: &Figure) -> Result<(), DrawError> {
    let err = |e: DrawingAreaErrorKind<DB::ErrorType>| DrawError::from_backend(e);
    root.fill(&WHITE).map_err(err)?;
    chart(fig).paint(root)?;
    root.present().map_err(err)?;
    Ok(())
}

/// The two files of `--plot PATH`: PATH with extension .svg and .png (an extension .svg or
/// .png given in PATH is replaced).
pub fn plot_paths(path: &Path) -> (PathBuf, PathBuf) {
    let base = match path.extension().and_then(|e| e.to_str()) {
        Some(e) if e.eq_ignore_ascii_case("svg") || e.eq_ignore_ascii_case("png") => {
            path.with_extension("")
        }
        _ => path.to_path_buf(),
    };
    let with = |ext: &str| {
        let mut s = base.clone().into_os_string();
        s.push(ext);
        PathBuf::from(s)
    };
    (with(".svg"), with(".png"))
}

/// Renders `fig` to PATH.svg and PATH.png, written with the run's other outputs.
pub fn write_plots(path: &Path, fig: &Figure) -> Result<(), HostError> {
    let (svg, png) = plot_paths(path);
    deg_plot::files::write_svg_png(&svg, &png, &Painted(fig))
}

/// A calibration figure as something `deg_plot` paints.
struct Painted<'a>(&'a Figure);

impl Paint for Painted<'_> {
    fn paint<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), DrawError> {
        draw(root, self.0)
    }
    fn size(&self) -> (u32, u32) {
        SIZE
    }
}
