//! Step controls shared by every stepped lesson: reset, back, play/pause, step, run to end, speed
//! and a timeline slider.

use egui::Key;

use crate::app::widgets::field;
use crate::app::widgets::layout::labelled;
use crate::raster::stepper::Stepper;

/// The step buttons and timeline for an algorithm with `len` decisions.
pub fn stepper_ui(ui: &mut egui::Ui, stepper: &mut Stepper, len: u64) {
    ui.horizontal_wrapped(|ui| {
        let at_start = stepper.position == 0;
        let at_end = stepper.position >= len;
        if ui
            .add_enabled(!at_start, egui::Button::new("Reset"))
            .on_hover_text("Back to the first pixel (Home)")
            .clicked()
        {
            stepper.reset();
        }
        if ui
            .add_enabled(!at_start, egui::Button::new("Back"))
            .on_hover_text("Undo one decision exactly (←)")
            .clicked()
        {
            stepper.back();
        }
        let play_label = if stepper.playing { "Pause" } else { "Play" };
        if ui
            .add_enabled(len > 0, egui::Button::new(play_label))
            .on_hover_text("Play or pause (Space)")
            .clicked()
        {
            stepper.toggle_play(len);
        }
        if ui
            .add_enabled(!at_end, egui::Button::new("Step"))
            .on_hover_text("Make the next decision (→)")
            .clicked()
        {
            stepper.step(len);
        }
        if ui
            .add_enabled(!at_end, egui::Button::new("End"))
            .on_hover_text("Run to the last pixel (End)")
            .clicked()
        {
            stepper.run_to_end(len);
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
    let at_start = stepper.position == 0;
    let at_end = stepper.position >= len;
    let play = if stepper.playing { "Pause" } else { "Play" };
    let buttons = [
        ("Reset", !at_start),
        ("Back", !at_start),
        (play, len > 0),
        ("Step", !at_end),
    ];
    let mut clicked = None;
    ui.columns(buttons.len(), |columns| {
        for (i, (column, (text, enabled))) in columns.iter_mut().zip(buttons).enumerate() {
            let size = egui::vec2(column.available_width(), TOUCH_TARGET);
            let button = egui::Button::new(egui::RichText::new(text).size(18.0)).min_size(size);
            if column.add_enabled(enabled, button).clicked() {
                clicked = Some(i);
            }
        }
    });
    match clicked {
        Some(0) => stepper.reset(),
        Some(1) => stepper.back(),
        Some(2) => stepper.toggle_play(len),
        Some(3) => stepper.step(len),
        _ => {}
    }
    ui.vertical_centered(|ui| ui.label(format!("step {} of {len}", stepper.position)));
}

/// Applies a stepping shortcut to `stepper`.
pub fn step_key(stepper: &mut Stepper, key: Key, len: u64) {
    match key {
        Key::Space => stepper.toggle_play(len),
        Key::ArrowRight => stepper.step(len),
        Key::ArrowLeft => stepper.back(),
        Key::Home => stepper.reset(),
        Key::End => stepper.run_to_end(len),
        _ => {}
    }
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
