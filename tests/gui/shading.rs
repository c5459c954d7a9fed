//! The Shading lesson driven through egui_kittest.

use crate::common::{harness_at, settle};
use egui::{Role, Vec2};
use egui_kittest::kittest::Queryable;
use rasterlab::app::RasterlabApp;
use rasterlab::lessons::registry::LessonId;

const SHADING: LessonId = LessonId::Shading;

fn shading_busy(app: &RasterlabApp) -> bool {
    app.shading.rendering() || app.shading.shown() < 3
}

#[test]
fn the_shading_lesson_steps_through_one_triangle() {
    let mut harness = harness_at(SHADING, Vec2::new(1280.0, 900.0));
    settle(&mut harness, shading_busy);
    for _ in 0..3 {
        harness.get_by_role_and_label(Role::Button, "Step").click();
        harness.run();
    }
    assert_eq!(harness.state().shading.lesson.stepper.position, 3);
    assert!(
        harness
            .query_by_label_contains("the span covers pixels")
            .is_some(),
        "the third step of the first scanline is its span"
    );
}

#[test]
fn snapshot_of_the_shading_lesson() {
    let mut harness = harness_at(SHADING, Vec2::new(1280.0, 820.0));
    settle(&mut harness, shading_busy);
    harness.snapshot("shading_mach_bands");
}

/// On a phone the three pictures line up under captions of one height, and the Mach bands
/// note and the traced triangle fit above the controls sheet.
#[test]
fn on_a_phone_the_pictures_line_up_and_the_rest_fits() {
    let mut harness = harness_at(SHADING, Vec2::new(390.0, 844.0));
    settle(&mut harness, shading_busy);
    let pictures: Vec<egui::Rect> = [
        "Flat: one colour per face",
        "Gouraud: colours interpolated",
        "Phong: normals interpolated",
    ]
    .map(|caption| harness.get_by_label_contains(caption).rect())
    .into();
    for picture in &pictures[1..] {
        assert_eq!(picture.min.y, pictures[0].min.y, "{pictures:?}");
        assert_eq!(picture.size(), pictures[0].size(), "{pictures:?}");
    }
    let canvas = harness.state().layout.expect("a frame was laid out").canvas;
    for part in ["The profile shows each face", "triangle scan conversion"] {
        let rect = harness.get_by_label_contains(part).rect();
        assert!(canvas.contains_rect(rect), "{part}: {rect:?} in {canvas:?}");
    }
}
