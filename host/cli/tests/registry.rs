//! The parameter registry is complete: every setting of the model (deg-core's `PARAMS`) and of
//! the drive and run (`RUN_PARAMS`) has its command-line flag, with its unit and range in the
//! help, its scenario key, its keyword (Python, sweep CSV columns; unique), and, where it is a
//! real with one value, a sweep axis; a value given any of these ways reaches the model's
//! field, and a value outside the registry's range is refused naming the flag or the file
//! position and the range. The table in docs/cli.md is the one the registry generates.
use clap::{Args, Command, FromArgMatches};
use deg_core::{Choice, Kind, ParamField, Params, Range, Shape, PARAMS};
use deg_host::args::ScenarioArgs;
use deg_scenario::registry::{all, by_keyword, keyword, markdown_table, Setting, RUN_PARAMS};
use deg_scenario::scenario::{resolve, DriveKind, Scenario};
use deg_scenario::scenario_file::{parse, SourceKind};
use deg_scenario::settings::Settings;
use deg_sim::HostError;
use deg_studies::sweep::{parse_axis, Param};
use std::path::Path;

mod support;

fn command() -> Command {
    ScenarioArgs::augment_args(Command::new("deg"))
}

fn from_flags(args: &[String]) -> Result<Scenario, HostError> {
    let argv = std::iter::once("deg".to_string()).chain(args.iter().cloned());
    let m = command().try_get_matches_from(argv).expect("flags parse");
    let a = ScenarioArgs::from_arg_matches(&m).expect("flags map");
    resolve(&a.flag_layer(), DriveKind::Cosine)
}

fn from_file(text: &str) -> Result<Scenario, HostError> {
    let s = parse(text, SourceKind::File(Path::new("s.toml")))?;
    resolve(&s, DriveKind::Cosine)
}

/// The paper's VE model for the electrostrictive coefficients, VC for everything else.
fn base(field: ParamField) -> &'static str {
    match field {
        ParamField::PermittivityA | ParamField::PermittivityAlpha => "ve",
        _ => "vc",
    }
}

fn params(sc: &Scenario) -> Params<f64, 1> {
    sc.spec.to_params().expect("one branch")
}

/// A value outside `range`, if it has a finite bound.
fn outside(range: &Range) -> Option<f64> {
    use deg_core::Bound::*;
    match (range.lo, range.hi) {
        (_, Inclusive(hi) | Exclusive(hi)) => Some(2.0 * hi),
        (Inclusive(lo) | Exclusive(lo), Unbounded) => Some(lo - 1.0),
        (Unbounded, Unbounded) => None,
    }
}

#[test]
fn every_setting_has_a_flag_with_its_unit_and_a_scenario_key() {
    let cmd = command();
    let mut missing: Vec<String> = Vec::new();
    for p in all() {
        let arg = cmd
            .get_arguments()
            .find(|a| a.get_long() == Some(p.flag))
            .unwrap_or_else(|| panic!("{}: no flag --{}", p.key, p.flag));
        let help = arg.get_help().map(|h| h.to_string()).unwrap_or_default();
        if !p.unit.is_empty() && !help.contains(&format!("[{}]", p.unit)) {
            missing.push(format!("--{} [{}]: {help}", p.flag, p.unit));
        }
        if let Some(range) = p.range() {
            if !help.contains(range.expected) {
                missing.push(format!("--{} ({}): {help}", p.flag, range.expected));
            }
        }
        // The key is known to the scenario format: a wrong-typed value is reported at it, not
        // as an unknown key.
        let (table, leaf) = (p.table(), p.leaf_key());
        let text = if table.is_empty() {
            format!("{leaf} = {{}}\n")
        } else {
            format!("[{table}]\n{leaf} = {{}}\n")
        };
        let e = parse(&text, SourceKind::File(Path::new("s.toml"))).unwrap_err();
        assert!(!e.to_string().contains("unknown field"), "{}: {e}", p.key);
    }
    assert!(
        missing.is_empty(),
        "helps without their unit or range:\n{}",
        missing.join("\n")
    );
}

#[test]
fn every_model_value_reaches_its_field_by_flag_and_by_key() {
    for p in PARAMS {
        let model = base(p.field);
        match p.kind {
            Kind::Real {
                default,
                range,
                shape,
            } => {
                let values: Vec<f64> = default.iter().map(|d| d * 1.25).collect();
                let text: Vec<String> = values.iter().map(|v| format!("{v:e}")).collect();
                let list = !matches!(shape, Shape::Scalar);
                let flag = [
                    format!("--model={model}"),
                    format!("--{}={}", p.flag, text.join(",")),
                ];
                let toml_value = if list {
                    format!("[{}]", text.join(", "))
                } else {
                    text[0].clone()
                };
                let file = format!(
                    "model = \"{model}\"\n[{}]\n{} = {toml_value}\n",
                    p.table(),
                    p.leaf_key()
                );
                for sc in [from_flags(&flag), from_file(&file)] {
                    let got = params(&sc.unwrap_or_else(|e| panic!("{}: {e}", p.key)));
                    for (i, v) in values.iter().enumerate() {
                        assert_eq!(got.real(p.field, i), Some(*v), "{}[{i}]", p.key);
                    }
                }
                out_of_range_is_refused(p, model, &range, list);
            }
            Kind::Choice { names, .. } => {
                for name in names {
                    let by_flag = from_flags(&[format!("--{}={name}", p.flag)]).unwrap();
                    let file = if p.table().is_empty() {
                        format!("{} = \"{name}\"\n", p.leaf_key())
                    } else {
                        format!("[{}]\n{} = \"{name}\"\n", p.table(), p.leaf_key())
                    };
                    let by_key = from_file(&file).unwrap();
                    for sc in [by_flag, by_key] {
                        let got = match p.field {
                            ParamField::Model => Some(sc.model.name()),
                            _ => params_any(&sc).choice(p.field),
                        };
                        assert_eq!(got, Some(*name), "{}", p.key);
                    }
                }
            }
            Kind::Count { .. } => panic!("{}: the model has no count", p.key),
        }
    }
}

/// A value of the real row `p` outside its `range` is refused: by flag naming the flag and the
/// range, in a file at its line with the range.
fn out_of_range_is_refused(
    p: &deg_core::Param<ParamField>,
    model: &str,
    range: &Range,
    list: bool,
) {
    let Some(bad) = outside(range) else { return };
    let e = from_flags(&[format!("--model={model}"), format!("--{}={bad:e}", p.flag)])
        .unwrap_err()
        .to_string();
    assert!(e.contains(&format!("--{}", p.flag)), "{e}");
    assert!(e.contains(range.expected), "{e}");
    let bad_file = format!(
        "[{}]\n{} = {}\n",
        p.table(),
        p.leaf_key(),
        if list {
            format!("[{bad:e}]")
        } else {
            format!("{bad:e}")
        }
    );
    let e = from_file(&bad_file).unwrap_err().to_string();
    assert!(e.starts_with("s.toml:2:"), "{e}");
    assert!(e.contains(range.expected), "{e}");
}

/// The parameters whatever the branch count (the base model HYP has none).
fn params_any(sc: &Scenario) -> Params<f64, 0> {
    let mut spec = sc.spec.clone();
    spec.branches.clear();
    spec.to_params().expect("no branch")
}

#[test]
fn run_settings_out_of_range_are_refused_with_the_registry_range() {
    for p in RUN_PARAMS {
        let Kind::Real { range, .. } = p.kind else {
            continue;
        };
        let Some(bad) = outside(&range) else { continue };
        let e = from_flags(&[format!("--{}={bad:e}", p.flag)])
            .unwrap_err()
            .to_string();
        assert!(
            e.contains(&format!("--{}", p.flag)) && e.contains(range.expected),
            "{e}"
        );
    }
    let _ = deg_sim::engine::Engine::NAMES;
}

#[test]
fn docs_cli_table_is_generated_from_the_registry() {
    support::generated_section(
        "docs/cli.md",
        "registry",
        &markdown_table(),
        "DEG_UPDATE_DOCS=1 cargo test --release -p deg-host --test registry",
    );
}

#[test]
fn every_setting_has_one_keyword_by_one_rule() {
    let mut seen = std::collections::HashMap::new();
    for p in all() {
        let k = keyword(&p);
        assert!(
            k.chars()
                .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_')
                && !k.starts_with(|c: char| c.is_ascii_digit()),
            "{}: `{k}` is not a Python identifier",
            p.key
        );
        if let Some(other) = seen.insert(k.clone(), p.key) {
            panic!("keyword `{k}` of both {other} and {}", p.key);
        }
        assert_eq!(by_keyword(&k).map(|q| q.field), Some(p.field), "{k}");
    }
    // The rule on the cases it decides: the key's last segment spells the flag (and adds the
    // unit), or it does not and the flag gives the keyword.
    let of = |key: &str| keyword(&all().find(|p| p.key == key).unwrap());
    assert_eq!(of("circuit.rext_ohm"), "rext_ohm");
    assert_eq!(of("drive.lambda_o"), "lambda_o");
    assert_eq!(of("options.cycle_hysteresis"), "cycle_hysteresis");
    assert_eq!(of("permittivity.relative"), "eps_r");
    assert_eq!(of("permittivity.preset"), "permittivity");
}

/// A value inside the range of a real row: its default, or a point of the range.
fn inside(p: &deg_core::Param<Setting>) -> Option<f64> {
    let Kind::Real {
        default,
        range,
        shape: Shape::Scalar,
    } = p.kind
    else {
        return None;
    };
    let v = default.first().map_or(1.5, |d| d * 1.25);
    Some(if range.contains(v) { v } else { default[0] })
}

#[test]
fn every_real_scalar_is_a_sweep_axis_that_reaches_its_field() {
    let mut axes = 0;
    for p in all() {
        let scalar = matches!(
            p.kind,
            Kind::Real {
                shape: Shape::Scalar,
                ..
            }
        );
        let Some(v) = inside(&p) else {
            assert!(Param::of(p.field).is_none(), "{} is not a scalar", p.key);
            assert!(!scalar);
            continue;
        };
        axes += 1;
        for name in [p.flag.to_string(), keyword(&p), p.key.to_string()] {
            let axis = parse_axis(&format!("{name}={v:e}")).unwrap_or_else(|e| panic!("{e}"));
            assert_eq!(axis.param.setting(), p.field, "{name}");
            assert_eq!(axis.param.column(), keyword(&p), "{name}");
            assert!(
                axis.param.label().ends_with(&format!("[{}]", p.unit)),
                "{name}"
            );
        }
        // The axis sets the same setting as the flag does.
        let axis = Param::of(p.field).unwrap();
        let mut by_axis = Settings::default();
        axis.apply(&mut by_axis, v, "--x");
        let by_flag = from_flags(&[format!("--{}={v:e}", p.flag)]).map(|_| ());
        let got = by_axis.real(p.field).map(|s| s.value);
        assert_eq!(got, Some(v), "{}", p.key);
        if let Setting::Model(field) = p.field {
            let sc = resolve(&by_axis, DriveKind::Cosine);
            match (sc, by_flag) {
                (Ok(sc), Ok(())) => {
                    assert_eq!(params_any(&sc).real(field, 0), Some(v), "{}", p.key)
                }
                (Err(a), Err(b)) => assert_eq!(
                    a.to_string().replace("--x", &format!("--{}", p.flag)),
                    b.to_string()
                ),
                (a, b) => panic!("{}: by axis {:?}, by flag {:?}", p.key, a.err(), b.err()),
            }
        }
    }
    assert!(axes >= 16, "the sixteen axes of before, at least: {axes}");
}
