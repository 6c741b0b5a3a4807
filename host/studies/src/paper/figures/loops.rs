//! The loops in the mechanical and the electrical plane over several cycles (Figs. 5, 6) and
//! the dissipations over f (Fig. 7).

use super::super::cases::{self, PaperCase};
use super::super::rows::dissipation_cases;
use super::super::{LoopId, LoopSpec, Options, Registry, RunId};
use super::Written;
use deg_plot::figure::{Line, LineChart, Panels, Stroke, COLORS};
use deg_sim::error::HostError;
use deg_sim::model::PaperModel;
use deg_sim::number::row;
use deg_sim::record::Sample;
use std::fmt::Write as _;

/// The loop figures' cycle starts, s after the battery's full charge at T/2.
pub const LOOP_STARTS_S: [f64; 4] = [10.0, 50.0, 100.0, 200.0];

/// Handles of the loops (per f) and of the dissipation cases.
#[derive(Clone, Debug, Default)]
pub struct LoopIds {
    loops: Vec<(f64, LoopId)>,
    dissipation: Vec<RunId>,
}

/// Registers the loops at 0.1 and 1 Hz (VC, reference at 1e-8) and the dissipation cases.
pub fn register(reg: &mut Registry, opts: &Options) -> LoopIds {
    let loops = [0.1, 1.0].map(|f| {
        let case = PaperCase {
            frequency_hz: f,
            rtol: 1e-8,
            ..PaperCase::table(PaperModel::Vc)
        };
        let spec = LoopSpec {
            case,
            starts_s: LOOP_STARTS_S.to_vec(),
            samples: 500,
        };
        (f, reg.loops(spec))
    });
    LoopIds {
        loops: loops.to_vec(),
        dissipation: dissipation_cases(opts)
            .into_iter()
            .map(|c| reg.run(c))
            .collect(),
    }
}

/// Draws the loop figures and the dissipation figure with their data.
pub fn draw(reg: &Registry, ids: &LoopIds, out: &mut Written) -> Result<(), HostError> {
    for &(f, id) in &ids.loops {
        draw_loops(reg, f, id, out)?;
    }
    draw_dissipation(reg, &ids.dissipation, out)
}

/// One loop line per cycle start, coloured in turn.
fn line(k: usize, label: String, points: Vec<(f64, f64)>) -> Line {
    Line {
        label,
        points,
        color: COLORS[k % COLORS.len()],
        stroke: Stroke::Solid,
        markers: false,
    }
}

/// The data of one cycle's samples: t_i, t, λ, S1, Q, φC, φRs = Rs·i_Rs.
fn loop_csv(csv: &mut String, ti: f64, cycle: &[Sample], rs: f64) {
    for s in cycle {
        let _ = writeln!(
            csv,
            "{}",
            row([
                ti,
                s.t,
                s.stretch,
                s.stress_1_pa,
                s.charge_c,
                s.phi_c_v,
                rs * s.i_rs_a
            ])
        );
    }
}

/// The loops at `f`: λ–S (kPa) and (φC + φRs)–Q (kV, µC), with the case's own Rs.
fn draw_loops(reg: &Registry, f: f64, id: LoopId, out: &mut Written) -> Result<(), HostError> {
    let spec = reg.loop_spec(id);
    let samples = reg.loop_result(id).map_err(|e| HostError::During {
        part: format!("loops at {f} Hz"),
        source: Box::new(e),
    })?;
    let rs = deg_scenario::case::Case::cosine(&spec.case.settings())?
        .scenario
        .spec
        .circuit
        .rs_ohm;
    let mut csv = String::from("t_i_s,t_s,stretch,stress_1_pa,charge_c,phi_c_v,phi_rs_v\n");
    let (mut mech, mut elec) = (vec![], vec![]);
    for (k, (cycle, &ti)) in samples.iter().zip(&spec.starts_s).enumerate() {
        loop_csv(&mut csv, ti, cycle, rs);
        let label = format!("t_i = {ti} s");
        let stress = cycle.iter().map(|s| (s.stretch, s.stress_1_pa * 1e-3));
        mech.push(line(k, label.clone(), stress.collect()));
        let charge = cycle
            .iter()
            .map(|s| ((s.phi_c_v + rs * s.i_rs_a) * 1e-3, s.charge_c * 1e6));
        elec.push(line(k, label, charge.collect()));
    }
    let name = format!("loops-{}hz", cases::fmt_time(f));
    out.data(&format!("{name}.csv"), &csv)?;
    let panels = Panels {
        title: format!(
            "VC, λo = 3, Λ = 0.5, f = {f} Hz, Rext = 0.1 GΩ: cycles from T/2 + t_i ({})",
            spec.case.engine_label()
        ),
        charts: vec![
            LineChart::fitted(
                "a) mechanical plane",
                "λ [–]",
                false,
                "S1 [kPa]",
                false,
                mech,
            ),
            LineChart::fitted(
                "b) electrical plane",
                "φC + φRs [kV]",
                false,
                "Q [µC]",
                false,
                elec,
            ),
        ],
        grid: (1, 2),
        size: (1500, 650),
    };
    out.figure(&name, &panels)
}

/// D_v and D_Ri per cycle over f.
fn draw_dissipation(reg: &Registry, ids: &[RunId], out: &mut Written) -> Result<(), HostError> {
    let mut csv = String::from("frequency_hz,d_viscous_kj_m3,d_ri_kj_m3\n");
    let (mut dv, mut dri) = (vec![], vec![]);
    for &i in ids {
        let c = reg.case(i);
        if let Ok(r) = reg.result(i) {
            let _ = writeln!(
                csv,
                "{}",
                row([c.frequency_hz, r.metrics.d_viscous, r.metrics.d_ri])
            );
            dv.push((c.frequency_hz, r.metrics.d_viscous));
            dri.push((c.frequency_hz, r.metrics.d_ri));
        }
    }
    out.data("dissipation.csv", &csv)?;
    let marked = |label: &str, points, k: usize| Line {
        label: label.into(),
        points,
        color: COLORS[k],
        stroke: Stroke::Solid,
        markers: true,
    };
    let chart = LineChart::fitted(
        "D_v and D_Ri per cycle after 200 s: VC, λo = 3, Λ = 0.5, Rext = 0.1 GΩ (reference, no-reverse)",
        "f [Hz]",
        true,
        "dissipation per cycle /V0 [kJ/m³]",
        true,
        vec![marked("D_v (viscous)", dv, 0), marked("D_Ri (leakage)", dri, 1)],
    );
    out.figure("dissipation-vs-f", &chart)
}
