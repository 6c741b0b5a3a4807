//! Figures for the paper reproduction and the sweeps: line charts in panels on axes that may be
//! logarithmic ([`Axis`]), with solid, dashed and dotted series ([`Line`]), and one writer that
//! renders a figure both as SVG and PNG. Files are written by [`crate::files`].

pub use crate::axis::{log_range, nice_ticks, padded_range, Axis, Ticked};
pub use crate::decimate::{column, envelope};
use crate::legend::{draw_legend, entries, legend_size, GAP};
pub use crate::lines::{draw_lines, Line, Stroke, COLORS};
pub use crate::ticks::{decade_label, tick_labels};
use deg_sim::error::{DrawError, HostError};
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::{Path, PathBuf};

/// The result of painting: plotters' errors as text.
pub type DrawResult = Result<(), DrawError>;

/// Something that can draw itself on any plotters backend.
pub trait Paint {
    /// Draws the figure on `root` (already filled white).
    fn paint<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult;
    /// Pixel size (width, height).
    fn size(&self) -> (u32, u32) {
        (900, 650)
    }
}

/// Writes `figure` as `dir/name.svg` and `dir/name.png` (`dir` must exist); returns both paths.
pub fn write<P: Paint>(dir: &Path, name: &str, figure: &P) -> Result<Vec<PathBuf>, HostError> {
    let svg = dir.join(format!("{name}.svg"));
    let png = dir.join(format!("{name}.png"));
    crate::files::write_svg_png(&svg, &png, figure)?;
    Ok(vec![svg, png])
}

/// A line chart (one panel).
#[derive(Clone, Debug)]
pub struct LineChart {
    /// Caption.
    pub title: String,
    /// Horizontal axis.
    pub x: Axis,
    /// Vertical axis.
    pub y: Axis,
    /// The series.
    pub lines: Vec<Line>,
    /// Draw the line y = 0 (e.g. η = 0).
    pub zero_line: bool,
    /// Pixel size.
    pub size: (u32, u32),
}

impl LineChart {
    /// A chart whose axes fit its lines (`x_log`/`y_log`: logarithmic axes).
    pub fn fitted(
        title: &str,
        x_label: &str,
        x_log: bool,
        y_label: &str,
        y_log: bool,
        lines: Vec<Line>,
    ) -> Self {
        let xs = lines.iter().flat_map(|l| l.points.iter().map(|p| p.0));
        let ys = lines.iter().flat_map(|l| l.points.iter().map(|p| p.1));
        let x = if x_log {
            Axis::log(x_label, log_range(xs))
        } else {
            Axis::fit(x_label, xs)
        };
        let y = if y_log {
            Axis::log(y_label, log_range(ys))
        } else {
            Axis::fit(y_label, ys)
        };
        LineChart {
            title: title.into(),
            x,
            y,
            lines,
            zero_line: false,
            size: (900, 650),
        }
    }
}

/// Builds a chart context on `area` with the two axes, mesh, labels.
pub fn cartesian<'a, DB: DrawingBackend>(
    area: &'a DrawingArea<DB, Shift>,
    title: &str,
    x: &Axis,
    y: &Axis,
    right_margin: u32,
) -> Result<ChartContext<'a, DB, Cartesian2d<Ticked, Ticked>>, DrawError> {
    let mut ctx = ChartBuilder::on(area)
        .caption(title, ("sans-serif", 18))
        .margin(10)
        .margin_right(10 + right_margin)
        .x_label_area_size(45)
        .y_label_area_size(75)
        .build_cartesian_2d(x.spec(), y.spec())
        .map_err(DrawError::from_backend)?;
    let fx = |c: &f64| x.tick_label(*c);
    let fy = |c: &f64| y.tick_label(*c);
    ctx.configure_mesh()
        .x_desc(x.label.as_str())
        .y_desc(y.label.as_str())
        .x_label_formatter(&fx)
        .y_label_formatter(&fy)
        .label_style(("sans-serif", 14))
        .axis_desc_style(("sans-serif", 16))
        .light_line_style(RGBColor(235, 235, 235))
        .bold_line_style(RGBColor(200, 200, 200))
        .draw()
        .map_err(DrawError::from_backend)?;
    Ok(ctx)
}

impl Paint for LineChart {
    fn paint<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult {
        paint_lines(root, self)
    }
    fn size(&self) -> (u32, u32) {
        self.size
    }
}

/// Paints one line chart on `area` (also used for the panels of a multi-panel figure).
pub fn paint_lines<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, c: &LineChart) -> DrawResult {
    // Several lines get a legend beside the plotting area, in a margin kept free for it.
    let legend = c.lines.len() > 1 && !entries(&c.lines).is_empty();
    let margin = if legend {
        legend_size(area, &c.lines).0 + 2 * GAP as u32
    } else {
        0
    };
    let mut ctx = cartesian(area, &c.title, &c.x, &c.y, margin)?;
    if c.zero_line && !c.y.log {
        let (a, b) = c.x.coord_range();
        ctx.draw_series(LineSeries::new(
            vec![(a, 0.0), (b, 0.0)],
            ShapeStyle::from(&BLACK).stroke_width(1),
        ))
        .map_err(DrawError::from_backend)?;
    }
    draw_lines(&mut ctx, &c.lines, &c.x, &c.y)?;
    if legend {
        let (xs, ys) = ctx.plotting_area().get_pixel_range();
        let base = area.get_base_pixel();
        draw_legend(area, (xs.end - base.0 + GAP, ys.start - base.1), &c.lines)?;
    }
    Ok(())
}

/// Several panels side by side (or in a grid), each a line chart.
#[derive(Clone, Debug)]
pub struct Panels {
    /// Title over all panels.
    pub title: String,
    /// The panels, row by row.
    pub charts: Vec<LineChart>,
    /// Grid (rows, columns).
    pub grid: (usize, usize),
    /// Pixel size.
    pub size: (u32, u32),
}

impl Paint for Panels {
    fn paint<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult {
        let root = root
            .titled(&self.title, ("sans-serif", 20))
            .map_err(DrawError::from_backend)?;
        let areas = root.split_evenly(self.grid);
        for (area, chart) in areas.iter().zip(&self.charts) {
            paint_lines(area, chart)?;
        }
        Ok(())
    }
    fn size(&self) -> (u32, u32) {
        self.size
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn draws_a_chart_with_every_stroke() {
        let dir = tempfile::tempdir().unwrap();
        let line = |s, c| Line {
            label: format!("{s:?}"),
            points: (1..20).map(|i| (i as f64, (i as f64).ln())).collect(),
            color: c,
            stroke: s,
            markers: s == Stroke::Solid,
        };
        let chart = LineChart::fitted(
            "test",
            "f [Hz]",
            true,
            "η [%]",
            false,
            vec![
                line(Stroke::Solid, COLORS[0]),
                line(Stroke::Dashed, COLORS[1]),
                line(Stroke::Dotted, COLORS[2]),
            ],
        );
        let files = write(dir.path(), "chart", &chart).unwrap();
        assert_eq!(files.len(), 2);
        let svg = std::fs::read_to_string(&files[0]).unwrap();
        assert!(svg.contains("f [Hz]") && svg.contains("η [%]"));
        assert!(std::fs::metadata(&files[1]).unwrap().len() > 1000);
    }
}
