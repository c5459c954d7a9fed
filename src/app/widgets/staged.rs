//! Pictures a background job finished, made into textures one a frame: a lesson with several
//! large ones (the Colour receiver's four views, the Achromatic results) would otherwise stall
//! the frame that receives them, a quarter of a second for four megapixels in a browser. The
//! job converts the pictures; only the upload is left to the frames.

use egui::{ColorImage, TextureHandle, TextureOptions};

/// Pictures, each with its texture's name, in the order they are shown.
pub type Pictures = Vec<(String, ColorImage)>;

/// Named pictures waiting to become textures, and those made so far.
pub struct Staged {
    pending: std::vec::IntoIter<(String, ColorImage)>,
    made: Vec<TextureHandle>,
    options: TextureOptions,
}

impl Staged {
    /// `pictures` to upload with `options`, in order.
    pub fn new(pictures: Pictures, options: TextureOptions) -> Staged {
        Staged {
            made: Vec::with_capacity(pictures.len()),
            pending: pictures.into_iter(),
            options,
        }
    }

    /// Uploads the next picture and asks for another frame; every texture, in order, once the
    /// last is made.
    pub fn upload_next(&mut self, ctx: &egui::Context) -> Option<Vec<TextureHandle>> {
        match self.pending.next() {
            Some((name, picture)) => {
                self.made
                    .push(ctx.load_texture(name, picture, self.options));
                ctx.request_repaint();
                None
            }
            None => Some(std::mem::take(&mut self.made)),
        }
    }

    /// The textures made so far, in order.
    pub fn made(&self) -> &[TextureHandle] {
        &self.made
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_texture_is_made_a_frame_in_order() {
        let ctx = egui::Context::default();
        let picture = |n| {
            (
                format!("p{n}"),
                ColorImage::filled([n, 1], egui::Color32::RED),
            )
        };
        let mut staged = Staged::new(vec![picture(1), picture(2)], TextureOptions::NEAREST);
        assert!(staged.upload_next(&ctx).is_none());
        assert_eq!(staged.made().len(), 1);
        assert!(staged.upload_next(&ctx).is_none());
        let made = staged.upload_next(&ctx).expect("both made");
        let widths: Vec<usize> = made.iter().map(|t| t.size()[0]).collect();
        assert_eq!(widths, [1, 2]);
    }
}
