//! Per-cycle metrics at the output edge: energies per reference volume in kJ/m³ (the paper's
//! unit), η a fraction; and their table, CSV and JSON forms. Everything upstream is SI (J).

pub use crate::cycle_row::{
    cycles_csv, cycles_csv_header, cycles_table, summary_from_samples, CycleRow,
};
use crate::number::{decimals, number};
use deg_core::Energies;
use serde::Serialize;

/// The names of the metrics, in output order (the JSON keys of `deg cycle`).
pub const KEYS: [&str; 10] = [
    "e_in",
    "e_out",
    "delta_e",
    "e_c",
    "d_diode",
    "d_rs",
    "d_ri",
    "d_viscous",
    "w_mech",
    "eta",
];

/// Symbol, meaning and unit of each metric, as the table prints them.
pub const LABELS: [(&str, &str, &str); 10] = [
    ("E_in", "energy from the battery", "kJ/m³"),
    ("E_out", "energy into the load Rext", "kJ/m³"),
    ("ΔE", "net harvested E_out − E_in", "kJ/m³"),
    ("E_C", "membrane → circuit", "kJ/m³"),
    ("D_D", "diode dissipation", "kJ/m³"),
    ("D_Rs", "electrode dissipation", "kJ/m³"),
    ("D_Ri", "leakage dissipation", "kJ/m³"),
    ("D_v", "viscous dissipation", "kJ/m³"),
    ("W_mech", "mechanical work in", "kJ/m³"),
    ("η", "ΔE/(E_in + W_mech)", "%"),
];

/// The metrics of one cycle or window: energies in kJ/m³ per reference volume V0, η a fraction.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct CycleMetrics {
    /// E_in, kJ/m³.
    pub e_in: f64,
    /// E_out, kJ/m³.
    pub e_out: f64,
    /// ΔE = E_out − E_in, kJ/m³.
    pub delta_e: f64,
    /// E_C, kJ/m³.
    pub e_c: f64,
    /// D_D, kJ/m³.
    pub d_diode: f64,
    /// D_Rs, kJ/m³.
    pub d_rs: f64,
    /// D_Ri, kJ/m³.
    pub d_ri: f64,
    /// D_v, kJ/m³.
    pub d_viscous: f64,
    /// W_mech, kJ/m³.
    pub w_mech: f64,
    /// η = ΔE/(E_in + W_mech), a fraction.
    pub eta: f64,
}

impl CycleMetrics {
    /// From energies in J and the reference volume in m³.
    pub fn from_energies(e: &Energies<f64>, volume_m3: f64) -> Self {
        let k = e.scaled(1e-3 / volume_m3);
        CycleMetrics {
            e_in: k.e_in,
            e_out: k.e_out,
            delta_e: k.delta_e(),
            e_c: k.e_c,
            d_diode: k.d_diode,
            d_rs: k.d_rs,
            d_ri: k.d_ri,
            d_viscous: k.d_viscous,
            w_mech: k.w_mech,
            eta: e.eta(),
        }
    }

    /// The values in [`KEYS`] order.
    pub fn values(&self) -> [f64; 10] {
        [
            self.e_in,
            self.e_out,
            self.delta_e,
            self.e_c,
            self.d_diode,
            self.d_rs,
            self.d_ri,
            self.d_viscous,
            self.w_mech,
            self.eta,
        ]
    }

    /// From values in [`KEYS`] order.
    pub fn from_values(v: [f64; 10]) -> Self {
        CycleMetrics {
            e_in: v[0],
            e_out: v[1],
            delta_e: v[2],
            e_c: v[3],
            d_diode: v[4],
            d_rs: v[5],
            d_ri: v[6],
            d_viscous: v[7],
            w_mech: v[8],
            eta: v[9],
        }
    }

    /// The circuit balance residual ΔE − (E_C − D_D − D_Rs − D_Ri), kJ/m³.
    pub fn circuit_imbalance(&self) -> f64 {
        self.delta_e - (self.e_c - self.d_diode - self.d_rs - self.d_ri)
    }
}

/// One metrics set as a two-line CSV (header of [`KEYS`], values).
pub fn metrics_csv(m: &CycleMetrics) -> String {
    let values: Vec<String> = m.values().iter().map(|&v| number(v)).collect();
    format!("{}\n{}\n", KEYS.join(","), values.join(","))
}

/// The value column of a metrics table: energies with 4 decimals, η in %.
pub fn format_metric(index: usize, value: f64) -> String {
    if index == 9 {
        decimals(value * 100.0, 3)
    } else {
        decimals(value, 4)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn per_volume_and_eta() {
        let e = Energies {
            e_in: 0.02,
            e_out: 0.05,
            w_mech: 0.03,
            ..Energies::default()
        };
        let m = CycleMetrics::from_energies(&e, 1e-5);
        assert!((m.e_in - 2.0).abs() < 1e-12);
        assert!((m.delta_e - 3.0).abs() < 1e-12);
        assert!((m.eta - 0.6).abs() < 1e-12);
        let json = serde_json::to_value(m).unwrap();
        let keys: Vec<&String> = json.as_object().unwrap().keys().collect();
        assert_eq!(keys.len(), 10);
        for k in KEYS {
            assert!(json.get(k).is_some(), "{k}");
        }
        assert_eq!(CycleMetrics::from_values(m.values()), m);
    }
}
