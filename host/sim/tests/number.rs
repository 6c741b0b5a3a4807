//! The number formatter's rule (deg_sim::number), checked on random values: every text reads
//! back to the same f64, exponents exactly outside the plain range, and rounding removes float
//! noise.

use deg_sim::number::{
    decimals, derived, number, round_significant, significant, trimmed, PLAIN_MAX, PLAIN_MIN,
};
use proptest::prelude::*;

fn finite() -> impl Strategy<Value = f64> {
    prop_oneof![
        any::<f64>().prop_filter("finite", |x| x.is_finite()),
        -1e9..1e9f64,
        -1.0..1.0f64,
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(4000))]

    #[test]
    fn number_reads_back_to_the_same_value(x in finite()) {
        let text = number(x);
        let back: f64 = text.parse().unwrap();
        prop_assert_eq!(back, x, "{}", text);
    }

    #[test]
    fn number_is_no_longer_than_seventeen_digits(x in finite()) {
        let text = number(x);
        let digits = text
            .split('e')
            .next()
            .unwrap()
            .bytes()
            .filter(u8::is_ascii_digit)
            .skip_while(|&b| b == b'0')
            .count();
        prop_assert!(digits <= 17, "{}", text);
        let plain = x == 0.0 || (PLAIN_MIN..PLAIN_MAX).contains(&x.abs());
        prop_assert_eq!(text.contains('e'), !plain, "{}", text);
    }

    #[test]
    fn significant_reads_back_to_the_rounded_value(x in finite(), d in 1usize..=17) {
        let text = significant(x, d);
        let back: f64 = text.parse().unwrap();
        prop_assert_eq!(back, round_significant(x, d));
        if x != 0.0 && back != 0.0 {
            // The decimal rounding is within half a unit of the d-th digit, 0.5·10^(1−d)
            // relative; reading the decimal back rounds once more, to the nearest f64, within
            // ε/2 of |back| (≤ ε of |x|). At d ≥ 16 the second term is not negligible
            // (1.1010952023679945e232 at d = 16: 5.009e-16 against 5e-16).
            let bound = 0.5 * 10f64.powi(1 - d as i32) * (1.0 + 1e-12) + f64::EPSILON;
            prop_assert!(((back - x) / x).abs() <= bound);
        }
        let mantissa = text.split('e').next().unwrap();
        let digits: String = mantissa.chars().filter(char::is_ascii_digit).collect();
        let digits = digits.trim_start_matches('0').trim_end_matches('0').len();
        prop_assert!(digits <= d, "{} has more than {} digits", text, d);
    }

    #[test]
    fn a_product_of_steps_prints_without_noise(steps in 1u32..1000, dt_milli in 1u32..1000) {
        // n × dt whose decimal product has at most six digits: the message reads exactly
        // like that product, without the float noise of the binary one.
        let dt = f64::from(dt_milli) * 1e-3;
        let t = f64::from(steps) * dt;
        let exact = f64::from(steps) * f64::from(dt_milli) / 1000.0;
        prop_assert_eq!(derived(t), number(exact));
    }

    #[test]
    fn decimals_read_back_within_half_a_unit(x in -1e6..1e6f64, places in 0usize..8) {
        let text = decimals(x, places);
        let back: f64 = text.parse().unwrap();
        // Half a unit of the last place, plus the spacing of f64 near x.
        let ulp = f64::EPSILON * x.abs().max(1.0);
        prop_assert!((back - x).abs() <= 0.5 * 10f64.powi(-(places as i32)) + 2.0 * ulp);
        prop_assert!(!text.starts_with("-0") || back != 0.0, "{}", text);
        let trimmed = trimmed(x, places);
        prop_assert_eq!(trimmed.parse::<f64>().unwrap(), back);
    }
}

#[test]
fn the_examples_of_the_rule() {
    assert_eq!(number(0.0), "0");
    assert_eq!(number(-0.0), "0");
    assert_eq!(number(200.5), "200.5");
    assert_eq!(number(0.001), "0.001");
    assert_eq!(number(0.000999), "9.99e-4");
    assert_eq!(number(9_999_999.0), "9999999");
    assert_eq!(number(1e7), "1e7");
    assert_eq!(number(4.5e-8), "4.5e-8");
    assert_eq!(number(-1e300), "-1e300");
    assert_eq!(number(f64::NAN), "NaN");
    assert_eq!(number(f64::INFINITY), "inf");
    assert_eq!(derived(499.0 * 0.01), "4.99");
    assert_eq!(derived(0.1 + 0.2), "0.3");
    assert_eq!(significant(123_456_789.0, 3), "1.23e8");
    assert_eq!(decimals(-0.00001, 4), "0.0000");
    assert_eq!(decimals(1.23456, 2), "1.23");
    assert_eq!(decimals(2.5e9, 2), "2.50e9");
    assert_eq!(trimmed(1.5, 3), "1.5");
    assert_eq!(trimmed(-0.0001, 3), "0");
    assert_eq!(trimmed(2.5e9, 3), "2.5e9");
    assert_eq!(trimmed(100.0, 2), "100");
}

/// The case that showed the read-back's rounding: rounded to 16 digits and read back, it is
/// 5.009e-16 from x, beyond half a unit of the 16th digit (5e-16) and within the bound above.
#[test]
fn sixteen_digits_read_back_within_the_decimal_and_binary_roundings() {
    let x = 1.1010952023679945e232;
    let back: f64 = significant(x, 16).parse().unwrap();
    let error = ((back - x) / x).abs();
    assert!(error > 5e-16, "{error:e}");
    assert!(error <= 5e-16 * (1.0 + 1e-12) + f64::EPSILON, "{error:e}");
}
