//! The Colour lesson's canvas: the CIE 1931 (x, y) chromaticity diagram (notes §5.2).
//!
//! Drawn over x ∈ 0–0.8, y ∈ 0–0.9 at equal scale on both axes: a grid every 0.1, the region
//! of real colours (inside the spectral locus and the purple line) filled with the brightest
//! displayable colour of each chromaticity, the locus with ticks at [`locus_labels`], the
//! purple line dashed, the Planckian locus (black bodies, 1000–25 000 K), the sRGB triangle, the
//! D65 white point, the current colour and the picked point. Text is left to the GUI, which
//! places it with [`ChromaticityView`].
//!
//! The fill is one scanline pass: each pixmap row crosses the locus polygon an even number of
//! times, and the pixels between pairs of crossings are inside.

use glam::{DVec2, UVec2};
use tiny_skia::{Color, FillRule, Paint, PathBuilder, Pixmap, Stroke, StrokeDash, Transform};

use super::palette::{CanvasStyle, Palette};
use crate::colour::cie::{Rule, chromaticity, spectral_locus, xyz_from_spectrum};
use crate::colour::rgb::{rgb_for_chromaticity, srgb8_from_linear};
use crate::colour::spectrum::Spectrum;

/// The chromaticity of D65 as sRGB defines its white point.
pub const D65_XY: DVec2 = DVec2::new(0.3127, 0.3290);
/// The sRGB (Rec. 709) primaries' chromaticities: red, green, blue.
pub const SRGB_PRIMARIES_XY: [DVec2; 3] = [
    DVec2::new(0.64, 0.33),
    DVec2::new(0.30, 0.60),
    DVec2::new(0.15, 0.06),
];

/// Everything the canvas depends on; the app re-renders only when this changes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ChromaticityCanvas {
    /// Pixmap width in pixels.
    pub width: u32,
    /// Pixmap height in pixels.
    pub height: u32,
    /// Theme and presentation mode.
    pub style: CanvasStyle,
    /// The current light's chromaticity, if it has one.
    pub current: Option<DVec2>,
    /// A chromaticity picked by the student, if any.
    pub picked: Option<DVec2>,
}

impl ChromaticityCanvas {
    /// The mapping between chromaticity and this canvas's pixmap.
    pub fn view(&self) -> ChromaticityView {
        ChromaticityView::fit(f64::from(self.width), f64::from(self.height))
    }
}

/// Where the diagram sits in a canvas: chromaticity (x, y) to canvas point (y down) and back.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ChromaticityView {
    /// The canvas point of chromaticity (0, 0).
    pub origin: DVec2,
    /// Canvas units per unit of chromaticity, the same on both axes.
    pub scale: f64,
}

impl ChromaticityView {
    /// The chromaticity range shown: x from 0 to 0.8, y from 0 to 0.9.
    pub const XY_MAX: DVec2 = DVec2::new(0.8, 0.9);
    /// The margin around the range for labels, as a fraction of the canvas's smaller side.
    pub const MARGIN: f64 = 0.1;

    /// The largest view of the range that fits a `width` × `height` canvas with margins,
    /// centred. Proportional: the view of a canvas scaled by s is this one scaled by s, so the
    /// GUI can use it in points for a pixmap rendered in pixels.
    pub fn fit(width: f64, height: f64) -> ChromaticityView {
        let (width, height) = (width.max(0.0), height.max(0.0));
        let margin = Self::MARGIN * width.min(height);
        let scale = ((width - 2.0 * margin) / Self::XY_MAX.x)
            .min((height - 2.0 * margin) / Self::XY_MAX.y)
            .max(0.0);
        let used = Self::XY_MAX * scale;
        let origin = DVec2::new((width - used.x) / 2.0, (height + used.y) / 2.0);
        ChromaticityView { origin, scale }
    }

    /// The canvas point of chromaticity `xy`.
    pub fn canvas_from_xy(&self, xy: DVec2) -> DVec2 {
        DVec2::new(
            self.origin.x + xy.x * self.scale,
            self.origin.y - xy.y * self.scale,
        )
    }

    /// The chromaticity under canvas point `s` (anything, for a zero-size view: (0, 0)).
    pub fn xy_from_canvas(&self, s: DVec2) -> DVec2 {
        if self.scale <= 0.0 {
            return DVec2::ZERO;
        }
        DVec2::new(s.x - self.origin.x, self.origin.y - s.y) / self.scale
    }
}

/// The locus points to label, `(wavelength_nm, xy)`: 380 nm, every 10 nm from 460 to 620 nm,
/// and 700 nm. A label reads well at `xy + 0.035 · unit(xy − D65)`, just outside its tick.
pub fn locus_labels() -> Vec<(f64, DVec2)> {
    let locus = spectral_locus();
    let wanted = std::iter::once(380.0)
        .chain((46..=62).map(|t| f64::from(t) * 10.0))
        .chain(std::iter::once(700.0));
    wanted
        .filter_map(|nm| locus.iter().find(|(w, _)| *w == nm).copied())
        .collect()
}

/// The black-body (Planckian) locus from 1000 K to 25 000 K, for the diagram.
fn planckian_locus() -> Vec<DVec2> {
    (0..=48)
        .filter_map(|i| {
            // Even steps in reciprocal temperature space the points evenly along the curve.
            let mired = 1000.0 + (40.0 - 1000.0) * f64::from(i) / 48.0;
            let spectrum = Spectrum::BlackBody {
                kelvin: 1e6 / mired,
            };
            Some(chromaticity(xyz_from_spectrum(&spectrum, 5, Rule::Trapezoid))?.truncate())
        })
        .collect()
}

fn paint(color: Color) -> Paint<'static> {
    let mut paint = Paint::default();
    paint.set_color(color);
    paint.anti_alias = true;
    paint
}

fn polyline(view: &ChromaticityView, points: &[DVec2], close: bool) -> Option<tiny_skia::Path> {
    let mut path = PathBuilder::new();
    for (i, p) in points.iter().enumerate() {
        let s = view.canvas_from_xy(*p);
        if i == 0 {
            path.move_to(s.x as f32, s.y as f32);
        } else {
            path.line_to(s.x as f32, s.y as f32);
        }
    }
    if close {
        path.close();
    }
    path.finish()
}

/// The diagram's static part (everything but the two points) for the last size and style, kept
/// by the view that draws the diagram: moving a point then costs a copy of the pixmap rather
/// than a new fill of the locus.
#[derive(Debug, Default)]
pub struct ChromaticityLayer {
    last: Option<(u32, u32, CanvasStyle, Pixmap)>,
}

impl ChromaticityLayer {
    /// Rasterizes the diagram, reusing the static part when the size and style are the last
    /// ones; `None` for an empty size.
    pub fn render(&mut self, canvas: &ChromaticityCanvas) -> Option<Pixmap> {
        let key = (canvas.width, canvas.height, canvas.style);
        let layer = match &self.last {
            Some((w, h, style, pixmap)) if (*w, *h, *style) == key => pixmap.clone(),
            _ => {
                let layer = render_static(canvas)?;
                self.last = Some((key.0, key.1, key.2, layer.clone()));
                layer
            }
        };
        Some(with_points(canvas, layer))
    }
}

/// Rasterizes the diagram from nothing; `None` for an empty size. A view that draws it
/// repeatedly keeps a [`ChromaticityLayer`] instead.
pub fn render(canvas: &ChromaticityCanvas) -> Option<Pixmap> {
    Some(with_points(canvas, render_static(canvas)?))
}

/// `layer` (the static part) with the current and picked points drawn on it.
fn with_points(canvas: &ChromaticityCanvas, mut pixmap: Pixmap) -> Pixmap {
    let palette = Palette::for_style(canvas.style);
    let scale = canvas.style.stroke_scale();
    let view = canvas.view();
    let id = Transform::identity();
    let outline = Stroke {
        width: 1.5 * scale,
        ..Stroke::default()
    };
    let dot = |pixmap: &mut Pixmap, xy: DVec2, radius: f32, fill: Option<Color>, ring: Color| {
        let s = view.canvas_from_xy(xy);
        if !s.is_finite() || s.abs().max_element() > 1e6 {
            return;
        }
        if let Some(circle) = PathBuilder::from_circle(s.x as f32, s.y as f32, radius * scale) {
            if let Some(fill) = fill {
                pixmap.fill_path(&circle, &paint(fill), FillRule::Winding, id, None);
            }
            pixmap.stroke_path(&circle, &paint(ring), &outline, id, None);
        }
    };
    if let Some(picked) = canvas.picked {
        dot(&mut pixmap, picked, 7.0, None, palette.mismatch);
    }
    if let Some(current) = canvas.current {
        dot(
            &mut pixmap,
            current,
            5.0,
            Some(palette.current),
            palette.candidate,
        );
    }
    pixmap
}

/// The diagram without the current and picked points.
fn render_static(canvas: &ChromaticityCanvas) -> Option<Pixmap> {
    let mut pixmap = Pixmap::new(canvas.width, canvas.height)?;
    let palette = Palette::for_style(canvas.style);
    let scale = canvas.style.stroke_scale();
    let view = canvas.view();
    pixmap.fill(palette.background);
    let id = Transform::identity();

    let thin = Stroke {
        width: scale,
        ..Stroke::default()
    };
    let mut grid = PathBuilder::new();
    for i in 0..=8 {
        let a = view.canvas_from_xy(DVec2::new(f64::from(i) / 10.0, 0.0));
        let b = view.canvas_from_xy(DVec2::new(f64::from(i) / 10.0, ChromaticityView::XY_MAX.y));
        grid.move_to(a.x as f32, a.y as f32);
        grid.line_to(b.x as f32, b.y as f32);
    }
    for i in 0..=9 {
        let a = view.canvas_from_xy(DVec2::new(0.0, f64::from(i) / 10.0));
        let b = view.canvas_from_xy(DVec2::new(ChromaticityView::XY_MAX.x, f64::from(i) / 10.0));
        grid.move_to(a.x as f32, a.y as f32);
        grid.line_to(b.x as f32, b.y as f32);
    }
    if let Some(path) = grid.finish() {
        pixmap.stroke_path(&path, &paint(palette.grid), &thin, id, None);
    }

    let locus: Vec<DVec2> = spectral_locus().into_iter().map(|(_, xy)| xy).collect();
    fill_locus(&mut pixmap, &view, &locus);

    let outline = Stroke {
        width: 1.5 * scale,
        line_join: tiny_skia::LineJoin::Round,
        ..Stroke::default()
    };
    if let Some(path) = polyline(&view, &locus, false) {
        pixmap.stroke_path(&path, &paint(palette.candidate), &outline, id, None);
    }
    if let (Some(first), Some(last)) = (locus.first(), locus.last()) {
        let dashed = Stroke {
            dash: StrokeDash::new(vec![6.0 * scale, 4.0 * scale], 0.0),
            ..outline.clone()
        };
        if let Some(path) = polyline(&view, &[*last, *first], false) {
            pixmap.stroke_path(&path, &paint(palette.candidate), &dashed, id, None);
        }
    }
    let mut ticks = PathBuilder::new();
    for (_, xy) in locus_labels() {
        let outward = (xy - D65_XY).normalize_or_zero() * 0.015;
        let (a, b) = (view.canvas_from_xy(xy), view.canvas_from_xy(xy + outward));
        ticks.move_to(a.x as f32, a.y as f32);
        ticks.line_to(b.x as f32, b.y as f32);
    }
    if let Some(path) = ticks.finish() {
        pixmap.stroke_path(&path, &paint(palette.candidate), &outline, id, None);
    }

    if let Some(path) = polyline(&view, &planckian_locus(), false) {
        pixmap.stroke_path(&path, &paint(palette.ideal), &outline, id, None);
    }
    if let Some(path) = polyline(&view, &SRGB_PRIMARIES_XY, true) {
        pixmap.stroke_path(&path, &paint(palette.reverse), &outline, id, None);
    }
    // The white point sits on white in any theme: a black ring with a white core shows on it.
    let s = view.canvas_from_xy(D65_XY);
    if let Some(circle) = PathBuilder::from_circle(s.x as f32, s.y as f32, 4.0 * scale) {
        for (color, width) in [(Color::BLACK, 3.0), (Color::WHITE, 1.2)] {
            let ring = Stroke {
                width: width * scale,
                ..Stroke::default()
            };
            pixmap.stroke_path(&circle, &paint(color), &ring, id, None);
        }
    }
    Some(pixmap)
}

/// Fills the inside of the closed `locus` polygon with each chromaticity's brightest
/// displayable colour, one scanline at a time.
fn fill_locus(pixmap: &mut Pixmap, view: &ChromaticityView, locus: &[DVec2]) {
    let size = UVec2::new(pixmap.width(), pixmap.height());
    let width = size.x as usize;
    let data = pixmap.data_mut();
    let mut crossings: Vec<f64> = Vec::new();
    for row in 0..size.y {
        let y = view.xy_from_canvas(DVec2::new(0.0, f64::from(row) + 0.5)).y;
        crossings.clear();
        for (i, &a) in locus.iter().enumerate() {
            let b = locus[(i + 1) % locus.len()];
            if (a.y > y) != (b.y > y) {
                crossings.push(a.x + (y - a.y) * (b.x - a.x) / (b.y - a.y));
            }
        }
        crossings.sort_by(f64::total_cmp);
        for span in crossings.chunks_exact(2) {
            let from = view.canvas_from_xy(DVec2::new(span[0], y)).x - 0.5;
            let to = view.canvas_from_xy(DVec2::new(span[1], y)).x - 0.5;
            let first = from.ceil().clamp(0.0, size.x as f64) as usize;
            let last = (to.floor() + 1.0).clamp(0.0, size.x as f64) as usize;
            for column in first..last {
                let s = DVec2::new(column as f64 + 0.5, f64::from(row) + 0.5);
                let rgb = rgb_for_chromaticity(view.xy_from_canvas(s));
                let offset = 4 * (row as usize * width + column);
                data[offset] = srgb8_from_linear(rgb.x);
                data[offset + 1] = srgb8_from_linear(rgb.y);
                data[offset + 2] = srgb8_from_linear(rgb.z);
                data[offset + 3] = 255;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn canvas() -> ChromaticityCanvas {
        ChromaticityCanvas {
            width: 320,
            height: 360,
            style: CanvasStyle::default(),
            current: None,
            picked: None,
        }
    }

    fn rgb_at(pixmap: &Pixmap, s: DVec2) -> [u8; 3] {
        let p = pixmap.pixel(s.x as u32, s.y as u32).expect("inside");
        [p.red(), p.green(), p.blue()]
    }

    #[test]
    fn views_round_trip_and_keep_the_range_inside() {
        let view = ChromaticityView::fit(500.0, 300.0);
        let xy = DVec2::new(0.31, 0.47);
        assert!((view.xy_from_canvas(view.canvas_from_xy(xy)) - xy).length() < 1e-12);
        let top_right = view.canvas_from_xy(ChromaticityView::XY_MAX);
        let bottom_left = view.canvas_from_xy(DVec2::ZERO);
        assert!(bottom_left.x >= 0.0 && bottom_left.y <= 300.0);
        assert!(top_right.x <= 500.0 && top_right.y >= 0.0);
        let doubled = ChromaticityView::fit(1000.0, 600.0);
        assert!((doubled.scale - 2.0 * view.scale).abs() < 1e-9);
        assert!((doubled.origin - 2.0 * view.origin).length() < 1e-9);
        assert_eq!(
            ChromaticityView::fit(0.0, 0.0).xy_from_canvas(DVec2::ONE),
            DVec2::ZERO
        );
    }

    #[test]
    fn inside_is_coloured_and_outside_is_background() {
        let c = canvas();
        let pixmap = render(&c).expect("non-empty");
        let view = c.view();
        let green = DVec2::new(0.25, 0.55);
        let expected =
            rgb_for_chromaticity(view.xy_from_canvas((view.canvas_from_xy(green)).floor() + 0.5))
                .to_array()
                .map(srgb8_from_linear);
        assert_eq!(rgb_at(&pixmap, view.canvas_from_xy(green)), expected);
        let background = Palette::for_style(c.style).background.to_color_u8();
        let outside = view.canvas_from_xy(DVec2::new(0.66, 0.76));
        assert_eq!(
            rgb_at(&pixmap, outside),
            [background.red(), background.green(), background.blue()]
        );
    }

    #[test]
    fn the_current_point_is_marked() {
        let mut c = canvas();
        c.current = Some(DVec2::new(0.45, 0.41));
        let pixmap = render(&c).expect("non-empty");
        let current = Palette::for_style(c.style).current.to_color_u8();
        assert_eq!(
            rgb_at(&pixmap, c.view().canvas_from_xy(DVec2::new(0.45, 0.41))),
            [current.red(), current.green(), current.blue()]
        );
        c.current = Some(DVec2::new(f64::NAN, 1e300));
        c.picked = Some(DVec2::splat(f64::INFINITY));
        assert!(render(&c).is_some());
    }

    #[test]
    fn the_cache_changes_nothing() {
        let mut c = canvas();
        c.width = 200;
        c.current = Some(DVec2::new(0.2, 0.6));
        let fresh = render_static(&c).expect("non-empty");
        let mut layer = ChromaticityLayer::default();
        let first = layer.render(&c).expect("non-empty");
        let second = layer.render(&c).expect("non-empty");
        assert_eq!(first.data(), second.data());
        assert_eq!(first.data(), render(&c).expect("non-empty").data());
        c.current = None;
        assert_eq!(layer.render(&c).expect("non-empty").data(), fresh.data());
    }

    #[test]
    fn the_layer_follows_the_size_and_style() {
        let mut layer = ChromaticityLayer::default();
        let mut c = canvas();
        layer.render(&c).expect("non-empty");
        c.width = 240;
        assert_eq!(
            layer.render(&c).expect("non-empty").data(),
            render(&c).expect("non-empty").data()
        );
        c.style.dark = !c.style.dark;
        assert_eq!(
            layer.render(&c).expect("non-empty").data(),
            render(&c).expect("non-empty").data()
        );
    }

    #[test]
    fn labels_sit_on_the_locus() {
        let labels = locus_labels();
        assert_eq!(labels.len(), 19);
        assert_eq!(labels[0].0, 380.0);
        assert_eq!(labels[18].0, 700.0);
        assert!(planckian_locus().len() > 40);
        let mut c = canvas();
        c.width = 0;
        assert!(render(&c).is_none());
    }
}
