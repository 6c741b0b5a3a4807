//! Standard output and error of an in-process run, sent to files and read back: `deg`
//! writes its reports through `std::io::stdout()`, which no capture in Rust's standard library
//! redirects, so the soak moves the file descriptors themselves (dup2).

use std::fs::File;
use std::io::Write;
use std::os::fd::AsRawFd;
use std::path::Path;

/// Descriptors 0, 1 and 2 pointed at files for the length of one run.
pub struct Redirect {
    saved: [i32; 3],
}

impl Redirect {
    /// Points stdin at /dev/null, stdout and stderr at `out` and `err` (truncated).
    pub fn to(out: &Path, err: &Path) -> Self {
        let _ = std::io::stdout().flush();
        let _ = std::io::stderr().flush();
        let files = [
            File::open("/dev/null").expect("/dev/null"),
            File::create(out).expect("stdout file"),
            File::create(err).expect("stderr file"),
        ];
        let mut saved = [0; 3];
        for (fd, file) in files.iter().enumerate() {
            // SAFETY: fcntl (a close-on-exec copy, so that spawned children do not inherit it) and
            // dup2 on descriptors this process owns; the saved copies are
            // restored and closed in drop.
            unsafe {
                saved[fd] = libc::fcntl(fd as i32, libc::F_DUPFD_CLOEXEC, 0);
                assert!(saved[fd] >= 0, "dup");
                assert!(libc::dup2(file.as_raw_fd(), fd as i32) >= 0, "dup2");
            }
        }
        Redirect { saved }
    }
}

impl Drop for Redirect {
    fn drop(&mut self) {
        let _ = std::io::stdout().flush();
        let _ = std::io::stderr().flush();
        for (fd, saved) in self.saved.iter().enumerate() {
            // SAFETY: restores the descriptors saved in `to`.
            unsafe {
                libc::dup2(*saved, fd as i32);
                libc::close(*saved);
            }
        }
    }
}
