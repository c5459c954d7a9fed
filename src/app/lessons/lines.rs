//! The Lines lesson's panels: endpoints, tie rule, presets, stepping, quiz, the current decision
//! with the notes' formulas substituted, the Figure 1 listing and the step table.

use crate::app::widgets::exercise::exercise_ui;
use crate::app::widgets::hint::{Hint, press};
use egui::{Color32, RichText};
use glam::{DVec2, IVec2, UVec2};
use serde::{Deserialize, Serialize};
use tiny_skia::Pixmap;

use super::{Lesson, LessonEnv, Linked, stepped_link, stepped_tail};
use crate::accuracy::Topic;
use crate::app::history::History;
use crate::app::preview::Preview;
use crate::app::widgets::canvas::texels_per_point;
use crate::app::widgets::check_table::CheckPanel;
use crate::app::widgets::explanation::{explanation_text, explanation_ui};
use crate::app::widgets::field;
use crate::app::widgets::handles::{Handle, describe_ui, pixel_text};
use crate::app::widgets::layout::{
    ViewRequest, bottom_split_ui, errata_ui, reasoning_ui, section_title, view_toolbar_ui,
};
use crate::app::widgets::listing::listing_ui;
use crate::app::widgets::pixel_grid::{GridDrag, PixelGrid};
use crate::app::widgets::readout::Readout;
use crate::app::widgets::step_table::{Column, step_table_ui};
use crate::app::widgets::stepper::stepper_ui;
use crate::canvas::grid::GridView;
use crate::canvas::lines::{LineCanvas, render};
use crate::lessons::Check;
use crate::lessons::explain::ExplainStep;
use crate::lessons::explain::line::distance_from_line;
use crate::lessons::lines::{
    ERRATA, LineLesson, LineSetup, figure_1, figure_1_title, presets, table_csv,
};
use crate::lessons::registry::LessonId;
use crate::link::LinesSetup;
use crate::raster::line::{Choice, LineTrace, TieRule};
use crate::raster::step_table::StepTrace;

/// What the Lines lesson saves between runs.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
#[serde(default)]
pub struct LinesSaved {
    /// The lesson state.
    pub lesson: LineLesson,
    /// The canvas view; `None` until the student first sees the lesson, which then fits the
    /// line.
    pub view: Option<GridView>,
}

impl Check for LinesSaved {
    fn check(&self) -> Result<(), String> {
        self.lesson.check()?;
        self.view.as_ref().map_or(Ok(()), Check::check)
    }
}

/// The Lines lesson in the app.
pub struct LinesUi {
    /// The lesson state the panels edit.
    pub lesson: LineLesson,
    /// Which part of the grid is shown.
    pub view: GridView,
    /// Whether the view still has to be fitted to the line once the canvas size is known.
    fit_pending: bool,
    /// The view Fit last made and the canvas size it was made for: while the view is still
    /// that one, a new canvas size (a window resized, a phone turned, a panel opened) fits it
    /// again.
    fitted: Option<(GridView, DVec2)>,
    history: History<LineSetup>,
    /// The canvas texture.
    pub preview: Preview<LineCanvas>,
    drag: Option<GridDrag>,
    note: Option<String>,
    followed_position: u64,
    /// The endpoints the view last followed ([`LinesUi::follow_edit`]).
    followed_ends: (IVec2, IVec2),
    last_canvas: Option<LineCanvas>,
    readout: Readout,
    /// The "Check my table" section.
    check: CheckPanel,
}

impl LinesUi {
    /// The line being drawn.
    fn trace(&self) -> LineTrace {
        self.lesson.trace()
    }

    /// The lesson as saved.
    pub fn from_saved(saved: LinesSaved) -> LinesUi {
        let mut lesson = saved.lesson;
        lesson.clamp();
        let fit_pending = saved.view.is_none();
        let view = saved.view.unwrap_or_default();
        let view = GridView {
            cell: view
                .cell
                .clamp(*GridView::CELL_RANGE.start(), *GridView::CELL_RANGE.end()),
            ..view
        };
        LinesUi {
            fit_pending,
            fitted: None,
            history: History::new(lesson.setup()),
            followed_position: lesson.stepper.position,
            followed_ends: (lesson.from, lesson.to),
            lesson,
            view,
            preview: Preview::new("lines-canvas"),
            drag: None,
            note: None,
            last_canvas: None,
            readout: Readout::new(Topic::Lines),
            check: CheckPanel::default(),
        }
    }

    /// What to save.
    pub fn saved(&self) -> LinesSaved {
        LinesSaved {
            lesson: self.lesson.clone(),
            view: Some(self.view),
        }
    }

    /// The accessible description of the canvas.
    pub fn canvas_label(&self) -> String {
        let trace = self.lesson.trace();
        let current = self.lesson.current();
        format!(
            "line from ({},{}) to ({},{}), step {} of {}, pixel ({},{}) plotted last",
            self.lesson.from.x,
            self.lesson.from.y,
            self.lesson.to.x,
            self.lesson.to.y,
            current.k,
            trace.decision_count(),
            current.pixel.x,
            current.pixel.y
        )
    }

    /// The endpoints as the keys pick them, in the order the grid takes them.
    fn handles(&self, env: &LessonEnv) -> [Handle; 2] {
        [
            Handle::new("endpoint From", pixel_text(self.lesson.from)).locked(env.locked("from")),
            Handle::new("endpoint To", pixel_text(self.lesson.to)).locked(env.locked("to")),
        ]
    }

    /// The current step's explanation as the panel shows it, for a screen reader.
    fn step_text(&self) -> String {
        let trace = self.trace();
        let explanation = trace
            .explain_step(&self.lesson.current())
            .unwrap_or_default();
        explanation_text(&explanation, self.lesson.quiz.enabled)
    }

    fn fit_view(&mut self, size: DVec2) {
        self.view = GridView::fit(self.lesson.from, self.lesson.to, size);
        self.fitted = Some((self.view, size));
    }

    fn endpoints_ui(&mut self, ui: &mut egui::Ui, env: &LessonEnv) {
        egui::Grid::new("endpoints").num_columns(3).show(ui, |ui| {
            let ends = [
                ("From", "from", &mut self.lesson.from),
                ("To", "to", &mut self.lesson.to),
            ];
            for (name, key, end) in ends {
                ui.label(name);
                for (axis, value) in [("x", &mut end.x), ("y", &mut end.y)] {
                    ui.add_enabled(
                        !env.locked(key),
                        field::drag(value, i32::MIN..=i32::MAX)
                            .prefix(format!("{axis} = "))
                            .name(format!("{name} {axis}")),
                    )
                    .hint(format!(
                        "Drag, or {} and type any 32-bit integer",
                        press(ui.ctx())
                    ));
                }
                ui.end_row();
            }
        });
        let trace = self.lesson.trace();
        ui.label(format!(
            "dx = {}, dy = {} → major axis {}, du = {}, dv = {}, {} pixels",
            i64::from(self.lesson.to.x) - i64::from(self.lesson.from.x),
            i64::from(self.lesson.to.y) - i64::from(self.lesson.from.y),
            if trace.steep { "y" } else { "x" },
            trace.du,
            trace.dv,
            trace.pixel_count()
        ));
    }

    fn tie_ui(&mut self, ui: &mut egui::Ui, env: &LessonEnv) {
        self.readout.ui(ui, "midpoint", env.timings);
        ui.horizontal_wrapped(|ui| {
            if env.locked("tie") {
                ui.disable();
            }
            let label = ui.label("Tie rule (d = 0)");
            egui::ComboBox::from_id_salt("tie")
                .selected_text(self.lesson.tie.cli_name())
                .show_ui(ui, |ui| {
                    for rule in TieRule::ALL {
                        ui.selectable_value(&mut self.lesson.tie, rule, rule.describe());
                    }
                })
                .response
                .labelled_by(label.id);
        });
        ui.add_enabled(
            !env.locked("reverse"),
            egui::Checkbox::new(
                &mut self.lesson.show_reverse,
                "Overlay the line drawn backwards (to → from)",
            ),
        )
        .hint("Rings mark the reversed line's pixels; thick rings mark where it differs");
        egui::CollapsingHeader::new(section_title(
            ui,
            "Why the notes' rule is not reversible, and the fix",
        ))
        .id_salt("why-reversible")
        .show(ui, |ui| {
            ui.label(
                "At a tie the midpoint M lies exactly on the line, so both candidates are \
                     equally close. The notes treat d = 0 like d > 0 and take the diagonal step: \
                     ties round away from the start. Drawn backwards, 'away from the start' is the \
                     other way, so the same tie picks the other pixel. The symmetric rule decides \
                     ties by position instead — always toward the smaller minor coordinate — so \
                     both directions agree. The notes' rule is the default, so the pixels match \
                     Figure 1; choose symmetric when a line must look the same drawn either way. \
                     Compare the 'Slope ½ (ties)' and 'Slope ½, symmetric fix' presets.",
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
                    self.fit_view(canvas_size);
                    self.note = Some(format!("{}: {}", preset.name, preset.description));
                }
            }
        });
    }

    fn quiz_ui(&mut self, ui: &mut egui::Ui) {
        let trace = self.lesson.trace();
        ui.horizontal_wrapped(|ui| {
            ui.label(format!(
                "Score: {} of {}",
                self.lesson.quiz.correct, self.lesson.quiz.asked
            ));
            if ui.button("Reset score").clicked() {
                self.lesson.quiz.reset_score();
            }
        });
        if let Some(last) = self.lesson.quiz.last {
            let verdict = if last.correct() { "Right" } else { "Not quite" };
            let sign = match last.d.signum() {
                -1 => "d < 0",
                0 => "d = 0 (a tie)",
                _ => "d > 0",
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
                    trace.choice_name(last.answer)
                ),
            );
        }
        if self.lesson.current().decision.is_some() {
            ui.label("Which pixel comes next?");
            ui.horizontal_wrapped(|ui| {
                for choice in [Choice::Straight, Choice::Diagonal] {
                    let name = trace.choice_name(choice);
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
            ui.label("The line is finished. Reset to try again.");
        }
    }

    fn step_ui(&self, ui: &mut egui::Ui) {
        let trace = self.trace();
        let quiz = self.lesson.quiz.enabled;
        let step = self.lesson.current();
        let explanation = trace.explain_step(&step).unwrap_or_default();
        explanation_ui(ui, &explanation, quiz);
        if quiz && self.lesson.current().decision.is_some() {
            ui.label("Work out the sign of d, then choose; the answer is revealed after.");
        }
    }

    fn code_ui(&self, ui: &mut egui::Ui) {
        let trace = self.lesson.trace();
        let lines = figure_1(&trace, &self.lesson.current(), !self.lesson.quiz.enabled);
        listing_ui(ui, "figure-1", figure_1_title(&trace), &lines);
    }

    fn table_ui(&mut self, ui: &mut egui::Ui) {
        let trace = self.lesson.trace();
        let rows = self.lesson.stepper.position.min(trace.decision_count());
        let coord = [trace.from, trace.to]
            .iter()
            .map(|p| p.x.to_string().len().max(p.y.to_string().len()))
            .max()
            .unwrap_or(1);
        let column = |name, help, chars| Column { name, help, chars };
        let columns = [
            column(
                "k",
                "k: the decision's index, 0 for the first pixel after (x0, y0)",
                trace.du.to_string().len().max(2),
            ),
            column("x", "x: the plotted pixel's x, x_p", coord.max(2)),
            column("y", "y: the plotted pixel's y, y_p", coord.max(2)),
            column(
                "d",
                "d: 2F(M) at the midpoint after (x_p, y_p), before the decision",
                trace.du.to_string().len() + 2,
            ),
            column(
                "choice",
                "choice: the move to the next pixel (straight L or diagonal H, by compass)",
                6,
            ),
        ];
        // The current decision is shown as the last row unless a quiz question is open.
        let shown = if self.lesson.quiz.enabled {
            rows
        } else {
            (rows + 1).min(trace.decision_count())
        };
        let title = crate::lessons::step_table_title(rows);
        let copy = step_table_ui(ui, "step-table", &title, shown, &columns, |k| {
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

    fn hover_ui(&self, ui: &mut egui::Ui, pixel: IVec2) {
        let trace = self.lesson.trace();
        ui.label(format!("pixel ({}, {})", pixel.x, pixel.y));
        let major = if trace.steep { pixel.y } else { pixel.x };
        let Some(k) = trace.k_at_major(i64::from(major)) else {
            return;
        };
        let Some(step) = trace.step(k) else { return };
        if step.pixel != pixel {
            return;
        }
        let axis = if trace.steep { "x" } else { "y" };
        ui.label(format!("step k = {k} of the line"));
        ui.label(format!(
            "distance from the ideal line along {axis}: {} (never more than ½)",
            distance_from_line(&trace, k)
        ));
        if k > self.lesson.stepper.position {
            ui.label(RichText::new("not plotted yet").weak());
        }
    }
}

stepped_link!(LinesUi, LinesSetup);

impl Lesson for LinesUi {
    fn controls_ui(&mut self, ui: &mut egui::Ui, env: &LessonEnv) {
        ui.heading("The midpoint line");
        ui.label(
            "Choose each pixel with integer additions only: the sign of d = 2F(M) at the \
             midpoint M between the two candidates says which side of M the line passes.",
        )
        .hint(crate::lessons::lines::FIRST_OCTANT);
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
        exercise_ui(ui, LessonId::Lines);
        ui.separator();
        self.step_ui(ui);
        let trace = self.trace();
        self.check.ui(ui, "lines-check", &trace);
        ui.separator();
        let canvas_size = self
            .last_canvas
            .map_or(DVec2::new(800.0, 500.0), |c| c.size.as_dvec2())
            / ui.ctx().pixels_per_point() as f64;
        egui::CollapsingHeader::new(section_title(ui, "Prepared cases"))
            .id_salt("lines-presets")
            .default_open(true)
            .show(ui, |ui| {
                self.presets_ui(ui, canvas_size, env);
                if let Some(note) = &self.note {
                    ui.label(RichText::new(note).italics());
                }
            });
        egui::CollapsingHeader::new(section_title(ui, "Endpoints"))
            .id_salt("lines-endpoints")
            .default_open(true)
            .show(ui, |ui| self.endpoints_ui(ui, env));
        egui::CollapsingHeader::new(section_title(ui, "Ties and reversibility"))
            .id_salt("lines-ties")
            .default_open(true)
            .show(ui, |ui| self.tie_ui(ui, env));
        reasoning_ui(ui, &crate::lessons::lines::HISTORY, |_| {});
        errata_ui(
            ui,
            "lines-errata",
            "Where the notes are wrong (§1)",
            &ERRATA,
        );
    }

    fn canvas_ui(&mut self, ui: &mut egui::Ui, env: &LessonEnv) {
        bottom_split_ui(
            ui,
            "lines-bottom",
            self,
            |s, ui| s.code_ui(ui),
            |s, ui| s.table_ui(ui),
        );
        egui::CentralPanel::default().show(ui, |ui| {
            match view_toolbar_ui(ui, &mut self.view, "Fit line") {
                Some(ViewRequest::Fit) => self.fit_pending = true,
                Some(ViewRequest::GoToCurrent) => {
                    self.view.center = self.lesson.current().pixel.as_dvec2();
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
            let handles = [self.lesson.from, self.lesson.to];
            if let Some((i, pixel)) = grid.interact(ui, &mut self.view, &handles, &mut self.drag) {
                match i {
                    0 if !env.locked("from") => self.lesson.from = pixel,
                    1 if !env.locked("to") => self.lesson.to = pixel,
                    _ => {}
                }
            }
            self.lesson.clamp();
            self.follow_edit(grid.size());
            self.follow_current(grid.size());

            let ppp = texels_per_point(ui.ctx(), grid.rect.size());
            let px = (grid.rect.size() * ppp).round();
            let canvas = LineCanvas {
                setup: self.lesson.setup(),
                position: self.lesson.stepper.position,
                view: self.view.scaled(f64::from(ppp)),
                size: UVec2::new(px.x as u32, px.y as u32),
                style: env.style,
            };
            if let Some(texture) = self.preview.texture(ui.ctx(), &canvas, render) {
                grid.paint_texture(ui, texture);
            }
            self.last_canvas = Some(canvas);
            grid.paint_ticks(ui, &self.view);
            let step = self.step_text();
            describe_ui(
                ui,
                &grid.response,
                &self.canvas_label(),
                &self.handles(env),
                Some(&step),
            );
            grid.inspect(&self.view, self.drag.is_some(), |ui, pixel| {
                self.hover_ui(ui, pixel)
            });
        });
    }

    stepped_tail!();

    fn export_pixmap(&self) -> Option<Pixmap> {
        self.last_canvas.as_ref().and_then(render)
    }
}

impl LinesUi {
    /// Fits the view again after an edit that left an endpoint off the canvas (a typed value,
    /// an undo, a link); a drag keeps its endpoint under the pointer, and a pan is the
    /// student's own, so neither is followed.
    fn follow_edit(&mut self, size: DVec2) {
        let ends = (self.lesson.from, self.lesson.to);
        if ends == self.followed_ends {
            return;
        }
        self.followed_ends = ends;
        if self.drag.is_some() {
            return;
        }
        let seen = |p: IVec2| self.view.shows(size, p.as_i64vec2());
        if !seen(ends.0) || !seen(ends.1) {
            self.fit_view(size);
        }
    }

    /// Keeps the current pixel on screen while stepping, without fighting a pan.
    fn follow_current(&mut self, size: DVec2) {
        let position = self.lesson.stepper.position;
        if position == self.followed_position {
            return;
        }
        self.followed_position = position;
        let pixel = self.lesson.current().pixel;
        let (low, high) = self.view.visible_cells(size);
        let margin = IVec2::ONE;
        if pixel.cmplt(low.saturating_add(margin)).any()
            || pixel.cmpgt(high.saturating_sub(margin)).any()
        {
            self.view.center = pixel.as_dvec2();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn undo_restores_the_endpoints_but_not_the_step_or_the_score() {
        let mut ui = LinesUi::from_saved(LinesSaved::default());
        ui.lesson.to = IVec2::new(5, 5);
        ui.history.commit(&ui.lesson.setup());
        ui.lesson.quiz.enabled = true;
        ui.lesson.answer(Choice::Diagonal);
        ui.lesson.answer(Choice::Diagonal);
        ui.undo();
        assert_eq!(ui.lesson.to, IVec2::new(8, 3));
        assert_eq!(ui.lesson.stepper.position, 2, "stepping is not undone");
        assert_eq!(ui.lesson.quiz.asked, 2, "the score is not undone");
        assert!(ui.lesson.quiz.enabled);
        ui.redo();
        assert_eq!(ui.lesson.to, IVec2::new(5, 5));
    }
}
