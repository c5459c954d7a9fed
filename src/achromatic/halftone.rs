//! Halftoning (notes §5.1, "Dithering"): showing greys on a device that prints only black dots,
//! by choosing which dots to ink so that, blurred by the eye, the area looks grey.
//!
//! Four methods, all producing a [`Bitmap`] of the image's size:
//!
//! - **Threshold**: a dot is white where the intensity is at least ½. Two levels; the baseline.
//! - **Ordered dither** with an `n × n` matrix of ranks `o = 0 … n²−1` tiled over the image: the
//!   dot with rank `o` is black while the intensity is below the boundary between levels
//!   `n² − o − 1` and `n² − o`, so a flat grey `j/n²` inks exactly `n² − j` dots of every cell
//!   and leaves `j` white: `n²+1` levels, each reproduced exactly (the notes' claim). The
//!   clustered-dot matrix ([`clustered_order`]) grows one black dot from the cell centre, as
//!   printers' screens do; the dispersed-dot one ([`bayer_order`]) spreads the dots as evenly as
//!   possible. Unlike the notes' "patterns", which replace each pixel by an `n × n` cell and so
//!   enlarge the image `n` times, the matrix is compared with the image at its own resolution;
//!   a flat area of level `j` gets exactly the notes' pattern for `j` ([`pattern`]).
//! - **Floyd–Steinberg** error diffusion: threshold at ½ and pass the error on to the unvisited
//!   neighbours (7/16 right, 3/16 below-left, 5/16 below, 1/16 below-right), rows scanned in
//!   alternating directions (serpentine) to avoid diagonal drift. The mean is preserved up to the
//!   error pushed off the right and bottom edges.
//!
//! **Ties.** Every method rounds to the nearest level, and a value exactly on a boundary goes to
//! the lighter level: threshold makes 0.5 white, and the ordered dithers make
//! [`level_boundary`]`(n, j)` (the `f32` nearest `(j + ½)/n²`) level `j + 1`.
//!
//! Intensities are linear light (0 = black, 1 = white); an image is decoded from sRGB before
//! dithering, because the eye averages light, not codes.

use std::borrow::Cow;
use std::io::{BufRead, Cursor, Seek};
use std::ops::RangeInclusive;
use std::path::Path;
use std::time::Duration;

use image::{DynamicImage, ImageDecoder, ImageReader};
use serde::{Deserialize, Serialize};
use web_time::Instant;

use crate::colour::rgb::{linear_from_srgb8, srgb_decode};
use crate::error::Error;
use crate::work::{self, Step, Task};

/// The largest image accepted, in pixels (40 megapixels).
pub const MAX_PIXELS: u64 = 40_000_000;

/// The pattern sizes `n` of the ordered dithers.
pub const N_RANGE: RangeInclusive<u32> = 2..=8;

/// The standard deviation, in pixels, of the Gaussian that models the eye in [`compare`]:
/// about what a print at 300 dots per inch looks like from 40 cm.
pub const EYE_SIGMA_PX: f64 = 1.5;

/// The largest blur [`rmse_blurred`] accepts, in pixels.
pub const MAX_SIGMA_PX: f64 = 16.0;

/// Report progress (and offer a cancel) about this often, in pixels.
const PIXELS_PER_REPORT: usize = 1 << 16;

/// A greyscale image in linear intensity.
#[derive(Clone, Debug, PartialEq)]
pub struct GreyImage {
    /// Width in pixels (≥ 1).
    pub width: u32,
    /// Height in pixels (≥ 1).
    pub height: u32,
    /// Linear intensity 0–1 per pixel, row-major, top row first; `width · height` of them.
    pub pixels: Vec<f32>,
}

/// The pixel count of a `width × height` image, if it is neither empty nor over [`MAX_PIXELS`].
fn checked_size(width: u32, height: u32) -> Result<usize, Error> {
    let count = u64::from(width) * u64::from(height);
    if count == 0 {
        return Err(Error::Input(format!(
            "an image needs at least one pixel, not {width} × {height}"
        )));
    }
    if count > MAX_PIXELS {
        return Err(Error::Input(too_large(width, height, MAX_PIXELS)));
    }
    // At most 40 million, which fits any usize the crate builds for.
    Ok(count as usize)
}

fn too_large(width: u32, height: u32, max_pixels: u64) -> String {
    let megapixels = u64::from(width) as f64 * f64::from(height) / 1e6;
    format!(
        "the image is {width} × {height} ({megapixels:.1} megapixels); at most {} are supported",
        max_pixels / 1_000_000
    )
}

impl GreyImage {
    /// An image from its pixels; refuses a size that is empty, over [`MAX_PIXELS`] or does not
    /// match the pixel count, and intensities outside 0–1 or not finite.
    pub fn try_new(width: u32, height: u32, pixels: Vec<f32>) -> Result<GreyImage, Error> {
        let count = checked_size(width, height)?;
        if pixels.len() != count {
            return Err(Error::Input(format!(
                "a {width} × {height} image has {count} pixels, not {}",
                pixels.len()
            )));
        }
        if let Some(i) = pixels.iter().position(|p| !(0.0..=1.0).contains(p)) {
            return Err(Error::Input(format!(
                "pixel {i} has intensity {}; intensities are between 0 and 1",
                pixels[i]
            )));
        }
        Ok(GreyImage {
            width,
            height,
            pixels,
        })
    }

    /// An image whose pixel `(x, y)` is `f(x, y)`.
    fn from_fn(width: u32, height: u32, f: impl Fn(u32, u32) -> f32) -> Result<GreyImage, Error> {
        let count = checked_size(width, height)?;
        let mut pixels = Vec::with_capacity(count);
        for y in 0..height {
            pixels.extend((0..width).map(|x| f(x, y)));
        }
        Ok(GreyImage {
            width,
            height,
            pixels,
        })
    }

    /// A horizontal ramp from black to white, sampled at the column centres (`(x + ½)/width`),
    /// so its mean is exactly ½.
    pub fn gradient(width: u32, height: u32) -> Result<GreyImage, Error> {
        let w = f64::from(width);
        GreyImage::from_fn(width, height, |x, _| ((f64::from(x) + 0.5) / w) as f32)
    }

    /// A uniform grey of `intensity` (0–1).
    pub fn flat(width: u32, height: u32, intensity: f32) -> Result<GreyImage, Error> {
        if !(0.0..=1.0).contains(&intensity) {
            return Err(Error::Input(format!(
                "intensity {intensity} is not between 0 and 1"
            )));
        }
        GreyImage::from_fn(width, height, |_, _| intensity)
    }

    /// A synthetic test picture standing in for a photograph, the same for the same size: a
    /// smooth ramp, the seventeen levels of a 4 × 4 screen, a soft disc, fine lines, a zone
    /// plate (detail up to the pixel frequency, where dithers make moiré) and text-like glyphs.
    pub fn test_chart(width: u32, height: u32) -> Result<GreyImage, Error> {
        let chart = Chart::new(width, height);
        GreyImage::from_fn(width, height, |x, y| chart.intensity(x, y))
    }

    /// The linear luminance `Y = 0.2126 R + 0.7152 G + 0.0722 B` of an image, its channels
    /// decoded from sRGB first. Transparent pixels are composited over white paper.
    pub fn from_image(image: &DynamicImage) -> Result<GreyImage, Error> {
        let (width, height) = (image.width(), image.height());
        let count = checked_size(width, height)?;
        let luminance = |r: f64, g: f64, b: f64| 0.2126 * r + 0.7152 * g + 0.0722 * b;
        let over_white = |y: f64, alpha: f64| (y * alpha + (1.0 - alpha)) as f32;
        let mut pixels = Vec::with_capacity(count);
        let eight_bit = matches!(
            image,
            DynamicImage::ImageLuma8(_)
                | DynamicImage::ImageLumaA8(_)
                | DynamicImage::ImageRgb8(_)
                | DynamicImage::ImageRgba8(_)
        );
        if eight_bit {
            // 256 decodes instead of three per pixel.
            let lut: Vec<f64> = (0..=255u8).map(linear_from_srgb8).collect();
            let code = |c: u8| lut[usize::from(c)];
            pixels.extend(image.to_rgba8().pixels().map(|p| {
                let [r, g, b, a] = p.0;
                over_white(luminance(code(r), code(g), code(b)), f64::from(a) / 255.0)
            }));
        } else {
            pixels.extend(image.to_rgba32f().pixels().map(|p| {
                let [r, g, b, a] = p.0.map(f64::from);
                let y = luminance(srgb_decode(r), srgb_decode(g), srgb_decode(b));
                over_white(y, a.clamp(0.0, 1.0))
            }));
        }
        for p in &mut pixels {
            *p = p.clamp(0.0, 1.0);
        }
        Ok(GreyImage {
            width,
            height,
            pixels,
        })
    }

    /// The mean intensity (0–1).
    pub fn mean(&self) -> f64 {
        let sum: f64 = self.pixels.iter().map(|&p| f64::from(p)).sum();
        sum / self.pixels.len().max(1) as f64
    }
}

/// Reads a PNG or JPEG file as linear luminance (see [`GreyImage::from_image`]), applying its
/// EXIF orientation. Images over [`MAX_DECODED_PIXELS`] are refused from the header, before
/// decoding.
pub fn load_grey(path: &Path) -> Result<GreyImage, Error> {
    GreyImage::from_image(&open_picture(path)?).map_err(|e| Error::file(path, e))
}

/// Decodes the PNG or JPEG file at `path`, with its EXIF orientation applied; a picture over
/// [`MAX_DECODED_PIXELS`] is refused from its header.
pub fn open_picture(path: &Path) -> Result<DynamicImage, Error> {
    let file = crate::input::open_regular(path)?;
    decode_picture(ImageReader::new(std::io::BufReader::new(file)), path)
}

/// [`open_picture`] of a file's bytes; `path` names the file in errors.
pub fn picture_from_bytes(bytes: &[u8], path: &Path) -> Result<DynamicImage, Error> {
    decode_picture(ImageReader::new(Cursor::new(bytes)), path)
}

/// The largest picture decoded from a file, in pixels: [`MAX_PIXELS`] natively; in a browser
/// tab, where the picture is then made grey or split into channels on the page's one thread,
/// one megapixel.
pub const MAX_DECODED_PIXELS: u64 = if cfg!(target_arch = "wasm32") {
    1_000_000
} else {
    MAX_PIXELS
};

/// What [`picture_from_bytes`] checks before it decodes: that the bytes are a PNG or JPEG
/// whose header reads and whose size is at most [`MAX_DECODED_PIXELS`], with the same errors.
/// A browser checks this, then decodes with its own decoder, off the page's thread.
pub fn check_picture_bytes(bytes: &[u8], path: &Path) -> Result<(), Error> {
    picture_decoder(ImageReader::new(Cursor::new(bytes)), path).map(|_| ())
}

/// The decoder of the PNG or JPEG in `reader`, its size checked (`path` names it in errors).
fn picture_decoder<'a, R: BufRead + Seek + 'a>(
    reader: ImageReader<R>,
    path: &Path,
) -> Result<Box<dyn image::ImageDecoder + 'a>, Error> {
    let decoder = reader
        .with_guessed_format()
        .map_err(|e| Error::file(path, format!("cannot open: {e}")))?
        .into_decoder()
        .map_err(|e| match e {
            image::ImageError::Unsupported(_) => {
                Error::file(path, format!("not a PNG or JPEG image ({e})"))
            }
            e => Error::file(path, format!("cannot decode: {e}")),
        })?;
    let (width, height) = decoder.dimensions();
    if u64::from(width) * u64::from(height) > MAX_DECODED_PIXELS {
        return Err(Error::file(
            path,
            too_large(width, height, MAX_DECODED_PIXELS),
        ));
    }
    Ok(Box::new(decoder))
}

/// Decodes a PNG or JPEG from `reader` (`path` names it in errors).
fn decode_picture<R: BufRead + Seek>(
    reader: ImageReader<R>,
    path: &Path,
) -> Result<DynamicImage, Error> {
    let mut decoder = picture_decoder(reader, path)?;
    let orientation = decoder
        .orientation()
        .map_err(|e| Error::file(path, format!("cannot decode: {e}")))?;
    let mut image = DynamicImage::from_decoder(decoder)
        .map_err(|e| Error::file(path, format!("cannot decode: {e}")))?;
    image.apply_orientation(orientation);
    Ok(image)
}

/// The layout of [`GreyImage::test_chart`], in pixels of a `width × height` picture.
struct Chart {
    w: f64,
    h: f64,
    /// The size of one glyph dot in the first text row, in pixels.
    dot: u32,
}

impl Chart {
    fn new(width: u32, height: u32) -> Chart {
        Chart {
            w: f64::from(width),
            h: f64::from(height),
            dot: (height / 300).max(1),
        }
    }

    fn intensity(&self, x: u32, y: u32) -> f32 {
        let (px, py) = (f64::from(x) + 0.5, f64::from(y) + 0.5);
        let (u, v) = (px / self.w, py / self.h);
        let value = if v < 0.18 {
            u
        } else if v < 0.28 {
            // The levels j/16 of a 4 × 4 screen, each reproduced exactly by the ordered dithers.
            (u * 17.0).floor().min(16.0) / 16.0
        } else if v < 0.72 {
            if u < 0.5 {
                self.soft_disc(px, py)
            } else if v < 0.5 {
                self.fine_lines(x)
            } else {
                self.zone_plate(px, py)
            }
        } else {
            self.text(x, y)
        };
        value.clamp(0.0, 1.0) as f32
    }

    /// A bright disc with a blurred rim and a radial falloff, on a darker vertical gradient.
    fn soft_disc(&self, px: f64, py: f64) -> f64 {
        let (cx, cy) = (0.25 * self.w, 0.5 * self.h);
        let radius = 0.18 * self.w.min(self.h);
        let r = ((px - cx).powi(2) + (py - cy).powi(2)).sqrt() / radius.max(1.0);
        let background = 0.1 + 0.3 * (py / self.h - 0.28) / 0.44;
        let disc = 0.95 - 0.35 * r * r;
        // Smoothstep across the rim, 15 % of the radius wide.
        let t = ((1.075 - r) / 0.15).clamp(0.0, 1.0);
        let inside = t * t * (3.0 - 2.0 * t);
        background + (disc - background) * inside
    }

    /// Black and white bars 1, 1, 2, 2, 3, 3, 4, 4 … pixels wide, widening to the right.
    fn fine_lines(&self, x: u32) -> f64 {
        let offset = u64::from(x.saturating_sub((self.w / 2.0) as u32));
        // Bars of widths 1 … m take 4(1 + … + m) = 2m(m + 1) pixels: find the group holding
        // `offset` from the square root, then correct its rounding.
        let mut m = (((1.0 + 2.0 * offset as f64).sqrt() - 1.0) / 2.0) as u64;
        while 2 * m * (m + 1) > offset {
            m -= 1;
        }
        while 2 * (m + 1) * (m + 2) <= offset {
            m += 1;
        }
        let (within, width) = (offset - 2 * m * (m + 1), m + 1);
        // Two bars of this width in each colour: black, white, black, white.
        (within / width % 2) as f64
    }

    /// `½ + ½·cos(π r² / R)` about the region's centre: rings of `r/R` cycles per pixel, which
    /// reach one cycle per two pixels at the region's edge (`R` is twice its larger half-size).
    fn zone_plate(&self, px: f64, py: f64) -> f64 {
        let (cx, cy) = (0.75 * self.w, 0.61 * self.h);
        let scale = (0.5 * self.w).max(0.22 * self.h).max(1.0);
        let r2 = (px - cx).powi(2) + (py - cy).powi(2);
        0.5 + 0.5 * (std::f64::consts::PI * r2 / scale).cos()
    }

    /// Rows of 3 × 5 pseudo-letters on white, their dots 1, 2, 3 and 4 pixels (scaled with the
    /// picture), then a row of grey ink, repeated to the bottom.
    fn text(&self, x: u32, y: u32) -> f64 {
        const ROWS: [(u32, f64); 5] = [(1, 0.0), (2, 0.0), (3, 0.0), (4, 0.0), (2, 0.45)];
        let mut row_top = (0.74 * self.h) as u32;
        for row in 0u32.. {
            let (size, ink_level) = ROWS[row as usize % ROWS.len()];
            let dot = self.dot * size;
            let line_height = 7 * dot;
            if y < row_top + line_height {
                if y < row_top {
                    return 1.0;
                }
                let (gy, gx) = ((y - row_top) / dot, x / dot);
                let (column, glyph) = (gx % 4, gx / 4 + 31 * row);
                let ink = (1..=5).contains(&gy) && column < 3 && glyph_dot(glyph, column, gy - 1);
                return if ink { ink_level } else { 1.0 };
            }
            row_top += line_height;
        }
        1.0
    }
}

/// Whether dot `(column, row)` of the 3 × 5 pseudo-letter number `glyph` is inked. Every sixth
/// glyph or so is a space, so the rows read like words.
fn glyph_dot(glyph: u32, column: u32, row: u32) -> bool {
    let hash = glyph.wrapping_mul(2_654_435_761).rotate_left(13) ^ 0x5bd1_e995;
    if hash.is_multiple_of(6) {
        return false;
    }
    // A stem on the left keeps the shapes letter-like; the hash fills the rest.
    column == 0 && !(hash >> 3).is_multiple_of(3) || (hash >> (column * 5 + row)) & 1 == 1
}

/// A bilevel image: each dot black (inked) or white (paper).
#[derive(Clone, Debug, PartialEq)]
pub struct Bitmap {
    /// Width in dots.
    pub width: u32,
    /// Height in dots.
    pub height: u32,
    /// `true` where a black dot is printed; row-major, top row first.
    pub ink: Vec<bool>,
}

impl Bitmap {
    /// The bitmap as intensities: white 1, black 0.
    pub fn intensity(&self) -> GreyImage {
        GreyImage {
            width: self.width,
            height: self.height,
            pixels: self
                .ink
                .iter()
                .map(|&i| if i { 0.0 } else { 1.0 })
                .collect(),
        }
    }

    /// The fraction of white dots, the bitmap's mean intensity (0–1).
    pub fn mean(&self) -> f64 {
        let white = self.ink.iter().filter(|&&i| !i).count();
        white as f64 / self.ink.len().max(1) as f64
    }
}

/// A halftoning method.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Method {
    /// Two levels: white where the intensity is at least ½.
    Threshold,
    /// Dispersed-dot ordered dither ([`bayer_order`]).
    Bayer,
    /// Clustered-dot ordered dither ([`clustered_order`]), the notes' method.
    ClusteredDot,
    /// Floyd–Steinberg error diffusion.
    FloydSteinberg,
}

impl Method {
    /// Every method, in the order the comparison lists them.
    pub const ALL: [Method; 4] = [
        Method::Threshold,
        Method::Bayer,
        Method::ClusteredDot,
        Method::FloydSteinberg,
    ];

    /// A label for the GUI.
    pub fn name(self) -> &'static str {
        match self {
            Method::Threshold => "Threshold",
            Method::Bayer => "Bayer (dispersed dot)",
            Method::ClusteredDot => "Clustered dot",
            Method::FloydSteinberg => "Floyd–Steinberg",
        }
    }

    /// Whether the method uses the `n × n` pattern size.
    pub fn uses_n(self) -> bool {
        matches!(self, Method::Bayer | Method::ClusteredDot)
    }
}

/// Refuses a pattern size outside [`N_RANGE`].
pub fn check_n(n: u32) -> Result<(), Error> {
    if N_RANGE.contains(&n) {
        Ok(())
    } else {
        Err(Error::Input(format!(
            "the pattern size n must be from {} to {}, not {n}",
            N_RANGE.start(),
            N_RANGE.end()
        )))
    }
}

/// The clustered-dot growth order of an `n × n` cell (`n` in [`N_RANGE`]), row-major, top row
/// first: rank 0 is the first dot to turn black as the grey darkens, `n² − 1` the last.
///
/// Dots are ranked by their distance from the cell's centre and, at equal distance, by angle
/// (clockwise from the top as seen on screen), so the black dot grows as a round blob in a whirl,
/// like a printer's screen. For n = 2 all four dots are equally far; the second is taken
/// diagonally opposite the first, so that level 2 tiles into a checkerboard rather than stripes.
pub fn clustered_order(n: u32) -> Result<Vec<u32>, Error> {
    check_n(n)?;
    // Twice the offset from the centre keeps the distances integers for even and odd n alike.
    let cells: Vec<(i64, f64)> = (0..n * n)
        .map(|i| {
            let dx = 2 * i64::from(i % n) - i64::from(n - 1);
            let dy = 2 * i64::from(i / n) - i64::from(n - 1);
            // atan2(dx, −dy): 0 straight up, increasing clockwise on a y-down screen.
            let angle = (dx as f64)
                .atan2(-dy as f64)
                .rem_euclid(std::f64::consts::TAU);
            (dx * dx + dy * dy, angle)
        })
        .collect();
    let mut by_rank: Vec<u32> = (0..n * n).collect();
    by_rank.sort_by(|&a, &b| {
        let (a, b) = (cells[a as usize], cells[b as usize]);
        a.0.cmp(&b.0).then(a.1.total_cmp(&b.1))
    });
    if n == 2 {
        // Whirling round four equal dots would ink two side by side, which tiles into stripes;
        // the diagonal makes level 2 a checkerboard, as in the usual 2 × 2 patterns.
        by_rank.swap(1, 2);
    }
    Ok(ranks_from_sequence(&by_rank))
}

/// `order[cell] = rank` from the cells listed in rank order.
fn ranks_from_sequence(by_rank: &[u32]) -> Vec<u32> {
    let mut order = vec![0; by_rank.len()];
    for (rank, &cell) in by_rank.iter().enumerate() {
        // Ranks are below n² ≤ 64.
        order[cell as usize] = rank as u32;
    }
    order
}

/// The dispersed-dot (Bayer) order of an `n × n` cell (`n` in [`N_RANGE`]), row-major.
///
/// For n = 2, 4, 8 it is Bayer's matrix, built by `B(2m) = [4B + 0, 4B + 2; 4B + 3, 4B + 1]`
/// from `B(1) = [0]`: each doubling puts the next dots as far from the previous ones as the
/// grid allows. For other n there is no Bayer matrix; the cell is the top-left `n × n` corner of
/// the 8 × 8 matrix with its values re-ranked `0 … n² − 1`, which keeps the dots dispersed within
/// a cell though not across the seams of the tiling.
pub fn bayer_order(n: u32) -> Result<Vec<u32>, Error> {
    check_n(n)?;
    let mut size = 1;
    let mut matrix = vec![0u32];
    while size < n {
        let twice = size * 2;
        let mut next = vec![0u32; (twice * twice) as usize];
        for y in 0..twice {
            for x in 0..twice {
                let inner = matrix[((y % size) * size + x % size) as usize];
                let quadrant = [0, 2, 3, 1][((y / size) * 2 + x / size) as usize];
                next[(y * twice + x) as usize] = 4 * inner + quadrant;
            }
        }
        matrix = next;
        size = twice;
    }
    if size == n {
        return Ok(matrix);
    }
    let mut corner: Vec<u32> = (0..n * n).collect();
    corner.sort_by_key(|&i| matrix[((i / n) * size + i % n) as usize]);
    Ok(ranks_from_sequence(&corner))
}

/// The notes' `n × n` pattern for level `j` (0 ≤ j ≤ n²) of the clustered-dot screen, row-major:
/// `true` is a black dot. Level `j` has `j` white dots and `n² − j` black ones, intensity
/// `j/n²`: level 0 is black, level `n²` white.
pub fn pattern(n: u32, j: u32) -> Result<Vec<bool>, Error> {
    let order = clustered_order(n)?;
    let top = n * n;
    if j > top {
        return Err(Error::Input(format!(
            "an {n} × {n} pattern has levels 0 to {top}, not {j}"
        )));
    }
    Ok(order.iter().map(|&o| o < top - j).collect())
}

/// The intensity at which the `n × n` ordered dithers switch from level `j` to `j + 1`: the
/// `f32` nearest `(j + ½)/n²`. A pixel exactly here takes the lighter level, `j + 1`.
pub fn level_boundary(n: u32, j: u32) -> f32 {
    ((f64::from(j) + 0.5) / f64::from(n * n)) as f32
}

/// The per-cell thresholds of an ordered dither: the dot of rank `o` is white from the boundary
/// between levels `n² − o − 1` and `n² − o` up.
fn thresholds(order: &[u32], n: u32) -> Vec<f32> {
    let top = n * n;
    order
        .iter()
        .map(|&o| level_boundary(n, top - o - 1))
        .collect()
}

/// Maps a stage's own 0–1 progress into its share of a longer job, and remembers a cancel.
struct Progress<'a> {
    report: &'a mut dyn FnMut(f32) -> bool,
    start: f32,
    span: f32,
}

impl Progress<'_> {
    fn at(&mut self, fraction: f32) -> bool {
        (self.report)(self.start + self.span * fraction)
    }
}

/// Halftones `image` with `method`; `n` (in [`N_RANGE`]) is the pattern size of the ordered
/// dithers, and is checked but unused by the others. `progress` receives the fraction done
/// (0–1) every 65,536 pixels or so, and stops the work by returning `false`: then the answer is
/// `Ok(None)`. An image whose pixel count does not match its size is refused; intensities outside
/// 0–1 (possible only by building the struct directly) are clamped, NaN as black.
pub fn halftone(
    image: &GreyImage,
    method: Method,
    n: u32,
    progress: &mut dyn FnMut(f32) -> bool,
) -> Result<Option<Bitmap>, Error> {
    check_image(image)?;
    check_n(n)?;
    let mut progress = Progress {
        report: progress,
        start: 0.0,
        span: 1.0,
    };
    let bitmap = halftone_checked(image, method, n, &mut progress)?;
    if bitmap.is_some() {
        progress.at(1.0);
    }
    Ok(bitmap)
}

fn check_image(image: &GreyImage) -> Result<(), Error> {
    let count = checked_size(image.width, image.height)?;
    if image.pixels.len() != count {
        return Err(Error::Input(format!(
            "a {} × {} image has {count} pixels, not {}",
            image.width,
            image.height,
            image.pixels.len()
        )));
    }
    Ok(())
}

/// Like [`halftone`], for an image and `n` already checked.
fn halftone_checked(
    image: &GreyImage,
    method: Method,
    n: u32,
    progress: &mut Progress,
) -> Result<Option<Bitmap>, Error> {
    let mut dither = Dither::new(method, n, image.width)?;
    let (width, height) = (image.width as usize, image.height as usize);
    let mut ink = vec![false; image.pixels.len()];
    let every = rows_per_report(width);
    for (y, out) in ink.chunks_exact_mut(width).enumerate() {
        if y % every == 0 && !progress.at(y as f32 / height as f32) {
            return Ok(None);
        }
        dither.row(image, y, out);
    }
    Ok(Some(Bitmap {
        width: image.width,
        height: image.height,
        ink,
    }))
}

/// How many rows between progress reports for rows of `width` pixels.
fn rows_per_report(width: usize) -> usize {
    (PIXELS_PER_REPORT / width.max(1)).max(1)
}

/// A halftoning in progress, row by row from the top, so that a long one can be spread over
/// several steps.
#[derive(Clone, Debug)]
enum Dither {
    /// Ordered dither with the `n × n` `thresholds` tiled from the top-left corner: black where
    /// the intensity is below the cell's threshold (so NaN is black).
    Ordered { thresholds: Vec<f32>, n: usize },
    /// Floyd–Steinberg error diffusion, serpentine: even rows left to right, odd rows right to
    /// left; the error carried into this row and into the next.
    FloydSteinberg { here: Vec<f32>, below: Vec<f32> },
}

impl Dither {
    /// `method` for rows of `width` pixels; `n` as in [`halftone`], already checked.
    fn new(method: Method, n: u32, width: u32) -> Result<Dither, Error> {
        let ordered = |thresholds: Vec<f32>, n: u32| Dither::Ordered {
            thresholds,
            n: n as usize,
        };
        Ok(match method {
            Method::Threshold => ordered(vec![0.5], 1),
            Method::Bayer => ordered(thresholds(&bayer_order(n)?, n), n),
            Method::ClusteredDot => ordered(thresholds(&clustered_order(n)?, n), n),
            Method::FloydSteinberg => Dither::FloydSteinberg {
                here: vec![0.0; width as usize],
                below: vec![0.0; width as usize],
            },
        })
    }

    /// Dithers row `y` of `image` into `out`, that row's dots; rows come in order from 0.
    fn row(&mut self, image: &GreyImage, y: usize, out: &mut [bool]) {
        let width = image.width as usize;
        let row = &image.pixels[y * width..][..width];
        match self {
            Dither::Ordered { thresholds, n } => {
                let cell_row = &thresholds[(y % *n) * *n..][..*n];
                for ((p, dot), t) in row.iter().zip(out.iter_mut()).zip(cell_row.iter().cycle()) {
                    let white = *p >= *t;
                    *dot = !white;
                }
            }
            Dither::FloydSteinberg { here, below } => {
                below.fill(0.0);
                let forward = y.is_multiple_of(2);
                for step in 0..width {
                    let x = if forward { step } else { width - 1 - step };
                    let p = row[x];
                    let p = if p.is_nan() { 0.0 } else { p.clamp(0.0, 1.0) };
                    let value = p + here[x];
                    let white = value >= 0.5;
                    out[x] = !white;
                    let error = value - if white { 1.0 } else { 0.0 };
                    // "Ahead" is the next pixel in scan order, "behind" the one just done.
                    let (ahead, behind) = if forward {
                        (x.checked_add(1).filter(|&a| a < width), x.checked_sub(1))
                    } else {
                        (x.checked_sub(1), x.checked_add(1).filter(|&b| b < width))
                    };
                    if let Some(a) = ahead {
                        here[a] += error * (7.0 / 16.0);
                        below[a] += error * (1.0 / 16.0);
                    }
                    if let Some(b) = behind {
                        below[b] += error * (3.0 / 16.0);
                    }
                    below[x] += error * (5.0 / 16.0);
                }
                std::mem::swap(here, below);
            }
        }
    }
}

/// `|mean(original) − mean(result)|`, the error in overall intensity (0–1); `None` if the sizes
/// differ.
pub fn mean_intensity_error(original: &GreyImage, result: &Bitmap) -> Option<f64> {
    same_size(original, result).then(|| (original.mean() - result.mean()).abs())
}

fn same_size(original: &GreyImage, result: &Bitmap) -> bool {
    original.width == result.width
        && original.height == result.height
        && original.pixels.len() == result.ink.len()
}

/// The root-mean-square difference (0–1) between `original` and `result` after both are blurred
/// by a Gaussian of standard deviation `sigma_px` (0 to [`MAX_SIGMA_PX`] pixels; 0 is no blur),
/// which stands for the eye's blur of fine dots. `None` if the sizes differ or `sigma_px` is out
/// of range.
pub fn rmse_blurred(original: &GreyImage, result: &Bitmap, sigma_px: f64) -> Option<f64> {
    if !same_size(original, result) || !(0.0..=MAX_SIGMA_PX).contains(&sigma_px) {
        return None;
    }
    let kernel = gaussian_kernel(sigma_px);
    let mut always = |_| true;
    let mut progress = Progress {
        report: &mut always,
        start: 0.0,
        span: 1.0,
    };
    let a = blur(original, &kernel, &mut progress)?;
    let b = blur(&result.intensity(), &kernel, &mut progress)?;
    Some(rmse(&a, &b))
}

fn rmse(a: &[f32], b: &[f32]) -> f64 {
    let sum: f64 = a
        .iter()
        .zip(b)
        .map(|(&p, &q)| f64::from(p - q).powi(2))
        .sum();
    (sum / a.len().max(1) as f64).sqrt()
}

/// The normalized taps `-radius ..= radius` of a Gaussian, radius ⌈3σ⌉.
fn gaussian_kernel(sigma_px: f64) -> Vec<f32> {
    if sigma_px <= 0.0 {
        return vec![1.0];
    }
    // σ ≤ 16 keeps the radius at most 48.
    let radius = (3.0 * sigma_px).ceil() as i32;
    let taps: Vec<f64> = (-radius..=radius)
        .map(|t| (-(f64::from(t).powi(2)) / (2.0 * sigma_px * sigma_px)).exp())
        .collect();
    let total: f64 = taps.iter().sum();
    taps.iter().map(|t| (t / total) as f32).collect()
}

/// The image blurred by the separable `kernel`, rows then columns, with the edge pixels
/// repeated outside the image; `None` if cancelled.
fn blur(image: &GreyImage, kernel: &[f32], progress: &mut Progress) -> Option<Vec<f32>> {
    let mut blur = Blur::new(kernel, image.width, image.height);
    let every = rows_per_report(image.width as usize);
    let total = blur.rows();
    for i in 0..total {
        if i % every == 0 && !progress.at(i as f32 / total as f32) {
            return None;
        }
        blur.row(&image.pixels, i);
    }
    Some(blur.out)
}

/// A separable blur in progress, one row at a time: rows `0..height` of the horizontal pass,
/// then rows `height..2·height` of the vertical one.
#[derive(Clone, Debug)]
struct Blur {
    kernel: Vec<f32>,
    width: usize,
    height: usize,
    /// The horizontal pass's result.
    rows: Vec<f32>,
    /// The vertical pass's result: the blurred image.
    out: Vec<f32>,
    /// One row with its edge pixels repeated `radius` times on each side, so every tap is a
    /// plain offset and the inner loop runs over contiguous memory.
    padded: Vec<f32>,
}

impl Blur {
    fn new(kernel: &[f32], width: u32, height: u32) -> Blur {
        let (width, height) = (width as usize, height as usize);
        Blur {
            kernel: kernel.to_vec(),
            width,
            height,
            rows: vec![0.0; width * height],
            out: vec![0.0; width * height],
            padded: vec![0.0; width + 2 * (kernel.len() / 2)],
        }
    }

    /// Rows in both passes.
    fn rows(&self) -> usize {
        2 * self.height
    }

    /// Row `i` of the two passes over `pixels` (the image's); rows come in order from 0.
    fn row(&mut self, pixels: &[f32], i: usize) {
        let (width, height) = (self.width, self.height);
        let r = self.kernel.len() / 2;
        if i < height {
            let row = &pixels[i * width..][..width];
            let out = &mut self.rows[i * width..][..width];
            self.padded[..r].fill(row[0]);
            self.padded[r..r + width].copy_from_slice(row);
            self.padded[r + width..].fill(row[width - 1]);
            for (t, &w) in self.kernel.iter().enumerate() {
                for (o, &p) in out.iter_mut().zip(&self.padded[t..t + width]) {
                    *o += w * p;
                }
            }
        } else {
            // Columns by whole rows: each output row is a weighted sum of input rows, which
            // keeps the inner loop sequential in memory.
            let y = i - height;
            let out_row = &mut self.out[y * width..][..width];
            for (t, &w) in self.kernel.iter().enumerate() {
                let source = (y + t).saturating_sub(r).min(height - 1);
                let in_row = &self.rows[source * width..][..width];
                for (o, &p) in out_row.iter_mut().zip(in_row) {
                    *o += w * p;
                }
            }
        }
    }
}

/// One method's result in [`compare`].
#[derive(Clone, Debug, PartialEq)]
pub struct Comparison {
    /// The method.
    pub method: Method,
    /// Time to halftone, in nanoseconds per pixel (measured now, on this machine).
    pub ns_per_pixel: f64,
    /// [`mean_intensity_error`] against the original.
    pub mean_error: f64,
    /// [`rmse_blurred`] against the original at [`EYE_SIGMA_PX`].
    pub rmse: f64,
    /// The halftoned image.
    pub bitmap: Bitmap,
}

/// Halftones `image` with every method (in [`Method::ALL`] order) and measures each: time per
/// pixel, mean intensity error, and RMSE after the eye's blur. `progress` is as in
/// [`halftone`]; `Ok(None)` if cancelled. This is [`Comparing`] run to the end.
pub fn compare(
    image: &GreyImage,
    n: u32,
    progress: &mut dyn FnMut(f32) -> bool,
) -> Result<Option<Vec<Comparison>>, Error> {
    let mut task = Comparing::new(Cow::Borrowed(image), n)?;
    let results = work::run(&mut task, &mut *progress);
    if results.is_some() {
        progress(1.0);
    }
    Ok(results)
}

/// [`compare`] as a [`Task`]: the original's blur, then each method's halftoning and the blur
/// of its result, each step about [`PIXELS_PER_REPORT`] pixels' worth of rows of one of them.
/// A method's time is the sum of its own steps' times.
pub struct Comparing<'a> {
    image: Cow<'a, GreyImage>,
    /// One per method, in [`Method::ALL`] order.
    dithers: Vec<Dither>,
    kernel: Vec<f32>,
    rows_per_step: usize,
    stage: Stage,
    /// The row the stage continues at.
    row: usize,
    original_blurred: Vec<f32>,
    results: Vec<Comparison>,
}

/// What a [`Comparing`] is doing.
enum Stage {
    BlurOriginal(Blur),
    Halftone {
        method: usize,
        ink: Vec<bool>,
        elapsed: Duration,
    },
    BlurResult {
        method: usize,
        bitmap: Bitmap,
        intensity: GreyImage,
        blur: Blur,
        ns_per_pixel: f64,
    },
}

impl<'a> Comparing<'a> {
    /// The comparison of `image` with pattern size `n` (as in [`compare`]), nothing done yet;
    /// refuses what [`compare`] refuses.
    pub fn new(image: Cow<'a, GreyImage>, n: u32) -> Result<Comparing<'a>, Error> {
        check_image(&image)?;
        check_n(n)?;
        let dithers = Method::ALL
            .into_iter()
            .map(|m| Dither::new(m, n, image.width))
            .collect::<Result<_, _>>()?;
        let kernel = gaussian_kernel(EYE_SIGMA_PX);
        Ok(Comparing {
            stage: Stage::BlurOriginal(Blur::new(&kernel, image.width, image.height)),
            rows_per_step: rows_per_report(image.width as usize),
            dithers,
            kernel,
            row: 0,
            original_blurred: Vec::new(),
            results: Vec::with_capacity(Method::ALL.len()),
            image,
        })
    }

    /// The picture compared, once the comparison is no longer needed.
    pub fn into_image(self) -> GreyImage {
        self.image.into_owned()
    }

    /// The fraction done: the stages are equal shares.
    fn fraction(&self) -> f32 {
        let stages = (1 + 2 * Method::ALL.len()) as f32;
        let height = self.image.height as f32;
        let (index, within) = match &self.stage {
            Stage::BlurOriginal(blur) => (0, self.row as f32 / blur.rows() as f32),
            Stage::Halftone { method, .. } => (1 + 2 * method, self.row as f32 / height),
            Stage::BlurResult { method, blur, .. } => {
                (2 + 2 * method, self.row as f32 / blur.rows() as f32)
            }
        };
        (index as f32 + within) / stages
    }

    fn start_halftone(&mut self, method: usize) {
        self.row = 0;
        self.stage = Stage::Halftone {
            method,
            ink: vec![false; self.image.pixels.len()],
            elapsed: Duration::ZERO,
        };
    }
}

impl Task for Comparing<'_> {
    type Output = Vec<Comparison>;

    fn step(&mut self) -> Step<Vec<Comparison>> {
        let image = &*self.image;
        let width = image.width as usize;
        let end = |row: usize, rows: usize| (row + self.rows_per_step).min(rows);
        match &mut self.stage {
            Stage::BlurOriginal(blur) => {
                let stop = end(self.row, blur.rows());
                for i in self.row..stop {
                    blur.row(&image.pixels, i);
                }
                self.row = stop;
                if stop == blur.rows() {
                    self.original_blurred = std::mem::take(&mut blur.out);
                    self.start_halftone(0);
                }
            }
            Stage::Halftone {
                method,
                ink,
                elapsed,
            } => {
                let start = Instant::now();
                let stop = end(self.row, image.height as usize);
                let dither = &mut self.dithers[*method];
                for (y, out) in ink
                    .chunks_exact_mut(width)
                    .enumerate()
                    .take(stop)
                    .skip(self.row)
                {
                    dither.row(image, y, out);
                }
                *elapsed += start.elapsed();
                self.row = stop;
                if stop == image.height as usize {
                    let bitmap = Bitmap {
                        width: image.width,
                        height: image.height,
                        ink: std::mem::take(ink),
                    };
                    self.stage = Stage::BlurResult {
                        method: *method,
                        intensity: bitmap.intensity(),
                        bitmap,
                        blur: Blur::new(&self.kernel, image.width, image.height),
                        ns_per_pixel: elapsed.as_nanos() as f64 / image.pixels.len() as f64,
                    };
                    self.row = 0;
                }
            }
            Stage::BlurResult {
                method,
                bitmap,
                intensity,
                blur,
                ns_per_pixel,
            } => {
                let stop = end(self.row, blur.rows());
                for i in self.row..stop {
                    blur.row(&intensity.pixels, i);
                }
                self.row = stop;
                if stop == blur.rows() {
                    let method = *method;
                    let mean_error = (image.mean() - bitmap.mean()).abs();
                    self.results.push(Comparison {
                        method: Method::ALL[method],
                        ns_per_pixel: *ns_per_pixel,
                        mean_error,
                        rmse: rmse(&self.original_blurred, &blur.out),
                        bitmap: Bitmap {
                            width: bitmap.width,
                            height: bitmap.height,
                            ink: std::mem::take(&mut bitmap.ink),
                        },
                    });
                    if method + 1 == Method::ALL.len() {
                        return Step::Done(std::mem::take(&mut self.results));
                    }
                    self.start_halftone(method + 1);
                }
            }
        }
        Step::Pending(self.fraction())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_orders_are_permutations() {
        for n in N_RANGE {
            for order in [clustered_order(n), bayer_order(n)] {
                let mut order = order.expect("n in range");
                order.sort_unstable();
                assert_eq!(order, (0..n * n).collect::<Vec<_>>(), "n = {n}");
            }
        }
        assert!(clustered_order(1).is_err() && bayer_order(9).is_err());
    }

    #[test]
    fn bayer_2_and_4_are_the_classic_matrices() {
        assert_eq!(bayer_order(2).expect("n = 2"), [0, 2, 3, 1]);
        assert_eq!(
            bayer_order(4).expect("n = 4"),
            [0, 8, 2, 10, 12, 4, 14, 6, 3, 11, 1, 9, 15, 7, 13, 5]
        );
    }

    #[test]
    fn clustered_dots_grow_from_the_centre() {
        // 3 × 3: the centre first, then the four edge neighbours, then the corners.
        let order = clustered_order(3).expect("n = 3");
        assert_eq!(order[4], 0);
        assert!([1, 3, 5, 7].iter().all(|&i| (1..=4).contains(&order[i])));
        // 2 × 2: the second dot is diagonally opposite the first.
        assert_eq!(clustered_order(2).expect("n = 2"), [3, 0, 1, 2]);
        // 4 × 4: the four middle dots first.
        let order = clustered_order(4).expect("n = 4");
        let mut middle = [order[5], order[6], order[9], order[10]];
        middle.sort_unstable();
        assert_eq!(middle, [0, 1, 2, 3]);
    }

    #[test]
    fn comparing_in_steps_agrees_with_each_method_alone() {
        let image = GreyImage::test_chart(300, 500).expect("valid");
        let mut task = Comparing::new(Cow::Borrowed(&image), 4).expect("valid");
        let (mut last, mut steps) = (0.0, 0);
        let results = work::run(&mut task, |f| {
            assert!((last..=1.0).contains(&f), "progress {last} then {f}");
            last = f;
            steps += 1;
            true
        })
        .expect("not cancelled");
        // 218 rows per step: five for each blur (two passes of 500 rows), three for each
        // halftoning.
        assert_eq!(steps + 1, 5 + 4 * (3 + 5));
        for c in results {
            let mut always = |_| true;
            let bitmap = halftone(&image, c.method, 4, &mut always)
                .expect("valid")
                .expect("not cancelled");
            let rmse = rmse_blurred(&image, &bitmap, EYE_SIGMA_PX).expect("same size");
            let mean = mean_intensity_error(&image, &bitmap).expect("same size");
            assert_eq!((c.rmse, c.mean_error), (rmse, mean), "{:?}", c.method);
            assert_eq!(c.bitmap, bitmap, "{:?}", c.method);
        }
    }

    #[test]
    fn blur_keeps_a_flat_image_flat() {
        let image = GreyImage::flat(7, 5, 0.25).expect("valid");
        let mut always = |_| true;
        let mut progress = Progress {
            report: &mut always,
            start: 0.0,
            span: 1.0,
        };
        let blurred = blur(&image, &gaussian_kernel(2.0), &mut progress).expect("not cancelled");
        assert!(blurred.iter().all(|p| (p - 0.25).abs() < 1e-6));
        assert_eq!(gaussian_kernel(0.0), [1.0]);
    }

    #[test]
    fn glyph_rows_have_ink_and_spaces() {
        let inked: Vec<bool> = (0..60)
            .map(|g| (0..3).any(|c| (0..5).any(|r| glyph_dot(g, c, r))))
            .collect();
        assert!(inked.iter().filter(|&&i| i).count() > 40);
        assert!(inked.iter().any(|&i| !i));
    }
}
