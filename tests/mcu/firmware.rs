//! Building the firmware images and running them under QEMU.

use std::fs::{self, File};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::OnceLock;

/// Limit on one QEMU run, s (the longest, `budget`, takes ~4 s).
const QEMU_TIMEOUT_S: u32 = 120;

fn firmware_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("firmware")
}

fn target_dir() -> PathBuf {
    firmware_dir().join("target")
}

pub(crate) fn image(name: &str) -> PathBuf {
    target_dir()
        .join("thumbv7em-none-eabihf")
        .join("release")
        .join(name)
}

/// Builds every firmware image once per test run (release, LTO), in firmware/'s own workspace
/// with its own target dir and .cargo/config.toml.
pub(crate) fn build_firmware() {
    static BUILT: OnceLock<Result<(), String>> = OnceLock::new();
    let result = BUILT.get_or_init(|| {
        let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
        let mut cmd = Command::new(cargo);
        cmd.current_dir(firmware_dir())
            .args(["build", "--release", "--bins"])
            .env("CARGO_TARGET_DIR", target_dir())
            .stdin(Stdio::null());
        // What the test's own build used must not leak into the firmware's.
        for var in [
            "RUSTFLAGS",
            "CARGO_ENCODED_RUSTFLAGS",
            "CARGO_BUILD_RUSTFLAGS",
            "CARGO_BUILD_TARGET",
            "CARGO_BUILD_TARGET_DIR",
            "RUSTC_WRAPPER",
            "RUSTC_WORKSPACE_WRAPPER",
        ] {
            cmd.env_remove(var);
        }
        let status = cmd.status().map_err(|e| format!("cannot run cargo: {e}"))?;
        if status.success() {
            Ok(())
        } else {
            Err(format!(
                "firmware build failed ({status}); needs `rustup target add thumbv7em-none-eabihf`"
            ))
        }
    });
    if let Err(e) = result {
        panic!("{e}");
    }
}

/// What a QEMU run printed and its exit status.
pub(crate) struct Run {
    pub(crate) status: i32,
    pub(crate) output: String,
}

/// Runs an image under QEMU (with the instruction counter when `icount`), output to a file
/// under firmware/target/mcu/, bounded by `timeout`.
pub(crate) fn qemu(name: &str, icount: bool) -> Run {
    build_firmware();
    let log_dir = target_dir().join("mcu");
    fs::create_dir_all(&log_dir).expect("create firmware/target/mcu");
    let log = log_dir.join(format!("{name}.out"));
    let file = File::create(&log).expect("create the QEMU log");
    let mut cmd = Command::new("timeout");
    cmd.args([
        "--kill-after=5",
        &QEMU_TIMEOUT_S.to_string(),
        "qemu-system-arm",
    ])
    .args(["-machine", "mps2-an386", "-cpu", "cortex-m4", "-nographic"])
    .args(["-semihosting-config", "enable=on,target=native"]);
    if icount {
        cmd.args(["-icount", "shift=7"]);
    }
    cmd.arg("-kernel")
        .arg(image(name))
        .stdin(Stdio::null())
        .stdout(file.try_clone().expect("clone the log handle"))
        .stderr(file);
    let status = cmd
        .status()
        .unwrap_or_else(|e| panic!("cannot run timeout/qemu-system-arm: {e}"));
    let output = fs::read_to_string(&log).expect("read the QEMU log");
    let status = status.code().unwrap_or(-1);
    assert_ne!(
        status, 124,
        "QEMU ran {name} for more than {QEMU_TIMEOUT_S} s; output:\n{output}"
    );
    Run { status, output }
}

/// The `paper` run, once per test process.
pub(crate) fn paper_run() -> &'static Run {
    static RUN: OnceLock<Run> = OnceLock::new();
    RUN.get_or_init(|| qemu("paper", false))
}

/// The `budget` run (with `-icount shift=7`), once per test process.
pub(crate) fn budget_run() -> &'static Run {
    static RUN: OnceLock<Run> = OnceLock::new();
    RUN.get_or_init(|| qemu("budget", true))
}
