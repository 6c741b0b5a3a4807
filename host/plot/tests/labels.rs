//! The run's time-series panels name the quantity they draw and draw it in the unit their axis
//! states: the symbol of the axis label appears in the title, and the value drawn is the
//! sample's SI value scaled by the factor of the stated unit.

use deg_plot::plot::TIME_SERIES;
use deg_sim::record::Sample;

/// The factor from SI to a unit written in an axis label.
fn factor(unit: &str) -> f64 {
    match unit {
        "–" => 1.0,
        "kV" => 1e-3,
        "µC" => 1e6,
        "kPa" => 1e-3,
        other => panic!("unit {other} not known to the test"),
    }
}

/// The SI value of a symbol in a sample.
fn si(symbol: &str, s: &Sample) -> f64 {
    match symbol {
        "λ" => s.stretch,
        "φC" => s.phi_c_v,
        "v_N" => s.node_v,
        "Q" => s.charge_c,
        "S1" => s.stress_1_pa,
        other => panic!("symbol {other} not known to the test"),
    }
}

#[test]
fn each_panel_draws_what_its_labels_say() {
    let s = Sample {
        stretch: 3.25,
        phi_c_v: 1234.5,
        node_v: -87.5,
        charge_c: 4.5e-5,
        stress_1_pa: 2.5e4,
        stress_2_pa: -9.0e4,
        ..Sample::default()
    };
    for p in TIME_SERIES {
        let (symbol, unit) = p.label.split_once(" [").expect("label with a unit");
        let unit = unit.strip_suffix(']').expect("unit in brackets");
        assert!(
            p.title.contains(symbol),
            "{}: title without {symbol}",
            p.title
        );
        let want = si(symbol, &s) * factor(unit);
        assert_eq!((p.value)(&s), want, "{}", p.label);
    }
}
