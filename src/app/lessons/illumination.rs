//! The Illumination lesson's panels (§5.3–5.4): the notes' techniques #1–#7 and the OpenGL
//! equation with the current numbers substituted, every coefficient and colour of the material
//! and the lights, the plan the renderer compiled, a click probe that draws N, L, V, R and H
//! (Figure 7) and takes the colour apart term by term, Phong (R·V) versus Blinn–Phong (N·H) side
//! by side, and the clamp versus scale-to-max overflow view.

use crate::app::widgets::exercise::exercise_ui;
use crate::app::widgets::hint::{Hint, press};
use egui::{Color32, Key, Pos2, RichText, Stroke, Vec2};
use glam::{DMat4, DVec2, IVec2};
use tiny_skia::Pixmap;

use super::{Lesson, LessonEnv, Linked, snapshot_undo};
use crate::app::files::Inbox;
use crate::app::history::History;
use crate::app::scene_view::SceneView;
use crate::app::widgets::canvas::CanvasArea;
use crate::app::widgets::explanation::{explanation_text, explanation_ui};
use crate::app::widgets::field;
use crate::app::widgets::handles::{self, pixel_text};
use crate::app::widgets::layout::{errata_ui, labelled, reasoning_ui, section_title};
use crate::app::widgets::scene_controls::{
    file_ui, light_ui, material_ui, orbit, output_ui, plan_ui, presets_ui, shading_ui, shape_ui,
};
use crate::budget::{MAX_TRIANGLES, shape_triangles};
use crate::lessons::explain::Explanation;
use crate::lessons::explain::lighting::{PointLighting, lighting_at_point};
use crate::lessons::illumination::{
    ATTENUATION, ERRATA, HIGHLIGHT_COLOUR, IlluminationLesson, LAMBERT, SHININESS, light_presets,
};
use crate::lessons::registry::LessonId;
use crate::num;
use crate::scene::{Overflow, Scene, Shading, SpecularModel, Technique};
use crate::shade::lighting::{EyeLight, rgb};
use crate::shade::mesh::MeshCache;
use crate::shade::probe::Probe;

/// What the Illumination lesson saves between runs: the lesson state (the same fields as
/// before the state moved into the core, so saved state still loads).
pub type IlluminationSaved = IlluminationLesson;

/// A clicked pixel, what the probe found there, and the scene and size it was taken at.
type Probed = (IVec2, Option<Probe>, (Scene, u32, u32));

/// The Illumination lesson in the app.
pub struct IlluminationUi {
    /// The lesson state the panels edit.
    pub lesson: IlluminationLesson,
    /// The object whose material the panel edits.
    object: usize,
    history: History<Scene>,
    views: [SceneView; 2],
    /// The clicked pixel and what the probe found there, for the scene and size it was taken at.
    probe: Option<Probed>,
    /// Where the picture was clicked, from its centre in units of half its height: the camera
    /// keeps its vertical field of view, so this names the same ray, and the probe stays on the
    /// same spot of the object, when the canvas changes size or shape (presentation mode, a
    /// resized window).
    clicked: Option<DVec2>,
    path_text: String,
    file_message: Option<Result<String, String>>,
    /// Scene files picked in a browser or dropped on the window.
    scene_files: Inbox,
    note: Option<String>,
}

impl IlluminationUi {
    /// The lesson as saved.
    pub fn from_saved(saved: IlluminationSaved) -> IlluminationUi {
        let meshes = MeshCache::default();
        IlluminationUi {
            history: History::new(saved.scene.clone()),
            lesson: saved,
            object: 0,
            views: [
                SceneView::new("illumination", &meshes),
                SceneView::new("illumination-other", &meshes),
            ],
            probe: None,
            clicked: None,
            path_text: String::new(),
            file_message: None,
            scene_files: Inbox::default(),
            note: None,
        }
    }

    /// What to save.
    pub fn saved(&self) -> IlluminationSaved {
        self.lesson.clone()
    }

    /// The main preview's last finished render (for tests).
    pub fn shown_render(&self) -> Option<&crate::shade::render::Render> {
        self.views[0].shown.as_ref().map(|s| &s.render)
    }

    /// Whether a render is under way (for tests).
    pub fn rendering(&self) -> bool {
        self.views.iter().any(SceneView::busy)
    }

    /// The other specular model, with the shininess matched so the highlight has about the same
    /// size: (N·H)^(4n) ≈ (R·V)^n near the highlight, since the angle to H is half the angle
    /// between R and V.
    fn other_model(&self) -> Scene {
        let mut other = self.lesson.scene.clone();
        let (model, factor) = match self
            .lesson
            .scene
            .specular_model
            .for_technique(self.lesson.scene.technique)
        {
            SpecularModel::BlinnPhong => (SpecularModel::Phong, 0.25),
            _ => (SpecularModel::BlinnPhong, 4.0),
        };
        other.specular_model = model;
        for o in &mut other.objects {
            o.material.shininess = (o.material.shininess * factor).min(crate::scene::MAX_EXPONENT);
        }
        other
    }

    fn technique_ui(&mut self, ui: &mut egui::Ui) {
        ui.horizontal_wrapped(|ui| {
            for technique in Technique::ALL {
                ui.selectable_value(
                    &mut self.lesson.scene.technique,
                    technique,
                    technique.label(),
                );
            }
        });
        match &self.probe {
            Some((_, Some(p), (scene, _, _))) => {
                ui.label("At the point picked on the picture:");
                explanation_ui(ui, &point_explanation(scene, p), false);
            }
            _ => {
                let t = self.lesson.scene.technique;
                ui.label(RichText::new(t.formula(self.lesson.scene.specular_model)).monospace());
                ui.label(format!(
                    "To see this formula with the numbers of a point, {} it on the picture; \
                     drag the picture to turn the camera.",
                    press(ui.ctx())
                ));
            }
        }
        reasoning_ui(ui, &LAMBERT, |_| {});
        reasoning_ui(ui, &HIGHLIGHT_COLOUR, |_| {});
        shading_ui(ui, &mut self.lesson.scene.shading);
        ui.label(
            RichText::new(crate::lessons::illumination::where_evaluated(
                &self.lesson.scene,
            ))
            .small(),
        );
        ui.horizontal_wrapped(|ui| {
            ui.label("Specular model");
            ui.selectable_value(
                &mut self.lesson.scene.specular_model,
                SpecularModel::ByTechnique,
                "as written (R·V in #6, #7; N·H in OpenGL)",
            );
            ui.selectable_value(
                &mut self.lesson.scene.specular_model,
                SpecularModel::Phong,
                "Phong (R·V)ⁿ",
            );
            ui.selectable_value(
                &mut self.lesson.scene.specular_model,
                SpecularModel::BlinnPhong,
                "Blinn–Phong (N·H)ⁿ",
            );
        });
        ui.checkbox(
            &mut self.lesson.scene.clamp_attenuation,
            "Clamp the attenuation: min(1/(C + Ld + Qd²), 1), as Foley does",
        )
        .hint(
            "The notes write no clamp, so with C < 1 a near light brightens the surface; \
             #4–#7 only (OpenGL's equation has none)",
        );
        ui.checkbox(&mut self.lesson.scene.local_viewer, "Local viewer")
            .hint("V from the point to the eye; off: V = (0, 0, 1), OpenGL's default");
        ui.checkbox(
            &mut self.lesson.compare_specular,
            "Phong and Blinn–Phong side by side (n_Blinn = 4·n_Phong)",
        );
        ui.horizontal_wrapped(|ui| {
            ui.label("Overflow");
            ui.selectable_value(
                &mut self.lesson.scene.overflow,
                Overflow::Clamp,
                "clamp each component",
            );
            ui.selectable_value(
                &mut self.lesson.scene.overflow,
                Overflow::ScaleToMax,
                "scale so the largest is 1",
            );
        });
        ui.checkbox(
            &mut self.lesson.show_overflow,
            "Mark where the sum exceeded 1",
        );
    }

    fn probe_ui(&self, ui: &mut egui::Ui) {
        let Some((pixel, found, _)) = &self.probe else {
            return;
        };
        let Some(p) = found else {
            ui.label(format!(
                "Pixel ({}, {}): background, no surface.",
                pixel.x, pixel.y
            ));
            return;
        };
        let b = &p.breakdown;
        ui.label(
            RichText::new(format!(
                "Pixel ({}, {}), object {}",
                pixel.x, pixel.y, p.object
            ))
            .strong(),
        );
        egui::Grid::new("breakdown")
            .striped(true)
            .num_columns(4)
            .show(ui, |ui| {
                for head in ["term", "R", "G", "B"] {
                    ui.label(RichText::new(head).strong());
                }
                ui.end_row();
                let row = |ui: &mut egui::Ui, name: &str, c: glam::DVec3| {
                    ui.label(name);
                    for v in c.to_array() {
                        ui.monospace(num::kept(v, 4));
                    }
                    ui.end_row();
                };
                row(ui, "emission", b.emission);
                row(ui, "global ambient", b.global_ambient);
                for t in &b.per_light {
                    row(ui, &format!("light {} ambient", t.index), t.ambient);
                    row(ui, &format!("light {} diffuse", t.index), t.diffuse);
                    row(ui, &format!("light {} specular", t.index), t.specular);
                    ui.label(format!("light {} attenuation · spot", t.index));
                    ui.monospace(num::kept(t.attenuation, 4));
                    ui.monospace(num::kept(t.spot, 4));
                    ui.monospace(format!("N·L = {}", num::kept(t.geometry.n_dot_l, 3)));
                    ui.end_row();
                }
                row(ui, "sum before the overflow rule", b.sum_before_clamp);
                row(ui, "shown", b.after);
            });
        if b.overflowed {
            ui.colored_label(
                Color32::from_rgb(0xd5, 0x5e, 0x00),
                "The sum exceeded 1: the overflow rule changed it.",
            );
        }
    }

    fn preview_ui(
        &mut self,
        ui: &mut egui::Ui,
        env: &LessonEnv,
        size: Vec2,
        which: usize,
        scene: &Scene,
    ) {
        let mut area = CanvasArea::allocate(ui, size);
        let (w, h) = area.pixel_size();
        // Turning the camera on a slow machine renders smaller pictures, so that they keep up.
        let (rw, rh) = if area.response.dragged() {
            self.views[which].dragging_size(w, h)
        } else {
            (w, h)
        };
        self.views[which].request(ui.ctx(), scene, rw, rh);
        let view = &self.views[which];
        if let Some(shown) = &view.shown {
            area.paint(ui, &shown.texture);
            if self.lesson.show_overflow
                && let Some(overflow) = &shown.overflow
            {
                area.paint(ui, overflow);
            }
            let model = match scene.specular_model.for_technique(scene.technique) {
                SpecularModel::BlinnPhong => "Blinn–Phong (N·H)ⁿ",
                _ => "Phong (R·V)ⁿ",
            };
            let caption = if env.timings {
                format!(
                    "{model} · {} ms",
                    num::kept(shown.render.elapsed.as_secs_f64() * 1e3, 1)
                )
            } else {
                model.to_owned()
            };
            area.label(
                ui,
                DVec2::new(10.0, 30.0),
                &caption,
                ui.visuals().strong_text_color(),
            );
        }
        if let Some(message) = &view.error {
            area.label(
                ui,
                DVec2::new(10.0, 60.0),
                message,
                ui.visuals().error_fg_color,
            );
        }
        if area.response.dragged() {
            orbit(&mut self.lesson.scene.camera, area.response.drag_delta());
        }
        if which == 0 {
            if area.response.clicked()
                && let Some(pos) = area.response.interact_pointer_pos()
            {
                self.clicked = Some(view_offset(area.pixmap_from_screen(pos), w, h));
            }
            // The keys move the probe a pixel at a time; the first press puts it at the centre.
            if let Some(by) = handles::keys(&mut area.response, 1).moved {
                let half = 0.5 * f64::from(h).max(1.0);
                *self.clicked.get_or_insert(DVec2::ZERO) += by.as_dvec2() / half;
            }
            // The probe reads the shown picture's visibility buffer: it describes what is on
            // screen, and costs no rendering on the UI thread.
            if let Some(at) = self.clicked
                && let Some(shown) = &self.views[0].shown
            {
                let pixel = pixel_at(at, &shown.render.pixmap);
                if self
                    .probe
                    .as_ref()
                    .is_none_or(|(p, _, k)| *p != pixel || *k != shown.request)
                {
                    let found = shown.render.probe(pixel);
                    self.probe = Some((pixel, found, shown.request.clone()));
                }
            }
            if let Some((_, Some(p), _)) = &self.probe {
                draw_vectors(ui, &area, p);
            }
            let summary = format!(
                "rendered scene, {} objects, {} lights, {}",
                self.lesson.scene.objects.len(),
                self.lesson
                    .scene
                    .lights
                    .iter()
                    .filter(|l| l.enabled)
                    .count(),
                self.lesson.scene.technique.label()
            );
            let at = self.probe.as_ref().map_or_else(
                || "(not placed: an arrow puts it at the centre)".to_owned(),
                |(pixel, _, _)| pixel_text(*pixel),
            );
            let explained = match &self.probe {
                Some((_, Some(p), (scene, _, _))) => {
                    Some(explanation_text(&point_explanation(scene, p), false))
                }
                _ => None,
            };
            let probe = [handles::Handle::new("probe", at)];
            handles::describe_ui(ui, &area.response, &summary, &probe, explained.as_deref());
        }
    }
}

/// The pixel of `picture` at offset `at` from its centre, in half-heights.
fn pixel_at(at: DVec2, picture: &Pixmap) -> IVec2 {
    let (w, h) = (f64::from(picture.width()), f64::from(picture.height()));
    let p = (DVec2::new(w, h) * 0.5 + at * (0.5 * h)).floor();
    IVec2::new(p.x as i32, p.y as i32)
}

/// Where the name of the arrow from `from` to `tip` goes: a box of `size` just past the tip,
/// moved across the arrow, alternately to each side, until it covers none of `placed`.
fn label_rect(from: Pos2, tip: Pos2, size: egui::Vec2, placed: &[egui::Rect]) -> egui::Rect {
    let dir = (tip - from).normalized();
    let dir = if dir.is_finite() { dir } else { egui::Vec2::Y };
    let across = egui::Vec2::new(-dir.y, dir.x);
    // The centre, far enough past the tip that the box clears the arrowhead.
    let reach = 0.5 * (size.x * dir.x.abs() + size.y * dir.y.abs()) + 4.0;
    let mut rect = egui::Rect::from_center_size(tip + dir * reach, size);
    for k in 1..=6u8 {
        if !placed.iter().any(|r| r.intersects(rect)) {
            break;
        }
        let side = if k % 2 == 1 { 1.0 } else { -1.0 };
        let step = across * side * size.y * f32::from(k.div_ceil(2)) * 1.1;
        rect = egui::Rect::from_center_size(tip + dir * reach + step, size);
    }
    rect
}

/// Pixmap position `at` of a `w` × `h` picture as an offset from its centre in units of half
/// its height.
fn view_offset(at: DVec2, w: u32, h: u32) -> DVec2 {
    let centre = DVec2::new(f64::from(w), f64::from(h)) * 0.5;
    (at - centre) / (0.5 * f64::from(h).max(1.0))
}

/// Figure 7 at the probed point: N, V, and each light's L, R and H, as arrows from the point.
///
/// Each name sits just past its arrow's tip, on the far side, on a backing, in a larger font;
/// a name that would cover one already placed (N and H nearly agree near the highlight, R and
/// V at the mirror direction) moves across its arrow until it is clear.
fn draw_vectors(ui: &egui::Ui, area: &CanvasArea, p: &Probe) {
    let from = area.screen_from_pixmap(p.point_on_screen);
    let mut arrows = vec![
        (&p.n, Color32::from_rgb(0x00, 0x9e, 0x73), "N".to_owned()),
        (&p.v, Color32::from_rgb(0x56, 0xb4, 0xe9), "V".to_owned()),
    ];
    for l in &p.lights {
        arrows.push((
            &l.l,
            Color32::from_rgb(0xe6, 0x9f, 0x00),
            format!("L{}", l.index),
        ));
        arrows.push((
            &l.r,
            Color32::from_rgb(0xd5, 0x5e, 0x00),
            format!("R{}", l.index),
        ));
        arrows.push((
            &l.h,
            Color32::from_rgb(0xcc, 0x79, 0xa7),
            format!("H{}", l.index),
        ));
    }
    let painter = ui.painter();
    let mut placed: Vec<egui::Rect> = Vec::new();
    let backing = ui.visuals().extreme_bg_color.gamma_multiply(0.8);
    for (v, color, name) in arrows {
        let tip = area.screen_from_pixmap(v.tip_on_screen);
        painter.arrow(from, tip - from, Stroke::new(2.5, color));
        let font = egui::FontId::proportional(17.0);
        let galley = painter.layout_no_wrap(name, font, color);
        let rect = label_rect(from, tip, galley.size() + egui::Vec2::splat(4.0), &placed);
        placed.push(rect);
        painter.rect_filled(rect, 3.0, backing);
        painter.galley(rect.min + egui::Vec2::splat(2.0), galley, color);
    }
    painter.circle_filled(from, 4.0, Color32::WHITE);
}

/// The explanation of the lighting at probe `p` of `scene`.
fn point_explanation(scene: &Scene, p: &Probe) -> Explanation {
    let material = scene
        .objects
        .get(p.object)
        .map(|o| o.material.clone())
        .unwrap_or_default();
    // Only the lights' colours and coefficients are read, which no view changes.
    let lights = EyeLight::all_from_scene(&scene.lights, &DMat4::IDENTITY);
    lighting_at_point(&PointLighting {
        technique: scene.technique,
        specular_model: scene.specular_model.for_technique(scene.technique),
        clamp_attenuation: scene.clamp_attenuation,
        material: &material,
        global_ambient: rgb(scene.global_ambient),
        lights: &lights,
        breakdown: &p.breakdown,
        interpolated: scene.shading == Shading::Gouraud,
    })
}

impl Linked for IlluminationUi {
    type Setup = Scene;

    fn link_setup(&self) -> Scene {
        self.lesson.scene.clone()
    }

    fn open_setup(&mut self, scene: Scene) {
        self.history.replace(&mut self.lesson.scene, scene);
        self.note = None;
        self.views.iter_mut().for_each(SceneView::cancel);
    }
}

impl Lesson for IlluminationUi {
    fn controls_ui(&mut self, ui: &mut egui::Ui, env: &LessonEnv) {
        ui.heading("Illumination");
        exercise_ui(ui, LessonId::Illumination);
        if let Some(name) = presets_ui(ui, "illumination-presets", &mut self.lesson.scene) {
            self.views.iter_mut().for_each(SceneView::cancel);
            self.note = Some(name);
            self.clicked = None;
            self.probe = None;
        }
        if let Some(note) = &self.note {
            ui.label(RichText::new(note).italics());
        }
        let loaded = file_ui(
            ui,
            &mut self.lesson.scene,
            &mut self.path_text,
            &mut self.file_message,
            &self.scene_files,
        );
        if loaded {
            self.views.iter_mut().for_each(SceneView::cancel);
        }
        ui.separator();
        self.technique_ui(ui);
        ui.separator();
        self.probe_ui(ui);
        ui.separator();
        egui::CollapsingHeader::new(section_title(ui, "Material"))
            .id_salt("material")
            .default_open(true)
            .show(ui, |ui| {
                let count = self.lesson.scene.objects.len();
                if count > 1 {
                    ui.horizontal_wrapped(|ui| {
                        labelled(
                            ui,
                            "Object",
                            field::slider(&mut self.object, 0..=count - 1).name("object"),
                        );
                    });
                }
                self.object = self.object.min(count.saturating_sub(1));
                let cost = |o: &crate::scene::Object| shape_triangles(&o.shape).unwrap_or(0);
                let all = crate::budget::scene_cost(self.lesson.scene.shapes()).triangles;
                if let Some(object) = self.lesson.scene.objects.get_mut(self.object) {
                    let room = MAX_TRIANGLES.saturating_sub(all - cost(object));
                    shape_ui(ui, &mut object.shape, room);
                    material_ui(ui, self.lesson.scene.technique, &mut object.material);
                }
                reasoning_ui(ui, &SHININESS, |_| {});
            });
        egui::CollapsingHeader::new(section_title(
            ui,
            format!("Lights ({})", self.lesson.scene.lights.len()),
        ))
        .id_salt("lights")
        .show(ui, |ui| {
            reasoning_ui(ui, &ATTENUATION, |_| {});
            let mut remove = None;
            for (i, light) in self.lesson.scene.lights.iter_mut().enumerate() {
                if light_ui(ui, i, light) {
                    remove = Some(i);
                }
                ui.separator();
            }
            if let Some(i) = remove {
                self.lesson.scene.lights.remove(i);
            }
            if self.lesson.scene.lights.len() < crate::scene::MAX_LIGHTS {
                ui.horizontal_wrapped(|ui| {
                    ui.label("Add");
                    for (name, light) in light_presets() {
                        if ui.button(name).clicked() {
                            self.lesson.scene.lights.push(light);
                        }
                    }
                });
            }
        });
        egui::CollapsingHeader::new(section_title(ui, "Output and gamma"))
            .id_salt("output")
            .show(ui, |ui| output_ui(ui, &mut self.lesson.scene));
        ui.separator();
        if let Some(shown) = &self.views[0].shown {
            plan_ui(ui, &shown.render, env.timings);
        }
        ui.separator();
        errata_ui(
            ui,
            "illumination-errata",
            "Where the notes are wrong",
            &ERRATA,
        );
    }

    fn canvas_ui(&mut self, ui: &mut egui::Ui, env: &LessonEnv) {
        egui::CentralPanel::default().show(ui, |ui| {
            let available = ui.available_size();
            if self.lesson.compare_specular {
                let size = Vec2::new((available.x - 8.0) / 2.0, available.y);
                let scene = self.lesson.scene.clone();
                let other = self.other_model();
                ui.horizontal_top(|ui| {
                    self.preview_ui(ui, env, size, 0, &scene);
                    self.preview_ui(ui, env, size, 1, &other);
                });
            } else {
                let scene = self.lesson.scene.clone();
                self.preview_ui(ui, env, available, 0, &scene);
            }
        });
    }

    fn step_key(&mut self, key: Key) {
        // The arrows move the probe one pixel of the picture last shown.
        let Some(at) = &mut self.clicked else {
            return;
        };
        let half = self.views[0].shown.as_ref().map_or(1.0, |shown| {
            0.5 * f64::from(shown.render.pixmap.height()).max(1.0)
        });
        match key {
            Key::ArrowRight => at.x += 1.0 / half,
            Key::ArrowLeft => at.x -= 1.0 / half,
            _ => {}
        }
    }

    fn end_frame(&mut self, ctx: &egui::Context) {
        self.history.commit_finished(ctx, &self.lesson.scene);
    }

    snapshot_undo!(lesson.scene);

    fn export_pixmap(&self) -> Option<Pixmap> {
        self.views[0]
            .shown
            .as_ref()
            .map(|s| s.render.pixmap.clone())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Near the highlight N and H almost agree, and at the mirror direction R lies on V: their
    /// names must not cover each other.
    #[test]
    fn names_of_nearly_equal_vectors_do_not_overlap() {
        let from = Pos2::new(100.0, 100.0);
        let size = egui::Vec2::new(24.0, 22.0);
        let tips = [
            Pos2::new(100.0, 40.0),
            Pos2::new(101.0, 40.5),
            Pos2::new(102.0, 41.0),
            Pos2::new(160.0, 100.0),
            Pos2::new(160.0, 101.0),
        ];
        let mut placed = Vec::new();
        for tip in tips {
            let rect = label_rect(from, tip, size, &placed);
            assert!(
                placed.iter().all(|r: &egui::Rect| !r.intersects(rect)),
                "{rect:?}"
            );
            placed.push(rect);
        }
    }
}
