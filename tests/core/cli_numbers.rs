//! Every number argument of every subcommand, given the numbers a user should not type: each is
//! refused in one short line or accepted, and nothing printed holds a number of more than 20
//! digits (every number goes through `rasterlab::num`).

use crate::run::rasterlab;

/// The hostile numbers: the ends of f64, a subnormal's neighbour, NaN, ∞ and 400 digits.
fn hostile() -> Vec<String> {
    let mut values: Vec<String> = ["1e308", "-1e308", "1e-300", "NaN", "inf", "-inf"]
        .map(str::to_owned)
        .into();
    values.push(format!("9{}", "1".repeat(399)));
    values
}

/// The longest run of digits in `text`.
fn longest_digits(text: &str) -> usize {
    text.split(|c: char| !c.is_ascii_digit())
        .map(str::len)
        .max()
        .unwrap_or(0)
}

/// A scene file for the commands that render.
fn scene_file() -> String {
    format!(
        "{}/assets/scenes/mach_bands.ron",
        env!("CARGO_MANIFEST_DIR")
    )
}

#[test]
fn every_number_argument_is_refused_in_one_short_line_or_printed_short() {
    let scene = scene_file();
    let out = std::env::temp_dir().join(format!("rasterlab-numbers-{}.png", std::process::id()));
    let out = out.to_string_lossy().into_owned();
    let mut checked = 0;
    for v in hostile() {
        let m = format!("M({v},0,0,0,0,1,0,0,0,0,1,0,0,0,0,1)");
        let cases: Vec<Vec<String>> = [
            vec!["trace", "line", &v, "0", "8", "3"],
            vec!["trace", "line", "0", &v, "8", "3"],
            vec!["trace", "line", "0", "0", &v, "3"],
            vec!["trace", "line", "0", "0", "8", &v],
            vec!["trace", "line", "0", "0", "8", "3", "--limit", &v],
            vec!["trace", "circle", &v],
            vec!["trace", "circle", "10", &format!("--center={v},0")],
            vec!["trace", "circle", "10", &format!("--center=0,{v}")],
            vec!["trace", "circle", "10", "--limit", &v],
            vec!["transform", &format!("T({v},0,0)")],
            vec!["transform", &format!("S({v})")],
            vec!["transform", &format!("Rz({v})")],
            vec!["transform", &format!("P({v})")],
            vec!["transform", &m],
            vec!["transform", "T(1,2,3)", &format!("--point={v},0,0")],
            vec!["transform", "T(1,2,3)", &format!("--vector=0,0,{v}")],
            vec!["color", "--mono", &v],
            vec!["color", "--blackbody", &v],
            vec!["color", "--mono", "580", "--step", &v],
            vec!["plan", &scene, "--size", &format!("{v}x8")],
            vec!["render", &scene, "-o", &out, "--size", &format!("8x{v}")],
        ]
        .into_iter()
        .map(|case| case.into_iter().map(str::to_owned).collect())
        .collect();
        for args in cases {
            let args: Vec<&str> = args.iter().map(String::as_str).collect();
            let run = rasterlab(&args);
            let stdout = String::from_utf8_lossy(&run.stdout);
            let stderr = String::from_utf8_lossy(&run.stderr);
            let shown = format!("{args:?}: {stderr}");
            let shown = &shown[..shown.floor_char_boundary(400)];
            match run.status.code() {
                Some(0) => {
                    assert!(stderr.is_empty(), "{shown}");
                }
                Some(2) => {
                    assert!(stdout.is_empty(), "{shown}");
                    assert_eq!(stderr.lines().count(), 1, "{shown}");
                    assert!(
                        stderr.chars().count() <= 300,
                        "{} chars: {shown}",
                        stderr.len()
                    );
                }
                other => panic!("{shown}: status {other:?}"),
            }
            for line in stdout.lines().chain(stderr.lines()) {
                assert!(longest_digits(line) <= 20, "{shown}: {line}");
            }
            checked += 1;
        }
    }
    let _ = std::fs::remove_file(&out);
    assert_eq!(checked, 7 * 21);
}

#[test]
fn the_black_body_temperature_has_the_apps_range() {
    for (kelvin, ok) in [
        ("1000", true),
        ("25000", true),
        ("999", false),
        ("25001", false),
    ] {
        let run = rasterlab(&["color", "--blackbody", kelvin]);
        assert_eq!(run.status.success(), ok, "{kelvin}");
    }
    let err = crate::run::refusal(&["color", "--blackbody", "1e308"]);
    assert!(err.contains("1000 and 25000"), "{err}");
}
