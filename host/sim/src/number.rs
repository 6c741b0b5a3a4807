//! How deg prints a number, in one place: CSV cells, tables, figure labels and every error or
//! warning message go through this module.
//!
//! The rule:
//! - [`number`] is the shortest text that reads back to the same `f64` (Rust's `{}` and `{:e}`
//!   are both shortest round-trip), written plainly when [`PLAIN_MIN`] ≤ |x| < [`PLAIN_MAX`]
//!   (or x = 0) and in exponent form outside (`4.5e-8`, `1e8`), so that neither 1e300 nor
//!   1e-300 prints as hundreds of digits.
//! - A quantity deg derived (a product such as steps × dt, a mean) carries float noise in its
//!   last digits (4.990000000000009). Messages print it with [`derived`]: rounded to
//!   [`MESSAGE_DIGITS`] significant digits, then written by the same rule. A value the user gave
//!   is printed with [`number`], so the message quotes it exactly.
//! - Aligned tables print a stated number of decimals with [`decimals`] (the same exponent form
//!   above [`PLAIN_MAX`]; never "-0.0000"), and labels that should read short use [`trimmed`]
//!   (decimals with trailing zeros dropped).
//! - A value that is not finite prints as `NaN`, `inf` or `-inf`.
//!
//! JSON is written by serde_json, whose float text is also shortest round-trip.

/// The smallest magnitude written plainly: below it [`number`] uses an exponent (0.001 but
/// 1e-4).
pub const PLAIN_MIN: f64 = 1e-3;

/// The magnitude from which [`number`] and [`decimals`] use an exponent (9999999 but 1e7).
pub const PLAIN_MAX: f64 = 1e7;

/// Significant digits of a derived quantity in a message (see [`derived`]).
pub const MESSAGE_DIGITS: usize = 6;

/// Whether `x` is written without an exponent.
fn plain(x: f64) -> bool {
    x == 0.0 || (PLAIN_MIN..PLAIN_MAX).contains(&x.abs())
}

/// The shortest text that reads back to `x`; an exponent outside
/// [`PLAIN_MIN`] ≤ |x| < [`PLAIN_MAX`]. Negative zero prints as `0`.
pub fn number(x: f64) -> String {
    if x == 0.0 {
        "0".into()
    } else if !x.is_finite() || plain(x) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

/// `x` rounded to `digits` significant digits (at least 1, at most 17), written by
/// [`number`]'s rule: `significant(4.990000000000009, 6)` is `4.99`.
pub fn significant(x: f64, digits: usize) -> String {
    number(round_significant(x, digits))
}

/// `x` rounded to `digits` significant digits (1 to 17), as the nearest `f64`.
pub fn round_significant(x: f64, digits: usize) -> f64 {
    if !x.is_finite() || x == 0.0 {
        return x;
    }
    let digits = digits.clamp(1, 17);
    // `{:.*e}` rounds the exact binary value correctly; reading it back gives the nearest f64.
    format!("{:.*e}", digits - 1, x).parse().unwrap_or(x)
}

/// A quantity deg derived, for a message: [`MESSAGE_DIGITS`] significant digits.
pub fn derived(x: f64) -> String {
    significant(x, MESSAGE_DIGITS)
}

/// `x` with `places` decimals for an aligned table column; from [`PLAIN_MAX`] on, an exponent
/// with `places` decimals in the mantissa. A value that rounds to zero prints without a sign.
pub fn decimals(x: f64, places: usize) -> String {
    if !x.is_finite() {
        return format!("{x}");
    }
    if x.abs() >= PLAIN_MAX {
        return format!("{x:.places$e}");
    }
    let s = format!("{x:.places$}");
    match s.strip_prefix('-') {
        Some(rest) if rest.bytes().all(|b| b == b'0' || b == b'.') => rest.to_string(),
        _ => s,
    }
}

/// [`decimals`] with trailing zeros (and a trailing point) dropped: `trimmed(1.5, 3)` is `1.5`,
/// `trimmed(-0.0001, 3)` is `0`.
pub fn trimmed(x: f64, places: usize) -> String {
    let s = decimals(x, places);
    let (mantissa, exponent) = match s.find('e') {
        Some(i) => s.split_at(i),
        None => (s.as_str(), ""),
    };
    let mantissa = if mantissa.contains('.') {
        mantissa.trim_end_matches('0').trim_end_matches('.')
    } else {
        mantissa
    };
    format!("{mantissa}{exponent}")
}
