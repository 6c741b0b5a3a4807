//! Random invocations of `deg`, built from the command's own clap definition (every
//! subcommand's flags, their value kinds and choices) and the parameter registry (ranges and
//! defaults), so that a new flag is soaked without a change here.

use super::inputs::{self, Inputs};
use super::rng::Rng;
use super::values;
use clap::Arg;

/// How a case is run: in this process (the work bounded, the inputs safe to open without a
/// timeout) or as a child process under a timeout (anything goes).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    /// `deg_host::run` in the soak's process.
    InProcess,
    /// The `deg` binary, killed after a timeout.
    Spawn,
}

/// One invocation: its arguments (without the program name), the files it reads and the
/// names it may write.
#[derive(Debug)]
pub struct Case {
    /// The arguments after `deg`.
    pub args: Vec<String>,
    /// Files to create in the sandbox before the run.
    pub inputs: Inputs,
    /// Standard input (spawned runs only).
    pub stdin: Vec<u8>,
    /// Environment of a spawned run: now and then a limit on the bytes its outputs may
    /// write, as on a full disk (`DEG_TEST_WRITE_LIMIT`, docs/errors.md §8).
    pub env: Vec<(String, String)>,
    /// The output targets named by the arguments (`--out`, `--plot`).
    pub targets: Vec<String>,
}

/// The subcommands and how often each is drawn (the cheap and the interesting ones more).
const COMMANDS: &[(&[&str], usize)] = &[
    (&["run"], 14),
    (&["cycle"], 14),
    (&["replay"], 12),
    (&["compare"], 8),
    (&["sweep"], 10),
    (&["sweep", "merge"], 4),
    (&["lambda-max"], 5),
    (&["envelope"], 6),
    (&["control"], 6),
    (&["trace", "waves"], 3),
    (&["trace", "heel"], 3),
    (&["calibrate", "mechanical"], 1),
    (&["calibrate", "permittivity"], 3),
    (&["calibrate", "synth"], 1),
    (&["presets"], 1),
    (&["paper"], 1),
];

/// Invocations that are not a subcommand's flags: help, version, nothing, unknown words.
const BARE: &[&[&str]] = &[
    &[],
    &["--help"],
    &["--version"],
    &["help"],
    &["help", "sweep"],
    &["frobnicate"],
    &["cycel"],
    &["-q"],
    &["run", "--help"],
    &["trace"],
    &["calibrate"],
    &["sweep", "merge"],
    &["--", "run"],
];

fn pick_command(rng: &mut Rng) -> &'static [&'static str] {
    let total: usize = COMMANDS.iter().map(|c| c.1).sum();
    let mut k = rng.below(total);
    for (path, w) in COMMANDS {
        if k < *w {
            return path;
        }
        k -= w;
    }
    COMMANDS[0].0
}

thread_local! {
    static BUILT: clap::Command = {
        let mut cmd = deg_host::command();
        cmd.build();
        cmd
    };
}

/// `deg`'s command, built once per thread (building it costs more than most cases).
pub fn command() -> clap::Command {
    BUILT.with(|cmd| cmd.clone())
}

/// Calls `f` with the subcommand at `path`.
fn with_subcommand<T>(path: &[&str], f: impl FnOnce(&clap::Command) -> T) -> T {
    BUILT.with(|cmd| {
        let mut at = cmd;
        for name in path {
            at = at
                .find_subcommand(name)
                .unwrap_or_else(|| panic!("deg has a subcommand {name}"));
        }
        f(at)
    })
}

/// One random case.
pub fn case(rng: &mut Rng, mode: Mode) -> Case {
    let inputs = Inputs::default();
    if rng.percent(2) {
        let args = rng.pick(BARE).iter().map(|s| s.to_string()).collect();
        return finish(rng, mode, args, inputs, Vec::new());
    }
    let path = pick_command(rng);
    with_subcommand(path, |sub| subcommand_case(rng, mode, path, sub, inputs))
}

/// A case of the subcommand `sub` at `path`.
fn subcommand_case(
    rng: &mut Rng,
    mode: Mode,
    path: &[&str],
    sub: &clap::Command,
    mut inputs: Inputs,
) -> Case {
    let mut flags: Vec<Vec<String>> = Vec::new();
    let mut targets = Vec::new();
    let all: Vec<&Arg> = sub
        .get_arguments()
        .filter(|a| !matches!(a.get_id().as_str(), "help" | "version" | "quiet"))
        .collect();
    let options: Vec<&Arg> = all.iter().copied().filter(|a| !a.is_positional()).collect();
    let count = if rng.tame {
        rng.below(4)
    } else {
        rng.pick(&[0, 1, 2, 3, 4, 5, 6, 8, 12]).to_owned()
    };
    for _ in 0..count.min(options.len()) {
        let a = *rng.pick(&options);
        flags.push(option(rng, mode, a, &mut inputs, &mut targets));
    }
    let positionals: Vec<&Arg> = all
        .iter()
        .copied()
        .filter(|a| a.is_positional() && rng.percent(95))
        .collect();
    let bounding = values::bounding(path, !positionals.is_empty());
    // Spawned cases are bounded too, most of the time: a child that runs for minutes costs
    // the soak its time budget (the timeout catches the rest).
    let bounded = mode == Mode::InProcess || path == ["paper"] || rng.percent(75);
    for a in &all {
        let long = a.get_long().unwrap_or("");
        let cheap = bounded && bounding.contains(&long);
        let wanted = (a.is_required_set() && rng.percent(95)) || cheap;
        if wanted && !a.is_positional() && !flags.iter().any(|f| f[0] == format!("--{long}")) {
            flags.push(option(rng, mode, a, &mut inputs, &mut targets));
        }
    }
    let mut args: Vec<String> = path.iter().map(|s| s.to_string()).collect();
    shuffle(rng, &mut flags);
    args.extend(flags.into_iter().flatten());
    for a in positionals {
        let id = a.get_id().as_str();
        if id == "parts" && rng.tame {
            args.extend(inputs::parts(rng, &mut inputs));
            continue;
        }
        let n = if a.get_num_args().is_some_and(|n| n.max_values() > 1) {
            1 + rng.below(3)
        } else {
            1
        };
        for _ in 0..n {
            args.push(inputs::input_name(rng, mode, id, &mut inputs));
        }
    }
    finish(rng, mode, args, inputs, targets)
}

/// A flag and its value(s) as separate words.
fn option(
    rng: &mut Rng,
    mode: Mode,
    a: &Arg,
    inputs: &mut Inputs,
    targets: &mut Vec<String>,
) -> Vec<String> {
    let long = a.get_long().unwrap_or("x").to_string();
    let flag = format!("--{long}");
    let takes_value = a.get_num_args().is_some_and(|n| n.takes_values());
    if !takes_value {
        return vec![flag];
    }
    let value = value(rng, mode, a, &long, inputs, targets);
    if long == "bracket" && !value.contains(',') && rng.percent(70) {
        return vec![flag, value, values::number(rng)];
    }
    if rng.percent(8) {
        vec![format!("{flag}={value}")]
    } else {
        vec![flag, value]
    }
}

fn value(
    rng: &mut Rng,
    mode: Mode,
    a: &Arg,
    long: &str,
    inputs: &mut Inputs,
    targets: &mut Vec<String>,
) -> String {
    let names: Vec<String> = a
        .get_possible_values()
        .iter()
        .map(|p| p.get_name().to_string())
        .collect();
    let placeholder = a
        .get_value_names()
        .and_then(|v| v.first().map(|s| s.to_string()))
        .unwrap_or_default();
    if mode == Mode::InProcess || long == "map-grid" || rng.percent(75) {
        if let Some(pool) = values::cheap(long) {
            return cheap_value(rng, pool);
        }
    }
    if !names.is_empty() {
        let names: Vec<&str> = names.iter().map(String::as_str).collect();
        return values::choice(rng, &names);
    }
    match long {
        "out" | "plot" | "out-dir" => {
            let t = inputs::target_name(rng, mode, long == "plot" || long == "out-dir");
            targets.push(t.clone());
            t
        }
        "scenario" | "data" => inputs::input_name(rng, mode, long, inputs),
        "x" | "y" => axis(rng, mode),
        "shard" => rng
            .pick(&[
                "1/2", "2/2", "0/2", "3/2", "1/1", "1/0", "a/b", "1", "2/3", "-1/2",
            ])
            .to_string(),
        "preset" => preset(rng),
        "bracket" => format!("{},{}", values::number(rng), values::number(rng)),
        "seed" => rng
            .pick(&[
                "1",
                "0",
                "42",
                "-1",
                "18446744073709551615",
                "18446744073709551616",
                "x",
            ])
            .to_string(),
        _ if placeholder == "FILE" => inputs::input_name(rng, mode, long, inputs),
        _ => values::registry_value(rng, long).unwrap_or_else(|| values::number(rng)),
    }
}

/// A work flag's cheap value: mostly one of the first five (valid), else any of the pool.
fn cheap_value(rng: &mut Rng, pool: &[&str]) -> String {
    if rng.tame || rng.percent(85) {
        pool[rng.below(pool.len().min(5))].to_string()
    } else {
        rng.pick(pool).to_string()
    }
}

fn preset(rng: &mut Rng) -> String {
    let names = deg_scenario::presets::names();
    values::choice(rng, &names)
}

/// A sweep axis: NAME=START:STOP:N[:log] or NAME=V1,V2,…, the name any registry flag (or a
/// near miss), the values cheap for a work setting in process.
fn axis(rng: &mut Rng, mode: Mode) -> String {
    let flags: Vec<&str> = deg_scenario::registry::all().map(|p| p.flag).collect();
    let name = if rng.percent(90) {
        rng.pick(&flags).to_string()
    } else {
        values::choice(rng, &["frequency", "rext", "amplitude", "nosuch", ""])
    };
    let one = |rng: &mut Rng| match (mode, values::cheap(&name)) {
        (Mode::InProcess, Some(pool)) => cheap_value(rng, pool),
        _ => values::registry_value(rng, &name).unwrap_or_else(|| values::number(rng)),
    };
    let n_max = if mode == Mode::InProcess { 4 } else { 40 };
    let body = match rng.below(5) {
        0 | 1 => format!("{}:{}:{}", one(rng), one(rng), rng.below(n_max + 1)),
        2 => format!("{}:{}:{}:log", one(rng), one(rng), rng.below(n_max + 1)),
        3 => (0..1 + rng.below(3))
            .map(|_| one(rng))
            .collect::<Vec<_>>()
            .join(","),
        _ => rng
            .pick(&["", ":", "1:2", "1:2:3:lin", "1:2:x", "1:2:1e3", ",", "1,,2"])
            .to_string(),
    };
    if rng.percent(3) {
        body
    } else {
        format!("{name}={body}")
    }
}

/// The last touches: a global -q anywhere, and a few syntax slips (a flag twice, a
/// misspelt flag, a flag without its value, a stray word).
fn finish(
    rng: &mut Rng,
    mode: Mode,
    mut args: Vec<String>,
    inputs: Inputs,
    targets: Vec<String>,
) -> Case {
    if rng.percent(30) {
        let at = if rng.tame || rng.percent(50) {
            *rng.pick(&[0, args.len()])
        } else {
            rng.below(args.len() + 1)
        };
        args.insert(at, rng.pick(&["-q", "--quiet"]).to_string());
    }
    match rng.below(if rng.tame { 400 } else { 40 }) {
        0 if args.len() > 1 => {
            let i = 1 + rng.below(args.len() - 1);
            let dup = args[i].clone();
            args.push(dup);
        }
        1 => args.push(rng.pick(&["--frequncy", "--nope", "-x", "--"]).to_string()),
        2 => args.push(
            rng.pick(&["--out", "--frequency", "--x", "--format"])
                .to_string(),
        ),
        3 => args.push("stray".into()),
        _ => {}
    }
    let (stdin, mut env) = (Vec::new(), Vec::new());
    if mode == Mode::Spawn && rng.percent(8) {
        let bytes = rng.pick(&["0", "1", "100", "1000", "10000", "100000", "1000000"]);
        env.push(("DEG_TEST_WRITE_LIMIT".to_string(), bytes.to_string()));
    }
    let stdin = match mode {
        Mode::Spawn => inputs::trace_text(rng, mode),
        Mode::InProcess => stdin,
    };
    Case {
        args,
        inputs,
        stdin,
        targets,
        env,
    }
}

fn shuffle<T>(rng: &mut Rng, items: &mut [T]) {
    for i in (1..items.len()).rev() {
        items.swap(i, rng.below(i + 1));
    }
}
