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
    egui::ScrollArea::both()
        .id_salt(id)
        .auto_shrink([false, false])
        .show(ui, |ui| {
            egui::Grid::new((id, "lines"))
                .num_columns(2)
                .spacing([16.0, 0.0])
                .show(ui, |ui| {
                    for (i, line) in lines.iter().enumerate() {
                        let mut code = RichText::new(&line.code).monospace();
                        if line.active {
                            code = code.background_color(highlight).strong();
                        }
                        let response = ui.label(code);
                        if changed && Some(i) == last_running {
                            response.scroll_to_me(None);
                        }
                        if line.values.is_empty() {
                            ui.label("");
                        } else {
                            let values = format!("// {}", line.values);
                            ui.label(RichText::new(values).monospace().weak());
                        }
                        ui.end_row();
                    }
                });
        });
}
