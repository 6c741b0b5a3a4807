//! Every file deg writes goes through this module, which enforces the rules of
//! docs/errors.md ("Outputs") in one place:
//!
//! - An output is a regular file in a directory that takes new files, or `-` for standard
//!   output.
//! - A symbolic link is written through to the existing file it points to (the link stays);
//!   a link to nothing is refused, and so is a link to a directory or a special file.
//! - A directory, a device node (`/dev/null` included), a FIFO or a socket is refused with a
//!   message naming it: it is never replaced by a regular file.
//! - An existing file is replaced atomically and keeps its mode (and, run as root, its owner);
//!   a read-only file (no write bit, or not writable by this process) or a read-only directory
//!   is refused as such, also for root, who would otherwise pass every permission check.
//! - A name too long for the file system is said to be so.
//! - Each output is written to a hidden temporary file `.NAME.XXXXXX.part` in its target's
//!   directory (opened once, see [`staged`](self)), renamed onto the target only when the
//!   whole run succeeds ([`transaction`]): all outputs of a run appear together or none does,
//!   also when a later one fails (a full disk, say) or on SIGINT/SIGTERM
//!   ([`remove_temporaries_on_signal`]), which remove every temporary file.
//!
//! Only SIGKILL (or a power cut) can leave a temporary file behind; it never leaves a partial
//! target.

mod batch;
mod limit;
mod staged;
mod target;

pub use batch::{remove_temporaries_on_signal, transaction, EXIT_SIGINT, EXIT_SIGTERM};
pub use limit::VARIABLE as WRITE_LIMIT_VARIABLE;
pub use target::{resolve, Target};

use crate::error::{HostError, OutputError};
use staged::Staged;
use std::io::{self, BufWriter, Write};
use std::path::Path;

/// Whether `path` is `-`, standard output.
pub fn is_stdout(path: &Path) -> bool {
    path.as_os_str() == "-"
}

/// Writes `target` with `write`: at once outside a [`transaction`], with the transaction's
/// other outputs inside one.
pub fn write_file(
    target: &Path,
    write: impl FnOnce(&mut dyn Write) -> io::Result<()>,
) -> Result<(), HostError> {
    let checked = target::resolve(target)?;
    let staged = batch::stage(|| Staged::create(checked, ".part"))?;
    match fill(&staged, write) {
        Ok(()) => Ok(batch::finish(staged)?),
        Err(source) => {
            batch::forget(staged);
            Err(io_error(target, source))
        }
    }
}

/// Writes the whole output into the temporary file and makes it durable.
fn fill(staged: &Staged, write: impl FnOnce(&mut dyn Write) -> io::Result<()>) -> io::Result<()> {
    let mut out = BufWriter::new(limit::Limited(&staged.file));
    write(&mut out)?;
    out.flush()?;
    drop(out);
    staged.file.sync_all()
}

/// Writes to `target`, or to standard output when `target` is `None` or `-` (a closed pipe,
/// as in `deg run | head`, ends the output quietly).
pub fn write_output(
    target: Option<&Path>,
    write: impl FnOnce(&mut dyn Write) -> io::Result<()>,
) -> Result<(), HostError> {
    match target {
        Some(path) if !is_stdout(path) => write_file(path, write),
        _ => {
            let stdout = io::stdout();
            let mut out = BufWriter::new(stdout.lock());
            match write(&mut out).and_then(|_| out.flush()) {
                Err(e) if e.kind() == io::ErrorKind::BrokenPipe => Ok(()),
                Err(e) => Err(OutputError::Stdout(e).into()),
                Ok(()) => Ok(()),
            }
        }
    }
}

/// Checks, before a long run, that `target` can be written (by the rules above, and by
/// creating and removing its temporary file); `-` always can.
pub fn check_writable(target: &Path) -> Result<(), HostError> {
    if is_stdout(target) {
        return Ok(());
    }
    let checked = target::resolve(target)?;
    batch::forget(batch::stage(|| Staged::create(checked, ".part"))?);
    Ok(())
}

/// Refuses an `--out` that is one of the files being read (the trace, a scenario file): the
/// output would replace the input.
pub fn check_not_input(out: Option<&Path>, inputs: &[&Path]) -> Result<(), HostError> {
    let Some(out) = out.filter(|o| !is_stdout(o)) else {
        return Ok(());
    };
    let Ok(target) = std::fs::canonicalize(out) else {
        return Ok(()); // it does not exist yet, so it is no input
    };
    for input in inputs {
        if std::fs::canonicalize(input).is_ok_and(|i| i == target) {
            return Err(HostError::Usage(format!(
                "--out {}: that is the input file {}, which the output would replace; \
                 write to another file",
                out.display(),
                input.display()
            )));
        }
    }
    Ok(())
}

/// Writing `target` failed with `source`.
pub fn io_error(target: &Path, source: io::Error) -> HostError {
    OutputError::Io {
        path: target.to_path_buf(),
        source,
    }
    .into()
}

#[cfg(test)]
mod tests;
