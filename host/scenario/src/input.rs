//! Reading an input file, or standard input for the path `-`, within the limits of
//! [`crate::preflight`]: a CSV file line by line, refused at its first line longer than
//! [`MAX_LINE_BYTES`] (a file with no newline is not read whole); a scenario file refused past
//! [`MAX_SCENARIO_BYTES`].

use crate::preflight::{MAX_LINE_BYTES, MAX_SCENARIO_BYTES};
use deg_sim::error::HostError;
use std::io::{BufRead, BufReader, Read};
use std::path::Path;

/// Whether `path` names standard input.
pub fn is_stdin(path: &Path) -> bool {
    path.as_os_str() == "-"
}

fn open(path: &Path, what: &str) -> Result<Box<dyn Read>, HostError> {
    if is_stdin(path) {
        return Ok(Box::new(std::io::stdin().lock()));
    }
    let file = std::fs::File::open(path).map_err(|e| cannot(path, what, &e))?;
    if file.metadata().is_ok_and(|m| m.is_dir()) {
        return Err(HostError::input(
            path,
            None,
            format!("cannot read the {what}: Is a directory"),
        ));
    }
    Ok(Box::new(file))
}

fn cannot(path: &Path, what: &str, e: &std::io::Error) -> HostError {
    HostError::input(path, None, format!("cannot read the {what}: {e}"))
}

/// The bytes of a line-oriented file (`what`: "trace", for messages), each line at most
/// [`MAX_LINE_BYTES`] long.
pub fn read_lines(path: &Path, what: &str) -> Result<Vec<u8>, HostError> {
    read_lines_from(path, open(path, what)?, what)
}

/// The bytes of `reader`, each line at most [`MAX_LINE_BYTES`] long (`path` and `what` name
/// the source in errors): a line past the limit is refused at its line, having read at most
/// that much of it.
pub fn read_lines_from(path: &Path, reader: impl Read, what: &str) -> Result<Vec<u8>, HostError> {
    let mut reader = BufReader::new(reader);
    let mut bytes = Vec::new();
    let mut line = 1usize;
    loop {
        let start = bytes.len();
        let n = (&mut reader)
            .take(MAX_LINE_BYTES as u64 + 1)
            .read_until(b'\n', &mut bytes)
            .map_err(|e| cannot(path, what, &e))?;
        if n == 0 {
            return Ok(bytes);
        }
        let ended = bytes.last() == Some(&b'\n');
        let len = bytes.len() - start - usize::from(ended);
        if len > MAX_LINE_BYTES {
            return Err(HostError::input(
                path,
                Some(line),
                format!(
                    "the line is longer than {} KiB (expected a CSV {what} with short lines; is \
                     it the right file?)",
                    MAX_LINE_BYTES / 1024
                ),
            ));
        }
        line += 1;
    }
}

/// The bytes of a scenario file, at most [`MAX_SCENARIO_BYTES`].
pub fn read_scenario(path: &Path) -> Result<Vec<u8>, HostError> {
    let what = "scenario file";
    let mut bytes = Vec::new();
    open(path, what)?
        .take(MAX_SCENARIO_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| cannot(path, what, &e))?;
    if bytes.len() as u64 > MAX_SCENARIO_BYTES {
        return Err(HostError::input(
            path,
            None,
            format!(
                "the scenario file is larger than {} MiB (a scenario is a few settings)",
                MAX_SCENARIO_BYTES / (1024 * 1024)
            ),
        ));
    }
    Ok(bytes)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn temp(name: &str, bytes: &[u8]) -> std::path::PathBuf {
        let p = std::env::temp_dir().join(format!("deg-input-{}-{name}", std::process::id()));
        std::fs::write(&p, bytes).unwrap();
        p
    }

    #[test]
    fn a_line_past_the_limit_is_refused_at_its_line() {
        let mut text = b"time_s,stretch\n0,2\n".to_vec();
        text.extend(std::iter::repeat_n(b'7', MAX_LINE_BYTES + 1));
        let p = temp("long", &text);
        let e = read_lines(&p, "trace").unwrap_err().to_string();
        assert!(e.contains(":3: the line is longer than 64 KiB"), "{e}");
        assert!(
            e.len() < 300,
            "the message does not echo the line: {}",
            e.len()
        );
        let ok = temp("ok", b"a\nb");
        assert_eq!(read_lines(&ok, "trace").unwrap(), b"a\nb");
        std::fs::remove_file(p).unwrap();
        std::fs::remove_file(ok).unwrap();
    }

    #[test]
    fn a_scenario_past_the_limit_is_refused() {
        let p = temp("big.toml", &vec![b'#'; MAX_SCENARIO_BYTES as usize + 1]);
        let e = read_scenario(&p).unwrap_err().to_string();
        assert!(e.contains("larger than 1 MiB"), "{e}");
        std::fs::remove_file(p).unwrap();
    }
}
