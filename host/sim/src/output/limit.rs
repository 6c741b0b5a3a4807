//! A test hook that simulates a full disk: with `DEG_TEST_WRITE_LIMIT=N` in the environment,
//! the outputs of the process may write N bytes in all, and every write after those fails as
//! the system fails when the disk is full (`ENOSPC`). Without the variable it costs one load
//! per write.

use std::io::{self, Write};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::OnceLock;

/// The environment variable of the hook.
pub const VARIABLE: &str = "DEG_TEST_WRITE_LIMIT";

/// The bytes left before the simulated disk is full, if the hook is set.
fn budget() -> Option<&'static AtomicU64> {
    static BUDGET: OnceLock<Option<AtomicU64>> = OnceLock::new();
    BUDGET
        .get_or_init(|| {
            let text = std::env::var(VARIABLE).ok()?;
            text.trim().parse().ok().map(AtomicU64::new)
        })
        .as_ref()
}

/// A writer that stops, as a full disk does, once the budget is spent.
pub struct Limited<W>(pub W);

impl<W: Write> Write for Limited<W> {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        let Some(left) = budget() else {
            return self.0.write(buf);
        };
        let want = buf.len() as u64;
        let granted = left
            .fetch_update(Ordering::Relaxed, Ordering::Relaxed, |l| {
                Some(l.saturating_sub(want))
            })
            .unwrap_or(0)
            .min(want);
        if granted == 0 && want > 0 {
            return Err(disk_full());
        }
        self.0.write(&buf[..granted as usize])
    }

    fn flush(&mut self) -> io::Result<()> {
        self.0.flush()
    }
}

/// The system's own error for a full disk.
#[cfg(unix)]
fn disk_full() -> io::Error {
    rustix::io::Errno::NOSPC.into()
}

#[cfg(not(unix))]
fn disk_full() -> io::Error {
    io::Error::from(io::ErrorKind::StorageFull)
}
