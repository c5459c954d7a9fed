//! Step controls shared by every stepped lesson: reset, back, play/pause, step, run to end, speed
//! and a timeline slider.

use crate::app::widgets::hint::Hint;
use egui::Key;

use crate::app::widgets::field;
use crate::app::widgets::layout::labelled;
use crate::raster::stepper::Stepper;

/// What a step button or key does: one place for its label, its hint, when it can act, and
/// the act, shared by the panel's buttons, the thumb bar and the keys.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Action {
    Reset,
    Back,
    Play,
    Step,
    End,
}

impl Action {
    fn label(self, stepper: &Stepper) -> &'static str {
        match self {
            Action::Reset => "Reset",
            Action::Back => "Back",
            Action::Play if stepper.playing => "Pause",
            Action::Play => "Play",
            Action::Step => "Step",
            Action::End => "End",
        }
    }

    fn hint(self) -> &'static str {
        match self {
            Action::Reset => "Back to the first pixel (Home)",
            Action::Back => "Undo one decision exactly (←)",
            Action::Play => "Play or pause (Space)",
            Action::Step => "Make the next decision (→)",
            Action::End => "Run to the last pixel (End)",
        }
    }

    fn enabled(self, stepper: &Stepper, len: u64) -> bool {
        match self {
            Action::Reset | Action::Back => stepper.position > 0,
            Action::Play => len > 0,
            Action::Step | Action::End => stepper.position < len,
        }
    }

    fn apply(self, stepper: &mut Stepper, len: u64) {
        match self {
            Action::Reset => stepper.reset(),
            Action::Back => stepper.back(),
            Action::Play => stepper.toggle_play(len),
            Action::Step => stepper.step(len),
            Action::End => stepper.run_to_end(len),
        }
    }
}

/// The step buttons and timeline for an algorithm with `len` decisions.
pub fn stepper_ui(ui: &mut egui::Ui, stepper: &mut Stepper, len: u64) {
    ui.horizontal_wrapped(|ui| {
        use Action::*;
        for action in [Reset, Back, Play, Step, End] {
            let button = egui::Button::new(action.label(stepper));
            if ui
                .add_enabled(action.enabled(stepper, len), button)
                .hint(action.hint())
                .clicked()
            {
                action.apply(stepper, len);
            }
        }
    });
    ui.horizontal_wrapped(|ui| {
        labelled(
            ui,
            "Speed",
            field::slider(&mut stepper.steps_per_second, Stepper::SPEED_RANGE)
                .logarithmic(f64::from(*Stepper::SPEED_RANGE.start()))
                .decimals(1)
                .suffix(" steps/s")
                .name("speed"),
        );
    });
    ui.horizontal_wrapped(|ui| {
        let label = ui.label("Timeline");
        let mut position = stepper.position;
        let slider = egui::Slider::new(&mut position, 0..=len.max(1))
            .integer()
            .text(format!("of {len}"));
        if ui
            .add_enabled(len > 0, slider)
            .labelled_by(label.id)
            .changed()
        {
            stepper.position = position.min(len);
            stepper.playing = false;
        }
    });
}

/// The least height of a control touched by a finger, in points (the 44 px of the platforms'
/// touch guidelines).
pub const TOUCH_TARGET: f32 = 44.0;

/// Reset, back, play and step as four large buttons across the width, for a thumb on a narrow
/// screen, with the position under them.
pub fn thumb_bar_ui(ui: &mut egui::Ui, stepper: &mut Stepper, len: u64) {
    use Action::*;
    let actions = [Reset, Back, Play, Step];
    let mut clicked = None;
    ui.columns(actions.len(), |columns| {
        for (column, action) in columns.iter_mut().zip(actions) {
            let size = egui::vec2(column.available_width(), TOUCH_TARGET);
            let text = egui::RichText::new(action.label(stepper)).size(18.0);
            let button = egui::Button::new(text).min_size(size);
            if column
                .add_enabled(action.enabled(stepper, len), button)
                .clicked()
            {
                clicked = Some(action);
            }
        }
    });
    if let Some(action) = clicked {
        action.apply(stepper, len);
    }
    ui.vertical_centered(|ui| ui.label(format!("step {} of {len}", stepper.position)));
}

/// Applies a stepping shortcut to `stepper`.
pub fn step_key(stepper: &mut Stepper, key: Key, len: u64) {
    let action = match key {
        Key::Space => Action::Play,
        Key::ArrowRight => Action::Step,
        Key::ArrowLeft => Action::Back,
        Key::Home => Action::Reset,
        Key::End => Action::End,
        _ => return,
    };
    action.apply(stepper, len);
}

/// Advances playback by this frame's time and asks for a repaint when the next step is due.
/// An open quiz pauses playback: a question waits for its answer.
pub fn play(ctx: &egui::Context, stepper: &mut Stepper, len: u64, quiz_open: bool) {
    if quiz_open {
        stepper.playing = false;
    }
    if !stepper.playing {
        return;
    }
    let dt = ctx.input(|i| i.unstable_dt).min(0.25);
    stepper.advance(dt, len);
    if let Some(wait_s) = stepper.next_step_in_s() {
        ctx.request_repaint_after(std::time::Duration::from_secs_f32(wait_s));
    }
}
