//! A plain pixmap canvas: a screen rectangle whose texture is rendered at the display's real pixel
//! size (so it stays sharp under any zoom), with conversions between screen points and pixmap
//! pixels for hit testing and for labels painted in screen space.

use egui::{Pos2, Rect, Response, Sense, TextureHandle, Vec2};
use glam::DVec2;

/// An allocated canvas and its input.
pub struct CanvasArea {
    /// Where the canvas is on screen, in points.
    pub rect: Rect,
    /// Clicks, drags and hover over the canvas.
    pub response: Response,
    /// Pixmap pixels per point ([`texels_per_point`]): the display's, unless the texture
    /// would be too large.
    pub pixels_per_point: f32,
}

/// Texels per point for a canvas of `size` points: the display's pixels per point, lowered
/// where that would make a texture wider or taller than the GPU takes (2048 on some WebGL
/// and laptop GPUs; a 1920-pixel canvas at 150 % zoom is 2880), so the canvas is then drawn
/// slightly magnified instead of failing.
pub fn texels_per_point(ctx: &egui::Context, size: Vec2) -> f32 {
    let max_side = ctx.input(|i| i.max_texture_side) as f32;
    let longest = size.max_elem().max(1.0);
    ctx.pixels_per_point().min(max_side / longest)
}

/// The temp-data key saying a canvas took this frame's pinch.
const PINCH_TAKEN: &str = "rasterlab-pinch-taken";

/// This frame's zoom over `response` (a pinch, or Ctrl and the wheel; 1 when none), taken by
/// the canvas: a pinch no canvas takes zooms the whole UI instead ([`pinch_taken`]).
pub fn take_zoom(response: &Response) -> f32 {
    if !response.hovered() {
        return 1.0;
    }
    let zoom = response.ctx.input(|i| i.zoom_delta());
    if zoom != 1.0 {
        response
            .ctx
            .data_mut(|d| d.insert_temp(egui::Id::unique(PINCH_TAKEN), true));
    }
    zoom
}

/// Whether a canvas took this frame's pinch ([`take_zoom`]); asked once a frame, after the
/// lesson is drawn.
pub fn pinch_taken(ctx: &egui::Context) -> bool {
    ctx.data_mut(|d| d.remove_temp::<bool>(egui::Id::unique(PINCH_TAKEN)))
        .unwrap_or(false)
}

/// Where a picture of `size` texels goes in `rect`: the whole of it when their shapes agree
/// (within the rounding of a pixel size), else as large as fits, centred, in its own shape. A
/// picture of the canvas before a resize stays undistorted until its new one is rendered.
fn fitted(rect: Rect, size: Vec2) -> Rect {
    if size.min_elem() < 1.0 || rect.height() < 1.0 {
        return rect;
    }
    let (picture, canvas) = (size.x / size.y, rect.width() / rect.height());
    if (picture / canvas - 1.0).abs() <= 0.02 {
        return rect;
    }
    let scale = (rect.width() / size.x).min(rect.height() / size.y);
    Rect::from_center_size(rect.center(), size * scale)
}

impl CanvasArea {
    /// Takes `size` points (clamped to what is available) for a canvas sensing clicks and drags.
    pub fn allocate(ui: &mut egui::Ui, size: Vec2) -> CanvasArea {
        let size = size.min(ui.available_size()).max(Vec2::splat(16.0));
        let (rect, response) = ui.allocate_exact_size(size, Sense::click_and_drag());
        CanvasArea {
            rect,
            response,
            pixels_per_point: texels_per_point(ui.ctx(), rect.size()),
        }
    }

    /// The pixmap size that covers the canvas one texel per physical pixel.
    pub fn pixel_size(&self) -> (u32, u32) {
        let px = (self.rect.size() * self.pixels_per_point).round();
        (px.x.max(1.0) as u32, px.y.max(1.0) as u32)
    }

    /// The screen point of a pixmap position.
    pub fn screen_from_pixmap(&self, p: DVec2) -> Pos2 {
        self.rect.min + Vec2::new(p.x as f32, p.y as f32) / self.pixels_per_point
    }

    /// The pixmap position under a screen point.
    pub fn pixmap_from_screen(&self, s: Pos2) -> DVec2 {
        let v = (s - self.rect.min) * self.pixels_per_point;
        DVec2::new(f64::from(v.x), f64::from(v.y))
    }

    /// Paints `texture` over the whole canvas.
    pub fn paint(&self, ui: &egui::Ui, texture: &TextureHandle) {
        let uv = Rect::from_min_max(Pos2::ZERO, Pos2::new(1.0, 1.0));
        ui.painter().image(
            texture.id(),
            fitted(self.rect, texture.size_vec2()),
            uv,
            egui::Color32::WHITE,
        );
    }

    /// Names the canvas for screen readers and tests.
    pub fn describe(&self, label: &str) {
        self.response
            .widget_info(|| egui::WidgetInfo::labeled(egui::Role::Image, true, label));
    }

    /// Writes `text` at pixmap position `p`, just above and to the right of it, in `color` on a
    /// translucent backing so it reads over lines.
    pub fn label(&self, ui: &egui::Ui, p: DVec2, text: &str, color: egui::Color32) {
        self.label_aligned(ui, p, text, color, egui::Align2::LEFT_BOTTOM);
    }

    /// Writes `text` beside pixmap position `p`; `align` says which corner of the text touches
    /// the point (offset a little), so neighbouring labels can face away from each other.
    pub fn label_aligned(
        &self,
        ui: &egui::Ui,
        p: DVec2,
        text: &str,
        color: egui::Color32,
        align: egui::Align2,
    ) {
        let at = self.screen_from_pixmap(p);
        if !self.rect.expand(40.0).contains(at) {
            return;
        }
        let font = egui::FontId::proportional(15.0);
        let galley = ui.painter().layout_no_wrap(text.to_owned(), font, color);
        let offset = Vec2::new(
            if align.x() == egui::Align::Max {
                -6.0
            } else {
                6.0
            },
            if align.y() == egui::Align::Min {
                6.0
            } else {
                -6.0
            },
        );
        let rect = align.anchor_size(at + offset, galley.size());
        let backing = ui.visuals().extreme_bg_color.gamma_multiply(0.7);
        ui.painter().rect_filled(rect.expand(1.0), 2.0, backing);
        ui.painter().galley(rect.min, galley, color);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_picture_keeps_its_shape_in_a_canvas_of_another() {
        let canvas = Rect::from_min_size(Pos2::new(10.0, 20.0), Vec2::new(400.0, 600.0));
        assert_eq!(
            fitted(canvas, Vec2::new(800.0, 1199.0)),
            canvas,
            "the same shape"
        );
        let wide = fitted(canvas, Vec2::new(300.0, 150.0));
        assert_eq!(wide.size(), Vec2::new(400.0, 200.0));
        assert_eq!(wide.center(), canvas.center());
        assert_eq!(fitted(canvas, Vec2::ZERO), canvas);
    }
}
