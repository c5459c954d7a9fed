//! The step table shared by stepped lessons: one row per decision made, following the current
//! step, virtualized so a table of 2³² rows costs only its visible rows.

use crate::app::widgets::hint::Hint;
use egui::RichText;

/// One column: header, tooltip, and width in characters.
pub struct Column {
    /// The header text (the CSV header's name).
    pub name: &'static str,
    /// What the column means, shown on hover.
    pub help: &'static str,
    /// Width in monospace characters.
    pub chars: usize,
}

/// Shows rows `0..rows` of a table whose row `k` is `row(k)`, with the last row (the current
/// step) highlighted, under `title`. Returns whether "Copy CSV" was clicked.
pub fn step_table_ui<const N: usize>(
    ui: &mut egui::Ui,
    id: &str,
    title: &str,
    rows: u64,
    columns: &[Column; N],
    row: impl Fn(u64) -> Option<[String; N]>,
) -> bool {
    let mut copy = false;
    // A narrow column puts the button under the title rather than past its edge.
    ui.horizontal_wrapped(|ui| {
        ui.strong(title);
        copy = ui
            .button("Copy CSV")
            .hint("Copy the decisions made so far, with a header row")
            .clicked();
    });
    let char_w =
        ui.fonts_mut(|f| f.glyph_width(&egui::TextStyle::Monospace.resolve(ui.style()), '0')) + 1.0;
    let row_h = ui.text_style_height(&egui::TextStyle::Monospace) + 2.0;
    // A narrow column closes the gaps between cells before it cuts off the last one.
    let cells: f32 = columns.iter().map(|c| c.chars as f32 * char_w).sum();
    let gaps = N.saturating_sub(1).max(1) as f32;
    let gap = ((ui.available_width() - cells) / gaps).clamp(2.0, ui.spacing().item_spacing.x);
    ui.spacing_mut().item_spacing.x = gap;
    let cell = |ui: &mut egui::Ui, chars: usize, text: RichText| {
        ui.add_sized([chars as f32 * char_w, row_h], egui::Label::new(text))
    };
    ui.horizontal(|ui| {
        for column in columns {
            cell(
                ui,
                column.chars,
                RichText::new(column.name).monospace().strong(),
            )
            .hint(column.help);
        }
    });
    let current = rows.saturating_sub(1);
    let highlight = ui.visuals().selection.bg_fill.gamma_multiply(0.5);
    egui::ScrollArea::vertical()
        .id_salt(id)
        .auto_shrink([false, false])
        // Two rows at least, not egui's 64 points: a wrapped title must not push the panel
        // taller than the share it was given.
        .min_scrolled_height(2.0 * row_h)
        .stick_to_bottom(true)
        .show_rows(ui, row_h, rows as usize, |ui, range| {
            for k in range {
                let Some(texts) = row(k as u64) else { break };
                ui.horizontal(|ui| {
                    for (text, column) in texts.into_iter().zip(columns) {
                        let mut t = RichText::new(text).monospace();
                        if k as u64 == current {
                            t = t.background_color(highlight);
                        }
                        cell(ui, column.chars, t);
                    }
                });
            }
        });
    copy
}
