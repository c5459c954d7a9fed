//! The interactive pixel grid: pan by dragging, zoom with the wheel or pinch, drag handles that
//! snap to pixels (or pick and move them with the keys of [`super::handles`]), and coordinate
//! labels drawn in screen space so text stays crisp at any zoom.
//!
//! The picture itself is a texture the lesson rendered with `crate::canvas`; this widget only
//! turns input into changes of the [`GridView`] and of handle positions.

use egui::{Align2, Color32, FontId, Pos2, Rect, Response, Sense, Stroke, TextureHandle, Vec2};
use glam::{DVec2, IVec2};

use super::handles;
use crate::canvas::grid::GridView;

/// What is being dragged on the grid.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GridDrag {
    /// The view itself.
    Pan,
    /// Handle number `i` of those passed to [`PixelGrid::interact`].
    Handle(usize),
}

/// The grid's area for this frame.
pub struct PixelGrid {
    /// The widget's response (hover, drag, accessibility).
    pub response: Response,
    /// Where the grid is, in points, inside the gutters that hold the coordinate labels.
    pub rect: Rect,
    /// The whole widget, grid and gutters.
    outer: Rect,
}

/// Size of the coordinate labels, in points.
const TICK_FONT: f32 = 12.0;

/// Width in points of a label of `chars` digits at [`TICK_FONT`].
fn label_width(chars: usize) -> f32 {
    chars as f32 * TICK_FONT * 0.62 + 8.0
}

/// The number of characters of the longest coordinate label in the visible range.
fn widest_label(low: IVec2, high: IVec2) -> usize {
    [low.x, high.x, low.y, high.y]
        .iter()
        .map(|v| v.to_string().len())
        .max()
        .unwrap_or(1)
}

fn dvec(v: Vec2) -> DVec2 {
    DVec2::new(f64::from(v.x), f64::from(v.y))
}

impl PixelGrid {
    /// Takes all the space left in `ui`, with gutters wide enough for `view`'s labels.
    pub fn allocate(ui: &mut egui::Ui, view: &GridView) -> PixelGrid {
        let size = ui.available_size().max(Vec2::splat(96.0));
        let (outer, _) = ui.allocate_exact_size(size, Sense::hover());
        let (low, high) = view.visible_cells(dvec(size));
        let left = label_width(widest_label(low, high));
        let rect = Rect::from_min_max(
            outer.min + Vec2::new(left, 0.0),
            outer.max - Vec2::new(0.0, TICK_FONT + 8.0),
        );
        let response = ui.interact(
            rect,
            ui.scope_id().with("pixel-grid"),
            Sense::click_and_drag(),
        );
        PixelGrid {
            response,
            rect,
            outer,
        }
    }

    /// The canvas size in points.
    pub fn size(&self) -> DVec2 {
        dvec(self.rect.size())
    }

    /// A screen position relative to the canvas, in points.
    fn local(&self, pos: Pos2) -> DVec2 {
        dvec(pos - self.rect.min)
    }

    /// The screen position of grid point `p`.
    pub fn screen(&self, view: &GridView, p: DVec2) -> Pos2 {
        let s = view.canvas_from_grid(self.size(), p);
        self.rect.min + Vec2::new(s.x as f32, s.y as f32)
    }

    /// Shows `add_contents` for the pixel under the mouse beside the pointer; on a touch screen,
    /// where nothing hovers, for the pixel last tapped, beside it, until the next tap or drag.
    pub fn inspect(
        &self,
        view: &GridView,
        dragging: bool,
        add_contents: impl FnOnce(&mut egui::Ui, IVec2),
    ) {
        let ctx = &self.response.ctx;
        if !super::hint::touch(ctx) {
            let pixel = self
                .response
                .hover_pos()
                .and_then(|p| self.pixel_at(view, p));
            if let (false, Some(pixel)) = (dragging, pixel) {
                self.response
                    .clone()
                    .on_hover_ui_at_pointer(|ui| add_contents(ui, pixel));
            }
            return;
        }
        let key = self.response.id.with("tapped");
        let tapped = self
            .response
            .interact_pointer_pos()
            .filter(|_| self.response.clicked())
            .and_then(|p| self.pixel_at(view, p));
        // A drag, or a tap anywhere else (a menu, a button), puts the values away.
        let elsewhere = ctx.input(|i| i.pointer.any_click()) && !self.response.clicked();
        let put_away = dragging || self.response.drag_started() || elsewhere;
        let pinned = ctx.data_mut(|d| {
            let before = d.get_temp::<IVec2>(key);
            match tapped {
                // A second tap on the same pixel puts its values away.
                Some(pixel) if before == Some(pixel) => d.remove::<IVec2>(key),
                Some(pixel) => {
                    d.insert_temp(key, pixel);
                }
                None if put_away => d.remove::<IVec2>(key),
                None => {}
            }
            d.get_temp::<IVec2>(key)
        });
        let Some(pixel) = pinned else { return };
        let at = self.screen(view, pixel.as_dvec2());
        if !self.rect.contains(at) {
            return;
        }
        egui::Area::new(key.with("values"))
            .order(egui::Order::Tooltip)
            .fixed_pos(at + Vec2::splat(12.0))
            .constrain(true)
            .interactable(false)
            .show(ctx, |ui| {
                egui::Frame::popup(ui.style()).show(ui, |ui| {
                    ui.set_max_width(ui.spacing().tooltip_width);
                    add_contents(ui, pixel);
                });
            });
    }

    fn pixel_at(&self, view: &GridView, pos: Pos2) -> Option<IVec2> {
        view.pixel_at(self.size(), self.local(pos))
    }

    /// Applies zoom, pan, handle drags and handle keys; returns a handle moved this frame and
    /// its new pixel.
    pub fn interact(
        &mut self,
        ui: &egui::Ui,
        view: &mut GridView,
        handles: &[IVec2],
        drag: &mut Option<GridDrag>,
    ) -> Option<(usize, IVec2)> {
        let size = self.size();
        if let Some(pos) = self.response.hover_pos() {
            let pinch = super::canvas::take_zoom(&self.response);
            let scroll = ui.input(|i| i.smooth_scroll_delta.y);
            let factor = f64::from(pinch) * (f64::from(scroll) * 0.004).exp();
            if (factor - 1.0).abs() > 1e-6 {
                view.zoom_about(size, self.local(pos), factor);
            }
        }
        if self.response.drag_started() {
            let grab_radius = (view.cell * 0.5).max(12.0);
            // Hit-test where the press began: by the time a drag is recognised the pointer has
            // already moved.
            let start = ui
                .input(|i| i.pointer.press_origin())
                .map(|p| self.local(p));
            *drag = Some(GridDrag::Pan);
            if let Some(start) = start {
                let nearest = handles
                    .iter()
                    .enumerate()
                    .map(|(i, h)| (i, view.canvas_from_grid(size, h.as_dvec2()).distance(start)))
                    .filter(|(_, d)| *d <= grab_radius)
                    .min_by(|a, b| a.1.total_cmp(&b.1));
                if let Some((i, _)) = nearest {
                    *drag = Some(GridDrag::Handle(i));
                }
            }
        }
        let mut moved = None;
        if self.response.dragged() {
            match *drag {
                Some(GridDrag::Pan) => view.pan(dvec(self.response.drag_delta())),
                Some(GridDrag::Handle(i)) => {
                    let pixel = self
                        .response
                        .interact_pointer_pos()
                        .and_then(|p| view.pixel_at(size, self.local(p)));
                    if let Some(pixel) = pixel
                        && handles.get(i) != Some(&pixel)
                    {
                        moved = Some((i, pixel));
                    }
                }
                None => {}
            }
        }
        if self.response.drag_stopped() {
            *drag = None;
        }
        let keys = handles::keys(&mut self.response, handles.len());
        if let (Some(i), Some(by)) = (keys.selected, keys.moved) {
            // The grid's y axis points up the screen.
            moved = Some((i, handles[i].saturating_add(IVec2::new(by.x, -by.y))));
        }
        if self.response.hovered() && drag.is_none() {
            let over_handle = self.response.hover_pos().is_some_and(|p| {
                let p = self.local(p);
                handles
                    .iter()
                    .any(|h| view.canvas_from_grid(size, h.as_dvec2()).distance(p) <= 12.0)
            });
            if over_handle {
                ui.ctx().set_cursor_icon(egui::CursorIcon::Grab);
            }
        }
        moved
    }

    /// Paints the lesson's texture over the whole grid area.
    pub fn paint_texture(&self, ui: &egui::Ui, texture: &TextureHandle) {
        let uv = Rect::from_min_max(Pos2::ZERO, Pos2::new(1.0, 1.0));
        ui.painter_at(self.rect)
            .image(texture.id(), self.rect, uv, Color32::WHITE);
    }

    /// Coordinate labels in the gutters below and left of the grid, spaced so they never
    /// overlap.
    pub fn paint_ticks(&self, ui: &egui::Ui, view: &GridView) {
        let painter = ui.painter_at(self.outer);
        let font = FontId::proportional(TICK_FONT);
        let text = ui.visuals().text_color();
        let (low, high) = view.visible_cells(self.size());
        let label_px = f64::from(label_width(widest_label(low, high))) + 6.0;
        let every = nice_step((label_px / view.cell).ceil() as i64);
        let first = |lo: i32| i64::from(lo).div_euclid(every) * every + every;
        let mut x = first(low.x) - every;
        while x <= i64::from(high.x) {
            let p = self.screen(view, DVec2::new(x as f64, 0.0));
            if self.rect.x_range().contains(p.x) {
                let pos = Pos2::new(p.x, self.rect.bottom() + 3.0);
                painter.text(pos, Align2::CENTER_TOP, x.to_string(), font.clone(), text);
            }
            x += every;
        }
        let mut y = first(low.y) - every;
        while y <= i64::from(high.y) {
            let p = self.screen(view, DVec2::new(0.0, y as f64));
            if self.rect.y_range().contains(p.y) {
                let pos = Pos2::new(self.rect.left() - 4.0, p.y);
                painter.text(pos, Align2::RIGHT_CENTER, y.to_string(), font.clone(), text);
            }
            y += every;
        }
        painter.rect_stroke(
            self.rect,
            0.0,
            Stroke::new(1.0, ui.visuals().widgets.noninteractive.bg_stroke.color),
            egui::StrokeKind::Inside,
        );
    }
}

/// The smallest of 1, 2, 5, 10, 20, 50, … that is at least `n`.
fn nice_step(n: i64) -> i64 {
    let mut step = 1;
    loop {
        for m in [1, 2, 5] {
            if step * m >= n {
                return step * m;
            }
        }
        step *= 10;
    }
}

#[cfg(test)]
mod tests {
    use super::nice_step;

    #[test]
    fn label_steps_are_round_numbers() {
        assert_eq!(nice_step(0), 1);
        assert_eq!(nice_step(3), 5);
        assert_eq!(nice_step(11), 20);
        assert_eq!(nice_step(1_000_001), 2_000_000);
    }
}
