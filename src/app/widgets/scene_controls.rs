//! Editors for a scene, shared by the Illumination and Shading lessons: presets, the scene file,
//! a material, a light, output and gamma, and the plan the renderer compiled.

use crate::app::widgets::hint::Hint;
use std::path::Path;

use egui::RichText;

use crate::app::files::{self, Inbox, OpenField};
use crate::app::widgets::field;
use crate::app::widgets::layout::{labelled, section_title};
use crate::budget::largest_count;
use crate::lessons::illumination::material_presets;
use crate::num;
use crate::scene::{
    ATTENUATION_RANGE, COEFFICIENT_RANGE, Camera, Light, LightKind, MAX_EXPONENT, MAX_TESSELLATION,
    Material, MaterialInput, Output, Rgba, Scene, Shading, Shape, Technique, presets,
};
use crate::shade::mesh::BUILT_IN_ASSETS;
use crate::shade::plan::{Precision, Stage};
use crate::shade::render::Render;
use crate::space::COORDINATE_RANGE;

/// The prepared scenes as buttons; returns the description of the one clicked.
pub fn presets_ui(ui: &mut egui::Ui, id: &str, scene: &mut Scene) -> Option<String> {
    let mut chosen = None;
    egui::CollapsingHeader::new(section_title(ui, "Prepared scenes"))
        .id_salt(id)
        .default_open(true)
        .show(ui, |ui| {
            ui.horizontal_wrapped(|ui| {
                for (name, description, preset) in presets() {
                    let label = display_name(name);
                    if ui.button(&label).hint(description).clicked() {
                        *scene = preset;
                        chosen = Some(format!("{label}: {description}"));
                    }
                }
            });
        });
    chosen
}

/// A preset's file name as a button label: "gouraud_misses" → "Gouraud misses".
fn display_name(name: &str) -> String {
    let spaced = name.replace('_', " ");
    let mut chars = spaced.chars();
    match chars.next() {
        Some(first) => first.to_uppercase().chain(chars).collect(),
        None => spaced,
    }
}

/// Load and save the scene as a RON file (by path on the desktop; in a browser through its file
/// picker and as a download), or drop one on the window; a refused file leaves the scene as it
/// was. Returns whether a loaded file replaced the scene.
pub fn file_ui(
    ui: &mut egui::Ui,
    scene: &mut Scene,
    path_text: &mut String,
    message: &mut Option<Result<String, String>>,
    inbox: &Inbox,
) -> bool {
    inbox.collect_dropped(ui.ctx());
    let mut replaced = false;
    ui.horizontal_wrapped(|ui| {
        let field = OpenField {
            label: "Scene file",
            button: "Load",
            accept: ".ron",
            hint: "A .ron scene file",
            width: 180.0,
        };
        if let Some(path) = files::open_ui(ui, inbox, path_text, &field) {
            let loaded = take_loaded(scene, Scene::load(&path), &path);
            replaced |= loaded.is_ok();
            *message = Some(loaded);
        }
        if ui.button("Save").clicked() {
            let name = path_text.trim();
            // A browser downloads the scene under the name it was loaded from, if any.
            let name = if name.is_empty() && !files::PATHS {
                "scene.ron"
            } else {
                name
            };
            let ron = scene.to_ron();
            *message = Some(files::save(Path::new(name), ron.as_bytes(), "text/plain"));
        }
    });
    for file in inbox.take() {
        *message = Some(file.and_then(|file| {
            *path_text = file.path.display().to_string();
            let loaded = Scene::from_ron_bytes(&file.bytes, &file.path);
            take_loaded(scene, loaded, &file.path)
        }));
        replaced |= matches!(message, Some(Ok(_)));
    }
    super::outcome_ui(ui, message.as_ref());
    replaced
}

/// Replaces `scene` with a loaded one, or says why it was refused.
fn take_loaded(
    scene: &mut Scene,
    loaded: Result<Scene, crate::Error>,
    path: &Path,
) -> Result<String, String> {
    let loaded = loaded.map_err(|e| e.to_string())?;
    *scene = loaded;
    Ok(format!("Loaded {}", path.display()))
}

/// A colour of the scene (linear RGB, alpha kept) with a picker and its numbers.
fn colour_ui(ui: &mut egui::Ui, name: &str, colour: &mut Rgba) {
    ui.horizontal_wrapped(|ui| {
        let label = ui.label(name);
        let mut rgb = [colour[0], colour[1], colour[2]].map(|c| c.clamp(0.0, 1.0) as f32);
        let response = egui::color_picker::color_edit_button_rgb(ui, &mut rgb);
        let response = response.labelled_by(label.id);
        if response.changed() {
            for (c, v) in colour.iter_mut().zip(rgb) {
                *c = f64::from(v);
            }
        }
        ui.monospace(format!(
            "({}, {}, {})",
            num::kept(colour[0], 2),
            num::kept(colour[1], 2),
            num::kept(colour[2], 2)
        ));
    });
}

/// A slider row labelled `name` for a coefficient.
fn coefficient_ui(
    ui: &mut egui::Ui,
    name: &str,
    value: &mut f64,
    range: std::ops::RangeInclusive<f64>,
) {
    ui.horizontal_wrapped(|ui| {
        labelled(ui, name, field::slider(value, range).name(name));
    });
}

/// A material: the notes' scalar coefficients, OpenGL's colours and the shininess.
pub fn material_ui(ui: &mut egui::Ui, technique: Technique, material: &mut Material) {
    ui.horizontal_wrapped(|ui| {
        ui.label("Presets");
        for (name, preset) in material_presets() {
            if ui.button(name).clicked() {
                *material = preset;
            }
        }
    });
    // Each control acts only where the technique reads its field; elsewhere it is shown
    // disabled, saying so, instead of silently doing nothing.
    let reads = |ui: &mut egui::Ui, input: MaterialInput, add: &mut dyn FnMut(&mut egui::Ui)| {
        let read = technique.reads(input);
        ui.add_enabled_ui(read, |ui| add(ui))
            .response
            .on_disabled_hover_text(format!(
                "{} does not use this field: {}",
                technique.label(),
                if technique == Technique::OpenGl {
                    "OpenGL takes the material colours O_e, O_a, O_d, O_s"
                } else {
                    "the notes' techniques add it one by one, #1 to #7"
                }
            ));
    };
    let coefficients: [(&str, MaterialInput, &mut f64); 4] = [
        ("k_i (intrinsic, #1)", MaterialInput::Ki, &mut material.k_i),
        ("k_a (ambient)", MaterialInput::Ka, &mut material.k_a),
        ("k_d (diffuse)", MaterialInput::Kd, &mut material.k_d),
        ("k_s (specular)", MaterialInput::Ks, &mut material.k_s),
    ];
    for (name, input, value) in coefficients {
        reads(ui, input, &mut |ui| {
            coefficient_ui(ui, name, value, COEFFICIENT_RANGE)
        });
    }
    reads(ui, MaterialInput::Shininess, &mut |ui| {
        ui.horizontal_wrapped(|ui| {
            let label = ui.label("Shininess σ (n)");
            // Four decades (1 to 10⁴, and 0 at the far left) on a long track, up to 55 points
            // per decade, so a drag moves σ smoothly instead of jumping to 0 (as much of it as
            // the row has room for).
            ui.spacing_mut().slider_width = 220.0;
            ui.add(
                field::slider(&mut material.shininess, 0.0..=MAX_EXPONENT.min(10_000.0))
                    .logarithmic(1.0)
                    .decimals(1)
                    .name("σ"),
            )
            .labelled_by(label.id);
        });
    });
    let colours: [(&str, MaterialInput, &mut Rgba); 4] = [
        (
            "Emission O_e",
            MaterialInput::Emission,
            &mut material.emission,
        ),
        ("Ambient O_a", MaterialInput::Ambient, &mut material.ambient),
        ("Diffuse O_d", MaterialInput::Diffuse, &mut material.diffuse),
        (
            "Specular O_s",
            MaterialInput::Specular,
            &mut material.specular,
        ),
    ];
    for (name, input, colour) in colours {
        reads(ui, input, &mut |ui| colour_ui(ui, name, colour));
    }
}

/// One light's fields; returns true when its Remove button was clicked.
pub fn light_ui(ui: &mut egui::Ui, index: usize, light: &mut Light) -> bool {
    let mut remove = false;
    ui.horizontal_wrapped(|ui| {
        ui.checkbox(&mut light.enabled, format!("Light {index}"));
        ui.selectable_value(&mut light.kind, LightKind::Directional, "directional");
        ui.selectable_value(&mut light.kind, LightKind::Positional, "positional");
        remove = ui.button("Remove").clicked();
    });
    ui.horizontal_wrapped(|ui| {
        let label = ui.label(match light.kind {
            LightKind::Directional => "Towards the light",
            LightKind::Positional => "Position",
        });
        for (axis, v) in ["x", "y", "z"].into_iter().zip(&mut light.position) {
            ui.add(
                field::drag(v, COORDINATE_RANGE)
                    .prefix(format!("{axis} "))
                    .name(format!("light {index} {axis}")),
            )
            .labelled_by(label.id);
        }
    });
    colour_ui(ui, "Ambient I_a", &mut light.ambient);
    colour_ui(ui, "Diffuse I_d", &mut light.diffuse);
    colour_ui(ui, "Specular I_s", &mut light.specular);
    if light.kind == LightKind::Positional {
        ui.horizontal_wrapped(|ui| {
            let label = ui.label("Attenuation 1/(k_c + k_l d + k_q d²)");
            for (name, v) in [
                ("k_c", &mut light.k_c),
                ("k_l", &mut light.k_l),
                ("k_q", &mut light.k_q),
            ] {
                ui.add(
                    field::drag(v, ATTENUATION_RANGE)
                        .speed(0.01)
                        .prefix(format!("{name} ")),
                )
                .labelled_by(label.id);
            }
        });
        coefficient_ui(
            ui,
            "Spot cutoff (180 = none)",
            &mut light.spot_cutoff_deg,
            0.0..=180.0,
        );
        if light.spot_cutoff_deg < 180.0 {
            light.spot_cutoff_deg = light.spot_cutoff_deg.min(90.0);
            coefficient_ui(ui, "Spot exponent e", &mut light.spot_exponent, 0.0..=128.0);
            ui.horizontal_wrapped(|ui| {
                let label = ui.label("Spot direction");
                for (axis, v) in ["x", "y", "z"].into_iter().zip(&mut light.spot_direction) {
                    ui.add(
                        field::drag(v, COORDINATE_RANGE)
                            .speed(0.02)
                            .prefix(format!("{axis} "))
                            .name(format!("spot direction {axis}")),
                    )
                    .labelled_by(label.id);
                }
            });
        }
    }
    remove
}

/// Output (colour, grey, halftoned) and display gamma.
pub fn output_ui(ui: &mut egui::Ui, scene: &mut Scene) {
    ui.horizontal_wrapped(|ui| {
        ui.label("Output");
        ui.selectable_value(&mut scene.output, Output::Colour, "colour");
        ui.selectable_value(&mut scene.output, Output::Grey, "grey");
        let bilevel = matches!(scene.output, Output::Bilevel { .. });
        if ui.selectable_label(bilevel, "halftoned").clicked() && !bilevel {
            scene.output = Output::Bilevel { n: 4 };
        }
    });
    if let Output::Bilevel { n } = &mut scene.output {
        ui.horizontal_wrapped(|ui| {
            labelled(
                ui,
                "Pattern size n",
                field::slider(n, crate::achromatic::halftone::N_RANGE).name("n"),
            );
        });
    }
    coefficient_ui(ui, "Display gamma γ", &mut scene.gamma, 0.5..=3.0);
}

/// What the renderer ran for the last picture: its stages, each light's terms, the counters
/// that prove the skipped work did not run, and the time.
pub fn plan_ui(ui: &mut egui::Ui, render: &Render, timings: bool) {
    ui.label(RichText::new("The plan: only what the scene calls for").strong());
    ui.label(format!("Stages run: {}", render.plan.stages().join(" → ")));
    for light in &render.plan.lights {
        let terms = light.terms.names();
        ui.label(format!(
            "Light {}: {}",
            light.index,
            if terms.is_empty() {
                "nothing to evaluate".to_owned()
            } else {
                terms.join(", ")
            }
        ));
    }
    if render.plan.runs(Stage::LightPerPixel) {
        ui.label(match render.plan.precision {
            Precision::Lanes => {
                "Per-pixel lighting: f32, 8 pixels at a time (within one 8-bit level of the f64 \
                 reference; Cost of accuracy times both)."
            }
            Precision::Reference => "Per-pixel lighting: f64, the reference.",
        });
    } else if render.plan.runs(Stage::InterpolateColours) {
        ui.label(match render.plan.precision {
            Precision::Lanes => {
                "Colour interpolation: f32, 8 pixels at a time (within one 8-bit level of the \
                 f64 reference; Cost of accuracy times both)."
            }
            Precision::Reference => "Colour interpolation: f64, the reference.",
        });
    }
    let c = &render.counters;
    ui.label(format!("Last frame: {}.", render.summary()));
    ui.label(format!(
        "Lighting evaluated {} times per face, {} per vertex, {} per pixel; {} depth tests.",
        c.face_lightings, c.vertex_lightings, c.pixel_lightings, c.depth_tests,
    ));
    if timings {
        ui.label(format!(
            "Rendered in {} ms (in the background; the panel waits at most 10 ms for it).",
            num::kept(render.elapsed.as_secs_f64() * 1e3, 1)
        ));
    }
}

/// Says, when a tessellation field stops short of [`MAX_TESSELLATION`], that the work budget
/// stops it.
fn budget_note_ui(ui: &mut egui::Ui, most: u32) {
    if most < MAX_TESSELLATION {
        ui.weak(format!(
            "The fields stop where the scene would pass {} triangles, the work budget.",
            num::count(crate::budget::MAX_TRIANGLES)
        ));
    }
}

/// Flat, Gouraud or Phong shading.
pub fn shading_ui(ui: &mut egui::Ui, shading: &mut Shading) {
    ui.horizontal_wrapped(|ui| {
        ui.label("Shading");
        ui.selectable_value(shading, Shading::Flat, "flat");
        ui.selectable_value(shading, Shading::Gouraud, "Gouraud");
        ui.selectable_value(shading, Shading::Phong, "Phong");
    });
}

/// The object's mesh: a generated shape or an OBJ model (built in, or a file path); `room` is
/// the most triangles it may have within the work budget ([`crate::budget`]), where the
/// tessellation fields stop.
pub fn shape_ui(ui: &mut egui::Ui, shape: &mut Shape, room: u64) {
    ui.horizontal_wrapped(|ui| {
        ui.label("Shape");
        let sphere = matches!(shape, Shape::Sphere { .. });
        if ui.selectable_label(sphere, "sphere").clicked() && !sphere {
            *shape = Shape::default();
        }
        ui.selectable_value(shape, Shape::Cube, "cube");
        let torus = matches!(shape, Shape::Torus { .. });
        if ui.selectable_label(torus, "torus").clicked() && !torus {
            *shape = Shape::Torus {
                major: 1.0,
                minor: 0.4,
                rings: 48,
                sides: 24,
            };
        }
        ui.selectable_value(shape, Shape::Plane, "plane");
        for (name, _) in BUILT_IN_ASSETS {
            let this = Shape::Obj {
                asset: name.to_owned(),
            };
            ui.selectable_value(shape, this, name);
        }
    });
    match shape {
        Shape::Sphere { stacks, slices } => {
            let (a, b) = (u64::from(*stacks), u64::from(*slices));
            let most_stacks = largest_count(room, 2, |n| 2 * b * (u64::from(n) - 1));
            let most_slices = largest_count(room, 3, |n| 2 * u64::from(n) * (a - 1));
            ui.horizontal_wrapped(|ui| {
                let label = ui.label("Tessellation (stacks, slices)");
                ui.add(field::drag(stacks, 2..=most_stacks).name("stacks"))
                    .labelled_by(label.id);
                ui.add(field::drag(slices, 3..=most_slices).name("slices"))
                    .labelled_by(label.id);
            });
            budget_note_ui(ui, most_stacks.min(most_slices));
        }
        Shape::Torus { rings, sides, .. } => {
            let (a, b) = (u64::from(*rings), u64::from(*sides));
            let most_rings = largest_count(room, 3, |n| 2 * u64::from(n) * b);
            let most_sides = largest_count(room, 3, |n| 2 * a * u64::from(n));
            ui.horizontal_wrapped(|ui| {
                let label = ui.label("Tessellation (rings, sides)");
                ui.add(field::drag(rings, 3..=most_rings).name("rings"))
                    .labelled_by(label.id);
                ui.add(field::drag(sides, 3..=most_sides).name("sides"))
                    .labelled_by(label.id);
            });
            budget_note_ui(ui, most_rings.min(most_sides));
        }
        Shape::Obj { asset } => {
            ui.horizontal_wrapped(|ui| {
                labelled(
                    ui,
                    "OBJ model (built-in name or file path)",
                    egui::TextEdit::singleline(asset).desired_width(160.0),
                );
            });
        }
        Shape::Cube | Shape::Plane => {}
    }
}

/// Turns the eye about the target by a drag of `delta` points (yaw about the up axis, pitch
/// toward it), keeping its distance; the pitch stops short of the poles so `up` stays valid.
pub fn orbit(camera: &mut Camera, delta: egui::Vec2) {
    use glam::DVec3;
    let target = DVec3::from(camera.target);
    let offset = DVec3::from(camera.eye) - target;
    let distance = offset.length();
    if !(distance.is_finite() && distance > 0.0) {
        return;
    }
    let yaw = offset.x.atan2(offset.z) - f64::from(delta.x) * 0.01;
    let pitch = ((offset.y / distance).clamp(-1.0, 1.0).asin() + f64::from(delta.y) * 0.01)
        .clamp(-1.45, 1.45);
    let direction = DVec3::new(
        yaw.sin() * pitch.cos(),
        pitch.sin(),
        yaw.cos() * pitch.cos(),
    );
    camera.eye = (target + direction * distance).to_array();
    camera.up = [0.0, 1.0, 0.0];
}
