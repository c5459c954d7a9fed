//! PNG export of a canvas, written atomically: a crash or a full disk never leaves a half-written
//! file where the user's picture was.

use std::io::Write;
use std::path::Path;

use image::{ImageEncoder, codecs::png::PngEncoder};
use tiny_skia::Pixmap;

use crate::error::Error;

/// Un-premultiplied RGBA8 bytes of `pixmap`, as image files store them; reserved fallibly, as
/// the picture may be as large as a render's (a refusal when memory cannot be had).
pub fn rgba8_from_pixmap(pixmap: &Pixmap) -> Result<Vec<u8>, Error> {
    let mut bytes = crate::budget::try_vec(pixmap.data().len(), "the picture's file")?;
    bytes.extend(pixmap.pixels().iter().flat_map(|p| {
        let c = p.demultiply();
        [c.red(), c.green(), c.blue(), c.alpha()]
    }));
    Ok(bytes)
}

/// Encodes `pixmap` as PNG and writes it to `path` through a temporary file in the same folder,
/// renamed into place only once complete; the file is encoded straight to disk.
pub fn write_png_atomic(pixmap: &Pixmap, path: &Path) -> Result<(), Error> {
    let rgba = rgba8_from_pixmap(pixmap)?;
    write_atomic_with(path, |file| {
        let mut out = std::io::BufWriter::new(file);
        encode_png(&rgba, pixmap, &mut out).map_err(std::io::Error::other)?;
        out.flush()
    })
}

/// The PNG file of `pixmap`, in memory (for a download, where there is no path to write).
pub fn png_from_pixmap(pixmap: &Pixmap) -> Result<Vec<u8>, Error> {
    let mut png = Vec::new();
    encode_png(&rgba8_from_pixmap(pixmap)?, pixmap, &mut png)
        .map_err(|e| Error::Input(format!("cannot encode the PNG: {e}")))?;
    Ok(png)
}

/// Writes the PNG of `rgba`, `pixmap`'s un-premultiplied bytes, to `out`.
fn encode_png(rgba: &[u8], pixmap: &Pixmap, out: impl Write) -> Result<(), image::ImageError> {
    PngEncoder::new(out).write_image(
        rgba,
        pixmap.width(),
        pixmap.height(),
        image::ExtendedColorType::Rgba8,
    )
}

/// Writes `bytes` to `path` via a sibling temporary file and a rename.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), Error> {
    write_atomic_with(path, |file| file.write_all(bytes))
}

/// Writes `path` via a sibling temporary file, filled by `write`, and a rename.
fn write_atomic_with(
    path: &Path,
    write: impl FnOnce(&mut std::fs::File) -> std::io::Result<()>,
) -> Result<(), Error> {
    let name = path
        .file_name()
        .ok_or_else(|| Error::Input(format!("{} is not a file name", path.display())))?;
    let dir = match path.parent() {
        Some(dir) if !dir.as_os_str().is_empty() => dir,
        _ => Path::new("."),
    };
    if !dir.is_dir() {
        return Err(Error::file(dir, "no such folder"));
    }
    let mut tmp_name = std::ffi::OsString::from(".");
    tmp_name.push(name);
    tmp_name.push(format!(".{}.tmp", std::process::id()));
    let tmp = dir.join(tmp_name);
    let result = std::fs::File::create(&tmp)
        .and_then(|mut file| {
            write(&mut file)?;
            file.sync_all()
        })
        .and_then(|()| std::fs::rename(&tmp, path));
    result.map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        Error::file(path, e)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_written_png_decodes_to_the_same_pixels() {
        let dir = std::env::temp_dir().join(format!("rasterlab-export-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("temp dir");
        let mut pixmap = Pixmap::new(3, 2).expect("size");
        pixmap.fill(tiny_skia::Color::from_rgba8(10, 20, 30, 255));
        let path = dir.join("out.png");
        write_png_atomic(&pixmap, &path).expect("written");
        let decoded = image::open(&path).expect("decodes").to_rgba8();
        assert_eq!(decoded.dimensions(), (3, 2));
        assert_eq!(decoded.get_pixel(2, 1).0, [10, 20, 30, 255]);
        let leftovers = std::fs::read_dir(&dir).expect("list").count();
        assert_eq!(leftovers, 1, "no temporary file is left behind");
        std::fs::remove_dir_all(&dir).expect("cleanup");
    }

    #[test]
    fn a_missing_folder_is_a_clear_error_and_writes_nothing() {
        let pixmap = Pixmap::new(1, 1).expect("size");
        let err = write_png_atomic(&pixmap, Path::new("/nonexistent-folder/x.png"))
            .expect_err("must fail");
        assert!(err.to_string().contains("nonexistent-folder"));
    }
}
