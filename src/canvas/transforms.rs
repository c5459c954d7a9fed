//! The Transforms lesson's canvas: the object before (faint) and after (bold) the product
//! matrix, with the world axes and grid and the transformed frame (the images of the origin and
//! of the unit axes, which is the notes' "frames" reading made visible).
//!
//! The letter F lies in the xy plane and is seen straight on (z is ignored); the cube is seen in
//! an orbit view (yaw about y, then pitch about x, projected orthographically). The matrix may be
//! anything the student typed, so every transformed edge goes through the same pipeline as a
//! perspective one — clip to `w ≥ W_MIN`, divide by `w` — and is cut to the pixmap before
//! drawing: a singular matrix collapses the object, a non-finite one draws nothing of it, and
//! neither panics.

use glam::{DMat3, DMat4, DVec2, DVec3, DVec4};
use tiny_skia::Pixmap;

use super::palette::{CanvasStyle, Palette};
use super::wire::{Lines, faded, fill_polygon};
use crate::lessons::transforms::Object;
use crate::lessons::viewing::{CUBE_EDGES, Cube};
use crate::space::projection::{clip_near, homogenize};

/// Everything the canvas depends on; the app re-renders only when this changes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TransformCanvas {
    /// Pixmap width in pixels.
    pub width: u32,
    /// Pixmap height in pixels.
    pub height: u32,
    /// Theme and presentation mode.
    pub style: CanvasStyle,
    /// What is transformed.
    pub object: Object,
    /// The matrix applied to the object (the product, or a partial product when animating).
    pub matrix: DMat4,
    /// Orbit view of the cube: turn about the world y axis, in degrees.
    pub yaw_deg: f64,
    /// Orbit view of the cube: tilt about the screen's x axis, in degrees.
    pub pitch_deg: f64,
    /// Magnification, 1 = the default view (12 units across for the F, 6 for the cube).
    pub zoom: f64,
}

/// The letter F's outline in the xy plane, counterclockwise: a stem from the origin up to y = 2
/// with a long top bar and a shorter middle bar, so that no rotation maps it onto a mirror image.
const LETTER_F: [DVec2; 10] = [
    DVec2::new(0.0, 0.0),
    DVec2::new(0.4, 0.0),
    DVec2::new(0.4, 0.9),
    DVec2::new(1.0, 0.9),
    DVec2::new(1.0, 1.3),
    DVec2::new(0.4, 1.3),
    DVec2::new(0.4, 1.6),
    DVec2::new(1.4, 1.6),
    DVec2::new(1.4, 2.0),
    DVec2::new(0.0, 2.0),
];

/// The unit cube `[0, 1]³`.
const UNIT_CUBE: Cube = Cube {
    center: DVec3::splat(0.5),
    size: 1.0,
};

impl TransformCanvas {
    /// Pixels per world unit.
    fn pixels_per_unit(&self) -> f64 {
        let half_extent = match self.object {
            Object::LetterF => 6.0,
            Object::Cube => 3.0,
        };
        let zoom = if self.zoom.is_finite() && self.zoom > 0.0 {
            self.zoom
        } else {
            1.0
        };
        zoom * f64::from(self.width.min(self.height)) / (2.0 * half_extent)
    }

    /// The orbit rotation (identity for the F, which is seen straight on).
    fn view_from_world(&self) -> DMat3 {
        match self.object {
            Object::LetterF => DMat3::IDENTITY,
            Object::Cube => {
                DMat3::from_rotation_x(self.pitch_deg.to_radians())
                    * DMat3::from_rotation_y(self.yaw_deg.to_radians())
            }
        }
    }

    fn canvas_from_view(&self, v: DVec3) -> DVec2 {
        let s = self.pixels_per_unit();
        let center = DVec2::new(f64::from(self.width), f64::from(self.height)) / 2.0;
        DVec2::new(center.x + v.x * s, center.y - v.y * s)
    }
}

/// The largest zoom at which the object and its image under `canvas.matrix` lie inside the
/// canvas, a tenth of each half left as margin: how far a view that follows an edit zooms out.
/// `None` when no vertex of either is in front of the eye.
pub fn zoom_to_show(canvas: &TransformCanvas) -> Option<f64> {
    let at_one = TransformCanvas {
        zoom: 1.0,
        ..*canvas
    }
    .pixels_per_unit();
    let half = DVec2::new(f64::from(canvas.width), f64::from(canvas.height)) * 0.45;
    let view = canvas.view_from_world();
    let mut most = f64::INFINITY;
    for m in [DMat4::IDENTITY, canvas.matrix] {
        for a in edges(canvas.object).into_iter().flat_map(|(a, b)| [a, b]) {
            let Ok(p) = homogenize(m * a.extend(1.0)) else {
                continue;
            };
            let v = (view * p).truncate().abs() * at_one;
            if v.is_finite() {
                most = most.min(half.x / v.x).min(half.y / v.y);
            }
        }
    }
    most.is_finite().then_some(most)
}

/// The pixmap position of the world point `p` (after any transformation: pass `M·p`), for the
/// GUI's labels; `None` if it is not finite. The F's view ignores z.
pub fn canvas_from_world(canvas: &TransformCanvas, p: DVec3) -> Option<DVec2> {
    let s = canvas.canvas_from_view(canvas.view_from_world() * p);
    s.is_finite().then_some(s)
}

/// The object's edges in world space.
fn edges(object: Object) -> Vec<(DVec3, DVec3)> {
    match object {
        Object::LetterF => (0..LETTER_F.len())
            .map(|i| {
                let a = LETTER_F[i].extend(0.0);
                let b = LETTER_F[(i + 1) % LETTER_F.len()].extend(0.0);
                (a, b)
            })
            .collect(),
        Object::Cube => {
            let v = UNIT_CUBE.vertices();
            CUBE_EDGES.iter().map(|&(a, b)| (v[a], v[b])).collect()
        }
    }
}

/// Adds `M·a → M·b` to `lines`, clipped to `w ≥ W_MIN` and divided by `w`.
fn transformed_segment(canvas: &TransformCanvas, lines: &mut Lines, m: &DMat4, a: DVec4, b: DVec4) {
    let Some((ha, hb)) = clip_near(*m * a, *m * b) else {
        return;
    };
    let (Ok(pa), Ok(pb)) = (homogenize(ha), homogenize(hb)) else {
        return;
    };
    if let (Some(sa), Some(sb)) = (canvas_from_world(canvas, pa), canvas_from_world(canvas, pb)) {
        lines.segment(sa, sb);
    }
}

/// Rasterizes the canvas; `None` for an empty size.
pub fn render(canvas: &TransformCanvas) -> Option<Pixmap> {
    let mut pixmap = Pixmap::new(canvas.width, canvas.height)?;
    let palette = Palette::for_style(canvas.style);
    let scale = canvas.style.stroke_scale();
    let size = DVec2::new(f64::from(canvas.width), f64::from(canvas.height));
    pixmap.fill(palette.background);

    draw_grid_and_axes(&mut pixmap, canvas, &palette, scale);

    // The original, faint.
    draw_object(
        &mut pixmap,
        canvas,
        &DMat4::IDENTITY,
        faded(palette.original, 0.8),
        1.5 * scale,
        0.12,
    );
    // The transformed object, bold, and its frame.
    draw_object(
        &mut pixmap,
        canvas,
        &canvas.matrix,
        palette.transformed,
        3.0 * scale,
        0.25,
    );
    let axes = match canvas.object {
        Object::LetterF => 2,
        Object::Cube => 3,
    };
    let origin = DVec4::W;
    for (i, axis) in [DVec4::X, DVec4::Y, DVec4::Z]
        .into_iter()
        .take(axes)
        .enumerate()
    {
        let mut lines = Lines::new(size);
        transformed_segment(canvas, &mut lines, &canvas.matrix, origin, origin + axis);
        lines.stroke(&mut pixmap, palette.axes[i], 2.5 * scale, None);
    }
    Some(pixmap)
}

/// The unit grid of the xy plane (the F) or of the xz ground plane (the cube), and the world
/// axes in faint axis colours.
fn draw_grid_and_axes(
    pixmap: &mut Pixmap,
    canvas: &TransformCanvas,
    palette: &Palette,
    scale: f32,
) {
    let size = DVec2::new(f64::from(canvas.width), f64::from(canvas.height));
    let on_canvas = |p: DVec3| canvas_from_world(canvas, p);
    let n = match canvas.object {
        Object::LetterF => 12,
        Object::Cube => 4,
    };
    let n_f = f64::from(n);
    let mut grid = Lines::new(size);
    for i in -n..=n {
        let t = f64::from(i);
        let (a, b, c, e) = match canvas.object {
            Object::LetterF => (
                DVec3::new(t, -n_f, 0.0),
                DVec3::new(t, n_f, 0.0),
                DVec3::new(-n_f, t, 0.0),
                DVec3::new(n_f, t, 0.0),
            ),
            Object::Cube => (
                DVec3::new(t, 0.0, -n_f),
                DVec3::new(t, 0.0, n_f),
                DVec3::new(-n_f, 0.0, t),
                DVec3::new(n_f, 0.0, t),
            ),
        };
        for (p, q) in [(a, b), (c, e)] {
            if let (Some(p), Some(q)) = (on_canvas(p), on_canvas(q)) {
                grid.segment(p, q);
            }
        }
    }
    grid.stroke(pixmap, palette.grid, scale, None);
    let axes = match canvas.object {
        Object::LetterF => 2,
        Object::Cube => 3,
    };
    for (i, axis) in [DVec3::X, DVec3::Y, DVec3::Z]
        .into_iter()
        .take(axes)
        .enumerate()
    {
        let mut lines = Lines::new(size);
        if let (Some(p), Some(q)) = (on_canvas(-axis * n_f), on_canvas(axis * n_f)) {
            lines.segment(p, q);
        }
        lines.stroke(pixmap, faded(palette.axes[i], 0.45), 1.5 * scale, None);
    }
}

/// The object under `m`: its edges, and for the F a translucent fill when `m` is affine.
fn draw_object(
    pixmap: &mut Pixmap,
    canvas: &TransformCanvas,
    m: &DMat4,
    color: tiny_skia::Color,
    width: f32,
    fill_alpha: f32,
) {
    let size = DVec2::new(f64::from(canvas.width), f64::from(canvas.height));
    if canvas.object == Object::LetterF {
        let corners: Option<Vec<DVec2>> = LETTER_F
            .iter()
            .map(|p| {
                let h = *m * p.extend(0.0).extend(1.0);
                homogenize(h)
                    .ok()
                    .and_then(|q| canvas_from_world(canvas, q))
            })
            .collect();
        if let Some(corners) = corners {
            fill_polygon(pixmap, &corners, faded(color, fill_alpha));
        }
    }
    let mut lines = Lines::new(size);
    for (a, b) in edges(canvas.object) {
        transformed_segment(canvas, &mut lines, m, a.extend(1.0), b.extend(1.0));
    }
    lines.stroke(pixmap, color, width, None);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::space::transform::{rotation_z_deg, scale, translation};

    fn canvas(object: Object, matrix: DMat4) -> TransformCanvas {
        TransformCanvas {
            width: 240,
            height: 200,
            style: CanvasStyle::default(),
            object,
            matrix,
            yaw_deg: 30.0,
            pitch_deg: 20.0,
            zoom: 1.0,
        }
    }

    #[test]
    fn the_transformed_f_is_drawn_where_the_matrix_puts_it() {
        let c = canvas(Object::LetterF, translation(DVec3::new(-4.0, -3.0, 0.0)));
        let pixmap = render(&c).expect("non-empty");
        let palette = Palette::for_style(c.style);
        // The middle of the top bar's right end, (1.4, 1.8), moved by (−4, −3).
        let s = canvas_from_world(&c, DVec3::new(-2.6, -1.2, 0.0)).expect("finite");
        let px = pixmap.pixel(s.x as u32, s.y as u32).expect("inside");
        let want = palette.transformed.to_color_u8();
        assert_eq!(
            (px.red(), px.green(), px.blue()),
            (want.red(), want.green(), want.blue())
        );
    }

    #[test]
    fn the_zoom_to_show_puts_the_object_and_its_far_image_inside_the_canvas() {
        for object in [Object::LetterF, Object::Cube] {
            let mut c = canvas(object, translation(DVec3::new(250.0, -40.0, 3.0)));
            let zoom = zoom_to_show(&c).expect("in front of the eye");
            assert!(zoom < 0.05, "{object:?}: {zoom}");
            c.zoom = zoom;
            let inside = |c: &TransformCanvas, p: DVec3| {
                let s = canvas_from_world(c, p).expect("finite");
                (0.0..=240.0).contains(&s.x) && (0.0..=200.0).contains(&s.y)
            };
            for (a, b) in edges(object) {
                for p in [a, b] {
                    assert!(inside(&c, p), "{object:?}: original {p}");
                    let image = c.matrix.transform_point3(p);
                    assert!(inside(&c, image), "{object:?}: image of {p}");
                }
            }
            // Half again as much, and the far image leaves the canvas.
            c.zoom = zoom * 1.5;
            let far = edges(object)
                .into_iter()
                .any(|(a, _)| !inside(&c, c.matrix.transform_point3(a)));
            assert!(far, "{object:?}: the zoom is the largest that shows it");
        }
        let behind = canvas(Object::LetterF, DMat4::ZERO);
        assert_eq!(zoom_to_show(&behind).map(f64::is_finite), Some(true));
    }

    #[test]
    fn degenerate_matrices_render_without_panic() {
        for object in [Object::LetterF, Object::Cube] {
            for m in [
                DMat4::from_cols_array(&[f64::NAN; 16]),
                DMat4::from_cols_array(&[f64::INFINITY; 16]),
                scale(DVec3::new(0.0, 1.0, 1.0)),
                DMat4::ZERO,
                scale(DVec3::splat(1e300)) * rotation_z_deg(33.0),
                translation(DVec3::new(1e308, -1e308, 0.0)),
            ] {
                let mut c = canvas(object, m);
                assert!(render(&c).is_some());
                c.zoom = f64::NAN;
                c.yaw_deg = f64::INFINITY;
                assert!(render(&c).is_some());
            }
        }
        let mut c = canvas(Object::Cube, DMat4::IDENTITY);
        c.width = 0;
        assert!(render(&c).is_none());
    }

    #[test]
    fn non_finite_matrices_draw_nothing_of_the_object() {
        let plain = render(&canvas(Object::LetterF, DMat4::ZERO)).expect("non-empty");
        // DMat4::ZERO sends every point to w = 0, which is clipped away entirely: the picture is
        // the grid, the axes and the original only — the same as a NaN matrix.
        let nan = render(&canvas(
            Object::LetterF,
            DMat4::from_cols_array(&[f64::NAN; 16]),
        ))
        .expect("non-empty");
        assert_eq!(plain.data(), nan.data());
    }
}
