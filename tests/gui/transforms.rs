//! The Transforms lesson driven through egui_kittest.

use crate::common::harness_at;
use egui::{Key, Modifiers, Vec2};
use egui_kittest::kittest::Queryable;
use glam::DVec3;
use rasterlab::lessons::registry::LessonId;
use rasterlab::space::transform::{rotation_z_deg, translation};

const TRANSFORMS: LessonId = LessonId::Transforms;

fn close(a: glam::DMat4, b: glam::DMat4) -> bool {
    a.abs_diff_eq(b, 1e-12)
}

#[test]
fn moving_a_step_turns_t_r_into_r_t_as_the_notes_predict() {
    let mut harness = harness_at(TRANSFORMS, Vec2::new(1280.0, 900.0));
    harness.get_by_label("TR vs RT").click();
    harness.run();
    let tr = translation(DVec3::new(3.0, 0.0, 0.0)) * rotation_z_deg(30.0);
    assert!(close(harness.state().transforms.lesson.product(), tr));
    assert!(harness.query_by_label("M = T·Rz").is_some());

    // Move the first step (T) one place to the right.
    harness
        .query_all_by_label("↓")
        .next()
        .expect("a move-right button")
        .click();
    harness.run();
    let rt = rotation_z_deg(30.0) * translation(DVec3::new(3.0, 0.0, 0.0));
    let product = harness.state().transforms.lesson.product();
    assert!(close(product, rt), "the product is now R·T");
    assert!(!close(product, tr), "and R·T differs from T·R");
    // R·T·p translates first, so the translation itself is turned by θ: (d cos θ, d sin θ).
    let origin = product * glam::DVec4::new(0.0, 0.0, 0.0, 1.0);
    assert!((origin.x - 3.0 * 30f64.to_radians().cos()).abs() < 1e-12);
    assert!((origin.y - 3.0 * 30f64.to_radians().sin()).abs() < 1e-12);
    assert!(harness.query_by_label("M = Rz·T").is_some());

    // One undo restores the order.
    harness.key_press_modifiers(Modifiers::COMMAND, Key::Z);
    harness.run();
    assert!(close(harness.state().transforms.lesson.product(), tr));
}

#[test]
fn nan_typed_into_a_matrix_cell_is_refused_and_the_value_kept() {
    let mut harness = harness_at(TRANSFORMS, Vec2::new(1280.0, 1000.0));
    let steps = harness.state().transforms.lesson.steps.len();
    harness
        .get_by_role_and_label(egui::Role::Button, "M")
        .click();
    harness.run();
    let cell = format!("step {} matrix row 1 column 1", steps + 1);
    harness.get_by_label(&cell).click();
    harness.run();
    harness.key_press_modifiers(Modifiers::COMMAND, Key::A);
    harness.get_by_label(&cell).type_text("NaN");
    harness.run();
    harness.key_press(Key::Enter);
    harness.run();
    assert!(
        harness
            .query_by_label("NaN is not allowed: the last value is kept")
            .is_some(),
        "the refusal is shown"
    );
    let step = &harness.state().transforms.lesson.steps[steps];
    let rasterlab::lessons::transforms::StepKind::Matrix { rows } = &step.kind else {
        panic!("the new step is a free matrix");
    };
    assert_eq!(rows[0][0], 1.0, "the cell keeps its last valid value");
    assert!(harness.state().transforms.lesson.product().is_finite());
}

#[test]
fn snapshot_of_the_transforms_lesson_tr_vs_rt() {
    let mut harness = harness_at(TRANSFORMS, Vec2::new(1280.0, 820.0));
    harness.get_by_label("TR vs RT").click();
    harness.run();
    harness.snapshot("transforms_tr_vs_rt");
}

/// The product animation plays each factor once and stops on the whole product, so the app
/// goes idle instead of repainting for ever.
#[test]
fn the_product_animation_plays_once_and_stops() {
    let mut harness = harness_at(TRANSFORMS, Vec2::new(1280.0, 1400.0));
    harness.get_by_label("TR vs RT").click();
    harness.run();
    harness.get_by_label("Animate the product").click();
    for _ in 0..400 {
        harness.step();
    }
    assert!(
        harness
            .query_by_label_contains("(2 of 2 factors)")
            .is_some(),
        "the whole product is shown"
    );
    assert!(
        harness.query_by_label("Play").is_some(),
        "and playback stopped"
    );
    harness.run();
    harness.get_by_label("Play").click();
    harness.step();
    assert!(
        harness
            .query_by_label_contains("(0 of 2 factors)")
            .is_some(),
        "Play at the end starts again"
    );
}
