//! deg's circuit for ngspice, from a preset's resolved parameters (scripts/ngspice-compare).
//!
//! `cargo run --release --example ngspice_netlist -- netlist PRESET MAX_STEP_S RELTOL DATA`
//! prints the netlist of PRESET's circuit (ngspice's largest step and relative tolerance as
//! given), whose run writes the window [window start, + 1/f] to DATA;
//! `cargo run --release --example ngspice_netlist -- energies PRESET DATA` reads DATA and
//! prints the window's energies as JSON, in kJ/m³ per V0 under deg cycle's keys.

use deg::ngspice::{netlist, window_energies, Transient};
use deg_scenario::case::Case;
use deg_scenario::presets;
use std::process::ExitCode;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match run(&args) {
        Ok(text) => {
            print!("{text}");
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("ngspice_netlist: {e}");
            ExitCode::from(2)
        }
    }
}

fn run(args: &[String]) -> Result<String, String> {
    let case = |name: &str| {
        let settings = presets::load(name).map_err(|e| e.to_string())?;
        Case::cosine(&settings).map_err(|e| e.to_string())
    };
    let real = |s: &str| s.parse::<f64>().map_err(|e| format!("{s}: {e}"));
    match args {
        [mode, preset, max_step, reltol, data] if mode == "netlist" => {
            let case = case(preset)?;
            let sc = &case.scenario;
            let run = Transient::window(
                sc.window_start_s,
                sc.period_s(),
                real(max_step)?,
                real(reltol)?,
            );
            Ok(netlist(
                &case.scenario.spec,
                &case.scenario.drive,
                &run,
                data,
            ))
        }
        [mode, preset, data] if mode == "energies" => {
            let case = case(preset)?;
            let text = std::fs::read_to_string(data).map_err(|e| format!("{data}: {e}"))?;
            let e = window_energies(&case.scenario.spec, &text)?;
            let scale = 1.0e-3 / case.scenario.spec.volume_m3();
            Ok(format!(
                "{{\"e_in\": {:e}, \"e_out\": {:e}, \"e_c\": {:e}, \"d_diode\": {:e}, \"d_rs\": {:e}, \"d_ri\": {:e}, \"points\": {}}}\n",
                e.e_in * scale, e.e_out * scale, e.e_c * scale, e.d_diode * scale,
                e.d_rs * scale, e.d_ri * scale, e.points
            ))
        }
        _ => Err("usage: netlist PRESET MAX_STEP_S RELTOL DATA | energies PRESET DATA".into()),
    }
}
