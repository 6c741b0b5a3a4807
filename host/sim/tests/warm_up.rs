//! A core run that wants no cycles warms up without the core's energy accounting; its windows,
//! samples and flag counts are bit-identical to those of the same run accounted throughout
//! (asking for the cycles keeps the accounting on every step). f32 and f64; HYP, VC and VE;
//! equibiaxial and uniaxial; windows at a minimum of the drive and between two.
use deg_core::{Flags, Loading};
use deg_sim::core_run::run;
use deg_sim::engine::Precision;
use deg_sim::model::{ModelSpec, PaperModel};
use deg_sim::progress::Progress;
use deg_sim::request::{Grid, Outcome, Request, StepRange};
use deg_sim::signal::CosineExcitation;

/// Steps per period of the 1 Hz drive, and periods run.
const PERIOD: u64 = 200;
const PERIODS: u64 = 12;

fn outcome(spec: &ModelSpec, start: u64, precision: Precision, cycles: bool) -> Outcome {
    let exc = CosineExcitation::paper(3.0, 0.5, 1.0, 1000.0);
    let request = Request {
        spec,
        excitation: &exc,
        dt_s: 1.0 / PERIOD as f64,
        steps: PERIODS * PERIOD,
        windows: vec![StepRange {
            start,
            end: start + PERIOD,
        }],
        grids: vec![
            Grid {
                start: 0,
                end: PERIODS * PERIOD,
                every: 37,
            },
            Grid {
                start,
                end: start + PERIOD,
                every: 1,
            },
        ],
        cycles,
    };
    run(&request, precision, &Progress::hidden()).unwrap()
}

#[test]
fn windows_after_an_unaccounted_warm_up_are_the_fully_accounted_runs() {
    for model in [PaperModel::Hyp, PaperModel::Vc, PaperModel::Ve] {
        for loading in [Loading::Equibiaxial, Loading::Uniaxial] {
            let mut spec = ModelSpec::paper(model);
            spec.loading = loading;
            for precision in [Precision::F64, Precision::F32] {
                for start in [10 * PERIOD, 10 * PERIOD + 77] {
                    let label = format!("{model:?} {loading:?} {precision:?} from step {start}");
                    let warm = outcome(&spec, start, precision, false);
                    let full = outcome(&spec, start, precision, true);
                    assert!(warm.windows[0].e_out > 0.0, "{label}");
                    assert_eq!(
                        format!("{:?}", warm.windows),
                        format!("{:?}", full.windows),
                        "{label}"
                    );
                    // The warm-up's samples lack only CYCLE_CLOSED (the window's have it too).
                    for (grid, (a, b)) in warm.samples.iter().zip(&full.samples).enumerate() {
                        assert_eq!(a.len(), b.len());
                        for (a, b) in a.iter().zip(b) {
                            let closed = Flags::CYCLE_CLOSED.bits();
                            let mask = if grid == 1 { !0 } else { !closed };
                            assert_eq!(a.flags, b.flags & mask, "{label} at {} s", a.t);
                            let (mut a, mut b) = (a.clone(), b.clone());
                            (a.flags, b.flags) = (0, 0);
                            assert_eq!(format!("{a:?}"), format!("{b:?}"), "{label}");
                        }
                    }
                    assert_eq!(warm.flag_counts, full.flag_counts, "{label}");
                }
            }
        }
    }
}
