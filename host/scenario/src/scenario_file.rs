//! Scenario files: TOML, every key optional, unknown keys rejected. A syntax or type error, an
//! unknown key, bytes that are not UTF-8 and a value outside its range are all reported at
//! `file:line:column` with what was expected. A UTF-8 byte-order mark and CRLF line endings are
//! accepted. The format is documented in `docs/cli.md` ("Scenario files").
//!
//! ```toml
//! description = "Table 3, VC, f = 1 Hz"
//! model = "vc"                 # hyp | vc | ve
//! loading = "equibiaxial"      # equibiaxial | uniaxial
//! [drive]
//! lambda_o = 3.0
//! amplitude = 0.5
//! frequency_hz = 1.0
//! battery_v = 1000.0
//! [circuit]
//! rext_ohm = 1e8
//! diode = "no-reverse"         # shockley | no-reverse
//! [run]
//! steps_per_cycle = 1000
//! window_start_s = 200.0
//! ```

use crate::registry::{self, keyword, Setting};
use crate::settings::{Origin, Published, Settings, Sourced, Value};
use deg_sim::core::{Kind, Param, Shape};
use deg_sim::error::{BuiltInError, HostError};
use serde::Deserialize;
use std::ops::Range;
use std::path::Path;
use toml::de::{DeTable, DeValue, ValueDeserializer};
use toml::Spanned;

/// The keys that are not settings: the case's description and its published numbers.
#[derive(Deserialize)]
struct Header {
    description: Option<Spanned<String>>,
    published: Option<Spanned<Published>>,
}

const HEADER_KEYS: [&str; 2] = ["description", "published"];

/// Where the text came from: a file on disk, or a built-in preset.
#[derive(Clone, Copy, Debug)]
pub enum SourceKind<'a> {
    /// A scenario file.
    File(&'a Path),
    /// A built-in preset of this name (errors in it are bugs).
    Preset(&'a str),
}

struct Ctx<'a> {
    kind: SourceKind<'a>,
    text: &'a str,
}

impl Ctx<'_> {
    fn origin(&self, span: Range<usize>) -> Origin {
        match self.kind {
            SourceKind::File(path) => {
                let (line, column) = line_column(self.text, span.start);
                Origin::File {
                    path: path.to_path_buf(),
                    line,
                    column,
                }
            }
            SourceKind::Preset(name) => Origin::Preset(name.to_string()),
        }
    }

    fn sourced<T>(&self, v: Option<Spanned<T>>) -> Option<Sourced<T>> {
        v.map(|s| {
            let origin = self.origin(s.span());
            Sourced::new(s.into_inner(), origin)
        })
    }

    /// A format error (type, unknown key) at `span`, as [`syntax_error`] reports one.
    fn format_error(&self, span: Range<usize>, message: &str) -> HostError {
        located_error(self.text, self.kind, Some(span), message)
    }

    /// The value of row `p` at `v`, of the row's kind.
    fn value(&self, p: &Param<Setting>, v: &Spanned<DeValue<'_>>) -> Result<Value, HostError> {
        fn read<'de, T: Deserialize<'de>>(
            cx: &Ctx<'_>,
            v: &Spanned<DeValue<'de>>,
        ) -> Result<T, HostError> {
            T::deserialize(ValueDeserializer::from(v.clone()))
                .map_err(|e| cx.format_error(v.span(), e.message()))
        }
        Ok(match p.kind {
            Kind::Real {
                shape: Shape::Scalar,
                ..
            } => Value::Real(read(self, v)?),
            Kind::Real { .. } => Value::List(read(self, v)?),
            Kind::Count { .. } => Value::Count(read(self, v)?),
            Kind::Choice { names, .. } => {
                let text: String = read(self, v)?;
                let name = names.iter().copied().find(|n| *n == text);
                match name {
                    Some(n) => Value::Choice(n),
                    None => {
                        let m = format!("{}: {}", p.key, choice_message(names, &text));
                        return Err(self.origin(v.span()).error(m));
                    }
                }
            }
        })
    }

    /// The settings of `table`, whose keys are under `prefix` (`""` for the document).
    fn walk(&self, s: &mut Settings, table: &DeTable<'_>, prefix: &str) -> Result<(), HostError> {
        let mut entries: Vec<_> = table.iter().collect();
        entries.sort_by_key(|(k, _)| k.span().start);
        for (k, v) in entries {
            let name: &str = k.get_ref();
            if prefix.is_empty() && HEADER_KEYS.contains(&name) {
                continue;
            }
            let path = if prefix.is_empty() {
                name.to_string()
            } else {
                format!("{prefix}.{name}")
            };
            if let Some(p) = registry::by_key(&path) {
                let value = self.value(&p, v)?;
                s.set(p.field, value, self.origin(v.span()));
            } else if children(&path).is_empty() {
                return Err(self.format_error(k.span(), &unknown_field(name, prefix)));
            } else if let DeValue::Table(inner) = v.get_ref() {
                self.walk(s, inner, &path)?;
            } else {
                let m = format!(
                    "invalid type: {}, expected a table [{path}]",
                    describe(v.get_ref())
                );
                return Err(self.format_error(v.span(), &m));
            }
        }
        Ok(())
    }
}

/// The parser's words for a choice's name that is none of its names.
fn choice_message(names: &[&str], text: &str) -> String {
    let mut list = String::new();
    let _ = deg_sim::core::write_name_list(&mut list, names);
    format!("`{text}` is not one of {list}")
}

/// The names a table under `prefix` accepts, in the registry's order with plain keys before
/// tables (the document also takes `description` first and `published` last).
fn children(prefix: &str) -> Vec<&'static str> {
    let mut leaves = Vec::new();
    let mut tables = Vec::new();
    for p in registry::all() {
        let rest = if prefix.is_empty() {
            Some(p.key)
        } else {
            p.key.strip_prefix(prefix).and_then(|r| r.strip_prefix('.'))
        };
        let Some(rest) = rest else { continue };
        let (head, list) = match rest.split_once('.') {
            Some((head, _)) => (head, &mut tables),
            None => (rest, &mut leaves),
        };
        if !list.contains(&head) {
            list.push(head);
        }
    }
    if prefix.is_empty() {
        leaves.insert(0, HEADER_KEYS[0]);
        tables.push(HEADER_KEYS[1]);
    }
    leaves.extend(tables);
    leaves
}

/// "unknown field `x`, expected one of `a`, `b` (did you mean `a`?)", in serde's words.
fn unknown_field(name: &str, prefix: &str) -> String {
    let names = children(prefix);
    let quoted: Vec<String> = names.iter().map(|n| format!("`{n}`")).collect();
    let expected = match quoted.len() {
        1 => format!("expected {}", quoted[0]),
        2 => format!("expected {} or {}", quoted[0], quoted[1]),
        _ => format!("expected one of {}", quoted.join(", ")),
    };
    format!(
        "unknown field `{name}`, {expected}{}",
        did_you_mean(name, &names)
    )
}

/// " (did you mean `x`?)" for the name of `names` closest to `name` (Jaro–Winkler ≥ 0.8), else
/// nothing: the one suggestion rule of scenario keys and preset names.
pub fn did_you_mean(name: &str, names: &[&str]) -> String {
    let close = names
        .iter()
        .map(|n| (strsim::jaro_winkler(name, n), *n))
        .filter(|(score, _)| *score >= 0.8)
        .max_by(|a, b| a.0.total_cmp(&b.0));
    close.map_or(String::new(), |(_, n)| format!(" (did you mean `{n}`?)"))
}

/// A value as serde's messages name it (`integer `5``).
fn describe(v: &DeValue<'_>) -> String {
    match v {
        DeValue::String(s) => format!("string {s:?}"),
        DeValue::Integer(i) => format!("integer `{i}`"),
        DeValue::Float(x) => format!("floating point `{x}`"),
        DeValue::Boolean(b) => format!("boolean `{b}`"),
        DeValue::Datetime(_) => "datetime".into(),
        DeValue::Array(_) => "sequence".into(),
        DeValue::Table(_) => "map".into(),
    }
}

/// The 1-based line and column (in characters) of byte `offset` in `text`.
pub fn line_column(text: &str, offset: usize) -> (usize, usize) {
    let mut offset = offset.min(text.len());
    while !text.is_char_boundary(offset) {
        offset -= 1; // inside a character: count it as the one it belongs to
    }
    let before = &text[..offset];
    let line = before.matches('\n').count() + 1;
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    let column = before[line_start..].chars().count() + 1;
    (line, column)
}

/// Reads (`-`: standard input, at most [`crate::preflight::MAX_SCENARIO_BYTES`]) and parses
/// a scenario file.
pub fn load(path: &Path) -> Result<Settings, HostError> {
    let bytes = crate::input::read_scenario(path)?;
    parse_bytes(&bytes, path)
}

/// Parses the bytes of scenario file `path` (used in messages only): text that is not UTF-8 is
/// reported at the line and column of its first invalid byte.
pub fn parse_bytes(bytes: &[u8], path: &Path) -> Result<Settings, HostError> {
    let text = std::str::from_utf8(bytes).map_err(|e| {
        let valid = &bytes[..e.valid_up_to()];
        // The valid prefix is UTF-8 by definition.
        let before = std::str::from_utf8(valid).unwrap_or_default();
        let (line, column) = line_column(before, before.len());
        HostError::Input {
            path: path.to_path_buf(),
            line: Some(line),
            column: Some(column),
            message: "invalid UTF-8 (expected a TOML text file in UTF-8)".into(),
        }
    })?;
    parse(text, SourceKind::File(path))
}

/// Parses scenario TOML into one layer of settings: every key is a registry row's
/// ([`registry::all`]), read as the row's kind, except `description` and `published`.
pub fn parse(text: &str, kind: SourceKind<'_>) -> Result<Settings, HostError> {
    // A byte-order mark is not part of the text (and would shift the columns of line 1).
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let doc = DeTable::parse(text).map_err(|e| syntax_error(text, kind, &e))?;
    let cx = Ctx { kind, text };
    let mut s = Settings::default();
    cx.walk(&mut s, doc.get_ref(), "")?;
    let header: Header = toml::from_str(text).map_err(|e| syntax_error(text, kind, &e))?;
    s.description = cx.sourced(header.description);
    s.published = cx.sourced(header.published);
    Ok(s)
}

/// Every scenario key of the registry with its keyword, for tests and docs.
pub fn keys() -> impl Iterator<Item = (&'static str, String)> {
    registry::all().map(|p| (p.key, keyword(&p)))
}

/// serde's names of the expected types, in the words of the scenario format.
fn plain_words(message: &str) -> String {
    let mut m = message
        .replace("expected f64", "expected a number")
        .replace(
            "expected u32",
            "expected a whole number from 0 to 4294967295",
        )
        .replace(
            "expected a sequence",
            "expected a list of numbers, e.g. [1.0, 2.0]",
        );
    if let Some(i) = m.find("expected struct ") {
        let name = m[i + "expected struct ".len()..]
            .split(|c: char| !c.is_alphanumeric())
            .next()
            .unwrap_or("")
            .to_lowercase();
        let end = i + "expected struct ".len() + name.len();
        m.replace_range(i..end, &format!("expected a table [{name}]"));
    }
    m
}

fn syntax_error(text: &str, kind: SourceKind<'_>, e: &toml::de::Error) -> HostError {
    located_error(text, kind, e.span(), e.message())
}

fn located_error(
    text: &str,
    kind: SourceKind<'_>,
    span: Option<Range<usize>>,
    message: &str,
) -> HostError {
    let message = format!(
        "{} (scenario format: docs/cli.md, \"Scenario files\")",
        plain_words(message.trim_end())
    );
    match kind {
        SourceKind::File(path) => {
            let (line, column) = match span {
                Some(span) => {
                    let (l, c) = line_column(text, span.start);
                    (Some(l), Some(c))
                }
                None => (None, None),
            };
            HostError::Input {
                path: path.to_path_buf(),
                line,
                column,
                message,
            }
        }
        SourceKind::Preset(name) => BuiltInError::PresetFile {
            name: name.to_string(),
            message,
        }
        .into(),
    }
}

#[cfg(test)]
#[path = "scenario_file_tests.rs"]
mod tests;
