//! Numeric edge cases of the kind the fuzz targets explore (fuzz/, scripts/fuzz); every crash
//! or hang the fuzzer finds goes here, its input inline.

use crate::{bad_calibration, bad_trace};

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
