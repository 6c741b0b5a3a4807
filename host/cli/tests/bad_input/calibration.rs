//! Bad calibration CSV given to `deg calibrate`, and calibration flags out of range.

use crate::{bad_calibration, deg, fails, setup, TENSILE};
use std::path::Path;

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
