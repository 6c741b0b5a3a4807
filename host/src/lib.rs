//! # deg-host: the host side of deg
//!
//! Reference solver, scenarios, trace replay, core-versus-reference comparison, sweeps and
//! plots, and the `deg` command. Data flows one way: excitation ([`signal`]) → engine (the core
//! or the reference) → samples and energies ([`record`]) → tools.

pub mod calibrate;
pub mod error;
pub mod lambda_max;
pub mod model;
pub mod paper;
pub mod record;
pub mod reference;
pub mod signal;
// The `deg` command line (scenarios, core runner, trace replay, compare, plots).
pub mod atomic_write;
pub mod case;
pub mod cli;
pub mod compare;
pub mod core_run;
pub mod plot;
pub mod presets;
pub mod progress;
pub mod report;
pub mod scenario;
pub mod scenario_file;
pub mod settings;
pub mod simulation;
pub mod sweep;
pub mod timeseries;
pub mod trace;

pub use deg_core as core;
pub use error::HostError;
pub use model::{ModelSpec, PaperModel};
