//! Reading the user's files with a size bound. A scene may name any path as its OBJ mesh, and a
//! student may pick the wrong file: `/dev/zero` or a video must be refused by its size, not read
//! until memory runs out.

use std::io::Read;
use std::path::Path;

use crate::Error;

/// The largest text file rasterlab reads (OBJ meshes, scenes, spectra, lighting cases): 64 MiB,
/// ten times the largest mesh a lesson can draw at an interactive rate.
pub const MAX_TEXT_BYTES: u64 = 64 << 20;

/// Reads `path` as UTF-8 text of at most `limit` bytes; a larger file (or an endless one) is
/// refused after reading `limit + 1` bytes, by name.
pub fn read_text_bounded(path: &Path, limit: u64) -> Result<String, Error> {
    let file = std::fs::File::open(path).map_err(|e| Error::file(path, e))?;
    text_from(file, limit).map_err(|message| Error::file(path, message))
}

/// Reads UTF-8 text of at most `limit` bytes from `reader` (a file, standard input); the error
/// says what was wrong, for the caller to name the source.
pub fn text_from(reader: impl Read, limit: u64) -> Result<String, String> {
    let mut bytes = Vec::new();
    reader
        .take(limit + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| e.to_string())?;
    if bytes.len() as u64 > limit {
        return Err(format!(
            "larger than {} MiB; is it the right file?",
            limit >> 20
        ));
    }
    String::from_utf8(bytes).map_err(|_| "not UTF-8 text".to_owned())
}

/// [`read_text_bounded`] at [`MAX_TEXT_BYTES`].
pub fn read_text(path: &Path) -> Result<String, Error> {
    read_text_bounded(path, MAX_TEXT_BYTES)
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn an_endless_file_is_refused_by_its_size() {
        let e = read_text_bounded(Path::new("/dev/zero"), 1 << 20).unwrap_err();
        assert!(e.to_string().contains("larger than 1 MiB"), "{e}");
    }

    #[test]
    fn a_small_file_is_read_whole() {
        let dir = std::env::temp_dir().join(format!("rasterlab-input-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("a.txt");
        std::fs::write(&path, "v 0 0 0\n").unwrap();
        assert_eq!(read_text_bounded(&path, 8).unwrap(), "v 0 0 0\n");
        assert!(read_text_bounded(&path, 7).is_err());
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn binary_is_not_text() {
        let dir = std::env::temp_dir().join(format!("rasterlab-input-bin-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("b.obj");
        std::fs::write(&path, [0xff, 0xfe, 0x00]).unwrap();
        let e = read_text(&path).unwrap_err();
        assert!(e.to_string().ends_with("not UTF-8 text"), "{e}");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
