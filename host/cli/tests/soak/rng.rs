//! The soak's random source: proptest's ChaCha generator, one stream per case, seeded from the
//! run's seed and the case's index, so that one case replays alone from those two numbers.

use proptest::prelude::Rng as _;
use proptest::test_runner::{RngAlgorithm, TestRng};

/// A seeded generator with the few draws the soak needs, and the case's temper: a tame case
/// draws valid values (mostly), so that the runs get past the checks into the work.
pub struct Rng {
    inner: TestRng,
    /// Draw valid values.
    pub tame: bool,
}

impl Rng {
    /// The stream of case `case` of the run seeded with `seed`.
    pub fn for_case(seed: u64, case: u64) -> Self {
        let mut bytes = [0u8; 32];
        bytes[..8].copy_from_slice(&seed.to_le_bytes());
        bytes[8..16].copy_from_slice(&case.to_le_bytes());
        bytes[16..24].copy_from_slice(b"deg-soak");
        let mut rng = Rng {
            inner: TestRng::from_seed(RngAlgorithm::ChaCha, &bytes),
            tame: false,
        };
        rng.tame = rng.percent(45);
        rng
    }

    /// A whole number in `0..n` (`n` > 0).
    pub fn below(&mut self, n: usize) -> usize {
        (self.inner.next_u64() % n as u64) as usize
    }

    /// True with probability `percent` / 100.
    pub fn percent(&mut self, percent: u32) -> bool {
        self.below(100) < percent as usize
    }

    /// One element of `items` (not empty).
    pub fn pick<'a, T>(&mut self, items: &'a [T]) -> &'a T {
        &items[self.below(items.len())]
    }

    /// A number uniform in [0, 1).
    pub fn unit(&mut self) -> f64 {
        (self.inner.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// A number uniform in [lo, hi).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }
}
