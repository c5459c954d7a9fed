//! The browser's render worker: a second instance of the app's wasm in a dedicated worker
//! (`web/worker.js`), so that a scene preview renders on a thread of its own while the page's
//! thread draws the UI, as the desktop's render thread does. The two share no memory (that
//! would need COOP/COEP headers a static host may not send): an order goes there as text and
//! the picture comes back as a [`Parcel`], its bytes transferred, not copied.
//!
//! The page starts the worker with the app and hands it its own compiled module, so nothing is
//! downloaded or compiled twice; orders sent while it starts wait in `worker.js`. If it cannot
//! start, its orders are handed back and renders run on the page's thread in ticks between
//! frames ([`crate::app::job`]), as they do in a browser without module workers. If it stops
//! later (a panic ends a wasm instance), the render it held ends with one line and the next
//! ones run on the page.
//!
//! Before its first order the worker renders a small sphere and throws the picture away
//! ([`warm_up`]), so that the first picture a student asks for runs in optimised code rather
//! than V8's baseline code, and finds the sphere's mesh built.
//!
//! The worker keeps each view's last two renders: the last, for the next lighting-only edit
//! to re-shade from its visibility buffer, and the one before, whose buffers the next render
//! fills again while renders follow one another (a drag); once the view asks for nothing new,
//! the page tells the worker to let that one go ([`rest`]). The page's copy of a picture has
//! no buffers; its probe rasterizes one row.

use std::cell::{Cell, RefCell};
use std::collections::{HashMap, HashSet};
use std::rc::Rc;

use js_sys::{Array, Object, Reflect, Uint8Array};
use wasm_bindgen::JsCast;
use wasm_bindgen::prelude::*;
use web_sys::{DedicatedWorkerGlobalScope, MessageEvent, Worker, WorkerOptions, WorkerType};

use crate::app::job::Poll;
use crate::scene::Scene;
use crate::shade::mesh::MeshCache;
use crate::shade::render::parcel::{Order, Parcel};
use crate::shade::render::{Render, Rendering};

/// The worker's script, beside `index.html`.
const SCRIPT: &str = "worker.js";

/// The side of [`warm_up`]'s picture.
const WARM_UP_SIDE: u32 = 256;

/// What the worker says once it can take orders.
const READY: &str = "ready";

/// One view's renders in the worker.
#[derive(Default)]
struct Kept {
    last: Option<Render>,
    spare: Option<Render>,
}

/// In the worker: takes orders until the worker is closed. `main` calls this instead of
/// starting the app when it runs in a worker.
pub fn serve(scope: DedicatedWorkerGlobalScope) {
    let views = RefCell::new(HashMap::<String, Kept>::new());
    // One cache for every view and the warm-up: the first picture of a sphere finds the mesh
    // the warm-up built.
    let meshes = MeshCache::default();
    let shared = meshes.clone();
    let replies = scope.clone();
    let on_order = Closure::<dyn FnMut(MessageEvent)>::new(move |event: MessageEvent| {
        let data = event.data();
        let field = |name: &str| Reflect::get(&data, &name.into()).unwrap_or(JsValue::UNDEFINED);
        if let Some(view) = field("rest").as_string() {
            if let Some(kept) = views.borrow_mut().get_mut(&view) {
                kept.spare = None;
            }
            return;
        }
        let id = field("id");
        let view = field("view").as_string().unwrap_or_default();
        let order = field("order").as_string().unwrap_or_default();
        let parcel = make(views.borrow_mut().entry(view).or_default(), &shared, &order);
        let pixels = Uint8Array::from(&parcel.pixels[..]);
        let overflow = Uint8Array::from(&parcel.overflow[..]);
        let reply = Object::new();
        for (name, value) in [
            ("id", id),
            ("header", parcel.header.into()),
            ("pixels", pixels.clone().into()),
            ("overflow", overflow.clone().into()),
        ] {
            let _ = Reflect::set(&reply, &name.into(), &value);
        }
        let transfer = Array::of2(&pixels.buffer(), &overflow.buffer());
        let _ = replies.post_message_with_transfer(&reply, &transfer);
    });
    scope.set_onmessage(Some(on_order.as_ref().unchecked_ref()));
    on_order.forget();
    warm_up(&meshes);
    let _ = scope.post_message(&READY.into());
}

/// Renders a small sphere once and throws it away. A module's first render runs largely in
/// V8's baseline code, before its optimising tier has compiled the renderer's loops; after
/// this, the first picture a student asks for runs in the optimised code.
fn warm_up(meshes: &MeshCache) {
    if let Some(scene) = crate::scene::preset("phong_sphere") {
        let _ = Rendering::new(scene, WARM_UP_SIDE, WARM_UP_SIDE)
            .with_meshes(meshes)
            .run();
    }
}

/// Renders `order` for a view, re-shading from its last render where the edit allows.
fn make(kept: &mut Kept, meshes: &MeshCache, order: &str) -> Parcel {
    let order = match Order::from_text(order) {
        Ok(order) => order,
        Err(e) => return Parcel::refused(&e.to_string()),
    };
    let mut rendering = Rendering::new(order.scene, order.width, order.height).with_meshes(meshes);
    if let Some(last) = &kept.last {
        rendering = rendering.reusing(last);
    }
    if let Some(spare) = kept.spare.take() {
        rendering = rendering.recycling(spare);
    }
    match rendering.run() {
        Ok(render) => {
            let parcel = Parcel::of(&render);
            kept.spare = kept.last.replace(render);
            parcel
        }
        Err(e) => Parcel::refused(&e.to_string()),
    }
}

/// On the page: the worker and what it has sent.
struct Page {
    worker: Worker,
    /// Whether the worker has said it is ready.
    ready: Cell<bool>,
    /// Why the worker stopped, once it has.
    stopped: RefCell<Option<String>>,
    /// The orders whose parcels are still wanted, each with the message it arrived in once it
    /// has (read into the app's memory when collected, in the frame that shows it).
    orders: RefCell<HashMap<u64, Option<JsValue>>>,
    next_id: Cell<u64>,
    /// The views told to rest since their last order.
    resting: RefCell<HashSet<String>>,
}

thread_local! {
    static PAGE: RefCell<Option<Rc<Page>>> = const { RefCell::new(None) };
}

/// Starts the worker, once; `ctx` is woken when it is ready and when a picture arrives. A
/// browser that cannot start it keeps rendering on the page's thread.
pub fn start(ctx: &egui::Context) {
    if PAGE.with_borrow(Option::is_some) {
        return;
    }
    let options = WorkerOptions::new();
    options.set_type(WorkerType::Module);
    let Ok(worker) = Worker::new_with_options(SCRIPT, &options) else {
        log::warn!("the render worker could not start: renders run on the page's thread");
        return;
    };
    let page = Rc::new(Page {
        worker,
        ready: Cell::new(false),
        stopped: RefCell::new(None),
        orders: RefCell::default(),
        next_id: Cell::new(0),
        resting: RefCell::default(),
    });
    let (on_page, woken) = (Rc::clone(&page), ctx.clone());
    let on_reply = Closure::<dyn FnMut(MessageEvent)>::new(move |event: MessageEvent| {
        receive(&on_page, &event.data());
        woken.request_repaint();
    });
    let (on_page, woken) = (Rc::clone(&page), ctx.clone());
    // An `ErrorEvent` when the worker threw; a plain event when its script did not load.
    let on_error = Closure::<dyn FnMut(web_sys::Event)>::new(move |e: web_sys::Event| {
        let said = Reflect::get(&e, &"message".into())
            .ok()
            .and_then(|m| m.as_string());
        let message = format!(
            "the render worker stopped: {}",
            said.unwrap_or_else(|| "its script did not load".into())
        );
        log::warn!("{message}; renders run on the page's thread");
        *on_page.stopped.borrow_mut() = Some(message);
        woken.request_repaint();
    });
    page.worker
        .set_onmessage(Some(on_reply.as_ref().unchecked_ref()));
    page.worker
        .set_onerror(Some(on_error.as_ref().unchecked_ref()));
    on_reply.forget();
    on_error.forget();
    // The page's own compiled module: the worker instantiates it without fetching anything.
    if page.worker.post_message(&wasm_bindgen::module()).is_err() {
        log::warn!("the render worker could not be given the module");
        return;
    }
    PAGE.with_borrow_mut(|p| *p = Some(page));
}

/// A message from the worker: that it is ready, or a parcel.
fn receive(page: &Page, data: &JsValue) {
    if data.as_string().as_deref() == Some(READY) {
        page.ready.set(true);
        return;
    }
    let field = |name: &str| Reflect::get(data, &name.into()).unwrap_or(JsValue::UNDEFINED);
    let Some(id) = field("id").as_f64().map(|id| id as u64) else {
        return;
    };
    if let Some(slot) = page.orders.borrow_mut().get_mut(&id) {
        *slot = Some(data.clone());
    }
}

/// The parcel a message from the worker holds.
fn parcel(data: &JsValue) -> Parcel {
    let field = |name: &str| Reflect::get(data, &name.into()).unwrap_or(JsValue::UNDEFINED);
    let bytes = |name: &str| {
        field(name)
            .dyn_into::<Uint8Array>()
            .map(|a| a.to_vec())
            .unwrap_or_default()
    };
    Parcel {
        header: field("header").as_string().unwrap_or_default(),
        pixels: bytes("pixels"),
        overflow: bytes("overflow"),
    }
}

/// A render sent to the worker. Dropped, its picture is not wanted any more.
pub struct Ticket {
    id: u64,
    page: Rc<Page>,
}

impl Ticket {
    /// Where the render of `scene` stands: done once it has arrived (`Err` with the worker's
    /// line when it refused the scene), failed when the worker stopped while it held it, and
    /// stopped, to be asked for again on the page, when the worker never started.
    pub fn poll(&self, scene: &Scene) -> Poll<Result<Render, String>> {
        let arrived = self
            .page
            .orders
            .borrow_mut()
            .get_mut(&self.id)
            .and_then(Option::take);
        if let Some(data) = arrived {
            return Poll::Done(parcel(&data).open(scene.clone()));
        }
        match self.page.stopped.borrow().clone() {
            None => Poll::Running(0.0),
            Some(message) if self.page.ready.get() => Poll::Failed(message),
            Some(_) => Poll::Stopped,
        }
    }
}

impl Drop for Ticket {
    fn drop(&mut self) {
        self.page.orders.borrow_mut().remove(&self.id);
    }
}

/// Sends the render of `scene` at `width × height` for the view `view` to the worker; `None`
/// when there is no worker or it stopped (the caller renders on the page's thread).
pub fn send(view: &str, (scene, width, height): &(Scene, u32, u32)) -> Option<Ticket> {
    let page = PAGE.with_borrow(|p| p.clone())?;
    if page.stopped.borrow().is_some() {
        return None;
    }
    let order = Order {
        scene: scene.clone(),
        width: *width,
        height: *height,
    }
    .to_text();
    let id = page.next_id.get();
    page.next_id.set(id + 1);
    let message = Object::new();
    for (name, value) in [
        ("id", JsValue::from_f64(id as f64)),
        ("view", view.into()),
        ("order", order.into()),
    ] {
        let _ = Reflect::set(&message, &name.into(), &value);
    }
    page.worker.post_message(&message).ok()?;
    page.orders.borrow_mut().insert(id, None);
    page.resting.borrow_mut().remove(view);
    Some(Ticket { id, page })
}

/// Tells the worker that the view `view` asks for nothing new, once until its next order: the
/// buffers it kept for the next render of a drag are let go.
pub fn rest(view: &str) {
    let Some(page) = PAGE.with_borrow(|p| p.clone()) else {
        return;
    };
    if !page.resting.borrow_mut().insert(view.to_owned()) {
        return;
    }
    let message = Object::new();
    let _ = Reflect::set(&message, &"rest".into(), &view.into());
    let _ = page.worker.post_message(&message);
}
