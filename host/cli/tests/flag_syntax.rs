//! The command-line grammar as a user meets it: a negative number is a value for every flag
//! that takes one (its range, not the parser, decides), and --help lists only formats the
//! command writes.

use clap::error::ErrorKind;

/// Every subcommand path of `deg` (`["cycle"]`, `["trace", "waves"]`, …) with its command.
fn leaves(cmd: &clap::Command, path: Vec<String>, out: &mut Vec<(Vec<String>, clap::Command)>) {
    out.push((path.clone(), cmd.clone()));
    for sub in cmd.get_subcommands() {
        let mut p = path.clone();
        p.push(sub.get_name().to_string());
        leaves(sub, p, out);
    }
}

#[test]
fn a_negative_number_is_a_value_for_every_flag_that_takes_one() {
    let mut root = deg_host::command();
    root.build();
    let mut all = Vec::new();
    leaves(&root, Vec::new(), &mut all);
    let mut checked = 0;
    for (path, cmd) in &all {
        for arg in cmd.get_arguments() {
            let (Some(long), true) = (arg.get_long(), arg.get_action().takes_values()) else {
                continue;
            };
            let mut argv = vec!["deg".to_string()];
            argv.extend(path.iter().cloned());
            argv.push(format!("--{long}"));
            argv.push("-1".into());
            if let Err(e) = deg_host::command().try_get_matches_from(&argv) {
                assert_ne!(e.kind(), ErrorKind::UnknownArgument, "{argv:?}: {e}");
            }
            checked += 1;
        }
    }
    // The tree has well over a hundred value flags; a walk that finds few has lost its way.
    assert!(checked > 100, "only {checked} flags checked");
}

#[test]
fn reports_without_rows_list_only_the_formats_they_write() {
    let mut root = deg_host::command();
    root.build();
    for name in ["lambda-max", "envelope"] {
        let sub = root.find_subcommand(name).unwrap();
        let format = sub
            .get_arguments()
            .find(|a| a.get_long() == Some("format"))
            .unwrap();
        let values: Vec<String> = format
            .get_possible_values()
            .iter()
            .map(|v| v.get_name().to_string())
            .collect();
        assert_eq!(values, ["table", "json"], "deg {name}");
        let e = deg_host::command()
            .try_get_matches_from(["deg", name, "--format", "csv"])
            .unwrap_err();
        assert_eq!(e.kind(), ErrorKind::InvalidValue, "deg {name}: {e}");
    }
}
