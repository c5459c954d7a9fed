//! Widgets shared by lessons.

pub mod layout;
pub mod listing;
pub mod pixel_grid;
pub mod step_table;
pub mod stepper;
