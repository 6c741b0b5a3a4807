//! The error a model's constructor returns for an invalid parameter.

use crate::registry::{ParamField, Range, Shape};
use core::fmt;

/// A parameter outside its valid range, found when a model is built.
///
/// `field` identifies the parameter ([`ParamError::name`] is its dotted path as the docs name
/// it, for example `circuit.rs_ohm`), `index` the element of a list or per-branch field,
/// `value` the value given (widened to f64), `expected` the valid range in words.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParamError {
    /// The offending field.
    pub field: ParamField,
    /// The element of a list field (α) or the branch of a per-branch field; `None` for a scalar.
    pub index: Option<usize>,
    /// The rejected value.
    pub value: f64,
    /// What would have been accepted, e.g. `"finite and > 0"`.
    pub expected: &'static str,
}

/// The names of the four α, element by element.
const ALPHA_NAMES: [&str; 4] = [
    "permittivity.alpha[0]",
    "permittivity.alpha[1]",
    "permittivity.alpha[2]",
    "permittivity.alpha[3]",
];

impl ParamError {
    /// A rejected `value` of `field` (element `index`), expected `expected`.
    pub fn new<T: crate::Real>(
        field: ParamField,
        index: Option<usize>,
        value: T,
        expected: &'static str,
    ) -> Self {
        ParamError {
            field,
            index,
            value: value.to_f64(),
            expected,
        }
    }

    /// Dotted path of the offending field, e.g. `"material.branches[].beta"` (a branch field
    /// names no branch: see [`ParamError::index`]) or `"permittivity.alpha[0]"`.
    pub fn name(&self) -> &'static str {
        match (self.field, self.index) {
            (ParamField::PermittivityAlpha, Some(i)) => {
                ALPHA_NAMES.get(i).copied().unwrap_or("permittivity.alpha")
            }
            (field, _) => field.name(),
        }
    }
}

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "invalid parameter {} = {}: expected {}",
            self.name(),
            self.value,
            self.expected
        )
    }
}

impl core::error::Error for ParamError {}

/// Checks `value` lies in `range`.
pub(crate) fn check<T: crate::Real>(
    field: ParamField,
    index: Option<usize>,
    value: T,
    range: &Range,
) -> Result<T, ParamError> {
    if range.contains(value.to_f64()) {
        Ok(value)
    } else {
        Err(ParamError::new(field, index, value, range.expected))
    }
}

/// Checks the values of one registry row: `get(i)` for each element of its `shape` (`branches`
/// elements for a per-branch row), skipping the elements the parameters do not have.
#[inline(always)]
pub(crate) fn check_row<T: crate::Real>(
    field: ParamField,
    shape: Shape,
    branches: usize,
    range: &Range,
    get: impl Fn(usize) -> Option<T>,
) -> Result<(), ParamError> {
    let (len, indexed) = match shape {
        Shape::Scalar => (1, false),
        Shape::List(n) => (n, true),
        Shape::PerBranch => (branches, true),
    };
    for i in 0..len {
        if let Some(value) = get(i) {
            let value = value.to_f64();
            if !range.contains(value) {
                return Err(rejected(field, indexed.then_some(i), value, range.expected));
            }
        }
    }
    Ok(())
}

/// The error of a rejected value: out of line, so that a check that passes costs one
/// comparison chain.
#[cold]
#[inline(never)]
fn rejected(
    field: ParamField,
    index: Option<usize>,
    value: f64,
    expected: &'static str,
) -> ParamError {
    ParamError {
        field,
        index,
        value,
        expected,
    }
}

/// Checks `value` is finite and strictly positive.
pub(crate) fn positive<T: crate::Real>(field: ParamField, value: T) -> Result<T, ParamError> {
    check(field, None, value, &Range::POSITIVE)
}

/// Checks `value` is finite and lies in `[lo, hi]`.
pub(crate) fn within<T: crate::Real>(
    field: ParamField,
    value: T,
    lo: f64,
    hi: f64,
    expected: &'static str,
) -> Result<T, ParamError> {
    check(field, None, value, &Range::closed(lo, hi, expected))
}
