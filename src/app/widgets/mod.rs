//! Widgets shared by lessons.

pub mod pixel_grid;
pub mod stepper;
