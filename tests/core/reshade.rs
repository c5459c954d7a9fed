//! Lighting-only edits re-shade from the last full render's visibility buffer: the decision
//! is a function of the two scenes, and the re-shaded picture is the full render's, bit for
//! bit, for every preset and every lighting field.

use rasterlab::scene::{
    LightKind, Output, Overflow, Scene, Shading, SpecularModel, Technique, presets,
};
use rasterlab::shade::edit::{Redo, redo};
use rasterlab::shade::render::{Render, Rendering, render};

const W: u32 = 40;
const H: u32 = 30;

type Edit = (String, Box<dyn Fn(&mut Scene)>);

fn edit(name: impl Into<String>, f: impl Fn(&mut Scene) + 'static) -> Edit {
    (name.into(), Box::new(f))
}

/// One edit per lighting and output field of the scene, each object and each light.
fn lighting_edits(scene: &Scene) -> Vec<Edit> {
    let mut edits = vec![
        edit("global ambient", |s| {
            s.global_ambient = [0.5, 0.1, 0.3, 1.0]
        }),
        edit("local viewer", |s| s.local_viewer = !s.local_viewer),
        edit("clamp attenuation", |s| {
            s.clamp_attenuation = !s.clamp_attenuation
        }),
        edit("overflow", |s| {
            s.overflow = match s.overflow {
                Overflow::Clamp => Overflow::ScaleToMax,
                Overflow::ScaleToMax => Overflow::Clamp,
            }
        }),
        edit("gamma", |s| s.gamma = 2.2),
        edit("background", |s| s.background = [0.1, 0.4, 0.2]),
        edit("output grey", |s| s.output = Output::Grey),
        edit("output bilevel", |s| s.output = Output::Bilevel { n: 4 }),
        edit("output colour", |s| s.output = Output::Colour),
        edit("a light more", |s| {
            if s.lights.len() < rasterlab::scene::MAX_LIGHTS {
                s.lights.push(rasterlab::scene::Light::default());
            }
        }),
        edit("no lights", |s| s.lights.clear()),
    ];
    for shading in [Shading::Flat, Shading::Gouraud, Shading::Phong] {
        edits.push(edit(format!("{shading:?}"), move |s| s.shading = shading));
    }
    for t in Technique::ALL {
        edits.push(edit(format!("{t:?}"), move |s| s.technique = t));
    }
    for m in [
        SpecularModel::ByTechnique,
        SpecularModel::Phong,
        SpecularModel::BlinnPhong,
    ] {
        edits.push(edit(format!("{m:?}"), move |s| s.specular_model = m));
    }
    for o in 0..scene.objects.len() {
        let mut material = |name: &str, f: fn(&mut rasterlab::scene::Material)| {
            edits.push(edit(format!("object {o} {name}"), move |s| {
                f(&mut s.objects[o].material)
            }));
        };
        material("emission", |m| m.emission = [0.3, 0.0, 0.1, 1.0]);
        material("ambient", |m| m.ambient = [0.6, 0.2, 0.1, 1.0]);
        material("diffuse", |m| m.diffuse = [0.1, 0.9, 0.4, 1.0]);
        material("specular", |m| m.specular = [0.9, 0.9, 0.2, 1.0]);
        material("shininess", |m| m.shininess = 7.5);
        material("k_i", |m| m.k_i = 0.35);
        material("k_a", |m| m.k_a = 0.65);
        material("k_d", |m| m.k_d = 0.15);
        material("k_s", |m| m.k_s = 0.95);
    }
    for l in 0..scene.lights.len() {
        let mut light = |name: &str, f: fn(&mut rasterlab::scene::Light)| {
            // A chain of edits may have removed the light already.
            edits.push(edit(format!("light {l} {name}"), move |s| {
                if let Some(x) = s.lights.get_mut(l) {
                    f(x)
                }
            }));
        };
        light("enabled", |x| x.enabled = !x.enabled);
        light("kind", |x| {
            x.kind = match x.kind {
                LightKind::Directional => LightKind::Positional,
                LightKind::Positional => LightKind::Directional,
            }
        });
        light("position", |x| x.position = [1.5, 2.0, 3.0]);
        light("ambient", |x| x.ambient = [0.2, 0.3, 0.1, 1.0]);
        light("diffuse", |x| x.diffuse = [0.4, 0.8, 1.0, 1.0]);
        light("specular", |x| x.specular = [1.0, 0.5, 0.2, 1.0]);
        light("k_c", |x| x.k_c = 0.5);
        light("k_l", |x| x.k_l = 0.3);
        light("k_q", |x| x.k_q = 0.05);
        light("spot direction", |x| x.spot_direction = [0.2, -0.3, -1.0]);
        light("spot exponent", |x| x.spot_exponent = 12.0);
        light("spot cutoff", |x| x.spot_cutoff_deg = 25.0);
    }
    edits
}

/// One edit per field that moves what a pixel shows.
fn geometry_edits(scene: &Scene) -> Vec<Edit> {
    let mut edits = vec![
        edit("camera eye", |s| s.camera.eye[0] += 0.25),
        edit("camera fov", |s| s.camera.fov_y_deg *= 0.9),
        edit("camera near", |s| s.camera.near *= 0.5),
        edit("cull", |s| s.cull_back_faces = !s.cull_back_faces),
        edit("an object fewer", |s| {
            s.objects.pop();
        }),
    ];
    if !scene.objects.is_empty() {
        edits.push(edit("translate", |s| {
            s.objects[0].transform.translate[1] += 0.1
        }));
        edits.push(edit("rotate", |s| {
            s.objects[0].transform.rotate_deg[1] += 10.0
        }));
        edits.push(edit("scale", |s| s.objects[0].transform.scale[0] *= 1.2));
        edits.push(edit("normals", |s| {
            s.objects[0].normals = match s.objects[0].normals {
                rasterlab::scene::Normals::Mesh => rasterlab::scene::Normals::Averaged,
                rasterlab::scene::Normals::Averaged => rasterlab::scene::Normals::Mesh,
            }
        }));
        edits.push(edit("shape", |s| {
            s.objects[0].shape = rasterlab::scene::Shape::Cube
        }));
    }
    edits
}

fn assert_same_picture(a: &Render, b: &Render, what: &str) {
    assert!(a.pixmap.data() == b.pixmap.data(), "{what}: pixels differ");
    assert!(a.overflow == b.overflow, "{what}: overflow map differs");
}

#[test]
fn every_lighting_edit_of_every_preset_re_shades_to_the_full_render() {
    for (name, _, scene) in presets() {
        let first = render(&scene, W, H).unwrap();
        let mut changed = 0;
        for (what, f) in lighting_edits(&scene) {
            let mut edited = scene.clone();
            f(&mut edited);
            let what = format!("{name}: {what}");
            assert_eq!(redo(&scene, &edited), Redo::Reshade, "{what}");
            let reshaded = Rendering::new(edited.clone(), W, H)
                .reusing(&first)
                .run()
                .unwrap();
            assert!(reshaded.reshaded, "{what}");
            let c = &reshaded.counters;
            assert_eq!(
                (
                    c.vertices_transformed,
                    c.triangles_rasterized,
                    c.fragments,
                    c.depth_tests
                ),
                (0, 0, 0, 0),
                "{what}"
            );
            assert_same_picture(&reshaded, &render(&edited, W, H).unwrap(), &what);
            assert_eq!(
                reshaded.counters.pixels_shaded,
                first.visibility.as_ref().unwrap().covered() as u64,
                "{what}"
            );
            changed += usize::from(reshaded.pixmap.data() != first.pixmap.data());
        }
        assert!(
            changed > 10,
            "{name}: only {changed} edits changed the picture"
        );
    }
}

#[test]
fn a_chain_of_lighting_edits_keeps_re_shading_the_first_frame() {
    for (name, _, scene) in presets() {
        let mut last = render(&scene, W, H).unwrap();
        let mut current = scene.clone();
        for (what, f) in lighting_edits(&scene) {
            f(&mut current);
            let next = Rendering::new(current.clone(), W, H)
                .reusing(&last)
                .run()
                .unwrap();
            assert!(next.reshaded, "{name}: {what}");
            assert!(std::sync::Arc::ptr_eq(
                next.visibility.as_ref().unwrap(),
                last.visibility.as_ref().unwrap()
            ));
            assert_same_picture(
                &next,
                &render(&current, W, H).unwrap(),
                &format!("{name}: {what}"),
            );
            last = next;
        }
    }
}

/// After a Phong re-shade, every lighting edit of every preset taken from that re-shade: edits
/// of colours or the shininess re-light from its light factors, the others light in full, and
/// either way the pixels are a full render's.
#[test]
fn colour_and_shininess_edits_re_light_from_the_last_re_shade_s_factors() {
    let mut relit_edits = 0;
    for (name, _, scene) in presets() {
        let mut scene = scene;
        scene.shading = Shading::Phong;
        let first = render(&scene, W, H).unwrap();
        let mut warm = scene.clone();
        warm.global_ambient = [0.3, 0.2, 0.1, 1.0];
        let warm_render = Rendering::new(warm.clone(), W, H)
            .reusing(&first)
            .run()
            .unwrap();
        assert_eq!(
            warm_render.counters.pixels_relit, 0,
            "{name}: nothing to re-light from yet"
        );
        for (what, f) in lighting_edits(&warm) {
            let mut edited = warm.clone();
            f(&mut edited);
            let what = format!("{name}: {what}");
            let next = Rendering::new(edited.clone(), W, H)
                .reusing(&warm_render)
                .run()
                .unwrap();
            assert_same_picture(&next, &render(&edited, W, H).unwrap(), &what);
            if next.counters.pixels_relit > 0 {
                relit_edits += 1;
                assert_eq!(
                    next.counters.pixels_relit,
                    first.visibility.as_ref().unwrap().covered() as u64,
                    "{what}"
                );
                assert!(next.summary().starts_with("re-lit "), "{what}");
            }
        }
    }
    // Material and light colours and the shininess, over the presets that show something.
    assert!(relit_edits > 50, "only {relit_edits} edits re-lit");
}

#[test]
fn every_geometry_edit_renders_in_full() {
    for (name, _, scene) in presets() {
        let first = render(&scene, W, H).unwrap();
        for (what, f) in geometry_edits(&scene) {
            let mut edited = scene.clone();
            f(&mut edited);
            if edited == scene {
                continue;
            }
            let what = format!("{name}: {what}");
            assert_eq!(redo(&scene, &edited), Redo::Full, "{what}");
            let again = Rendering::new(edited.clone(), W, H)
                .reusing(&first)
                .run()
                .unwrap();
            assert!(!again.reshaded, "{what}");
            assert_same_picture(&again, &render(&edited, W, H).unwrap(), &what);
        }
        let resized = Rendering::new(scene.clone(), W + 1, H)
            .reusing(&first)
            .run()
            .unwrap();
        assert!(!resized.reshaded, "{name}: a new size renders in full");
    }
}

#[test]
fn a_refused_lighting_edit_is_refused_as_a_full_render_refuses_it() {
    let scene = presets().remove(0).2;
    let first = render(&scene, W, H).unwrap();
    let mut bad = scene.clone();
    bad.gamma = -1.0;
    assert_eq!(redo(&scene, &bad), Redo::Reshade);
    assert_eq!(
        Rendering::new(bad.clone(), W, H)
            .reusing(&first)
            .run()
            .unwrap_err()
            .to_string(),
        render(&bad, W, H).unwrap_err().to_string()
    );
}

#[test]
fn the_probe_reads_the_visibility_buffer_as_a_fresh_probe_finds_it() {
    for (name, _, scene) in presets() {
        let r = render(&scene, W, H).unwrap();
        for (x, y) in [(W / 2, H / 2), (W / 3, H / 2), (W / 2, H / 3), (1, 1)] {
            let pixel = glam::IVec2::new(x as i32, y as i32);
            let fresh = rasterlab::shade::probe::probe(&scene, W, H, pixel);
            let seen = r.visibility.as_ref().unwrap().at(pixel);
            assert_eq!(
                seen.map(|(object, _)| object),
                fresh.as_ref().map(|p| p.object)
            );
            if let Some((_, depth)) = seen {
                assert!((-1.0..=1.0).contains(&depth), "{name}: NDC depth {depth}");
            }
            assert_eq!(r.probe(pixel), fresh, "{name} at {pixel}");
        }
    }
}

#[test]
fn a_render_filling_a_replaced_frame_s_buffers_is_the_same_render() {
    let run = |task: &mut Rendering| rasterlab::work::run(task, |_| true).unwrap().unwrap();
    let scenes: Vec<Scene> = presets().into_iter().map(|(_, _, s)| s).collect();
    let mut spare = None;
    for (i, scene) in scenes.iter().enumerate() {
        // The spare is the previous preset's frame: other triangles, other colours.
        let mut task = Rendering::new(scene.clone(), W, H);
        if let Some(s) = spare.take() {
            task = task.recycling(s);
        }
        let recycled = run(&mut task);
        assert_same_picture(
            &recycled,
            &render(scene, W, H).unwrap(),
            &format!("preset {i}"),
        );
        let mut lit = scene.clone();
        lit.background = [0.3, 0.2, 0.1];
        let reshaded = run(&mut Rendering::new(lit.clone(), W, H)
            .reusing(&recycled)
            .recycling(recycled.clone()));
        assert!(reshaded.reshaded);
        assert_same_picture(
            &reshaded,
            &render(&lit, W, H).unwrap(),
            &format!("preset {i} lit"),
        );
        spare = Some(recycled);
    }
}
