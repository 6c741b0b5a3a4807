//! The core on an emulated Cortex-M4F: the firmware in `firmware/` built for
//! thumbv7em-none-eabihf and run under QEMU (mps2-an386), checked against the host.
//!
//! - [`paper_case::paper_case_is_bit_identical_to_the_host`]: the `paper` image (VE, f32, the paper's case,
//!   201 000 steps) gives the same hash of every step's output, the same cycle count, the same
//!   last cycle and the same [200, 201] s window, bit for bit, as the same loop on the host.
//! - [`budgets::instructions_per_step_within_budget`]: instructions per `step` for HYP, VC and VE in f32
//!   (average and largest over the 201 000 steps), counted exactly with `-icount shift=7`.
//! - [`budgets::stack_per_step_within_budget`]: stack a step uses (painted stack), ≤ 512 B.
//! - [`flash::core_flash_within_budget`]: flash the model takes in the image, within its budget (the
//!   16 KiB target printed).
//! - [`control_example::control_loop_example_runs`]: the docs' control-loop image runs and passes.
//! - [`controller::controller_in_the_loop_is_bit_identical_and_within_budget`]: the `controller` image
//!   (the harvesting controller choosing the priming voltage for 300 cycles of a generated
//!   sea) is bit-identical to the host's run of the same loop ([`controller::host_controlled_case`]), and
//!   a decision takes at most [`controller::DECISION_BUDGET`] instructions.
//!
//! They need qemu-system-arm, the thumbv7em-none-eabihf target and a firmware build, so they
//! are ignored by default: `scripts/mcu-check` sets everything up and runs them.
//!
//! These files share no code with the firmware except deg-core itself: the host's loop in
//! [`paper_case::host_paper_case`] is a copy of the one in firmware/src/bin/paper.rs, statement for
//! statement, and must stay so.

mod budgets;
mod control_example;
mod controller;
mod firmware;
mod flash;
mod paper_case;
mod records;
