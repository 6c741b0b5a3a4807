//! What the command's integration tests share: running the `deg` binary of this build.

// Each test file uses a part of it.
#![allow(dead_code)]

use std::path::Path;
use std::process::{Command, Output};

/// The `deg` binary of this build.
pub const DEG: &str = env!("CARGO_BIN_EXE_deg");

/// Runs `deg args` in the test's working directory.
pub fn deg(args: &[&str]) -> Output {
    Command::new(DEG)
        .args(args)
        .output()
        .expect("the deg binary runs")
}

/// Runs `deg args` in `dir`.
pub fn deg_in(dir: &Path, args: &[&str]) -> Output {
    Command::new(DEG)
        .args(args)
        .current_dir(dir)
        .output()
        .expect("the deg binary runs")
}

/// Runs `deg args`, requires it to succeed and parses its stdout as JSON.
pub fn deg_json(args: &[&str]) -> serde_json::Value {
    let out = deg(args);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_str(&String::from_utf8_lossy(&out.stdout)).expect("JSON")
}

/// Checks that the section between `<!-- NAME:begin -->` and `<!-- NAME:end -->` of `doc`
/// (relative to the repository) is `generated`; with `DEG_UPDATE_DOCS` set, writes it there
/// instead. `command` is how to update it, for the failure's message.
pub fn generated_section(doc: &str, name: &str, generated: &str, command: &str) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .join(doc);
    let docs = std::fs::read_to_string(&path).unwrap();
    let (begin, end) = (
        format!("<!-- {name}:begin -->\n"),
        format!("<!-- {name}:end -->"),
    );
    let start = docs.find(&begin).expect("begin marker") + begin.len();
    let stop = docs.find(&end).expect("end marker");
    if std::env::var_os("DEG_UPDATE_DOCS").is_some() {
        let updated = format!("{}{generated}{}", &docs[..start], &docs[stop..]);
        std::fs::write(&path, updated).unwrap();
        return;
    }
    assert_eq!(
        &docs[start..stop],
        generated,
        "{doc} is stale: run {command}"
    );
}
