//! The envelope and a cycle in one figure (deg-plot's panels): the stretch–voltage plane and
//! the charge–voltage plane per reference area and thickness.

use super::{CyclePath, EnvelopeRegion};
use deg_plot::figure::{Line, LineChart, Panels, Stroke, COLORS};

/// The figure: left λ against Φ (kV), right D̃ (mC/m²) against Ẽ (MV/m); the region's outline
/// and, where given, the cycle, labelled `cycle_label`.
pub fn figure(title: &str, region: &EnvelopeRegion, cycle: Option<(&CyclePath, &str)>) -> Panels {
    let outline = |points: Vec<(f64, f64)>, sx: f64, sy: f64| Line {
        label: "envelope (quasi-static)".into(),
        points: points.into_iter().map(|(x, y)| (x * sx, y * sy)).collect(),
        color: COLORS[0],
        stroke: Stroke::Solid,
        markers: false,
    };
    let path = |f: &dyn Fn(&super::PathPoint) -> (f64, f64)| {
        cycle.map(|(c, label)| Line {
            label: label.to_string(),
            points: c.points.iter().map(f).collect(),
            color: COLORS[1],
            stroke: Stroke::Dashed,
            markers: false,
        })
    };
    let mut left = vec![outline(region.stretch_voltage_outline(), 1.0, 1e-3)];
    left.extend(path(&|p| (p.stretch, p.voltage_v * 1e-3)));
    let mut right = vec![outline(region.charge_field_outline(), 1e3, 1e-6)];
    right.extend(path(&|p| {
        (
            p.nominal_charge_c_per_m2 * 1e3,
            p.nominal_field_v_per_m * 1e-6,
        )
    }));
    Panels {
        title: title.to_string(),
        charts: vec![
            LineChart::fitted(
                "stretch–voltage plane",
                "λ [–]",
                false,
                "Φ [kV]",
                false,
                left,
            ),
            LineChart::fitted(
                "nominal charge–field plane",
                "D̃ = Q/L0² [mC/m²]",
                false,
                "Ẽ = Φ/H0 [MV/m]",
                false,
                right,
            ),
        ],
        grid: (1, 2),
        size: (1400, 650),
    }
}
