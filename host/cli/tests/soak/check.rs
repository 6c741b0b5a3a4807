//! The soak's assertions on one run: no panic, an exit status in {0, 1, 2}, no temporary file
//! left, nothing changed or created by a failed run, no existing target clobbered (a symlink
//! replaced, permissions lost, an input overwritten), and every number that left deg finite.

use super::gen::Case;
use super::sandbox::{Entry, Snapshot};
use std::path::Path;

/// What a run did.
#[derive(Debug, Default)]
pub struct Run {
    /// The exit status; `None` when the process was killed.
    pub code: Option<i32>,
    /// A panic's message (in process) or a panic seen on stderr.
    pub panic: Option<String>,
    /// Standard output.
    pub stdout: Vec<u8>,
    /// Standard error.
    pub stderr: Vec<u8>,
    /// Killed after the timeout.
    pub timed_out: bool,
    /// Sent SIGINT or SIGTERM on purpose (any status then goes).
    pub signalled: bool,
    /// How long it took.
    pub time: std::time::Duration,
}

/// One broken rule: the room whose class it is, a short kind (the key findings are grouped
/// by) and the detail.
#[derive(Debug, Clone)]
pub struct Problem {
    /// outputs, numbers, limits, plots or other.
    pub room: &'static str,
    /// The rule broken, in a few words.
    pub kind: String,
    /// What was seen.
    pub detail: String,
}

/// The kind of a child killed at the timeout.
pub const TIMED_OUT: &str = "ran past the timeout (work not refused)";

fn problem(room: &'static str, kind: impl Into<String>, detail: impl Into<String>) -> Problem {
    Problem {
        room,
        kind: kind.into(),
        detail: detail.into(),
    }
}

/// Every rule `run` broke, given the sandbox before and after it.
pub fn judge(
    root: &Path,
    case: &Case,
    before: &Snapshot,
    after: &Snapshot,
    run: &Run,
) -> Vec<Problem> {
    let mut out = Vec::new();
    if let Some(p) = &run.panic {
        out.push(problem("other", "panic", p.clone()));
    }
    // A note, not a failure: the documented limit on work (docs/errors.md) is far above
    // what a child may take here; with --force the user asked for the work anyway.
    if run.timed_out && !case.args.iter().any(|a| a == "--force") {
        out.push(problem("limits", TIMED_OUT, ""));
    }
    let stderr = String::from_utf8_lossy(&run.stderr);
    match run.code {
        Some(0..=2) => {}
        Some(c) if !run.signalled => out.push(problem("other", format!("exit status {c}"), "")),
        None if !run.signalled && !run.timed_out && run.panic.is_none() => {
            out.push(problem("other", "killed by a signal", stderr.to_string()))
        }
        _ => {}
    }
    messages(&stderr, run, &mut out);
    files(root, case, before, after, run, &mut out);
    if run.code == Some(0) {
        if let Some(bad) = non_finite(&String::from_utf8_lossy(&run.stdout)) {
            out.push(problem("numbers", "a non-finite number on stdout", bad));
        }
    }
    out
}

/// The rules on what a run prints to stderr: no panic, no debug dump of an error, no file
/// reported written twice.
fn messages(stderr: &str, run: &Run, out: &mut Vec<Problem>) {
    if stderr.contains("panicked at") && run.panic.is_none() {
        out.push(problem(
            "other",
            "panic",
            first_line_with(stderr, "panicked"),
        ));
    }
    for pat in ["Os { code", "Custom {", "kind: ", "Error {", "DrawingError"] {
        if stderr.contains(pat) {
            out.push(problem(
                "outputs",
                "a debug dump in a message",
                first_line_with(stderr, pat),
            ));
        }
    }
    let mut wrote: Vec<&str> = stderr
        .lines()
        .filter(|l| l.starts_with("deg: wrote "))
        .collect();
    wrote.sort_unstable();
    if let Some(twice) = wrote.windows(2).find(|w| w[0] == w[1]) {
        out.push(problem(
            "plots",
            "one file written twice by a run",
            twice[0],
        ));
    }
}

fn first_line_with(text: &str, pat: &str) -> String {
    let line = text.lines().find(|l| l.contains(pat)).unwrap_or("");
    line.chars().take(300).collect()
}

/// The rules on files: temporaries, failed runs, clobbered entries, finite outputs.
fn files(
    root: &Path,
    case: &Case,
    before: &Snapshot,
    after: &Snapshot,
    run: &Run,
    out: &mut Vec<Problem>,
) {
    // A child killed at the timeout (SIGKILL) cannot clean up: its temporaries are no finding.
    for path in after.keys().filter(|_| !run.timed_out) {
        let name = path
            .file_name()
            .map(|n| n.to_string_lossy())
            .unwrap_or_default();
        if name.starts_with('.') && name.contains(".part") || name.contains(".tmp") {
            out.push(problem(
                "outputs",
                "a temporary file left",
                path.display().to_string(),
            ));
        }
    }
    // Two failures are verdicts on complete outputs, which they keep (docs/errors.md §8):
    // deg compare's exceeded --max-rel-err and a sweep's failed points.
    let stderr = String::from_utf8_lossy(&run.stderr);
    let verdict = stderr.contains("exceeds --max-rel-err") || stderr.contains(" points failed");
    let ok = run.code == Some(0) || run.code == Some(1) && verdict;
    for (path, was) in before {
        match after.get(path) {
            Some(now) if now == was => {}
            now if !ok && !run.signalled => out.push(problem(
                "outputs",
                "a failed run changed an existing entry",
                format!("{}: {was:?} -> {now:?}", path.display()),
            )),
            now => clobbered(case, path, was, now, out),
        }
    }
    for (path, now) in after {
        if before.contains_key(path) && before.get(path) == Some(now) {
            continue;
        }
        // A directory --plot DIR/ created stays, empty, after a failed run (documented).
        let dir = matches!(now, Entry::Dir { .. });
        if !before.contains_key(path) && !ok && !run.signalled && !is_temporary(path) && !dir {
            out.push(problem(
                "outputs",
                "a failed run left a new file",
                path.display().to_string(),
            ));
        }
        if ok && matches!(now, Entry::File { .. }) {
            output_numbers(&root.join(path), path, out);
        }
    }
}

fn is_temporary(path: &Path) -> bool {
    path.file_name()
        .is_some_and(|n| n.to_string_lossy().starts_with('.'))
}

/// A successful run changed `path`: allowed for a named target written as a plain file,
/// not for an input, a symlink replaced by a file, or permissions lost.
fn clobbered(case: &Case, path: &Path, was: &Entry, now: Option<&Entry>, out: &mut Vec<Problem>) {
    let p = path.to_string_lossy();
    let named = case.targets.iter().any(|t| {
        let t = t.trim_end_matches('/');
        !t.is_empty() && (p.starts_with(t) || t == "link.csv" && p == "linked.csv")
            || t.starts_with("linkdir/") && p.starts_with("dir/")
    });
    let detail = format!("{p}: {was:?} -> {now:?}");
    match (was, now) {
        (Entry::Link { .. }, Some(Entry::File { .. })) => {
            out.push(problem("outputs", "a symlink replaced by a file", detail))
        }
        (Entry::Special, _) => out.push(problem("outputs", "a special file replaced", detail)),
        (Entry::File { mode: a, .. }, Some(Entry::File { mode: b, .. })) if a != b => out.push(
            problem("outputs", "an existing file's permissions changed", detail),
        ),
        _ if !named => out.push(problem(
            "outputs",
            "an entry not named as output changed",
            detail,
        )),
        _ => {}
    }
}

/// Checks the numbers of an output file a successful run wrote.
fn output_numbers(full: &Path, path: &Path, out: &mut Vec<Problem>) {
    let ext = path.extension().map(|e| e.to_string_lossy().to_lowercase());
    if matches!(ext.as_deref(), Some("png")) {
        return;
    }
    let Ok(bytes) = std::fs::read(full) else {
        return;
    };
    let text = String::from_utf8_lossy(&bytes);
    let bad = if ext.as_deref() == Some("svg") {
        text.contains("NaN").then(|| "NaN in an SVG".to_string())
    } else {
        non_finite(&text)
    };
    if let Some(bad) = bad {
        out.push(problem(
            "numbers",
            "a non-finite number in an output file",
            format!("{}: {bad}", path.display()),
        ));
    }
}

/// The first non-finite number of a report (JSON: a null; text and CSV: NaN or inf words).
pub fn non_finite(text: &str) -> Option<String> {
    let trimmed = text.trim_start();
    if trimmed.starts_with('{') || trimmed.starts_with('[') {
        if let Ok(v) = serde_json::from_str::<serde_json::Value>(trimmed) {
            return json_null(&v, "");
        }
    }
    let words = text.split(|c: char| {
        c.is_whitespace() || matches!(c, ',' | ';' | '|' | '(' | ')' | '=' | '[' | ']' | '"')
    });
    for w in words {
        let w = w.trim_end_matches(['%', '.', ':']).to_lowercase();
        if matches!(
            w.as_str(),
            "nan"
                | "-nan"
                | "+nan"
                | "inf"
                | "-inf"
                | "+inf"
                | "infinity"
                | "-infinity"
                | "+infinity"
        ) {
            return Some(format!("{w:?} in {:?}", context(text, &w)));
        }
    }
    None
}

fn context(text: &str, word: &str) -> String {
    let lower = text.to_lowercase();
    let i = lower.find(word).unwrap_or(0);
    let start = lower[..i].rfind('\n').map_or(0, |k| k + 1);
    lower[start..]
        .lines()
        .next()
        .unwrap_or("")
        .chars()
        .take(160)
        .collect()
}

/// Keys whose value is text or absent (null) rather than a number: besides texts, a per-cycle
/// η where it is not defined (docs/model.md §6.6), a published value the paper does not give and
/// the relative difference to it.
const TEXT_KEYS: &[&str] = &[
    "error", "note", "command", "source", "reading", "eta", "paper", "rel_diff",
];

fn json_null(v: &serde_json::Value, at: &str) -> Option<String> {
    match v {
        serde_json::Value::Null if TEXT_KEYS.iter().any(|k| at.ends_with(&format!(".{k}"))) => None,
        serde_json::Value::Null => Some(format!("null at {at}")),
        serde_json::Value::Array(items) => items
            .iter()
            .enumerate()
            .find_map(|(i, x)| json_null(x, &format!("{at}[{i}]"))),
        serde_json::Value::Object(map) => map
            .iter()
            .find_map(|(k, x)| json_null(x, &format!("{at}.{k}"))),
        _ => None,
    }
}
