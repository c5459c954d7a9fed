//! Reading the user's files: only regular files, and with a size bound. A scene may name any
//! path as its OBJ mesh, and a student may pick or drop the wrong file: a FIFO nobody writes
//! would block `open` itself, a device or a directory is no file to read, and `/dev/zero` or
//! a video must be refused by its size, not read until memory runs out. Every reader of a
//! user's file (OBJ, RON scene, spectrum CSV, lighting case, pictures, dropped files) opens it
//! with [`open_regular`].

use std::io::Read;
use std::path::Path;

use crate::Error;

/// The largest text file rasterlab reads (OBJ meshes, scenes, spectra, lighting cases): 64 MiB,
/// ten times the largest mesh a lesson can draw at an interactive rate.
pub const MAX_TEXT_BYTES: u64 = 64 << 20;

/// The largest picture file rasterlab reads: 256 MiB, far beyond a photograph of the largest
/// size decoded ([`crate::achromatic::halftone::MAX_DECODED_PIXELS`]).
pub const MAX_PICTURE_BYTES: u64 = 256 << 20;

/// Opens `path` for reading if it is a regular file (a link to one is followed); a FIFO, a
/// socket, a device or a directory is refused at once, by what it is, before it is opened.
pub fn open_regular(path: &Path) -> Result<std::fs::File, Error> {
    let kind = std::fs::metadata(path)
        .map_err(|e| Error::file(path, e))?
        .file_type();
    if !kind.is_file() {
        return Err(Error::file(
            path,
            format!("{}, not a file to read", not_a_file(kind)),
        ));
    }
    std::fs::File::open(path).map_err(|e| Error::file(path, e))
}

/// What a path that is not a regular file is.
fn not_a_file(kind: std::fs::FileType) -> &'static str {
    if kind.is_dir() {
        return "a folder";
    }
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if kind.is_fifo() {
            return "a named pipe (FIFO)";
        }
        if kind.is_socket() {
            return "a socket";
        }
        if kind.is_char_device() || kind.is_block_device() {
            return "a device";
        }
    }
    "not a regular file"
}

/// Reads `path` as UTF-8 text of at most `limit` bytes; a larger file is refused after reading
/// `limit + 1` bytes, by name.
pub fn read_text_bounded(path: &Path, limit: u64) -> Result<String, Error> {
    let bytes = read_bytes(path, limit)?;
    String::from_utf8(bytes).map_err(|_| Error::file(path, "not UTF-8 text"))
}

/// Reads the regular file `path` whole if it has at most `limit` bytes.
pub fn read_bytes(path: &Path, limit: u64) -> Result<Vec<u8>, Error> {
    let file = open_regular(path)?;
    bytes_from(file, limit).map_err(|message| Error::file(path, message))
}

/// Reads UTF-8 text of at most `limit` bytes from `reader` (a file, standard input); the error
/// says what was wrong, for the caller to name the source.
pub fn text_from(reader: impl Read, limit: u64) -> Result<String, String> {
    String::from_utf8(bytes_from(reader, limit)?).map_err(|_| "not UTF-8 text".to_owned())
}

/// At most `limit` bytes from `reader`, or why not.
fn bytes_from(reader: impl Read, limit: u64) -> Result<Vec<u8>, String> {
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
    Ok(bytes)
}

/// [`read_text_bounded`] at [`MAX_TEXT_BYTES`].
pub fn read_text(path: &Path) -> Result<String, Error> {
    read_text_bounded(path, MAX_TEXT_BYTES)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_regular_files_are_opened() {
        let e = read_text_bounded(Path::new("/dev/zero"), 1 << 20).unwrap_err();
        assert_eq!(e.to_string(), "/dev/zero: a device, not a file to read");
        let e = read_text(Path::new("/")).unwrap_err();
        assert_eq!(e.to_string(), "/: a folder, not a file to read");
    }

    #[cfg(unix)]
    #[test]
    fn a_fifo_nobody_writes_is_refused_at_once() {
        let dir = std::env::temp_dir().join(format!("rasterlab-fifo-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let fifo = dir.join("mesh.obj");
        let made = std::process::Command::new("mkfifo").arg(&fifo).status();
        assert!(made.unwrap().success());
        // Opening a FIFO for reading blocks until a writer comes; the check must come first.
        let e = read_text(&fifo).unwrap_err();
        std::fs::remove_dir_all(&dir).unwrap();
        assert!(
            e.to_string()
                .ends_with("a named pipe (FIFO), not a file to read"),
            "{e}"
        );
    }

    #[test]
    fn a_file_over_the_limit_is_refused_by_its_size() {
        let e = bytes_from(std::io::repeat(0), 1 << 20).unwrap_err();
        assert!(e.contains("larger than 1 MiB"), "{e}");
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
