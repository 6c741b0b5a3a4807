//! Bad input, end to end: every malformed input the `deg` command can be given —
//! trace CSV, scenario TOML, calibration CSV, flags and their combinations, output paths —
//! ends with a message that says where (file:line[:column], or the flag) and what was
//! expected, exit status 2 for a usage error and 1 for a failure at run time, no panic, and no
//! output file, not even a hidden temporary one. Numeric edge cases of the kind the fuzz
//! targets (fuzz/, scripts/fuzz) explore are at the end, and every crash or hang the fuzzer
//! finds goes there too, its input inline. Error messages: docs/errors.md.

mod support;

use std::path::Path;

struct Outcome {
    code: i32,
    stdout: String,
    stderr: String,
}

/// Runs `deg args` in `dir`.
fn deg(dir: &Path, args: &[&str]) -> Outcome {
    let o = support::deg_in(dir, args);
    let out = Outcome {
        code: o.status.code().unwrap_or(-1),
        stdout: String::from_utf8_lossy(&o.stdout).into_owned(),
        stderr: String::from_utf8_lossy(&o.stderr).into_owned(),
    };
    assert!(
        !out.stderr.contains("panicked"),
        "deg {args:?} panicked: {}",
        out.stderr
    );
    out
}

/// Every entry of `dir`, hidden ones included, sorted.
fn listing(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

/// A fresh directory holding `files` (name, bytes).
fn setup(files: &[(&str, &[u8])]) -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    for (name, bytes) in files {
        std::fs::write(dir.path().join(name), bytes).unwrap();
    }
    dir
}

/// Runs `deg args` in `dir` and checks the exit status, that stderr contains every needle, and
/// that the directory holds exactly `left` afterwards (no output, no `.part` file).
fn fails(dir: &Path, args: &[&str], code: i32, needles: &[&str], left: &[&str]) -> String {
    let o = deg(dir, args);
    assert_eq!(o.code, code, "deg {args:?}: {}", o.stderr);
    for n in needles {
        assert!(
            o.stderr.contains(n),
            "deg {args:?}: `{n}` not in: {}",
            o.stderr
        );
    }
    let mut left: Vec<String> = left.iter().map(|s| s.to_string()).collect();
    left.sort();
    assert_eq!(listing(dir), left, "deg {args:?} left files behind");
    o.stderr
}

/// `deg replay bad.csv --out out.csv` on the trace `text`: exit 1, the needles, nothing written.
fn bad_trace(text: &[u8], needles: &[&str]) -> String {
    let dir = setup(&[("bad.csv", text)]);
    fails(
        dir.path(),
        &["replay", "bad.csv", "--out", "out.csv", "--plot", "figs/"],
        1,
        needles,
        &["bad.csv"],
    )
}

/// `deg cycle --scenario s.toml --out out.json` on the scenario `text`: exit 1, the needles.
fn bad_scenario(text: &[u8], needles: &[&str]) -> String {
    let dir = setup(&[("s.toml", text)]);
    fails(
        dir.path(),
        &["cycle", "--scenario", "s.toml", "--out", "out.json"],
        1,
        needles,
        &["s.toml"],
    )
}

/// `deg ARGS --out out.csv` with flags only: exit 2, the needles, nothing written.
fn bad_flags(args: &[&str], needles: &[&str]) -> String {
    let dir = tempfile::tempdir().unwrap();
    let mut all: Vec<&str> = args.to_vec();
    all.extend(["--out", "out.csv"]);
    fails(dir.path(), &all, 2, needles, &[])
}

/// `deg calibrate KIND --data cal.csv --out fit.toml --plot fit` on `text`: exit 1, the needles,
/// nothing written.
fn bad_calibration(kind: &str, text: &[u8], needles: &[&str]) -> String {
    let dir = setup(&[("cal.csv", text)]);
    fails(
        dir.path(),
        &[
            "calibrate",
            kind,
            "--data",
            "cal.csv",
            "--out",
            "fit.toml",
            "--plot",
            "fit",
        ],
        1,
        needles,
        &["cal.csv"],
    )
}

const TENSILE: &str = "strain_rate_per_s,time_s,nominal_stress_pa\n";

// ---- trace CSV ---------------------------------------------------------------------------

#[test]
fn trace_empty_file() {
    bad_trace(
        b"",
        &["deg: bad.csv:1: the file is empty: expected a header row `time_s,stretch`"],
    );
}

#[test]
fn trace_header_only() {
    bad_trace(
        b"time_s,stretch\n",
        &["deg: bad.csv:1: 0 data row(s)", "a trace needs at least 2"],
    );
}

#[test]
fn trace_one_row() {
    bad_trace(
        b"time_s,stretch\n0,2.5\n\n",
        &["deg: bad.csv:2: 1 data row(s)", "at least 2"],
    );
}

#[test]
fn trace_missing_column() {
    bad_trace(
        b"time_s,lambda\n0,2.5\n1,2.6\n",
        &["deg: bad.csv:1: missing column `stretch` (the header has: time_s, lambda); expected a header row `time_s,stretch`"],
    );
}

#[test]
fn trace_duplicate_column() {
    bad_trace(
        b"time_s,stretch,stretch\n0,2.5,2.5\n1,2.6,2.6\n",
        &["deg: bad.csv:1: column `stretch` appears 2 times"],
    );
}

#[test]
fn trace_extra_field() {
    bad_trace(
        b"time_s,stretch\n0,2.5\n1,2.6,7\n",
        &["deg: bad.csv:3: 3 fields, but the header names 2: expected one value per column (time_s,stretch)"],
    );
}

#[test]
fn trace_short_field() {
    bad_trace(
        b"time_s,stretch,battery_v\n0,2.5,0\n1,2.6\n",
        &["deg: bad.csv:3: 2 fields, but the header names 3"],
    );
}

#[test]
fn trace_non_numeric() {
    bad_trace(
        b"time_s,stretch\n0,2.5\n0.1s,2.6\n",
        &["deg: bad.csv:3: column `time_s`: `0.1s` is not a number (expected a time in s)"],
    );
}

#[test]
fn trace_infinite_time() {
    bad_trace(
        b"time_s,stretch\n0,2.5\ninf,2.6\n",
        &["deg: bad.csv:3: column `time_s`: `inf` is not finite (expected a time in s)"],
    );
}

#[test]
fn trace_nan_battery() {
    bad_trace(
        b"time_s,stretch,battery_v\n0,2.5,0\n1,2.6,NaN\n",
        &["deg: bad.csv:3: column `battery_v`: `NaN` is not finite (expected a voltage in V)"],
    );
}

#[test]
fn trace_overflowing_number() {
    bad_trace(
        b"time_s,stretch\n0,2.5\n1,1e400\n",
        &["deg: bad.csv:3: column `stretch`: `1e400` is not finite"],
    );
}

#[test]
fn trace_duplicate_time() {
    bad_trace(
        b"time_s,stretch\n0,2.5\n0.1,2.6\n0.1,2.7\n",
        &["deg: bad.csv:4: column `time_s`: 0.1 s is not after the previous row's 0.1 s (time must increase strictly)"],
    );
}

#[test]
fn trace_decreasing_time() {
    bad_trace(
        b"time_s,stretch\n1,2.5\n0.5,2.6\n",
        &["deg: bad.csv:3: column `time_s`: 0.5 s is not after the previous row's 1 s"],
    );
}

#[test]
fn trace_zero_stretch() {
    bad_trace(
        b"time_s,stretch\n0,2.5\n1,0\n",
        &["deg: bad.csv:3: column `stretch`: 0 is not > 0 (a stretch is positive)"],
    );
}

#[test]
fn trace_negative_stretch() {
    bad_trace(
        b"time_s,stretch\n0,-2.5\n1,2\n",
        &["deg: bad.csv:2: column `stretch`: -2.5 is not > 0"],
    );
}

#[test]
fn trace_stretch_above_the_limit_and_the_flag_that_raises_it() {
    let text: &[u8] = b"time_s,stretch\n0,2.5\n0.5,25\n1,2.5\n";
    bad_trace(
        text,
        &["deg: bad.csv:3: column `stretch`: 25 is outside the core's limits [0.2, 20] (options.stretch_min/stretch_max, flags --stretch-min/--stretch-max)"],
    );
    let dir = setup(&[("t.csv", text)]);
    let o = deg(
        dir.path(),
        &["replay", "t.csv", "--stretch-max", "30", "--format", "json"],
    );
    assert_eq!(o.code, 0, "{}", o.stderr);
    assert_eq!(o.stdout.trim(), "[]", "no complete cycle in 1 s");
}

#[test]
fn trace_stretch_below_the_limit() {
    bad_trace(
        b"time_s,stretch\n0,2.5\n1,0.1\n",
        &["deg: bad.csv:3: column `stretch`: 0.1 is outside the core's limits [0.2, 20]"],
    );
}

#[test]
fn trace_battery_above_the_limit() {
    bad_trace(
        b"time_s,stretch,battery_v\n0,2.5,0\n1,2.6,-2e5\n",
        &["deg: bad.csv:3: column `battery_v`: |-200000| V exceeds options.battery_max_v = 100000 V (flag --battery-max)"],
    );
}

#[test]
fn trace_invalid_utf8() {
    bad_trace(
        b"time_s,stretch\n0,2.5\n1,2.\xff6\n",
        &["deg: bad.csv:3: column `stretch`: invalid UTF-8 (expected a text file in UTF-8)"],
    );
}

#[test]
fn trace_unterminated_quote_is_quoted_escaped() {
    bad_trace(
        b"time_s,stretch\n0,\"2.5\n1,2.6\n",
        &["deg: bad.csv:2: column `stretch`: `2.5\\n1,2.6` is not a number"],
    );
}

/// A UTF-8 byte-order mark and CRLF line endings (a spreadsheet's export) are accepted and
/// give exactly the run of the plain file.
#[test]
fn trace_bom_and_crlf_are_accepted() {
    let plain: &[u8] = b"time_s,stretch,battery_v\n0,2.5,0\n0.5,3.5,500\n1,2.5,1000\n";
    let dos: &[u8] =
        b"\xef\xbb\xbftime_s,stretch,battery_v\r\n0,2.5,0\r\n0.5,3.5,500\r\n1,2.5,1000\r\n";
    let dir = setup(&[("plain.csv", plain), ("dos.csv", dos)]);
    for (trace, out) in [("plain.csv", "plain-out.csv"), ("dos.csv", "dos-out.csv")] {
        let o = deg(dir.path(), &["replay", trace, "--out", out, "-q"]);
        assert_eq!(o.code, 0, "{trace}: {}", o.stderr);
    }
    let a = std::fs::read_to_string(dir.path().join("plain-out.csv")).unwrap();
    let b = std::fs::read_to_string(dir.path().join("dos-out.csv")).unwrap();
    assert_eq!(
        a.lines().count(),
        1 + 1001,
        "header and t = 0, 1 ms, …, 1 s"
    );
    let last: Vec<&str> = a.lines().last().unwrap().split(',').collect();
    assert_eq!(
        (last[0], last[1], last[2]),
        ("1", "2.5", "1000"),
        "t, λ, φo"
    );
    assert_eq!(a, b, "the BOM and CRLF file runs exactly as the plain one");
}

/// Errors name the physical line, after blank lines and with CRLF line ends too.
#[test]
fn trace_line_numbers_after_blank_lines_and_crlf() {
    bad_trace(
        b"time_s,stretch\r\n\r\n0,2.5\r\n\r\n\r\n1,2.6x\r\n",
        &["deg: bad.csv:6: column `stretch`: `2.6x` is not a number"],
    );
}

#[test]
fn trace_missing_file() {
    let dir = tempfile::tempdir().unwrap();
    fails(
        dir.path(),
        &["replay", "missing.csv", "--out", "out.csv"],
        1,
        &["deg: missing.csv: cannot read the trace: No such file or directory"],
        &[],
    );
}

#[test]
fn trace_is_a_directory() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::create_dir(dir.path().join("t.csv")).unwrap();
    fails(
        dir.path(),
        &["replay", "t.csv", "--out", "out.csv"],
        1,
        &["deg: t.csv: cannot read the trace: Is a directory"],
        &["t.csv"],
    );
}

#[test]
fn trace_longer_than_the_step_limit() {
    let dir = setup(&[("t.csv", b"time_s,stretch\n0,2.5\n1e300,2.6\n")]);
    fails(
        dir.path(),
        &["replay", "t.csv", "--out", "out.csv"],
        2,
        &["deg: usage error: the run (1e300 s at dt = 0.001 s) would take 1e303 core steps, more than the 1e12 any run may take, even with --force"],
        &["t.csv"],
    );
}

#[test]
fn trace_shorter_than_one_step() {
    let dir = setup(&[("t.csv", b"time_s,stretch\n0,2.5\n1e-4,2.6\n")]);
    fails(
        dir.path(),
        &["replay", "t.csv", "--out", "out.csv"],
        2,
        &["deg: usage error: the run (1e-4 s) is shorter than one time step (0.001 s)"],
        &["t.csv"],
    );
}

#[test]
fn trace_duration_longer_than_the_trace() {
    let dir = setup(&[("t.csv", b"time_s,stretch\n0,2.5\n1,2.6\n")]);
    fails(
        dir.path(),
        &["replay", "t.csv", "--duration", "5", "--out", "out.csv"],
        2,
        &["deg: usage error: --duration 5 s is longer than the trace t.csv (1 s from its first row)"],
        &["t.csv"],
    );
}

#[test]
fn trace_window_start_after_its_end() {
    let dir = setup(&[("t.csv", b"time_s,stretch\n0,2.5\n10,2.6\n")]);
    fails(
        dir.path(),
        &["compare", "t.csv", "--window-start", "20", "--out", "out.json"],
        2,
        &["deg: usage error: --window-start 20 s is not before the end of the run on the trace t.csv (10 s)"],
        &["t.csv"],
    );
}

#[test]
fn trace_refuses_the_cosine_stretch_flags() {
    let dir = setup(&[("t.csv", b"time_s,stretch\n0,2.5\n1,2.6\n")]);
    fails(
        dir.path(),
        &["replay", "t.csv", "--amplitude", "0.3", "--out", "out.csv"],
        2,
        &["deg: usage error: --amplitude: drive.amplitude: has no effect on this run (the trace gives the stretch)"],
        &["t.csv"],
    );
}

// ---- scenario TOML -----------------------------------------------------------------------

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

// ---- flags and their combinations --------------------------------------------------------

#[test]
fn flags_dt_with_steps_per_cycle() {
    bad_flags(
        &["cycle", "--dt", "1m", "--steps-per-cycle", "100"],
        &["the argument '--dt <S>' cannot be used with '--steps-per-cycle <N>'"],
    );
}

#[test]
fn flags_negative_frequency() {
    bad_flags(
        &["cycle", "--frequency", "-1"],
        &["deg: usage error: --frequency: drive.frequency_hz = -1: expected a frequency > 0 Hz"],
    );
}

#[test]
fn flags_negative_dt() {
    bad_flags(
        &["run", "--dt", "-1m"],
        &["deg: usage error: --dt: run.dt_s = -0.001: expected a time step > 0 s"],
    );
}

/// A negative number with an SI prefix reaches the range checks (it is not taken for a flag).
#[test]
fn flags_negative_battery_with_a_prefix() {
    bad_flags(
        &["cycle", "--battery", "-200k"],
        &["deg: usage error: --battery: drive.battery_v = -200000: expected |φo| <= options.battery_max_v = 100000 V"],
    );
}

#[test]
fn flags_negative_steps_per_cycle() {
    bad_flags(
        &["cycle", "--steps-per-cycle", "-5"],
        &["invalid value '-5' for '--steps-per-cycle <N>'"],
    );
}

#[test]
fn flags_window_start_beyond_duration() {
    bad_flags(
        &["cycle", "--window-start", "300", "--duration", "100"],
        &["deg: usage error: the energy window [300, 301] s ends after the run (100 s): lengthen --duration or lower --window-start"],
    );
}

#[test]
fn flags_reference_engine_with_f32() {
    bad_flags(
        &["run", "--engine", "reference", "--precision", "f32", "--duration", "1"],
        &["deg: usage error: --precision: the reference solver (run.engine = reference, --engine reference) computes in f64 only"],
    );
}

#[test]
fn flags_rtol_the_reference_refuses() {
    bad_flags(
        &[
            "run",
            "--engine",
            "reference",
            "--rtol",
            "0.1",
            "--duration",
            "1",
        ],
        &["deg: usage error: --rtol: run.rtol = 0.1: expected a relative tolerance in (0, 0.1)"],
    );
}

#[test]
fn flags_too_many_branches() {
    bad_flags(
        &["cycle", "--beta", "1,1,1,1,1,1,1,1,1"],
        &["deg: usage error: --beta: 9 values: the core is compiled for 0 … 8 Maxwell branches"],
    );
}

#[test]
fn flags_branch_lists_of_different_lengths() {
    bad_flags(
        &["cycle", "--beta", "1,2", "--gamma-dot", "1u,2u,3u"],
        &["deg: usage error: --gamma-dot: 2 values of β but 3 of Γ̇"],
    );
}

#[test]
fn flags_duration_beyond_the_step_limit() {
    bad_flags(
        &["cycle", "--duration", "1e300"],
        &["deg: usage error: the run (1e300 s at dt = 0.001 s) would take 1e303 core steps, more than the 1e12 any run may take, even with --force"],
    );
}

#[test]
fn flags_window_start_beyond_the_step_limit() {
    bad_flags(
        &["cycle", "--window-start", "1e300"],
        &["deg: usage error: the run (1e300 s at dt = 0.001 s) would take 1e303 core steps"],
    );
}

#[test]
fn flags_duration_shorter_than_one_step() {
    bad_flags(
        &["run", "--duration", "1u"],
        &["deg: usage error: the run (1e-6 s) is shorter than one time step (0.001 s)"],
    );
}

#[test]
fn flags_too_many_samples_to_keep() {
    bad_flags(
        &["run", "--duration", "1e5"],
        &["deg: usage error: the run would keep 100000001 samples in memory, more than the 20000000 allowed: keep fewer with --every N"],
    );
}

#[test]
fn flags_negative_from() {
    bad_flags(
        &["run", "--duration", "1", "--from", "-1"],
        &["deg: usage error: --from -1: expected a time >= 0 s"],
    );
}

#[test]
fn flags_from_after_the_end() {
    bad_flags(
        &["run", "--duration", "1", "--from", "5"],
        &["deg: usage error: --from 5 s is after the end of the run (1 s)"],
    );
}

#[test]
fn flags_every_zero() {
    bad_flags(
        &["run", "--duration", "1", "--every", "0"],
        &["invalid value '0' for '--every <N>': 0 is not in 1.."],
    );
}

#[test]
fn flags_negative_max_rel_err() {
    bad_flags(
        &["compare", "--max-rel-err", "-1"],
        &["deg: usage error: --max-rel-err -1: expected a relative error >= 0"],
    );
}

#[test]
fn flags_engine_in_compare() {
    bad_flags(
        &["compare", "--engine", "core"],
        &["deg: usage error: --engine: deg compare runs both the core and the reference"],
    );
}

#[test]
fn flags_number_with_a_unit() {
    bad_flags(
        &["cycle", "--rext", "100MOhm"],
        &["invalid value '100MOhm' for '--rext <OHM>': `100MOhm` is not a number (examples: 1e8, 100M"],
    );
}

#[test]
fn flags_nan() {
    bad_flags(
        &["cycle", "--rs", "NaN"],
        &["invalid value 'NaN' for '--rs <OHM>': `NaN` is not finite"],
    );
}

#[test]
fn flags_core_range() {
    bad_flags(
        &["cycle", "--diode-n", "0"],
        &["deg: usage error: --diode-n: circuit.diode.ideality = 0: expected"],
    );
}

#[test]
fn flags_unknown_flag() {
    bad_flags(
        &["cycle", "--rextt", "1G"],
        &["unexpected argument '--rextt' found"],
    );
}

// ---- output paths ------------------------------------------------------------------------

/// The directory of --out must exist; the check comes before the run (no warning of the
/// run's status bits is printed: it never ran).
#[test]
fn out_directory_missing() {
    let dir = tempfile::tempdir().unwrap();
    let err = fails(
        dir.path(),
        &[
            "cycle",
            "--duration",
            "2",
            "--window-start",
            "1",
            "--out",
            "nodir/x.json",
        ],
        1,
        &["deg: error: cannot write nodir/x.json: directory nodir does not exist"],
        &[],
    );
    assert_eq!(err.lines().count(), 1, "checked before the run: {err}");
}

#[test]
fn out_is_a_directory() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::create_dir(dir.path().join("d")).unwrap();
    fails(
        dir.path(),
        &["run", "--duration", "1", "--out", "d"],
        1,
        &["deg: error: cannot write d: that names a directory (expected a file name, e.g. d/out.csv)"],
        &["d"],
    );
    assert!(listing(&dir.path().join("d")).is_empty());
}

#[test]
fn out_under_a_file() {
    let dir = setup(&[("f", b"x")]);
    fails(
        dir.path(),
        &["run", "--duration", "1", "--out", "f/x.csv"],
        1,
        &["deg: error: cannot write f/x.csv: f is not a directory"],
        &["f"],
    );
}

#[cfg(target_os = "linux")]
#[test]
fn out_unwritable() {
    // /proc takes no new file, even for root (a chmod'ed directory would not stop root).
    let dir = tempfile::tempdir().unwrap();
    fails(
        dir.path(),
        &["run", "--duration", "1", "--out", "/proc/deg-bad-input.csv"],
        1,
        &["deg: error: cannot write /proc/deg-bad-input.csv: directory /proc is read-only"],
        &[],
    );
}

/// A plot that cannot be written stops the run before the --out file is written: both
/// outputs or neither.
#[test]
fn plot_prefix_in_a_missing_directory_writes_no_out_either() {
    let dir = tempfile::tempdir().unwrap();
    fails(
        dir.path(),
        &[
            "run",
            "--duration",
            "1",
            "--out",
            "run.csv",
            "--plot",
            "nodir/run",
        ],
        1,
        &["deg: error: cannot write nodir/run-timeseries.svg: directory nodir does not exist"],
        &[],
    );
}

#[test]
fn plot_directory_under_a_file() {
    let dir = setup(&[("f", b"x")]);
    fails(
        dir.path(),
        &[
            "run",
            "--duration",
            "1",
            "--out",
            "run.csv",
            "--plot",
            "f/figs/",
        ],
        1,
        &["deg: error: cannot create plot directory f/figs/: f is not a directory"],
        &["f"],
    );
}

/// An output that would replace an input is refused before anything is read or written.
#[test]
fn out_that_is_the_trace() {
    let trace: &[u8] = b"time_s,stretch\n0,2.5\n1,2.6\n";
    let dir = setup(&[("t.csv", trace)]);
    fails(
        dir.path(),
        &["replay", "t.csv", "--out", "./t.csv"],
        2,
        &["deg: usage error: --out ./t.csv: that is the input file t.csv, which the output would replace"],
        &["t.csv"],
    );
    assert_eq!(std::fs::read(dir.path().join("t.csv")).unwrap(), trace);
}

#[test]
fn out_that_is_the_scenario() {
    let dir = setup(&[("s.toml", b"model = \"hyp\"\n")]);
    fails(
        dir.path(),
        &["cycle", "--scenario", "s.toml", "--out", "s.toml"],
        2,
        &["deg: usage error: --out s.toml: that is the input file s.toml"],
        &["s.toml"],
    );
}

#[test]
fn calibration_out_that_is_the_data() {
    let dir = setup(&[("cal.csv", b"stretch,eps_r\n1,6\n")]);
    fails(
        dir.path(),
        &[
            "calibrate",
            "permittivity",
            "--data",
            "cal.csv",
            "--out",
            "cal.csv",
        ],
        2,
        &["deg: usage error: --out cal.csv: that is the input file cal.csv"],
        &["cal.csv"],
    );
}

// ---- calibration CSV ---------------------------------------------------------------------

#[test]
fn calibration_empty_file() {
    bad_calibration(
        "mechanical",
        b"",
        &["deg: cal.csv:1: empty file: expected a header row naming the columns"],
    );
}

#[test]
fn calibration_header_only() {
    bad_calibration(
        "permittivity",
        b"# a comment\nstretch,eps_r\n",
        &["deg: cal.csv:2: no data rows after the header"],
    );
}

#[test]
fn calibration_line_numbers_after_comments_and_crlf() {
    bad_calibration(
        "mechanical",
        b"# test 1\r\n\r\nstrain_rate_per_s,time_s,nominal_stress_pa\r\n0.01,1,10\r\n# test 2\r\n0.01,2,x\r\n",
        &["deg: cal.csv:6: column `nominal_stress_pa`: `x` is not a number"],
    );
}

#[test]
fn calibration_missing_column() {
    bad_calibration(
        "mechanical",
        b"strain_rate_per_s,time_s\n0.01,1\n",
        &["deg: cal.csv:1: missing column `nominal_stress_pa` (header has: strain_rate_per_s, time_s; expected columns: strain_rate_per_s, time_s (or stretch), nominal_stress_pa)"],
    );
}

#[test]
fn calibration_duplicate_column() {
    bad_calibration(
        "permittivity",
        b"stretch,eps_r,eps_r\n1,6,6\n",
        &["deg: cal.csv:1: column `eps_r` appears 2 times (expected each column once)"],
    );
}

#[test]
fn calibration_extra_field() {
    bad_calibration(
        "mechanical",
        format!("{TENSILE}0.01,1,10\n0.01,2,11,12\n").as_bytes(),
        &["deg: cal.csv:3: row has 4 fields, the header has 3"],
    );
}

#[test]
fn calibration_non_numeric() {
    bad_calibration(
        "mechanical",
        format!("{TENSILE}0.01,1,10kPa\n").as_bytes(),
        &["deg: cal.csv:2: column `nominal_stress_pa`: `10kPa` is not a number"],
    );
}

#[test]
fn calibration_infinite() {
    bad_calibration(
        "permittivity",
        b"stretch,eps_r\n1,6\n2,-inf\n",
        &["deg: cal.csv:3: column `eps_r`: -inf is not a finite number"],
    );
}

#[test]
fn calibration_time_not_increasing() {
    bad_calibration(
        "mechanical",
        format!("{TENSILE}0.01,1,10\n0.02,1,10\n0.01,1,11\n").as_bytes(),
        &["deg: cal.csv:4: time_s = 1 does not increase within strain rate 0.01 1/s (previous sample of this rate at line 2)"],
    );
}

#[test]
fn calibration_stretch_below_one() {
    bad_calibration(
        "mechanical",
        b"strain_rate_per_s,stretch,nominal_stress_pa\n0.01,0.9,10\n",
        &["deg: cal.csv:2: column `stretch`: 0.9 must be ≥ 1"],
    );
}

#[test]
fn calibration_negative_permittivity() {
    bad_calibration(
        "permittivity",
        b"stretch,eps_r\n1,6\n2,-5\n",
        &["deg: cal.csv:3: column `eps_r`: -5 must be > 0"],
    );
}

#[test]
fn calibration_invalid_utf8() {
    bad_calibration(
        "permittivity",
        b"stretch,eps_r\n1,\xff6\n",
        &["deg: cal.csv:2: column `eps_r`: invalid UTF-8"],
    );
}

#[test]
fn calibration_data_that_cannot_be_fitted_names_the_file() {
    bad_calibration(
        "permittivity",
        b"stretch,eps_r\n1,1e300\n2,1e300\n3,1e300\n4,1e300\n5,1e300\n",
        &["deg: cal.csv: permittivity fit: no admissible starting point"],
    );
}

#[test]
fn calibration_out_in_a_missing_directory() {
    let synthetic =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../data/synthetic/permittivity.csv");
    let data = std::fs::read(synthetic).unwrap();
    let dir = setup(&[("cal.csv", &data)]);
    fails(
        dir.path(),
        &[
            "calibrate",
            "permittivity",
            "--data",
            "cal.csv",
            "--out",
            "nodir/p.toml",
        ],
        1,
        &["deg: error: cannot write nodir/p.toml: directory nodir does not exist"],
        &["cal.csv"],
    );
}

#[test]
fn calibration_bom_and_crlf_are_accepted() {
    let synthetic =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../data/synthetic/permittivity.csv");
    let plain = std::fs::read_to_string(synthetic).unwrap();
    let dos = format!("\u{feff}{}", plain.replace('\n', "\r\n"));
    let dir = setup(&[("plain.csv", plain.as_bytes()), ("dos.csv", dos.as_bytes())]);
    let fit = |file: &str| {
        let o = deg(
            dir.path(),
            &[
                "calibrate",
                "permittivity",
                "--data",
                file,
                "--format",
                "json",
            ],
        );
        assert_eq!(o.code, 0, "{file}: {}", o.stderr);
        serde_json::from_str::<serde_json::Value>(&o.stdout).unwrap()
    };
    let (a, b) = (fit("plain.csv"), fit("dos.csv"));
    assert_eq!(a, b);
    let alpha1 = a["alpha1"].as_f64().unwrap();
    assert!(
        alpha1 < 0.0 && alpha1 > -1.0,
        "a real fit: alpha1 = {alpha1}"
    );
}

#[test]
fn calibration_flags_out_of_range() {
    let dir = setup(&[("cal.csv", b"stretch,eps_r\n1,6\n")]);
    fails(
        dir.path(),
        &[
            "calibrate",
            "permittivity",
            "--data",
            "cal.csv",
            "--a",
            "-1",
        ],
        2,
        &["deg: usage error: --a -1: must be a finite number > 0"],
        &["cal.csv"],
    );
    fails(
        dir.path(),
        &[
            "calibrate",
            "mechanical",
            "--data",
            "cal.csv",
            "--branches",
            "99",
        ],
        2,
        &["deg: usage error: --branches 99: at most"],
        &["cal.csv"],
    );
}

// ---- numeric edge cases (found while writing the fuzz targets; add fuzzer finds here) ----

/// Times far from the first one lose their difference once it is subtracted (trace time is
/// measured from the first row): 1 and 2 both become 1e20 s.
#[test]
fn trace_times_that_coincide_after_the_shift() {
    bad_trace(
        b"time_s,stretch\n-1e20,2\n1,2.6\n2,2.7\n",
        &["deg: bad.csv:4: column `time_s`: 2e0 s cannot be told from the previous row's 1e0 s once the first time -1e20 s is subtracted"],
    );
}

/// A step of one subnormal between two different stretches overflows the interpolant's slope.
#[test]
fn trace_too_steep_to_interpolate() {
    bad_trace(
        b"time_s,stretch\n0,2\n5e-324,2.6\n1,2.7\n",
        &["deg: bad.csv:3: column `stretch`: the change from 2 to 2.6 in 5e-324 s since the previous row is too steep to interpolate"],
    );
}

/// A tiny strain rate puts a stretch at an infinite time t = ln(λ)/δ̇.
#[test]
fn calibration_stretch_at_an_infinite_time() {
    bad_calibration(
        "mechanical",
        b"strain_rate_per_s,stretch,nominal_stress_pa\n1e-310,2,10\n",
        &["deg: cal.csv:2: column `stretch`: 2 at strain rate 1e-310 1/s is reached at t = ln(λ)/δ̇ = inf s"],
    );
}
