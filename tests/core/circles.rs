//! Properties of the midpoint circle, checked in exact integer arithmetic: the column criterion,
//! agreement of the variants and of the stepped, closed-form and fast paths, and the shape of the
//! whole circle (no repeats, 8-connected, closed, 8-way symmetric). Also where `f32` first fails.

use std::collections::HashSet;

use glam::IVec2;
use proptest::prelude::*;
use rasterlab::raster::circle::{
    CircleChoice, CircleTrace, CircleVariant, DecisionValue, F32_FIRST_DIVERGENT_RADIUS,
    F32_MAX_RADIUS, MAX_RADIUS, Octant, draw_circle,
};

const EXACT: [CircleVariant; 3] = [
    CircleVariant::Integer,
    CircleVariant::Float,
    CircleVariant::SecondOrder,
];

fn trace(center: IVec2, r: i64, variant: CircleVariant) -> CircleTrace {
    CircleTrace::new(center, r, variant).expect("valid circle")
}

/// The midpoint criterion for the pixel `(x, y)` with `x ≤ y`, times 4 in `i128`.
///
/// The code keeps `y` (E) when `d < 0`, i.e. `(y − ½)² < R² − x²`, and steps down (SE) when
/// `d ≥ 0`, i.e. `R² − x² ≤ (y + ½)²` for the new `y`: so `(y − ½)² < R² − x² ≤ (y + ½)²`. Both
/// sides are odd squares over 4 and `R² − x²` is an integer, so neither equality can hold; the
/// check is strict on both sides, which is stronger. For `y = 0` the left side says `y − ½ < 0`,
/// which always holds.
fn satisfies_criterion(r: i64, x: i64, y: i64) -> bool {
    let (r, x, y) = (i128::from(r), i128::from(x), i128::from(y));
    let n = 4 * (r * r - x * x);
    let below = y == 0 || (2 * y - 1) * (2 * y - 1) < n;
    let above = n < (2 * y + 1) * (2 * y + 1);
    below && above
}

/// Checks one decision against the next step: the move, and `d` carried over.
fn check_successor(
    step_d: Option<(IVec2, rasterlab::raster::circle::CircleDecision)>,
    next: IVec2,
    next_d: Option<DecisionValue>,
) -> Result<(), TestCaseError> {
    if let Some((offset, decision)) = step_d {
        prop_assert_eq!(next, offset + decision.choice.step());
        prop_assert_eq!(decision.choice == CircleChoice::E, decision.d.is_negative());
        if let Some(d) = next_d {
            prop_assert_eq!(d, decision.d_next);
        }
    }
    Ok(())
}

/// Every property of one circle, enumerated in full.
fn check_circle(center: IVec2, r: i64) -> Result<(), TestCaseError> {
    let integer = trace(center, r, CircleVariant::Integer);
    let octant: Vec<IVec2> = integer.octant().collect();
    prop_assert_eq!(octant[0], IVec2::new(0, r as i32));
    prop_assert_eq!(octant.len() as u64, integer.decision_count() + 1);
    for (k, p) in octant.iter().enumerate() {
        prop_assert_eq!(p.x as usize, k, "one pixel per column");
        let (x, y) = (i64::from(p.x), i64::from(p.y));
        if x <= y {
            prop_assert!(satisfies_criterion(r, x, y), "R = {}: ({}, {})", r, x, y);
        } else {
            // Only the last step may cross the diagonal, onto the mirror of the pixel before it.
            prop_assert_eq!(k, octant.len() - 1);
            prop_assert_eq!(octant[k - 1], IVec2::new(p.y, p.x));
        }
    }

    // The three exact variants agree, step by step; float d is the integer d plus ¼.
    for variant in EXACT {
        let other = trace(center, r, variant);
        let steps: Vec<_> = other.steps().collect();
        prop_assert_eq!(
            steps.iter().map(|s| s.offset).collect::<Vec<_>>(),
            octant.clone()
        );
        for (a, b) in integer.steps().zip(&steps) {
            let (Some(da), Some(db)) = (a.decision, b.decision) else {
                continue;
            };
            prop_assert_eq!(da.choice, db.choice);
            let (DecisionValue::Int(n), d) = (da.d, db.d) else {
                unreachable!()
            };
            prop_assert_eq!(
                d.as_f64(),
                n as f64
                    + if variant == CircleVariant::Float {
                        0.25
                    } else {
                        0.0
                    }
            );
        }
        // The closed form, the incremental iterator and a restart anywhere agree.
        for (k, step) in steps.iter().enumerate() {
            prop_assert_eq!(other.step(k as u64), Some(*step));
        }
        prop_assert_eq!(other.step(steps.len() as u64), None);
        for pair in steps.windows(2) {
            check_successor(
                pair[0].decision.map(|d| (pair[0].offset, d)),
                pair[1].offset,
                pair[1].decision.map(|d| d.d),
            )?;
        }
    }

    // The whole circle: distinct, closed 8-connected walk, 8-way symmetric, the notes' set.
    let pixels: Vec<IVec2> = integer.pixels().collect();
    prop_assert_eq!(pixels.len() as u64, integer.pixel_count());
    let set: HashSet<IVec2> = pixels.iter().copied().collect();
    prop_assert_eq!(set.len(), pixels.len(), "no pixel twice");
    if pixels.len() > 1 {
        for i in 0..pixels.len() {
            let step = pixels[(i + 1) % pixels.len()] - pixels[i];
            prop_assert!(
                step.abs().max_element() == 1,
                "R = {}: gap after {}",
                r,
                pixels[i]
            );
        }
    }
    let relative: HashSet<IVec2> = set.iter().map(|&p| p - center).collect();
    for o in Octant::ALL {
        let mirrored: HashSet<IVec2> = relative.iter().map(|&p| o.mirror(p)).collect();
        prop_assert_eq!(&mirrored, &relative, "symmetric under {}", o.formula());
    }
    let notes: HashSet<IVec2> = integer.notes_points().collect();
    prop_assert_eq!(&notes, &set);
    prop_assert_eq!(integer.notes_points().count(), 8 * octant.len());
    for p in &relative {
        prop_assert!(integer.radial_error(*p) < 0.5);
    }

    // The fast path plots the same pixels, each once.
    let mut drawn = Vec::new();
    draw_circle(&integer, &mut |p| drawn.push(p));
    prop_assert_eq!(drawn.len(), pixels.len());
    prop_assert_eq!(drawn.into_iter().collect::<HashSet<_>>(), set);
    Ok(())
}

fn any_center_for(r: i64) -> impl Strategy<Value = IVec2> {
    let r = r as i32;
    let coord = prop_oneof![
        -1000..=1000i32,
        (i32::MIN + r..=i32::MIN + r + 50),
        (i32::MAX - r - 50..=i32::MAX - r),
    ];
    (coord.clone(), coord).prop_map(|(x, y)| IVec2::new(x, y))
}

proptest! {
    #![proptest_config(crate::proptest_config_with_cases(300))]

    #[test]
    fn circles_up_to_radius_2000_satisfy_every_property((r, center) in (0..=2000i64).prop_flat_map(|r| (Just(r), any_center_for(r)))) {
        check_circle(center, r)?;
    }

    /// Radii up to 2³⁰, checked without enumerating them: sampled steps satisfy the criterion,
    /// lead to their successors, and restart the iterator identically.
    #[test]
    fn large_radii_satisfy_the_criterion_at_sampled_steps(r in prop_oneof![2001..=MAX_RADIUS, (MAX_RADIUS - 1000..=MAX_RADIUS)], samples in proptest::collection::vec(any::<u64>(), 12), variant in prop_oneof![Just(CircleVariant::Integer), Just(CircleVariant::Float), Just(CircleVariant::SecondOrder)]) {
        let t = trace(IVec2::ZERO, r, variant);
        let n = t.decision_count();
        let ks = samples.iter().map(|s| s % (n + 1)).chain([0, 1, n - 1, n]);
        for k in ks {
            let step = t.step(k).expect("in range");
            let (x, y) = (i64::from(step.offset.x), i64::from(step.offset.y));
            prop_assert_eq!(x as u64, k);
            if x <= y {
                prop_assert!(satisfies_criterion(r, x, y));
            } else {
                prop_assert_eq!(k, n);
            }
            prop_assert_eq!(step.decision.is_none(), k == n);
            let run: Vec<_> = t.steps_from(k).take(32).collect();
            for (i, s) in run.iter().enumerate() {
                prop_assert_eq!(t.step(k + i as u64), Some(*s));
            }
            for pair in run.windows(2) {
                check_successor(pair[0].decision.map(|d| (pair[0].offset, d)), pair[1].offset, pair[1].decision.map(|d| d.d))?;
            }
            if let Some(d) = step.decision {
                let d = d.d.as_f64();
                prop_assert!(d.abs() < 2.0 * r as f64 + 2.0, "|d| < 2R");
            }
        }
    }
}

#[test]
fn the_largest_circle_is_exact_at_both_ends() {
    let t = trace(IVec2::ZERO, MAX_RADIUS, CircleVariant::Integer);
    let first = t.step(0).expect("first").decision.expect("a decision");
    assert_eq!(first.d, DecisionValue::Int(1 - MAX_RADIUS));
    let n = t.decision_count();
    assert_eq!(n, 759_250_125, "about R/√2 decisions");
    let last = t.step(n).expect("last");
    assert!(last.offset.x >= last.offset.y);
    let pixel_count = t.pixel_count();
    assert!(pixel_count > 6_000_000_000);
}

#[test]
fn radius_0_and_1() {
    let zero = trace(IVec2::new(-7, 9), 0, CircleVariant::SecondOrder);
    assert_eq!(zero.pixels().collect::<Vec<_>>(), [IVec2::new(-7, 9)]);
    assert_eq!(zero.decision_count(), 0);
    let one = trace(IVec2::ZERO, 1, CircleVariant::Integer);
    assert_eq!(
        one.pixels().collect::<Vec<_>>(),
        [
            IVec2::new(0, 1),
            IVec2::new(1, 0),
            IVec2::new(0, -1),
            IVec2::new(-1, 0)
        ]
    );
}

#[test]
fn circles_touching_the_i32_edges() {
    for center in [
        IVec2::new(i32::MAX - 20, i32::MAX - 20),
        IVec2::new(i32::MIN + 20, i32::MIN + 20),
    ] {
        let t = trace(center, 20, CircleVariant::Integer);
        let xs: Vec<i32> = t.pixels().map(|p| p.x).collect();
        assert_eq!(xs.iter().min(), Some(&(center.x - 20)));
        assert_eq!(xs.iter().max(), Some(&(center.x + 20)));
        assert!(CircleTrace::new(center, 21, CircleVariant::Integer).is_err());
    }
}

/// Decisions of the `f32` form and of the integer form agree at every step of radius `r`.
fn f32_agrees(r: i64) -> bool {
    let exact = trace(IVec2::ZERO, r, CircleVariant::Integer);
    let single = trace(IVec2::ZERO, r, CircleVariant::F32);
    // Both lists hold one pixel per column; the pixel set is the union of the orbits of the
    // pixels with x ≤ y (the crossing pixel's orbit is its predecessor's), so equal lists mean
    // equal sets and a difference in a column means different sets.
    let own = |t: &CircleTrace| t.octant().filter(|p| p.x <= p.y).collect::<Vec<_>>();
    own(&exact) == own(&single)
}

#[test]
fn f32_agrees_on_small_radii() {
    for r in 0..=1500 {
        assert!(f32_agrees(r), "R = {r}");
    }
}

/// `F32_FIRST_DIVERGENT_RADIUS` is the first radius at which `f32` lights different pixels.
///
/// Below `bound`, the argument in the constant's docs applies: all decision values lie in
/// `[2x₀ − 2R + 5, 2K + 1)` (`x₀ = ⌊√(R − 1)⌋`, the column of the first SE), which this test
/// checks for every radius in closed form, together with the rounding of `1.25 − R`; from
/// `bound` on, every radius is run.
#[test]
fn f32_first_divergent_radius() {
    let within = |r: i64, limit: i64| {
        let x0 = if r == 0 {
            0
        } else {
            ((r - 1) as u64).isqrt() as i64
        };
        let k = trace(IVec2::ZERO, r, CircleVariant::Integer).decision_count() as i64;
        2 * r - 2 * x0 - 5 < limit && 2 * k + 1 < limit
    };
    let mut bound = 0;
    while bound < F32_MAX_RADIUS {
        let safe = if bound < (1 << 22) + 2 {
            within(bound, 1 << 23)
        } else {
            // 1.25 − R rounds to the integer 1 − R, after which integers below 2²⁴ are exact.
            1.25f32 - bound as f32 == (1 - bound) as f32 && within(bound, (1 << 24) + 1)
        };
        if !safe {
            break;
        }
        bound += 1;
    }
    assert!(
        bound > 8_000_000 && bound <= F32_FIRST_DIVERGENT_RADIUS,
        "bound {bound}"
    );
    for r in bound..F32_FIRST_DIVERGENT_RADIUS {
        assert!(f32_agrees(r), "R = {r} diverges before the constant");
    }
    assert!(!f32_agrees(F32_FIRST_DIVERGENT_RADIUS));
}

/// The value range the bound relies on: every `d` lies in `[2x₀ − 2R + 5, 2K + 1)`.
#[test]
fn decision_values_stay_in_the_range_the_f32_bound_uses() {
    for r in (1..=3000).chain([65_537, 1_000_003]) {
        let t = trace(IVec2::ZERO, r, CircleVariant::Integer);
        let x0 = ((r - 1) as u64).isqrt() as i64;
        let k = t.decision_count() as i64;
        let low = (2 * x0 - 2 * r + 5).min(1 - r);
        for step in t.steps() {
            if let Some(decision) = step.decision {
                let DecisionValue::Int(d) = decision.d else {
                    unreachable!()
                };
                assert!(d >= low && d < 2 * k + 1, "R = {r}: d = {d}");
            }
        }
    }
}

/// The notes' Figure 3, as printed (notes §2).
const NOTES_FIGURE_3: &str = "void circle (int radius) {
    int x = 0;
    int y = radius;
    double d = 1.25 - radius;
    circlepoints(x, y);
    while (y > x) {
        if (d < 0)
            d += 2.0 * x + 3.0;
        else {
            d += 2.0 * (x - y) + 5.0;
            y--;
        }
        x++;
        circlepoints(x, y);
    }
}";

#[test]
fn circles_follow_the_notes_figure_3_by_default() {
    use rasterlab::lessons::circles::{CircleLesson, figure_3, figures_3_4_title, table_csv};
    let lesson = CircleLesson::default();
    let trace = lesson.trace();
    assert_eq!(trace.variant, CircleVariant::Float);
    assert_eq!(CircleVariant::default(), CircleVariant::Float);
    // The listing titled "Figures 3 and 4" is the notes' code line for line.
    let step = trace.step(0).expect("R = 10 has steps");
    let listing: Vec<String> = figure_3(&trace, &step, true)
        .into_iter()
        .map(|l| l.code)
        .collect();
    assert_eq!(listing.join("\n"), NOTES_FIGURE_3);
    assert_eq!(figures_3_4_title(trace.variant), "Figures 3 and 4");
    // The table starts at the notes' F(M) = 5/4 − R = −8.75.
    let csv = table_csv(&trace, 1).expect("short");
    assert_eq!(csv, "k,x,y,d,choice\n0,0,10,-8.75,E\n");
    // Every other variant's listing is titled by what it is, not as the notes' figures.
    for variant in CircleVariant::ALL {
        let title = figures_3_4_title(variant);
        let t = trace_of(variant);
        let code: Vec<String> = figure_3(&t, &t.step(0).expect("steps"), true)
            .into_iter()
            .map(|l| l.code)
            .collect();
        assert_eq!(
            code.join("\n") == NOTES_FIGURE_3,
            title == "Figures 3 and 4",
            "{variant:?}: {title}"
        );
    }
}

fn trace_of(variant: CircleVariant) -> CircleTrace {
    trace(IVec2::ZERO, 10, variant)
}
