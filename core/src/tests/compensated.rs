//! Compensated summation keeps the digits a plain running sum loses (docs/model.md §9).
use crate::compensated::Compensated;

/// 10⁷ increments of 1e-3 in f32: the plain sum drifts by whole units, the compensated one
/// stays within a few roundings of the exact total 1e4 (the f64 sum of the same f32 terms).
#[test]
fn f32_sum_of_many_small_terms_keeps_its_digits() {
    let term = 1.0e-3f32;
    let n = 10_000_000u32;
    let mut plain = 0.0f32;
    let mut kahan = Compensated::<f32>::new();
    for _ in 0..n {
        plain += term;
        kahan.add(term);
    }
    let exact = term as f64 * n as f64;
    let rel = |x: f32| ((x as f64 - exact) / exact).abs();
    assert!(
        rel(plain) > 1e-2,
        "the plain sum is expected to drift: {plain}"
    );
    assert!(
        rel(kahan.value()) < 2.0 * f32::EPSILON as f64,
        "{}",
        kahan.value()
    );
}

/// merge_signed adds the low part too; negate flips it: (a + b) − b = a to the last bit, and
/// merging −1 times b is merging its negated copy.
#[test]
fn merge_and_negate_are_exact_inverses_on_representable_sums() {
    let mut a = Compensated::<f64>::from_value(1.0);
    a.add(1e-17); // below 1 ulp of 1: kept in the correction only
    let mut b = Compensated::<f64>::new();
    b.add(3.0);
    let mut total = a;
    total.merge_signed(&b, 1.0);
    let mut minus_b = b;
    minus_b.negate();
    let mut via_sign = total;
    total.merge_signed(&minus_b, 1.0);
    via_sign.merge_signed(&b, -1.0);
    assert_eq!(total.value(), a.value());
    assert_eq!(via_sign, total);
    assert_eq!(minus_b.value(), -3.0);
}
