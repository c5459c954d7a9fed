//! The Shading lesson's panels (§5.5): flat, Gouraud and Phong shading side by side on the same
//! mesh and lights, the tessellation slider and the vertex normals, Mach bands with an intensity
//! profile along a scanline, and the scan conversion of one triangle stepped pixel by pixel.

use crate::app::widgets::exercise::exercise_ui;
use crate::app::widgets::hint::Hint;
use egui::{Color32, Key, RichText, Stroke, Vec2};
use egui_plot::{Line, Plot, PlotPoints};
use glam::DVec2;
use tiny_skia::Pixmap;

use super::{Lesson, LessonEnv, Linked, snapshot_undo};
use crate::accuracy::Topic;
use crate::accuracy::shading::variant_name;
use crate::app::history::History;
use crate::app::preview::Preview;
use crate::app::scene_view::SceneView;
use crate::app::widgets::canvas::CanvasArea;
use crate::app::widgets::check_table::CheckPanel;
use crate::app::widgets::explanation::{describe_step, explanation_text, explanation_ui};
use crate::app::widgets::field;
use crate::app::widgets::layout::{errata_ui, labelled, reasoning_ui};
use crate::app::widgets::readout::Readout;
use crate::app::widgets::scene_controls::{plan_ui, presets_ui};
use crate::app::widgets::stepper::{self, stepper_ui};
use crate::canvas::triangle::{TriangleCanvas, render};
use crate::lessons::explain::ExplainStep;
use crate::lessons::registry::LessonId;
use crate::lessons::shading::{APP_NOTES, ERRATA, FLAT_ASSUMPTIONS, ShadingLesson, TRACE_GRID};
use crate::lessons::step_table_csv;
use crate::num;
use crate::raster::step_table::StepTrace;
use crate::raster::triangle::TriangleTrace;
use crate::scene::{Normals, Scene, Shading, Shape};
use crate::shade::mesh::MeshCache;
use crate::shade::probe::{normal_segments, profile};

/// What the Shading lesson saves between runs: the lesson state (the same fields as before the
/// state moved into the core, so saved state still loads).
pub type ShadingSaved = ShadingLesson;

/// The three shading modes, left to right.
const MODES: [(Shading, &str); 3] = [
    (Shading::Flat, "Flat: one colour per face"),
    (Shading::Gouraud, "Gouraud: colours interpolated"),
    (Shading::Phong, "Phong: normals interpolated"),
];

/// The captions on a narrow screen, where a picture is a third of a phone's width and the full
/// captions would take three lines: the modes' names alone.
const NARROW_CAPTIONS: [&str; 3] = ["Flat", "Gouraud", "Phong"];

/// What the eye makes of the flat-shaded profile.
const MACH_NOTE: &str = "The profile shows each face as one flat step. The eye sees more: a \
                         brighter rim on the light side of every edge and a darker one on the \
                         other. Those bands are the Mach effect, made by the eye, not by the \
                         pixels.";

/// The side of a traced pixel a narrow screen aims for, in points: big enough that a label
/// level with a vertex 1.3 cells from the rim stays on the grid, small enough to leave the
/// profile room.
const NARROW_TRACE_CELL: f32 = 12.0;

/// How far [`CanvasArea::label_aligned`] lifts a label written beside its point, in points.
const LABEL_LIFT_POINTS: f64 = 6.0;

/// The tessellation the readouts are measured at, one of the accuracy lesson's quick levels.
const READOUT_STACKS: u32 = 8;

/// The Shading lesson in the app.
pub struct ShadingUi {
    /// The lesson state the panels edit.
    pub lesson: ShadingLesson,
    history: History<Scene>,
    views: [SceneView; 3],
    trace_preview: Preview<TriangleCanvas>,
    note: Option<String>,
    readouts: [Readout; 3],
    /// The "Check my table" section.
    check: CheckPanel,
}

impl ShadingUi {
    /// The lesson as saved.
    pub fn from_saved(saved: ShadingSaved) -> ShadingUi {
        let meshes = MeshCache::default();
        ShadingUi {
            history: History::new(saved.scene.clone()),
            lesson: saved,
            views: [
                SceneView::new("shading-flat", &meshes),
                SceneView::new("shading-gouraud", &meshes),
                SceneView::new("shading-phong", &meshes),
            ],
            trace_preview: Preview::new("shading-trace"),
            note: None,
            readouts: [(); 3].map(|()| Readout::new(Topic::Shading)),
            check: CheckPanel::default(),
        }
    }

    /// What to save.
    pub fn saved(&self) -> ShadingSaved {
        self.lesson.clone()
    }

    /// Whether any of the three previews is rendering (for tests).
    pub fn rendering(&self) -> bool {
        self.views.iter().any(SceneView::busy)
    }

    /// How many of the three previews have a finished picture (for tests).
    pub fn shown(&self) -> usize {
        self.views.iter().filter(|v| v.shown.is_some()).count()
    }

    /// The traced triangle (see [`ShadingLesson::trace`]).
    pub fn trace(&self) -> TriangleTrace {
        self.lesson.trace()
    }

    /// Flat shading's three assumptions, each with the scene where it fails.
    fn flat_assumptions_ui(&mut self, ui: &mut egui::Ui) {
        ui.label(RichText::new("What flat shading assumes").strong());
        for (reasoning, scene) in FLAT_ASSUMPTIONS {
            let mut load = false;
            reasoning_ui(ui, &reasoning, |ui| {
                load = ui
                    .button("Show where it fails")
                    .hint("Load the scene in all three shadings")
                    .clicked();
            });
            if load && let Some(preset) = crate::scene::preset(scene) {
                self.lesson.scene = preset;
                self.note = Some(reasoning.title.to_owned());
            }
        }
    }

    fn tessellation_ui(&mut self, ui: &mut egui::Ui) {
        let Some(object) = self.lesson.scene.objects.first_mut() else {
            return;
        };
        if let Shape::Sphere { stacks, slices } = &mut object.shape {
            ui.horizontal_wrapped(|ui| {
                let label = ui.label("Tessellation (bands of latitude)");
                let mut n = *stacks;
                if ui
                    .add(
                        field::slider(&mut n, 2..=96)
                            .logarithmic(2.0)
                            .name("stacks"),
                    )
                    .labelled_by(label.id)
                    .changed()
                {
                    *stacks = n;
                    *slices = 2 * n;
                }
            });
            // The pole bands are fans of one triangle per slice; every other band has two.
            ui.label(format!(
                "{} triangles",
                2 * u64::from(*slices) * u64::from(stacks.saturating_sub(1))
            ));
        }
        ui.horizontal_wrapped(|ui| {
            ui.label("Vertex normals");
            ui.selectable_value(&mut object.normals, Normals::Mesh, "analytic (the mesh's)");
            ui.selectable_value(
                &mut object.normals,
                Normals::Averaged,
                "averaged face normals",
            );
        });
        ui.checkbox(&mut self.lesson.show_normals, "Draw the vertex normals");
    }

    /// Each mode's measured cost and error on the accuracy lesson's sphere of 8 × 16.
    fn readouts_ui(&mut self, ui: &mut egui::Ui, timings: bool) {
        if !timings {
            return;
        }
        ui.label(RichText::new("Cost and error against an exact sphere (8 × 16 mesh)").strong());
        for ((mode, caption), readout) in MODES.into_iter().zip(&mut self.readouts) {
            ui.label(caption);
            readout.ui(ui, &variant_name(mode, READOUT_STACKS), timings);
        }
    }

    fn trace_ui(&mut self, ui: &mut egui::Ui) {
        ui.label(RichText::new("Scan conversion of one triangle").strong());
        ui.horizontal_wrapped(|ui| {
            ui.selectable_value(
                &mut self.lesson.trace_normals,
                false,
                "Gouraud: intensities",
            );
            ui.selectable_value(&mut self.lesson.trace_normals, true, "Phong: normals");
        });
        let trace = self.trace();
        let len = trace.step_count();
        self.lesson.stepper.clamp(len);
        stepper_ui(ui, &mut self.lesson.stepper, len);
        exercise_ui(ui, LessonId::Shading);
        let position = self.lesson.stepper.position;
        if ui
            .button("Copy CSV")
            .hint("Copy the steps made so far, with a header row")
            .clicked()
        {
            // A trace on the lesson's small grid is far below the copy limit.
            match step_table_csv(
                &trace,
                position,
                "the lesson's triangle never has this many",
            ) {
                Ok(csv) => {
                    ui.ctx().copy_text(csv);
                    self.note = Some(format!("Copied {position} rows as CSV."));
                }
                Err(e) => self.note = Some(e.to_string()),
            }
        }
        // The stepper's position counts the steps done; the last of them is explained.
        let explanation = position.checked_sub(1).and_then(|k| trace.explain(k));
        let Some(explanation) = explanation else {
            ui.label(
                "Step to begin: each scanline first interpolates the vertex values along the two \
                 edges it crosses, then along the span between them, pixel by pixel.",
            );
            return;
        };
        explanation_ui(ui, &explanation, false);
    }

    fn trace_canvas_ui(&mut self, ui: &mut egui::Ui, env: &LessonEnv, size: Vec2) {
        let ppp = ui.ctx().pixels_per_point();
        let cell_points = (size.x / TRACE_GRID.0 as f32).min(size.y / TRACE_GRID.1 as f32);
        let cell_px = ((cell_points * ppp).floor() as u32).max(4);
        let canvas = TriangleCanvas {
            trace: self.trace(),
            position: self.lesson.stepper.position,
            grid: TRACE_GRID,
            cell_px,
            style: env.style,
        };
        let shown = Vec2::new(
            (TRACE_GRID.0 * cell_px) as f32 / ppp,
            (TRACE_GRID.1 * cell_px) as f32 / ppp,
        );
        let area = CanvasArea::allocate(ui, shown);
        if let Some(texture) = self.trace_preview.texture(ui.ctx(), &canvas, render) {
            area.paint(ui, texture);
        }
        let vertices = canvas.trace.vertices();
        let centroid = (vertices[0] + vertices[1] + vertices[2]) / 3.0;
        for (i, v) in vertices.iter().enumerate() {
            // Each label faces away from the triangle, so none covers an edge or the canvas rim.
            // A narrow screen's cells are too small for a label above or below a vertex near
            // the rim, so there each sits level with its vertex, beside it: the lift that
            // `label_aligned` gives a label beside its point is undone.
            let away = |at: f64, centre: f64| {
                if at < centre {
                    egui::Align::Max
                } else {
                    egui::Align::Min
                }
            };
            let (vertical, lift) = if env.narrow {
                (egui::Align::Center, LABEL_LIFT_POINTS)
            } else {
                (away(v.y, centroid.y), 0.0)
            };
            let align = egui::Align2([away(v.x, centroid.x), vertical]);
            area.label_aligned(
                ui,
                canvas.pixmap_from_trace(*v)
                    + DVec2::new(0.0, lift * f64::from(area.pixels_per_point)),
                &format!("v{i}"),
                ui.visuals().strong_text_color(),
                align,
            );
        }
        area.describe(&format!(
            "triangle scan conversion, step {} of {}",
            canvas.position,
            canvas.trace.len()
        ));
        let explanation = canvas
            .position
            .checked_sub(1)
            .and_then(|k| canvas.trace.explain(k));
        if let Some(explanation) = explanation {
            describe_step(&area.response, &explanation_text(&explanation, false));
        }
    }

    fn views_ui(&mut self, ui: &mut egui::Ui, env: &LessonEnv, size: Vec2) {
        // The caption wraps at the preview's width: a wider one would push the next preview out
        // of the row. Each takes the height of the tallest, so the three pictures line up.
        let captions = if env.narrow {
            NARROW_CAPTIONS
        } else {
            MODES.map(|(_, caption)| caption)
        };
        let caption_height = captions
            .iter()
            .map(|caption| {
                egui::WidgetText::from(RichText::new(*caption).strong())
                    .into_galley(
                        ui,
                        Some(egui::TextWrapMode::Wrap),
                        size.x,
                        egui::TextStyle::Body,
                    )
                    .size()
                    .y
            })
            .fold(0.0, f32::max);
        ui.horizontal_top(|ui| {
            for (i, (mode, caption)) in MODES.into_iter().enumerate() {
                ui.vertical(|ui| {
                    ui.set_width(size.x);
                    let written = ui
                        .add(egui::Label::new(RichText::new(captions[i]).strong()).wrap())
                        .rect
                        .height();
                    if written < caption_height {
                        ui.add_space(caption_height - written);
                    }
                    let mut scene = self.lesson.scene.clone();
                    scene.shading = mode;
                    let area = CanvasArea::allocate(ui, size);
                    let (w, h) = area.pixel_size();
                    self.views[i].request(ui.ctx(), &scene, w, h);
                    if let Some(shown) = &self.views[i].shown {
                        area.paint(ui, &shown.texture);
                        if env.timings {
                            area.label(
                                ui,
                                DVec2::new(8.0, 28.0),
                                &format!(
                                    "{} ms",
                                    num::kept(shown.render.elapsed.as_secs_f64() * 1e3, 1)
                                ),
                                ui.visuals().strong_text_color(),
                            );
                        }
                    }
                    if let Some(message) = &self.views[i].error {
                        area.label(
                            ui,
                            DVec2::new(8.0, 56.0),
                            message,
                            ui.visuals().error_fg_color,
                        );
                    }
                    let y = self.lesson.scanline * f64::from(h);
                    if mode == Shading::Flat {
                        let at = area.screen_from_pixmap(DVec2::new(0.0, y)).y;
                        ui.painter().hline(
                            area.rect.x_range(),
                            at,
                            Stroke::new(1.5, Color32::from_rgb(0xe6, 0x9f, 0x00)),
                        );
                    }
                    if self.lesson.show_normals && mode != Shading::Flat {
                        let length = f64::from(w.min(h)) * 0.04;
                        if let Ok(segments) = normal_segments(&scene, w, h, 0, length) {
                            let stroke = Stroke::new(1.0, Color32::from_rgb(0x00, 0x9e, 0x73));
                            for [a, b] in segments {
                                ui.painter().line_segment(
                                    [area.screen_from_pixmap(a), area.screen_from_pixmap(b)],
                                    stroke,
                                );
                            }
                        }
                    }
                    area.describe(&format!("{caption}, {} objects", scene.objects.len()));
                });
            }
        });
    }

    fn scanline_ui(&mut self, ui: &mut egui::Ui) {
        ui.label(RichText::new("Mach bands: the intensity along a scanline").strong());
        ui.horizontal_wrapped(|ui| {
            labelled(
                ui,
                "Scanline",
                egui::Slider::new(&mut self.lesson.scanline, 0.0..=1.0).show_value(false),
            );
        });
    }

    /// Under the pictures on a narrow screen: the profile, its note and the traced triangle one
    /// under another at full width. Side by side in half a phone's width the note would run to
    /// ten lines and the grid's cells would leave no room for the vertex labels.
    fn narrow_rest_ui(&mut self, ui: &mut egui::Ui, env: &LessonEnv) {
        self.scanline_ui(ui);
        let width = ui.available_width();
        let note = egui::WidgetText::from(MACH_NOTE)
            .into_galley(
                ui,
                Some(egui::TextWrapMode::Wrap),
                width,
                egui::TextStyle::Body,
            )
            .size()
            .y;
        let trace = TRACE_GRID.1 as f32 * (width / TRACE_GRID.0 as f32).min(NARROW_TRACE_CELL);
        let spacing = 4.0 * ui.spacing().item_spacing.y;
        let plot = (ui.available_height() - note - trace - spacing).max(80.0);
        self.profile_ui(ui, plot);
        let room = Vec2::new(width, ui.available_height());
        self.trace_canvas_ui(ui, env, room);
    }

    /// The flat-shaded intensity along the scanline, `height` points tall, and what the eye
    /// makes of it.
    fn profile_ui(&mut self, ui: &mut egui::Ui, height: f32) {
        let Some(shown) = &self.views[0].shown else {
            return;
        };
        let h = shown.render.pixmap.height();
        let y = ((self.lesson.scanline * f64::from(h)) as u32).min(h.saturating_sub(1));
        let samples = profile(&shown.render, y);
        let points: Vec<[f64; 2]> = samples
            .iter()
            .enumerate()
            .map(|(x, c)| [x as f64, f64::from(c[0] + c[1] + c[2]) / 3.0])
            .collect();
        Plot::new("mach-profile")
            .height(height)
            .x_axis_label("x (pixels)")
            .y_axis_label("intensity")
            .allow_scroll(false)
            .show(ui, |plot| {
                plot.line(Line::new("flat-shaded intensity", PlotPoints::from(points)).width(2.0));
            });
        ui.label(MACH_NOTE);
    }
}

impl Linked for ShadingUi {
    type Setup = ShadingLesson;

    fn link_setup(&self) -> ShadingLesson {
        self.lesson.clone()
    }

    fn open_setup(&mut self, lesson: ShadingLesson) {
        let ShadingLesson { scene, .. } = lesson.clone();
        self.lesson = ShadingLesson {
            scene: self.lesson.scene.clone(),
            ..lesson
        };
        self.history.replace(&mut self.lesson.scene, scene);
        self.note = None;
        self.views.iter_mut().for_each(SceneView::cancel);
    }
}

impl Lesson for ShadingUi {
    fn controls_ui(&mut self, ui: &mut egui::Ui, env: &LessonEnv) {
        ui.heading("Polygon shading");
        if let Some(name) = presets_ui(ui, "shading-presets", &mut self.lesson.scene) {
            self.views.iter_mut().for_each(SceneView::cancel);
            self.note = Some(name);
        }
        if let Some(note) = &self.note {
            ui.label(RichText::new(note).italics());
        }
        ui.separator();
        self.flat_assumptions_ui(ui);
        ui.separator();
        self.tessellation_ui(ui);
        self.readouts_ui(ui, env.timings);
        ui.separator();
        self.trace_ui(ui);
        let trace = self.trace();
        self.check.ui(ui, "shading-check", &trace);
        ui.separator();
        if let Some(shown) = &self.views[2].shown {
            plan_ui(ui, &shown.render, env.timings);
        }
        ui.separator();
        errata_ui(ui, "shading-errata", "Where the notes are wrong", &ERRATA);
        errata_ui(ui, "shading-app-notes", "Notes on the app", &APP_NOTES);
    }

    fn canvas_ui(&mut self, ui: &mut egui::Ui, env: &LessonEnv) {
        egui::CentralPanel::default().show(ui, |ui| {
            let available = ui.available_size();
            let side = ((available.x - 16.0) / 3.0).min(available.y * 0.45);
            self.views_ui(ui, env, Vec2::splat(side));
            ui.separator();
            let rest = ui.available_size();
            if env.narrow {
                self.narrow_rest_ui(ui, env);
                return;
            }
            ui.columns(2, |columns| {
                self.scanline_ui(&mut columns[0]);
                self.profile_ui(&mut columns[0], (rest.y - 150.0).max(100.0));
                let room = Vec2::new(columns[1].available_width(), rest.y - 8.0);
                self.trace_canvas_ui(&mut columns[1], env, room);
            });
        });
    }

    fn step_key(&mut self, key: Key) {
        let len = self.trace().len();
        stepper::step_key(&mut self.lesson.stepper, key, len);
    }

    fn end_frame(&mut self, ctx: &egui::Context) {
        self.history.commit_finished(ctx, &self.lesson.scene);
        let len = self.trace().len();
        stepper::play(ctx, &mut self.lesson.stepper, len, false);
    }

    snapshot_undo!(lesson.scene);

    fn stepper(&mut self) -> Option<(&mut crate::raster::stepper::Stepper, u64)> {
        let len = self.trace().len();
        Some((&mut self.lesson.stepper, len))
    }

    fn export_pixmap(&self) -> Option<Pixmap> {
        self.views[2]
            .shown
            .as_ref()
            .map(|s| s.render.pixmap.clone())
    }
}
