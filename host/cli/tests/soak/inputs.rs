//! The files a case reads (trace CSVs, scenario TOMLs, calibration data, sweep parts: valid,
//! damaged or broken) and the names it writes (new, existing, directories, symlinks, names
//! with extensions, `-`), all inside the sandbox.

use super::gen::Mode;
use super::rng::Rng;
use super::values;
use std::sync::OnceLock;

/// Files to create in the sandbox before a case runs: (name, content).
#[derive(Debug, Default)]
pub struct Inputs {
    /// The generated files.
    pub files: Vec<(String, Vec<u8>)>,
}

/// Valid files to start from, made once per run (see [`set_templates`]).
pub struct Templates {
    /// Calibration data: the repository's synthetic tensile test.
    pub tensile: String,
    /// Calibration data: the repository's synthetic permittivity.
    pub permittivity: String,
    /// The parts of a small sharded sweep (`--shard 1/2`, `2/2`).
    pub parts: Vec<String>,
}

static TEMPLATES: OnceLock<Templates> = OnceLock::new();

/// Sets the templates (once, before the first case).
pub fn set_templates(t: Templates) {
    let _ = TEMPLATES.set(t);
}

fn templates() -> &'static Templates {
    TEMPLATES
        .get()
        .expect("templates set before the first case")
}

/// The fixed files of every sandbox: targets that exist (a file, a read-only file, a
/// directory, symlinks to a file, to a directory and to nothing). Created by the sandbox.
pub const EXISTING: &[&str] = &[
    "exist.csv",
    "exist.json",
    "ro.csv",
    "dir",
    "link.csv",
    "linkdir",
    "dangling.csv",
];

/// Output names that are valid for a tame case.
const TAME_OUT: &[&str] = &[
    "new.csv",
    "new.json",
    "out",
    "exist.csv",
    "-",
    "dir/new.csv",
];
const TAME_PLOT: &[&str] = &["plots/", "plots/fig", "dir", "plots1/"];

/// Output names of every kind: new ones (with the extensions a figure could take), existing
/// ones, inputs, missing directories, `-`, empty, `.`, trailing slashes.
const ANY_OUT: &[&str] = &[
    "new.csv",
    "new.json",
    "out",
    "new.png",
    "new.svg",
    "new.toml",
    "plots/",
    "plots",
    "plots/fig",
    "plots/fig.png",
    "fig.svg",
    "fig.png",
    "missing/x.csv",
    "dir/",
    "dir",
    "dir/x.csv",
    "-",
    "",
    ".",
    "..",
    "new.csv/",
    "exist.csv/x",
    "new dir name é.csv",
    "trace0.csv",
    "scen0.toml",
    "data.csv",
    "linkdir/inner.csv",
];

/// An output name: new, existing, special, or one the file system cannot hold.
pub fn target_name(rng: &mut Rng, mode: Mode, is_plot: bool) -> String {
    if rng.tame && rng.percent(90) {
        return rng
            .pick(if is_plot { TAME_PLOT } else { TAME_OUT })
            .to_string();
    }
    if is_plot && rng.percent(30) {
        return format!("plots{}/", rng.below(3));
    }
    let mut names: Vec<String> = ANY_OUT.iter().map(|s| s.to_string()).collect();
    names.extend(EXISTING.iter().map(|s| s.to_string()));
    names.push("x".repeat(300));
    names.push(format!("{}/a.csv", "d".repeat(200)));
    if mode == Mode::Spawn {
        names.push("fifo.csv".into());
    }
    rng.pick(&names).clone()
}

/// The name of an input file for `role` (a flag or positional id), its content generated
/// into `inputs`; sometimes a name that is missing, a directory, `-` or empty.
pub fn input_name(rng: &mut Rng, mode: Mode, role: &str, inputs: &mut Inputs) -> String {
    if !rng.tame && rng.percent(8) {
        return rng
            .pick(&[
                "missing.csv",
                "dir",
                "-",
                "",
                "exist.csv",
                "linkdir",
                "dangling.csv",
            ])
            .to_string();
    }
    let (name, content) = match role {
        "scenario" => (format!("scen{}.toml", inputs.files.len()), toml(rng, mode)),
        "data" => ("data.csv".to_string(), calibration(rng)),
        "parts" | "part" => (format!("part{}.csv", inputs.files.len()), part(rng)),
        _ => (
            format!("trace{}.csv", inputs.files.len()),
            trace_text(rng, mode),
        ),
    };
    inputs.files.push((name.clone(), content));
    name
}

/// The valid parts of the template sweep, in either order.
pub fn parts(rng: &mut Rng, inputs: &mut Inputs) -> Vec<String> {
    let mut names = Vec::new();
    for (k, text) in templates().parts.iter().enumerate() {
        let name = format!("part{k}.csv");
        inputs.files.push((name.clone(), text.clone().into_bytes()));
        names.push(name);
    }
    if rng.percent(50) {
        names.reverse();
    }
    names
}

/// A trace's header: the known columns, or odd, missing or misspelt ones.
fn trace_header(rng: &mut Rng) -> &'static str {
    const TAME: &[&str] = &["time_s,stretch", "time_s,stretch,battery_v"];
    const ANY: &[&str] = &[
        "time_s,stretch",
        "time_s,stretch,battery_v",
        "stretch,time_s",
        "t,lambda",
        "time_s,stretch,extra",
        "time_s",
        "",
        "\u{feff}time_s,stretch",
        "time_s;stretch",
    ];
    let pool = if rng.tame { TAME } else { ANY };
    pool[rng.below(pool.len())]
}

/// A stretch trace: a header, then rows of a cosine (or odd values), short and cheap in
/// process; sometimes long or damaged when spawned.
pub fn trace_text(rng: &mut Rng, mode: Mode) -> Vec<u8> {
    let header = trace_header(rng);
    let rows = if rng.tame {
        *rng.pick(&[50usize, 100, 200, 400])
    } else {
        *rng.pick(&[0usize, 1, 2, 3, 5, 20, 50, 100, 200, 400])
    };
    let dt = *rng.pick(&[0.01, 0.005, 0.02, 0.05, 0.1, 0.001]);
    let span = if mode == Mode::Spawn && rng.percent(10) {
        1e4
    } else {
        1.0
    };
    let (lo, amp, f) = (
        *rng.pick(&[3.0, 2.0, 1.5, 1.2, 4.0]),
        *rng.pick(&[0.5, 0.2, 0.1, 0.05]),
        *rng.pick(&[1.0, 0.5, 2.0, 5.0]),
    );
    let start = *rng.pick(&[0.0, 0.0, 0.3, 5.0, -1.0]);
    let newline = if rng.percent(5) { "\r\n" } else { "\n" };
    let columns = header.matches([',', ';']).count() + 1;
    let mut text = format!("{header}{newline}");
    for i in 0..rows {
        let t = start + i as f64 * dt * span;
        let s = lo - amp * (2.0 * std::f64::consts::PI * f * t).cos();
        let mut row = vec![format!("{t:.6}"), format!("{s:.6}")];
        if columns > 2 {
            row.push(format!("{}", rng.pick(&[1000.0, 500.0, 1000.0, 0.0, -5.0])));
        }
        damage_row(rng, &mut row);
        text.push_str(&row.join(","));
        text.push_str(newline);
    }
    if mode == Mode::Spawn && rng.percent(3) {
        // A header without a newline, longer than any sensible line.
        text = "time_s,stretch".repeat(1 + rng.below(200_000));
    }
    let mut bytes = text.into_bytes();
    if !rng.tame && rng.percent(5) {
        // Cut anywhere, a UTF-8 sequence's middle included.
        bytes.truncate(rng.below(bytes.len() + 1));
    }
    bytes
}

/// Now and then (not in a tame case) a field replaced by an odd number, or one dropped.
fn damage_row(rng: &mut Rng, row: &mut Vec<String>) {
    if rng.tame {
        return;
    }
    if rng.percent(2) {
        let k = rng.below(row.len());
        row[k] = values::number(rng);
    }
    if rng.percent(1) {
        row.pop();
    }
}

/// A scenario file: a few registry keys (as tables or dotted keys) with values of every
/// kind; sometimes a syntax error, an unknown or duplicate key. Work keys get cheap values in
/// process.
fn toml(rng: &mut Rng, mode: Mode) -> Vec<u8> {
    let params: Vec<_> = deg_scenario::registry::all().collect();
    let mut text = String::new();
    if rng.percent(20) {
        text.push_str(&format!(
            "model = \"{}\"\n",
            rng.pick(&["vc", "ve", "hyp", "xx"])
        ));
    }
    for _ in 0..rng.below(6) {
        let p = rng.pick(&params);
        let value = match (mode, values::cheap(p.flag)) {
            (Mode::InProcess, Some(pool)) => pool[rng.below(pool.len().min(5))].to_string(),
            _ => values::registry_value(rng, p.flag).unwrap_or_default(),
        };
        let literal = toml_literal(rng, &value);
        let key = if !rng.tame && rng.percent(5) {
            format!("{}x", p.key)
        } else {
            p.key.to_string()
        };
        match key.rsplit_once('.') {
            Some((table, leaf)) if rng.percent(50) => {
                text.push_str(&format!("[{table}]\n{leaf} = {literal}\n"))
            }
            _ => text.push_str(&format!("{key} = {literal}\n")),
        }
    }
    match rng.below(if rng.tame { 1000 } else { 25 }) {
        0 => text.push_str("[drive\n"),
        1 => text.push_str("= 3\n"),
        2 => text.push_str("description = \"unterminated\n"),
        3 => text.push_str("[run]\n[run]\n"),
        _ => {}
    }
    text.into_bytes()
}

/// A value as TOML: a number when it reads as one (NaN and inf as TOML's nan/inf), a list
/// when it has commas, else a string.
fn toml_literal(rng: &mut Rng, value: &str) -> String {
    if value.contains(',') {
        return format!("[{value}]");
    }
    match value.parse::<f64>() {
        Ok(x) if x.is_nan() => "nan".into(),
        Ok(x) if x.is_infinite() => if x > 0.0 { "inf" } else { "-inf" }.into(),
        Ok(_) if rng.percent(90) => value.to_string(),
        _ => format!("\"{value}\""),
    }
}

/// Calibration data: the synthetic tensile or permittivity set, cut, damaged or swapped.
fn calibration(rng: &mut Rng) -> Vec<u8> {
    let t = templates();
    let base = if rng.percent(50) {
        &t.tensile
    } else {
        &t.permittivity
    };
    damage(rng, base)
}

/// A sweep part: one of the valid parts, sometimes damaged.
fn part(rng: &mut Rng) -> Vec<u8> {
    let t = templates();
    if t.parts.is_empty() {
        return b"x\n".to_vec();
    }
    let base = rng.pick(&t.parts).clone();
    damage(rng, &base)
}

/// `text` whole (half the time), or with lines dropped, a field replaced, or cut short.
fn damage(rng: &mut Rng, text: &str) -> Vec<u8> {
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    match rng.below(if rng.tame { 100 } else { 8 }) {
        0 if !lines.is_empty() => {
            let keep = rng.below(lines.len());
            lines.truncate(keep);
        }
        1 if !lines.is_empty() => {
            let i = rng.below(lines.len());
            let mut fields: Vec<String> = lines[i].split(',').map(str::to_string).collect();
            let k = rng.below(fields.len());
            fields[k] = values::number(rng);
            lines[i] = fields.join(",");
        }
        2 => {
            let mut bytes = lines.join("\n").into_bytes();
            bytes.truncate(rng.below(bytes.len() + 1));
            return bytes;
        }
        _ => {}
    }
    let mut out = lines.join("\n");
    out.push('\n');
    out.into_bytes()
}
