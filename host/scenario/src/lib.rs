//! # deg-scenario: what to run
//!
//! The settings of a run in layers, each value with its origin ([`settings`]: defaults ←
//! preset ← scenario file ← flags), scenario files ([`scenario_file`]), the built-in presets
//! ([`presets`]), recorded traces ([`trace`]), the resolved, checked scenario ([`scenario`])
//! and the case ready to run ([`case`]). No command line: the `deg` crate maps its flags onto
//! [`settings::Settings`].

pub mod case;
mod composed;
pub mod csv_lines;
pub mod effect;
pub mod input;
pub mod preflight;
pub mod presets;
pub mod registry;
pub mod scenario;
mod scenario_drive;
pub mod scenario_file;
mod scenario_model;
pub mod settings;
pub mod si;
pub mod trace;
pub mod trace_features;
mod trace_rows;
pub mod waves;
