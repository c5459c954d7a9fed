//! Animations of a stepped run for slides: a link's setup drawn at each step from A to B by the
//! lesson's own canvas ([`crate::canvas`]), encoded as animated PNG or GIF.
//!
//! The runs are those whose canvas is drawn by the core: Lines and Circles (one frame per
//! decision, the grid fitted to the line or circle as the lesson's Fit shows it), the Shading
//! lesson's scan-converted triangle (one frame per step of the trace) and the Transforms
//! product (frame `k` applies the rightmost `k` enabled factors, as the lesson's animation of
//! the points reading does) and the Viewing lesson's camera move (the perspective view from where
//! the lesson opens to the link's view, `d`, orbit and push along z in [`CAMERA_STEPS`] equal
//! steps). Labels the app draws over a canvas in screen space are not part of
//! the pixmap, and so not of a frame.
//!
//! Export is incremental: [`Export::step`] renders and encodes one frame, so the app can show
//! progress and cancel (by dropping the export) between frames. Every frame is the same size,
//! and the whole run is refused before the first frame when its frames × pixels exceed
//! [`crate::budget::MAX_ANIMATION_PIXELS`].

use std::io::Write;
use std::ops::RangeInclusive;
use std::sync::{Arc, Mutex, PoisonError};

use glam::{DVec2, I64Vec2, IVec2, UVec2};
use tiny_skia::Pixmap;

use crate::canvas::circles::CircleCanvas;
use crate::canvas::grid::GridView;
use crate::canvas::lines::LineCanvas;
use crate::canvas::palette::CanvasStyle;
use crate::canvas::transforms::TransformCanvas;
use crate::canvas::triangle::TriangleCanvas;
use crate::canvas::viewing::ViewCanvas;
use crate::canvas::{circles, lines, transforms, triangle, viewing};
use crate::error::Error;
use crate::lessons::shading::TRACE_GRID;
use crate::lessons::transforms::{Reading, TransformLesson};
use crate::lessons::viewing::{Projection, ViewingLesson};
use crate::link::{Link, Setup};
use crate::raster::circle::CircleTrace;
use crate::raster::line::LineTrace;

/// A lesson's canvas, ready to be drawn at any step of its run.
#[derive(Clone, Debug)]
enum Canvas {
    Lines(LineCanvas),
    Circles(CircleCanvas, CircleTrace),
    Triangle(TriangleCanvas),
    Transforms(TransformCanvas, TransformLesson),
    /// The canvas at the link's view, and the view the move starts from.
    Viewing(ViewCanvas, ViewingLesson),
}

/// The steps of the Viewing lesson's camera move: a second at the CLI's 500 ms a frame is two
/// steps, so twelve seconds; smooth enough to follow `d` and the orbit.
pub const CAMERA_STEPS: u64 = 24;

/// A setup's stepped run as its canvas draws it, at one size and style.
#[derive(Clone, Debug)]
pub struct Run {
    canvas: Canvas,
    /// The last step: steps are `0..=last`.
    last: u64,
    /// The step the link shows.
    shown: u64,
}

impl Run {
    /// The run of `link`'s setup drawn `size` pixels large (the Shading triangle: the largest
    /// whole grid cells that fit), in the link's theme and presentation style. Refused for a
    /// lesson whose canvas has no run here, and for an empty size.
    pub fn new(link: &Link, size: UVec2) -> Result<Run, Error> {
        if size.min_element() == 0 {
            return Err(Error::Input(format!(
                "a picture of {}×{} has no pixels",
                size.x, size.y
            )));
        }
        let style = CanvasStyle {
            dark: link.options.dark.unwrap_or(false),
            presentation: link.options.presentation.unwrap_or(false),
        };
        let pixels = size.as_dvec2();
        Ok(match &link.setup {
            Setup::Lines(s) => {
                let last = LineTrace::new(s.setup.from, s.setup.to, s.setup.tie).decision_count();
                let view = GridView::fit(s.setup.from, s.setup.to, pixels);
                let canvas = LineCanvas {
                    setup: s.setup,
                    position: s.step,
                    view,
                    size,
                    style,
                };
                run(Canvas::Lines(canvas), last, s.step)
            }
            Setup::Circles(s) => {
                let trace = s.setup.trace();
                let last = trace.decision_count();
                let canvas = CircleCanvas {
                    setup: s.setup,
                    position: s.step,
                    view: circle_view(s.setup.center, s.setup.radius, pixels),
                    size,
                    style,
                };
                run(Canvas::Circles(canvas, trace), last, s.step)
            }
            Setup::Shading(lesson) => {
                let trace = lesson.trace();
                let cell_px = (size.x / TRACE_GRID.0).min(size.y / TRACE_GRID.1).max(1);
                let last = trace.len();
                let canvas = TriangleCanvas {
                    trace,
                    position: lesson.stepper.position,
                    grid: TRACE_GRID,
                    cell_px,
                    style,
                };
                run(Canvas::Triangle(canvas), last, lesson.stepper.position)
            }
            Setup::Transforms(s) => {
                let last = s.lesson.enabled().count() as u64;
                let canvas = TransformCanvas {
                    width: size.x,
                    height: size.y,
                    style,
                    object: s.lesson.object,
                    matrix: s.lesson.animation(Reading::Points, last as usize).0,
                    yaw_deg: s.camera.yaw_deg,
                    pitch_deg: s.camera.pitch_deg,
                    zoom: s.camera.zoom,
                };
                run(Canvas::Transforms(canvas, s.lesson.clone()), last, last)
            }
            Setup::Viewing(lesson) => {
                let canvas = ViewCanvas {
                    width: size.x,
                    height: size.y,
                    style,
                    lesson: lesson.clone(),
                    projection: Projection::Perspective,
                };
                let start = ViewingLesson::default();
                run(Canvas::Viewing(canvas, start), CAMERA_STEPS, CAMERA_STEPS)
            }
            other => {
                return Err(Error::Input(format!(
                    "{} has no stepped run to export; Lines, Circles, Shading, Transforms and \
                     Viewing do",
                    other.lesson().title()
                )));
            }
        })
    }

    /// The last step of the run: its steps are `0..=last_step()`.
    pub fn last_step(&self) -> u64 {
        self.last
    }

    /// The step the link shows (for Transforms, the whole product).
    pub fn shown_step(&self) -> u64 {
        self.shown
    }

    /// The canvas at `step` (at most [`Run::last_step`]), as the lesson draws it.
    pub fn render(&self, step: u64) -> Result<Pixmap, Error> {
        let step = step.min(self.last);
        let pixmap = match &self.canvas {
            Canvas::Lines(c) => lines::render(&LineCanvas {
                position: step,
                ..*c
            }),
            Canvas::Circles(c, trace) => circles::render_trace(
                &CircleCanvas {
                    position: step,
                    ..*c
                },
                trace,
            ),
            Canvas::Triangle(c) => triangle::render(&TriangleCanvas {
                position: step,
                ..c.clone()
            }),
            Canvas::Transforms(c, lesson) => transforms::render(&TransformCanvas {
                matrix: lesson.animation(Reading::Points, step as usize).0,
                ..*c
            }),
            Canvas::Viewing(c, start) => {
                viewing::render_scene(&ViewCanvas {
                    lesson: camera_at(start, &c.lesson, step, self.last),
                    ..c.clone()
                })
                .0
            }
        };
        pixmap.ok_or_else(|| Error::Input("the canvas cannot be drawn at this size".to_owned()))
    }

    /// The size every frame has.
    fn frame_size(&self) -> UVec2 {
        match &self.canvas {
            Canvas::Lines(c) => c.size,
            Canvas::Circles(c, _) => c.size,
            Canvas::Triangle(c) => UVec2::new(TRACE_GRID.0, TRACE_GRID.1) * c.cell_px,
            Canvas::Transforms(c, _) => UVec2::new(c.width, c.height),
            Canvas::Viewing(c, _) => UVec2::new(c.width, c.height),
        }
    }
}

/// The view `step` of `last` along the move from `start` to `end`: each of `d`, the orbit and
/// the push along z in equal steps, exactly `start` at 0 and `end` at `last`.
pub fn camera_at(
    start: &ViewingLesson,
    end: &ViewingLesson,
    step: u64,
    last: u64,
) -> ViewingLesson {
    if step >= last {
        return end.clone();
    }
    let t = step as f64 / last as f64;
    let at = |a: f64, b: f64| a + (b - a) * t;
    ViewingLesson {
        d: at(start.d, end.d),
        yaw_deg: at(start.yaw_deg, end.yaw_deg),
        pitch_deg: at(start.pitch_deg, end.pitch_deg),
        scene_z: at(start.scene_z, end.scene_z),
        ..end.clone()
    }
}

fn run(canvas: Canvas, last: u64, shown: u64) -> Run {
    Run {
        canvas,
        last,
        shown: shown.min(last),
    }
}

/// What the Circles lesson's Fit shows: the whole circle when its cells can be at least 6
/// pixels, otherwise where stepping begins, `(0, R)` from the centre, at a readable size.
pub fn circle_view(center: IVec2, radius: i64, size: DVec2) -> GridView {
    if (2.0 * radius as f64 + 3.0) * 6.0 <= size.min_element() {
        let r = IVec2::splat(radius as i32);
        GridView::fit(center.saturating_sub(r), center.saturating_add(r), size)
    } else {
        GridView {
            center: (center.as_i64vec2() + I64Vec2::new(0, radius)).as_dvec2(),
            cell: 24.0,
        }
    }
}

/// A run's frames from one step to another, one frame a step.
#[derive(Clone, Debug)]
pub struct Animation {
    run: Run,
    steps: RangeInclusive<u64>,
}

impl Animation {
    /// The frames of `run` from step `from` to step `to` (`from ≤ to ≤` the last step), refused
    /// in one line past the work budget.
    pub fn new(run: Run, from: u64, to: u64) -> Result<Animation, Error> {
        if from > to || to > run.last {
            return Err(Error::Input(format!(
                "steps {from} to {to} are not a run of this setup, whose steps are 0 to {}",
                run.last
            )));
        }
        let size = run.frame_size();
        crate::budget::check_animation(to - from + 1, size.x, size.y)?;
        Ok(Animation {
            run,
            steps: from..=to,
        })
    }

    /// How many frames there are.
    pub fn frame_count(&self) -> u64 {
        self.steps.end() - self.steps.start() + 1
    }

    /// Frame `i` (from 0): the canvas at step `from + i`.
    pub fn frame(&self, i: u64) -> Result<Pixmap, Error> {
        self.run.render(self.steps.start() + i)
    }
}

/// The file format of an exported animation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// Animated PNG: every pixel as drawn.
    Apng,
    /// GIF: at most 256 colours a frame, reduced (NeuQuant) when a frame has more.
    Gif,
}

/// A `Write` whose bytes stay readable after the encoder that owns it is gone (neither encoder
/// gives its writer back).
#[derive(Clone, Default)]
struct Shared(Arc<Mutex<Vec<u8>>>);

impl Write for Shared {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        let mut bytes = self.0.lock().unwrap_or_else(PoisonError::into_inner);
        bytes.extend_from_slice(buf);
        Ok(buf.len())
    }

    fn flush(&mut self) -> std::io::Result<()> {
        Ok(())
    }
}

enum Encoder {
    Apng(png::Writer<Shared>),
    Gif(image::codecs::gif::GifEncoder<Shared>),
}

fn encode_error(e: impl std::fmt::Display) -> Error {
    Error::Input(format!("cannot encode the animation: {e}"))
}

/// An animation being encoded, one frame at a time.
pub struct Export {
    animation: Animation,
    encoder: Encoder,
    bytes: Shared,
    delay_ms: u16,
    next: u64,
}

impl Export {
    /// Starts encoding `animation` as `format`, each frame shown `delay_ms` milliseconds, looping.
    pub fn new(animation: Animation, format: Format, delay_ms: u16) -> Result<Export, Error> {
        let bytes = Shared::default();
        let size = animation.run.frame_size();
        let encoder = match format {
            Format::Apng => {
                let mut png = png::Encoder::new(bytes.clone(), size.x, size.y);
                png.set_color(png::ColorType::Rgba);
                png.set_depth(png::BitDepth::Eight);
                let frames = u32::try_from(animation.frame_count()).map_err(encode_error)?;
                png.set_animated(frames, 0).map_err(encode_error)?;
                png.set_frame_delay(delay_ms, 1000).map_err(encode_error)?;
                Encoder::Apng(png.write_header().map_err(encode_error)?)
            }
            Format::Gif => {
                let mut gif = image::codecs::gif::GifEncoder::new(bytes.clone());
                gif.set_repeat(image::codecs::gif::Repeat::Infinite)
                    .map_err(encode_error)?;
                Encoder::Gif(gif)
            }
        };
        Ok(Export {
            animation,
            encoder,
            bytes,
            delay_ms,
            next: 0,
        })
    }

    /// Frames encoded so far, and in all.
    pub fn progress(&self) -> (u64, u64) {
        (self.next, self.animation.frame_count())
    }

    /// Renders and encodes the next frame; `false` once every frame is encoded.
    pub fn step(&mut self) -> Result<bool, Error> {
        if self.next == self.animation.frame_count() {
            return Ok(false);
        }
        let pixmap = self.animation.frame(self.next)?;
        let rgba = crate::export::rgba8_from_pixmap(&pixmap)?;
        match &mut self.encoder {
            Encoder::Apng(png) => png.write_image_data(&rgba).map_err(encode_error)?,
            Encoder::Gif(gif) => {
                let image = image::RgbaImage::from_raw(pixmap.width(), pixmap.height(), rgba)
                    .ok_or_else(|| encode_error("a frame's size"))?;
                let delay = image::Delay::from_numer_denom_ms(u32::from(self.delay_ms), 1);
                gif.encode_frame(image::Frame::from_parts(image, 0, 0, delay))
                    .map_err(encode_error)?;
            }
        }
        self.next += 1;
        Ok(self.next < self.animation.frame_count())
    }

    /// The file's bytes, once every frame is encoded ([`Export::step`] returned `false`).
    pub fn finish(self) -> Result<Vec<u8>, Error> {
        if self.next < self.animation.frame_count() {
            return Err(encode_error(format!(
                "{} of {} frames are encoded",
                self.next,
                self.animation.frame_count()
            )));
        }
        match self.encoder {
            Encoder::Apng(png) => png.finish().map_err(encode_error)?,
            // The GIF's trailer is written as its encoder is dropped.
            Encoder::Gif(gif) => drop(gif),
        }
        let mut bytes = self.bytes.0.lock().unwrap_or_else(PoisonError::into_inner);
        Ok(std::mem::take(&mut *bytes))
    }

    /// Every frame of `animation`, encoded: [`Export`] run to the end.
    pub fn encode(animation: Animation, format: Format, delay_ms: u16) -> Result<Vec<u8>, Error> {
        let mut export = Export::new(animation, format, delay_ms)?;
        while export.step()? {}
        export.finish()
    }
}
