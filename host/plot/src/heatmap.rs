//! A heat map with contour lines of a quantity on a rectangular grid (e.g. η over f and Rext,
//! the paper's Fig. 8 drawn from above), as SVG and PNG.
//!
//! Each grid node is drawn as a cell that reaches halfway to its neighbours (in the axis'
//! drawing coordinate: log10 of the value on a logarithmic axis). Contours are traced by
//! marching squares on the nodes with linear interpolation along the cell edges (in drawing
//! coordinates); a saddle cell is resolved by the mean of its four corners. The zero contour is
//! drawn bold. Cells whose value is not finite are left grey and break the contours.

use crate::contour::edges;
pub use crate::contour::{contour, Segment};
use crate::figure::{cartesian, nice_ticks, tick_labels, Axis, DrawResult, Paint, Ticked};
use crate::palette::{diverging, viridis};
use deg_sim::error::DrawError;
use deg_sim::number::derived;
use plotters::coord::Shift;
use plotters::prelude::*;

/// A quantity sampled on a grid: `z[j][i]` at (`xs[i]`, `ys[j]`).
#[derive(Clone, Debug)]
pub struct HeatMap {
    /// Caption.
    pub title: String,
    /// Horizontal axis label and scale (its range is set from the nodes).
    pub x: Axis,
    /// Vertical axis label and scale.
    pub y: Axis,
    /// Node positions along x, ascending, data units.
    pub xs: Vec<f64>,
    /// Node positions along y, ascending, data units.
    pub ys: Vec<f64>,
    /// Values, row j (y) by column i (x).
    pub z: Vec<Vec<f64>>,
    /// Colour-bar label with unit, e.g. "η [%]".
    pub z_label: String,
    /// Colour scale range; `None`: the data's, with negative values clipped at −max when the
    /// data has both signs and the negative side is larger (noted on the bar).
    pub color_range: Option<(f64, f64)>,
    /// Contour levels; `None`: about 8 round values over the colour range, and 0.
    pub levels: Option<Vec<f64>>,
    /// Pixel size.
    pub size: (u32, u32),
}

impl HeatMap {
    /// The colour range and whether values below it were clipped.
    pub fn scale(&self) -> ((f64, f64), bool) {
        let finite = self.z.iter().flatten().copied().filter(|v| v.is_finite());
        let (lo, hi) = finite.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
        if let Some(r) = self.color_range {
            return (r, lo < r.0);
        }
        if !lo.is_finite() {
            return ((0.0, 1.0), false);
        }
        if hi <= lo {
            return ((lo - 0.5, hi + 0.5), false);
        }
        if lo < 0.0 && hi > 0.0 && -lo > hi {
            return ((-hi, hi), true);
        }
        ((lo, hi), false)
    }

    /// The colour of a value under the scale.
    fn color(&self, v: f64, (lo, hi): (f64, f64)) -> RGBColor {
        if !v.is_finite() {
            return RGBColor(190, 190, 190);
        }
        if lo < 0.0 && hi > 0.0 {
            // Diverging, white at 0, both signs on the same scale (so that a small negative
            // value stays pale; the bold zero contour marks the sign change).
            let m = hi.max(-lo);
            diverging(0.5 + 0.5 * (v / m).clamp(-1.0, 1.0))
        } else {
            viridis((v - lo) / (hi - lo))
        }
    }

    /// The contour levels.
    pub fn contour_levels(&self) -> Vec<f64> {
        if let Some(l) = &self.levels {
            return l.clone();
        }
        let ((lo, hi), _) = self.scale();
        let mut levels = nice_ticks(lo, hi, 8);
        if lo < 0.0 && hi > 0.0 && !levels.contains(&0.0) {
            levels.push(0.0);
        }
        levels.retain(|l| *l > lo && *l < hi || *l == 0.0);
        levels
    }
}

impl Paint for HeatMap {
    fn size(&self) -> (u32, u32) {
        self.size
    }

    fn paint<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult {
        let (w, _) = root.dim_in_pixel();
        let (main, bar) = root.split_horizontally(w.saturating_sub(120));
        let cx: Vec<f64> = self.xs.iter().map(|&v| self.x.to_coord(v)).collect();
        let cy: Vec<f64> = self.ys.iter().map(|&v| self.y.to_coord(v)).collect();
        let (ex, ey) = (edges(&cx), edges(&cy));
        let from = |c: f64, log: bool| if log { 10f64.powf(c) } else { c };
        let mut x = self.x.clone();
        x.range = (from(ex[0], x.log), from(ex[ex.len() - 1], x.log));
        let mut y = self.y.clone();
        y.range = (from(ey[0], y.log), from(ey[ey.len() - 1], y.log));
        let (range, clipped) = self.scale();

        let mut ctx = cartesian(&main, &self.title, &x, &y, 0)?;
        let mut cells = Vec::with_capacity(cx.len() * cy.len());
        for (j, row) in self.z.iter().enumerate().take(cy.len()) {
            for (i, &v) in row.iter().enumerate().take(cx.len()) {
                cells.push(Rectangle::new(
                    [(ex[i], ey[j]), (ex[i + 1], ey[j + 1])],
                    self.color(v, range).filled(),
                ));
            }
        }
        ctx.draw_series(cells).map_err(DrawError::from_backend)?;
        self.draw_contours(&mut ctx, (&cx, &cy), (&ex, &ey))?;
        self.draw_color_bar(&bar, range, clipped)
    }
}

type Chart<'a, DB> = ChartContext<'a, DB, Cartesian2d<Ticked, Ticked>>;

impl HeatMap {
    /// The contour lines, each level labelled once, on the segment nearest the map's middle.
    fn draw_contours<DB: DrawingBackend>(
        &self,
        ctx: &mut Chart<'_, DB>,
        (cx, cy): (&[f64], &[f64]),
        (ex, ey): (&[f64], &[f64]),
    ) -> DrawResult {
        let mut levels = self.contour_levels();
        levels.sort_by(f64::total_cmp);
        levels.dedup();
        let labels = tick_labels(&levels);
        for (&level, label) in levels.iter().zip(labels) {
            let segs = contour(cx, cy, &self.z, level);
            if segs.is_empty() {
                continue;
            }
            let style = if level == 0.0 {
                ShapeStyle::from(&BLACK).stroke_width(3)
            } else {
                ShapeStyle::from(&RGBColor(40, 40, 40)).stroke_width(1)
            };
            ctx.draw_series(
                segs.iter()
                    .map(|&(a, b)| PathElement::new(vec![a, b], style)),
            )
            .map_err(DrawError::from_backend)?;
            // One label per level, on the segment nearest the middle of the map.
            let mid = (
                0.5 * (ex[0] + ex[ex.len() - 1]),
                0.5 * (ey[0] + ey[ey.len() - 1]),
            );
            let near = segs
                .iter()
                .map(|&(a, b)| (0.5 * (a.0 + b.0), 0.5 * (a.1 + b.1)))
                .min_by(|p, q| {
                    let d = |r: &(f64, f64)| (r.0 - mid.0).powi(2) + (r.1 - mid.1).powi(2);
                    d(p).total_cmp(&d(q))
                });
            if let Some(p) = near {
                ctx.draw_series(std::iter::once(Text::new(
                    label,
                    p,
                    ("sans-serif", 13).into_font().color(&BLACK),
                )))
                .map_err(DrawError::from_backend)?;
            }
        }

        Ok(())
    }

    /// The colour bar beside the map, over `range` (`clipped`: its lower end cuts the data).
    fn draw_color_bar<DB: DrawingBackend>(
        &self,
        bar: &DrawingArea<DB, Shift>,
        range: (f64, f64),
        clipped: bool,
    ) -> DrawResult {
        // Colour bar.
        let label = if clipped {
            format!("{} (clipped below {})", self.z_label, derived(range.0))
        } else {
            self.z_label.clone()
        };
        let scale = Axis::linear("", range);
        let mut bar_ctx = ChartBuilder::on(bar)
            .margin(10)
            .margin_top(40)
            .margin_bottom(55)
            .y_label_area_size(55)
            .build_cartesian_2d(0.0..1.0, scale.spec())
            .map_err(DrawError::from_backend)?;
        bar_ctx
            .configure_mesh()
            .disable_x_mesh()
            .disable_x_axis()
            .disable_y_mesh()
            .y_desc(label.as_str())
            .y_label_formatter(&|v: &f64| scale.tick_label(*v))
            .label_style(("sans-serif", 13))
            .axis_desc_style(("sans-serif", 14))
            .draw()
            .map_err(DrawError::from_backend)?;
        const SLICES: usize = 120;
        let step = (range.1 - range.0) / SLICES as f64;
        bar_ctx
            .draw_series((0..SLICES).map(|k| {
                let a = range.0 + k as f64 * step;
                Rectangle::new(
                    [(0.0, a), (1.0, a + step)],
                    self.color(a + 0.5 * step, range).filled(),
                )
            }))
            .map_err(DrawError::from_backend)?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn draws_a_signed_map_on_log_axes() {
        let xs: Vec<f64> = (0..7).map(|k| 0.1 * 10f64.powf(k as f64 / 3.0)).collect();
        let ys: Vec<f64> = (0..9).map(|k| 1e6 * 10f64.powf(k as f64 * 0.75)).collect();
        let z = ys
            .iter()
            .map(|y| {
                xs.iter()
                    .map(|x| 50.0 - 20.0 * (y.log10() - 9.0).powi(2) + x)
                    .collect()
            })
            .collect();
        let map = HeatMap {
            title: "η".into(),
            x: Axis::log("f [Hz]", (0.1, 10.0)),
            y: Axis::log("Rext [Ω]", (1e6, 1e12)),
            xs,
            ys,
            z,
            z_label: "η [%]".into(),
            color_range: None,
            levels: None,
            size: (800, 600),
        };
        let ((lo, hi), clipped) = map.scale();
        assert!(clipped && lo == -hi);
        assert!(map.contour_levels().contains(&0.0));
        let dir = tempfile::tempdir().unwrap();
        let files = crate::figure::write(dir.path(), "map", &map).unwrap();
        let svg = std::fs::read_to_string(&files[0]).unwrap();
        assert!(svg.contains("Rext [Ω]") && svg.contains("clipped"));
    }
}
