//! Files on the desktop and in a browser tab, in one place. The desktop writes where the user
//! typed (atomically) and reads files by path. A tab has no file system: there a save is a
//! download and an open is the browser's file picker, whose bytes arrive on a later frame. Files
//! dropped on the window arrive as bytes on both, through the same [`Inbox`], so the lessons
//! hand bytes to the core's readers (`picture_from_bytes`, `Scene::from_ron_bytes`) and get
//! the same messages everywhere.

use crate::app::widgets::hint::Hint;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

use image::DynamicImage;

use crate::Error;
#[cfg(not(target_arch = "wasm32"))]
use crate::achromatic::halftone::picture_from_bytes;
use crate::app::widgets::layout::labelled;
use crate::work::{Step, Task};

/// Whether files are named by a path the user types (the desktop); in a browser the panels
/// show no path fields.
pub const PATHS: bool = !cfg!(target_arch = "wasm32");

/// The picture files the lessons open, for the browser's picker.
pub const PICTURES: &str = ".png,.jpg,.jpeg";

/// A file the user opened or dropped: where it came from (its path on the desktop, its name in
/// a browser) and its contents.
#[derive(Clone, Debug)]
pub struct Opened {
    /// The path, or the file name in a browser; messages name it.
    pub path: PathBuf,
    /// The file's bytes.
    pub bytes: Arc<[u8]>,
}

/// A picture file's bytes decoded, as a task: natively in one step by the core's decoder
/// ([`picture_from_bytes`]); in a browser by the browser's own decoder, off the page's thread,
/// after the core's header checks (format, size), so that a frame never waits for the pixels
/// and a file that is not a picture gets the desktop's message.
pub enum Decode {
    /// The file, not yet looked at.
    Start(Opened),
    /// The browser decoding it.
    #[cfg(target_arch = "wasm32")]
    Browser(PathBuf, web::Decoding),
    /// Finished.
    Spent,
}

impl Task for Decode {
    type Output = Result<DynamicImage, Error>;

    fn step(&mut self) -> Step<Self::Output> {
        match std::mem::replace(self, Decode::Spent) {
            #[cfg(not(target_arch = "wasm32"))]
            Decode::Start(file) => Step::Done(picture_from_bytes(&file.bytes, &file.path)),
            #[cfg(target_arch = "wasm32")]
            Decode::Start(file) => {
                if let Err(e) =
                    crate::achromatic::halftone::check_picture_bytes(&file.bytes, &file.path)
                {
                    return Step::Done(Err(e));
                }
                *self = Decode::Browser(file.path, web::Decoding::start(file.bytes));
                Step::Pending(0.0)
            }
            #[cfg(target_arch = "wasm32")]
            Decode::Browser(path, decoding) => match decoding.take() {
                None => {
                    *self = Decode::Browser(path, decoding);
                    Step::Pending(0.0)
                }
                Some(Ok(image)) => Step::Done(Ok(DynamicImage::ImageRgba8(image))),
                Some(Err(why)) => {
                    Step::Done(Err(Error::file(&path, format!("cannot decode: {why}"))))
                }
            },
            // A finished task is not stepped again (see `Task`).
            Decode::Spent => Step::Pending(1.0),
        }
    }

    fn waiting(&self) -> bool {
        #[cfg(target_arch = "wasm32")]
        if let Decode::Browser(_, decoding) = self {
            return !decoding.ready();
        }
        false
    }
}

/// Saves `bytes` as `path`: on the desktop written atomically there, in a browser downloaded
/// under its file name (`mime` is its type there). Says where it went, or why it could not.
#[cfg_attr(not(target_arch = "wasm32"), allow(unused_variables))]
pub fn save(path: &Path, bytes: &[u8], mime: &str) -> Result<String, String> {
    #[cfg(not(target_arch = "wasm32"))]
    {
        crate::export::write_atomic(path, bytes)
            .map(|()| format!("Saved {}", path.display()))
            .map_err(|e| e.to_string())
    }
    #[cfg(target_arch = "wasm32")]
    {
        let name = path.file_name().map_or_else(
            || "rasterlab".to_owned(),
            |n| n.to_string_lossy().into_owned(),
        );
        web::download(&name, bytes, mime).map(|()| format!("Downloaded {name}"))
    }
}

/// Files that arrive on a later frame: dropped on the window, or picked in the browser's file
/// picker. One per panel that opens files.
#[derive(Clone, Default)]
pub struct Inbox {
    arrived: Arc<Mutex<Vec<Result<Opened, String>>>>,
}

impl Inbox {
    /// Takes the files dropped on the window in this frame: read at once on the desktop, and
    /// delivered on a later frame in a browser, which reads files asynchronously.
    pub fn collect_dropped(&self, ctx: &egui::Context) {
        let dropped = ctx.input(|i| i.raw.dropped_files.clone());
        for file in dropped {
            let path = file.path().to_path_buf();
            #[cfg(not(target_arch = "wasm32"))]
            // The path, read as every user's file is (a dropped FIFO or 10 GB video is
            // refused); egui would read the whole file, whatever it is.
            self.deliver(
                crate::input::read_bytes(&path, crate::input::MAX_PICTURE_BYTES)
                    .map(|bytes| Opened {
                        path: path.clone(),
                        bytes: bytes.into(),
                    })
                    .map_err(|e| e.to_string()),
            );
            #[cfg(target_arch = "wasm32")]
            {
                let (inbox, ctx) = (self.clone(), ctx.clone());
                wasm_bindgen_futures::spawn_local(async move {
                    let read = file.bytes_async().await;
                    inbox.deliver(
                        read.map(|bytes| Opened {
                            path: path.clone(),
                            bytes: bytes.into(),
                        })
                        .map_err(|e| format!("{}: {e}", path.display())),
                    );
                    ctx.request_repaint();
                });
            }
        }
    }

    /// Opens the browser's file picker for files matching `accept` (as in HTML, e.g.
    /// `".png,.jpg,.jpeg"`); the chosen file arrives in [`Inbox::take`] on a later frame.
    #[cfg(target_arch = "wasm32")]
    pub fn pick(&self, ctx: &egui::Context, accept: &str) {
        if let Err(message) = web::pick(self.clone(), ctx.clone(), accept) {
            self.deliver(Err(message));
        }
    }

    /// The files that arrived since the last call, oldest first.
    pub fn take(&self) -> Vec<Result<Opened, String>> {
        match self.arrived.lock() {
            Ok(mut arrived) => std::mem::take(&mut *arrived),
            Err(_) => Vec::new(),
        }
    }

    fn deliver(&self, file: Result<Opened, String>) {
        if let Ok(mut arrived) = self.arrived.lock() {
            arrived.push(file);
        }
    }
}

/// What [`open_ui`] shows.
pub struct OpenField<'a> {
    /// The path field's label (desktop).
    pub label: &'a str,
    /// The button's text.
    pub button: &'a str,
    /// The file types the browser's picker offers, as in HTML (`".png,.jpg,.jpeg"`).
    pub accept: &'a str,
    /// The tooltip.
    pub hint: &'a str,
    /// The path field's width, points.
    pub width: f32,
}

/// The desktop's path field and button, or in a browser the button alone, which opens the file
/// picker (the file then arrives in `inbox`). Returns the typed path when the button was
/// clicked on the desktop, for the caller to read.
#[cfg_attr(not(target_arch = "wasm32"), allow(unused_variables))]
pub fn open_ui(
    ui: &mut egui::Ui,
    inbox: &Inbox,
    path_text: &mut String,
    field: &OpenField,
) -> Option<PathBuf> {
    let OpenField {
        label,
        button,
        accept,
        hint,
        width,
    } = *field;
    let mut clicked = None;
    if PATHS {
        labelled(
            ui,
            label,
            egui::TextEdit::singleline(path_text).desired_width(width),
        )
        .hint(hint);
        if ui.button(button).clicked() {
            clicked = Some(PathBuf::from(path_text.trim()));
        }
    } else if ui.button(format!("{button}…")).hint(hint).clicked() {
        #[cfg(target_arch = "wasm32")]
        inbox.pick(ui.ctx(), accept);
    }
    clicked
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_desktop_save_writes_the_file_and_says_where() {
        let path = std::env::temp_dir().join(format!("rasterlab-files-{}.csv", std::process::id()));
        let said = save(&path, b"a,b\n", "text/csv");
        let written = std::fs::read(&path);
        std::fs::remove_file(&path).ok();
        assert_eq!(said, Ok(format!("Saved {}", path.display())));
        assert_eq!(written.expect("written"), b"a,b\n");
        let refused = save(Path::new("/nonexistent-folder/x.csv"), b"", "text/csv");
        assert!(refused.is_err_and(|m| !m.contains('\n')));
    }

    #[test]
    fn an_inbox_hands_over_each_file_once() {
        let inbox = Inbox::default();
        let other = inbox.clone();
        other.deliver(Err("x.png: cannot read".to_owned()));
        let file = Opened {
            path: PathBuf::from("scene.ron"),
            bytes: Arc::from(&b"(version: 1)"[..]),
        };
        other.deliver(Ok(file));
        let arrived = inbox.take();
        assert_eq!(arrived.len(), 2);
        assert!(arrived[0].is_err());
        assert!(
            arrived[1]
                .as_ref()
                .is_ok_and(|f| f.path == Path::new("scene.ron"))
        );
        assert!(inbox.take().is_empty());
    }
}

#[cfg(target_arch = "wasm32")]
mod web {
    use std::sync::{Arc, Mutex};

    use wasm_bindgen::JsCast;
    use wasm_bindgen::closure::Closure;

    use super::{Inbox, Opened};

    /// How long a download's object URL is kept before it is released, in milliseconds.
    const URL_LIFETIME_MS: i32 = 60_000;

    fn document() -> Result<web_sys::Document, String> {
        web_sys::window()
            .and_then(|w| w.document())
            .ok_or_else(|| "the page has no document".to_owned())
    }

    fn js_error(what: &str) -> impl Fn(wasm_bindgen::JsValue) -> String + '_ {
        move |e| format!("{what}: {e:?}")
    }

    /// Offers `bytes` as a download named `name`: a Blob, its object URL and a click on an
    /// anchor with `download` set.
    pub fn download(name: &str, bytes: &[u8], mime: &str) -> Result<(), String> {
        let array = js_sys::Uint8Array::from(bytes);
        let parts = js_sys::Array::of1(&array);
        let options = web_sys::BlobPropertyBag::new();
        options.set_type(mime);
        let blob = web_sys::Blob::new_with_u8_array_sequence_and_options(&parts, &options)
            .map_err(js_error("cannot make the download"))?;
        let url = web_sys::Url::create_object_url_with_blob(&blob)
            .map_err(js_error("cannot make the download"))?;
        let anchor: web_sys::HtmlAnchorElement = document()?
            .create_element("a")
            .map_err(js_error("cannot make the download"))?
            .dyn_into()
            .map_err(|_| "cannot make the download link".to_owned())?;
        anchor.set_href(&url);
        anchor.set_download(name);
        anchor.click();
        // The browser reads the URL after this frame; release it once the download surely began.
        let release = Closure::once_into_js(move || {
            let _ = web_sys::Url::revoke_object_url(&url);
        });
        if let Some(window) = web_sys::window() {
            let _ = window.set_timeout_with_callback_and_timeout_and_arguments_0(
                release.unchecked_ref(),
                URL_LIFETIME_MS,
            );
        }
        Ok(())
    }

    /// A picture being decoded by the browser (`createImageBitmap`, which decodes off the
    /// page's thread), read back as RGBA through an offscreen canvas.
    pub struct Decoding(Arc<Mutex<Option<Result<image::RgbaImage, String>>>>);

    impl Decoding {
        /// Starts decoding `bytes`.
        pub fn start(bytes: Arc<[u8]>) -> Decoding {
            let slot = Arc::new(Mutex::new(None));
            let filled = Arc::clone(&slot);
            wasm_bindgen_futures::spawn_local(async move {
                let decoded = decode(&bytes).await.map_err(|e| {
                    e.as_string()
                        .or_else(|| {
                            e.dyn_ref::<js_sys::Error>()
                                .map(|e| String::from(e.message()))
                        })
                        .unwrap_or_else(|| format!("{e:?}"))
                });
                if let Ok(mut slot) = filled.lock() {
                    *slot = Some(decoded);
                }
            });
            Decoding(slot)
        }

        /// Whether the result is in.
        pub fn ready(&self) -> bool {
            self.0.lock().is_ok_and(|slot| slot.is_some())
        }

        /// The result, once it is in.
        pub fn take(&self) -> Option<Result<image::RgbaImage, String>> {
            self.0.lock().ok()?.take()
        }
    }

    /// Decodes with the browser as it was stored: EXIF orientation applied (as the core's
    /// decoder does), no colour-profile conversion and no premultiplied alpha (as the core's).
    async fn decode(bytes: &[u8]) -> Result<image::RgbaImage, wasm_bindgen::JsValue> {
        let parts = js_sys::Array::of1(&js_sys::Uint8Array::from(bytes));
        let blob = web_sys::Blob::new_with_u8_array_sequence(&parts)?;
        let options = web_sys::ImageBitmapOptions::new();
        options.set_image_orientation(web_sys::ImageOrientation::FromImage);
        options.set_color_space_conversion(web_sys::ColorSpaceConversion::None);
        options.set_premultiply_alpha(web_sys::PremultiplyAlpha::None);
        let window = web_sys::window().ok_or("the page has no window")?;
        let promise =
            window.create_image_bitmap_with_blob_and_image_bitmap_options(&blob, &options)?;
        let bitmap: web_sys::ImageBitmap = wasm_bindgen_futures::JsFuture::from(promise)
            .await?
            .dyn_into()?;
        let (width, height) = (bitmap.width(), bitmap.height());
        let canvas = web_sys::OffscreenCanvas::new(width, height)?;
        let context: web_sys::OffscreenCanvasRenderingContext2d = canvas
            .get_context("2d")?
            .ok_or("no 2D context for the picture")?
            .dyn_into()?;
        context.draw_image_with_image_bitmap(&bitmap, 0.0, 0.0)?;
        let data = context.get_image_data(0.0, 0.0, f64::from(width), f64::from(height))?;
        bitmap.close();
        image::RgbaImage::from_raw(width, height, data.data().0)
            .ok_or_else(|| "the browser gave a picture of the wrong size".into())
    }

    /// Shows the browser's file picker; the chosen file's bytes go to `inbox`.
    pub fn pick(inbox: Inbox, ctx: egui::Context, accept: &str) -> Result<(), String> {
        let input: web_sys::HtmlInputElement = document()?
            .create_element("input")
            .map_err(js_error("cannot open the file picker"))?
            .dyn_into()
            .map_err(|_| "cannot open the file picker".to_owned())?;
        input.set_type("file");
        input.set_accept(accept);
        let chosen = input.clone();
        let on_change = Closure::once_into_js(move || {
            let Some(file) = chosen.files().and_then(|files| files.get(0)) else {
                return;
            };
            wasm_bindgen_futures::spawn_local(async move {
                let path = std::path::PathBuf::from(file.name());
                let read = wasm_bindgen_futures::JsFuture::from(file.array_buffer()).await;
                inbox.deliver(
                    read.map(|buffer| Opened {
                        path: path.clone(),
                        bytes: js_sys::Uint8Array::new(&buffer).to_vec().into(),
                    })
                    .map_err(|e| format!("{}: cannot read: {e:?}", path.display())),
                );
                ctx.request_repaint();
            });
        });
        input.set_onchange(Some(on_change.unchecked_ref()));
        input.click();
        Ok(())
    }
}
