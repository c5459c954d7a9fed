//! The explanation of one vertex through the viewing pipeline (notes §4): the notes' `P(d)`
//! times `(x, y, z, 1)` gives `(x, y, z, z/d + 1)`; dividing by `w` gives the screen point
//! `x′ = xd/(z + d)`, `y′ = yd/(z + d)` and the depth `z′ = zd/(z + d)`, unless the vertex is on
//! or behind the eye plane (`w ≤ 0`), where the division is refused.

use super::{Explanation, LineKind};
use crate::lessons::viewing::ProjectionRow;
use crate::num;

/// The explanation of `row`, a vertex projected with the eye at distance `d`.
pub fn vertex_pipeline(row: &ProjectionRow, d: f64) -> Explanation {
    let (m, c) = (row.model, row.clip);
    let mut e = Explanation::new("The picked vertex through the pipeline");
    e.push(
        LineKind::Substituted,
        format!(
            "model p = [x, y, z, 1] = [{}, {}, {}, 1]",
            num::fixed(m.x, 3),
            num::fixed(m.y, 3),
            num::fixed(m.z, 3)
        ),
    );
    e.push(LineKind::Formula, "P(d)·p = [x, y, z, z/d + 1]");
    e.push(
        LineKind::Substituted,
        format!(
            "  = [{}, {}, {}, {}/{} + 1] = [{}, {}, {}, {}]",
            num::fixed(c.x, 3),
            num::fixed(c.y, 3),
            num::fixed(c.z, 3),
            num::fixed(m.z, 3),
            num::fixed(d, 3),
            num::fixed(c.x, 3),
            num::fixed(c.y, 3),
            num::fixed(c.z, 3),
            num::fixed(c.w, 3)
        ),
    );
    e.push(
        LineKind::Formula,
        "÷ w: [x/w, y/w, z/w] = [xd/(z + d), yd/(z + d), zd/(z + d)]",
    );
    match &row.homogenized {
        Ok(h) => {
            e.push(
                LineKind::Substituted,
                format!(
                    "  = [{}/{w}, {}/{w}, {}/{w}] = [{}, {}, {}]",
                    num::fixed(c.x, 3),
                    num::fixed(c.y, 3),
                    num::fixed(c.z, 3),
                    num::fixed(h.x, 3),
                    num::fixed(h.y, 3),
                    num::fixed(h.z, 3),
                    w = num::fixed(c.w, 3)
                ),
            );
            e.push(
                LineKind::Verdict,
                format!(
                    "screen (x′, y′) = ({}, {}), depth z′ = {}",
                    num::fixed(h.x, 3),
                    num::fixed(h.y, 3),
                    num::fixed(h.z, 3)
                ),
            );
        }
        Err(why) => {
            e.push(
                LineKind::Verdict,
                format!("w = {}: not divided ({why})", num::fixed(c.w, 3)),
            );
            e.push(
                LineKind::Note,
                "At z = −d the vertex is in the plane of the eye: w = 0 and x′ = xd/(z + d) would \
                 be infinite. Behind the eye (z < −d) w is negative and dividing flips the point \
                 through the centre of the screen. The renderer never divides such a vertex: it \
                 clips each edge at the near plane first and draws only the part in front.",
            );
        }
    }
    e
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lessons::viewing::project_vertex;
    use glam::DVec3;

    #[test]
    fn a_vertex_in_front_is_divided_and_one_behind_is_not() {
        let e = vertex_pipeline(&project_vertex(DVec3::new(1.0, 2.0, 2.0), 2.0), 2.0);
        // w = 2/2 + 1 = 2, so (0.5, 1, 1).
        assert!(
            e.to_string()
                .contains("screen (x′, y′) = (0.5, 1), depth z′ = 1"),
            "{e}"
        );
        let e = vertex_pipeline(&project_vertex(DVec3::new(1.0, 2.0, -3.0), 2.0), 2.0);
        assert!(e.to_string().contains("not divided"), "{e}");
    }
}
