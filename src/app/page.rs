//! Where links come from and go: on the web, the page's own address (its `#` fragment is read
//! at start and whenever it changes, and copied links start with the page's address); on the
//! desktop, [`super::Settings::link_base`] and `rasterlab open`. The only target-specific code
//! of links is here.

/// The page the app runs in, as far as links and its title care.
#[derive(Debug, Default)]
pub struct Page {
    /// The title last given to the window or the browser tab.
    title: String,
    /// The fragment last opened, compared once a frame (a cheap string compare).
    #[cfg(target_arch = "wasm32")]
    last_hash: String,
    /// Whether the page wakes the app when its fragment changes (an idle app draws no frames).
    #[cfg(target_arch = "wasm32")]
    woken_on_change: bool,
}

impl Page {
    /// Names the lesson shown in the window's title, or the browser tab's (and its history), so
    /// a student with several tabs open finds the lesson; only when it changed.
    pub fn show_title(&mut self, ctx: &egui::Context, lesson: &str) {
        let title = format!("rasterlab — {lesson}");
        if title == self.title {
            return;
        }
        #[cfg(target_arch = "wasm32")]
        {
            // The tab's title is the document's; the context has no say there.
            let _ = ctx;
            if let Some(document) = web_sys::window().and_then(|w| w.document()) {
                document.set_title(&title);
            }
        }
        #[cfg(not(target_arch = "wasm32"))]
        ctx.send_viewport_cmd(egui::ViewportCommand::Title(title.clone()));
        self.title = title;
    }

    /// A link to open now: on the web the page's fragment, at start and when it changed; on the
    /// desktop never (`rasterlab open` hands its link to the app at start).
    pub fn link_to_open(&mut self, ctx: &egui::Context) -> Option<String> {
        #[cfg(target_arch = "wasm32")]
        {
            use wasm_bindgen::JsCast;
            let window = web_sys::window()?;
            if !self.woken_on_change {
                self.woken_on_change = true;
                let ctx = ctx.clone();
                let wake = wasm_bindgen::closure::Closure::<dyn Fn()>::new(move || {
                    ctx.request_repaint();
                });
                window.set_onhashchange(Some(wake.as_ref().unchecked_ref()));
                // The page keeps the handler for its whole life.
                wake.forget();
            }
            let hash = window.location().hash().ok()?;
            if hash == self.last_hash {
                return None;
            }
            self.last_hash = hash.clone();
            (hash.len() > 1).then_some(hash)
        }
        #[cfg(not(target_arch = "wasm32"))]
        {
            let _ = ctx;
            None
        }
    }

    /// What goes before the `#` of a copied link: the page's address on the web, `desktop_base`
    /// on the desktop.
    pub fn base(&self, desktop_base: &str) -> String {
        #[cfg(target_arch = "wasm32")]
        {
            let _ = desktop_base;
            let href = web_sys::window().and_then(|w| w.location().href().ok());
            href.map(|h| h.split('#').next().unwrap_or_default().to_owned())
                .unwrap_or_default()
        }
        #[cfg(not(target_arch = "wasm32"))]
        desktop_base.to_owned()
    }

    /// Whether copied links have an address of their own (the page's), so the base address
    /// setting is not offered.
    pub fn has_address(&self) -> bool {
        cfg!(target_arch = "wasm32")
    }
}
