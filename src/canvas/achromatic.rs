//! The Achromatic light lesson's canvases: the ladder of levels as swatches, the gamma ramps,
//! the table of halftone patterns, and greyscale images and bitmaps for side-by-side results.
//!
//! Every intensity here is linear light, and is sRGB-encoded only when written to the pixmap
//! (the display decodes it again), so a swatch of intensity 0.5 emits half of white's light on
//! an sRGB monitor. Labels are the GUI's: the `*_rect` functions give where each item is, in
//! pixmap pixels.

use tiny_skia::{Pixmap, Rect};

use super::palette::{CanvasStyle, Palette};
use crate::achromatic::gamma::{Ramp, check_crt};
use crate::achromatic::halftone::{Bitmap, GreyImage, check_n, pattern};
use crate::achromatic::levels::Levels;
use crate::colour::rgb::srgb8_from_linear;

/// Largest dot of [`pattern_table`], in pixels.
pub const MAX_CELL_PX: u32 = 64;

/// Room left below each pattern of [`pattern_table`] for the GUI's level label, in pixels.
pub const PATTERN_LABEL_PX: u32 = 16;

/// Sets pixel `i` (row-major) of an opaque pixmap's data to grey `code`.
fn set_grey(data: &mut [u8], i: usize, code: u8) {
    data[4 * i..4 * i + 4].copy_from_slice(&[code, code, code, 255]);
}

/// The first pixmap column of swatch `j` of `k` in a strip `width` pixels wide.
fn swatch_start(k: u32, width: u32, j: u32) -> u32 {
    // Widened so j · width cannot overflow.
    (u64::from(j) * u64::from(width) / u64::from(k)) as u32
}

/// Where swatch `j` of the ladder is in a `width × height` [`ladder`] pixmap; `None` if `j` is
/// not a level or the swatch is narrower than a pixel (k > width).
pub fn swatch_rect(levels: &Levels, width: u32, height: u32, j: u32) -> Option<Rect> {
    let k = levels.k();
    if j >= k {
        return None;
    }
    let (x0, x1) = (swatch_start(k, width, j), swatch_start(k, width, j + 1));
    if x1 == x0 {
        return None;
    }
    Rect::from_xywh(x0 as f32, 0.0, (x1 - x0) as f32, height as f32)
}

/// The `k` levels side by side, darkest on the left, each a swatch of its intensity; a thin
/// gap in the background colour separates swatches at least 8 pixels wide. When `k` exceeds
/// `width` each column shows the level at its centre. `None` for an empty size.
pub fn ladder(levels: &Levels, width: u32, height: u32, style: CanvasStyle) -> Option<Pixmap> {
    let mut pixmap = Pixmap::new(width, height)?;
    let palette = Palette::for_style(style);
    pixmap.fill(palette.background);
    let k = levels.k();
    let separate = width / k >= 8;
    let columns: Vec<Option<u8>> = (0..width)
        .map(|x| {
            // The level whose swatch holds the column's centre.
            let j = ((2 * u64::from(x) + 1) * u64::from(k) / (2 * u64::from(width))) as u32;
            let last_column = swatch_start(k, width, j + 1).saturating_sub(1);
            let gap = separate && x == last_column && j + 1 < k;
            (!gap).then(|| srgb8_from_linear(levels.intensity(j)))
        })
        .collect();
    let data = pixmap.data_mut();
    for y in 0..height as usize {
        for (x, code) in columns.iter().enumerate() {
            if let Some(code) = *code {
                set_grey(data, y * width as usize + x, code);
            }
        }
    }
    Some(pixmap)
}

/// The height of one band of [`ramps`], and the gap between bands, for a pixmap `height` tall.
fn ramp_band(height: u32) -> (u32, u32) {
    let gap = (height / 24).max(2).min(height / 3);
    (height.saturating_sub(2 * gap) / 3, gap)
}

/// Where `ramp`'s band is in a `width × height` [`ramps`] pixmap; `None` if it has no height.
pub fn ramp_rect(ramp: Ramp, width: u32, height: u32) -> Option<Rect> {
    let (band, gap) = ramp_band(height);
    let index = Ramp::ALL.iter().position(|&r| r == ramp)? as u32;
    Rect::from_xywh(
        0.0,
        (index * (band + gap)) as f32,
        width as f32,
        band as f32,
    )
}

/// What `ramp`'s band shows, with the current `γ` and `K` substituted, for the caption beside
/// it (docs/lessons/achromatic.md, "What the three ramps show"). The middle of each band, where
/// it asks for half of white, is worked out as the example.
pub fn ramp_caption(ramp: Ramp, gamma: f64, k_crt: f64) -> String {
    let (g, k) = (crate::num::fixed(gamma, 2), crate::num::fixed(k_crt, 2));
    let mid = crate::num::fixed(100.0 * ramp.displayed(0.5, k_crt, gamma), 0);
    match ramp {
        Ramp::Uncorrected => format!(
            "Uncorrected: V = x, so the CRT emits K·x^γ = {k}·x^{g}; half way that is {mid} % \
             of white: mostly dark."
        ),
        Ramp::Corrected => format!(
            "Corrected: V = (x/K)^(1/γ) = (x/{k})^(1/{g}), so the CRT emits x (at most K); half \
             way {mid} %. Even in light, yet it looks too bright: the eye is not linear."
        ),
        Ramp::Srgb => format!(
            "sRGB: the display emits srgb_decode(x); half way {mid} %, close to x^2.2 in light \
             (here γ = {g}), yet it looks even: gamma correction done when the image is stored."
        ),
    }
}

/// Three gradient bands, top to bottom in [`Ramp::ALL`] order, each asking for intensities
/// rising evenly from 0 (left) to 1 (right): the CRT of exponent `gamma` and constant `k_crt`
/// driven with those values as voltages (uncorrected), the same CRT driven with the corrected
/// voltages `(x/K)^(1/γ)` (an even ramp of light), and the values sent as sRGB codes to an sRGB
/// display. Each column shows the intensity the simulated display emits. `None` for an empty
/// size or an invalid `K` or `γ`.
pub fn ramps(
    gamma: f64,
    k_crt: f64,
    width: u32,
    height: u32,
    style: CanvasStyle,
) -> Option<Pixmap> {
    check_crt(k_crt, gamma).ok()?;
    let mut pixmap = Pixmap::new(width, height)?;
    pixmap.fill(Palette::for_style(style).background);
    let (band, gap) = ramp_band(height);
    let data = pixmap.data_mut();
    for (index, ramp) in Ramp::ALL.into_iter().enumerate() {
        let codes: Vec<u8> = ramp
            .samples(width, k_crt, gamma)
            .into_iter()
            .map(srgb8_from_linear)
            .collect();
        let top = index as u32 * (band + gap);
        for y in top..top + band {
            for (x, &code) in codes.iter().enumerate() {
                set_grey(data, (y * width) as usize + x, code);
            }
        }
    }
    Some(pixmap)
}

/// The layout of [`pattern_table`]: `n + 1` patterns to a row, each `n` dots of `cell_px`
/// square, with a gap of one dot (at least 6 pixels) around and the label room below.
struct PatternLayout {
    n: u32,
    cell_px: u32,
    columns: u32,
    rows: u32,
    gap: u32,
}

impl PatternLayout {
    fn new(n: u32, cell_px: u32) -> Option<PatternLayout> {
        check_n(n).ok()?;
        if !(1..=MAX_CELL_PX).contains(&cell_px) {
            return None;
        }
        let columns = n + 1;
        Some(PatternLayout {
            n,
            cell_px,
            columns,
            rows: (n * n + 1).div_ceil(columns),
            gap: cell_px.max(6),
        })
    }

    fn side(&self) -> u32 {
        self.n * self.cell_px
    }

    fn size(&self) -> (u32, u32) {
        let width = self.columns * (self.side() + self.gap) + self.gap;
        let height = self.rows * (self.side() + self.gap + PATTERN_LABEL_PX) + self.gap;
        (width, height)
    }

    /// The top-left pixel of level `j`'s pattern.
    fn origin(&self, j: u32) -> (u32, u32) {
        let (column, row) = (j % self.columns, j / self.columns);
        (
            self.gap + column * (self.side() + self.gap),
            self.gap + row * (self.side() + self.gap + PATTERN_LABEL_PX),
        )
    }
}

/// Where level `j`'s pattern is in [`pattern_table`]`(n, cell_px, _)`; its label goes in the
/// [`PATTERN_LABEL_PX`] below. `None` for an invalid `n`, `cell_px` or `j`.
pub fn pattern_cell_rect(n: u32, cell_px: u32, j: u32) -> Option<Rect> {
    let layout = PatternLayout::new(n, cell_px)?;
    if j > n * n {
        return None;
    }
    let (x, y) = layout.origin(j);
    let side = layout.side() as f32;
    Rect::from_xywh(x as f32, y as f32, side, side)
}

/// Every level's `n × n` clustered-dot pattern, levels `0 … n²` left to right and top to bottom
/// (`n + 1` to a row), dots `cell_px` pixels square (1 to [`MAX_CELL_PX`]), black ink on white
/// paper, with grid lines between dots when they are at least 6 pixels. `None` for `n` outside
/// 2–8 or an invalid `cell_px`.
pub fn pattern_table(n: u32, cell_px: u32, style: CanvasStyle) -> Option<Pixmap> {
    let layout = PatternLayout::new(n, cell_px)?;
    let (width, height) = layout.size();
    let mut pixmap = Pixmap::new(width, height)?;
    let palette = Palette::for_style(style);
    pixmap.fill(palette.background);
    let grid = palette.grid.to_color_u8();
    let lines = cell_px >= 6;
    let width = width as usize;
    let data = pixmap.data_mut();
    for j in 0..=n * n {
        let dots = pattern(n, j).ok()?;
        let (x0, y0) = layout.origin(j);
        for py in 0..layout.side() {
            for px in 0..layout.side() {
                let i = (y0 + py) as usize * width + (x0 + px) as usize;
                let on_line = lines && (px % cell_px == 0 || py % cell_px == 0);
                if on_line {
                    data[4 * i..4 * i + 4].copy_from_slice(&[
                        grid.red(),
                        grid.green(),
                        grid.blue(),
                        255,
                    ]);
                } else {
                    let dot = dots[((py / cell_px) * n + px / cell_px) as usize];
                    set_grey(data, i, if dot { 0 } else { 255 });
                }
            }
        }
    }
    Some(pixmap)
}

/// The image at one pixmap pixel per image pixel, sRGB-encoded; `None` if its pixel count does
/// not match its size.
pub fn pixmap_from_grey(image: &GreyImage) -> Option<Pixmap> {
    if image.pixels.len() as u64 != u64::from(image.width) * u64::from(image.height) {
        return None;
    }
    let mut pixmap = Pixmap::new(image.width, image.height)?;
    // Quantizing to 1/65535 moves no code by more than a twentieth of a step.
    const STEPS: f32 = 65535.0;
    let codes: Vec<u8> = (0..=65535u32)
        .map(|i| srgb8_from_linear(f64::from(i) / f64::from(STEPS)))
        .collect();
    let data = pixmap.data_mut();
    for (i, &p) in image.pixels.iter().enumerate() {
        // NaN casts to 0 and the clamp keeps the index in range.
        let index = (p.clamp(0.0, 1.0) * STEPS).round() as usize;
        set_grey(data, i, codes[index]);
    }
    Some(pixmap)
}

/// The bitmap at one pixmap pixel per dot: black ink, white paper; `None` if its dot count does
/// not match its size.
pub fn pixmap_from_bitmap(bitmap: &Bitmap) -> Option<Pixmap> {
    if bitmap.ink.len() as u64 != u64::from(bitmap.width) * u64::from(bitmap.height) {
        return None;
    }
    let mut pixmap = Pixmap::new(bitmap.width, bitmap.height)?;
    let data = pixmap.data_mut();
    for (i, &ink) in bitmap.ink.iter().enumerate() {
        set_grey(data, i, if ink { 0 } else { 255 });
    }
    Some(pixmap)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ramp_captions_substitute_gamma_k_and_the_middle() {
        let uncorrected = ramp_caption(Ramp::Uncorrected, 2.2, 1.0);
        assert!(uncorrected.contains("K·x^γ = 1·x^2.2"), "{uncorrected}");
        // 0.5^2.2 = 0.2176.
        assert!(
            uncorrected.contains("that is 22 % of white"),
            "{uncorrected}"
        );
        let corrected = ramp_caption(Ramp::Corrected, 2.5, 0.8);
        assert!(corrected.contains("(x/0.8)^(1/2.5)"), "{corrected}");
        assert!(corrected.contains("way 50 %"), "{corrected}");
        // srgb_decode(0.5) = 0.214.
        assert!(ramp_caption(Ramp::Srgb, 2.2, 1.0).contains("half way 21 %"));
    }

    #[test]
    fn swatches_tile_the_strip() {
        let levels = Levels::try_new(0.02, 5).expect("valid");
        let rects: Vec<Rect> = (0..5)
            .map(|j| swatch_rect(&levels, 100, 10, j).expect("wide enough"))
            .collect();
        assert_eq!(rects[0].left(), 0.0);
        assert_eq!(rects[4].right(), 100.0);
        assert!(rects.windows(2).all(|w| w[0].right() == w[1].left()));
        assert!(swatch_rect(&levels, 100, 10, 5).is_none());
    }

    #[test]
    fn pattern_cells_do_not_overlap_and_fit() {
        for n in 2..=8 {
            let table = pattern_table(n, 4, CanvasStyle::default()).expect("valid");
            let rects: Vec<Rect> = (0..=n * n)
                .map(|j| pattern_cell_rect(n, 4, j).expect("valid"))
                .collect();
            for (a, r) in rects.iter().enumerate() {
                assert!(r.right() <= table.width() as f32 && r.bottom() <= table.height() as f32);
                assert!(rects[a + 1..].iter().all(|s| r.intersect(s).is_none()));
            }
        }
        assert!(pattern_table(9, 4, CanvasStyle::default()).is_none());
        assert!(pattern_table(4, 0, CanvasStyle::default()).is_none());
    }
}
