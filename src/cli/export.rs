//! `rasterlab export LINK (--gif FILE | --apng FILE | --png FILE) [--from A] [--to B]
//! [--size WxH] [--delay MS]`: a link's stepped run as an animation for slides, one frame per
//! step from A to B, or its picture alone, without a window ([`crate::animation`]).
//!
//! A link that does not read in full is refused rather than exported as far as it was read:
//! a script making a course's figures should stop at a changed link, not draw another setup.

use std::io::Write;
use std::path::PathBuf;

use glam::UVec2;

use super::Failure;
use super::render::parse_size;
use crate::animation::{Animation, Export, Format, Run};

/// The arguments of `rasterlab export`.
#[derive(Debug, clap::Args)]
#[command(group = clap::ArgGroup::new("output").required(true).args(["gif", "apng", "png"]))]
pub struct ExportArgs {
    /// A link to a setup of Lines, Circles, Shading or Transforms: #v1/lines/….
    pub link: String,
    /// Write the run as a GIF (at most 256 colours a frame).
    #[arg(long, value_name = "FILE")]
    pub gif: Option<PathBuf>,
    /// Write the run as an animated PNG.
    #[arg(long, value_name = "FILE")]
    pub apng: Option<PathBuf>,
    /// Write the link's picture alone, at its own step, as a PNG.
    #[arg(long, value_name = "FILE", conflicts_with_all = ["from", "to", "delay"])]
    pub png: Option<PathBuf>,
    /// The first step drawn [default: 0].
    #[arg(long, value_name = "A")]
    pub from: Option<u64>,
    /// The last step drawn [default: the run's last].
    #[arg(long, value_name = "B")]
    pub to: Option<u64>,
    /// The frames' size, WIDTHxHEIGHT, each 1 to 8192.
    #[arg(long, default_value = "640x400", value_parser = parse_size)]
    pub size: (u32, u32),
    /// How long each frame shows, in milliseconds.
    #[arg(long, value_name = "MS", default_value_t = 500)]
    pub delay: u16,
}

/// Runs `rasterlab export`: writes the file atomically and prints what it holds.
pub fn run(args: ExportArgs, out: &mut impl Write) -> Result<(), Failure> {
    let opened = crate::link::decode(&args.link).map_err(Failure::Input)?;
    if let Some(problem) = opened.problem {
        return Err(Failure::Input(format!("nothing was exported: {problem}")));
    }
    let run = Run::new(&opened.link, UVec2::new(args.size.0, args.size.1))?;
    let (path, format) = match (args.gif, args.apng, args.png) {
        (Some(path), _, _) => (path, Format::Gif),
        (_, Some(path), _) => (path, Format::Apng),
        (_, _, Some(path)) => {
            let pixmap = run.render(run.shown_step())?;
            crate::export::write_png_atomic(&pixmap, &path)?;
            writeln!(
                out,
                "{}: step {}, {}×{}",
                path.display(),
                run.shown_step(),
                pixmap.width(),
                pixmap.height()
            )?;
            return Ok(());
        }
        // clap requires one of the three.
        (None, None, None) => return Err(Failure::Input("no output file".to_owned())),
    };
    let (from, to) = (args.from.unwrap_or(0), args.to.unwrap_or(run.last_step()));
    let animation = Animation::new(run, from, to)?;
    let frames = animation.frame_count();
    let bytes = Export::encode(animation, format, args.delay)?;
    crate::export::write_atomic(&path, &bytes)?;
    writeln!(
        out,
        "{}: {frames} frames, steps {from} to {to}",
        path.display()
    )?;
    Ok(())
}
