//! The paper's circuit as an ngspice netlist, written from deg's own parameters, and the
//! window energies read back from ngspice's output: an independent check of the circuit
//! (docs/validation.md, "ngspice").
//!
//! The circuit is docs/model.md §4.1's: the battery φo(t) (its ramp, eq. (3), as a PWL
//! source), the diode (eq. (4) as a behavioural current source, so that the law, Is, n and vT
//! are deg's exactly and ngspice adds no GMIN or series resistance of its own), the load Rext
//! from the node to ground, and the generator branch Rs → membrane, the membrane being Ri in
//! parallel with the capacitor C(λ(t)). The capacitor is charge-controlled (§4.4): a node `q`
//! holds the plate charge as the voltage of a fixed capacitor C_ref fed with the membrane's
//! current (i = dQ/dt), and the membrane's voltage is a behavioural source φC = Q/C(t), with
//! λ(t) the prescribed stretch (eq. (33)). Since λ(t) is imposed, the circuit alone decides the
//! electrical energies of §6.1.

use deg_core::{DiodeLaw, Loading, Permittivity, VACUUM_PERMITTIVITY};
use deg_sim::signal::CosineExcitation;
use deg_sim::ModelSpec;
use std::fmt::Write as _;

/// ngspice's transient settings for the netlist.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Transient {
    /// Largest time step (ngspice's TMAX), s.
    pub max_step_s: f64,
    /// Relative tolerance of the Newton and truncation-error tests (ngspice's RELTOL).
    pub reltol: f64,
    /// Start of the saved window, s (ngspice's TSTART).
    pub window_start_s: f64,
    /// End of the run and of the window, s (ngspice's TSTOP).
    pub stop_s: f64,
}

impl Transient {
    /// A run to the end of the window [window_start_s, window_start_s + period_s], saving the
    /// window only.
    pub fn window(window_start_s: f64, period_s: f64, max_step_s: f64, reltol: f64) -> Self {
        Transient {
            max_step_s,
            reltol,
            window_start_s,
            stop_s: window_start_s + period_s,
        }
    }
}

/// Absolute current tolerance, A: far below the circuit's smallest current of interest
/// (φC/Ri ≈ 30 nA).
const ABSTOL_A: f64 = 1.0e-15;
/// Absolute voltage tolerance, V (the node voltages are kilovolts).
const VNTOL_V: f64 = 1.0e-9;
/// Absolute charge tolerance of the truncation-error test, C (the plate charge is ~50 µC).
const CHGTOL_C: f64 = 1.0e-20;

/// The netlist of `spec`'s circuit driven by `drive`, writing the window's node voltages and
/// branch currents to `data_path` (columns: time, v(bat), i(vd), v(n), v(m), i(vq)).
pub fn netlist(
    spec: &ModelSpec,
    drive: &CosineExcitation,
    run: &Transient,
    data_path: &str,
) -> String {
    let c = &spec.circuit;
    let d = &c.diode;
    let nvt = d.ideality * d.thermal_voltage_v;
    let reverse = match d.law {
        DiodeLaw::Shockley => "-1",
        DiodeLaw::NoReverse => "",
    };
    let mut s = String::new();
    let w = &mut s;
    let _ = writeln!(
        w,
        "* deg: the paper's circuit (docs/model.md section 4), written by deg"
    );
    let _ = writeln!(w, "Vbat bat 0 PWL({})", battery_pwl(drive, run));
    let _ = writeln!(w, "Vd bat a 0");
    let _ = writeln!(
        w,
        "Bd a n I = {:e}*(exp(v(a,n)/{:e}){reverse})",
        d.saturation_current_a, nvt
    );
    let _ = writeln!(w, "Rext n 0 {:e}", c.rext_ohm);
    let _ = writeln!(w, "Rs n m {:e}", c.rs_ohm);
    let _ = writeln!(w, "Ri m 0 {:e}", c.ri_ohm);
    let _ = writeln!(w, "Vq m c 0");
    let omega = 2.0 * core::f64::consts::PI * drive.frequency_hz;
    let _ = writeln!(
        w,
        "Blam lam 0 V = {:e}-{:e}*cos({:e}*time)",
        drive.mean, drive.amplitude, omega
    );
    let c_ref = capacitance_scale(spec);
    let _ = writeln!(w, "Bc c 0 V = v(q)/({})", capacitance(spec));
    let _ = writeln!(w, "Bq 0 q I = i(Vq)");
    let _ = writeln!(w, "Cq q 0 {c_ref:e}");
    let _ = writeln!(
        w,
        ".options reltol={:e} abstol={ABSTOL_A:e} vntol={VNTOL_V:e} chgtol={CHGTOL_C:e}",
        run.reltol
    );
    let _ = writeln!(
        w,
        ".control\nset numdgt=15\nset wr_singlescale\nset wr_vecnames"
    );
    let _ = writeln!(
        w,
        "tran {0:e} {1:e} {2:e} {0:e} uic",
        run.max_step_s, run.stop_s, run.window_start_s
    );
    let _ = writeln!(w, "wrdata {data_path} v(bat) i(vd) v(n) v(m) i(vq)");
    let _ = writeln!(w, "quit 0\n.endc\n.end");
    s
}

/// The battery of eq. (3) as PWL points: 0 V at t = 0, φo from the ramp's end on, with
/// breakpoints at the window's ends so that ngspice steps onto them.
fn battery_pwl(drive: &CosineExcitation, run: &Transient) -> String {
    let v = drive.battery_v;
    let mut points: Vec<(f64, f64)> = if drive.ramp_s > 0.0 {
        vec![(0.0, 0.0), (drive.ramp_s, v)]
    } else {
        vec![(0.0, v)]
    };
    for t in [run.window_start_s, run.stop_s] {
        if t > points[points.len() - 1].0 {
            points.push((t, v));
        }
    }
    points
        .iter()
        .map(|(t, v)| format!("{t:e} {v:e}"))
        .collect::<Vec<_>>()
        .join(" ")
}

/// C_ref = ε0 L0²/H0, F: the scale of the charge node (v(q) = Q/C_ref, kilovolts).
fn capacitance_scale(spec: &ModelSpec) -> f64 {
    let g = &spec.geometry;
    VACUUM_PERMITTIVITY * g.side_m * g.side_m / g.thickness_m
}

/// C(λ)/C_ref = ε_r(I1) · λ1λ2/λ3 as an expression in the stretch node `lam`
/// (docs/model.md §3.3, §2.2, §2.3; ε_r of §3.1 or eq. (32)).
fn capacitance(spec: &ModelSpec) -> String {
    let (geometric, i1) = match spec.loading {
        Loading::Equibiaxial => (
            "v(lam)*v(lam)*v(lam)*v(lam)",
            "(2*v(lam)*v(lam)+1/(v(lam)*v(lam)*v(lam)*v(lam)))",
        ),
        Loading::Uniaxial => ("v(lam)", "(v(lam)*v(lam)+2/v(lam))"),
    };
    let relative = match spec.permittivity {
        Permittivity::Constant { relative } => format!("{relative:e}"),
        Permittivity::Electrostrictive { a, alpha } => format!(
            "{a:e}/({:e}+{:e}*atan({:e}+{:e}*({i1}-3)))",
            alpha[0], alpha[1], alpha[2], alpha[3]
        ),
    };
    format!("{relative}*{geometric}")
}

/// The electrical energies of docs/model.md §6.1 over ngspice's saved window, J, each power
/// integrated by the trapezoidal rule on ngspice's own time points.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct WindowEnergies {
    /// E_in = ∫ i_D φo dt.
    pub e_in: f64,
    /// E_out = ∫ v_N²/Rext dt.
    pub e_out: f64,
    /// E_C = −∫ φC dQ/dt dt.
    pub e_c: f64,
    /// D_D = ∫ i_D φD dt.
    pub d_diode: f64,
    /// D_Rs = ∫ i_Rs² Rs dt.
    pub d_rs: f64,
    /// D_Ri = ∫ φC²/Ri dt.
    pub d_ri: f64,
    /// Time points in the window.
    pub points: usize,
}

/// Reads `wrdata`'s table (a header line, then time and the five columns of [`netlist`]) and
/// integrates the window's powers.
pub fn window_energies(spec: &ModelSpec, data: &str) -> Result<WindowEnergies, String> {
    let c = &spec.circuit;
    let powers = |r: &[f64; 6]| {
        let [_, bat, i_d, n, m, i_q] = *r;
        [
            bat * i_d,
            n * n / c.rext_ohm,
            -m * i_q,
            (bat - n) * i_d,
            (n - m) * (n - m) / c.rs_ohm,
            m * m / c.ri_ohm,
        ]
    };
    let mut sums = [0.0f64; 6];
    let mut last: Option<[f64; 6]> = None;
    let mut points = 0;
    for (k, line) in data.lines().enumerate().skip(1) {
        let row = parse_row(line).ok_or_else(|| format!("ngspice data line {}: {line}", k + 1))?;
        if let Some(prev) = last {
            let (p0, p1, h) = (powers(&prev), powers(&row), row[0] - prev[0]);
            for (sum, (a, b)) in sums.iter_mut().zip(p0.iter().zip(p1.iter())) {
                *sum += 0.5 * h * (a + b);
            }
        }
        last = Some(row);
        points += 1;
    }
    let [e_in, e_out, e_c, d_diode, d_rs, d_ri] = sums;
    Ok(WindowEnergies {
        e_in,
        e_out,
        e_c,
        d_diode,
        d_rs,
        d_ri,
        points,
    })
}

fn parse_row(line: &str) -> Option<[f64; 6]> {
    let mut row = [0.0; 6];
    let mut fields = line.split_whitespace();
    for x in row.iter_mut() {
        *x = fields.next()?.parse().ok()?;
    }
    fields.next().is_none().then_some(row)
}
