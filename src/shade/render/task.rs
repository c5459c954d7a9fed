//! The render as a stepped [`Task`], and its builder: the first step compiles the plan and
//! prepares the triangles (or, reusing an earlier frame, only the lighting), the next ones
//! render bands of rows. Natively one step renders every row, in parallel bands; in a browser
//! tab a step renders rows a few at a time for about 4 ms. Slicing never changes a result: the
//! tests render every frame whole and in steps and compare.
//!
//! A lighting-only edit ([`redo`] says [`Redo::Reshade`]) re-shades from the last frame's
//! visibility buffer: no vertex is transformed and no triangle rasterized; the lighting is set
//! up again over the last frame's prepared triangles, and the pixels are a full render's. Each
//! view hands the render its shown one replaced ([`Rendering::recycling`]), whose buffers are
//! filled again instead of allocated.

use std::sync::Arc;
use std::time::Duration;

use tiny_skia::Pixmap;
use web_time::Instant;

use super::Render;
use super::bands::{Band, SeenRows, on_render_threads, rows_per_step, run_bands};
use super::buffers::Buffers;
use super::counters::Counters;
use super::front::Geometry;
use super::setup::Lighting;
use super::shade::{KeptRows, Pixels};
use super::visibility::Visibility;
use crate::error::Error;
use crate::scene::Scene;
use crate::shade::edit::{Redo, redo};
use crate::shade::lanes::{Factors, Lanes};
use crate::shade::mesh::MeshCache;
use crate::shade::plan::{Plan, Precision};
use crate::work::{Step, Task};

/// A render of a scene, built up from [`Rendering::new`] and run as a [`Task`] (the app's
/// jobs) or at once ([`Rendering::run`]). [`Render::elapsed`] is the time spent in its steps.
pub struct Rendering {
    /// What to render, until the first step.
    request: Option<Request>,
    frame: Option<Frame>,
    /// Rows per step: `None` renders rows until the step has taken [`STEP_TARGET`].
    fixed_rows: Option<usize>,
    /// Whether steps run on the renderer's threads and hand bands to them.
    parallel: bool,
    elapsed: Duration,
}

struct Request {
    scene: Scene,
    width: u32,
    height: u32,
    meshes: MeshCache,
    /// An earlier frame's visibility to re-shade from.
    reuse: Option<Arc<Visibility>>,
    /// A finished render whose buffers this one may fill again.
    spare: Option<Render>,
    precision: Precision,
    /// Whether to follow [`Plan::all_stages`] instead of the compiled plan.
    all_stages: bool,
    /// The earlier frame's light factors, when re-shading from it.
    factors: Option<Arc<LightFactors>>,
}

/// How long a step of [`Rendering`] renders rows for in a browser tab.
const STEP_TARGET: Duration = Duration::from_millis(4);
/// Rows rendered between two looks at the clock: at most a millisecond or two even on a
/// 1024-pixel-wide Phong frame in a browser.
const ROWS_PER_CHECK: usize = 8;

impl Rendering {
    /// The render of `scene` at `width × height` (each 1 to [`super::MAX_SIZE`]) following its
    /// compiled plan, nothing done yet.
    pub fn new(scene: Scene, width: u32, height: u32) -> Rendering {
        Rendering {
            request: Some(Request {
                scene,
                width,
                height,
                meshes: MeshCache::default(),
                reuse: None,
                spare: None,
                precision: Precision::default(),
                all_stages: false,
                factors: None,
            }),
            frame: None,
            fixed_rows: rows_per_step(height),
            parallel: true,
            elapsed: Duration::ZERO,
        }
    }

    /// Steps the render to its end on this thread's behalf.
    pub fn run(mut self) -> Result<Render, Error> {
        loop {
            if let Step::Done(result) = self.step() {
                return result;
            }
        }
    }

    /// The same render, `rows` rows (at least 1) per step.
    pub fn rows_per_step(mut self, rows: usize) -> Rendering {
        self.fixed_rows = Some(rows.max(1));
        self
    }

    /// The same render with every band on the calling thread: the same pixels, without handing
    /// bands to other threads. On a busy machine each hand-off waits for the scheduler
    /// (milliseconds, far more than a small frame), so the Cost of accuracy lesson times this
    /// to compare the shading methods themselves.
    pub fn on_this_thread(mut self) -> Rendering {
        self.parallel = false;
        self
    }

    /// The same render taking its meshes from `meshes` (and leaving the ones it builds there).
    pub fn with_meshes(mut self, meshes: &MeshCache) -> Rendering {
        if let Some(r) = &mut self.request {
            r.meshes = meshes.clone();
        }
        self
    }

    /// The same render filling `spare`'s buffers again (when it has this size and no other
    /// render shares its visibility buffer) instead of allocating new ones: pass the render
    /// this one replaces.
    pub fn recycling(mut self, spare: Render) -> Rendering {
        if let Some(r) = &mut self.request {
            r.spare = Some(spare);
        }
        self
    }

    /// The same render lighting its pixels with `precision` (by default
    /// [`Precision::Lanes`]; [`Precision::Reference`] is what the lanes are measured against).
    pub fn precision(mut self, precision: Precision) -> Rendering {
        if let Some(r) = &mut self.request {
            r.precision = precision;
        }
        self
    }

    /// The same picture with nothing skipped that the picture does not rule out (see
    /// [`Plan::all_stages`]): bit-identical to the compiled plan's, and slower.
    pub fn all_stages(mut self) -> Rendering {
        if let Some(r) = &mut self.request {
            r.all_stages = true;
        }
        self
    }

    /// The same render re-shaded from `last`'s visibility buffer when only the lighting
    /// changed since `last` ([`redo`]) and the size is the same; rendered in full otherwise.
    /// Either way the pixels are a full render's.
    pub fn reusing(mut self, last: &Render) -> Rendering {
        if let Some(r) = &mut self.request
            && let Some(visibility) = &last.visibility
            && visibility.size() == (r.width, r.height)
            && redo(&last.scene, &r.scene) == Redo::Reshade
        {
            r.reuse = Some(Arc::clone(visibility));
            r.factors = last.factors.clone();
        }
        self
    }

    /// [`Task::step`], on whichever thread it is called.
    fn advance(&mut self) -> Step<Result<Render, Error>> {
        let start = Instant::now();
        if let Some(request) = self.request.take() {
            match Frame::new(request) {
                Ok(frame) => self.frame = Some(frame),
                Err(e) => return Step::Done(Err(e)),
            }
            self.elapsed += start.elapsed();
            return Step::Pending(0.0);
        }
        let Some(frame) = &mut self.frame else {
            // A finished task is not stepped again (see `Task`).
            return Step::Pending(1.0);
        };
        let done = match self.fixed_rows {
            Some(rows) => frame.rows(rows, self.parallel),
            // A few rows at a time until the step's time is up: a row's cost varies too much
            // (background above a sphere, then the sphere) to predict a band's from the last.
            None => loop {
                let done = frame.rows(ROWS_PER_CHECK, self.parallel);
                if done || start.elapsed() >= STEP_TARGET {
                    break done;
                }
            },
        };
        self.elapsed += start.elapsed();
        if done {
            match self.frame.take() {
                Some(frame) => Step::Done(Ok(frame.finish(self.elapsed))),
                None => Step::Pending(1.0),
            }
        } else {
            Step::Pending(frame.next_row as f32 / frame.height() as f32)
        }
    }
}

impl Task for Rendering {
    type Output = Result<Render, Error>;

    fn step(&mut self) -> Step<Result<Render, Error>> {
        if self.parallel {
            on_render_threads(|| self.advance())
        } else {
            self.advance()
        }
    }
}

/// The visibility buffer of a render in progress: made by it, or an earlier frame's, reused.
/// A band borrows its rows as [`SeenRows`].
enum Seen {
    Made(Box<Visibility>),
    Reused(Arc<Visibility>),
}

/// The light factors a Phong re-shade keeps of every pixel, and the lanes that lit them.
#[derive(Debug)]
pub struct LightFactors {
    lanes: Vec<Option<Lanes>>,
    /// Row-major, [`Lighting::factor_count`] a pixel (the background's unused).
    factors: Vec<Factors>,
}

/// The most light factors a re-shade keeps (48 MiB): beyond, every edit lights in full.
const MAX_FACTORS: usize = 4 << 20;

/// A re-shade's light factors: none, made by this frame, or the last re-shade's, reused. A
/// band borrows its rows as [`KeptRows`].
enum Kept {
    Unused,
    Made(Vec<Factors>),
    Reused(Arc<LightFactors>),
}

/// A render in progress: the geometry, the lighting and the rows done so far.
struct Frame {
    seen: Seen,
    lighting: Lighting,
    scene: Scene,
    plan: Plan,
    pixmap: Pixmap,
    overflow: Vec<bool>,
    counters: Counters,
    next_row: usize,
    kept: Kept,
}

impl Frame {
    fn new(request: Request) -> Result<Frame, Error> {
        let Request {
            scene,
            width,
            height,
            meshes,
            reuse,
            spare,
            precision,
            all_stages,
            factors,
        } = request;
        let plan = if all_stages {
            Plan::all_stages(&scene)
        } else {
            Plan::compile(&scene).with_precision(precision)
        };
        match reuse {
            Some(visibility) => Frame::reshade(scene, plan, visibility, spare, factors),
            None => Frame::full(scene, width, height, plan, &meshes, spare),
        }
    }

    fn full(
        scene: Scene,
        width: u32,
        height: u32,
        plan: Plan,
        meshes: &MeshCache,
        spare: Option<Render>,
    ) -> Result<Frame, Error> {
        let geometry = Geometry::new(&scene, width, height, &plan, meshes)?;
        let lighting = Lighting::new(&scene, &geometry, &plan)?;
        let plan = lighting.honest(plan);
        let mut counters = geometry.counters;
        counters.add(&lighting.counters);
        let buffers = Buffers::new(width, height, spare, Some(geometry.depth_test))?;
        let visibility = Visibility {
            geometry,
            runs: buffers.runs,
            seen: buffers.seen,
            depth: buffers.depth,
        };
        Ok(Frame {
            seen: Seen::Made(Box::new(visibility)),
            lighting,
            scene,
            plan,
            pixmap: buffers.pixmap,
            overflow: buffers.overflow,
            counters,
            next_row: 0,
            kept: Kept::Unused,
        })
    }

    fn reshade(
        scene: Scene,
        plan: Plan,
        visibility: Arc<Visibility>,
        spare: Option<Render>,
        last: Option<Arc<LightFactors>>,
    ) -> Result<Frame, Error> {
        let lighting = Lighting::new(&scene, &visibility.geometry, &plan)?;
        let plan = lighting.honest(plan);
        let counters = lighting.counters;
        let (width, height) = visibility.size();
        let count = width as usize * height as usize * lighting.factor_count;
        // The replaced frame's factors, when nothing else holds them: filled again, not made.
        let mut spare = spare;
        let recycled = spare
            .as_mut()
            .and_then(|r| r.factors.take())
            .and_then(|f| Arc::try_unwrap(f).ok())
            .map(|f| f.factors)
            .filter(|f| f.len() == count);
        let buffers = Buffers::new(width, height, spare, None)?;
        let kept = match last {
            _ if !lighting.in_lanes() || count == 0 || count > MAX_FACTORS => Kept::Unused,
            Some(last) if last.factors.len() == count && lighting.same_factors(&last.lanes) => {
                Kept::Reused(last)
            }
            // Every covered pixel's factors are written before they are read.
            _ => Kept::Made(recycled.unwrap_or_else(|| vec![Factors::default(); count])),
        };
        Ok(Frame {
            seen: Seen::Reused(visibility),
            lighting,
            scene,
            plan,
            pixmap: buffers.pixmap,
            overflow: buffers.overflow,
            counters,
            next_row: 0,
            kept,
        })
    }

    fn height(&self) -> usize {
        self.pixmap.height() as usize
    }

    /// Renders up to `rows` more rows, handing bands to other threads when `parallel`; true
    /// when every row is done.
    fn rows(&mut self, rows: usize, parallel: bool) -> bool {
        let (w, h) = (self.pixmap.width() as usize, self.height());
        let (y0, y1) = (self.next_row, (self.next_row + rows).min(h));
        let pixels = Pixels {
            y0,
            rgba: &mut self.pixmap.data_mut()[y0 * w * 4..y1 * w * 4],
            overflow: &mut self.overflow[y0 * w..y1 * w],
        };
        let per_row = w * self.lighting.factor_count;
        let kept = match &mut self.kept {
            Kept::Unused => KeptRows::Unused,
            Kept::Made(f) => KeptRows::Made(&mut f[y0 * per_row..y1 * per_row]),
            Kept::Reused(f) => KeptRows::Reused(&f.factors[y0 * per_row..y1 * per_row]),
        };
        let range = y0 * w..y1 * w;
        let (geometry, seen) = match &mut self.seen {
            Seen::Made(v) => {
                let Visibility {
                    geometry,
                    runs,
                    seen,
                    depth,
                } = &mut **v;
                let seen = SeenRows::Made(
                    &mut runs[y0..y1],
                    seen.get_mut(range.clone()).unwrap_or_default(),
                    depth.get_mut(range).unwrap_or_default(),
                );
                (&*geometry, seen)
            }
            Seen::Reused(v) => (&v.geometry, SeenRows::Reused(&v.runs[y0..y1])),
        };
        let band = Band { pixels, seen, kept };
        let counters = run_bands(geometry, &self.lighting, band, parallel);
        self.counters.add(&counters);
        self.next_row = y1;
        y1 == h
    }

    fn finish(self, elapsed: Duration) -> Render {
        let (visibility, reshaded) = match self.seen {
            Seen::Made(v) => (Arc::new(*v), false),
            Seen::Reused(v) => (v, true),
        };
        let factors = match self.kept {
            Kept::Unused => None,
            Kept::Made(factors) => Some(Arc::new(LightFactors {
                lanes: self.lighting.lanes.clone(),
                factors,
            })),
            Kept::Reused(last) => Some(last),
        };
        Render {
            pixmap: self.pixmap,
            scene: self.scene,
            plan: self.plan,
            counters: self.counters,
            reshaded,
            overflow: self.overflow,
            visibility: Some(visibility),
            factors,
            elapsed,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::preset;
    use crate::shade::render::render;

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(12))]
        #[test]
        fn a_render_in_bands_of_any_height_is_the_same_render(
            rows in 1usize..40,
            which in 0usize..3,
            width in 1u32..60,
            height in 1u32..50,
        ) {
            let name = ["phong_sphere", "gouraud_misses", "mach_bands"][which];
            let Some(scene) = preset(name) else {
                return Err(proptest::test_runner::TestCaseError::fail(format!("no preset {name}")));
            };
            let whole = render(&scene, width, height).unwrap();
            let mut task = Rendering::new(scene, width, height).rows_per_step(rows);
            let mut steps = 0;
            let banded = crate::work::run(&mut task, |_| {
                steps += 1;
                true
            });
            let banded = banded.unwrap().unwrap();
            proptest::prop_assert_eq!(banded.pixmap.data(), whole.pixmap.data());
            proptest::prop_assert_eq!(&banded.overflow, &whole.overflow);
            proptest::prop_assert_eq!(banded.counters, whole.counters);
            proptest::prop_assert_eq!(steps, (height as usize).div_ceil(rows));
        }
    }

    #[test]
    fn a_refused_scene_ends_the_task_with_its_message() {
        let mut scene = preset("phong_sphere").unwrap();
        scene.gamma = -1.0;
        let mut task = Rendering::new(scene.clone(), 8, 8);
        let outcome = crate::work::run(&mut task, |_| true).unwrap();
        assert_eq!(
            outcome.map(|_| ()).unwrap_err().to_string(),
            render(&scene, 8, 8).map(|_| ()).unwrap_err().to_string()
        );
    }
}
