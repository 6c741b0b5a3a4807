//! The series of a line chart: colours, strokes (the paper's convention: dashed HYP, solid VC,
//! dotted VE), and how they are drawn into a chart with their legend glyphs.

use crate::decimate::envelope;
use crate::figure::{Axis, DrawResult};
use crate::joins::pieces;
use deg_sim::error::DrawError;
use plotters::coord::ranged1d::{Ranged, ValueFormatter};
use plotters::prelude::*;

/// The paper's palette (matplotlib's tab10, first five).
pub const COLORS: [RGBColor; 5] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
];

/// How a line is stroked.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stroke {
    /// Continuous (the paper's VC).
    Solid,
    /// Dashed (the paper's HYP).
    Dashed,
    /// Dotted (the paper's VE).
    Dotted,
    /// No line: the points only, as markers (measured data).
    Points,
}

/// One series of a line chart, in data units.
#[derive(Clone, Debug)]
pub struct Line {
    /// Legend text (empty: no legend entry).
    pub label: String,
    /// Points (x, y) in data units; non-finite points break the line.
    pub points: Vec<(f64, f64)>,
    /// Colour.
    pub color: RGBColor,
    /// Stroke pattern.
    pub stroke: Stroke,
    /// Draw a small circle at every point too.
    pub markers: bool,
}

/// The pieces of a line between non-finite points, in drawing coordinates.
fn segments(line: &Line, x: &Axis, y: &Axis) -> Vec<Vec<(f64, f64)>> {
    let mut out = vec![];
    let mut current = vec![];
    for &(a, b) in &line.points {
        let p = (x.to_coord(a), y.to_coord(b));
        if p.0.is_finite() && p.1.is_finite() {
            current.push(p);
        } else if !current.is_empty() {
            out.push(std::mem::take(&mut current));
        }
    }
    if !current.is_empty() {
        out.push(current);
    }
    out
}

/// Draws lines into a chart context; a long series whose x increases is decimated to its
/// min/max envelope per pixel column of the plotting area ([`envelope`]), and a line is broken
/// where it turns back almost on itself (`joins::pieces`: plotters joins a wide line's segments
/// without limiting the inner corner), so that its stroke stays in its panel.
pub fn draw_lines<'a, DB: DrawingBackend + 'a, X, Y>(
    ctx: &mut ChartContext<'a, DB, Cartesian2d<X, Y>>,
    lines: &[Line],
    x: &Axis,
    y: &Axis,
) -> DrawResult
where
    X: Ranged<ValueType = f64> + ValueFormatter<f64>,
    Y: Ranged<ValueType = f64> + ValueFormatter<f64>,
{
    let columns = ctx.plotting_area().dim_in_pixel().0 as usize;
    // The pixels plotters strokes: a point off the area is moved to its edge (plotters
    // truncates every element's points to the area it is drawn on).
    let (xs, ys) = ctx.plotting_area().get_pixel_range();
    for line in lines {
        let color = line.color;
        let style = ShapeStyle::from(&color).stroke_width(2);
        for seg in segments(line, x, y) {
            let seg = envelope(&seg, columns);
            let pixels: Vec<_> = seg
                .iter()
                .map(|p| {
                    let (a, b) = ctx.backend_coord(p);
                    (a.clamp(xs.start, xs.end), b.clamp(ys.start, ys.end))
                })
                .collect();
            for range in pieces(&pixels) {
                let piece = seg[range].to_vec();
                match line.stroke {
                    Stroke::Solid => ctx.draw_series(LineSeries::new(piece, style)),
                    Stroke::Dashed => ctx.draw_series(DashedLineSeries::new(piece, 8, 5, style)),
                    Stroke::Dotted => ctx.draw_series(DashedLineSeries::new(piece, 2, 4, style)),
                    Stroke::Points => break,
                }
                .map_err(DrawError::from_backend)?;
            }
            if line.markers || line.stroke == Stroke::Points {
                ctx.draw_series(seg.iter().map(|&p| Circle::new(p, 3, color.filled())))
                    .map_err(DrawError::from_backend)?;
            }
        }
    }
    Ok(())
}
