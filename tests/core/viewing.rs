//! The Viewing lesson: the pipeline table, the hard presets, Figure 6 and the depth plot.

use glam::{DVec2, DVec3, DVec4};
use rasterlab::lessons::viewing::{
    ERRATA, ViewingLesson, depth_curve, figure6, presets, project_vertex, scene, scene_vertices,
};
use rasterlab::space::projection::W_MIN;

fn preset(name: &str) -> ViewingLesson {
    presets()
        .into_iter()
        .find(|p| p.name == name)
        .unwrap_or_else(|| panic!("no preset {name}"))
        .case
}

#[test]
fn the_table_shows_clip_then_division() {
    let row = project_vertex(DVec3::new(2.0, -1.0, 4.0), 4.0);
    assert_eq!(row.clip, DVec4::new(2.0, -1.0, 4.0, 2.0));
    assert_eq!(row.homogenized, Ok(DVec3::new(1.0, -0.5, 2.0)));
    assert_eq!(row.screen, Some(DVec2::new(1.0, -0.5)));
    let on_eye = project_vertex(DVec3::new(1.0, 1.0, -4.0), 4.0);
    assert_eq!(on_eye.clip.w, 0.0);
    assert!(on_eye.homogenized.is_err());
    assert_eq!(on_eye.screen, None);
    let behind = project_vertex(DVec3::new(1.0, 1.0, -6.0), 4.0);
    assert_eq!(behind.homogenized.expect_err("behind").w, -0.5);
}

/// The z range of each cube's corners.
fn cube_depths(lesson: &ViewingLesson) -> Vec<(f64, f64)> {
    scene_vertices(lesson)
        .chunks(8)
        .map(|c| {
            c.iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
                    (lo.min(p.z), hi.max(p.z))
                })
        })
        .collect()
}

#[test]
fn the_presets_put_cubes_where_they_say() {
    let default = ViewingLesson::default();
    assert_eq!(scene_vertices(&default).len(), 8 * scene().len());
    assert!(cube_depths(&default).iter().all(|&(lo, _)| lo > -default.d));

    let straddle = preset("Straddling the eye plane");
    let depths = cube_depths(&straddle);
    assert!(
        depths
            .iter()
            .any(|&(lo, hi)| lo < -straddle.d && hi > -straddle.d)
    );

    let behind = preset("Behind the eye");
    let depths = cube_depths(&behind);
    assert!(depths.iter().any(|&(_, hi)| hi < -behind.d), "{depths:?}");
    assert!(
        depths
            .iter()
            .any(|&(lo, hi)| lo < -behind.d && hi > -behind.d)
    );
    assert!(depths.iter().any(|&(lo, _)| lo > -behind.d));
    let row = behind.picked_row().expect("a vertex");
    assert!(
        row.homogenized.is_err(),
        "the picked corner is behind the eye"
    );

    let wide = preset("Small d: wide angle");
    let flat = preset("Large d: nearly orthographic");
    assert!(wide.d < default.d && default.d < flat.d);
    // Nearly orthographic: every w is within 5% of 1.
    for p in scene_vertices(&flat) {
        let w = project_vertex(p, flat.d).clip.w;
        assert!((w - 1.0).abs() < 0.05, "{w}");
    }
}

#[test]
fn figure6_follows_the_similar_triangles() {
    for (d, y, z) in [(4.0, 1.5, 3.0), (1.0, -2.0, 10.0), (8.0, 3.0, -2.0)] {
        let lesson = ViewingLesson {
            d,
            figure_point: [y, z],
            ..ViewingLesson::default()
        };
        let f = figure6(&lesson);
        let image = f.p_image.expect("in front of the eye");
        // y′/d = y/(z + d): the small triangle E·O·P′ is the big one E·(z, 0)·P scaled by 1/w.
        assert!((image.y / d - y / (z + d)).abs() < 1e-12);
        assert!(((f.p - f.eye) / f.w - (image - f.eye)).length() < 1e-12);
        assert_eq!(f.eye, DVec2::new(-d, 0.0));
    }
}

#[test]
fn the_depth_plot_is_monotonic_and_skips_the_pole() {
    let d = 2.0;
    let curve = depth_curve(d, -5.0, 20.0, 251);
    assert!(curve.iter().all(|&[z, _]| (z + d) / d >= W_MIN));
    assert!(curve.windows(2).all(|w| w[0][1] < w[1][1]));
    assert!(curve.iter().all(|&[_, zp]| zp < d));
    assert_eq!(ERRATA.len(), 3);
}

#[test]
fn applying_a_preset_loads_its_whole_state() {
    let mut lesson = ViewingLesson::default();
    let far = presets()
        .into_iter()
        .find(|p| p.name == "Behind the eye")
        .expect("preset");
    lesson.apply(&far);
    assert_eq!(lesson, far.case);
}
