//! The Transforms lesson's panels (§3): the stack of steps and their matrices, the product with
//! its two readings and an animation in either, the inverse, points versus vectors, the notes'
//! TR vs RT side by side, and the affine-space page (affine combination, inner product, angle).

use crate::app::widgets::exercise::exercise_ui;
use crate::app::widgets::hint::Hint;
use std::time::Duration;

use egui::{Color32, Key, RichText, Vec2};
use glam::{DMat4, DVec2, DVec3, DVec4};
use serde::{Deserialize, Serialize};
use tiny_skia::Pixmap;

use super::{Lesson, LessonEnv, Linked};
use crate::app::history::History;
use crate::app::job::{Job, Poll, progress_ui};
use crate::app::preview::Preview;
use crate::app::widgets::canvas::CanvasArea;
use crate::app::widgets::explanation::explanation_ui;
use crate::app::widgets::field;
use crate::app::widgets::handles;
use crate::app::widgets::layout::{
    errata_notes_ui, labelled, preset_buttons_ui, reasoning_ui, section_title,
};
use crate::app::widgets::matrix::{cell_text, matrix_edit_ui, matrix_ui};
use crate::canvas::affine::AffineCanvas;
use crate::canvas::palette::Palette;
use crate::canvas::transforms::{TransformCanvas, canvas_from_world, render, zoom_to_show};
use crate::lessons::Check;
use crate::lessons::explain::Explanation;
use crate::lessons::explain::transform::product_readings;
use crate::lessons::registry::LessonId;
use crate::lessons::transforms::{
    AFFINE_RATIOS, Camera, ERRATA, FRAME_CHANGES, NO_TRANSLATION_3X3, Object, Reading,
    SPAN_AND_DIMENSION, Step, StepKind, TransformLesson, presets, templates, validate_cell,
};
use crate::link::TransformsSetup;
use crate::num;
use crate::space::affine::{Point, Vector};
use crate::space::transform::{self, DriftReport};
use crate::space::{ANGLE_RANGE_DEG, COORDINATE_RANGE as ENTRY_RANGE};
use crate::work::pair;

/// What the Transforms lesson saves between runs.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
#[serde(default)]
pub struct TransformsSaved {
    /// The lesson state.
    pub lesson: TransformLesson,
    /// The orbit camera of the cube view.
    pub camera: Camera,
    /// Which page is shown.
    pub page: Page,
}

impl Check for TransformsSaved {
    fn check(&self) -> Result<(), String> {
        self.lesson.check()?;
        self.camera.check()
    }
}

/// The lesson's two pages.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum Page {
    /// The step stack acting on the object.
    #[default]
    Matrices,
    /// Points, vectors and measurement in the plane.
    AffineSpace,
}

/// The product's step-by-step animation.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Animation {
    reading: Reading,
    /// How many factors are applied so far.
    k: usize,
    playing: bool,
    /// Seconds since the last advance while playing.
    elapsed: f64,
}

/// What is dragged on the affine page.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Handle {
    P,
    Q,
    U,
    V,
}

impl Handle {
    /// The order N picks them in.
    const ALL: [Handle; 4] = [Handle::P, Handle::Q, Handle::U, Handle::V];

    /// The name the readout gives it.
    fn name(self) -> &'static str {
        match self {
            Handle::P => "point P",
            Handle::Q => "point Q",
            Handle::U => "vector u",
            Handle::V => "vector v",
        }
    }
}

/// The grid affine points snap to when dragged, and one arrow press moves them, in plane units.
const AFFINE_STEP: f64 = 0.25;

/// The Transforms lesson in the app.
pub struct TransformsUi {
    /// The lesson state the panels edit.
    pub lesson: TransformLesson,
    camera: Camera,
    page: Page,
    history: History<TransformLesson>,
    animation: Option<Animation>,
    previews: [Preview<TransformCanvas>; 2],
    affine_preview: Preview<AffineCanvas>,
    handle: Option<Handle>,
    /// The last refused cell text and why.
    refused: Option<String>,
    note: Option<String>,
    last_pixmap_key: Option<Exported>,
    drift: Drift,
    /// The zoom the student chose (the wheel, a pinch, a link); an edit may zoom out from it.
    chosen_zoom: f64,
    /// The product the view last followed ([`TransformsUi::follow_edit`]).
    followed_product: Option<DMat4>,
}

/// The numerical-drift experiment: many small rotations composed, with and without
/// re-orthonormalization, run in the background.
#[derive(Default)]
struct Drift {
    job: Option<Job<(DriftReport, DriftReport)>>,
    result: Option<[DriftReport; 2]>,
    /// Why the last run failed, if it did.
    failure: Option<String>,
}

/// How many 1° rotations the drift experiment composes.
const DRIFT_STEPS: u32 = 1_000_000;
/// How often the bounded run re-orthonormalizes.
const DRIFT_RENORMALIZE_EVERY: u32 = 100;

/// What the export should render: the canvas last shown.
#[derive(Clone, Debug, PartialEq)]
enum Exported {
    Object(TransformCanvas),
    Affine(AffineCanvas),
}

/// Seconds between animation frames while playing.
const ANIMATION_PERIOD: f64 = 0.9;

impl TransformsUi {
    /// The lesson as saved.
    pub fn from_saved(saved: TransformsSaved) -> TransformsUi {
        TransformsUi {
            history: History::new(saved.lesson.clone()),
            followed_product: Some(saved.lesson.product()),
            chosen_zoom: saved.camera.zoom,
            lesson: saved.lesson,
            camera: saved.camera,
            page: saved.page,
            animation: None,
            previews: [
                Preview::new("transform-canvas"),
                Preview::new("transform-canvas-reversed"),
            ],
            affine_preview: Preview::new("affine-canvas"),
            handle: None,
            refused: None,
            note: None,
            last_pixmap_key: None,
            drift: Drift::default(),
        }
    }

    /// What to save.
    pub fn saved(&self) -> TransformsSaved {
        TransformsSaved {
            lesson: self.lesson.clone(),
            camera: self.camera,
            page: self.page,
        }
    }

    /// The number of enabled factors in the product.
    fn factor_count(&self) -> usize {
        self.lesson.steps.iter().filter(|s| s.enabled).count()
    }

    /// The matrix the object canvas shows: the product, or the animation's partial product.
    fn shown_matrix(&self) -> (DMat4, String) {
        match self.animation {
            Some(a) => self.lesson.animation(a.reading, a.k),
            None => (self.lesson.product(), self.lesson.product_label()),
        }
    }

    fn presets_ui(&mut self, ui: &mut egui::Ui) {
        let presets = presets();
        let names = presets.iter().map(|p| (p.name, p.description));
        if let Some(preset) = preset_buttons_ui(ui, names, &self.note).and_then(|i| presets.get(i))
        {
            self.lesson = preset.case.clone();
            self.animation = None;
            self.page = Page::Matrices;
            self.note = Some(format!("{}: {}", preset.name, preset.description));
        }
    }

    fn steps_ui(&mut self, ui: &mut egui::Ui) {
        ui.horizontal_wrapped(|ui| {
            ui.label("Object");
            ui.selectable_value(&mut self.lesson.object, Object::LetterF, "2D letter F");
            ui.selectable_value(&mut self.lesson.object, Object::Cube, "3D cube");
        });
        ui.label(
            "Steps are written left to right as in the product M = S₁·S₂·…; drag ≡ to reorder, \
             untick to leave a step out.",
        );
        let mut remove = None;
        let mut swap = None;
        let mut rows = Vec::new();
        let count = self.lesson.steps.len();
        for (i, step) in self.lesson.steps.iter_mut().enumerate() {
            let row = ui.horizontal_wrapped(|ui| {
                let handle_id = egui::Id::unique(("transform-step-drag", i));
                ui.dnd_drag_source(handle_id, i, |ui| {
                    ui.label(RichText::new("≡").size(20.0))
                        .hint("Drag to move this step");
                });
                ui.checkbox(&mut step.enabled, "")
                    .hint("Include this step in the product")
                    .accessible_name(format!("Use step {}", i + 1));
                step_params_ui(ui, i, &mut step.kind);
                if ui
                    .add_enabled(i > 0, egui::Button::new("↑"))
                    .hint("Move this step left in the product")
                    .clicked()
                {
                    swap = Some((i - 1, i));
                }
                if ui
                    .add_enabled(i + 1 < count, egui::Button::new("↓"))
                    .hint("Move this step right in the product")
                    .clicked()
                {
                    swap = Some((i, i + 1));
                }
                if ui.button("✕").hint("Remove this step").clicked() {
                    remove = Some(i);
                }
            });
            rows.push(row.response);
            if let StepKind::Matrix { rows: cells } = &mut step.kind {
                let edit = matrix_edit_ui(
                    ui,
                    &format!("step-{i}-cells"),
                    &format!("step {} matrix", i + 1),
                    cells,
                    validate_cell,
                );
                if let Some(message) = edit.refused {
                    self.refused = Some(message);
                } else if edit.changed {
                    self.refused = None;
                }
            }
        }
        for (to, row) in rows.iter().enumerate() {
            if row.dnd_hover_payload::<usize>().is_some() {
                let y = row.rect.top();
                ui.painter().hline(
                    row.rect.x_range(),
                    y,
                    egui::Stroke::new(2.0, ui.visuals().selection.bg_fill),
                );
            }
            if let Some(from) = row.dnd_release_payload::<usize>() {
                let from = *from;
                if from != to && from < self.lesson.steps.len() {
                    let step = self.lesson.steps.remove(from);
                    self.lesson
                        .steps
                        .insert(to.min(self.lesson.steps.len()), step);
                    self.animation = None;
                }
            }
        }
        if let Some((a, b)) = swap {
            self.lesson.steps.swap(a, b);
            self.animation = None;
        }
        if let Some(i) = remove {
            self.lesson.steps.remove(i);
            self.animation = None;
        }
        if let Some(message) = &self.refused {
            ui.colored_label(ui.visuals().error_fg_color, message);
        }
        ui.horizontal_wrapped(|ui| {
            ui.label("Add");
            let room = self.lesson.steps.len() < crate::budget::MAX_TRANSFORM_STEPS;
            for kind in templates() {
                if ui
                    .add_enabled(room, egui::Button::new(kind.factor().symbol()))
                    .hint(format!("Append {:.3} to the product", kind.factor()))
                    .on_disabled_hover_text(format!(
                        "The product has {} steps, the most it may have",
                        crate::budget::MAX_TRANSFORM_STEPS
                    ))
                    .clicked()
                {
                    self.lesson.steps.push(Step {
                        kind,
                        enabled: true,
                    });
                    self.animation = None;
                }
            }
        });
        egui::CollapsingHeader::new(section_title(ui, "Each step's matrix"))
            .id_salt("step-matrices")
            .show(ui, |ui| {
                for step in &self.lesson.steps {
                    let label = format!("{:.3}", step.kind.factor());
                    ui.label(RichText::new(&label).strong());
                    matrix_ui(ui, &format!("m-{label}"), &step.kind.matrix());
                    if let Some(notes) = step.kind.notes_matrix() {
                        ui.colored_label(
                            Color32::from_rgb(0xd5, 0x5e, 0x00),
                            "The notes print this instead (see the errata):",
                        );
                        matrix_ui(ui, &format!("n-{label}"), &notes);
                    }
                    ui.add_space(4.0);
                }
            });
    }

    fn product_ui(&mut self, ui: &mut egui::Ui) {
        let readings = product_readings(&self.lesson);
        ui.label(RichText::new(&readings.title).strong().size(18.0));
        matrix_ui(ui, "product", &self.lesson.product());
        let body = Explanation {
            title: String::new(),
            ..readings
        };
        explanation_ui(ui, &body, false);
        self.animation_ui(ui);
    }

    fn animation_ui(&mut self, ui: &mut egui::Ui) {
        let n = self.factor_count();
        let mut on = self.animation.is_some();
        if ui
            .add_enabled(n > 0, egui::Checkbox::new(&mut on, "Animate the product"))
            .hint("Apply the factors one at a time (Space plays, ← → step)")
            .changed()
        {
            self.animation = on.then_some(Animation {
                reading: Reading::Points,
                k: 0,
                playing: true,
                elapsed: 0.0,
            });
        }
        let Some(animation) = &mut self.animation else {
            return;
        };
        ui.horizontal_wrapped(|ui| {
            ui.selectable_value(&mut animation.reading, Reading::Points, "On points (R→L)");
            ui.selectable_value(
                &mut animation.reading,
                Reading::Frames,
                "On the frame (L→R)",
            );
        });
        ui.horizontal_wrapped(|ui| {
            let play = if animation.playing { "Pause" } else { "Play" };
            if ui.button(play).clicked() {
                animation.playing = !animation.playing;
                if animation.playing && animation.k >= n {
                    animation.k = 0;
                }
            }
            labelled(
                ui,
                "Factors applied",
                field::slider(&mut animation.k, 0..=n).name("factors applied"),
            );
        });
        let (_, partial) = self.lesson.animation(animation.reading, animation.k);
        ui.label(format!(
            "Showing {partial} ({} of {n} factors)",
            animation.k
        ));
    }

    fn inverse_ui(&mut self, ui: &mut egui::Ui) {
        let report = self.lesson.inverse_report();
        ui.label(RichText::new(&report.label).strong());
        match (&report.product_inverse, &report.singular) {
            (Some(inverse), _) => {
                matrix_ui(ui, "inverse", inverse);
                if let Some(diff) = report.max_difference {
                    ui.label(format!(
                        "Inverting the product and multiplying the inverses in reverse order \
                         agree to {} (largest cell difference).",
                        num::sig(diff, 2)
                    ));
                }
            }
            (None, Some(why)) => {
                ui.colored_label(ui.visuals().error_fg_color, why);
            }
            (None, None) => {
                ui.colored_label(
                    ui.visuals().error_fg_color,
                    "The product is not invertible: its determinant is zero or too small to \
                     trust.",
                );
            }
        }
    }

    fn drift_ui(&mut self, ui: &mut egui::Ui) {
        ui.label(format!(
            "Compose {DRIFT_STEPS} rotations of 1° one multiplication at a time, as an animation \
             accumulating its orientation does. Rounding makes the product drift away from a \
             rotation; the error is max |MᵀM − I|."
        ));
        let d = &mut self.drift;
        if let Some(job) = &mut d.job {
            match job.poll() {
                Poll::Running(fraction) => {
                    if progress_ui(ui, &job.label, fraction) {
                        job.cancel();
                    }
                }
                Poll::Done(result) => {
                    d.result = Some([result.0, result.1]);
                    d.job = None;
                }
                Poll::Stopped => d.job = None,
                Poll::Failed(why) => {
                    d.failure = Some(format!("The experiment failed: {why}"));
                    d.job = None;
                }
            }
        } else if ui.button("Run the drift experiment").clicked() {
            let experiment = pair(
                transform::Drift::new(DRIFT_STEPS, 1.0, None),
                transform::Drift::new(DRIFT_STEPS, 1.0, Some(DRIFT_RENORMALIZE_EVERY)),
            );
            d.failure = None;
            d.job = Some(Job::start(ui.ctx(), "Composing rotations…", experiment));
        }
        if let Some(why) = &d.failure {
            ui.colored_label(ui.visuals().error_fg_color, why);
        }
        if let Some([plain, bounded]) = &d.result {
            egui::Grid::new("drift")
                .num_columns(3)
                .striped(true)
                .show(ui, |ui| {
                    for head in ["", "f32", "f64"] {
                        ui.label(RichText::new(head).strong());
                    }
                    ui.end_row();
                    ui.label("never re-orthonormalized");
                    ui.monospace(num::sig(plain.f32_error, 2));
                    ui.monospace(num::sig(plain.f64_error, 2));
                    ui.end_row();
                    ui.label(format!(
                        "every {DRIFT_RENORMALIZE_EVERY} steps (worst seen)"
                    ));
                    ui.monospace(num::sig(bounded.f32_max_error, 2));
                    ui.monospace(num::sig(bounded.f64_max_error, 2));
                    ui.end_row();
                });
            ui.label(
                "Gram–Schmidt every few steps keeps the error at the size of a few roundings \
                 instead of letting it grow with the number of steps.",
            );
        }
    }

    fn point_vector_ui(&mut self, ui: &mut egui::Ui) {
        egui::Grid::new("point-vector")
            .num_columns(4)
            .show(ui, |ui| {
                ui.label("Point p = (x, y, z, 1)");
                for (axis, value) in ["x", "y", "z"].into_iter().zip(&mut self.lesson.point) {
                    ui.add(
                        field::drag(value, ENTRY_RANGE)
                            .prefix(format!("{axis} = "))
                            .name(format!("p {axis}")),
                    );
                }
                ui.end_row();
                ui.label("Vector v = (x, y, z, 0)");
                for (axis, value) in ["x", "y", "z"].into_iter().zip(&mut self.lesson.vector) {
                    ui.add(
                        field::drag(value, ENTRY_RANGE)
                            .prefix(format!("{axis} = "))
                            .name(format!("v {axis}")),
                    );
                }
                ui.end_row();
            });
        let (p, v) = self.lesson.apply_to_point_and_vector();
        let label = self.lesson.product_label();
        ui.label(RichText::new(format!("{label}·p = {}", tuple(p))).monospace());
        ui.label(RichText::new(format!("{label}·v = {}", tuple(v))).monospace());
        ui.label(
            "A translation adds its column times w: points (w = 1) move, vectors (w = 0) do not. \
             Rotations and scales act on both.",
        );
        egui::CollapsingHeader::new(section_title(ui, "p traced through the factors"))
            .id_salt("point-trace")
            .default_open(self.lesson.compare_reversed)
            .show(ui, |ui| {
                for (name, value) in self.lesson.point_trace() {
                    ui.label(RichText::new(format!("{name} = {}", tuple(value))).monospace());
                }
            });
    }

    fn affine_controls_ui(&mut self, ui: &mut egui::Ui) {
        reasoning_ui(ui, &FRAME_CHANGES, |_| {});
        reasoning_ui(ui, &NO_TRANSLATION_3X3, |_| {});
        ui.separator();
        let l = &mut self.lesson;
        ui.horizontal_wrapped(|ui| {
            labelled(
                ui,
                "α",
                field::slider(&mut l.alpha, -1.0..=2.0)
                    .decimals(2)
                    .name("α"),
            );
        });
        let p = Point(DVec3::new(l.p[0], l.p[1], 0.0));
        let q = Point(DVec3::new(l.q[0], l.q[1], 0.0));
        let a = p.affine_combination(q, l.alpha);
        let qp = q - p;
        ui.label(
            RichText::new(format!(
                "P + α(Q − P) = ({}, {}) + {}·({}, {}) = ({}, {})",
                cell_text(l.p[0]),
                cell_text(l.p[1]),
                cell_text(l.alpha),
                cell_text(qp.0.x),
                cell_text(qp.0.y),
                cell_text(a.0.x),
                cell_text(a.0.y)
            ))
            .monospace(),
        );
        let between = (0.0..=1.0).contains(&l.alpha);
        ui.label(if between {
            "0 ≤ α ≤ 1: the point is between P and Q (the bold part of the line)."
        } else {
            "α outside [0, 1]: still on the line through P and Q, but not between them."
        });
        reasoning_ui(ui, &AFFINE_RATIOS, |_| {});
        ui.separator();
        reasoning_ui(ui, &SPAN_AND_DIMENSION, |_| {});
        let u = Vector(DVec3::new(l.u[0], l.u[1], 0.0));
        let v = Vector(DVec3::new(l.v[0], l.v[1], 0.0));
        ui.label(
            RichText::new(format!(
                "u·v = {}·{} + {}·{} = {}",
                cell_text(l.u[0]),
                cell_text(l.v[0]),
                cell_text(l.u[1]),
                cell_text(l.v[1]),
                cell_text(u.dot(v))
            ))
            .monospace(),
        );
        ui.label(
            RichText::new(format!(
                "‖u‖ = {}, ‖v‖ = {}, ‖P − Q‖ = {}",
                cell_text(u.length()),
                cell_text(v.length()),
                cell_text(p.distance(q))
            ))
            .monospace(),
        );
        match u.try_angle_rad(v) {
            Some(angle) => {
                ui.label(
                    RichText::new(format!(
                        "cos θ = u·v / (‖u‖‖v‖) = {} → θ = {}°",
                        cell_text(angle.cos()),
                        cell_text(angle.to_degrees())
                    ))
                    .monospace(),
                );
                if u.is_orthogonal(v, 1e-9) {
                    ui.colored_label(
                        Color32::from_rgb(0x00, 0x9e, 0x73),
                        "u·v = 0: u and v are orthogonal (θ = 90°).",
                    );
                }
            }
            None => {
                ui.colored_label(
                    ui.visuals().error_fg_color,
                    "A zero-length vector has no direction: the angle is undefined.",
                );
            }
        }
        ui.label("Drag P, Q and the tips of u and v on the canvas.");
    }

    /// After an edit of the product (a typed value, an undo, a link), zooms out as far as the
    /// object and its image need to be on the canvas, or back to the student's own zoom when
    /// that shows them; an orbit or a zoom of the student's own is not followed.
    fn follow_edit(&mut self, canvas: &TransformCanvas) {
        let product = self.lesson.product();
        if self.followed_product == Some(product) {
            return;
        }
        self.followed_product = Some(product);
        let whole = TransformCanvas {
            matrix: product,
            ..*canvas
        };
        if let Some(fit) = zoom_to_show(&whole) {
            // The link's range of zooms.
            self.camera.zoom = self.chosen_zoom.min(fit).clamp(1e-3, 8.0);
        }
    }

    fn object_canvas_ui(&mut self, ui: &mut egui::Ui, env: &LessonEnv) {
        let (matrix, label) = self.shown_matrix();
        let compare = self.lesson.compare_reversed && self.animation.is_none();
        let available = ui.available_size();
        let width = if compare {
            (available.x - 8.0) / 2.0
        } else {
            available.x
        };
        let size = Vec2::new(width, available.y - 4.0);
        let palette = Palette::for_style(env.style);
        let mut panels = vec![(matrix, label)];
        if compare {
            let reversed = TransformLesson {
                steps: self.lesson.reversed(),
                ..self.lesson.clone()
            };
            panels.push((reversed.product(), reversed.product_label()));
        }
        ui.horizontal_top(|ui| {
            for (i, (matrix, label)) in panels.into_iter().enumerate() {
                let area = CanvasArea::allocate(ui, size);
                let (w, h) = area.pixel_size();
                let mut canvas = TransformCanvas {
                    width: w,
                    height: h,
                    style: env.style,
                    object: self.lesson.object,
                    matrix,
                    yaw_deg: self.camera.yaw_deg,
                    pitch_deg: self.camera.pitch_deg,
                    zoom: self.camera.zoom,
                };
                if i == 0 {
                    self.follow_edit(&canvas);
                    canvas.zoom = self.camera.zoom;
                }
                if let Some(texture) = self.previews[i].texture(ui.ctx(), &canvas, render) {
                    area.paint(ui, texture);
                }
                self.orbit(&area);
                area.label(
                    ui,
                    DVec2::new(12.0, 30.0),
                    &format!("M = {label}"),
                    ui.visuals().text_color(),
                );
                let p = DVec3::from_array(self.lesson.point);
                let image = matrix * DVec4::new(p.x, p.y, p.z, 1.0);
                if let Some(at) = canvas_from_world(&canvas, image.truncate()) {
                    ui.painter().circle_filled(
                        area.screen_from_pixmap(at),
                        5.0,
                        to_color32(palette.current),
                    );
                    area.label(ui, at, &format!("{label}·p"), ui.visuals().text_color());
                }
                area.describe(&format!(
                    "{} transformed by {label}, matrix rows {}",
                    match self.lesson.object {
                        Object::LetterF => "letter F",
                        Object::Cube => "cube",
                    },
                    rows_text(&matrix)
                ));
                if i == 0 {
                    self.last_pixmap_key = Some(Exported::Object(canvas));
                }
            }
        });
    }

    /// The lesson's point or vector `handle` stands for.
    fn point_mut(&mut self, handle: Handle) -> &mut [f64; 2] {
        match handle {
            Handle::P => &mut self.lesson.p,
            Handle::Q => &mut self.lesson.q,
            Handle::U => &mut self.lesson.u,
            Handle::V => &mut self.lesson.v,
        }
    }

    fn orbit(&mut self, area: &CanvasArea) {
        if self.lesson.object != Object::Cube {
            return;
        }
        if area.response.dragged() {
            let delta = area.response.drag_delta();
            self.camera.yaw_deg = (self.camera.yaw_deg + f64::from(delta.x) * 0.5) % 360.0;
            self.camera.pitch_deg =
                (self.camera.pitch_deg + f64::from(delta.y) * 0.5).clamp(-89.0, 89.0);
        }
        if area.response.hovered() {
            let scroll = area.response.ctx.input(|i| i.smooth_scroll_delta.y);
            let pinch = f64::from(crate::app::widgets::canvas::take_zoom(&area.response));
            let factor = pinch * (1.0 + f64::from(scroll) * 0.002);
            if factor != 1.0 {
                // Not below 0.2 by the wheel, unless an edit zoomed out further already.
                let least = self.camera.zoom.min(0.2);
                self.camera.zoom = (self.camera.zoom * factor).clamp(least, 8.0);
                self.chosen_zoom = self.camera.zoom;
            }
        }
    }

    fn affine_canvas_ui(&mut self, ui: &mut egui::Ui, env: &LessonEnv) {
        let mut area = CanvasArea::allocate(ui, ui.available_size());
        let (w, h) = area.pixel_size();
        let l = &self.lesson;
        let canvas = AffineCanvas {
            width: w,
            height: h,
            style: env.style,
            p: l.p,
            q: l.q,
            alpha: l.alpha,
            u: l.u,
            v: l.v,
        };
        let view = canvas.view();
        let [p, q, u, v] = [l.p, l.q, l.u, l.v].map(DVec2::from_array);
        let handles = [
            (Handle::P, p, "P"),
            (Handle::Q, q, "Q"),
            (Handle::U, u, "u"),
            (Handle::V, v, "v"),
        ];
        if area.response.drag_started()
            && let Some(pos) = area.response.interact_pointer_pos()
        {
            let at = area.pixmap_from_screen(pos);
            self.handle = handles
                .iter()
                .map(|(h, p, _)| (*h, view.canvas_from_world(*p).distance(at)))
                .filter(|(_, d)| *d < 24.0 * f64::from(area.pixels_per_point))
                .min_by(|a, b| a.1.total_cmp(&b.1))
                .map(|(h, _)| h);
        }
        if area.response.dragged()
            && let (Some(handle), Some(pos)) = (self.handle, area.response.interact_pointer_pos())
        {
            let world = view.world_from_canvas(area.pixmap_from_screen(pos));
            let world = (world / AFFINE_STEP).round() * AFFINE_STEP;
            *self.point_mut(handle) = world.to_array();
        }
        if area.response.drag_stopped() {
            self.handle = None;
        }
        let keys = handles::keys(&mut area.response, Handle::ALL.len());
        if let (Some(i), Some(by)) = (keys.selected, keys.moved) {
            let target = self.point_mut(Handle::ALL[i]);
            // The plane's y axis points up the screen.
            target[0] += f64::from(by.x) * AFFINE_STEP;
            target[1] -= f64::from(by.y) * AFFINE_STEP;
        }
        if let Some(texture) =
            self.affine_preview
                .texture(ui.ctx(), &canvas, crate::canvas::affine::render)
        {
            area.paint(ui, texture);
        }
        let text = ui.visuals().text_color();
        for (_, p, name) in handles {
            area.label(ui, view.canvas_from_world(p), name, text);
        }
        let a = p + canvas.alpha * (q - p);
        area.label(
            ui,
            view.canvas_from_world(a),
            &format!("P + {}(Q − P)", cell_text(canvas.alpha)),
            text,
        );
        let summary = format!(
            "affine space: P ({}, {}), Q ({}, {}), alpha {}, u ({}, {}), v ({}, {})",
            cell_text(p.x),
            cell_text(p.y),
            cell_text(q.x),
            cell_text(q.y),
            cell_text(canvas.alpha),
            cell_text(u.x),
            cell_text(u.y),
            cell_text(v.x),
            cell_text(v.y)
        );
        let keyed = Handle::ALL.map(|h| {
            let [x, y] = *self.point_mut(h);
            let at = format!("({}, {})", cell_text(x), cell_text(y));
            handles::Handle::new(h.name(), at)
        });
        handles::describe_ui(ui, &area.response, &summary, &keyed, None);
        self.last_pixmap_key = Some(Exported::Affine(canvas));
    }
}

/// The parameter editors of one step, in one row.
fn step_params_ui(ui: &mut egui::Ui, i: usize, kind: &mut StepKind) {
    let name = ui.label(RichText::new(kind.factor().symbol()).strong().monospace());
    let axes = ["x", "y", "z"];
    match kind {
        StepKind::Translate { t } => {
            for (axis, value) in axes.iter().zip(t.iter_mut()) {
                ui.add(field::drag(value, ENTRY_RANGE).prefix(format!("t{axis} ")))
                    .hint(format!("Step {}: translation along {axis}", i + 1));
            }
        }
        StepKind::Scale { s } => {
            for (axis, value) in axes.iter().zip(s.iter_mut()) {
                ui.add(
                    field::drag(value, ENTRY_RANGE)
                        .speed(0.02)
                        .prefix(format!("s{axis} ")),
                )
                .hint(format!("Step {}: scale factor along {axis}", i + 1));
            }
        }
        StepKind::RotateX { angle_deg }
        | StepKind::RotateY { angle_deg }
        | StepKind::RotateZ { angle_deg } => {
            ui.add(
                field::drag(angle_deg, ANGLE_RANGE_DEG)
                    .speed(1.0)
                    .step(15.0)
                    .suffix("°")
                    .prefix("θ "),
            )
            .labelled_by(name.id)
            .hint(format!(
                "Step {}: angle, counterclockwise looking down the axis",
                i + 1
            ));
        }
        StepKind::Matrix { .. } => {
            ui.label("free matrix (cells below)");
        }
    }
}

fn tuple(v: DVec4) -> String {
    format!(
        "({}, {}, {}, {})",
        cell_text(v.x),
        cell_text(v.y),
        cell_text(v.z),
        cell_text(v.w)
    )
}

fn rows_text(m: &DMat4) -> String {
    (0..4)
        .map(|r| {
            let row: Vec<String> = (0..4).map(|c| cell_text(m.col(c)[r])).collect();
            format!("[{}]", row.join(" "))
        })
        .collect::<Vec<_>>()
        .join(" ")
}

fn to_color32(c: tiny_skia::Color) -> Color32 {
    let c = c.to_color_u8();
    Color32::from_rgba_unmultiplied(c.red(), c.green(), c.blue(), c.alpha())
}

impl Linked for TransformsUi {
    type Setup = TransformsSetup;

    fn link_setup(&self) -> TransformsSetup {
        TransformsSetup {
            lesson: self.lesson.clone(),
            camera: self.camera,
        }
    }

    fn open_setup(&mut self, TransformsSetup { lesson, camera }: TransformsSetup) {
        self.history.replace(&mut self.lesson, lesson);
        self.camera = camera;
        self.chosen_zoom = camera.zoom;
        self.followed_product = None;
        self.animation = None;
        self.note = None;
    }
}

impl Lesson for TransformsUi {
    fn controls_ui(&mut self, ui: &mut egui::Ui, _env: &LessonEnv) {
        ui.heading("Spaces and transformations");
        exercise_ui(ui, LessonId::Transforms);
        ui.horizontal_wrapped(|ui| {
            ui.selectable_value(&mut self.page, Page::Matrices, "4×4 matrices");
            ui.selectable_value(&mut self.page, Page::AffineSpace, "Points and vectors");
        });
        ui.separator();
        match self.page {
            Page::Matrices => {
                self.presets_ui(ui);
                ui.separator();
                self.steps_ui(ui);
                ui.checkbox(
                    &mut self.lesson.compare_reversed,
                    "Side by side with the reversed product",
                )
                .hint("The notes' TR versus RT: same factors, opposite order");
                ui.separator();
                self.product_ui(ui);
                ui.separator();
                egui::CollapsingHeader::new(section_title(ui, "Inverse of the product"))
                    .id_salt("inverse")
                    .show(ui, |ui| self.inverse_ui(ui));
                egui::CollapsingHeader::new(section_title(
                    ui,
                    "Numerical drift of composed rotations",
                ))
                .id_salt("drift")
                .show(ui, |ui| self.drift_ui(ui));
                egui::CollapsingHeader::new(section_title(ui, "Points versus vectors"))
                    .id_salt("points-vectors")
                    .default_open(true)
                    .show(ui, |ui| self.point_vector_ui(ui));
            }
            Page::AffineSpace => self.affine_controls_ui(ui),
        }
        ui.separator();
        errata_notes_ui(ui, "transforms-errata", "Where the notes are wrong", ERRATA);
    }

    fn canvas_ui(&mut self, ui: &mut egui::Ui, env: &LessonEnv) {
        egui::CentralPanel::default().show(ui, |ui| match self.page {
            Page::Matrices => self.object_canvas_ui(ui, env),
            Page::AffineSpace => self.affine_canvas_ui(ui, env),
        });
    }

    fn step_key(&mut self, key: Key) {
        let n = self.factor_count();
        let Some(a) = &mut self.animation else {
            return;
        };
        match key {
            Key::Space => {
                a.playing = !a.playing;
                if a.playing && a.k >= n {
                    a.k = 0;
                }
            }
            Key::ArrowRight => a.k = (a.k + 1).min(n),
            Key::ArrowLeft => a.k = a.k.saturating_sub(1),
            Key::Home => a.k = 0,
            Key::End => a.k = n,
            _ => {}
        }
    }

    fn end_frame(&mut self, ctx: &egui::Context) {
        self.history.commit_finished(ctx, &self.lesson);
        let n = self.factor_count();
        if let Some(a) = &mut self.animation
            && a.playing
        {
            a.elapsed += f64::from(ctx.input(|i| i.stable_dt));
            if a.elapsed >= ANIMATION_PERIOD {
                a.elapsed = 0.0;
                a.k = (a.k + 1).min(n);
            }
            // The product plays once, like the steppers: it stops on the whole product, and
            // asks for a frame only when the next factor is due.
            if a.k >= n {
                a.playing = false;
            } else {
                let due = (ANIMATION_PERIOD - a.elapsed).max(0.0);
                ctx.request_repaint_after(Duration::from_secs_f64(due));
            }
        }
    }

    fn undo(&mut self) {
        if self.history.undo_into(&mut self.lesson) {
            self.animation = None;
        }
    }

    fn redo(&mut self) {
        if self.history.redo_into(&mut self.lesson) {
            self.animation = None;
        }
    }

    fn can_undo(&self) -> bool {
        self.history.can_undo()
    }

    fn can_redo(&self) -> bool {
        self.history.can_redo()
    }

    fn export_pixmap(&self) -> Option<Pixmap> {
        match self.last_pixmap_key.as_ref()? {
            Exported::Object(canvas) => render(canvas),
            Exported::Affine(canvas) => crate::canvas::affine::render(canvas),
        }
    }
}
