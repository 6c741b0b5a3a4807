//! The time-series CSV of `deg run` and `deg replay`: one row per sample, SI units, the unit in
//! each column name. Columns: `t_s, stretch, battery_v, phi_c_v, node_v, charge_c,
//! capacitance_f, i_diode_a, i_rs_a, i_load_a, stress_1_pa, stress_2_pa, lambda_v_1 … lambda_v_N,
//! field_v_per_m, field_ratio, stability_margin, stretch_ratio, flags` (the failure margins of
//! docs/model.md §13, then the core's status bits as an integer: 1 CONDUCTING, 2 FIELD_HIGH, 4 WRINKLING,
//! 8 INPUT_SATURATED, 16 INPUT_INVALID, 32 DIODE_NOT_CONVERGED, 64 VISCOUS_SATURATED,
//! 128 CYCLE_CLOSED; always 0 for the reference).

use crate::number::number;
use crate::record::Sample;
use std::io::{self, Write};

/// The status bits and their names, in bit order.
pub const FLAG_NAMES: [(u16, &str); 8] = [
    (1, "CONDUCTING"),
    (2, "FIELD_HIGH"),
    (4, "WRINKLING"),
    (8, "INPUT_SATURATED"),
    (16, "INPUT_INVALID"),
    (32, "DIODE_NOT_CONVERGED"),
    (64, "VISCOUS_SATURATED"),
    (128, "CYCLE_CLOSED"),
];

/// The state's failure margins after the viscous stretches (docs/model.md §13): |E| in V/m,
/// E/E_B, the stability margin 1 − k_el/k_mech and λ/λ_R, dimensionless.
pub const MARGIN_COLUMNS: [&str; 4] = [
    "field_v_per_m",
    "field_ratio",
    "stability_margin",
    "stretch_ratio",
];

/// The header row for `branches` Maxwell branches.
pub fn header(branches: usize) -> String {
    let mut h = String::from(
        "t_s,stretch,battery_v,phi_c_v,node_v,charge_c,capacitance_f,i_diode_a,i_rs_a,i_load_a,stress_1_pa,stress_2_pa",
    );
    for i in 1..=branches {
        h.push_str(&format!(",lambda_v_{i}"));
    }
    for m in MARGIN_COLUMNS {
        h.push(',');
        h.push_str(m);
    }
    h.push_str(",flags");
    h
}

/// Writes the header and the rows.
pub fn write_csv(out: &mut dyn Write, samples: &[Sample], branches: usize) -> io::Result<()> {
    writeln!(out, "{}", header(branches))?;
    let mut line = String::with_capacity(256);
    for s in samples {
        line.clear();
        for (i, v) in s.columns().enumerate() {
            if i > 0 {
                line.push(',');
            }
            line.push_str(&number(v));
        }
        line.push(',');
        line.push_str(&s.flags.to_string());
        line.push('\n');
        out.write_all(line.as_bytes())?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn header_and_row_agree() {
        let s = Sample {
            t: 1.0,
            viscous_stretch: vec![2.0, 2.1],
            flags: 5,
            ..Sample::default()
        };
        let mut out = Vec::new();
        write_csv(&mut out, &[s], 2).unwrap();
        let text = String::from_utf8(out).unwrap();
        let mut lines = text.lines();
        let h = lines.next().unwrap().split(',').count();
        let row = lines.next().unwrap();
        assert_eq!(row.split(',').count(), h);
        assert!(row.ends_with(",2,2.1,0,0,0,0,5"), "{row}");
    }
}
