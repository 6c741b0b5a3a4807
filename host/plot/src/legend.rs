//! The legend of a chart with several lines (those with a label), drawn outside the plotting area, to its right and
//! aligned with its top, in a margin the chart reserves for it ([`legend_size`]): data never
//! lies under it, however the lines fill the plot.

use crate::figure::DrawResult;
use crate::lines::{Line, Stroke};
use deg_sim::error::DrawError;
use plotters::coord::Shift;
use plotters::prelude::*;

/// The legend's font.
const FONT: (&str, u32) = ("sans-serif", 13);
/// Length of a line's glyph, px.
const GLYPH: i32 = 24;
/// Padding inside the box and between glyph and text, px.
const PAD: i32 = 6;
/// Height of one entry, px.
const ROW: i32 = 18;
/// Gap between the plotting area and the legend, px.
pub const GAP: i32 = 8;

/// The legend box's size in pixels (width, height) for `lines` on `area`.
pub fn legend_size<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    lines: &[Line],
) -> (u32, u32) {
    let lines = entries(lines);
    let style = TextStyle::from(FONT.into_font());
    let text = lines
        .iter()
        .map(|l| {
            area.estimate_text_size(&l.label, &style)
                .map_or(7 * l.label.chars().count() as u32, |s| s.0)
        })
        .max()
        .unwrap_or(0);
    let width = 3 * PAD + GLYPH + text as i32;
    let height = 2 * PAD + ROW * lines.len() as i32;
    (width as u32, height as u32)
}

/// Draws the legend of `lines` on `area` with its upper-left corner at `corner` (pixels,
/// relative to `area`).
pub fn draw_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    corner: (i32, i32),
    lines: &[Line],
) -> DrawResult {
    let (w, h) = legend_size(area, lines);
    let lines = entries(lines);
    let (x0, y0) = corner;
    let fail = DrawError::from_backend;
    area.draw(&Rectangle::new(
        [(x0, y0), (x0 + w as i32, y0 + h as i32)],
        WHITE.filled(),
    ))
    .map_err(fail)?;
    area.draw(&Rectangle::new(
        [(x0, y0), (x0 + w as i32, y0 + h as i32)],
        ShapeStyle::from(&BLACK).stroke_width(1),
    ))
    .map_err(fail)?;
    for (k, line) in lines.iter().enumerate() {
        let y = y0 + PAD + ROW * k as i32 + ROW / 2;
        let x = x0 + PAD;
        let style = ShapeStyle::from(&line.color).stroke_width(2);
        for piece in glyph(line.stroke) {
            let path: Vec<(i32, i32)> = piece.iter().map(|&(a, b)| (x + a, y + b)).collect();
            area.draw(&PathElement::new(path, style)).map_err(fail)?;
        }
        let text = Text::new(
            line.label.as_str(),
            (x + GLYPH + PAD, y - ROW / 2 + 2),
            FONT.into_font().color(&BLACK),
        );
        area.draw(&text).map_err(fail)?;
    }
    Ok(())
}

/// The lines that have a legend entry (a label).
pub fn entries(lines: &[Line]) -> Vec<&Line> {
    lines.iter().filter(|l| !l.label.is_empty()).collect()
}

/// The dash pieces of a line's glyph (relative to its left end), by stroke.
fn glyph(stroke: Stroke) -> Vec<Vec<(i32, i32)>> {
    match stroke {
        Stroke::Solid => vec![vec![(0, 0), (GLYPH, 0)]],
        Stroke::Dashed => vec![vec![(0, 0), (9, 0)], vec![(15, 0), (GLYPH, 0)]],
        Stroke::Points => vec![vec![(GLYPH / 2 - 1, 0), (GLYPH / 2 + 1, 0)]],
        Stroke::Dotted => vec![
            vec![(0, 0), (3, 0)],
            vec![(10, 0), (13, 0)],
            vec![(20, 0), (23, 0)],
        ],
    }
}
