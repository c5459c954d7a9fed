//! Widgets shared by lessons.

pub mod listing;
pub mod pixel_grid;
pub mod step_table;
pub mod stepper;
