//! The CLI soak: random invocations of `deg` (random subcommands, flags and values, small
//! trace, scenario and data files valid and broken, output targets of every kind in a
//! sandbox), each asserted to end without a panic, with an exit status in {0, 1, 2}, without
//! a temporary or partial file left, without an existing target clobbered, and with every
//! number it printed or wrote finite.
//!
//! Most cases run in this process (`deg_host::run`, work bounded by cheap values of the
//! settings that cost work), a smaller number as child processes under a timeout (anything
//! goes there: huge values, standard input, SIGINT and SIGTERM mid-write), on a second
//! thread. Environment: `DEG_SOAK_CASES` (in-process cases, default 100 000),
//! `DEG_SOAK_SPAWNS` (child processes, default 2 000), `DEG_SOAK_SEED` (default fixed, printed;
//! `random` draws one), `DEG_SOAK_CASE=N` / `DEG_SOAK_SPAWN_CASE=N` (replay one case, verbose),
//! `DEG_SOAK_TIMEOUT` (seconds per child, default 5). See docs/errors.md.

mod check;
mod findings;
mod gen;
mod in_process;
mod inputs;
mod rng;
mod sandbox;
mod spawn;
mod stdio;
mod values;

use findings::{quoted, Findings};
use gen::Mode;
use rng::Rng;
use sandbox::Sandbox;
use std::path::Path;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::{Duration, Instant};

/// The default seed (CI's runs are the same each time; `DEG_SOAK_SEED=random` explores).
const DEFAULT_SEED: u64 = 0x5eed_deb0_2016;

/// An in-process case taking longer than this aborts the soak (its work was not bounded).
const IN_PROCESS_LIMIT: Duration = Duration::from_secs(60);

/// Rules whose breakage is reported but does not fail the soak yet, each with why (a class
/// of failure found and being fixed elsewhere). Every rule holds on this tree: none pending.
const PENDING: &[(&str, &str)] = &[];

struct Config {
    seed: u64,
    cases: u64,
    spawns: u64,
    timeout: Duration,
    only: Option<(Mode, u64)>,
}

fn env_u64(name: &str, default: u64) -> u64 {
    match std::env::var(name) {
        Ok(v) => v
            .replace('_', "")
            .parse()
            .unwrap_or_else(|_| panic!("{name}={v}: a number")),
        Err(_) => default,
    }
}

fn config() -> Config {
    let seed = match std::env::var("DEG_SOAK_SEED").as_deref() {
        Ok("random") => std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(1, |d| d.as_nanos() as u64),
        Ok(_) => env_u64("DEG_SOAK_SEED", DEFAULT_SEED),
        Err(_) => DEFAULT_SEED,
    };
    let only = std::env::var("DEG_SOAK_CASE")
        .ok()
        .map(|_| (Mode::InProcess, env_u64("DEG_SOAK_CASE", 0)))
        .or_else(|| {
            std::env::var("DEG_SOAK_SPAWN_CASE")
                .ok()
                .map(|_| (Mode::Spawn, env_u64("DEG_SOAK_SPAWN_CASE", 0)))
        });
    Config {
        seed,
        cases: env_u64("DEG_SOAK_CASES", 100_000),
        spawns: env_u64("DEG_SOAK_SPAWNS", 2_000),
        timeout: Duration::from_secs(env_u64("DEG_SOAK_TIMEOUT", 5)),
        only,
    }
}

/// libtest's arguments as far as a harness-less test needs them: a filter that does not
/// name the soak, `--list` or `--ignored` skip it.
fn selected() -> bool {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.iter().any(|a| a == "--list") {
        println!("soak: test");
        return false;
    }
    if args.iter().any(|a| a == "--ignored") {
        return false;
    }
    let filters: Vec<&String> = args.iter().filter(|a| !a.starts_with('-')).collect();
    filters.is_empty() || filters.iter().any(|f| "soak".contains(f.as_str()))
}

fn main() {
    if !selected() {
        return;
    }
    let cfg = config();
    let tmp = tempfile::tempdir().expect("temporary directory");
    inputs::set_templates(templates(tmp.path()));
    in_process::install_panic_hook();
    if let Some((mode, index)) = cfg.only {
        replay_one(&cfg, tmp.path(), mode, index);
        return;
    }
    println!(
        "soak: seed {} (DEG_SOAK_SEED), {} in-process cases, {} spawned",
        cfg.seed, cfg.cases, cfg.spawns
    );
    let started = Instant::now();
    let (seed, spawns, timeout) = (cfg.seed, cfg.spawns, cfg.timeout);
    let dir = tmp.path().join("spawned");
    let spawned = std::thread::spawn(move || spawn_phase(seed, spawns, timeout, &dir));
    let (mut found, in_time) = in_process_phase(&cfg, tmp.path());
    let (spawn_found, spawn_time) = spawned.join().expect("the spawn phase ends");
    found.merge(spawn_found);
    println!(
        "soak: {} in-process cases in {:.1} s, {} spawned in {:.1} s, {:.1} s in all \
         ({:.1} s CPU in this process)",
        cfg.cases,
        in_time.as_secs_f64(),
        cfg.spawns,
        spawn_time.as_secs_f64(),
        started.elapsed().as_secs_f64(),
        in_process::cpu_time().as_secs_f64()
    );
    for line in found.tally_lines() {
        println!("soak: {line}");
    }
    report(&found, cfg.seed);
}

/// Prints every finding; exits 1 when one is not pending.
fn report(found: &Findings, seed: u64) {
    let mut failed = false;
    for (line, ((_, kind, _), _)) in found.lines(seed).iter().zip(&found.groups) {
        let pending = PENDING.iter().find(|(k, _)| kind.contains(k));
        if kind == check::TIMED_OUT {
            println!("soak: note: {line}");
            continue;
        }
        match pending {
            Some((_, why)) => println!("soak: pending ({why}): {line}"),
            None => {
                failed = true;
                println!("soak: FAILED: {line}");
            }
        }
    }
    if failed {
        println!("soak: failed (replay a case with the seed and its index, see docs/errors.md)");
        std::process::exit(1);
    }
    println!("soak: ok");
}

/// The in-process case now running (`u64::MAX`: none) and when it started (ms after the
/// phase began), for the watchdog.
static CURRENT: AtomicU64 = AtomicU64::new(u64::MAX);
static STARTED_MS: AtomicU64 = AtomicU64::new(0);

/// Aborts the soak when an in-process case runs over [`IN_PROCESS_LIMIT`] (its work was not
/// bounded), naming it on the soak's own stdout (a copy of the descriptor: the case's stdout
/// is redirected while it runs).
fn watchdog(seed: u64, origin: Instant) {
    use std::io::Write;
    use std::os::fd::FromRawFd;
    // SAFETY: a new descriptor for this process's stdout, owned by the File from here on.
    let mut out = unsafe { std::fs::File::from_raw_fd(libc::fcntl(1, libc::F_DUPFD_CLOEXEC, 0)) };
    std::thread::spawn(move || loop {
        std::thread::sleep(Duration::from_secs(1));
        let case = CURRENT.load(Ordering::SeqCst);
        let since = origin.elapsed().as_millis() as u64 - STARTED_MS.load(Ordering::SeqCst);
        if case != u64::MAX && since > IN_PROCESS_LIMIT.as_millis() as u64 {
            let c = gen::case(&mut Rng::for_case(seed, case), Mode::InProcess);
            let _ = writeln!(
                out,
                "soak: in-process case {case} ran over {IN_PROCESS_LIMIT:?}: deg {} \
                 [DEG_SOAK_SEED={seed} DEG_SOAK_CASE={case}]",
                quoted(&c.args)
            );
            std::process::abort();
        }
    });
}

fn env_filter<T: std::str::FromStr>(name: &str) -> Option<T> {
    std::env::var(name).ok().and_then(|v| v.parse().ok())
}

/// The in-process cases, under the watchdog.
fn in_process_phase(cfg: &Config, tmp: &Path) -> (Findings, Duration) {
    let origin = Instant::now();
    watchdog(cfg.seed, origin);
    let mut sandbox = Sandbox::new(tmp.join("in-process"), false);
    let io = tmp.join("io");
    std::fs::create_dir_all(&io).expect("io directory");
    std::env::set_current_dir(&sandbox.root).expect("into the sandbox");
    let mut found = Findings::default();
    // DEG_SOAK_SHOW=STATUS prints each case that ends with that status and its last message;
    // DEG_SOAK_SLOW=MS each case that took longer than that (CPU time).
    let show: Option<i32> = env_filter("DEG_SOAK_SHOW");
    let slow: Option<u128> = env_filter("DEG_SOAK_SLOW");
    for i in 0..cfg.cases {
        let case = gen::case(&mut Rng::for_case(cfg.seed, i), Mode::InProcess);
        sandbox.reset(&case.inputs);
        let before = sandbox.snapshot();
        STARTED_MS.store(origin.elapsed().as_millis() as u64, Ordering::SeqCst);
        CURRENT.store(i, Ordering::SeqCst);
        let run = in_process::run(&case, &io);
        CURRENT.store(u64::MAX, Ordering::SeqCst);
        let after = sandbox.snapshot();
        let problems = check::judge(&sandbox.root, &case, &before, &after, &run);
        if after == before {
            sandbox.untouched(&case.inputs);
        }
        if slow.is_some_and(|ms| run.time.as_millis() > ms)
            || show.is_some_and(|c| run.code == Some(c))
        {
            let err = String::from_utf8_lossy(&run.stderr);
            let last = err.lines().rfind(|l| !l.starts_with("For more"));
            println!(
                "soak: case {i} ({:?} CPU, exit {:?}): deg {}\n  {}",
                run.time,
                run.code,
                quoted(&case.args),
                last.unwrap_or("")
            );
        }
        found.add(Mode::InProcess, i, &case, &run, problems);
    }
    (found, origin.elapsed())
}

/// Seeds of the spawn phase differ from the in-process ones.
const SPAWN_SALT: u64 = 0x5a17;

fn spawn_case(seed: u64, index: u64) -> (gen::Case, Option<spawn::Interrupt>) {
    let mut rng = Rng::for_case(seed ^ SPAWN_SALT, index);
    let mut case = gen::case(&mut rng, Mode::Spawn);
    let interrupt = rng
        .percent(5)
        .then(|| spawn::interrupted_case(&mut rng, &mut case));
    (case, interrupt)
}

fn spawn_phase(seed: u64, spawns: u64, timeout: Duration, dir: &Path) -> (Findings, Duration) {
    let mut sandbox = Sandbox::new(dir.join("sandbox"), true);
    let mut found = Findings::default();
    let start = Instant::now();
    for j in 0..spawns {
        let (case, interrupt) = spawn_case(seed, j);
        sandbox.reset(&case.inputs);
        let before = sandbox.snapshot();
        let run = spawn::run(&sandbox.root, &case, timeout, interrupt);
        let problems = check::judge(&sandbox.root, &case, &before, &sandbox.snapshot(), &run);
        found.add(Mode::Spawn, j, &case, &run, problems);
    }
    (found, start.elapsed())
}

/// Runs one case and prints everything about it.
fn replay_one(cfg: &Config, tmp: &Path, mode: Mode, index: u64) {
    let (case, interrupt) = match mode {
        Mode::InProcess => (
            gen::case(&mut Rng::for_case(cfg.seed, index), Mode::InProcess),
            None,
        ),
        Mode::Spawn => spawn_case(cfg.seed, index),
    };
    let mut sandbox = Sandbox::new(tmp.join("one"), mode == Mode::Spawn);
    sandbox.reset(&case.inputs);
    println!("deg {}", quoted(&case.args));
    for (name, content) in &case.inputs.files {
        println!("--- {name}:\n{}", String::from_utf8_lossy(content));
    }
    let before = sandbox.snapshot();
    let run = match mode {
        Mode::InProcess => {
            std::env::set_current_dir(&sandbox.root).expect("into the sandbox");
            in_process::run(&case, tmp)
        }
        Mode::Spawn => spawn::run(&sandbox.root, &case, cfg.timeout, interrupt),
    };
    let after = sandbox.snapshot();
    println!("exit: {:?} (timed out: {})", run.code, run.timed_out);
    println!("--- stdout:\n{}", String::from_utf8_lossy(&run.stdout));
    println!("--- stderr:\n{}", String::from_utf8_lossy(&run.stderr));
    for p in check::judge(&sandbox.root, &case, &before, &after, &run) {
        println!("PROBLEM {}: {}: {}", p.room, p.kind, p.detail);
    }
}

/// Valid files to damage: the repository's synthetic calibration data and the two parts
/// of a small sharded sweep (written by the binary).
fn templates(tmp: &Path) -> inputs::Templates {
    let data = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../data/synthetic");
    let read = |name: &str| std::fs::read_to_string(data.join(name)).unwrap_or_default();
    let parts = (1..=2)
        .map(|k| {
            let out = tmp.join(format!("part{k}.csv"));
            let done = std::process::Command::new(spawn::DEG)
                .args([
                    "-q",
                    "sweep",
                    "--x",
                    "rext=1M:1G:3:log",
                    "--window-start",
                    "0",
                ])
                .args([
                    "--steps-per-cycle",
                    "20",
                    "--shard",
                    &format!("{k}/2"),
                    "--out",
                ])
                .arg(&out)
                .output()
                .expect("deg sweep runs");
            assert!(
                done.status.success(),
                "the template sweep part {k}: {done:?}"
            );
            std::fs::read_to_string(&out).unwrap_or_default()
        })
        .collect();
    inputs::Templates {
        tensile: read("tensile.csv"),
        permittivity: read("permittivity.csv"),
        parts,
    }
}
