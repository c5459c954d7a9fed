//! The app as a static web page: eframe's web runner draws [`RasterlabApp`] into the page's
//! canvas (`index.html`, written by `scripts/web-build`). Everything computes in the student's
//! own tab; the page needs no server code.

use wasm_bindgen::JsCast;

use super::RasterlabApp;

/// The id of the page's canvas, as `web/index.html` names it.
const CANVAS_ID: &str = "rasterlab_canvas";
/// The id of the page's loading line, replaced by the app or by the reason it could not start.
const STATUS_ID: &str = "rasterlab_status";

/// Starts the app in the page; a page without the canvas, or a browser without WebGL, gets the
/// reason written where the loading line was. In the render worker (the same wasm, started by
/// `worker.js`) it serves render orders instead.
pub fn start() {
    // Warnings and errors reach the browser console, where the browser test looks for them.
    let _ = eframe::WebLogger::init(log::LevelFilter::Warn);
    if let Ok(scope) = js_sys::global().dyn_into::<web_sys::DedicatedWorkerGlobalScope>() {
        super::render_worker::serve(scope);
        return;
    }
    wasm_bindgen_futures::spawn_local(async {
        let status = status_line();
        let outcome = match canvas() {
            Ok(canvas) => eframe::WebRunner::new()
                .start(
                    lean_context(canvas),
                    eframe::WebOptions::default(),
                    Box::new(|cc| {
                        super::render_worker::start(&cc.egui_ctx);
                        Ok(Box::new(RasterlabApp::new(cc)))
                    }),
                )
                .await
                .map_err(|e| format!("{e:?}")),
            Err(message) => Err(message),
        };
        if let Some(status) = status {
            match outcome {
                Ok(()) => status.remove(),
                Err(message) => {
                    status.set_text_content(Some(&format!("rasterlab could not start: {message}")))
                }
            }
        }
    });
}

/// Whether the device's main pointer is a finger (a phone, a tablet; not a laptop that also has
/// a touch screen), asked of the browser once (see `widgets::hint::touch`).
pub fn finger_first() -> bool {
    static COARSE: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    *COARSE.get_or_init(|| {
        web_sys::window()
            .and_then(|w| w.match_media("(pointer: coarse)").ok().flatten())
            .is_some_and(|query| query.matches())
    })
}

/// `canvas` with its WebGL 2 context made first, without multisampling, without the depth
/// and stencil buffers egui never uses, and opaque; eframe's own request then gets this
/// context. A browser's default is 4× multisampling, which egui does not need (it smooths its
/// own edges, as the desktop app draws with none) and which a phone's GPU, or a browser drawing
/// WebGL on the CPU, pays for in every frame: there, frames came 1.5–1.8× as often without it.
/// The app paints every pixel opaque, so the page need not blend the canvas over itself.
fn lean_context(canvas: web_sys::HtmlCanvasElement) -> web_sys::HtmlCanvasElement {
    let options = js_sys::Object::new();
    for key in ["antialias", "depth", "stencil", "alpha"] {
        let _ = js_sys::Reflect::set(&options, &key.into(), &false.into());
    }
    // Without WebGL 2 eframe falls back to WebGL 1 with the browser's defaults.
    let _ = canvas.get_context_with_context_options("webgl2", &options);
    canvas
}

fn document() -> Option<web_sys::Document> {
    web_sys::window()?.document()
}

fn canvas() -> Result<web_sys::HtmlCanvasElement, String> {
    document()
        .and_then(|d| d.get_element_by_id(CANVAS_ID))
        .ok_or_else(|| format!("the page has no canvas with id '{CANVAS_ID}'"))?
        .dyn_into::<web_sys::HtmlCanvasElement>()
        .map_err(|_| format!("'{CANVAS_ID}' is not a canvas"))
}

fn status_line() -> Option<web_sys::Element> {
    document()?.get_element_by_id(STATUS_ID)
}
