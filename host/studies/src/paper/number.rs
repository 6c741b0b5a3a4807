//! How the comparison prints its numbers: the aligned text and Markdown tables (readable
//! digits) and the CSV (the shortest text that reads back to the same f64), all through
//! deg's one number formatter ([`deg_sim::number`]).

use deg_sim::number::{decimals, number, significant, trimmed};

/// deg's value for reading: five significant digits, at least three decimals below 100.
pub fn format_value(v: f64) -> String {
    let a = v.abs();
    let places = if a >= 1000.0 {
        1
    } else if a >= 100.0 {
        2
    } else if a >= 10.0 {
        3
    } else {
        4
    };
    decimals(v, places)
}

/// The paper's value for reading: as printed, up to six decimals ("–" for a qualitative
/// statement).
pub fn paper(p: Option<f64>) -> String {
    p.map_or("–".into(), |p| trimmed(p, 6))
}

/// deg's value for reading ("failed" when it is NaN).
pub fn deg(v: f64) -> String {
    if v.is_finite() {
        format_value(v)
    } else {
        "failed".into()
    }
}

/// A relative difference for reading, in % with a sign ("–" without one).
pub fn rel_diff(x: Option<f64>) -> String {
    x.filter(|x| x.is_finite()).map_or("–".into(), |x| {
        let d = decimals(100.0 * x, 2);
        let sign = if d.starts_with('-') { "" } else { "+" };
        format!("{sign}{d} %")
    })
}

/// The paper's value in CSV: the shortest text that reads back to the same f64 (empty
/// without one).
pub fn paper_csv(p: Option<f64>) -> String {
    p.map_or(String::new(), number)
}

/// deg's value in CSV: the shortest text that reads back to the same f64.
pub fn deg_csv(v: f64) -> String {
    number(v)
}

/// A relative difference in CSV: seven significant digits (empty without one).
pub fn rel_diff_csv(x: Option<f64>) -> String {
    x.map_or(String::new(), |x| significant(x, 7))
}

/// A resistance in GΩ for a note: 30, 3.16, 1000.
pub fn gohm(r: f64) -> String {
    trimmed(r, 3)
}
