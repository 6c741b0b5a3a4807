//! One output being written: a hidden temporary file `.NAME.XXXXXX.part` created in the
//! target's directory, renamed onto the target when the run commits.
//!
//! On Unix the directory is opened once, when the output is checked, and the temporary file is
//! created, renamed and removed relative to that handle (openat, renameat, unlinkat), so a
//! directory on the path that is swapped for a symbolic link later (the classic trick against
//! a program run as root) cannot redirect the file: it lands in the directory that was checked
//! or nowhere. tempfile offers no directory-handle API, hence these few calls of rustix.

use super::target::{name_too_long, Target};
use crate::error::OutputError;
use std::ffi::OsString;
use std::fs::File;
use std::io;
use std::path::PathBuf;

/// Longest part of the target's name kept in the temporary's name (so that a name near the
/// file system's limit still leaves room for the `.` + `.XXXXXX.part` around it).
const NAME_IN_TEMP: usize = 200;

/// A temporary file for one output, removed when dropped unless committed.
#[derive(Debug)]
pub struct Staged {
    /// The checked target.
    pub target: Target,
    /// The open temporary file.
    pub file: File,
    dir: Dir,
    temp: OsString,
    done: bool,
}

impl Staged {
    /// Creates the temporary file for `target`, with the mode (and, for root, the owner) of
    /// the file it replaces, else 0666 less the umask.
    pub fn create(target: Target, suffix: &str) -> Result<Staged, OutputError> {
        let dir = Dir::open(&target)?;
        let mode = target.existing.map_or(0o666, |e| e.mode);
        let (file, temp) = dir.create_temp(&target, suffix, mode)?;
        let staged = Staged {
            target,
            file,
            dir,
            temp,
            done: false,
        };
        staged.keep_mode()?;
        Ok(staged)
    }

    /// The temporary file's path (for the cleanup on a signal).
    pub fn temp_path(&self) -> PathBuf {
        self.target.dir.join(&self.temp)
    }

    /// Whether the target is still what was checked (a regular file or nothing): a target
    /// replaced by a link or a special file meanwhile is refused.
    pub fn still_safe(&self) -> Result<(), OutputError> {
        self.dir.check_plain(&self.target)
    }

    /// Renames the temporary file onto the target.
    pub fn commit(mut self) -> Result<(), OutputError> {
        self.done = true;
        self.dir
            .rename(&self.temp, &self.target.name)
            .map_err(|source| OutputError::Io {
                path: self.target.shown.clone(),
                source,
            })
    }

    /// An existing file's mode exactly (the umask applies at creation), and its owner when
    /// this process may give files away (root); elsewhere the new file is the writer's.
    fn keep_mode(&self) -> Result<(), OutputError> {
        #[cfg(unix)]
        if let Some(e) = self.target.existing {
            use std::os::unix::fs::PermissionsExt;
            self.file
                .set_permissions(std::fs::Permissions::from_mode(e.mode))
                .map_err(|source| self.io(source))?;
            let _ = std::os::unix::fs::fchown(&self.file, Some(e.owner.0), Some(e.owner.1));
        }
        Ok(())
    }

    fn io(&self, source: io::Error) -> OutputError {
        OutputError::Io {
            path: self.target.shown.clone(),
            source,
        }
    }
}

impl Drop for Staged {
    fn drop(&mut self) {
        if !self.done {
            self.dir.remove(&self.temp);
        }
    }
}

/// A fresh temporary name: `.NAME.XXXXXX` + `suffix`.
fn temp_name(target: &Target, suffix: &str) -> OsString {
    let name = target.name.to_string_lossy();
    let mut cut = name.len().min(NAME_IN_TEMP);
    while !name.is_char_boundary(cut) {
        cut -= 1;
    }
    let tag: String = (0..6).map(|_| fastrand::alphanumeric()).collect();
    format!(".{}.{tag}{suffix}", &name[..cut]).into()
}

/// The system's reason for a failed creation, said for the target (a name too long as such).
fn create_error(target: &Target, e: io::Error) -> OutputError {
    if e.kind() == io::ErrorKind::InvalidFilename {
        return name_too_long(&target.shown);
    }
    OutputError::Create {
        path: target.shown.clone(),
        dir: target.dir.clone(),
        reason: e.to_string(),
    }
}

#[cfg(unix)]
use unix::Dir;

#[cfg(not(unix))]
use portable::Dir;

#[cfg(unix)]
mod unix {
    use super::{create_error, temp_name, Target};
    use crate::error::OutputError;
    use rustix::fs::{openat, renameat, statat, unlinkat, AtFlags, FileType, Mode, OFlags, CWD};
    use std::ffi::{OsStr, OsString};
    use std::fs::File;
    use std::io;
    use std::os::fd::OwnedFd;

    /// The target's directory, opened once.
    #[derive(Debug)]
    pub struct Dir(OwnedFd);

    impl Dir {
        pub fn open(target: &Target) -> Result<Dir, OutputError> {
            let flags = OFlags::DIRECTORY | OFlags::RDONLY | OFlags::CLOEXEC;
            openat(CWD, &target.dir, flags, Mode::empty())
                .map(Dir)
                .map_err(|e| create_error(target, e.into()))
        }

        pub fn create_temp(
            &self,
            target: &Target,
            suffix: &str,
            mode: u32,
        ) -> Result<(File, OsString), OutputError> {
            let flags =
                OFlags::WRONLY | OFlags::CREATE | OFlags::EXCL | OFlags::NOFOLLOW | OFlags::CLOEXEC;
            loop {
                let name = temp_name(target, suffix);
                match openat(&self.0, &name, flags, Mode::from_raw_mode(mode)) {
                    Ok(fd) => return Ok((File::from(fd), name)),
                    Err(rustix::io::Errno::EXIST) => continue,
                    Err(e) => return Err(create_error(target, e.into())),
                }
            }
        }

        pub fn check_plain(&self, target: &Target) -> Result<(), OutputError> {
            match statat(&self.0, &target.name, AtFlags::SYMLINK_NOFOLLOW) {
                Err(rustix::io::Errno::NOENT) => Ok(()),
                Err(e) => Err(OutputError::Io {
                    path: target.shown.clone(),
                    source: e.into(),
                }),
                Ok(st) if FileType::from_raw_mode(st.st_mode) == FileType::RegularFile => Ok(()),
                Ok(_) => Err(OutputError::Changed {
                    path: target.shown.clone(),
                }),
            }
        }

        pub fn rename(&self, from: &OsStr, to: &OsStr) -> io::Result<()> {
            renameat(&self.0, from, &self.0, to).map_err(Into::into)
        }

        pub fn remove(&self, name: &OsStr) {
            let _ = unlinkat(&self.0, name, AtFlags::empty());
        }
    }
}

#[cfg(not(unix))]
mod portable {
    use super::{create_error, temp_name, Target};
    use crate::error::OutputError;
    use std::ffi::{OsStr, OsString};
    use std::fs::File;
    use std::io;
    use std::path::PathBuf;

    /// The target's directory, by path (no directory handles here).
    #[derive(Debug)]
    pub struct Dir(PathBuf);

    impl Dir {
        pub fn open(target: &Target) -> Result<Dir, OutputError> {
            Ok(Dir(target.dir.clone()))
        }

        pub fn create_temp(
            &self,
            target: &Target,
            suffix: &str,
            _mode: u32,
        ) -> Result<(File, OsString), OutputError> {
            loop {
                let name = temp_name(target, suffix);
                let opened = std::fs::OpenOptions::new()
                    .write(true)
                    .create_new(true)
                    .open(self.0.join(&name));
                match opened {
                    Ok(f) => return Ok((f, name)),
                    Err(e) if e.kind() == io::ErrorKind::AlreadyExists => continue,
                    Err(e) => return Err(create_error(target, e)),
                }
            }
        }

        pub fn check_plain(&self, target: &Target) -> Result<(), OutputError> {
            match std::fs::symlink_metadata(self.0.join(&target.name)) {
                Ok(m) if !m.is_file() => Err(OutputError::Changed {
                    path: target.shown.clone(),
                }),
                _ => Ok(()),
            }
        }

        pub fn rename(&self, from: &OsStr, to: &OsStr) -> io::Result<()> {
            std::fs::rename(self.0.join(from), self.0.join(to))
        }

        pub fn remove(&self, name: &OsStr) {
            let _ = std::fs::remove_file(self.0.join(name));
        }
    }
}
