//! Typed numbers: applied whole on Enter, refused with a one-line notice when they are not a
//! number in the field's range, and never able to widen a panel.

use crate::common::harness_at;
use egui::{Key, Modifiers, Vec2};
use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT, Queryable};
use rasterlab::app::RasterlabApp;
use rasterlab::lessons::registry::LessonId;

/// Clicks the `index`-th field labelled `label` (which starts editing it), selects its text
/// and types `text` one key at a time, a frame after each; returns without pressing Enter.
fn type_keys(harness: &mut Harness<'static, RasterlabApp>, label: &str, index: usize, text: &str) {
    harness
        .query_all_by_label(label)
        .nth(index)
        .unwrap_or_else(|| panic!("field {label} #{index}"))
        .click();
    harness.run();
    harness.key_press_modifiers(Modifiers::COMMAND, Key::A);
    harness.run();
    for c in text.chars() {
        harness
            .query_all_by_label(label)
            .nth(index)
            .unwrap_or_else(|| panic!("field {label} #{index} while typing"))
            .type_text(&c.to_string());
        harness.run();
    }
}

fn enter(harness: &mut Harness<'static, RasterlabApp>) {
    harness.key_press(Key::Enter);
    harness.run();
}

/// The right edge of the canvas area: everything left of the controls panel.
fn controls_left_edge(harness: &Harness<'static, RasterlabApp>, label: &str) -> f32 {
    harness.get_by_label(label).rect().left()
}

#[test]
fn digits_typed_one_by_one_are_applied_whole_on_enter() {
    // Tall enough that the endpoint fields are on screen below the step's explanation.
    let mut harness = harness_at(LessonId::Lines, Vec2::new(1280.0, 900.0));
    let before = harness.state().lines.lesson.to;
    // "To x" is the second field labelled "x =" (the first is "From x").
    type_keys(&mut harness, "x =", 1, "123");
    assert_eq!(
        harness.state().lines.lesson.to,
        before,
        "nothing is applied while typing"
    );
    enter(&mut harness);
    assert_eq!(harness.state().lines.lesson.to.x, 123);

    // Tall enough that the radius field is on screen without scrolling.
    let mut harness = harness_at(LessonId::Circles, Vec2::new(1280.0, 1400.0));
    type_keys(&mut harness, "R =", 0, "157");
    enter(&mut harness);
    assert_eq!(harness.state().circles.lesson.radius, 157);
}

#[test]
fn a_huge_or_nan_translation_is_refused_and_the_panel_keeps_its_width() {
    let mut harness = harness_at(LessonId::Transforms, Vec2::new(1280.0, 800.0));
    harness.get_by_label("TR vs RT").click();
    harness.run();
    let product = harness.state().transforms.lesson.product();
    let edge = controls_left_edge(&harness, "TR vs RT");
    for (typed, why) in [
        (
            "1e308",
            "tx: '1e308' is outside -1000000 to 1000000; kept 3",
        ),
        ("NaN", "tx: 'NaN' is not a number; kept 3"),
        (
            "9".repeat(400).as_str(),
            "tx: '99999999999999999999…' is too large; kept 3",
        ),
    ] {
        type_keys(&mut harness, "tx", 0, typed);
        enter(&mut harness);
        assert_eq!(
            harness.state().transforms.lesson.product(),
            product,
            "{typed} changes nothing"
        );
        assert_eq!(harness.state().notice.as_deref(), Some(why));
        assert_eq!(controls_left_edge(&harness, "TR vs RT"), edge, "{typed}");
    }
    assert!(harness.state().transforms.lesson.product().is_finite());
    // A value the field takes answers its refusal: the notice goes.
    type_keys(&mut harness, "tx", 0, "5");
    enter(&mut harness);
    assert_eq!(harness.state().transforms.lesson.product().w_axis.x, 5.0);
    assert_eq!(harness.state().notice, None);
}

#[test]
fn the_largest_value_in_range_is_shown_compactly() {
    let mut harness = harness_at(LessonId::Transforms, Vec2::new(1280.0, 800.0));
    harness.get_by_label("TR vs RT").click();
    harness.run();
    let edge = controls_left_edge(&harness, "TR vs RT");
    type_keys(&mut harness, "tx", 0, "-999999.123456");
    enter(&mut harness);
    let product = harness.state().transforms.lesson.product();
    assert_eq!(product.w_axis.x, -999_999.123_456);
    assert_eq!(controls_left_edge(&harness, "TR vs RT"), edge);
    harness.key_press_modifiers(Modifiers::COMMAND, Key::Z);
    harness.run();
    assert_eq!(harness.state().transforms.lesson.product().w_axis.x, 3.0);
}

#[test]
fn a_tessellation_field_stops_at_the_work_budget() {
    // Tall enough that the object's fields are on screen without scrolling.
    let mut harness = harness_at(LessonId::Illumination, Vec2::new(1280.0, 2400.0));
    let sphere = |stacks, slices| rasterlab::scene::Shape::Sphere { stacks, slices };
    harness
        .state_mut()
        .illumination
        .lesson
        .scene
        .objects
        .truncate(1);
    harness.state_mut().illumination.lesson.scene.objects[0].shape = sphere(32, 1024);
    // Typing runs frames until they settle: first let the preview finish its render.
    for _ in 0..500 {
        harness.step();
        if !harness.state().illumination.rendering() {
            break;
        }
        std::thread::sleep(std::time::Duration::from_millis(10));
    }
    // 2 · 1024 · (stacks − 1) ≤ 1,000,000 up to 489 stacks.
    type_keys(&mut harness, "Tessellation (stacks, slices)", 0, "1024");
    enter(&mut harness);
    assert_eq!(
        harness.state().notice.as_deref(),
        Some("stacks: '1024' is outside 2 to 489; kept 32")
    );
    type_keys(&mut harness, "Tessellation (stacks, slices)", 0, "489");
    enter(&mut harness);
    let shape = &harness.state().illumination.lesson.scene.objects[0].shape;
    assert_eq!(*shape, sphere(489, 1024));
    harness.get_by_label_contains("the work budget");
}

#[test]
fn p_and_the_digits_alone_do_what_f5_and_ctrl_digits_do_where_a_browser_keeps_those() {
    let mut harness = harness_at(LessonId::Lines, Vec2::new(1280.0, 1400.0));
    harness.key_press(Key::Num2);
    harness.run();
    assert_eq!(harness.state().current, LessonId::Circles);
    harness.key_press(Key::P);
    harness.run();
    assert!(harness.state().settings.presentation);
    harness.key_press(Key::P);
    harness.run();
    assert!(!harness.state().settings.presentation);
    // While a number is being typed, its digits are the number's.
    type_keys(&mut harness, "R =", 0, "3");
    assert_eq!(harness.state().current, LessonId::Circles);
    enter(&mut harness);
    assert_eq!(harness.state().circles.lesson.radius, 3);
}

#[test]
fn a_notice_coming_and_going_moves_nothing_under_the_pointer() {
    let mut harness = harness_at(LessonId::Lines, Vec2::new(1280.0, 820.0));
    let controls = ["Fit line", "Step", "Quiz mode"];
    let before: Vec<_> = controls.map(|c| harness.get_by_label(c).rect()).into();
    harness.state_mut().notice = Some("Copied: rasterlab:#v1/lines".to_owned());
    harness.run();
    assert!(
        harness
            .query_by_label("Copied: rasterlab:#v1/lines")
            .is_some()
    );
    let during: Vec<_> = controls.map(|c| harness.get_by_label(c).rect()).into();
    assert_eq!(during, before);
    harness.get_by_label("✕").click();
    harness.run();
    assert_eq!(harness.state().notice, None);
    let after: Vec<_> = controls.map(|c| harness.get_by_label(c).rect()).into();
    assert_eq!(after, before);
}

/// The cells the Lines or Circles canvas (the image labelled `canvas`) shows.
fn visible(
    harness: &Harness<'static, RasterlabApp>,
    canvas: &str,
    view: rasterlab::canvas::grid::GridView,
) -> (glam::IVec2, glam::IVec2) {
    let size = harness
        .query_all_by_label_contains(canvas)
        .find(|n| n.accesskit_node().role() == egui::accesskit::Role::Image)
        .unwrap_or_else(|| panic!("no canvas labelled {canvas}"))
        .rect()
        .size();
    view.visible_cells(glam::DVec2::new(f64::from(size.x), f64::from(size.y)))
}

#[test]
fn a_typed_value_that_leaves_the_figure_off_the_canvas_brings_it_into_view() {
    let mut harness = harness_at(LessonId::Lines, Vec2::new(1280.0, 900.0));
    // Short enough to be shown whole (a longer one is fitted to its start, as Fit does).
    type_keys(&mut harness, "x =", 1, "100");
    enter(&mut harness);
    harness.run();
    let (low, high) = visible(&harness, "line from", harness.state().lines.view);
    assert!(
        low.x <= 0 && high.x >= 100,
        "the line to x = 100 is in view: cells {low} to {high}"
    );
    // Back to x = 8 and fitted to it: an undo that brings x = 100 back brings it into view.
    type_keys(&mut harness, "x =", 1, "8");
    enter(&mut harness);
    harness.get_by_label("Fit line").click();
    harness.run();
    let (_, high) = visible(&harness, "line from", harness.state().lines.view);
    assert!(high.x < 100, "fitted to x = 8");
    harness.key_press_modifiers(Modifiers::COMMAND, Key::Z);
    harness.run();
    harness.run();
    assert_eq!(harness.state().lines.lesson.to.x, 100);
    let (low, high) = visible(&harness, "line from", harness.state().lines.view);
    assert!(
        low.x <= 0 && high.x >= 100,
        "undo brought x = 100 into view: cells {low} to {high}"
    );

    let mut harness = harness_at(LessonId::Circles, Vec2::new(1280.0, 1400.0));
    type_keys(&mut harness, "R =", 0, "40");
    enter(&mut harness);
    harness.run();
    let circle = &harness.state().circles.lesson;
    let (center, r) = (circle.center, circle.radius as i32);
    let (low, high) = visible(&harness, "circle", harness.state().circles.view);
    assert!(
        low.cmple(center - r).all() && high.cmpge(center + r).all(),
        "the circle of R = 40 is in view: cells {low} to {high}"
    );
}

/// The Transforms view's zoom, as its link writes it (`view=yaw,pitch,zoom`; 0.75 when left out).
fn transforms_zoom(harness: &mut Harness<'static, RasterlabApp>) -> f64 {
    let link = harness.state_mut().link().fragment();
    link.split('/')
        .find_map(|f| f.strip_prefix("view="))
        .map_or(0.75, |v| {
            let zoom = v.split(',').nth(2).expect("view=yaw,pitch,zoom");
            zoom.parse().expect("a number")
        })
}

#[test]
fn a_typed_translation_far_off_the_canvas_zooms_out_to_show_it_and_undo_zooms_back() {
    let mut harness = harness_at(LessonId::Transforms, Vec2::new(1280.0, 800.0));
    harness.get_by_label("TR vs RT").click();
    harness.run();
    let zoom = transforms_zoom(&mut harness);
    type_keys(&mut harness, "tx", 0, "250");
    enter(&mut harness);
    harness.run();
    let far = transforms_zoom(&mut harness);
    assert!(far < zoom / 10.0, "zoomed out from {zoom} to {far}");
    harness.key_press_modifiers(Modifiers::COMMAND, Key::Z);
    harness.run();
    harness.run();
    assert_eq!(
        transforms_zoom(&mut harness),
        zoom,
        "back to the zoom chosen"
    );
}
