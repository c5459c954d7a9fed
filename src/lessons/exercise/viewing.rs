//! The Viewing exercise (notes §4): a vertex through the notes' perspective `P(d)`, the eye at
//! distance `d` in front of the screen `z = 0`: `P(d)·(x, y, z, 1) = (x, y, z, z/d + 1)`, then
//! `x′ = xd/(z + d)`, `y′ = yd/(z + d)`, `z′ = zd/(z + d)`; and, from level 2, whether a vertex
//! is clipped, on or behind the near plane `w = W_MIN` just in front of the eye.
//!
//! Everything is dealt in integers with `d ≤ 500`, so a vertex is either at `z + d ≥ 1`
//! (`w ≥ 1/d ≥ 0.002`, kept) or at `z + d ≤ 0` (`w ≤ 0`, clipped), never near the boundary.
//! Level 1 keeps every vertex beyond the screen (`z ≥ 0`, `2 ≤ d ≤ 8`); level 2 puts some
//! behind the eye; level 3 has coordinates up to ±1000 and `d` up to 500.

use glam::DVec3;

use super::{Case, Expected, Level, Question, pick};
use crate::lessons::explain::viewing::vertex_pipeline;
use crate::lessons::viewing::project_vertex;
use crate::random::SplitMix64;

/// Coordinates are accepted to this distance.
const TOLERANCE: f64 = 0.01;

/// Vertices dealt per case.
const VERTICES: usize = 2;

/// Deals `d` and two vertices, and asks where each lands, or whether it is clipped.
pub(super) fn deal(rng: &mut SplitMix64, level: Level) -> Case {
    let (d, reach) = match level {
        Level::First => (pick(rng, 2, 8), 5),
        Level::Any => (pick(rng, 1, 10), 5),
        Level::Large => (pick(rng, 50, 500), 1000),
    };
    let mut questions = Vec::new();
    let mut vertices = Vec::new();
    for name in ["A", "B"].into_iter().take(VERTICES) {
        let (x, y) = (pick(rng, -reach, reach), pick(rng, -reach, reach));
        let z = match level {
            Level::First => pick(rng, 0, 10),
            Level::Any => pick(rng, -2 * d, 10),
            Level::Large => pick(rng, -2 * d, 1000),
        };
        let p = DVec3::new(x as f64, y as f64, z as f64);
        let row = project_vertex(p, d as f64);
        let explanation = vertex_pipeline(&row, d as f64);
        vertices.push(format!("{name} = ({x}, {y}, {z})"));
        if level != Level::First {
            questions.push(Question {
                prompt: format!("{name} = ({x}, {y}, {z}) after clipping"),
                expected: Expected::Choice {
                    options: vec!["kept".to_owned(), "clipped".to_owned()],
                    right: usize::from(row.homogenized.is_err()),
                },
                explanation: explanation.clone(),
                next_pixel: None,
            });
        }
        if let Ok(h) = row.homogenized {
            questions.push(Question {
                prompt: format!("Where P(d) takes {name} = ({x}, {y}, {z})"),
                expected: Expected::Numbers {
                    names: ["x′", "y′", "z′"].map(str::to_owned).to_vec(),
                    values: h.to_array().to_vec(),
                    tolerance: TOLERANCE,
                },
                explanation,
                next_pixel: None,
            });
        }
    }
    Case {
        setup: vec![
            format!(
                "The notes' perspective P(d) with d = {d}: the eye at (0, 0, −d), the screen \
                 z = 0; vertices {}.",
                vertices.join(", ")
            ),
            "A vertex on or behind the eye (w = z/d + 1 ≤ 0) is clipped; a kept one lands at \
             (x′, y′, z′) = (x, y, z)·d/(z + d)."
                .to_owned(),
        ],
        questions,
    }
}
