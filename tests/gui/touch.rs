//! Fingers: a pinch on a canvas zooms the canvas, anywhere else it zooms the whole UI; a tap on
//! a pixel shows what hovering shows.

use egui::{Pos2, Vec2};
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use rasterlab::app::RasterlabApp;
use rasterlab::lessons::registry::LessonId;

use crate::common::harness_at;

/// Two fingers placed `start` apart around `center`, spread to twice that over ten frames,
/// then lifted.
fn pinch_out(harness: &mut Harness<'static, RasterlabApp>, center: Pos2, start: f32) {
    let touch = |harness: &mut Harness<'static, RasterlabApp>, id, phase, pos| {
        harness.event(egui::Event::Touch {
            device_id: egui::TouchDeviceId(7),
            id: egui::TouchId(id),
            phase,
            pos,
            force: None,
        });
    };
    let fingers = |half: f32| [center - Vec2::new(half, 0.0), center + Vec2::new(half, 0.0)];
    for (id, pos) in fingers(start / 2.0).into_iter().enumerate() {
        touch(harness, id as u64, egui::TouchPhase::Start, pos);
    }
    harness.run();
    for step in 1..=10 {
        let half = start / 2.0 * (1.0 + step as f32 / 10.0);
        for (id, pos) in fingers(half).into_iter().enumerate() {
            touch(harness, id as u64, egui::TouchPhase::Move, pos);
        }
        harness.run();
    }
    for (id, pos) in fingers(start).into_iter().enumerate() {
        touch(harness, id as u64, egui::TouchPhase::End, pos);
    }
    harness.run();
}

#[test]
fn a_pinch_on_the_grid_zooms_the_grid_and_elsewhere_the_ui() {
    let mut harness = harness_at(LessonId::Lines, Vec2::new(1280.0, 820.0));
    harness.run();
    let layout = harness.state().layout.unwrap();
    let cell = harness.state().lines.view.cell;
    // The pointer follows the first finger, as eframe reports it.
    let over_grid = layout.canvas.center() - Vec2::new(0.0, 80.0);
    harness.hover_at(over_grid);
    pinch_out(&mut harness, over_grid, 60.0);
    assert!(
        harness.state().lines.view.cell > cell * 1.5,
        "the grid zoomed"
    );
    assert_eq!(harness.state().settings.ui_zoom, 1.0, "the UI did not");

    let over_controls = layout.controls.center();
    harness.hover_at(over_controls);
    pinch_out(&mut harness, over_controls, 60.0);
    let zoom = harness.state().settings.ui_zoom;
    assert!((1.8..=2.2).contains(&zoom), "the UI zoomed to {zoom}");
}

/// The screen position of grid point `p` on the Lines canvas.
fn lines_point(harness: &Harness<'static, RasterlabApp>, p: glam::IVec2) -> Pos2 {
    let rect = harness.get_by_label_contains("line from").rect();
    let view = harness.state().lines.view;
    let size = glam::DVec2::new(f64::from(rect.width()), f64::from(rect.height()));
    let s = view.canvas_from_grid(size, p.as_dvec2());
    rect.min + Vec2::new(s.x as f32, s.y as f32)
}

#[test]
fn a_tapped_pixel_shows_its_values_until_a_tap_on_it_again_or_elsewhere() {
    let mut harness = harness_at(LessonId::Lines, Vec2::new(1280.0, 820.0));
    // A touch outside the UI: the harness then reports a touch screen.
    for phase in [egui::TouchPhase::Start, egui::TouchPhase::End] {
        harness.event(egui::Event::Touch {
            device_id: egui::TouchDeviceId(7),
            id: egui::TouchId(0),
            phase,
            pos: Pos2::new(-10.0, -10.0),
            force: None,
        });
    }
    harness.run();
    let shown =
        |harness: &Harness<'static, RasterlabApp>| harness.query_by_label("pixel (2, 1)").is_some();
    let tap = |harness: &mut Harness<'static, RasterlabApp>| {
        let at = lines_point(harness, glam::IVec2::new(2, 1));
        crate::common::click_at(harness, at);
        harness.run();
    };
    tap(&mut harness);
    assert!(shown(&harness), "a tap shows the pixel's values");
    tap(&mut harness);
    assert!(!shown(&harness), "a second tap on it puts them away");
    tap(&mut harness);
    assert!(shown(&harness));
    harness.get_by_label("Step").click();
    harness.run();
    assert!(!shown(&harness), "a tap elsewhere puts them away");
}
