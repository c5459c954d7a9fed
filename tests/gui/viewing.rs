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
