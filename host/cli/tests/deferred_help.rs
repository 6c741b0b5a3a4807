//! `deg`'s subcommands add their flags only when built (clap's `defer`), after the variant's
//! about is set: a doc comment on an `Args` struct (or on a nested subcommand enum) would then
//! replace the about that `deg --help` lists. This checks that building changes no about.

fn abouts(cmd: &clap::Command) -> Vec<(String, Option<String>, Option<String>)> {
    // Building adds clap's own `help` subcommand.
    cmd.get_subcommands()
        .filter(|s| s.get_name() != "help")
        .map(|s| {
            (
                s.get_name().to_string(),
                s.get_about().map(|a| a.to_string()),
                s.get_long_about().map(|a| a.to_string()),
            )
        })
        .collect()
}

#[test]
fn building_a_subcommand_keeps_the_about_deg_help_lists() {
    let listed = abouts(&deg_host::command());
    let mut built = deg_host::command();
    built.build();
    assert_eq!(listed.len(), 12, "{listed:?}");
    assert!(listed.iter().all(|(_, about, _)| about.is_some()));
    assert_eq!(abouts(&built), listed);
}

#[test]
fn parsing_builds_the_named_subcommand_with_its_flags() {
    let m = deg_host::command()
        .try_get_matches_from(["deg", "cycle", "--rext", "1G", "--format", "json"])
        .expect("parses");
    let (name, sub) = m.subcommand().expect("a subcommand");
    assert_eq!(name, "cycle");
    assert!(sub.contains_id("format"));
}
