//! The Viewing lesson's canvases: the wireframe scene in orthographic or perspective projection,
//! and the notes' Figure 6 as a live diagram.
//!
//! In perspective every edge is taken to homogeneous clip space (`(x, y, z, z/d + 1)`), clipped
//! to the near plane `w ≥ W_MIN` there ([`clip_near`]) and only then divided by `w`, so no vertex
//! on or behind the eye plane is ever divided by a `w` near 0 or below it; an edge wholly behind
//! is dropped. [`SceneStats`] counts what happened so the lesson can say it. The orthographic view
//! ignores z and needs no clipping (it "simulates a view from an infinite distance").

use glam::{DVec2, DVec3};
use tiny_skia::Pixmap;

use super::palette::{CanvasStyle, Palette};
use super::wire::{Lines, dot, faded, fill_polygon};
use crate::lessons::viewing::{
    CUBE_EDGES, Projection, ViewingLesson, figure6, scene, scene_vertices,
};
use crate::space::projection::{clip_near, homogenize, orthographic, perspective};

/// Half the shorter side of the scene view, in screen-plane units.
pub const SCENE_HALF_EXTENT: f64 = 3.5;

/// Everything the scene canvas depends on.
#[derive(Clone, Debug, PartialEq)]
pub struct ViewCanvas {
    /// Pixmap width in pixels.
    pub width: u32,
    /// Pixmap height in pixels.
    pub height: u32,
    /// Theme and presentation mode.
    pub style: CanvasStyle,
    /// The scene's placement, `d` and the picked vertex.
    pub lesson: ViewingLesson,
    /// Which projection to draw.
    pub projection: Projection,
}

/// What happened to the scene's edges.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct SceneStats {
    /// Edges in the scene.
    pub edges: usize,
    /// Edges drawn whole.
    pub whole: usize,
    /// Edges cut at the near plane and drawn in part.
    pub clipped: usize,
    /// Edges wholly behind the near plane, not drawn.
    pub dropped: usize,
}

impl ViewCanvas {
    fn pixels_per_unit(&self) -> f64 {
        f64::from(self.width.min(self.height)) / (2.0 * SCENE_HALF_EXTENT)
    }

    /// The pixmap position of a screen-plane point `(x′, y′)`.
    fn canvas_from_screen(&self, s: DVec2) -> DVec2 {
        let k = self.pixels_per_unit();
        let c = DVec2::new(f64::from(self.width), f64::from(self.height)) / 2.0;
        DVec2::new(c.x + s.x * k, c.y - s.y * k)
    }

    /// The pixmap position of the world point `p` in this projection, for labels (e.g. the picked
    /// vertex); `None` in perspective when `p` is behind the near plane, or if not finite.
    pub fn canvas_from_model(&self, p: DVec3) -> Option<DVec2> {
        let s = match self.projection {
            Projection::Orthographic => orthographic(p.extend(1.0)),
            Projection::Perspective => homogenize(perspective(self.lesson.d) * p.extend(1.0))
                .ok()?
                .truncate(),
        };
        let s = self.canvas_from_screen(s);
        s.is_finite().then_some(s)
    }

    /// The scene vertex whose image is nearest the pixmap position `at`, if one is within
    /// `reach` pixels: what a click picks. Vertices behind the near plane have no image and
    /// cannot be picked; of two images equally near, the lower index wins.
    pub fn vertex_at(&self, at: DVec2, reach: f64) -> Option<usize> {
        scene_vertices(&self.lesson)
            .into_iter()
            .enumerate()
            .filter_map(|(i, p)| Some((i, self.canvas_from_model(p)?.distance(at))))
            .filter(|&(_, distance)| distance <= reach)
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .map(|(i, _)| i)
    }
}

/// Rasterizes the scene (`None` for an empty size) and says how many edges were clipped or
/// dropped; the stats are computed even when there is no pixmap.
pub fn render_scene(canvas: &ViewCanvas) -> (Option<Pixmap>, SceneStats) {
    let mut pixmap = Pixmap::new(canvas.width, canvas.height);
    let palette = Palette::for_style(canvas.style);
    let scale = canvas.style.stroke_scale();
    let size = DVec2::new(f64::from(canvas.width), f64::from(canvas.height));
    if let Some(pixmap) = pixmap.as_mut() {
        pixmap.fill(palette.background);
        let mut axes = Lines::new(size);
        let c = canvas.canvas_from_screen(DVec2::ZERO);
        axes.segment(DVec2::new(0.0, c.y), DVec2::new(size.x, c.y));
        axes.segment(DVec2::new(c.x, 0.0), DVec2::new(c.x, size.y));
        axes.stroke(pixmap, palette.grid, scale, None);
    }

    let vertices = scene_vertices(&canvas.lesson);
    let clip = perspective(canvas.lesson.d);
    let mut stats = SceneStats::default();
    for (i, _) in scene().iter().enumerate() {
        let mut lines = Lines::new(size);
        let mut cuts = Vec::new();
        for &(a, b) in &CUBE_EDGES {
            let (a, b) = (vertices[8 * i + a], vertices[8 * i + b]);
            stats.edges += 1;
            match canvas.projection {
                Projection::Orthographic => {
                    stats.whole += 1;
                    lines.segment(
                        canvas.canvas_from_screen(orthographic(a.extend(1.0))),
                        canvas.canvas_from_screen(orthographic(b.extend(1.0))),
                    );
                }
                Projection::Perspective => {
                    let (ha, hb) = (clip * a.extend(1.0), clip * b.extend(1.0));
                    let Some((ca, cb)) = clip_near(ha, hb) else {
                        stats.dropped += 1;
                        continue;
                    };
                    if ca == ha && cb == hb {
                        stats.whole += 1;
                    } else {
                        stats.clipped += 1;
                        cuts.extend([ca, cb].into_iter().filter(|h| *h != ha && *h != hb));
                    }
                    let (Ok(pa), Ok(pb)) = (homogenize(ca), homogenize(cb)) else {
                        continue;
                    };
                    lines.segment(
                        canvas.canvas_from_screen(pa.truncate()),
                        canvas.canvas_from_screen(pb.truncate()),
                    );
                }
            }
        }
        if let Some(pixmap) = pixmap.as_mut() {
            lines.stroke(pixmap, palette.octants[i % 8], 2.0 * scale, None);
            for cut in cuts {
                if let Ok(p) = homogenize(cut) {
                    let s = canvas.canvas_from_screen(p.truncate());
                    dot(pixmap, s, 3.5 * scale, palette.mismatch);
                }
            }
        }
    }
    if let Some(pixmap) = pixmap.as_mut()
        && let Some(&picked) =
            vertices.get(canvas.lesson.picked.min(vertices.len().saturating_sub(1)))
        && let Some(s) = canvas.canvas_from_model(picked)
    {
        dot(pixmap, s, 5.0 * scale.sqrt(), palette.current);
    }
    (pixmap, stats)
}

/// Everything the Figure 6 canvas depends on.
#[derive(Clone, Debug, PartialEq)]
pub struct Figure6Canvas {
    /// Pixmap width in pixels.
    pub width: u32,
    /// Pixmap height in pixels.
    pub height: u32,
    /// Theme and presentation mode.
    pub style: CanvasStyle,
    /// `d` and the point `P`.
    pub lesson: ViewingLesson,
}

/// The diagram's fixed window: z from −this to +this (y to fit), so dragging never rescales it.
pub const FIGURE6_HALF_WIDTH: f64 = 11.0;

impl Figure6Canvas {
    fn pixels_per_unit(&self) -> f64 {
        (f64::from(self.width) / (2.0 * FIGURE6_HALF_WIDTH)).min(f64::from(self.height) / 8.0)
    }

    /// The pixmap position of the diagram point `(z, y)` (z to the right, y up, the screen's
    /// centre in the middle).
    pub fn canvas_from_diagram(&self, q: DVec2) -> DVec2 {
        let k = self.pixels_per_unit();
        let c = DVec2::new(f64::from(self.width), f64::from(self.height)) / 2.0;
        DVec2::new(c.x + q.x * k, c.y - q.y * k)
    }

    /// The diagram point `(z, y)` under the pixmap position `s`, for dragging `P` and `E`
    /// (`d = −z` of the eye).
    pub fn diagram_from_canvas(&self, s: DVec2) -> DVec2 {
        let k = self.pixels_per_unit();
        let c = DVec2::new(f64::from(self.width), f64::from(self.height)) / 2.0;
        DVec2::new((s.x - c.x) / k, (c.y - s.y) / k)
    }
}

/// Rasterizes Figure 6: the z axis, the screen plane at z = 0, the eye `E`, the model point `P`
/// and its image `P′`, with the two similar triangles `E·(z, 0)·P` and `E·(0, 0)·P′` shaded.
/// When `P` is on or behind the near plane there is no image and the ray is drawn in the
/// attention colour. `None` for an empty size.
pub fn render_figure6(canvas: &Figure6Canvas) -> Option<Pixmap> {
    let mut pixmap = Pixmap::new(canvas.width, canvas.height)?;
    let palette = Palette::for_style(canvas.style);
    let scale = canvas.style.stroke_scale();
    let size = DVec2::new(f64::from(canvas.width), f64::from(canvas.height));
    let f = figure6(&canvas.lesson);
    let s = |q: DVec2| canvas.canvas_from_diagram(q);
    pixmap.fill(palette.background);

    let far = 1e3 * FIGURE6_HALF_WIDTH;
    let mut axis = Lines::new(size);
    axis.segment(s(DVec2::new(-far, 0.0)), s(DVec2::new(far, 0.0)));
    axis.stroke(&mut pixmap, palette.axes[2], 1.5 * scale, None);
    let mut screen = Lines::new(size);
    screen.segment(
        s(DVec2::new(f.screen_z, -far)),
        s(DVec2::new(f.screen_z, far)),
    );
    screen.stroke(&mut pixmap, palette.candidate, 3.0 * scale, None);

    match f.p_image {
        Some(image) => {
            fill_polygon(
                &mut pixmap,
                &[s(f.eye), s(f.p_foot), s(f.p)],
                faded(palette.lit, 0.18),
            );
            fill_polygon(
                &mut pixmap,
                &[s(f.eye), s(f.image_foot), s(image)],
                faded(palette.current, 0.3),
            );
            let mut legs = Lines::new(size);
            legs.segment(s(f.p_foot), s(f.p));
            legs.segment(s(f.image_foot), s(image));
            legs.stroke(
                &mut pixmap,
                palette.original,
                1.5 * scale,
                Some(4.0 * scale),
            );
            // The ray from the eye through P′ and on through P, extended past P.
            let mut ray = Lines::new(size);
            let direction = f.p - f.eye;
            ray.segment(
                s(f.eye),
                s(f.eye + direction * (far / direction.length().max(1e-9))),
            );
            ray.stroke(&mut pixmap, palette.ideal, 2.0 * scale, None);
            dot(&mut pixmap, s(image), 5.0 * scale.sqrt(), palette.current);
        }
        None => {
            let mut ray = Lines::new(size);
            ray.segment(s(f.eye), s(f.p));
            ray.stroke(
                &mut pixmap,
                palette.mismatch,
                2.0 * scale,
                Some(5.0 * scale),
            );
        }
    }
    dot(&mut pixmap, s(f.eye), 6.0 * scale.sqrt(), palette.candidate);
    dot(&mut pixmap, s(f.p), 6.0 * scale.sqrt(), palette.ideal);
    Some(pixmap)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lessons::viewing::presets;

    fn view(lesson: ViewingLesson, projection: Projection) -> ViewCanvas {
        ViewCanvas {
            width: 240,
            height: 180,
            style: CanvasStyle::default(),
            lesson,
            projection,
        }
    }

    #[test]
    fn the_default_scene_is_drawn_whole() {
        let (pixmap, stats) =
            render_scene(&view(ViewingLesson::default(), Projection::Perspective));
        assert!(pixmap.is_some());
        assert_eq!(stats.edges, 12 * scene().len());
        assert_eq!(stats.whole, stats.edges);
    }

    #[test]
    fn the_hard_presets_clip_and_drop() {
        let behind = presets()
            .into_iter()
            .find(|p| p.name == "Behind the eye")
            .expect("preset");
        let (_, stats) = render_scene(&view(behind.case.clone(), Projection::Perspective));
        assert!(stats.dropped >= 12, "{stats:?}");
        assert!(stats.clipped > 0, "{stats:?}");
        assert_eq!(stats.whole + stats.clipped + stats.dropped, stats.edges);
        let (_, ortho) = render_scene(&view(behind.case, Projection::Orthographic));
        assert_eq!(ortho.whole, ortho.edges);
    }

    #[test]
    fn labels_sit_where_the_table_says() {
        let c = view(ViewingLesson::default(), Projection::Perspective);
        let p = DVec3::new(1.0, 2.0, 4.0);
        let h = perspective(c.lesson.d) * p.extend(1.0);
        let expected = c.canvas_from_screen(DVec2::new(h.x / h.w, h.y / h.w));
        assert_eq!(c.canvas_from_model(p), Some(expected));
        assert_eq!(c.canvas_from_model(DVec3::new(0.0, 0.0, -4.0)), None);
    }

    #[test]
    fn a_click_picks_the_nearest_vertex_image_within_reach() {
        for projection in [Projection::Orthographic, Projection::Perspective] {
            let c = view(ViewingLesson::default(), projection);
            for (i, p) in scene_vertices(&c.lesson).into_iter().enumerate() {
                let s = c
                    .canvas_from_model(p)
                    .expect("the default scene is in front");
                // A vertex hidden behind another in orthographic projection has the same image,
                // so the check is on the image, not the index.
                let exact = c.vertex_at(s, 0.0).expect("the vertex itself");
                assert!(exact <= i);
                assert_eq!(
                    c.canvas_from_model(scene_vertices(&c.lesson)[exact]),
                    Some(s)
                );
                let at = s + DVec2::new(2.0, -1.0);
                let picked = c.vertex_at(at, 6.0).expect("a vertex within reach");
                let q = c.canvas_from_model(scene_vertices(&c.lesson)[picked]);
                assert!(q.is_some_and(|q| q.distance(at) <= s.distance(at)));
            }
            assert_eq!(c.vertex_at(DVec2::new(-100.0, -100.0), 6.0), None);
        }
    }

    #[test]
    fn figure6_maps_round_trip_and_renders_every_case() {
        for point in [
            [1.5, 3.0],
            [1.0, -4.5],
            [2.0, -4.0],
            [f64::NAN, 1.0],
            [1e300, 1e300],
        ] {
            let c = Figure6Canvas {
                width: 300,
                height: 120,
                style: CanvasStyle::default(),
                lesson: ViewingLesson {
                    figure_point: point,
                    ..ViewingLesson::default()
                },
            };
            assert!(render_figure6(&c).is_some());
            let q = DVec2::new(-3.0, 1.25);
            assert!((c.diagram_from_canvas(c.canvas_from_diagram(q)) - q).length() < 1e-12);
        }
    }
}
