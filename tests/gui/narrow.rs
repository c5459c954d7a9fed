//! A phone's screen (390 × 844 points): every lesson with its canvas first at full width, the
//! controls in a sheet one tap opens and closes, the step buttons in reach of a thumb, the
//! lesson list as a menu, and controls a finger can hit once the screen reports touch.

use egui::{Pos2, Vec2};
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use rasterlab::app::RasterlabApp;
use rasterlab::lessons::registry::LessonId;

const PHONE: Vec2 = Vec2::new(390.0, 844.0);

fn phone(lesson: LessonId) -> Harness<'static, RasterlabApp> {
    crate::common::harness_at(lesson, PHONE)
}

fn tap(harness: &mut Harness<'static, RasterlabApp>, label: &str) {
    harness.get_by_label(label).click();
    let _ = harness.try_run();
}

fn layout(harness: &Harness<'static, RasterlabApp>) -> rasterlab::app::lessons::Layout {
    harness.state().layout.expect("a frame was laid out")
}

#[test]
fn every_lesson_on_a_phone_puts_its_canvas_first_at_full_width() {
    for lesson in LessonId::ALL {
        let harness = phone(lesson);
        let canvas = layout(&harness).canvas;
        assert!(canvas.width() >= PHONE.x - 20.0, "{lesson:?}: {canvas:?}");
        assert!(canvas.height() >= PHONE.y * 0.5, "{lesson:?}: {canvas:?}");
        // No navigator column: the lesson list is the ☰ menu.
        assert!(harness.query_by_label("Lessons").is_none(), "{lesson:?}");
        assert!(harness.query_by_label_contains("☰").is_some(), "{lesson:?}");
        let handle = harness.get_by_label("▴  Controls and explanations").rect();
        assert!(handle.width() >= PHONE.x * 0.9, "{lesson:?}: {handle:?}");
    }
}

#[test]
fn one_tap_opens_the_controls_sheet_and_one_closes_it() {
    let mut harness = phone(LessonId::Lines);
    assert!(harness.query_by_label("The midpoint line").is_none());
    tap(&mut harness, "▴  Controls and explanations");
    let open = layout(&harness);
    assert!(open.controls.height() >= PHONE.y * 0.3, "{open:?}");
    assert!(open.controls.width() >= PHONE.x - 20.0, "{open:?}");
    assert!(harness.query_by_label("The midpoint line").is_some());
    // The listing under the figure gives way: the grid keeps most of what is left.
    let grid = harness.get_by_label_contains("line from").rect();
    assert!(
        grid.height() >= open.canvas.height() * 0.4,
        "{grid:?} in {open:?}"
    );
    tap(&mut harness, "▾  Hide the controls");
    let closed = layout(&harness);
    assert!(closed.controls.height() < 80.0, "{closed:?}");
    assert!(harness.query_by_label("The midpoint line").is_none());
    assert!(closed.canvas.height() > open.canvas.height());
}

#[test]
fn the_thumb_bar_steps_lines_as_the_stepper_does() {
    let mut harness = phone(LessonId::Lines);
    for _ in 0..3 {
        tap(&mut harness, "Step");
    }
    assert_eq!(harness.state().lines.lesson.stepper.position, 3);
    assert!(harness.query_by_label("step 3 of 8").is_some());
    tap(&mut harness, "Back");
    assert_eq!(harness.state().lines.lesson.stepper.position, 2);
    tap(&mut harness, "Reset");
    assert_eq!(harness.state().lines.lesson.stepper.position, 0);
    // The quiz asks before each decision: no button steps past it.
    harness.state_mut().lines.lesson.quiz.enabled = true;
    let _ = harness.try_run();
    assert!(harness.query_by_label("step 0 of 8").is_none());
}

#[test]
fn the_lesson_menu_opens_another_lesson() {
    let mut harness = phone(LessonId::Lines);
    tap(&mut harness, "☰ §1");
    tap(&mut harness, "§2  Circles");
    assert_eq!(harness.state().current, LessonId::Circles);
    assert!(
        harness.query_by_label("§2  Circles").is_none(),
        "the menu closed"
    );
}

#[test]
fn controls_are_large_enough_for_a_finger_once_the_screen_reports_touch() {
    let mut harness = phone(LessonId::Lines);
    tap(&mut harness, "▴  Controls and explanations");
    let before = harness.get_by_label("Quiz mode").rect().height();
    assert!(before < 40.0, "{before}");
    touch_at(&mut harness, Pos2::new(200.0, 200.0));
    let _ = harness.try_run();
    for label in ["Quiz mode", "Fit", "▾  Hide the controls"] {
        let height = harness.get_by_label(label).rect().height();
        assert!(height >= 44.0, "{label}: {height}");
    }
    // The thumb bar's and the sheet's stepper's.
    let steps: Vec<f32> = harness
        .query_all_by_label("Step")
        .map(|n| n.rect().height())
        .collect();
    assert_eq!(steps.len(), 2);
    assert!(steps.iter().all(|&h| h >= 44.0), "{steps:?}");
}

#[test]
fn the_frame_after_the_first_touch_is_laid_out_at_the_sizes_for_a_finger() {
    // The controls grow for a finger in that frame; the panels must not keep last frame's
    // heights, or the bar over the step buttons sits where a tap does not reach it.
    let mut harness = phone(LessonId::Lines);
    touch_at(&mut harness, Pos2::new(200.0, 200.0));
    harness.step();
    let rects = |harness: &Harness<'static, RasterlabApp>| {
        ["▴  Controls and explanations", "Step", "Fit"].map(|l| harness.get_by_label(l).rect())
    };
    let first = rects(&harness);
    let _ = harness.try_run();
    assert_eq!(first, rects(&harness));
    let [bar, step, _] = first;
    assert!(bar.max.y <= step.min.y, "{bar:?} over {step:?}");
}

/// A touch that starts and ends at `pos`, as a phone reports a tap.
fn touch_at(harness: &mut Harness<'static, RasterlabApp>, pos: Pos2) {
    let touch = |phase| egui::Event::Touch {
        device_id: egui::TouchDeviceId(1),
        id: egui::TouchId(1),
        phase,
        pos,
        force: None,
    };
    harness.event(touch(egui::TouchPhase::Start));
    harness.event(touch(egui::TouchPhase::End));
}

/// Whether a lesson is still rendering a preview in the background.
fn busy(app: &RasterlabApp) -> bool {
    match app.current {
        LessonId::Illumination => {
            app.illumination.rendering() || app.illumination.shown_render().is_none()
        }
        LessonId::Shading => app.shading.rendering() || app.shading.shown() < 3,
        _ => false,
    }
}

/// Every lesson as a phone shows it once the screen reports touch, named `narrow_<lesson id>`;
/// Lines and Colour also with the controls sheet open, `narrow_<lesson id>_controls`.
#[test]
fn snapshots_of_every_lesson_on_a_phone() {
    let mut failures = Vec::new();
    for lesson in LessonId::ALL {
        let mut harness = phone(lesson);
        // egui makes no pointer events of a touch, so this presses nothing wherever it lands.
        touch_at(&mut harness, (PHONE / 2.0).to_pos2());
        crate::common::settle(&mut harness, busy);
        let name = format!("narrow_{}", lesson.id());
        if let Err(e) = harness.try_snapshot(&name) {
            failures.push(e.to_string());
        }
        if matches!(lesson, LessonId::Lines | LessonId::Colour) {
            tap(&mut harness, "▴  Controls and explanations");
            // A finger lifted leaves no pointer behind to hover what the sheet opened under it.
            harness.event(egui::Event::PointerGone);
            crate::common::settle(&mut harness, busy);
            if let Err(e) = harness.try_snapshot(format!("{name}_controls")) {
                failures.push(e.to_string());
            }
        }
    }
    assert!(failures.is_empty(), "{failures:#?}");
}

#[test]
fn a_tablet_held_upright_is_laid_out_as_a_narrow_screen_once_it_reports_touch() {
    let tablet = Vec2::new(820.0, 1180.0);
    let mut harness = crate::common::harness_at(LessonId::Lines, tablet);
    assert!(
        harness.query_by_label("Lessons").is_some(),
        "a mouse keeps the side panels"
    );
    touch_at(&mut harness, Pos2::new(-10.0, -10.0));
    let _ = harness.try_run();
    let canvas = layout(&harness).canvas;
    assert!(canvas.width() >= tablet.x - 20.0, "{canvas:?}");
    assert!(harness.query_by_label_contains("☰").is_some());
    // Turned sideways it is wide enough for the side panels.
    harness.set_size(Vec2::new(1180.0, 820.0));
    let _ = harness.try_run();
    assert!(harness.query_by_label("Lessons").is_some());
}
