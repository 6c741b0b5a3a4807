//! A round trip: the paper's cosine case sampled into a trace (every 2 ms, twice the core's
//! step, so the PCHIP interpolant is exercised between samples) replays to the same cycle
//! metrics as the cosine case itself, within 1e-4 relative, on the cycle [10, 11] s.
mod support;

use support::deg_json as deg;

#[test]
fn sampled_cosine_replays_to_the_cosine_metrics() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("cosine.csv");
    let mut text = String::from("time_s,stretch\n");
    for k in 0..=6000 {
        let t = k as f64 * 0.002;
        let stretch = 3.0 - 0.5 * (std::f64::consts::TAU * t).cos();
        text.push_str(&format!("{t:.17e},{stretch:.17e}\n"));
    }
    std::fs::write(&path, text).unwrap();
    let replay = deg(&[
        "replay",
        path.to_str().unwrap(),
        "--dt",
        "1m",
        "--format",
        "json",
        "-q",
    ]);
    let cycle = replay
        .as_array()
        .unwrap()
        .iter()
        .find(|c| (c["start_s"].as_f64().unwrap() - 10.0).abs() < 1e-9)
        .expect("a cycle starting at 10 s");
    let cosine = deg(&["cycle", "--window-start", "10", "--format", "json", "-q"]);
    // A cycle row's η is on the energy the cycle consumed, ΔE/(E_in + W_mech − ΔU) with
    // ΔU = W_mech − E_C − D_v (docs/model.md §6.6); `deg cycle`'s window keeps eq. (41). At
    // 10 s the film still stores 1.5 % of the input per cycle, so the two differ by that.
    let c = |k: &str| cosine[k].as_f64().unwrap();
    let consumed_eta = c("delta_e") / (c("e_in") + c("e_c") + c("d_viscous"));
    for k in deg_sim::report::KEYS {
        let b = if k == "eta" { consumed_eta } else { c(k) };
        let a = cycle[k].as_f64().unwrap();
        let rel = (a - b).abs() / b.abs();
        println!("{k}: trace {a:.9e} cosine {b:.9e} rel {rel:.2e}");
        assert!(rel < 1e-4, "{k}: {a} vs {b} ({rel:e})");
    }
}
