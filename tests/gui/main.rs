//! The real app driven through egui_kittest, one module per lesson group. One test binary, so
//! the GUI stack is linked once.
#![cfg(feature = "gui")]

mod accuracy;
mod achromatic;
mod check_table;
mod colour;
mod common;
mod exercise;
mod illumination;
mod input;
mod keyboard;
mod lessons;
mod links;
mod narrow;
mod shading;
mod teaching;
mod touch;
mod transforms;
mod viewing;
