//! The `rasterlab bench` command, run as a user would.

use crate::run::{assert_refused, rasterlab};

#[test]
fn quick_lines_json_is_an_array_of_documented_rows() {
    let out = rasterlab(&["bench", "--quick", "--topic", "lines", "--format", "json"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("valid JSON");
    let rows = v.as_array().expect("an array");
    let variants: Vec<&str> = rows
        .iter()
        .map(|r| r["variant"].as_str().expect("a variant name"))
        .collect();
    assert_eq!(
        variants,
        [
            "y = mx + b",
            "DDA f32",
            "DDA f64",
            "midpoint",
            "Wu",
            "tiny-skia"
        ]
    );
    for row in rows {
        let mut keys: Vec<&str> = row
            .as_object()
            .expect("an object")
            .keys()
            .map(String::as_str)
            .collect();
        keys.sort_unstable();
        assert_eq!(
            keys,
            [
                "clock",
                "clock_ns",
                "error",
                "items",
                "ns_max",
                "ns_min",
                "ns_per_item",
                "runs_per_sample",
                "samples",
                "topic",
                "variant"
            ]
        );
        assert_eq!(row["topic"], "lines");
        assert!(row["items"].as_u64().is_some_and(|n| n > 0));
        let ns = |key: &str| row[key].as_f64().expect("a time");
        assert!(ns("ns_min") > 0.0 && ns("ns_min") <= ns("ns_per_item"));
        assert!(ns("ns_per_item") <= ns("ns_max"));
        assert!(row["samples"].as_u64().is_some_and(|n| n >= 3));
        let runs = row["runs_per_sample"].as_u64().expect("runs");
        // Calibrated to 1 ms; the machine's noise may shorten a later sample a little.
        let sample_ns = ns("ns_per_item") * runs as f64 * row["items"].as_f64().expect("items");
        assert!(
            sample_ns >= 0.5e6,
            "a lower-quartile sample of {sample_ns} ns"
        );
        let error = row["error"].as_object().expect("an error object");
        let names: Vec<&str> = error.keys().map(String::as_str).collect();
        assert_eq!(names.len(), 3);
        for name in ["max_distance", "mean_distance", "differing_pixels"] {
            assert!(error[name].as_f64().is_some_and(|e| e >= 0.0), "{name}");
        }
    }
    assert_eq!(rows[3]["error"]["differing_pixels"], 0.0);
}

#[test]
fn csv_and_table_list_every_variant() {
    let csv = rasterlab(&["bench", "--quick", "--topic", "halftone", "--format", "csv"]);
    assert!(csv.status.success());
    let text = String::from_utf8(csv.stdout).expect("utf-8");
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(
        lines[0],
        "topic,variant,items,ns_per_item,ns_min,ns_max,samples,runs_per_sample,clock_ns,clock,\
         rmse_blurred,mean_error"
    );
    assert_eq!(lines.len(), 1 + 4);
    let table = rasterlab(&["bench", "--quick", "--topic", "halftone"]);
    let text = String::from_utf8(table.stdout).expect("utf-8");
    assert!(text.starts_with("halftone (time per pixel)"));
    assert!(text.contains("clock resolution"));
    assert!(text.contains("min–max, samples × runs"));
    assert!(text.contains("Floyd–Steinberg"));
}

#[test]
fn an_unknown_topic_exits_2_with_one_line() {
    assert_refused(&["bench", "--topic", "teapots"], "unknown topic 'teapots'");
}
