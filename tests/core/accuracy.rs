//! The cost-of-accuracy measurements: every error metric on a case with a known answer, the
//! Pareto front, CSV and JSON shapes, cancelling and the readout. Nothing here asserts on time.

use glam::IVec2;
use rasterlab::accuracy::circles::{CircleError, CircleMethod, plotted};
use rasterlab::accuracy::colour::{REFERENCE_STEP_NM, reference_xy, spectra};
use rasterlab::accuracy::lines::{LineError, LineVariant, segments};
use rasterlab::accuracy::shading::{ShadingError, reference, scene, variant_name};
use rasterlab::accuracy::transforms::{drift, product_error, product_workload};
use rasterlab::accuracy::{Row, Topic, measure, pareto_front, readout, to_csv};
use rasterlab::colour::cie::{Rule, chromaticity, cmf_1nm, cmf_5nm, xyz_from_spectrum};
use rasterlab::raster::circle::CircleVariant;
use rasterlab::scene::Shading;
use rasterlab::shade::render::render;

fn rows(topic: Topic) -> Vec<Row> {
    measure(topic, true, &mut |_| true).expect("not cancelled")
}

fn find<'a>(rows: &'a [Row], variant: &str) -> &'a Row {
    rows.iter()
        .find(|r| r.variant == variant)
        .unwrap_or_else(|| panic!("no row {variant}"))
}

fn metric(rows: &[Row], variant: &str, name: &str) -> f64 {
    find(rows, variant).error(name).expect("the metric")
}

#[test]
fn the_midpoint_set_differs_from_itself_nowhere() {
    for (a, b) in segments(200, 1) {
        let e = LineError::of(a, b, &LineVariant::Midpoint.pixels(a, b));
        assert_eq!(e.differing_pixels, 0);
        assert!(e.max_distance <= 0.5 + 1e-12, "{a} {b}: {}", e.max_distance);
    }
}

#[test]
fn dda_and_wu_agree_with_the_midpoint_line_without_ties() {
    // 3k/7 is never an odd multiple of ½, so nothing is a tie.
    let (a, b) = (IVec2::ZERO, IVec2::new(7, 3));
    for variant in [LineVariant::DdaF64, LineVariant::DdaF32, LineVariant::Wu] {
        let e = LineError::of(a, b, &variant.pixels(a, b));
        assert_eq!(e.differing_pixels, 0, "{variant:?}");
    }
    // Slope ½ has ties at x = 1 and x = 3; the DDA rounds them up, the symmetric rule down.
    let b = IVec2::new(4, 2);
    let e = LineError::of(a, b, &LineVariant::DdaF64.pixels(a, b));
    assert_eq!(e.differing_pixels, 4);
}

#[test]
fn wu_lights_two_pixels_per_column_within_one_pixel() {
    let (a, b) = (IVec2::new(3, 1), IVec2::new(40, 17));
    let pixels = LineVariant::Wu.pixels(a, b);
    assert!(pixels.len() > 38, "two pixels in most columns");
    let e = LineError::of(a, b, &pixels);
    assert!(e.max_distance < 1.0);
    assert!(
        (e.coverage - 38.0).abs() < 1e-4,
        "one unit of coverage per column"
    );
}

#[test]
fn tiny_skia_hairline_covers_a_horizontal_line() {
    let (a, b) = (IVec2::new(2, 5), IVec2::new(30, 5));
    let pixels = LineVariant::TinySkia.pixels(a, b);
    let e = LineError::of(a, b, &pixels);
    assert!(e.coverage > 20.0, "{e:?}");
    assert!(e.weighted_distance / e.coverage < 0.1, "{e:?}");
    assert!(e.differing_pixels <= 2, "{e:?}");
}

#[test]
fn line_rows_show_the_slope_intercept_gaps_and_the_f32_drift() {
    let rows = rows(Topic::Lines);
    let names: Vec<&str> = rows.iter().map(|r| r.variant.as_str()).collect();
    assert_eq!(
        names,
        LineVariant::ALL.map(LineVariant::name),
        "every variant, in order"
    );
    assert_eq!(metric(&rows, "midpoint", "differing_pixels"), 0.0);
    let gaps = metric(&rows, "y = mx + b", "differing_pixels");
    assert!(gaps > 0.1 * rows[0].items as f64, "{gaps}");
    assert!(
        metric(&rows, "DDA f32", "differing_pixels") > metric(&rows, "DDA f64", "differing_pixels")
    );
    assert!(rows.iter().all(|r| r.items == rows[0].items));
}

#[test]
fn too_few_parametric_steps_leave_gaps_and_too_many_repeat() {
    let few = CircleError::of(
        100,
        &plotted(CircleMethod::Parametric(64), 100).expect("ok"),
    );
    assert!(few.gaps > 0);
    let many = CircleError::of(
        100,
        &plotted(CircleMethod::ParametricEightR, 100).expect("ok"),
    );
    assert_eq!(many.gaps, 0);
    assert!(many.duplicates > 0);
    let sqrt = CircleError::of(50, &plotted(CircleMethod::SqrtPerColumn, 50).expect("ok"));
    assert!(sqrt.gaps > 0, "the steep parts near x = ±R");
}

#[test]
fn the_midpoint_circles_are_within_half_a_pixel_without_gaps_or_repeats() {
    for variant in CircleVariant::ALL {
        for r in 1..=300 {
            let e = CircleError::of(r, &plotted(CircleMethod::Midpoint(variant), r).expect("ok"));
            assert!(e.max_radial_error <= 0.5, "{variant:?} R = {r}: {e:?}");
            assert_eq!((e.gaps, e.duplicates), (0, 0), "{variant:?} R = {r}");
        }
    }
    assert!(plotted(CircleMethod::SqrtPerColumn, -1).is_none());
}

#[test]
fn circle_rows_use_the_lessons_variant_names() {
    let rows = rows(Topic::Circles);
    for variant in CircleVariant::ALL {
        assert_eq!(metric(&rows, variant.cli_name(), "gaps"), 0.0);
    }
    assert!(metric(&rows, "parametric 64", "gaps") > 0.0);
}

#[test]
fn f64_products_beat_f32() {
    let (m, points) = product_workload(2000, 3);
    let f32_out: Vec<_> = points
        .iter()
        .map(|p| m.as_mat4().transform_point3(*p).as_dvec3())
        .collect();
    let f64_out: Vec<_> = points
        .iter()
        .map(|p| m.transform_point3(p.as_dvec3()))
        .collect();
    let (max32, rms32) = product_error(&m, &points, &f32_out);
    let (max64, rms64) = product_error(&m, &points, &f64_out);
    assert!(max64 < 1e-12 && max32 > 1e-7, "{max64} {max32}");
    assert!(rms64 * 1e6 < rms32);
    // The reference is exact for an exact product: the identity changes nothing.
    let identity = glam::DMat4::IDENTITY;
    let same: Vec<_> = points.iter().map(|p| p.as_dvec3()).collect();
    assert_eq!(product_error(&identity, &points, &same), (0.0, 0.0));
}

#[test]
fn reorthonormalization_bounds_drift_but_not_the_angle() {
    let (loose32, entry32) = drift(50_000, true, false);
    let (bound32, entry32_bound) = drift(50_000, true, true);
    assert!(
        bound32 < 1e-6 && loose32 > 100.0 * bound32,
        "{loose32} {bound32}"
    );
    assert!(entry32_bound > 1e-6, "the f32 step's angle error stays");
    assert!(entry32 > entry32_bound * 0.1);
    let (bound64, _) = drift(50_000, false, true);
    assert!(bound64 < 1e-14, "{bound64}");
}

#[test]
fn trapezoid_and_rectangle_agree_at_1_nm() {
    for s in spectra() {
        let xy = |rule| chromaticity(xyz_from_spectrum(&s, 1, rule)).expect("light");
        assert!(
            xy(Rule::Rectangle).distance(xy(Rule::Trapezoid)) < 1e-6,
            "{s:?}"
        );
    }
}

#[test]
fn the_colour_reference_has_converged() {
    for s in spectra() {
        let fine = reference_xy(&s, REFERENCE_STEP_NM).expect("light");
        let finer = reference_xy(&s, REFERENCE_STEP_NM / 2.0).expect("light");
        assert!(fine.distance(finer) < 1e-7, "{s:?}");
    }
    assert!(reference_xy(&spectra()[0], 0.0).is_none());
    // The 5 nm table is every fifth row of the 1 nm one, so coarse steps sample the same data.
    for &(wavelength, cmf) in cmf_5nm().samples() {
        assert_eq!(cmf_1nm().at(wavelength), cmf, "{wavelength} nm");
    }
}

#[test]
fn colour_errors_grow_with_the_step_and_the_lut_shrinks_them_with_size() {
    let rows = rows(Topic::Colour);
    let err = |v: &str| metric(&rows, v, "max_xy_error");
    assert!(err("1 nm trapezoid") < err("5 nm trapezoid"));
    assert!(err("5 nm trapezoid") < err("10 nm trapezoid"));
    assert_eq!(metric(&rows, "gamma powf", "max_code_error"), 0.0);
    assert_eq!(metric(&rows, "gamma powf", "wrong_codes"), 0.0);
    let wrong = |v: &str| metric(&rows, v, "wrong_codes");
    assert!(wrong("gamma lut 256") > wrong("gamma lut 1024"));
    assert!(wrong("gamma lut 1024") > wrong("gamma lut 4096"));
    assert!(metric(&rows, "gamma lut 4096", "max_code_error") <= 1.0);
}

#[test]
fn phong_beats_flat_on_a_coarse_sphere() {
    let size = 64;
    let exact = reference(&scene(Shading::Phong, 4), size, size);
    let error = |shading| {
        let picture = render(&scene(shading, 4), size, size).expect("renders");
        ShadingError::of(picture.pixmap.data(), &exact)
    };
    let (flat, gouraud, phong) = (
        error(Shading::Flat),
        error(Shading::Gouraud),
        error(Shading::Phong),
    );
    assert!(phong.rmse < flat.rmse, "{phong:?} {flat:?}");
    assert!(gouraud.rmse < flat.rmse, "{gouraud:?} {flat:?}");
    assert_eq!(flat.silhouette_pixels, phong.silhouette_pixels, "same mesh");
    let fine = render(&scene(Shading::Phong, 64), size, size).expect("renders");
    let fine = ShadingError::of(fine.pixmap.data(), &exact);
    assert!(fine.silhouette_pixels < phong.silhouette_pixels);
    assert!(
        fine.rmse < 0.01,
        "a fine sphere is close to the sphere: {fine:?}"
    );
}

#[test]
fn shading_rows_cover_every_mode_and_level() {
    let rows = rows(Topic::Shading);
    // Three modes and the f64 references of Gouraud and Phong, at three levels.
    assert_eq!(rows.len(), 15);
    assert!(
        metric(&rows, &variant_name(Shading::Phong, 16), "rmse")
            < metric(&rows, &variant_name(Shading::Flat, 4), "rmse")
    );
    // The f32 lanes cost no visible accuracy: their error is the reference's, to a level.
    for (level, shading) in [4, 8, 16]
        .into_iter()
        .flat_map(|l| [(l, Shading::Gouraud), (l, Shading::Phong)])
    {
        let lanes = variant_name(shading, level);
        let reference = format!("{lanes} f64");
        for m in ["rmse", "max_error"] {
            let (a, b) = (metric(&rows, &lanes, m), metric(&rows, &reference, m));
            assert!((a - b).abs() <= 1.0 / 255.0, "{lanes} {m}: {a} against {b}");
        }
    }
}

#[test]
fn error_diffusion_beats_a_threshold() {
    let rows = rows(Topic::Halftone);
    assert_eq!(rows.len(), 4);
    assert!(
        metric(&rows, "Floyd–Steinberg", "rmse_blurred")
            < metric(&rows, "Threshold", "rmse_blurred")
    );
    assert!(
        metric(&rows, "Bayer (dispersed dot)", "rmse_blurred")
            < metric(&rows, "Threshold", "rmse_blurred")
    );
}

#[test]
fn transform_rows_report_both_kinds_of_error() {
    let rows = rows(Topic::Transforms);
    assert!(metric(&rows, "f64 product", "max_error") < metric(&rows, "f32 product", "max_error"));
    assert!(
        metric(
            &rows,
            "f64 rotation, Gram–Schmidt every 100",
            "orthonormality_error"
        ) < metric(&rows, "f64 rotation", "orthonormality_error")
    );
}

fn hand_row(variant: &str, ns: f64, e: f64) -> Row {
    Row {
        topic: "lines",
        variant: variant.to_owned(),
        items: 1,
        ns_per_item: ns,
        ns_min: ns,
        ns_max: ns,
        samples: 5,
        runs_per_sample: 1,
        clock_ns: 1.0,
        clock: "the wall clock",
        error: vec![("e", e)],
    }
}

#[test]
fn pareto_front_keeps_the_undominated_rows_fastest_first() {
    let rows = vec![
        hand_row("slow and exact", 10.0, 0.0),
        hand_row("fast and rough", 1.0, 5.0),
        hand_row("dominated", 5.0, 6.0),
        hand_row("middle", 4.0, 1.0),
        hand_row("tie with middle", 4.0, 1.0),
        hand_row("broken", f64::NAN, 0.0),
    ];
    assert_eq!(pareto_front(&rows, "e"), [1, 3, 4, 0]);
    assert!(pareto_front(&rows, "no such metric").is_empty());
    assert!(pareto_front(&[], "e").is_empty());
}

#[test]
fn csv_has_a_column_per_metric() {
    let mut rows = vec![hand_row("a, with comma", 1.5, 0.25)];
    rows.push(Row {
        error: vec![("other", 2.0)],
        ..hand_row("b", 2.0, 0.0)
    });
    let csv = to_csv(&rows);
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(
        lines[0],
        "topic,variant,items,ns_per_item,ns_min,ns_max,samples,runs_per_sample,clock_ns,clock,e,\
         other"
    );
    assert_eq!(
        lines[1],
        "lines,\"a, with comma\",1,1.5,1.5,1.5,5,1,1,the wall clock,0.25,"
    );
    assert_eq!(lines[2], "lines,b,1,2,2,2,5,1,1,the wall clock,,2");
}

#[test]
fn json_rows_have_the_documented_shape() {
    let v = serde_json::to_value(hand_row("midpoint", 2.5, 0.5)).expect("serializes");
    assert_eq!(
        v,
        serde_json::json!({"topic": "lines", "variant": "midpoint", "items": 1,
            "ns_per_item": 2.5, "ns_min": 2.5, "ns_max": 2.5, "samples": 5,
            "runs_per_sample": 1, "clock_ns": 1.0, "clock": "the wall clock",
            "error": {"e": 0.5}})
    );
}

#[test]
fn cancelling_returns_none_and_progress_is_a_rising_fraction() {
    for topic in Topic::ALL {
        assert!(measure(topic, true, &mut |_| false).is_none(), "{topic:?}");
    }
    let mut calls = 0;
    let cancelled = measure(Topic::Circles, true, &mut |_| {
        calls += 1;
        calls < 5
    });
    assert!(cancelled.is_none());
    let mut seen = Vec::new();
    let done = measure(Topic::Halftone, true, &mut |f| {
        seen.push(f);
        true
    });
    assert!(done.is_some());
    assert!(seen.windows(2).all(|w| w[0] <= w[1]), "{seen:?}");
    assert_eq!(seen.last(), Some(&1.0));
    assert!(seen.iter().all(|f| (0.0..=1.0).contains(f)));
}

#[test]
fn readout_measures_one_named_variant() {
    let row = readout(Topic::Circles, "second-order").expect("a row");
    assert_eq!(
        (row.topic, row.variant.as_str()),
        ("circles", "second-order")
    );
    assert_eq!(row.error("gaps"), Some(0.0));
    let row = readout(Topic::Halftone, "Floyd–Steinberg").expect("a row");
    assert!(row.error("rmse_blurred").is_some());
    assert!(readout(Topic::Lines, "no such variant").is_none());
}

#[test]
fn every_error_is_finite_and_not_negative() {
    for topic in Topic::ALL {
        for row in rows(topic) {
            assert_eq!(row.topic, topic.name());
            assert!(row.items > 0 && row.ns_per_item > 0.0, "{row:?}");
            assert!(
                row.error.iter().all(|(_, v)| v.is_finite() && *v >= 0.0),
                "{row:?}"
            );
        }
    }
}
