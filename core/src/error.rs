//! The error a model's constructor returns for an invalid parameter.

use core::fmt;

/// A parameter outside its valid range, found when a model is built.
///
/// `field` is the parameter's path as the docs name it (for example `circuit.rs_ohm`),
/// `value` the value given (widened to f64), `expected` the valid range in words.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParamError {
    /// Dotted path of the offending field, e.g. `"material.branches[0].beta"`.
    pub field: &'static str,
    /// The rejected value.
    pub value: f64,
    /// What would have been accepted, e.g. `"finite and > 0"`.
    pub expected: &'static str,
}

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "invalid parameter {} = {}: expected {}",
            self.field, self.value, self.expected
        )
    }
}

impl core::error::Error for ParamError {}

/// Checks `value` is finite and strictly positive.
pub(crate) fn positive<T: crate::Real>(field: &'static str, value: T) -> Result<T, ParamError> {
    if value.is_finite() && value > T::ZERO {
        Ok(value)
    } else {
        Err(ParamError {
            field,
            value: value.to_f64(),
            expected: "finite and > 0",
        })
    }
}

/// Checks `value` is finite and ≥ 0.
pub(crate) fn non_negative<T: crate::Real>(field: &'static str, value: T) -> Result<T, ParamError> {
    if value.is_finite() && value >= T::ZERO {
        Ok(value)
    } else {
        Err(ParamError {
            field,
            value: value.to_f64(),
            expected: "finite and >= 0",
        })
    }
}

/// Checks `value` is finite and lies in `[lo, hi]`.
pub(crate) fn within<T: crate::Real>(
    field: &'static str,
    value: T,
    lo: f64,
    hi: f64,
    expected: &'static str,
) -> Result<T, ParamError> {
    let v = value.to_f64();
    if value.is_finite() && v >= lo && v <= hi {
        Ok(value)
    } else {
        Err(ParamError {
            field,
            value: v,
            expected,
        })
    }
}
