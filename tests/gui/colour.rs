//! The Colour lesson driven through egui_kittest.

use crate::common::harness_at;
use egui::Vec2;
use egui_kittest::kittest::{NodeT, Queryable};
use rasterlab::lessons::registry::LessonId;

const COLOUR: LessonId = LessonId::Colour;

#[test]
fn a_deep_blue_is_flagged_out_of_gamut() {
    let mut harness = harness_at(COLOUR, Vec2::new(1280.0, 900.0));
    harness.get_by_label("Deep blue 460 nm").click();
    harness.run();
    assert!(
        harness
            .query_by_label_contains("Out of gamut: a component is negative")
            .is_some()
    );
}

#[test]
fn snapshot_of_the_colour_lesson() {
    let mut harness = harness_at(COLOUR, Vec2::new(1280.0, 820.0));
    harness.snapshot("colour_580nm");
}

/// The chromaticity diagram is numbered on both axes, and the black-and-white receiver's four
/// pictures and their captions fit the panel or scroll into it (the I and Q captions fell off
/// its bottom), each caption whole on at most two lines (on a phone they broke a letter a line
/// and were cut at the right).
#[test]
fn the_chromaticity_diagram_has_axis_numbers_and_the_yiq_captions_fit() {
    let sizes = [(1024.0, 700.0), (1920.0, 1080.0), (390.0, 844.0)];
    for size in sizes.map(|(w, h)| Vec2::new(w, h)) {
        let mut harness = harness_at(COLOUR, size);
        let diagram = harness.get_by_label_contains("chromaticity diagram").rect();
        for tenths in 0..=8 {
            let text = format!("0.{tenths}");
            let number = harness
                .query_all_by_label(&text)
                .find(|n| diagram.expand(40.0).contains(n.rect().center()));
            assert!(number.is_some(), "{text} on the diagram's axes at {size:?}");
        }
        let window = egui::Rect::from_min_size(egui::Pos2::ZERO, size);
        for caption in ["colour", "Y (luma)", "I (orange–cyan)", "Q (purple–green)"] {
            harness
                .get_by_role_and_label(egui::Role::Label, caption)
                .scroll_to_me();
            harness.run();
            let rect = harness
                .get_by_role_and_label(egui::Role::Label, caption)
                .rect();
            assert!(
                window.contains_rect(rect),
                "{caption} at {rect:?} is inside the window at {size:?}"
            );
            let line = harness.ctx.global_style().text_styles[&egui::TextStyle::Body].size * 1.5;
            assert!(
                rect.height() <= 2.0 * line,
                "{caption} at {rect:?} is on at most two lines at {size:?}"
            );
        }
    }
}

/// The diagram's text, each wavelength, axis number and "current" centred within `margin` of it, with its
/// place: `(label, rect)`.
fn diagram_text(
    harness: &egui_kittest::Harness<'_, rasterlab::app::RasterlabApp>,
    margin: f32,
) -> Vec<(String, egui::Rect)> {
    let diagram = harness.get_by_label_contains("chromaticity diagram").rect();
    harness
        .query_all_by_role(egui::Role::Label)
        .filter_map(|n| {
            let node = n.accesskit_node();
            Some((node.label().or(node.value())?, n.rect()))
        })
        .filter(|(label, rect)| {
            let text = label.ends_with(" nm") || label.starts_with("0.") || label == "current";
            text && diagram.expand(margin).contains(rect.center())
        })
        .collect()
}

/// On a laptop, and larger still in presentation mode, the red end's wavelengths were drawn
/// over one another and the y numbers over the text beside the diagram: now no piece of the
/// diagram's text covers another, and all of it ends left of that text.
#[test]
fn the_chromaticity_diagram_text_keeps_clear_on_a_laptop_and_when_presenting() {
    for presentation in [false, true] {
        let mut harness = harness_at(COLOUR, Vec2::new(1024.0, 700.0));
        harness.state_mut().settings.presentation = presentation;
        harness.run();
        let text = diagram_text(&harness, 80.0);
        assert!(
            text.len() >= 12,
            "wavelengths and numbers are drawn: {text:?}"
        );
        let beside = harness
            .get_by_label_contains("or drag in the diagram")
            .rect();
        for (i, (a, ra)) in text.iter().enumerate() {
            assert!(
                ra.right() <= beside.left(),
                "{a} at {ra:?} ends left of the text beside it at {beside:?} (presenting: {presentation})"
            );
            for (b, rb) in &text[i + 1..] {
                assert!(
                    !ra.intersects(*rb),
                    "{a} at {ra:?} covers {b} at {rb:?} (presenting: {presentation})"
                );
            }
        }
    }
}

/// On a phone the diagram is a third of a desktop's, and smaller still with the controls
/// open; its wavelengths and axis numbers were drawn over one another, and "current" over the
/// y numbers: now none covers another, and each stays on the canvas.
#[test]
fn the_chromaticity_diagram_text_does_not_overlap_on_a_phone() {
    let mut harness = harness_at(COLOUR, Vec2::new(390.0, 844.0));
    for controls in [false, true] {
        if controls {
            harness.get_by_label("▴  Controls and explanations").click();
            let _ = harness.try_run();
        }
        let diagram = harness.get_by_label_contains("chromaticity diagram").rect();
        let text = diagram_text(&harness, 40.0);
        let wavelengths = text.iter().filter(|(label, _)| label.ends_with(" nm"));
        assert!(
            wavelengths.count() >= 1,
            "some wavelengths are kept: {text:?} (controls open: {controls})"
        );
        assert!(text.iter().any(|(label, _)| label == "current"), "{text:?}");
        for (i, (a, ra)) in text.iter().enumerate() {
            assert!(
                diagram.contains_rect(*ra),
                "{a} at {ra:?} is inside {diagram:?} (controls open: {controls})"
            );
            for (b, rb) in &text[i + 1..] {
                assert!(
                    !ra.intersects(*rb),
                    "{a} at {ra:?} covers {b} at {rb:?} (controls open: {controls})"
                );
            }
        }
    }
}
