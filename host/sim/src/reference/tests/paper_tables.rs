//! The paper's tables (docs/model.md §8) as the reference computes them, against the paper
//! and the core; `report` prints them with timings.

use super::*;

#[test]
fn reproduces_table_cycle_performance_amplitude() {
    // docs/model.md §8, VC, λo = 3, f = 1 Hz, Rext = 0.1 GΩ, no-reverse diode: E_in, E_out within
    // 0.3 %.
    let spec = paper_spec(PaperModel::Vc, DiodeLaw::NoReverse);
    for (amplitude, e_in, e_out) in [
        (0.1, 1.067, 1.142),
        (0.25, 1.303, 1.771),
        (0.5, 1.906, 4.362),
    ] {
        let r = paper_run(&spec, 3.0, amplitude, 1.0, 1e-8);
        let e = per_volume(&spec, &r.windows[0]);
        assert!(
            rel(e.e_in, e_in) <= 3e-3,
            "Λ = {amplitude}: E_in {} vs {e_in}",
            e.e_in
        );
        assert!(
            rel(e.e_out, e_out) <= 3e-3,
            "Λ = {amplitude}: E_out {} vs {e_out}",
            e.e_out
        );
    }
}

#[test]
fn reproduces_table_cycle_performance_hyperelasticity_at_1hz() {
    // docs/model.md §8.1: deg's f = 1 Hz HYP/VC rows are within 0.05 % of Table 3, VE within
    // 0.33 %; the bounds leave room for the reference's tolerance and the printed digits.
    for (model, delta_e, w_mech, eta, tol) in [
        (PaperModel::Hyp, 2.456, 2.482, 55.95, 1e-3),
        (PaperModel::Vc, 2.456, 2.645, 53.94, 1e-3),
        (PaperModel::Ve, 1.661, 2.032, 44.32, 1e-2),
    ] {
        let spec = paper_spec(model, DiodeLaw::NoReverse);
        let r = paper_run(&spec, 3.0, 0.5, 1.0, 1e-8);
        let e = per_volume(&spec, &r.windows[0]);
        assert!(
            rel(e.delta_e(), delta_e) <= tol,
            "{model:?} dE {}",
            e.delta_e()
        );
        assert!(rel(e.w_mech, w_mech) <= tol, "{model:?} W {}", e.w_mech);
        assert!(
            rel(100.0 * e.eta(), eta) <= tol,
            "{model:?} eta {}",
            e.eta()
        );
    }
}

#[test]
fn agrees_with_the_core_on_the_paper_case() {
    // The core's values for the window [200, 201] s (kJ/m³; deg-core's paper_cycle example,
    // f64, no-reverse diode), to 1e-4.
    for (model, delta_e, w_mech, e_in, e_out) in [
        (PaperModel::Hyp, 2.45679, 2.48207, None, None),
        (PaperModel::Vc, 2.45679, 2.64526, None, None),
        (
            PaperModel::Ve,
            1.66193,
            2.03867,
            Some(1.70905),
            Some(3.37098),
        ),
    ] {
        let spec = paper_spec(model, DiodeLaw::NoReverse);
        let r = paper_run(&spec, 3.0, 0.5, 1.0, 1e-8);
        let e = per_volume(&spec, &r.windows[0]);
        assert!(
            rel(e.delta_e(), delta_e) <= 1e-4,
            "{model:?} dE {}",
            e.delta_e()
        );
        assert!(rel(e.w_mech, w_mech) <= 1e-4, "{model:?} W {}", e.w_mech);
        if let (Some(a), Some(b)) = (e_in, e_out) {
            assert!(rel(e.e_in, a) <= 1e-4, "{model:?} E_in {}", e.e_in);
            assert!(rel(e.e_out, b) <= 1e-4, "{model:?} E_out {}", e.e_out);
        }
    }
}

#[test]
fn no_reverse_law_matches_the_paper_at_0_1_hz_and_shockley_does_not() {
    // docs/model.md §4: with the Shockley "−1" ΔE at 0.1 Hz comes out about 2 % low.
    let table = 1.763;
    let no_reverse = paper_run(
        &paper_spec(PaperModel::Hyp, DiodeLaw::NoReverse),
        3.0,
        0.5,
        0.1,
        1e-8,
    );
    let shockley = paper_run(
        &paper_spec(PaperModel::Hyp, DiodeLaw::Shockley),
        3.0,
        0.5,
        0.1,
        1e-8,
    );
    let spec = paper_spec(PaperModel::Hyp, DiodeLaw::NoReverse);
    let nr = per_volume(&spec, &no_reverse.windows[0]).delta_e();
    let sh = per_volume(&spec, &shockley.windows[0]).delta_e();
    assert!(rel(nr, table) <= 1e-2, "no-reverse dE {nr}");
    let low = (table - sh) / table;
    assert!((0.01..0.04).contains(&low), "Shockley dE {sh}: {low:e} low");
}

/// Prints the paper's tables as the reference computes them, and timings:
/// `cargo test -p deg-sim --release --lib reference::tests::paper_tables::report -- --ignored
/// --nocapture`.
#[test]
#[ignore]
fn report() {
    report_timings();
    report_table_5();
    report_table_3();
    report_equal_capacitance();
}

/// The CPU and wall time of the 201 s paper run, best of 5.
fn report_timings() {
    // This thread's CPU time in ns (Linux), so that a loaded machine does not inflate it.
    let cpu_ns = || -> u64 {
        std::fs::read_to_string("/proc/thread-self/schedstat")
            .ok()
            .and_then(|s| s.split_whitespace().next()?.parse().ok())
            .unwrap_or(0)
    };
    let best_of = |n: usize, f: &dyn Fn() -> ReferenceResult| {
        let mut best = (std::time::Duration::MAX, u64::MAX);
        let mut r = None;
        for _ in 0..n {
            let (t0, c0) = (std::time::Instant::now(), cpu_ns());
            r = Some(f());
            best.0 = best.0.min(t0.elapsed());
            best.1 = best.1.min(cpu_ns() - c0);
        }
        (
            format!("wall {:?}, cpu {:.1} ms", best.0, best.1 as f64 * 1e-6),
            r.unwrap(),
        )
    };
    eprintln!("201 s paper run (1 Hz, window [200, 201]), best of 5:");
    for model in [PaperModel::Hyp, PaperModel::Vc, PaperModel::Ve] {
        let spec = paper_spec(model, DiodeLaw::NoReverse);
        for rtol in [1e-8, 1e-10] {
            let (t, r) = best_of(5, &|| paper_run(&spec, 3.0, 0.5, 1.0, rtol));
            eprintln!("  {model:?} rtol {rtol:e}: {t}, {:?}", r.statistics);
        }
    }
}

/// Table 5 as the reference computes it.
fn report_table_5() {
    eprintln!("Table 5 (VC, f = 1 Hz, NoReverse), kJ/m3:");
    let spec = paper_spec(PaperModel::Vc, DiodeLaw::NoReverse);
    for (amplitude, e_in, e_out) in [
        (0.1, 1.067, 1.142),
        (0.25, 1.303, 1.771),
        (0.5, 1.906, 4.362),
    ] {
        let e = per_volume(
            &spec,
            &paper_run(&spec, 3.0, amplitude, 1.0, 1e-10).windows[0],
        );
        eprintln!(
            "  {amplitude}: E_in {:.5} ({e_in}, {:+.3} %) E_out {:.5} ({e_out}, {:+.3} %) dE {:.5} W {:.5} eta {:.3} %",
            e.e_in,
            100.0 * (e.e_in - e_in) / e_in,
            e.e_out,
            100.0 * (e.e_out - e_out) / e_out,
            e.delta_e(),
            e.w_mech,
            100.0 * e.eta()
        );
    }
}

/// Table 3 as the reference computes it, with both diode laws.
fn report_table_3() {
    eprintln!("Table 3, kJ/m3 (paper dE, W, eta):");
    let table = [
        (PaperModel::Hyp, 0.1, 1.763, 1.792, 13.48),
        (PaperModel::Hyp, 1.0, 2.456, 2.482, 55.95),
        (PaperModel::Vc, 0.1, 1.763, 3.419, 11.99),
        (PaperModel::Vc, 1.0, 2.456, 2.645, 53.94),
        (PaperModel::Ve, 0.1, 0.374, 2.068, 3.01),
        (PaperModel::Ve, 1.0, 1.661, 2.032, 44.32),
    ];
    for law in [DiodeLaw::NoReverse, DiodeLaw::Shockley] {
        for (model, f, d, w, eta) in table {
            let spec = paper_spec(model, law);
            let e = per_volume(&spec, &paper_run(&spec, 3.0, 0.5, f, 1e-10).windows[0]);
            eprintln!(
                "  {law:?} {model:?} {f} Hz: dE {:.4} ({d}, {:+.2} %) W {:.4} ({w}, {:+.2} %) eta {:.3} % ({eta}) E_in {:.4} E_out {:.4}",
                e.delta_e(),
                100.0 * (e.delta_e() - d) / d,
                e.w_mech,
                100.0 * (e.w_mech - w) / w,
                100.0 * e.eta(),
                e.e_in,
                e.e_out
            );
        }
    }
}

/// The equal-capacitance efficiencies as the reference computes them.
fn report_equal_capacitance() {
    eprintln!("Equal capacitance change, HYP, Rext = 1 GOhm, f = 1 Hz (text: 15.16 %, 13.04 %):");
    for (loading, mean, amplitude) in [
        (Loading::Equibiaxial, 1.8, 0.1),
        (Loading::Uniaxial, 10.621, 2.34),
    ] {
        for law in [DiodeLaw::NoReverse, DiodeLaw::Shockley] {
            let mut spec = paper_spec(PaperModel::Hyp, law);
            spec.loading = loading;
            spec.circuit.rext_ohm = 1e9;
            let e = per_volume(
                &spec,
                &paper_run(&spec, mean, amplitude, 1.0, 1e-10).windows[0],
            );
            eprintln!("  {loading:?} {law:?}: eta {:.3} %", 100.0 * e.eta());
        }
    }
}
