//! Sweep axes: the parameters that can be swept and the values an axis takes, parsed from
//! `--x`/`--y`.

use super::AxisError;
use deg_scenario::registry::{self, Setting};
use deg_scenario::settings::{Origin, Settings};
use deg_scenario::si::{si_number, NumberError};
use deg_sim::core::Param as Row;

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

#[cfg(test)]
mod tests {
    use super::*;
    use deg_scenario::settings::ParamField;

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
}
