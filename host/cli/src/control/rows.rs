//! `deg control`'s per-cycle rows, as CSV and as an aligned table, from one list of columns.

use deg_sim::control_run::{ControlTotals, CycleRow, Strategy};

/// One column of the per-cycle rows: its CSV name, its table heading, the table's width and
/// decimals, and its value. The CSV and the table are both written from this one list.
struct Column {
    name: &'static str,
    heading: &'static str,
    width: usize,
    places: usize,
    value: fn(&CycleRow) -> f64,
}

const fn column(
    name: &'static str,
    heading: &'static str,
    width: usize,
    places: usize,
    value: fn(&CycleRow) -> f64,
) -> Column {
    Column {
        name,
        heading,
        width,
        places,
        value,
    }
}

/// The per-cycle columns (counts and flags are exact in an `f64`).
const COLUMNS: [Column; 10] = [
    column("start_s", "start [s]", 11, 3, |r| r.start_s),
    column("duration_s", "length [s]", 11, 3, |r| r.duration_s),
    column("voltage_v", "voltage [V]", 12, 1, |r| r.voltage_v),
    column("min_applied_v", "min applied [V]", 16, 1, |r| {
        r.min_applied_v
    }),
    column("delta_e_j", "ΔE [J]", 10, 5, |r| r.delta_e_j),
    column("max_field_ratio", "E/E_B", 6, 3, |r| r.max_field_ratio),
    column("tension_lost_steps", "lost", 5, 0, |r| {
        r.tension_lost_steps as f64
    }),
    column("predicted_delta_e_j", "predicted ΔE [J]", 17, 5, |r| {
        r.predicted_delta_e_j
    }),
    column("predicted_max_field_ratio", "predicted E/E_B", 16, 3, |r| {
        r.predicted_max_field_ratio
    }),
    column("control_flags", "flags", 6, 0, |r| {
        f64::from(r.control_flags)
    }),
];

/// The rows as CSV: the header of [`COLUMNS`], each cell by `deg_sim::number::row`.
pub(super) fn rows_csv(rows: &[CycleRow]) -> String {
    let names: Vec<&str> = COLUMNS.iter().map(|c| c.name).collect();
    let mut text = names.join(",") + "\n";
    for r in rows {
        text.push_str(&deg_sim::number::row(COLUMNS.iter().map(|c| (c.value)(r))));
        text.push('\n');
    }
    text
}

/// `cells` right-aligned to the columns' widths, one space apart.
fn aligned<'a>(cells: impl Iterator<Item = (&'a Column, String)>) -> String {
    let cells: Vec<String> = cells
        .map(|(c, s)| format!("{s:>w$}", w = c.width))
        .collect();
    cells.join(" ") + "\n"
}

pub(super) fn table(
    strategy: Strategy,
    margin: f64,
    t: &ControlTotals,
    rows: &[CycleRow],
) -> String {
    let mut text = format!(
        "strategy {}: {} cycles, E_in {:.4} J, E_out {:.4} J, ΔE {:.4} J\n\
         max E/E_B {:.4} (rule <= {:.4}), breakdown steps {}, tension lost in {} of {} steps \
         (rule <= {}): {}\n\n",
        strategy.name(),
        t.cycles,
        t.e_in_j,
        t.e_out_j,
        t.delta_e_j,
        t.max_field_ratio,
        ControlTotals::field_ratio_limit(margin),
        t.breakdown_steps,
        t.tension_lost_steps,
        t.steps,
        t.tension_lost_limit(),
        if t.passes(margin) { "passes" } else { "fails" },
    );
    text.push_str(&aligned(COLUMNS.iter().map(|c| (c, c.heading.into()))));
    for r in rows {
        let cell = |c: &Column| deg_sim::number::decimals((c.value)(r), c.places);
        text.push_str(&aligned(COLUMNS.iter().map(|c| (c, cell(c)))));
    }
    text
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row_of(value: f64) -> CycleRow {
        CycleRow {
            start_s: value,
            duration_s: value,
            voltage_v: value,
            min_applied_v: value,
            delta_e_j: value,
            max_field_ratio: value,
            tension_lost_steps: 7,
            stretch_range: (value, value),
            predicted_delta_e_j: value,
            predicted_max_field_ratio: value,
            control_flags: 5,
            lookahead_steps: 0,
        }
    }

    #[test]
    fn csv_writes_very_large_and_very_small_values_in_exponent_form() {
        let text = rows_csv(&[row_of(1.5e300), row_of(-2.5e-300)]);
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(
            lines[0],
            "start_s,duration_s,voltage_v,min_applied_v,delta_e_j,max_field_ratio,\
             tension_lost_steps,predicted_delta_e_j,predicted_max_field_ratio,control_flags"
        );
        let big = "1.5e300";
        let small = "-2.5e-300";
        assert_eq!(
            lines[1],
            format!("{big},{big},{big},{big},{big},{big},7,{big},{big},5")
        );
        assert_eq!(
            lines[2],
            format!("{small},{small},{small},{small},{small},{small},7,{small},{small},5")
        );
        assert_eq!(lines.len(), 3);
    }

    #[test]
    fn table_rows_keep_the_columns_for_very_large_and_very_small_values() {
        let totals = ControlTotals::default();
        let text = table(
            Strategy::Mpc,
            0.6,
            &totals,
            &[row_of(1.5e300), row_of(-2.5e-300)],
        );
        let lines: Vec<&str> = text.lines().skip(3).collect();
        assert_eq!(lines.len(), 3, "{text}");
        // Exponent form past 1e7, at each column's decimals (a cell wider than its column
        // pushes the rest right rather than losing digits).
        assert_eq!(
            lines[1],
            "  1.500e300   1.500e300      1.5e300          1.5e300 1.50000e300 1.500e300     7       1.50000e300        1.500e300      5"
        );
        // A value that rounds to zero prints without a sign, at the column's decimals.
        assert_eq!(
            lines[2],
            "      0.000       0.000          0.0              0.0    0.00000  0.000     7           0.00000            0.000      5"
        );
    }
}
