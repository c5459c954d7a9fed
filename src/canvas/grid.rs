//! A pannable, zoomable view of the pixel grid, and the conversions between grid coordinates
//! (y up, pixel centres on integers) and pixmap coordinates (y down).
//!
//! Grid coordinates are `f64`: every `i32` is exact in it, so a view centred near 2³¹ still places
//! cells to a fraction of a canvas pixel. Only canvas values (bounded by the pixmap size)
//! are narrowed to `f32` for tiny-skia.

use glam::{DVec2, IVec2, UVec2};
use serde::{Deserialize, Serialize};
use tiny_skia::{Color, FillRule, Paint, PathBuilder, Pixmap, Rect, Stroke, StrokeDash, Transform};

use super::wire::paint;

/// Which part of the grid is shown, and how large a cell is.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct GridView {
    /// The grid point at the centre of the canvas.
    pub center: DVec2,
    /// Size of one pixel cell, in canvas units (points in the app, pixmap pixels when rendering).
    pub cell: f64,
}

impl Default for GridView {
    fn default() -> Self {
        GridView {
            center: DVec2::new(4.0, 2.0),
            cell: 32.0,
        }
    }
}

/// The centre is kept this far inside the i32 range so the view never leaves the grid.
const CENTER_LIMIT: f64 = 2_147_483_648.0 + 64.0;

impl GridView {
    /// Smallest and largest cell, in points.
    pub const CELL_RANGE: std::ops::RangeInclusive<f64> = 2.0..=160.0;

    /// The canvas point (y down, origin top-left) of grid point `p`, for a canvas of `size`.
    pub fn canvas_from_grid(&self, size: DVec2, p: DVec2) -> DVec2 {
        let offset = (p - self.center) * self.cell;
        DVec2::new(size.x / 2.0 + offset.x, size.y / 2.0 - offset.y)
    }

    /// The grid point under canvas point `s`.
    pub fn grid_from_canvas(&self, size: DVec2, s: DVec2) -> DVec2 {
        let offset = DVec2::new(s.x - size.x / 2.0, size.y / 2.0 - s.y) / self.cell;
        self.center + offset
    }

    /// The pixel cell under canvas point `s`, or `None` outside the i32 grid.
    pub fn pixel_at(&self, size: DVec2, s: DVec2) -> Option<IVec2> {
        let p = self.grid_from_canvas(size, s).round();
        let fits = |v: f64| (f64::from(i32::MIN)..=f64::from(i32::MAX)).contains(&v);
        (fits(p.x) && fits(p.y)).then(|| IVec2::new(p.x as i32, p.y as i32))
    }

    /// The inclusive range of pixel cells at least partly visible, clamped to the i32 grid.
    pub fn visible_cells(&self, size: DVec2) -> (IVec2, IVec2) {
        let low = self.grid_from_canvas(size, DVec2::new(0.0, size.y));
        let high = self.grid_from_canvas(size, DVec2::new(size.x, 0.0));
        let clamp = |v: f64| v.clamp(f64::from(i32::MIN), f64::from(i32::MAX)) as i32;
        (
            IVec2::new(clamp(low.x.round()), clamp(low.y.round())),
            IVec2::new(clamp(high.x.round()), clamp(high.y.round())),
        )
    }

    /// Whether cell `p` is among those a canvas of `size` shows ([`GridView::visible_cells`]).
    pub fn shows(&self, size: DVec2, p: glam::I64Vec2) -> bool {
        let (low, high) = self.visible_cells(size);
        p.cmpge(low.as_i64vec2()).all() && p.cmple(high.as_i64vec2()).all()
    }

    /// Moves the view by a drag of `delta` canvas units.
    pub fn pan(&mut self, delta: DVec2) {
        self.center += DVec2::new(-delta.x, delta.y) / self.cell;
        self.center = self
            .center
            .clamp(DVec2::splat(-CENTER_LIMIT), DVec2::splat(CENTER_LIMIT));
    }

    /// Zooms by `factor` keeping the grid point under `anchor` fixed.
    pub fn zoom_about(&mut self, size: DVec2, anchor: DVec2, factor: f64) {
        let before = self.grid_from_canvas(size, anchor);
        let (low, high) = (*Self::CELL_RANGE.start(), *Self::CELL_RANGE.end());
        self.cell = (self.cell * factor).clamp(low, high);
        let after = self.grid_from_canvas(size, anchor);
        self.center += before - after;
    }

    /// A view that shows the cells from `a` to `b` with a margin, as large as fits, or centred on
    /// `a` at a readable size when the span is too long to show whole.
    pub fn fit(a: IVec2, b: IVec2, size: DVec2) -> GridView {
        let (a, b) = (a.as_dvec2(), b.as_dvec2());
        let span = (b - a).abs() + DVec2::splat(3.0);
        let cell = (size / span).min_element().min(48.0);
        if cell >= 6.0 {
            GridView {
                center: (a + b) / 2.0,
                cell,
            }
        } else {
            GridView {
                center: a + (b - a).normalize_or_zero() * (size.min_element() / 24.0 / 2.5),
                cell: 24.0,
            }
        }
    }

    /// This view in pixmap pixels, for a display that has `pixels_per_point`.
    pub fn scaled(&self, pixels_per_point: f64) -> GridView {
        GridView {
            center: self.center,
            cell: self.cell * pixels_per_point,
        }
    }

    /// The pixmap rectangle of cell `p`, shrunk by `inset` pixels on each side.
    pub fn cell_rect(&self, size: DVec2, p: IVec2, inset: f64) -> Option<Rect> {
        let centre = self.canvas_from_grid(size, p.as_dvec2());
        let half = self.cell / 2.0 - inset;
        if half <= 0.0 {
            return None;
        }
        Rect::from_ltrb(
            (centre.x - half) as f32,
            (centre.y - half) as f32,
            (centre.x + half) as f32,
            (centre.y + half) as f32,
        )
    }
}

/// Clips the segment `a → b` to the box `low..=high` (Liang–Barsky); `None` if it misses.
pub fn clip_segment(a: DVec2, b: DVec2, low: DVec2, high: DVec2) -> Option<(DVec2, DVec2)> {
    let d = b - a;
    let (mut t0, mut t1) = (0.0_f64, 1.0_f64);
    for (p, q) in [
        (-d.x, a.x - low.x),
        (d.x, high.x - a.x),
        (-d.y, a.y - low.y),
        (d.y, high.y - a.y),
    ] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else {
            let t = q / p;
            if p < 0.0 {
                t0 = t0.max(t);
            } else {
                t1 = t1.min(t);
            }
        }
    }
    (t0 <= t1).then(|| (a + d * t0, a + d * t1))
}

/// The candidates of a midpoint decision outlined, and the dot of `M` at grid point `m`.
///
/// The outline is dashed with a whole number of dashes along each side, so that every corner
/// looks alike; on a cell too small for two dashes a side it is solid, since a fixed dash around
/// an 8-pixel square reads as a scribble.
pub fn draw_candidates(
    pixmap: &mut Pixmap,
    view: &GridView,
    cells: impl IntoIterator<Item = IVec2>,
    m: DVec2,
    color: Color,
    scale: f32,
) {
    let size = UVec2::new(pixmap.width(), pixmap.height()).as_dvec2();
    let inset = 2.0 * f64::from(scale);
    let side = (view.cell - 2.0 * inset) as f32;
    let dashes = (side / (7.0 * scale)).floor();
    let stroke = Stroke {
        width: (2.0 * scale).min(side / 4.0),
        dash: if dashes >= 2.0 {
            let period = side / dashes;
            StrokeDash::new(vec![period * 4.0 / 7.0, period * 3.0 / 7.0], 0.0)
        } else {
            None
        },
        ..Stroke::default()
    };
    let outline = paint(color);
    for cell in cells {
        if let Some(rect) = view.cell_rect(size, cell, inset) {
            let path = PathBuilder::from_rect(rect);
            pixmap.stroke_path(&path, &outline, &stroke, Transform::identity(), None);
        }
    }
    let radius = (view.cell * 0.12).clamp(2.0, 7.0) as f32 * scale.sqrt();
    draw_dot(pixmap, view.canvas_from_grid(size, m), radius, color);
}

/// A filled dot at pixmap point `at`, skipped when it lies far off the pixmap (a view centred
/// near 2³¹ puts far points at coordinates tiny-skia need not see).
pub fn draw_dot(pixmap: &mut Pixmap, at: DVec2, radius: f32, color: Color) {
    let size = UVec2::new(pixmap.width(), pixmap.height()).as_dvec2();
    if at.cmpge(DVec2::splat(-16.0)).all()
        && at.cmple(size + 16.0).all()
        && let Some(dot) = PathBuilder::from_circle(at.x as f32, at.y as f32, radius)
    {
        pixmap.fill_path(
            &dot,
            &paint(color),
            FillRule::Winding,
            Transform::identity(),
            None,
        );
    }
}

/// Fills the pixmap and draws the cell boundaries when cells are large enough to tell apart.
pub fn draw_grid(pixmap: &mut Pixmap, view: &GridView, background: Color, line: Color, width: f32) {
    pixmap.fill(background);
    if view.cell < 5.0 {
        return;
    }
    let size = UVec2::new(pixmap.width(), pixmap.height()).as_dvec2();
    let (low, high) = view.visible_cells(size);
    let mut path = PathBuilder::new();
    for x in low.x..=high.x {
        let sx = view
            .canvas_from_grid(size, DVec2::new(f64::from(x) + 0.5, 0.0))
            .x as f32;
        path.move_to(sx, 0.0);
        path.line_to(sx, size.y as f32);
    }
    for y in low.y..=high.y {
        let sy = view
            .canvas_from_grid(size, DVec2::new(0.0, f64::from(y) + 0.5))
            .y as f32;
        path.move_to(0.0, sy);
        path.line_to(size.x as f32, sy);
    }
    if let Some(path) = path.finish() {
        let mut paint = Paint::default();
        paint.set_color(line);
        let stroke = Stroke {
            width,
            ..Stroke::default()
        };
        pixmap.stroke_path(&path, &paint, &stroke, Transform::identity(), None);
    }
}

impl crate::lessons::Check for GridView {
    /// A view of any 32-bit pixel, at a cell size the zoom can reach.
    fn check(&self) -> Result<(), String> {
        use crate::lessons::within;
        within("the view's cell size", self.cell, GridView::CELL_RANGE)?;
        let extent = 2f64.powi(32);
        within("the view's centre x", self.center.x, -extent..=extent)?;
        within("the view's centre y", self.center.y, -extent..=extent)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn canvas_and_grid_round_trip_near_the_i32_limit() {
        let view = GridView {
            center: DVec2::new(2_147_483_640.0, -2_147_483_640.0),
            cell: 17.0,
        };
        let size = DVec2::new(640.0, 480.0);
        let p = DVec2::new(2_147_483_647.0, -2_147_483_648.0);
        let back = view.grid_from_canvas(size, view.canvas_from_grid(size, p));
        assert!((back - p).length() < 1e-6);
        assert_eq!(
            view.pixel_at(size, view.canvas_from_grid(size, p)),
            Some(IVec2::new(i32::MAX, i32::MIN))
        );
    }

    #[test]
    fn zoom_keeps_the_anchor_fixed() {
        let mut view = GridView::default();
        let size = DVec2::new(400.0, 300.0);
        let anchor = DVec2::new(100.0, 50.0);
        let before = view.grid_from_canvas(size, anchor);
        view.zoom_about(size, anchor, 1.7);
        assert!((view.grid_from_canvas(size, anchor) - before).length() < 1e-9);
    }

    /// Along the top side of a candidate's outline: every pixel painted on a small cell, gaps
    /// between the dashes on a large one.
    #[test]
    fn a_small_candidate_is_outlined_solid_and_a_large_one_dashed() {
        for (cell, solid) in [(12.0, true), (16.0, true), (48.0, false)] {
            let mut pixmap = Pixmap::new(64, 64).expect("a pixmap");
            let view = GridView {
                center: DVec2::ZERO,
                cell,
            };
            // M far off the pixmap, so that only the outline is drawn.
            let m = DVec2::splat(20.0);
            draw_candidates(&mut pixmap, &view, [IVec2::ZERO], m, Color::BLACK, 1.0);
            let rect = view
                .cell_rect(DVec2::splat(64.0), IVec2::ZERO, 2.0)
                .expect("a cell");
            let y = rect.top() as u32;
            let row: Vec<bool> = (rect.left().ceil() as u32..rect.right().floor() as u32)
                .map(|x| pixmap.pixel(x, y).expect("inside").alpha() > 200)
                .collect();
            assert_eq!(
                row.iter().all(|&painted| painted),
                solid,
                "cell {cell}: {row:?}"
            );
            assert!(row.iter().filter(|&&painted| painted).count() > row.len() / 3);
        }
    }

    #[test]
    fn clipping_keeps_the_inside_part() {
        let low = DVec2::ZERO;
        let high = DVec2::splat(10.0);
        let (a, b) = clip_segment(DVec2::new(-10.0, 5.0), DVec2::new(20.0, 5.0), low, high)
            .expect("crosses the box");
        assert_eq!((a, b), (DVec2::new(0.0, 5.0), DVec2::new(10.0, 5.0)));
        assert!(clip_segment(DVec2::new(-1.0, -1.0), DVec2::new(-1.0, 20.0), low, high).is_none());
    }
}
