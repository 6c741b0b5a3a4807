//! What the output tests share: a short `deg run` in a directory, and what it left there.

// Each output test file uses a part of it.
#![allow(dead_code)]

#[path = "../support/mod.rs"]
mod support;

use std::fs;
use std::path::Path;
use std::process::{Command, Output};
pub use support::DEG;

/// `deg run` short enough to be quick, with `extra` flags, in `dir`.
pub fn run_in(dir: &Path, extra: &[&str]) -> Output {
    run_with_env(dir, extra, None)
}

/// `deg run` as [`run_in`], with the full-disk hook set to `limit` bytes if given.
pub fn run_with_env(dir: &Path, extra: &[&str], limit: Option<u64>) -> Output {
    let mut cmd = Command::new(DEG);
    cmd.args(["run", "--duration", "0.2"])
        .args(extra)
        .current_dir(dir);
    if let Some(n) = limit {
        cmd.env("DEG_TEST_WRITE_LIMIT", n.to_string());
    }
    cmd.output().expect("the deg binary runs")
}

pub fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// Requires exit status `code` and every needle in stderr.
pub fn refused(out: &Output, code: i32, needles: &[&str]) {
    let text = stderr(out);
    assert_eq!(out.status.code(), Some(code), "{text}");
    for n in needles {
        assert!(text.contains(n), "missing {n:?} in: {text}");
    }
}

/// The names in `dir`, sorted (hidden ones too: a `.part` file left behind shows here).
pub fn names(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

pub fn is_csv(path: &Path) -> bool {
    fs::read_to_string(path).is_ok_and(|t| t.starts_with("t_s,stretch,"))
}
