//! The buffers a frame fills, and the reuse of the replaced frame's.

use std::sync::Arc;

use tiny_skia::Pixmap;

use super::Render;
use super::visibility::Run;
use crate::budget::try_filled;
use crate::error::Error;

/// The buffers of a render: the pixmap, the overflow flags, and the visibility buffer's runs
/// and depth-tested scan. A frame fills every element of each, so a finished render's buffers
/// of the same size are reused as they are: fresh ones cost a page fault and a cleared page
/// every 4 KiB, about a quarter of a flat frame.
pub(super) struct Buffers {
    pub(super) pixmap: Pixmap,
    pub(super) overflow: Vec<bool>,
    pub(super) runs: Vec<Vec<Run>>,
    pub(super) seen: Vec<u32>,
    pub(super) depth: Vec<f32>,
}

impl Buffers {
    /// `spare`'s buffers when it is `width × height`, new ones otherwise; the visibility
    /// buffer only when no other render shares it and this frame rasterizes (`scan`: whether
    /// its scan is depth-tested, which needs a triangle and a depth per pixel).
    pub(super) fn new(
        width: u32,
        height: u32,
        spare: Option<Render>,
        scan: Option<bool>,
    ) -> Result<Buffers, Error> {
        let pixels = (width as usize) * (height as usize);
        let spare = spare.filter(|r| r.pixmap.width() == width && r.pixmap.height() == height);
        let (pixmap, overflow, visibility) = match spare {
            Some(r) => (
                Some(r.pixmap),
                Some(r.overflow),
                r.visibility.and_then(|v| Arc::try_unwrap(v).ok()),
            ),
            None => (None, None, None),
        };
        let pixmap = match pixmap {
            Some(p) => p,
            None => {
                let refused = || Error::Input(format!("cannot make a {width}×{height} pixmap"));
                let size = tiny_skia::IntSize::from_wh(width, height).ok_or_else(refused)?;
                let data = try_filled(0u8, 4 * pixels, "the picture")?;
                Pixmap::from_vec(data, size).ok_or_else(refused)?
            }
        };
        let (mut runs, seen, depth) = match visibility {
            Some(v) if scan.is_some() => (v.runs, v.seen, v.depth),
            _ => (Vec::new(), Vec::new(), Vec::new()),
        };
        // Each row's runs keep their room from the last frame.
        runs.resize_with(if scan.is_some() { height as usize } else { 0 }, Vec::new);
        let (seen, depth) = match scan {
            Some(true) if seen.len() == pixels && depth.len() == pixels => (seen, depth),
            Some(true) => (
                try_filled(0, pixels, "the visibility buffer")?,
                try_filled(f32::INFINITY, pixels, "the depth buffer")?,
            ),
            _ => (Vec::new(), Vec::new()),
        };
        Ok(Buffers {
            pixmap,
            overflow: match overflow.filter(|o| o.len() == pixels) {
                Some(o) => o,
                None => try_filled(false, pixels, "the overflow map")?,
            },
            runs,
            seen,
            depth,
        })
    }
}
