//! What an output path names, and whether deg may write it: the rules of [`super`] applied to
//! one path before anything is created.

use crate::error::OutputError;
use std::ffi::OsString;
use std::fs::Metadata;
use std::io;
use std::path::{Path, PathBuf};

/// A checked output: the directory the file goes into and its name there, with what is known
/// of the file it replaces.
#[derive(Debug, Clone)]
pub struct Target {
    /// The path as the user gave it (for messages).
    pub shown: PathBuf,
    /// The directory that receives the file (a symbolic link given as the file is followed to
    /// the file it points to, so this is that file's directory).
    pub dir: PathBuf,
    /// The file's name in `dir`.
    pub name: OsString,
    /// The file being replaced, if one exists: its mode and owner are kept.
    pub existing: Option<Existing>,
}

/// The file an output replaces.
#[derive(Debug, Clone, Copy)]
pub struct Existing {
    /// Permission bits (`st_mode & 0o7777`).
    pub mode: u32,
    /// Owner and group.
    pub owner: (u32, u32),
}

impl Target {
    /// The final path (`dir/name`).
    pub fn path(&self) -> PathBuf {
        self.dir.join(&self.name)
    }
}

/// Checks `path` against the rules and says where its file goes.
pub fn resolve(path: &Path) -> Result<Target, OutputError> {
    let shown = path.to_path_buf();
    if path.as_os_str().to_string_lossy().ends_with('/') {
        return Err(OutputError::IsDirectory { path: shown });
    }
    let Some(name) = path.file_name() else {
        return Err(OutputError::IsDirectory { path: shown });
    };
    let name = name.to_os_string();
    let given_dir = parent(path);
    match std::fs::symlink_metadata(path) {
        Ok(meta) if meta.file_type().is_symlink() => through_link(path, &shown),
        Ok(meta) => existing_file(shown, given_dir, name, &meta),
        Err(e) if is_missing(&e) => new_file(shown, given_dir, name),
        Err(e) => Err(lookup_error(&shown, &given_dir, e)),
    }
}

/// A symbolic link is written through to the file it points to, which must exist; the link
/// itself stays.
fn through_link(path: &Path, shown: &Path) -> Result<Target, OutputError> {
    let points_to = std::fs::read_link(path).unwrap_or_default();
    let real = match std::fs::canonicalize(path) {
        Ok(real) => real,
        Err(e) if e.kind() == io::ErrorKind::NotFound => {
            return Err(OutputError::DanglingLink {
                path: shown.to_path_buf(),
                points_to,
            })
        }
        Err(e) => return Err(lookup_error(shown, &parent(path), e)),
    };
    let meta = std::fs::metadata(&real).map_err(|e| lookup_error(shown, &parent(&real), e))?;
    let name = real.file_name().unwrap_or_default().to_os_string();
    existing_file(shown.to_path_buf(), parent(&real), name, &meta)
}

/// An existing file: a regular file that may be written is replaced, anything else refused.
fn existing_file(
    shown: PathBuf,
    dir: PathBuf,
    name: OsString,
    meta: &Metadata,
) -> Result<Target, OutputError> {
    if meta.is_dir() {
        return Err(OutputError::IsDirectory { path: shown });
    }
    if !meta.is_file() {
        return Err(OutputError::Special {
            path: shown,
            kind: special_kind(meta),
        });
    }
    if meta.permissions().readonly() || !may_write(&dir.join(&name)) {
        return Err(OutputError::ReadOnlyFile {
            path: shown,
            mode: mode_of(meta),
        });
    }
    let dir = writable_dir(&shown, &dir)?;
    Ok(Target {
        shown,
        dir,
        name,
        existing: Some(Existing {
            mode: mode_of(meta),
            owner: owner_of(meta),
        }),
    })
}

/// A file that does not exist yet: its directory must exist and take new files.
fn new_file(shown: PathBuf, dir: PathBuf, name: OsString) -> Result<Target, OutputError> {
    let dir = writable_dir(&shown, &dir)?;
    Ok(Target {
        shown,
        dir,
        name,
        existing: None,
    })
}

/// The canonical form of `dir`, checked to be a directory that takes new files.
fn writable_dir(shown: &Path, dir: &Path) -> Result<PathBuf, OutputError> {
    let meta = match std::fs::metadata(dir) {
        Ok(m) => m,
        Err(e) if is_missing(&e) => return Err(no_directory(shown, dir)),
        Err(e) => return Err(lookup_error(shown, dir, e)),
    };
    if !meta.is_dir() {
        return Err(no_directory(shown, dir));
    }
    if meta.permissions().readonly() || !may_write(dir) {
        return Err(OutputError::ReadOnlyDirectory {
            path: shown.to_path_buf(),
            dir: dir.to_path_buf(),
        });
    }
    std::fs::canonicalize(dir).map_err(|e| lookup_error(shown, dir, e))
}

/// Nothing there: the file, or a directory on its path (a file in the way counts as that).
fn is_missing(e: &io::Error) -> bool {
    matches!(
        e.kind(),
        io::ErrorKind::NotFound | io::ErrorKind::NotADirectory
    )
}

fn no_directory(shown: &Path, dir: &Path) -> OutputError {
    OutputError::NoDirectory {
        path: shown.to_path_buf(),
        dir: dir.to_path_buf(),
        exists: dir.symlink_metadata().is_ok(),
    }
}

/// The directory part of `path` (`.` for a bare name).
pub fn parent(path: &Path) -> PathBuf {
    match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    }
}

/// An error of the system while looking `shown` up, with a name too long said plainly.
pub fn lookup_error(shown: &Path, dir: &Path, e: io::Error) -> OutputError {
    if e.kind() == io::ErrorKind::InvalidFilename {
        return name_too_long(shown);
    }
    if e.kind() == io::ErrorKind::ReadOnlyFilesystem {
        return OutputError::ReadOnlyDirectory {
            path: shown.to_path_buf(),
            dir: dir.to_path_buf(),
        };
    }
    OutputError::Io {
        path: shown.to_path_buf(),
        source: e,
    }
}

/// The file name of `shown` is longer than the file system takes.
pub fn name_too_long(shown: &Path) -> OutputError {
    let bytes = shown.file_name().map_or(0, |n| n.as_encoded_bytes().len());
    OutputError::NameTooLong {
        path: shown.to_path_buf(),
        bytes,
    }
}

/// Whether this process may write `path` (the system's access check; root passes it, which
/// is why the callers also look at the mode's write bits).
#[cfg(unix)]
fn may_write(path: &Path) -> bool {
    rustix::fs::access(path, rustix::fs::Access::WRITE_OK).is_ok()
}

#[cfg(not(unix))]
fn may_write(_: &Path) -> bool {
    true
}

#[cfg(unix)]
fn mode_of(meta: &Metadata) -> u32 {
    use std::os::unix::fs::MetadataExt;
    meta.mode() & 0o7777
}

#[cfg(not(unix))]
fn mode_of(meta: &Metadata) -> u32 {
    if meta.permissions().readonly() {
        0o444
    } else {
        0o666
    }
}

#[cfg(unix)]
fn owner_of(meta: &Metadata) -> (u32, u32) {
    use std::os::unix::fs::MetadataExt;
    (meta.uid(), meta.gid())
}

#[cfg(not(unix))]
fn owner_of(_: &Metadata) -> (u32, u32) {
    (0, 0)
}

/// What a file that is neither regular nor a directory is, for the message.
#[cfg(unix)]
fn special_kind(meta: &Metadata) -> &'static str {
    use std::os::unix::fs::FileTypeExt;
    let t = meta.file_type();
    if t.is_char_device() {
        "character device"
    } else if t.is_block_device() {
        "block device"
    } else if t.is_fifo() {
        "named pipe (FIFO)"
    } else if t.is_socket() {
        "socket"
    } else {
        "special file"
    }
}

#[cfg(not(unix))]
fn special_kind(_: &Metadata) -> &'static str {
    "special file"
}
