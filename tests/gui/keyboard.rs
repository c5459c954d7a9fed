//! The canvases without a mouse: Tab reaches a canvas, N picks a handle, the arrows move it,
//! a line along the canvas reads it out, and the canvas's AccessKit node names every handle
//! and the current step.

use crate::common::{harness_at, settle};
use egui::{Key, Modifiers, Vec2};
use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT, Queryable};
use glam::IVec2;
use rasterlab::app::RasterlabApp;
use rasterlab::lessons::explain::ExplainStep;
use rasterlab::lessons::registry::LessonId;

const SIZE: Vec2 = Vec2::new(1280.0, 900.0);

type App = Harness<'static, RasterlabApp>;

fn press(harness: &mut App, modifiers: Modifiers, key: Key) {
    harness.key_press_modifiers(modifiers, key);
    harness.run();
}

/// Gives the canvas whose AccessKit label contains `label` the keyboard focus.
fn focus_canvas(harness: &mut App, label: &str) {
    harness.get_by_label_contains(label).focus();
    harness.run();
    assert!(harness.get_by_label_contains(label).is_focused(), "{label}");
}

/// The AccessKit label of the canvas whose label contains `label`.
fn canvas_label(harness: &App, label: &str) -> String {
    let node = harness.get_by_label_contains(label);
    node.accesskit_node().label().unwrap_or_default()
}

#[test]
fn tab_reaches_the_lines_canvas_and_the_arrows_then_move_an_endpoint_not_the_stepper() {
    let mut harness = harness_at(LessonId::Lines, SIZE);
    let focused = |h: &App| h.get_by_label_contains("line from").is_focused();
    for _ in 0..200 {
        if focused(&harness) {
            break;
        }
        press(&mut harness, Modifiers::NONE, Key::Tab);
    }
    assert!(focused(&harness), "Tab reaches the canvas");
    assert!(
        harness
            .query_by_label_contains("Selected: endpoint From (0, 0) — arrows move it")
            .is_some()
    );
    press(&mut harness, Modifiers::NONE, Key::N);
    press(&mut harness, Modifiers::NONE, Key::ArrowRight);
    press(&mut harness, Modifiers::SHIFT, Key::ArrowUp);
    let lines = &harness.state().lines;
    assert_eq!(lines.lesson.to, IVec2::new(9, 13), "→ by 1, Shift+↑ by 10");
    assert_eq!(lines.lesson.from, IVec2::ZERO);
    assert_eq!(lines.lesson.stepper.position, 0, "the arrows did not step");
    assert!(focused(&harness), "the arrows did not move the focus");
    assert!(
        harness
            .query_by_label_contains("Selected: endpoint To (9, 13) — arrows move it")
            .is_some()
    );
    let label = canvas_label(&harness, "line from");
    assert!(
        label.contains("endpoint From at (0, 0)") && label.contains("endpoint To at (9, 13)"),
        "{label}"
    );

    // Shift+N goes back to From; Space still plays, and Escape gives the arrows back to the
    // stepper.
    press(&mut harness, Modifiers::SHIFT, Key::N);
    press(&mut harness, Modifiers::NONE, Key::ArrowDown);
    assert_eq!(harness.state().lines.lesson.from, IVec2::new(0, -1));
    press(&mut harness, Modifiers::NONE, Key::Space);
    assert!(harness.state().lines.lesson.stepper.playing);
    press(&mut harness, Modifiers::NONE, Key::Space);
    press(&mut harness, Modifiers::NONE, Key::Escape);
    assert!(!focused(&harness));
    let before = harness.state().lines.lesson.stepper.position;
    press(&mut harness, Modifiers::NONE, Key::ArrowRight);
    assert_eq!(harness.state().lines.lesson.stepper.position, before + 1);
}

#[test]
fn the_lines_canvas_describes_the_current_step_as_the_panel_explains_it() {
    let mut harness = harness_at(LessonId::Lines, SIZE);
    press(&mut harness, Modifiers::NONE, Key::ArrowRight);
    press(&mut harness, Modifiers::NONE, Key::ArrowRight);
    let lesson = &harness.state().lines.lesson;
    let explanation = lesson
        .trace()
        .explain_step(&lesson.current())
        .expect("step 2 is explained");
    let node = harness.get_by_label_contains("line from");
    let description = node.accesskit_node().description().unwrap_or_default();
    assert!(
        description.starts_with(&explanation.title),
        "{description:?} vs {:?}",
        explanation.title
    );
    let first = &explanation.lines[0].text;
    assert!(description.contains(first.as_str()), "{description:?}");
}

#[test]
fn a_locked_endpoint_does_not_move_by_keys_either() {
    let mut harness = harness_at(LessonId::Lines, SIZE);
    harness
        .state_mut()
        .open_link("#v1/lines/from=2,1/to=9,4/lock=from");
    harness.run();
    focus_canvas(&mut harness, "line from");
    press(&mut harness, Modifiers::NONE, Key::ArrowRight);
    assert_eq!(harness.state().lines.lesson.from, IVec2::new(2, 1));
    assert!(
        harness
            .query_by_label_contains("Selected: endpoint From (2, 1) — locked by the link")
            .is_some()
    );
    press(&mut harness, Modifiers::NONE, Key::N);
    press(&mut harness, Modifiers::NONE, Key::ArrowRight);
    assert_eq!(harness.state().lines.lesson.to, IVec2::new(10, 4));
}

#[test]
fn the_circle_centre_and_radius_move_by_keys() {
    let mut harness = harness_at(LessonId::Circles, SIZE);
    let (center, radius) = {
        let l = &harness.state().circles.lesson;
        (l.center, l.radius)
    };
    focus_canvas(&mut harness, "circle of radius");
    press(&mut harness, Modifiers::NONE, Key::ArrowLeft);
    assert_eq!(
        harness.state().circles.lesson.center,
        center - IVec2::X,
        "the centre moves left"
    );
    press(&mut harness, Modifiers::NONE, Key::N);
    press(&mut harness, Modifiers::NONE, Key::ArrowRight);
    let l = &harness.state().circles.lesson;
    assert_eq!(l.radius, radius + 1, "the radius handle moves out");
    let at = format!(
        "Selected: radius handle ({}, {}), R = {}",
        l.center.x + l.radius as i32,
        l.center.y,
        l.radius
    );
    assert!(harness.query_by_label_contains(&at).is_some(), "{at}");
    let label = canvas_label(&harness, "circle of radius");
    assert!(
        label.contains("centre at") && label.contains("radius handle at"),
        "{label}"
    );
    let node = harness.get_by_label_contains("circle of radius");
    assert!(node.accesskit_node().description().is_some());
}

#[test]
fn the_affine_points_move_by_keys() {
    let mut harness = harness_at(LessonId::Transforms, SIZE);
    harness.get_by_label("Points and vectors").click();
    harness.run();
    let (p, q) = {
        let l = &harness.state().transforms.lesson;
        (l.p, l.q)
    };
    focus_canvas(&mut harness, "affine space");
    press(&mut harness, Modifiers::NONE, Key::ArrowRight);
    press(&mut harness, Modifiers::NONE, Key::N);
    press(&mut harness, Modifiers::NONE, Key::ArrowUp);
    let l = &harness.state().transforms.lesson;
    assert_eq!(l.p, [p[0] + 0.25, p[1]], "P moves right a quarter");
    assert_eq!(l.q, [q[0], q[1] + 0.25], "Q moves up a quarter");
    assert!(
        harness
            .query_by_label_contains("Selected: point Q (")
            .is_some()
    );
    let label = canvas_label(&harness, "affine space");
    for name in ["point P at", "point Q at", "vector u at", "vector v at"] {
        assert!(label.contains(name), "{name} in {label}");
    }
}

#[test]
fn a_focused_view_picks_its_vertex_by_the_arrows_and_names_it() {
    let mut harness = harness_at(LessonId::Viewing, SIZE);
    let picked = harness.state().viewing.lesson.picked;
    focus_canvas(&mut harness, "perspective view of");
    let label = canvas_label(&harness, "perspective view of");
    assert!(
        label.contains(&format!("picked vertex {picked} at (")),
        "{label}"
    );
    press(&mut harness, Modifiers::NONE, Key::ArrowRight);
    assert_eq!(harness.state().viewing.lesson.picked, picked + 1);
    assert!(
        harness
            .get_by_label_contains("perspective view of")
            .is_focused()
    );
    let label = canvas_label(&harness, "perspective view of");
    assert!(
        label.contains(&format!("picked vertex {} at (", picked + 1)),
        "{label}"
    );
}

#[test]
fn figure_6_p_and_the_eye_move_by_keys() {
    let mut harness = harness_at(LessonId::Viewing, SIZE);
    let ([y, z], d) = {
        let l = &harness.state().viewing.lesson;
        (l.figure_point, l.d)
    };
    focus_canvas(&mut harness, "Figure 6: eye");
    press(&mut harness, Modifiers::NONE, Key::ArrowUp);
    press(&mut harness, Modifiers::NONE, Key::N);
    press(&mut harness, Modifiers::NONE, Key::ArrowLeft);
    let l = &harness.state().viewing.lesson;
    let near = |a: f64, b: f64| (a - b).abs() < 1e-9;
    assert!(near(l.figure_point[0], y + 0.1), "P moves up a tenth");
    assert!(near(l.figure_point[1], z));
    assert!(near(l.d, d + 0.1), "the eye moves away: d grows");
    assert!(
        harness
            .query_by_label_contains("Selected: eye E (d = ")
            .is_some()
    );
    let label = canvas_label(&harness, "Figure 6: eye");
    assert!(
        label.contains("point P at") && label.contains("eye E at"),
        "{label}"
    );
}

#[test]
fn the_illumination_probe_is_placed_and_moved_by_keys() {
    let mut harness = harness_at(LessonId::Illumination, SIZE);
    let busy = |app: &RasterlabApp| {
        app.illumination.rendering() || app.illumination.shown_render().is_none()
    };
    settle(&mut harness, busy);
    focus_canvas(&mut harness, "rendered scene");
    assert!(canvas_label(&harness, "rendered scene").contains("probe at (not placed"));
    press(&mut harness, Modifiers::NONE, Key::ArrowRight);
    let first = canvas_label(&harness, "rendered scene");
    press(&mut harness, Modifiers::SHIFT, Key::ArrowRight);
    let second = canvas_label(&harness, "rendered scene");
    let x = |label: &str| -> i32 {
        let at = label.split("probe at (").nth(1).expect("a placed probe");
        at.split(',')
            .next()
            .and_then(|x| x.parse().ok())
            .expect("x")
    };
    assert_eq!(x(&second), x(&first) + 10, "{first} then {second}");
    assert!(
        harness
            .query_by_label_contains("Selected: probe (")
            .is_some()
    );
    let node = harness.get_by_label_contains("rendered scene");
    assert!(
        node.accesskit_node().description().is_some(),
        "the probed point's explanation"
    );
}
