//! The core library and the CLI, one module per topic. One test binary, so the crate and its
//! dependencies are linked once.

mod accuracy;
mod circles;
mod cli_bench;
mod cli_color;
mod cli_numbers;
mod cli_shade;
mod cli_transform;
mod cli_trace;
mod colour;
mod explain;
mod lanes;
mod light;
mod lines;
mod link;
mod reshade;
mod run;
mod shade;
mod space;
mod transforms;
mod viewing;
