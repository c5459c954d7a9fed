//! The Circles lesson's panels: centre and radius, the four variants, the duplicates overlay,
//! presets, stepping and quiz, the current decision with the notes' formulas substituted, the
//! eight mirrors, Figures 3 and 4, and the step table.

use crate::app::widgets::exercise::exercise_ui;
use crate::app::widgets::hint::{Hint, press};
use egui::{Color32, RichText};
use glam::{DVec2, IVec2, UVec2};
use serde::{Deserialize, Serialize};
use tiny_skia::Pixmap;

use super::{Lesson, LessonEnv, Linked, stepped_link, stepped_tail};
use crate::accuracy::Topic;
use crate::app::history::History;
use crate::app::job::{Job, Poll, progress_ui};
use crate::app::preview::Preview;
use crate::app::widgets::canvas::texels_per_point;
use crate::app::widgets::check_table::CheckPanel;
use crate::app::widgets::explanation::{explanation_text, explanation_ui};
use crate::app::widgets::field;
use crate::app::widgets::handles::{Handle, describe_ui, pixel_text};
use crate::app::widgets::layout::{
    ViewRequest, bottom_split_ui, errata_ui, section_title, view_toolbar_ui,
};
use crate::app::widgets::listing::listing_ui;
use crate::app::widgets::pixel_grid::{GridDrag, PixelGrid};
use crate::app::widgets::readout::Readout;
use crate::app::widgets::step_table::{Column, step_table_ui};
use crate::app::widgets::stepper::stepper_ui;
use crate::canvas::circles::{CircleCanvas, render, render_trace};
use crate::canvas::grid::GridView;
use crate::canvas::palette::Palette;
use crate::lessons::Check;
use crate::lessons::circles::{
    CircleLesson, CircleSetup, Comparing, ERRATA, VariantRow, figure_3, figure_4,
    figures_3_4_title, presets, table_csv,
};
use crate::lessons::explain::ExplainStep;
use crate::lessons::registry::LessonId;
use crate::link::CirclesSetup;
use crate::num;
use crate::raster::circle::{CircleChoice, CircleTrace, CircleVariant, Octant, max_radius};
use crate::raster::step_table::StepTrace;

/// What the Circles lesson saves between runs.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
#[serde(default)]
pub struct CirclesSaved {
    /// The lesson state.
    pub lesson: CircleLesson,
    /// The canvas view; `None` until first shown, which then fits the circle.
    pub view: Option<GridView>,
}

impl Check for CirclesSaved {
    fn check(&self) -> Result<(), String> {
        self.lesson.check()?;
        self.view.as_ref().map_or(Ok(()), Check::check)
    }
}

/// The Circles lesson in the app.
pub struct CirclesUi {
    /// The lesson state the panels edit.
    pub lesson: CircleLesson,
    /// Which part of the grid is shown.
    pub view: GridView,
    fit_pending: bool,
    /// The view Fit last made and the canvas size it was made for: while the view is still
    /// that one, a new canvas size (a window resized, a phone turned, a panel opened) fits it
    /// again.
    fitted: Option<(GridView, DVec2)>,
    /// The trace of the current setup: the `f32` variant costs a run of the octant to build.
    trace: Option<(CircleSetup, CircleTrace)>,
    /// Every variant's trace of a circle, for the side-by-side comparison: the last finished.
    variants: Option<(CircleSetup, Vec<VariantRow>)>,
    /// The comparison under way, and the circle it is for.
    compare_job: Option<(CircleSetup, Job<Vec<VariantRow>>)>,
    /// The circle whose comparison failed, and why: not compared again until the circle changes.
    compare_failure: Option<(CircleSetup, String)>,
    history: History<CircleSetup>,
    /// The canvas texture.
    pub preview: Preview<CircleCanvas>,
    drag: Option<GridDrag>,
    note: Option<String>,
    followed_position: u64,
    /// The centre and radius the view last followed ([`CirclesUi::follow_edit`]).
    followed_circle: (IVec2, i64),
    last_canvas: Option<CircleCanvas>,
    readout: Readout,
    /// The "Check my table" section.
    check: CheckPanel,
}

impl CirclesUi {
    /// The lesson as saved.
    pub fn from_saved(saved: CirclesSaved) -> CirclesUi {
        let mut lesson = saved.lesson;
        lesson.clamp();
        let fit_pending = saved.view.is_none();
        let view = saved.view.unwrap_or_default();
        let (low, high) = (*GridView::CELL_RANGE.start(), *GridView::CELL_RANGE.end());
        let view = GridView {
            cell: view.cell.clamp(low, high),
            ..view
        };
        CirclesUi {
            fit_pending,
            fitted: None,
            trace: None,
            variants: None,
            compare_job: None,
            compare_failure: None,
            history: History::new(lesson.setup()),
            followed_position: lesson.stepper.position,
            followed_circle: (lesson.center, lesson.radius),
            lesson,
            view,
            preview: Preview::new("circles-canvas"),
            drag: None,
            note: None,
            last_canvas: None,
            readout: Readout::new(Topic::Circles),
            check: CheckPanel::default(),
        }
    }

    /// What to save.
    pub fn saved(&self) -> CirclesSaved {
        CirclesSaved {
            lesson: self.lesson.clone(),
            view: Some(self.view),
        }
    }

    /// The trace of the current setup, built once per setup.
    pub fn trace(&mut self) -> CircleTrace {
        let setup = self.lesson.setup();
        match &self.trace {
            Some((cached, trace)) if *cached == setup => trace.clone(),
            _ => {
                let trace = setup.trace();
                self.trace = Some((setup, trace.clone()));
                trace
            }
        }
    }

    /// Shows every variant on the current circle at the current step, compared in a
    /// background job (the `f32` variant's octant can take seconds) when the circle changed.
    fn compare_ui(&mut self, ui: &mut egui::Ui) {
        let setup = CircleSetup {
            variant: CircleVariant::Integer,
            show_duplicates: false,
            ..self.lesson.setup()
        };
        let current = self.variants.as_ref().is_some_and(|(s, _)| *s == setup);
        let running = self.compare_job.as_ref().is_some_and(|(s, _)| *s == setup);
        let failed = self.compare_failure.as_ref().filter(|(s, _)| *s == setup);
        if let Some((_, why)) = failed {
            ui.colored_label(ui.visuals().error_fg_color, why);
        }
        if !current && !running && failed.is_none() {
            self.compare_job = Some((
                setup,
                Job::start(ui.ctx(), "Comparing the variants…", Comparing::new(setup)),
            ));
        }
        if let Some((for_setup, job)) = &mut self.compare_job {
            match job.poll() {
                Poll::Running(fraction) => {
                    if progress_ui(ui, &job.label, fraction) {
                        job.cancel();
                    }
                }
                Poll::Done(rows) => {
                    self.variants = Some((*for_setup, rows));
                    self.compare_job = None;
                }
                Poll::Stopped => self.compare_job = None,
                Poll::Failed(why) => {
                    let why = format!("The comparison failed: {why}");
                    self.compare_failure = Some((*for_setup, why));
                    self.compare_job = None;
                }
            }
        }
        let Some((shown, rows)) = &self.variants else {
            return;
        };
        let k = self.lesson.stepper.position;
        if *shown != setup {
            ui.label(RichText::new("(for the previous circle)").weak());
        }
        ui.label(format!("At step {k}, every variant on this circle:"));
        egui::Grid::new("variants-side-by-side")
            .striped(true)
            .num_columns(4)
            .show(ui, |ui| {
                ui.strong("variant");
                ui.strong("d");
                ui.strong("choice");
                ui.strong("first octant vs integer");
                ui.end_row();
                for row in rows {
                    ui.label(row.variant.cli_name());
                    let decision = row
                        .trace
                        .as_ref()
                        .and_then(|t| t.step(k))
                        .and_then(|s| s.decision);
                    ui.label(decision.map_or("—".to_owned(), |d| d.d.to_string()));
                    ui.label(decision.map_or("—", |d| d.choice.name()));
                    ui.label(row.verdict);
                    ui.end_row();
                }
            });
    }

    /// The accessible description of the canvas.
    pub fn canvas_label(&mut self) -> String {
        let trace = self.trace();
        let step = self.lesson.current_in(&trace);
        format!(
            "circle of radius {} around ({},{}), step {} of {}, pixel ({},{}) and its 7 mirrors plotted last",
            trace.radius,
            trace.center.x,
            trace.center.y,
            step.k,
            trace.decision_count(),
            step.offset.x,
            step.offset.y
        )
    }

    /// Whether a circle of radius `r` fits a canvas of `size` at a readable size.
    fn fits(r: i64, size: DVec2) -> bool {
        (2.0 * r as f64 + 3.0) * 6.0 <= size.min_element()
    }

    /// Fits the view again after an edit that left what Fit shows off the canvas (a typed
    /// value, an undo, a link): the whole circle, or where stepping begins on one too large.
    /// A drag and a pan are the student's own, and are not followed.
    fn follow_edit(&mut self, size: DVec2) {
        let circle = (self.lesson.center, self.lesson.radius);
        if circle == self.followed_circle {
            return;
        }
        self.followed_circle = circle;
        if self.drag.is_some() {
            return;
        }
        let (c, r) = (circle.0.as_i64vec2(), circle.1);
        let seen = |p: glam::I64Vec2| self.view.shows(size, p);
        let shown = if Self::fits(r, size) {
            let r = glam::I64Vec2::splat(r);
            seen(c - r) && seen(c + r)
        } else {
            seen(c + glam::I64Vec2::new(0, r))
        };
        if !shown {
            self.fit_view(size);
        }
    }

    /// The radius handle: the pixel R to the right of the centre.
    fn rim(&self) -> IVec2 {
        let center = self.lesson.center;
        let r = self.lesson.radius.min(i64::from(i32::MAX)) as i32;
        IVec2::new(center.x.saturating_add(r), center.y)
    }

    /// The centre and the radius handle as the keys pick them, in the order the grid takes
    /// them.
    fn handles(&self, env: &LessonEnv) -> [Handle; 2] {
        let rim = format!("{}, R = {}", pixel_text(self.rim()), self.lesson.radius);
        [
            Handle::new("centre", pixel_text(self.lesson.center)).locked(env.locked("center")),
            Handle::new("radius handle", rim).locked(env.locked("r")),
        ]
    }

    /// The current step's explanation as the panel shows it, for a screen reader.
    fn step_text(&mut self) -> String {
        let trace = self.trace();
        let step = self.lesson.current_in(&trace);
        let explanation = trace.explain_step(&step).unwrap_or_default();
        explanation_text(&explanation, self.lesson.quiz.enabled)
    }

    fn fit_view(&mut self, size: DVec2) {
        let (c, r) = (self.lesson.center, self.lesson.radius);
        if Self::fits(r, size) {
            let r = r as i32;
            self.view = GridView::fit(
                c.saturating_sub(IVec2::splat(r)),
                c.saturating_add(IVec2::splat(r)),
                size,
            );
        } else {
            // Too large to show whole at a readable size: look at the start of the first
            // octant, (0, R) from the centre, where stepping begins.
            self.view = GridView {
                center: (c.as_i64vec2() + glam::I64Vec2::new(0, r)).as_dvec2(),
                cell: 24.0,
            };
        }
        self.fitted = Some((self.view, size));
    }

    /// Applies a new centre or radius, keeping the last good circle and saying why on error.
    fn set_circle(&mut self, center: IVec2, radius: i64) {
        let variant = self.lesson.variant;
        if let Err(e) = self.lesson.set_circle(center, radius, variant) {
            self.note = Some(e.to_string());
        }
    }

    fn circle_ui(&mut self, ui: &mut egui::Ui, env: &LessonEnv) {
        let mut center = self.lesson.center;
        let mut radius = self.lesson.radius;
        egui::Grid::new("circle-params")
            .num_columns(3)
            .show(ui, |ui| {
                ui.label("Centre");
                for (axis, value) in [("x", &mut center.x), ("y", &mut center.y)] {
                    ui.add_enabled(
                        !env.locked("center"),
                        field::drag(value, i32::MIN..=i32::MAX)
                            .prefix(format!("{axis} = "))
                            .name(format!("Centre {axis}")),
                    )
                    .hint(format!(
                        "Drag, or {} and type any 32-bit integer",
                        press(ui.ctx())
                    ));
                }
                ui.end_row();
                ui.label("Radius");
                let limit = max_radius(center, self.lesson.variant);
                ui.add_enabled(
                    !env.locked("r"),
                    field::drag(&mut radius, 0..=limit).prefix("R = "),
                )
                .hint(format!(
                    "0 to {limit}: the circle must stay inside the 32-bit grid{}",
                    if self.lesson.variant == CircleVariant::F32 {
                        " (and f32 stops at 2²⁴)"
                    } else {
                        ""
                    }
                ));
                ui.end_row();
            });
        if (center, radius) != (self.lesson.center, self.lesson.radius) {
            self.set_circle(center, radius);
        }
        let trace = self.trace();
        ui.label(format!(
            "{} first-octant decisions, {} distinct pixels",
            trace.decision_count(),
            trace.pixel_count()
        ));
    }

    fn variant_ui(&mut self, ui: &mut egui::Ui, env: &LessonEnv) {
        ui.horizontal_wrapped(|ui| {
            if env.locked("variant") {
                ui.disable();
            }
            let label = ui.label("Variant");
            let before = self.lesson.variant;
            egui::ComboBox::from_id_salt("circle-variant")
                .selected_text(self.lesson.variant.cli_name())
                .show_ui(ui, |ui| {
                    for variant in CircleVariant::ALL {
                        ui.selectable_value(&mut self.lesson.variant, variant, variant.describe());
                    }
                })
                .response
                .labelled_by(label.id);
            if self.lesson.variant != before {
                let chosen = self.lesson.variant;
                self.lesson.variant = before;
                let (center, radius) = (self.lesson.center, self.lesson.radius);
                if let Err(e) = self.lesson.set_circle(center, radius, chosen) {
                    self.note = Some(format!("{}: {e}", chosen.cli_name()));
                }
            }
        });
        ui.label(RichText::new(self.lesson.variant.describe()).weak());
        self.readout
            .ui(ui, self.lesson.variant.cli_name(), env.timings);
        ui.add_enabled(
            !env.locked("duplicates"),
            egui::Checkbox::new(
                &mut self.lesson.show_duplicates,
                "Show the notes' circlepoints duplicates",
            ),
        )
        .hint("Rings mark pixels that circlepoints plots more than once");
        egui::CollapsingHeader::new(section_title(ui, "Why duplicates matter"))
            .id_salt("why-duplicates")
            .show(ui, |ui| {
                ui.label(
                    "circlepoints plots eight mirrors of every first-octant pixel. On the axes \
                     (x = 0) and on the diagonal (x = y) two mirrors are the same pixel, so it is \
                     plotted twice. With opaque pixels nobody notices; with XOR drawing the second \
                     plot erases the first, and with alpha blending the pixel comes out darker. \
                     This lesson's circle plots each pixel once.",
                );
            });
    }

    fn presets_ui(&mut self, ui: &mut egui::Ui, canvas_size: DVec2, env: &LessonEnv) {
        ui.horizontal_wrapped(|ui| {
            // A prepared case replaces the whole setup, locked fields too.
            if env.lock.is_some() {
                ui.disable();
            }
            for preset in presets() {
                if ui.button(preset.name).hint(preset.description).clicked() {
                    self.lesson.apply(&preset);
                    self.lesson.clamp();
                    self.fit_view(canvas_size);
                    self.note = Some(format!("{}: {}", preset.name, preset.description));
                }
            }
        });
    }

    fn quiz_ui(&mut self, ui: &mut egui::Ui) {
        let trace = self.trace();
        ui.horizontal_wrapped(|ui| {
            let quiz = &self.lesson.quiz;
            ui.label(format!("Score: {} of {}", quiz.correct, quiz.asked));
            if ui.button("Reset score").clicked() {
                self.lesson.quiz.reset_score();
            }
        });
        if let Some(last) = self.lesson.quiz.last {
            let verdict = if last.correct() { "Right" } else { "Not quite" };
            let sign = if last.d.is_negative() {
                "d < 0: M is inside the circle"
            } else {
                "d ≥ 0: M is outside the circle"
            };
            let color = if last.correct() {
                Color32::from_rgb(0x2e, 0x8b, 0x3e)
            } else {
                ui.visuals().error_fg_color
            };
            ui.colored_label(
                color,
                format!(
                    "{verdict}: at step {} d = {}, {sign}, so the algorithm chose {}.",
                    last.k,
                    last.d,
                    last.answer.name()
                ),
            );
        }
        if self.lesson.current_in(&trace).decision.is_some() {
            ui.label("Which pixel comes next?");
            ui.horizontal_wrapped(|ui| {
                for choice in [CircleChoice::E, CircleChoice::SE] {
                    let name = choice.name();
                    if ui
                        .button(RichText::new(name).size(18.0))
                        .hint(format!("Predict {name}"))
                        .clicked()
                    {
                        self.lesson.answer(choice);
                    }
                }
            });
        } else {
            ui.label("The octant is finished. Reset to try again.");
        }
    }

    fn step_ui(&mut self, ui: &mut egui::Ui) {
        let trace = self.trace();
        let step = self.lesson.current_in(&trace);
        let quiz = self.lesson.quiz.enabled;
        let explanation = trace.explain_step(&step).unwrap_or_default();
        explanation_ui(ui, &explanation, quiz);
        if quiz && step.decision.is_some() {
            ui.label("Work out the sign of F(M), then choose; the answer is revealed after.");
        }
    }

    fn mirrors_ui(&mut self, ui: &mut egui::Ui, env: &LessonEnv) {
        let trace = self.trace();
        let step = self.lesson.current_in(&trace);
        let palette = Palette::for_style(env.style);
        ui.label("circlepoints(x, y) plots these eight, one colour per octant:");
        let entries: Vec<_> = Octant::ALL
            .into_iter()
            .map(|octant| {
                let p = octant.mirror(step.offset);
                (octant, format!("= ({}, {})", p.x, p.y))
            })
            .collect();
        // Two mirrors a row where the panel has room for them, else one: never cut off.
        let font = egui::TextStyle::Monospace.resolve(ui.style());
        let widest = entries
            .iter()
            .map(|(octant, value)| {
                let text = format!("■ {} {value}", octant.formula());
                ui.fonts_mut(|f| {
                    f.layout_no_wrap(text, font.clone(), Color32::WHITE)
                        .size()
                        .x
                })
            })
            .fold(0.0, f32::max);
        let gaps = 4.0 * ui.spacing().item_spacing.x;
        let per_row = if 2.0 * widest + gaps <= ui.available_width() {
            2
        } else {
            1
        };
        egui::Grid::new("mirrors")
            .num_columns(3 * per_row)
            .show(ui, |ui| {
                for (i, (octant, value)) in entries.into_iter().enumerate() {
                    let c = palette.octants[octant.index()].to_color_u8();
                    let color = Color32::from_rgb(c.red(), c.green(), c.blue());
                    ui.colored_label(color, "■");
                    ui.label(RichText::new(octant.formula()).monospace());
                    ui.label(RichText::new(value).monospace());
                    if (i + 1) % per_row == 0 {
                        ui.end_row();
                    }
                }
            });
    }

    fn code_ui(&mut self, ui: &mut egui::Ui) {
        let trace = self.trace();
        let step = self.lesson.current_in(&trace);
        let mut lines = figure_3(&trace, &step, !self.lesson.quiz.enabled);
        lines.extend(figure_4(&trace, &step));
        listing_ui(ui, "figures-3-4", figures_3_4_title(trace.variant), &lines);
    }

    fn table_ui(&mut self, ui: &mut egui::Ui) {
        let trace = self.trace();
        let rows = self.lesson.stepper.position.min(trace.decision_count());
        let digits = trace.radius.to_string().len().max(2);
        let column = |name, help, chars| Column { name, help, chars };
        let columns = [
            column("k", "k: the step, equal to x_p", digits),
            column("x", "x: x_p, relative to the centre", digits),
            column("y", "y: y_p, relative to the centre", digits),
            column(
                "d",
                "d: F(M) before the decision (shifted by ¼ in the integer forms)",
                digits + 4,
            ),
            column("choice", "choice: E (straight) or SE (diagonal)", 6),
        ];
        // The current decision is shown as the last row unless a quiz question is open.
        let shown = if self.lesson.quiz.enabled {
            rows
        } else {
            (rows + 1).min(trace.decision_count())
        };
        let title = crate::lessons::step_table_title(rows);
        let copy = step_table_ui(ui, "circle-table", &title, shown, &columns, |k| {
            let (k, row) = trace.row(&trace.step(k)?)?;
            Some(row.cells(k))
        });
        if copy {
            match table_csv(&trace, rows) {
                Ok(csv) => {
                    ui.ctx().copy_text(csv);
                    self.note = Some(format!("Copied {rows} rows as CSV."));
                }
                Err(e) => self.note = Some(e.to_string()),
            }
        }
    }

    fn hover_ui(&mut self, ui: &mut egui::Ui, pixel: IVec2) {
        let trace = self.trace();
        ui.label(format!("pixel ({}, {})", pixel.x, pixel.y));
        let offset = pixel.as_i64vec2() - trace.center.as_i64vec2();
        let (ax, ay) = (offset.x.abs(), offset.y.abs());
        let (a, b) = (ax.min(ay), ax.max(ay));
        let on_circle = u64::try_from(a)
            .ok()
            .and_then(|k| trace.step(k))
            .is_some_and(|s| i64::from(s.offset.x) == a && i64::from(s.offset.y) == b);
        if !on_circle {
            return;
        }
        let offset = IVec2::new(offset.x as i32, offset.y as i32);
        ui.label(format!(
            "on the circle, octant {}: {}",
            Octant::owning(offset).index() + 1,
            Octant::owning(offset).formula()
        ));
        ui.label(format!(
            "radial error |√(x² + y²) − R| = {}",
            num::kept(trace.radial_error(offset), 4)
        ));
        let plots = trace.plot_count(offset, self.lesson.stepper.position);
        if plots > 1 {
            ui.label(format!("circlepoints plots it {plots} times"));
        }
        if a as u64 > self.lesson.stepper.position {
            ui.label(RichText::new("not plotted yet").weak());
        }
    }

    /// Keeps the current pixel on screen while stepping, without fighting a pan.
    fn follow_current(&mut self, size: DVec2) {
        let position = self.lesson.stepper.position;
        if position == self.followed_position {
            return;
        }
        self.followed_position = position;
        let trace = self.trace();
        let step = self.lesson.current_in(&trace);
        let pixel = trace.pixel(step.offset);
        let (low, high) = self.view.visible_cells(size);
        let margin = IVec2::ONE;
        if pixel.cmplt(low.saturating_add(margin)).any()
            || pixel.cmpgt(high.saturating_sub(margin)).any()
        {
            self.view.center = pixel.as_dvec2();
        }
    }
}

stepped_link!(CirclesUi, CirclesSetup);

impl Lesson for CirclesUi {
    fn controls_ui(&mut self, ui: &mut egui::Ui, env: &LessonEnv) {
        ui.heading("The midpoint circle");
        ui.label(
            "Walk the first octant from (0, R) while y > x, choosing E or SE by the sign of \
             d = F(M) at the midpoint M; the other seven octants are mirrors.",
        );
        // Weak, not small: it must stay legible from the back row in presentation mode.
        ui.label(RichText::new(crate::lessons::circles::FIRST_OCTANT).weak());
        ui.separator();
        ui.horizontal_wrapped(|ui| {
            ui.strong("Stepping");
            ui.checkbox(&mut self.lesson.quiz.enabled, "Quiz mode")
                .hint("Predict each choice before it is revealed");
        });
        let len = self.trace().step_count();
        if self.lesson.quiz.enabled {
            self.quiz_ui(ui);
            ui.horizontal_wrapped(|ui| {
                if ui.button("Reset").clicked() {
                    self.lesson.stepper.reset();
                }
                if ui.button("Back").clicked() {
                    self.lesson.stepper.back();
                }
            });
        } else {
            stepper_ui(ui, &mut self.lesson.stepper, len);
        }
        exercise_ui(ui, LessonId::Circles);
        ui.separator();
        self.step_ui(ui);
        let trace = self.trace();
        self.check.ui(ui, "circles-check", &trace);
        ui.separator();
        egui::CollapsingHeader::new(section_title(ui, "8-way symmetry"))
            .id_salt("circle-mirrors")
            .default_open(true)
            .show(ui, |ui| self.mirrors_ui(ui, env));
        let canvas_size = self
            .last_canvas
            .map_or(DVec2::new(800.0, 500.0), |c| c.size.as_dvec2())
            / f64::from(ui.ctx().pixels_per_point());
        egui::CollapsingHeader::new(section_title(ui, "Prepared cases"))
            .id_salt("circle-presets")
            .default_open(true)
            .show(ui, |ui| {
                self.presets_ui(ui, canvas_size, env);
                if let Some(note) = &self.note {
                    ui.label(RichText::new(note).italics());
                }
            });
        egui::CollapsingHeader::new(section_title(ui, "Centre and radius"))
            .id_salt("circle-params")
            .default_open(true)
            .show(ui, |ui| self.circle_ui(ui, env));
        egui::CollapsingHeader::new(section_title(ui, "Variants and duplicates"))
            .id_salt("circle-variants")
            .default_open(true)
            .show(ui, |ui| self.variant_ui(ui, env));
        egui::CollapsingHeader::new(section_title(ui, "Variants side by side"))
            .id_salt("circle-compare")
            .show(ui, |ui| self.compare_ui(ui));
        errata_ui(
            ui,
            "circle-errata",
            "Where the notes are wrong (§2)",
            &ERRATA,
        );
    }

    fn canvas_ui(&mut self, ui: &mut egui::Ui, env: &LessonEnv) {
        bottom_split_ui(
            ui,
            "circles-bottom",
            self,
            |s, ui| s.code_ui(ui),
            |s, ui| s.table_ui(ui),
        );
        egui::CentralPanel::default().show(ui, |ui| {
            match view_toolbar_ui(ui, &mut self.view, "Fit circle") {
                Some(ViewRequest::Fit) => self.fit_pending = true,
                Some(ViewRequest::GoToCurrent) => {
                    let trace = self.trace();
                    let step = self.lesson.current_in(&trace);
                    self.view.center = trace.pixel(step.offset).as_dvec2();
                }
                None => {}
            }
            let mut grid = PixelGrid::allocate(ui, &self.view);
            let resized = self
                .fitted
                .is_some_and(|(view, size)| view == self.view && size != grid.size());
            if std::mem::take(&mut self.fit_pending) || resized {
                self.fit_view(grid.size());
            }
            let (center, rim) = (self.lesson.center, self.rim());
            if let Some((i, pixel)) =
                grid.interact(ui, &mut self.view, &[center, rim], &mut self.drag)
            {
                if i == 0 && !env.locked("center") {
                    self.set_circle(pixel, self.lesson.radius);
                } else if i == 1 && !env.locked("r") {
                    let r = (pixel.as_dvec2() - center.as_dvec2()).length().round() as i64;
                    self.set_circle(center, r);
                }
            }
            self.lesson.clamp();
            self.follow_edit(grid.size());
            self.follow_current(grid.size());

            let ppp = texels_per_point(ui.ctx(), grid.rect.size());
            let px = (grid.rect.size() * ppp).round();
            let canvas = CircleCanvas {
                setup: self.lesson.setup(),
                position: self.lesson.stepper.position,
                view: self.view.scaled(f64::from(ppp)),
                size: UVec2::new(px.x as u32, px.y as u32),
                style: env.style,
            };
            let trace = self.trace();
            let draw = |c: &CircleCanvas| render_trace(c, &trace);
            if let Some(texture) = self.preview.texture(ui.ctx(), &canvas, draw) {
                grid.paint_texture(ui, texture);
            }
            self.last_canvas = Some(canvas);
            grid.paint_ticks(ui, &self.view);
            let step = self.step_text();
            let label = self.canvas_label();
            describe_ui(ui, &grid.response, &label, &self.handles(env), Some(&step));
            let dragging = self.drag.is_some();
            let view = self.view;
            grid.inspect(&view, dragging, |ui, pixel| self.hover_ui(ui, pixel));
        });
    }

    stepped_tail!();

    fn export_pixmap(&self) -> Option<Pixmap> {
        self.last_canvas.as_ref().and_then(render)
    }
}
