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

use crate::canvas::palette::CanvasStyle;
#[cfg(doc)]
use crate::link::Setup;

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
}

/// One lesson of the app: its panels, its canvas, and what the shell's shortcuts ask of it.
pub trait Lesson {
    /// Lays out the lesson in the space left by the app's panels.
    ///
    /// The controls panel is 260 points wide at least and at most [`CONTROLS_SHARE`] of the
    /// width left by the navigator, whatever it holds: text wraps, and what cannot wrap scrolls
    /// sideways inside it, so no value can push the canvas off screen.
    fn show(&mut self, ui: &mut egui::Ui, env: &LessonEnv) -> Layout {
        let max = (ui.available_width() * CONTROLS_SHARE).max(CONTROLS_MIN);
        let controls = egui::Panel::right("controls")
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
