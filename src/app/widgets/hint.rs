//! Hints: what a hover shows, a finger can see too.
//!
//! A mouse hovers; a finger cannot, and egui forgets the pointer when the finger lifts. So on a
//! touch screen a hint is pinned: a long press on a control, or a tap on text, shows its hint
//! until the next touch anywhere. With a mouse, a hint is an ordinary hover tooltip.

use egui::{Id, Response, Sense, WidgetText};

/// Which widget's hint is pinned, kept between frames.
fn pinned_id() -> Id {
    Id::unique("rasterlab-pinned-hint")
}

/// Whether the screen is a finger's: one has touched it since the app started, or (in a
/// browser) the device's main pointer is one, so that a phone or a tablet is laid out and sized
/// for a finger before its first tap, and that tap lands on the layout it was aimed at.
pub fn touch(ctx: &egui::Context) -> bool {
    #[cfg(target_arch = "wasm32")]
    if crate::app::web::finger_first() {
        return true;
    }
    ctx.input(|i| i.has_touch_screen())
}

/// The verb for a press here: "tap" on a finger's screen, "click" with a mouse, so that what
/// the app asks a student to do names what the student's hand does.
pub fn press(ctx: &egui::Context) -> &'static str {
    if touch(ctx) { "tap" } else { "click" }
}

/// Hover text that a touch can show, see the module's doc.
pub trait Hint {
    /// `on_hover_text`, and on a touch screen the pinned hint.
    fn hint(self, text: impl Into<WidgetText>) -> Self;
}

impl Hint for Response {
    fn hint(self, text: impl Into<WidgetText>) -> Self {
        if !touch(&self.ctx) {
            return self.on_hover_text(text);
        }
        let text = text.into();
        // Controls take focus and act on a tap, so their hint waits for a long press; text
        // takes no focus (it may sense clicks, to select), so a tap shows its hint.
        let control = self.sense.is_focusable();
        let tappable = if control || self.sense.senses_click() {
            self.clone()
        } else {
            self.interact(Sense::click())
        };
        let opened = tappable.long_touched() || (!control && tappable.clicked());
        let id = self.id;
        let pressed = self.ctx.input(|i| i.pointer.any_pressed());
        let shown = self.ctx.data_mut(|d| {
            let key = pinned_id();
            if opened {
                d.insert_temp(key, id);
            } else if pressed && d.get_temp::<Id>(key) == Some(id) {
                d.remove::<Id>(key);
            }
            d.get_temp::<Id>(key) == Some(id)
        });
        if shown {
            self.show_tooltip_text(text);
            self
        } else {
            self.on_hover_text(text)
        }
    }
}

#[cfg(test)]
pub mod tests {
    use egui_kittest::Harness;
    use egui_kittest::kittest::Queryable;

    use super::*;

    /// A touch outside the UI, so that the harness reports a touch screen.
    pub fn touched<S>(harness: &mut Harness<'_, S>) {
        for phase in [egui::TouchPhase::Start, egui::TouchPhase::End] {
            harness.event(egui::Event::Touch {
                device_id: egui::TouchDeviceId(1),
                id: egui::TouchId(1),
                phase,
                pos: egui::pos2(-10.0, -10.0),
                force: None,
            });
        }
        harness.run();
    }

    #[test]
    fn a_tap_on_text_pins_its_hint_until_the_next_touch() {
        let mut harness = Harness::builder()
            .with_context_setup(crate::app::setup_context)
            .build_ui(|ui| {
                ui.label("dark level")
                    .hint("The darkest level the display can show");
                ui.add_space(200.0);
                ui.label("elsewhere");
            });
        touched(&mut harness);
        assert!(
            harness
                .query_by_label("The darkest level the display can show")
                .is_none()
        );
        harness.get_by_label("dark level").click();
        harness.run();
        harness.run();
        harness.event(egui::Event::PointerGone);
        harness.run();
        assert!(
            harness
                .query_by_label("The darkest level the display can show")
                .is_some(),
            "the hint shows after the finger lifts"
        );
        harness.get_by_label("elsewhere").click();
        harness.run();
        harness.run();
        assert!(
            harness
                .query_by_label("The darkest level the display can show")
                .is_none(),
            "the next touch puts it away"
        );
    }

    #[test]
    fn a_finger_is_asked_to_tap_and_a_mouse_to_click() {
        let mut harness = Harness::builder()
            .with_context_setup(crate::app::setup_context)
            .build_ui(|ui| {
                ui.label(format!("{} here", press(ui.ctx())));
            });
        harness.run();
        assert!(harness.query_by_label("click here").is_some());
        touched(&mut harness);
        assert!(harness.query_by_label("tap here").is_some());
    }
}
