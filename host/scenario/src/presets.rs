//! Built-in presets: the paper's cases, one per row of its tables (docs/model.md §8). They are the
//! files of the repository's `scenarios/` folder, embedded at build time, so that
//! `--preset NAME` and `--scenario scenarios/NAME.toml` always mean the same thing.

use crate::scenario_file::{self, SourceKind};
use crate::settings::Settings;
use deg_sim::error::HostError;

/// (name, TOML text) of every preset, in name order.
pub const PRESETS: &[(&str, &str)] = &[
    (
        "amplitude-0.10",
        include_str!("../../../scenarios/amplitude-0.10.toml"),
    ),
    (
        "amplitude-0.25",
        include_str!("../../../scenarios/amplitude-0.25.toml"),
    ),
    (
        "amplitude-0.50",
        include_str!("../../../scenarios/amplitude-0.50.toml"),
    ),
    (
        "cycle-hyp-0.1hz",
        include_str!("../../../scenarios/cycle-hyp-0.1hz.toml"),
    ),
    (
        "cycle-hyp-1hz",
        include_str!("../../../scenarios/cycle-hyp-1hz.toml"),
    ),
    (
        "cycle-vc-0.1hz",
        include_str!("../../../scenarios/cycle-vc-0.1hz.toml"),
    ),
    (
        "cycle-vc-1hz",
        include_str!("../../../scenarios/cycle-vc-1hz.toml"),
    ),
    (
        "cycle-ve-0.1hz",
        include_str!("../../../scenarios/cycle-ve-0.1hz.toml"),
    ),
    (
        "cycle-ve-1hz",
        include_str!("../../../scenarios/cycle-ve-1hz.toml"),
    ),
    (
        "equal-cap-equibiaxial",
        include_str!("../../../scenarios/equal-cap-equibiaxial.toml"),
    ),
    (
        "equal-cap-uniaxial",
        include_str!("../../../scenarios/equal-cap-uniaxial.toml"),
    ),
    (
        "max-lambda-1.8",
        include_str!("../../../scenarios/max-lambda-1.8.toml"),
    ),
    (
        "max-lambda-2.0",
        include_str!("../../../scenarios/max-lambda-2.0.toml"),
    ),
    (
        "max-lambda-3.0",
        include_str!("../../../scenarios/max-lambda-3.0.toml"),
    ),
    (
        "max-lambda-4.0",
        include_str!("../../../scenarios/max-lambda-4.0.toml"),
    ),
];

/// The settings of preset `name`; a usage error listing the presets if there is none.
pub fn load(name: &str) -> Result<Settings, HostError> {
    match PRESETS.iter().find(|(n, _)| *n == name) {
        Some((n, text)) => scenario_file::parse(text, SourceKind::Preset(n)),
        None => Err(HostError::Usage(format!(
            "--preset: no preset `{name}`{}; the presets are: {} (see `deg presets`)",
            scenario_file::did_you_mean(name, &names()),
            names().join(", ")
        ))),
    }
}

/// The preset names.
pub fn names() -> Vec<&'static str> {
    PRESETS.iter().map(|(n, _)| *n).collect()
}

/// The `description` of a preset.
pub fn description(name: &str) -> Option<String> {
    load(name).ok()?.description.map(|d| d.value)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::{resolve, DriveKind};

    #[test]
    fn every_preset_parses_and_resolves() {
        for (name, _) in PRESETS {
            let s = load(name).unwrap_or_else(|e| panic!("{name}: {e}"));
            resolve(&s, DriveKind::Cosine).unwrap_or_else(|e| panic!("{name}: {e}"));
            assert!(s.published.is_some(), "{name} has its published numbers");
        }
        assert_eq!(PRESETS.len(), 15);
    }

    #[test]
    fn unknown_preset_lists_the_names() {
        let e = load("nope").unwrap_err();
        assert_eq!(e.exit_code(), 2);
        assert!(e.to_string().contains("cycle-vc-1hz"));
    }
}
