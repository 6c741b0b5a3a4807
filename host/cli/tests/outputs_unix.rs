//! The output rules that only Unix has: device nodes, FIFOs, symbolic links, modes, and
//! SIGINT/SIGTERM during a run and during a write (see outputs.rs for the rest).
//!
//! The tests run as root here, and root passes every permission check of the system: the
//! read-only cases rest on deg's own rule (it looks at the mode's write bits too), which holds
//! for any user, so they pass the same way as root or not.
#![cfg(unix)]

mod output_support;

use output_support::*;
use std::fs;
use std::os::unix::fs::{symlink, FileTypeExt, PermissionsExt};
use std::path::Path;
use std::process::Command;
use std::process::Stdio;
use std::time::{Duration, Instant};

fn mode(path: &Path) -> u32 {
    fs::metadata(path).unwrap().permissions().mode() & 0o7777
}

fn chmod(path: &Path, mode: u32) {
    fs::set_permissions(path, fs::Permissions::from_mode(mode)).unwrap();
}

#[test]
fn dev_null_is_refused_and_stays_a_device() {
    let dir = tempfile::tempdir().unwrap();
    let out = run_in(dir.path(), &["--out", "/dev/null"]);
    refused(&out, 1, &["/dev/null: it is a character device", "give -"]);
    assert!(fs::metadata("/dev/null")
        .unwrap()
        .file_type()
        .is_char_device());
    // Through a link too; the link stays.
    symlink("/dev/null", dir.path().join("null")).unwrap();
    refused(
        &run_in(dir.path(), &["--out", "null"]),
        1,
        &["character device"],
    );
    assert!(fs::symlink_metadata(dir.path().join("null"))
        .unwrap()
        .is_symlink());
}

#[test]
fn a_fifo_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let made = Command::new("mkfifo").arg(dir.path().join("pipe")).status();
    assert!(made.unwrap().success());
    refused(
        &run_in(dir.path(), &["--out", "pipe"]),
        1,
        &["pipe: it is a named pipe (FIFO)"],
    );
    assert!(fs::metadata(dir.path().join("pipe"))
        .unwrap()
        .file_type()
        .is_fifo());
    assert_eq!(names(dir.path()), ["pipe"]);
}

#[test]
fn a_symlink_is_written_through_and_stays() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    fs::create_dir(d.join("data")).unwrap();
    fs::write(d.join("data/real.csv"), "old\n").unwrap();
    chmod(&d.join("data/real.csv"), 0o640);
    symlink("data/real.csv", d.join("link.csv")).unwrap();
    let out = run_in(d, &["--out", "link.csv"]);
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(fs::symlink_metadata(d.join("link.csv"))
        .unwrap()
        .is_symlink());
    assert_eq!(
        fs::read_link(d.join("link.csv")).unwrap(),
        Path::new("data/real.csv")
    );
    assert!(is_csv(&d.join("data/real.csv")));
    assert_eq!(mode(&d.join("data/real.csv")), 0o640);
    assert_eq!(names(d), ["data", "link.csv"]);
    assert_eq!(names(&d.join("data")), ["real.csv"]);
}

#[test]
fn a_chain_of_links_is_followed_to_the_file() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    fs::write(d.join("f"), "old\n").unwrap();
    symlink("f", d.join("l1")).unwrap();
    symlink("l1", d.join("l2")).unwrap();
    let out = run_in(d, &["--out", "l2"]);
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(is_csv(&d.join("f")));
    assert!(fs::symlink_metadata(d.join("l2")).unwrap().is_symlink());
}

#[test]
fn a_dangling_symlink_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    symlink("gone.csv", d.join("link.csv")).unwrap();
    let out = run_in(d, &["--out", "link.csv"]);
    refused(
        &out,
        1,
        &["link.csv: it is a symbolic link to gone.csv, which does not exist"],
    );
    assert_eq!(names(d), ["link.csv"]);
    assert!(fs::symlink_metadata(d.join("link.csv"))
        .unwrap()
        .is_symlink());
}

#[test]
fn a_symlink_to_a_directory_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    fs::create_dir(d.join("sub")).unwrap();
    symlink("sub", d.join("link")).unwrap();
    refused(
        &run_in(d, &["--out", "link"]),
        1,
        &["link: that names a directory"],
    );
    assert!(names(&d.join("sub")).is_empty());
    assert!(fs::symlink_metadata(d.join("link")).unwrap().is_symlink());
}

#[test]
fn an_existing_file_keeps_its_mode() {
    let dir = tempfile::tempdir().unwrap();
    for m in [0o600, 0o640, 0o755, 0o604] {
        let path = dir.path().join(format!("x{m:o}.csv"));
        fs::write(&path, "old\n").unwrap();
        chmod(&path, m);
        let name = path.file_name().unwrap().to_str().unwrap().to_string();
        let out = run_in(dir.path(), &["--out", &name]);
        assert!(out.status.success(), "{}", stderr(&out));
        assert!(is_csv(&path));
        assert_eq!(mode(&path), m, "{name}");
    }
}

#[test]
fn a_read_only_file_is_refused_also_for_root() {
    let dir = tempfile::tempdir().unwrap();
    for m in [0o444, 0o400, 0o000] {
        let path = dir.path().join("ro.csv");
        fs::write(&path, "old\n").unwrap();
        chmod(&path, m);
        refused(
            &run_in(dir.path(), &["--out", "ro.csv"]),
            1,
            &["ro.csv: the file is read-only"],
        );
        assert_eq!(mode(&path), m);
        chmod(&path, 0o600);
        assert_eq!(fs::read_to_string(&path).unwrap(), "old\n");
    }
    assert_eq!(names(dir.path()), ["ro.csv"]);
}

#[test]
fn a_read_only_directory_is_refused_also_for_root() {
    let dir = tempfile::tempdir().unwrap();
    let ro = dir.path().join("ro");
    fs::create_dir(&ro).unwrap();
    fs::write(ro.join("x.csv"), "old\n").unwrap();
    chmod(&ro, 0o555);
    for target in ["ro/new.csv", "ro/x.csv"] {
        let out = run_in(dir.path(), &["--out", target]);
        refused(&out, 1, &["directory ro is read-only"]);
    }
    let out = run_in(dir.path(), &["--out", "ok.csv", "--plot", "ro/fig"]);
    refused(&out, 1, &["read-only"]);
    chmod(&ro, 0o755);
    assert_eq!(names(&ro), ["x.csv"]);
    assert_eq!(fs::read_to_string(ro.join("x.csv")).unwrap(), "old\n");
    assert_eq!(names(dir.path()), ["ro"]);
}

#[test]
fn a_symlinked_directory_cannot_reach_a_read_only_system_file() {
    // A directory link into a "system" directory whose file is read-only (as /etc/shadow
    // is): root's run is refused, the file is untouched.
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    fs::create_dir(d.join("etc")).unwrap();
    fs::write(d.join("etc/shadow"), "secret\n").unwrap();
    chmod(&d.join("etc/shadow"), 0o400);
    symlink("etc", d.join("tmpdir")).unwrap();
    refused(&run_in(d, &["--out", "tmpdir/shadow"]), 1, &["read-only"]);
    chmod(&d.join("etc/shadow"), 0o600);
    assert_eq!(
        fs::read_to_string(d.join("etc/shadow")).unwrap(),
        "secret\n"
    );
    assert_eq!(names(&d.join("etc")), ["shadow"]);
}

/// Starts a long `deg run --out big.csv`, waits until `ready` holds for the directory,
/// sends `signal` and requires exit status `code`, no output and no temporary file.
fn interrupted(signal: &str, code: i32, ready: impl Fn(&Path) -> bool) {
    let dir = tempfile::tempdir().unwrap();
    let mut child = Command::new(DEG)
        .args([
            "run",
            "--duration",
            "2000",
            "--every",
            "2",
            "--out",
            "big.csv",
            "--quiet",
        ])
        .current_dir(dir.path())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let start = Instant::now();
    while !ready(dir.path()) {
        assert!(start.elapsed() < Duration::from_secs(120), "never ready");
        assert!(child.try_wait().unwrap().is_none(), "deg ended early");
        std::thread::sleep(Duration::from_millis(20));
    }
    let pid = child.id().to_string();
    assert!(Command::new("kill")
        .args(["-s", signal, &pid])
        .status()
        .unwrap()
        .success());
    let status = child.wait().unwrap();
    assert_eq!(status.code(), Some(code), "{signal}");
    assert!(
        names(dir.path()).is_empty(),
        "{signal}: {:?}",
        names(dir.path())
    );
}

/// A temporary file of the output with data in it (the check before the run creates an
/// empty one for a moment).
fn writing(dir: &Path) -> bool {
    names(dir).iter().any(|n| {
        n.starts_with(".big.csv.")
            && n.ends_with(".part")
            && fs::metadata(dir.join(n)).is_ok_and(|m| m.len() > 0)
    })
}

#[test]
fn sigint_during_the_write_removes_the_temporary_file() {
    interrupted("INT", 130, writing);
}

#[test]
fn sigterm_during_the_write_removes_the_temporary_file() {
    interrupted("TERM", 143, writing);
}

#[test]
fn signals_during_the_run_leave_nothing() {
    let started = Instant::now();
    interrupted("INT", 130, |_| {
        started.elapsed() > Duration::from_millis(300)
    });
    let started = Instant::now();
    interrupted("TERM", 143, |_| {
        started.elapsed() > Duration::from_millis(300)
    });
}
