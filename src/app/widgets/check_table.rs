//! "Check my table", shared by the Lines, Circles and Shading lessons: a text box for the table
//! traced on paper (pasted, typed, or loaded from a file: a path on the desktop, the browser's
//! picker in a tab; not by a drop, which the Shading lesson's scene field takes), checked
//! against the lesson's trace by the core ([`crate::lessons::check`]) every frame the section
//! is open, so the verdict follows the lesson's current case. The result shows a copy of the table with the
//! first wrong row and cell marked, "N of M rows right", and the explanation of that step.
//!
//! The text box is bounded by [`MAX_CHARS`] (egui cuts a longer paste there, and the panel
//! says so). Ctrl+Z in the box undoes its edits, as in every text field of the app; the text
//! is not lesson state, so the lesson's undo history does not hold it.

use egui::RichText;

use crate::app::files::{self, Inbox, OpenField};
use crate::app::widgets::explanation::explanation_ui;
use crate::app::widgets::hint::Hint;
use crate::lessons::check::{CheckTable, MAX_TABLE_BYTES, Report, Wrong, check, layout_names};

/// The most characters the text box holds: a table of about a thousand rows, a few times what
/// a lesson's case has, and small enough for the box to lay out at every frame.
pub const MAX_CHARS: usize = 32 * 1024;

/// Widest shown cell, in characters; a longer one is cut with `…`.
const CELL_CHARS: usize = 10;

/// The panel's state: the text and the file field. GUI state, not saved.
#[derive(Default)]
pub struct CheckPanel {
    text: String,
    path_text: String,
    inbox: Inbox,
    /// Why the last file could not be loaded.
    failure: Option<String>,
    /// The mistake row the copy was last scrolled to, so it scrolls once per new mistake.
    scrolled_to: Option<usize>,
}

impl CheckPanel {
    /// The collapsible section under `id`, checking against `trace`.
    pub fn ui<T: CheckTable>(&mut self, ui: &mut egui::Ui, id: &str, trace: &T) {
        egui::CollapsingHeader::new(RichText::new("Check my table").strong())
            .id_salt(id)
            .show(ui, |ui| self.body_ui(ui, id, trace));
    }

    fn body_ui<T: CheckTable>(&mut self, ui: &mut egui::Ui, id: &str, trace: &T) {
        let layouts = layout_names(trace.layouts());
        ui.add(
            egui::Label::new(format!(
                "Paste the table you traced on paper, one step a line: {layouts}. Spaces, \
                 tabs or commas between cells; a header line or none; d as an integer, a \
                 decimal or a fraction (-8.75, -35/4)."
            ))
            .wrap(),
        );
        let edit = egui::TextEdit::multiline(&mut self.text)
            .id_salt((id, "text"))
            .code_editor()
            .char_limit(MAX_CHARS)
            .desired_rows(6)
            .desired_width(f32::INFINITY)
            .hint_text("0 0 0 -2 E");
        let label = ui.label("Your table");
        ui.add(edit)
            .labelled_by(label.id)
            .hint("Paste with Ctrl+V (⌘V on a Mac); Ctrl+Z undoes an edit");
        self.load_ui(ui);
        if self.text.chars().count() >= MAX_CHARS {
            ui.colored_label(
                ui.visuals().warn_fg_color,
                format!("The box holds {MAX_CHARS} characters; the table was cut there."),
            );
        }
        if self.text.trim().is_empty() {
            return;
        }
        match check(trace, &self.text) {
            Ok(report) => self.report_ui(ui, id, &report),
            Err(e) => {
                ui.colored_label(ui.visuals().error_fg_color, e.to_string());
            }
        }
    }

    /// Clear, and Load from a file through the app's one file field.
    fn load_ui(&mut self, ui: &mut egui::Ui) {
        ui.horizontal_wrapped(|ui| {
            if ui.button("Clear").clicked() {
                self.text.clear();
                self.failure = None;
            }
            let field = OpenField {
                label: "Table file",
                button: "Load",
                accept: ".txt,.csv,.tsv",
                hint: "A text or CSV file holding the table",
                width: 120.0,
            };
            if let Some(path) = files::open_ui(ui, &self.inbox, &mut self.path_text, &field) {
                let read = crate::input::read_text_bounded(&path, MAX_TABLE_BYTES as u64);
                self.loaded(read.map_err(|e| e.to_string()));
            }
        });
        for file in self.inbox.take() {
            let text = file.and_then(|f| {
                String::from_utf8(f.bytes.to_vec())
                    .map_err(|_| format!("{}: not UTF-8 text", f.path.display()))
            });
            self.loaded(text);
        }
        if let Some(message) = &self.failure {
            ui.colored_label(ui.visuals().error_fg_color, message);
        }
    }

    /// Puts a loaded file's text in the box, or says why not.
    fn loaded(&mut self, text: Result<String, String>) {
        self.failure = None;
        match text {
            Ok(text) if text.chars().count() > MAX_CHARS => {
                self.failure = Some(format!(
                    "The file has more than {MAX_CHARS} characters, more than a table traced \
                     by hand."
                ));
            }
            Ok(text) => self.text = text,
            Err(message) => self.failure = Some(message),
        }
    }

    fn report_ui(&mut self, ui: &mut egui::Ui, id: &str, report: &Report) {
        let summary = RichText::new(report.summary()).strong();
        if report.all_right() {
            ui.colored_label(egui::Color32::from_rgb(0, 140, 60), summary);
        } else {
            ui.label(summary);
        }
        let mistake = report.mistake.as_ref();
        if let Some(mistake) = mistake {
            ui.colored_label(ui.visuals().error_fg_color, mistake.to_string());
        }
        let wrong_row = mistake.map(|m| m.row);
        let wrong_cell = mistake.and_then(|m| match m.wrong {
            Wrong::Cell { index, .. } => Some(index),
            _ => None,
        });
        self.copy_ui(ui, id, report, wrong_row, wrong_cell);
        if let Some(explanation) = mistake.and_then(|m| m.explanation.as_ref()) {
            ui.separator();
            explanation_ui(ui, explanation, false);
        }
    }

    /// The table as read, row numbers first, the wrong row tinted and its wrong cell marked.
    fn copy_ui(
        &mut self,
        ui: &mut egui::Ui,
        id: &str,
        report: &Report,
        wrong_row: Option<usize>,
        wrong_cell: Option<usize>,
    ) {
        let mistake_line = report
            .mistake
            .as_ref()
            .map(ToString::to_string)
            .unwrap_or_default();
        let char_w = ui
            .fonts_mut(|f| f.glyph_width(&egui::TextStyle::Monospace.resolve(ui.style()), '0'))
            + 1.0;
        let row_h = ui.text_style_height(&egui::TextStyle::Monospace) + 2.0;
        let widths: Vec<usize> = (0..report.columns.len())
            .map(|i| {
                let widest = report.rows.iter().map(|r| r[i].chars().count()).max();
                let name = report.columns[i].name().len();
                widest.unwrap_or(0).max(name).min(CELL_CHARS) + 1
            })
            .collect();
        let row_chars = report.rows.len().to_string().len() + 1;
        let cell = |ui: &mut egui::Ui, chars: usize, text: RichText| {
            ui.add_sized([chars as f32 * char_w, row_h], egui::Label::new(text))
        };
        ui.horizontal(|ui| {
            cell(ui, row_chars, RichText::new("row").monospace().weak())
                .hint("The data rows, counted from 1");
            for (column, chars) in report.columns.iter().zip(&widths) {
                cell(
                    ui,
                    *chars,
                    RichText::new(column.name()).monospace().strong(),
                );
            }
        });
        let error = ui.visuals().error_fg_color;
        let mut area = egui::ScrollArea::vertical()
            .id_salt((id, "copy"))
            .max_height(row_h * 8.0)
            .auto_shrink([false, true]);
        if wrong_row != self.scrolled_to {
            self.scrolled_to = wrong_row;
            let above = wrong_row.map_or(0, |r| r.saturating_sub(3));
            area =
                area.vertical_scroll_offset(above as f32 * (row_h + ui.spacing().item_spacing.y));
        }
        area.show_rows(ui, row_h, report.rows.len(), |ui, range| {
            for i in range {
                let row = i + 1;
                let wrong = wrong_row == Some(row);
                let tint = |t: RichText| {
                    if wrong {
                        t.background_color(error.gamma_multiply(0.15))
                    } else {
                        t
                    }
                };
                ui.horizontal(|ui| {
                    cell(
                        ui,
                        row_chars,
                        tint(RichText::new(row.to_string()).monospace().weak()),
                    );
                    for (index, (text, chars)) in report.rows[i].iter().zip(&widths).enumerate() {
                        let shown: String = if text.chars().count() > CELL_CHARS {
                            text.chars().take(CELL_CHARS - 1).chain(['…']).collect()
                        } else {
                            text.clone()
                        };
                        let t = RichText::new(shown).monospace();
                        if wrong && wrong_cell == Some(index) {
                            let marked = t
                                .strong()
                                .color(egui::Color32::WHITE)
                                .background_color(error);
                            let response = cell(ui, *chars, marked).hint(&mistake_line);
                            // A screen reader hears which cell is marked, and why.
                            response.ctx.accesskit_node_builder(response.id, |node| {
                                node.set_description(format!(
                                    "the first wrong cell: {mistake_line}"
                                ))
                            });
                        } else {
                            cell(ui, *chars, tint(t));
                        }
                    }
                });
            }
        });
    }
}
