//! Diagnostic lines for the budget scripts (`scripts/app-budget`, `scripts/web-budget`), which
//! read what the app did without reading its pixels. Natively they go to the file named by
//! `RASTERLAB_FRAME_LOG` (nothing is written without it); in a browser, to the page's function
//! `rasterlabTrace` where a test harness defined one (nothing is written without it: a console
//! line costs the page a message to the browser, and more with developer tools attached).

#[cfg(not(target_arch = "wasm32"))]
use std::io::Write as _;

use crate::shade::render::Render;

/// The frame log, opened on first use when `RASTERLAB_FRAME_LOG` names a file.
#[cfg(not(target_arch = "wasm32"))]
fn log() -> Option<&'static std::sync::Mutex<std::fs::File>> {
    static LOG: std::sync::OnceLock<Option<std::sync::Mutex<std::fs::File>>> =
        std::sync::OnceLock::new();
    LOG.get_or_init(|| {
        let path = std::env::var_os("RASTERLAB_FRAME_LOG")?;
        std::fs::File::create(path).ok().map(std::sync::Mutex::new)
    })
    .as_ref()
}

#[cfg(not(target_arch = "wasm32"))]
fn write(line: std::fmt::Arguments) {
    if let Some(file) = log()
        && let Ok(mut file) = file.lock()
    {
        // A failed write only loses a diagnostic line.
        let _ = writeln!(file, "{line}");
    }
}

/// `t` in milliseconds since the Unix epoch, as `date +%s%3N` prints them.
#[cfg(not(target_arch = "wasm32"))]
fn unix_ms(t: web_time::SystemTime) -> u128 {
    t.duration_since(web_time::UNIX_EPOCH)
        .map_or(0, |d| d.as_millis())
}

/// Records that frame `n` was drawn: `frame N UNIX_MS UPDATE_MS`, when the app's own code for
/// the frame ended and how long it took (first-frame time after launch, repaints while idle,
/// and how much of a frame is the app's against the painting after it).
#[cfg_attr(target_arch = "wasm32", allow(unused_variables))]
pub fn frame(n: u64, update: web_time::Duration) {
    #[cfg(not(target_arch = "wasm32"))]
    write(format_args!(
        "frame {n} {} {:.3}",
        unix_ms(web_time::SystemTime::now()),
        update.as_secs_f64() * 1e3
    ));
}

/// Records the notice a link left under the menu: `notice TEXT` (the browser test reads what a
/// link could not open without reading the pixels of its text).
pub fn notice(text: &str) {
    #[cfg(not(target_arch = "wasm32"))]
    write(format_args!("notice {text}"));
    #[cfg(target_arch = "wasm32")]
    web(|| format!("notice {text}"));
}

/// Records that question `number` (from 1) of an exercise was answered, `right` or not:
/// `answer N right|wrong` (the browser test reads a touch-driven exercise without its pixels).
pub fn answer(number: usize, right: bool) {
    let verdict = if right { "right" } else { "wrong" };
    #[cfg(not(target_arch = "wasm32"))]
    write(format_args!("answer {number} {verdict}"));
    #[cfg(target_arch = "wasm32")]
    web(|| format!("answer {number} {verdict}"));
}

/// Records a finished scene render of the preview `name`, asked for at `asked` and collected in
/// this frame, which shows it: `render NAME WxH full|reshade MS` with the render's own time in
/// milliseconds; natively then ` ASKED_UNIX_MS SHOWN_UNIX_MS` (for the drag latency: a drag
/// step is on screen with the first picture asked for after it), in a tab ` worker` or ` page`
/// (where it was made).
#[cfg_attr(target_arch = "wasm32", allow(unused_variables))]
pub fn rendered(name: &str, render: &Render, asked: web_time::SystemTime) {
    #[cfg(not(target_arch = "wasm32"))]
    if log().is_none() {
        return;
    }
    let kind = if render.reshaded { "reshade" } else { "full" };
    let line = || {
        format!(
            "render {name} {}x{} {kind} {:.3}",
            render.pixmap.width(),
            render.pixmap.height(),
            render.elapsed.as_secs_f64() * 1e3
        )
    };
    #[cfg(not(target_arch = "wasm32"))]
    write(format_args!(
        "{} {} {}",
        line(),
        unix_ms(asked),
        unix_ms(web_time::SystemTime::now())
    ));
    // Where the tab made it: a picture from the render worker arrives without its buffers.
    #[cfg(target_arch = "wasm32")]
    web(|| {
        let made = if render.visibility.is_none() {
            "worker"
        } else {
            "page"
        };
        format!("{} {made}", line())
    });
}

/// Hands the line `line` makes to the page's `rasterlabTrace`, when the page has one.
#[cfg(target_arch = "wasm32")]
fn web(line: impl FnOnce() -> String) {
    use wasm_bindgen::JsCast as _;
    let hook = js_sys::Reflect::get(&js_sys::global(), &"rasterlabTrace".into())
        .ok()
        .and_then(|hook| hook.dyn_into::<js_sys::Function>().ok());
    if let Some(hook) = hook {
        // A failed call only loses a diagnostic line.
        let _ = hook.call1(&wasm_bindgen::JsValue::NULL, &line().into());
    }
}
