//! `deg calibrate`: fit a material to test data, as the paper's section 4 ("Calibration of the
//! electro-viscoelastic model") does, by Nelder–Mead on an L2 error.
//!
//! - `deg calibrate mechanical --data FILE.csv [--branches N]`: μ and N Maxwell branches
//!   (β, Γ̇) from uniaxial tensile tests at constant strain rates ([`mechanical`], forward model
//!   [`tensile`]);
//! - `deg calibrate permittivity --data FILE.csv [--a A]`: α0..α3 of eq. (32)
//!   from ε_r at equibiaxial stretches ([`permittivity`]);
//! - `deg calibrate synth --out-dir DIR` (hidden): regenerates `data/synthetic/` ([`synth`]).
//!
//! File formats: [`data`]; outputs (table, JSON, scenario TOML, staging): [`report`]; plots:
//! [`plot`]. Usage and the synthetic data's recovery errors: `docs/calibration.md`.

pub mod data;
pub mod mechanical;
pub mod optimize;
pub mod permittivity;
pub mod plot;
pub mod report;
pub mod synth;
mod table;
pub mod tensile;
