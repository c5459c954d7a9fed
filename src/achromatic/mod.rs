//! Achromatic light (notes §5.1): intensity levels, the CRT's gamma and its correction, and
//! halftoning for devices that print only black dots.

pub mod gamma;
pub mod halftone;
pub mod levels;
