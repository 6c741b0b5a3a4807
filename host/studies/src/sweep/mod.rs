//! Many cases at once: one cycle's metrics for every point of a grid over one or two
//! parameters, computed in parallel (rayon) with a progress bar.
//!
//! Each point is an ordinary `deg cycle` case: the base settings (defaults ← preset ← files ←
//! flags) with the swept parameters set on top, resolved and checked like a flag, and run on
//! the scenario's engine over its energy window [window_start, window_start + 1/f] (docs/model.md
//! §6–7). The metrics are those of [`CycleMetrics`] (kJ/m³ per V0, η a fraction) plus the
//! smallest in-plane nominal stress over the window, min(S1, S2) in Pa (sampled at every core
//! step of the window; the reference is sampled at the same times).

mod axis_error;
pub mod shard;

pub use axis_error::AxisError;

use deg_scenario::case::Case;
use deg_scenario::preflight;
use deg_scenario::registry::{self, Setting};
use deg_scenario::settings::{Engine, Origin, Settings};
use deg_scenario::si::{si_number, NumberError};
use deg_sim::choice::Choice;
use deg_sim::core::Param as Row;
use deg_sim::error::HostError;
use deg_sim::failure::{CycleEnvelope, ENVELOPE_KEYS};
use deg_sim::number::{number, row};
use deg_sim::progress::Progress;
use deg_sim::report::CycleMetrics;
use rayon::prelude::*;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;

/// A parameter that can be swept: a real setting with one value of the registry
/// ([`registry::is_sweepable`]), named by its flag (or its keyword or scenario key), SI units.
#[derive(Clone, Copy, Debug)]
pub struct Param {
    row: Row<Setting>,
}

impl PartialEq for Param {
    fn eq(&self, other: &Param) -> bool {
        self.row.field == other.row.field
    }
}

impl Eq for Param {}

impl Param {
    /// The sweepable parameter of this setting; `None` if it cannot be swept.
    pub fn of(field: impl Into<Setting>) -> Option<Param> {
        let row = field.into().param()?;
        registry::is_sweepable(&row).then_some(Param { row })
    }

    /// The parameter an axis names (flag, keyword or scenario key, ASCII case ignored).
    pub fn by_name(name: &str) -> Option<Param> {
        registry::sweep_axis(name).map(|row| Param { row })
    }

    /// Every sweepable parameter, in the registry's order.
    pub fn all() -> impl Iterator<Item = Param> {
        registry::all()
            .filter(registry::is_sweepable)
            .map(|row| Param { row })
    }

    /// The setting it varies.
    pub fn setting(self) -> Setting {
        self.row.field
    }

    /// Its registry row.
    pub fn row(self) -> Row<Setting> {
        self.row
    }

    /// The parameter's name on the command line (its flag; the row's `name` is its path in
    /// the model's parameters, which the command line does not use).
    #[allow(clippy::misnamed_getters)]
    pub fn name(self) -> &'static str {
        self.row.flag
    }

    /// The CSV column name (the setting's keyword, with the SI unit: `rext_ohm`).
    pub fn column(self) -> String {
        registry::keyword(&self.row)
    }

    /// Axis label with unit (`Rext [Ω]`).
    pub fn label(self) -> String {
        registry::label(&self.row)
    }

    /// Sets the parameter in `s` to `value`, as if given by the flag `flag` (so that a bad
    /// value is reported at it).
    pub fn apply(self, s: &mut Settings, value: f64, flag: &'static str) {
        s.set(self.row.field, value, Origin::Flag(flag));
    }
}

/// The values of one swept parameter.
#[derive(Clone, Debug, PartialEq)]
pub struct SweepAxis {
    /// Which parameter.
    pub param: Param,
    /// Its values, SI units, in the order given.
    pub values: Vec<f64>,
    /// Spaced logarithmically (drawn on a log axis).
    pub log: bool,
}

impl SweepAxis {
    /// `n` values from `a` to `b`, geometric (`log`, both > 0) or arithmetic.
    pub fn range(param: Param, a: f64, b: f64, n: usize, log: bool) -> Self {
        SweepAxis {
            param,
            values: spaced(a, b, n, log),
            log,
        }
    }
}

/// `n` values from `a` to `b`, geometric (`log`, both > 0) or arithmetic.
pub fn spaced(a: f64, b: f64, n: usize, log: bool) -> Vec<f64> {
    (0..n)
        .map(|k| {
            let t = if n > 1 {
                k as f64 / (n - 1) as f64
            } else {
                0.0
            };
            if log {
                a * (b / a).powf(t)
            } else {
                a + t * (b - a)
            }
        })
        .collect()
}

/// Parses `NAME=START:STOP:N[:log|:lin]` or `NAME=V1,V2,…` (numbers with SI prefixes, e.g.
/// `rext=1M:1T:25:log`, `amplitude=0.1,0.25,0.5`).
pub fn parse_axis(text: &str) -> Result<SweepAxis, AxisError> {
    let names = || Param::all().map(Param::name).collect::<Vec<_>>().join(", ");
    let (name, spec) = text.split_once('=').ok_or_else(|| AxisError::Syntax {
        text: text.into(),
        names: names(),
    })?;
    let param = Param::by_name(name).ok_or_else(|| AxisError::UnknownName {
        name: name.into(),
        names: names(),
    })?;
    if spec.contains(':') {
        let parts: Vec<&str> = spec.split(':').collect();
        if !(3..=4).contains(&parts.len()) {
            return Err(AxisError::RangeParts { spec: spec.into() });
        }
        let a = si_number(parts[0])?;
        let b = si_number(parts[1])?;
        let n: usize = parts[2].trim().parse().map_err(|_| AxisError::PointCount {
            text: parts[2].into(),
        })?;
        if n == 0 || n > 10_000 {
            return Err(AxisError::Points { points: n });
        }
        let log = match parts.get(3).map(|s| s.trim()) {
            None | Some("lin") => false,
            Some("log") => true,
            Some(other) => {
                return Err(AxisError::Spacing {
                    spacing: other.into(),
                })
            }
        };
        if log && !(a > 0.0 && b > 0.0) {
            return Err(AxisError::LogRange { spec: spec.into() });
        }
        Ok(SweepAxis::range(param, a, b, n, log))
    } else {
        let values = spec
            .split(',')
            .map(si_number)
            .collect::<Result<Vec<f64>, NumberError>>()?;
        if values.is_empty() {
            return Err(AxisError::NoValues);
        }
        let log = values.len() > 2
            && values.iter().all(|v| *v > 0.0)
            && values.windows(2).all(|w| w[1] > w[0])
            && {
                let (a, b) = (values[0], values[values.len() - 1]);
                b / a >= 100.0
            };
        Ok(SweepAxis { param, values, log })
    }
}

/// One case's results (SI inside; metrics at the output edge in kJ/m³).
#[derive(Clone, Debug, PartialEq)]
pub struct PointResult {
    /// The window's metrics: kJ/m³ per V0, η a fraction.
    pub metrics: CycleMetrics,
    /// min(S1, S2) over the window, Pa (< 0: wrinkling).
    pub min_stress_pa: f64,
    /// The worst margin of each failure mode over the window (docs/model.md §13), SI.
    pub envelope: CycleEnvelope,
    /// The energy window, s.
    pub window_s: (f64, f64),
    /// The engine that ran it.
    pub engine: Engine,
    /// Warnings (the core's notable status bits).
    pub warnings: Vec<String>,
}

/// Runs one case (`deg cycle` on these settings) and returns its window's metrics and the
/// smallest in-plane stress over the window.
pub fn evaluate(settings: &Settings) -> Result<PointResult, HostError> {
    let case = Case::cosine(settings)?;
    let window = case.window()?;
    let sc = &case.scenario;
    let outcome = case.run_window(&Progress::hidden())?;
    let min_stress_pa = outcome.samples[0]
        .iter()
        .map(|s| s.stress_1_pa.min(s.stress_2_pa))
        .fold(f64::INFINITY, f64::min);
    let envelope = CycleEnvelope::from_samples(outcome.samples[0].get(1..).unwrap_or(&[]))
        .ok_or_else(|| HostError::from(deg_sim::error::InternalError::EmptyWindow))?;
    let metrics = CycleMetrics::from_energies(&outcome.windows[0], sc.spec.volume_m3());
    deg_sim::finite::check_report(
        &(&metrics, &envelope, min_stress_pa),
        "the point's window",
        Some(&sc.spec),
    )?;
    Ok(PointResult {
        metrics,
        min_stress_pa,
        envelope,
        window_s: window.times(case.dt_s()),
        engine: sc.engine,
        warnings: case.warnings(&outcome),
    })
}

/// `f` over `items` in parallel, in order, with a bar of `items.len()` steps labelled `label`.
pub fn par_map<T: Sync, R: Send>(
    items: &[T],
    progress: &Progress,
    label: &'static str,
    f: impl Fn(&T) -> R + Sync,
) -> Vec<R> {
    let done = AtomicU64::new(0);
    progress.start(items.len() as u64, label);
    let out = items
        .par_iter()
        .map(|item| {
            let r = f(item);
            progress.set(done.fetch_add(1, Ordering::Relaxed) + 1);
            r
        })
        .collect();
    progress.finish();
    out
}

/// One grid point of a sweep.
#[derive(Clone, Debug)]
pub struct Point {
    /// The x value (SI).
    pub x: f64,
    /// The y value (SI), if the sweep has a second axis.
    pub y: Option<f64>,
    /// The case's result, or why it failed.
    pub result: Result<PointResult, Arc<HostError>>,
}

/// Runs `base` with every combination of the axes' values (x varies fastest). The base case
/// and the first point are checked before the parallel run, so that a bad setting is a usage
/// error rather than a grid of failures.
pub fn run(
    base: &Settings,
    x: &SweepAxis,
    y: Option<&SweepAxis>,
    progress: &Progress,
) -> Result<Vec<Point>, HostError> {
    run_rows(base, x, y, None, progress)
}

/// The number of points of the grid.
pub fn point_count(x: &SweepAxis, y: Option<&SweepAxis>) -> usize {
    x.values.len() * y.map_or(1, |a| a.values.len())
}

/// [`run`] of the points `rows` only (indices in the order `run` returns them; all if
/// `None`). Every point of the grid is still checked first, so each part of a split sweep
/// fails the same way.
pub fn run_rows(
    base: &Settings,
    x: &SweepAxis,
    y: Option<&SweepAxis>,
    rows: Option<std::ops::Range<usize>>,
    progress: &Progress,
) -> Result<Vec<Point>, HostError> {
    let ys: Vec<Option<f64>> = match y {
        Some(a) => a.values.iter().map(|&v| Some(v)).collect(),
        None => vec![None],
    };
    let points: Vec<(f64, Option<f64>)> = ys
        .iter()
        .flat_map(|&yv| x.values.iter().map(move |&xv| (xv, yv)))
        .collect();
    let settings_of = |&(xv, yv): &(f64, Option<f64>)| {
        let mut s = base.clone();
        x.param.apply(&mut s, xv, "--x");
        if let (Some(a), Some(v)) = (y, yv) {
            a.param.apply(&mut s, v, "--y");
        }
        s
    };
    // Every point must resolve (values in range, windows inside the runs) before anything
    // runs, and the points to run must fit the work limit.
    let mut steps = Vec::with_capacity(points.len());
    for p in &points {
        let case = Case::cosine(&settings_of(p))?;
        case.window()?;
        steps.push(case.cost()?);
    }
    let (points, steps) = match rows {
        Some(r) => (points[r.clone()].to_vec(), &steps[r]),
        None => (points, &steps[..]),
    };
    check_work(
        steps.iter().sum::<f64>() / steps.len().max(1) as f64,
        steps.len(),
    )?;
    let results = par_map(&points, progress, "sweep", |p| {
        evaluate(&settings_of(p)).map_err(Arc::new)
    });
    Ok(points
        .into_iter()
        .zip(results)
        .map(|((x, y), result)| Point { x, y, result })
        .collect())
}

/// A sweep's work, `points` points of `steps_per_point` core steps on average, checked against
/// the limit ([`preflight::check_work`]).
pub fn check_work(steps_per_point: f64, points: usize) -> Result<(), HostError> {
    preflight::check_work(&preflight::Work::runs(
        steps_per_point,
        points as f64,
        format!("the sweep's {points} points"),
        "use fewer points in --x/--y, lower --window-start, or split it with --shard",
    ))
}

deg_sim::choice! {
    /// What a heat map or a column shows.
    #[derive(Clone, Copy, Debug, PartialEq, Eq)]
    pub enum Quantity {
        /// η = ΔE/(E_in + W_mech), in % on the map.
        Eta = "eta",
        /// ΔE = E_out − E_in, kJ/m³.
        DeltaE = "delta-e",
        /// E_in, kJ/m³.
        EIn = "e-in",
        /// E_out, kJ/m³.
        EOut = "e-out",
        /// W_mech, kJ/m³.
        WMech = "w-mech",
        /// E_C, kJ/m³.
        EC = "ec",
        /// D_v (viscous), kJ/m³.
        DViscous = "d-viscous",
        /// D_Ri (leakage), kJ/m³.
        DRi = "d-ri",
        /// D_D (diode), kJ/m³.
        DDiode = "d-diode",
        /// D_Rs (electrodes), kJ/m³.
        DRs = "d-rs",
        /// min(S1, S2) over the window, kPa.
        MinStress = "min-stress",
        /// The largest |true field| over the window, MV/m (docs/model.md §13).
        MaxField = "max_field_v_per_m",
        /// The largest E/E_B over the window (breakdown at 1).
        MaxFieldRatio = "max_field_ratio",
        /// The smallest min(S1, S2) over the window, kPa (the failure report's name).
        MinTension = "min_tension_pa",
        /// The smallest stability margin over the window (pull-in at 0).
        MinStabilityMargin = "min_stability_margin",
        /// The largest λ/λ_R over the window (rupture at 1).
        MaxStretchRatio = "max_stretch_ratio",
    }
}

impl Quantity {
    /// The value to draw (η in %, stress in kPa, energies in kJ/m³).
    pub fn of(self, r: &PointResult) -> f64 {
        let m = &r.metrics;
        match self {
            Quantity::Eta => 100.0 * m.eta,
            Quantity::DeltaE => m.delta_e,
            Quantity::EIn => m.e_in,
            Quantity::EOut => m.e_out,
            Quantity::WMech => m.w_mech,
            Quantity::EC => m.e_c,
            Quantity::DViscous => m.d_viscous,
            Quantity::DRi => m.d_ri,
            Quantity::DDiode => m.d_diode,
            Quantity::DRs => m.d_rs,
            Quantity::MinStress => 1e-3 * r.min_stress_pa,
            Quantity::MaxField => 1e-6 * r.envelope.max_field_v_per_m,
            Quantity::MaxFieldRatio => r.envelope.max_field_ratio,
            Quantity::MinTension => 1e-3 * r.envelope.min_tension_pa,
            Quantity::MinStabilityMargin => r.envelope.min_stability_margin,
            Quantity::MaxStretchRatio => r.envelope.max_stretch_ratio,
        }
    }

    /// Label with unit.
    pub fn label(self) -> &'static str {
        match self {
            Quantity::Eta => "η [%]",
            Quantity::DeltaE => "ΔE/V0 [kJ/m³]",
            Quantity::EIn => "E_in/V0 [kJ/m³]",
            Quantity::EOut => "E_out/V0 [kJ/m³]",
            Quantity::WMech => "W_mech/V0 [kJ/m³]",
            Quantity::EC => "E_C/V0 [kJ/m³]",
            Quantity::DViscous => "D_v/V0 [kJ/m³]",
            Quantity::DRi => "D_Ri/V0 [kJ/m³]",
            Quantity::DDiode => "D_D/V0 [kJ/m³]",
            Quantity::DRs => "D_Rs/V0 [kJ/m³]",
            Quantity::MinStress => "min S [kPa]",
            Quantity::MaxField => "max E [MV/m]",
            Quantity::MaxFieldRatio => "max E/E_B [-]",
            Quantity::MinTension => "min(S1, S2) [kPa]",
            Quantity::MinStabilityMargin => "min stability margin [-]",
            Quantity::MaxStretchRatio => "max λ/λ_R [-]",
        }
    }

    /// The name used in file names.
    pub fn name(self) -> String {
        Choice::name(self).to_string()
    }
}

/// The CSV of a sweep: the swept parameters, the metrics (kJ/m³, η a fraction),
/// min_stress_pa, the window and the engine, and the error of a failed point.
pub fn csv(points: &[Point], x: &SweepAxis, y: Option<&SweepAxis>) -> String {
    use std::fmt::Write as _;
    let mut s = String::new();
    s.push_str(&x.param.column());
    if let Some(a) = y {
        let _ = write!(s, ",{}", a.param.column());
    }
    for k in deg_sim::report::KEYS {
        let _ = write!(s, ",{k}");
    }
    s.push_str(",min_stress_pa");
    for k in ENVELOPE_KEYS {
        let _ = write!(s, ",{k}");
    }
    s.push_str(",window_start_s,window_end_s,engine,error\n");
    for p in points {
        s.push_str(&number(p.x));
        if let Some(v) = p.y {
            let _ = write!(s, ",{}", number(v));
        }
        match &p.result {
            Ok(r) => {
                let _ = write!(s, ",{}", row(r.metrics.values()));
                let engine = match r.engine {
                    Engine::Core => "core",
                    Engine::Reference => "reference",
                };
                let _ = write!(s, ",{}", number(r.min_stress_pa));
                let _ = write!(s, ",{}", row(r.envelope.values()));
                let _ = writeln!(s, ",{},{engine},", row([r.window_s.0, r.window_s.1]));
            }
            Err(e) => {
                for _ in 0..deg_sim::report::KEYS.len() + ENVELOPE_KEYS.len() + 4 {
                    s.push(',');
                }
                let _ = writeln!(s, ",\"{}\"", e.to_string().replace('"', "'"));
            }
        }
    }
    s
}

/// The heat map of `quantity` over a two-parameter sweep.
pub fn heat_map(
    points: &[Point],
    x: &SweepAxis,
    y: &SweepAxis,
    quantity: Quantity,
    title: &str,
) -> deg_plot::heatmap::HeatMap {
    use deg_plot::figure::Axis;
    // Nodes must ascend for the cells and contours: sort the axes' values, look points up.
    let mut xs = x.values.clone();
    xs.sort_by(f64::total_cmp);
    xs.dedup();
    let mut ys = y.values.clone();
    ys.sort_by(f64::total_cmp);
    ys.dedup();
    let value = |xv: f64, yv: f64| {
        points
            .iter()
            .find(|p| p.x == xv && p.y == Some(yv))
            .and_then(|p| p.result.as_ref().ok())
            .map_or(f64::NAN, |r| quantity.of(r))
    };
    let z = ys
        .iter()
        .map(|&yv| xs.iter().map(|&xv| value(xv, yv)).collect())
        .collect();
    let axis = |a: &SweepAxis, v: &[f64]| {
        let r = (v[0], v[v.len() - 1]);
        if a.log {
            Axis::log(&a.param.label(), r)
        } else {
            Axis::linear(&a.param.label(), r)
        }
    };
    deg_plot::heatmap::HeatMap {
        title: title.into(),
        x: axis(x, &xs),
        y: axis(y, &ys),
        xs,
        ys,
        z,
        z_label: quantity.label().into(),
        color_range: None,
        levels: None,
        size: (950, 700),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use deg_scenario::settings::{ParamField, RunField};

    #[test]
    fn axes_parse() {
        let a = parse_axis("rext=1M:1T:7:log").unwrap();
        assert_eq!(a.param, Param::of(ParamField::CircuitRext).unwrap());
        assert!(a.log);
        assert_eq!(a.values.len(), 7);
        assert!((a.values[3] - 1e9).abs() < 1e-3);
        let b = parse_axis("amplitude=0.1,0.25,0.5").unwrap();
        assert_eq!(b.values, vec![0.1, 0.25, 0.5]);
        assert!(!b.log);
        let c = parse_axis("lambda-o=1.8:4:12").unwrap();
        assert!(!c.log && (c.values[11] - 4.0).abs() < 1e-12);
        assert!(parse_axis("speed=1:2:3")
            .unwrap_err()
            .to_string()
            .contains("frequency"));
        assert!(parse_axis("rext=0:1G:3:log").is_err());
        assert!(parse_axis("rext=1:2").is_err());
        assert!(parse_axis("frequency").is_err());
    }

    #[test]
    fn a_small_sweep_runs_in_parallel_and_writes_csv() {
        let base = Settings::default()
            .with(
                RunField::StepsPerCycle,
                100u32,
                Origin::Flag("--steps-per-cycle"),
            )
            .with(RunField::WindowStart, 5.0, Origin::Flag("--window-start"));
        let x = parse_axis("frequency=1,2").unwrap();
        let y = parse_axis("rext=0.1G,1G").unwrap();
        let points = run(&base, &x, Some(&y), &Progress::hidden()).unwrap();
        assert_eq!(points.len(), 4);
        assert_eq!((points[1].x, points[1].y), (2.0, Some(1e8)));
        for p in &points {
            let r = p.result.as_ref().unwrap();
            assert!(r.metrics.e_out > 0.0 && r.min_stress_pa.is_finite());
        }
        let text = csv(&points, &x, Some(&y));
        assert_eq!(text.lines().count(), 5);
        assert!(text.starts_with("frequency_hz,rext_ohm,e_in,"));
        let map = heat_map(&points, &x, &y, Quantity::Eta, "t");
        assert_eq!(map.z.len(), 2);
        assert!(map.z[1][0].is_finite());
    }

    #[test]
    fn a_bad_value_is_a_usage_error_at_the_axis() {
        let x = parse_axis("rext=-1,1G").unwrap();
        let e = run(&Settings::default(), &x, None, &Progress::hidden()).unwrap_err();
        assert_eq!(e.exit_code(), 2, "{e}");
        assert!(e.to_string().contains("--x"), "{e}");
    }
}
