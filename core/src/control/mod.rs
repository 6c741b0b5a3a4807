//! A harvesting controller: at each cycle boundary it chooses the next cycle's priming
//! (battery) voltage by simulating the coming cycle ahead with a copy of the model.
//!
//! The stretch is imposed by the sea or the walker; what the electronics choose is the priming
//! voltage φo. ΔE = E_out − E_in grows roughly with φo², and so do the peak field
//! E = φC/h (docs/model.md §3) and the electrical stress that takes the membrane's tension away
//! (docs/model.md §5). The [`Controller`] predicts the coming cycle as a repeat of the last one (its
//! stretch kept decimated in a fixed buffer, [`StretchMemory`]), searches a bounded set of
//! candidate voltages within a ramp limit of the present one on a copy of the model (by
//! bisection, [`max_replays`] replays), and keeps the highest whose predicted peak E/E_B stays
//! within a margin and whose membrane keeps its tension. The field ratio E/E_B is the model's own
//! ([`crate::Generator::margins`], the breakdown law of its parameters, docs/model.md §13).

mod controller;
mod decision;
mod drain;
mod envelope;
mod memory;
mod replay;
mod revision;
mod sea;
mod search;
mod settings;

pub use controller::Controller;
pub use decision::{ControlFlags, Decision, Prediction};
pub use envelope::{Stroke, StrokeEnvelope, MAX_ENVELOPE_CYCLES};
pub use memory::StretchMemory;
pub use sea::{splitmix_uniform, Sea, SeaSettings};
pub use search::max_replays;
pub use settings::{ControlSettings, MAX_CANDIDATES};
