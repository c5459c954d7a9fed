//! Draws any [`Explanation`] from the core: formulas and substituted lines in monospace, the
//! verdict strong, notes weak, and in quiz mode only the lines the quiz may show. An empty
//! title is left out, for a caller that draws it its own way. The same lines, as one text,
//! describe the canvas to a screen reader.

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

/// What [`explanation_ui`] shows, as one text for a screen reader: the title, then each line
/// quiz mode shows, one sentence after another.
pub fn explanation_text(explanation: &Explanation, quiz: bool) -> String {
    std::iter::once(explanation.title.as_str())
        .chain(explanation.shown(quiz).map(|line| line.text.as_str()))
        .filter(|text| !text.is_empty())
        .collect::<Vec<_>>()
        .join(". ")
}

/// Gives the canvas `response`'s AccessKit node `text` (an [`explanation_text`]) as its
/// description, so a screen reader hears the step the panel explains.
pub fn describe_step(response: &egui::Response, text: &str) {
    response
        .ctx
        .accesskit_node_builder(response.id, |node| node.set_description(text));
}
