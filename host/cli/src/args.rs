//! The flags every simulating command shares: the scenario (preset, file) and one flag per
//! setting of the registry ([`registry::all`]), all SI, built from the rows with clap's
//! builder API: the flag's spelling, its value's kind, its help (with the unit, the default and
//! the accepted range) and its heading are the row's. Defaults are stated in the help, not set
//! here, so that a flag that is not given does not override a scenario file.

use clap::builder::{PossibleValue, PossibleValuesParser};
use clap::{Arg, ArgAction, ArgMatches, Args, Command, FromArgMatches};
use deg_scenario::presets;
use deg_scenario::registry::{self, RunField};
use deg_scenario::scenario_file;
use deg_scenario::settings::{Origin, Settings, Value};
pub use deg_scenario::si::si_number;
use deg_sim::choice::help;
use deg_sim::core::{Kind, Param, Shape};
use deg_sim::error::HostError;
use std::path::PathBuf;
use std::sync::OnceLock;

/// The scenario and model flags: the preset, the scenario files, and the layer of settings
/// the other flags give.
#[derive(Clone, Debug, Default)]
pub struct ScenarioArgs {
    /// Built-in scenario (`--preset`).
    pub preset: Option<String>,
    /// Scenario files, in order (`--scenario`).
    pub scenario: Vec<PathBuf>,
    flags: Settings,
}

const PRESET_HELP: &str = "Built-in scenario: one of the paper's cases (list them with `deg \
    presets`). Applied before --scenario and the flags.";
const SCENARIO_HELP: &str = "Scenario file (TOML; format in docs/cli.md). Repeat to layer \
    several, later ones over earlier ones (e.g. a case, then a material from `deg calibrate \
    --out`). Flags override them.";

/// A pair `LO,HI` of SI numbers, optionally in brackets (`[LO,HI]`, as messages print a
/// bracket), for flags such as `deg lambda-max --bracket`.
pub fn number_pair(text: &str) -> Result<(f64, f64), String> {
    let inner = text.trim();
    let inner = inner
        .strip_prefix('[')
        .and_then(|t| t.strip_suffix(']'))
        .unwrap_or(inner);
    match inner.split(',').collect::<Vec<_>>().as_slice() {
        [lo, hi] => Ok((si_number(lo.trim())?, si_number(hi.trim())?)),
        parts => Err(format!(
            "`{text}`: expected two numbers LO,HI (or [LO,HI]), got {}",
            parts.len()
        )),
    }
}

/// The value's placeholder in the help, from the unit (`OHM` for Ω).
fn value_name<F>(p: &Param<F>) -> &'static str {
    match p.kind {
        Kind::Real {
            shape: Shape::List(_) | Shape::PerBranch,
            ..
        } => "LIST",
        Kind::Count { .. } => "N",
        _ => match p.unit {
            "Ω" => "OHM",
            "Pa" => "PA",
            "m" => "M",
            "A" => "A",
            "V" => "V",
            "s" => "S",
            "Hz" => "HZ",
            "V/m" => "V_PER_M",
            _ => "VALUE",
        },
    }
}

/// A default as the help prints it: plain between 1e-3 and 1e6, else in exponent form.
fn compact(x: f64) -> String {
    if x == 0.0 || (1e-3..1e6).contains(&x.abs()) {
        x.to_string()
    } else {
        format!("{x:e}")
    }
}

/// The help of a row: its description, unit, default and accepted values.
fn help_text<F>(p: &Param<F>) -> String {
    let doc = p.doc.trim_end_matches('.');
    match p.kind {
        Kind::Real {
            default,
            range,
            shape,
        } => {
            let list = match shape {
                Shape::Scalar => "",
                Shape::List(_) => ", comma-separated",
                Shape::PerBranch => ", comma-separated, one per branch or one for all",
            };
            let default = match default {
                [] => String::new(),
                values => {
                    let v: Vec<String> = values.iter().map(|x| compact(*x)).collect();
                    format!("default {}; ", v.join(","))
                }
            };
            format!("{doc} [{}]{list} ({default}{})", p.unit, range.expected)
        }
        Kind::Count { default, min, max } => {
            format!("{doc} [{}] (default {default}; {min} … {max})", p.unit)
        }
        Kind::Choice { default, .. } => format!("{doc} [default: {default}]"),
    }
}

/// The flag of a row.
fn arg<F>(p: &Param<F>) -> Arg {
    let a = Arg::new(p.flag)
        .long(p.flag)
        .help(help_text(p))
        .help_heading(p.group);
    match p.kind {
        Kind::Real { shape, .. } => {
            let a = a
                .value_name(value_name(p))
                .value_parser(si_number)
                .allow_hyphen_values(true);
            match shape {
                Shape::Scalar => a.action(ArgAction::Set),
                _ => a.value_delimiter(',').action(ArgAction::Append),
            }
        }
        Kind::Count { .. } => a
            .value_name(value_name(p))
            .value_parser(clap::value_parser!(u32))
            .allow_negative_numbers(true)
            .action(ArgAction::Set),
        Kind::Choice { names, helps, .. } => {
            let values = names
                .iter()
                .zip(helps.iter())
                .map(|(n, h)| PossibleValue::new(*n).help(help(h)));
            a.value_parser(PossibleValuesParser::new(values))
                .action(ArgAction::Set)
        }
    }
}

/// `--flag` as a string that lives as long as the program (an origin names its flag).
fn dashed(flag: &'static str) -> &'static str {
    static NAMES: OnceLock<Vec<(&'static str, &'static str)>> = OnceLock::new();
    let names = NAMES.get_or_init(|| {
        registry::all()
            .map(|p| {
                let long: &'static str = Box::leak(format!("--{}", p.flag).into_boxed_str());
                (p.flag, long)
            })
            .collect()
    });
    names
        .iter()
        .find(|(f, _)| *f == flag)
        .map_or("--", |(_, long)| long)
}

/// The value of row `p` in `m`, if the flag was given.
fn given<F>(m: &ArgMatches, p: &Param<F>) -> Option<Value> {
    match p.kind {
        Kind::Real {
            shape: Shape::Scalar,
            ..
        } => m.get_one::<f64>(p.flag).map(|v| Value::Real(*v)),
        Kind::Real { .. } => m
            .get_many::<f64>(p.flag)
            .map(|v| Value::List(v.copied().collect())),
        Kind::Count { .. } => m.get_one::<u32>(p.flag).map(|v| Value::Count(*v)),
        Kind::Choice { names, .. } => {
            let name = m.get_one::<String>(p.flag)?;
            names
                .iter()
                .find(|n| **n == name.as_str())
                .map(|n| Value::Choice(n))
        }
    }
}

impl Args for ScenarioArgs {
    fn augment_args(cmd: Command) -> Command {
        let preset = Arg::new("preset")
            .long("preset")
            .value_name("NAME")
            .help(PRESET_HELP)
            .help_heading("Scenario");
        let scenario = Arg::new("scenario")
            .long("scenario")
            .value_name("FILE")
            .value_parser(clap::value_parser!(PathBuf))
            .action(ArgAction::Append)
            .help(SCENARIO_HELP)
            .help_heading("Scenario");
        let dt = RunField::Dt.param().flag;
        let steps = RunField::StepsPerCycle.param().flag;
        cmd.arg(preset).arg(scenario).args(registry::all().map(|p| {
            let a = arg(&p);
            // One time step, given either way.
            if p.flag == dt {
                a.conflicts_with(steps)
            } else {
                a
            }
        }))
    }

    fn augment_args_for_update(cmd: Command) -> Command {
        Self::augment_args(cmd)
    }
}

impl FromArgMatches for ScenarioArgs {
    fn from_arg_matches(m: &ArgMatches) -> Result<Self, clap::Error> {
        let mut flags = Settings::default();
        for p in registry::all() {
            if let Some(v) = given(m, &p) {
                flags.set(p.field, v, Origin::Flag(dashed(p.flag)));
            }
        }
        Ok(ScenarioArgs {
            preset: m.get_one::<String>("preset").cloned(),
            scenario: m
                .get_many::<PathBuf>("scenario")
                .map(|v| v.cloned().collect())
                .unwrap_or_default(),
            flags,
        })
    }

    fn update_from_arg_matches(&mut self, m: &ArgMatches) -> Result<(), clap::Error> {
        *self = Self::from_arg_matches(m)?;
        Ok(())
    }
}

impl ScenarioArgs {
    /// The flags as a settings layer.
    pub fn flag_layer(&self) -> Settings {
        self.flags.clone()
    }

    /// The scenario files read (outputs must not replace them).
    pub fn inputs(&self) -> Vec<&std::path::Path> {
        self.scenario.iter().map(PathBuf::as_path).collect()
    }

    /// Preset ← scenario files (in order) ← flags.
    pub fn settings(&self) -> Result<Settings, HostError> {
        let mut s = Settings::default();
        if let Some(name) = &self.preset {
            s = s.overlay(presets::load(name)?);
        }
        for path in &self.scenario {
            s = s.overlay(scenario_file::load(path)?);
        }
        Ok(s.overlay(self.flag_layer()))
    }
}
