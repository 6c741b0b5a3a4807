//! The series of a line chart: colours, strokes (the paper's convention: dashed HYP, solid VC,
//! dotted VE), and how they are drawn into a chart with their legend glyphs.

use crate::figure::{Axis, DrawResult};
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
}

/// One series of a line chart, in data units.
#[derive(Clone, Debug)]
pub struct Line {
    /// Legend text.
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

/// Draws lines (and their legend entries) into a chart context.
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
    for line in lines {
        let color = line.color;
        let style = ShapeStyle::from(&color).stroke_width(2);
        let mut first = true;
        for seg in segments(line, x, y) {
            let anno = match line.stroke {
                Stroke::Solid => ctx.draw_series(LineSeries::new(seg.clone(), style)),
                Stroke::Dashed => ctx.draw_series(DashedLineSeries::new(seg.clone(), 8, 5, style)),
                Stroke::Dotted => ctx.draw_series(DashedLineSeries::new(seg.clone(), 2, 4, style)),
            }
            .map_err(DrawError::from_backend)?;
            if first {
                let [a, b, c] = legend_pieces(line.stroke);
                anno.label(line.label.as_str()).legend(move |(lx, ly)| {
                    EmptyElement::at((lx, ly))
                        + PathElement::new(a.clone(), style)
                        + PathElement::new(b.clone(), style)
                        + PathElement::new(c.clone(), style)
                });
                first = false;
            }
            if line.markers {
                ctx.draw_series(seg.iter().map(|&p| Circle::new(p, 3, color.filled())))
                    .map_err(DrawError::from_backend)?;
            }
        }
    }
    Ok(())
}

/// The three dash pieces of a legend glyph (relative to its anchor), by stroke.
fn legend_pieces(stroke: Stroke) -> [Vec<(i32, i32)>; 3] {
    match stroke {
        Stroke::Solid => [vec![(0, 0), (24, 0)], vec![(0, 0)], vec![(0, 0)]],
        Stroke::Dashed => [vec![(0, 0), (9, 0)], vec![(15, 0), (24, 0)], vec![(0, 0)]],
        Stroke::Dotted => [
            vec![(0, 0), (3, 0)],
            vec![(10, 0), (13, 0)],
            vec![(20, 0), (23, 0)],
        ],
    }
}
