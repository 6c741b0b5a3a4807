//! The scenario file reader's unit tests.

use super::*;
use crate::settings::{DiodeLaw, PaperModel};
use deg_sim::core::ParamField;

fn parse_file(text: &str) -> Result<Settings, HostError> {
    parse(text, SourceKind::File(Path::new("s.toml")))
}

#[test]
fn reads_values_with_their_positions() {
    let s =
        parse_file("model = \"vc\"\n[circuit]\nrext_ohm = 1e9\ndiode = \"no-reverse\"\n").unwrap();
    assert_eq!(
        s.choice::<PaperModel>(ParamField::Model).unwrap().value,
        PaperModel::Vc
    );
    let rext = s.real(ParamField::CircuitRext).unwrap();
    assert_eq!(rext.value, 1e9);
    assert_eq!(
        rext.origin,
        Origin::File {
            path: "s.toml".into(),
            line: 3,
            column: 12
        }
    );
    assert_eq!(
        s.choice::<DiodeLaw>(ParamField::DiodeLaw).unwrap().value,
        DiodeLaw::NoReverse
    );
}

#[test]
fn integers_are_accepted_for_reals() {
    let s = parse_file("[circuit]\nrext_ohm = 100000000\n").unwrap();
    assert_eq!(s.real(ParamField::CircuitRext).unwrap().value, 1e8);
}

#[test]
fn unknown_key_is_an_error_at_its_line() {
    let e = parse_file("[circuit]\nrext_ohm = 1e9\nrextt = 2\n").unwrap_err();
    let m = e.to_string();
    assert!(m.starts_with("s.toml:3:1: unknown field `rextt`"), "{m}");
    assert!(m.contains("rext_ohm"), "lists the expected keys: {m}");
}

#[test]
fn bad_choice_is_an_error_at_the_value() {
    let e = parse_file("\nloading = \"biaxial\"\n").unwrap_err();
    let m = e.to_string();
    assert!(m.starts_with("s.toml:2:11: loading: `biaxial`"), "{m}");
    assert!(m.contains("`equibiaxial` or `uniaxial`"), "{m}");
}

#[test]
fn type_error_names_line_and_column() {
    let e = parse_file("[drive]\nfrequency_hz = \"fast\"\n").unwrap_err();
    let m = e.to_string();
    assert!(m.starts_with("s.toml:2:16:"), "{m}");
    assert!(m.contains("expected"), "{m}");
}

#[test]
fn line_column_counts_characters() {
    assert_eq!(line_column("ab\ncλd", 6), (2, 3));
    assert_eq!(line_column("x", 0), (1, 1));
}
