//! The first page: what rasterlab is, how to step, where the notes are, every lesson with what it
//! teaches, and what to try in the current one. Shown at the first start and from Help; Escape,
//! Start or the close button dismiss it.

use egui::RichText;

use crate::lessons::guide;
use crate::lessons::registry::LessonId;

/// What the first page asks of the app.
pub enum Choice {
    /// Open this lesson (and close the page).
    Open(LessonId),
    /// Close the page.
    Close,
}

/// Shows the first page over the app; `current` is the lesson whose things to try are listed.
/// On a `narrow` screen it fills the width, says how to step by touch, and puts each lesson's
/// summary under its button.
pub fn welcome_ui(ctx: &egui::Context, current: LessonId, narrow: bool) -> Option<Choice> {
    let mut choice = None;
    let mut open = true;
    let width = ctx.content_rect().width();
    egui::Window::new("Welcome to rasterlab")
        .open(&mut open)
        .collapsible(false)
        .resizable(!narrow)
        .default_width(640.0_f32.min(width - 24.0))
        .max_width(width - 24.0)
        .max_height(ctx.content_rect().height() * 0.85)
        .anchor(egui::Align2::CENTER_CENTER, egui::Vec2::ZERO)
        .show(ctx, |ui| {
            egui::ScrollArea::vertical().show(ui, |ui| {
                ui.label(
                    "An interactive companion to the COMP 471 notes: each lesson is one section, \
                     with the notes' names, symbols and code, and the current values substituted \
                     into every formula. Where the notes are wrong, the lesson shows the correct \
                     math beside them and says so (its \"Where the notes are wrong\" section).",
                );
                ui.add_space(6.0);
                ui.label(RichText::new("Stepping").strong());
                let keys = format!(
                    "→ steps, ← steps back, Space plays and pauses, Home and End go to the start \
                     and the end. Ctrl+Z undoes any edit, {} … {} opens a lesson, {} is \
                     presentation mode for a projector, F1 lists every shortcut. Edit → Copy link \
                     gives a link that opens the lesson exactly as it is.",
                    crate::app::lesson_key(0),
                    LessonId::ALL.len(),
                    crate::app::PRESENT_KEY
                );
                ui.label(if narrow {
                    "Step makes the next decision, Back undoes it exactly, Play runs the steps \
                     and Reset goes back to the start: the four buttons under the picture. The \
                     bar below them opens the lesson's controls and explanations; ☰ at the top \
                     opens another lesson. Edit → Copy link gives a link that opens the lesson \
                     exactly as it is."
                } else {
                    &keys
                });
                ui.add_space(6.0);
                ui.label(RichText::new("The lessons").strong());
                let mut lesson_ui = |ui: &mut egui::Ui, lesson: LessonId| {
                    let name = format!("{}  {}", lesson.section(), lesson.title());
                    if ui.button(name).clicked() {
                        choice = Some(Choice::Open(lesson));
                    }
                    ui.add(egui::Label::new(guide::summary(lesson)).wrap());
                };
                if narrow {
                    for lesson in LessonId::ALL {
                        lesson_ui(ui, lesson);
                        ui.add_space(4.0);
                    }
                } else {
                    egui::Grid::new("welcome-lessons")
                        .num_columns(2)
                        .spacing([12.0, 6.0])
                        .show(ui, |ui| {
                            for lesson in LessonId::ALL {
                                lesson_ui(ui, lesson);
                                ui.end_row();
                            }
                        });
                }
                ui.add_space(6.0);
                ui.label(RichText::new(format!("Things to try in {}", current.title())).strong());
                for item in guide::things_to_try(current) {
                    ui.horizontal_wrapped(|ui| {
                        ui.label("•");
                        ui.add(egui::Label::new(item).wrap());
                    });
                }
                ui.add_space(6.0);
                ui.label(RichText::new("Teaching with it").strong());
                ui.label(
                    "Edit → Add this setup to the deck makes a lecture of live slides; while \
                     presenting, Page Down and Page Up go through them and B blanks the screen. \
                     L shows the link to the class as a QR code for their phones. Edit → Copy \
                     picture and File → Export animation make pictures for other slides.",
                );
                ui.add_space(6.0);
                if ui.button("Start").clicked() {
                    choice = Some(Choice::Close);
                }
            });
        });
    if !open || ctx.input(|i| i.key_pressed(egui::Key::Escape)) {
        choice = Some(Choice::Close);
    }
    choice
}
