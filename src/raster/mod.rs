//! Scan conversion: the integer algorithms of the notes, each steppable.

pub mod circle;
pub mod line;
pub mod step_table;
pub mod stepper;
pub mod triangle;
