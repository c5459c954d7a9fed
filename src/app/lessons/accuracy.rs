//! The Cost of accuracy lesson: for each topic of the course, every variant measured on this
//! machine for time per item and error against an exact reference, as a table and an
//! error-versus-time scatter plot with the Pareto front marked. Measuring runs in the
//! background with a progress bar and Cancel; results export as CSV, the plot as PNG.

use crate::app::widgets::exercise::exercise_ui;
use crate::app::widgets::hint::Hint;
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};

use egui::{Color32, Key, RichText};
use egui_plot::{
    HoverPosition, Line, MarkerShape, Plot, PlotPoint, PlotPoints, Points, Text,
    uniform_grid_spacer,
};
use serde::{Deserialize, Serialize};
use tiny_skia::Pixmap;

use super::{Lesson, LessonEnv, Linked};
use crate::accuracy::{Measurement, Row, Topic, pareto_front, speed_ranks, to_csv};
use crate::app::files;
use crate::app::job::{Job, Poll, progress_ui};
use crate::app::widgets::layout::labelled;
use crate::lessons::Check;
use crate::lessons::registry::LessonId;
use crate::work::held;

/// What the lesson saves between runs: which topic and error metric are shown, and the export
/// folder. Measurements are not saved: they belong to the machine and the moment.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(default)]
pub struct AccuracySaved {
    /// The topic shown, by [`Topic::name`].
    pub topic: String,
    /// Whether measurements use the quick inputs.
    pub quick: bool,
    /// Where CSV and PNG exports go.
    pub folder: String,
}

impl Check for AccuracySaved {
    fn check(&self) -> Result<(), String> {
        if self.folder.len() > crate::app::MAX_SAVED_TEXT {
            return Err("the export folder is longer than any path".to_owned());
        }
        Ok(())
    }
}

impl Default for AccuracySaved {
    fn default() -> Self {
        AccuracySaved {
            topic: Topic::Lines.name().to_owned(),
            quick: true,
            folder: std::env::var_os("HOME")
                .map(PathBuf::from)
                .unwrap_or_else(|| PathBuf::from("."))
                .display()
                .to_string(),
        }
    }
}

/// One topic's page.
#[derive(Default)]
struct Page {
    rows: Option<Vec<Row>>,
    job: Option<Job<Option<Vec<Row>>>>,
    /// The error metric plotted against time.
    metric: usize,
}

/// The Cost of accuracy lesson in the app.
pub struct AccuracyUi {
    topic: Topic,
    quick: bool,
    folder: String,
    pages: Vec<Page>,
    /// The last export's outcome, or a screenshot's, once it arrives.
    message: Arc<Mutex<Option<Result<String, String>>>>,
    plot_rect: Option<egui::Rect>,
    /// Space asked for a measurement; started by the next `controls_ui`, which has the context.
    measure_requested: bool,
    /// While set, a measurement started waits before its first step (see `hold_measurements`).
    hold: Arc<AtomicBool>,
}

impl AccuracyUi {
    /// The lesson as saved.
    pub fn from_saved(saved: AccuracySaved) -> AccuracyUi {
        AccuracyUi {
            topic: Topic::from_name(&saved.topic).unwrap_or(Topic::Lines),
            quick: saved.quick,
            folder: saved.folder,
            pages: Topic::ALL.iter().map(|_| Page::default()).collect(),
            message: Arc::new(Mutex::new(None)),
            plot_rect: None,
            measure_requested: false,
            hold: Arc::default(),
        }
    }

    /// What to save.
    pub fn saved(&self) -> AccuracySaved {
        AccuracySaved {
            topic: self.topic.name().to_owned(),
            quick: self.quick,
            folder: self.folder.clone(),
        }
    }

    /// The shown topic's measured rows, once measured (for tests).
    pub fn rows(&self) -> Option<&[Row]> {
        self.page().rows.as_deref()
    }

    /// Makes the measurements started from now on wait before their first step until this is
    /// called with `false` (for tests: one then outlasts any number of frames, however fast the
    /// machine).
    pub fn hold_measurements(&mut self, held: bool) {
        self.hold.store(held, Ordering::Release);
    }

    /// Whether the shown topic is being measured (for tests).
    pub fn measuring(&self) -> bool {
        self.page().job.is_some()
    }

    fn index(&self) -> usize {
        Topic::ALL
            .iter()
            .position(|t| *t == self.topic)
            .unwrap_or_default()
    }

    fn page(&self) -> &Page {
        &self.pages[self.index()]
    }

    fn page_mut(&mut self) -> &mut Page {
        let i = self.index();
        &mut self.pages[i]
    }

    fn start(&mut self, ctx: &egui::Context) {
        let (topic, quick) = (self.topic, self.quick);
        let label = format!("Measuring {} variants…", topic.name());
        let measurement = held(Measurement::new(topic, quick), self.hold.clone());
        self.page_mut().job = Some(Job::start(ctx, label, measurement));
    }

    fn poll(&mut self) {
        for page in &mut self.pages {
            if let Some(job) = &mut page.job {
                match job.poll() {
                    Poll::Running(_) => {}
                    Poll::Done(Some(rows)) => {
                        page.rows = Some(rows);
                        page.job = None;
                    }
                    Poll::Done(None) | Poll::Stopped => page.job = None,
                    Poll::Failed(why) => {
                        page.job = None;
                        if let Ok(mut slot) = self.message.lock() {
                            *slot = Some(Err(format!("The measurement failed: {why}")));
                        }
                    }
                }
            }
        }
    }

    fn set_message(&self, message: Result<String, String>) {
        if let Ok(mut slot) = self.message.lock() {
            *slot = Some(message);
        }
    }

    fn export_csv(&self) {
        let Some(rows) = &self.page().rows else {
            return;
        };
        let path = PathBuf::from(self.folder.trim())
            .join(format!("rasterlab-accuracy-{}.csv", self.topic.name()));
        self.set_message(files::save(&path, to_csv(rows).as_bytes(), "text/csv"));
    }

    /// Asks for a screenshot and saves the plot's part of it, so the PNG has the axes and labels
    /// exactly as shown.
    fn export_plot(&self, ctx: &egui::Context) {
        let Some(rect) = self.plot_rect else {
            return;
        };
        let path = PathBuf::from(self.folder.trim())
            .join(format!("rasterlab-accuracy-{}.png", self.topic.name()));
        let slot = Arc::clone(&self.message);
        let ppp = ctx.pixels_per_point();
        let waker = ctx.clone();
        ctx.request_screenshot(move |image| {
            let region = image.region(&rect, Some(ppp));
            let [w, h] = region.size;
            let bytes: Vec<u8> = region.pixels.iter().flat_map(|c| c.to_array()).collect();
            let outcome = image::RgbaImage::from_raw(w as u32, h as u32, bytes)
                .ok_or_else(|| "the screenshot had an unexpected size".to_owned())
                .and_then(|img| {
                    let mut png = Vec::new();
                    img.write_to(&mut std::io::Cursor::new(&mut png), image::ImageFormat::Png)
                        .map_err(|e| e.to_string())?;
                    files::save(&path, &png, "image/png")
                });
            if let Ok(mut slot) = slot.lock() {
                *slot = Some(outcome);
            }
            waker.request_repaint();
        });
    }

    fn table_ui(&self, ui: &mut egui::Ui, rows: &[Row], front: &[usize], env: &LessonEnv) {
        let metrics: Vec<&'static str> = rows
            .first()
            .map(|r| r.error.iter().map(|(n, _)| *n).collect())
            .unwrap_or_default();
        // Both ways: a wide table scrolls inside the canvas area instead of widening it.
        egui::ScrollArea::both()
            .id_salt("accuracy-table")
            .max_height(ui.available_height() * 0.45)
            .show(ui, |ui| {
                let ranks = speed_ranks(rows);
                egui::Grid::new("accuracy-rows")
                    .striped(true)
                    .num_columns(5 + metrics.len())
                    .show(ui, |ui| {
                        ui.label(RichText::new("variant").strong());
                        ui.label(
                            RichText::new(format!("ns per {}", self.topic.item_unit())).strong(),
                        )
                        .hint("The lower quartile of the samples: the quarter least slowed by other programs");
                        ui.label(RichText::new("min–max, samples × runs").strong());
                        ui.label(RichText::new("place").strong()).hint(
                            "1 + the variants measurably faster (their slowest sample beats this \
                             one's fastest); = marks a tie: another variant's interval overlaps",
                        );
                        ui.label(RichText::new("items").strong());
                        for m in &metrics {
                            ui.label(RichText::new(m.replace('_', " ")).strong());
                        }
                        ui.end_row();
                        for (i, row) in rows.iter().enumerate() {
                            let name = if front.contains(&i) {
                                RichText::new(format!("★ {}", row.variant)).strong()
                            } else {
                                RichText::new(&row.variant)
                            };
                            ui.label(name);
                            if env.timings {
                                ui.monospace(crate::num::ns(row.ns_per_item));
                                ui.monospace(row.spread());
                                ui.monospace(ranks[i].to_string());
                            } else {
                                for _ in 0..3 {
                                    ui.monospace("—");
                                }
                            }
                            ui.monospace(row.items.to_string());
                            for m in &metrics {
                                ui.monospace(
                                    row.error(m)
                                        .map_or("—".to_owned(), |e| crate::num::sig(e, 4)),
                                );
                            }
                            ui.end_row();
                        }
                    });
            });
        ui.label(
            "★ marks the Pareto front for the plotted error: no other variant is both at least \
             as fast and at least as accurate. Variants whose min–max intervals overlap are tied \
             (=): neither counts as faster.",
        );
        if env.timings
            && let Some(first) = rows.first()
        {
            ui.label(RichText::new(format!("Time: the {}.", first.method())).weak());
        }
    }

    fn plot_ui(&mut self, ui: &mut egui::Ui, rows: &[Row], metric: &str, front: &[usize]) {
        let points: Vec<(String, [f64; 2])> = rows
            .iter()
            .filter_map(|r| {
                let e = r.error(metric)?;
                (r.ns_per_item > 0.0 && e.is_finite())
                    .then(|| (r.variant.clone(), [r.ns_per_item.log10(), e]))
            })
            .collect();
        let mut front_line: Vec<[f64; 2]> = front
            .iter()
            .filter_map(|&i| rows.get(i))
            .filter_map(|r| Some([r.ns_per_item.log10(), r.error(metric)?]))
            .collect();
        front_line.sort_by(|a, b| a[0].total_cmp(&b[0]));
        let unit = self.topic.item_unit();
        // The scope's rectangle holds the axes and their labels too, for the PNG export.
        let scope = ui.scope(|ui| {
            Plot::new(("accuracy-plot", self.topic.name()))
                .height(ui.available_height() - 40.0)
                .x_axis_label(format!("time per {unit} (log scale)"))
                .y_axis_label(metric.replace('_', " "))
                // x is log₁₀ of the time: a mark per decade, written as the time itself.
                .x_grid_spacer(uniform_grid_spacer(|_| [1.0, 2.0, 4.0]))
                .x_axis_formatter(|mark, _| time_tick(mark.value))
                .y_axis_formatter(|mark, _| error_tick(mark.value, mark.step_size))
                .label_formatter(move |hover| match hover {
                    HoverPosition::NearDataPoint {
                        plot_name,
                        position,
                        ..
                    } => Some(format!(
                        "{plot_name}\n{} ns per {unit}\n{} {}",
                        crate::num::ns(10f64.powf(position.x)),
                        crate::num::sig(position.y, 3),
                        metric.replace('_', " ")
                    )),
                    HoverPosition::Elsewhere { .. } => None,
                })
                .allow_scroll(false)
                .show(ui, |plot| {
                    plot.line(
                        Line::new("Pareto front", PlotPoints::from(front_line))
                            .color(Color32::from_rgb(0xd5, 0x5e, 0x00))
                            .width(2.0),
                    );
                    // Each variant by colour and shape together, and named beside its point,
                    // so no legend covers a point and no two variants look alike.
                    for (i, (name, p)) in points.into_iter().enumerate() {
                        let (colour, shape) = variant_marker(i);
                        plot.add(
                            Points::new(name.clone(), vec![p])
                                .radius(6.0)
                                .shape(shape)
                                .filled(true)
                                .color(colour),
                        );
                        plot.add(
                            Text::new(
                                name.clone(),
                                PlotPoint::new(p[0], p[1]),
                                format!("  {name}"),
                            )
                            .anchor(egui::Align2::LEFT_CENTER)
                            .color(colour),
                        );
                    }
                });
        });
        self.plot_rect = Some(scope.response.rect);
    }
}

/// A mark of the time axis, which is log₁₀ of the time: the time itself (`100 ns`, `1e4 ns`).
fn time_tick(log_ns: f64) -> String {
    format!("{} ns", crate::num::sig(10f64.powf(log_ns), 2))
}

/// A mark of the error axis with as many decimals as the marks' spacing needs, the same for
/// every mark of that spacing.
fn error_tick(value: f64, step: f64) -> String {
    let decimals = (-step.log10().floor()).max(0.0) as usize;
    crate::num::kept(value, decimals)
}

/// Okabe–Ito colours, told apart also by readers with colour-vision deficiencies.
const VARIANT_COLOURS: [Color32; 7] = [
    Color32::from_rgb(0x00, 0x72, 0xb2),
    Color32::from_rgb(0xe6, 0x9f, 0x00),
    Color32::from_rgb(0x00, 0x9e, 0x73),
    Color32::from_rgb(0xcc, 0x79, 0xa7),
    Color32::from_rgb(0x56, 0xb4, 0xe9),
    Color32::from_rgb(0xd5, 0x5e, 0x00),
    Color32::from_rgb(0x00, 0x00, 0x00),
];

/// Shapes paired with the colours: 7 × 5 distinct markers.
const VARIANT_SHAPES: [MarkerShape; 5] = [
    MarkerShape::Circle,
    MarkerShape::Square,
    MarkerShape::Diamond,
    MarkerShape::Up,
    MarkerShape::Down,
];

/// Variant `i`'s colour and shape: both change from one variant to the next, so neighbours
/// in the table differ twice over and the first 35 variants are all distinct.
fn variant_marker(i: usize) -> (Color32, MarkerShape) {
    (
        VARIANT_COLOURS[i % VARIANT_COLOURS.len()],
        VARIANT_SHAPES[i % VARIANT_SHAPES.len()],
    )
}

impl Linked for AccuracyUi {
    type Setup = Topic;

    fn link_setup(&self) -> Topic {
        self.topic
    }

    /// Switching the topic is not an edit here (there is nothing to undo in this lesson).
    fn open_setup(&mut self, topic: Topic) {
        self.topic = topic;
    }
}

impl Lesson for AccuracyUi {
    fn controls_ui(&mut self, ui: &mut egui::Ui, env: &LessonEnv) {
        ui.heading("What accuracy costs in time");
        exercise_ui(ui, LessonId::Accuracy);
        ui.label(
            "Each variant runs on the same generated input (fixed seed), timed on this machine, \
             its error measured against an exact or high-precision reference.",
        );
        ui.horizontal_wrapped(|ui| {
            for topic in Topic::ALL {
                ui.selectable_value(&mut self.topic, topic, topic.name());
            }
        });
        ui.checkbox(&mut self.quick, "Quick (smaller inputs, a few seconds)");
        let ctx = ui.ctx().clone();
        let measuring = self.measuring();
        let asked = std::mem::take(&mut self.measure_requested);
        let clicked = ui
            .add_enabled(!measuring, egui::Button::new("Measure"))
            .hint("Space measures, and cancels a running measurement")
            .clicked();
        if (clicked || asked) && !measuring {
            self.start(&ctx);
        }
        if let Some(job) = &mut self.page_mut().job
            && progress_ui(ui, &job.label, job.fraction())
        {
            job.cancel();
        }
        if !env.timings {
            ui.label("Times are hidden (View → Show measured times).");
        }
        ui.separator();
        if let Some(rows) = &self.page().rows {
            let metrics: Vec<&'static str> = rows
                .first()
                .map(|r| r.error.iter().map(|(n, _)| *n).collect())
                .unwrap_or_default();
            let page = self.page_mut();
            page.metric = page.metric.min(metrics.len().saturating_sub(1));
            ui.horizontal_wrapped(|ui| {
                ui.label("Plot the error");
                for (i, m) in metrics.iter().enumerate() {
                    ui.selectable_value(&mut page.metric, i, m.replace('_', " "));
                }
            });
            ui.separator();
            // In a browser both are downloads.
            if files::PATHS {
                ui.horizontal(|ui| {
                    labelled(
                        ui,
                        "Export to folder",
                        egui::TextEdit::singleline(&mut self.folder).desired_width(180.0),
                    );
                });
            }
            ui.horizontal(|ui| {
                if ui.button("Save table as CSV").clicked() {
                    self.export_csv();
                }
                if ui.button("Save plot as PNG").clicked() {
                    self.export_plot(&ctx);
                }
            });
        }
        if let Ok(slot) = self.message.lock() {
            crate::app::widgets::outcome_ui(ui, slot.as_ref());
        }
    }

    fn canvas_ui(&mut self, ui: &mut egui::Ui, env: &LessonEnv) {
        self.poll();
        egui::CentralPanel::default().show(ui, |ui| {
            let Some(rows) = self.page().rows.clone() else {
                // Where the controls are folded away (a phone, a tablet), the page would
                // otherwise name a button it does not show.
                let topic = self.topic.name();
                if self.measuring() {
                    ui.label(format!("Measuring every {topic} variant on this machine…"));
                } else {
                    ui.label(format!(
                        "No measurement of the {topic} variants yet: each is timed on this \
                         machine and its error measured, then the table and the plot come here."
                    ));
                    if ui
                        .button(format!("Measure every {topic} variant"))
                        .clicked()
                    {
                        let ctx = ui.ctx().clone();
                        self.start(&ctx);
                    }
                }
                return;
            };
            let metrics: Vec<&'static str> = rows
                .first()
                .map(|r| r.error.iter().map(|(n, _)| *n).collect())
                .unwrap_or_default();
            let Some(metric) = metrics.get(self.page().metric).copied() else {
                return;
            };
            let front = pareto_front(&rows, metric);
            self.table_ui(ui, &rows, &front, env);
            ui.separator();
            if env.timings {
                self.plot_ui(ui, &rows, metric, &front);
            } else {
                ui.label("The plot shows measured times, which are hidden.");
            }
        });
    }

    fn step_key(&mut self, key: Key) {
        let i = self.index();
        let n = Topic::ALL.len();
        match key {
            Key::ArrowRight => self.topic = Topic::ALL[(i + 1) % n],
            Key::ArrowLeft => self.topic = Topic::ALL[(i + n - 1) % n],
            Key::Space => match &mut self.page_mut().job {
                Some(job) => job.cancel(),
                None => self.measure_requested = true,
            },
            _ => {}
        }
    }

    fn end_frame(&mut self, _ctx: &egui::Context) {}

    fn undo(&mut self) {}

    fn redo(&mut self) {}

    fn can_undo(&self) -> bool {
        false
    }

    fn can_redo(&self) -> bool {
        false
    }

    fn export_pixmap(&self) -> Option<Pixmap> {
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_variant_of_a_topic_has_a_marker_of_its_own() {
        let markers: Vec<_> = (0..35).map(variant_marker).collect();
        for (i, a) in markers.iter().enumerate() {
            for b in &markers[i + 1..] {
                assert_ne!(a, b);
            }
        }
    }

    #[test]
    fn axis_marks_read_as_times_and_errors() {
        assert_eq!(time_tick(2.0), "100 ns");
        assert_eq!(time_tick(6.0), "1e6 ns");
        assert_eq!(error_tick(0.9, 0.1), "0.9");
        assert_eq!(error_tick(1.0, 0.1), "1.0");
        assert_eq!(error_tick(0.25, 0.05), "0.25");
    }
}
