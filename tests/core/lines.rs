//! Properties of the midpoint line over the whole i32 plane, checked in exact integer arithmetic.

use glam::IVec2;
use proptest::prelude::*;
use rasterlab::raster::line::{Choice, LineTrace, TieRule, draw_line};

fn tie_rule() -> impl Strategy<Value = TieRule> {
    prop_oneof![
        Just(TieRule::Symmetric),
        Just(TieRule::Diagonal),
        Just(TieRule::Straight)
    ]
}

/// Endpoints in ±1000.
fn small_point() -> impl Strategy<Value = IVec2> {
    (-1000..=1000i32, -1000..=1000i32).prop_map(|(x, y)| IVec2::new(x, y))
}

/// A short line anywhere in the i32 plane: a random start and an offset of up to ±300,
/// saturated at the edges so endpoints near ±2³¹ are common.
fn short_line_anywhere() -> impl Strategy<Value = (IVec2, IVec2)> {
    let coord = prop_oneof![
        any::<i32>(),
        (i32::MAX - 400..=i32::MAX),
        (i32::MIN..=i32::MIN + 400),
    ];
    (coord.clone(), coord, -300..=300i32, -300..=300i32).prop_map(|(x, y, dx, dy)| {
        let from = IVec2::new(x, y);
        (from, IVec2::new(x.saturating_add(dx), y.saturating_add(dy)))
    })
}

fn any_point() -> impl Strategy<Value = IVec2> {
    (any::<i32>(), any::<i32>()).prop_map(|(x, y)| IVec2::new(x, y))
}

/// Checks every property of one enumerated line.
fn check_line(from: IVec2, to: IVec2, tie: TieRule) -> Result<(), TestCaseError> {
    let trace = LineTrace::new(from, to, tie);
    let pixels: Vec<IVec2> = trace.steps().map(|s| s.pixel).collect();
    let dx = i128::from(to.x) - i128::from(from.x);
    let dy = i128::from(to.y) - i128::from(from.y);
    let count = dx.abs().max(dy.abs()) + 1;
    prop_assert_eq!(pixels.len() as i128, count);
    prop_assert_eq!(pixels[0], from);
    prop_assert_eq!(*pixels.last().expect("at least one pixel"), to);

    let steep = dy.abs() > dx.abs();
    for pair in pixels.windows(2) {
        let step = pair[1].as_i64vec2() - pair[0].as_i64vec2();
        let (major, minor) = if steep {
            (step.y, step.x)
        } else {
            (step.x, step.y)
        };
        prop_assert_eq!(major.abs(), 1, "major coordinate steps by exactly 1");
        prop_assert!(minor.abs() <= 1, "8-connected");
    }

    // Minor distance from the exact line, times 2·|du|: |2·du·(v − v0) − 2·(u − u0)·dv| ≤ |du|.
    for p in &pixels {
        let (px, py) = (
            i128::from(p.x) - i128::from(from.x),
            i128::from(p.y) - i128::from(from.y),
        );
        let error2 = if steep {
            2 * dy * px - 2 * py * dx
        } else {
            2 * dx * py - 2 * px * dy
        };
        let du = if steep { dy.abs() } else { dx.abs() };
        prop_assert!(error2.abs() <= du, "pixel {p} is more than ½ from the line");
    }

    // The O(1) step, the incremental iterator and the fast path agree.
    for (k, step) in trace.steps().enumerate() {
        prop_assert_eq!(trace.step(k as u64), Some(step));
    }
    let mut drawn = Vec::with_capacity(pixels.len());
    draw_line(from, to, tie, &mut |p| drawn.push(p));
    prop_assert_eq!(&drawn, &pixels);
    Ok(())
}

fn sorted(mut pixels: Vec<IVec2>) -> Vec<(i32, i32)> {
    let mut v: Vec<(i32, i32)> = pixels.drain(..).map(|p| (p.x, p.y)).collect();
    v.sort_unstable();
    v
}

proptest! {
    #![proptest_config(crate::proptest_config_with_cases(400))]

    #[test]
    fn small_lines_satisfy_every_property(from in small_point(), to in small_point(), tie in tie_rule()) {
        check_line(from, to, tie)?;
    }

    #[test]
    fn short_lines_anywhere_satisfy_every_property((from, to) in short_line_anywhere(), tie in tie_rule()) {
        check_line(from, to, tie)?;
    }

    #[test]
    fn the_symmetric_rule_is_reversible_anywhere((from, to) in short_line_anywhere()) {
        let forward: Vec<IVec2> = LineTrace::new(from, to, TieRule::Symmetric).steps().map(|s| s.pixel).collect();
        let backward: Vec<IVec2> = LineTrace::new(to, from, TieRule::Symmetric).steps().map(|s| s.pixel).collect();
        prop_assert_eq!(sorted(forward), sorted(backward));
    }

    #[test]
    fn small_reversed_lines_light_the_same_set(from in small_point(), to in small_point()) {
        let forward: Vec<IVec2> = LineTrace::new(from, to, TieRule::Symmetric).steps().map(|s| s.pixel).collect();
        let backward: Vec<IVec2> = LineTrace::new(to, from, TieRule::Symmetric).steps().map(|s| s.pixel).collect();
        prop_assert_eq!(sorted(forward), sorted(backward));
    }

    /// Lines of up to 2³² pixels, checked without enumerating them: the first and last steps,
    /// sampled steps against their successors, and the bounds of d.
    #[test]
    fn lines_spanning_the_i32_range_never_overflow(from in any_point(), to in any_point(), tie in tie_rule(), samples in proptest::collection::vec(any::<u64>(), 8)) {
        let trace = LineTrace::new(from, to, tie);
        let n = trace.decision_count();
        let first = trace.step(0).expect("first step");
        let last = trace.step(n).expect("last step");
        prop_assert_eq!(first.pixel, from);
        prop_assert_eq!(last.pixel, to);
        prop_assert!(last.decision.is_none());
        prop_assert!(trace.step(n + 1).is_none());
        let (du, dv) = (trace.du, trace.dv);
        let ks = samples.iter().map(|s| if n == 0 { 0 } else { s % n });
        for k in ks.chain([0, n.saturating_sub(1)]) {
            let step = trace.step(k).expect("in range");
            let (num, den) = trace.minor_error(k);
            prop_assert!(2 * num.abs() <= den, "within ½ of the line");
            if let Some(decision) = step.decision {
                prop_assert!(decision.d >= 2 * (dv - du) && decision.d <= 2 * dv, "d = {} out of bounds", decision.d);
                let next = trace.step(k + 1).expect("a decision has a successor");
                let expected = match decision.choice {
                    Choice::Straight => step.pixel + trace.major_step,
                    Choice::Diagonal => step.pixel + trace.major_step + trace.minor_step,
                };
                prop_assert_eq!(next.pixel, expected);
                if let Some(next_decision) = next.decision {
                    prop_assert_eq!(next_decision.d, decision.d_next);
                }
            }
        }
        // The incremental algorithm agrees with the closed form on its first steps.
        for step in trace.steps().take(64) {
            prop_assert_eq!(trace.step(step.k), Some(step));
        }
    }
}

#[test]
fn the_full_diagonal_of_the_i32_plane() {
    let trace = LineTrace::new(
        IVec2::new(i32::MIN, i32::MIN),
        IVec2::new(i32::MAX, i32::MAX),
        TieRule::Symmetric,
    );
    assert_eq!(trace.pixel_count(), 1 << 32);
    let middle = trace.step(1 << 31).expect("in range");
    assert_eq!(middle.pixel, IVec2::new(0, 0));
    assert_eq!(
        middle.decision.map(|d| d.choice),
        Some(Choice::Diagonal),
        "slope 1 always steps diagonally"
    );
}

#[test]
fn the_naive_rule_is_not_reversible_on_slope_one_half() {
    let (a, b) = (IVec2::new(0, 0), IVec2::new(10, 5));
    let forward: Vec<IVec2> = LineTrace::new(a, b, TieRule::Diagonal)
        .steps()
        .map(|s| s.pixel)
        .collect();
    let backward: Vec<IVec2> = LineTrace::new(b, a, TieRule::Diagonal)
        .steps()
        .map(|s| s.pixel)
        .collect();
    assert_ne!(sorted(forward), sorted(backward));
}

/// A line along the top edge of the 32-bit grid: its diagonal candidate lies one past the grid,
/// and stepping and explaining every decision must still work (the monkey test found an
/// overflow there).
#[test]
fn a_line_along_the_grid_edge_explains_every_step() {
    use rasterlab::lessons::explain::line::line_step;
    for (from, to) in [
        (
            IVec2::new(i32::MAX - 5, i32::MAX),
            IVec2::new(i32::MAX, i32::MAX),
        ),
        (
            IVec2::new(i32::MIN, i32::MIN),
            IVec2::new(i32::MIN + 5, i32::MIN),
        ),
        (
            IVec2::new(i32::MAX, i32::MAX - 5),
            IVec2::new(i32::MAX, i32::MAX),
        ),
    ] {
        for tie in TieRule::ALL {
            let trace = LineTrace::new(from, to, tie);
            for step in trace.steps() {
                let explanation = line_step(&trace, &step);
                assert!(!explanation.lines.is_empty());
            }
        }
    }
}
