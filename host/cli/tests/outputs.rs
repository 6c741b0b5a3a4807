//! The rules for output paths (docs/errors.md, "Outputs"), tried on the `deg` binary: what an
//! `--out` or `--plot` may name, and that the outputs of a run appear together or not at all
//! (a full disk simulated by the `DEG_TEST_WRITE_LIMIT` hook, SIGINT and SIGTERM).
//!
//! The tests run as root here, and root passes every permission check of the system: the
//! read-only cases therefore rest on deg's own rule (it looks at the mode's write bits too),
//! which holds for any user, and they pass the same way as root or not.

mod support;

use std::fs;
use std::path::Path;
use std::process::{Command, Output};
use support::DEG;

/// `deg run` short enough to be quick, with `extra` flags, in `dir`.
fn run_in(dir: &Path, extra: &[&str]) -> Output {
    run_with_env(dir, extra, None)
}

fn run_with_env(dir: &Path, extra: &[&str], limit: Option<u64>) -> Output {
    let mut cmd = Command::new(DEG);
    cmd.args(["run", "--duration", "0.2"])
        .args(extra)
        .current_dir(dir);
    if let Some(n) = limit {
        cmd.env("DEG_TEST_WRITE_LIMIT", n.to_string());
    }
    cmd.output().expect("the deg binary runs")
}

fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// Requires exit status `code` and every needle in stderr.
fn refused(out: &Output, code: i32, needles: &[&str]) {
    let text = stderr(out);
    assert_eq!(out.status.code(), Some(code), "{text}");
    for n in needles {
        assert!(text.contains(n), "missing {n:?} in: {text}");
    }
}

/// The names in `dir`, sorted (hidden ones too: a `.part` file left behind shows here).
fn names(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

fn is_csv(path: &Path) -> bool {
    fs::read_to_string(path).is_ok_and(|t| t.starts_with("t_s,stretch,"))
}

#[test]
fn a_directory_is_refused_as_the_file() {
    let dir = tempfile::tempdir().unwrap();
    fs::create_dir(dir.path().join("d")).unwrap();
    refused(
        &run_in(dir.path(), &["--out", "d"]),
        1,
        &["d: that names a directory"],
    );
    refused(
        &run_in(dir.path(), &["--out", "new/"]),
        1,
        &["names a directory"],
    );
    assert_eq!(names(dir.path()), ["d"]);
    assert!(names(&dir.path().join("d")).is_empty());
}

#[test]
fn a_missing_directory_is_named() {
    let dir = tempfile::tempdir().unwrap();
    let out = run_in(dir.path(), &["--out", "no/such/x.csv"]);
    refused(&out, 1, &["directory no/such does not exist"]);
    assert!(names(dir.path()).is_empty());
}

#[test]
fn standard_output_is_dash() {
    let dir = tempfile::tempdir().unwrap();
    let out = run_in(dir.path(), &["--out", "-"]);
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(String::from_utf8_lossy(&out.stdout).starts_with("t_s,stretch,"));
    assert!(names(dir.path()).is_empty(), "no file named -");
}

#[test]
fn a_long_name_is_said_to_be_too_long() {
    let dir = tempfile::tempdir().unwrap();
    let long = "a".repeat(300);
    refused(
        &run_in(dir.path(), &["--out", &long]),
        1,
        &["file name is too long", "300 bytes"],
    );
    assert!(names(dir.path()).is_empty());
    // A name just under the limit works: its temporary file's name is shortened to fit.
    let near = format!("{}.csv", "b".repeat(250));
    let out = run_in(dir.path(), &["--out", &near]);
    assert!(out.status.success(), "{}", stderr(&out));
    assert_eq!(names(dir.path()), [near.clone()]);
    assert!(is_csv(&dir.path().join(&near)));
}

#[test]
fn writing_the_input_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    fs::write(dir.path().join("s.toml"), "# no settings\n").unwrap();
    let out = run_in(dir.path(), &["--scenario", "s.toml", "--out", "s.toml"]);
    refused(&out, 2, &["that is the input file"]);
    assert_eq!(
        fs::read_to_string(dir.path().join("s.toml")).unwrap(),
        "# no settings\n"
    );
}

#[test]
fn a_plot_name_with_an_extension_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    for name in ["fig.png", "fig.svg", "plots/run.v2", "-"] {
        let out = run_in(dir.path(), &["--out", "x.csv", "--plot", name]);
        refused(
            &out,
            2,
            &["--plot", "give a directory", "without an extension"],
        );
    }
    assert!(
        names(dir.path()).is_empty(),
        "nothing written, x.csv neither"
    );
}

#[test]
fn a_plot_prefix_gives_distinct_names() {
    let dir = tempfile::tempdir().unwrap();
    let out = run_in(dir.path(), &["--out", "x.csv", "--plot", "fig"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let mut want: Vec<String> = ["timeseries", "stress-loop", "charge-loop"]
        .iter()
        .flat_map(|f| [format!("fig-{f}.png"), format!("fig-{f}.svg")])
        .collect();
    want.push("x.csv".into());
    want.sort();
    assert_eq!(names(dir.path()), want);
}

#[test]
fn two_outputs_of_one_run_on_one_file_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let out = run_in(
        dir.path(),
        &["--out", "fig-timeseries.svg", "--plot", "fig"],
    );
    refused(
        &out,
        1,
        &[
            "fig-timeseries.svg",
            "two outputs of this run name the same file",
        ],
    );
    assert!(names(dir.path()).is_empty());
}

/// A full disk at `limit` bytes: the run fails with the system's message and no output (nor
/// temporary file) appears; an existing output keeps its old content.
fn full_disk_leaves_nothing(limit: u64) {
    let dir = tempfile::tempdir().unwrap();
    fs::write(dir.path().join("x.csv"), "old\n").unwrap();
    let out = run_with_env(dir.path(), &["--out", "x.csv", "--plot", "p/"], Some(limit));
    refused(&out, 1, &["cannot write", "No space left on device"]);
    // The figures' directory is created once the CSV is complete, and stays, empty.
    let left = names(dir.path());
    assert!(
        left == ["x.csv"] || left == ["p", "x.csv"],
        "{limit}: {left:?}"
    );
    if left.len() == 2 {
        assert!(
            names(&dir.path().join("p")).is_empty(),
            "{limit}: no figure"
        );
    }
    assert_eq!(
        fs::read_to_string(dir.path().join("x.csv")).unwrap(),
        "old\n"
    );
}

#[test]
fn a_full_disk_during_a_later_output_leaves_no_output() {
    // How much the run writes in all, and its CSV alone, with no limit.
    let dir = tempfile::tempdir().unwrap();
    let out = run_in(dir.path(), &["--out", "x.csv", "--plot", "p/"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let csv = fs::metadata(dir.path().join("x.csv")).unwrap().len();
    let figures: u64 = fs::read_dir(dir.path().join("p"))
        .unwrap()
        .map(|e| e.unwrap().metadata().unwrap().len())
        .sum();
    assert!(csv > 10_000 && figures > 10_000, "{csv} {figures}");
    // The disk fills in the CSV, in the first figure, in the last one.
    for limit in [0, csv / 2, csv + 10, csv + figures - 10] {
        full_disk_leaves_nothing(limit);
    }
}

#[test]
fn a_full_disk_in_a_single_output_leaves_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let out = run_with_env(dir.path(), &["--out", "x.csv"], Some(1000));
    refused(&out, 1, &["cannot write x.csv", "No space left on device"]);
    assert!(names(dir.path()).is_empty());
}

#[test]
fn a_verdict_on_complete_outputs_keeps_them() {
    // compare --max-rel-err exceeded: exit 1, and the report asked for is written.
    let dir = tempfile::tempdir().unwrap();
    let out = Command::new(DEG)
        .args([
            "compare",
            "--window-start",
            "2",
            "--max-rel-err",
            "1e-12",
            "-q",
        ])
        .args(["--out", "cmp.txt"])
        .current_dir(dir.path())
        .output()
        .unwrap();
    refused(&out, 1, &["exceeds --max-rel-err"]);
    assert_eq!(names(dir.path()), ["cmp.txt"]);
    assert!(fs::metadata(dir.path().join("cmp.txt")).unwrap().len() > 100);
}

#[test]
fn a_failed_control_run_creates_no_plot_directory() {
    let dir = tempfile::tempdir().unwrap();
    fs::write(dir.path().join("t.csv"), "time_s\n0\n1\n").unwrap();
    let out = Command::new(DEG)
        .args(["control", "t.csv", "--plot", "figs/"])
        .current_dir(dir.path())
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1), "{}", stderr(&out));
    assert_eq!(names(dir.path()), ["t.csv"]);
}

#[cfg(unix)]
mod unix {
    use super::*;
    use std::os::unix::fs::{symlink, FileTypeExt, PermissionsExt};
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
}
