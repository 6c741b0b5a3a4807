//! One sample of a run's time series, the same for both engines (SI units).

/// The state at one time, as written by `deg run` and compared by `deg compare`.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Sample {
    /// Time, s.
    pub t: f64,
    /// Stretch λ.
    pub stretch: f64,
    /// Battery voltage φo, V.
    pub battery_v: f64,
    /// Membrane voltage φC, V.
    pub phi_c_v: f64,
    /// Node (load) voltage v_N, V.
    pub node_v: f64,
    /// Charge Q, C.
    pub charge_c: f64,
    /// Capacitance C, F.
    pub capacitance_f: f64,
    /// Diode current i_D, A.
    pub i_diode_a: f64,
    /// Load current, A.
    pub i_load_a: f64,
    /// Current through Rs, A.
    pub i_rs_a: f64,
    /// Nominal stress S1, Pa.
    pub stress_1_pa: f64,
    /// Nominal stress S2, Pa.
    pub stress_2_pa: f64,
    /// Viscous stretch of each branch.
    pub viscous_stretch: Vec<f64>,
    /// The state's margin to each failure mode (docs/model.md §13): the core's own, or the
    /// reference's from its states with the core's formulas.
    pub margins: deg_core::Margins<f64>,
    /// The core's status bits (for the reference: the failure flags of its margins only).
    pub flags: u16,
}

impl Sample {
    /// The real columns of `deg run`'s time series in their order (t_s … stress_2_pa, then
    /// lambda_v_1..N, then the state's failure margins field_v_per_m, field_ratio,
    /// stability_margin, stretch_ratio; [`crate::timeseries::header`] names them): one list for the CSV and the
    /// Python binding's arrays.
    pub fn columns(&self) -> impl Iterator<Item = f64> + '_ {
        [
            self.t,
            self.stretch,
            self.battery_v,
            self.phi_c_v,
            self.node_v,
            self.charge_c,
            self.capacitance_f,
            self.i_diode_a,
            self.i_rs_a,
            self.i_load_a,
            self.stress_1_pa,
            self.stress_2_pa,
        ]
        .into_iter()
        .chain(self.viscous_stretch.iter().copied())
        .chain([
            self.margins.field_v_per_m,
            self.margins.field_ratio,
            self.margins.stability_margin,
            self.margins.stretch_ratio,
        ])
    }
}
