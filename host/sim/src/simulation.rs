//! Runs a [`Request`] on either engine: the fixed-step core ([`crate::core_run`]) or the
//! reference solver ([`crate::reference`]).

use crate::core_run;
use crate::engine::{Engine, Precision};
use crate::error::{HostError, ReferenceError};
use crate::progress::Progress;
use crate::reference::{self, ReferenceConfig};
pub use crate::request::{Grid, Outcome, Request, StepRange, MAX_SAMPLES};

/// Runs `request` on `engine` (`precision` applies to the core, `rtol` to the reference).
pub fn run(
    request: &Request<'_>,
    engine: Engine,
    precision: Precision,
    rtol: f64,
    progress: &Progress,
) -> Result<Outcome, HostError> {
    request.check()?;
    match engine {
        Engine::Core => core_run::run(request, precision, progress),
        Engine::Reference => run_reference(request, rtol, progress),
    }
}

/// Runs the reference solver on the request's windows and grid times.
pub fn run_reference(
    request: &Request<'_>,
    rtol: f64,
    progress: &Progress,
) -> Result<Outcome, HostError> {
    request.check()?;
    crate::finite::check_scales(request.spec)?;
    let dt = request.dt_s;
    let mut indices: Vec<u64> = request.grids.iter().flat_map(|g| g.indices()).collect();
    indices.sort_unstable();
    indices.dedup();
    // The reference asks for `..Default::default()`: it may gain fields.
    #[allow(clippy::needless_update)]
    let config = ReferenceConfig {
        rtol,
        t_end: request.steps as f64 * dt,
        windows: request.windows.iter().map(|w| w.times(dt)).collect(),
        sample_times: indices.iter().map(|&k| k as f64 * dt).collect(),
        ..ReferenceConfig::default()
    };
    progress.spin("reference solver");
    let result = reference::simulate(request.spec, request.excitation, &config);
    progress.finish();
    let result = result?;
    if result.samples.len() != indices.len() || result.windows.len() != request.windows.len() {
        return Err(ReferenceError::Shape {
            samples: result.samples.len(),
            windows: result.windows.len(),
            want_samples: indices.len(),
            want_windows: request.windows.len(),
        }
        .into());
    }
    let samples = request
        .grids
        .iter()
        .map(|g| {
            g.indices()
                .map(|k| {
                    let i = indices.binary_search(&k).unwrap_or(0);
                    result.samples[i].clone()
                })
                .collect()
        })
        .collect();
    let outcome = Outcome {
        samples,
        windows: result.windows,
        cycles: vec![],
        head: None,
        open_cycle: None,
        flag_counts: [0; 16],
        steps: result.steps as u64,
    };
    crate::finite::check_outcome(&outcome, request.spec)?;
    crate::balance::check_outcome(&outcome, request.spec, crate::balance::Scheme::Reference)?;
    Ok(outcome)
}
