//! # deg-sim: a run of the model on the host
//!
//! The model spec ([`model`]), the excitation ([`signal`]), what a run is asked for and returns
//! ([`request`]), the two engines (the fixed-step core, [`core_run`], and the adaptive reference
//! solver, [`reference`](mod@reference)) behind one entry point ([`simulation::run`]), the
//! records of a run ([`record`], [`report`], [`timeseries`]) and the one writer of output files
//! ([`output`]). No command line, no plotting. Data flows one way: excitation → engine →
//! samples and energies → tools.

pub mod balance;
pub mod choice;
pub mod control_run;
pub mod core_run;
mod core_tally;
pub mod cycle_row;
pub mod engine;
pub mod error;
pub mod failure;
pub mod finite;
mod finite_walk;
pub mod model;
pub mod number;
pub mod output;
pub mod progress;
pub mod record;
pub mod reference;
pub mod report;
pub mod request;
pub mod signal;
pub mod simulation;
mod step_inputs;
pub mod timeseries;
mod warm_up;

pub use deg_core as core;
pub use deg_core::choice;
pub use engine::{Engine, Precision};
pub use error::HostError;
pub use model::{ModelSpec, PaperModel};
