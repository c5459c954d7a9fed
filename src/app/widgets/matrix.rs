//! 4×4 matrices on screen, written as the notes write them (row-major, acting on column vectors),
//! read-only or with every cell editable and validated.

use egui::{RichText, TextEdit};
use glam::DMat4;

/// A number as a matrix cell shows it: up to four places, trailing zeros dropped, with the
/// typographic minus the notes print.
pub fn cell_text(x: f64) -> String {
    crate::num::fixed(x, 4).replace('-', "−")
}

/// Shows `m` in four rows, in a monospaced grid under `id`.
pub fn matrix_ui(ui: &mut egui::Ui, id: &str, m: &DMat4) {
    egui::Grid::new(id)
        .num_columns(4)
        .spacing([10.0, 2.0])
        .show(ui, |ui| {
            for r in 0..4 {
                for c in 0..4 {
                    ui.label(RichText::new(cell_text(m.col(c)[r])).monospace());
                }
                ui.end_row();
            }
        });
}

/// What an editing pass over a matrix did.
#[derive(Debug, Default)]
pub struct MatrixEdit {
    /// Some cell took a new value.
    pub changed: bool,
    /// A typed value was refused; the message says why and the cell keeps its last valid value.
    pub refused: Option<String>,
}

/// Edits `rows` (row-major) cell by cell. A cell's text is checked by `validate` when the user
/// leaves it or presses Enter; a refused text leaves the cell's value as it was.
pub fn matrix_edit_ui(
    ui: &mut egui::Ui,
    id: &str,
    name: &str,
    rows: &mut [[f64; 4]; 4],
    validate: impl Fn(&str) -> Result<f64, String>,
) -> MatrixEdit {
    let mut edit = MatrixEdit::default();
    let base = ui.make_persistent_id(id);
    egui::Grid::new(base)
        .num_columns(4)
        .spacing([4.0, 2.0])
        .show(ui, |ui| {
            for (r, row) in rows.iter_mut().enumerate() {
                for (c, value) in row.iter_mut().enumerate() {
                    let cell = base.with((r, c));
                    let mut text = ui
                        .data(|d| d.get_temp::<String>(cell))
                        .unwrap_or_else(|| cell_text(*value).replace('−', "-"));
                    let response = ui
                        .add(
                            TextEdit::singleline(&mut text)
                                .desired_width(58.0)
                                .font(egui::TextStyle::Monospace),
                        )
                        .accessible_name(format!("{name} row {} column {}", r + 1, c + 1));
                    if response.lost_focus() {
                        ui.data_mut(|d| d.remove::<String>(cell));
                        match validate(&text) {
                            Ok(v) if v != *value => {
                                *value = v;
                                edit.changed = true;
                            }
                            Ok(_) => {}
                            Err(message) => edit.refused = Some(message),
                        }
                    } else if response.has_focus() {
                        ui.data_mut(|d| d.insert_temp(cell, text));
                    }
                }
                ui.end_row();
            }
        });
    edit
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cells_read_like_the_notes() {
        assert_eq!(cell_text(1.0), "1");
        assert_eq!(cell_text(-0.0), "0");
        assert_eq!(cell_text(-1e-9), "0");
        assert_eq!(cell_text(std::f64::consts::FRAC_1_SQRT_2), "0.7071");
        assert_eq!(cell_text(-0.5), "−0.5");
        assert_eq!(cell_text(0.25), "0.25");
    }
}
