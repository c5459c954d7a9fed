//! "Check my table": any text is a report or a one-line refusal, for the line, the circle and
//! the triangle, and a report agrees with itself.
#![no_main]

use libfuzzer_sys::fuzz_target;
use rasterlab::lessons::check::{CheckTable, check};
use rasterlab::lessons::circles::CircleLesson;
use rasterlab::lessons::lines::LineLesson;
use rasterlab::lessons::shading::ShadingLesson;

fn checked(trace: &impl CheckTable, text: &str) {
    match check(trace, text) {
        Ok(report) => {
            let rows = report.rows.len();
            assert!(report.right <= rows);
            match &report.mistake {
                None => assert_eq!(report.right, rows),
                Some(mistake) => assert!(mistake.row >= 1 && mistake.row <= rows + 1),
            }
            assert!(!report.to_string().is_empty());
        }
        Err(e) => assert_eq!(e.to_string().lines().count(), 1, "{e}"),
    }
}

fuzz_target!(|text: &str| {
    // The lessons' first cases: the notes' Figure 1 line and a Figure 3 circle.
    checked(&LineLesson::default().trace(), text);
    checked(&CircleLesson::default().trace(), text);
    checked(&ShadingLesson::default().trace(), text);
});
