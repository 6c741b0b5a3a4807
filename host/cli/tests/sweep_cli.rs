//! End-to-end tests of `deg sweep` and `deg lambda-max`: outputs, exit statuses, shapes.

mod support;

use support::deg;

/// A short, cheap case: window [5, 5 + T], 100 steps per period.
const QUICK: [&str; 4] = ["--window-start", "5", "--steps-per-cycle", "100"];

#[test]
fn sweep_writes_csv_and_a_heat_map() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("s.csv");
    let plots = format!("{}/", dir.path().join("maps").display());
    let mut args = vec![
        "sweep",
        "--x",
        "frequency=0.5:2:3:log",
        "--y",
        "rext=0.1G,1G",
        "--out",
        csv.to_str().unwrap(),
        "--plot",
        &plots,
        "-q",
    ];
    args.extend(QUICK);
    let out = deg(&args);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = std::fs::read_to_string(&csv).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 7, "{text}");
    assert!(lines[0].starts_with("frequency_hz,rext_ohm,e_in,e_out,delta_e,"));
    assert!(lines[0].ends_with(
        "min_stress_pa,max_field_v_per_m,max_field_ratio,min_tension_pa,min_stability_margin,\
         max_stretch_ratio,window_start_s,window_end_s,engine,error"
    ));
    // x fastest: the second row is f = 1 Hz at 0.1 GΩ.
    assert!(lines[2].starts_with("1,1e8,"), "{}", lines[2]);
    for ext in ["svg", "png"] {
        let f = dir.path().join("maps").join(format!("sweep-eta.{ext}"));
        assert!(
            std::fs::metadata(&f).unwrap().len() > 1000,
            "{}",
            f.display()
        );
    }
    let svg = std::fs::read_to_string(dir.path().join("maps/sweep-eta.svg")).unwrap();
    assert!(svg.contains("f [Hz]") && svg.contains("Rext [Ω]") && svg.contains("η [%]"));
}

#[test]
fn sweep_json_and_one_axis() {
    let mut args = vec![
        "sweep",
        "--x",
        "amplitude=0.1,0.3",
        "--format",
        "json",
        "--quantity",
        "min-stress",
    ];
    args.extend(QUICK);
    let out = deg(&args);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let a = v.as_array().unwrap();
    assert_eq!(a.len(), 2);
    for key in ["x", "eta", "delta_e", "w_mech", "min_stress_pa", "engine"] {
        assert!(a[0].get(key).is_some(), "{key}: {}", a[0]);
    }
    assert!(a[0]["y"].is_null());
}

#[test]
fn sweep_usage_errors_exit_2() {
    for args in [
        vec!["sweep", "--x", "speed=1:2:3"],
        vec!["sweep", "--x", "rext=-1,1G"],
        vec!["sweep", "--x", "rext=1M:1G:3:log", "--y", "rext=1,2"],
        vec!["sweep"],
    ] {
        let out = deg(&args);
        assert_eq!(
            out.status.code(),
            Some(2),
            "{args:?}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
}

#[test]
fn lambda_max_reports_json_and_rejects_amplitude() {
    let out = deg(&[
        "lambda-max",
        "--lambda-o",
        "3",
        "--engine",
        "core",
        "--steps-per-cycle",
        "100",
        "--warmup",
        "100",
        "--tol",
        "1e-3",
        "--format",
        "json",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let l = v["lambda_max"].as_f64().unwrap();
    assert!((0.6..0.9).contains(&l), "{l}");
    assert_eq!(v["paper"].as_f64(), Some(0.69));
    let (lo, hi) = (
        v["bracket"][0].as_f64().unwrap(),
        v["bracket"][1].as_f64().unwrap(),
    );
    assert!(lo <= l && l <= hi && hi - lo <= 1e-3);
    assert!(v["evaluations"].as_array().unwrap().len() >= 3);
    assert_eq!(v["engine"], "core");

    let out = deg(&["lambda-max", "--amplitude", "0.5"]);
    assert_eq!(out.status.code(), Some(2));
    let out = deg(&["lambda-max", "--lambda-o", "0.9"]);
    assert_eq!(
        out.status.code(),
        Some(2),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// The parts of a split sweep, merged, are the unsplit sweep's file byte for byte; a missing,
/// repeated or foreign part is refused and nothing is written.
#[test]
fn shards_merge_into_the_unsharded_file() {
    let dir = tempfile::tempdir().unwrap();
    let path = |name: &str| dir.path().join(name).to_str().unwrap().to_string();
    let whole = path("whole.csv");
    sweep_3x3(&[], &whole);
    let parts: Vec<String> = (1..=4).map(|k| path(&format!("part-{k}.csv"))).collect();
    for (k, p) in parts.iter().enumerate() {
        sweep_3x3(&["--shard", &format!("{}/4", k + 1)], p);
    }
    // 9 points in 4 parts: 2, 2, 2, 3 rows.
    let first = std::fs::read_to_string(&parts[0]).unwrap();
    assert!(
        first.starts_with("# deg sweep part 1/4: rows 0..2 of 9, sweep "),
        "{first}"
    );
    let merged = path("merged.csv");
    let mut args = vec!["sweep", "merge", "--out", &merged];
    args.extend(parts.iter().rev().map(String::as_str));
    let o = deg(&args);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(
        std::fs::read(&merged).unwrap(),
        std::fs::read(&whole).unwrap()
    );

    let refused = path("refused.csv");
    let missing = deg(&[
        "sweep", "merge", &parts[0], &parts[1], &parts[3], "--out", &refused,
    ]);
    assert_eq!(missing.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&missing.stderr).contains("part 3/4 is missing"));
    let twice = deg(&[
        "sweep", "merge", &parts[0], &parts[0], &parts[1], &parts[2], &parts[3],
    ]);
    assert!(String::from_utf8_lossy(&twice.stderr).contains("part 1/4 is given twice"));
    let other = path("other.csv");
    sweep_3x3(&["--shard", "3/4", "--lambda-o", "3.1"], &other);
    let foreign = deg(&["sweep", "merge", &parts[0], &parts[1], &other, &parts[3]]);
    assert_eq!(foreign.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&foreign.stderr).contains("another sweep"));
    let bad = deg(&["sweep", "--x", "rext=1G,2G", "--shard", "5/4"]);
    assert_eq!(bad.status.code(), Some(2));
    assert!(!std::path::Path::new(&refused).exists());
}

/// Runs the 3 × 3 VE sweep of the shard test with the `extra` flags, writing `out`.
fn sweep_3x3(extra: &[&str], out: &str) {
    let mut args = vec![
        "sweep",
        "--x",
        "frequency=0.5:2:3:log",
        "--y",
        "rext=0.1G,1G,10G",
        "--model",
        "ve",
        "-q",
        "--out",
        out,
    ];
    args.extend(QUICK);
    args.extend(extra);
    let o = deg(&args);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
}
