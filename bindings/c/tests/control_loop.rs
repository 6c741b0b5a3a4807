//! examples/control_loop.c compiled with the system's C compiler against the host libraries
//! (static and shared) gives, bit for bit, the hash of every step's output that the same loop
//! gives on deg-core in Rust.

mod support;

use std::path::Path;
use std::process::Command;
use support::{control_loop_in_rust, crate_dir, deps_dir, value};

/// Compiles the example with `link` (the library and what it needs), runs it, returns its
/// output after checking it passed.
fn build_and_run(name: &str, link: &[&str]) -> String {
    let dir = deps_dir().join("c-example");
    std::fs::create_dir_all(&dir).expect("create the build folder");
    let exe = dir.join(name);
    let src = crate_dir().join("examples/control_loop.c");
    let status = Command::new("cc")
        .args([
            "-std=c99",
            "-O2",
            "-Wall",
            "-Wextra",
            "-Werror",
            "-ffp-contract=off",
        ])
        .arg("-I")
        .arg(crate_dir().join("include"))
        .arg(&src)
        .args(link)
        .arg("-o")
        .arg(&exe)
        .status()
        .expect("run cc");
    assert!(status.success(), "cc failed on {}", src.display());
    // Without cargo's LD_LIBRARY_PATH, which lists target/release/ ahead of the RUNPATH: a
    // stale libdeg_c.so there would be loaded instead of the one in the deps folder built now.
    let out = Command::new(&exe)
        .env_remove("LD_LIBRARY_PATH")
        .output()
        .expect("run the example");
    let text = String::from_utf8_lossy(&out.stdout).into_owned();
    assert!(
        out.status.success(),
        "{name} failed ({}):\n{text}",
        out.status
    );
    assert_eq!(value(&text, "result"), "pass", "{text}");
    text
}

fn lib(name: &str) -> String {
    let path = deps_dir().join(name);
    assert!(
        Path::new(&path).exists(),
        "{} was not built",
        path.display()
    );
    path.display().to_string()
}

#[test]
fn c_example_matches_rust_bit_for_bit() {
    let (hash, cycles) = control_loop_in_rust();
    let expected = format!("{hash:016x}");

    let static_out = build_and_run(
        "control_loop_static",
        &[
            &lib("libdeg_c.a"),
            "-lgcc_s",
            "-lutil",
            "-lrt",
            "-lpthread",
            "-lm",
            "-ldl",
            "-lc",
        ],
    );
    let dir = deps_dir().display().to_string();
    let rpath = format!("-Wl,-rpath,{dir}");
    let _ = lib("libdeg_c.so");
    let shared_out = build_and_run("control_loop_shared", &["-L", &dir, "-ldeg_c", &rpath]);

    for (how, out) in [("static", &static_out), ("shared", &shared_out)] {
        println!("C example ({how} library): hash {}", value(out, "hash"));
        assert_eq!(
            value(out, "hash"),
            expected,
            "{how}: C and Rust differ:\n{out}"
        );
        assert_eq!(value(out, "cycles"), cycles.to_string(), "{out}");
        assert_eq!(
            out.lines().filter(|l| l.starts_with("cycle=")).count(),
            4,
            "{out}"
        );
    }
    println!("Rust loop: hash {expected}, {cycles} cycles");
}
