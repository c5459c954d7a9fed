//! The menu bar and the lesson list: the navigator beside the lesson, its compact tabs in the
//! presentation bar, and its ☰ menu where the bar is too narrow.

use super::keys::{PRESENT_KEY, lesson_key};
use super::{RasterlabApp, widgets::hint::Hint};
use crate::lessons::registry::LessonId;

impl RasterlabApp {
    /// The menu bar; on a `narrow` screen the lesson list is its first menu and the toggles
    /// beside the menus, which are also under View, are left out.
    pub(super) fn menu_ui(&mut self, ui: &mut egui::Ui, narrow: bool) {
        egui::MenuBar::new().ui(ui, |ui| {
            if narrow {
                self.lesson_menu_ui(ui);
            }
            ui.menu_button("File", |ui| {
                if ui
                    .button("Open or save a deck…")
                    .hint("A lecture's slides as a .ron file, in the deck's panel")
                    .clicked()
                {
                    self.deck.open = true;
                    ui.close();
                }
                if ui.button("Export PNG…  (Ctrl+E)").clicked() {
                    self.export.open = true;
                    ui.close();
                }
                if ui
                    .button("Export animation…")
                    .hint("The stepped run as an animated GIF or PNG, for a slide")
                    .clicked()
                {
                    self.animation.open = true;
                    ui.close();
                }
                if ui.button("Quit  (Ctrl+Q)").clicked() {
                    ui.ctx().send_viewport_cmd(egui::ViewportCommand::Close);
                }
            });
            ui.menu_button("Edit", |ui| {
                let (can_undo, can_redo) = {
                    let lesson = self.lesson();
                    (lesson.can_undo(), lesson.can_redo())
                };
                if ui
                    .add_enabled(can_undo, egui::Button::new("Undo  (Ctrl+Z)"))
                    .clicked()
                {
                    self.undo();
                }
                if ui
                    .add_enabled(can_redo, egui::Button::new("Redo  (Ctrl+Shift+Z)"))
                    .clicked()
                {
                    self.redo();
                }
                ui.separator();
                if ui
                    .button("Reset this lesson")
                    .hint("Back to the lesson as it first opens (Ctrl+Z undoes it)")
                    .clicked()
                {
                    self.reset(self.current);
                    ui.close();
                }
                if ui
                    .button("Reset all lessons")
                    .hint(
                        "Every lesson back to how it first opens; Ctrl+Z in a lesson undoes it \
                         there",
                    )
                    .clicked()
                {
                    for lesson in LessonId::ALL {
                        self.reset(lesson);
                    }
                    ui.close();
                }
                ui.separator();
                if ui
                    .button("Copy picture  (Ctrl+Shift+C)")
                    .hint("The canvas as an image on the clipboard, to paste into a slide")
                    .clicked()
                {
                    self.copy_picture(ui.ctx());
                    ui.close();
                }
                if ui
                    .button("Add this setup to the deck")
                    .hint("The lesson as it is now, as the deck's next slide")
                    .clicked()
                {
                    self.add_to_deck();
                    ui.close();
                }
                if ui
                    .button("Copy link to this setup")
                    .hint("A link that opens this lesson as it is now")
                    .clicked()
                {
                    let text = self.link_text();
                    ui.ctx().copy_text(text.clone());
                    self.notice = Some(format!("Copied: {text}"));
                    ui.close();
                }
                if !self.page.has_address() {
                    ui.horizontal(|ui| {
                        ui.label("Link address");
                        ui.add(
                            egui::TextEdit::singleline(&mut self.settings.link_base)
                                .desired_width(220.0),
                        )
                        .hint(
                            "Put before the # of a copied link: the web version's address, or \
                         rasterlab: for rasterlab open",
                        );
                    });
                }
            });
            ui.menu_button("View", |ui| {
                ui.checkbox(
                    &mut self.settings.presentation,
                    format!("Presentation mode  ({PRESENT_KEY})"),
                );
                ui.checkbox(&mut self.settings.dark, "Dark theme");
                ui.checkbox(&mut self.settings.show_timings, "Show measured times");
                if cfg!(target_arch = "wasm32") {
                    ui.checkbox(&mut self.settings.read_aloud, "Read aloud")
                        .hint("Speaks each control as it gains focus or changes");
                }
                ui.checkbox(&mut self.deck.open, "Deck panel")
                    .hint("The lecture's slides: add, reorder, retitle, present");
                ui.checkbox(&mut self.deck.show_note, "Teacher's note")
                    .hint("The slide's note over the lesson, for you: the class sees it too");
                ui.separator();
                if ui.button("Zoom in  (Ctrl +)").clicked() {
                    self.set_zoom(self.settings.ui_zoom + 0.1);
                }
                if ui.button("Zoom out  (Ctrl −)").clicked() {
                    self.set_zoom(self.settings.ui_zoom - 0.1);
                }
                if ui.button("Actual size  (Ctrl 0)").clicked() {
                    self.settings.ui_zoom = 1.0;
                }
                ui.separator();
                if ui
                    .button("Show link to the class  (L)")
                    .hint("This setup's link as a QR code for phones, large enough for a hall")
                    .clicked()
                {
                    self.class_card.open = true;
                    ui.close();
                }
                if ui
                    .button("Embed this setup…")
                    .hint("The HTML that shows this lesson, alone, in a course page")
                    .clicked()
                {
                    self.show_embed = true;
                    ui.close();
                }
            });
            ui.menu_button("Help", |ui| {
                if ui.button("Welcome and things to try").clicked() {
                    self.show_welcome = true;
                    ui.close();
                }
                if ui.button("Keyboard shortcuts  (F1)").clicked() {
                    self.show_shortcuts = true;
                    ui.close();
                }
                if ui.button("Read a hand-in code…").clicked() {
                    self.exercises.read_code();
                    ui.close();
                }
            });
            if narrow {
                super::deck::slide_label_ui(ui, &self.deck, false);
                return;
            }
            ui.separator();
            ui.toggle_value(&mut self.settings.presentation, "Presentation")
                .hint(format!(
                    "Larger text and thicker lines for a projector ({PRESENT_KEY})"
                ));
            // A toggle, like Presentation: lit when on, so it reads as a state, not an action.
            ui.toggle_value(&mut self.settings.dark, "Dark theme")
                .hint("Dark background for a dim room; off is the light theme");
            ui.label(format!("UI zoom {:.0}%", self.settings.ui_zoom * 100.0))
                .hint("Ctrl + / Ctrl − / Ctrl 0");
            if self.settings.presentation {
                ui.separator();
                // The lessons as tabs where the bar has room for them, else as its menu.
                let slide = if self.deck.presenting().is_some() {
                    super::deck::SLIDE_LABEL_ROOM
                } else {
                    0.0
                };
                if self.navigator_width(ui) + slide <= ui.available_width() {
                    self.navigator_ui(ui, true);
                } else {
                    self.lesson_menu_ui(ui);
                }
            }
            super::deck::slide_label_ui(ui, &self.deck, true);
        });
    }

    /// The lesson list as the bar's ☰ menu, named by the current lesson's section.
    fn lesson_menu_ui(&mut self, ui: &mut egui::Ui) {
        let current = format!("☰ {}", self.current.section());
        ui.menu_button(current, |ui| {
            let before = self.current;
            self.navigator_ui(ui, false);
            if self.current != before {
                ui.close();
            }
        });
    }

    /// The width the compact lesson tabs of [`RasterlabApp::navigator_ui`] take in `ui`.
    fn navigator_width(&self, ui: &egui::Ui) -> f32 {
        let font = egui::TextStyle::Button.resolve(ui.style());
        let spacing = ui.spacing();
        let pad = 2.0 * spacing.button_padding.x + spacing.item_spacing.x;
        LessonId::ALL
            .into_iter()
            .filter(|&lesson| self.offers(lesson))
            .map(|lesson| {
                let text = if lesson == self.current {
                    format!("{}  {}", lesson.section(), lesson.title())
                } else {
                    lesson.section().to_owned()
                };
                let galley =
                    ui.fonts_mut(|f| f.layout_no_wrap(text, font.clone(), egui::Color32::WHITE));
                galley.size().x + pad
            })
            .sum()
    }

    /// The lesson list; `compact` (the presentation top bar, where width is short) names only
    /// the current lesson in full and the others by their section, with the title on hover.
    pub(super) fn navigator_ui(&mut self, ui: &mut egui::Ui, compact: bool) {
        for (index, lesson) in LessonId::ALL.into_iter().enumerate() {
            if !self.offers(lesson) {
                continue;
            }
            let (title, section) = (lesson.title(), lesson.section());
            let current = self.current == lesson;
            let text = if compact && !current {
                section.to_owned()
            } else {
                format!("{section}  {title}")
            };
            let response = ui
                .selectable_label(current, text)
                .hint(format!("{title} ({})", lesson_key(index)));
            if response.clicked() {
                self.current = lesson;
            }
        }
    }
}
