//! Bad trace CSV given to `deg replay`: structure, numbers, limits, encodings, files.

use crate::{bad_trace, deg, fails, setup};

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
    // One rise and fall from a minimum to a minimum is no complete cycle: the whole
    // second is one row, marked partial (docs/replay.md, "Partial cycles").
    assert_eq!(
        o.stdout.matches("\"partial\": true").count(),
        1,
        "{}",
        o.stdout
    );
    assert!(
        !o.stdout.contains("\"partial\": false"),
        "no complete cycle in 1 s: {}",
        o.stdout
    );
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
