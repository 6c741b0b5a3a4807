//! Bad scenario TOML given to `deg cycle --scenario`: syntax, types, keys, ranges,
//! conflicts, encodings, files.

use crate::{bad_scenario, deg, fails, setup};

#[test]
fn toml_syntax_error() {
    bad_scenario(
        b"model = \"vc\"\n[drive\nlambda_o = 3\n",
        &["deg: s.toml:2:7: unclosed table, expected `]` (scenario format: docs/cli.md, \"Scenario files\")"],
    );
}

#[test]
fn toml_wrong_type_number() {
    bad_scenario(
        b"[drive]\nlambda_o = \"3\"\n",
        &["deg: s.toml:2:12: invalid type: string \"3\", expected a number"],
    );
}

#[test]
fn toml_wrong_type_list() {
    bad_scenario(
        b"[material]\nbeta = 1.5\n",
        &["deg: s.toml:2:8: invalid type: floating point `1.5`, expected a list of numbers, e.g. [1.0, 2.0]"],
    );
}

#[test]
fn toml_wrong_type_table() {
    bad_scenario(
        b"drive = 5\n",
        &["deg: s.toml:1:9: invalid type: integer `5`, expected a table [drive]"],
    );
}

#[test]
fn toml_wrong_type_whole_number() {
    bad_scenario(
        b"[run]\nsteps_per_cycle = -100\n",
        &["deg: s.toml:2:19: invalid value: integer `-100`, expected a whole number from 0 to 4294967295"],
    );
}

#[test]
fn toml_unknown_key() {
    bad_scenario(
        b"[run]\ndt = 1e-3\n",
        &["deg: s.toml:2:1: unknown field `dt`, expected one of `dt_s`, `steps_per_cycle`"],
    );
}

#[test]
fn toml_unknown_section() {
    bad_scenario(
        b"[drivee]\nlambda_o = 3\n",
        &["deg: s.toml:1:2: unknown field `drivee`, expected one of `description`, `model`"],
    );
}

#[test]
fn toml_duplicate_key() {
    bad_scenario(
        b"[drive]\nlambda_o = 3\nlambda_o = 4\n",
        &["deg: s.toml:3:1: duplicate key"],
    );
}

#[test]
fn toml_invalid_choice() {
    bad_scenario(
        b"[run]\nengine = \"euler\"\n",
        &["deg: s.toml:2:10: run.engine: `euler` is not one of `core` or `reference`"],
    );
}

#[test]
fn toml_out_of_range_drive() {
    bad_scenario(
        b"[drive]\namplitude = -0.5\n",
        &["deg: s.toml:2:13: drive.amplitude = -0.5: expected an amplitude >= 0"],
    );
}

#[test]
fn toml_out_of_range_core_parameter() {
    bad_scenario(
        b"[circuit]\nri_ohm = 0\n",
        &["deg: s.toml:2:10: circuit.ri_ohm = 0: expected finite and > 0"],
    );
}

#[test]
fn toml_nan() {
    bad_scenario(
        b"[drive]\nfrequency_hz = nan\n",
        &["deg: s.toml:2:16: drive.frequency_hz = NaN: expected a frequency > 0 Hz"],
    );
}

#[test]
fn toml_overflowing_number() {
    bad_scenario(
        b"[circuit]\nrext_ohm = 1e400\n",
        &["deg: s.toml:2:12: floating-point number overflowed"],
    );
}

#[test]
fn toml_conflicting_step_keys() {
    bad_scenario(
        b"[run]\ndt_s = 1e-3\nsteps_per_cycle = 100\n",
        &["deg: s.toml:3:19: give either dt_s (--dt) or steps_per_cycle, not both"],
    );
}

#[test]
fn toml_conflicting_permittivity_keys() {
    bad_scenario(
        b"[permittivity]\nrelative = 4.0\na = 3.0\n",
        &["deg: s.toml:2:12: a constant ε_r (--eps-r) and electrostrictive coefficients (--eps-a/--eps-alpha) exclude each other"],
    );
}

#[test]
fn toml_reference_engine_with_f32() {
    bad_scenario(
        b"[run]\nengine = \"reference\"\nprecision = \"f32\"\n",
        &["deg: s.toml:3:13: the reference solver (run.engine = reference, --engine reference) computes in f64 only"],
    );
}

#[test]
fn toml_too_many_branches() {
    bad_scenario(
        b"[material]\nbeta = [1, 1, 1, 1, 1, 1, 1, 1, 1]\n",
        &["deg: s.toml:2:8: 9 values: the core is compiled for 0 … 8 Maxwell branches"],
    );
}

#[test]
fn toml_wrong_alpha_count() {
    bad_scenario(
        b"[permittivity]\nalpha = [1.0, 0.1]\n",
        &["deg: s.toml:2:9: 2 values given: expected the 4 coefficients α0, α1, α2, α3"],
    );
}

#[test]
fn toml_limit_that_excludes_the_default_drive_names_the_limit() {
    bad_scenario(
        b"[options]\nstretch_max = 3.2\n",
        &["deg: s.toml:2:15: the stretch λo ± Λ = 3 ± 0.5 leaves the accepted range [0.2, 3.2]"],
    );
}

#[test]
fn toml_step_limit_below_the_default_step_names_the_limit() {
    bad_scenario(
        b"[options]\ndt_max_s = 1e-4\n",
        &["deg: s.toml:2:12: time step 0.001 s exceeds options.dt_max_s = 0.0001 s"],
    );
}

#[test]
fn toml_battery_limit_below_the_default_battery_names_the_limit() {
    bad_scenario(
        b"[options]\nbattery_max_v = 500\n",
        &["deg: s.toml:2:17: drive.battery_v = 1000: expected |φo| <= options.battery_max_v = 500 V"],
    );
}

#[test]
fn toml_invalid_utf8() {
    bad_scenario(
        b"model = \"vc\"\nloading = \"\xffequibiaxial\"\n",
        &["deg: s.toml:2:12: invalid UTF-8 (expected a TOML text file in UTF-8)"],
    );
}

#[test]
fn toml_bom_keeps_the_columns_right() {
    bad_scenario(
        b"\xef\xbb\xbfloading = \"biaxial\"\n",
        &["deg: s.toml:1:11: loading: `biaxial` is not one of `equibiaxial` or `uniaxial`"],
    );
}

#[test]
fn toml_bom_and_crlf_are_accepted() {
    let plain: &[u8] = b"model = \"hyp\"\n[run]\nwindow_start_s = 2.0\n";
    let dos: &[u8] = b"\xef\xbb\xbfmodel = \"hyp\"\r\n[run]\r\nwindow_start_s = 2.0\r\n";
    let dir = setup(&[("plain.toml", plain), ("dos.toml", dos)]);
    let run = |file: &str| {
        let o = deg(
            dir.path(),
            &["cycle", "--scenario", file, "--format", "csv", "-q"],
        );
        assert_eq!(o.code, 0, "{file}: {}", o.stderr);
        o.stdout
    };
    let (a, b) = (run("plain.toml"), run("dos.toml"));
    assert_eq!(a, b);
    let row: Vec<f64> = a
        .lines()
        .nth(1)
        .unwrap()
        .split(',')
        .map(|v| v.parse().unwrap())
        .collect();
    assert_eq!(row[7], 0.0, "HYP: D_v = 0, so the file's model was read");
}

#[test]
fn toml_missing_file() {
    let dir = tempfile::tempdir().unwrap();
    fails(
        dir.path(),
        &["cycle", "--scenario", "nope.toml", "--out", "out.json"],
        1,
        &["deg: nope.toml: cannot read the scenario file: No such file or directory"],
        &[],
    );
}
