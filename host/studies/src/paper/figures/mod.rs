//! The paper's figures, recomputed: the λ–S and Q–(φC + φRs) loops (Figs. 5,
//! 6), D_v and D_Ri over f (Fig. 7), the η(f, Rext) maps
//! (Fig. 8, as heat maps with contours), η over f at 1 GΩ and over
//! Rext at 1 Hz (Fig. 9), η over f for λo = 1.8 and 3 (Fig.
//! 10) and the uniaxial η over f (Fig. 11). Each as SVG and PNG, with its data
//! as CSV under `data/`.
//!
//! Line styles follow the paper: HYP dashed, VC solid, VE dotted; colours distinguish Λ.

mod curves;
mod loops;
mod maps;

use super::cases::{self, PaperCase};
use super::{Options, Registry, RunId, AMPLITUDES};
use deg_plot::figure::{self, Axis, Line, Stroke, COLORS};
use deg_scenario::settings::{DiodeLaw, Engine};
use deg_sim::error::{HostError, OutputError};
use deg_sim::model::PaperModel;
use deg_sim::output;
use std::path::{Path, PathBuf};

pub use loops::LOOP_STARTS_S;

/// Handles of everything the figures need.
#[derive(Clone, Debug, Default)]
pub struct FigureIds {
    loops: loops::LoopIds,
    maps: maps::MapIds,
    curves: curves::CurveIds,
}

/// Registers every computation of the figures.
pub fn register(reg: &mut Registry, opts: &Options) -> FigureIds {
    FigureIds {
        loops: loops::register(reg, opts),
        maps: maps::register(reg, opts),
        curves: curves::register(reg, opts),
    }
}

/// The core against the reference at the map check points: (model, Λ, f, Rext, η_core %,
/// η_ref %); NaN where a run failed.
pub fn core_check(reg: &Registry, ids: &FigureIds) -> Vec<(PaperModel, f64, f64, f64, f64, f64)> {
    maps::core_check(reg, &ids.maps)
}

/// Draws every figure and writes the data files under `dir`; returns the files written.
pub fn draw(
    reg: &Registry,
    ids: &FigureIds,
    dir: &Path,
    opts: &Options,
) -> Result<Vec<PathBuf>, HostError> {
    let data = dir.join("data");
    std::fs::create_dir_all(&data).map_err(|source| OutputError::CreateDirectory {
        path: data.clone(),
        source,
    })?;
    let mut out = Written {
        dir,
        data: &data,
        files: Vec::new(),
    };
    let core = cases::engine_label(Engine::Core, opts.steps_per_cycle, 0.0);
    loops::draw(reg, &ids.loops, &mut out)?;
    maps::draw(reg, &ids.maps, &core, &mut out)?;
    curves::draw(reg, &ids.curves, &core, &mut out)?;
    maps::write_check(reg, &ids.maps, &mut out)?;
    Ok(out.files)
}

/// Where the figures and their data go, and what has been written.
struct Written<'a> {
    dir: &'a Path,
    data: &'a Path,
    files: Vec<PathBuf>,
}

impl Written<'_> {
    /// Writes `data/NAME`.
    fn data(&mut self, name: &str, text: &str) -> Result<(), HostError> {
        let path = self.data.join(name);
        output::write_file(&path, |w| w.write_all(text.as_bytes()))?;
        self.files.push(path);
        Ok(())
    }

    /// Draws `NAME.svg` and `NAME.png`.
    fn figure<P: figure::Paint>(&mut self, name: &str, figure: &P) -> Result<(), HostError> {
        self.files.extend(figure::write(self.dir, name, figure)?);
        Ok(())
    }
}

/// A map or curve case: λo = 3 unless given, on the core.
fn core_case(
    opts: &Options,
    model: PaperModel,
    amplitude: f64,
    (f, rext): (f64, f64),
    diode: DiodeLaw,
) -> PaperCase {
    PaperCase {
        amplitude,
        frequency_hz: f,
        rext_ohm: rext,
        diode,
        ..PaperCase::table(model)
    }
    .on_core(opts.steps_per_cycle)
}

fn stroke(m: PaperModel) -> Stroke {
    match m {
        PaperModel::Hyp => Stroke::Dashed,
        PaperModel::Vc => Stroke::Solid,
        PaperModel::Ve => Stroke::Dotted,
    }
}

fn amplitude_color(a: f64) -> plotters::style::RGBColor {
    let k = AMPLITUDES.iter().position(|x| *x == a).unwrap_or(3);
    COLORS[k]
}

/// η of run `i`, %; NaN where it failed.
fn eta_of(reg: &Registry, i: RunId) -> f64 {
    reg.result(i).map_or(f64::NAN, |p| 100.0 * p.metrics.eta)
}

/// The y axis of an η chart: the data's range, cut at −60 % below (η → −∞ as the invested
/// energy vanishes at large Rext; the cut is stated in the label).
fn eta_axis(lines: &[Line]) -> Axis {
    let (lo, hi) = figure::padded_range(lines.iter().flat_map(|l| l.points.iter().map(|p| p.1)));
    if lo < -60.0 {
        Axis::linear("η [%] (cut at −60 %)", (-60.0, hi.max(0.0) + 2.0))
    } else {
        Axis::linear("η [%]", (lo.min(0.0), hi))
    }
}
