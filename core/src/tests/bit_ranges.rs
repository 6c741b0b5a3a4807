//! The range tests on raw bits (`real.rs`, `Shortcuts`) against the floating-point comparisons
//! they replace, at the edges (±0, subnormals, the limits and their neighbours, ±∞, NaN of
//! either sign) and over a sweep of bit patterns, in both precisions.

use crate::real::sealed::Shortcuts;

macro_rules! check_precision {
    ($name:ident, $t:ty, $bits:ty, $sign:expr) => {
        #[test]
        fn $name() {
            let limits: [($t, $t); 4] = [(0.2, 20.0), (1.0e-3, 1.0), (1.0, 1.0e3), (1.0e-9, 1.0e7)];
            let sweep = (0..=<$bits>::MAX).step_by((<$bits>::MAX / 200_003) as usize);
            for (lo, hi) in limits {
                let edges = [
                    0.0,
                    -0.0,
                    <$t>::MIN_POSITIVE / 4.0,
                    -<$t>::MIN_POSITIVE / 4.0,
                    lo,
                    hi,
                    -lo,
                    -hi,
                    <$t>::INFINITY,
                    -<$t>::INFINITY,
                    <$t>::NAN,
                    -<$t>::NAN,
                    <$t>::MAX,
                    <$t>::from_bits(lo.to_bits() - 1),
                    <$t>::from_bits(lo.to_bits() + 1),
                    <$t>::from_bits(hi.to_bits() - 1),
                    <$t>::from_bits(hi.to_bits() + 1),
                    <$t>::from_bits(hi.to_bits() | $sign),
                    <$t>::from_bits(<$bits>::MAX),
                ];
                let swept = sweep.clone().map(<$t>::from_bits);
                for x in edges.into_iter().chain(swept) {
                    assert_eq!(
                        x.positive_at_most(hi),
                        x > 0.0 && x <= hi,
                        "0 < {x:e} <= {hi:e}"
                    );
                    let inside = x >= lo && x <= hi;
                    assert_eq!(
                        x.within_positive(lo, hi),
                        inside,
                        "{lo:e} <= {x:e} <= {hi:e}"
                    );
                    assert_eq!(x.abs_at_most(hi), x.abs() <= hi, "|{x:e}| <= {hi:e}");
                }
            }
        }
    };
}

check_precision!(f32_bit_range_tests_match_the_comparisons, f32, u32, 1 << 31);
check_precision!(f64_bit_range_tests_match_the_comparisons, f64, u64, 1 << 63);

/// The step's bit tests assume what the registry's ranges must keep true: every limit they
/// compare with is positive and finite, and no accepted λ_min exceeds an accepted λ_max.
#[test]
fn the_registry_keeps_the_limits_the_bit_tests_assume() {
    use crate::registry::Bound;
    use crate::ParamField;
    let ends = |field: ParamField| {
        let range = field.range().expect("a real field");
        let (Bound::Inclusive(lo) | Bound::Exclusive(lo)) = range.lo else {
            panic!("{field:?}: no lower end")
        };
        let (Bound::Inclusive(hi) | Bound::Exclusive(hi)) = range.hi else {
            panic!("{field:?}: no upper end")
        };
        (lo, hi)
    };
    for field in [
        ParamField::StretchMin,
        ParamField::StretchMax,
        ParamField::BatteryMax,
        ParamField::DtMax,
    ] {
        let (lo, hi) = ends(field);
        assert!(
            lo > 0.0 && hi.is_finite() && lo <= hi,
            "{field:?}: [{lo}, {hi}]"
        );
    }
    assert!(ends(ParamField::StretchMin).1 <= ends(ParamField::StretchMax).0);
}
