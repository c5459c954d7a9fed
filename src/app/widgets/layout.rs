//! Layout pieces every stepped lesson shares: the bottom split of listing and table, the canvas
//! toolbar, the errata section and the notes' reasoning.

use crate::app::widgets::hint::Hint;
use egui::RichText;

use crate::canvas::grid::GridView;
use crate::lessons::Reasoning;

/// What the canvas toolbar asks the lesson to do with the view.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ViewRequest {
    /// Fit the figure into the canvas (sized once the canvas is allocated below the toolbar).
    Fit,
    /// Centre the view on the current pixel.
    GoToCurrent,
}

/// The bottom panel: the notes' listing on the larger left share (its comments carry the
/// values), the step table on the right; both draw from `lesson`. On a narrow screen it takes
/// at most 40 % of the canvas area's height, so the figure above keeps the rest when the
/// controls sheet shortens the area. It opens at 36 % of it, or 28 % when the UI is enlarged
/// (presentation mode, Ctrl +): larger text makes every bar around the figure taller, and the
/// figure must not come out smaller on the projector than on the laptop. On a narrow screen
/// the listing and the table take turns at the full width, one tap apart.
pub fn bottom_split_ui<T>(
    ui: &mut egui::Ui,
    id: &'static str,
    lesson: &mut T,
    listing: impl FnOnce(&mut T, &mut egui::Ui),
    table: impl FnOnce(&mut T, &mut egui::Ui),
) {
    let height = ui.available_height();
    let narrow = crate::app::lessons::narrow(ui.ctx());
    let most = if narrow { height * 0.4 } else { height };
    let share = if ui.ctx().zoom_factor() > 1.0 {
        0.28
    } else {
        0.36
    };
    egui::Panel::bottom(crate::app::lessons::per_zoom(ui.ctx(), id))
        .resizable(true)
        .default_size(height * share)
        .size_range(20.0..=most.max(20.0))
        .show(ui, |ui| {
            if narrow {
                let key = egui::Id::unique((id, "shows-the-table"));
                let mut table_shown = ui.data(|d| d.get_temp(key)).unwrap_or(false);
                ui.horizontal(|ui| {
                    ui.selectable_value(&mut table_shown, false, "The notes' code");
                    ui.selectable_value(&mut table_shown, true, "Step table");
                });
                ui.data_mut(|d| d.insert_temp(key, table_shown));
                if table_shown {
                    table(lesson, ui);
                } else {
                    listing(lesson, ui);
                }
                return;
            }
            let size = ui.available_size();
            ui.horizontal_top(|ui| {
                let layout = egui::Layout::top_down(egui::Align::Min);
                ui.allocate_ui_with_layout(egui::vec2(size.x * 0.6, size.y), layout, |ui| {
                    listing(lesson, ui)
                });
                ui.separator();
                ui.vertical(|ui| table(lesson, ui));
            });
        });
}

/// Fit, go-to-current and zoom buttons above a canvas; zooming is applied to `view` here, the
/// rest is returned for the lesson, which knows its figure.
pub fn view_toolbar_ui(
    ui: &mut egui::Ui,
    view: &mut GridView,
    fit_label: &str,
) -> Option<ViewRequest> {
    let mut request = None;
    // On a phone the buttons say less, so that the row fits; wrapped, the readout goes under
    // them whole rather than off the edge.
    let narrow = crate::app::lessons::narrow(ui.ctx());
    let (fit, current) = if narrow {
        ("Fit", "Current pixel")
    } else {
        (fit_label, "Go to current pixel")
    };
    ui.horizontal_wrapped(|ui| {
        let button = ui.button(fit);
        let button = if narrow {
            button.hint(fit_label)
        } else {
            button
        };
        if button.clicked() {
            request = Some(ViewRequest::Fit);
        }
        if ui.button(current).clicked() {
            request = Some(ViewRequest::GoToCurrent);
        }
        let (low, high) = (*GridView::CELL_RANGE.start(), *GridView::CELL_RANGE.end());
        if ui.button("−").hint("Zoom out (or use the wheel)").clicked() {
            view.cell = (view.cell / 1.25).max(low);
        }
        if ui.button("+").hint("Zoom in (or use the wheel)").clicked() {
            view.cell = (view.cell * 1.25).min(high);
        }
        let readout = format!("{:.0} pt per pixel", view.cell);
        ui.add(egui::Label::new(readout).wrap_mode(egui::TextWrapMode::Extend))
            .hint("The size of one pixel cell on screen; the wheel zooms");
    });
    request
}

/// A collapsing section's `text`, laid out to wrap at the width left in `ui`. egui lays a
/// section's title out on one line, and a title wider than the panel widens the panel's layout
/// for everything after it: every later label then wraps past the panel's edge.
pub fn section_title(ui: &egui::Ui, text: impl Into<egui::WidgetText>) -> egui::WidgetText {
    let spacing = ui.spacing();
    let width = ui.available_width() - spacing.indent - spacing.button_padding.x;
    let galley = text.into().into_galley(
        ui,
        Some(egui::TextWrapMode::Wrap),
        width,
        egui::TextStyle::Button,
    );
    egui::WidgetText::from(galley)
}

/// The lesson's errata: each claim of the notes with what is right instead.
pub fn errata_ui(ui: &mut egui::Ui, id: &str, title: &str, errata: &[(&str, &str)]) {
    egui::CollapsingHeader::new(section_title(ui, title))
        .id_salt(id)
        .show(ui, |ui| {
            for (claim, correction) in errata {
                ui.label(RichText::new(*claim).strong());
                ui.label(*correction);
                ui.add_space(4.0);
            }
        });
}

/// A piece of the notes' reasoning, collapsed under its title beside the control it explains;
/// `below` adds to the open body (a button that loads a scene, say).
pub fn reasoning_ui(ui: &mut egui::Ui, reasoning: &Reasoning, below: impl FnOnce(&mut egui::Ui)) {
    egui::CollapsingHeader::new(section_title(ui, reasoning.title))
        .id_salt(reasoning.title)
        .show(ui, |ui| {
            ui.label(reasoning.body);
            below(ui);
        });
}

/// The lesson's errata as paragraphs, each naming the notes' claim and the correction.
pub fn errata_notes_ui(ui: &mut egui::Ui, id: &str, title: &str, errata: &[&str]) {
    egui::CollapsingHeader::new(section_title(ui, title))
        .id_salt(id)
        .show(ui, |ui| {
            for erratum in errata {
                ui.label(*erratum);
                ui.add_space(4.0);
            }
        });
}

/// Prepared cases as one-click buttons, each with its description on hover, and the last chosen
/// case's note below them; returns the index of the button clicked.
pub fn preset_buttons_ui<'a>(
    ui: &mut egui::Ui,
    presets: impl IntoIterator<Item = (&'a str, &'a str)>,
    note: &Option<String>,
) -> Option<usize> {
    let mut clicked = None;
    ui.horizontal_wrapped(|ui| {
        for (i, (name, description)) in presets.into_iter().enumerate() {
            if ui.button(name).hint(description).clicked() {
                clicked = Some(i);
            }
        }
    });
    if let Some(note) = note {
        ui.label(RichText::new(note).italics());
    }
    clicked
}

/// `widget` after its label, and named by it: screen readers read the label for the widget, and
/// the tests find the widget by it.
pub fn labelled(
    ui: &mut egui::Ui,
    label: impl Into<egui::WidgetText>,
    widget: impl egui::Widget,
) -> egui::Response {
    let label = ui.label(label);
    ui.add(widget).labelled_by(label.id)
}
