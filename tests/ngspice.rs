//! deg's circuit against ngspice, an independent circuit simulator (docs/validation.md,
//! "ngspice"): the paper's cycle [200, 201] s of `deg cycle --preset cycle-hyp-1hz` (and of
//! cycle-ve-1hz, whose permittivity depends on the imposed stretch only), E_in, E_out, E_C and
//! the three dissipations, from deg's parameters written as a netlist
//! (`deg::ngspice::netlist`).
//!
//! Needs `ngspice` on the PATH (Debian's package; .ci/run installs it): without it the test
//! fails, it does not skip.
//!
//! The tolerance is derived, not fitted. Both sides are second-order schemes at the step
//! h = 1 ms (deg: BDF2 and trapezoidal energies, docs/model.md §10; ngspice: trapezoidal
//! integration with its step bounded by TMAX = h and RELTOL = 1e-10). A second-order error at
//! h is (4/3)·|X(h) − X(h/2)| in the asymptotic range; this test allows 2·|X(h) − X(h/2)|
//! for each side, the first-order Richardson bound, because the diode switching inside a step
//! lowers the observed order (1.8 for deg's E_C from 1000, 2000 and 4000 steps per cycle,
//! docs/model.md §10.8). deg at h is compared with ngspice at h/2:
//! |X_deg(h) − X_ng(h/2)| ≤ 2·|X_deg(h) − X_deg(h/2)| + 2·|X_ng(h) − X_ng(h/2)| + RELTOL·|X|.

use deg::ngspice::{netlist, window_energies, Transient, WindowEnergies};
use deg_scenario::case::Case;
use deg_scenario::presets;
use deg_scenario::registry::RunField;
use deg_scenario::settings::Origin;
use deg_sim::progress::Progress;
use std::path::PathBuf;
use std::process::{Command, Stdio};

/// ngspice's relative tolerance.
const RELTOL: f64 = 1.0e-10;

/// The six window energies of docs/model.md §6.1, J, in a fixed order.
type Six = [(&'static str, f64); 6];

fn ngspice_six(e: &WindowEnergies) -> Six {
    [
        ("e_in", e.e_in),
        ("e_out", e.e_out),
        ("e_c", e.e_c),
        ("d_diode", e.d_diode),
        ("d_rs", e.d_rs),
        ("d_ri", e.d_ri),
    ]
}

fn case(preset: &str, steps_per_cycle: u32) -> Case {
    let mut settings = presets::load(preset).expect("a built-in preset");
    settings.set(
        RunField::StepsPerCycle,
        steps_per_cycle,
        Origin::Flag("--steps-per-cycle"),
    );
    Case::cosine(&settings).expect("a valid case")
}

/// deg's core on `preset` at `steps_per_cycle`, the window's energies, J (`deg cycle`'s run).
fn deg_six(preset: &str, steps_per_cycle: u32) -> Six {
    let outcome = case(preset, steps_per_cycle)
        .run_window(&Progress::hidden())
        .expect("the run");
    let e = &outcome.windows[0];
    [
        ("e_in", e.e_in),
        ("e_out", e.e_out),
        ("e_c", e.e_c),
        ("d_diode", e.d_diode),
        ("d_rs", e.d_rs),
        ("d_ri", e.d_ri),
    ]
}

/// ngspice on `preset`'s netlist with its step bounded by `max_step_s`, the window's energies.
fn ngspice_run(preset: &str, max_step_s: f64) -> WindowEnergies {
    let case = case(preset, 1000);
    let sc = &case.scenario;
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"));
    let stem = format!("ngspice-{preset}-{max_step_s:e}-{}", std::process::id());
    let (cir, data) = (
        dir.join(format!("{stem}.cir")),
        dir.join(format!("{stem}.dat")),
    );
    let run = Transient::window(sc.window_start_s, sc.period_s(), max_step_s, RELTOL);
    let text = netlist(
        &sc.spec,
        &sc.drive,
        &run,
        data.to_str().expect("UTF-8 path"),
    );
    std::fs::write(&cir, text).expect("write the netlist");
    let out = Command::new("ngspice")
        .arg("-b")
        .arg(&cir)
        .stdin(Stdio::null())
        .output()
        .unwrap_or_else(|e| {
            panic!("cannot run ngspice ({e}): install it (Debian: apt-get install ngspice)")
        });
    assert!(
        out.status.success(),
        "ngspice failed ({}):\n{}\n{}",
        out.status,
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    let table = std::fs::read_to_string(&data).expect("ngspice's data");
    let _ = std::fs::remove_file(&cir);
    let _ = std::fs::remove_file(&data);
    window_energies(&sc.spec, &table).expect("ngspice's table")
}

fn agrees_with_ngspice(preset: &str) {
    let h = case(preset, 1000).dt_s();
    let (deg_h, deg_half) = (deg_six(preset, 1000), deg_six(preset, 2000));
    let ng_h = ngspice_run(preset, h);
    let ng_half = ngspice_run(preset, h / 2.0);
    assert!(
        ng_half.points > 1500,
        "ngspice saved {} points",
        ng_half.points
    );
    let (ng_h, ng_half) = (ngspice_six(&ng_h), ngspice_six(&ng_half));
    let mut failures = Vec::new();
    for k in 0..6 {
        let (name, d) = deg_h[k];
        let n = ng_half[k].1;
        let tol = 2.0 * (d - deg_half[k].1).abs() + 2.0 * (ng_h[k].1 - n).abs() + RELTOL * n.abs();
        let diff = (d - n).abs();
        println!(
            "{preset} {name}: deg {d:.10e} J, ngspice {n:.10e} J, |diff| {diff:.2e} ({:.2e} relative), tolerance {tol:.2e} ({:.2} of it used)",
            diff / n.abs(),
            diff / tol
        );
        if diff > tol {
            failures.push(format!("{name}: |{d:e} − {n:e}| = {diff:e} > {tol:e}"));
        }
    }
    assert!(failures.is_empty(), "{preset}: {}", failures.join("; "));
}

/// The paper's HYP case, as `deg cycle --preset cycle-hyp-1hz` runs it.
#[test]
fn hyp_cycle_agrees_with_ngspice() {
    agrees_with_ngspice("cycle-hyp-1hz");
}

/// VE: the permittivity of eq. (32) at the imposed stretch, as a behavioural expression.
#[test]
fn ve_cycle_agrees_with_ngspice() {
    agrees_with_ngspice("cycle-ve-1hz");
}
