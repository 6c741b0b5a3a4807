//! Cases run as child processes of the `deg` binary: what only a process shows (clap's own
//! exit statuses and output, standard input and output, SIGINT and SIGTERM during a write),
//! under a timeout, so that the values that cost unbounded work are soaked too.

use super::check::Run;
use super::gen::Case;
use super::rng::Rng;
use std::io::{Read, Write};
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// The `deg` binary of this build.
pub const DEG: &str = env!("CARGO_BIN_EXE_deg");

/// When to interrupt a run, and with which signal.
#[derive(Clone, Copy, Debug)]
pub struct Interrupt {
    /// Time after the start.
    pub after: Duration,
    /// SIGINT or SIGTERM.
    pub signal: i32,
}

/// A case that writes enough to be interrupted mid-write: a long run's CSV, a replay's plots.
pub fn interrupted_case(rng: &mut Rng, case: &mut Case) -> Interrupt {
    let duration = rng.pick(&["20", "50", "100"]).to_string();
    let target = rng.pick(&["new.csv", "exist.csv", "link.csv"]).to_string();
    let mut args: Vec<String> = ["run", "--duration", &duration, "--out", &target]
        .iter()
        .map(|s| s.to_string())
        .collect();
    if rng.percent(30) {
        args.extend(["--plot".to_string(), "plots/".to_string()]);
        case.targets.push("plots/".into());
    }
    case.args = args;
    case.targets.push(target);
    Interrupt {
        after: Duration::from_millis(5 + rng.below(300) as u64),
        signal: *rng.pick(&[libc::SIGINT, libc::SIGTERM]),
    }
}

/// Runs `case` in `dir` with a timeout; interrupts it if asked.
pub fn run(dir: &Path, case: &Case, timeout: Duration, interrupt: Option<Interrupt>) -> Run {
    let mut child = Command::new(DEG)
        .args(&case.args)
        .envs(case.env.iter().map(|(k, v)| (k, v)))
        .current_dir(dir)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the deg binary starts");
    let mut stdin = child.stdin.take().expect("stdin");
    let input = case.stdin.clone();
    let writer = std::thread::spawn(move || {
        let _ = stdin.write_all(&input);
    });
    let out = reader(child.stdout.take().expect("stdout"));
    let err = reader(child.stderr.take().expect("stderr"));
    let start = Instant::now();
    let mut run = Run::default();
    let mut sent = false;
    let status = loop {
        if let Some(status) = child.try_wait().expect("wait") {
            break Some(status);
        }
        if let Some(i) = interrupt.filter(|i| !sent && start.elapsed() >= i.after) {
            // SAFETY: a signal to the child this function started and has not reaped.
            unsafe { libc::kill(child.id() as i32, i.signal) };
            sent = true;
            run.signalled = true;
        }
        if start.elapsed() > timeout {
            let _ = child.kill();
            let _ = child.wait();
            run.timed_out = true;
            break None;
        }
        std::thread::sleep(Duration::from_millis(1));
    };
    let _ = writer.join();
    run.stdout = out.join().unwrap_or_default();
    run.stderr = err.join().unwrap_or_default();
    run.code = status.and_then(|s| s.code());
    run.time = start.elapsed();
    run
}

/// Reads a pipe to its end in a thread (at most 64 MiB kept).
fn reader(mut pipe: impl Read + Send + 'static) -> std::thread::JoinHandle<Vec<u8>> {
    std::thread::spawn(move || {
        let mut kept = Vec::new();
        let mut buf = [0u8; 65536];
        while let Ok(n) = pipe.read(&mut buf) {
            if n == 0 {
                break;
            }
            if kept.len() < 64 << 20 {
                kept.extend_from_slice(&buf[..n]);
            }
        }
        kept
    })
}
