//! The Viewing lesson driven through egui_kittest.

use crate::common::{click_at, harness_at};
use egui::Vec2;
use egui_kittest::kittest::{NodeT, Queryable};
use rasterlab::lessons::registry::LessonId;

const VIEWING: LessonId = LessonId::Viewing;

#[test]
fn the_viewing_lesson_clips_a_cube_behind_the_eye_instead_of_dividing() {
    let mut harness = harness_at(VIEWING, Vec2::new(1280.0, 900.0));
    harness.get_by_label("Behind the eye").click();
    harness.run();
    let perspective = harness
        .get_by_label_contains("perspective view of")
        .accesskit_node()
        .label()
        .expect("the perspective view describes itself");
    // "perspective view of N cubes, C edges clipped at the near plane, D dropped"
    let count = |part: usize| -> u32 {
        perspective
            .split(", ")
            .nth(part)
            .and_then(|p| p.split(' ').next())
            .and_then(|n| n.parse().ok())
            .unwrap_or_else(|| panic!("no count in part {part} of {perspective:?}"))
    };
    let (clipped, dropped) = (count(1), count(2));
    assert!(
        clipped + dropped > 0,
        "some edges are clipped or dropped: {perspective}"
    );
}

#[test]
fn snapshot_of_the_viewing_lesson() {
    let mut harness = harness_at(VIEWING, Vec2::new(1280.0, 820.0));
    harness.snapshot("viewing_default");
}

/// Clicking a vertex's image in either view picks it, and the slider follows.
#[test]
fn clicking_a_vertex_in_either_view_picks_it() {
    use rasterlab::canvas::palette::CanvasStyle;
    use rasterlab::canvas::viewing::ViewCanvas;
    use rasterlab::lessons::viewing::{Projection, scene_vertices};

    let mut harness = harness_at(VIEWING, Vec2::new(1280.0, 900.0));
    for (projection, name, vertex) in [
        (Projection::Orthographic, "orthographic view of", 13),
        (Projection::Perspective, "perspective view of", 26),
    ] {
        let rect = harness.get_by_label_contains(name).rect();
        let lesson = harness.state().viewing.lesson.clone();
        assert_ne!(lesson.picked, vertex);
        let canvas = ViewCanvas {
            width: rect.width().round() as u32,
            height: rect.height().round() as u32,
            style: CanvasStyle::default(),
            lesson: lesson.clone(),
            projection,
        };
        let p = scene_vertices(&lesson)[vertex];
        let s = canvas.canvas_from_model(p).expect("in front of the eye");
        // The harness draws one pixmap pixel per point; a click 3 points off still picks.
        let at = rect.min + Vec2::new(s.x as f32 + 3.0, s.y as f32 - 2.0);
        click_at(&harness, at);
        harness.run();
        assert_eq!(harness.state().viewing.lesson.picked, vertex, "{name}");
        assert!(
            harness.query_by_value(&vertex.to_string()).is_some(),
            "the slider shows vertex {vertex}"
        );
    }
}

const PHONE: Vec2 = Vec2::new(390.0, 844.0);

/// On a phone the views stack: both as tall as each other, as wide as the screen allows, and
/// the whole orthographic scene inside its view.
#[test]
fn on_a_phone_the_two_views_line_up_and_show_the_whole_scene() {
    use rasterlab::canvas::palette::CanvasStyle;
    use rasterlab::canvas::viewing::ViewCanvas;
    use rasterlab::lessons::viewing::{Projection, scene_vertices};

    let harness = harness_at(VIEWING, PHONE);
    let orthographic = harness.get_by_label_contains("orthographic view of").rect();
    let perspective = harness.get_by_label_contains("perspective view of").rect();
    assert_eq!(orthographic.size(), perspective.size());
    assert!(orthographic.width() >= PHONE.x - 60.0, "{orthographic:?}");
    assert!(orthographic.right() <= PHONE.x, "{orthographic:?}");
    let lesson = harness.state().viewing.lesson.clone();
    let canvas = ViewCanvas {
        width: orthographic.width().round() as u32,
        height: orthographic.height().round() as u32,
        style: CanvasStyle::default(),
        lesson: lesson.clone(),
        projection: Projection::Orthographic,
    };
    for p in scene_vertices(&lesson) {
        let s = canvas.canvas_from_model(p).expect("orthographic");
        let inside = (0.0..=f64::from(canvas.width)).contains(&s.x)
            && (0.0..=f64::from(canvas.height)).contains(&s.y);
        assert!(inside, "{p:?} is drawn at {s:?}, off the view");
    }
}

/// Figure 6's labels neither overlap nor leave the canvas, on a phone or a desktop, for every
/// prepared scene.
#[test]
fn figure6_labels_do_not_overlap_and_stay_on_the_canvas() {
    use rasterlab::lessons::viewing::presets;

    for size in [PHONE, Vec2::new(1280.0, 820.0)] {
        for preset in presets() {
            let mut harness = harness_at(VIEWING, size);
            harness.state_mut().viewing.lesson = preset.case.clone();
            harness.run();
            let canvas = harness.get_by_label_contains("Figure 6: eye at").rect();
            let labels = harness.state().viewing.figure6_labels().to_vec();
            assert!(labels.len() >= 3, "{}: {labels:?}", preset.name);
            for (i, a) in labels.iter().enumerate() {
                assert!(
                    canvas.contains_rect(*a),
                    "{}: {a:?} in {canvas:?}",
                    preset.name
                );
                for b in &labels[i + 1..] {
                    assert!(!a.intersects(*b), "{}: {a:?} and {b:?}", preset.name);
                }
            }
        }
    }
}

/// The warning that edges were clipped fits a phone's perspective view.
#[test]
fn on_a_phone_the_near_plane_warning_fits_its_view() {
    use rasterlab::lessons::viewing::presets;

    let mut harness = harness_at(VIEWING, PHONE);
    let behind = presets()
        .into_iter()
        .find(|p| p.name == "Behind the eye")
        .expect("preset");
    harness.state_mut().viewing.lesson = behind.case;
    harness.run();
    let (label, view) = harness
        .state()
        .viewing
        .near_plane_label()
        .expect("edges are clipped");
    assert!(view.contains_rect(label), "{label:?} in {view:?}");
}
