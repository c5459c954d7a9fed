//! The `rasterlab transform` command, run as a user would.

use serde_json::{Value, json};

use crate::run::{assert_refused, json as json_of, rasterlab};

#[test]
fn json_has_the_documented_shape() {
    let v = json_of(&[
        "transform",
        "T(1,2,3) * Rz(90) * S(2,2,2)",
        "--point",
        "1,0,0",
        "--vector",
        "1,0,0",
        "--format",
        "json",
    ]);
    assert_eq!(
        v["matrix"],
        json!([
            [0.0, -2.0, 0.0, 1.0],
            [2.0, 0.0, 0.0, 2.0],
            [0.0, 0.0, 2.0, 3.0],
            [0.0, 0.0, 0.0, 1.0]
        ])
    );
    assert_eq!(v["point"], json!([1.0, 4.0, 3.0, 1.0]));
    assert_eq!(v["vector"], json!([0.0, 2.0, 0.0, 0.0]));
    assert_eq!(
        v["inverse"],
        json!([
            [0.0, 0.5, 0.0, -1.0],
            [-0.5, 0.0, 0.0, 0.5],
            [0.0, 0.0, 0.5, -1.5],
            [0.0, 0.0, 0.0, 1.0]
        ])
    );
    assert!(v.get("homogenized").is_none());
}

#[test]
fn translation_moves_the_point_not_the_vector() {
    let v = json_of(&[
        "transform",
        "T(2,1,0)",
        "--point=-1,1,0",
        "--vector=-1,1,0",
        "--format",
        "json",
    ]);
    assert_eq!(v["point"], json!([1.0, 2.0, 0.0, 1.0]));
    assert_eq!(v["vector"], json!([-1.0, 1.0, 0.0, 0.0]));
}

#[test]
fn perspective_points_are_homogenized() {
    let v = json_of(&["transform", "P(4)", "--point", "2,1,4", "--format", "json"]);
    assert_eq!(v["point"], json!([2.0, 1.0, 4.0, 2.0]));
    assert_eq!(v["homogenized"], json!([1.0, 0.5, 2.0]));
    assert_eq!(v["vector"], Value::Null);
}

#[test]
fn singular_products_have_a_null_inverse() {
    let v = json_of(&["transform", "Rz(30) S(0,1,1)", "--format", "json"]);
    assert_eq!(v["inverse"], Value::Null);
    let table = rasterlab(&["transform", "S(0,1,1)"]);
    let text = String::from_utf8(table.stdout).expect("utf-8");
    assert!(text.contains("M⁻¹: none"), "{text}");
}

#[test]
fn the_table_names_the_product() {
    let out = rasterlab(&[
        "transform",
        "M(1,0,0,5, 0,1,0,6, 0,0,1,7, 0,0,0,1)·Ry(90)",
        "--point",
        "0,0,1",
    ]);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).expect("utf-8");
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines[0], "M = M(…)·Ry(90)");
    assert_eq!(
        lines[1].split_whitespace().collect::<Vec<_>>(),
        ["0", "0", "1", "5"]
    );
    assert!(text.contains("M·p = (6, 6, 7, 1)"), "{text}");
}

#[test]
fn bad_input_exits_2_with_one_line() {
    for (args, needle) in [
        (&["transform", "T(1,2,3) * Q(1)"][..], "column 12"),
        (&["transform", "T(1,2)"][..], "column 2"),
        (&["transform", "Rz(NaN)"][..], "column 4"),
        (&["transform", "P(0)"][..], "column 3"),
        (&["transform", ""][..], "column 1"),
        (&["transform", "T(1,0,0)", "--point", "1,2"][..], "X,Y,Z"),
        (
            &["transform", "T(1,0,0)", "--vector", "1,inf,2"][..],
            "X,Y,Z",
        ),
        (&["transform", "T(1,0,0)", "--format", "csv"][..], "csv"),
        (&["transform", "S(1e300) S(1e300)"][..], "overflows"),
        (&["transform"][..], "EXPR"),
    ] {
        assert_refused(args, needle);
    }
}

#[test]
fn a_point_that_cannot_be_homogenized_still_gets_its_report() {
    for (point, needle) in [("0,0,-4", "w = 0"), ("0,0,-9", "behind the eye")] {
        for format in ["json", "table"] {
            let out = rasterlab(&["transform", "P(4)", "--point", point, "--format", format]);
            assert_eq!(out.status.code(), Some(2), "{point} {format}");
            let err = String::from_utf8(out.stderr).expect("utf-8");
            assert_eq!(err.lines().count(), 1, "{err}");
            assert!(err.contains(needle), "{err}");
            let text = String::from_utf8(out.stdout).expect("utf-8");
            if format == "json" {
                let v: Value = serde_json::from_str(&text).expect("valid JSON");
                assert_eq!(v["homogenized"], Value::Null);
                assert!(v["error"].as_str().unwrap_or("").contains(needle), "{v}");
                assert_eq!(v["matrix"].as_array().map(Vec::len), Some(4));
                assert!(v["point"].is_array());
            } else {
                assert!(text.starts_with("M = P(4)"), "{text}");
                assert!(text.contains("homogenized (÷w): none") && text.contains(needle));
            }
        }
    }
}

#[test]
fn tiny_and_huge_entries_stay_apart_and_visible() {
    let out = rasterlab(&["transform", "S(1e-9, 1, 1) T(1e9, 123456789, 0.5)"]);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).expect("utf-8");
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines[0], "M = S(1e-9, 1, 1)·T(1000000000, 123456789, 0.5)");
    assert_eq!(
        lines[1].split_whitespace().collect::<Vec<_>>(),
        ["1e-9", "0", "0", "1"]
    );
    assert_eq!(
        lines[2].split_whitespace().collect::<Vec<_>>(),
        ["0", "1", "0", "123456789"]
    );
}

#[test]
fn csv_is_not_offered_where_the_output_is_not_records() {
    for args in [
        &["transform", "T(1,2,3)", "--format", "csv"][..],
        &["plan", "assets/scenes/phong_sphere.ron", "--format", "csv"][..],
        &["color", "--sodium", "--format", "csv"][..],
    ] {
        assert_refused(args, "[possible values: table, json]");
    }
}
