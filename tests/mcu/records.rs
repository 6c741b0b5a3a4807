//! Parsing the firmware's `key=value` lines.

use std::collections::BTreeMap;

/// Every `key=value` of the output; a line that starts with a bare word (`last_cycle …`)
/// prefixes its keys with it (`last_cycle.start_s`).
pub(crate) fn records(output: &str) -> BTreeMap<String, String> {
    let mut map = BTreeMap::new();
    for line in output.lines() {
        let mut tokens = line.split_whitespace().peekable();
        let prefix = match tokens.peek() {
            Some(t) if !t.contains('=') => {
                let p = format!("{t}.");
                tokens.next();
                p
            }
            _ => String::new(),
        };
        for token in tokens {
            if let Some((k, v)) = token.split_once('=') {
                map.insert(format!("{prefix}{k}"), v.trim_end_matches(',').to_string());
            }
        }
    }
    map
}

/// The `key=value` pairs of the first line that has all of `selector` and the key `has`.
pub(crate) fn line_with(
    output: &str,
    selector: &[(&str, &str)],
    has: &str,
) -> Option<BTreeMap<String, String>> {
    output
        .lines()
        .map(|line| {
            line.split_whitespace()
                .filter_map(|t| t.split_once('='))
                .map(|(k, v)| (k.to_string(), v.to_string()))
                .collect::<BTreeMap<_, _>>()
        })
        .find(|m| {
            m.contains_key(has)
                && selector
                    .iter()
                    .all(|(k, v)| m.get(*k).map(String::as_str) == Some(*v))
        })
}

pub(crate) fn get<'a>(map: &'a BTreeMap<String, String>, key: &str, output: &str) -> &'a str {
    map.get(key)
        .unwrap_or_else(|| panic!("no `{key}` in the firmware's output:\n{output}"))
}

pub(crate) fn hex(s: &str) -> u64 {
    u64::from_str_radix(s.trim_start_matches("0x"), 16)
        .unwrap_or_else(|e| panic!("`{s}` is not a hex number: {e}"))
}

pub(crate) fn number(s: &str) -> u64 {
    s.parse()
        .unwrap_or_else(|e| panic!("`{s}` is not a number: {e}"))
}
