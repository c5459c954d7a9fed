//! The one pseudo-random generator for generated inputs, in the crate, its tests and its benches:
//! the same seed gives the same numbers on every machine, so an input (an accuracy measurement's
//! lines, a bench's, a monkey test's run) is named by its seed. Not for anything that must be
//! unpredictable.

/// SplitMix64 (Steele, Lea and Flood 2014): a tiny, fast, deterministic generator, good enough
/// for test inputs and with no dependency. Every user seeds its own.
#[derive(Clone, Debug)]
pub struct SplitMix64(u64);

impl SplitMix64 {
    /// A generator from `seed`; the same seed gives the same sequence on every machine.
    pub fn new(seed: u64) -> SplitMix64 {
        SplitMix64(seed)
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// A uniform number in `[0, 1)`, with 53 random bits.
    pub fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// A uniform integer in `0..n` (0 when `n` is 0); the bias of the multiply-shift is below
    /// 2⁻³² for the small `n` used here.
    pub fn below(&mut self, n: u32) -> u32 {
        (((self.next_u64() >> 32) * u64::from(n)) >> 32) as u32
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn splitmix_is_the_published_sequence() {
        // The first outputs for seed 0, as in the reference implementation.
        let mut g = SplitMix64::new(0);
        assert_eq!(g.next_u64(), 0xe220_a839_7b1d_cdaf);
        assert_eq!(g.next_u64(), 0x6e78_9e6a_a1b9_65f4);
        let x = SplitMix64::new(7).next_f64();
        assert!((0.0..1.0).contains(&x));
        assert!((0..1000).all(|_| g.below(10) < 10));
    }
}
