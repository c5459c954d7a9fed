//! rasterlab: the core of an interactive playground for a first course in computer graphics
//! (the COMP 471 notes). Lesson state, the algorithms the lessons teach, and rasterization of the
//! lesson canvases into [`tiny_skia::Pixmap`]s live here, with no GUI dependency; the app
//! (feature `gui`) and the CLI are thin layers over it.
//!
//! # Conventions
//!
//! - **Lesson grids** use the notes' orientation: pixel `(x, y)` is the unit square centred on the
//!   integer point `(x, y)`, with x to the right and **y up**, so "north-east" means `(+1, +1)`.
//! - **Pixmaps** are tiny-skia's: row 0 at the top, y down. [`canvas::grid::GridView`] is the only
//!   place that converts between the two.
//! - A **canvas** point is a position in a lesson canvas's pixmap, y down, in pixels or (scaled)
//!   points: `canvas_from_grid`, `canvas_from_world`, `xy_from_canvas`. **Screen** is the notes'
//!   screen plane of Viewing (below), and in the app egui's screen, the window's points
//!   (`pixmap_from_screen`).
//! - Integer algorithms take `i32` coordinates and widen internally (`i64`, `i128`), so no `i32`
//!   input overflows.
//! - World space is right-handed; matrices act on column vectors (`M * v`) and are written
//!   row-major, as in the notes ([`space::transform::from_rows`]); glam stores them column-major.
//!   Angles are in radians unless a name says `_deg`; a positive rotation about an axis is
//!   counterclockwise seen looking down the axis toward the origin.
//! - Points are `(x, y, z, 1)` and vectors `(x, y, z, 0)` ([`space::affine`]).
//! - Viewing follows the notes' Figure 6: the screen is the plane `z = 0`, the eye is at
//!   `z = −d` looking toward `+z`, and the model is behind the screen; homogeneous points are
//!   clipped to `w ≥ W_MIN` before they are divided by `w` ([`space::projection`]).
//! - Colours in a pixmap are 8-bit sRGB-encoded, premultiplied as tiny-skia requires.
//! - Intensities in the core are linear light, 0 (black) to 1 (white); only a pixmap encodes.

pub mod accuracy;
pub mod achromatic;
pub mod animation;
pub mod budget;
pub mod canvas;
#[cfg(not(target_arch = "wasm32"))]
pub mod cli;
pub mod colour;
pub mod error;
pub mod export;
pub mod input;
pub mod lessons;
pub mod link;
pub mod num;
pub mod random;
pub mod raster;
pub mod scene;
pub mod shade;
pub mod shape;
pub mod space;
pub mod work;

#[cfg(feature = "gui")]
pub mod app;

pub use error::Error;
