//! `--plot PREFIX` gives every figure of a run its own pair of files, whatever dots the prefix
//! holds.

use deg_plot::plot::target_paths;
use std::collections::HashSet;

const FIGURES: [&str; 3] = ["timeseries", "stress-loop", "charge-loop"];

fn names(prefix: &std::path::Path) -> Vec<String> {
    FIGURES
        .iter()
        .flat_map(|f| {
            let (svg, png) = target_paths(prefix, f).unwrap();
            [svg, png]
        })
        .map(|p| p.file_name().unwrap().to_string_lossy().into_owned())
        .collect()
}

#[test]
fn a_prefix_with_an_image_extension_gets_distinct_names() {
    let dir = tempfile::tempdir().unwrap();
    let got = names(&dir.path().join("fig.png"));
    assert_eq!(got[0], "fig-timeseries.svg");
    assert_eq!(got[1], "fig-timeseries.png");
    assert_eq!(got[5], "fig-charge-loop.png");
    assert_eq!(got.iter().collect::<HashSet<_>>().len(), 6, "{got:?}");
    let got = names(&dir.path().join("fig.SVG"));
    assert_eq!(got[2], "fig-stress-loop.svg");
}

#[test]
fn other_dots_stay_in_the_prefix() {
    let dir = tempfile::tempdir().unwrap();
    for prefix in ["inner.csv", "run.v2", "a.b.c"] {
        let got = names(&dir.path().join(prefix));
        assert_eq!(
            got.iter().collect::<HashSet<_>>().len(),
            6,
            "{prefix}: {got:?}"
        );
        assert_eq!(got[0], format!("{prefix}-timeseries.svg"));
    }
}

#[test]
fn a_directory_holds_the_figure_names() {
    let dir = tempfile::tempdir().unwrap();
    let sub = dir.path().join("figs.d/");
    let got = names(&sub);
    assert_eq!(got[0], "timeseries.svg");
    assert!(sub.is_dir());
}
