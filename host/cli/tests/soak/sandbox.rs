//! The directory a case runs in: laid out anew before each case (existing targets of every
//! kind, the case's inputs), and its state before and after (kind, content hash, mode, link
//! target of every entry) to tell what a run changed.

use super::inputs::Inputs;
use std::collections::hash_map::DefaultHasher;
use std::collections::BTreeMap;
use std::fs;
use std::hash::{Hash, Hasher};
use std::os::unix::fs::{FileTypeExt, PermissionsExt};
use std::path::{Path, PathBuf};

/// What one entry of the sandbox is.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Entry {
    /// A regular file: its content's hash, length and permission bits.
    File { hash: u64, len: u64, mode: u32 },
    /// A directory and its permission bits.
    Dir { mode: u32 },
    /// A symlink and where it points.
    Link { to: PathBuf },
    /// A FIFO, socket or device.
    Special,
}

/// Every entry under the sandbox, by path relative to it.
pub type Snapshot = BTreeMap<PathBuf, Entry>;

/// A sandbox directory.
pub struct Sandbox {
    /// Its path.
    pub root: PathBuf,
    with_fifo: bool,
    /// The fixed layout is in place and the last case's inputs are these names.
    clean: Option<Vec<String>>,
}

impl Sandbox {
    /// A sandbox at `root` (created); `with_fifo` adds a FIFO target (only for spawned runs,
    /// where opening it cannot hang the soak).
    pub fn new(root: PathBuf, with_fifo: bool) -> Self {
        fs::create_dir_all(&root).expect("sandbox directory");
        Sandbox {
            root,
            with_fifo,
            clean: None,
        }
    }

    /// The last case left the sandbox as it found it (`before` == `after`): the next reset
    /// only replaces the inputs.
    pub fn untouched(&mut self, inputs: &Inputs) {
        self.clean = Some(inputs.files.iter().map(|f| f.0.clone()).collect());
    }

    /// Lays out the fixed targets and `inputs` (anew, unless the last case left it
    /// untouched).
    pub fn reset(&mut self, inputs: &Inputs) {
        if let Some(previous) = self.clean.take() {
            for name in previous {
                let _ = fs::remove_file(self.root.join(name));
            }
            for (name, content) in &inputs.files {
                fs::write(self.root.join(name), content).unwrap();
            }
            return;
        }
        for e in fs::read_dir(&self.root).expect("sandbox readable") {
            let p = e.expect("entry").path();
            let is_dir = fs::symlink_metadata(&p).is_ok_and(|m| m.is_dir());
            if is_dir {
                make_writable(&p);
                fs::remove_dir_all(&p).expect("sandbox entry removed");
            } else {
                fs::remove_file(&p).expect("sandbox entry removed");
            }
        }
        let r = &self.root;
        fs::write(r.join("exist.csv"), "existing,file\n1,2\n").unwrap();
        fs::write(r.join("exist.json"), "{\"existing\": true}\n").unwrap();
        fs::write(r.join("linked.csv"), "linked,file\n").unwrap();
        fs::write(r.join("ro.csv"), "read,only\n").unwrap();
        fs::set_permissions(r.join("ro.csv"), fs::Permissions::from_mode(0o444)).unwrap();
        fs::create_dir(r.join("dir")).unwrap();
        fs::write(r.join("dir/inner.csv"), "inner\n").unwrap();
        std::os::unix::fs::symlink("linked.csv", r.join("link.csv")).unwrap();
        std::os::unix::fs::symlink("dir", r.join("linkdir")).unwrap();
        std::os::unix::fs::symlink("missing/x.csv", r.join("dangling.csv")).unwrap();
        if self.with_fifo {
            let fifo = r.join("fifo.csv");
            let status = std::process::Command::new("mkfifo").arg(&fifo).status();
            assert!(status.is_ok_and(|s| s.success()), "mkfifo");
        }
        for (name, content) in &inputs.files {
            fs::write(r.join(name), content).unwrap();
        }
    }

    /// The state of every entry.
    pub fn snapshot(&self) -> Snapshot {
        let mut out = BTreeMap::new();
        walk(&self.root, Path::new(""), &mut out);
        out
    }
}

fn make_writable(dir: &Path) {
    let _ = fs::set_permissions(dir, fs::Permissions::from_mode(0o755));
}

fn walk(base: &Path, rel: &Path, out: &mut Snapshot) {
    let Ok(entries) = fs::read_dir(base.join(rel)) else {
        return;
    };
    for e in entries.flatten() {
        let rel = rel.join(e.file_name());
        let path = base.join(&rel);
        let Ok(meta) = fs::symlink_metadata(&path) else {
            continue;
        };
        let mode = meta.permissions().mode() & 0o7777;
        let ft = meta.file_type();
        let entry = if ft.is_symlink() {
            Entry::Link {
                to: fs::read_link(&path).unwrap_or_default(),
            }
        } else if ft.is_dir() {
            walk(base, &rel, out);
            Entry::Dir { mode }
        } else if ft.is_fifo() || ft.is_socket() || ft.is_block_device() || ft.is_char_device() {
            Entry::Special
        } else {
            let bytes = fs::read(&path).unwrap_or_default();
            let mut h = DefaultHasher::new();
            bytes.hash(&mut h);
            Entry::File {
                hash: h.finish(),
                len: bytes.len() as u64,
                mode,
            }
        };
        out.insert(rel, entry);
    }
}
