//! The `rasterlab trace line` and `trace circle` commands, run as a user would.

use glam::IVec2;
use rasterlab::raster::circle::{CircleTrace, CircleVariant};
use rasterlab::raster::line::{LineTrace, TieRule};

use crate::run::{rasterlab, refusal};

#[test]
fn json_trace_has_the_documented_shape() {
    let out = rasterlab(&["trace", "line", "0", "0", "8", "3", "--format", "json"]);
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("valid JSON");
    assert_eq!(v["algorithm"], "midpoint-line");
    assert_eq!(v["from"], serde_json::json!([0, 0]));
    assert_eq!(v["to"], serde_json::json!([8, 3]));
    let pixels = v["pixels"].as_array().expect("pixels");
    assert_eq!(pixels.len(), 9);
    assert_eq!(pixels[0], serde_json::json!([0, 0]));
    assert_eq!(pixels[8], serde_json::json!([8, 3]));
    let steps = v["steps"].as_array().expect("steps");
    assert_eq!(steps.len(), 8);
    assert_eq!(
        steps[1],
        serde_json::json!({"k": 1, "x": 1, "y": 0, "d": 4, "choice": "NE"})
    );
}

#[test]
fn trace_line_defaults_to_the_notes_tie_rule() {
    // The notes' Figure 1 takes the tie at k = 3 (d = 0) diagonally, to (4, 2).
    let out = rasterlab(&["trace", "line", "0", "0", "8", "3", "--format", "json"]);
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("valid JSON");
    assert_eq!(v["pixels"][4], serde_json::json!([4, 2]));
    let symmetric = ["trace", "line", "0", "0", "8", "3", "--tie", "symmetric"];
    let out = rasterlab(&[&symmetric[..], &["--format", "json"]].concat());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("valid JSON");
    assert_eq!(v["pixels"][4], serde_json::json!([4, 1]));
}

#[test]
fn json_agrees_with_the_library_near_the_i32_limits() {
    let (x0, y0, x1, y1) = (i32::MAX - 40, i32::MIN, i32::MAX, i32::MIN + 17);
    let args = [x0, y0, x1, y1].map(|v| v.to_string());
    let mut argv = vec!["trace", "line"];
    argv.extend(args.iter().map(String::as_str));
    argv.extend(["--tie", "diagonal", "--format", "json"]);
    let out = rasterlab(&argv);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("valid JSON");
    let trace = LineTrace::new(IVec2::new(x0, y0), IVec2::new(x1, y1), TieRule::Diagonal);
    let expected: Vec<serde_json::Value> = trace
        .steps()
        .map(|s| serde_json::json!([s.pixel.x, s.pixel.y]))
        .collect();
    assert_eq!(v["pixels"].as_array().expect("pixels"), &expected);
}

#[test]
fn csv_and_table_list_every_step() {
    let csv = rasterlab(&["trace", "line", "3", "3", "-2", "-1", "--format", "csv"]);
    let text = String::from_utf8(csv.stdout).expect("utf-8");
    assert_eq!(text.lines().next(), Some("k,x,y,d,choice"));
    assert_eq!(text.lines().count(), 1 + 5);
    let table = rasterlab(&["trace", "line", "0", "0", "0", "0"]);
    let text = String::from_utf8(table.stdout).expect("utf-8");
    assert_eq!(text.lines().count(), 2, "header and the single pixel");
}

#[test]
fn bad_input_exits_2_with_one_line() {
    for args in [
        &["trace", "line", "0", "zero", "1", "1"][..],
        &["trace", "line", "0", "0", "1"][..],
        &["trace", "line", "0", "0", "1", "1", "--tie", "sideways"][..],
        &["trace", "line", "0", "0", "4294967296", "1"][..],
        &[
            "trace",
            "line",
            "-2147483648",
            "0",
            "2147483647",
            "0",
            "--limit",
            "1000",
        ][..],
    ] {
        refusal(args);
    }
}

#[test]
fn circle_json_has_the_documented_shape() {
    let out = rasterlab(&["trace", "circle", "10", "--center=-5,3", "--format", "json"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("valid JSON");
    let keys: Vec<&str> = v
        .as_object()
        .expect("an object")
        .keys()
        .map(String::as_str)
        .collect();
    let mut expected = [
        "algorithm",
        "variant",
        "center",
        "radius",
        "steps",
        "octant",
        "pixels",
    ];
    expected.sort_unstable();
    let mut keys = keys;
    keys.sort_unstable();
    assert_eq!(keys, expected);
    assert_eq!(v["algorithm"], "midpoint-circle");
    // The notes' Figure 3 by default: d = 5/4 − R in double precision.
    assert_eq!(v["variant"], "float");
    assert_eq!(v["center"], serde_json::json!([-5, 3]));
    assert_eq!(v["radius"], 10);
    let steps = v["steps"].as_array().expect("steps");
    assert_eq!(steps.len(), 7);
    assert_eq!(
        steps[3],
        serde_json::json!({"k": 3, "x": 3, "y": 10, "d": 6.25, "choice": "SE"})
    );
    assert_eq!(steps[0]["d"], serde_json::json!(-8.75));
    assert!(steps.iter().all(|s| s["d"].is_f64()), "the notes' double d");
    let octant = v["octant"].as_array().expect("octant");
    assert_eq!(octant[0], serde_json::json!([0, 10]));
    assert_eq!(octant[7], serde_json::json!([7, 7]));
    let trace = CircleTrace::new(IVec2::new(-5, 3), 10, CircleVariant::Integer).expect("ok");
    let expected: Vec<serde_json::Value> = trace
        .pixels()
        .map(|p| serde_json::json!([p.x, p.y]))
        .collect();
    assert_eq!(v["pixels"].as_array().expect("pixels"), &expected);
    assert_eq!(expected[0], serde_json::json!([-5, 13]));
}

#[test]
fn circle_variants_print_their_own_d() {
    let out = rasterlab(&[
        "trace",
        "circle",
        "3",
        "--center",
        "-5,3",
        "--variant",
        "float",
        "--format",
        "json",
    ]);
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("valid JSON");
    assert_eq!(v["center"], serde_json::json!([-5, 3]));
    assert_eq!(v["steps"][0]["d"], serde_json::json!(-1.75));
    let out = rasterlab(&[
        "trace",
        "circle",
        "10",
        "--variant",
        "integer",
        "--format",
        "csv",
    ]);
    let text = String::from_utf8(out.stdout).expect("utf-8");
    assert!(
        text.starts_with("k,x,y,d,choice\n0,0,10,-9,E\n1,1,10,-6,E\n"),
        "{text}"
    );
    let out = rasterlab(&[
        "trace",
        "circle",
        "3",
        "--variant",
        "second-order",
        "--format",
        "csv",
    ]);
    let text = String::from_utf8(out.stdout).expect("utf-8");
    assert_eq!(text, "k,x,y,d,choice\n0,0,3,-2,E\n1,1,3,1,SE\n");
    let table = rasterlab(&["trace", "circle", "0"]);
    let text = String::from_utf8(table.stdout).expect("utf-8");
    assert_eq!(text.lines().count(), 2, "header and the centre pixel");
}

#[test]
fn bad_circles_exit_2_with_one_line() {
    for args in [
        &["trace", "circle", "-1"][..],
        &["trace", "circle", "ten"][..],
        &["trace", "circle", "1.5"][..],
        &["trace", "circle", "5", "--center", "1"][..],
        &["trace", "circle", "5", "--center", "1,two"][..],
        &["trace", "circle", "5", "--center=3,4,5"][..],
        &["trace", "circle", "5", "--variant", "quad"][..],
        &["trace", "circle", "1073741825"][..],
        &["trace", "circle", "5", "--center", "2147483647,0"][..],
        &["trace", "circle", "16777217", "--variant", "f32"][..],
        &["trace", "circle", "1000", "--limit", "100"][..],
    ] {
        refusal(args);
    }
    let out = rasterlab(&["trace", "circle", "1000000"]);
    let err = String::from_utf8(out.stderr).expect("utf-8");
    assert!(err.contains("--limit"), "{err}");
}
