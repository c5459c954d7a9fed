//! The sRGB encoder of the renderer's last stage: the rounding of
//! [`crate::colour::rgb::srgb8_from_linear`] without a power per pixel, for f64 colours and
//! for the f32 lanes' colours alike.
//!
//! `thresholds[k]` is the linear intensity at which the code steps from `k` to `k + 1`, so the
//! code of `x` is the number of thresholds ≤ `x`. The bucket of `x` is `x·4096` rounded to the
//! nearest whole number, and `start[i]` that count at `(i − ½)/4096`, the bucket's low end.
//! The steepest step of the sRGB curve (12.92 at 0) puts thresholds at least 1/3295 apart,
//! wider than a bucket, so one comparison (no loop, no branch) finishes the count inside it.
//!
//! The rounding is the float adder's: `x·4096 + 1.5·2ⁿ` (n = the mantissa's bits) leaves the
//! whole number in the low bits. Unlike `as`, which saturates one lane at a time, that is
//! arithmetic SIMD does four lanes at once.
//!
//! An f32 compares with each threshold rounded up to f32 (the least f32 at or above it):
//! `x ≥ t` and `x ≥ ⌈t⌉` agree for every f32 `x`, so [`Encoder::encode_lanes`] gives
//! [`Encoder::code`] of each lane exactly, without widening it.

use std::sync::OnceLock;

use glam::DVec3;

use super::lanes::LANES;
use crate::colour::rgb::srgb_decode;

const BUCKETS: usize = 4096;

/// The table of the encoder ([`encoder`] builds it once).
pub struct Encoder {
    /// With `+∞` after the last, so that the comparison needs no bound check of its own.
    thresholds: [f64; 256],
    thresholds_f32: [f32; 256],
    start: [u8; BUCKETS + 1],
}

/// The adder's rounding constant of f64, `1.5·2⁵²`.
const ROUND_F64: f64 = 6_755_399_441_055_744.0;
/// The adder's rounding constant of f32, `1.5·2²³`.
const ROUND_F32: f32 = 12_582_912.0;

impl Encoder {
    /// The sRGB code of linear intensity `x` (below 0 is 0, above 1 is 255, NaN is 0).
    #[inline]
    pub fn code(&self, x: f64) -> u8 {
        // NaN fails the comparison and becomes 0.
        let x = if x > 0.0 { x.min(1.0) } else { 0.0 };
        let bucket = (x * BUCKETS as f64 + ROUND_F64).to_bits() - ROUND_F64.to_bits();
        let code = self.start[bucket as usize];
        code + u8::from(x >= self.thresholds[code as usize])
    }

    /// An opaque pixel of `colour`.
    #[inline]
    pub fn rgba(&self, colour: DVec3) -> [u8; 4] {
        [
            self.code(colour.x),
            self.code(colour.y),
            self.code(colour.z),
            255,
        ]
    }

    /// The opaque pixels of the first `count` lanes of `colour` (channel by channel) into
    /// `rgba`: [`Encoder::code`] of each f32, bit for bit. The clamp and the bucket are worked
    /// out for all lanes at once, the table read one lane at a time.
    #[inline]
    pub fn encode_lanes(&self, colour: &[[f32; LANES]; 3], count: usize, rgba: &mut [u8]) {
        let mut x = [[0.0f32; LANES]; 3];
        let mut bucket = [[0u32; LANES]; 3];
        for k in 0..3 {
            for i in 0..LANES {
                let c = colour[k][i];
                x[k][i] = if c > 0.0 { c.min(1.0) } else { 0.0 };
                bucket[k][i] =
                    (x[k][i] * BUCKETS as f32 + ROUND_F32).to_bits() - ROUND_F32.to_bits();
            }
        }
        for (i, px) in rgba[..count * 4].chunks_exact_mut(4).enumerate() {
            let code = |k: usize| {
                let code = self.start[bucket[k][i] as usize];
                code + u8::from(x[k][i] >= self.thresholds_f32[code as usize])
            };
            px.copy_from_slice(&[code(0), code(1), code(2), 255]);
        }
    }
}

/// The least f32 at or above `t`.
fn f32_at_or_above(t: f64) -> f32 {
    let x = t as f32;
    if f64::from(x) >= t { x } else { x.next_up() }
}

/// The encoder, built on first use.
pub fn encoder() -> &'static Encoder {
    static ENCODER: OnceLock<Encoder> = OnceLock::new();
    ENCODER.get_or_init(|| {
        let thresholds: [f64; 256] = std::array::from_fn(|k| {
            if k < 255 {
                srgb_decode((k as f64 + 0.5) / 255.0)
            } else {
                f64::INFINITY
            }
        });
        let start = std::array::from_fn(|i| {
            let low = (i as f64 - 0.5) / BUCKETS as f64;
            thresholds.partition_point(|&t| t <= low) as u8
        });
        Encoder {
            thresholds,
            thresholds_f32: thresholds.map(f32_at_or_above),
            start,
        }
    })
}

#[cfg(test)]
mod tests {
    use proptest::prelude::*;

    use super::*;
    use crate::colour::rgb::{linear_from_srgb8, srgb8_from_linear};

    /// The f32 path's code of `x`.
    fn code_f32(x: f32) -> u8 {
        let mut px = [0u8; 4];
        let mut colour = [[0.0f32; LANES]; 3];
        colour[0][0] = x;
        encoder().encode_lanes(&colour, 1, &mut px);
        px[0]
    }

    #[test]
    fn the_encoder_is_srgb8_from_linear() {
        let e = encoder();
        for k in 0..=100_000 {
            let x = k as f64 / 100_000.0;
            assert_eq!(e.code(x), srgb8_from_linear(x), "{x}");
        }
        for code in 0..=255u8 {
            assert_eq!(e.code(linear_from_srgb8(code)), code);
        }
        // Either side of every step, and at every bucket's ends and ties, one comparison must
        // count the thresholds ≤ x, in f64 and in f32.
        let count = |x: f64| e.thresholds.partition_point(|&t| t <= x);
        for &t in &e.thresholds[..255] {
            for x in [t, t.next_down(), t.next_up()] {
                assert_eq!(usize::from(e.code(x)), count(x), "{x}");
            }
            let t = t as f32;
            for x in [t, t.next_down(), t.next_up()] {
                assert_eq!(usize::from(code_f32(x)), count(f64::from(x)), "{x}");
            }
        }
        for i in 0..=BUCKETS {
            let edge = (i as f64 - 0.5) / BUCKETS as f64;
            for x in [
                edge,
                edge.next_down(),
                edge.next_up(),
                i as f64 / BUCKETS as f64,
            ] {
                let x = x.clamp(0.0, 1.0);
                assert_eq!(usize::from(e.code(x)), count(x), "{x}");
                let x = x as f32;
                assert_eq!(usize::from(code_f32(x)), count(f64::from(x)), "{x}");
            }
        }
        assert_eq!((e.code(-1.0), e.code(2.0), e.code(f64::NAN)), (0, 255, 0));
        let extremes = [
            -1.0,
            2.0,
            f32::NAN,
            f32::INFINITY,
            f32::NEG_INFINITY,
            f32::MAX,
        ];
        assert_eq!(extremes.map(code_f32), [0, 255, 0, 255, 0, 255]);
    }

    proptest! {
        #[test]
        fn the_f32_lanes_encode_as_the_f64_path(x in -0.5f32..1.5) {
            prop_assert_eq!(code_f32(x), encoder().code(f64::from(x)));
        }
    }
}
