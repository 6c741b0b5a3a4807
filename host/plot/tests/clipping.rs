//! Every series is drawn inside its panel: a line whose values leave the axis range keeps its
//! points in the plotting area (plotters moves such points to the area's edge), and a line that
//! turns back on itself within a pixel (a dip while the voltage is drained) leaves no stroke
//! outside the plotting area in the PNG, where plotters' wide-stroke joins would otherwise
//! reach hundreds of pixels past the turn.

use deg_plot::figure::{cartesian, draw_lines, Axis, Line, Stroke, COLORS};
use plotters::prelude::*;
use std::ops::Range;

const SIZE: (u32, u32) = (900, 400);

/// The plotting area in pixels (x range, y range) of a chart drawn by `draw_lines` on `root`.
fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, plotters::coord::Shift>,
    x: &Axis,
    y: &Axis,
    lines: &[Line],
) -> (Range<i32>, Range<i32>) {
    root.fill(&WHITE).unwrap();
    let mut ctx = cartesian(root, "clipping", x, y, 0).unwrap();
    draw_lines(&mut ctx, lines, x, y).unwrap();
    let area = ctx.plotting_area().get_pixel_range();
    root.present().unwrap();
    area
}

fn line(points: Vec<(f64, f64)>, stroke: Stroke) -> Line {
    Line {
        label: String::new(),
        points,
        color: COLORS[0],
        stroke,
        markers: false,
    }
}

/// The points of every polyline in the series colour.
fn polyline_points(svg: &str) -> Vec<(f64, f64)> {
    let RGBColor(r, g, b) = COLORS[0];
    let stroke = format!("stroke=\"#{r:02X}{g:02X}{b:02X}\"");
    svg.split("<polyline ")
        .skip(1)
        .filter(|e| e[..e.find("/>").unwrap()].contains(&stroke))
        .flat_map(|e| {
            let start = e.find("points=\"").unwrap() + 8;
            let len = e[start..].find('"').unwrap();
            e[start..start + len]
                .split_whitespace()
                .map(|p| {
                    let (a, b) = p.split_once(',').unwrap();
                    (a.parse().unwrap(), b.parse().unwrap())
                })
                .collect::<Vec<_>>()
        })
        .collect()
}

/// A sine of amplitude 3 on y ∈ [−1, 1], x running past both ends of [0, 10].
fn beyond_the_range() -> Vec<(f64, f64)> {
    (0..=1400)
        .map(|i| {
            let x = -2.0 + i as f64 * 0.01;
            (x, 3.0 * (2.0 * x).sin())
        })
        .collect()
}

#[test]
fn a_line_beyond_the_axis_range_stays_in_the_plotting_area() {
    let x = Axis::linear("x", (0.0, 10.0));
    let y = Axis::linear("y", (-1.0, 1.0));
    for stroke in [Stroke::Solid, Stroke::Dashed, Stroke::Dotted] {
        let mut svg = String::new();
        let (xs, ys) = {
            let root = SVGBackend::with_string(&mut svg, SIZE).into_drawing_area();
            draw(&root, &x, &y, &[line(beyond_the_range(), stroke)])
        };
        let points = polyline_points(&svg);
        // The sine is inside the range over about a third of its length: that part is drawn.
        assert!(
            points.len() > 50,
            "{stroke:?}: {} points drawn",
            points.len()
        );
        let inside = |(a, b): (f64, f64)| {
            (xs.start as f64..=xs.end as f64).contains(&a)
                && (ys.start as f64..=ys.end as f64).contains(&b)
        };
        let outside: Vec<_> = points.iter().filter(|p| !inside(**p)).collect();
        assert!(
            outside.is_empty(),
            "{stroke:?}: {} of {} points outside x {xs:?}, y {ys:?}, e.g. {:?}",
            outside.len(),
            points.len(),
            outside.first()
        );
    }
}

/// A level of 1 with dips to 0 that last a fraction of a pixel column, at varied phases (the
/// decided voltage with the drain's short dips): after decimation, joins that turn back
/// almost on themselves.
fn dips() -> Vec<(f64, f64)> {
    let mut points = vec![];
    for k in 0..60 {
        let t0 = 10.0 * k as f64 + 0.013 * k as f64;
        points.push((t0, 1.0));
        points.push((t0 + 0.2, 1.0));
        points.push((t0 + 0.25 + 0.01 * (k % 7) as f64, 0.0));
        points.push((t0 + 0.3 + 0.02 * (k % 5) as f64, 1.0));
    }
    points
}

#[test]
fn sharp_turns_leave_no_stroke_outside_the_plotting_area() {
    let points = dips();
    let x = Axis::fit("t", points.iter().map(|p| p.0));
    let y = Axis::fit("v", points.iter().map(|p| p.1));
    let (w, h) = SIZE;
    let mut pixels = vec![0u8; (w * h * 3) as usize];
    let (xs, ys) = {
        let root = BitMapBackend::with_buffer(&mut pixels, SIZE).into_drawing_area();
        draw(&root, &x, &y, &[line(points, Stroke::Solid)])
    };
    // The stroke is 2 px wide: it may reach one pixel past the area, plus one of rounding.
    let reach = 2;
    let (mut inside, mut outside) = (0, vec![]);
    for (i, px) in pixels.chunks(3).enumerate() {
        // The series colour (blue well above red; the mesh and text are grey).
        if i32::from(px[2]) <= i32::from(px[0]) + 60 {
            continue;
        }
        let (a, b) = ((i as u32 % w) as i32, (i as u32 / w) as i32);
        if a >= xs.start - reach
            && a < xs.end + reach
            && b >= ys.start - reach
            && b < ys.end + reach
        {
            inside += 1;
        } else {
            outside.push((a, b));
        }
    }
    assert!(inside > 1000, "{inside} line pixels drawn");
    assert!(
        outside.is_empty(),
        "{} line pixels outside x {xs:?}, y {ys:?}, rows {:?}..{:?}",
        outside.len(),
        outside.iter().map(|p| p.1).min(),
        outside.iter().map(|p| p.1).max()
    );
}
