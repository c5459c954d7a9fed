//! Lesson state as plain data, with what each lesson derives from it. No GUI here.

pub mod lines;
