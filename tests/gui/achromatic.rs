//! The Achromatic light lesson driven through egui_kittest.

use crate::common::harness_at;
use egui::Vec2;
use egui_kittest::kittest::Queryable;
use rasterlab::lessons::registry::LessonId;

const ACHROMATIC: LessonId = LessonId::Achromatic;

#[test]
fn changing_k_and_gamma_updates_r_and_the_lookup_table() {
    let mut harness = harness_at(ACHROMATIC, Vec2::new(1280.0, 1000.0));
    harness.get_by_label("The notes' example").click();
    harness.run();
    assert!(
        harness
            .query_by_label("r = (1/I0)^(1/(k−1)) = (1/0.02)^(1/63) = 1.0641")
            .is_some()
    );
    harness.get_by_label("Bilevel (k = 2)").click();
    harness.run();
    assert!(
        harness
            .query_by_label("r = (1/I0)^(1/(k−1)) = (1/0.02)^(1/1) = 50.0000")
            .is_some(),
        "k = 2 gives r = 1/I0"
    );
    harness.get_by_label("γ = 2.5").click();
    harness.run();
    let lesson = harness.state().achromatic.lesson.clone();
    assert_eq!(lesson.gamma, 2.5);
    harness.get_by_label_contains("Lookup table (").click();
    harness.run();
    // Level 0 is I0; its corrected voltage is (I0 / K)^(1/γ).
    let v0 = (lesson.i0 / lesson.k_crt).powf(1.0 / lesson.gamma);
    assert!(
        harness.query_by_label(&format!("{v0:.5}")).is_some(),
        "the LUT shows V = {v0:.5} for level 0"
    );
}

#[test]
fn halftoning_is_measured_in_the_background_and_the_table_fills() {
    let mut harness = harness_at(ACHROMATIC, Vec2::new(1280.0, 900.0));
    // The page switch comes before the section heading of the same name.
    harness
        .query_all_by_label("Halftoning")
        .next()
        .expect("the Halftoning page")
        .click();
    let mut frames = 0;
    while harness.state().achromatic.comparison().is_none() && frames < 2000 {
        std::thread::sleep(std::time::Duration::from_millis(5));
        // A running job asks for repaints: one frame at a time, not run-until-settled.
        harness.step();
        frames += 1;
    }
    let rows = harness
        .state()
        .achromatic
        .comparison()
        .expect("the comparison finished");
    assert_eq!(rows.len(), 4);
    for name in [
        "Threshold",
        "Bayer (dispersed dot)",
        "Clustered dot",
        "Floyd–Steinberg",
    ] {
        assert!(
            harness.query_all_by_label(name).next().is_some(),
            "{name} in the table"
        );
    }
}

#[test]
fn an_unreadable_picture_is_reported_and_the_lesson_keeps_working() {
    let mut harness = harness_at(ACHROMATIC, Vec2::new(1280.0, 900.0));
    let dir = std::env::temp_dir().join("rasterlab-gui-achromatic");
    std::fs::create_dir_all(&dir).expect("a temp dir");
    let bad = dir.join("not-a-picture.png");
    std::fs::write(&bad, b"this is not a PNG").expect("write the bad file");
    harness.get_by_label("Image file").click();
    harness
        .get_by_label("Image file")
        .type_text(&bad.display().to_string());
    harness.run();
    harness.get_by_label("Open").click();
    // The picture is read in a background job, which asks for repaints while it runs: step one
    // frame at a time until the failure names the file.
    let mut frames = 0;
    while harness
        .query_by_label_contains("not-a-picture.png")
        .is_none()
    {
        std::thread::sleep(std::time::Duration::from_millis(5));
        harness.step();
        frames += 1;
        assert!(frames < 2000, "the failure is reported in time");
    }
    assert!(!harness.state().achromatic.measuring());
    assert!(harness.state().achromatic.comparison().is_none());
}

#[test]
fn snapshot_of_the_achromatic_lesson() {
    let mut harness = harness_at(ACHROMATIC, Vec2::new(1280.0, 820.0));
    harness.snapshot("achromatic_levels_default");
}

/// Each gamma ramp has a caption beside it saying what it shows, with the current γ and K.
#[test]
fn each_gamma_ramp_is_explained_with_the_current_gamma() {
    let mut harness = harness_at(ACHROMATIC, Vec2::new(1280.0, 1000.0));
    for gamma in ["2.5", "1"] {
        harness.get_by_label(&format!("γ = {gamma}")).click();
        harness.run();
        let k = rasterlab::num::fixed(harness.state().achromatic.lesson.k_crt, 2);
        for caption in [
            format!("so the CRT emits K·x^γ = {k}·x^{gamma};"),
            format!("Corrected: V = (x/K)^(1/γ) = (x/{k})^(1/{gamma}),"),
            format!("(here γ = {gamma})"),
        ] {
            assert!(
                harness.query_by_label_contains(&caption).is_some(),
                "a caption says {caption}"
            );
        }
    }
}

/// The halftoning results wrap into rows that fit the width and scroll, so every method's
/// picture can be seen at 1024×700 (they sat in one row, and Floyd–Steinberg was cut off).
#[test]
fn every_halftoning_result_fits_the_width_and_can_be_scrolled_to() {
    let mut harness = harness_at(ACHROMATIC, Vec2::new(1024.0, 700.0));
    harness
        .query_all_by_label("Halftoning")
        .next()
        .expect("the Halftoning page")
        .click();
    let _ = harness.try_run();
    let mut frames = 0;
    while harness.state().achromatic.comparison().is_none() && frames < 2000 {
        std::thread::sleep(std::time::Duration::from_millis(5));
        harness.step();
        frames += 1;
    }
    let _ = harness.try_run();
    let image = |harness: &egui_kittest::Harness<'static, rasterlab::app::RasterlabApp>,
                 name: &str| {
        harness
            .get_by_role_and_label(egui::Role::Image, name)
            .rect()
    };
    let left = image(&harness, "Original").left();
    for name in [
        "Original",
        "Threshold",
        "Bayer (dispersed dot)",
        "Clustered dot",
        "Floyd–Steinberg",
    ] {
        harness
            .get_by_role_and_label(egui::Role::Image, name)
            .scroll_to_me();
        let _ = harness.try_run();
        let rect = image(&harness, name);
        assert!(
            rect.left() >= left - 0.5 && rect.right() <= 1024.0 && rect.top() >= 0.0,
            "{name} at {rect:?} is within the results' width"
        );
        assert!(
            rect.bottom() <= 700.0,
            "{name} at {rect:?} scrolls into view"
        );
    }
}

/// On a phone each ramp's caption sat beside its band in a column too narrow for it, and the
/// band's own label ran out of the band into it: now the bands are the page's width, their
/// labels fit them, and the captions are under the ramps, one after another, the page
/// scrolling to each.
#[test]
fn the_ramp_captions_are_apart_and_can_be_scrolled_to_on_a_phone() {
    let mut harness = harness_at(ACHROMATIC, Vec2::new(390.0, 844.0));
    let starts = [
        "Uncorrected: V = x",
        "Corrected: V = (x/K)",
        "sRGB: the display",
    ];
    for start in starts {
        harness.get_by_label_contains(start).scroll_to_me();
        harness.run();
        let page = harness.state().layout.expect("a frame was laid out").canvas;
        let rect = harness.get_by_label_contains(start).rect();
        assert!(
            page.contains_rect(rect),
            "{start}… at {rect:?} is in {page:?}"
        );
        let ramps = harness
            .get_by_label_contains("gradient ramps at gamma")
            .rect();
        assert!(
            !rect.intersects(ramps),
            "{start}… at {rect:?} is off the ramps"
        );
    }
    // The canvas writes each band's label in 15-point text, 6 points right of 8 pixels in.
    let ramps = harness
        .get_by_label_contains("gradient ramps at gamma")
        .rect();
    for ramp in rasterlab::achromatic::gamma::Ramp::ALL {
        let font = egui::FontId::proportional(15.0);
        let width = harness.ctx.fonts_mut(|f| {
            let galley = f.layout_no_wrap(ramp.name().to_owned(), font, egui::Color32::BLACK);
            galley.size().x
        });
        assert!(
            14.0 + width <= ramps.width(),
            "{} fits {ramps:?}",
            ramp.name()
        );
    }
    let rect = |start: &str| harness.get_by_label_contains(start).rect();
    for pair in starts.windows(2) {
        let (above, below) = (rect(pair[0]), rect(pair[1]));
        assert!(
            above.bottom() <= below.top(),
            "{above:?} ends above {below:?}"
        );
    }
}
