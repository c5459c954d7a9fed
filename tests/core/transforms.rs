//! The Transforms lesson: the notes' TR vs RT example, reordering, the two readings, points
//! versus vectors, the inverse law and the singular case.

use glam::{DMat4, DVec4};
use rasterlab::lessons::transforms::{
    ERRATA, Object, Reading, Step, StepKind, TR_D, TR_THETA_DEG, TransformLesson, presets,
    templates,
};
use rasterlab::space::transform::{rows, try_inverse};

fn preset(name: &str) -> TransformLesson {
    presets()
        .into_iter()
        .find(|p| p.name == name)
        .unwrap_or_else(|| panic!("no preset {name}"))
        .case
}

fn near(a: DVec4, b: DVec4) -> bool {
    (a - b).abs().max_element() < 1e-12
}

#[test]
fn tr_and_rt_give_the_notes_formulas() {
    let lesson = preset("TR vs RT");
    assert!(lesson.compare_reversed);
    assert_eq!(lesson.product_label(), "T·Rz");
    let (d, theta) = (TR_D, TR_THETA_DEG.to_radians());
    let [x, y, z] = lesson.point;
    let (s, c) = theta.sin_cos();
    let tr_p = lesson.product() * DVec4::new(x, y, z, 1.0);
    assert!(near(
        tr_p,
        DVec4::new(x * c - y * s + d, x * s + y * c, z, 1.0)
    ));
    let rt = TransformLesson {
        steps: lesson.reversed(),
        ..lesson.clone()
    };
    assert_eq!(rt.product_label(), "Rz·T");
    let rt_p = rt.product() * DVec4::new(x, y, z, 1.0);
    assert!(near(
        rt_p,
        DVec4::new(x * c - y * s + d * c, x * s + y * c + d * s, z, 1.0)
    ));
    // The notes' matrices: TR has d in the corner, RT has (d cos θ, d sin θ).
    let tr = rows(&lesson.product());
    let rt_rows = rows(&rt.product());
    assert_eq!(tr[0][3], d);
    assert!((rt_rows[0][3] - d * c).abs() < 1e-12 && (rt_rows[1][3] - d * s).abs() < 1e-12);
    // The trace ends at TR·p, passing through Rz·p.
    let trace = lesson.point_trace();
    let labels: Vec<&str> = trace.iter().map(|(l, _)| l.as_str()).collect();
    assert_eq!(labels, ["p", "Rz·p", "T·Rz·p"]);
    assert!(near(trace[2].1, tr_p));
    assert!(near(
        trace[1].1,
        DVec4::new(x * c - y * s, x * s + y * c, z, 1.0)
    ));
}

#[test]
fn swapping_two_steps_swaps_the_product() {
    let mut lesson = TransformLesson::default();
    let before = lesson.product();
    let (a, b) = (lesson.steps[0].kind.matrix(), lesson.steps[1].kind.matrix());
    assert_eq!(before, a * b);
    lesson.steps.swap(0, 1);
    assert_eq!(lesson.product(), b * a);
    assert_ne!(lesson.product(), before);
    assert_eq!(lesson.product_label(), "Rz·T");
}

#[test]
fn the_two_readings_animate_from_opposite_ends() {
    let lesson = TransformLesson {
        steps: vec![
            Step::new(StepKind::Translate { t: [1.0, 0.0, 0.0] }),
            Step::new(StepKind::RotateZ { angle_deg: 90.0 }),
            Step::new(StepKind::Scale { s: [2.0, 1.0, 1.0] }),
        ],
        ..TransformLesson::default()
    };
    let m: Vec<DMat4> = lesson.steps.iter().map(|s| s.kind.matrix()).collect();
    assert_eq!(
        lesson.animation(Reading::Points, 0),
        (DMat4::IDENTITY, "I".to_owned())
    );
    assert_eq!(lesson.animation(Reading::Points, 1), (m[2], "S".to_owned()));
    assert_eq!(
        lesson.animation(Reading::Points, 2),
        (m[1] * m[2], "Rz·S".to_owned())
    );
    assert_eq!(lesson.animation(Reading::Frames, 1), (m[0], "T".to_owned()));
    assert_eq!(
        lesson.animation(Reading::Frames, 2),
        (m[0] * m[1], "T·Rz".to_owned())
    );
    for reading in [Reading::Points, Reading::Frames] {
        assert_eq!(lesson.animation(reading, 3).0, lesson.product());
        assert_eq!(lesson.animation(reading, 99), lesson.animation(reading, 3));
    }
}

#[test]
fn translation_moves_the_point_not_the_vector() {
    let lesson = preset("Points vs vectors");
    let (p, v) = lesson.apply_to_point_and_vector();
    assert_eq!(p, DVec4::new(3.0, 2.0, 0.0, 1.0));
    assert_eq!(v, DVec4::new(1.0, 1.0, 0.0, 0.0));
}

#[test]
fn the_inverse_law_holds_and_is_written_out() {
    let lesson = TransformLesson::default();
    let report = lesson.inverse_report();
    assert_eq!(report.label, "(T·Rz)⁻¹ = Rz⁻¹·T⁻¹");
    assert!(report.singular.is_none());
    assert!(report.max_difference.expect("both exist") < 1e-12);
    let inverse = report.product_inverse.expect("invertible");
    assert!((inverse * lesson.product()).abs_diff_eq(DMat4::IDENTITY, 1e-12));
}

#[test]
fn scale_by_zero_is_reported_not_inverted() {
    let lesson = preset("Scale by 0");
    let report = lesson.inverse_report();
    assert_eq!(report.product_inverse, None);
    assert_eq!(report.factor_inverses, None);
    assert_eq!(report.max_difference, None);
    assert_eq!(
        report.singular.as_deref(),
        Some("S(0, 1, 1) scales x by 0: the product is not invertible")
    );
    let mut lesson = lesson;
    lesson.steps = vec![Step::new(StepKind::Matrix {
        rows: [[1.0; 4]; 4],
    })];
    let singular = lesson.inverse_report().singular.expect("singular");
    assert!(singular.starts_with("M(…) is singular"), "{singular}");
}

#[test]
fn presets_are_meaningful() {
    let all = presets();
    assert!(all.len() >= 8);
    for p in &all {
        assert!(!p.description.is_empty());
        let m = p.case.product();
        assert!(m.is_finite(), "{}", p.name);
        let singular = p.case.inverse_report().singular.is_some();
        assert_eq!(singular, p.name == "Scale by 0", "{}", p.name);
    }
    let mirror = preset("Mirror").product();
    assert_eq!(mirror.determinant(), -1.0);
    let about = preset("Rotate about a point");
    let (p, _) = about.apply_to_point_and_vector();
    assert!(
        near(p, DVec4::new(2.0, 1.0, 0.0, 1.0)),
        "the centre stays: {p}"
    );
    assert_eq!(preset("Cube: Rx·Ry").object, Object::Cube);
    assert_eq!(preset("Cube: Rx·Ry").product_label(), "Rx·Ry");
    // The notes' Y rotation sends z to −x where the counterclockwise one sends it to +x.
    let y = &preset("The notes' Y rotation").steps[0].kind;
    let z = DVec4::new(0.0, 0.0, 1.0, 0.0);
    assert!(near(y.matrix() * z, DVec4::new(1.0, 0.0, 0.0, 0.0)));
    assert!(near(
        y.notes_matrix().expect("differs") * z,
        DVec4::new(-1.0, 0.0, 0.0, 0.0)
    ));
}

#[test]
fn the_notes_variants_exist_only_where_they_differ() {
    for kind in templates() {
        match kind.notes_matrix() {
            Some(notes) => {
                assert!(matches!(
                    kind,
                    StepKind::Scale { .. } | StepKind::RotateY { .. }
                ));
                assert_ne!(notes, kind.matrix());
            }
            None => assert!(!matches!(
                kind,
                StepKind::Scale { .. } | StepKind::RotateY { .. }
            )),
        }
    }
    let notes_scale = StepKind::Scale { s: [2.0, 2.0, 2.0] }
        .notes_matrix()
        .expect("differs");
    assert_eq!(rows(&notes_scale)[3][3], 0.0);
    assert_eq!(try_inverse(&notes_scale), None);
    assert_eq!(ERRATA.len(), 8);
}

#[test]
fn the_inner_product_demo_handles_zero_and_right_angles() {
    let mut lesson = TransformLesson {
        u: [2.0, 0.5],
        v: [-0.5, 2.0],
        ..TransformLesson::default()
    };
    let ip = lesson.inner_product();
    assert_eq!(ip.dot, 0.0);
    assert!(ip.orthogonal);
    assert!((ip.angle_deg.expect("non-zero") - 90.0).abs() < 1e-12);
    lesson.u = [0.0, 0.0];
    let ip = lesson.inner_product();
    assert_eq!(
        (ip.angle_deg, ip.orthogonal, ip.length_u),
        (None, false, 0.0)
    );
    lesson.alpha = 0.5;
    lesson.p = [0.0, 0.0];
    lesson.q = [2.0, 4.0];
    assert_eq!(lesson.affine_point().0.truncate().to_array(), [1.0, 2.0]);
}

#[test]
fn the_lesson_round_trips_through_serde() {
    let lesson = preset("Shear");
    let text = serde_json::to_string(&lesson).expect("serializes");
    let back: TransformLesson = serde_json::from_str(&text).expect("deserializes");
    assert_eq!(back, lesson);
    let partial: TransformLesson = serde_json::from_str("{\"alpha\": 0.75}").expect("defaults");
    assert_eq!(partial.steps, TransformLesson::default().steps);
}

#[test]
fn applying_a_preset_loads_its_whole_state() {
    let mut lesson = TransformLesson::default();
    let mirror = presets()
        .into_iter()
        .find(|p| p.name == "Mirror")
        .expect("preset");
    lesson.apply(&mirror);
    assert_eq!(lesson, mirror.case);
    assert_eq!(lesson.product_label(), "S");
}
