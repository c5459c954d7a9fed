//! The scene renderer on the anchor scene of `../shared/bench/llvmpipe` (copied into
//! `benches/anchor/`, so nothing outside the repository is read): a lit UV sphere, flat,
//! Gouraud and Phong shading, 512² and 1024², S = 72 and 100 segments. Prints, per row, the
//! median and the minimum of back-to-back frames in milliseconds, the figures
//! `render_anchor.py` prints for llvmpipe, so the two can be run one after the other and
//! compared as ratios (docs/performance.md).
//!
//! Rows: `full` is a whole frame as the app renders one after a geometry edit (meshes from the
//! view's cache, the replaced frame's buffers filled again); `fresh meshes` is `render`, which
//! builds the sphere and allocates every buffer again, as every frame did before; `re-shade`
//! is a lighting edit (the first light's diffuse) re-shaded from the last frame's visibility
//! buffer, as the app does it; `re-light` (Phong) is the next such edit, re-lit from the light
//! factors that re-shade kept. Then the plan against the all-stages path on `phong_sphere`.
//!
//! `cargo bench --no-default-features --bench render [-- FILTER]`; `RASTERLAB_FRAMES` sets
//! the frames per row (default 30). Under `cargo test` each row renders once.

use std::hint::black_box;
use std::time::Instant;

use rasterlab::scene::{LightKind, Normals, Scene, Shading, preset};
use rasterlab::shade::mesh::{Mesh, MeshCache};
use rasterlab::shade::render::{Render, Rendering, render};

const ANCHOR: [(&str, &str); 6] = [
    ("flat S=72", include_str!("anchor/flat_S72.ron")),
    ("flat S=100", include_str!("anchor/flat_S100.ron")),
    ("gouraud S=72", include_str!("anchor/gouraud_S72.ron")),
    ("gouraud S=100", include_str!("anchor/gouraud_S100.ron")),
    ("phong S=72", include_str!("anchor/phong_S72.ron")),
    ("phong S=100", include_str!("anchor/phong_S100.ron")),
];

/// `RASTERLAB_FRAMES`, by default 30.
fn frames_per_row() -> usize {
    std::env::var("RASTERLAB_FRAMES")
        .ok()
        .and_then(|f| f.parse().ok())
        .unwrap_or(30)
        .max(1)
}

/// Median and minimum milliseconds of `frames` calls of `f` after `warm_up` calls.
fn time(warm_up: usize, frames: usize, mut f: impl FnMut()) -> (f64, f64) {
    for _ in 0..warm_up {
        f();
    }
    let mut ms: Vec<f64> = (0..frames)
        .map(|_| {
            let start = Instant::now();
            f();
            start.elapsed().as_secs_f64() * 1e3
        })
        .collect();
    ms.sort_by(f64::total_cmp);
    (ms[ms.len() / 2], ms[0])
}

/// A full frame as the app renders one: meshes from the cache, the replaced frame's buffers
/// filled again.
fn full(scene: &Scene, size: u32, meshes: &MeshCache, spare: Option<Render>) -> Render {
    let mut task = Rendering::new(scene.clone(), size, size).with_meshes(meshes);
    if let Some(spare) = spare {
        task = task.recycling(spare);
    }
    match rasterlab::work::run(&mut task, |_| true) {
        Some(Ok(r)) => r,
        _ => panic!("the anchor scene renders"),
    }
}

fn main() {
    let filter = std::env::args()
        .skip(1)
        .find(|a| !a.starts_with('-'))
        .unwrap_or_default();
    // Under `cargo test` (no `--bench`) every row renders once, untimed in effect: the rows
    // are exercised without spending the test run's time on them.
    let bench = std::env::args().any(|a| a == "--bench");
    let (warm_up, frames) = match bench {
        true => (3, frames_per_row()),
        false => (0, 1),
    };
    let row = |name: String, f: &mut dyn FnMut()| {
        if name.contains(&filter) {
            let (median, min) = time(warm_up, frames, f);
            println!("| {name} | {median:.2} | {min:.2} |");
        }
    };
    println!("| row | median ms | min ms |\n| --- | --- | --- |");
    for (name, text) in ANCHOR {
        let scene = Scene::from_ron(text).expect("an anchor scene parses");
        let mut lit = scene.clone();
        lit.lights[0].diffuse = [0.5, 0.7, 0.9, 1.0];
        for size in [512u32, 1024] {
            let meshes = MeshCache::default();
            let mut spare = None;
            row(format!("{name} {size}² full"), &mut || {
                spare = Some(black_box(full(&scene, size, &meshes, spare.take())));
            });
            row(format!("{name} {size}² fresh meshes"), &mut || {
                black_box(render(&scene, size, size).ok());
            });
            let reshade = format!("{name} {size}² re-shade");
            if reshade.contains(&filter) {
                let last = full(&scene, size, &meshes, None);
                let mut spare: Option<Render> = None;
                row(reshade, &mut || {
                    let mut task = Rendering::new(lit.clone(), size, size).reusing(&last);
                    if let Some(spare) = spare.take() {
                        task = task.recycling(spare);
                    }
                    spare = rasterlab::work::run(&mut task, |_| true).and_then(Result::ok);
                    black_box(&spare);
                });
            }
            // The second edit of a drag: re-lit from the first re-shade's light factors (Phong).
            let relight = format!("{name} {size}² re-light");
            if relight.contains(&filter) && scene.shading == Shading::Phong {
                let first = full(&scene, size, &meshes, None);
                let mut task = Rendering::new(lit.clone(), size, size).reusing(&first);
                let Some(Ok(kept)) = rasterlab::work::run(&mut task, |_| true) else {
                    panic!("the anchor scene re-shades");
                };
                let mut brighter = lit.clone();
                brighter.lights[0].diffuse = [0.6, 0.8, 1.0, 1.0];
                row(relight, &mut || {
                    let mut task = Rendering::new(brighter.clone(), size, size).reusing(&kept);
                    black_box(rasterlab::work::run(&mut task, |_| true));
                });
            }
        }
    }
    let shapes = [(36, 72), (50, 100)].map(|(stacks, slices)| {
        (
            format!("S={slices} sphere"),
            rasterlab::scene::Shape::Sphere { stacks, slices },
        )
    });
    let teapot = rasterlab::scene::Shape::Obj {
        asset: "teapot".into(),
    };
    for (name, shape) in shapes.into_iter().chain([("teapot (OBJ)".into(), teapot)]) {
        row(format!("building the {name}'s mesh"), &mut || {
            black_box(Mesh::for_shape(&shape, Normals::Mesh).ok());
        });
        let cache = MeshCache::default();
        row(format!("the {name}'s mesh from the cache"), &mut || {
            black_box(cache.mesh(&shape, Normals::Mesh).ok());
        });
    }
    let sphere = preset("phong_sphere").unwrap_or_default();
    let mut matte = sphere.clone();
    matte.objects[0].material.specular = [0.0, 0.0, 0.0, 1.0];
    for light in &mut matte.lights {
        light.kind = LightKind::Directional;
    }
    let mut gouraud = sphere.clone();
    gouraud.shading = Shading::Gouraud;
    let mut flat = sphere.clone();
    flat.shading = Shading::Flat;
    for (name, scene) in [
        ("phong sphere", sphere),
        ("matte, directional", matte),
        ("gouraud", gouraud),
        ("flat", flat),
    ] {
        row(format!("{name} 512²: plan"), &mut || {
            black_box(render(&scene, 512, 512).ok());
        });
        row(format!("{name} 512²: all stages"), &mut || {
            black_box(
                Rendering::new(scene.clone(), 512, 512)
                    .all_stages()
                    .run()
                    .ok(),
            );
        });
    }
}
