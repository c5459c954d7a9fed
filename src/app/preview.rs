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
            self.texture = Some(fill(ctx, self.texture.take(), self.name, image(&pixmap)));
            self.key = Some(key.clone());
            self.renders += 1;
        }
        self.texture.as_ref()
    }
}

/// `pixmap` as egui's image: premultiplied RGBA bytes are egui's colours as they lie in memory,
/// so the copy is one block.
pub fn image(pixmap: &Pixmap) -> ColorImage {
    let size = [pixmap.width() as usize, pixmap.height() as usize];
    ColorImage::new(size, bytemuck::cast_slice(pixmap.data()).to_vec())
}

/// `old` filled with `image`, or a new texture named `name` when `old` has another size or
/// there is none. Filled again, the whole texture is its own part: the upload then writes into
/// the texture it has instead of making it anew (a drag fills one each picture).
pub fn fill(
    ctx: &Context,
    old: Option<TextureHandle>,
    name: &str,
    image: ColorImage,
) -> TextureHandle {
    match old {
        Some(mut texture) if texture.size() == image.size => {
            texture.set_partial([0, 0], image, TextureOptions::NEAREST);
            texture
        }
        _ => ctx.load_texture(name, image, TextureOptions::NEAREST),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use egui::Color32;

    fn pixmap(width: u32, height: u32, rgba: [u8; 4]) -> Pixmap {
        let mut p = Pixmap::new(width, height).unwrap();
        for px in p.data_mut().chunks_exact_mut(4) {
            px.copy_from_slice(&rgba);
        }
        p
    }

    #[test]
    fn a_pixmaps_premultiplied_bytes_are_egui_colours_in_order() {
        let image = image(&pixmap(3, 2, [10, 20, 30, 40]));
        assert_eq!(image.size, [3, 2]);
        assert!(
            image
                .pixels
                .iter()
                .all(|&c| c == Color32::from_rgba_premultiplied(10, 20, 30, 40))
        );
    }

    #[test]
    fn a_texture_of_the_same_size_is_written_into_and_another_size_is_made_anew() {
        let ctx = Context::default();
        let first = fill(&ctx, None, "t", image(&pixmap(4, 4, [1, 2, 3, 255])));
        let id = first.id();
        ctx.tex_manager().write().take_delta().clear();
        let again = fill(&ctx, Some(first), "t", image(&pixmap(4, 4, [9, 9, 9, 255])));
        assert_eq!(again.id(), id);
        let mut delta = ctx.tex_manager().write().take_delta();
        let partial = delta.set[&id].iter().all(|d| d.pos == Some([0, 0]));
        delta.clear();
        assert!(partial, "the texture was made anew");
        let other = fill(&ctx, Some(again), "t", image(&pixmap(5, 4, [9, 9, 9, 255])));
        assert_ne!(other.id(), id);
        assert_eq!(other.size(), [5, 4]);
    }
}
