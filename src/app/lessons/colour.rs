//! The Colour lesson's panels (§5.2): a light's power spectrum (chosen or drawn), the CIE colour
//! matching functions, XYZ = k∫P(λ)x̄(λ)dλ with the current sums, chromaticity in the diagram,
//! RGB = M·XYZ with the gamut verdict, YIQ and a black-and-white receiver's view, and metamers.

use std::path::PathBuf;
use std::sync::Arc;

use egui::{Color32, ColorImage, Key, RichText, TextureHandle, TextureOptions, Vec2};
use egui_plot::{Line, Plot, PlotPoints, VLine};
use glam::DVec2;
use serde::{Deserialize, Serialize};
use tiny_skia::Pixmap;

use super::{Lesson, LessonEnv, Linked, snapshot_undo};
use crate::accuracy::Topic;
use crate::accuracy::colour::cmf_variant_name;
use crate::achromatic::halftone::open_picture;
use crate::app::files::{self, Inbox, OpenField};
use crate::app::history::History;
use crate::app::job::{Job, Poll, progress_ui};
use crate::app::preview::Preview;
use crate::app::widgets::canvas::CanvasArea;
use crate::app::widgets::exercise::exercise_ui;
use crate::app::widgets::field;
use crate::app::widgets::hint::press;
use crate::app::widgets::layout::{
    errata_ui, labelled, preset_buttons_ui, reasoning_ui, section_title,
};
use crate::app::widgets::matrix::cell_text;
use crate::app::widgets::readout::Readout;
use crate::app::widgets::staged::{Pictures, Staged};
use crate::canvas::chromaticity::{
    ChromaticityCanvas, ChromaticityLayer, ChromaticityView, D65_XY, locus_labels, render,
};
use crate::colour::cie::{Rule, STEPS_NM, cmf_1nm};
use crate::colour::metamer::metamer_pair;
use crate::colour::rgb::LINEAR_SRGB_FROM_XYZ;
use crate::colour::yiq::{RGB_FROM_YIQ, YIQ_FROM_RGB, channel_images, channel_rows, channel_views};
use crate::lessons::Check;
use crate::lessons::colour::{
    ColourLesson, ColourReport, DRAWN_SAMPLES, ERRATA, KELVIN_RANGE, Source, WAVELENGTH_RANGE_NM,
    drawn_wavelength_nm, presets, test_card,
};
use crate::lessons::registry::LessonId;
use crate::num;
use crate::work::{Step, Task};

/// What the Colour lesson saves between runs.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
#[serde(default)]
pub struct ColourSaved {
    /// The lesson state.
    pub lesson: ColourLesson,
}

impl Check for ColourSaved {
    fn check(&self) -> Result<(), String> {
        self.lesson.check()
    }
}

/// The Colour lesson in the app.
pub struct ColourUi {
    /// The lesson state the panels edit.
    pub lesson: ColourLesson,
    history: History<ColourLesson>,
    diagram: Preview<ChromaticityCanvas>,
    /// The diagram's static part, so that moving a point does not refill the locus.
    diagram_layer: ChromaticityLayer,
    note: Option<String>,
    last_canvas: Option<ChromaticityCanvas>,
    receiver: Receiver,
    readout: Readout,
}

/// The black-and-white receiver's view: a picture and its Y, I and Q channels.
#[derive(Default)]
struct Receiver {
    /// Original, Y, I, Q, once made.
    textures: Option<[TextureHandle; 4]>,
    /// Decoding a user's picture and splitting it, in the background.
    job: Option<Job<Result<Pictures, String>>>,
    /// The views of a finished split, becoming textures.
    uploading: Option<Staged>,
    path_text: String,
    /// Pictures picked in a browser or dropped on the window.
    pictures: Inbox,
    failure: Option<String>,
}

/// The largest side a picture is shown at; larger ones are scaled down before splitting. The
/// four views share half the canvas's width each, under 640 pixels on a 1920-pixel screen.
const RECEIVER_MAX_SIDE: u32 = 640;

impl ColourUi {
    /// The lesson as saved.
    pub fn from_saved(saved: ColourSaved) -> ColourUi {
        ColourUi {
            history: History::new(saved.lesson.clone()),
            lesson: saved.lesson,
            diagram: Preview::new("chromaticity-diagram"),
            diagram_layer: ChromaticityLayer::default(),
            note: None,
            last_canvas: None,
            receiver: Receiver::default(),
            readout: Readout::new(Topic::Colour),
        }
    }

    /// What to save.
    pub fn saved(&self) -> ColourSaved {
        ColourSaved {
            lesson: self.lesson.clone(),
        }
    }

    fn report(&self) -> ColourReport {
        ColourReport::of(
            &self.lesson.spectrum(),
            self.lesson.step_nm,
            self.lesson.rule,
        )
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

    fn source_ui(&mut self, ui: &mut egui::Ui, timings: bool) {
        ui.horizontal_wrapped(|ui| {
            for source in Source::ALL {
                ui.selectable_value(&mut self.lesson.source, source, source.name());
            }
        });
        match self.lesson.source {
            Source::Monochromatic => {
                ui.horizontal(|ui| {
                    labelled(
                        ui,
                        "Wavelength λ",
                        field::slider(&mut self.lesson.wavelength_nm, WAVELENGTH_RANGE_NM)
                            .suffix(" nm")
                            .decimals(1)
                            .name("λ"),
                    );
                });
                ui.label(
                    "Visible light is roughly 400–700 nm; the colour matching functions go on, \
                     very faintly, from 360 to 830 nm.",
                );
            }
            Source::BlackBody => {
                ui.horizontal(|ui| {
                    labelled(
                        ui,
                        "Temperature T",
                        field::slider(&mut self.lesson.kelvin, KELVIN_RANGE)
                            .logarithmic(1000.0)
                            .suffix(" K")
                            .decimals(0)
                            .name("T"),
                    );
                });
                let peak = 2.897_771_955e6 / self.lesson.kelvin;
                ui.label(format!(
                    "Planck's law; its peak is at λ = b/T = {} nm (Wien). The sun is \
                     close to 6000 K.",
                    num::kept(peak, 0)
                ));
            }
            Source::Drawn => {
                ui.label("Drag on the spectrum plot to draw the power at each wavelength.");
                if ui.button("Flatten").clicked() {
                    self.lesson.drawn = vec![50.0; DRAWN_SAMPLES];
                }
            }
            Source::Sodium => {
                ui.label(
                    "Two lines, D₂ at 588.995 nm and D₁ at 589.592 nm, D₂ about twice as strong.",
                );
            }
            Source::Flat | Source::D65 => {}
        }
        ui.horizontal(|ui| {
            let label = ui.label("Integration step Δλ");
            egui::ComboBox::from_id_salt("step")
                .selected_text(format!("{} nm", self.lesson.step_nm))
                .show_ui(ui, |ui| {
                    for step in STEPS_NM {
                        ui.selectable_value(&mut self.lesson.step_nm, step, format!("{step} nm"));
                    }
                })
                .response
                .labelled_by(label.id);
        });
        ui.horizontal(|ui| {
            ui.label("Rule");
            for rule in Rule::ALL {
                ui.selectable_value(&mut self.lesson.rule, rule, rule.name());
            }
        });
        let variant = cmf_variant_name(self.lesson.step_nm, self.lesson.rule);
        self.readout.ui(ui, &variant, timings);
    }

    fn numbers_ui(&mut self, ui: &mut egui::Ui) {
        let report = self.report();
        let xyz = report.xyz;
        ui.label(RichText::new("CIE XYZ").strong());
        ui.monospace(format!(
            "X = k∫P x̄ dλ, Y = k∫P ȳ dλ, Z = k∫P z̄ dλ (k = 683 lm/W, Δλ = {} nm, {})",
            self.lesson.step_nm,
            self.lesson.rule.name()
        ));
        ui.monospace(format!(
            "scaled so Y = 1: X = {}, Y = {}, Z = {}",
            num::kept(xyz.x, 4),
            num::kept(xyz.y, 4),
            num::kept(xyz.z, 4)
        ));
        match report.xy {
            Some(xy) => {
                ui.monospace(format!(
                    "x = X/(X+Y+Z) = {}, y = {}, z = 1 − x − y = {}",
                    num::kept(xy.x, 4),
                    num::kept(xy.y, 4),
                    num::kept(1.0 - xy.x - xy.y, 4)
                ));
            }
            None => {
                ui.label("No light in the visible range: no chromaticity.");
            }
        }
        ui.separator();
        ui.label(RichText::new("RGB = M·XYZ (linear sRGB / Rec. 709, D65 white)").strong());
        mat3_ui(ui, "srgb-matrix", &LINEAR_SRGB_FROM_XYZ);
        let rgb = report.rgb_linear;
        ui.monospace(format!(
            "R = {}, G = {}, B = {}",
            num::kept(rgb.x, 4),
            num::kept(rgb.y, 4),
            num::kept(rgb.z, 4)
        ));
        let g = report.gamut;
        if g.in_gamut {
            ui.colored_label(
                Color32::from_rgb(0x00, 0x9e, 0x73),
                "Inside the sRGB gamut.",
            );
        } else {
            let mut why = Vec::new();
            if g.negative {
                why.push(
                    "a component is negative: the chromaticity is outside the primaries' \
                     triangle, so it is desaturated toward grey of the same luminance",
                );
            }
            if g.over_one {
                why.push("a component is above 1: it is scaled down until the largest is 1");
            }
            ui.colored_label(
                Color32::from_rgb(0xd5, 0x5e, 0x00),
                format!("Out of gamut: {}.", why.join("; ")),
            );
        }
        let [r8, g8, b8] = report.srgb8;
        ui.monospace(format!(
            "shown as linear ({}, {}, {}) → sRGB-encoded 8-bit ({r8}, {g8}, {b8})",
            num::kept(g.displayed.x, 3),
            num::kept(g.displayed.y, 3),
            num::kept(g.displayed.z, 3)
        ));
        ui.separator();
        ui.label(RichText::new("YIQ (the notes' matrix, NTSC 1953)").strong());
        mat3_ui(ui, "yiq-matrix", &YIQ_FROM_RGB);
        ui.label("and back, its inverse:");
        mat3_ui(ui, "rgb-from-yiq", &RGB_FROM_YIQ);
        let yiq = report.yiq;
        ui.monospace(format!(
            "Y = {}, I = {}, Q = {} (applied to the sRGB-encoded values, as NTSC applied \
             it to gamma-corrected signals)",
            num::kept(yiq.x, 4),
            num::kept(yiq.y, 4),
            num::kept(yiq.z, 4)
        ));
    }

    fn spectrum_plot_ui(&mut self, ui: &mut egui::Ui, height: f32) {
        let spectrum = self.lesson.spectrum();
        let drawing = self.lesson.source == Source::Drawn;
        let power: Vec<[f64; 2]> = match spectrum.lines() {
            Some(_) => Vec::new(),
            None => (360..=830)
                .step_by(2)
                .map(|nm| [f64::from(nm), spectrum.power(f64::from(nm))])
                .collect(),
        };
        let lines = spectrum.lines().unwrap_or_default();
        let response = Plot::new("spectrum-plot")
            .height(height)
            .x_axis_label("λ (nm)")
            .y_axis_label("P(λ)")
            .include_x(360.0)
            .include_x(830.0)
            .include_y(0.0)
            .include_y(110.0)
            .allow_drag(!drawing)
            .allow_zoom(!drawing)
            .allow_scroll(false)
            .allow_boxed_zoom(!drawing)
            .show(ui, |plot| {
                if !power.is_empty() {
                    plot.line(Line::new("P(λ)", PlotPoints::from(power)).width(2.0));
                }
                for (nm, p) in &lines {
                    plot.line(
                        Line::new(
                            format!("{nm} nm"),
                            PlotPoints::from(vec![[*nm, 0.0], [*nm, *p]]),
                        )
                        .width(3.0),
                    );
                }
                plot.pointer_coordinate()
            });
        if drawing
            && (response.response.dragged() || response.response.clicked())
            && let Some(at) = response.inner
        {
            let i = ((at.x - drawn_wavelength_nm(0)) / 10.0).round();
            if (0.0..DRAWN_SAMPLES as f64).contains(&i) {
                self.lesson.drawn[i as usize] = at.y.clamp(0.0, 100.0);
            }
        }
    }

    fn cmf_plot_ui(&self, ui: &mut egui::Ui, height: f32) {
        let table = cmf_1nm();
        let series = |k: usize| -> Vec<[f64; 2]> {
            table
                .samples()
                .iter()
                .step_by(2)
                .map(|(nm, v)| [*nm, v[k]])
                .collect()
        };
        let marker = match self.lesson.source {
            Source::Monochromatic => Some(self.lesson.wavelength_nm),
            _ => None,
        };
        Plot::new("cmf-plot")
            .height(height)
            .x_axis_label("λ (nm)")
            .y_axis_label("x̄, ȳ, z̄")
            .allow_scroll(false)
            .legend(egui_plot::Legend::default())
            .show(ui, |plot| {
                plot.line(
                    Line::new("x̄", PlotPoints::from(series(0)))
                        .color(Color32::from_rgb(0xd5, 0x5e, 0x00)),
                );
                plot.line(
                    Line::new("ȳ", PlotPoints::from(series(1)))
                        .color(Color32::from_rgb(0x00, 0x9e, 0x73)),
                );
                plot.line(
                    Line::new("z̄", PlotPoints::from(series(2)))
                        .color(Color32::from_rgb(0x00, 0x72, 0xb2)),
                );
                if let Some(nm) = marker {
                    plot.add(
                        VLine::new(format!("λ = {} nm", num::kept(nm, 0)), nm)
                            .color(Color32::from_rgb(0xcc, 0x79, 0xa7))
                            .width(2.0),
                    );
                }
            });
    }

    /// Draws the diagram at `size`; returns how far its text reaches right of it (the y
    /// numbers sit past the red end's wavelengths), for the column beside it to start after.
    fn diagram_ui(&mut self, ui: &mut egui::Ui, env: &LessonEnv, size: Vec2) -> f32 {
        let area = CanvasArea::allocate(ui, size);
        let (w, h) = area.pixel_size();
        let report = self.report();
        let canvas = ChromaticityCanvas {
            width: w,
            height: h,
            style: env.style,
            current: report.xy,
            picked: self.lesson.picked_xy.map(DVec2::from_array),
        };
        let view = canvas.view();
        if (area.response.dragged() || area.response.clicked())
            && let Some(pos) = area.response.interact_pointer_pos()
        {
            let xy = view.xy_from_canvas(area.pixmap_from_screen(pos));
            // A chromaticity is 0–1 in x and y; a click on the margin picks the nearest edge.
            let pick = |v: f64| ((v * 1000.0).round() / 1000.0).clamp(0.0, 1.0);
            self.lesson.picked_xy = Some([pick(xy.x), pick(xy.y)]);
        }
        if let Some(texture) = self
            .diagram
            .texture(ui.ctx(), &canvas, |c| self.diagram_layer.render(c))
        {
            area.paint(ui, texture);
        }
        let locus = locus_labels();
        // A phone's diagram is a third of a desktop's: smaller wavelengths let more of them fit.
        let font = if env.narrow {
            AXIS_FONT
        } else {
            WAVELENGTH_FONT
        };
        let wavelengths: Vec<DiagramText> = locus
            .iter()
            .map(|&(nm, xy)| wavelength_label(ui, &area, &view, (nm, xy), font))
            .collect();
        let (mut row, mut column) = axis_numbers(ui, &area, &view);
        if env.narrow {
            // A phone's canvas is all the diagram has: its margin, a tenth of a small side,
            // can be narrower than a number.
            for number in row.iter_mut().chain(column.iter_mut()) {
                number.rect = within(number.rect, area.rect);
            }
        }
        let mut right = area.rect.right();
        // The current point's label first: it says where the colour is.
        let mut placed: Vec<egui::Rect> = Vec::new();
        if let Some(xy) = report.xy {
            let at = area.screen_from_pixmap(view.canvas_from_xy(xy));
            // A phone's axis numbers stay where they are, so the label keeps off them and on
            // the canvas; a wide diagram moves its numbers instead (make_room).
            let (numbers, bounds) = if env.narrow {
                let numbers = row.iter().chain(&column).map(|n| n.rect).collect();
                (numbers, area.rect)
            } else {
                (Vec::new(), egui::Rect::EVERYTHING)
            };
            let label = current_label(ui, at, &numbers, bounds);
            placed.push(label.rect);
            label.ui(ui, &area, 0);
        }
        if env.narrow {
            // Then the axis numbers: they say where things are.
            placed.extend(row.iter().chain(&column).map(|n| n.rect));
            let nm = locus.iter().map(|&(nm, _)| nm);
            let kept = thinned(&wavelengths, nm, &mut placed, area.rect);
            for (i, (label, keep)) in wavelengths.into_iter().zip(kept).enumerate() {
                if keep {
                    label.ui(ui, &area, i);
                }
            }
            for (i, number) in row.into_iter().chain(column).enumerate() {
                number.ui(ui, &area, i);
            }
        } else {
            // Every wavelength that covers no other, the 20 nm ones first: where the locus
            // bends tightly (500–530 nm, 570–620 nm) larger text leaves room for fewer.
            let nm = locus.iter().map(|&(nm, _)| nm);
            let kept = thinned(&wavelengths, nm, &mut placed, egui::Rect::EVERYTHING);
            for (i, (label, keep)) in wavelengths.into_iter().zip(kept).enumerate() {
                if keep {
                    right = right.max(label.rect.right());
                    label.ui(ui, &area, i);
                }
            }
            make_room(&mut placed, &mut row, &mut column);
            for (i, number) in row.into_iter().chain(column).enumerate() {
                right = right.max(number.rect.right());
                number.ui(ui, &area, i);
            }
        }
        area.describe(&format!(
            "chromaticity diagram, current colour at {}",
            report.xy.map_or("none".to_owned(), |xy| format!(
                "x {} y {}",
                num::kept(xy.x, 4),
                num::kept(xy.y, 4)
            ))
        ));
        self.last_canvas = Some(canvas);
        right - area.rect.right()
    }

    fn picked_ui(&mut self, ui: &mut egui::Ui) {
        let Some(picked) = self.lesson.picked() else {
            ui.label(format!(
                "To see the colour of any chromaticity, {} or drag in the diagram.",
                press(ui.ctx())
            ));
            return;
        };
        ui.horizontal(|ui| {
            swatch_ui(ui, picked.srgb8, 40.0);
            ui.vertical(|ui| {
                ui.monospace(format!(
                    "picked x = {}, y = {}",
                    num::kept(picked.xy.x, 3),
                    num::kept(picked.xy.y, 3)
                ));
                if !picked.physical {
                    ui.label("Outside the spectral locus: no light has this chromaticity.");
                } else if !picked.in_srgb_gamut {
                    ui.label("A real colour, but outside the sRGB triangle: shown desaturated.");
                } else {
                    ui.label("Inside the sRGB triangle: shown exactly (at its brightest).");
                }
            });
        });
    }

    fn metamers_ui(&self, ui: &mut egui::Ui) {
        let (a, b) = metamer_pair();
        let ra = ColourReport::of(&a, 5, Rule::Trapezoid);
        let rb = ColourReport::of(&b, 5, Rule::Trapezoid);
        ui.label(
            "Two different spectra, one colour: the eye (and XYZ) sees three numbers, not the \
             spectrum.",
        );
        let names = ["yellow band (570–590 nm)", "red 620 nm + green 540 nm"];
        for (name, report) in names.into_iter().zip([ra, rb]) {
            ui.horizontal(|ui| {
                swatch_ui(ui, report.srgb8, 28.0);
                ui.monospace(format!(
                    "{name}: X = {}, Y = {}, Z = {}",
                    num::kept(report.xyz.x, 4),
                    num::kept(report.xyz.y, 4),
                    num::kept(report.xyz.z, 4)
                ));
            });
        }
    }
}

impl ColourUi {
    fn receiver_ui(&mut self, ui: &mut egui::Ui) {
        ui.label(RichText::new("A black-and-white receiver shows only Y").strong());
        let r = &mut self.receiver;
        if r.textures.is_none() && r.job.is_none() && r.uploading.is_none() {
            let card = split(test_card(360, 240));
            r.uploading = Some(Staged::new(pictures(card), TextureOptions::LINEAR));
        }
        if let Some(job) = &mut r.job {
            match job.poll() {
                Poll::Running(fraction) => {
                    if progress_ui(ui, &job.label, fraction) {
                        job.cancel();
                    }
                }
                Poll::Done(Ok(pictures)) => {
                    r.uploading = Some(Staged::new(pictures, TextureOptions::LINEAR));
                    r.failure = None;
                    r.job = None;
                }
                Poll::Done(Err(message)) | Poll::Failed(message) => {
                    r.failure = Some(message);
                    r.job = None;
                }
                Poll::Stopped => r.job = None,
            }
        }
        if let Some(staged) = &mut r.uploading
            && let Some(made) = staged.upload_next(ui.ctx())
        {
            r.textures = <[TextureHandle; 4]>::try_from(made).ok();
            r.uploading = None;
        }
        ui.horizontal_wrapped(|ui| {
            let field = OpenField {
                label: "Picture file",
                button: "Open",
                accept: files::PICTURES,
                hint: "A PNG or JPEG file, or drop one on the window; the built-in card is shown \
                       until one opens",
                width: 140.0,
            };
            if let Some(path) = files::open_ui(ui, &r.pictures, &mut r.path_text, &field) {
                let task = Receiving::Open(path);
                r.job = Some(Job::start(ui.ctx(), "Decoding…", task));
            }
        });
        r.pictures.collect_dropped(ui.ctx());
        for file in r.pictures.take() {
            match file {
                Ok(file) => {
                    r.path_text = file.path.display().to_string();
                    let task = Receiving::Decode(files::Decode::Start(file));
                    r.job = Some(Job::start(ui.ctx(), "Decoding…", task));
                }
                Err(message) => r.failure = Some(message),
            }
        }
        if let Some(message) = &r.failure {
            ui.colored_label(ui.visuals().error_fg_color, message);
        }
        if let Some(textures) = &r.textures {
            // Two columns across the width where every caption fits its column unbroken (one
            // where not: a phone's), and two rows of picture and caption in the height left,
            // where that leaves a legible picture; the panel scrolls to what is below.
            let names = ["colour", "Y (luma)", "I (orange–cyan)", "Q (purple–green)"];
            let spacing = ui.spacing().item_spacing;
            let body = egui::TextStyle::Body.resolve(ui.style()).size;
            let widest = names
                .iter()
                .map(|name| diagram_galley(ui, name, body).size().x)
                .fold(0.0, f32::max);
            let columns = if ui.available_width() / 2.0 - spacing.x >= widest {
                2
            } else {
                1
            };
            let column = ui.available_width() / columns as f32 - spacing.x;
            let caption = ui.text_style_height(&egui::TextStyle::Body) + spacing.y;
            let row_height = ui.available_height() / 2.0 - caption - spacing.y;
            let size = textures[0].size_vec2();
            let width = column
                .min((row_height * size.x / size.y.max(1.0)).max(RECEIVER_MIN_WIDTH))
                .max(40.0);
            egui::Grid::new("receiver")
                .num_columns(columns)
                .show(ui, |ui| {
                    for (i, (texture, name)) in textures.iter().zip(names).enumerate() {
                        let size = texture.size_vec2();
                        let shown = size * (width / size.x);
                        ui.vertical(|ui| {
                            ui.set_max_width(shown.x.max(column));
                            ui.add(egui::Image::new((texture.id(), shown)))
                                .widget_info(|| {
                                    egui::WidgetInfo::labeled(egui::Role::Image, true, name)
                                });
                            ui.add(egui::Label::new(name).wrap());
                        });
                        if (i + 1) % columns == 0 {
                            ui.end_row();
                        }
                    }
                });
        }
    }
}

/// The picture and its three channel views.
fn split(image: image::RgbaImage) -> [image::RgbaImage; 4] {
    let [y, i, q] = channel_images(&image);
    [image, y, i, q]
}

/// A picture decoded (see [`files::Decode`]; a browser bounds its size, see
/// `MAX_DECODED_PIXELS`), brought to its shown size in the next step and split into its channel
/// views in the last: steps short enough for a browser's frame.
enum Receiving {
    /// A file the desktop reads from its path.
    Open(PathBuf),
    /// A file's bytes, picked in a browser or dropped.
    Decode(files::Decode),
    Shrink(image::DynamicImage),
    /// The picture and its views, filled up to `row`.
    Split {
        image: image::RgbaImage,
        views: [image::RgbaImage; 3],
        row: u32,
    },
    Spent,
}

/// Rows of the channel views made in one step.
const SPLIT_ROWS_PER_STEP: u32 = 128;

impl Task for Receiving {
    type Output = Result<Pictures, String>;

    fn step(&mut self) -> Step<Self::Output> {
        let decoded = match std::mem::replace(self, Receiving::Spent) {
            Receiving::Open(path) => open_picture(&path),
            Receiving::Decode(mut decode) => match decode.step() {
                Step::Pending(_) => {
                    *self = Receiving::Decode(decode);
                    return Step::Pending(0.1);
                }
                Step::Done(decoded) => decoded,
            },
            Receiving::Shrink(picture) => {
                let image = shown_size(picture);
                let views = channel_views(&image);
                *self = Receiving::Split {
                    image,
                    views,
                    row: 0,
                };
                return Step::Pending(0.6);
            }
            Receiving::Split {
                image,
                mut views,
                row,
            } => {
                let end = row + SPLIT_ROWS_PER_STEP;
                channel_rows(&image, &mut views, row..end);
                if end < image.height() {
                    let fraction = 0.6 + 0.4 * end as f32 / image.height() as f32;
                    *self = Receiving::Split {
                        image,
                        views,
                        row: end,
                    };
                    return Step::Pending(fraction);
                }
                let [y, i, q] = views;
                return Step::Done(Ok(pictures([image, y, i, q])));
            }
            // A finished task is not stepped again (see `Task`).
            Receiving::Spent => return Step::Pending(1.0),
        };
        match decoded {
            Ok(picture) => {
                *self = Receiving::Shrink(picture);
                Step::Pending(0.4)
            }
            Err(e) => Step::Done(Err(e.to_string())),
        }
    }

    fn waiting(&self) -> bool {
        matches!(self, Receiving::Decode(decode) if decode.waiting())
    }
}

/// A picture scaled down to at most [`RECEIVER_MAX_SIDE`] on its longer side.
fn shown_size(image: image::DynamicImage) -> image::RgbaImage {
    let image = if image.width().max(image.height()) > RECEIVER_MAX_SIDE {
        image.thumbnail(RECEIVER_MAX_SIDE, RECEIVER_MAX_SIDE)
    } else {
        image
    };
    image.to_rgba8()
}

/// The picture and its Y, I and Q views as named pictures for textures.
fn pictures(images: [image::RgbaImage; 4]) -> Pictures {
    let names = ["receiver-colour", "receiver-y", "receiver-i", "receiver-q"];
    names
        .into_iter()
        .zip(images)
        .map(|(name, image)| {
            let size = [image.width() as usize, image.height() as usize];
            let picture = ColorImage::from_rgba_unmultiplied(size, image.as_raw());
            (name.to_owned(), picture)
        })
        .collect()
}

/// The narrowest a receiver picture is made to fit the height, in points.
const RECEIVER_MIN_WIDTH: f32 = 120.0;

/// The diagram's wavelength labels and axis numbers, in points.
const WAVELENGTH_FONT: f32 = 15.0;
const AXIS_FONT: f32 = 13.0;

fn diagram_galley(ui: &egui::Ui, text: &str, size: f32) -> Arc<egui::Galley> {
    let font = egui::FontId::proportional(size);
    let color = ui.visuals().text_color();
    ui.painter().layout_no_wrap(text.to_owned(), font, color)
}

/// Paints `galley` in `rect` on a translucent backing, so it reads over the diagram's lines.
fn paint_diagram_text(ui: &egui::Ui, rect: egui::Rect, galley: Arc<egui::Galley>) {
    let backing = ui.visuals().extreme_bg_color.gamma_multiply(0.7);
    ui.painter().rect_filled(rect.expand(1.0), 2.0, backing);
    let color = ui.visuals().text_color();
    ui.painter().galley(rect.min, galley, color);
}

/// A piece of the diagram's text, in screen space: a wavelength, an axis number or the current
/// point's label, each a label for screen readers and tests.
struct DiagramText {
    text: String,
    rect: egui::Rect,
    galley: Arc<egui::Galley>,
}

impl DiagramText {
    /// Paints it and gives it its label; `i` tells apart numbers that read the same.
    fn ui(self, ui: &egui::Ui, area: &CanvasArea, i: usize) {
        let id = area
            .response
            .id
            .with(("diagram text", self.text.as_str(), i));
        ui.interact(self.rect, id, egui::Sense::hover())
            .widget_info(|| egui::WidgetInfo::labeled(egui::Role::Label, true, &self.text));
        paint_diagram_text(ui, self.rect, self.galley);
    }
}

/// `rect` moved the least way that puts it inside `bounds` (where it fits).
fn within(rect: egui::Rect, bounds: egui::Rect) -> egui::Rect {
    let shift = |low: f32, high: f32, min: f32, max: f32| {
        if low < min {
            min - low
        } else if high > max {
            (max - high).max(min - low)
        } else {
            0.0
        }
    };
    rect.translate(Vec2::new(
        shift(rect.left(), rect.right(), bounds.left(), bounds.right()),
        shift(rect.top(), rect.bottom(), bounds.top(), bounds.bottom()),
    ))
}

/// The label "current" beside the current point at `at`: above right of it, or where that
/// covers one of `numbers` or leaves `bounds`, above left, below right or below left.
fn current_label(
    ui: &egui::Ui,
    at: egui::Pos2,
    numbers: &[egui::Rect],
    bounds: egui::Rect,
) -> DiagramText {
    use egui::Align2;
    let galley = diagram_galley(ui, "current", WAVELENGTH_FONT);
    let size = galley.size();
    let sides = [
        (Align2::LEFT_BOTTOM, Vec2::new(6.0, -6.0)),
        (Align2::RIGHT_BOTTOM, Vec2::new(-6.0, -6.0)),
        (Align2::LEFT_TOP, Vec2::new(6.0, 6.0)),
        (Align2::RIGHT_TOP, Vec2::new(-6.0, 6.0)),
    ]
    .map(|(align, offset)| align.anchor_size(at + offset, size));
    let clear =
        |r: &egui::Rect| bounds.contains_rect(*r) && !numbers.iter().any(|n| n.intersects(*r));
    let rect = sides.into_iter().find(clear).unwrap_or(sides[0]);
    DiagramText {
        text: "current".to_owned(),
        rect,
        galley,
    }
}

/// The label of the locus at `nm`, `font` points high, outward from the white point, so it sits outside the locus.
fn wavelength_label(
    ui: &egui::Ui,
    area: &CanvasArea,
    view: &ChromaticityView,
    (nm, xy): (f64, DVec2),
    font: f32,
) -> DiagramText {
    let out = (xy - D65_XY).normalize_or_zero();
    let at = area.screen_from_pixmap(view.canvas_from_xy(xy + 0.035 * out));
    let (align, nudge) = if out.x < 0.0 {
        (egui::Align::Max, -6.0)
    } else {
        (egui::Align::Min, 6.0)
    };
    let text = format!("{} nm", num::kept(nm, 0));
    let galley = diagram_galley(ui, &num::kept(nm, 0), font);
    let rect = egui::Align2([align, egui::Align::Center])
        .anchor_size(at + Vec2::new(nudge, 0.0), galley.size());
    DiagramText { text, rect, galley }
}

/// Which of `labels` (at wavelengths `nm`) the diagram keeps: every 20 nm first, then the
/// 10 nm between them, each only where it covers nothing `placed` and stays within `bounds`
/// (a phone's canvas; anywhere beside a wide one). Its tick stays either way. Spacing by the
/// measured text, not by a count, keeps as many as fit.
fn thinned(
    labels: &[DiagramText],
    nm: impl Iterator<Item = f64>,
    placed: &mut Vec<egui::Rect>,
    bounds: egui::Rect,
) -> Vec<bool> {
    let mut order: Vec<(bool, usize)> = nm.map(|nm| nm % 20.0 != 0.0).zip(0..).collect();
    order.sort();
    let mut kept = vec![false; labels.len()];
    for (_, i) in order {
        let rect = labels[i].rect;
        if bounds.contains_rect(rect) && !placed.iter().any(|r| r.intersects(rect)) {
            placed.push(rect);
            kept[i] = true;
        }
    }
    kept
}

/// The numbers on the diagram's axes, in screen space: x every 0.1 below y = 0 (the `row`),
/// and y every 0.1 from 0.1 in one `column` right of x = 0.8. On a canvas too small for every
/// number, every other one.
fn axis_numbers(
    ui: &egui::Ui,
    area: &CanvasArea,
    view: &ChromaticityView,
) -> (Vec<DiagramText>, Vec<DiagramText>) {
    let widest = diagram_galley(ui, "0.0", AXIS_FONT).size();
    let spacing = 0.1 * view.scale as f32 / area.pixels_per_point;
    let every = if spacing >= widest.x + 4.0 { 1 } else { 2 };
    let number = |i: u32, xy: DVec2, align: egui::Align2, outward: Vec2| {
        let text = num::kept(f64::from(i) / 10.0, 1);
        let galley = diagram_galley(ui, &text, AXIS_FONT);
        let at = area.screen_from_pixmap(view.canvas_from_xy(xy)) + 4.0 * outward;
        let rect = align.anchor_size(at, galley.size());
        DiagramText { text, rect, galley }
    };
    let row = (0..=8)
        .step_by(every)
        .map(|i| {
            let xy = DVec2::new(f64::from(i) / 10.0, 0.0);
            number(i, xy, egui::Align2::CENTER_TOP, Vec2::new(0.0, 1.0))
        })
        .collect();
    let column = (1..=9)
        .step_by(every)
        .map(|i| {
            let xy = DVec2::new(ChromaticityView::XY_MAX.x, f64::from(i) / 10.0);
            number(i, xy, egui::Align2::LEFT_CENTER, Vec2::new(1.0, 0.0))
        })
        .collect();
    (row, column)
}

/// Moves the axis numbers past the text already `placed`, as a wide diagram has room to: each
/// x number down past what it would cover (the wavelengths crowd the lower left), and the y
/// column right as a whole past the wavelengths there (the left edge is where 480–520 nm sit).
fn make_room(placed: &mut Vec<egui::Rect>, row: &mut [DiagramText], column: &mut [DiagramText]) {
    let down = Vec2::new(0.0, 1.0);
    for number in row.iter_mut() {
        while let Some(other) = placed.iter().find(|r| r.intersects(number.rect)) {
            number.rect = number
                .rect
                .translate(down * (other.bottom() - number.rect.top() + 1.0));
        }
        placed.push(number.rect);
    }
    let shift = column
        .iter()
        .flat_map(|n| placed.iter().filter(|r| r.intersects(n.rect)))
        .map(|other| other.right() + 1.0)
        .fold(f32::NEG_INFINITY, f32::max)
        - column.first().map_or(0.0, |n| n.rect.left());
    for number in column {
        number.rect = number.rect.translate(Vec2::new(shift.max(0.0), 0.0));
    }
}

fn swatch_ui(ui: &mut egui::Ui, srgb8: [u8; 3], size: f32) {
    let (rect, response) = ui.allocate_exact_size(Vec2::splat(size), egui::Sense::hover());
    let [r, g, b] = srgb8;
    ui.painter()
        .rect_filled(rect, 3.0, Color32::from_rgb(r, g, b));
    ui.painter().rect_stroke(
        rect,
        3.0,
        egui::Stroke::new(1.0, ui.visuals().text_color()),
        egui::StrokeKind::Inside,
    );
    response.widget_info(|| {
        egui::WidgetInfo::labeled(egui::Role::Image, true, format!("swatch {r} {g} {b}"))
    });
}

fn mat3_ui(ui: &mut egui::Ui, id: &str, m: &glam::DMat3) {
    egui::Grid::new(id).num_columns(3).show(ui, |ui| {
        for r in 0..3 {
            for c in 0..3 {
                ui.monospace(cell_text(m.col(c)[r]));
            }
            ui.end_row();
        }
    });
}

impl Linked for ColourUi {
    type Setup = ColourLesson;

    fn link_setup(&self) -> ColourLesson {
        self.lesson.clone()
    }

    fn open_setup(&mut self, lesson: ColourLesson) {
        self.history.replace(&mut self.lesson, lesson);
        self.note = None;
    }
}

impl Lesson for ColourUi {
    fn controls_ui(&mut self, ui: &mut egui::Ui, env: &LessonEnv) {
        ui.heading("Chromatic light");
        exercise_ui(ui, LessonId::Colour);
        reasoning_ui(ui, &crate::lessons::colour::WHY_THREE_NUMBERS, |_| {});
        self.presets_ui(ui);
        ui.separator();
        self.source_ui(ui, env.timings);
        ui.separator();
        self.numbers_ui(ui);
        ui.separator();
        egui::CollapsingHeader::new(section_title(ui, "Metamers"))
            .id_salt("metamers")
            .default_open(true)
            .show(ui, |ui| self.metamers_ui(ui));
        ui.separator();
        errata_ui(ui, "colour-errata", "Where the notes are wrong", ERRATA);
    }

    fn canvas_ui(&mut self, ui: &mut egui::Ui, env: &LessonEnv) {
        egui::CentralPanel::default().show(ui, |ui| {
            let available = ui.available_size();
            let plot_height = (available.y * 0.28).max(120.0);
            ui.horizontal_top(|ui| {
                let report = self.report();
                // On a phone a swatch as high as the plot would leave the plot no width.
                let swatch = if env.narrow {
                    plot_height.min(0.25 * available.x)
                } else {
                    plot_height
                };
                swatch_ui(ui, report.srgb8, swatch);
                ui.vertical(|ui| {
                    ui.set_width(ui.available_width());
                    self.spectrum_plot_ui(ui, plot_height);
                });
            });
            self.cmf_plot_ui(ui, plot_height * 0.8);
            ui.horizontal_top(|ui| {
                let side = ui.available_height().min(ui.available_width() * 0.6);
                let overhang = self.diagram_ui(ui, env, Vec2::splat(side));
                ui.add_space(overhang);
                ui.vertical(|ui| {
                    egui::ScrollArea::vertical()
                        .id_salt("colour-picked-and-receiver")
                        .show(ui, |ui| {
                            self.picked_ui(ui);
                            ui.separator();
                            self.receiver_ui(ui);
                        });
                });
            });
        });
    }

    fn step_key(&mut self, key: Key) {
        if self.lesson.source == Source::Monochromatic {
            let nm = &mut self.lesson.wavelength_nm;
            let (low, high) = WAVELENGTH_RANGE_NM.into_inner();
            match key {
                Key::ArrowRight => *nm = (*nm + 1.0).min(high),
                Key::ArrowLeft => *nm = (*nm - 1.0).max(low),
                _ => {}
            }
        }
    }

    fn end_frame(&mut self, ctx: &egui::Context) {
        self.history.commit_finished(ctx, &self.lesson);
    }

    snapshot_undo!(lesson);

    fn export_pixmap(&self) -> Option<Pixmap> {
        self.last_canvas.as_ref().and_then(render)
    }
}
