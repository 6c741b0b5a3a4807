//! docs/cli.md's "Limits before work" table is the one preflight generates from its limits.

mod support;

#[test]
fn docs_cli_limits_table_is_generated_from_the_limits() {
    support::generated_section(
        "docs/cli.md",
        "limits",
        &deg_scenario::preflight::limits_table(),
        "DEG_UPDATE_DOCS=1 cargo test --release -p deg-host --test limits_table",
    );
}
