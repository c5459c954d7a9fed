//! The last stages of a row: grey, gamma, halftone and the sRGB encoding into the pixmap.
//!
//! The encoder is [`crate::shade::encode`]: the sRGB code is the count of thresholds ≤ x,
//! found from a 1/4096 bucket and one comparison, which gives exactly the f64 path's codes.
//! When no grey, gamma or halftone stage runs, the shading writes sRGB bytes straight into the
//! picture ([`Sink::Encoded`]), with no row of linear colours between.

use glam::DVec3;

use super::counters::Counters;
use super::setup::Lighting;
use crate::achromatic::halftone::{clustered_order, level_boundary};
use crate::error::Error;
use crate::shade::encode::{Encoder, encoder};
use crate::shade::lanes::LANES;
use crate::shade::lighting::luminance;

impl Lighting {
    /// Grey, gamma, halftone and encoding of one band's colours into its RGBA rows.
    pub(super) fn post_process(
        &self,
        r0: i32,
        w: usize,
        colour: &[DVec3],
        rgba: &mut [u8],
        c: &mut Counters,
    ) {
        let encoder = encoder();
        if !self.grey && self.gamma.is_none() && self.halftone.is_none() {
            // Runs of one colour (the background, a flat face) are encoded once.
            let mut last = (DVec3::NAN, [0u8; 4]);
            for (col, px) in colour.iter().zip(rgba.chunks_exact_mut(4)) {
                if *col != last.0 {
                    last = (*col, encoder.rgba(*col));
                }
                px.copy_from_slice(&last.1);
            }
            c.encoded_pixels += colour.len() as u64;
            return;
        }
        for (i, (col, px)) in colour.iter().zip(rgba.chunks_exact_mut(4)).enumerate() {
            let mut v = *col;
            if self.grey {
                c.grey_pixels += 1;
                v = DVec3::splat(luminance(v));
            }
            if let Some(gamma) = self.gamma {
                c.gamma_pixels += 1;
                let e = 1.0 / gamma;
                v = DVec3::new(v.x.powf(e), v.y.powf(e), v.z.powf(e));
            }
            if let Some(thresholds) = &self.halftone {
                c.halftone_pixels += 1;
                let n = self.halftone_n as usize;
                let (x, y) = (i % w, r0 as usize + i / w);
                // In f32, as the Halftoning lesson's images are, so the two agree at ties.
                let white = (v.x as f32) >= thresholds[(y % n) * n + x % n];
                v = DVec3::splat(if white { 1.0 } else { 0.0 });
            }
            c.encoded_pixels += 1;
            px.copy_from_slice(&encoder.rgba(v));
        }
    }
}

/// Where a row's shading writes its pixels: linear colours for grey, gamma and halftone to
/// follow, or, when none of them runs, sRGB bytes at once (no row of colours to write and
/// read back).
pub(super) enum Sink<'a> {
    Linear(&'a mut [DVec3]),
    Encoded(&'a mut [u8], &'static Encoder),
}

impl Sink<'_> {
    /// Pixel `x` is `colour`.
    #[inline]
    pub(super) fn put(&mut self, x: usize, colour: DVec3) {
        match self {
            Sink::Linear(row) => row[x] = colour,
            Sink::Encoded(rgba, encoder) => {
                rgba[x * 4..x * 4 + 4].copy_from_slice(&encoder.rgba(colour));
            }
        }
    }

    /// Pixels `x..x + count` are the first `count` lanes of `colour` (channel by channel).
    #[inline]
    pub(super) fn put_lanes(&mut self, x: usize, count: usize, colour: &[[f32; LANES]; 3]) {
        match self {
            Sink::Linear(row) => {
                for i in 0..count {
                    row[x + i] = DVec3::new(
                        f64::from(colour[0][i]),
                        f64::from(colour[1][i]),
                        f64::from(colour[2][i]),
                    );
                }
            }
            Sink::Encoded(rgba, encoder) => encoder.encode_lanes(colour, count, &mut rgba[x * 4..]),
        }
    }

    /// Pixels `from..to` are `colour`.
    pub(super) fn fill(&mut self, from: usize, to: usize, colour: DVec3) {
        match self {
            Sink::Linear(row) => row[from..to].fill(colour),
            Sink::Encoded(rgba, encoder) => {
                let code = encoder.rgba(colour);
                for px in rgba[from * 4..to * 4].chunks_exact_mut(4) {
                    px.copy_from_slice(&code);
                }
            }
        }
    }
}

/// The clustered-dot thresholds of the Halftoning lesson for an `n × n` cell (row-major): a
/// pixel is white where its intensity reaches its cell's threshold, so ties take the lighter
/// level, exactly as [`crate::achromatic::halftone::halftone`] draws `Method::ClusteredDot`.
pub(super) fn clustered_dot_thresholds(n: u32) -> Result<Vec<f32>, Error> {
    let top = n * n;
    Ok(clustered_order(n)?
        .iter()
        .map(|&rank| level_boundary(n, top - rank - 1))
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::{Output, Scene, preset};
    use crate::shade::render::render;

    #[test]
    fn bilevel_output_is_the_halftone_lessons_clustered_dot() {
        use crate::achromatic::halftone::{GreyImage, Method, N_RANGE, halftone};
        let (w, h) = (24u32, 16u32);
        for n in N_RANGE {
            let levels = (0..=n * n).map(|j| f64::from(level_boundary(n, j)));
            for grey in levels.chain([0.0, 0.37, 1.0]) {
                let scene = Scene {
                    objects: Vec::new(),
                    background: [grey, grey, grey],
                    output: Output::Bilevel { n },
                    ..preset("phong_sphere").unwrap()
                };
                let picture = render(&scene, w, h).unwrap();
                let i = luminance(DVec3::splat(grey)) as f32;
                let image = GreyImage {
                    width: w,
                    height: h,
                    pixels: vec![i; (w * h) as usize],
                };
                let expected = halftone(&image, Method::ClusteredDot, n, &mut |_| true)
                    .unwrap()
                    .unwrap();
                let ink: Vec<bool> = picture
                    .pixmap
                    .pixels()
                    .iter()
                    .map(|p| p.red() == 0)
                    .collect();
                assert_eq!(ink, expected.ink, "n = {n}, grey {grey}");
            }
        }
    }
}
