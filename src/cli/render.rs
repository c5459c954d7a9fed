//! `rasterlab render SCENE.ron -o OUT.png [--size WxH]` and `rasterlab plan SCENE.ron
//! [--then EDITED.ron]`: the scene renderer headless, the same code as the app's preview.

use std::io::Write;
use std::path::PathBuf;

use super::{Failure, TableOrJson};
use crate::num;
use crate::scene::Scene;
use crate::shade::render::{MAX_SIZE, Rendering, render};

/// The arguments of `rasterlab render`.
#[derive(Debug, clap::Args)]
pub struct RenderArgs {
    /// The scene file (RON).
    pub scene: PathBuf,
    /// Where to write the PNG (written atomically).
    #[arg(short, long)]
    pub output: PathBuf,
    /// The picture's size, WIDTHxHEIGHT, each 1 to 8192.
    #[arg(long, default_value = "512x512", value_parser = parse_size)]
    pub size: (u32, u32),
}

/// The arguments of `rasterlab plan`.
#[derive(Debug, clap::Args)]
pub struct PlanArgs {
    /// The scene file (RON).
    pub scene: PathBuf,
    /// A second scene rendered after the first, as an edit in the app is: re-shaded from the
    /// first frame's visibility buffer when only lighting or output differ. The plan and the
    /// last frame's counters are then this scene's.
    #[arg(long)]
    pub then: Option<PathBuf>,
    /// The size the frames are rendered at, WIDTHxHEIGHT, each 1 to 8192.
    #[arg(long, default_value = "512x512", value_parser = parse_size)]
    pub size: (u32, u32),
    /// Output format.
    #[arg(long, value_enum, default_value_t = TableOrJson::Table)]
    pub format: TableOrJson,
}

pub(super) fn parse_size(text: &str) -> Result<(u32, u32), String> {
    let malformed = || format!("'{text}' is not a size WIDTHxHEIGHT, each 1 to {MAX_SIZE}");
    let (w, h) = text.split_once(['x', 'X', '×']).ok_or_else(malformed)?;
    let w: u32 = w.trim().parse().map_err(|_| malformed())?;
    let h: u32 = h.trim().parse().map_err(|_| malformed())?;
    if !(1..=MAX_SIZE).contains(&w) || !(1..=MAX_SIZE).contains(&h) {
        return Err(malformed());
    }
    Ok((w, h))
}

/// Runs `rasterlab render`: prints the output path and the frame time.
pub fn run_render(args: RenderArgs, out: &mut impl Write) -> Result<(), Failure> {
    let scene = Scene::load(&args.scene)?;
    let (w, h) = args.size;
    let picture = render(&scene, w, h)?;
    crate::export::write_png_atomic(&picture.pixmap, &args.output)?;
    writeln!(
        out,
        "{}: {w}×{h} in {} ms",
        args.output.display(),
        num::kept(picture.elapsed.as_secs_f64() * 1e3, 1)
    )?;
    Ok(())
}

/// Runs `rasterlab plan`: the plan, then what the last frame ran and reused, with its counters.
pub fn run_plan(args: PlanArgs, out: &mut impl Write) -> Result<(), Failure> {
    let scene = Scene::load(&args.scene)?;
    let (w, h) = args.size;
    let first = render(&scene, w, h)?;
    let last = match &args.then {
        Some(path) => Rendering::new(Scene::load(path)?, w, h)
            .reusing(&first)
            .run()?,
        None => first,
    };
    match args.format {
        TableOrJson::Json => {
            let mut json = last.plan.to_json();
            json["last_frame"] = serde_json::json!({
                "reshaded": last.reshaded,
                "summary": last.summary(),
                "counters": last.counters,
            });
            writeln!(out, "{json}")?;
        }
        TableOrJson::Table => {
            write!(out, "{}", last.plan.to_table())?;
            writeln!(out, "last frame ({w}×{h}): {}", last.summary())?;
        }
    }
    Ok(())
}
