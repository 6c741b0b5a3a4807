//! Where a CSV record is in its file, and how a field or a reading error is quoted in a
//! message: shared by the trace reader and the calibration data reader.

/// The physical (1-based) line of each record of a CSV text. The csv crate's own line numbers
/// are those of where reading the record began, which lags behind after blank lines, comment
/// lines and CRLF line ends; its byte offsets are right up to the skipped bytes, which this
/// skips again (line ends, blank lines, `#` comment lines if the reader takes comments, and a
/// leading byte-order mark).
pub struct Lines<'a> {
    bytes: &'a [u8],
    comments: bool,
    /// A byte offset at a line start and its line.
    at: usize,
    line: usize,
}

impl<'a> Lines<'a> {
    /// Lines of `bytes`; `comments`: the reader skips lines starting with `#`.
    pub fn new(bytes: &'a [u8], comments: bool) -> Self {
        Lines {
            bytes,
            comments,
            at: 0,
            line: 1,
        }
    }

    /// The line of the record (or error) whose reading began at `position`.
    pub fn of(&mut self, position: Option<&csv::Position>) -> usize {
        let Some(p) = position else { return self.line };
        let b = self.bytes;
        let mut i = usize::try_from(p.byte()).unwrap_or(usize::MAX).min(b.len());
        if i < 3 && b.starts_with(b"\xef\xbb\xbf") {
            i = 3;
        }
        loop {
            let line_start =
                i == 0 || i == 3 && b.starts_with(b"\xef\xbb\xbf") || b[i - 1] == b'\n';
            match b.get(i) {
                Some(b'\r' | b'\n') => i += 1,
                Some(b'#') if self.comments && line_start => {
                    i = b[i..]
                        .iter()
                        .position(|&c| c == b'\n')
                        .map_or(b.len(), |n| i + n + 1);
                }
                _ => break,
            }
        }
        if i < self.at {
            (self.at, self.line) = (0, 1);
        }
        self.line += b[self.at..i].iter().filter(|&&c| c == b'\n').count();
        self.at = i;
        self.line
    }
}

/// A field as it is quoted in an error: control characters escaped, at most 40 characters.
pub(crate) fn shown(text: &str) -> String {
    let escaped: String = text.escape_debug().collect();
    match escaped.char_indices().nth(40) {
        Some((i, _)) => format!("{}…", &escaped[..i]),
        None => escaped,
    }
}

/// Fields as a message lists them: each [`shown`], at most 8, then how many more.
pub(crate) fn listed<'a>(fields: impl IntoIterator<Item = &'a str>, separator: &str) -> String {
    let all: Vec<&str> = fields.into_iter().collect();
    let mut parts: Vec<String> = all.iter().take(8).map(|f| shown(f)).collect();
    if all.len() > 8 {
        parts.push(format!("… ({} more)", all.len() - 8));
    }
    parts.join(separator)
}

/// What a CSV reading error means, naming the column of `header` when known.
pub fn read_error(e: &csv::Error, header: &csv::StringRecord) -> String {
    match e.kind() {
        csv::ErrorKind::Utf8 { err, .. } => {
            let field = err.field();
            match header.get(field) {
                Some(name) => format!(
                    "column `{}`: invalid UTF-8 (expected a text file in UTF-8)",
                    shown(name)
                ),
                None => format!(
                    "field {}: invalid UTF-8 (expected a text file in UTF-8)",
                    field + 1
                ),
            }
        }
        csv::ErrorKind::Io(io) => format!("cannot read: {io}"),
        _ => format!("unreadable row: {e}"),
    }
}
