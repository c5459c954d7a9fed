//! Widgets shared by lessons.

pub mod canvas;
pub mod check_table;
pub mod exercise;
pub mod explanation;
pub mod field;
pub mod handles;
pub mod hint;
pub mod layout;
pub mod listing;
pub mod matrix;
pub mod pixel_grid;
pub mod readout;
pub mod scene_controls;
pub mod staged;
pub mod step_table;
pub mod stepper;

/// What the last file action (Save, Open, an export) said: plain when it went through, in the
/// error colour when it was refused, nothing before the first.
pub fn outcome_ui(ui: &mut egui::Ui, said: Option<&Result<String, String>>) {
    match said {
        Some(Ok(text)) => {
            ui.label(text.as_str());
        }
        Some(Err(text)) => {
            ui.colored_label(ui.visuals().error_fg_color, text.as_str());
        }
        None => {}
    }
}
