//! The Achromatic light lesson's panels (§5.1): the ladder of k intensity levels with
//! r = (1/I0)^(1/(k−1)), the CRT's I = K·V^γ and its correction table, gradient ramps, and
//! halftoning — the pattern table and four methods side by side with their measured time and
//! error, computed in the background so the panel never waits.

use crate::app::widgets::exercise::exercise_ui;
use crate::app::widgets::hint::Hint;
use std::borrow::Cow;
use std::path::PathBuf;
use std::sync::Arc;

use egui::{Color32, ColorImage, Key, RichText, TextureHandle, TextureOptions, Vec2};
use egui_plot::{Line, Plot, PlotPoints, Points};
use serde::{Deserialize, Serialize};
use tiny_skia::Pixmap;

use super::{Lesson, LessonEnv, Linked, snapshot_undo};
use crate::Error;
use crate::achromatic::gamma::{GAMMA_RANGE, Ramp, crt_intensity, gamma_lut, voltage};
use crate::achromatic::halftone::{
    Bitmap, Comparing, Comparison, EYE_SIGMA_PX, GreyImage, N_RANGE,
};
use crate::achromatic::levels::Levels;
use crate::achromatic::levels::MAX_LEVELS;
use crate::app::files::{self, Inbox, OpenField, Opened};
use crate::app::history::History;
use crate::app::job::{Job, Poll, progress_ui};
use crate::app::preview::Preview;
use crate::app::widgets::canvas::CanvasArea;
use crate::app::widgets::field;
use crate::app::widgets::layout::{errata_ui, labelled, preset_buttons_ui, section_title};
use crate::app::widgets::matrix::cell_text;
use crate::app::widgets::staged::{Pictures, Staged};
use crate::canvas::achromatic::{
    MAX_CELL_PX, ladder, pattern_cell_rect, pattern_table, pixmap_from_bitmap, pixmap_from_grey,
    ramp_caption, ramp_rect, ramps,
};
use crate::canvas::palette::CanvasStyle;
use crate::lessons::Check;
use crate::lessons::achromatic::{
    AchromaticLesson, ERRATA, I0_RANGE, K_CRT_RANGE, K_RANGE, Source, presets,
};
use crate::lessons::registry::LessonId;
use crate::num;
use crate::work::{Step, Task};

/// What the Achromatic lesson saves between runs.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
#[serde(default)]
pub struct AchromaticSaved {
    /// The lesson state.
    pub lesson: AchromaticLesson,
    /// Which page is shown.
    pub page: Page,
}

impl Check for AchromaticSaved {
    fn check(&self) -> Result<(), String> {
        self.lesson.check()
    }
}

/// The lesson's two pages.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum Page {
    /// Intensity levels, gamma and ramps.
    #[default]
    Levels,
    /// Halftoning methods compared.
    Halftoning,
}

/// The largest part of a halftoned image shown at one dot per pixel; bigger images show their
/// centre, because scaling a dot pattern down would show aliasing instead of the pattern.
const SHOWN_MAX: u32 = 640;

/// Size of the built-in pictures.
const BUILT_IN_SIZE: (u32, u32) = (256, 192);

/// What the ladder canvas is rendered from.
type LadderKey = (Levels, u32, u32, CanvasStyle);
/// The height of each plot on a narrow screen's Levels page, which scrolls, in points.
const NARROW_PLOT_HEIGHT: f32 = 200.0;
/// The height of the ramps canvas there: a band a little taller than a finger is wide.
const NARROW_RAMPS_HEIGHT: f32 = 210.0;

/// What the ramps canvas is rendered from: γ, K, size, style.
type RampsKey = (f64, f64, u32, u32, CanvasStyle);
/// What the pattern table is rendered from: n, dot size, style.
type PatternKey = (u32, u32, CanvasStyle);

/// A finished measurement, or why it failed.
type Measured = Result<Finished, String>;

/// Every method's result on the picture, and the pictures to show.
struct Finished {
    /// The picture's full size.
    size: (u32, u32),
    rows: Vec<Comparison>,
    /// The original, then each result, cropped to their centre if large (see [`crop_window`]).
    pictures: Pictures,
}

/// The picture, read (or made) in the first step and, for a file, made grey in the next, then
/// [`Comparing`] the methods on it, then the pictures to show made one a step.
enum Measuring {
    Picture {
        lesson: AchromaticLesson,
        /// The bytes of a picture picked in a browser or dropped, for a `Source::File`.
        picked: Option<Arc<[u8]>>,
    },
    /// The picked file being decoded (see [`files::Decode`]).
    Decode {
        path: PathBuf,
        decode: files::Decode,
        n: u32,
    },
    Grey {
        path: PathBuf,
        picture: image::DynamicImage,
        n: u32,
    },
    Comparing(Box<Comparing<'static>>),
    Pictures {
        image: GreyImage,
        rows: Vec<Comparison>,
        pictures: Pictures,
    },
    Spent,
}

impl Task for Measuring {
    type Output = Measured;

    fn step(&mut self) -> Step<Measured> {
        match std::mem::replace(self, Measuring::Spent) {
            Measuring::Picture { lesson, picked } => {
                if let (Source::File(path), Some(bytes)) = (&lesson.source, picked) {
                    let file = files::Opened {
                        path: path.clone(),
                        bytes,
                    };
                    *self = Measuring::Decode {
                        path: path.clone(),
                        decode: files::Decode::Start(file),
                        n: lesson.n,
                    };
                    return Step::Pending(0.0);
                }
                let image = lesson.source_image(BUILT_IN_SIZE.0, BUILT_IN_SIZE.1);
                self.compare(image, lesson.n)
            }
            Measuring::Decode {
                path,
                mut decode,
                n,
            } => match decode.step() {
                Step::Pending(_) => {
                    *self = Measuring::Decode { path, decode, n };
                    Step::Pending(0.0)
                }
                Step::Done(Ok(picture)) => {
                    *self = Measuring::Grey { path, picture, n };
                    Step::Pending(0.0)
                }
                Step::Done(Err(e)) => Step::Done(Err(e.to_string())),
            },
            Measuring::Grey { path, picture, n } => {
                let image = GreyImage::from_image(&picture).map_err(|e| Error::file(&path, e));
                self.compare(image, n)
            }
            Measuring::Comparing(mut comparing) => match comparing.step() {
                Step::Pending(f) => {
                    *self = Measuring::Comparing(comparing);
                    Step::Pending(f)
                }
                Step::Done(rows) => {
                    *self = Measuring::Pictures {
                        image: comparing.into_image(),
                        rows,
                        pictures: Vec::new(),
                    };
                    Step::Pending(1.0)
                }
            },
            Measuring::Pictures {
                image,
                rows,
                mut pictures,
            } => {
                pictures.push(shown_picture(&image, &rows, pictures.len()));
                if pictures.len() > rows.len() {
                    return Step::Done(Ok(Finished {
                        size: (image.width, image.height),
                        rows,
                        pictures,
                    }));
                }
                *self = Measuring::Pictures {
                    image,
                    rows,
                    pictures,
                };
                Step::Pending(1.0)
            }
            // A finished task is not stepped again (see `Task`).
            Measuring::Spent => Step::Pending(1.0),
        }
    }

    fn waiting(&self) -> bool {
        matches!(self, Measuring::Decode { decode, .. } if decode.waiting())
    }
}

impl Measuring {
    /// Goes on to compare the methods on `image`, or ends with why there is no image.
    fn compare(&mut self, image: Result<GreyImage, Error>, n: u32) -> Step<Measured> {
        match image.and_then(|image| Comparing::new(Cow::Owned(image), n)) {
            Ok(comparing) => {
                *self = Measuring::Comparing(Box::new(comparing));
                Step::Pending(0.0)
            }
            Err(e) => Step::Done(Err(e.to_string())),
        }
    }
}

/// What a finished comparison shows.
struct Results {
    key: (Source, u32),
    rows: Vec<Comparison>,
    /// The original, then one picture per row, once all are textures.
    textures: Vec<TextureHandle>,
    /// The pictures becoming textures, until all are.
    staged: Option<Staged>,
    /// The image's full size, and whether only its centre is shown.
    size: (u32, u32),
    cropped: bool,
}

/// The Achromatic light lesson in the app.
pub struct AchromaticUi {
    /// The lesson state the panels edit.
    pub lesson: AchromaticLesson,
    page: Page,
    history: History<AchromaticLesson>,
    ladder_preview: Preview<LadderKey>,
    ramps_preview: Preview<RampsKey>,
    pattern_preview: Preview<PatternKey>,
    job: Option<(Job<Measured>, (Source, u32))>,
    results: Option<Results>,
    /// The inputs for which the comparison could not run (e.g. an unreadable file), and why.
    failure: Option<((Source, u32), String)>,
    path_text: String,
    /// Pictures picked in a browser or dropped on the window, and the last one opened so.
    pictures: Inbox,
    picked: Option<Opened>,
    note: Option<String>,
    last_export: Option<Exported>,
}

/// The canvas an export renders: the one last shown.
#[derive(Clone, Debug, PartialEq)]
enum Exported {
    Ramps(RampsKey),
    Patterns(PatternKey),
}

impl AchromaticUi {
    /// The lesson as saved.
    pub fn from_saved(saved: AchromaticSaved) -> AchromaticUi {
        let path_text = match &saved.lesson.source {
            Source::File(path) => path.display().to_string(),
            _ => String::new(),
        };
        AchromaticUi {
            history: History::new(saved.lesson.clone()),
            lesson: saved.lesson,
            page: saved.page,
            ladder_preview: Preview::new("levels-ladder"),
            ramps_preview: Preview::new("gamma-ramps"),
            pattern_preview: Preview::new("dither-patterns"),
            job: None,
            results: None,
            failure: None,
            path_text,
            pictures: Inbox::default(),
            picked: None,
            note: None,
            last_export: None,
        }
    }

    /// What to save.
    pub fn saved(&self) -> AchromaticSaved {
        AchromaticSaved {
            lesson: self.lesson.clone(),
            page: self.page,
        }
    }

    /// Whether the measured comparison is still running (for tests).
    pub fn measuring(&self) -> bool {
        self.job.is_some()
    }

    /// The finished comparison's rows, if any (for tests).
    pub fn comparison(&self) -> Option<&[Comparison]> {
        self.results.as_ref().map(|r| r.rows.as_slice())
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

    fn levels_ui(&mut self, ui: &mut egui::Ui) {
        ui.label(RichText::new("Intensity levels").strong());
        egui::Grid::new("levels").num_columns(2).show(ui, |ui| {
            labelled(
                ui,
                "Lowest intensity I0",
                field::drag(&mut self.lesson.i0, I0_RANGE)
                    .speed(0.001)
                    .decimals(4)
                    .name("I0"),
            )
            .hint("The darkest level the display can show, as a fraction of white");
            ui.end_row();
            labelled(
                ui,
                "Number of levels k",
                field::slider(&mut self.lesson.k, K_RANGE)
                    .logarithmic(1.0)
                    .name("k"),
            );
            ui.end_row();
        });
        match self.lesson.levels() {
            Ok(levels) => {
                ui.monospace(format!(
                    "r = (1/I0)^(1/(k−1)) = (1/{})^(1/{}) = {}",
                    cell_text(self.lesson.i0),
                    self.lesson.k - 1,
                    num::kept(levels.ratio(), 4)
                ));
                ui.label(format!(
                    "Each level is {} % brighter than the one below: the eye sees ratios, so \
                     equal ratios look like equal steps.",
                    num::kept((levels.ratio() - 1.0) * 100.0, 1)
                ));
            }
            Err(e) => {
                ui.colored_label(ui.visuals().error_fg_color, e.to_string());
            }
        }
    }

    fn gamma_ui(&mut self, ui: &mut egui::Ui) {
        ui.label(RichText::new("Gamma").strong());
        egui::Grid::new("gamma").num_columns(2).show(ui, |ui| {
            labelled(
                ui,
                "γ",
                field::slider(&mut self.lesson.gamma, GAMMA_RANGE)
                    .decimals(2)
                    .name("γ"),
            );
            ui.end_row();
            labelled(
                ui,
                "CRT constant K",
                field::drag(&mut self.lesson.k_crt, K_CRT_RANGE)
                    .speed(0.01)
                    .name("K"),
            )
            .hint("The intensity at full voltage V = 1");
            ui.end_row();
        });
        ui.monospace(format!(
            "CRT: I = K·V^γ = {}·V^{}; correction: V = (I0·r^j / K)^(1/γ)",
            cell_text(self.lesson.k_crt),
            cell_text(self.lesson.gamma)
        ));
        let Ok(levels) = self.lesson.levels() else {
            return;
        };
        match gamma_lut(&levels, self.lesson.k_crt, self.lesson.gamma) {
            Ok(lut) => {
                egui::CollapsingHeader::new(section_title(
                    ui,
                    format!("Lookup table ({} levels)", lut.len()),
                ))
                .id_salt("gamma-lut")
                .show(ui, |ui| {
                    egui::ScrollArea::vertical()
                        .max_height(220.0)
                        .show(ui, |ui| {
                            egui::Grid::new("lut")
                                .striped(true)
                                .num_columns(4)
                                .show(ui, |ui| {
                                    for head in ["j", "I = I0·r^j", "V", "8-bit code"] {
                                        ui.label(RichText::new(head).strong());
                                    }
                                    ui.end_row();
                                    for e in &lut {
                                        ui.monospace(e.j.to_string());
                                        ui.monospace(num::kept(e.intensity, 5));
                                        ui.monospace(num::kept(e.voltage, 5));
                                        ui.monospace(e.code8.to_string());
                                        ui.end_row();
                                    }
                                });
                        });
                });
            }
            Err(e) => {
                ui.colored_label(ui.visuals().error_fg_color, e.to_string());
            }
        }
    }

    fn halftone_controls_ui(&mut self, ui: &mut egui::Ui) {
        ui.label(RichText::new("Halftoning").strong());
        ui.horizontal(|ui| {
            labelled(
                ui,
                "Pattern size n",
                field::slider(&mut self.lesson.n, N_RANGE).name("n"),
            );
        });
        let n = self.lesson.n;
        ui.label(format!(
            "{n}×{n} patterns give n² + 1 = {} levels: level j inks n² − j of the n² dots.",
            n * n + 1
        ));
        ui.horizontal_wrapped(|ui| {
            ui.label("Picture");
            ui.selectable_value(&mut self.lesson.source, Source::Gradient, "Gradient");
            ui.selectable_value(&mut self.lesson.source, Source::TestChart, "Test chart");
        });
        ui.horizontal(|ui| {
            let field = OpenField {
                label: "Image file",
                button: "Open",
                accept: files::PICTURES,
                hint: "A PNG or JPEG file; you can also drop one on the window",
                width: 200.0,
            };
            if let Some(path) = files::open_ui(ui, &self.pictures, &mut self.path_text, &field) {
                self.picked = None;
                self.open(path);
            }
        });
        if let Some((_, message)) = &self.failure {
            ui.colored_label(ui.visuals().error_fg_color, message);
        }
    }

    fn open(&mut self, path: PathBuf) {
        self.path_text = path.display().to_string();
        self.lesson.source = Source::File(path);
        self.page = Page::Halftoning;
    }

    /// Opens the pictures picked in a browser or dropped on the window (the last one wins).
    fn open_arrived(&mut self, ctx: &egui::Context) {
        self.pictures.collect_dropped(ctx);
        for file in self.pictures.take() {
            match file {
                Ok(file) => {
                    // The same name may be another picture: measure it again.
                    self.results = None;
                    self.failure = None;
                    self.open(file.path.clone());
                    self.picked = Some(file);
                }
                Err(message) => {
                    let key = (self.lesson.source.clone(), self.lesson.n);
                    self.failure = Some((key, message));
                }
            }
        }
    }

    /// Starts a comparison when what it depends on changed, and collects a finished one.
    fn update_job(&mut self, ctx: &egui::Context) {
        if let Some(results) = &mut self.results
            && let Some(staged) = &mut results.staged
            && let Some(made) = staged.upload_next(ctx)
        {
            results.textures = made;
            results.staged = None;
        }
        let key = (self.lesson.source.clone(), self.lesson.n);
        let shown = self.results.as_ref().is_some_and(|r| r.key == key);
        let running = self.job.as_ref().is_some_and(|(_, k)| *k == key);
        let failed = self.failure.as_ref().is_some_and(|(k, _)| *k == key);
        if self.page == Page::Halftoning && !shown && !running && !failed {
            let picked = match (&self.lesson.source, &self.picked) {
                (Source::File(path), Some(file)) if file.path == *path => Some(file.bytes.clone()),
                _ => None,
            };
            let task = Measuring::Picture {
                lesson: self.lesson.clone(),
                picked,
            };
            let job = Job::start(ctx, "Halftoning with every method…", task);
            self.job = Some((job, key));
            self.failure = None;
        }
        let Some((job, key)) = &mut self.job else {
            return;
        };
        match job.poll() {
            Poll::Running(_) => {}
            Poll::Done(Ok(finished)) => {
                self.results = Some(Results::new(key.clone(), finished));
                self.job = None;
            }
            Poll::Done(Err(message)) | Poll::Failed(message) => {
                self.failure = Some((key.clone(), message));
                self.job = None;
            }
            Poll::Stopped => self.job = None,
        }
    }

    fn comparison_table_ui(&mut self, ui: &mut egui::Ui) {
        if let Some((job, _)) = &mut self.job
            && progress_ui(ui, &job.label, job.fraction())
        {
            job.cancel();
        }
        let Some(results) = &self.results else {
            return;
        };
        ui.label(format!(
            "Measured on this machine, {}×{} pixels; error against the original after a blur \
             that models the eye (σ = {} px).",
            results.size.0, results.size.1, EYE_SIGMA_PX
        ));
        egui::Grid::new("halftone-table")
            .striped(true)
            .num_columns(4)
            .show(ui, |ui| {
                for head in ["method", "time per pixel", "mean error", "RMSE (blurred)"] {
                    ui.label(RichText::new(head).strong());
                }
                ui.end_row();
                for row in &results.rows {
                    ui.label(row.method.name());
                    ui.monospace(format!("{} ns", num::kept(row.ns_per_pixel, 1)));
                    ui.monospace(num::kept(row.mean_error, 4));
                    ui.monospace(num::kept(row.rmse, 4));
                    ui.end_row();
                }
            });
    }

    fn levels_page_ui(&mut self, ui: &mut egui::Ui, env: &LessonEnv) {
        let width = ui.available_width();
        let Ok(levels) = self.lesson.levels() else {
            ui.label("Choose valid levels to see the ladder.");
            return;
        };
        ui.label(RichText::new(format!("The {} levels I0·r^j", levels.k())).strong());
        let area = CanvasArea::allocate(ui, Vec2::new(width, 70.0));
        let (w, h) = area.pixel_size();
        let key = (levels, w, h, env.style);
        if let Some(texture) = self
            .ladder_preview
            .texture(ui.ctx(), &key, |(l, w, h, style)| ladder(l, *w, *h, *style))
        {
            area.paint(ui, texture);
        }
        area.describe(&format!(
            "{} intensity levels from {} to 1, ratio {}",
            levels.k(),
            cell_text(levels.i0()),
            num::kept(levels.ratio(), 4)
        ));
        if env.narrow {
            // Side by side, the gamma plot's legend lay over the ladder plot, and beside the
            // ramps their captions ran into each other: one under another, and the page scrolls.
            self.ladder_plot_ui(ui, &levels, NARROW_PLOT_HEIGHT);
            self.gamma_plot_ui(ui, NARROW_PLOT_HEIGHT, egui_plot::Corner::LeftTop);
            ui.label(RichText::new("Ramps: the same request, three ways to the screen").strong());
            self.ramps_ui(ui, env, Vec2::new(width, NARROW_RAMPS_HEIGHT), None);
            return;
        }
        let plot_height = (ui.available_height() - 150.0) / 2.0;
        ui.columns(2, |columns| {
            self.ladder_plot_ui(&mut columns[0], &levels, plot_height.max(120.0));
            self.gamma_plot_ui(
                &mut columns[1],
                plot_height.max(120.0),
                egui_plot::Corner::RightTop,
            );
        });
        ui.label(RichText::new("Ramps: the same request, three ways to the screen").strong());
        // The ramps on the left, each band's caption beside it on the right.
        let captions_width = (0.38 * width).clamp(160.0, 420.0);
        let size = Vec2::new(width - captions_width - 8.0, ui.available_height());
        self.ramps_ui(ui, env, size, Some(captions_width));
    }

    fn ladder_plot_ui(&self, ui: &mut egui::Ui, levels: &Levels, height: f32) {
        let ladder_points: Vec<[f64; 2]> = levels
            .ladder()
            .iter()
            .enumerate()
            .map(|(j, i)| [j as f64, i.log10()])
            .collect();
        Plot::new("ladder-plot")
            .height(height)
            .x_axis_label("level j")
            .y_axis_label("log₁₀ I")
            .allow_scroll(false)
            .show(ui, |plot| {
                plot.line(Line::new(
                    "log₁₀(I0·r^j)",
                    PlotPoints::from(ladder_points.clone()),
                ));
                plot.add(
                    Points::new("levels", ladder_points)
                        .radius(2.5)
                        .color(Color32::from_rgb(0x00, 0x72, 0xb2)),
                );
            });
    }

    /// The CRT's curve, its correction and sRGB's, with the legend in `corner`.
    fn gamma_plot_ui(&self, ui: &mut egui::Ui, height: f32, corner: egui_plot::Corner) {
        let (k_crt, gamma) = (self.lesson.k_crt, self.lesson.gamma);
        let samples = |f: &dyn Fn(f64) -> f64| -> Vec<[f64; 2]> {
            (0..=100)
                .map(|i| f64::from(i) / 100.0)
                .map(|x| [x, f(x)])
                .collect()
        };
        Plot::new("gamma-plot")
            .height(height)
            .x_axis_label("V (or encoded value)")
            .y_axis_label("I")
            .allow_scroll(false)
            .legend(egui_plot::Legend::default().position(corner))
            .show(ui, |plot| {
                plot.line(Line::new(
                    "CRT: I = K·V^γ",
                    PlotPoints::from(samples(&|v| crt_intensity(v, k_crt, gamma))),
                ));
                plot.line(Line::new(
                    "correction: V = (I/K)^(1/γ)",
                    PlotPoints::from(samples(&|i| voltage(i, k_crt, gamma))),
                ));
                plot.line(Line::new(
                    "sRGB decode",
                    PlotPoints::from(samples(&crate::colour::rgb::srgb_decode)),
                ));
            });
    }

    /// The ramps canvas of `size` and each band's caption: in a column `captions_width` wide
    /// beside its band, or, without one, all under the canvas.
    fn ramps_ui(
        &mut self,
        ui: &mut egui::Ui,
        env: &LessonEnv,
        size: Vec2,
        captions_width: Option<f32>,
    ) {
        let area = CanvasArea::allocate(ui, size);
        let (w, h) = area.pixel_size();
        let key = (self.lesson.gamma, self.lesson.k_crt, w, h, env.style);
        if let Some(texture) = self.ramps_preview.texture(ui.ctx(), &key, render_ramps) {
            area.paint(ui, texture);
        }
        for ramp in Ramp::ALL {
            let Some(band) = ramp_rect(ramp, w, h) else {
                continue;
            };
            let top = f64::from(band.top());
            let bottom = f64::from(band.bottom());
            area.label(
                ui,
                glam::DVec2::new(8.0, (top + bottom) / 2.0 + 8.0),
                ramp.name(),
                ui.visuals().text_color(),
            );
            let Some(captions_width) = captions_width else {
                continue;
            };
            let beside = egui::Rect::from_min_max(
                egui::pos2(
                    area.rect.right() + 8.0,
                    area.screen_from_pixmap(glam::DVec2::new(0.0, top)).y,
                ),
                egui::pos2(
                    area.rect.right() + 8.0 + captions_width,
                    area.screen_from_pixmap(glam::DVec2::new(0.0, bottom)).y,
                ),
            );
            let caption = ramp_caption(ramp, self.lesson.gamma, self.lesson.k_crt);
            let layout = egui::Layout::top_down(egui::Align::Min);
            ui.scope_builder(
                egui::UiBuilder::new().max_rect(beside).layout(layout),
                |ui| {
                    ui.add(egui::Label::new(caption).wrap());
                },
            );
        }
        if captions_width.is_none() {
            for ramp in Ramp::ALL {
                let caption = ramp_caption(ramp, self.lesson.gamma, self.lesson.k_crt);
                ui.add(egui::Label::new(caption).wrap());
            }
        }
        area.describe(&format!(
            "gradient ramps at gamma {}: uncorrected, corrected, sRGB",
            cell_text(self.lesson.gamma)
        ));
        self.last_export = Some(Exported::Ramps(key));
    }

    fn halftone_page_ui(&mut self, ui: &mut egui::Ui, env: &LessonEnv) {
        let n = self.lesson.n;
        ui.label(
            RichText::new(format!(
                "The n² + 1 = {} patterns of {n}×{n} dots",
                n * n + 1
            ))
            .strong(),
        );
        let cell_px = (ui.available_width() / (n + 1) as f32 * 0.7 / n as f32).clamp(3.0, 12.0);
        let dot_px = ((cell_px * ui.ctx().pixels_per_point()).round() as u32).clamp(1, MAX_CELL_PX);
        let key = (n, dot_px, env.style);
        self.last_export = Some(Exported::Patterns(key));
        if let Some(texture) = self
            .pattern_preview
            .texture(ui.ctx(), &key, render_patterns)
        {
            let ppp = ui.ctx().pixels_per_point();
            let size = texture.size_vec2() / ppp;
            let response = ui.add(egui::Image::new((texture.id(), size)));
            let text = ui.visuals().text_color();
            for j in 0..=n * n {
                if let Some(cell) = pattern_cell_rect(n, dot_px, j) {
                    let at = response.rect.min
                        + egui::vec2(cell.x() + cell.width() / 2.0, cell.bottom() + 2.0) / ppp;
                    ui.painter().text(
                        at,
                        egui::Align2::CENTER_TOP,
                        format!("j = {j}"),
                        egui::FontId::proportional(12.0),
                        text,
                    );
                }
            }
            response.widget_info(|| {
                egui::WidgetInfo::labeled(
                    egui::Role::Image,
                    true,
                    format!("the {} dither patterns of size {n}", n * n + 1),
                )
            });
        }
        ui.separator();
        self.comparison_table_ui(ui);
        let Some(results) = &self.results else {
            return;
        };
        if results.cropped {
            ui.label(format!(
                "The image is larger than {SHOWN_MAX}×{SHOWN_MAX}: its centre is shown at one dot \
                 per pixel, so the patterns are visible rather than aliased."
            ));
        }
        let ppp = ui.ctx().pixels_per_point();
        // The results wrap into rows across the width; the page scrolls to the rows below.
        ui.horizontal_wrapped(|ui| {
            let width = ui.available_width();
            let caption_height = ui.text_style_height(&egui::TextStyle::Body);
            let show = |ui: &mut egui::Ui, texture: &TextureHandle, caption: &str| {
                // One dot per physical pixel, so the patterns are seen, not aliased;
                // scaled down only when one picture alone is wider than the area.
                let natural = texture.size_vec2() / ppp;
                let shown = natural * (width / natural.x).min(1.0);
                // A wrapping layout moves a cell to the next row only if its size is
                // known before it is laid out.
                let cell = shown + Vec2::new(0.0, ui.spacing().item_spacing.y + caption_height);
                ui.allocate_ui_with_layout(cell, egui::Layout::top_down(egui::Align::Min), |ui| {
                    ui.set_max_width(shown.x);
                    ui.add(egui::Image::new((texture.id(), shown)))
                        .widget_info(|| {
                            egui::WidgetInfo::labeled(egui::Role::Image, true, caption)
                        });
                    ui.add(egui::Label::new(caption).wrap());
                });
            };
            let captions =
                std::iter::once("Original").chain(results.rows.iter().map(|r| r.method.name()));
            for (texture, caption) in results.shown().iter().zip(captions) {
                show(ui, texture, caption);
            }
        });
    }
}

impl Results {
    /// The finished measurement, its pictures not yet textures.
    fn new(key: (Source, u32), finished: Finished) -> Results {
        let (width, height) = finished.size;
        Results {
            key,
            rows: finished.rows,
            textures: Vec::new(),
            staged: Some(Staged::new(finished.pictures, TextureOptions::NEAREST)),
            size: finished.size,
            cropped: width > SHOWN_MAX || height > SHOWN_MAX,
        }
    }

    /// The textures made so far: the original, then one per row.
    fn shown(&self) -> &[TextureHandle] {
        self.staged.as_ref().map_or(&self.textures, Staged::made)
    }
}

fn render_ramps(&(gamma, k_crt, w, h, style): &RampsKey) -> Option<Pixmap> {
    ramps(gamma, k_crt, w, h, style)
}

fn render_patterns(&(n, dot_px, style): &PatternKey) -> Option<Pixmap> {
    pattern_table(n, dot_px, style)
}

/// Picture `i` shown under the table, cropped to the centre if large: the original (0), then
/// each row's result.
fn shown_picture(image: &GreyImage, rows: &[Comparison], i: usize) -> (String, ColorImage) {
    let window = crop_window(image.width, image.height);
    let (name, pixmap) = match i.checked_sub(1).and_then(|i| rows.get(i)) {
        None => (
            "halftone-original",
            pixmap_from_grey(&crop_grey(image, window)),
        ),
        Some(row) => (
            row.method.name(),
            pixmap_from_bitmap(&crop_bitmap(&row.bitmap, window)),
        ),
    };
    let picture = match pixmap {
        Some(p) => crate::app::preview::image(&p),
        None => ColorImage::filled([1, 1], Color32::WHITE),
    };
    (name.to_owned(), picture)
}

/// `(x0, y0, width, height)` of the part shown.
fn crop_window(width: u32, height: u32) -> (u32, u32, u32, u32) {
    let w = width.min(SHOWN_MAX);
    let h = height.min(SHOWN_MAX);
    ((width - w) / 2, (height - h) / 2, w, h)
}

/// The rows `y0..y0 + h`, columns `x0..x0 + w`, of a row-major `width`-wide raster.
fn crop_rows<T: Copy>(data: &[T], width: u32, (x0, y0, w, h): (u32, u32, u32, u32)) -> Vec<T> {
    let mut out = Vec::with_capacity((w * h) as usize);
    for y in y0..y0 + h {
        let start = (y * width + x0) as usize;
        out.extend_from_slice(&data[start..start + w as usize]);
    }
    out
}

fn crop_grey(image: &GreyImage, window: (u32, u32, u32, u32)) -> GreyImage {
    GreyImage {
        width: window.2,
        height: window.3,
        pixels: crop_rows(&image.pixels, image.width, window),
    }
}

fn crop_bitmap(bitmap: &Bitmap, window: (u32, u32, u32, u32)) -> Bitmap {
    Bitmap {
        width: window.2,
        height: window.3,
        ink: crop_rows(&bitmap.ink, bitmap.width, window),
    }
}

impl Linked for AchromaticUi {
    type Setup = AchromaticLesson;

    fn link_setup(&self) -> AchromaticLesson {
        self.lesson.clone()
    }

    fn open_setup(&mut self, lesson: AchromaticLesson) {
        self.history.replace(&mut self.lesson, lesson);
        self.note = None;
    }
}

impl Lesson for AchromaticUi {
    fn controls_ui(&mut self, ui: &mut egui::Ui, _env: &LessonEnv) {
        ui.heading("Achromatic light");
        exercise_ui(ui, LessonId::Achromatic);
        ui.horizontal(|ui| {
            ui.selectable_value(&mut self.page, Page::Levels, "Levels and gamma");
            ui.selectable_value(&mut self.page, Page::Halftoning, "Halftoning");
        });
        ui.separator();
        self.presets_ui(ui);
        ui.separator();
        self.levels_ui(ui);
        ui.separator();
        self.gamma_ui(ui);
        ui.separator();
        self.halftone_controls_ui(ui);
        ui.separator();
        errata_ui(ui, "achromatic-errata", "Where the notes are wrong", ERRATA);
        errata_ui(
            ui,
            "achromatic-notes",
            "Notes on the app",
            crate::lessons::achromatic::NOTES_ON_THE_APP,
        );
    }

    fn canvas_ui(&mut self, ui: &mut egui::Ui, env: &LessonEnv) {
        self.open_arrived(ui.ctx());
        self.update_job(&ui.ctx().clone());
        egui::CentralPanel::default().show(ui, |ui| match self.page {
            Page::Levels if env.narrow => {
                egui::ScrollArea::vertical()
                    .id_salt("levels-page")
                    .show(ui, |ui| self.levels_page_ui(ui, env));
            }
            Page::Levels => self.levels_page_ui(ui, env),
            Page::Halftoning => {
                egui::ScrollArea::vertical()
                    .id_salt("halftone-page")
                    .show(ui, |ui| self.halftone_page_ui(ui, env));
            }
        });
    }

    fn step_key(&mut self, key: Key) {
        match key {
            Key::ArrowRight => self.lesson.k = (self.lesson.k + 1).min(MAX_LEVELS),
            Key::ArrowLeft => self.lesson.k = self.lesson.k.saturating_sub(1).max(1),
            _ => {}
        }
    }

    fn end_frame(&mut self, ctx: &egui::Context) {
        self.history.commit_finished(ctx, &self.lesson);
    }

    snapshot_undo!(lesson);

    fn export_pixmap(&self) -> Option<Pixmap> {
        match self.last_export.as_ref()? {
            Exported::Ramps(key) => render_ramps(key),
            Exported::Patterns(key) => render_patterns(key),
        }
    }
}
