//! The Colour lesson's core against published colorimetric values (notes §5.2).

use glam::{DMat3, DVec2, DVec3};
use proptest::prelude::*;
use rasterlab::colour::cie::{
    LUMINOUS_EFFICACY, Rule, STEPS_NM, chromaticity, cmf_1nm, cmf_5nm, locus_contains,
    spectral_locus, xyz_from_spectrum, xyz_normalised,
};
use rasterlab::colour::metamer::metamer_pair;
use rasterlab::colour::rgb::{
    LINEAR_SRGB_FROM_XYZ, XYZ_FROM_LINEAR_SRGB, fit_to_gamut, rgb_for_chromaticity, srgb_decode,
    srgb_encode, srgb8_from_rgb,
};
use rasterlab::colour::spectrum::{Spectrum, parse_csv};
use rasterlab::colour::yiq::{RGB_FROM_YIQ, YIQ_FROM_RGB, rgb_from_yiq, yiq_from_rgb};
use rasterlab::lessons::Check;
use rasterlab::lessons::colour::{ColourLesson, Source, presets};

fn xy_of(spectrum: &Spectrum, step_nm: u32, rule: Rule) -> DVec2 {
    chromaticity(xyz_from_spectrum(spectrum, step_nm, rule))
        .expect("visible light")
        .truncate()
}

fn assert_close(actual: DVec2, expected: DVec2, tolerance: f64, what: &str) {
    assert!(
        (actual - expected).abs().max_element() <= tolerance,
        "{what}: {actual} vs {expected} (tolerance {tolerance})"
    );
}

#[test]
fn d65_lands_on_its_published_chromaticity() {
    // CIE 015: D65 is (0.31272, 0.32903) summed at 5 nm over 360–830 nm; sRGB rounds it to
    // (0.3127, 0.3290).
    let xy = xy_of(&Spectrum::D65, 5, Rule::Rectangle);
    assert_close(xy, DVec2::new(0.3127, 0.3290), 1e-4, "D65 at 5 nm");
    assert_close(xy, DVec2::new(0.31272, 0.32903), 3e-5, "D65 to five places");
    // At 1 and 10 nm it stays within 1.2e-4; at 20 nm the samples skip D65's 10 nm
    // structure and the point moves by 1.5e-3 — the step matters.
    for (step, tolerance) in [(1, 1e-4), (10, 1.2e-4), (20, 2e-3)] {
        for rule in Rule::ALL {
            assert_close(
                xy_of(&Spectrum::D65, step, rule),
                DVec2::new(0.3127, 0.3290),
                tolerance,
                &format!("D65 at {step} nm"),
            );
        }
    }
}

#[test]
fn the_spectral_locus_is_the_tables_own_chromaticity() {
    let locus = spectral_locus();
    let rows = cmf_1nm().samples();
    assert_eq!(locus.len(), rows.len());
    for ((wavelength, xy), (row_nm, cmf)) in locus.iter().zip(rows) {
        assert_eq!(wavelength, row_nm);
        let sum = cmf.x + cmf.y + cmf.z;
        assert_close(
            *xy,
            DVec2::new(cmf.x / sum, cmf.y / sum),
            1e-15,
            "locus point",
        );
    }
    // Published points of the CIE 1931 locus: 520 nm (0.07430, 0.83380), 700 nm
    // (0.73469, 0.26531).
    let at = |nm: f64| locus.iter().find(|(w, _)| *w == nm).expect("in table").1;
    assert_close(at(520.0), DVec2::new(0.0743, 0.8338), 1e-4, "520 nm");
    assert_close(at(700.0), DVec2::new(0.73469, 0.26531), 1e-5, "700 nm");
    // A monochromatic light's chromaticity is the locus point, whatever the step.
    for step in STEPS_NM {
        let mono = Spectrum::Monochromatic {
            wavelength_nm: 520.0,
        };
        assert_close(
            xy_of(&mono, step, Rule::Trapezoid),
            at(520.0),
            1e-15,
            "mono",
        );
    }
}

#[test]
fn the_locus_encloses_every_light_and_nothing_else() {
    assert!(locus_contains(DVec2::new(0.3127, 0.3290)));
    assert!(
        locus_contains(DVec2::new(0.64, 0.33)),
        "sRGB red is a real colour"
    );
    assert!(!locus_contains(DVec2::new(0.05, 0.05)));
    assert!(!locus_contains(DVec2::new(0.7, 0.7)));
    assert!(!locus_contains(DVec2::new(0.3, -0.01)));
}

#[test]
fn the_srgb_matrices_are_inverse_and_read_as_published() {
    let product = LINEAR_SRGB_FROM_XYZ * XYZ_FROM_LINEAR_SRGB;
    let error = (product - DMat3::IDENTITY).to_cols_array();
    assert!(error.iter().all(|e| e.abs() < 1e-6), "{product}");
    // Column-major storage, row-major reading: RGB red (1, 0, 0) is the first *column* of the
    // standard's printed matrix, and its chromaticity is the red primary (0.64, 0.33).
    let red = XYZ_FROM_LINEAR_SRGB * DVec3::X;
    assert!(
        (red - DVec3::new(0.4124, 0.2126, 0.0193))
            .abs()
            .max_element()
            < 1e-4
    );
    let xy = chromaticity(red).expect("red").truncate();
    assert_close(xy, DVec2::new(0.64, 0.33), 1e-9, "red primary");
    // The published four-decimal inverse.
    let published = [
        [3.2406, -1.5372, -0.4986],
        [-0.9689, 1.8758, 0.0415],
        [0.0557, -0.2040, 1.0570],
    ];
    for (r, row) in published.iter().enumerate() {
        for (c, value) in row.iter().enumerate() {
            assert!((LINEAR_SRGB_FROM_XYZ.row(r)[c] - value).abs() < 5e-4);
        }
    }
    // D65 white has RGB (1, 1, 1).
    let white =
        xyz_normalised(xyz_from_spectrum(&Spectrum::D65, 5, Rule::Trapezoid)).expect("luminous");
    let rgb = LINEAR_SRGB_FROM_XYZ * white;
    assert!((rgb - DVec3::ONE).abs().max_element() < 1e-3, "{rgb}");
    assert!(fit_to_gamut(rgb).in_gamut);
    assert_eq!(srgb8_from_rgb(rgb), [255, 255, 255]);
}

#[test]
fn the_srgb_transfer_function_at_its_published_points() {
    assert_eq!(srgb_encode(0.0), 0.0);
    assert!((srgb_encode(0.003_130_8) - 0.040_45).abs() < 1e-6);
    assert!((srgb_decode(0.040_45) - 0.003_130_8).abs() < 1e-6);
    assert!((srgb_encode(1.0) - 1.0).abs() < 1e-12);
    // The two pieces meet: 12.92 · 0.0031308 = 1.055 · 0.0031308^(1/2.4) − 0.055 to 1e-7.
    let linear_piece = 12.92 * 0.003_130_8;
    let power_piece = 1.055 * 0.003_130_8_f64.powf(1.0 / 2.4) - 0.055;
    assert!((linear_piece - power_piece).abs() < 1e-7);
}

#[test]
fn planckian_chromaticities_match_published_values() {
    // Illuminant A (2856 K, CIE 015) and points of the Planckian locus (Wyszecki & Stiles),
    // CIE 1931 2°.
    let cases = [
        (1000.0, 0.6528, 0.3444),
        (1500.0, 0.5857, 0.3931),
        (2000.0, 0.5267, 0.4133),
        (2856.0, 0.44757, 0.40745),
        (4000.0, 0.3805, 0.3768),
        (5000.0, 0.3451, 0.3516),
        (6504.0, 0.3135, 0.3237),
        (10000.0, 0.2807, 0.2884),
    ];
    for (kelvin, x, y) in cases {
        let xy = xy_of(&Spectrum::BlackBody { kelvin }, 1, Rule::Trapezoid);
        assert_close(xy, DVec2::new(x, y), 1e-3, &format!("{kelvin} K"));
    }
}

#[test]
fn steps_and_rules_converge() {
    let spectra = [
        Spectrum::D65,
        Spectrum::Flat,
        Spectrum::BlackBody { kelvin: 3000.0 },
        Spectrum::Sampled {
            samples: vec![[450.0, 0.0], [520.0, 80.0], [600.0, 10.0], [700.0, 0.0]],
        },
    ];
    for spectrum in &spectra {
        let fine = xyz_from_spectrum(spectrum, 1, Rule::Trapezoid);
        let mut previous_error = 0.0;
        for step in STEPS_NM {
            let a = xyz_from_spectrum(spectrum, step, Rule::Rectangle);
            let b = xyz_from_spectrum(spectrum, step, Rule::Trapezoid);
            // The rules differ only in the end samples, where the functions are ~1e-4 of
            // their peak.
            assert!(
                ((a - b) / fine.y).abs().max_element() < 1e-4,
                "{spectrum:?} {step}"
            );
            let error = ((b - fine) / fine.y).abs().max_element();
            assert!(error < 2e-2, "{spectrum:?} at {step} nm: {error}");
            assert!(error + 1e-12 >= previous_error * 0.5, "no wild jumps");
            previous_error = error;
        }
        // 5 nm is within 1e-3 of 1 nm for every smooth spectrum here.
        let five = xyz_from_spectrum(spectrum, 5, Rule::Trapezoid);
        assert!(((five - fine) / fine.y).abs().max_element() < 1e-3);
    }
    // A flat spectrum integrates the matching functions: ∫ȳ dλ ≈ 106.857 nm.
    let y = xyz_from_spectrum(&Spectrum::Flat, 1, Rule::Trapezoid).y / (100.0 * LUMINOUS_EFFICACY);
    assert!((y - 106.857).abs() < 0.01, "{y}");
    let five = cmf_5nm().samples().iter().map(|(_, c)| c.y).sum::<f64>() * 5.0;
    assert!((five - 106.857).abs() < 0.01, "{five}");
}

#[test]
fn line_spectra_are_exact_at_every_step() {
    let xyz = |step| xyz_from_spectrum(&Spectrum::Sodium, step, Rule::Rectangle);
    for step in STEPS_NM {
        assert_eq!(xyz(step), xyz(1));
    }
    let xy = xy_of(&Spectrum::Sodium, 5, Rule::Trapezoid);
    let mono = xy_of(
        &Spectrum::Monochromatic {
            wavelength_nm: 589.2,
        },
        5,
        Rule::Trapezoid,
    );
    assert_close(xy, mono, 2e-4, "sodium is nearly 589 nm");
    // 555 nm is the peak of ȳ = 1: a 1 W line there is 683 lm.
    let green = xyz_from_spectrum(
        &Spectrum::Monochromatic {
            wavelength_nm: 555.0,
        },
        5,
        Rule::Trapezoid,
    );
    assert!((green.y / 100.0 - 683.0).abs() < 1e-9);
}

#[test]
fn csv_parse_errors_name_the_line() {
    let text = "wavelength_nm,power\n400,1\n410,2\n# note\n420,oops\n";
    let message = parse_csv(text).expect_err("malformed").to_string();
    assert!(message.starts_with("line 5:"), "{message}");
    let message = parse_csv("400,1\n410,2\n405,3\n")
        .expect_err("unsorted")
        .to_string();
    assert!(message.starts_with("line 3:"), "{message}");
    let message = parse_csv("400,1\n410,-2\n")
        .expect_err("negative")
        .to_string();
    assert!(message.starts_with("line 2:"), "{message}");
}

#[test]
fn metamers_have_the_same_xyz_and_different_spectra() {
    let (yellow, mixture) = metamer_pair();
    assert_ne!(yellow, mixture);
    for rule in Rule::ALL {
        let a = xyz_from_spectrum(&yellow, 5, rule);
        let b = xyz_from_spectrum(&mixture, 5, rule);
        assert!(((a - b) / a.y).abs().max_element() < 1e-9, "{a} vs {b}");
    }
    // The spectra really differ: the mixture has no power at 580 nm, the yellow none at 620 nm
    // beyond its pedestal.
    assert_eq!(mixture.power(580.0), 0.0);
    assert!(yellow.power(580.0) > 99.0);
    assert!(mixture.power(620.0) > 10.0 * yellow.power(620.0));
    // Same swatch.
    let swatch = |s: &Spectrum| {
        let xyz = xyz_normalised(xyz_from_spectrum(s, 5, Rule::Trapezoid)).expect("light");
        srgb8_from_rgb(LINEAR_SRGB_FROM_XYZ * xyz)
    };
    assert_eq!(swatch(&yellow), swatch(&mixture));
    // At another step the match is close but no longer exact.
    let a = xyz_from_spectrum(&yellow, 1, Rule::Trapezoid);
    let b = xyz_from_spectrum(&mixture, 1, Rule::Trapezoid);
    let gap = ((a - b) / a.y).abs().max_element();
    assert!(gap > 1e-9 && gap < 5e-3, "{gap}");
    // And the drawn preset is the same yellow.
    let preset = presets()
        .into_iter()
        .find(|p| p.name == "Metamers")
        .expect("preset");
    assert_eq!(preset.case.spectrum(), yellow);
}

/// The Metamers preset once loaded a yellow peaking at 100.097, above the drawing's scale, so
/// the state it left failed its own check (a saved state was reset at the next start).
#[test]
fn the_metamers_preset_stays_within_the_drawing_scale() {
    for preset in presets() {
        assert_eq!(preset.case.check(), Ok(()), "{}", preset.name);
    }
}

#[test]
fn out_of_gamut_colours_are_flagged_and_mapped() {
    let deep_blue = ColourLesson {
        source: Source::Monochromatic,
        wavelength_nm: 460.0,
        ..ColourLesson::default()
    };
    let report = deep_blue.report();
    assert!(!report.gamut.in_gamut && report.gamut.negative && report.gamut.over_one);
    let shown = report.gamut.displayed;
    assert!(shown.min_element() >= 0.0 && (shown.max_element() - 1.0).abs() < 1e-12);
    // Desaturating toward grey keeps the hue: the shown chromaticity lies on the line from
    // D65 to the original, between them.
    let white = DVec2::new(0.3127, 0.3290);
    let original = report.xy.expect("light") - white;
    let mapped = chromaticity(XYZ_FROM_LINEAR_SRGB * shown)
        .expect("shown")
        .truncate()
        - white;
    assert!(original.perp_dot(mapped).abs() < 1e-3 * original.length());
    assert!(mapped.dot(original) > 0.0 && mapped.length() < original.length());
    // Inside the triangle, a chromaticity's brightest colour has exactly that chromaticity.
    let inside = DVec2::new(0.4, 0.4);
    let rgb = rgb_for_chromaticity(inside);
    assert!((rgb.max_element() - 1.0).abs() < 1e-12);
    assert_close(
        chromaticity(XYZ_FROM_LINEAR_SRGB * rgb)
            .expect("colour")
            .truncate(),
        inside,
        1e-9,
        "brightest in gamut",
    );
    assert_eq!(rgb_for_chromaticity(DVec2::new(0.3, 0.0)), DVec3::ZERO);
    assert_eq!(fit_to_gamut(DVec3::NAN).displayed, DVec3::ZERO);
}

#[test]
fn the_report_agrees_with_the_pieces() {
    let lesson = ColourLesson {
        source: Source::BlackBody,
        kelvin: 6000.0,
        ..ColourLesson::default()
    };
    let report = lesson.report();
    assert!((report.xyz.y - 1.0).abs() < 1e-12);
    let xy = report.xy.expect("light");
    assert_close(xy, DVec2::new(0.3221, 0.3318), 1e-3, "6000 K");
    // As bright as the display's white (Y = 1), a light warmer than D65 needs R > 1: inside
    // the triangle, but too bright, so the swatch is scaled down.
    assert!(
        !report.gamut.negative && report.gamut.over_one,
        "{}",
        report.rgb_linear
    );
    let encoded = report.gamut.displayed.to_array().map(srgb_encode);
    assert_eq!(report.yiq, yiq_from_rgb(DVec3::from_array(encoded)));
    assert_eq!(report.srgb8, srgb8_from_rgb(report.rgb_linear));
    for preset in presets() {
        let report = preset.case.report();
        assert!(
            report.xyz.is_finite() && report.yiq.is_finite(),
            "{}",
            preset.name
        );
        assert!(report.xy.is_some(), "{}", preset.name);
    }
}

#[test]
fn yiq_inverse_is_exact() {
    let product = RGB_FROM_YIQ * YIQ_FROM_RGB;
    let error = (product - DMat3::IDENTITY).to_cols_array();
    assert!(error.iter().all(|e| e.abs() < 1e-12));
}

proptest! {
    #![proptest_config(crate::proptest_config())]
    #[test]
    fn yiq_round_trips(r in 0.0f64..=1.0, g in 0.0f64..=1.0, b in 0.0f64..=1.0) {
        let rgb = DVec3::new(r, g, b);
        let back = rgb_from_yiq(yiq_from_rgb(rgb));
        prop_assert!((back - rgb).abs().max_element() < 1e-12);
        let yiq = yiq_from_rgb(rgb);
        prop_assert!((0.0..=1.0).contains(&yiq.x));
        prop_assert!(yiq.y.abs() <= 0.596 + 1e-12 && yiq.z.abs() <= 0.523 + 1e-12);
    }

    #[test]
    fn gamut_mapping_always_displays(r in -10.0f64..10.0, g in -10.0f64..10.0, b in -10.0f64..10.0) {
        let report = fit_to_gamut(DVec3::new(r, g, b));
        let shown = report.displayed;
        prop_assert!(shown.min_element() >= 0.0 && shown.max_element() <= 1.0);
        prop_assert_eq!(report.in_gamut, !report.negative && !report.over_one);
    }
}
