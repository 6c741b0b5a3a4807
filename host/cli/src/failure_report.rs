//! The failure modes in the reports of `deg cycle`, `deg run`, `deg replay` and `deg compare`
//! (docs/model.md §13): the `"envelope"` object, its table lines, and a warning on stderr for
//! every limit a cycle crossed (the run still completes and says so).

use super::note;
use deg_sim::failure::{CycleEnvelope, ENVELOPE_LABELS};
use deg_sim::record::Sample;
use deg_sim::report::CycleMetrics;
use deg_studies::compare_envelope::EnvelopePair;
use serde::Serialize;
use std::fmt::Write as _;

/// `deg cycle --format json`: the metrics' keys, then `"envelope"`.
#[derive(Serialize)]
pub struct CycleJson<'a> {
    /// The energies (kJ/m³) and η.
    #[serde(flatten)]
    pub metrics: &'a CycleMetrics,
    /// The worst margin of each failure mode over the window, SI.
    pub envelope: CycleEnvelope,
}

/// The worst margins over a window's samples: the states at the ends of its steps (the first
/// sample, at the window's start, ends the previous window's last step and is left out, as in
/// the window's energies and the core's cycle summaries).
pub fn window_envelope(samples: &[Sample]) -> Option<CycleEnvelope> {
    CycleEnvelope::from_samples(samples.get(1..).unwrap_or(&[]))
}

/// Prints a warning for every limit `envelope` crossed, naming `which` cycle.
pub fn warn_crossed(envelope: &CycleEnvelope, which: &str) {
    for w in envelope.warnings(which) {
        note(&format!("warning: {w}"));
    }
}

/// The table lines of an envelope: symbol, meaning, value in the label's unit.
pub fn envelope_lines(s: &mut String, e: &CycleEnvelope) {
    let _ = writeln!(s, "failure margins over the window (docs/model.md §13):");
    for ((symbol, meaning, unit), v) in ENVELOPE_LABELS.iter().zip(e.display_values()) {
        let _ = writeln!(s, "  {symbol:<10} {meaning:<34} {v:>10.4}  {unit}");
    }
    let crossed = e.crossed();
    if !crossed.is_empty() {
        let names: Vec<&str> = crossed.iter().map(|c| c.0).collect();
        let _ = writeln!(s, "  limits crossed: {}", names.join(", "));
    }
}

/// `deg compare`'s table of the failure margins: per compared cycle, core, reference and their
/// relative difference, in the labels' units.
pub fn pair_lines(s: &mut String, pairs: &[EnvelopePair]) {
    for p in pairs {
        let _ = writeln!(
            s,
            "\nfailure margins of the cycle [{}, {}] s (docs/model.md §13):",
            deg_sim::number::derived(p.window_s.0),
            deg_sim::number::derived(p.window_s.1)
        );
        let _ = writeln!(
            s,
            "  {:<10} {:>12} {:>12} {:>10}  unit",
            "quantity", "core", "reference", "rel. diff"
        );
        let rows = ENVELOPE_LABELS
            .iter()
            .zip(p.core.display_values())
            .zip(p.reference.display_values())
            .zip(p.rel_err.0);
        for ((((symbol, _, unit), c), r), e) in rows {
            let _ = writeln!(s, "  {symbol:<10} {c:>12.5} {r:>12.5} {e:>10.2e}  {unit}");
        }
    }
}
