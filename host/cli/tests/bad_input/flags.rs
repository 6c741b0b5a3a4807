//! Bad flags and combinations of flags: exit 2 with the flag named, before any work.

use crate::bad_flags;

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
