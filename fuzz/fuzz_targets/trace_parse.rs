//! `trace::parse` on arbitrary bytes: it never panics; an error names `file:line`; an accepted
//! trace has ≥ 2 rows and a finite positive span, and its interpolant is finite everywhere and
//! stays within the limits the samples were checked against (PCHIP does not overshoot).
#![no_main]

use deg_host::signal::Excitation;
use deg_host::trace::{parse, TraceLimits};
use deg_host::HostError;
use libfuzzer_sys::fuzz_target;
use std::path::Path;

const LIMITS: TraceLimits = TraceLimits {
    stretch_min: 0.2,
    stretch_max: 20.0,
    battery_max_v: 1e5,
};

fuzz_target!(|data: &[u8]| {
    match parse(Path::new("fuzz.csv"), data, &LIMITS, (1000.0, 0.5)) {
        Ok(trace) => {
            assert!(trace.rows >= 2, "{} rows", trace.rows);
            assert!(
                trace.span_s > 0.0 && trace.span_s.is_finite(),
                "span {}",
                trace.span_s
            );
            let exc = &trace.excitation;
            let slack = 1e-9;
            let times = (0..=256)
                .map(|i| trace.span_s * f64::from(i) / 256.0)
                .chain([-1.0, trace.span_s + 1.0, trace.span_s * 1e-9]);
            for t in times {
                let l = exc.stretch(t);
                assert!(
                    l.is_finite()
                        && l >= LIMITS.stretch_min * (1.0 - slack)
                        && l <= LIMITS.stretch_max * (1.0 + slack),
                    "stretch({t}) = {l}"
                );
                let r = exc.stretch_rate(t);
                assert!(r.is_finite(), "stretch_rate({t}) = {r}");
                let b = exc.battery_v(t);
                assert!(
                    b.is_finite() && b.abs() <= LIMITS.battery_max_v * (1.0 + slack),
                    "battery_v({t}) = {b}"
                );
            }
        }
        Err(e) => {
            let text = e.to_string();
            assert!(text.starts_with("fuzz.csv:"), "{text}");
            assert!(
                matches!(e, HostError::Input { line: Some(_), .. }),
                "an error without a line: {text}"
            );
        }
    }
});
