//! The core's own unit tests: what is internal to the crate (the diode solve, the tabulated
//! exponential, compensated sums, the cycle tracker, the registry against the constructors).
//! Tests across crates (physics against the reference solver, the MCU) live in the root
//! package's tests/.

mod bit_ranges;
mod compensated;
mod cycle;
mod diode;
mod exp_table;
mod ln_positive;
mod registry;
