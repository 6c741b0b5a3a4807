//! The outputs of one run, committed together: while a [`transaction`] is open every complete
//! output waits as its temporary file; the transaction renames them all when it succeeds and
//! removes them all when it fails. SIGINT and SIGTERM remove every temporary file too.

use super::staged::Staged;
use crate::error::{HostError, OutputError};
use std::path::PathBuf;
use std::sync::{Mutex, MutexGuard, Once};

/// Exit status after SIGINT (128 + 2, the shell's convention).
pub const EXIT_SIGINT: i32 = 130;
/// Exit status after SIGTERM (128 + 15).
pub const EXIT_SIGTERM: i32 = 143;

/// The process's outputs in flight.
struct State {
    /// Open transactions (nested ones commit with the outermost).
    depth: usize,
    /// Complete outputs waiting for the commit.
    waiting: Vec<Staged>,
    /// Every temporary file that exists (written or waiting), for the signal handler.
    temps: Vec<PathBuf>,
}

static STATE: Mutex<State> = Mutex::new(State {
    depth: 0,
    waiting: Vec::new(),
    temps: Vec::new(),
});

/// The state, also after a panic elsewhere (it holds no invariant a panic could break).
fn state() -> MutexGuard<'static, State> {
    STATE.lock().unwrap_or_else(|e| e.into_inner())
}

/// Runs `body` as one transaction: its outputs appear together when it returns `Ok` (and the
/// commit succeeds) or an error that [keeps them](HostError::keeps_outputs), none when it
/// fails otherwise.
pub fn transaction<T>(body: impl FnOnce() -> Result<T, HostError>) -> Result<T, HostError> {
    state().depth += 1;
    let result = body();
    let mut s = state();
    s.depth -= 1;
    if s.depth > 0 {
        return result;
    }
    let waiting = std::mem::take(&mut s.waiting);
    let committed = match &result {
        Err(e) if !e.keeps_outputs() => {
            drop(waiting);
            Ok(())
        }
        _ => commit_all(waiting),
    };
    s.temps.clear();
    drop(s);
    let value = result?;
    committed?;
    Ok(value)
}

/// Creates a temporary file for an output, registered for the cleanup on a signal (under the
/// lock, so that no signal falls between its creation and its registration).
pub(super) fn stage(
    create: impl FnOnce() -> Result<Staged, OutputError>,
) -> Result<Staged, OutputError> {
    let mut s = state();
    let staged = create()?;
    s.temps.push(staged.temp_path());
    Ok(staged)
}

/// A complete output: waits for the transaction's commit, or is committed now outside one.
pub(super) fn finish(staged: Staged) -> Result<(), OutputError> {
    let mut s = state();
    let path = staged.target.path();
    if s.waiting.iter().any(|w| w.target.path() == path) {
        return Err(OutputError::Twice {
            path: staged.target.shown.clone(),
        });
    }
    if s.depth > 0 {
        s.waiting.push(staged);
        return Ok(());
    }
    let temp = staged.temp_path();
    s.temps.retain(|t| *t != temp);
    commit_all(vec![staged])
}

/// Forgets a temporary file removed by its owner.
pub(super) fn forget(staged: Staged) {
    let temp = staged.temp_path();
    let mut s = state();
    drop(staged);
    s.temps.retain(|t| *t != temp);
}

/// Renames every output onto its target, after checking that none of the targets has become
/// a link or a special file meanwhile (a refusal then touches no target). The renames
/// themselves are the one step that is not all-or-none: each is atomic, and they follow each
/// other within microseconds in directories already checked.
fn commit_all(waiting: Vec<Staged>) -> Result<(), OutputError> {
    for w in &waiting {
        w.still_safe()?;
    }
    let mut rest = waiting.into_iter();
    for w in rest.by_ref() {
        if let Err(e) = w.commit() {
            drop(rest.collect::<Vec<_>>());
            return Err(e);
        }
    }
    Ok(())
}

/// On SIGINT or SIGTERM: removes every temporary file and exits with [`EXIT_SIGINT`] or
/// [`EXIT_SIGTERM`]. Installed once; a later call does nothing.
///
/// signal-hook's iterator runs the cleanup on a thread of its own, outside the signal handler,
/// where taking a lock and removing files is allowed (in the handler it would not be). A commit
/// in progress holds the lock, so a signal during one lets it finish: the outputs then all
/// appear, never some.
#[cfg(unix)]
pub fn remove_temporaries_on_signal() -> std::io::Result<()> {
    use signal_hook::consts::{SIGINT, SIGTERM};
    static ONCE: Once = Once::new();
    let mut result = Ok(());
    ONCE.call_once(|| {
        result = signal_hook::iterator::Signals::new([SIGINT, SIGTERM]).map(|mut signals| {
            std::thread::spawn(move || {
                if let Some(signal) = signals.forever().next() {
                    let mut s = state();
                    for temp in s.temps.drain(..) {
                        let _ = std::fs::remove_file(temp);
                    }
                    std::process::exit(if signal == SIGINT {
                        EXIT_SIGINT
                    } else {
                        EXIT_SIGTERM
                    });
                }
            });
        });
    });
    result
}

/// Elsewhere the system's default handling stays (and with it any temporary file).
#[cfg(not(unix))]
pub fn remove_temporaries_on_signal() -> std::io::Result<()> {
    Ok(())
}
