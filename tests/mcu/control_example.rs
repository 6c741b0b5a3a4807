//! The docs' control-loop example image.

use crate::firmware::qemu;

#[test]
#[ignore = "needs QEMU and the thumbv7em target: run scripts/mcu-check"]
fn control_loop_example_runs() {
    let run = qemu("control", false);
    let out = &run.output;
    assert_eq!(run.status, 0, "the control image failed:\n{out}");
    assert_eq!(
        out.lines().filter(|l| l.starts_with("cycle=")).count(),
        4,
        "{out}"
    );
    assert!(out.contains("result=pass"), "{out}");
}
