//! A scene preview rendered beside the UI, as a [`Job`] (natively on the render thread), or in
//! a browser tab in the render worker (`app::render_worker`; until it is ready, or if it
//! stopped, as a job in ticks between frames). The newest request wins: while one render
//! runs, requests are not queued; when it finishes, the frame it wakes asks for the scene as it
//! is then. Dragging a slider never queues stale frames, and the UI always shows the last
//! finished image.
//!
//! A lighting-only edit (see [`crate::shade::edit::redo`]) re-shades from the shown render's
//! visibility buffer instead of rendering in full, and every render takes its meshes from the
//! view's [`MeshCache`], so a mesh is built once per shape and tessellation, not per frame.

use std::time::Duration;

use egui::{Color32, ColorImage, TextureHandle};

use crate::app::job::{Job, Poll};
use crate::app::preview::{fill, image};
use crate::scene::Scene;
use crate::shade::mesh::MeshCache;
use crate::shade::render::{Render, Rendering};
use crate::work::map;

/// How long a render must have taken for the next to be waited for, and the wait: a third of
/// a frame at 30 frames a second.
const QUICK: Duration = Duration::from_millis(10);

/// How often a picture should come while the camera is dragged: ten a second, with room for
/// the frames between.
const DRAG_PICTURE: Duration = Duration::from_millis(60);

/// The smallest share of each side a picture rendered during a drag keeps.
const DRAG_LEAST_SCALE: f64 = 0.25;

/// [`SceneView::dragging_size`] for pictures that take `per_pixel` seconds a pixel.
fn drag_size(per_pixel: f64, width: u32, height: u32) -> (u32, u32) {
    let full = per_pixel * f64::from(width) * f64::from(height);
    // A time that is not a number says nothing: the full size.
    if full.is_nan() || full <= DRAG_PICTURE.as_secs_f64() {
        return (width, height);
    }
    let scale = (DRAG_PICTURE.as_secs_f64() / full)
        .sqrt()
        .max(DRAG_LEAST_SCALE);
    let side = |n: u32| ((f64::from(n) * scale).round() as u32).max(1);
    (side(width), side(height))
}

/// What one render is made from.
type Request = (Scene, u32, u32);

/// A finished render and its textures.
pub struct Shown {
    /// The scene and size it shows.
    pub request: Request,
    /// The picture.
    pub texture: TextureHandle,
    /// Where the sum of the lighting terms exceeded 1 before the overflow rule, as a
    /// translucent overlay (`None` when nothing overflowed).
    pub overflow: Option<TextureHandle>,
    /// The plan, counters and time of the render.
    pub render: Render,
    /// What the picture cost in time that grows with its pixels: the render's own, and the
    /// UI's taking it in (in a tab, reading it from the render worker's message too).
    cost: Duration,
}

/// A render in the background; its error as text.
type RenderJob = Job<Result<Render, String>>;

/// Where a render under way is made.
enum Making {
    /// Beside the UI on this side (the render thread, or ticks between a tab's frames).
    Here(RenderJob),
    /// In the browser's render worker.
    #[cfg(target_arch = "wasm32")]
    Worker(super::render_worker::Ticket),
}

/// One preview's renders.
pub struct SceneView {
    name: &'static str,
    /// The render under way, what it renders, and when it was asked for.
    job: Option<(Making, Request, web_time::SystemTime)>,
    /// The request that failed last, so a refused scene is not rendered again every frame.
    failed: Option<Request>,
    /// The last finished render, if any.
    pub shown: Option<Shown>,
    /// Why the last render failed (the scene is refused), if it did.
    pub error: Option<String>,
    /// The meshes of this view's renders, shared with the lesson's other views.
    meshes: MeshCache,
    /// The render the shown one replaced, whose buffers the next render fills again; dropped
    /// as soon as a frame asks for nothing new.
    spare: Option<Render>,
}

impl SceneView {
    /// An empty view; `name` labels its textures, and its renders take their meshes from
    /// `meshes` (one cache per lesson: the Shading lesson's Gouraud and Phong previews draw the
    /// same smooth mesh, built once).
    pub fn new(name: &'static str, meshes: &MeshCache) -> SceneView {
        SceneView {
            name,
            job: None,
            failed: None,
            shown: None,
            error: None,
            meshes: meshes.clone(),
            spare: None,
        }
    }

    /// Asks for `scene` at `width × height`; call every frame. Collects a finished render and
    /// starts the next one if the request changed.
    ///
    /// When the last render took at most [`QUICK`], the next is waited for that long: a
    /// re-shade during a drag then lands in the frame of the input that asked for it, instead
    /// of one frame later. A slower render finishes in the background as before.
    pub fn request(&mut self, ctx: &egui::Context, scene: &Scene, width: u32, height: u32) {
        let wanted = (scene.clone(), width, height);
        self.collect(ctx, Duration::ZERO);
        let current = self.shown.as_ref().is_some_and(|s| s.request == wanted)
            || self.failed.as_ref() == Some(&wanted);
        if current {
            // Nothing to render: the spare frame's buffers are only worth their memory while
            // renders follow one another (a drag).
            self.spare = None;
            #[cfg(target_arch = "wasm32")]
            super::render_worker::rest(self.name);
        }
        if current || self.job.is_some() {
            return;
        }
        let request = wanted;
        #[cfg(target_arch = "wasm32")]
        if let Some(ticket) = super::render_worker::send(self.name, &request) {
            let asked = web_time::SystemTime::now();
            self.job = Some((Making::Worker(ticket), request, asked));
            return;
        }
        let (scene, w, h) = request.clone();
        let mut rendering = Rendering::new(scene, w, h).with_meshes(&self.meshes);
        let mut quick = false;
        if let Some(shown) = &self.shown {
            rendering = rendering.reusing(&shown.render);
            quick = shown.render.elapsed <= QUICK;
        }
        if let Some(spare) = self.spare.take() {
            rendering = rendering.recycling(spare);
        }
        let rendering = map(rendering, |r| r.map_err(|e| e.to_string()));
        let job = Job::start_render(ctx, "Rendering…", rendering);
        self.job = Some((Making::Here(job), request, web_time::SystemTime::now()));
        if quick {
            self.collect(ctx, QUICK);
        }
    }

    /// The size to render at while the camera is dragged, for a canvas of `width × height`:
    /// the canvas's own where the last picture's cost per pixel (its render and its taking in)
    /// says it comes within
    /// [`DRAG_PICTURE`] (the desktop), else fewer pixels in the same shape, down to a quarter
    /// of each side (a slow tab, a phone), shown stretched over the canvas until the drag ends
    /// and the full picture follows.
    pub fn dragging_size(&self, width: u32, height: u32) -> (u32, u32) {
        let Some(shown) = &self.shown else {
            return (width, height);
        };
        let (_, w, h) = shown.request;
        let per_pixel = shown.cost.as_secs_f64() / (f64::from(w) * f64::from(h)).max(1.0);
        drag_size(per_pixel, width, height)
    }

    /// Takes the render under way if it has finished, waiting up to `wait` for it.
    fn collect(&mut self, ctx: &egui::Context, wait: Duration) {
        if let Some((making, request, asked)) = &mut self.job {
            // From here on the UI's time goes into the picture's cost.
            let (poll, taking) = match making {
                Making::Here(job) => (job.poll_within(wait), web_time::Instant::now()),
                #[cfg(target_arch = "wasm32")]
                Making::Worker(ticket) => {
                    let taking = web_time::Instant::now();
                    (ticket.poll(&request.0), taking)
                }
            };
            match poll {
                Poll::Running(_) => {}
                Poll::Done(Ok(render)) => {
                    super::trace::rendered(self.name, &render, *asked);
                    let request = request.clone();
                    let old = self.shown.take();
                    let (textures, spare) = match old {
                        Some(old) => ((Some(old.texture), old.overflow), Some(old.render)),
                        None => ((None, None), None),
                    };
                    self.shown = Some(self.upload(ctx, request, render, taking, textures));
                    self.spare = spare;
                    self.error = None;
                    self.job = None;
                }
                Poll::Done(Err(message)) => {
                    self.error = Some(message);
                    self.failed = Some(request.clone());
                    self.job = None;
                }
                Poll::Failed(message) => {
                    self.error = Some(format!("The render failed: {message}"));
                    self.failed = Some(request.clone());
                    self.job = None;
                }
                Poll::Stopped => self.job = None,
            }
        }
    }

    /// Stops the render under way, for a scene that was replaced (a reset, a link, a preset, a
    /// file): nothing keeps computing a picture nobody will see. The shown picture stays.
    pub fn cancel(&mut self) {
        // A dropped job stops at its next step.
        self.job = None;
        self.spare = None;
    }

    /// Whether a render is under way.
    pub fn busy(&self) -> bool {
        self.job.is_some()
    }

    /// The textures of `render`, filling the last picture's `old` textures again when they
    /// have its size (a drag re-uploads the pixels instead of making new textures).
    fn upload(
        &self,
        ctx: &egui::Context,
        request: Request,
        render: Render,
        taking: web_time::Instant,
        old: (Option<TextureHandle>, Option<TextureHandle>),
    ) -> Shown {
        let picture = image(&render.pixmap);
        let size = picture.size;
        let texture = fill(ctx, old.0, self.name, picture);
        let overflow = render.overflow.iter().any(|&o| o).then(|| {
            let pixels = render
                .overflow
                .iter()
                .map(|&o| {
                    if o {
                        Color32::from_rgba_unmultiplied(0xff, 0x00, 0xff, 0x90)
                    } else {
                        Color32::TRANSPARENT
                    }
                })
                .collect();
            fill(
                ctx,
                old.1,
                &format!("{}-overflow", self.name),
                ColorImage::new(size, pixels),
            )
        });
        Shown {
            request,
            texture,
            overflow,
            cost: render.elapsed + taking.elapsed(),
            render,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_views_of_a_lesson_share_its_meshes() {
        let meshes = MeshCache::default();
        let views = [SceneView::new("a", &meshes), SceneView::new("b", &meshes)];
        assert!(views.iter().all(|v| v.meshes.is_shared_with(&meshes)));
        assert!(
            !SceneView::new("c", &MeshCache::default())
                .meshes
                .is_shared_with(&meshes)
        );
    }
}
