//! The legend is drawn off the data: in the drawn SVG, no point of a data line lies inside the
//! legend's box, even when the lines reach every corner of the plot.

use deg_plot::figure::{write, Line, LineChart, Panels, Stroke, COLORS};

/// The value of attribute `name` in one SVG element's text.
fn attr<'a>(element: &'a str, name: &str) -> Option<&'a str> {
    let key = format!(" {name}=\"");
    let start = element.find(&key)? + key.len();
    let len = element[start..].find('"')?;
    Some(&element[start..start + len])
}

fn elements<'a>(svg: &'a str, tag: &str) -> Vec<&'a str> {
    let open = format!("<{tag} ");
    svg.match_indices(&open)
        .map(|(i, _)| {
            let end = svg[i..].find("/>").map_or(svg.len(), |e| i + e);
            &svg[i..end]
        })
        .collect()
}

/// The legend's box: the black-bordered unfilled rectangles, (x0, y0, x1, y1).
fn legend_boxes(svg: &str) -> Vec<(f64, f64, f64, f64)> {
    elements(svg, "rect")
        .into_iter()
        .filter(|r| attr(r, "stroke") == Some("#000000") && attr(r, "fill") == Some("none"))
        .map(|r| {
            let n = |k| attr(r, k).unwrap().parse::<f64>().unwrap();
            (n("x"), n("y"), n("x") + n("width"), n("y") + n("height"))
        })
        .collect()
}

/// The points of the data lines: polylines in a series colour with more than two points (a
/// legend glyph has two).
fn data_points(svg: &str) -> Vec<(f64, f64)> {
    let colours: Vec<String> = COLORS
        .iter()
        .map(|c| format!("#{:02X}{:02X}{:02X}", c.0, c.1, c.2))
        .collect();
    elements(svg, "polyline")
        .into_iter()
        .filter(|p| attr(p, "stroke").is_some_and(|s| colours.iter().any(|c| c == s)))
        .filter_map(|p| attr(p, "points"))
        .map(|pts| {
            pts.split_whitespace()
                .map(|xy| {
                    let (x, y) = xy.split_once(',').unwrap();
                    (x.parse().unwrap(), y.parse().unwrap())
                })
                .collect::<Vec<(f64, f64)>>()
        })
        .filter(|pts| pts.len() > 2)
        .flatten()
        .collect()
}

fn diagonals() -> Vec<Line> {
    let line = |label: &str, k: usize, f: fn(f64) -> f64| Line {
        label: label.into(),
        points: (0..=400)
            .map(|i| i as f64 / 400.0)
            .map(|x| (x, f(x)))
            .collect(),
        color: COLORS[k],
        stroke: Stroke::Solid,
        markers: false,
    };
    vec![
        line("rising through both corners", 0, |x| x),
        line("falling", 1, |x| 1.0 - x),
        line("flat top", 2, |_| 1.0),
    ]
}

fn svg_of<P: deg_plot::figure::Paint>(figure: &P) -> String {
    let dir = tempfile::tempdir().unwrap();
    let files = write(dir.path(), "fig", figure).unwrap();
    std::fs::read_to_string(&files[0]).unwrap()
}

fn assert_off_the_data(svg: &str, legends: usize) {
    let boxes = legend_boxes(svg);
    assert_eq!(boxes.len(), legends, "{boxes:?}");
    let points = data_points(svg);
    assert!(points.len() > 100, "{} data points found", points.len());
    for (x0, y0, x1, y1) in boxes {
        assert!(
            x1 > x0 + 30.0 && y1 > y0 + 30.0,
            "a box that holds three entries"
        );
        let inside = points
            .iter()
            .filter(|p| p.0 >= x0 && p.0 <= x1 && p.1 >= y0 && p.1 <= y1)
            .count();
        assert_eq!(
            inside, 0,
            "data points inside the legend box {x0} {y0} {x1} {y1}"
        );
    }
}

#[test]
fn a_chart_whose_lines_fill_every_corner() {
    let chart = LineChart::fitted("corners", "x [–]", false, "y [–]", false, diagonals());
    assert_off_the_data(&svg_of(&chart), 1);
}

#[test]
fn each_panel_keeps_its_legend_off_its_data() {
    let chart = LineChart::fitted("corners", "x [–]", false, "y [–]", false, diagonals());
    let panels = Panels {
        title: "panels".into(),
        charts: vec![chart.clone(), chart],
        grid: (1, 2),
        size: (1200, 500),
    };
    assert_off_the_data(&svg_of(&panels), 2);
}

#[test]
fn one_line_has_no_legend() {
    let mut lines = diagonals();
    lines.truncate(1);
    let chart = LineChart::fitted("one", "x [–]", false, "y [–]", false, lines);
    assert!(legend_boxes(&svg_of(&chart)).is_empty());
}
