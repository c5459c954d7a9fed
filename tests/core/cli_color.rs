//! The `rasterlab color` command, run as a user would.

use rasterlab::colour::cie::Rule;
use rasterlab::colour::spectrum::Spectrum;
use rasterlab::lessons::colour::ColourReport;

use crate::run::{assert_refused, json, rasterlab};

fn numbers(value: &serde_json::Value) -> Vec<f64> {
    value
        .as_array()
        .expect("an array")
        .iter()
        .map(|v| v.as_f64().expect("a number"))
        .collect()
}

/// A file in the system's temporary directory, removed when dropped.
struct TempFile(std::path::PathBuf);

impl TempFile {
    fn new(name: &str, text: &str) -> TempFile {
        let path = std::env::temp_dir().join(format!("rasterlab-{}-{name}", std::process::id()));
        std::fs::write(&path, text).expect("temporary file");
        TempFile(path)
    }

    fn arg(&self) -> &str {
        self.0.to_str().expect("utf-8 path")
    }
}

impl Drop for TempFile {
    fn drop(&mut self) {
        let _ = std::fs::remove_file(&self.0);
    }
}

#[test]
fn json_has_the_documented_shape() {
    let v = json(&["color", "--illuminant", "D65", "--format", "json"]);
    let keys: Vec<&str> = v
        .as_object()
        .expect("object")
        .keys()
        .map(String::as_str)
        .collect();
    let mut expected = vec!["XYZ", "xy", "rgb_linear", "srgb8", "in_gamut", "yiq"];
    let mut sorted = keys.clone();
    sorted.sort_unstable();
    expected.sort_unstable();
    assert_eq!(sorted, expected);
    let xyz = numbers(&v["XYZ"]);
    assert_eq!(xyz.len(), 3);
    assert_eq!(xyz[1], 1.0, "normalised so that Y = 1");
    let xy = numbers(&v["xy"]);
    assert!((xy[0] - 0.3127).abs() < 1e-4 && (xy[1] - 0.3290).abs() < 1e-4);
    assert_eq!(v["srgb8"], serde_json::json!([255, 255, 255]));
    assert_eq!(v["in_gamut"], true);
    assert_eq!(numbers(&v["yiq"]).len(), 3);
}

#[test]
fn json_agrees_with_the_library() {
    let cases: [(&[&str], Spectrum, u32); 4] = [
        (
            &["--mono", "460"],
            Spectrum::Monochromatic {
                wavelength_nm: 460.0,
            },
            5,
        ),
        (&["--sodium", "--step", "1"], Spectrum::Sodium, 1),
        (
            &["--blackbody", "2856", "--step", "10"],
            Spectrum::BlackBody { kelvin: 2856.0 },
            10,
        ),
        (&["--illuminant", "e", "--step", "20"], Spectrum::Flat, 20),
    ];
    for (args, spectrum, step) in cases {
        let mut argv = vec!["color", "--format", "json"];
        argv.extend_from_slice(args);
        let v = json(&argv);
        let report = ColourReport::of(&spectrum, step, Rule::Trapezoid);
        let close = |a: &[f64], b: [f64; 3]| a.iter().zip(b).all(|(a, b)| (a - b).abs() < 1e-12);
        assert!(
            close(&numbers(&v["XYZ"]), report.xyz.to_array()),
            "{args:?}"
        );
        assert!(close(
            &numbers(&v["rgb_linear"]),
            report.rgb_linear.to_array()
        ));
        assert!(close(&numbers(&v["yiq"]), report.yiq.to_array()));
        assert_eq!(v["srgb8"], serde_json::json!(report.srgb8));
        assert_eq!(v["in_gamut"], report.gamut.in_gamut);
    }
    let blue = json(&["color", "--mono", "460", "--format", "json"]);
    assert_eq!(blue["in_gamut"], false);
}

#[test]
fn a_spectrum_file_is_read() {
    let file = TempFile::new(
        "flat.csv",
        "# equal energy\nwavelength_nm,power\n360,1\n830,1\n",
    );
    let v = json(&["color", "--spectrum", file.arg(), "--format", "json"]);
    let e = json(&["color", "--illuminant", "E", "--format", "json"]);
    let (from_file, flat) = (numbers(&v["XYZ"]), numbers(&e["XYZ"]));
    assert!(
        from_file
            .iter()
            .zip(&flat)
            .all(|(a, b)| (a - b).abs() < 1e-12)
    );
    let xy = numbers(&v["xy"]);
    assert!((xy[0] - 1.0 / 3.0).abs() < 1e-3 && (xy[1] - 1.0 / 3.0).abs() < 1e-3);
}

#[test]
fn the_table_names_every_quantity() {
    let out = rasterlab(&["color", "--mono", "580"]);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).expect("utf-8");
    for label in ["XYZ", "xy", "RGB linear", "gamut", "sRGB 8-bit", "YIQ"] {
        assert!(
            text.lines().any(|l| l.starts_with(label)),
            "{label} in\n{text}"
        );
    }
    assert!(text.contains("out of gamut"), "{text}");
}

#[test]
fn a_malformed_spectrum_file_names_the_line() {
    let file = TempFile::new("bad.csv", "wavelength_nm,power\n400,1\n\n410,abc\n");
    assert_refused(&["color", "--spectrum", file.arg()], "line 4");
    let unsorted = TempFile::new("unsorted.csv", "400,1\n420,1\n410,1\n");
    assert_refused(&["color", "--spectrum", unsorted.arg()], "line 3");
    let dark = TempFile::new("dark.csv", "900,1\n1000,1\n");
    assert_refused(&["color", "--spectrum", dark.arg()], "Y = 0");
    assert_refused(
        &["color", "--spectrum", "/nonexistent/rasterlab.csv"],
        "/nonexistent/rasterlab.csv",
    );
}

#[test]
fn a_dark_or_overflowing_spectrum_says_why_and_names_the_file() {
    // Power only at 551–553 nm: the 5 nm points 550 and 555 see none of it.
    let narrow = TempFile::new("narrow.csv", "551,0\n552,1\n553,0\n");
    assert_refused(
        &["color", "--spectrum", narrow.arg(), "--step", "5"],
        "every 5 nm integration point",
    );
    assert_refused(&["color", "--spectrum", narrow.arg()], narrow.arg());
    assert!(
        rasterlab(&["color", "--spectrum", narrow.arg(), "--step", "1"])
            .status
            .success()
    );
    let huge = TempFile::new("huge.csv", "400,1e308\n700,1e308\n");
    assert_refused(&["color", "--spectrum", huge.arg()], "not finite");
    assert_refused(&["color", "--spectrum", huge.arg()], huge.arg());
    let dark = TempFile::new("dark2.csv", "900,1\n1000,1\n");
    assert_refused(&["color", "--spectrum", dark.arg()], dark.arg());
}

#[test]
fn bad_input_exits_2_with_one_line() {
    assert_refused(&["color", "--mono", "359"], "between 360 and 830");
    assert_refused(&["color", "--mono", "831"], "between 360 and 830");
    assert_refused(&["color", "--mono", "nan"], "between 360 and 830");
    assert_refused(&["color", "--blackbody", "0"], "between 1000 and 25000");
    assert_refused(&["color", "--blackbody", "-300"], "between 1000 and 25000");
    assert_refused(&["color", "--blackbody", "inf"], "between 1000 and 25000");
    assert_refused(&["color", "--mono", "580", "--step", "7"], "--step");
    assert_refused(
        &["color", "--mono", "580", "--sodium"],
        "cannot be used with",
    );
    assert_refused(&["color"], "required");
    assert_refused(&["color", "--illuminant", "A"], "illuminant");
    assert_refused(&["color", "--mono", "580", "--format", "csv"], "csv");
}

#[test]
fn a_line_spectrum_reports_no_integration_step_or_rule() {
    let out = rasterlab(&["color", "--mono", "580"]);
    let text = String::from_utf8(out.stdout).expect("utf-8");
    let sum = text
        .lines()
        .find(|l| l.starts_with("sum"))
        .expect("sum line");
    assert!(!sum.contains("steps") && !sum.contains("rule"), "{sum}");
    let out = rasterlab(&["color", "--illuminant", "D65"]);
    let text = String::from_utf8(out.stdout).expect("utf-8");
    assert!(text.contains("5 nm steps, trapezoid rule"), "{text}");
}
