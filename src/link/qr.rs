//! A link as a QR code, for a room of phones to scan from the projector: the module matrix,
//! which the app draws at its own size, and whether it can be read from the back of a hall.
//!
//! The code has the lowest error correction (level L, 7 % of the code words), since a projected
//! code is clean and every correction code word makes the modules smaller, in the smallest
//! version that holds the text. Where it stops being readable at a distance is a choice, after
//! the common guidance that fewer, larger modules read further: up to version
//! [`MAX_DISTANCE_VERSION`] (57 × 57 modules, 271 bytes at level L), a code 1.3 m tall on the
//! projector has modules of 2 cm. A longer link is offered in its shorter form
//! ([`Link::short_fragment`]), and one still too long says so.

use qrcode::{EcLevel, QrCode, Version};

use super::Link;

/// The largest QR version read from the back of a lecture hall (see the module's text).
pub const MAX_DISTANCE_VERSION: i16 = 10;

/// The light modules kept around a code, on each side, as the QR standard asks.
pub const QUIET_ZONE: usize = 4;

/// A QR code's modules: `width × width`, dark or light, without the quiet zone.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct QrMatrix {
    width: usize,
    dark: Vec<bool>,
    version: i16,
}

impl QrMatrix {
    /// The code of `text`, at level L in the smallest version that holds it; refused, in one
    /// line, when no version does (past 2,953 bytes).
    pub fn of(text: &str) -> Result<QrMatrix, String> {
        let code = QrCode::with_error_correction_level(text, EcLevel::L)
            .map_err(|e| format!("the link is too long for a QR code ({e})"))?;
        let version = match code.version() {
            Version::Normal(v) | Version::Micro(v) => v,
        };
        Ok(QrMatrix {
            width: code.width(),
            dark: code
                .to_colors()
                .into_iter()
                .map(|c| c == qrcode::Color::Dark)
                .collect(),
            version,
        })
    }

    /// Modules on each side, without the quiet zone.
    pub fn width(&self) -> usize {
        self.width
    }

    /// Whether the module in column `x`, row `y` (from the top left, each below
    /// [`QrMatrix::width`]) is dark; outside the code, light (the quiet zone).
    pub fn dark(&self, x: usize, y: usize) -> bool {
        x < self.width && y < self.width && self.dark[y * self.width + x]
    }

    /// The QR version, 1 to 40.
    pub fn version(&self) -> i16 {
        self.version
    }

    /// Whether the code can be read from the back of a lecture hall: version at most
    /// [`MAX_DISTANCE_VERSION`].
    pub fn readable_at_a_distance(&self) -> bool {
        self.version <= MAX_DISTANCE_VERSION
    }
}

/// The QR card of a link for the class: the text it holds and its code.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ClassCode {
    /// What the code holds: `address` and the link's fragment, the short one if it was needed.
    pub text: String,
    /// The code's modules.
    pub matrix: QrMatrix,
    /// Whether the short form was taken because the full link was too long.
    pub shortened: bool,
}

impl ClassCode {
    /// The code of `link` at `address` (the web copy's address, or `rasterlab:` on the
    /// desktop): the full link when its code is readable at a distance, else the short form.
    /// A code that is still too dense says so in [`QrMatrix::readable_at_a_distance`].
    pub fn of(address: &str, link: &Link) -> Result<ClassCode, String> {
        let text = format!("{address}{}", link.fragment());
        let matrix = QrMatrix::of(&text)?;
        if matrix.readable_at_a_distance() {
            return Ok(ClassCode {
                text,
                matrix,
                shortened: false,
            });
        }
        let short = format!("{address}{}", link.short_fragment());
        let short_matrix = QrMatrix::of(&short)?;
        Ok(ClassCode {
            text: short,
            matrix: short_matrix,
            shortened: true,
        })
    }
}
