//! The real app driven through egui_kittest, one module per lesson group. One test binary, so
//! the GUI stack is linked once.
#![cfg(feature = "gui")]

mod accuracy;
mod common;
mod input;
mod lessons;
mod light;
mod links;
mod shade;
mod space;
