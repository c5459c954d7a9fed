//! The Circles lesson's canvas: the pixels plotted so far in all eight octants, each octant in
//! its own colour, the current pixel and its seven mirrors, the candidates `E` and `SE` with the
//! midpoint `M`, the pixels the notes' `circlepoints` plots more than once, and the ideal circle
//! anti-aliased over them.
//!
//! Only the visible part is enumerated: for each octant the visible box is mapped back into the
//! first octant, whose columns are then stepped directly ([`CircleTrace::steps_from`]), and the
//! ideal circle is sampled in `f64` only where it crosses the view, so a circle of radius 2³⁰
//! costs as much to draw as a small one and tiny-skia never sees a far-away coordinate.

use glam::{DVec2, IVec2, UVec2};
use tiny_skia::{Color, Paint, PathBuilder, Pixmap, Stroke, Transform};

use super::grid::{GridView, draw_candidates, draw_dot, draw_grid};
use super::palette::{CanvasStyle, Palette};
use crate::lessons::circles::CircleSetup;
use crate::raster::circle::{CircleTrace, Octant, circlepoints};

/// Everything the canvas depends on; the app re-renders only when this changes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CircleCanvas {
    /// The circle and its overlay.
    pub setup: CircleSetup,
    /// Decisions made: first-octant pixels `0..=position` and their mirrors are plotted.
    pub position: u64,
    /// The visible part of the grid, in pixmap pixels.
    pub view: GridView,
    /// Pixmap size in pixels.
    pub size: UVec2,
    /// Theme and presentation mode.
    pub style: CanvasStyle,
}

fn paint(color: Color) -> Paint<'static> {
    let mut paint = Paint::default();
    paint.set_color(color);
    paint.anti_alias = true;
    paint
}

/// The visible box relative to the centre, in grid units, widened by `margin`.
fn visible_box(view: &GridView, size: DVec2, center: IVec2, margin: f64) -> (DVec2, DVec2) {
    let c = center.as_dvec2();
    let low = view.grid_from_canvas(size, DVec2::new(0.0, size.y)) - c - DVec2::splat(margin);
    let high = view.grid_from_canvas(size, DVec2::new(size.x, 0.0)) - c + DVec2::splat(margin);
    (low, high)
}

/// The first-octant `x` range whose mirrors in `octant` can fall inside the box `low..=high`.
fn first_octant_x(octant: Octant, low: DVec2, high: DVec2) -> (f64, f64) {
    let a = octant.unmirror_f64(low);
    let b = octant.unmirror_f64(high);
    (a.x.min(b.x), a.x.max(b.x))
}

/// Rasterizes the canvas; `None` for an empty size. The `f32` variant's trace is built here, so
/// it costs one run of the octant: a caller that keeps the trace uses [`render_trace`].
pub fn render(canvas: &CircleCanvas) -> Option<Pixmap> {
    render_trace(canvas, &canvas.setup.trace())
}

/// Rasterizes the canvas from `trace`, which must be `canvas.setup.trace()`.
pub fn render_trace(canvas: &CircleCanvas, trace: &CircleTrace) -> Option<Pixmap> {
    let mut pixmap = Pixmap::new(canvas.size.x, canvas.size.y)?;
    let palette = Palette::for_style(canvas.style);
    let scale = canvas.style.stroke_scale();
    let view = canvas.view;
    let size = canvas.size.as_dvec2();
    draw_grid(&mut pixmap, &view, palette.background, palette.grid, scale);

    let position = canvas.position.min(trace.decision_count());
    draw_plotted(&mut pixmap, &view, trace, position, &palette);

    if let Some(current) = trace.step(position) {
        let gap = if view.cell >= 8.0 { 1.0 } else { 0.0 };
        let outline = Stroke {
            width: 1.5 * scale,
            ..Stroke::default()
        };
        for offset in circlepoints(current.offset) {
            let pixel = trace.pixel(offset);
            if let Some(rect) = view.cell_rect(size, pixel, gap) {
                pixmap.fill_rect(rect, &paint(palette.current), Transform::identity(), None);
                let path = PathBuilder::from_rect(rect);
                pixmap.stroke_path(
                    &path,
                    &paint(palette.candidate),
                    &outline,
                    Transform::identity(),
                    None,
                );
            }
        }
        if current.decision.is_some() {
            let cells = current.candidates().map(|c| trace.pixel(c));
            let midpoint = trace.center.as_dvec2() + current.midpoint();
            draw_candidates(
                &mut pixmap,
                &view,
                cells,
                midpoint,
                palette.candidate,
                scale,
            );
        }
    }

    if canvas.setup.show_duplicates {
        draw_duplicates(&mut pixmap, &view, trace, position, &palette, scale);
    }
    draw_ideal_circle(&mut pixmap, &view, trace, palette.ideal, scale);
    Some(pixmap)
}

/// Fills every visible pixel plotted by steps `0..=position`, in its octant's colour.
fn draw_plotted(
    pixmap: &mut Pixmap,
    view: &GridView,
    trace: &CircleTrace,
    position: u64,
    palette: &Palette,
) {
    let size = UVec2::new(pixmap.width(), pixmap.height()).as_dvec2();
    let (low, high) = visible_box(view, size, trace.center, 1.0);
    let (cell_low, cell_high) = view.visible_cells(size);
    let inside = |p: IVec2| p.cmpge(cell_low).all() && p.cmple(cell_high).all();
    let gap = if view.cell >= 8.0 { 1.0 } else { 0.0 };
    for octant in Octant::ALL {
        let own = trace.own_indices(octant);
        let (x_low, x_high) = first_octant_x(octant, low, high);
        let first = (*own.start() as f64).max(x_low.ceil());
        let last = (*own.end()).min(position) as f64;
        let last = last.min(x_high.floor());
        if first > last {
            continue;
        }
        let (first, last) = (first as u64, last as u64);
        let color = paint(palette.octants[octant.index()]);
        for step in trace.steps_from(first).take((last - first + 1) as usize) {
            let pixel = trace.pixel(octant.mirror(step.offset));
            if !inside(pixel) {
                continue;
            }
            if let Some(rect) = view.cell_rect(size, pixel, gap) {
                pixmap.fill_rect(rect, &color, Transform::identity(), None);
            }
        }
    }
}

/// A ring on each pixel that `circlepoints` has plotted more than once by step `position`,
/// thicker the more often. Only three steps can repeat pixels: the first (`x = 0`), one ending
/// on the diagonal, and a last step across the diagonal.
fn draw_duplicates(
    pixmap: &mut Pixmap,
    view: &GridView,
    trace: &CircleTrace,
    position: u64,
    palette: &Palette,
    scale: f32,
) {
    let size = UVec2::new(pixmap.width(), pixmap.height()).as_dvec2();
    let mut ks = vec![0];
    if trace.ends_on_diagonal() {
        ks.push(trace.last_own_index());
    }
    if trace.crosses_diagonal() {
        ks.push(trace.decision_count());
    }
    let mut seen: Vec<IVec2> = Vec::new();
    let radius = (view.cell * 0.3).max(2.0) as f32;
    for k in ks.into_iter().filter(|&k| k <= position) {
        let Some(step) = trace.step(k) else { continue };
        for offset in circlepoints(step.offset) {
            if seen.contains(&offset) {
                continue;
            }
            seen.push(offset);
            let count = trace.plot_count(offset, position);
            if count < 2 {
                continue;
            }
            let c = view.canvas_from_grid(size, trace.pixel(offset).as_dvec2());
            if c.cmplt(DVec2::splat(-64.0)).any() || c.cmpgt(size + 64.0).any() {
                continue;
            }
            let stroke = Stroke {
                width: (1.0 + count as f32).min(6.0) * scale,
                ..Stroke::default()
            };
            if let Some(ring) = PathBuilder::from_circle(c.x as f32, c.y as f32, radius) {
                pixmap.stroke_path(
                    &ring,
                    &paint(palette.mismatch),
                    &stroke,
                    Transform::identity(),
                    None,
                );
            }
        }
    }
}

/// The ideal circle through the pixel centres' radius, sampled in `f64` every two canvas pixels
/// where it crosses the view, and drawn as polylines on the canvas.
fn draw_ideal_circle(
    pixmap: &mut Pixmap,
    view: &GridView,
    trace: &CircleTrace,
    color: Color,
    scale: f32,
) {
    let size = UVec2::new(pixmap.width(), pixmap.height()).as_dvec2();
    let r = trace.radius as f64;
    let center = trace.center.as_dvec2();
    let stroke = Stroke {
        width: 2.0 * scale,
        line_cap: tiny_skia::LineCap::Round,
        ..Stroke::default()
    };
    let margin = 4.0 / view.cell;
    let (low, high) = visible_box(view, size, trace.center, margin);
    let nearest = DVec2::ZERO.clamp(low, high).length();
    let farthest = low.abs().max(high.abs()).length();
    if nearest > r || farthest < r {
        return;
    }
    let step = (2.0 / view.cell).min(r * std::f64::consts::FRAC_1_SQRT_2 / 8.0);
    let mut path = PathBuilder::new();
    if step > 0.0 {
        let end = r * std::f64::consts::FRAC_1_SQRT_2;
        for octant in Octant::ALL {
            let (x_low, x_high) = first_octant_x(octant, low, high);
            let (x_low, x_high) = (x_low.max(0.0), x_high.min(end));
            if x_low > x_high {
                continue;
            }
            let samples = ((x_high - x_low) / step).ceil() as u64 + 1;
            let mut drawing = false;
            for i in 0..=samples {
                let x = (x_low + i as f64 * step).min(x_high);
                let y = ((r - x) * (r + x)).max(0.0).sqrt();
                let p = octant.mirror_f64(DVec2::new(x, y));
                if p.cmplt(low).any() || p.cmpgt(high).any() {
                    drawing = false;
                    continue;
                }
                let s = view.canvas_from_grid(size, center + p);
                if drawing {
                    path.line_to(s.x as f32, s.y as f32);
                } else {
                    path.move_to(s.x as f32, s.y as f32);
                    drawing = true;
                }
            }
        }
    }
    if let Some(path) = path.finish() {
        pixmap.stroke_path(&path, &paint(color), &stroke, Transform::identity(), None);
    }
    // The centre handle, so that R = 0 still shows a circle's centre.
    let radius = (view.cell * 0.18).clamp(3.0, 9.0) as f32 * scale.sqrt();
    draw_dot(pixmap, view.canvas_from_grid(size, center), radius, color);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::raster::circle::{CircleVariant, MAX_RADIUS};

    fn canvas(center: IVec2, radius: i64, position: u64) -> CircleCanvas {
        CircleCanvas {
            setup: CircleSetup {
                center,
                radius,
                variant: CircleVariant::Integer,
                show_duplicates: true,
            },
            position,
            view: GridView {
                center: center.as_dvec2(),
                cell: 12.0,
            },
            size: UVec2::new(320, 320),
            style: CanvasStyle::default(),
        }
    }

    /// The colour inside `pixel`'s cell, probed on the side away from the ideal circle.
    fn colour_at(pixmap: &Pixmap, c: &CircleCanvas, pixel: IVec2) -> (u8, u8, u8) {
        let size = c.size.as_dvec2();
        let p = pixel.as_dvec2();
        let outward = (p.length() - c.setup.radius as f64).signum();
        let probe = p + p.normalize_or_zero() * 0.3 * outward;
        let s = c.view.canvas_from_grid(size, probe);
        let px = pixmap.pixel(s.x as u32, s.y as u32).expect("inside");
        (px.red(), px.green(), px.blue())
    }

    fn rgb(color: Color) -> (u8, u8, u8) {
        let c = color.to_color_u8();
        (c.red(), c.green(), c.blue())
    }

    #[test]
    fn each_octant_takes_its_own_colour() {
        let c = canvas(IVec2::ZERO, 10, 7);
        let pixmap = render(&c).expect("non-empty");
        let palette = Palette::for_style(c.style);
        // (2, 10) is in octant 0 and (10, −2) its mirror in octant 2; neither is current.
        assert_eq!(
            colour_at(&pixmap, &c, IVec2::new(2, 10)),
            rgb(palette.octants[0])
        );
        assert_eq!(
            colour_at(&pixmap, &c, IVec2::new(10, -2)),
            rgb(palette.octants[2])
        );
        assert_eq!(
            colour_at(&pixmap, &c, IVec2::new(-10, 2)),
            rgb(palette.octants[6])
        );
    }

    #[test]
    fn unplotted_pixels_stay_background() {
        let c = canvas(IVec2::ZERO, 10, 2);
        let pixmap = render(&c).expect("non-empty");
        let palette = Palette::for_style(c.style);
        assert_eq!(
            colour_at(&pixmap, &c, IVec2::new(7, 7)),
            rgb(palette.background)
        );
        assert_eq!(
            colour_at(&pixmap, &c, IVec2::new(-2, -10)),
            rgb(palette.current)
        );
    }

    #[test]
    fn huge_circles_near_the_grid_edge_render() {
        let mut c = canvas(IVec2::ZERO, MAX_RADIUS, 1 << 29);
        c.view.center = DVec2::new(0.0, MAX_RADIUS as f64);
        assert!(render(&c).is_some());
        let edge = IVec2::new(i32::MAX - 20, i32::MAX - 20);
        let mut c = canvas(edge, 20, 14);
        c.view.center = edge.as_dvec2();
        assert!(render(&c).is_some());
    }

    #[test]
    fn empty_size_gives_no_pixmap() {
        let mut c = canvas(IVec2::ZERO, 3, 0);
        c.size = UVec2::new(10, 0);
        assert!(render(&c).is_none());
    }
}
