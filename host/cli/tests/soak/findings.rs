//! The soak's tally: every broken rule grouped by room, kind and subcommand, with the first
//! case that showed it (seed, index, arguments), so that it replays alone.

use super::check::{Problem, Run};
use super::gen::{Case, Mode};
use std::collections::BTreeMap;
use std::time::Duration;

/// The first case of a group and how many cases fell in it.
pub struct Finding {
    /// How many cases broke this rule.
    pub count: u64,
    /// In process or spawned.
    pub mode: Mode,
    /// The case's index in its phase.
    pub index: u64,
    /// Its arguments, quoted for a shell.
    pub args: String,
    /// What was seen.
    pub detail: String,
}

/// Findings by (room, kind, subcommand), and what the cases did per subcommand.
#[derive(Default)]
pub struct Findings {
    /// The groups.
    pub groups: BTreeMap<(String, String, String), Finding>,
    /// Per subcommand: cases, exits 0, 1, 2 and other, and the time taken.
    pub tally: BTreeMap<String, Tally>,
}

/// What the cases of one subcommand did.
#[derive(Default, Clone)]
pub struct Tally {
    /// Cases by exit status 0, 1, 2 and any other (killed, timed out, panicked).
    pub exits: [u64; 4],
    /// Their total wall time.
    pub time: Duration,
}

/// The subcommand of `args` (its first word that is not a flag).
fn subcommand(args: &[String]) -> String {
    let mut words = args.iter().filter(|a| !a.starts_with('-'));
    match words.next().map(String::as_str) {
        Some(w @ ("trace" | "calibrate")) => match words.next() {
            Some(s) => format!("{w} {s}"),
            None => w.to_string(),
        },
        Some("sweep") if args.iter().any(|a| a == "merge") => "sweep merge".into(),
        Some(w) => w.to_string(),
        None => String::new(),
    }
}

impl Findings {
    /// Adds the problems of one case.
    pub fn add(&mut self, mode: Mode, index: u64, case: &Case, run: &Run, problems: Vec<Problem>) {
        let sub = subcommand(&case.args);
        let t = self.tally.entry(sub.clone()).or_default();
        t.exits[match run.code {
            Some(c @ 0..=2) if run.panic.is_none() => c as usize,
            _ => 3,
        }] += 1;
        t.time += run.time;
        for p in problems {
            let key = (p.room.to_string(), p.kind.clone(), sub.clone());
            let f = self.groups.entry(key).or_insert_with(|| Finding {
                count: 0,
                mode,
                index,
                args: case
                    .env
                    .iter()
                    .map(|(k, v)| format!("{k}={v} "))
                    .chain([quoted(&case.args)])
                    .collect(),
                detail: p.detail.chars().take(400).collect(),
            });
            f.count += 1;
        }
    }

    /// Merges another tally into this one.
    pub fn merge(&mut self, other: Findings) {
        for (k, v) in other.tally {
            let t = self.tally.entry(format!("{k} (spawned)")).or_default();
            for i in 0..4 {
                t.exits[i] += v.exits[i];
            }
            t.time += v.time;
        }
        for (k, v) in other.groups {
            match self.groups.get_mut(&k) {
                Some(f) => f.count += v.count,
                None => {
                    self.groups.insert(k, v);
                }
            }
        }
    }

    /// One line per subcommand: cases, exits 0/1/2/other, mean time.
    pub fn tally_lines(&self) -> Vec<String> {
        self.tally
            .iter()
            .map(|(sub, t)| {
                let n: u64 = t.exits.iter().sum();
                format!(
                    "{sub:<24} {n:>7} cases, exit 0/1/2/other {:>6} {:>6} {:>6} {:>3}, {:.2} ms CPU each (wall when spawned)",
                    t.exits[0],
                    t.exits[1],
                    t.exits[2],
                    t.exits[3],
                    t.time.as_secs_f64() * 1e3 / n.max(1) as f64
                )
            })
            .collect()
    }

    /// One line per group: room — args — what happened (count, how to replay).
    pub fn lines(&self, seed: u64) -> Vec<String> {
        self.groups
            .iter()
            .map(|((room, kind, sub), f)| {
                let how = match f.mode {
                    Mode::InProcess => format!("DEG_SOAK_CASE={}", f.index),
                    Mode::Spawn => format!("DEG_SOAK_SPAWN_CASE={}", f.index),
                };
                format!(
                    "{room}: {sub}: {kind} ({} cases) — deg {} — {} [DEG_SOAK_SEED={seed} {how}]",
                    f.count, f.args, f.detail
                )
            })
            .collect()
    }
}

/// Arguments as a shell would need them typed.
pub fn quoted(args: &[String]) -> String {
    args.iter()
        .map(|a| {
            let plain = !a.is_empty()
                && a.chars()
                    .all(|c| c.is_ascii_alphanumeric() || "-_./=:,+%".contains(c));
            if plain {
                a.clone()
            } else {
                format!("'{}'", a.replace('\'', "'\\''"))
            }
        })
        .collect::<Vec<_>>()
        .join(" ")
}
