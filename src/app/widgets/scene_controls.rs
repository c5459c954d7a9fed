//! Editors for a scene, shared by the Illumination and Shading lessons: presets, the scene file,
//! a material, a light, output and gamma, and the plan the renderer compiled.

use std::path::Path;

use egui::{RichText, Slider};

use crate::app::files::{self, Inbox, OpenField};
use crate::lessons::illumination::material_presets;
use crate::scene::{
    Camera, Light, LightKind, MAX_EXPONENT, Material, Output, Rgba, Scene, Shading, Shape, presets,
};
use crate::shade::mesh::BUILT_IN_ASSETS;
use crate::shade::render::Render;

/// The prepared scenes as buttons; returns the description of the one clicked.
pub fn presets_ui(ui: &mut egui::Ui, id: &str, scene: &mut Scene) -> Option<String> {
    let mut chosen = None;
    egui::CollapsingHeader::new("Prepared scenes")
        .id_salt(id)
        .default_open(true)
        .show(ui, |ui| {
            ui.horizontal_wrapped(|ui| {
                for (name, description, preset) in presets() {
                    let label = display_name(name);
                    if ui.button(&label).on_hover_text(description).clicked() {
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
/// was.
pub fn file_ui(
    ui: &mut egui::Ui,
    scene: &mut Scene,
    path_text: &mut String,
    message: &mut Option<Result<String, String>>,
    inbox: &Inbox,
) {
    inbox.collect_dropped(ui.ctx());
    ui.horizontal_wrapped(|ui| {
        let field = OpenField {
            label: "Scene file",
            button: "Load",
            accept: ".ron",
            hint: "A .ron scene file",
            width: 180.0,
        };
        if let Some(path) = files::open_ui(ui, inbox, path_text, &field) {
            *message = Some(take_loaded(scene, Scene::load(&path), &path));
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
    }
    match message {
        Some(Ok(text)) => {
            ui.label(text.as_str());
        }
        Some(Err(text)) => {
            ui.colored_label(ui.visuals().error_fg_color, text.as_str());
        }
        None => {}
    }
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
    ui.horizontal(|ui| {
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
            "({:.2}, {:.2}, {:.2})",
            colour[0], colour[1], colour[2]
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
    ui.horizontal(|ui| {
        let label = ui.label(name);
        ui.add(Slider::new(value, range).max_decimals(3))
            .labelled_by(label.id);
    });
}

/// A material: the notes' scalar coefficients, OpenGL's colours and the shininess.
pub fn material_ui(ui: &mut egui::Ui, material: &mut Material) {
    ui.horizontal_wrapped(|ui| {
        ui.label("Presets");
        for (name, preset) in material_presets() {
            if ui.button(name).clicked() {
                *material = preset;
            }
        }
    });
    coefficient_ui(ui, "k_i (intrinsic, #1)", &mut material.k_i, 0.0..=1.0);
    coefficient_ui(ui, "k_a (ambient)", &mut material.k_a, 0.0..=1.0);
    coefficient_ui(ui, "k_d (diffuse)", &mut material.k_d, 0.0..=1.0);
    coefficient_ui(ui, "k_s (specular)", &mut material.k_s, 0.0..=1.0);
    ui.horizontal(|ui| {
        let label = ui.label("Shininess σ (n)");
        ui.add(
            Slider::new(&mut material.shininess, 0.0..=MAX_EXPONENT.min(10_000.0))
                .logarithmic(true)
                .smallest_positive(0.1)
                .max_decimals(1),
        )
        .labelled_by(label.id);
    });
    colour_ui(ui, "Emission O_e", &mut material.emission);
    colour_ui(ui, "Ambient O_a", &mut material.ambient);
    colour_ui(ui, "Diffuse O_d", &mut material.diffuse);
    colour_ui(ui, "Specular O_s", &mut material.specular);
}

/// One light's fields; returns true when its Remove button was clicked.
pub fn light_ui(ui: &mut egui::Ui, index: usize, light: &mut Light) -> bool {
    let mut remove = false;
    ui.horizontal(|ui| {
        ui.checkbox(&mut light.enabled, format!("Light {index}"));
        ui.selectable_value(&mut light.kind, LightKind::Directional, "directional");
        ui.selectable_value(&mut light.kind, LightKind::Positional, "positional");
        remove = ui.button("Remove").clicked();
    });
    ui.horizontal(|ui| {
        let label = ui.label(match light.kind {
            LightKind::Directional => "Towards the light",
            LightKind::Positional => "Position",
        });
        for (axis, v) in ["x", "y", "z"].into_iter().zip(&mut light.position) {
            ui.add(
                egui::DragValue::new(v)
                    .speed(0.05)
                    .prefix(format!("{axis} ")),
            )
            .labelled_by(label.id);
        }
    });
    colour_ui(ui, "Ambient I_a", &mut light.ambient);
    colour_ui(ui, "Diffuse I_d", &mut light.diffuse);
    colour_ui(ui, "Specular I_s", &mut light.specular);
    if light.kind == LightKind::Positional {
        ui.horizontal(|ui| {
            let label = ui.label("Attenuation 1/(k_c + k_l d + k_q d²)");
            for (name, v) in [
                ("k_c", &mut light.k_c),
                ("k_l", &mut light.k_l),
                ("k_q", &mut light.k_q),
            ] {
                ui.add(
                    egui::DragValue::new(v)
                        .speed(0.01)
                        .range(0.0..=100.0)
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
            ui.horizontal(|ui| {
                let label = ui.label("Spot direction");
                for (axis, v) in ["x", "y", "z"].into_iter().zip(&mut light.spot_direction) {
                    ui.add(
                        egui::DragValue::new(v)
                            .speed(0.02)
                            .prefix(format!("{axis} ")),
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
    ui.horizontal(|ui| {
        ui.label("Output");
        ui.selectable_value(&mut scene.output, Output::Colour, "colour");
        ui.selectable_value(&mut scene.output, Output::Grey, "grey");
        let bilevel = matches!(scene.output, Output::Bilevel { .. });
        if ui.selectable_label(bilevel, "halftoned").clicked() && !bilevel {
            scene.output = Output::Bilevel { n: 4 };
        }
    });
    if let Output::Bilevel { n } = &mut scene.output {
        ui.horizontal(|ui| {
            let label = ui.label("Pattern size n");
            ui.add(Slider::new(n, 2..=8)).labelled_by(label.id);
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
    let c = &render.counters;
    ui.label(format!("Last frame: {}.", render.summary()));
    ui.label(format!(
        "Lighting evaluated {} times per face, {} per vertex, {} per pixel; {} depth tests.",
        c.face_lightings, c.vertex_lightings, c.pixel_lightings, c.depth_tests,
    ));
    if timings {
        ui.label(format!(
            "Rendered in {:.1} ms (in the background; the panel never waits for it).",
            render.elapsed.as_secs_f64() * 1e3
        ));
    }
}

/// Flat, Gouraud or Phong shading.
pub fn shading_ui(ui: &mut egui::Ui, shading: &mut Shading) {
    ui.horizontal(|ui| {
        ui.label("Shading");
        ui.selectable_value(shading, Shading::Flat, "flat");
        ui.selectable_value(shading, Shading::Gouraud, "Gouraud");
        ui.selectable_value(shading, Shading::Phong, "Phong");
    });
}

/// The object's mesh: a generated shape or an OBJ model (built in, or a file path).
pub fn shape_ui(ui: &mut egui::Ui, shape: &mut Shape) {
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
            ui.horizontal(|ui| {
                let label = ui.label("Tessellation (stacks, slices)");
                ui.add(egui::DragValue::new(stacks).range(2..=1024))
                    .labelled_by(label.id);
                ui.add(egui::DragValue::new(slices).range(3..=1024))
                    .labelled_by(label.id);
            });
        }
        Shape::Torus { rings, sides, .. } => {
            ui.horizontal(|ui| {
                let label = ui.label("Tessellation (rings, sides)");
                ui.add(egui::DragValue::new(rings).range(3..=1024))
                    .labelled_by(label.id);
                ui.add(egui::DragValue::new(sides).range(3..=1024))
                    .labelled_by(label.id);
            });
        }
        Shape::Obj { asset } => {
            ui.horizontal(|ui| {
                let label = ui.label("OBJ model (built-in name or file path)");
                ui.add(egui::TextEdit::singleline(asset).desired_width(160.0))
                    .labelled_by(label.id);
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
