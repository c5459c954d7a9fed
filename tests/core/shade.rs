//! The scene renderer's public behaviour: the plan's skips are real and exact, lighting agrees
//! with the `light` command (OpenGL's equation), and the hard cases stay defined.

use glam::{DVec3, IVec2};
use rasterlab::cli::light_case;
use rasterlab::scene::{
    Light, LightKind, Normals, Object, Output, Overflow, Scene, Shading, Shape, SpecularModel,
    Technique, presets,
};
use rasterlab::shade::lighting::{EyeLight, Shader, TermCounts, apply_overflow, rgb};
use rasterlab::shade::mesh::Mesh;
use rasterlab::shade::plan::{Plan, Precision, Stage};
use rasterlab::shade::probe::probe;
use rasterlab::shade::render::{Rendering, render};

const STAGES: [Stage; 15] = [
    Stage::TransformVertices,
    Stage::ClipNear,
    Stage::CullBackFaces,
    Stage::LightPerFace,
    Stage::LightPerVertex,
    Stage::LightPerPixel,
    Stage::Rasterize,
    Stage::DepthTest,
    Stage::InterpolateColours,
    Stage::InterpolateNormals,
    Stage::Overflow,
    Stage::Grey,
    Stage::Gamma,
    Stage::Halftone,
    Stage::Encode,
];

/// Every preset, and each again with the other shading modes, outputs and techniques.
fn scenes() -> Vec<(String, Scene)> {
    let mut out = Vec::new();
    for (name, _, scene) in presets() {
        out.push((name.to_string(), scene.clone()));
        for shading in [Shading::Flat, Shading::Gouraud, Shading::Phong] {
            let mut s = scene.clone();
            s.shading = shading;
            out.push((format!("{name} {shading:?}"), s));
        }
    }
    let base = rasterlab::scene::preset("phong_sphere").expect("a shipped scene");
    for technique in Technique::ALL {
        let mut s = base.clone();
        s.technique = technique;
        out.push((format!("phong_sphere {technique:?}"), s));
    }
    let mut s = base.clone();
    s.output = Output::Bilevel { n: 4 };
    s.gamma = 2.2;
    out.push(("bilevel, gamma 2.2".into(), s));
    let mut s = base.clone();
    s.output = Output::Grey;
    s.overflow = Overflow::ScaleToMax;
    s.lights[0].enabled = false;
    s.objects[0].material.specular = [0.0, 0.0, 0.0, 1.0];
    out.push(("grey, light 0 off, no specular".into(), s));
    out
}

#[test]
fn skipped_stages_do_not_run_and_change_no_pixel() {
    for (name, scene) in scenes() {
        let fast = render(&scene, 40, 32).unwrap();
        // The all-stages path is f64 throughout: the skips are checked in the same arithmetic
        // (tests/core/lanes.rs holds the f32 lanes to it).
        let reference = Rendering::new(scene.clone(), 40, 32)
            .precision(Precision::Reference)
            .run()
            .unwrap();
        let all = Rendering::new(scene.clone(), 40, 32)
            .all_stages()
            .run()
            .unwrap();
        assert!(
            reference.pixmap.data() == all.pixmap.data(),
            "{name}: the skipping changed the picture"
        );
        assert_eq!(reference.overflow, all.overflow, "{name}: overflow map");
        for stage in STAGES {
            if !fast.plan.runs(stage) {
                assert_eq!(fast.counters.stage(stage), 0, "{name}: {stage:?} ran");
            }
        }
        for (i, counts) in fast.counters.terms.per_light.iter().enumerate() {
            let terms = fast.plan.light_terms(i);
            let planned = [
                terms.ambient,
                terms.diffuse,
                terms.specular,
                terms.attenuation,
                terms.spot,
            ];
            for (k, (&n, on)) in counts.iter().zip(planned).enumerate() {
                if !on {
                    assert_eq!(n, 0, "{name}: light {i} term {k} ran");
                }
            }
        }
    }
}

#[test]
fn the_plan_saves_work() {
    let scene = rasterlab::scene::preset("phong_sphere").unwrap();
    let fast = render(&scene, 64, 64).unwrap();
    let all = Rendering::new(scene.clone(), 64, 64)
        .all_stages()
        .run()
        .unwrap();
    assert!(fast.counters.depth_tests == 0 && all.counters.depth_tests > 0);
    let attenuations = |c: &TermCounts| c.per_light.iter().map(|t| t[3]).sum::<u64>();
    assert!(attenuations(&fast.counters.terms) < attenuations(&all.counters.terms));
    let mut flat = scene.clone();
    flat.shading = Shading::Flat;
    let flat = render(&flat, 64, 64).unwrap();
    assert_eq!(flat.counters.pixel_lightings, 0);
    assert!(flat.counters.face_lightings <= 6048);
}

/// The identity view: the eye at the origin looking down −z, y up.
fn identity_camera() -> rasterlab::scene::Camera {
    rasterlab::scene::Camera {
        eye: [0.0, 0.0, 0.0],
        target: [0.0, 0.0, -1.0],
        up: [0.0, 1.0, 0.0],
        ..Default::default()
    }
}

#[test]
fn gouraud_vertex_colours_equal_the_light_command() {
    let mut scene = rasterlab::scene::preset("phong_sphere").unwrap();
    scene.camera = identity_camera();
    scene.local_viewer = true;
    scene.specular_model = SpecularModel::BlinnPhong;
    scene.lights.push(Light {
        kind: LightKind::Positional,
        position: [1.0, 2.0, -2.0],
        ambient: [0.1, 0.05, 0.0, 1.0],
        k_q: 0.2,
        spot_direction: [0.0, -1.0, -1.0],
        spot_cutoff_deg: 60.0,
        spot_exponent: 3.0,
        ..Light::default()
    });
    let mut object = scene.objects[0].clone();
    object.transform.translate = [0.0, 0.0, -4.0];
    object.material.emission = [0.02, 0.0, 0.01, 1.0];
    object.shape = Shape::Sphere {
        stacks: 12,
        slices: 16,
    };
    scene.objects = vec![object.clone()];
    let view = scene.camera.view_from_world();
    assert!(view.abs_diff_eq(glam::DMat4::IDENTITY, 1e-15));

    // The renderer's per-vertex lighting, with the plan's skips.
    let plan = Plan::compile(&scene);
    let lights = EyeLight::all_from_scene(&scene.lights, &view);
    let terms: Vec<_> = (0..lights.len()).map(|i| plan.light_terms(i)).collect();
    let enabled = vec![true; lights.len()];
    let shader = Shader::new(
        Technique::OpenGl,
        &object.material,
        rgb(scene.global_ambient),
        &lights,
        &terms,
        &enabled,
        SpecularModel::BlinnPhong,
        true,
    );
    let mesh = Mesh::for_shape(&object.shape, Normals::Mesh).unwrap();
    let world = object.transform.world_from_object();
    let vertices: Vec<(DVec3, DVec3)> = mesh
        .positions
        .iter()
        .zip(&mesh.normals)
        .map(|(&p, &n)| (world.transform_point3(p), n))
        .collect();
    let mut counts = TermCounts::default();
    let ours: Vec<DVec3> = vertices
        .iter()
        .map(|&(p, n)| apply_overflow(shader.shade(p, n, &mut counts), Overflow::Clamp).0)
        .collect();

    // The same case in OpenGL's names for `rasterlab light`.
    let m = &object.material;
    let case = serde_json::json!({
        "light_model": {"ambient": scene.global_ambient, "local_viewer": true},
        "material": {"emission": m.emission, "ambient": m.ambient, "diffuse": m.diffuse,
                     "specular": m.specular, "shininess": m.shininess},
        "lights": scene.lights.iter().map(|l| {
            let w = if l.kind == LightKind::Positional { 1.0 } else { 0.0 };
            serde_json::json!({
                "position": [l.position[0], l.position[1], l.position[2], w],
                "ambient": l.ambient, "diffuse": l.diffuse, "specular": l.specular,
                "constant_attenuation": l.k_c, "linear_attenuation": l.k_l,
                "quadratic_attenuation": l.k_q, "spot_direction": l.spot_direction,
                "spot_exponent": l.spot_exponent, "spot_cutoff": l.spot_cutoff_deg,
            })
        }).collect::<Vec<_>>(),
        "specular_model": "blinn-phong",
        "vertices": vertices.iter().map(|(p, n)| serde_json::json!({
            "position": p.to_array(), "normal": n.to_array()
        })).collect::<Vec<_>>(),
    });
    let theirs = light_case(&case.to_string()).unwrap();
    assert_eq!(theirs.len(), ours.len());
    let mut lit = 0;
    for (a, b) in ours.iter().zip(&theirs) {
        for k in 0..3 {
            assert!((a[k] - b[k]).abs() < 1e-5, "{a} vs {b:?}");
        }
        lit += usize::from(a.x > 0.2);
    }
    assert!(lit > 10, "the case exercises the lights");
}

#[test]
fn hard_cases_render_with_finite_breakdowns() {
    for (name, _, scene) in presets() {
        let r = render(&scene, 48, 40).unwrap();
        assert_eq!(r.overflow.len(), 48 * 40, "{name}");
        for y in (0..40).step_by(5) {
            for x in (0..48).step_by(5) {
                if let Some(p) = probe(&scene, 48, 40, IVec2::new(x, y)) {
                    let b = &p.breakdown;
                    assert!(b.sum_before_clamp.is_finite(), "{name} at {x},{y}: {b:?}");
                    assert!(b.after.is_finite() && b.after.max_element() <= 1.0);
                    assert!(p.point_on_screen.is_finite() && p.n.in_view.is_finite());
                }
            }
        }
    }
}

#[test]
fn a_camera_inside_and_geometry_behind_the_eye_are_clipped() {
    // A large floor under and behind the eye, and a sphere around it, seen from inside.
    let mut scene = rasterlab::scene::preset("viewer_on_surface").unwrap();
    scene.objects.push(Object {
        shape: Shape::Sphere {
            stacks: 16,
            slices: 16,
        },
        transform: rasterlab::scene::Transform {
            translate: [0.0, 0.0, 3.0],
            scale: [2.0, 2.0, 2.0],
            ..Default::default()
        },
        ..Object::default()
    });
    let r = render(&scene, 64, 64).unwrap();
    let lit = r.pixmap.pixels().iter().filter(|p| p.red() > 0).count();
    assert!(lit > 64 * 32, "the inside of the sphere fills the view");
}

#[test]
fn eight_lights_overflow_and_the_rules_differ() {
    let clamp = rasterlab::scene::preset("eight_lights").unwrap();
    let mut scale = clamp.clone();
    scale.overflow = Overflow::ScaleToMax;
    let a = render(&clamp, 64, 64).unwrap();
    let b = render(&scale, 64, 64).unwrap();
    assert!(a.overflow.iter().filter(|&&o| o).count() > 100);
    assert_eq!(a.overflow, b.overflow);
    assert!(a.pixmap.data() != b.pixmap.data());
    // Scale-to-max keeps hue: an overflowed orange pixel stays redder than it is blue.
    let i = a.overflow.iter().position(|&o| o).unwrap();
    let p = b.pixmap.pixels()[i];
    assert!(p.red() > p.blue());
}

#[test]
fn bilevel_output_is_black_and_white() {
    let mut scene = rasterlab::scene::preset("phong_sphere").unwrap();
    scene.output = Output::Bilevel { n: 3 };
    let r = render(&scene, 60, 60).unwrap();
    assert!(
        r.pixmap
            .pixels()
            .iter()
            .all(|p| p.red() == 0 || p.red() == 255)
    );
    assert!(r.pixmap.pixels().iter().any(|p| p.red() == 255));
}

#[test]
fn phong_shading_shows_the_highlight_gouraud_misses() {
    let phong = rasterlab::scene::preset("gouraud_misses").unwrap();
    let mut gouraud = phong.clone();
    gouraud.shading = Shading::Gouraud;
    let brightest = |s: &Scene| {
        let r = render(s, 64, 64).unwrap();
        r.pixmap.pixels().iter().map(|p| p.green()).max().unwrap()
    };
    assert!(brightest(&phong) > 240);
    assert!(brightest(&gouraud) < 200);
}

#[test]
fn a_mirrored_cube_draws_its_outside_faces() {
    let mut scene = rasterlab::scene::preset("phong_sphere").unwrap();
    scene.shading = Shading::Flat;
    scene.objects.truncate(1);
    scene.objects[0].shape = Shape::Cube;
    scene.objects[0].transform.rotate_deg = [20.0, 30.0, 0.0];
    // Flat shading lights each triangle at its centroid, and the mirror image splits each
    // square along the other diagonal: only lights without position shade both alike.
    scene.local_viewer = false;
    for light in &mut scene.lights {
        light.kind = LightKind::Directional;
    }
    let plain = render(&scene, 48, 48).unwrap();
    // The cube is symmetric under x → −x, so mirroring it changes only the winding of its
    // triangles: the same faces must face the eye and be lit the same.
    scene.objects[0].transform.scale = [-1.0, 1.0, 1.0];
    let mirrored = render(&scene, 48, 48).unwrap();
    let all = Rendering::new(scene.clone(), 48, 48)
        .all_stages()
        .run()
        .unwrap();
    assert!(
        mirrored.pixmap.data() == all.pixmap.data(),
        "the plan's skips"
    );
    let differ = plain
        .pixmap
        .pixels()
        .iter()
        .zip(mirrored.pixmap.pixels())
        .filter(|(a, b)| {
            [
                (a.red(), b.red()),
                (a.green(), b.green()),
                (a.blue(), b.blue()),
            ]
            .iter()
            .any(|(x, y)| x.abs_diff(*y) > 1)
        })
        .count();
    assert_eq!(
        differ, 0,
        "pixels that differ between the cube and its mirror image"
    );
}

#[test]
fn a_scene_naming_a_device_or_a_fifo_as_its_mesh_is_refused_at_once() {
    // A scene may name any path as its OBJ mesh: reading `/dev/zero` whole would never end, and
    // opening a FIFO nobody writes blocks open itself.
    let dir = std::env::temp_dir().join(format!("rasterlab-fifo-scene-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let fifo = dir.join("mesh.obj");
    assert!(
        std::process::Command::new("mkfifo")
            .arg(&fifo)
            .status()
            .unwrap()
            .success()
    );
    for (path, what) in [
        ("/dev/zero".to_owned(), "a device"),
        (fifo.display().to_string(), "a named pipe (FIFO)"),
        ("/".to_owned(), "a folder"),
    ] {
        let mut scene = rasterlab::scene::preset("phong_sphere").unwrap();
        scene.objects[0].shape = rasterlab::scene::Shape::Obj {
            asset: path.clone(),
        };
        let message = scene.validate().unwrap_err().to_string();
        assert_eq!(
            message,
            format!("object 0: OBJ file {path}: {what}, not a file to read")
        );
    }
    // The CLI answers at once too.
    let text = format!(
        "Scene(version: 1, objects: [Object(shape: Obj(asset: \"{}\"))])",
        fifo.display()
    );
    let scene_file = dir.join("fifo.ron");
    std::fs::write(&scene_file, text).unwrap();
    let err = crate::run::refusal(&["plan", &scene_file.to_string_lossy()]);
    std::fs::remove_dir_all(&dir).unwrap();
    assert!(
        err.contains("a named pipe (FIFO), not a file to read"),
        "{err}"
    );
}

/// The largest difference in any channel between the flat- and Phong-shaded pictures (0–255).
fn flat_against_phong(scene: &Scene) -> u8 {
    let shaded = |shading| {
        let mut s = scene.clone();
        s.shading = shading;
        render(&s, 48, 48).expect("the scene renders").pixmap
    };
    let (flat, phong) = (shaded(Shading::Flat), shaded(Shading::Phong));
    flat.pixels()
        .iter()
        .zip(phong.pixels())
        .map(|(a, b)| {
            [
                a.red().abs_diff(b.red()),
                a.green().abs_diff(b.green()),
                a.blue().abs_diff(b.blue()),
            ]
            .into_iter()
            .max()
            .unwrap_or(0)
        })
        .max()
        .expect("the pictures have pixels")
}

#[test]
fn each_flat_shading_assumption_fails_in_its_scene_and_holds_once_restored() {
    let preset = |name| rasterlab::scene::preset(name).unwrap();
    // 1. Not really flat: the coarse sphere's facets; a real square is flat.
    let curved = preset("flat_curved");
    assert!(flat_against_phong(&curved) > 40);
    let mut square = curved.clone();
    square.objects[0].shape = Shape::Plane;
    square.camera = preset("flat_near_light").camera;
    assert!(flat_against_phong(&square) <= 1);
    // 2. The light is near: a directional light from the same side restores N·L constant.
    let near_light = preset("flat_near_light");
    assert!(flat_against_phong(&near_light) > 40);
    let mut far_light = near_light.clone();
    far_light.lights[0].kind = LightKind::Directional;
    assert!(flat_against_phong(&far_light) <= 1);
    // 3. The viewer is near: OpenGL's viewer at infinity restores V constant.
    let near_viewer = preset("flat_near_viewer");
    assert!(flat_against_phong(&near_viewer) > 40);
    let mut far_viewer = near_viewer.clone();
    far_viewer.local_viewer = false;
    assert!(flat_against_phong(&far_viewer) <= 1);
}

#[test]
fn rendering_on_one_thread_gives_the_same_pixels() {
    for name in ["phong_sphere", "flat_near_viewer", "eight_lights"] {
        let scene = rasterlab::scene::preset(name).unwrap();
        let parallel = render(&scene, 67, 45).unwrap();
        let serial = Rendering::new(scene.clone(), 67, 45)
            .on_this_thread()
            .run()
            .unwrap();
        assert_eq!(parallel.pixmap.data(), serial.pixmap.data(), "{name}");
        assert_eq!(parallel.overflow, serial.overflow, "{name}");
    }
}

/// A material control acts exactly when the technique reads its field: changing a field that
/// `Technique::reads` says is read changes the picture, any other change leaves every pixel.
#[test]
fn each_technique_reads_exactly_the_material_fields_it_says() {
    use rasterlab::scene::{MaterialInput as M, Technique};
    let mut base = rasterlab::scene::preset("phong_sphere").expect("a preset");
    let m = &mut base.objects[0].material;
    (m.k_i, m.k_a, m.k_d, m.k_s) = (0.5, 0.5, 0.5, 0.5);
    let change = |input: M, m: &mut rasterlab::scene::Material| match input {
        M::Ki => m.k_i = 0.9,
        M::Ka => m.k_a = 0.9,
        M::Kd => m.k_d = 0.9,
        M::Ks => m.k_s = 0.05,
        M::Shininess => m.shininess = 4.0,
        M::Emission => m.emission = [0.3, 0.1, 0.0, 1.0],
        M::Ambient => m.ambient = [0.9, 0.0, 0.9, 1.0],
        M::Diffuse => m.diffuse = [0.1, 0.9, 0.1, 1.0],
        M::Specular => m.specular = [0.1, 0.1, 0.9, 1.0],
    };
    for technique in Technique::ALL {
        let scene = rasterlab::scene::Scene {
            technique,
            ..base.clone()
        };
        let before = rasterlab::shade::render::render(&scene, 40, 40).expect("renders");
        for input in M::ALL {
            let mut changed = scene.clone();
            change(input, &mut changed.objects[0].material);
            let after = rasterlab::shade::render::render(&changed, 40, 40).expect("renders");
            assert_eq!(
                after.pixmap.data() != before.pixmap.data(),
                technique.reads(input),
                "{} and {input:?}",
                technique.label()
            );
        }
    }
}

#[test]
fn a_scene_file_past_the_work_budget_is_refused_by_load_and_by_its_bytes() {
    // The app's Load reads a path; a file dropped on the window or picked in a browser arrives
    // as bytes: both are refused before a triangle is made.
    let sphere = "Object(shape: Sphere(stacks: 1024, slices: 1024)),".repeat(200);
    let text = format!("Scene(version: 1, objects: [{sphere}])");
    let dir = std::env::temp_dir().join(format!("rasterlab-heavy-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("heavy.ron");
    std::fs::write(&path, &text).unwrap();
    let loaded = rasterlab::scene::Scene::load(&path)
        .unwrap_err()
        .to_string();
    let dropped = rasterlab::scene::Scene::from_ron_bytes(text.as_bytes(), &path)
        .unwrap_err()
        .to_string();
    std::fs::remove_dir_all(&dir).unwrap();
    for message in [loaded, dropped] {
        assert!(
            message.ends_with(
                "heavy.ron: the scene has 419,020,800 triangles; at most 1,000,000 (the work \
                 budget, docs/ranges.md)"
            ),
            "{message}"
        );
    }
}

/// The object's pixels of a prepared scene seen one way, as sRGB codes.
fn object_pixels(scene: &Scene, look: rasterlab::lessons::illumination::Look) -> Vec<[u8; 3]> {
    let render = render(&look.apply(scene), 128, 128).expect("the scene renders");
    let width = render.pixmap.width() as usize;
    let visibility = render
        .visibility
        .as_ref()
        .expect("a render made here has its buffers");
    render
        .pixmap
        .pixels()
        .iter()
        .enumerate()
        .filter(|(i, _)| {
            let pixel = IVec2::new((i % width) as i32, (i / width) as i32);
            visibility.at(pixel).is_some()
        })
        .map(|(_, p)| [p.red(), p.green(), p.blue()])
        .collect()
}

#[test]
fn every_described_step_changes_the_picture_as_the_lesson_says() {
    use rasterlab::lessons::illumination::{Change, STEPS};
    let lesson = include_str!("../../docs/lessons/illumination.md");
    let lesson = lesson.split_whitespace().collect::<Vec<_>>().join(" ");
    for step in STEPS {
        let scene = rasterlab::scene::preset(step.scene).unwrap();
        let name = format!("{}: {:?} → {:?}", step.scene, step.from, step.to);
        assert!(
            lesson.contains(step.says),
            "{name}: the lesson does not say {:?}",
            step.says
        );
        let before = object_pixels(&scene, step.from);
        let after = object_pixels(&scene, step.to);
        assert_eq!(before.len(), after.len(), "{name}: the object moved");
        assert!(before.len() > 3000, "{name}: {} pixels", before.len());
        let level = |p: &[u8; 3]| i32::from(*p.iter().max().unwrap());
        let spread = |p: &[u8; 3]| i32::from(*p.iter().max().unwrap() - *p.iter().min().unwrap());
        let pairs = || before.iter().zip(&after);
        let share_of = |n: usize| n as f64 / before.len() as f64;
        let (counted, share) = match step.change {
            Change::Flat => {
                assert!(
                    before.iter().all(|p| *p == before[0]),
                    "{name}: the first is not flat"
                );
                assert!(
                    after.iter().all(|p| *p == after[0]),
                    "{name}: the second is not flat"
                );
                continue;
            }
            Change::Dims { codes, share } => {
                let brighter = pairs().filter(|(a, b)| level(b) > level(a)).count();
                assert_eq!(brighter, 0, "{name}: {brighter} pixels brighter");
                let n = pairs()
                    .filter(|(a, b)| level(a) - level(b) > i32::from(codes))
                    .count();
                (share_of(n), share)
            }
            Change::Brightens { codes, share } => {
                let n = pairs()
                    .filter(|(a, b)| level(b) - level(a) > i32::from(codes))
                    .count();
                (share_of(n), share)
            }
            Change::Colours { codes, share } => {
                assert!(
                    before.iter().all(|p| spread(p) == 0),
                    "{name}: the first is not grey"
                );
                let n = after
                    .iter()
                    .filter(|p| spread(p) > i32::from(codes))
                    .count();
                (share_of(n), share)
            }
            Change::AddsWhite { codes, share } => {
                let darker = pairs().filter(|(a, b)| (0..3).any(|c| b[c] < a[c])).count();
                assert_eq!(darker, 0, "{name}: {darker} pixels darker");
                let white = |(a, b): (&[u8; 3], &[u8; 3])| {
                    (0..3).all(|c| {
                        a[c] == 255 || i32::from(b[c]) - i32::from(a[c]) > i32::from(codes)
                    })
                };
                (share_of(pairs().filter(|&p| white(p)).count()), share)
            }
            Change::Tints { codes, share } => {
                let tinted = |(a, b): (&[u8; 3], &[u8; 3])| {
                    let change = |c: usize| i32::from(b[c]) - i32::from(a[c]);
                    change(0) - change(2) > i32::from(codes)
                };
                (share_of(pairs().filter(|&p| tinted(p)).count()), share)
            }
        };
        println!(
            "{name}: {:.1}% of {} pixels (at least {:.1}%)",
            counted * 100.0,
            before.len(),
            share * 100.0
        );
        assert!(
            counted >= share,
            "{name}: {:.3} of the pixels, not {share}",
            counted
        );
    }
}
