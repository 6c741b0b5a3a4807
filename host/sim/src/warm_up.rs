//! The steps of a core run whose energies nobody reads, run without the core's energy
//! accounting ([`deg_core::Generator::run_unaccounted`]): the warm-up before a request's first
//! window, when the request wants no cycles (`deg cycle`, `deg paper`'s points).
//!
//! The core's cycle detector restarts where the accounting resumes, and its windows are then
//! bit-identical to a fully accounted run's once it has seen λ fall by the hysteresis below a
//! maximum and rise by it above the next minimum. So the accounting resumes two periods of the
//! drive before the first window, and only for a drive tabulated on the step grid whose swing
//! exceeds twice the hysteresis (a drive without a period is accounted throughout).

use crate::request::Request;
use deg_core::Real;

/// The last step of the unaccounted warm-up (0: none): two periods before the request's first
/// window, within the drive's periodic part. `period` is the tabulated period (first step,
/// steps, the stretch's swing max − min), `hysteresis` the cycle detector's (stretch units).
pub(crate) fn unaccounted_steps<T: Real>(
    request: &Request<'_>,
    period: Option<(u64, u64, T)>,
    hysteresis: T,
) -> u64 {
    if request.cycles {
        return 0;
    }
    let Some(first_window) = request.windows.iter().map(|w| w.start).min() else {
        // No energy is read at all.
        return request.steps;
    };
    match period {
        Some((from, steps, swing)) if swing > hysteresis + hysteresis => first_window
            .checked_sub(steps.saturating_mul(2))
            .filter(|&last| last > from)
            .unwrap_or(0),
        _ => 0,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{ModelSpec, PaperModel};
    use crate::request::StepRange;
    use crate::signal::CosineExcitation;

    #[test]
    fn the_accounting_resumes_two_periods_before_the_first_window() {
        let spec = ModelSpec::paper(PaperModel::Vc);
        let exc = CosineExcitation::paper(3.0, 0.5, 1.0, 1000.0);
        let window = |start| StepRange {
            start,
            end: start + 1000,
        };
        let mut request = Request {
            spec: &spec,
            excitation: &exc,
            dt_s: 1e-3,
            steps: 201_000,
            windows: vec![window(200_000), window(190_000)],
            grids: vec![],
            cycles: false,
        };
        let period = Some((500, 1000, 1.0));
        assert_eq!(unaccounted_steps(&request, period, 0.01), 188_000);
        // Too small a swing, no period, a window too early, cycles wanted: accounted throughout.
        assert_eq!(
            unaccounted_steps(&request, Some((500, 1000, 0.02)), 0.01),
            0
        );
        assert_eq!(unaccounted_steps(&request, None, 0.01), 0);
        request.windows = vec![window(2_400)];
        assert_eq!(unaccounted_steps(&request, period, 0.01), 0);
        request.windows = vec![window(2_600)];
        assert_eq!(unaccounted_steps(&request, period, 0.01), 600);
        request.cycles = true;
        assert_eq!(unaccounted_steps(&request, period, 0.01), 0);
        request.cycles = false;
        request.windows.clear();
        assert_eq!(unaccounted_steps(&request, period, 0.01), 201_000);
    }
}
