//! Errors of the host tools. Every error says what went wrong and where (file:line\[:column\]
//! for bad input files, the flag, the output path); [`HostError::exit_code`] maps it to the
//! process exit status.

use std::fmt;
use std::io;
use std::path::PathBuf;

mod failure;
mod output;
mod reference;

pub use failure::{BuiltInError, CompareError, FitError, InternalError, SearchError};
pub use output::{DrawError, OutputError};
pub use reference::ReferenceError;

/// A failure of a host tool.
#[derive(Debug, thiserror::Error)]
pub enum HostError {
    /// Bad command-line usage (flags, values, combinations): exit status 2.
    #[error("usage error: {0}")]
    Usage(String),
    /// Bad content in an input file: exit status 1.
    #[error("{}", Located { path, line: *line, column: *column, message })]
    Input {
        /// The file.
        path: PathBuf,
        /// 1-based line, if known.
        line: Option<usize>,
        /// 1-based column, if known.
        column: Option<usize>,
        /// What is wrong and what was expected.
        message: String,
    },
    /// A model parameter rejected by the core: exit status 1 (2 if it came from a flag; the
    /// caller decides by wrapping it in `Usage`).
    #[error("{0}")]
    Param(#[from] deg_core::ParamError),
    /// An output that cannot be written: exit status 1.
    #[error("error: {0}")]
    Output(#[from] OutputError),
    /// The reference solver refused its input or failed: exit status 1.
    #[error("error: {0}")]
    Reference(#[from] ReferenceError),
    /// A built-in preset or default that the model rejects: exit status 1.
    #[error("error: {0}")]
    BuiltIn(#[from] BuiltInError),
    /// A model with more Maxwell branches than the core is compiled for: exit status 1.
    #[error("error: the core supports at most {max} Maxwell branches; this model has {branches}")]
    TooManyBranches {
        /// The model's branches.
        branches: usize,
        /// The most the core runs.
        max: usize,
    },
    /// A search (Λmax, the sign change of η, a stretch of given capacitance) without a
    /// result: exit status 1.
    #[error("error: {0}")]
    Search(#[from] SearchError),
    /// A calibration fit that found no parameters: exit status 1.
    #[error("error: {0}")]
    Fit(#[from] FitError),
    /// Core and reference runs that cannot be compared, or differ beyond the limit: exit
    /// status 1.
    #[error("error: {0}")]
    Compare(#[from] CompareError),
    /// Points of a sweep that failed (each reported before): exit status 1.
    #[error("error: {failed} of {total} points failed")]
    PointsFailed {
        /// Failed points.
        failed: usize,
        /// All points.
        total: usize,
    },
    /// A broken invariant of deg itself (a bug, not bad input): exit status 1.
    #[error("error: internal: {0}")]
    Internal(#[from] InternalError),
    /// A number that is not finite, or parameters that cannot give finite numbers together
    /// ([`crate::finite`]): exit status 1.
    #[error("error: {0}")]
    Numbers(#[from] crate::finite::NumbersError),
    /// A system call that failed outside any named output: exit status 1.
    #[error("error: {0}")]
    Io(#[from] io::Error),
    /// A part of a larger job that failed, named, with its own error: exit status 1.
    #[error("error: {part}: {source}")]
    During {
        /// The part, e.g. "loops at 1 Hz".
        part: String,
        /// Its error.
        source: Box<dyn std::error::Error + Send + Sync>,
    },
}

impl HostError {
    /// The process exit status for this error: 2 for usage errors, 1 otherwise.
    pub fn exit_code(&self) -> i32 {
        match self {
            HostError::Usage(_) => 2,
            _ => 1,
        }
    }

    /// Whether this error is a verdict on outputs that are complete (some points of a sweep
    /// failed, and are marked in its output; `compare --max-rel-err` exceeded): the run's
    /// outputs are kept, where any other error discards them.
    pub fn keeps_outputs(&self) -> bool {
        matches!(
            self,
            HostError::PointsFailed { .. } | HostError::Compare(CompareError::Tolerance { .. })
        )
    }

    /// For a failure while running (not of the input or the settings), its message without
    /// the `error: ` prefix; `None` for bad input, parameters and outputs.
    pub fn failure(&self) -> Option<String> {
        match self {
            HostError::Usage(_)
            | HostError::Input { .. }
            | HostError::Param(_)
            | HostError::Output(_)
            | HostError::Reference(_) => None,
            HostError::BuiltIn(e) => Some(e.to_string()),
            HostError::Search(e) => Some(e.to_string()),
            HostError::Fit(e) => Some(e.to_string()),
            HostError::Compare(e) => Some(e.to_string()),
            HostError::Io(e) => Some(e.to_string()),
            HostError::Numbers(e) => Some(e.to_string()),
            HostError::During { part, source } => Some(format!("{part}: {source}")),
            HostError::Internal(e) => Some(format!("internal: {e}")),
            HostError::TooManyBranches { .. } | HostError::PointsFailed { .. } => {
                let text = self.to_string();
                Some(text.trim_start_matches("error: ").to_string())
            }
        }
    }

    /// An input error at `path:line`.
    pub fn input(
        path: impl Into<PathBuf>,
        line: Option<usize>,
        message: impl Into<String>,
    ) -> Self {
        HostError::Input {
            path: path.into(),
            line,
            column: None,
            message: message.into(),
        }
    }
}

/// `path[:line[:column]]: message`.
struct Located<'a> {
    path: &'a PathBuf,
    line: Option<usize>,
    column: Option<usize>,
    message: &'a str,
}

impl fmt::Display for Located<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.path.display())?;
        if let Some(l) = self.line {
            write!(f, ":{l}")?;
            if let Some(c) = self.column {
                write!(f, ":{c}")?;
            }
        }
        write!(f, ": {}", self.message)
    }
}
