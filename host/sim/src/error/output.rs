//! Outputs that cannot be written or drawn, each with the path or the figure it was meant for.

use std::io;
use std::path::{Path, PathBuf};

/// An output that cannot be written, with the path it was meant for.
#[derive(Debug, thiserror::Error)]
pub enum OutputError {
    /// The target names a directory, not a file.
    #[error("cannot write {}: that names a directory (expected a file name, e.g. {})", .path.display(), .path.join("out.csv").display())]
    IsDirectory {
        /// The target.
        path: PathBuf,
    },
    /// The target is a device node, a FIFO or a socket, which a regular file must not replace.
    #[error("cannot write {}: it is a {kind}, not a regular file; outputs go to regular files \
             (for standard output leave the option off or give -)", .path.display())]
    Special {
        /// The target.
        path: PathBuf,
        /// What it is ("character device", "named pipe (FIFO)", ...).
        kind: &'static str,
    },
    /// The target is a symbolic link to nothing.
    #[error("cannot write {}: it is a symbolic link to {}, which does not exist \
             (a link is written through only to an existing file)", .path.display(), .points_to.display())]
    DanglingLink {
        /// The link.
        path: PathBuf,
        /// What it points to.
        points_to: PathBuf,
    },
    /// The target exists and is read-only.
    #[error("cannot write {}: the file is read-only (mode {mode:04o}); make it writable or \
             write to another file", .path.display())]
    ReadOnlyFile {
        /// The target.
        path: PathBuf,
        /// Its permission bits.
        mode: u32,
    },
    /// The target's directory takes no new files.
    #[error("cannot write {}: directory {} is read-only (no new file can be created in it)", .path.display(), .dir.display())]
    ReadOnlyDirectory {
        /// The target.
        path: PathBuf,
        /// Its directory.
        dir: PathBuf,
    },
    /// The file name is longer than the file system takes.
    #[error("cannot write {}: the file name is too long for the file system ({bytes} bytes; \
             most take at most 255)", .path.display())]
    NameTooLong {
        /// The target.
        path: PathBuf,
        /// Length of its file name in bytes.
        bytes: usize,
    },
    /// Two outputs of one run name the same file.
    #[error("cannot write {}: two outputs of this run name the same file", .path.display())]
    Twice {
        /// The target.
        path: PathBuf,
    },
    /// The target was replaced by a link or a special file while the run was writing.
    #[error("cannot write {}: it was replaced by a link or a special file during the run; \
             no output was written", .path.display())]
    Changed {
        /// The target.
        path: PathBuf,
    },
    /// The target's directory is missing or is not a directory.
    #[error("cannot write {}: {}", .path.display(), no_directory(dir, *exists))]
    NoDirectory {
        /// The target.
        path: PathBuf,
        /// Its directory.
        dir: PathBuf,
        /// Whether `dir` exists (as something other than a directory).
        exists: bool,
    },
    /// No file can be created in the target's directory.
    #[error("cannot write {}: cannot create a file in {}: {reason}", .path.display(), .dir.display())]
    Create {
        /// The target.
        path: PathBuf,
        /// Its directory.
        dir: PathBuf,
        /// The system's reason.
        reason: String,
    },
    /// Writing or renaming the file failed.
    #[error("cannot write {}: {source}", .path.display())]
    Io {
        /// The target.
        path: PathBuf,
        /// The system's error.
        source: io::Error,
    },
    /// Writing to stdout failed (other than a closed pipe).
    #[error("cannot write to stdout: {0}")]
    Stdout(io::Error),
    /// An output directory that cannot be created.
    #[error("cannot create {}: {source}", .path.display())]
    CreateDirectory {
        /// The directory.
        path: PathBuf,
        /// The system's error.
        source: io::Error,
    },
    /// A plot directory that cannot be created.
    #[error("cannot create plot directory {}: {source}", .path.display())]
    PlotDirectory {
        /// The directory given.
        path: PathBuf,
        /// The system's error.
        source: io::Error,
    },
    /// A plot directory's place taken by something other than a directory.
    #[error("cannot create plot directory {}: {} is not a directory", .path.display(), .dir.display())]
    PlotDirectoryTaken {
        /// The directory given.
        path: PathBuf,
        /// What stands in its way.
        dir: PathBuf,
    },
    /// A figure the plotting backend failed to draw.
    #[error("cannot draw {name}: {reason}")]
    Draw {
        /// The figure's file.
        name: String,
        /// The backend's reason.
        reason: DrawError,
    },
    /// A value that cannot be serialised as JSON.
    #[error("cannot format JSON: {0}")]
    Json(serde_json::Error),
}

/// Why the plotting backend failed (its errors are generic over the backend, so they are kept
/// as their text).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{0}")]
pub struct DrawError(pub String);

impl DrawError {
    /// The backend's error as text.
    pub fn from_backend(e: impl std::fmt::Display) -> Self {
        DrawError(e.to_string())
    }
}

/// Why `dir` cannot take the output.
fn no_directory(dir: &Path, exists: bool) -> String {
    if exists {
        format!("{} is not a directory", dir.display())
    } else {
        format!("directory {} does not exist", dir.display())
    }
}
