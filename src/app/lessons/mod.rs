//! The lessons the navigator lists: each is one file implementing [`Lesson`] and [`Linked`];
//! their ids, titles, sections and order come from [`crate::lessons::registry`].

pub mod accuracy;
pub mod achromatic;
pub mod circles;
pub mod colour;
pub mod illumination;
pub mod lines;
pub mod shading;
pub mod transforms;
pub mod viewing;

use egui::Key;
use tiny_skia::Pixmap;

use crate::app::widgets::stepper::thumb_bar_ui;
use crate::canvas::palette::CanvasStyle;
#[cfg(doc)]
use crate::link::Setup;
use crate::raster::stepper::Stepper;

/// The four undo methods of [`Lesson`] for a lesson whose undoable state is one field (given as
/// a path from `self`) snapshotted in `self.history`.
macro_rules! snapshot_undo {
    ($($state:ident).+) => {
        fn undo(&mut self) {
            self.history.undo_into(&mut self.$($state).+);
        }

        fn redo(&mut self) {
            self.history.redo_into(&mut self.$($state).+);
        }

        fn can_undo(&self) -> bool {
            self.history.can_undo()
        }

        fn can_redo(&self) -> bool {
            self.history.can_redo()
        }
    };
}
pub(crate) use snapshot_undo;

/// The [`Lesson`] methods the stepped lessons (Lines, Circles) share: the stepper takes the
/// stepping keys but those a quiz would give away (Space, →, End), and plays; `self.history`
/// holds the setup only, so undo keeps the stepper position and the quiz score (stepping is
/// not an edit). The lesson provides `self.trace()`, whose [`StepTrace::step_count`] is the
/// stepper's last position.
///
/// [`StepTrace::step_count`]: crate::raster::step_table::StepTrace::step_count
macro_rules! stepped_tail {
    () => {
        fn step_key(&mut self, key: egui::Key) {
            use egui::Key;
            let quiz_blocks =
                self.lesson.quiz.enabled && matches!(key, Key::Space | Key::ArrowRight | Key::End);
            if !quiz_blocks {
                let len = $crate::raster::step_table::StepTrace::step_count(&self.trace());
                $crate::app::widgets::stepper::step_key(&mut self.lesson.stepper, key, len);
            }
        }

        fn end_frame(&mut self, ctx: &egui::Context) {
            let len = $crate::raster::step_table::StepTrace::step_count(&self.trace());
            let quiz = self.lesson.quiz.enabled;
            $crate::app::widgets::stepper::play(ctx, &mut self.lesson.stepper, len, quiz);
            self.history.commit_finished(ctx, &self.lesson.setup());
        }

        fn undo(&mut self) {
            if let Some(previous) = self.history.undo(&self.lesson.setup()) {
                self.lesson.apply_setup(previous);
            }
        }

        fn redo(&mut self) {
            if let Some(next) = self.history.redo(&self.lesson.setup()) {
                self.lesson.apply_setup(next);
            }
        }

        fn can_undo(&self) -> bool {
            self.history.can_undo()
        }

        fn can_redo(&self) -> bool {
            self.history.can_redo()
        }

        fn stepper(&mut self) -> Option<(&mut $crate::raster::stepper::Stepper, u64)> {
            // A quiz asks for each choice before it is made: no button steps past it.
            if self.lesson.quiz.enabled {
                return None;
            }
            let len = $crate::raster::step_table::StepTrace::step_count(&self.trace());
            Some((&mut self.lesson.stepper, len))
        }
    };
}
pub(crate) use stepped_tail;

/// The [`Linked`] side of a stepped lesson `$ui` whose link carries `$setup` (its setup and
/// the step shown): opening one is a single undoable edit of the setup, then the stepper
/// moved to the linked step, and the view fitted to it again.
macro_rules! stepped_link {
    ($ui:ty, $setup:ident) => {
        impl Linked for $ui {
            type Setup = $setup;

            fn link_setup(&self) -> $setup {
                $setup {
                    setup: self.lesson.setup(),
                    step: self.lesson.stepper.position,
                }
            }

            fn open_setup(&mut self, s: $setup) {
                self.history.commit(&self.lesson.setup());
                self.lesson.apply_setup(s.setup);
                self.lesson.stepper.reset();
                self.lesson.stepper.position = s.step;
                self.lesson.clamp();
                self.history.commit(&self.lesson.setup());
                self.fit_pending = true;
                self.note = None;
            }
        }
    };
}
pub(crate) use stepped_link;

/// The narrowest the controls panel gets, in points.
pub const CONTROLS_MIN: f32 = 260.0;

/// The widest the controls panel gets, as a share of the width beside the navigator.
pub const CONTROLS_SHARE: f32 = 0.38;

/// Below this width in points (a phone, or a window made small) the lessons are laid out for
/// a narrow screen: the canvas first at full width, the controls in a sheet under it opened
/// and closed with one tap, the lesson list as a menu.
pub const NARROW_WIDTH: f32 = 700.0;

/// Below this width a touch screen held upright (a tablet in portrait) is laid out as a
/// narrow one too: beside a side panel its canvas would be a strip, and the step buttons
/// would be out of a thumb's reach.
pub const TOUCH_NARROW_WIDTH: f32 = 900.0;

/// Whether `ctx`'s screen is narrow ([`NARROW_WIDTH`], [`TOUCH_NARROW_WIDTH`]).
pub fn narrow(ctx: &egui::Context) -> bool {
    let size = ctx.content_rect().size();
    let upright_touch =
        || crate::app::widgets::hint::touch(ctx) && size.x < TOUCH_NARROW_WIDTH && size.x < size.y;
    size.x < NARROW_WIDTH || upright_touch()
}

/// A resizable panel's id, one per zoom: egui keeps a panel's size in points, so a size dragged
/// at one zoom (presentation mode's, Ctrl +) would be too large or too small at another, and
/// would stay so after it. Each zoom keeps its own, and going back finds the panel as it was.
pub fn per_zoom(ctx: &egui::Context, name: &'static str) -> egui::Id {
    let zoom = (ctx.zoom_factor() * 100.0).round() as i32;
    egui::Id::unique((name, zoom))
}

/// The share of the height the controls sheet opens to on a narrow screen.
const SHEET_SHARE: f32 = 0.5;

/// Where a narrow screen keeps whether its controls sheet is open.
fn sheet_open_id() -> egui::Id {
    egui::Id::unique("controls-sheet-open")
}

/// Opens a narrow screen's controls sheet for something in it that asks for the student (a
/// link's exercise); a wide screen shows its controls anyway.
pub fn open_controls_sheet(ctx: &egui::Context) {
    ctx.data_mut(|d| d.insert_temp(sheet_open_id(), true));
}

/// Where the last frame put a lesson's two areas, in points.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Layout {
    /// The controls panel.
    pub controls: egui::Rect,
    /// The canvas area beside it.
    pub canvas: egui::Rect,
}

/// What every lesson is given by the app.
#[derive(Clone, Copy, Debug)]
pub struct LessonEnv {
    /// How canvases should look.
    pub style: CanvasStyle,
    /// Whether measured times are shown.
    pub timings: bool,
    /// Whether the screen is narrow ([`NARROW_WIDTH`]).
    pub narrow: bool,
    /// The fields a link locked in this lesson.
    pub lock: Option<crate::link::Lock>,
}

impl LessonEnv {
    /// Whether the link's field `key` is locked: its controls are shown disabled.
    pub fn locked(&self, key: &str) -> bool {
        self.lock.is_some_and(|lock| lock.holds(key))
    }
}

/// Says above a lesson's controls which fields its link locked.
fn lock_ui(ui: &mut egui::Ui, env: &LessonEnv) {
    if let Some(lock) = env.lock {
        ui.label(
            egui::RichText::new(format!("Locked by the link: {}", lock.keys().join(", "))).strong(),
        );
        ui.separator();
    }
}

/// One lesson of the app: its panels, its canvas, and what the shell's shortcuts ask of it.
pub trait Lesson {
    /// Lays out the lesson in the space left by the app's panels.
    ///
    /// The controls panel is 260 points wide at least and at most [`CONTROLS_SHARE`] of the
    /// width left by the navigator, whatever it holds: text wraps, and what cannot wrap scrolls
    /// sideways inside it, so no value can push the canvas off screen.
    fn show(&mut self, ui: &mut egui::Ui, env: &LessonEnv) -> Layout {
        if env.narrow {
            return self.show_narrow(ui, env);
        }
        let max = (ui.available_width() * CONTROLS_SHARE).max(CONTROLS_MIN);
        let controls = egui::Panel::right(per_zoom(ui.ctx(), "controls"))
            .default_size(380.0_f32.min(max))
            .size_range(CONTROLS_MIN..=max)
            .show(ui, |ui| {
                let visible = ui.available_width() - ui.spacing().scroll.bar_width - 6.0;
                egui::ScrollArea::both()
                    .auto_shrink([false, false])
                    .show(ui, |ui| {
                        // Text wraps at the visible width even when one row is wider and
                        // scrolls.
                        ui.set_max_width(visible);
                        lock_ui(ui, env);
                        self.controls_ui(ui, env)
                    });
            })
            .response
            .rect;
        let canvas = egui::CentralPanel::default()
            .show(ui, |ui| self.canvas_ui(ui, env))
            .response
            .rect;
        Layout { controls, canvas }
    }
    /// [`Lesson::show`] on a narrow screen: the canvas at full width; under it the step
    /// buttons, large, for a thumb (a lesson with a [`Lesson::stepper`]), and the controls
    /// sheet, which one tap opens to half the height and closes again.
    fn show_narrow(&mut self, ui: &mut egui::Ui, env: &LessonEnv) -> Layout {
        let open_id = sheet_open_id();
        let mut open = ui
            .ctx()
            .data(|d| d.get_temp::<bool>(open_id))
            .unwrap_or(false);
        if let Some((stepper, len)) = self.stepper() {
            egui::Panel::bottom("step-bar").show(ui, |ui| thumb_bar_ui(ui, stepper, len));
        }
        let toggle = |ui: &mut egui::Ui, open: &mut bool| {
            let text = if *open {
                "▾  Hide the controls"
            } else {
                "▴  Controls and explanations"
            };
            let button = egui::Button::new(text).min_size(egui::vec2(ui.available_width(), 0.0));
            if ui.add(button).clicked() {
                *open = !*open;
            }
        };
        // Two panels, not one that changes size: each keeps its own height.
        let controls = if open {
            let height = ui.available_height();
            egui::Panel::bottom("controls-sheet")
                .resizable(true)
                .default_size(height * SHEET_SHARE)
                .size_range(height * 0.2..=height * 0.85)
                .show(ui, |ui| {
                    toggle(ui, &mut open);
                    egui::ScrollArea::vertical()
                        .auto_shrink([false, false])
                        .show(ui, |ui| {
                            lock_ui(ui, env);
                            self.controls_ui(ui, env)
                        });
                })
        } else {
            egui::Panel::bottom("controls-tab").show(ui, |ui| toggle(ui, &mut open))
        }
        .response
        .rect;
        ui.ctx().data_mut(|d| d.insert_temp(open_id, open));
        let canvas = egui::CentralPanel::default()
            .show(ui, |ui| self.canvas_ui(ui, env))
            .response
            .rect;
        Layout { controls, canvas }
    }
    /// The stepper and its number of steps, for the step buttons a narrow screen keeps in
    /// reach; `None` for a lesson without one, or while no button should step it.
    fn stepper(&mut self) -> Option<(&mut Stepper, u64)> {
        None
    }
    /// The side panel: parameters, presets, step controls, explanations.
    fn controls_ui(&mut self, ui: &mut egui::Ui, env: &LessonEnv);
    /// The main area: the canvas and what goes with it.
    fn canvas_ui(&mut self, ui: &mut egui::Ui, env: &LessonEnv);
    /// Space, arrows, Home and End.
    fn step_key(&mut self, key: Key);
    /// Called once at the end of each frame: commits finished edits to the undo history and
    /// schedules the next repaint while playing.
    fn end_frame(&mut self, ctx: &egui::Context);
    /// Restores the state before the last edit.
    fn undo(&mut self);
    /// Re-applies the last undone edit.
    fn redo(&mut self);
    /// Whether undo would do anything.
    fn can_undo(&self) -> bool;
    /// Whether redo would do anything.
    fn can_redo(&self) -> bool;
    /// The canvas as last shown, for PNG export.
    fn export_pixmap(&self) -> Option<Pixmap>;
}

/// A lesson's side of its link: the setup its [`Setup`] variant holds (the type its
/// `lesson_table` entry names), which the app wraps and unwraps in one place.
pub trait Linked {
    /// What a link to this lesson carries.
    type Setup;
    /// The setup a link to this lesson carries.
    fn link_setup(&self) -> Self::Setup;
    /// Shows an opened link's setup, or Reset's, as one undoable edit.
    fn open_setup(&mut self, setup: Self::Setup);
}
