//! The η(f, Rext) maps of the three models at the three amplitudes (Fig. 8) on the core, and
//! the core checked against the reference at five points of every map.

use super::super::cases::{model_name, PaperCase};
use super::super::{geometric, Options, Registry, RunId, AMPLITUDES, MODELS};
use super::{core_case, Written};
use deg_plot::figure::Axis;
use deg_plot::heatmap::HeatMap;
use deg_scenario::settings::{DiodeLaw, Engine};
use deg_sim::error::HostError;
use deg_sim::model::PaperModel;
use deg_sim::number;
use std::fmt::Write as _;

/// Handles of the maps, their grid and their check points.
#[derive(Clone, Debug, Default)]
pub struct MapIds {
    maps: Vec<Map>,
    f: Vec<f64>,
    rext: Vec<f64>,
    checks: Vec<Check>,
}

/// A map: its model, Λ and runs `[rext index][f index]`.
#[derive(Clone, Debug)]
struct Map {
    model: PaperModel,
    amplitude: f64,
    runs: Vec<Vec<RunId>>,
}

/// A check point: the case on the core and on the reference.
#[derive(Clone, Copy, Debug)]
struct Check {
    model: PaperModel,
    amplitude: f64,
    f: f64,
    rext: f64,
    core: RunId,
    reference: RunId,
}

/// Registers every map (13 × 25 points by default) and its check points.
pub fn register(reg: &mut Registry, opts: &Options) -> MapIds {
    let mut ids = MapIds {
        f: geometric(0.1, 10.0, opts.map_grid.0),
        rext: geometric(1e6, 1e12, opts.map_grid.1),
        ..MapIds::default()
    };
    let nr = DiodeLaw::NoReverse;
    for model in MODELS {
        for &amplitude in &AMPLITUDES {
            let runs = ids
                .rext
                .iter()
                .map(|&r| {
                    ids.f
                        .iter()
                        .map(|&f| reg.run(core_case(opts, model, amplitude, (f, r), nr)))
                        .collect()
                })
                .collect();
            ids.maps.push(Map {
                model,
                amplitude,
                runs,
            });
            register_checks(reg, opts, &mut ids, (model, amplitude));
        }
    }
    ids
}

/// Corners and centre of a map, on the reference at the same sample grid.
fn register_checks(
    reg: &mut Registry,
    opts: &Options,
    ids: &mut MapIds,
    (model, amplitude): (PaperModel, f64),
) {
    let (nf, nr) = (ids.f.len(), ids.rext.len());
    for (i, j) in [
        (0, 0),
        (nf - 1, 0),
        (nf / 2, nr / 2),
        (0, nr - 1),
        (nf - 1, nr - 1),
    ] {
        let (f, rext) = (ids.f[i], ids.rext[j]);
        let core = core_case(opts, model, amplitude, (f, rext), DiodeLaw::NoReverse);
        // rtol 1e-10: at 10 Hz and 1 TΩ the reference at 1e-8 misses most of E_in
        // (2.6e-7 against 2.34e-4 kJ/m³; 1e-10 and 1e-11 agree with the core to 1e-5).
        let reference = PaperCase {
            engine: Engine::Reference,
            rtol: 1e-10,
            ..core.clone()
        };
        ids.checks.push(Check {
            model,
            amplitude,
            f,
            rext,
            core: reg.run(core),
            reference: reg.run(reference),
        });
    }
}

/// The core against the reference at the check points: (model, Λ, f, Rext, η_core %,
/// η_ref %); NaN where a run failed.
pub fn core_check(reg: &Registry, ids: &MapIds) -> Vec<(PaperModel, f64, f64, f64, f64, f64)> {
    ids.checks
        .iter()
        .map(|c| {
            let (core, reference) = (super::eta_of(reg, c.core), super::eta_of(reg, c.reference));
            (c.model, c.amplitude, c.f, c.rext, core, reference)
        })
        .collect()
}

/// Draws every map with its data.
pub fn draw(reg: &Registry, ids: &MapIds, core: &str, out: &mut Written) -> Result<(), HostError> {
    for m in &ids.maps {
        let mut csv =
            String::from("frequency_hz,rext_ohm,eta,delta_e_kj_m3,w_mech_kj_m3,e_in_kj_m3\n");
        let z: Vec<Vec<f64>> = m
            .runs
            .iter()
            .zip(&ids.rext)
            .map(|(row, &r)| {
                row.iter()
                    .zip(&ids.f)
                    .map(|(&i, &f)| {
                        let res = reg.result(i);
                        if let Ok(p) = res {
                            let _ = writeln!(
                                csv,
                                "{}",
                                number::row([
                                    f,
                                    r,
                                    p.metrics.eta,
                                    p.metrics.delta_e,
                                    p.metrics.w_mech,
                                    p.metrics.e_in
                                ])
                            );
                        }
                        res.map_or(f64::NAN, |p| 100.0 * p.metrics.eta)
                    })
                    .collect()
            })
            .collect();
        let model = model_name(m.model);
        let name = format!("eta-map-{}-{:.2}", model.to_lowercase(), m.amplitude);
        out.data(&format!("{name}.csv"), &csv)?;
        let map = HeatMap {
            title: format!(
                "η(f, Rext): {model}, λo = 3, Λ = {}, equibiaxial, after 200 s ({core}, no-reverse)",
                m.amplitude
            ),
            x: Axis::log("f [Hz]", (0.1, 10.0)),
            y: Axis::log("Rext [GΩ]", (1e-3, 1e3)),
            xs: ids.f.clone(),
            ys: ids.rext.iter().map(|r| r * 1e-9).collect(),
            z,
            z_label: "η [%]".into(),
            color_range: None,
            levels: None,
            size: (1000, 720),
        };
        out.figure(&name, &map)?;
    }
    Ok(())
}

/// Writes the core check as data/core-check.csv.
pub fn write_check(reg: &Registry, ids: &MapIds, out: &mut Written) -> Result<(), HostError> {
    let mut csv = String::from(
        "model,amplitude,frequency_hz,rext_ohm,eta_core,eta_reference,difference_pp\n",
    );
    for (m, a, f, r, c, rf) in core_check(reg, ids) {
        let _ = writeln!(
            csv,
            "{},{}",
            model_name(m),
            number::row([a, f, r, c / 100.0, rf / 100.0, c - rf])
        );
    }
    out.data("core-check.csv", &csv)
}
