//! The core run's unfinished cycles, read from the model at the end of the run: the same
//! energies as an energy window over the same steps of a second run, to rounding.

use deg_core::Energies;
use deg_sim::core_run;
use deg_sim::engine::Precision;
use deg_sim::model::{ModelSpec, PaperModel};
use deg_sim::progress::Progress;
use deg_sim::signal::CosineExcitation;
use deg_sim::simulation::{Request, StepRange};

/// The paper's VC drive at 1 Hz (minima at whole seconds after the 0.5 s ramp), cut at
/// 3.3 s: the cycle in progress runs from the minimum at 3 s to the end.
#[test]
fn the_open_cycle_is_the_window_after_the_last_minimum() {
    let spec = ModelSpec::paper(PaperModel::Vc);
    let exc = CosineExcitation::paper(3.0, 0.5, 1.0, 1000.0);
    let steps = 3300;
    for precision in [Precision::F64, Precision::F32] {
        let request = |windows: Vec<StepRange>, cycles: bool| Request {
            spec: &spec,
            excitation: &exc,
            dt_s: 1e-3,
            steps,
            windows,
            grids: vec![],
            cycles,
        };
        let one = core_run::run(&request(vec![], true), precision, &Progress::hidden()).unwrap();
        let open = one.open_cycle.expect("the run ends mid-cycle");
        let last = one.cycles.last().expect("whole cycles closed");
        let start = ((last.start_s + last.duration_s) / 1e-3).round() as u64;
        assert_eq!(
            ((open.start_s / 1e-3).round() as u64, precision),
            (start, precision)
        );
        assert!(
            (open.duration_s - (steps - start) as f64 * 1e-3).abs() < 1e-5,
            "{open:?}"
        );
        let window = StepRange { start, end: steps };
        let two = core_run::run(
            &request(vec![window], false),
            precision,
            &Progress::hidden(),
        );
        let w = two.unwrap().windows[0];
        agree(precision, &open.energies, &w, &last.energies);
        assert!(
            one.head.is_none(),
            "the paper's drive starts at its minimum"
        );
    }
}

/// The open cycle's energies `open` against the window's `w`, J. The window subtracts what the
/// closing cycle (`c`) held at its mark, so it carries that cycle's rounding: 16 ulps of the
/// cycle's and the window's magnitudes.
fn agree(precision: Precision, open: &Energies<f64>, w: &Energies<f64>, c: &Energies<f64>) {
    let eps = match precision {
        Precision::F64 => f64::EPSILON,
        Precision::F32 => f32::EPSILON as f64,
    };
    for (name, a, b, held) in [
        ("e_in", open.e_in, w.e_in, c.e_in),
        ("e_out", open.e_out, w.e_out, c.e_out),
        ("e_c", open.e_c, w.e_c, c.e_c),
        ("w_mech", open.w_mech, w.w_mech, c.w_mech),
        ("d_viscous", open.d_viscous, w.d_viscous, c.d_viscous),
    ] {
        assert!(b.abs() > 0.0, "{name}");
        assert!(
            (a - b).abs() <= 16.0 * eps * (b.abs() + held.abs()),
            "{precision:?} {name}: {a} against the window's {b}"
        );
    }
}
