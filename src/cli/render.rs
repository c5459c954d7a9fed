//! `rasterlab render SCENE.ron -o OUT.png [--size WxH]` and `rasterlab plan SCENE.ron`: the
//! scene renderer headless, the same code as the app's preview.

use std::io::Write;
use std::path::PathBuf;

use super::{Failure, TableOrJson};
use crate::num;
use crate::scene::Scene;
use crate::shade::plan::Plan;
use crate::shade::render::{MAX_SIZE, render};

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
    /// Output format.
    #[arg(long, value_enum, default_value_t = TableOrJson::Table)]
    pub format: TableOrJson,
}

fn parse_size(text: &str) -> Result<(u32, u32), String> {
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

/// Runs `rasterlab plan`.
pub fn run_plan(args: PlanArgs, out: &mut impl Write) -> Result<(), Failure> {
    let scene = Scene::load(&args.scene)?;
    let plan = Plan::compile(&scene);
    match args.format {
        TableOrJson::Json => writeln!(out, "{}", plan.to_json())?,
        TableOrJson::Table => write!(out, "{}", plan.to_table())?,
    }
    Ok(())
}
