//! The Cost of accuracy lesson driven through egui_kittest.

use crate::common::harness_at;
use egui::{Role, Vec2};
use egui_kittest::kittest::Queryable;
use rasterlab::app::RasterlabApp;
use rasterlab::lessons::registry::LessonId;

const ACCURACY: LessonId = LessonId::Accuracy;

#[test]
fn a_quick_measurement_fills_the_table_while_frames_keep_coming() {
    let mut harness = harness_at(ACCURACY, Vec2::new(1280.0, 900.0));
    harness.get_by_label("lines").click();
    harness.run();
    // Held before its first step, the measurement runs for as many frames as the test likes,
    // on any machine; a UI that waited for it would never draw the frames below.
    harness.state_mut().accuracy.hold_measurements(true);
    harness
        .get_by_role_and_label(Role::Button, "Measure")
        .click();
    for frame in 0..3 {
        harness.step();
        assert!(
            harness.state().accuracy.measuring(),
            "frame {frame} came while the measurement ran in the background"
        );
    }
    harness.state_mut().accuracy.hold_measurements(false);
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(300);
    while harness.state().accuracy.measuring() {
        // One frame at a time: each returns at once, however long the measurement takes.
        harness.step();
        std::thread::sleep(std::time::Duration::from_millis(2));
        assert!(
            std::time::Instant::now() < deadline,
            "the measurement finishes"
        );
    }
    harness.step();
    let rows = harness.state().accuracy.rows().expect("the rows arrived");
    let names: Vec<&str> = rows.iter().map(|r| r.variant.as_str()).collect();
    for variant in ["midpoint", "DDA f32", "Wu"] {
        assert!(names.contains(&variant), "{variant} measured: {names:?}");
    }
    let midpoint = rows
        .iter()
        .find(|r| r.variant == "midpoint")
        .expect("midpoint");
    assert_eq!(midpoint.error("differing_pixels"), Some(0.0));
    assert!(
        harness.query_by_label_contains("midpoint").is_some(),
        "the table shows the rows"
    );
}

/// The lesson at `size` with a measurement started by the button `button` and held before its
/// first step, so that it runs for as many frames as a test likes.
fn held_measurement(size: Vec2, button: &str) -> egui_kittest::Harness<'static, RasterlabApp> {
    let mut harness = harness_at(ACCURACY, size);
    harness.state_mut().accuracy.hold_measurements(true);
    harness.get_by_role_and_label(Role::Button, button).click();
    harness.step();
    harness.step();
    assert!(harness.state().accuracy.measuring(), "{button} measures");
    harness
}

#[test]
fn the_empty_page_has_its_own_measure_button() {
    // A phone's width: the controls, with their own Measure, are folded away.
    let mut harness = held_measurement(Vec2::new(390.0, 844.0), "Measure every lines variant");
    assert!(
        harness
            .query_by_label_contains("Measuring every lines variant")
            .is_some()
    );
    harness.state_mut().accuracy.hold_measurements(false);
}

#[test]
fn a_running_measurements_cancel_stays_in_the_panel_on_a_laptop() {
    let mut harness = held_measurement(Vec2::new(1024.0, 700.0), "Measure");
    let controls = harness.state().layout.expect("laid out").controls;
    let cancel = harness.get_by_role_and_label(Role::Button, "Cancel").rect();
    assert!(
        controls.contains_rect(cancel),
        "Cancel at {cancel:?} is inside the controls at {controls:?}"
    );
    harness
        .get_by_role_and_label(Role::Button, "Cancel")
        .click();
    // The measurement's thread sees the cancel at its next step, however busy the machine.
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(60);
    while harness.state().accuracy.measuring() {
        harness.step();
        std::thread::sleep(std::time::Duration::from_millis(2));
        assert!(std::time::Instant::now() < deadline, "Cancel stops it");
    }
    harness.state_mut().accuracy.hold_measurements(false);
}
