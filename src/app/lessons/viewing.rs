//! The Viewing lesson's panels (§4): orthographic and perspective views of one scene side by
//! side (one above the other on a phone), the homogeneous coordinates of a picked vertex through
//! clip → ÷w → screen, the notes' Figure 6 as a live diagram, and the transformed depth
//! z′ = zd/(z + d) plotted.

use egui::{Color32, Key, RichText, Vec2};
use egui_plot::{Line, Plot, PlotPoints, Points, VLine};
use glam::DVec2;
use serde::{Deserialize, Serialize};
use tiny_skia::Pixmap;

use super::{Lesson, LessonEnv, Linked, snapshot_undo};
use crate::app::history::History;
use crate::app::preview::Preview;
use crate::app::widgets::canvas::CanvasArea;
use crate::app::widgets::exercise::exercise_ui;
use crate::app::widgets::explanation::explanation_ui;
use crate::app::widgets::field;
use crate::app::widgets::handles;
use crate::app::widgets::layout::{errata_notes_ui, labelled, preset_buttons_ui, reasoning_ui};
use crate::app::widgets::matrix::{cell_text, matrix_ui};
use crate::canvas::viewing::{Figure6Canvas, SceneStats, ViewCanvas, render_figure6, render_scene};
use crate::lessons::Check;
use crate::lessons::explain::viewing::vertex_pipeline;
use crate::lessons::registry::LessonId;
use crate::lessons::viewing::{
    D_RANGE, ERRATA, KEEPING_Z, PITCH_RANGE_DEG, Projection, SCENE_Z_RANGE, ViewingLesson,
    YAW_RANGE_DEG, depth_curve, figure6, presets, project_vertex, scene_vertices,
};
use crate::space::projection::{depth, depth_step, perspective};

/// What the Viewing lesson saves between runs.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
#[serde(default)]
pub struct ViewingSaved {
    /// The lesson state.
    pub lesson: ViewingLesson,
}

impl Check for ViewingSaved {
    fn check(&self) -> Result<(), String> {
        self.lesson.check()
    }
}

/// How far from a vertex's image a click still picks it, in points.
const PICK_REACH_POINTS: f64 = 8.0;

/// What is dragged on the Figure 6 diagram.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Handle {
    /// The model point P.
    Point,
    /// The eye E, which sets d.
    Eye,
}

impl Handle {
    /// The order N picks them in.
    const ALL: [Handle; 2] = [Handle::Point, Handle::Eye];
}

/// How far one arrow press moves P or the eye on Figure 6, in the diagram's units: the
/// tenth a drag rounds to.
const FIGURE_STEP: f64 = 0.1;

/// The Viewing lesson in the app.
pub struct ViewingUi {
    /// The lesson state the panels edit.
    pub lesson: ViewingLesson,
    history: History<ViewingLesson>,
    previews: [Preview<ViewCanvas>; 2],
    stats: [SceneStats; 2],
    figure_preview: Preview<Figure6Canvas>,
    handle: Option<Handle>,
    note: Option<String>,
    last_canvas: Option<ViewCanvas>,
    figure6_labels: Vec<egui::Rect>,
    near_plane_label: Option<(egui::Rect, egui::Rect)>,
}

impl ViewingUi {
    /// The lesson as saved.
    pub fn from_saved(saved: ViewingSaved) -> ViewingUi {
        ViewingUi {
            history: History::new(saved.lesson.clone()),
            lesson: saved.lesson,
            previews: [
                Preview::new("viewing-orthographic"),
                Preview::new("viewing-perspective"),
            ],
            stats: [SceneStats::default(), SceneStats::default()],
            figure_preview: Preview::new("viewing-figure-6"),
            handle: None,
            note: None,
            last_canvas: None,
            figure6_labels: Vec::new(),
            near_plane_label: None,
        }
    }

    /// What to save.
    pub fn saved(&self) -> ViewingSaved {
        ViewingSaved {
            lesson: self.lesson.clone(),
        }
    }

    /// Where the last frame wrote Figure 6's labels, with their backing, in screen points (for
    /// tests).
    pub fn figure6_labels(&self) -> &[egui::Rect] {
        &self.figure6_labels
    }

    /// Where the last frame wrote the perspective view's near-plane warning and the view's
    /// rectangle, in screen points, if it wrote one (for tests).
    pub fn near_plane_label(&self) -> Option<(egui::Rect, egui::Rect)> {
        self.near_plane_label
    }

    fn presets_ui(&mut self, ui: &mut egui::Ui) {
        let presets = presets();
        let names = presets.iter().map(|p| (p.name, p.description));
        if let Some(preset) = preset_buttons_ui(ui, names, &self.note).and_then(|i| presets.get(i))
        {
            self.lesson = preset.case.clone();
            self.note = Some(format!("{}: {}", preset.name, preset.description));
        }
    }

    fn parameters_ui(&mut self, ui: &mut egui::Ui) {
        egui::Grid::new("viewing-parameters")
            .num_columns(2)
            .show(ui, |ui| {
                labelled(
                    ui,
                    "Distance d from E to the screen",
                    field::slider(&mut self.lesson.d, D_RANGE)
                        .logarithmic(0.25)
                        .decimals(2)
                        .name("d"),
                );
                ui.end_row();
                labelled(
                    ui,
                    "Move the scene along z",
                    field::slider(&mut self.lesson.scene_z, SCENE_Z_RANGE)
                        .decimals(2)
                        .name("scene z"),
                );
                ui.end_row();
                labelled(
                    ui,
                    "Turn the scene (yaw)",
                    field::slider(&mut self.lesson.yaw_deg, YAW_RANGE_DEG)
                        .suffix("°")
                        .decimals(1)
                        .name("yaw"),
                );
                ui.end_row();
                labelled(
                    ui,
                    "Tilt the scene (pitch)",
                    field::slider(&mut self.lesson.pitch_deg, PITCH_RANGE_DEG)
                        .suffix("°")
                        .decimals(1)
                        .name("pitch"),
                );
                ui.end_row();
            });
        ui.label(RichText::new("The notes' perspective matrix P(d):").strong());
        matrix_ui(ui, "perspective", &perspective(self.lesson.d));
    }

    fn vertex_ui(&mut self, ui: &mut egui::Ui) {
        let vertices = scene_vertices(&self.lesson);
        if vertices.is_empty() {
            return;
        }
        self.lesson.picked = self.lesson.picked.min(vertices.len() - 1);
        ui.horizontal(|ui| {
            labelled(
                ui,
                "Picked vertex",
                field::slider(&mut self.lesson.picked, 0..=vertices.len() - 1).name("vertex"),
            );
        });
        let row = project_vertex(vertices[self.lesson.picked], self.lesson.d);
        explanation_ui(ui, &vertex_pipeline(&row, self.lesson.d), false);
    }

    fn depth_ui(&mut self, ui: &mut egui::Ui) {
        let d = self.lesson.d;
        let z = self.lesson.figure_point[1];
        match depth(z, d) {
            Some(zp) => {
                ui.monospace(format!(
                    "z′ = zd/(z + d) = {}·{}/({} + {}) = {}",
                    cell_text(z),
                    cell_text(d),
                    cell_text(z),
                    cell_text(d),
                    cell_text(zp)
                ));
            }
            None => {
                ui.colored_label(
                    ui.visuals().error_fg_color,
                    "z ≤ −d: P is not in front of the eye; z′ is undefined.",
                );
            }
        }
        // Nearer the eye plane z′ plunges toward −∞ and would flatten the rest of the curve.
        let z_min = -0.75 * d;
        let curve = depth_curve(d, z_min, 10.0 * d, 400);
        let marker = depth(z, d).map(|zp| [z, zp]);
        Plot::new("depth-plot")
            .height(200.0)
            .x_axis_label("z (model)")
            .y_axis_label("z′ = zd/(z + d)")
            .allow_scroll(false)
            .show(ui, |plot| {
                plot.line(Line::new("z′", PlotPoints::from(curve)).width(2.0));
                plot.add(
                    VLine::new("z = −d (eye plane)", -d).color(Color32::from_rgb(0xd5, 0x5e, 0x00)),
                );
                if let Some(p) = marker {
                    plot.add(
                        Points::new("P", vec![p])
                            .radius(5.0)
                            .color(Color32::from_rgb(0xe6, 0x9f, 0x00)),
                    );
                }
            });
        ui.label(
            "z′ rises with z everywhere in front of the eye, so comparing z′ orders surfaces \
             exactly as comparing z does: it can drive hidden-surface removal. But it flattens \
             toward d far away, so a depth buffer spends most of its steps near the eye:",
        );
        for bits in [16u32, 24] {
            let near = depth_step(0.0, d, bits);
            let far = depth_step(9.0 * d, d, bits);
            if let (Some(near), Some(far)) = (near, far) {
                ui.monospace(format!(
                    "{bits}-bit depth: resolves {} at z = 0, {} at z = 9d",
                    crate::num::sig(near, 4),
                    crate::num::sig(far, 4)
                ));
            }
        }
    }

    fn scenes_ui(&mut self, ui: &mut egui::Ui, env: &LessonEnv) {
        let available = ui.available_size();
        // Side by side a phone's views would be taller than wide, and a view shows ±3.5 units
        // across its shorter side, less than the scene spans in x: so there they stack.
        let size = if env.narrow {
            Vec2::new(available.x, (available.y * 0.6 - 8.0) / 2.0)
        } else {
            Vec2::new((available.x - 8.0) / 2.0, available.y * 0.55)
        };
        let views = |ui: &mut egui::Ui| {
            for (i, projection) in [Projection::Orthographic, Projection::Perspective]
                .into_iter()
                .enumerate()
            {
                ui.vertical(|ui| self.view_ui(ui, env, i, projection, size));
            }
        };
        if env.narrow {
            ui.vertical(views);
        } else {
            ui.horizontal_top(views);
        }
    }

    /// One view of the scene, `size` points with its caption.
    fn view_ui(
        &mut self,
        ui: &mut egui::Ui,
        env: &LessonEnv,
        i: usize,
        projection: Projection,
        size: Vec2,
    ) {
        ui.label(
            RichText::new(match projection {
                Projection::Orthographic => "Orthographic: [x, y, z, 1] ↦ (x, y)",
                Projection::Perspective => "Perspective: P(d), then ÷ w",
            })
            .strong(),
        );
        let mut area = CanvasArea::allocate(ui, size - Vec2::new(0.0, 24.0));
        let (w, h) = area.pixel_size();
        let mut canvas = ViewCanvas {
            width: w,
            height: h,
            style: env.style,
            lesson: self.lesson.clone(),
            projection,
        };
        if area.response.clicked()
            && let Some(pos) = area.response.interact_pointer_pos()
            && let Some(vertex) = canvas.vertex_at(
                area.pixmap_from_screen(pos),
                PICK_REACH_POINTS * f64::from(area.pixels_per_point),
            )
        {
            self.lesson.picked = vertex;
            canvas.lesson.picked = vertex;
            // The other view may already be drawn with the old pick.
            ui.ctx().request_repaint();
        }
        // Focused, the view takes the arrows: → (or ↓) picks the next vertex, ← (or ↑) the one
        // before, Shift by ten.
        let vertices = scene_vertices(&self.lesson);
        if let Some(by) = handles::keys(&mut area.response, vertices.len()).moved {
            let count = vertices.len() as i64;
            let picked = (self.lesson.picked as i64 + i64::from(by.x + by.y)).rem_euclid(count);
            self.lesson.picked = picked as usize;
            canvas.lesson.picked = self.lesson.picked;
        }
        let mut stats = self.stats[i];
        if let Some(texture) = self.previews[i].texture(ui.ctx(), &canvas, |c| {
            let (pixmap, s) = render_scene(c);
            stats = s;
            pixmap
        }) {
            area.paint(ui, texture);
        }
        self.stats[i] = stats;
        // A click picks the vertex; without a mouse the arrows do (`step_key`), and the label
        // says which is picked.
        let picked = vertices.get(self.lesson.picked).map_or(String::new(), |p| {
            format!(
                "; picked vertex {} at ({}, {}, {}), ← → pick another",
                self.lesson.picked,
                cell_text(p.x),
                cell_text(p.y),
                cell_text(p.z)
            )
        });
        let label = format!(
            "{} view of {} cubes, {} edges clipped at the near plane, {} dropped{picked}",
            match projection {
                Projection::Orthographic => "orthographic",
                Projection::Perspective => "perspective",
            },
            vertices.len() / 8,
            stats.clipped,
            stats.dropped
        );
        area.describe(&label);
        if projection == Projection::Perspective {
            if stats.clipped + stats.dropped > 0 {
                // A phone's view is narrower than the whole sentence.
                let edges = if env.narrow { "" } else { " edges" };
                let mut labels = Labels::new(&area, std::iter::empty());
                labels.put(
                    ui,
                    DVec2::new(12.0, 30.0),
                    &format!(
                        "near plane: {}{edges} clipped, {} behind the eye",
                        stats.clipped, stats.dropped
                    ),
                    ui.visuals().warn_fg_color,
                    egui::Align2::LEFT_BOTTOM,
                );
                self.near_plane_label = labels.placed.first().map(|&rect| (rect, area.rect));
            } else {
                self.near_plane_label = None;
            }
            self.last_canvas = Some(canvas);
        }
    }

    fn figure6_ui(&mut self, ui: &mut egui::Ui, env: &LessonEnv) {
        ui.label(RichText::new("Figure 6: similar triangles (drag P, or E to change d)").strong());
        let mut area = CanvasArea::allocate(ui, ui.available_size());
        let (w, h) = area.pixel_size();
        let canvas = Figure6Canvas {
            width: w,
            height: h,
            style: env.style,
            lesson: self.lesson.clone(),
        };
        let view = &canvas;
        let fig = figure6(&self.lesson);
        if area.response.drag_started()
            && let Some(pos) = area.response.interact_pointer_pos()
        {
            let at = area.pixmap_from_screen(pos);
            let reach = 24.0 * f64::from(area.pixels_per_point);
            let to_p = view.canvas_from_diagram(fig.p).distance(at);
            let to_eye = view.canvas_from_diagram(fig.eye).distance(at);
            self.handle = if to_p < reach && to_p <= to_eye {
                Some(Handle::Point)
            } else if to_eye < reach {
                Some(Handle::Eye)
            } else {
                None
            };
        }
        if area.response.dragged()
            && let (Some(handle), Some(pos)) = (self.handle, area.response.interact_pointer_pos())
        {
            let at = view.diagram_from_canvas(area.pixmap_from_screen(pos));
            match handle {
                // The diagram's horizontal axis is z, its vertical axis y.
                Handle::Point => self.lesson.figure_point = [round(at.y), round(at.x)],
                Handle::Eye => self.lesson.d = round(-at.x).clamp(0.25, 40.0),
            }
        }
        if area.response.drag_stopped() {
            self.handle = None;
        }
        let keys = handles::keys(&mut area.response, Handle::ALL.len());
        if let (Some(i), Some(by)) = (keys.selected, keys.moved) {
            let by = by.as_dvec2() * FIGURE_STEP;
            match Handle::ALL[i] {
                // Right is +z, up is +y; the eye sits at z = −d.
                Handle::Point => {
                    let [y, z] = self.lesson.figure_point;
                    self.lesson.figure_point = [round(y - by.y), round(z + by.x)];
                }
                Handle::Eye => self.lesson.d = round(self.lesson.d - by.x).clamp(0.25, 40.0),
            }
        }
        if let Some(texture) = self
            .figure_preview
            .texture(ui.ctx(), &canvas, render_figure6)
        {
            area.paint(ui, texture);
        }
        let text = ui.visuals().text_color();
        let s = |p: DVec2| view.canvas_from_diagram(p);
        let marked = [Some(fig.eye), Some(fig.p), fig.p_image].map(|q| q.map(s));
        let mut labels = Labels::new(&area, marked.iter().flatten());
        labels.put(ui, s(fig.eye), "E", text, egui::Align2::LEFT_BOTTOM);
        labels.put(
            ui,
            s(fig.p),
            &format!("P (y = {}, z = {})", cell_text(fig.p.y), cell_text(fig.p.x)),
            text,
            egui::Align2::LEFT_BOTTOM,
        );
        if let Some(image) = fig.p_image {
            labels.put(
                ui,
                s(image),
                &format!("P′ (y′ = {})", cell_text(image.y)),
                text,
                egui::Align2::RIGHT_BOTTOM,
            );
        }
        labels.put(
            ui,
            s(DVec2::new(fig.eye.x / 2.0, 0.0)),
            &format!("d = {}", cell_text(self.lesson.d)),
            text,
            egui::Align2::LEFT_BOTTOM,
        );
        labels.put(
            ui,
            s(DVec2::new(fig.screen_z, fig.p.y.max(0.0) + 0.5)),
            "screen",
            text,
            egui::Align2::LEFT_BOTTOM,
        );
        self.figure6_labels = labels.placed;
        let summary = format!(
            "Figure 6: eye at z = {}, P at y {} z {}, image y′ {}",
            cell_text(fig.eye.x),
            cell_text(fig.p.y),
            cell_text(fig.p.x),
            fig.p_image
                .map_or("undefined".to_owned(), |p| cell_text(p.y))
        );
        let [y, z] = self.lesson.figure_point;
        let keyed = [
            handles::Handle::new(
                "point P",
                format!("(y = {}, z = {})", cell_text(y), cell_text(z)),
            ),
            handles::Handle::new("eye E", format!("(d = {})", cell_text(self.lesson.d))),
        ];
        handles::describe_ui(ui, &area.response, &summary, &keyed, None);
    }

    fn similar_triangles_ui(&self, ui: &mut egui::Ui) {
        let [y, z] = self.lesson.figure_point;
        let d = self.lesson.d;
        if z + d > 0.0 {
            ui.monospace(format!(
                "y′/d = y/(z + d)  →  y′ = yd/(z + d) = {}·{}/({} + {}) = {}",
                cell_text(y),
                cell_text(d),
                cell_text(z),
                cell_text(d),
                cell_text(y * d / (z + d))
            ));
        } else {
            ui.colored_label(
                ui.visuals().error_fg_color,
                "z + d ≤ 0: P is level with or behind the eye, so the ray from E through P never \
                 meets the screen in front.",
            );
        }
    }
}

/// The font size [`CanvasArea::label_aligned`] writes in, to measure a label before placing it.
const LABEL_FONT_POINTS: f32 = 15.0;

/// How far [`CanvasArea::label_aligned`] sets a label off its point along each axis, in points.
const LABEL_OFFSET_POINTS: f32 = 6.0;

/// Half the side of the square kept clear around a marked point, in points.
const MARK_HALF_POINTS: f32 = 4.0;

/// Labels written one by one so that none covers another or a marked point and each stays on
/// the canvas: on a phone Figure 6's points crowd together and their labels' preferred places
/// overlap and run off the edge. A label whose preferred place is free is written there.
struct Labels<'a> {
    area: &'a CanvasArea,
    taken: Vec<egui::Rect>,
    /// The written labels with their backing, in screen points.
    placed: Vec<egui::Rect>,
}

impl<'a> Labels<'a> {
    /// Labels on `area` that keep clear of the `marked` pixmap positions.
    fn new(area: &'a CanvasArea, marked: impl Iterator<Item = &'a DVec2>) -> Labels<'a> {
        let taken = marked
            .map(|&p| {
                egui::Rect::from_center_size(
                    area.screen_from_pixmap(p),
                    Vec2::splat(2.0 * MARK_HALF_POINTS),
                )
            })
            .collect();
        Labels {
            area,
            taken,
            placed: Vec::new(),
        }
    }

    /// Writes `text` beside pixmap position `p` (not at all if `p` is off the canvas): facing
    /// `align` if that place is free, else the first free one of the other corners, each tried
    /// also one and two lines further out, and moved back onto the canvas where it runs off.
    fn put(&mut self, ui: &egui::Ui, p: DVec2, text: &str, color: Color32, align: egui::Align2) {
        let at = self.area.screen_from_pixmap(p);
        if !self.area.rect.contains(at) {
            return;
        }
        let font = egui::FontId::proportional(LABEL_FONT_POINTS);
        let size = ui
            .painter()
            .layout_no_wrap(text.to_owned(), font, color)
            .size();
        let [x, y] = align.0;
        let corners = [[x, y], [flip(x), y], [x, flip(y)], [flip(x), flip(y)]].map(egui::Align2);
        let inside = self.area.rect.shrink(1.0);
        let place = |align: egui::Align2, lines: f32| {
            let rect = written_rect(at, size, align);
            let out = if align.y() == egui::Align::Min {
                1.0
            } else {
                -1.0
            };
            let rect = rect.translate(Vec2::new(0.0, out * lines * (size.y + 2.0)));
            let dx = shift_into(rect.x_range(), inside.x_range());
            let dy = shift_into(rect.y_range(), inside.y_range());
            rect.translate(Vec2::new(dx, dy))
        };
        let free = |rect: &egui::Rect| !self.taken.iter().any(|t| t.intersects(rect.expand(1.0)));
        let (align, rect) = corners
            .into_iter()
            .flat_map(|a| [0.0, 1.0, 2.0].map(|lines| (a, place(a, lines))))
            .find(|(_, rect)| free(rect))
            .unwrap_or((align, place(align, 0.0)));
        let moved = rect.min - written_rect(at, size, align).min;
        let moved = DVec2::new(f64::from(moved.x), f64::from(moved.y))
            * f64::from(self.area.pixels_per_point);
        self.area.label_aligned(ui, p + moved, text, color, align);
        self.taken.push(rect.expand(1.0));
        self.placed.push(rect.expand(1.0));
    }
}

/// How far to move `span` to lie in `room`; if it is longer, its start goes to the room's.
fn shift_into(span: egui::Rangef, room: egui::Rangef) -> f32 {
    if span.max > room.max {
        (room.max - span.max).max(room.min - span.min)
    } else {
        (room.min - span.min).max(0.0)
    }
}

/// The other side: left for right, top for bottom.
fn flip(a: egui::Align) -> egui::Align {
    match a {
        egui::Align::Min => egui::Align::Max,
        egui::Align::Center => egui::Align::Center,
        egui::Align::Max => egui::Align::Min,
    }
}

/// Where [`CanvasArea::label_aligned`] writes a label of `size` beside the screen point `at`.
fn written_rect(at: egui::Pos2, size: Vec2, align: egui::Align2) -> egui::Rect {
    let offset = Vec2::new(
        if align.x() == egui::Align::Max {
            -LABEL_OFFSET_POINTS
        } else {
            LABEL_OFFSET_POINTS
        },
        if align.y() == egui::Align::Min {
            LABEL_OFFSET_POINTS
        } else {
            -LABEL_OFFSET_POINTS
        },
    );
    align.anchor_size(at + offset, size)
}

fn round(x: f64) -> f64 {
    (x * 10.0).round() / 10.0
}

impl Linked for ViewingUi {
    type Setup = ViewingLesson;

    fn link_setup(&self) -> ViewingLesson {
        self.lesson.clone()
    }

    fn open_setup(&mut self, lesson: ViewingLesson) {
        self.history.replace(&mut self.lesson, lesson);
        self.note = None;
    }
}

impl Lesson for ViewingUi {
    fn controls_ui(&mut self, ui: &mut egui::Ui, _env: &LessonEnv) {
        ui.heading("Viewing and perspective");
        exercise_ui(ui, LessonId::Viewing);
        self.presets_ui(ui);
        ui.separator();
        self.parameters_ui(ui);
        ui.separator();
        ui.label(RichText::new("A vertex through the pipeline").strong());
        self.vertex_ui(ui);
        ui.separator();
        ui.label(RichText::new("Figure 6").strong());
        self.similar_triangles_ui(ui);
        ui.separator();
        ui.label(RichText::new("Transformed depth").strong());
        self.depth_ui(ui);
        reasoning_ui(ui, &KEEPING_Z, |_| {});
        ui.separator();
        errata_notes_ui(ui, "viewing-errata", "Where the notes are wrong", ERRATA);
    }

    fn canvas_ui(&mut self, ui: &mut egui::Ui, env: &LessonEnv) {
        egui::CentralPanel::default().show(ui, |ui| {
            self.scenes_ui(ui, env);
            ui.separator();
            self.figure6_ui(ui, env);
        });
    }

    fn step_key(&mut self, key: Key) {
        let count = scene_vertices(&self.lesson).len();
        match key {
            Key::ArrowRight if count > 0 => self.lesson.picked = (self.lesson.picked + 1) % count,
            Key::ArrowLeft if count > 0 => {
                self.lesson.picked = (self.lesson.picked + count - 1) % count;
            }
            _ => {}
        }
    }

    fn end_frame(&mut self, ctx: &egui::Context) {
        self.history.commit_finished(ctx, &self.lesson);
    }

    snapshot_undo!(lesson);

    fn export_pixmap(&self) -> Option<Pixmap> {
        self.last_canvas.as_ref().and_then(|c| render_scene(c).0)
    }
}
