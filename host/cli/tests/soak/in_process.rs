//! Cases run in the soak's own process: the command line parsed, then `deg_host::run` under
//! `catch_unwind`, the exit status mapped as `deg_host::main` maps it, standard output and
//! error sent to files. Some hundred times cheaper than a process per case.

use super::check::Run;
use super::gen::Case;
use super::stdio::Redirect;
use clap::FromArgMatches;
use std::cell::RefCell;
use std::panic::{self, AssertUnwindSafe};
use std::path::Path;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Mutex;

static PANIC: Mutex<Option<String>> = Mutex::new(None);
static IN_CASE: AtomicBool = AtomicBool::new(false);

thread_local! {
    /// `deg`'s command, reused by every case (`try_get_matches_from_mut` is made for that:
    /// `Cli::try_parse_from` would build the whole tree again each time).
    static COMMAND: RefCell<clap::Command> = RefCell::new(super::gen::command());
}

/// Keeps a panic's message and place during a case for the soak instead of printing it;
/// the soak's own panics print as usual.
pub fn install_panic_hook() {
    let default = panic::take_hook();
    panic::set_hook(Box::new(move |info| {
        if !IN_CASE.load(Ordering::SeqCst) {
            return default(info);
        }
        let message = info
            .payload()
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| info.payload().downcast_ref::<String>().cloned())
            .unwrap_or_default();
        let at = info
            .location()
            .map(|l| format!("{}:{}", l.file(), l.line()))
            .unwrap_or_default();
        let mut p = PANIC.lock().unwrap_or_else(|e| e.into_inner());
        p.get_or_insert(format!("{message} at {at}"));
    }));
}

/// Runs `case` in this process; its working directory must be the sandbox. `io` is a
/// directory outside the sandbox for the stdout and stderr files.
pub fn run(case: &Case, io: &Path) -> Run {
    let (out, err) = (io.join("stdout"), io.join("stderr"));
    *PANIC.lock().unwrap_or_else(|e| e.into_inner()) = None;
    let start = cpu_time();
    let code = {
        let _redirect = Redirect::to(&out, &err);
        let argv = std::iter::once("deg".to_string()).chain(case.args.iter().cloned());
        IN_CASE.store(true, Ordering::SeqCst);
        let code = panic::catch_unwind(AssertUnwindSafe(|| {
            let parsed = COMMAND.with_borrow_mut(|cmd| cmd.try_get_matches_from_mut(argv));
            let cli = parsed.and_then(|m| deg_host::Cli::from_arg_matches(&m));
            match cli {
                Err(e) => e.exit_code(),
                Ok(cli) => match deg_host::run(&cli) {
                    Ok(()) => 0,
                    Err(e) => {
                        eprintln!("deg: {e}");
                        e.exit_code()
                    }
                },
            }
        }));
        IN_CASE.store(false, Ordering::SeqCst);
        code
    };
    let panic = PANIC.lock().unwrap_or_else(|e| e.into_inner()).take();
    Run {
        panic: panic.or_else(|| code.is_err().then(|| "a panic".to_string())),
        code: code.ok(),
        time: cpu_time().saturating_sub(start),
        stdout: std::fs::read(&out).unwrap_or_default(),
        stderr: std::fs::read(&err).unwrap_or_default(),
        ..Run::default()
    }
}

/// The CPU time of this process so far, all threads (user and system): what a case costs,
/// unlike wall time, on a loaded machine.
pub fn cpu_time() -> std::time::Duration {
    // SAFETY: getrusage writes the struct it is given.
    let usage = unsafe {
        let mut u: libc::rusage = std::mem::zeroed();
        libc::getrusage(libc::RUSAGE_SELF, &mut u);
        u
    };
    let t = |tv: libc::timeval| {
        std::time::Duration::from_micros(tv.tv_sec as u64 * 1_000_000 + tv.tv_usec as u64)
    };
    t(usage.ru_utime) + t(usage.ru_stime)
}
