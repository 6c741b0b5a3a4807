//! End-to-end tests of the `deg` binary: exit statuses, error messages with file:line[:column],
//! no partial output files, the JSON shapes of `cycle`, `replay` and `compare`, and the paper's
//! tables reproduced through the shipped scenario files.

use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::Output;
use support::deg;

#[path = "../support/mod.rs"]
mod support;

mod cycle;
mod reference;
mod replay;
mod run;
mod scenario_files;
mod usage;

fn repo(path: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .join(path)
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn ok(args: &[&str]) -> String {
    let o = deg(args);
    assert_eq!(o.status.code(), Some(0), "deg {args:?}: {}", stderr(&o));
    stdout(&o)
}

fn json(args: &[&str]) -> Value {
    let text = ok(args);
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("deg {args:?}: {e}: {text}"))
}

fn status(args: &[&str]) -> (i32, String) {
    let o = deg(args);
    (o.status.code().unwrap_or(-1), stderr(&o))
}

fn files_in(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

const CYCLE_KEYS: [&str; 10] = [
    "e_in",
    "e_out",
    "delta_e",
    "e_c",
    "d_diode",
    "d_rs",
    "d_ri",
    "d_viscous",
    "w_mech",
    "eta",
];
