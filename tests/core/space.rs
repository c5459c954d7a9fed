//! Properties of the affine space, the Figure 5 matrices, projection and the product notation,
//! and robustness of the canvases that draw them.
//!
//! Tolerances: entries of products of at most three basic matrices with parameters up to 10
//! (angles any) are compared within `1e-12 · (1 + largest entry)`; inverses, which can amplify
//! by the condition number (scales down to 0.1 give at most 10³ here), within `1e-9 · (1 + …)`.

use glam::{DMat3, DMat4, DVec2, DVec3, DVec4};
use proptest::prelude::*;
use rasterlab::canvas::affine::{self, AffineCanvas};
use rasterlab::canvas::palette::CanvasStyle;
use rasterlab::canvas::transforms::{self, TransformCanvas};
use rasterlab::canvas::viewing::{Figure6Canvas, ViewCanvas, render_figure6, render_scene};
use rasterlab::lessons::transforms::Object;
use rasterlab::lessons::viewing::{Projection, ViewingLesson};
use rasterlab::space::affine::{Point, Vector};
use rasterlab::space::expr::{Factor, parse, product};
use rasterlab::space::projection::{W_MIN, clip_near, depth, depth_step, homogenize, perspective};
use rasterlab::space::transform::{
    orthonormality_error, rotation_drift, rotation_x_deg, rotation_y_deg, rotation_z_deg, scale,
    translation, try_inverse,
};

fn max_abs(m: DMat4) -> f64 {
    m.to_cols_array().iter().fold(0.0, |w, e| w.max(e.abs()))
}

fn close(a: DMat4, b: DMat4, tolerance: f64) -> bool {
    max_abs(a - b) <= tolerance * (1.0 + max_abs(a).max(max_abs(b)))
}

fn vec3(range: f64) -> impl Strategy<Value = DVec3> {
    (-range..range, -range..range, -range..range).prop_map(|(x, y, z)| DVec3::new(x, y, z))
}

/// A basic transformation with moderate parameters (scales 0.1 to 10 in magnitude).
fn basic() -> impl Strategy<Value = Factor> {
    let factor = prop_oneof![Just(1.0), Just(-1.0)];
    prop_oneof![
        vec3(10.0).prop_map(Factor::Translate),
        (-720.0..720.0f64).prop_map(Factor::RotateX),
        (-720.0..720.0f64).prop_map(Factor::RotateY),
        (-720.0..720.0f64).prop_map(Factor::RotateZ),
        (
            (0.1..10.0f64, factor.clone()),
            (0.1..10.0f64, factor.clone()),
            (0.1..10.0f64, factor)
        )
            .prop_map(|((x, a), (y, b), (z, c))| Factor::Scale(DVec3::new(
                x * a,
                y * b,
                z * c
            ))),
    ]
}

proptest! {
    #![proptest_config(crate::proptest_config())]
    #[test]
    fn rotations_are_orthonormal_with_determinant_1(a in -1e4..1e4f64, b in -1e4..1e4f64, c in -1e4..1e4f64) {
        for r in [rotation_x_deg(a), rotation_y_deg(b), rotation_z_deg(c),
                  rotation_x_deg(a) * rotation_y_deg(b) * rotation_z_deg(c)] {
            let linear = DMat3::from_mat4(r);
            prop_assert!(orthonormality_error(&linear) < 1e-15);
            prop_assert!((r.determinant() - 1.0).abs() < 1e-15);
            prop_assert_eq!(r.row(3), DVec4::W);
            prop_assert_eq!(r.col(3), DVec4::W);
        }
    }

    #[test]
    fn the_inverse_of_a_product_is_the_reversed_product_of_inverses(f1 in basic(), f2 in basic(), f3 in basic()) {
        let (t1, t2, t3) = (f1.matrix(), f2.matrix(), f3.matrix());
        let whole = try_inverse(&(t1 * t2 * t3)).expect("invertible");
        let parts = try_inverse(&t3).expect("invertible")
            * try_inverse(&t2).expect("invertible")
            * try_inverse(&t1).expect("invertible");
        prop_assert!(close(whole, parts, 1e-9), "{whole:?} vs {parts:?}");
        prop_assert!(close(whole * t1 * t2 * t3, DMat4::IDENTITY, 1e-9));
    }

    #[test]
    fn a_product_acts_right_to_left(f1 in basic(), f2 in basic(), p in vec3(10.0)) {
        let (t, r) = (f1.matrix(), f2.matrix());
        let h = Point(p).homogeneous();
        let together = (t * r) * h;
        let one_by_one = t * (r * h);
        let tolerance = 1e-12 * (1.0 + together.abs().max_element());
        prop_assert!((together - one_by_one).abs().max_element() <= tolerance);
        prop_assert_eq!(product(&[f1, f2]), t * r);
    }

    #[test]
    fn translations_move_points_and_not_vectors(t in vec3(1e6), p in vec3(1e6), f in basic()) {
        let m = translation(t);
        prop_assert_eq!(m * Point(p).homogeneous(), (Point(p) + Vector(t)).homogeneous());
        prop_assert_eq!(m * Vector(p).homogeneous(), Vector(p).homogeneous());
        // Any affine map sends the difference of two points to the difference of their images,
        // with w = 0.
        let a = f.matrix();
        let q = Point(p * 0.5 + DVec3::ONE);
        let image = a * (Point(p) - q).homogeneous();
        let difference = a * Point(p).homogeneous() - a * q.homogeneous();
        prop_assert_eq!(image.w, 0.0);
        prop_assert!((image - difference).abs().max_element() <= 1e-9 * (1.0 + image.abs().max_element()));
    }

    #[test]
    fn perspective_matches_the_similar_triangles(d in 0.01..100.0f64, x in -100.0..100.0f64, y in -100.0..100.0f64, t in 0.01..100.0f64) {
        let z = -d + t * d; // (z + d)/d = t ≥ 0.01 > W_MIN
        let h = perspective(d) * DVec4::new(x, y, z, 1.0);
        prop_assert!((h.w - (z / d + 1.0)).abs() <= 1e-12 * (1.0 + h.w.abs()));
        let p = homogenize(h).expect("in front of the eye");
        let rel = |a: f64, b: f64| (a - b).abs() <= 1e-9 * (1.0 + b.abs());
        prop_assert!(rel(p.x, x * d / (z + d)), "{} {}", p.x, x * d / (z + d));
        prop_assert!(rel(p.y, y * d / (z + d)));
        prop_assert!(rel(p.z, depth(z, d).expect("in front")));
    }

    #[test]
    fn depth_increases_strictly_in_front_of_the_eye(d in 0.01..100.0f64, t in 1e-6..1e3f64, gap in 1e-6..1e3f64) {
        let z1 = -d + t * d;
        let z2 = z1 + gap * d;
        let (a, b) = (depth(z1, d).expect("in front"), depth(z2, d).expect("in front"));
        prop_assert!(a < b, "z′({z1}) = {a} ≥ z′({z2}) = {b}");
        prop_assert!(b < d);
        let (s1, s2) = (depth_step(z1, d, 24), depth_step(z2, d, 24));
        if let (Some(s1), Some(s2)) = (s1, s2) {
            prop_assert!(0.0 < s1 && s1 < s2);
        }
    }

    #[test]
    fn near_clipping_never_leaves_w_below_w_min(a in prop::array::uniform4(-10.0..10.0f64), b in prop::array::uniform4(-10.0..10.0f64)) {
        let (a, b) = (DVec4::from_array(a), DVec4::from_array(b));
        match clip_near(a, b) {
            Some((p, q)) => {
                prop_assert!(p.w >= W_MIN && q.w >= W_MIN);
                prop_assert!(homogenize(p).is_ok() && homogenize(q).is_ok());
                // Both ends lie on the original segment.
                for c in [p, q] {
                    let t = if (b.w - a.w).abs() > 1e-12 { (c.w - a.w) / (b.w - a.w) } else { 0.0 };
                    let on = a + (b - a) * t;
                    prop_assert!((-1e-9..=1.0 + 1e-9).contains(&t));
                    prop_assert!((on - c).abs().max_element() < 1e-9);
                }
            }
            None => prop_assert!(a.w < W_MIN && b.w < W_MIN),
        }
    }

    #[test]
    fn written_products_parse_back(factors in prop::collection::vec(basic(), 1..5), spaces in 0..3usize) {
        let pad = " ".repeat(spaces);
        let text: Vec<String> = factors.iter().map(|f| match f {
            Factor::Translate(t) => format!("T({:?},{pad}{:?},{:?})", t.x, t.y, t.z),
            Factor::Scale(s) => format!("S({:?},{:?},{pad}{:?})", s.x, s.y, s.z),
            Factor::RotateX(a) => format!("Rx({a:?})"),
            Factor::RotateY(a) => format!("ry({pad}{a:?})"),
            Factor::RotateZ(a) => format!("RZ({a:?}{pad})"),
            _ => unreachable!("basic() makes none"),
        }).collect();
        let joined = text.join(&format!("{pad}*{pad}"));
        prop_assert_eq!(parse(&joined), Ok(factors.clone()));
        prop_assert_eq!(parse(&text.join("·")), Ok(factors.clone()));
        prop_assert_eq!(parse(&text.concat()), Ok(factors));
    }

    #[test]
    fn syntax_errors_point_at_the_bad_character(prefix in 0..20usize, bad in "[#$%&?!]") {
        let good = "T(1,2,3) * ".repeat(prefix / 11 + 1);
        let expr = format!("{good}{bad}(1)");
        let error = parse(&expr).expect_err("invalid");
        prop_assert_eq!(error.column, good.chars().count() + 1);
        let expected = format!("column {}: ", error.column);
        prop_assert!(error.to_string().starts_with(&expected));
    }

    #[test]
    fn canvases_render_any_numbers(m in prop::array::uniform16(prop::num::f64::ANY), angle in prop::num::f64::ANY, shift in prop::num::f64::ANY, d in prop::num::f64::ANY, cube in any::<bool>()) {
        let style = CanvasStyle::default();
        let t = TransformCanvas {
            width: 64, height: 48, style,
            object: if cube { Object::Cube } else { Object::LetterF },
            matrix: DMat4::from_cols_array(&m),
            yaw_deg: angle, pitch_deg: shift, zoom: d,
        };
        prop_assert!(transforms::render(&t).is_some());
        let _ = transforms::canvas_from_world(&t, DVec3::new(angle, shift, d));
        let lesson = ViewingLesson { d, picked: 7, figure_point: [angle, shift], yaw_deg: angle, pitch_deg: m[0], scene_z: shift };
        for projection in [Projection::Orthographic, Projection::Perspective] {
            let (pixmap, stats) = render_scene(&ViewCanvas { width: 64, height: 48, style, lesson: lesson.clone(), projection });
            prop_assert!(pixmap.is_some());
            prop_assert_eq!(stats.whole + stats.clipped + stats.dropped, stats.edges);
        }
        let figure = Figure6Canvas { width: 64, height: 48, style, lesson };
        prop_assert!(render_figure6(&figure).is_some());
        let a = AffineCanvas { width: 64, height: 48, style, p: [m[1], m[2]], q: [m[3], m[4]], alpha: angle, u: [m[5], m[6]], v: [m[7], d] };
        prop_assert!(affine::render(&a).is_some());
        let _ = a.view().world_from_canvas(DVec2::new(shift, d));
    }
}

#[test]
fn scale_by_zero_has_no_inverse() {
    for s in [
        DVec3::new(0.0, 1.0, 1.0),
        DVec3::new(2.0, 0.0, 1.0),
        DVec3::new(2.0, 3.0, 0.0),
        DVec3::new(-0.0, 0.0, 0.0),
    ] {
        assert_eq!(try_inverse(&scale(s)), None, "{s}");
    }
    assert_eq!(
        try_inverse(&(rotation_z_deg(30.0) * scale(DVec3::new(0.0, 1.0, 1.0)))),
        None
    );
}

/// 10⁶ rotations by 1° about a skew axis: measured f32 error 2.3·10⁻², f64 4.3·10⁻¹¹ (a factor
/// of 5·10⁸ apart, about the ratio of the two epsilons). Re-orthonormalizing every 100 steps keeps
/// the largest error seen below 6.1·10⁻⁶ in f32 and 1.1·10⁻¹⁴ in f64.
#[test]
fn composed_rotations_drift_and_reorthonormalization_bounds_them() {
    let free = rotation_drift(1_000_000, 1.0, None);
    assert!(free.f32_error > 1e-3, "{free:?}");
    assert!(free.f64_error < 1e-9, "{free:?}");
    assert!(free.f64_error < free.f32_error * 1e-6, "{free:?}");
    let bounded = rotation_drift(1_000_000, 1.0, Some(100));
    assert!(bounded.f32_max_error < 2e-5, "{bounded:?}");
    assert!(bounded.f64_max_error < 1e-13, "{bounded:?}");
    assert!(
        bounded.f32_error < 1e-6 && bounded.f64_error < 1e-15,
        "{bounded:?}"
    );
    assert_eq!(
        rotation_drift(1000, 1.0, Some(0)),
        rotation_drift(1000, 1.0, None)
    );
}
