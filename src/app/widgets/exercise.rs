//! "Your turn": a lesson's exercise in the app ([`crate::lessons::exercise`], docs/exercises.md),
//! and Help → Read a hand-in code. The core deals the case, checks each answer and writes the
//! code; this module only asks and shows.
//!
//! [`exercise_ui`] is the one call a lesson makes (beside its stepper, or at the top of its
//! controls): a "Your turn" toggle and, when on, the panel. The panel asks for a name, a seed
//! and a level, then one question at a time; each answer is judged at once (right, or wrong
//! with the right answer and the lesson's explanation), and the attempt goes on from the
//! correct state, as [`Attempt`] does. A next-pixel question of Lines or Circles also shows the
//! plotted pixel and its neighbours as a small grid whose candidates a click answers with
//! ([`crate::lessons::exercise::NextPixel`]); the lesson's canvas shows the lesson's own setup,
//! not the case, so it takes no answers. Retry asks a wrongly answered question again for
//! practice with the answer and explanation hidden (Reveal shows them); the code keeps the
//! first answer, so a retry never changes the score. At the end: the score, the hand-in code
//! (selectable, with Copy) and a receipt PNG ([`crate::lessons::exercise::receipt`]).
//!
//! The state of each lesson's panel lives in egui's memory for the visit, keyed by the lesson:
//! an attempt in progress is not saved between runs (a half-done exercise is not worth the
//! risk of a saved state that no longer reads, and a new visit deals the same case again from
//! the same seed and name). [`Exercises`] is the app's part: the code reader's window and a
//! link's `exercise=` waiting for its lesson's panel.

use egui::{Color32, Id, RichText};
use web_time::Instant;

use crate::app::files;
use crate::app::widgets::explanation::explanation_ui;
use crate::app::widgets::hint::{Hint, press};
use crate::lessons::exercise::answer::MAX_ANSWER_CHARS;
use crate::lessons::exercise::code::{self, MAX_CODE_CHARS};
use crate::lessons::exercise::receipt::receipt_png;
use crate::lessons::exercise::report::Report;
use crate::lessons::exercise::{
    Attempt, Exercise, Expected, Feedback, Level, MAX_NAME_BYTES, NextPixel, lessons,
};
use crate::lessons::registry::LessonId;
use crate::link::ExerciseLink;

/// The most characters the name field holds: a few times what [`MAX_NAME_BYTES`] keeps, so a
/// long paste is cut in the field rather than laid out.
const NAME_CHARS: usize = 4 * MAX_NAME_BYTES;

/// The most characters the seed field holds: `u64::MAX` has 20 digits.
const SEED_CHARS: usize = 24;

/// The colour of "Right".
const RIGHT: Color32 = Color32::from_rgb(0, 140, 60);

/// One lesson's panel: the form, then the attempt.
#[derive(Clone)]
struct Panel {
    on: bool,
    name: String,
    seed: String,
    level: Level,
    /// Opened by a link: the name is asked for before Start.
    ask_name: bool,
    /// The name field takes the focus on the next frame.
    focus_name: bool,
    run: Option<Run>,
    /// Why the form or the last answer was refused, one line.
    notice: Option<String>,
}

impl Default for Panel {
    fn default() -> Self {
        Panel {
            on: false,
            name: String::new(),
            seed: "1".to_owned(),
            level: Level::First,
            ask_name: false,
            focus_name: false,
            run: None,
            notice: None,
        }
    }
}

/// An attempt being answered.
#[derive(Clone)]
struct Run {
    attempt: Attempt,
    started: Instant,
    /// The time taken, fixed when the last question is answered.
    seconds: Option<u32>,
    answer: String,
    /// The answer judged last.
    last: Option<Judged>,
    retry: Option<Retry>,
    receipt_path: String,
    saved: Option<Result<String, String>>,
    /// Whether the answer field takes the keys on the next frame (at the start, after a grid
    /// answer).
    focus_answer: bool,
}

/// An answer and what the core said about it.
#[derive(Clone)]
struct Judged {
    /// The question's index.
    index: usize,
    /// The answer as the attempt keeps it.
    given: String,
    feedback: Feedback,
}

/// A wrongly answered question asked again, for practice.
#[derive(Clone)]
struct Retry {
    index: usize,
    answer: String,
    /// Whether the last retry answer was right; `Err` when it could not be read.
    verdict: Option<Result<bool, String>>,
    revealed: bool,
}

impl Run {
    fn new(attempt: Attempt, lesson: LessonId) -> Run {
        let receipt_path = std::env::var_os("HOME")
            .map(std::path::PathBuf::from)
            .unwrap_or_else(|| std::path::PathBuf::from("."))
            .join(format!("rasterlab-receipt-{}.png", lesson.id()));
        Run {
            attempt,
            started: Instant::now(),
            seconds: None,
            answer: String::new(),
            last: None,
            retry: None,
            receipt_path: receipt_path.display().to_string(),
            saved: None,
            focus_answer: false,
        }
    }

    /// Whole seconds taken: fixed at the end, counting until then.
    fn seconds(&self) -> u32 {
        self.seconds
            .unwrap_or_else(|| u32::try_from(self.started.elapsed().as_secs()).unwrap_or(u32::MAX))
    }

    /// The hand-in code of the attempt so far.
    fn code(&self) -> String {
        code::encode(&self.attempt, self.seconds())
    }
}

fn panel_id(lesson: LessonId) -> Id {
    Id::unique(("rasterlab-exercise", lesson.id()))
}

/// The "Your turn" toggle of `lesson` and, when on, its exercise panel. Does nothing for a
/// lesson without an exercise.
pub fn exercise_ui(ui: &mut egui::Ui, lesson: LessonId) {
    if !lessons().any(|l| l == lesson) {
        return;
    }
    let id = panel_id(lesson);
    // Taken out for the frame and put back, so the attempt is not cloned every frame.
    let mut panel: Panel = ui.data_mut(|d| d.remove_temp(id)).unwrap_or_default();
    ui.toggle_value(&mut panel.on, RichText::new("✍ Your turn").strong())
        .hint("An exercise on this lesson: answer its questions one at a time, checked at once");
    if panel.on {
        egui::Frame::group(ui.style()).show(ui, |ui| panel.ui(ui, lesson));
    }
    ui.data_mut(|d| d.insert_temp(id, panel));
}

impl Panel {
    fn ui(&mut self, ui: &mut egui::Ui, lesson: LessonId) {
        if self.run.is_some() {
            self.run_ui(ui, lesson);
        } else {
            self.form_ui(ui, lesson);
        }
        if let Some(notice) = &self.notice {
            ui.colored_label(ui.visuals().error_fg_color, notice);
        }
    }

    /// Name, seed and level, and Start.
    fn form_ui(&mut self, ui: &mut egui::Ui, lesson: LessonId) {
        if self.ask_name {
            ui.label(
                RichText::new(
                    "The link set this exercise: type your name or student number, then Start.",
                )
                .strong(),
            );
        }
        let mut start = false;
        egui::Grid::new(("exercise-form", lesson.id()))
            .num_columns(2)
            .show(ui, |ui| {
                let label = ui.label("Name");
                let name = ui
                    .add(
                        egui::TextEdit::singleline(&mut self.name)
                            .id_salt(("exercise-name", lesson.id()))
                            .char_limit(NAME_CHARS)
                            .hint_text("your name or student number")
                            .desired_width(180.0),
                    )
                    .labelled_by(label.id)
                    .hint("Each name gets a case of its own from the same seed");
                if std::mem::take(&mut self.focus_name) {
                    name.request_focus();
                    name.scroll_to_me(Some(egui::Align::Center));
                }
                let enter = |ui: &egui::Ui, field: &egui::Response| {
                    field.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter))
                };
                start |= enter(ui, &name);
                ui.end_row();
                let label = ui.label("Seed");
                let seed = ui
                    .add(
                        egui::TextEdit::singleline(&mut self.seed)
                            .id_salt(("exercise-seed", lesson.id()))
                            .char_limit(SEED_CHARS)
                            .desired_width(180.0),
                    )
                    .labelled_by(label.id)
                    .hint("The number your teacher gave: a whole number from 0 up");
                start |= enter(ui, &seed);
                ui.end_row();
                ui.label("Level");
                ui.horizontal(|ui| {
                    for level in Level::ALL {
                        ui.selectable_value(&mut self.level, level, level.number().to_string())
                            .hint(match level {
                                Level::First => "A first case: the notes' own setting",
                                Level::Any => "Any octant or setting, ties included",
                                Level::Large => "Large values, asked from the middle of a run",
                            });
                    }
                });
                ui.end_row();
            });
        let wants_name = self.ask_name && self.name.trim().is_empty();
        start |= ui
            .add_enabled(!wants_name, egui::Button::new("Start"))
            .clicked();
        if start && !wants_name {
            self.start(lesson);
        }
    }

    /// Deals the case of the form, or says in one line why the form cannot deal one.
    fn start(&mut self, lesson: LessonId) {
        let seed = match self.seed.trim().parse::<u64>() {
            Ok(seed) => seed,
            Err(_) => {
                self.notice = Some(format!(
                    "{} is not a seed: give a whole number from 0 to {}.",
                    crate::num::quote(self.seed.trim()),
                    u64::MAX
                ));
                return;
            }
        };
        match Exercise::new(lesson, seed, &self.name, self.level) {
            Ok(exercise) => {
                self.notice = None;
                self.ask_name = false;
                let mut run = Run::new(Attempt::new(exercise), lesson);
                // The first answer is typed at once.
                run.focus_answer = true;
                self.run = Some(run);
            }
            Err(e) => self.notice = Some(e.to_string()),
        }
    }

    fn run_ui(&mut self, ui: &mut egui::Ui, lesson: LessonId) {
        let Some(run) = &mut self.run else {
            return;
        };
        let exercise = run.attempt.exercise();
        ui.label(
            RichText::new(format!(
                "Seed {}, level {}{}",
                exercise.seed(),
                exercise.level().number(),
                if exercise.name().is_empty() {
                    String::new()
                } else {
                    format!(", for {}", exercise.name())
                }
            ))
            .weak(),
        );
        for line in &run.attempt.case().setup {
            ui.add(egui::Label::new(line).wrap());
        }
        ui.separator();
        if let Some(judged) = &run.last {
            judged_ui(ui, judged, &mut run.retry);
        }
        if run.retry.is_some() {
            retry_ui(ui, run);
        } else if run.attempt.finished() {
            finished_ui(ui, run);
        } else {
            question_ui(ui, run, lesson, &mut self.notice);
        }
        ui.separator();
        if ui
            .button("New exercise")
            .hint("Back to the name, seed and level; this attempt is dropped")
            .clicked()
        {
            self.run = None;
            self.notice = None;
        }
    }
}

/// The current question, its answer field and Check; `notice` says in one line why an answer
/// could not be read, and is cleared when one is.
fn question_ui(ui: &mut egui::Ui, run: &mut Run, lesson: LessonId, notice: &mut Option<String>) {
    let attempt = &run.attempt;
    let index = attempt.answers().len();
    let total = attempt.case().questions.len();
    let Some(question) = attempt.question() else {
        return;
    };
    ui.label(RichText::new(format!("Question {} of {total}", index + 1)).strong());
    ui.add(egui::Label::new(question.text()).wrap());
    let mut check = false;
    ui.horizontal_wrapped(|ui| {
        let label = ui.label("Answer");
        let field = ui
            .add(
                egui::TextEdit::singleline(&mut run.answer)
                    .id_salt(("exercise-answer", lesson.id()))
                    .char_limit(MAX_ANSWER_CHARS + 1)
                    .hint_text(question.expected.form())
                    .desired_width(160.0),
            )
            .labelled_by(label.id)
            .hint("Enter or Check: judged at once");
        check |= field.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter));
        check |= ui.button("Check").clicked();
        // At the start and after a click on the grid the next answer is typed here too: digits
        // typed with no field focused would switch lessons.
        if check || std::mem::take(&mut run.focus_answer) {
            // The next question is answered in the same field, in view (on a phone the
            // question's text above it can push it under the step buttons).
            field.request_focus();
            field.scroll_to_me(None);
        }
    });
    if let (Some(pixels), Expected::Choice { options, .. }) =
        (&question.next_pixel, &question.expected)
    {
        ui.label(format!("Or {} the next pixel:", press(ui.ctx())));
        if let Some(option) = pixel_grid_ui(ui, pixels, options) {
            run.answer = option;
            check = true;
            run.focus_answer = true;
        }
    }
    if !check {
        return;
    }
    *notice = match run.attempt.answer(&run.answer) {
        Ok(feedback) => {
            crate::app::trace::answer(index + 1, feedback.right);
            let given = run.attempt.answers()[index].clone();
            run.last = Some(Judged {
                index,
                given,
                feedback,
            });
            run.answer.clear();
            if run.attempt.finished() {
                run.seconds = Some(run.seconds());
            }
            ui.ctx().request_repaint();
            None
        }
        Err(why) => Some(format!("Cannot read that ({why}); answer again.")),
    };
}

/// Side of a cell of [`pixel_grid_ui`], in points: a finger's width.
const CELL: f32 = 40.0;

/// The plotted pixel (filled) and its eight neighbours, y up, each candidate named by its
/// option; a click on a candidate gives that option as the answer.
fn pixel_grid_ui(ui: &mut egui::Ui, pixels: &NextPixel, options: &[String]) -> Option<String> {
    let [px, py] = pixels.plotted;
    let (rect, _) = ui.allocate_exact_size(egui::Vec2::splat(3.0 * CELL), egui::Sense::hover());
    let visuals = ui.visuals().clone();
    let mut chosen = None;
    for row in 0..3 {
        for col in 0..3 {
            let (dx, dy) = (col - 1, 1 - row);
            let pixel = [px.saturating_add(dx), py.saturating_add(dy)];
            let cell = egui::Rect::from_min_size(
                rect.min + egui::vec2(col as f32, row as f32) * CELL,
                egui::Vec2::splat(CELL),
            )
            .shrink(1.5);
            let option = pixels.candidates.iter().position(|&c| c == pixel);
            let (fill, text) = match option {
                _ if (dx, dy) == (0, 0) => (Color32::from_rgb(230, 120, 0), None),
                Some(i) => {
                    let response = ui
                        .interact(
                            cell,
                            ui.scope_id().with(("exercise-pixel", col, row)),
                            egui::Sense::click(),
                        )
                        .on_hover_cursor(egui::CursorIcon::PointingHand);
                    let label = format!("pixel ({}, {}): {}", pixel[0], pixel[1], options[i]);
                    response.widget_info(|| {
                        egui::WidgetInfo::labeled(egui::Role::Button, true, &label)
                    });
                    let hovered = response.hovered();
                    if response.hint(&label).clicked() {
                        chosen = Some(options[i].clone());
                    }
                    let fill = if hovered {
                        visuals.widgets.hovered.bg_fill
                    } else {
                        visuals.widgets.inactive.bg_fill
                    };
                    (fill, Some(options[i].as_str()))
                }
                None => (visuals.extreme_bg_color, None),
            };
            let painter = ui.painter();
            painter.rect_filled(cell, 2.0, fill);
            painter.rect_stroke(
                cell,
                2.0,
                visuals.widgets.noninteractive.bg_stroke,
                egui::StrokeKind::Inside,
            );
            if let Some(text) = text {
                painter.text(
                    cell.center(),
                    egui::Align2::CENTER_CENTER,
                    text,
                    egui::TextStyle::Button.resolve(ui.style()),
                    visuals.text_color(),
                );
            }
        }
    }
    ui.label(RichText::new(format!("Plotted: ({px}, {py}), filled")).weak());
    chosen
}

/// What the core said about the last answer, and Retry after a wrong one.
fn judged_ui(ui: &mut egui::Ui, judged: &Judged, retry: &mut Option<Retry>) {
    let number = judged.index + 1;
    if judged.feedback.right {
        ui.colored_label(RIGHT, RichText::new(format!("{number}: right.")).strong());
        return;
    }
    ui.colored_label(
        ui.visuals().error_fg_color,
        RichText::new(format!(
            "{number}: wrong. You answered {}; the answer is {}.",
            judged.given, judged.feedback.right_answer
        ))
        .strong(),
    );
    if retry.is_none() {
        explanation_ui(ui, &judged.feedback.explanation, false);
        ui.label(RichText::new("The next question goes on from the right answer.").weak());
        if ui
            .button("Retry")
            .hint("Answer this question again, for practice: the code keeps your first answer")
            .clicked()
        {
            *retry = Some(Retry {
                index: judged.index,
                answer: String::new(),
                verdict: None,
                revealed: false,
            });
        }
    }
    ui.separator();
}

/// A question asked again: its answer and explanation hidden until Reveal.
fn retry_ui(ui: &mut egui::Ui, run: &mut Run) {
    let Some(retry) = &mut run.retry else {
        return;
    };
    let Some(question) = run.attempt.case().questions.get(retry.index) else {
        run.retry = None;
        return;
    };
    ui.label(RichText::new(format!("Question {} again, for practice", retry.index + 1)).strong());
    ui.add(egui::Label::new(question.text()).wrap());
    let mut check = false;
    ui.horizontal_wrapped(|ui| {
        let label = ui.label("Try again");
        let field = ui
            .add(
                egui::TextEdit::singleline(&mut retry.answer)
                    .id_salt("exercise-retry")
                    .char_limit(MAX_ANSWER_CHARS + 1)
                    .hint_text(question.expected.form())
                    .desired_width(160.0),
            )
            .labelled_by(label.id);
        check |= field.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter));
        check |= ui.button("Check again").clicked();
    });
    if check {
        retry.verdict = Some(question.expected.check(&retry.answer));
    }
    match &retry.verdict {
        Some(Ok(true)) => {
            ui.colored_label(RIGHT, "Right this time.");
        }
        Some(Ok(false)) => {
            ui.colored_label(ui.visuals().error_fg_color, "Not yet.");
        }
        Some(Err(why)) => {
            ui.colored_label(
                ui.visuals().error_fg_color,
                format!("Cannot read that ({why})."),
            );
        }
        None => {}
    }
    if retry.revealed {
        ui.label(format!(
            "The answer is {}.",
            question.expected.right_answer()
        ));
        explanation_ui(ui, &question.explanation, false);
    }
    let mut done = false;
    ui.horizontal_wrapped(|ui| {
        if !retry.revealed && ui.button("Reveal").clicked() {
            retry.revealed = true;
        }
        done = ui.button("Go on").clicked();
    });
    if done {
        run.retry = None;
    }
}

/// The score, the code with Copy, and the receipt.
fn finished_ui(ui: &mut egui::Ui, run: &mut Run) {
    let total = run.attempt.case().questions.len();
    ui.label(RichText::new(format!("{} of {total} right.", run.attempt.score())).strong());
    ui.label("Hand this code in:");
    let code = run.code();
    ui.add(
        egui::Label::new(RichText::new(&code).monospace())
            .selectable(true)
            .wrap(),
    );
    ui.horizontal_wrapped(|ui| {
        if ui.button("Copy").hint("Copy the code").clicked() {
            ui.ctx().copy_text(code.clone());
        }
    });
    if !cfg!(target_arch = "wasm32") {
        let label = ui.label("Receipt file");
        ui.add(
            egui::TextEdit::singleline(&mut run.receipt_path)
                .id_salt("exercise-receipt-path")
                .char_limit(crate::app::MAX_SAVED_TEXT)
                .desired_width(f32::INFINITY),
        )
        .labelled_by(label.id);
    }
    ui.horizontal_wrapped(|ui| {
        if ui
            .button("Save receipt PNG")
            .hint("A PNG holding the code as a QR code, one square per answer, and the code, case and score as text")
            .clicked()
        {
            run.saved = Some(save_receipt(&run.attempt, &code, &run.receipt_path));
        }
    });
    super::outcome_ui(ui, run.saved.as_ref());
}

/// Writes the receipt of `attempt` to `path` (a download in a browser).
fn save_receipt(attempt: &Attempt, code: &str, path: &str) -> Result<String, String> {
    let path = std::path::PathBuf::from(path.trim());
    let path = if path.extension().is_none() {
        path.with_extension("png")
    } else {
        path
    };
    let png = receipt_png(attempt, code).map_err(|e| e.to_string())?;
    files::save(&path, &png, "image/png")
}

/// The app's part of the exercises: Help → Read a hand-in code, and a link's `exercise=` on its
/// way to its lesson's panel.
#[derive(Default)]
pub struct Exercises {
    reading: bool,
    text: String,
    /// The report of `text`, made when the text changed.
    read: Option<(String, Result<Report, String>)>,
    pending: Option<(LessonId, ExerciseLink)>,
}

impl Exercises {
    /// Opens the code reader's window.
    pub fn read_code(&mut self) {
        self.reading = true;
    }

    /// A link opened `lesson` with `exercise=`: its panel opens with the seed (and level) filled
    /// in and asks for the name, in view (on a phone, the controls sheet opens to it).
    pub fn open_link(&mut self, lesson: LessonId, exercise: Option<ExerciseLink>) {
        self.pending = exercise.map(|e| (lesson, e));
    }

    /// Hands a link's exercise to its panel and draws the code reader when open: one call a
    /// frame.
    pub fn ui(&mut self, ctx: &egui::Context) {
        if let Some((lesson, link)) = self.pending.take() {
            let id = panel_id(lesson);
            ctx.data_mut(|d| {
                let panel: &mut Panel = d.get_temp_mut_or_default(id);
                panel.on = true;
                panel.seed = link.seed.to_string();
                panel.level = link.level.unwrap_or(panel.level);
                panel.run = None;
                panel.notice = None;
                panel.ask_name = true;
                panel.focus_name = true;
            });
            crate::app::lessons::open_controls_sheet(ctx);
            ctx.request_repaint();
        }
        let mut open = self.reading;
        // Within a phone's width too.
        let width = 460.0_f32.min(ctx.content_rect().width() - 24.0);
        egui::Window::new("Read a hand-in code")
            .open(&mut open)
            .default_width(width)
            .max_width(width)
            .vscroll(true)
            .show(ctx, |ui| self.reader_ui(ui));
        self.reading = open;
    }

    fn reader_ui(&mut self, ui: &mut egui::Ui) {
        ui.add(
            egui::Label::new(
                "Paste a student's code (RL1-…). It is read back against the case its seed, \
                 name and level deal, and every answer is checked again.",
            )
            .wrap(),
        );
        let label = ui.label("Code");
        ui.add(
            egui::TextEdit::multiline(&mut self.text)
                .id_salt("exercise-code-text")
                .char_limit(MAX_CODE_CHARS + 1)
                .desired_rows(3)
                .desired_width(f32::INFINITY)
                .code_editor()
                .hint_text("RL1-…"),
        )
        .labelled_by(label.id);
        if self.text.trim().is_empty() {
            self.read = None;
            return;
        }
        if self
            .read
            .as_ref()
            .is_none_or(|(text, _)| *text != self.text)
        {
            let report = code::decode(&self.text)
                .map(|hand_in| Report::of(&hand_in))
                .map_err(|e| e.to_string());
            self.read = Some((self.text.clone(), report));
        }
        let Some((_, report)) = &self.read else {
            return;
        };
        match report {
            Err(why) => {
                ui.colored_label(ui.visuals().error_fg_color, why);
            }
            Ok(report) => report_ui(ui, report),
        }
    }
}

/// A code's report: the heading, each answer marked, the first mistake explained.
fn report_ui(ui: &mut egui::Ui, report: &Report) {
    for line in &report.heading {
        ui.strong(line);
    }
    ui.separator();
    for (i, answered) in report.answers.iter().enumerate() {
        ui.add(egui::Label::new(format!("{}. {}", i + 1, answered.question)).wrap());
        let colour = if answered.right {
            RIGHT
        } else {
            ui.visuals().error_fg_color
        };
        ui.colored_label(colour, format!("   {}", answered.mark_line()));
    }
    ui.separator();
    ui.strong(&report.verdict);
    if let Some(explanation) = &report.explanation {
        explanation_ui(ui, explanation, false);
    }
}
