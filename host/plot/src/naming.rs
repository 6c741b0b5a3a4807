//! Where `--plot` puts the figures of a run: into a directory, or beside a file-name prefix;
//! never several figures onto one name.

use deg_sim::error::{HostError, OutputError};
use deg_sim::output;
use std::path::{Path, PathBuf};

/// Where the files go: `DIR/NAME.svg` and `DIR/NAME.png` for a directory (an existing one,
/// or a path ending in `/`, which is created), `PREFIX-NAME.svg` and `.png` for a prefix.
/// A prefix with an extension (`--plot fig.png`) is refused: it reads as one file's name,
/// and several figures are written.
pub fn target_paths(arg: &Path, name: &str) -> Result<(PathBuf, PathBuf), HostError> {
    let base = if is_directory(arg) {
        std::fs::create_dir_all(arg).map_err(|source| OutputError::PlotDirectory {
            path: arg.to_path_buf(),
            source,
        })?;
        arg.join(name)
    } else {
        let prefix = checked_prefix(arg)?;
        arg.with_file_name(format!("{prefix}-{name}"))
    };
    let with = |ext: &str| {
        let mut path = base.clone().into_os_string();
        path.push(ext);
        PathBuf::from(path)
    };
    Ok((with(".svg"), with(".png")))
}

/// Whether `--plot` names a directory: an existing one, or one to create (ends in `/`).
fn is_directory(arg: &Path) -> bool {
    arg.is_dir() || arg.to_string_lossy().ends_with('/')
}

/// The file-name prefix of `--plot PREFIX`, refused with an extension or as `-`.
fn checked_prefix(arg: &Path) -> Result<String, HostError> {
    let prefix = arg
        .file_name()
        .map_or_else(String::new, |f| f.to_string_lossy().into_owned());
    if deg_sim::output::is_stdout(arg) || arg.extension().is_some() || prefix.is_empty() {
        return Err(HostError::Usage(format!(
            "--plot {}: give a directory (e.g. plots/) or a file-name prefix without an \
             extension (e.g. plots/run): several figures are written, each as .svg and .png",
            arg.display()
        )));
    }
    Ok(prefix)
}

/// Checks, before a long run, that the figures can be written under `arg` (as
/// [`target_paths`] places them); creates nothing that stays.
pub fn check_target(arg: &Path) -> Result<(), HostError> {
    if is_directory(arg) {
        // The directory is created when drawing: its nearest existing ancestor must take it.
        let mut dir = arg;
        while !dir.exists() {
            match dir.parent() {
                Some(p) if !p.as_os_str().is_empty() => dir = p,
                _ => {
                    dir = Path::new(".");
                    break;
                }
            }
        }
        if !dir.is_dir() {
            return Err(OutputError::PlotDirectoryTaken {
                path: arg.to_path_buf(),
                dir: dir.to_path_buf(),
            }
            .into());
        }
        output::check_writable(&dir.join("timeseries.svg"))
    } else {
        checked_prefix(arg)?;
        let (svg, png) = target_paths(arg, "timeseries")?;
        output::check_writable(&svg)?;
        output::check_writable(&png)
    }
}
