//! `rasterlab open LINK` (or the link as the only argument): the app at a link's setup.
//!
//! The link is read here before any window opens, so one that names no lesson is refused with
//! one line and status 2, and what a link could not restore is said on stderr as well as in the
//! app. A link is a web address with a `#` fragment, `rasterlab:#…`, or the fragment alone
//! (see [`crate::link`]).

use clap::Args;

use crate::lessons::registry::LessonId;

/// `rasterlab open`'s arguments.
#[derive(Debug, Args)]
pub struct OpenArgs {
    /// A link to a setup or a deck: an address ending in #v1/LESSON/… or #v1/deck/…,
    /// rasterlab:#v1/…, or the fragment.
    pub link: String,
}

/// A link as `open` reads it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Checked {
    /// The lesson the app opens at.
    pub lesson: LessonId,
    /// What the link could not restore, in one line, if anything.
    pub problem: Option<String>,
}

/// Reads `link` (a setup's or a deck's) as the app will: the lesson it opens and what it could not restore; an error
/// (one line) when it names no lesson, and then no window should open.
pub fn check(link: &str) -> Result<Checked, String> {
    if crate::link::deck::is_deck_link(link) {
        let opened = crate::link::deck::Deck::from_link(link)
            .map_err(|e| format!("cannot open the deck: {e}"))?;
        let problems = opened.problems();
        let lesson = opened
            .deck()
            .slides
            .first()
            .map(|slide| slide.setup.lesson())
            .ok_or("cannot open the deck: none of its slides opens")?;
        return Ok(Checked {
            lesson,
            problem: (!problems.is_empty()).then(|| problems.join("; ")),
        });
    }
    let opened = crate::link::decode(link).map_err(|e| format!("cannot open the link: {e}"))?;
    Ok(Checked {
        lesson: opened.link.setup.lesson(),
        problem: opened.problem,
    })
}

/// The link when it is the program's only argument and looks like one (it has a `#`):
/// `rasterlab 'rasterlab:#v1/lines/…'`, as a desktop's URL handler would start it.
pub fn link_argument(args: &[String]) -> Option<&str> {
    match args {
        [only] if only.contains('#') && !only.starts_with('-') => Some(only),
        _ => None,
    }
}
