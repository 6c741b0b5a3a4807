//! Figures for the paper reproduction and the sweeps: axes that may be logarithmic, line charts
//! with solid, dashed and dotted series (the paper's convention: dashed HYP, solid VC, dotted
//! VE), and one writer that renders a figure both as SVG and PNG.
//!
//! A logarithmic axis is drawn as a linear axis in log10 of the value, with its ticks at the
//! decades (labelled with the value itself) and light grid lines at 2…9 × each decade; every
//! figure therefore has the same coordinate type. Files are written by [`crate::files`].

use deg_sim::error::{DrawError, HostError};
use plotters::coord::ranged1d::{DefaultFormatting, KeyPointHint, Ranged, ValueFormatter};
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

/// One axis: its label (with the unit), its range in data units and whether it is logarithmic.
#[derive(Clone, Debug, PartialEq)]
pub struct Axis {
    /// Label with unit, e.g. "f \[Hz\]".
    pub label: String,
    /// Logarithmic (base 10).
    pub log: bool,
    /// Range in data units (for a log axis both > 0).
    pub range: (f64, f64),
}

impl Axis {
    /// A linear axis over `range`.
    pub fn linear(label: &str, range: (f64, f64)) -> Self {
        Axis {
            label: label.into(),
            log: false,
            range,
        }
    }

    /// A logarithmic axis over `range` (both ends > 0).
    pub fn log(label: &str, range: (f64, f64)) -> Self {
        Axis {
            label: label.into(),
            log: true,
            range,
        }
    }

    /// A linear axis over the finite values, padded by 5 % (a flat set gets a unit span).
    pub fn fit(label: &str, values: impl Iterator<Item = f64>) -> Self {
        Axis::linear(label, padded_range(values))
    }

    /// The drawing coordinate of a data value (log10 for a log axis).
    pub fn to_coord(&self, v: f64) -> f64 {
        if self.log {
            v.log10()
        } else {
            v
        }
    }

    /// The range in drawing coordinates.
    pub fn coord_range(&self) -> (f64, f64) {
        (self.to_coord(self.range.0), self.to_coord(self.range.1))
    }

    /// The coordinate spec: decades (log) or about 8 round values (linear) as ticks.
    pub fn spec(&self) -> Ticked {
        let (a, b) = self.coord_range();
        let (lo, hi) = (a.min(b), a.max(b));
        if self.log {
            let ticks: Vec<f64> = ((lo - 1e-9).ceil() as i64..=(hi + 1e-9).floor() as i64)
                .map(|k| k as f64)
                .collect();
            let light: Vec<f64> = ((lo.floor() as i64)..=(hi.ceil() as i64))
                .flat_map(|k| (2..10).map(move |m| k as f64 + (m as f64).log10()))
                .filter(|c| *c > lo && *c < hi)
                .collect();
            Ticked {
                range: a..b,
                bold: ticks,
                light,
            }
        } else {
            Ticked {
                range: a..b,
                bold: nice_ticks(lo, hi, 8),
                light: vec![],
            }
        }
    }

    /// The tick label of a drawing coordinate.
    pub fn tick_label(&self, c: f64) -> String {
        if self.log {
            let v = 10f64.powf(c);
            if (1e-3..1e4).contains(&v) {
                trim_number(&format!("{v:.3}"))
            } else {
                format!("1e{}", c.round() as i64)
            }
        } else {
            trim_number(&format!("{c:.6}"))
        }
    }
}

/// A linear coordinate in f64 with given tick positions (bold: labelled grid lines; light:
/// unlabelled ones).
#[derive(Clone, Debug)]
pub struct Ticked {
    /// The range in drawing coordinates.
    pub range: std::ops::Range<f64>,
    /// Labelled ticks.
    pub bold: Vec<f64>,
    /// Light grid lines.
    pub light: Vec<f64>,
}

impl Ranged for Ticked {
    type FormatOption = DefaultFormatting;
    type ValueType = f64;

    fn map(&self, value: &f64, limit: (i32, i32)) -> i32 {
        let (a, b) = (self.range.start, self.range.end);
        let t = if b != a { (value - a) / (b - a) } else { 0.5 };
        limit.0 + (t * (limit.1 - limit.0) as f64).round() as i32
    }

    fn key_points<Hint: KeyPointHint>(&self, hint: Hint) -> Vec<f64> {
        if hint.weight().allow_light_points() {
            self.light.clone()
        } else {
            self.bold.clone()
        }
    }

    fn range(&self) -> std::ops::Range<f64> {
        self.range.clone()
    }
}

/// "1.500000" → "1.5", "2.000" → "2", "-0.000" → "0".
pub fn trim_number(s: &str) -> String {
    if !s.contains('.') {
        return s.to_string();
    }
    let t = s.trim_end_matches('0').trim_end_matches('.');
    if t == "-0" {
        "0".into()
    } else {
        t.into()
    }
}

/// About `n` round tick values (1, 2, 2.5, 5 × 10^k steps) inside [lo, hi].
pub fn nice_ticks(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    if hi.is_nan() || lo.is_nan() || hi <= lo || !lo.is_finite() || !hi.is_finite() {
        return vec![lo];
    }
    let raw = (hi - lo) / n.max(1) as f64;
    let mag = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 2.5, 5.0, 10.0]
        .iter()
        .map(|m| m * mag)
        .find(|s| *s >= raw)
        .unwrap_or(10.0 * mag);
    let first = (lo / step).ceil() as i64;
    let last = (hi / step).floor() as i64;
    (first..=last)
        .map(|k| {
            let v = k as f64 * step;
            if v.abs() < 1e-12 * step {
                0.0
            } else {
                v
            }
        })
        .collect()
}

/// The range of the finite values, padded by 5 % on each side.
pub fn padded_range(values: impl Iterator<Item = f64>) -> (f64, f64) {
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

/// The range of positive finite values for a log axis, widened by 10 % (factor) on each side.
pub fn log_range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = values.fold((f64::INFINITY, 0.0_f64), |(a, b), v| {
        if v.is_finite() && v > 0.0 {
            (a.min(v), b.max(v))
        } else {
            (a, b)
        }
    });
    if !lo.is_finite() {
        return (0.1, 10.0);
    }
    if hi <= lo {
        return (lo / 2.0, lo * 2.0);
    }
    (lo / 1.1, hi * 1.1)
}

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
    let mut ctx = cartesian(area, &c.title, &c.x, &c.y, 0)?;
    if c.zero_line && !c.y.log {
        let (a, b) = c.x.coord_range();
        ctx.draw_series(LineSeries::new(
            vec![(a, 0.0), (b, 0.0)],
            ShapeStyle::from(&BLACK).stroke_width(1),
        ))
        .map_err(DrawError::from_backend)?;
    }
    draw_lines(&mut ctx, &c.lines, &c.x, &c.y)?;
    if c.lines.len() > 1 {
        ctx.configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .label_font(("sans-serif", 13))
            .position(SeriesLabelPosition::UpperRight)
            .draw()
            .map_err(DrawError::from_backend)?;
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
    fn ticks_and_labels() {
        assert_eq!(
            nice_ticks(0.0, 10.0, 5),
            vec![0.0, 2.0, 4.0, 6.0, 8.0, 10.0]
        );
        assert_eq!(trim_number("1.500"), "1.5");
        assert_eq!(trim_number("-0.000"), "0");
        let a = Axis::log("R [GΩ]", (1e-3, 1e3));
        assert_eq!(a.tick_label(-3.0), "0.001");
        assert_eq!(a.tick_label(3.0), "1000");
        assert_eq!(Axis::log("x", (1.0, 1e6)).tick_label(6.0), "1e6");
    }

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
