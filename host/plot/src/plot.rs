//! Figures of a run, each as SVG and PNG: the time series (λ, φC and v_N, Q, S1), the
//! λ–S1 loop and the Q–(φC + φRs) loop (the paper's charge–voltage plane, φRs = Rs·i_Rs).
//! Several series (core and reference) are overlaid with a legend. Axes carry units.
//!
//! Text is rendered by plotters' `ttf` feature (font-kit → fontconfig → DejaVu Sans on Debian);
//! files are written through [`deg_sim::atomic_write`], so a failed plot leaves no partial file.

use crate::figure::{self, Line, LineChart, Stroke, COLORS};
use deg_sim::atomic_write;
use deg_sim::error::{DrawError, HostError, OutputError};
use deg_sim::record::Sample;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::{Path, PathBuf};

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

/// Where the files go: `DIR/NAME.ext` for a directory (an existing one, or a path ending in
/// `/`, which is created), `PREFIX-NAME.ext` otherwise; a prefix ending in `.svg` or `.png`
/// loses that extension (`fig.png` gives `fig-timeseries.svg`, …), any other dot stays in the
/// prefix, so each figure gets its own pair of names.
pub fn target_paths(arg: &Path, name: &str) -> Result<(PathBuf, PathBuf), HostError> {
    let text = arg.to_string_lossy();
    let base = if arg.is_dir() || text.ends_with('/') {
        std::fs::create_dir_all(arg).map_err(|source| OutputError::PlotDirectory {
            path: arg.to_path_buf(),
            source,
        })?;
        arg.join(name)
    } else {
        let file = arg
            .file_name()
            .map_or_else(String::new, |f| f.to_string_lossy().into_owned());
        let lower = file.to_ascii_lowercase();
        let prefix = if lower.ends_with(".svg") || lower.ends_with(".png") {
            &file[..file.len() - 4]
        } else {
            file.as_str()
        };
        arg.with_file_name(format!("{prefix}-{name}"))
    };
    // Appended, not `with_extension`: a dot in the prefix is not an extension.
    let with = |ext: &str| {
        let mut p = base.clone().into_os_string();
        p.push(ext);
        PathBuf::from(p)
    };
    Ok((with(".svg"), with(".png")))
}

/// Checks, before a long run, that the figures can be written under `arg` (as
/// [`target_paths`] places them); creates nothing that stays.
pub fn check_target(arg: &Path) -> Result<(), HostError> {
    if arg.is_dir() || arg.to_string_lossy().ends_with('/') {
        // The directory is created when drawing: its nearest existing ancestor must take it.
        let mut dir = arg;
        while !dir.exists() {
            match dir.parent() {
                Some(p) if !p.as_os_str().is_empty() => dir = p,
                _ => {
                    dir = Path::new(".");
                    break;
                }
            }
        }
        if !dir.is_dir() {
            return Err(OutputError::PlotDirectoryTaken {
                path: arg.to_path_buf(),
                dir: dir.to_path_buf(),
            }
            .into());
        }
        atomic_write::check_writable(&dir.join("timeseries.svg"))
    } else {
        let (svg, _) = target_paths(arg, "timeseries")?;
        atomic_write::check_writable(&svg)
    }
}

type DrawResult = Result<(), DrawError>;

/// Draws every figure under `arg`; returns the files written.
pub fn draw(arg: &Path, figures: &Figures<'_>) -> Result<Vec<PathBuf>, HostError> {
    let mut written = Vec::new();
    let jobs = [
        ("timeseries", (1000, 1100), Figure::TimeSeries),
        ("stress-loop", (800, 650), Figure::StressLoop),
        ("charge-loop", (800, 650), Figure::ChargeLoop),
    ];
    for (name, size, figure) in jobs {
        let (svg_path, png_path) = target_paths(arg, name)?;
        let fail = |reason: DrawError| OutputError::Draw {
            name: name.to_string(),
            reason,
        };
        let mut svg = String::new();
        {
            let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
            root.fill(&WHITE)
                .map_err(|e| fail(DrawError::from_backend(e)))?;
            paint(figure, &root, figures).map_err(fail)?;
            root.present()
                .map_err(|e| fail(DrawError::from_backend(e)))?;
        }
        atomic_write::write_file(&svg_path, |w| w.write_all(svg.as_bytes()))?;
        written.push(svg_path);

        let staging = atomic_write::staging(&png_path, ".png")?;
        {
            let root = BitMapBackend::new(staging.path(), size).into_drawing_area();
            root.fill(&WHITE)
                .map_err(|e| fail(DrawError::from_backend(e)))?;
            paint(figure, &root, figures).map_err(fail)?;
            root.present()
                .map_err(|e| fail(DrawError::from_backend(e)))?;
        }
        atomic_write::persist(staging, &png_path)?;
        written.push(png_path);
    }
    Ok(written)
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

/// A line chart of y(x) for each series, with a legend beside it when there are several (long
/// series are decimated to their envelope per pixel column by [`figure::draw_lines`]).
fn chart<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    (caption, x_label, y_label): (&str, &str, &str),
    series: &[Series<'_>],
    x: &dyn Fn(&Sample) -> f64,
    y: &dyn Fn(&Sample) -> f64,
) -> DrawResult {
    let lines = series
        .iter()
        .enumerate()
        .map(|(i, s)| Line {
            label: s.label.to_string(),
            points: s.samples.iter().map(|p| (x(p), y(p))).collect(),
            color: COLORS[i % COLORS.len()],
            stroke: Stroke::Solid,
            markers: false,
        })
        .collect();
    let c = LineChart::fitted(caption, x_label, false, y_label, false, lines);
    figure::paint_lines(area, &c)
}

/// One panel of the time-series figure: what it shows, in which unit.
#[derive(Clone, Copy)]
pub struct Panel {
    /// Caption naming the quantity and its symbol.
    pub title: &'static str,
    /// Vertical axis: the symbol and the unit it is drawn in.
    pub label: &'static str,
    /// The value drawn, in that unit.
    pub value: fn(&Sample) -> f64,
}

/// The panels of the time-series figure, top to bottom (against t in s).
pub const TIME_SERIES: [Panel; 5] = [
    Panel {
        title: "stretch λ",
        label: "λ [–]",
        value: |s| s.stretch,
    },
    Panel {
        title: "membrane voltage φC",
        label: "φC [kV]",
        value: |s| s.phi_c_v * 1e-3,
    },
    Panel {
        title: "node (load) voltage v_N",
        label: "v_N [kV]",
        value: |s| s.node_v * 1e-3,
    },
    Panel {
        title: "charge Q",
        label: "Q [µC]",
        value: |s| s.charge_c * 1e6,
    },
    Panel {
        title: "nominal stress S1",
        label: "S1 [kPa]",
        value: |s| s.stress_1_pa * 1e-3,
    },
];

fn timeseries<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, f: &Figures<'_>) -> DrawResult {
    let root = root
        .titled(&f.title, ("sans-serif", 18))
        .map_err(DrawError::from_backend)?;
    let areas = root.split_evenly((TIME_SERIES.len(), 1));
    for (area, p) in areas.iter().zip(TIME_SERIES) {
        let labels = (p.title, "t [s]", p.label);
        chart(area, labels, &f.timeseries, &|s| s.t, &p.value)?;
    }
    Ok(())
}

fn stress_loop<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, f: &Figures<'_>) -> DrawResult {
    let caption = format!("λ–S1 loop, {}", f.cycle_label);
    let labels = (caption.as_str(), "λ [–]", "S1 [kPa]");
    let stress = |s: &Sample| s.stress_1_pa * 1e-3;
    chart(root, labels, &f.cycle, &|s| s.stretch, &stress)
}

fn charge_loop<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, f: &Figures<'_>) -> DrawResult {
    let caption = format!("Q–(φC + φRs) loop, {}", f.cycle_label);
    let labels = (caption.as_str(), "φC + φRs [kV]", "Q [µC]");
    let rs = f.rs_ohm;
    let voltage = move |s: &Sample| (s.phi_c_v + rs * s.i_rs_a) * 1e-3;
    chart(root, labels, &f.cycle, &voltage, &|s| s.charge_c * 1e6)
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
