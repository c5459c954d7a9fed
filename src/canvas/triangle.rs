//! The Shading lesson's scan-conversion canvas (§5.5): one triangle on a grid of large pixels,
//! each pixel decided so far filled with its interpolated value, the current step outlined,
//! and the edge crossings of the current scanline marked.

use glam::{DVec2, DVec3};
use tiny_skia::{Paint, PathBuilder, Pixmap, Rect, Stroke, Transform};

use super::palette::{CanvasStyle, Palette};
use crate::colour::rgb::srgb8_from_linear;
use crate::raster::triangle::{TraceValues, TriangleStepKind, TriangleTrace};

/// What the canvas shows; the app re-renders only when this changes.
#[derive(Clone, Debug, PartialEq)]
pub struct TriangleCanvas {
    /// The traced triangle.
    pub trace: TriangleTrace,
    /// How many steps are done (0 = none).
    pub position: u64,
    /// The grid's size in pixels of the trace.
    pub grid: (u32, u32),
    /// One grid pixel's side on the canvas, in pixmap pixels.
    pub cell_px: u32,
    /// Theme and presentation mode.
    pub style: CanvasStyle,
}

impl TriangleCanvas {
    /// The pixmap position of a point in the trace's pixel coordinates.
    pub fn pixmap_from_trace(&self, p: DVec2) -> DVec2 {
        p * f64::from(self.cell_px)
    }
}

/// A displayable linear colour for a traced value: a normal `N` as `(N + 1)/2`.
pub fn colour_of(value: DVec3, kind: TraceValues) -> DVec3 {
    let v = match kind {
        TraceValues::Normals => (value.normalize_or_zero() + DVec3::ONE) * 0.5,
        TraceValues::Intensities => value,
    };
    v.clamp(DVec3::ZERO, DVec3::ONE)
}

/// Rasterizes the canvas; `None` for an empty or oversized grid.
pub fn render(canvas: &TriangleCanvas) -> Option<Pixmap> {
    let (gw, gh) = canvas.grid;
    let cell = canvas.cell_px.max(1);
    let mut pixmap = Pixmap::new(gw.checked_mul(cell)?, gh.checked_mul(cell)?)?;
    let palette = Palette::for_style(canvas.style);
    pixmap.fill(palette.background);
    let mut paint = Paint::default();
    let steps = canvas.trace.steps();
    let done = (canvas.position as usize).min(steps.len());
    for step in &steps[..done] {
        if step.kind == TriangleStepKind::Pixel {
            let [r, g, b] = colour_of(step.value, canvas.trace.values_kind())
                .to_array()
                .map(srgb8_from_linear);
            paint.set_color_rgba8(r, g, b, 255);
            if let Some(rect) = cell_rect(step.pixel.x, step.pixel.y, cell, 0.0) {
                pixmap.fill_rect(rect, &paint, Transform::identity(), None);
            }
        }
    }
    // Grid lines.
    let mut grid = PathBuilder::new();
    for x in 0..=gw {
        let x = (x * cell) as f32;
        grid.move_to(x, 0.0);
        grid.line_to(x, (gh * cell) as f32);
    }
    for y in 0..=gh {
        let y = (y * cell) as f32;
        grid.move_to(0.0, y);
        grid.line_to((gw * cell) as f32, y);
    }
    paint.set_color(palette.grid);
    let thin = Stroke {
        width: canvas.style.stroke_scale(),
        ..Stroke::default()
    };
    if let Some(path) = grid.finish() {
        pixmap.stroke_path(&path, &paint, &thin, Transform::identity(), None);
    }
    // The triangle's edges.
    let v = canvas.trace.vertices().map(|p| canvas.pixmap_from_trace(p));
    let mut edges = PathBuilder::new();
    edges.move_to(v[0].x as f32, v[0].y as f32);
    edges.line_to(v[1].x as f32, v[1].y as f32);
    edges.line_to(v[2].x as f32, v[2].y as f32);
    edges.close();
    paint.set_color(palette.ideal);
    let wide = Stroke {
        width: 2.0 * canvas.style.stroke_scale(),
        ..Stroke::default()
    };
    if let Some(path) = edges.finish() {
        pixmap.stroke_path(&path, &paint, &wide, Transform::identity(), None);
    }
    // The current step: the pixel outlined, or the edge crossing marked, or the span bracketed.
    if let Some(step) = done.checked_sub(1).and_then(|i| steps.get(i)) {
        paint.set_color(palette.current);
        let mark = match step.kind {
            TriangleStepKind::Pixel => cell_rect(step.pixel.x, step.pixel.y, cell, 0.0),
            TriangleStepKind::Span { first, last } if first <= last => {
                let a = cell_rect(first, step.pixel.y, cell, 0.0)?;
                let b = cell_rect(last, step.pixel.y, cell, 0.0)?;
                Rect::from_ltrb(a.left(), a.top(), b.right(), b.bottom())
            }
            TriangleStepKind::Span { .. } => None,
            TriangleStepKind::Edge { x, .. } => {
                let y = (f64::from(step.pixel.y) + 0.5) * f64::from(cell);
                let x = x * f64::from(cell);
                let r = f64::from(cell) * 0.2;
                Rect::from_ltrb(
                    (x - r) as f32,
                    (y - r) as f32,
                    (x + r) as f32,
                    (y + r) as f32,
                )
            }
        };
        if let Some(rect) = mark {
            let path = PathBuilder::from_rect(rect);
            pixmap.stroke_path(&path, &paint, &wide, Transform::identity(), None);
        }
    }
    Some(pixmap)
}

fn cell_rect(x: i32, y: i32, cell: u32, inset: f32) -> Option<Rect> {
    let c = cell as f32;
    Rect::from_xywh(
        x as f32 * c + inset,
        y as f32 * c + inset,
        c - 2.0 * inset,
        c - 2.0 * inset,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn canvas(position: u64) -> TriangleCanvas {
        let trace = TriangleTrace::new(
            [
                DVec2::new(1.0, 1.0),
                DVec2::new(9.0, 2.0),
                DVec2::new(3.0, 7.0),
            ],
            [DVec3::X, DVec3::Y, DVec3::Z],
            TraceValues::Normals,
            10,
            8,
        );
        TriangleCanvas {
            trace,
            position,
            grid: (10, 8),
            cell_px: 8,
            style: CanvasStyle::default(),
        }
    }

    #[test]
    fn pixels_are_filled_only_once_they_are_decided() {
        let start = render(&canvas(0)).expect("a pixmap");
        let all = canvas(0).trace.len();
        let end = render(&canvas(all)).expect("a pixmap");
        assert_ne!(start.data(), end.data(), "the decided pixels are painted");
        let beyond = render(&canvas(all + 10)).expect("a pixmap");
        assert_eq!(
            end.data(),
            beyond.data(),
            "positions past the end change nothing"
        );
    }

    #[test]
    fn normals_are_shown_as_half_plus_half() {
        assert_eq!(
            colour_of(DVec3::Z, TraceValues::Normals),
            DVec3::new(0.5, 0.5, 1.0)
        );
        assert_eq!(
            colour_of(DVec3::ZERO, TraceValues::Normals),
            DVec3::splat(0.5)
        );
        assert_eq!(
            colour_of(DVec3::splat(2.0), TraceValues::Intensities),
            DVec3::ONE
        );
    }
}
