//! deg-host: the host side of deg (reference solver, scenarios, replay, comparison, plots).
//!
//! A stub until the host issue lands; it re-exports the core so that tools can depend on it.
pub use deg_core as core;
