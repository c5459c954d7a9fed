//! The preview texture: a core-rendered pixmap uploaded only when what it shows changed.

use egui::{ColorImage, Context, TextureHandle, TextureOptions};
use tiny_skia::Pixmap;

/// A texture and the inputs it was rendered from.
pub struct Preview<K> {
    name: &'static str,
    key: Option<K>,
    texture: Option<TextureHandle>,
    /// How many times the pixmap was rendered (for tests that check nothing renders when idle).
    pub renders: u64,
}

impl<K: PartialEq + Clone> Preview<K> {
    /// An empty preview; `name` labels the texture in egui's debug views.
    pub fn new(name: &'static str) -> Self {
        Preview {
            name,
            key: None,
            texture: None,
            renders: 0,
        }
    }

    /// The texture for `key`, rendering and uploading it first if `key` differs from last time.
    pub fn texture(
        &mut self,
        ctx: &Context,
        key: &K,
        render: impl FnOnce(&K) -> Option<Pixmap>,
    ) -> Option<&TextureHandle> {
        if self.key.as_ref() != Some(key) || self.texture.is_none() {
            let pixmap = render(key)?;
            let size = [pixmap.width() as usize, pixmap.height() as usize];
            let image = ColorImage::from_rgba_premultiplied(size, pixmap.data());
            match &mut self.texture {
                Some(texture) => texture.set(image, TextureOptions::NEAREST),
                None => {
                    self.texture =
                        Some(ctx.load_texture(self.name, image, TextureOptions::NEAREST));
                }
            }
            self.key = Some(key.clone());
            self.renders += 1;
        }
        self.texture.as_ref()
    }
}
