//! Draws any [`Explanation`] from the core: formulas and substituted lines in monospace, the
//! verdict strong, notes weak, and in quiz mode only the lines the quiz may show. An empty
//! title is left out, for a caller that draws it its own way.

use egui::RichText;

use crate::lessons::explain::{Explanation, LineKind};

/// Draws `explanation`, leaving out the lines quiz mode hides when `quiz` is on.
pub fn explanation_ui(ui: &mut egui::Ui, explanation: &Explanation, quiz: bool) {
    if !explanation.title.is_empty() {
        ui.strong(&explanation.title);
    }
    for line in explanation.shown(quiz) {
        let text = RichText::new(&line.text);
        let text = match line.kind {
            LineKind::Formula => text.monospace(),
            LineKind::Substituted => text.monospace(),
            LineKind::Verdict => text.strong(),
            LineKind::Note => text.weak(),
        };
        ui.add(egui::Label::new(text).wrap());
    }
}
