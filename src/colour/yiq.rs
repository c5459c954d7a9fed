//! YIQ, the colour encoding of NTSC television (notes §5.2), and the views of an image that it
//! explains: what a black-and-white receiver shows (Y alone) and the two colour-difference
//! channels I and Q.
//!
//! NTSC (1953) sends a luma signal Y, the brightness a monochrome set displays, and two
//! chrominance signals I and Q that a colour set adds back. Both I and Q rows of the matrix sum
//! to zero, so every grey (R = G = B) has I = Q = 0: a black-and-white picture is a colour
//! picture with no chrominance, which is what made the system compatible.
//!
//! The matrix acts on *gamma-corrected* R′G′B′ with the NTSC 1953 primaries and illuminant C,
//! not on linear RGB, and its Y is luma, not the CIE luminance Y of §5.2 (the names collide).
//! The app has sRGB images, so it applies the notes' matrix to the encoded sRGB values, as a
//! modern receiver fed sRGB would; the numbers are then not those of a 1953 broadcast, but the
//! views show the same idea.

use glam::{DMat3, DVec3};
use image::{Rgba, RgbaImage};

use super::mat3_from_rows;

/// YIQ from gamma-encoded R′G′B′ (components 0–1), exactly the notes' matrix (rows as printed).
/// Y is in 0–1, I in ±0.596, Q in ±0.523.
pub const YIQ_FROM_RGB: DMat3 = mat3_from_rows([
    [0.299, 0.587, 0.114],
    [0.596, -0.275, -0.321],
    [0.212, -0.523, 0.311],
]);

/// R′G′B′ from YIQ: the inverse of [`YIQ_FROM_RGB`], computed exactly in rationals and rounded
/// to `f64` (tested against `YIQ_FROM_RGB.inverse()`). Its first column is exactly (1, 1, 1):
/// with no chrominance, R′ = G′ = B′ = Y.
pub const RGB_FROM_YIQ: DMat3 = mat3_from_rows([
    [1.0, 0.955_688_060_361_156_7, 0.619_858_094_456_370_7],
    [1.0, -0.271_581_796_944_058_6, -0.646_873_816_138_401_3],
    [1.0, -1.108_177_326_682_662, 1.705_064_559_919_181_8],
]);

/// (Y, I, Q) of gamma-encoded R′G′B′.
pub fn yiq_from_rgb(rgb: DVec3) -> DVec3 {
    YIQ_FROM_RGB * rgb
}

/// Gamma-encoded R′G′B′ of (Y, I, Q); may leave 0–1 for YIQ values no RGB colour has.
pub fn rgb_from_yiq(yiq: DVec3) -> DVec3 {
    RGB_FROM_YIQ * yiq
}

/// Three views of an sRGB image, each the size of `image` with its alpha kept:
/// `[Y, I, Q]`. The Y view is the grey picture a black-and-white receiver shows; the I and Q
/// views add only that channel to mid-grey (Y = 0.5, the other channel 0), so I shows as
/// orange versus blue-cyan and Q as purple versus green, clipped where they leave the gamut.
pub fn channel_images(image: &RgbaImage) -> [RgbaImage; 3] {
    let mut views = channel_views(image);
    channel_rows(image, &mut views, 0..image.height());
    views
}

/// Three blank views the size of `image`, for [`channel_rows`] to fill.
pub fn channel_views(image: &RgbaImage) -> [RgbaImage; 3] {
    let (width, height) = image.dimensions();
    [0; 3].map(|_| RgbaImage::new(width, height))
}

/// Fills `rows` of the [`channel_images`] views of `image`: a picture can be split a few rows
/// at a time, between a browser's frames.
pub fn channel_rows(image: &RgbaImage, views: &mut [RgbaImage; 3], rows: std::ops::Range<u32>) {
    let code = |v: f64| (v.clamp(0.0, 1.0) * 255.0).round() as u8;
    let pixel = |rgb: DVec3, alpha: u8| Rgba([code(rgb.x), code(rgb.y), code(rgb.z), alpha]);
    let rows = rows.start.min(image.height())..rows.end.min(image.height());
    for y in rows {
        for x in 0..image.width() {
            let [r, g, b, alpha] = image.get_pixel(x, y).0;
            let rgb = DVec3::new(f64::from(r), f64::from(g), f64::from(b)) / 255.0;
            let yiq = yiq_from_rgb(rgb);
            let [luma, i_view, q_view] = &mut *views;
            luma.put_pixel(x, y, pixel(DVec3::splat(yiq.x), alpha));
            i_view.put_pixel(
                x,
                y,
                pixel(rgb_from_yiq(DVec3::new(0.5, yiq.y, 0.0)), alpha),
            );
            q_view.put_pixel(
                x,
                y,
                pixel(rgb_from_yiq(DVec3::new(0.5, 0.0, yiq.z)), alpha),
            );
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn views_made_a_few_rows_at_a_time_are_the_views_made_at_once() {
        let image = RgbaImage::from_fn(7, 11, |x, y| {
            Rgba([(x * 37) as u8, (y * 23) as u8, 200, 255])
        });
        let mut views = channel_views(&image);
        for y0 in (0..11).step_by(3) {
            channel_rows(&image, &mut views, y0..y0 + 3);
        }
        assert_eq!(views, channel_images(&image));
    }

    #[test]
    fn the_stored_inverse_is_the_inverse() {
        let computed = YIQ_FROM_RGB.inverse();
        for (a, b) in computed
            .to_cols_array()
            .iter()
            .zip(RGB_FROM_YIQ.to_cols_array())
        {
            assert!((a - b).abs() < 1e-12, "{a} vs {b}");
        }
    }

    #[test]
    fn the_matrix_reads_as_the_notes_print_it() {
        // Row I, column G of the notes is −0.275: the I of pure green.
        assert_eq!(yiq_from_rgb(DVec3::Y).y, -0.275);
        assert_eq!(yiq_from_rgb(DVec3::X), DVec3::new(0.299, 0.596, 0.212));
        // Greys have no chrominance.
        let grey = yiq_from_rgb(DVec3::splat(0.7));
        assert!((grey.x - 0.7).abs() < 1e-12 && grey.y.abs() < 1e-12 && grey.z.abs() < 1e-12);
    }

    #[test]
    fn channel_views_of_a_grey_image_are_grey() {
        let image = RgbaImage::from_pixel(3, 2, Rgba([90, 90, 90, 200]));
        let [luma, i_view, q_view] = channel_images(&image);
        assert_eq!(luma.get_pixel(2, 1).0, [90, 90, 90, 200]);
        assert_eq!(i_view.get_pixel(0, 0).0, [128, 128, 128, 200]);
        assert_eq!(q_view.get_pixel(1, 1).0, [128, 128, 128, 200]);
        // Red has positive I (toward orange) and positive Q (toward purple); the Y view is its
        // luma, 0.299.
        let red = RgbaImage::from_pixel(1, 1, Rgba([255, 0, 0, 255]));
        let [luma, i_view, q_view] = channel_images(&red);
        assert_eq!(luma.get_pixel(0, 0).0, [76, 76, 76, 255]);
        let [r, g, b, _] = i_view.get_pixel(0, 0).0;
        assert!(r > g && r > b, "{r} {g} {b}");
        let [r, g, b, _] = q_view.get_pixel(0, 0).0;
        assert!(r > g && b > g, "{r} {g} {b}");
        let [empty, ..] = channel_images(&RgbaImage::new(0, 0));
        assert_eq!(empty.dimensions(), (0, 0));
    }
}
