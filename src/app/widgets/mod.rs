//! Widgets shared by lessons.

pub mod canvas;
pub mod check_table;
pub mod explanation;
pub mod field;
pub mod handles;
pub mod hint;
pub mod layout;
pub mod listing;
pub mod matrix;
pub mod pixel_grid;
pub mod readout;
pub mod scene_controls;
pub mod staged;
pub mod step_table;
pub mod stepper;
