//! `rasterlab deck FILE`: checks a deck file and prints one line per slide, its number, title
//! and link, so a teacher sees before the lecture that every slide opens; with `--link`, then
//! the whole deck's link.
//!
//! A file that is not a deck is refused with one line and status 2. A damaged slide is named
//! in a line on stderr while the others print, and the status is then 1: the deck opens, but
//! not as it was written, which a script preparing a course should notice.

use std::io::Write;
use std::path::PathBuf;

use super::Failure;
use crate::link::deck::Deck;

/// The arguments of `rasterlab deck`.
#[derive(Debug, clap::Args)]
pub struct DeckArgs {
    /// The deck file (RON), as the app saves it; see assets/decks/.
    pub file: PathBuf,
    /// Print the whole deck's link (`#v1/deck/…`) after the slides, for students' devices.
    #[arg(long)]
    pub link: bool,
}

/// Whether every slide of the deck was read in full.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Read {
    /// Every slide opens as written.
    Whole,
    /// At least one slide was named on stderr.
    Damaged,
}

/// Runs `rasterlab deck`: `3  The circle with R = 10  #v1/circles/…` for each slide.
pub fn run(args: DeckArgs, out: &mut impl Write) -> Result<Read, Failure> {
    let opened = Deck::load(&args.file)?;
    for (i, entry) in opened.entries.iter().enumerate() {
        if let Some(slide) = &entry.slide {
            // A title may hold line breaks; a slide is still one line here.
            let title = slide.title.replace(char::is_control, " ");
            writeln!(out, "{}  {title}  {}", i + 1, slide.link())?;
        }
    }
    if args.link {
        writeln!(out, "deck  {}", opened.deck().link())?;
    }
    let problems = opened.problems();
    // Written after the slides, so that stdout is whole before stderr speaks.
    out.flush()?;
    for problem in &problems {
        eprintln!("rasterlab: {}: {problem}", args.file.display());
    }
    Ok(if problems.is_empty() {
        Read::Whole
    } else {
        Read::Damaged
    })
}
