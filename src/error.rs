//! One error type for the core, saying whose fault a failure is.

use std::fmt;
use std::path::PathBuf;

/// What went wrong, and whose fault it is.
#[derive(Debug)]
pub enum Error {
    /// The user's input is out of range or malformed; the message says which and why.
    Input(String),
    /// A file could not be read or written.
    File {
        /// The file concerned.
        path: PathBuf,
        /// What the system or the decoder said.
        message: String,
    },
}

impl Error {
    /// A file error for `path` from any displayable cause.
    pub fn file(path: impl Into<PathBuf>, cause: impl fmt::Display) -> Error {
        Error::File {
            path: path.into(),
            message: cause.to_string(),
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Input(message) => f.write_str(message),
            Error::File { path, message } => write!(f, "{}: {message}", path.display()),
        }
    }
}

impl std::error::Error for Error {}
