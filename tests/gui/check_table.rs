//! "Check my table" in the Lines and Shading lessons: a pasted table with one slip is marked
//! at its row and cell, counted, and explained with that step's numbers; text it cannot read
//! is named.

use egui::Vec2;
use egui_kittest::kittest::{NodeT, Queryable};
use rasterlab::lessons::registry::LessonId;

use crate::common::harness_at;

/// The notes' Figure 1, (0, 0) → (8, 3), traced by hand with one slip at k = 4: after the tie
/// d = 0 + H = -10, written as 0 + L = 6.
const ONE_SLIP: &str = "k x y d choice
0 0 0 -2 E
1 1 0 4 NE
2 2 1 -6 E
3 3 1 0 NE
4 4 2 6 E
5 5 2 -4 E
6 6 2 2 NE
7 7 3 -8 E
";

#[test]
fn a_pasted_table_with_one_slip_is_marked_counted_and_explained() {
    let mut harness = harness_at(LessonId::Lines, Vec2::new(1280.0, 1800.0));
    harness.get_by_label("Check my table").click();
    harness.run();
    harness.get_by_label("Your table").focus();
    harness.run();
    harness.event(egui::Event::Paste(ONE_SLIP.to_owned()));
    harness.run();
    assert!(harness.query_by_label("7 of 8 rows right").is_some());
    assert!(harness.query_by_label("row 5: d is -10, not '6'").is_some());
    // The marked cell is the 6 of row 5, and says so to a screen reader.
    let marked: Vec<_> = harness
        .query_all_by_label("6")
        .filter(|n| {
            n.accesskit_node()
                .description()
                .is_some_and(|d| d.starts_with("the first wrong cell: row 5: d"))
        })
        .collect();
    assert_eq!(marked.len(), 1);
    // That step's explanation, with its numbers.
    assert!(harness.query_by_label("Step 4 of 8").is_some());
    assert!(
        harness
            .query_by_label_contains("2·(4 + 1)·3 − (2·2 + 1)·8 = -10")
            .is_some()
    );
}

#[test]
fn text_the_reader_refuses_is_named_and_the_lesson_goes_on() {
    let mut harness = harness_at(LessonId::Lines, Vec2::new(1280.0, 1800.0));
    harness.get_by_label("Check my table").click();
    harness.run();
    harness.get_by_label("Your table").focus();
    harness.run();
    harness.event(egui::Event::Paste("0 0 0 NaN E\n".to_owned()));
    harness.run();
    assert!(
        harness
            .query_by_label_contains("column d: 'NaN' is not a number")
            .is_some()
    );
    harness.get_by_label("Clear").click();
    harness.run();
    assert!(harness.query_by_label_contains("is not a number").is_none());
}

#[test]
fn a_gouraud_table_with_one_value_off_is_marked_in_the_shading_lesson() {
    let trace = rasterlab::lessons::shading::ShadingLesson::default().trace();
    let mut rows: Vec<String> = trace
        .steps()
        .iter()
        .take(4)
        .map(|s| {
            let kind = match s.kind {
                rasterlab::raster::triangle::TriangleStepKind::Edge { .. } => "edge",
                rasterlab::raster::triangle::TriangleStepKind::Span { .. } => "span",
                rasterlab::raster::triangle::TriangleStepKind::Pixel => "pixel",
            };
            format!("{kind}, {}, {}, {:.2}", s.pixel.x, s.pixel.y, s.value.x)
        })
        .collect();
    // Row 2's intensity a tenth too high.
    let (head, value) = rows[1].rsplit_once(", ").expect("four cells");
    let value: f64 = value.parse().expect("a number");
    rows[1] = format!("{head}, {:.2}", value + 0.1);
    let mut harness = harness_at(LessonId::Shading, Vec2::new(1280.0, 1800.0));
    harness.get_by_label("Check my table").click();
    harness.run();
    harness.get_by_label("Your table").focus();
    harness.run();
    harness.event(egui::Event::Paste(rows.join("\n")));
    harness.run();
    let summary = format!(
        "3 of {} rows right; the table stops after row 4",
        trace.len()
    );
    assert!(harness.query_by_label(&summary).is_some(), "{summary}");
    assert!(harness.query_by_label_contains("row 2: I is ").is_some());
    let title = format!("Step 2 of {}", trace.len());
    assert!(harness.query_by_label(&title).is_some(), "{title}");
}
