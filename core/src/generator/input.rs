//! A step's inputs checked before the stages of [`Generator::advance`] run: one chain of
//! comparisons on the usual path; saturation, invalid values and an unusable dt out of line.

use super::Generator;
use crate::flags::Flags;
use crate::output::StepInput;
use crate::real::Real;

/// A step's inputs after the range checks: the step length h (s), the end stretch λ1 and the
/// end battery voltage φo1 (V), and the flags the checks raised.
pub(super) struct Accepted<T> {
    pub(super) h: T,
    pub(super) stretch: T,
    pub(super) battery: T,
    pub(super) flags: Flags,
}

impl<T: Real, const N: usize> Generator<T, N> {
    /// The inputs if they are in range (the usual case: one chain of comparisons); otherwise
    /// clamped or held and flagged, or `None` for a dt that is ≤ 0 or not finite.
    #[inline(always)]
    pub(super) fn accept(&self, input: StepInput<T>) -> Option<Accepted<T>> {
        let o = &self.params.options;
        let StepInput {
            stretch,
            battery_v,
            dt_s,
        } = input;
        // On the bits (the limits are positive and finite: validated at construction), one
        // integer comparison per input; NaN fails each, so it takes the slow path too.
        if dt_s.positive_at_most(o.dt_max_s)
            && stretch.within_positive(o.stretch_min, o.stretch_max)
            && battery_v.abs_at_most(o.battery_max_v)
        {
            Some(Accepted {
                h: dt_s,
                stretch,
                battery: battery_v,
                flags: Flags::NONE,
            })
        } else {
            self.accept_out_of_range(input)
        }
    }

    #[cold]
    #[inline(never)]
    fn accept_out_of_range(&self, input: StepInput<T>) -> Option<Accepted<T>> {
        let o = &self.params.options;
        if !(input.dt_s > T::ZERO && input.dt_s.is_finite()) {
            return None;
        }
        let mut flags = Flags::NONE;
        let h = if input.dt_s > o.dt_max_s {
            flags |= Flags::INPUT_SATURATED;
            o.dt_max_s
        } else {
            input.dt_s
        };
        let (lo, hi) = (o.stretch_min, o.stretch_max);
        let stretch = sanitize(input.stretch, self.kin.stretch, lo, hi, &mut flags);
        let (lo, hi) = (-o.battery_max_v, o.battery_max_v);
        let battery = sanitize(input.battery_v, self.latest.battery_v, lo, hi, &mut flags);
        Some(Accepted {
            h,
            stretch,
            battery,
            flags,
        })
    }

    /// A step with an unusable dt: nothing moves; the last output is flagged INPUT_INVALID.
    #[cold]
    #[inline(never)]
    pub(super) fn reject(&mut self) -> Flags {
        let flags = &mut self.latest.flags;
        *flags = (*flags & !Flags::CYCLE_CLOSED) | Flags::INPUT_INVALID;
        *flags
    }
}

/// `value` clamped to [lo, hi] (flag SATURATED), or `previous` if it is not finite (flag INVALID).
#[inline]
fn sanitize<T: Real>(value: T, previous: T, lo: T, hi: T, flags: &mut Flags) -> T {
    if !value.is_finite() {
        *flags |= Flags::INPUT_INVALID;
        previous
    } else if value < lo || value > hi {
        *flags |= Flags::INPUT_SATURATED;
        value.clamp_to(lo, hi)
    } else {
        value
    }
}
