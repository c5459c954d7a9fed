//! Scan conversion: the integer algorithms of the notes, each steppable.

pub mod line;
pub mod stepper;
