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
