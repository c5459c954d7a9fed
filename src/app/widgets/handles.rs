//! Keyboard access to a canvas's handles, so that every point the mouse drags can also be
//! picked, moved and read without a mouse or without sight.
//!
//! Tab reaches the canvas, which then shows a focus ring; N picks the next handle (Shift+N the
//! one before); the arrows move it one unit, Shift+arrows ten. While such a canvas has focus
//! the arrows are its own: the app's shortcuts ask [`canvas_focused`] and leave them, while
//! Space, Home, End, the digits and P keep their meaning. A line along the canvas's bottom edge
//! and the canvas's AccessKit node say which handle is picked and where it is; the node's label
//! names every handle, so a screen reader hears them all without picking one.

use egui::{EventFilter, Id, Key, Modifiers, Response};
use glam::IVec2;

/// One point on a canvas that the keys can pick and move.
pub struct Handle {
    /// Its name, as the panel calls it: "endpoint From".
    pub name: String,
    /// Where it is, as the panel writes it: "(8, 3)".
    pub at: String,
    /// Whether a link's lock holds it where it is.
    pub locked: bool,
}

impl Handle {
    /// A handle that moves freely.
    pub fn new(name: impl Into<String>, at: impl Into<String>) -> Handle {
        Handle {
            name: name.into(),
            at: at.into(),
            locked: false,
        }
    }

    /// The same handle, held where it is when `locked`.
    pub fn locked(self, locked: bool) -> Handle {
        Handle { locked, ..self }
    }
}

/// A pixel written as the panels write it: `(8, 3)`.
pub fn pixel_text(p: IVec2) -> String {
    format!("({}, {})", p.x, p.y)
}

/// What the handle keys asked for this frame.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct HandleKeys {
    /// The picked handle, while the canvas has focus.
    pub selected: Option<usize>,
    /// How far to move it, in units, in screen directions (x right, y down): ±1 a press, ±10
    /// with Shift. The lesson says what a unit is and turns y up where its axis points up.
    pub moved: Option<IVec2>,
}

/// Where the temporary data remembers which canvas last took the arrows.
fn owner_key() -> Id {
    Id::unique("handles-arrow-owner")
}

fn selected_key(canvas: Id) -> Id {
    canvas.with("selected-handle")
}

/// Whether a canvas with handles has keyboard focus, so the arrows are its own and the other
/// single keys act as if nothing had focus.
pub fn canvas_focused(ctx: &egui::Context) -> bool {
    let focused = ctx.memory(|m| m.focused());
    focused.is_some() && ctx.data(|d| d.get_temp::<Id>(owner_key())) == focused
}

/// The handle picked on `canvas`, among `count`.
fn selected(ctx: &egui::Context, canvas: Id, count: usize) -> usize {
    let i = ctx.data(|d| d.get_temp::<usize>(selected_key(canvas)));
    i.unwrap_or(0).min(count.saturating_sub(1))
}

/// Reads N, Shift+N and the arrows for the canvas `response` with `count` handles: while it has
/// focus it keeps the arrows from moving the focus, and marks the response changed when a
/// handle is to move (so a screen reader hears the new place).
pub fn keys(response: &mut Response, count: usize) -> HandleKeys {
    let ctx = response.ctx.clone();
    if count == 0 || !response.has_focus() {
        return HandleKeys::default();
    }
    ctx.memory_mut(|m| {
        m.set_focus_lock_filter(
            response.id,
            EventFilter {
                horizontal_arrows: true,
                vertical_arrows: true,
                ..EventFilter::default()
            },
        );
    });
    ctx.data_mut(|d| d.insert_temp(owner_key(), response.id));
    let mut i = selected(&ctx, response.id, count);
    let moved = ctx.input_mut(|input| {
        // Shift first: a pattern without Shift also matches a press with it.
        if input.consume_key(Modifiers::SHIFT, Key::N) {
            i = (i + count - 1) % count;
        }
        if input.consume_key(Modifiers::NONE, Key::N) {
            i = (i + 1) % count;
        }
        let mut moved = IVec2::ZERO;
        for (key, direction) in [
            (Key::ArrowLeft, IVec2::NEG_X),
            (Key::ArrowRight, IVec2::X),
            (Key::ArrowUp, IVec2::NEG_Y),
            (Key::ArrowDown, IVec2::Y),
        ] {
            moved += direction * 10 * input.count_and_consume_key(Modifiers::SHIFT, key) as i32;
            moved += direction * input.count_and_consume_key(Modifiers::NONE, key) as i32;
        }
        moved
    });
    ctx.data_mut(|d| d.insert_temp(selected_key(response.id), i));
    let moved = (moved != IVec2::ZERO).then_some(moved);
    if moved.is_some() {
        response.mark_changed();
        // What was drawn before the move is redrawn at once.
        ctx.request_repaint();
    }
    HandleKeys {
        selected: Some(i),
        moved,
    }
}

/// The line that says which handle the keys act on and where it is.
fn readout(handle: &Handle) -> String {
    if handle.locked {
        format!(
            "Selected: {} {} — locked by the link",
            handle.name, handle.at
        )
    } else {
        format!(
            "Selected: {} {} — arrows move it (Shift: by 10), N picks the next",
            handle.name, handle.at
        )
    }
}

/// While the canvas `response` has focus, rings it and shows along its bottom edge the line
/// saying which of `handles` is picked (over the picture, so the canvas keeps its size); gives
/// its AccessKit node a label of `summary` and every handle with its place, that line as its
/// value, and `step` (the current step's explanation, if the lesson has one) as its
/// description.
pub fn describe_ui(
    ui: &mut egui::Ui,
    response: &Response,
    summary: &str,
    handles: &[Handle],
    step: Option<&str>,
) {
    let picked = response
        .has_focus()
        .then(|| handles.get(selected(ui.ctx(), response.id, handles.len())))
        .flatten();
    let line = picked.map(readout);
    let names: Vec<String> = handles
        .iter()
        .map(|h| format!("{} at {}", h.name, h.at))
        .collect();
    let label = if names.is_empty() {
        summary.to_owned()
    } else {
        format!("{summary}; handles: {}", names.join(", "))
    };
    response.widget_info(|| {
        let mut info = egui::WidgetInfo::labeled(egui::Role::Image, true, &label);
        info.current_text_value = line.clone();
        info
    });
    if let Some(step) = step {
        super::explanation::describe_step(response, step);
    }
    let Some(line) = line else { return };
    let rect = response.rect;
    ui.painter().rect_stroke(
        rect.expand(2.0),
        2.0,
        ui.visuals().selection.stroke,
        egui::StrokeKind::Outside,
    );
    let height = ui.text_style_height(&egui::TextStyle::Body) + 6.0;
    let strip = egui::Rect::from_min_max(egui::pos2(rect.left(), rect.bottom() - height), rect.max);
    ui.painter().rect_filled(
        strip,
        0.0,
        ui.visuals().extreme_bg_color.gamma_multiply(0.85),
    );
    let text = egui::RichText::new(line).strong();
    ui.put(
        strip.shrink2(egui::vec2(6.0, 3.0)),
        egui::Label::new(text).truncate(),
    );
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_readout_names_the_picked_handle_and_its_lock() {
        let to = Handle::new("endpoint To", "(8, 3)");
        assert!(readout(&to).starts_with("Selected: endpoint To (8, 3) — arrows"));
        let from = Handle::new("endpoint From", "(0, 0)").locked(true);
        assert!(readout(&from).ends_with("locked by the link"));
    }
}
