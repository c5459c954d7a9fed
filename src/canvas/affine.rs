//! The affine-combination and inner-product canvas (notes §3.1), in the plane z = 0.
//!
//! The line `{P + α(Q − P)}` through `P` and `Q` is drawn faint across the whole view with the
//! segment `0 ≤ α ≤ 1` ("between P and Q") bold; the point at the current α is marked, in the
//! attention colour when it is outside the segment. The vectors `u` and `v` are arrows from the
//! origin with the arc of the angle between them, and a right-angle mark when they are orthogonal
//! (`Vector::is_orthogonal` with [`ORTHOGONAL_TOLERANCE`]). A zero vector has no angle and gets
//! no arc.

use glam::DVec2;
use tiny_skia::Pixmap;

use super::palette::{CanvasStyle, Palette};
use super::wire::{Lines, arrow, dot, faded};
use crate::lessons::transforms::ORTHOGONAL_TOLERANCE;
use crate::space::affine::{Point, Vector};

/// The mapping between the plane (y up, origin in the middle) and the pixmap (y down).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AffineView {
    /// Pixmap width in pixels.
    pub width: u32,
    /// Pixmap height in pixels.
    pub height: u32,
    /// Half the shorter side of the view, in world units.
    pub half_extent: f64,
}

impl AffineView {
    fn pixels_per_unit(&self) -> f64 {
        f64::from(self.width.min(self.height)) / (2.0 * self.half_extent)
    }

    /// The pixmap position of the plane point `p`.
    pub fn canvas_from_world(&self, p: DVec2) -> DVec2 {
        let s = self.pixels_per_unit();
        let c = DVec2::new(f64::from(self.width), f64::from(self.height)) / 2.0;
        DVec2::new(c.x + p.x * s, c.y - p.y * s)
    }

    /// The plane point under the pixmap position `s`, for dragging `P`, `Q` and the tips of `u`
    /// and `v`.
    pub fn world_from_canvas(&self, s: DVec2) -> DVec2 {
        let k = self.pixels_per_unit();
        let c = DVec2::new(f64::from(self.width), f64::from(self.height)) / 2.0;
        DVec2::new((s.x - c.x) / k, (c.y - s.y) / k)
    }
}

/// Everything the canvas depends on.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AffineCanvas {
    /// Pixmap width in pixels.
    pub width: u32,
    /// Pixmap height in pixels.
    pub height: u32,
    /// Theme and presentation mode.
    pub style: CanvasStyle,
    /// `P`.
    pub p: [f64; 2],
    /// `Q`.
    pub q: [f64; 2],
    /// α of `P + α(Q − P)`.
    pub alpha: f64,
    /// `u`, from the origin.
    pub u: [f64; 2],
    /// `v`, from the origin.
    pub v: [f64; 2],
}

/// Half the shorter side of the affine view, in world units.
pub const AFFINE_HALF_EXTENT: f64 = 4.0;

impl AffineCanvas {
    /// The canvas's mapping.
    pub fn view(&self) -> AffineView {
        AffineView {
            width: self.width,
            height: self.height,
            half_extent: AFFINE_HALF_EXTENT,
        }
    }
}

/// Rasterizes the canvas; `None` for an empty size.
pub fn render(canvas: &AffineCanvas) -> Option<Pixmap> {
    let mut pixmap = Pixmap::new(canvas.width, canvas.height)?;
    let palette = Palette::for_style(canvas.style);
    let scale = canvas.style.stroke_scale();
    let view = canvas.view();
    let size = DVec2::new(f64::from(canvas.width), f64::from(canvas.height));
    let on_canvas = |p: DVec2| view.canvas_from_world(p);
    pixmap.fill(palette.background);

    // Unit grid and axes.
    let corner = view.world_from_canvas(DVec2::new(size.x, 0.0)).abs().ceil();
    let n = corner.max_element().min(1000.0) as i32;
    let mut grid = Lines::new(size);
    for i in -n..=n {
        let t = f64::from(i);
        let m = f64::from(n);
        grid.segment(on_canvas(DVec2::new(t, -m)), on_canvas(DVec2::new(t, m)));
        grid.segment(on_canvas(DVec2::new(-m, t)), on_canvas(DVec2::new(m, t)));
    }
    grid.stroke(&mut pixmap, palette.grid, scale, None);
    for (i, axis) in [DVec2::X, DVec2::Y].into_iter().enumerate() {
        let mut lines = Lines::new(size);
        let m = f64::from(n);
        lines.segment(on_canvas(-axis * m), on_canvas(axis * m));
        lines.stroke(&mut pixmap, faded(palette.axes[i], 0.45), 1.5 * scale, None);
    }

    // The line through P and Q, and the segment between them.
    let p = Point::new(canvas.p[0], canvas.p[1], 0.0);
    let q = Point::new(canvas.q[0], canvas.q[1], 0.0);
    let along = |alpha: f64| on_canvas(p.affine_combination(q, alpha).0.truncate());
    if let Some(direction) = (q - p).try_normalize() {
        // Far enough in both directions to cross the whole view.
        let reach = 4.0 * view.world_from_canvas(DVec2::ZERO).length() + p.0.length();
        let far = Vector(direction.0 * reach);
        let mut line = Lines::new(size);
        line.segment(
            on_canvas((p - far).0.truncate()),
            on_canvas((p + far).0.truncate()),
        );
        line.stroke(
            &mut pixmap,
            palette.original,
            1.5 * scale,
            Some(5.0 * scale),
        );
    }
    let mut segment = Lines::new(size);
    segment.segment(along(0.0), along(1.0));
    segment.stroke(&mut pixmap, palette.transformed, 4.0 * scale, None);
    let radius = 5.0 * scale.sqrt();
    dot(&mut pixmap, along(0.0), radius, palette.transformed);
    dot(&mut pixmap, along(1.0), radius, palette.transformed);
    let between = (0.0..=1.0).contains(&canvas.alpha);
    let marker = if between {
        palette.current
    } else {
        palette.mismatch
    };
    dot(&mut pixmap, along(canvas.alpha), radius * 1.3, marker);

    // u and v from the origin, the angle between them, and the right-angle mark.
    let u = Vector::new(canvas.u[0], canvas.u[1], 0.0);
    let v = Vector::new(canvas.v[0], canvas.v[1], 0.0);
    let origin = on_canvas(DVec2::ZERO);
    let head = 10.0 * f64::from(scale);
    for (w, color) in [(u, palette.lit), (v, palette.ideal)] {
        let mut lines = Lines::new(size);
        arrow(&mut lines, origin, on_canvas(w.0.truncate()), head);
        lines.stroke(&mut pixmap, color, 2.5 * scale, None);
    }
    draw_angle(&mut pixmap, &view, u, v, &palette, scale);
    Some(pixmap)
}

/// The arc of the angle from `u` to `v` (the short way), or a small square when they are
/// orthogonal; nothing when either is zero.
fn draw_angle(
    pixmap: &mut Pixmap,
    view: &AffineView,
    u: Vector,
    v: Vector,
    palette: &Palette,
    scale: f32,
) {
    let (Some(uh), Some(vh)) = (u.try_normalize(), v.try_normalize()) else {
        return;
    };
    let size = DVec2::new(f64::from(view.width), f64::from(view.height));
    // The mark's size in world units: about 28 pixels, but never longer than the vectors.
    let r = (28.0 / view.pixels_per_unit())
        .min(0.4 * u.length().min(v.length()))
        .max(0.0);
    let (uh, vh) = (uh.0.truncate(), vh.0.truncate());
    let mut lines = Lines::new(size);
    if u.is_orthogonal(v, ORTHOGONAL_TOLERANCE) {
        let r = r * 0.7;
        let corner = (uh + vh) * r;
        lines.segment(
            view.canvas_from_world(uh * r),
            view.canvas_from_world(corner),
        );
        lines.segment(
            view.canvas_from_world(corner),
            view.canvas_from_world(vh * r),
        );
    } else {
        let start = uh.y.atan2(uh.x);
        let sweep = uh.perp_dot(vh).atan2(uh.dot(vh));
        let steps = 24;
        let point = |i: i32| {
            let a = start + sweep * f64::from(i) / f64::from(steps);
            view.canvas_from_world(DVec2::new(a.cos(), a.sin()) * r)
        };
        for i in 0..steps {
            lines.segment(point(i), point(i + 1));
        }
    }
    lines.stroke(pixmap, palette.candidate, 1.5 * scale, None);
}

#[cfg(test)]
mod tests {
    use super::*;

    fn canvas() -> AffineCanvas {
        AffineCanvas {
            width: 200,
            height: 160,
            style: CanvasStyle::default(),
            p: [-2.0, -1.0],
            q: [2.0, 1.0],
            alpha: 0.25,
            u: [2.0, 0.0],
            v: [0.0, 1.5],
        }
    }

    #[test]
    fn canvas_and_world_round_trip() {
        let view = canvas().view();
        let p = DVec2::new(1.25, -3.5);
        assert!((view.world_from_canvas(view.canvas_from_world(p)) - p).length() < 1e-12);
        assert_eq!(view.canvas_from_world(DVec2::ZERO), DVec2::new(100.0, 80.0));
        assert_eq!(
            view.canvas_from_world(DVec2::new(0.0, 1.0)),
            DVec2::new(100.0, 60.0)
        );
    }

    #[test]
    fn the_point_at_alpha_is_marked() {
        let c = canvas();
        let pixmap = render(&c).expect("non-empty");
        let s = c.view().canvas_from_world(DVec2::new(-1.0, -0.5));
        let px = pixmap.pixel(s.x as u32, s.y as u32).expect("inside");
        let want = Palette::for_style(c.style).current.to_color_u8();
        assert_eq!(
            (px.red(), px.green(), px.blue()),
            (want.red(), want.green(), want.blue())
        );
    }

    #[test]
    fn degenerate_inputs_render() {
        for (p, q, alpha, u, v) in [
            ([0.0, 0.0], [0.0, 0.0], 0.5, [0.0, 0.0], [0.0, 0.0]),
            (
                [f64::NAN, 0.0],
                [1.0, f64::INFINITY],
                f64::NAN,
                [f64::NAN, 1.0],
                [1.0, 0.0],
            ),
            (
                [1e300, -1e300],
                [-1e300, 1e300],
                1e300,
                [1e300, 0.0],
                [0.0, 1e-300],
            ),
        ] {
            let c = AffineCanvas {
                p,
                q,
                alpha,
                u,
                v,
                ..canvas()
            };
            assert!(render(&c).is_some());
        }
    }
}
