//! A notes' figure as code, with the lines that run at the current step highlighted and the
//! current values as trailing comments.

use egui::{Color32, RichText};

use crate::lessons::CodeLine;

/// Shows `lines` under `title` in a scrollable monospace listing.
pub fn listing_ui(ui: &mut egui::Ui, id: &str, title: &str, lines: &[CodeLine]) {
    let highlight = if ui.visuals().dark_mode {
        Color32::from_rgb(0x4a, 0x3c, 0x10)
    } else {
        Color32::from_rgb(0xff, 0xe9, 0xa8)
    };
    ui.strong(title);
    // Scroll the last running line into view when the running lines change (a step), but
    // leave the student's own scrolling alone otherwise.
    let running: Vec<bool> = lines.iter().map(|l| l.active).collect();
    let memory_id = ui.make_persistent_id((id, "running"));
    let changed = ui.data_mut(|d| {
        let previous = d.get_temp::<Vec<bool>>(memory_id);
        d.insert_temp(memory_id, running.clone());
        previous.is_some_and(|p| p != running)
    });
    let last_running = running.iter().rposition(|a| *a);
    // The values' column starts after the longest line that has values (lines without any, such
    // as a long signature, may run past it). Where the column would not fit, each line's values
    // go on the row below it instead, so they are never cut off.
    let font = egui::TextStyle::Monospace.resolve(ui.style());
    let char_width = ui.ctx().fonts_mut(|f| f.glyph_width(&font, '0'));
    let chars = |text: &str| text.chars().count() as f32;
    let code_width = lines
        .iter()
        .filter(|l| !l.values.is_empty())
        .map(|l| chars(&l.code))
        .fold(0.0, f32::max);
    let values_width = lines
        .iter()
        .map(|l| chars(&l.values) + 3.0)
        .fold(0.0, f32::max);
    let gap = 2.0;
    let beside = (code_width + gap + values_width) * char_width <= ui.available_width();
    let column = (code_width + gap) * char_width;
    egui::ScrollArea::both()
        .id_salt(id)
        .auto_shrink([false, false])
        .show(ui, |ui| {
            ui.spacing_mut().item_spacing.y = 0.0;
            for (i, line) in lines.iter().enumerate() {
                let mut code = RichText::new(&line.code).monospace();
                if line.active {
                    code = code.background_color(highlight).strong();
                }
                let values = (!line.values.is_empty()).then(|| {
                    RichText::new(format!("// {}", line.values))
                        .monospace()
                        .weak()
                });
                ui.horizontal(|ui| {
                    ui.spacing_mut().item_spacing.x = 0.0;
                    let response = ui.add(egui::Label::new(code).extend());
                    if changed && Some(i) == last_running {
                        response.scroll_to_me(None);
                    }
                    if beside && let Some(values) = values.clone() {
                        ui.add_space((column - response.rect.width()).max(gap * char_width));
                        ui.add(egui::Label::new(values).extend());
                    }
                });
                if !beside && let Some(values) = values {
                    ui.horizontal(|ui| {
                        ui.add_space(4.0 * char_width);
                        ui.add(egui::Label::new(values).wrap());
                    });
                }
            }
        });
}
