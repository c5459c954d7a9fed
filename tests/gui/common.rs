//! The app in an egui_kittest harness, as every GUI test starts it.

use egui::Vec2;
use egui_kittest::Harness;
use rasterlab::app::RasterlabApp;
use rasterlab::lessons::registry::LessonId;

/// A fresh app in the light theme showing lesson `lesson`, past the first page and without
/// measured times (they change from run to run, and snapshots must not).
pub fn harness_at(lesson: LessonId, size: Vec2) -> Harness<'static, RasterlabApp> {
    let mut app = RasterlabApp::default();
    app.settings.dark = false;
    app.settings.show_timings = false;
    app.settings.welcomed = true;
    app.current = lesson;
    let mut harness = Harness::builder()
        .with_size(size)
        .with_context_setup(rasterlab::app::setup_context)
        .build_ui_state(|ui, app: &mut RasterlabApp| app.show(ui), app);
    // Finished background work wakes the UI, so the first frames may not settle at once.
    let _ = harness.try_run();
    harness
}

/// A primary click at screen point `pos` (egui_kittest clicks nodes; canvases need points).
pub fn click_at(harness: &Harness<'static, RasterlabApp>, pos: egui::Pos2) {
    harness.hover_at(pos);
    harness.drag_at(pos);
    harness.drop_at(pos);
}

/// Runs frames until no preview of the lesson is rendering in the background.
pub fn settle(harness: &mut Harness<'static, RasterlabApp>, busy: fn(&RasterlabApp) -> bool) {
    for _ in 0..4000 {
        // Finished background renders wake the UI, so a frame may not settle at once.
        let _ = harness.try_run();
        if !busy(harness.state()) {
            let _ = harness.try_run();
            if !busy(harness.state()) {
                return;
            }
        }
        std::thread::sleep(std::time::Duration::from_millis(5));
    }
    panic!("the previews did not finish rendering");
}
