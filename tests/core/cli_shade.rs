//! The `rasterlab light`, `render` and `plan` commands, run as a user would.

use std::process::{Command, Output};

fn rasterlab(args: &[&str], stdin: Option<&str>) -> Output {
    crate::run::rasterlab_with_input(args, stdin.unwrap_or_default().as_bytes())
}

fn temp_dir(name: &str) -> std::path::PathBuf {
    let dir =
        std::env::temp_dir().join(format!("rasterlab-cli-shade-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a temporary folder");
    dir
}

#[test]
fn light_matches_a_hand_computed_opengl_case() {
    // One positional spot light, local viewer, Blinn–Phong: every term is non-trivial.
    let case = r#"{
        "light_model": {"ambient": [0.1, 0.1, 0.1, 1], "local_viewer": true},
        "material": {"emission": [0.05, 0, 0, 1], "ambient": [0.2, 0.3, 0.4, 1],
                     "diffuse": [0.8, 0.6, 0.4, 0.5], "specular": [1, 1, 1, 1], "shininess": 8},
        "lights": [{"position": [0, 0, 1, 1], "ambient": [0.2, 0.2, 0.2, 1],
                    "constant_attenuation": 1, "linear_attenuation": 0.5,
                    "quadratic_attenuation": 0.25,
                    "spot_direction": [0, 0, -1], "spot_exponent": 2, "spot_cutoff": 45}],
        "vertices": [{"position": [0, 0, -1], "normal": [0, 0, 2]},
                     {"position": [0.5, 0, -1], "normal": [0, 0, 1]}]
    }"#;
    let out = rasterlab(&["light", "-", "--format", "json"], Some(case));
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let colors = v["colors"].as_array().unwrap();
    assert_eq!(colors.len(), 2);

    // Vertex 0: L = V = N = +z, d = 2: att = 1/(1 + 1 + 1), spot = 1, N·H = 1.
    let att = 1.0 / 3.0;
    let expected: [f64; 3] = [
        0.05 + 0.1 * 0.2 + att * (0.2 * 0.2 + 0.8 + 1.0),
        0.1 * 0.3 + att * (0.2 * 0.3 + 0.6 + 1.0),
        0.1 * 0.4 + att * (0.2 * 0.4 + 0.4 + 1.0),
    ];
    for (c, e) in colors[0].as_array().unwrap().iter().zip(expected) {
        assert!(
            (c.as_f64().unwrap() - e.min(1.0)).abs() < 1e-5,
            "{c} vs {e}"
        );
    }
    assert_eq!(
        colors[0][3].as_f64().unwrap(),
        0.5,
        "alpha is the diffuse alpha"
    );

    // Vertex 1 at (0.5, 0, −1): L = (−0.5, 0, 2)/√4.25, spot = (L·z)² inside 45°.
    let d = 4.25f64.sqrt();
    let l = [-0.5 / d, 0.0, 2.0 / d];
    let v_dir = {
        let len = (0.25f64 + 1.0).sqrt();
        [-0.5 / len, 0.0, 1.0 / len]
    };
    let h = {
        let s = [l[0] + v_dir[0], 0.0, l[2] + v_dir[2]];
        let len = (s[0] * s[0] + s[2] * s[2]).sqrt();
        [s[0] / len, 0.0, s[2] / len]
    };
    let att = 1.0 / (1.0 + 0.5 * d + 0.25 * d * d);
    let spot = l[2].powi(2);
    let spec = h[2].powf(8.0);
    let expected: [f64; 3] = [
        0.05 + 0.02 + att * spot * (0.04 + 0.8 * l[2] + spec),
        0.03 + att * spot * (0.06 + 0.6 * l[2] + spec),
        0.04 + att * spot * (0.08 + 0.4 * l[2] + spec),
    ];
    for (c, e) in colors[1].as_array().unwrap().iter().zip(expected) {
        assert!(
            (c.as_f64().unwrap() - e.min(1.0)).abs() < 1e-5,
            "{c} vs {e}"
        );
    }
}

#[test]
fn light_refuses_a_bad_case_with_one_line_and_status_2() {
    let dir = temp_dir("light");
    let path = dir.join("bad.json");
    std::fs::write(&path, "{\"lights\": [{\"spot_cutoff\": 91}]}").unwrap();
    let out = rasterlab(&["light", path.to_str().unwrap()], None);
    assert_eq!(out.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(stderr.lines().count(), 1, "{stderr}");
    assert!(
        stderr.contains("spot_cutoff") && stderr.contains("bad.json"),
        "{stderr}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn render_writes_the_same_picture_as_the_library() {
    let dir = temp_dir("render");
    let out_path = dir.join("teapot.png");
    let scene = concat!(env!("CARGO_MANIFEST_DIR"), "/assets/scenes/teapot.ron");
    let out = rasterlab(
        &[
            "render",
            scene,
            "-o",
            out_path.to_str().unwrap(),
            "--size",
            "80x60",
        ],
        None,
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let decoded = image::open(&out_path).unwrap().to_rgba8();
    assert_eq!(decoded.dimensions(), (80, 60));
    let expected =
        rasterlab::shade::render::render(&rasterlab::scene::preset("teapot").unwrap(), 80, 60)
            .unwrap();
    assert_eq!(
        decoded.as_raw(),
        &rasterlab::export::rgba8_from_pixmap(&expected.pixmap).unwrap()
    );
    let leftovers = std::fs::read_dir(&dir).unwrap().count();
    assert_eq!(leftovers, 1, "written atomically, no temporary file left");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn render_refuses_a_malformed_scene_with_its_line_and_column() {
    let dir = temp_dir("malformed");
    let path = dir.join("broken.ron");
    std::fs::write(&path, "Scene(\n    version: 1,\n    shading: Smoooth,\n)\n").unwrap();
    let png = dir.join("x.png");
    let out = rasterlab(
        &[
            "render",
            path.to_str().unwrap(),
            "-o",
            png.to_str().unwrap(),
        ],
        None,
    );
    assert_eq!(out.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("line 3") && stderr.contains("broken.ron"),
        "{stderr}"
    );
    assert!(!png.exists());
    let out = rasterlab(
        &[
            "render",
            path.to_str().unwrap(),
            "-o",
            png.to_str().unwrap(),
            "--size",
            "0x5",
        ],
        None,
    );
    assert_eq!(out.status.code(), Some(2));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn plan_prints_json_and_a_table() {
    let scene = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/assets/scenes/phong_sphere.ron"
    );
    let out = rasterlab(&["plan", scene, "--format", "json"], None);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let stages: Vec<&str> = v["stages"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s.as_str().unwrap())
        .collect();
    assert!(stages.contains(&"light per pixel") && !stages.contains(&"z-buffer"));
    assert_eq!(v["lights"].as_array().unwrap().len(), 3);
    assert_eq!(
        v["lights"][0],
        serde_json::json!({"index": 0, "terms": ["diffuse", "specular"]})
    );
    let table = rasterlab(&["plan", scene], None);
    let text = String::from_utf8_lossy(&table.stdout);
    assert!(
        text.contains("stages:") && text.contains("2: diffuse, specular, attenuation"),
        "{text}"
    );
}

#[test]
fn plan_refuses_a_scene_whose_obj_is_missing() {
    let dir = temp_dir("missing-obj");
    let scene = dir.join("scene.ron");
    std::fs::write(
        &scene,
        "(version: 1, objects: [(shape: Obj(asset: \"nowhere.obj\"))])",
    )
    .unwrap();
    let out = rasterlab(&["plan", scene.to_str().unwrap()], None);
    assert_eq!(out.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("object 0") && stderr.contains("nowhere.obj"),
        "{stderr}"
    );
    assert!(out.stdout.is_empty());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn plan_then_a_lighting_edit_says_it_re_shaded_and_rasterized_nothing() {
    let dir = temp_dir("plan-then");
    let mut scene = rasterlab::scene::preset("phong_sphere").unwrap();
    let first = dir.join("first.ron");
    scene.save(&first).unwrap();
    scene.objects[0].material.diffuse = [0.2, 0.9, 0.3, 1.0];
    let lit = dir.join("lit.ron");
    scene.save(&lit).unwrap();
    scene.camera.eye[0] += 0.5;
    let moved = dir.join("moved.ron");
    scene.save(&moved).unwrap();
    let run = |then: &std::path::Path, format: &str| {
        let args = [
            "plan",
            first.to_str().unwrap(),
            "--then",
            then.to_str().unwrap(),
            "--size",
            "64x48",
            "--format",
            format,
        ];
        let out = rasterlab(&args, None);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        String::from_utf8(out.stdout).unwrap()
    };
    let table = run(&lit, "table");
    assert!(
        table.contains("last frame (64×48): re-shaded ")
            && table.contains(" pixels from the cached visibility buffer; rasterized 0 triangles"),
        "{table}"
    );
    let v: serde_json::Value = serde_json::from_str(&run(&lit, "json")).unwrap();
    assert_eq!(v["last_frame"]["reshaded"], true);
    assert_eq!(v["last_frame"]["counters"]["triangles_rasterized"], 0);
    assert!(
        v["last_frame"]["counters"]["pixels_shaded"]
            .as_u64()
            .unwrap()
            > 100
    );
    let v: serde_json::Value = serde_json::from_str(&run(&moved, "json")).unwrap();
    assert_eq!(
        v["last_frame"]["reshaded"], false,
        "a camera move renders in full"
    );
    assert!(
        v["last_frame"]["counters"]["triangles_rasterized"]
            .as_u64()
            .unwrap()
            > 0
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A scene file of `count` copies of a sphere of `stacks` × `slices`.
fn spheres(dir: &std::path::Path, count: usize, stacks: u32, slices: u32) -> String {
    let sphere = format!("Object(shape: Sphere(stacks: {stacks}, slices: {slices})),");
    let text = format!(
        "Scene(version: 1, objects: [{}], lights: [Light(position: (1, 2, 3))])",
        sphere.repeat(count)
    );
    let path = dir.join(format!("{count}x{stacks}x{slices}.ron"));
    std::fs::write(&path, text).expect("the scene file is written");
    path.to_string_lossy().into_owned()
}

#[test]
fn a_scene_far_past_the_work_budget_is_refused_before_anything_is_made() {
    let dir = temp_dir("budget");
    let out = dir.join("out.png").to_string_lossy().into_owned();
    // Valid field by field: 300 spheres at the largest tessellation are 628,531,200 triangles,
    // and 100,000 small ones 100,000 objects. Each used to run until memory ran out.
    let started = std::time::Instant::now();
    for (scene, needle) in [
        (
            spheres(&dir, 300, 1024, 1024),
            "the scene has 300 objects; at most 256",
        ),
        (
            spheres(&dir, 200, 1024, 1024),
            "the scene has 419,020,800 triangles; at most 1,000,000",
        ),
        (
            spheres(&dir, 100_000, 4, 4),
            "the scene has 100,000 objects; at most 256",
        ),
    ] {
        for args in [
            vec!["plan", scene.as_str()],
            vec![
                "render",
                scene.as_str(),
                "-o",
                out.as_str(),
                "--size",
                "64x64",
            ],
        ] {
            let err = crate::run::refusal(&args);
            assert!(err.contains(needle), "{args:?}: {err}");
        }
    }
    // Refused from the counts alone: nothing was tessellated.
    assert!(started.elapsed() < std::time::Duration::from_secs(20));
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Runs `rasterlab ARGS…` with its address space limited to `kib` (the shell's `ulimit -v`).
fn with_memory_limit(kib: u64, args: &[&str]) -> Output {
    let quoted: Vec<String> = args.iter().map(|a| format!("'{a}'")).collect();
    Command::new("sh")
        .arg("-c")
        .arg(format!(
            "ulimit -v {kib} && exec '{}' {}",
            env!("CARGO_BIN_EXE_rasterlab"),
            quoted.join(" ")
        ))
        .output()
        .expect("the shell runs")
}

#[test]
fn a_render_that_runs_out_of_memory_is_refused_in_one_line() {
    let dir = temp_dir("memory");
    let out = dir.join("out.png").to_string_lossy().into_owned();
    let scene = format!(
        "{}/assets/scenes/phong_sphere.ron",
        env!("CARGO_MANIFEST_DIR")
    );
    let args = [
        "render",
        scene.as_str(),
        "-o",
        out.as_str(),
        "--size",
        "8192x8192",
    ];
    // Each limit runs out at another of the render's buffers (the picture, the overflow map,
    // the file's bytes); every one is refused, none aborts.
    let mut refused = 0;
    for kib in [400_000, 500_000, 650_000] {
        let run = with_memory_limit(kib, &args);
        let err = String::from_utf8_lossy(&run.stderr);
        assert_eq!(run.status.code(), Some(2), "{kib} KiB: {err}");
        assert_eq!(err.lines().count(), 1, "{kib} KiB: {err}");
        assert!(
            err.starts_with("rasterlab: not enough memory for "),
            "{err}"
        );
        refused += 1;
    }
    assert_eq!(refused, 3);
    assert!(
        !std::path::Path::new(&out).exists(),
        "no half-written picture"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}
