//! The high-accuracy reference: an adaptive implicit f64 solver (diffsol) of MODEL.md §4–6,
//! independent of the core's time stepping, diode table and Newton iteration.
//!
//! INTERFACE STUB: the reference-solver work fills this in; the signatures below are the
//! contract the rest of the host codes against.

use crate::error::HostError;
use crate::model::ModelSpec;
use crate::record::Sample;
use crate::signal::Excitation;
use deg_core::Energies;

/// Tolerances and what to report.
#[derive(Clone, Debug, PartialEq)]
pub struct ReferenceConfig {
    /// Relative tolerance of the adaptive solver (default 1e-8).
    pub rtol: f64,
    /// Integrate from t = 0 to `t_end`, s.
    pub t_end: f64,
    /// Energy windows [start, end] in s (each inside [0, t_end]); the solver stops exactly at
    /// their ends.
    pub windows: Vec<(f64, f64)>,
    /// Times (ascending, in [0, t_end]) at which to report the state.
    pub sample_times: Vec<f64>,
}

impl Default for ReferenceConfig {
    fn default() -> Self {
        ReferenceConfig {
            rtol: 1e-8,
            t_end: 0.0,
            windows: vec![],
            sample_times: vec![],
        }
    }
}

/// What the reference computed.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ReferenceResult {
    /// Energies of each window of the config, J, in the order given.
    pub windows: Vec<Energies<f64>>,
    /// The state at each sample time.
    pub samples: Vec<Sample>,
    /// Accepted solver steps.
    pub steps: usize,
}

/// Integrates the model from the relaxed, uncharged state λv(0) = λ(0), Q(0) = 0.
pub fn simulate(
    spec: &ModelSpec,
    excitation: &dyn Excitation,
    config: &ReferenceConfig,
) -> Result<ReferenceResult, HostError> {
    let _ = (spec, excitation, config);
    Err(HostError::Runtime("the reference solver is not built yet".into()))
}
