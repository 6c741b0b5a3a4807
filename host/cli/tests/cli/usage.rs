//! `--help`, usage errors and the list of presets.

use crate::{files_in, ok, repo, status};

#[test]
fn help_states_units_defaults_and_commands() {
    let top = ok(&["--help"]);
    for c in ["run", "cycle", "replay", "compare", "presets", "calibrate"] {
        assert!(top.contains(c), "{c} in deg --help");
    }
    let cycle = ok(&["cycle", "--help"]);
    for unit in ["[Ω]", "[Hz]", "[V]", "[s]", "[Pa]", "kJ/m³"] {
        assert!(cycle.contains(unit), "{unit} in deg cycle --help");
    }
    assert!(
        cycle.contains("default: shockley"),
        "the default diode law is stated"
    );
    assert!(ok(&["replay", "--help"]).contains("PCHIP"));
}

#[test]
fn usage_errors_exit_2() {
    let (code, _) = status(&["cycle", "--no-such-flag"]);
    assert_eq!(code, 2);
    let (code, err) = status(&["cycle", "--rext", "-5"]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("--rext") && err.contains("circuit.rext_ohm"),
        "{err}"
    );
    let (code, err) = status(&["cycle", "--frequency", "fast"]);
    assert_eq!(code, 2, "{err}");
    let (code, _) = status(&["cycle", "--dt", "1m", "--steps-per-cycle", "100"]);
    assert_eq!(code, 2);
    let (code, err) = status(&["cycle", "--duration", "100"]);
    assert_eq!(code, 2, "window after the run: {err}");
    let (code, err) = status(&["cycle", "--preset", "no-such-case"]);
    assert_eq!(code, 2);
    assert!(err.contains("cycle-vc-1hz"), "lists the presets: {err}");
}

#[test]
fn presets_are_listed() {
    let text = ok(&["presets"]);
    assert_eq!(
        text.lines().filter(|l| l.starts_with("  ")).count(),
        files_in(&repo("scenarios")).len()
    );
}
