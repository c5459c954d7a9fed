//! The Lines lesson's canvas: plotted pixels, the candidates for the next one with the midpoint
//! `M`, the reversed line's pixels, and the ideal line anti-aliased over them.
//!
//! Only the visible part of the line is enumerated, through the O(1) [`LineTrace::step`], so a line
//! of 2³² pixels costs as much to draw as a short one.

use glam::{DVec2, IVec2, UVec2};
use tiny_skia::{Color, Paint, PathBuilder, Pixmap, Stroke, Transform};

use super::grid::{GridView, clip_segment, draw_candidates, draw_dot, draw_grid};
use super::palette::{CanvasStyle, Palette};
use crate::lessons::lines::LineSetup;
use crate::raster::line::LineTrace;

/// Everything the canvas depends on; the app re-renders only when this changes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LineCanvas {
    /// The line and its overlays.
    pub setup: LineSetup,
    /// Decisions made: pixels `0..=position` are plotted.
    pub position: u64,
    /// The visible part of the grid, in pixmap pixels.
    pub view: GridView,
    /// Pixmap size in pixels.
    pub size: UVec2,
    /// Theme and presentation mode.
    pub style: CanvasStyle,
}

/// Steps `k` whose major coordinate is visible, clamped to the line.
fn visible_steps(trace: &LineTrace, low: IVec2, high: IVec2) -> std::ops::RangeInclusive<u64> {
    let (lo, hi) = if trace.steep {
        (low.y, high.y)
    } else {
        (low.x, high.x)
    };
    let k_of = |major: i32| {
        let (start, sign) = if trace.steep {
            (trace.from.y, trace.major_step.y)
        } else {
            (trace.from.x, trace.major_step.x)
        };
        ((i64::from(major) - i64::from(start)) * i64::from(sign)).clamp(0, trace.du) as u64
    };
    let (a, b) = (k_of(lo), k_of(hi));
    a.min(b)..=a.max(b)
}

fn paint(color: Color) -> Paint<'static> {
    let mut paint = Paint::default();
    paint.set_color(color);
    paint.anti_alias = true;
    paint
}

/// Rasterizes the canvas; `None` for an empty size.
pub fn render(canvas: &LineCanvas) -> Option<Pixmap> {
    let mut pixmap = Pixmap::new(canvas.size.x, canvas.size.y)?;
    let palette = Palette::for_style(canvas.style);
    let scale = canvas.style.stroke_scale();
    let view = canvas.view;
    let size = canvas.size.as_dvec2();
    draw_grid(&mut pixmap, &view, palette.background, palette.grid, scale);

    let setup = canvas.setup;
    let trace = LineTrace::new(setup.from, setup.to, setup.tie);
    let (low, high) = view.visible_cells(size);
    let position = canvas.position.min(trace.decision_count());
    let inside = |p: IVec2| p.cmpge(low).all() && p.cmple(high).all();
    let gap = if view.cell >= 8.0 { 1.0 } else { 0.0 };

    let plotted = visible_steps(&trace, low, high);
    let plotted = *plotted.start()..=(*plotted.end()).min(position);
    let lit = paint(palette.lit);
    for k in plotted.clone() {
        let Some(step) = trace.step(k) else { break };
        if !inside(step.pixel) {
            continue;
        }
        let color = if k == position {
            palette.current
        } else {
            palette.lit
        };
        if let Some(rect) = view.cell_rect(size, step.pixel, gap) {
            let mut p = lit.clone();
            p.set_color(color);
            pixmap.fill_rect(rect, &p, Transform::identity(), None);
        }
    }

    if let Some(current) = trace.step(position)
        && current.decision.is_some()
    {
        // A candidate past the 32-bit grid (beside a line along its edge) has no cell to outline.
        let candidates = trace.candidates(current.pixel);
        let cells = candidates.into_iter().filter_map(|c| {
            Some(IVec2::new(
                i32::try_from(c.x).ok()?,
                i32::try_from(c.y).ok()?,
            ))
        });
        let midpoint = candidates[0].as_dvec2() + trace.minor_direction().as_dvec2() * 0.5;
        draw_candidates(
            &mut pixmap,
            &view,
            cells,
            midpoint,
            palette.candidate,
            scale,
        );
    }

    if setup.show_reverse {
        draw_reverse(&mut pixmap, &view, &trace, setup, &palette, scale);
    }

    draw_ideal_line(&mut pixmap, &view, &trace, palette.ideal, scale);
    Some(pixmap)
}

/// A ring on every pixel of the reversed line; a thick ring where it differs from the forward
/// line (where the tie rule is not reversible).
fn draw_reverse(
    pixmap: &mut Pixmap,
    view: &GridView,
    trace: &LineTrace,
    setup: LineSetup,
    palette: &Palette,
    scale: f32,
) {
    let size = UVec2::new(pixmap.width(), pixmap.height()).as_dvec2();
    let reverse = LineTrace::new(setup.to, setup.from, setup.tie);
    let (low, high) = view.visible_cells(size);
    let radius = (view.cell * 0.22).max(1.5) as f32;
    for k in visible_steps(&reverse, low, high) {
        let Some(step) = reverse.step(k) else { break };
        let major = if reverse.steep {
            step.pixel.y
        } else {
            step.pixel.x
        };
        let same = trace
            .k_at_major(i64::from(major))
            .and_then(|fk| trace.step(fk))
            .is_some_and(|f| f.pixel == step.pixel);
        let c = view.canvas_from_grid(size, step.pixel.as_dvec2());
        let (color, width) = if same {
            (palette.reverse, 1.5 * scale)
        } else {
            (palette.mismatch, 3.5 * scale)
        };
        if let Some(ring) = PathBuilder::from_circle(c.x as f32, c.y as f32, radius) {
            let stroke = Stroke {
                width,
                ..Stroke::default()
            };
            pixmap.stroke_path(&ring, &paint(color), &stroke, Transform::identity(), None);
        }
    }
}

/// The exact line from centre to centre, clipped in `f64` before narrowing to canvas `f32`.
fn draw_ideal_line(
    pixmap: &mut Pixmap,
    view: &GridView,
    trace: &LineTrace,
    color: Color,
    scale: f32,
) {
    let size = UVec2::new(pixmap.width(), pixmap.height()).as_dvec2();
    let margin = DVec2::splat(2.0);
    let low = view.grid_from_canvas(size, DVec2::new(0.0, size.y)) - margin;
    let high = view.grid_from_canvas(size, DVec2::new(size.x, 0.0)) + margin;
    let (a, b) = (trace.from.as_dvec2(), trace.to.as_dvec2());
    let Some((a, b)) = clip_segment(a, b, low, high) else {
        return;
    };
    let (a, b) = (
        view.canvas_from_grid(size, a),
        view.canvas_from_grid(size, b),
    );
    let mut path = PathBuilder::new();
    path.move_to(a.x as f32, a.y as f32);
    path.line_to(b.x as f32, b.y as f32);
    let stroke = Stroke {
        width: 2.0 * scale,
        line_cap: tiny_skia::LineCap::Round,
        ..Stroke::default()
    };
    if let Some(path) = path.finish() {
        pixmap.stroke_path(&path, &paint(color), &stroke, Transform::identity(), None);
    }
    // Endpoint handles: a dot at each end so a zero-length line still shows.
    let radius = (view.cell * 0.18).clamp(3.0, 9.0) as f32 * scale.sqrt();
    for end in [trace.from, trace.to] {
        draw_dot(
            pixmap,
            view.canvas_from_grid(size, end.as_dvec2()),
            radius,
            color,
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::raster::line::TieRule;

    fn canvas(from: IVec2, to: IVec2, position: u64) -> LineCanvas {
        LineCanvas {
            setup: LineSetup {
                from,
                to,
                tie: TieRule::Symmetric,
                show_reverse: true,
            },
            position,
            view: GridView::fit(from, to, DVec2::new(200.0, 120.0)),
            size: UVec2::new(200, 120),
            style: CanvasStyle::default(),
        }
    }

    #[test]
    fn plotted_pixels_take_the_lit_colour() {
        let c = canvas(IVec2::ZERO, IVec2::new(8, 3), 8);
        let pixmap = render(&c).expect("non-empty");
        let size = c.size.as_dvec2();
        let centre = c.view.canvas_from_grid(size, DVec2::new(3.0, 1.0));
        // Sample inside the cell but away from the ring and the line.
        let probe = centre + DVec2::new(c.view.cell * 0.35, c.view.cell * 0.35);
        let px = pixmap
            .pixel(probe.x as u32, probe.y as u32)
            .expect("inside");
        let lit = Palette::for_style(c.style).lit.to_color_u8();
        assert_eq!(
            (px.red(), px.green(), px.blue()),
            (lit.red(), lit.green(), lit.blue())
        );
    }

    #[test]
    fn a_line_across_the_whole_i32_range_renders() {
        let c = canvas(
            IVec2::new(i32::MIN, i32::MIN),
            IVec2::new(i32::MAX, 7),
            1 << 31,
        );
        assert!(render(&c).is_some());
    }

    #[test]
    fn empty_size_gives_no_pixmap() {
        let mut c = canvas(IVec2::ZERO, IVec2::ONE, 0);
        c.size = UVec2::new(0, 10);
        assert!(render(&c).is_none());
    }
}
