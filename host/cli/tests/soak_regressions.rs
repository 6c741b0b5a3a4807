//! Cases the CLI soak found, kept as plain tests so that they run by name.

use std::process::Command;

fn deg(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_deg"))
        .args(args)
        .output()
        .expect("deg runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// A branch with β = 0 carries no stress: it sets no relaxation time, so no "τ = inf" reaches
/// the report (text or JSON) and the default warm-up stays finite.
#[test]
fn lambda_max_with_a_stressless_branch_reports_no_infinite_time() {
    for format in ["table", "json"] {
        let (code, out, err) = deg(&[
            "lambda-max",
            "--warmup",
            "0",
            "--beta",
            "0",
            "--engine",
            "core",
            "--steps-per-cycle",
            "100",
            "--tol",
            "0.1",
            "--format",
            format,
        ]);
        assert_eq!(code, 0, "{err}");
        assert!(!out.contains("inf") && !out.contains("NaN"), "{out}");
        assert!(!out.contains("\"tau_s\": null"), "{out}");
    }
}
