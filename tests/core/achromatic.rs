//! The Achromatic light lesson's core: levels, gamma correction, halftoning and its measures
//! (notes §5.1).

use std::collections::HashSet;

use proptest::prelude::*;
use rasterlab::Error;
use rasterlab::achromatic::gamma::{GAMMA_RANGE, Ramp, crt_intensity, gamma_lut, voltage};
use rasterlab::achromatic::halftone::{
    Bitmap, GreyImage, Method, N_RANGE, bayer_order, clustered_order, compare, halftone,
    level_boundary, load_grey, mean_intensity_error, pattern, rmse_blurred,
};
use rasterlab::achromatic::levels::{Levels, MAX_LEVELS};
use rasterlab::canvas::achromatic::{
    ladder, pattern_cell_rect, pattern_table, pixmap_from_bitmap, pixmap_from_grey, ramp_rect,
    ramps, swatch_rect,
};
use rasterlab::canvas::palette::CanvasStyle;
use rasterlab::colour::rgb::srgb8_from_linear;

fn never_cancel() -> impl FnMut(f32) -> bool {
    |_| true
}

fn run(image: &GreyImage, method: Method, n: u32) -> Bitmap {
    halftone(image, method, n, &mut never_cancel())
        .expect("valid input")
        .expect("not cancelled")
}

fn input_message(result: Result<Levels, Error>) -> String {
    match result {
        Err(Error::Input(message)) => message,
        other => panic!("expected an input error, got {other:?}"),
    }
}

// ---- Levels ----

#[test]
fn the_notes_example_has_ratio_1_064() {
    let levels = Levels::try_new(1.0 / 50.0, 64).expect("valid");
    assert!((levels.ratio() - 50f64.powf(1.0 / 63.0)).abs() < 1e-15);
    assert!((levels.ratio() - 1.064).abs() < 5e-4);
    assert_eq!(levels.intensity(0), 0.02);
    assert_eq!(levels.intensity(63), 1.0);
    assert_eq!(levels.ladder().len(), 64);
    assert_eq!((levels.i0(), levels.k()), (0.02, 64));
}

#[test]
fn invalid_levels_say_why() {
    assert!(input_message(Levels::try_new(0.02, 1)).contains("k must be at least 2"));
    assert!(input_message(Levels::try_new(0.02, 0)).contains("k must be at least 2"));
    assert!(input_message(Levels::try_new(0.0, 64)).contains("greater than 0"));
    assert!(input_message(Levels::try_new(-0.5, 64)).contains("greater than 0"));
    assert!(input_message(Levels::try_new(1.0, 64)).contains("less than 1"));
    assert!(input_message(Levels::try_new(3.0, 64)).contains("less than 1"));
    assert!(input_message(Levels::try_new(f64::NAN, 64)).contains("finite"));
    assert!(input_message(Levels::try_new(f64::INFINITY, 64)).contains("finite"));
    assert!(input_message(Levels::try_new(0.02, MAX_LEVELS + 1)).contains("4096"));
    assert!(input_message(Levels::try_new(1e-300, 64)).contains("contrast"));
}

proptest! {
    #![proptest_config(crate::proptest_config())]
    #[test]
    fn ladders_are_finite_and_increasing(i0 in 1e-9f64..0.999_999, k in 2u32..=MAX_LEVELS) {
        let levels = Levels::try_new(i0, k).expect("valid");
        let ladder = levels.ladder();
        prop_assert_eq!(ladder[0], i0);
        prop_assert_eq!(*ladder.last().expect("k ≥ 2"), 1.0);
        prop_assert!(ladder.windows(2).all(|w| w[0] <= w[1] && w[1].is_finite()));
    }

    #[test]
    fn the_gamma_lut_is_monotonic(
        i0 in 1e-6f64..0.99,
        k in 2u32..=512,
        gamma in GAMMA_RANGE,
        k_crt in 0.5f64..4.0,
    ) {
        let levels = Levels::try_new(i0, k).expect("valid");
        let lut = gamma_lut(&levels, k_crt, gamma).expect("valid CRT");
        prop_assert_eq!(lut.len(), k as usize);
        for pair in lut.windows(2) {
            prop_assert!(pair[0].intensity <= pair[1].intensity);
            prop_assert!(pair[0].voltage <= pair[1].voltage);
            prop_assert!(pair[0].code8 <= pair[1].code8);
        }
        for entry in &lut {
            prop_assert!((0.0..=1.0).contains(&entry.voltage));
            let expected = (entry.intensity / k_crt).powf(1.0 / gamma).min(1.0);
            prop_assert!((entry.voltage - expected).abs() < 1e-12);
        }
    }
}

// ---- Gamma ----

#[test]
fn the_lut_refuses_a_bad_crt() {
    let levels = Levels::try_new(0.02, 64).expect("valid");
    for (k_crt, gamma) in [
        (0.0, 2.2),
        (f64::NAN, 2.2),
        (1.0, 0.5),
        (1.0, f64::INFINITY),
    ] {
        assert!(matches!(
            gamma_lut(&levels, k_crt, gamma),
            Err(Error::Input(_))
        ));
    }
}

#[test]
fn crt_functions_never_make_nan_from_the_signal() {
    for v in [f64::NAN, -1.0, 0.0, 0.5, 2.0, f64::INFINITY] {
        assert!(crt_intensity(v, 1.0, 2.2).is_finite());
        assert!((0.0..=1.0).contains(&voltage(v, 1.0, 2.2)));
    }
}

#[test]
fn the_ramps_canvas_shows_each_ramp_in_its_band() {
    let (width, height) = (64, 48);
    let pixmap = ramps(2.2, 1.0, width, height, CanvasStyle::default()).expect("valid");
    for ramp in Ramp::ALL {
        let rect = ramp_rect(ramp, width, height).expect("band");
        let y = (rect.top() + rect.height() / 2.0) as u32;
        let samples = ramp.samples(width, 1.0, 2.2);
        for x in [0, 20, 40, 63] {
            let pixel = pixmap.pixel(x, y).expect("inside");
            assert_eq!(
                pixel.red(),
                srgb8_from_linear(samples[x as usize]),
                "{}",
                ramp.name()
            );
        }
    }
    // Corrected, the middle of the ramp emits half the light of white.
    let corrected = ramp_rect(Ramp::Corrected, width, height).expect("band");
    let middle = Ramp::Corrected.displayed(0.5, 1.0, 2.2);
    assert!((middle - 0.5).abs() < 1e-12);
    assert!(corrected.height() > 0.0);
    assert!(ramps(f64::NAN, 1.0, width, height, CanvasStyle::default()).is_none());
}

#[test]
fn the_ladder_canvas_paints_each_level() {
    let levels = Levels::try_new(0.02, 8).expect("valid");
    let pixmap = ladder(&levels, 160, 20, CanvasStyle::default()).expect("valid");
    for j in 0..8 {
        let rect = swatch_rect(&levels, 160, 20, j).expect("wide swatches");
        let pixel = pixmap
            .pixel((rect.left() + 2.0) as u32, 10)
            .expect("inside");
        assert_eq!(pixel.red(), srgb8_from_linear(levels.intensity(j)));
    }
    // More levels than columns: still drawn, each column one level.
    let many = Levels::try_new(0.02, 4096).expect("valid");
    assert!(ladder(&many, 100, 4, CanvasStyle::default()).is_some());
    assert!(swatch_rect(&many, 100, 4, 7).is_none());
}

// ---- Patterns ----

#[test]
fn n_by_n_patterns_give_n_squared_plus_one_levels() {
    for n in N_RANGE {
        let cells: HashSet<Vec<bool>> = (0..=n * n)
            .map(|j| pattern(n, j).expect("level in range"))
            .collect();
        assert_eq!(cells.len() as u32, n * n + 1, "n = {n}");
        for j in 0..=n * n {
            let white = pattern(n, j)
                .expect("level")
                .iter()
                .filter(|&&b| !b)
                .count();
            assert_eq!(white as u32, j, "n = {n}, level {j}");
        }
        assert!(pattern(n, n * n + 1).is_err());
    }
    assert!(pattern(1, 0).is_err() && pattern(9, 0).is_err());
}

#[test]
fn the_notes_two_by_two_example_has_five_levels() {
    let levels: Vec<usize> = (0..=4)
        .map(|j| pattern(2, j).expect("level").iter().filter(|&&b| b).count())
        .collect();
    assert_eq!(levels, [4, 3, 2, 1, 0]);
}

#[test]
fn every_level_is_reproduced_exactly_by_the_ordered_dithers() {
    for n in N_RANGE {
        let top = n * n;
        for method in [Method::ClusteredDot, Method::Bayer] {
            let orders = match method {
                Method::Bayer => bayer_order(n),
                _ => clustered_order(n),
            }
            .expect("n in range");
            assert_eq!(orders.len() as u32, top);
            let mut means = HashSet::new();
            for j in 0..=top {
                let level = (f64::from(j) / f64::from(top)) as f32;
                let image = GreyImage::flat(3 * n, 2 * n, level).expect("valid");
                let bitmap = run(&image, method, n);
                let expected = f64::from(j) / f64::from(top);
                assert_eq!(bitmap.mean(), expected, "{method:?} n = {n} j = {j}");
                means.insert(bitmap.mean().to_bits());
                if method == Method::ClusteredDot {
                    // Flat areas get exactly the notes' pattern, tiled.
                    let cell = pattern(n, j).expect("level");
                    for (i, &ink) in bitmap.ink.iter().enumerate() {
                        let (x, y) = (i as u32 % (3 * n), i as u32 / (3 * n));
                        assert_eq!(ink, cell[((y % n) * n + x % n) as usize]);
                    }
                }
            }
            assert_eq!(means.len() as u32, top + 1);
        }
    }
}

// ---- Ties ----

#[test]
fn threshold_ties_go_to_white() {
    let half = GreyImage::flat(5, 3, 0.5).expect("valid");
    assert!(run(&half, Method::Threshold, 2).ink.iter().all(|&ink| !ink));
    let below = GreyImage::flat(5, 3, 0.5 - f32::EPSILON).expect("valid");
    assert!(run(&below, Method::Threshold, 2).ink.iter().all(|&ink| ink));
    // Floyd–Steinberg's first pixel sees the same tie.
    assert!(!run(&half, Method::FloydSteinberg, 2).ink[0]);
}

#[test]
fn a_grey_on_a_level_boundary_takes_the_lighter_level() {
    for n in N_RANGE {
        let top = n * n;
        for method in [Method::ClusteredDot, Method::Bayer] {
            for j in 0..top {
                let boundary = level_boundary(n, j);
                let on = GreyImage::flat(n, n, boundary).expect("valid");
                assert_eq!(
                    run(&on, method, n).mean(),
                    f64::from(j + 1) / f64::from(top),
                    "{method:?} n = {n} boundary {j}|{}",
                    j + 1
                );
                let just_below = GreyImage::flat(n, n, boundary.next_down()).expect("valid");
                assert_eq!(
                    run(&just_below, method, n).mean(),
                    f64::from(j) / f64::from(top)
                );
            }
        }
    }
}

#[test]
fn only_the_ordered_dithers_depend_on_n() {
    let image = GreyImage::test_chart(60, 40).expect("valid");
    for method in Method::ALL {
        let results: HashSet<Vec<bool>> = N_RANGE.map(|n| run(&image, method, n).ink).collect();
        assert_eq!(results.len() > 1, method.uses_n(), "{}", method.name());
    }
}

// ---- Hard cases ----

#[test]
fn tiny_black_and_white_images_work_with_every_method() {
    for method in Method::ALL {
        for n in [2, 5, 8] {
            for (width, height) in [(1, 1), (1, 7), (7, 1), (9, 9)] {
                let black = run(&GreyImage::flat(width, height, 0.0).expect("ok"), method, n);
                assert!(black.ink.iter().all(|&ink| ink), "{method:?}");
                let white = run(&GreyImage::flat(width, height, 1.0).expect("ok"), method, n);
                assert!(white.ink.iter().all(|&ink| !ink), "{method:?}");
                assert_eq!((white.width, white.height), (width, height));
            }
        }
        let one = GreyImage::try_new(1, 1, vec![0.7]).expect("valid");
        assert_eq!(run(&one, method, 4).ink.len(), 1);
    }
}

#[test]
fn cancelling_returns_none() {
    let image = GreyImage::test_chart(300, 200).expect("valid");
    for method in Method::ALL {
        let mut stop = |_| false;
        assert_eq!(halftone(&image, method, 4, &mut stop).expect("valid"), None);
    }
    let mut stop = |_| false;
    assert!(compare(&image, 4, &mut stop).expect("valid").is_none());
    // Cancelling half way through also stops.
    let large = GreyImage::gradient(1000, 1000).expect("valid");
    let mut calls = 0;
    let mut stop_later = |f: f32| {
        calls += 1;
        f < 0.5
    };
    assert!(
        compare(&large, 4, &mut stop_later)
            .expect("valid")
            .is_none()
    );
    assert!(calls > 2);
}

#[test]
fn progress_rises_to_one() {
    let image = GreyImage::gradient(700, 400).expect("valid");
    let mut seen = Vec::new();
    let mut record = |f: f32| {
        seen.push(f);
        true
    };
    assert!(
        halftone(&image, Method::FloydSteinberg, 2, &mut record)
            .expect("valid")
            .is_some()
    );
    assert!(seen.len() > 2);
    assert!(seen.windows(2).all(|w| w[0] <= w[1]));
    assert_eq!((seen[0], *seen.last().expect("reported")), (0.0, 1.0));
}

#[test]
fn bad_inputs_are_refused_not_panicked_on() {
    let image = GreyImage::flat(4, 4, 0.5).expect("valid");
    assert!(halftone(&image, Method::ClusteredDot, 9, &mut never_cancel()).is_err());
    assert!(halftone(&image, Method::Threshold, 1, &mut never_cancel()).is_err());
    let broken = GreyImage {
        width: 4,
        height: 4,
        pixels: vec![0.5; 3],
    };
    assert!(halftone(&broken, Method::FloydSteinberg, 2, &mut never_cancel()).is_err());
    assert!(GreyImage::try_new(2, 2, vec![0.5; 3]).is_err());
    assert!(GreyImage::try_new(1, 1, vec![f32::NAN]).is_err());
    assert!(GreyImage::try_new(1, 1, vec![1.5]).is_err());
    assert!(GreyImage::gradient(0, 10).is_err());
    assert!(GreyImage::flat(10, 10, -0.1).is_err());
    assert!(GreyImage::test_chart(100_000, 100_000).is_err());
    // NaN smuggled in past `try_new` prints as black and does not spread.
    let mut nan = GreyImage::flat(8, 8, 1.0).expect("valid");
    nan.pixels[0] = f32::NAN;
    let fs = run(&nan, Method::FloydSteinberg, 2);
    assert!(fs.ink[0] && fs.ink[1..].iter().filter(|&&i| i).count() <= 1);
}

// ---- Floyd–Steinberg and the measures ----

#[test]
fn floyd_steinberg_preserves_the_mean_of_a_gradient() {
    let image = GreyImage::gradient(256, 64).expect("valid");
    assert_eq!(image.mean(), 0.5);
    let bitmap = run(&image, Method::FloydSteinberg, 2);
    let error = mean_intensity_error(&image, &bitmap).expect("same size");
    assert!(error < 2e-3, "mean error {error}");
    // Threshold gets the gradient's mean by symmetry, but not its look.
    let threshold = run(&image, Method::Threshold, 2);
    let blurred = |b: &Bitmap| rmse_blurred(&image, b, 1.5).expect("same size");
    assert!(blurred(&bitmap) < blurred(&threshold) / 3.0);
}

#[test]
fn measures_refuse_mismatched_sizes_and_bad_blurs() {
    let image = GreyImage::flat(4, 4, 0.5).expect("valid");
    let other = run(
        &GreyImage::flat(4, 5, 0.5).expect("valid"),
        Method::Threshold,
        2,
    );
    assert!(mean_intensity_error(&image, &other).is_none());
    assert!(rmse_blurred(&image, &other, 1.0).is_none());
    let same = run(&image, Method::Threshold, 2);
    assert!(rmse_blurred(&image, &same, f64::NAN).is_none());
    assert!(rmse_blurred(&image, &same, -1.0).is_none());
    assert!(rmse_blurred(&image, &same, 100.0).is_none());
    // All white against 0.5, unblurred: every pixel is off by ½.
    assert_eq!(rmse_blurred(&image, &same, 0.0), Some(0.5));
}

#[test]
fn compare_measures_every_method_on_the_same_input() {
    let image = GreyImage::test_chart(240, 160).expect("valid");
    let results = compare(&image, 4, &mut never_cancel())
        .expect("valid")
        .expect("not cancelled");
    let methods: Vec<Method> = results.iter().map(|c| c.method).collect();
    assert_eq!(methods, Method::ALL);
    for c in &results {
        assert_eq!(c.bitmap, run(&image, c.method, 4), "{}", c.method.name());
        assert_eq!(Some(c.mean_error), mean_intensity_error(&image, &c.bitmap));
        let rmse = rmse_blurred(&image, &c.bitmap, 1.5).expect("same size");
        assert!((c.rmse - rmse).abs() < 1e-9);
        assert!(c.ns_per_pixel.is_finite() && c.ns_per_pixel >= 0.0);
    }
    // Diffusion looks closest to the original, thresholding furthest.
    let rmse = |m: Method| results.iter().find(|c| c.method == m).expect("listed").rmse;
    assert!(rmse(Method::FloydSteinberg) < rmse(Method::Threshold));
    assert!(rmse(Method::Bayer) < rmse(Method::Threshold));
}

// ---- Images ----

#[test]
fn synthetic_pictures_are_deterministic_and_in_range() {
    let a = GreyImage::test_chart(320, 240).expect("valid");
    assert_eq!(a, GreyImage::test_chart(320, 240).expect("valid"));
    assert!(a.pixels.iter().all(|p| (0.0..=1.0).contains(p)));
    let distinct: HashSet<u32> = a.pixels.iter().map(|p| p.to_bits()).collect();
    assert!(distinct.len() > 200, "a rich picture, not a few flat areas");
    assert!(a.pixels.contains(&0.0) && a.pixels.contains(&1.0));
    for (w, h) in [(1, 1), (2, 3), (17, 5)] {
        assert!(GreyImage::test_chart(w, h).is_ok());
    }
    let ramp = GreyImage::gradient(4, 1).expect("valid");
    assert_eq!(ramp.pixels, [0.125, 0.375, 0.625, 0.875]);
}

fn temp_path(name: &str) -> std::path::PathBuf {
    std::env::temp_dir().join(format!("rasterlab-light-{}-{name}", std::process::id()))
}

#[test]
fn a_malformed_file_is_a_file_error() {
    let path = temp_path("broken.png");
    std::fs::write(&path, b"\x89PNG\r\n\x1a\nthis is not really a png").expect("temp file");
    let result = load_grey(&path);
    std::fs::remove_file(&path).ok();
    match result {
        Err(Error::File { path: p, message }) => {
            assert_eq!(p, path);
            assert!(message.contains("cannot decode"), "{message}");
        }
        other => panic!("expected a file error, got {other:?}"),
    }
    let text = temp_path("notes.txt");
    std::fs::write(&text, "plain text").expect("temp file");
    let result = load_grey(&text);
    std::fs::remove_file(&text).ok();
    assert!(matches!(result, Err(Error::File { message, .. }) if message.contains("PNG or JPEG")));
    assert!(matches!(
        load_grey(&temp_path("missing.png")),
        Err(Error::File { .. })
    ));
}

#[test]
fn png_and_jpeg_load_as_linear_luminance() {
    // A 2 × 1 PNG: sRGB mid grey 188 (linear ≈ 0.5) and pure green (linear luminance 0.7152).
    let png = temp_path("two.png");
    let mut rgb = image::RgbImage::new(2, 1);
    rgb.put_pixel(0, 0, image::Rgb([188, 188, 188]));
    rgb.put_pixel(1, 0, image::Rgb([0, 255, 0]));
    rgb.save(&png).expect("writes a PNG");
    let grey = load_grey(&png).expect("valid PNG");
    std::fs::remove_file(&png).ok();
    assert_eq!((grey.width, grey.height), (2, 1));
    assert!((grey.pixels[0] - 0.5029).abs() < 1e-3);
    assert!((grey.pixels[1] - 0.7152).abs() < 1e-6);
    // Transparent pixels are white paper.
    let rgba = image::DynamicImage::ImageRgba8(image::RgbaImage::from_pixel(
        1,
        1,
        image::Rgba([0, 0, 0, 0]),
    ));
    assert_eq!(GreyImage::from_image(&rgba).expect("valid").pixels, [1.0]);
    // 16-bit images take the general path.
    let deep = image::DynamicImage::ImageLuma16(image::ImageBuffer::from_pixel(
        1,
        1,
        image::Luma([u16::MAX]),
    ));
    assert!((GreyImage::from_image(&deep).expect("valid").pixels[0] - 1.0).abs() < 1e-6);

    let jpeg = temp_path("flat.jpg");
    image::DynamicImage::ImageRgb8(image::RgbImage::from_pixel(16, 16, image::Rgb([188; 3])))
        .save(&jpeg)
        .expect("writes a JPEG");
    let grey = load_grey(&jpeg).expect("valid JPEG");
    std::fs::remove_file(&jpeg).ok();
    assert_eq!((grey.width, grey.height), (16, 16));
    assert!((grey.mean() - 0.5029).abs() < 0.01);
}

#[test]
fn a_huge_image_is_refused_from_its_header() {
    // A valid PNG header claiming 10⁵ × 10⁵ pixels, with no image data behind it.
    let path = temp_path("huge.png");
    let mut bytes = b"\x89PNG\r\n\x1a\n".to_vec();
    let mut ihdr = b"IHDR".to_vec();
    ihdr.extend(100_000u32.to_be_bytes());
    ihdr.extend(100_000u32.to_be_bytes());
    ihdr.extend([8, 0, 0, 0, 0]);
    bytes.extend(13u32.to_be_bytes());
    bytes.extend(&ihdr);
    bytes.extend(crc32(&ihdr).to_be_bytes());
    // An empty IDAT and IEND: the decoder reads up to the first data chunk before it answers.
    for chunk in [b"IDAT", b"IEND"] {
        bytes.extend(0u32.to_be_bytes());
        bytes.extend(chunk);
        bytes.extend(crc32(chunk).to_be_bytes());
    }
    std::fs::write(&path, &bytes).expect("temp file");
    let result = load_grey(&path);
    std::fs::remove_file(&path).ok();
    assert!(
        matches!(&result, Err(Error::File { message, .. }) if message.contains("megapixels")),
        "{result:?}"
    );
}

/// The CRC-32 of PNG chunks (ISO 3309), bit by bit: short inputs only.
fn crc32(bytes: &[u8]) -> u32 {
    let mut crc = !0u32;
    for &b in bytes {
        crc ^= u32::from(b);
        for _ in 0..8 {
            crc = if crc & 1 == 1 {
                (crc >> 1) ^ 0xedb8_8320
            } else {
                crc >> 1
            };
        }
    }
    !crc
}

// ---- Canvases ----

#[test]
fn pixmaps_show_images_and_bitmaps_pixel_for_pixel() {
    let image = GreyImage::try_new(3, 1, vec![0.0, 0.5, 1.0]).expect("valid");
    let pixmap = pixmap_from_grey(&image).expect("valid");
    let reds: Vec<u8> = (0..3)
        .map(|x| pixmap.pixel(x, 0).expect("in").red())
        .collect();
    assert_eq!(reds, [0, srgb8_from_linear(0.5), 255]);
    let bitmap = Bitmap {
        width: 2,
        height: 1,
        ink: vec![true, false],
    };
    let pixmap = pixmap_from_bitmap(&bitmap).expect("valid");
    assert_eq!(pixmap.pixel(0, 0).expect("in").red(), 0);
    assert_eq!(pixmap.pixel(1, 0).expect("in").red(), 255);
    assert_eq!(bitmap.intensity().pixels, [0.0, 1.0]);
    let broken = Bitmap {
        width: 2,
        height: 2,
        ink: vec![true],
    };
    assert!(pixmap_from_bitmap(&broken).is_none());
}

#[test]
fn the_pattern_table_shows_each_level() {
    let n = 3;
    let cell_px = 8;
    let table = pattern_table(n, cell_px, CanvasStyle::default()).expect("valid");
    for j in 0..=n * n {
        let rect = pattern_cell_rect(n, cell_px, j).expect("level");
        let cell = pattern(n, j).expect("level");
        for (i, &ink) in cell.iter().enumerate() {
            let (dx, dy) = (i as u32 % n, i as u32 / n);
            // The centre of the dot, away from the grid lines.
            let x = rect.left() as u32 + dx * cell_px + cell_px / 2;
            let y = rect.top() as u32 + dy * cell_px + cell_px / 2;
            let red = table.pixel(x, y).expect("inside").red();
            assert_eq!(red, if ink { 0 } else { 255 }, "level {j} dot {i}");
        }
    }
}
