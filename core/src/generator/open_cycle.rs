//! The model's unfinished cycles, read at the end of a run: the cycle in progress and the
//! stretch before the first detected minimum ([`crate::OpenCycle`]).

use super::Generator;
use crate::cycle::CycleSummary;
use crate::real::Real;

impl<T: Real, const N: usize> Generator<T, N> {
    /// The cycle in progress as a partial summary from its opening minimum (t = 0 before the
    /// first one) to the last step; `None` if no step was taken since that minimum. Not a whole
    /// cycle: its η is not eq. (41)'s. Totalled when read; the step keeps nothing for it.
    pub fn open_cycle(&self) -> Option<CycleSummary<T>> {
        let open = self.cycles.open_cycle();
        (!open.is_empty()).then(|| open.summary(self.time_s()))
    }

    /// The stretch before the first detected minimum as a partial summary, once that minimum is
    /// found; `None` before it and when the model started at a minimum.
    pub fn head_cycle(&self) -> Option<CycleSummary<T>> {
        self.cycles.head().copied()
    }
}

#[cfg(test)]
mod tests {
    use crate::{Flags, Generator, InitialState, Params, StepInput};

    /// λ = 3 + 0.5 cos 2πt at 1 Hz for 2.3 s on model VC: the head (to the minimum at 0.5 s),
    /// the cycles closed since and the open cycle partition the run, in time and in energy.
    #[test]
    fn head_cycles_and_open_cycle_partition_the_run() {
        let stretch = |t: f64| 3.0 + 0.5 * libm::cos(2.0 * core::f64::consts::PI * t);
        let mut initial = InitialState::relaxed(stretch(0.0));
        initial.battery_v = 1000.0;
        let mut g = Generator::new(Params::<f64, 1>::paper_vc(), initial).unwrap();
        let mut closed = [0.0f64; 3];
        let mut duration = 0.0;
        for k in 1..=2300u32 {
            let t = k as f64 * 1e-3;
            let input = StepInput {
                stretch: stretch(t),
                battery_v: 1000.0,
                dt_s: 1e-3,
            };
            if g.advance(input).contains(Flags::CYCLE_CLOSED) {
                let c = g.cycles().last().unwrap();
                closed[0] += c.energies.e_in;
                closed[1] += c.energies.e_out;
                closed[2] += c.energies.w_mech;
                duration += c.duration_s;
            }
        }
        let head = g.head_cycle().expect("the run starts at a maximum");
        let open = g.open_cycle().expect("the run ends mid-cycle");
        assert!((head.duration_s - 0.5).abs() < 1e-9, "{head:?}");
        assert!((open.start_s - 1.5).abs() < 1e-9, "{open:?}");
        let whole = head.duration_s + duration + open.duration_s;
        assert!(
            (whole - g.time_s()).abs() < 1e-12,
            "{whole} s against {} s",
            g.time_s()
        );
        let w = g.window();
        for (part, (sum, all)) in [
            (head.energies.e_in + open.energies.e_in, (closed[0], w.e_in)),
            (
                head.energies.e_out + open.energies.e_out,
                (closed[1], w.e_out),
            ),
            (
                head.energies.w_mech + open.energies.w_mech,
                (closed[2], w.w_mech),
            ),
        ] {
            assert!(all.abs() > 0.0);
            assert!(
                ((part + sum) - all).abs() <= 1e-12 * all.abs(),
                "{part} + {sum} against {all}"
            );
        }
    }
}
