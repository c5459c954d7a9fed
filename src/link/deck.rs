//! Decks: a lecture prepared as an ordered list of setups (slides), each of any lesson, with a
//! title and an optional note for the teacher. A deck is a file and a link.
//!
//! # The file
//!
//! RON, with a version; each slide's setup is its link, so the file reads in any text editor
//! and a slide is whatever its link opens ([`super`] reads it, with its checks):
//!
//! ```text
//! (
//!     version: 1,
//!     title: "Lines and circles",
//!     slides: [
//!         (title: "Figure 1, step 0", note: "Ask for d before stepping.", link: "#v1/lines/…"),
//!     ],
//! )
//! ```
//!
//! # The link
//!
//! `#v1/deck/<packed>/check=…`: the deck's title and each slide's title, note and setup, as JSON
//! [`pack`]ed the way a scene's patch is. A slide's setup is written as its link's fields less
//! those equal to [`super::v1`]'s (`lines/step=3` is Figure 1's line at step 3), and a scene goes by
//! its preset's name ([`super::scene`]), so a deck of the shipped cases stays short.
//!
//! # Reading never loses the rest
//!
//! A text that is not a deck (not RON of this shape, a newer version, damaged packing) is
//! refused in one line. Otherwise every slide is read on its own: one whose link names no
//! lesson, or whose entry is malformed, is left out and named; one whose link is read in part
//! is kept as far as it was read, and named. [`OpenedDeck::problems`] gives one line each.

use serde::{Deserialize, Serialize};

use super::text::{pack, unpack};
use super::{Link, Options, Setup, check, fields_text, frame, parse};

/// The deck file format this version writes, and the newest it reads.
pub const DECK_VERSION: u32 = 1;

/// The largest deck file read, and the most a deck link inflates to: a lecture of
/// [`MAX_SLIDES`] long setups is far smaller.
pub const MAX_DECK_BYTES: u64 = 1 << 20;

/// The most slides a deck holds: a term of lectures, not an accident.
pub const MAX_SLIDES: usize = 500;

/// The id after the version in a deck's link, where a lesson's id stands in a setup's.
pub const DECK_ID: &str = "deck";

/// One slide: a setup to open, its title, and a note for the teacher.
#[derive(Clone, Debug, PartialEq)]
pub struct Slide {
    /// Shown in the corner while presenting and in the deck's list.
    pub title: String,
    /// What the teacher wants to say here; empty for none. Never shown to the class unasked.
    pub note: String,
    /// What the slide opens.
    pub setup: Setup,
}

impl Slide {
    /// The slide's setup as a link to open alone: `#v1/lines/from=0,0/…/check=…`.
    pub fn link(&self) -> String {
        Link {
            setup: self.setup.clone(),
            options: Options::default(),
        }
        .fragment()
    }
}

/// A lecture: slides in the order they are presented.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Deck {
    /// The lecture's title; may be empty.
    pub title: String,
    /// The slides, first to last.
    pub slides: Vec<Slide>,
}

/// One entry of a deck as read: the slide, as far as it could be read, and what could not be.
#[derive(Clone, Debug, PartialEq)]
pub struct Entry {
    /// `None` when nothing of the entry could be opened.
    pub slide: Option<Slide>,
    /// What was wrong with the entry, as a short phrase; `None` when it was read in full.
    pub problem: Option<String>,
}

/// A deck as read: every entry in the file's order, opened or not.
#[derive(Clone, Debug, PartialEq)]
pub struct OpenedDeck {
    /// The lecture's title.
    pub title: String,
    /// What was wrong with the deck as a whole (its link's check does not match), if anything.
    pub problem: Option<String>,
    /// Each entry, in order: the slide numbers of [`OpenedDeck::problems`] count these.
    pub entries: Vec<Entry>,
}

impl OpenedDeck {
    /// The deck of the slides that could be opened.
    pub fn deck(&self) -> Deck {
        Deck {
            title: self.title.clone(),
            slides: self
                .entries
                .iter()
                .filter_map(|e| e.slide.clone())
                .collect(),
        }
    }

    /// One line per entry not read in full, `slide 3 ("Other octant"): step: …`, after one on
    /// the deck as a whole if it has a problem.
    pub fn problems(&self) -> Vec<String> {
        let whole = self.problem.iter().map(|p| format!("the deck: {p}"));
        let entries = self.entries.iter().enumerate().filter_map(|(i, entry)| {
            let problem = entry.problem.as_ref()?;
            Some(match &entry.slide {
                Some(slide) => format!(
                    "slide {} ({}): {problem}; the rest of it was opened",
                    i + 1,
                    crate::num::quote(&slide.title)
                ),
                None => format!("slide {}: {problem}; it was left out", i + 1),
            })
        });
        whole.chain(entries).collect()
    }
}

/// The deck file's shape, as written.
#[derive(Serialize)]
struct DeckFile<'a> {
    version: u32,
    title: &'a str,
    slides: Vec<SlideFile>,
}

/// One slide in the file.
#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct SlideFile {
    title: String,
    #[serde(default, skip_serializing_if = "String::is_empty")]
    note: String,
    link: String,
}

/// The deck file's shape, as read: slides are read one by one, so that one damaged entry
/// leaves the others readable.
#[derive(Deserialize)]
struct RawDeck {
    version: u32,
    #[serde(default)]
    title: String,
    slides: Vec<ron::Value>,
}

impl Deck {
    /// The deck file's text.
    pub fn to_ron(&self) -> String {
        let file = DeckFile {
            version: DECK_VERSION,
            title: &self.title,
            slides: self
                .slides
                .iter()
                .map(|s| SlideFile {
                    title: s.title.clone(),
                    note: s.note.clone(),
                    link: s.link(),
                })
                .collect(),
        };
        let config = ron::ser::PrettyConfig::new().struct_names(false);
        // A struct of strings and numbers always serializes.
        ron::ser::to_string_pretty(&file, config).unwrap_or_default()
    }

    /// Reads a deck file's text; refused, in one line, when it is not a deck.
    pub fn from_ron(text: &str) -> Result<OpenedDeck, String> {
        if text.len() as u64 > MAX_DECK_BYTES {
            return Err(format!(
                "a deck file is at most {} bytes; this is {}",
                crate::num::count(MAX_DECK_BYTES),
                crate::num::count(text.len() as u64)
            ));
        }
        let raw: RawDeck = ron::from_str(text).map_err(|e| format!("not a deck: {e}"))?;
        if raw.version > DECK_VERSION {
            return Err(format!(
                "the deck is version {}, newer than this rasterlab reads ({DECK_VERSION})",
                raw.version
            ));
        }
        check_count(raw.slides.len())?;
        let entries = raw
            .slides
            .into_iter()
            .map(|value| match value.into_rust::<SlideFile>() {
                Ok(s) => entry(s.title, s.note, &s.link),
                Err(e) => Entry {
                    slide: None,
                    problem: Some(format!("not a slide (title, note, link): {e}")),
                },
            })
            .collect();
        Ok(OpenedDeck {
            title: raw.title,
            problem: None,
            entries,
        })
    }

    /// Reads a deck file, at most [`MAX_DECK_BYTES`] long.
    pub fn load(path: &std::path::Path) -> Result<OpenedDeck, crate::Error> {
        let text = crate::input::read_text_bounded(path, MAX_DECK_BYTES)?;
        Deck::from_ron(&text).map_err(|why| crate::Error::file(path, why))
    }

    /// The deck's link: `#v1/deck/<packed>/check=…`.
    pub fn link(&self) -> String {
        let slides: Vec<(&str, &str, String)> = self
            .slides
            .iter()
            .map(|s| (s.title.as_str(), s.note.as_str(), compact(&s.setup)))
            .collect();
        let json = serde_json::json!({ "title": self.title, "slides": slides });
        let body = format!(
            "v{}/{DECK_ID}/{}",
            super::LINK_VERSION,
            pack(json.to_string().as_bytes())
        );
        format!("#{body}/check={}", check(&body))
    }

    /// Reads a deck's link, refused in one line when it is not one. A check that does not
    /// match is not a refusal: the deck reads as far as it can, and says so.
    pub fn from_link(text: &str) -> Result<OpenedDeck, String> {
        let (segments, frame_problems) = frame(text)?;
        let packed = match &segments[..] {
            [id, packed] if id == DECK_ID => packed,
            [id, ..] if id == DECK_ID => {
                return Err("a deck's link holds its data alone after deck/".to_owned());
            }
            _ => return Err("not a deck's link (#v1/deck/…)".to_owned()),
        };
        let json = unpack(packed, MAX_DECK_BYTES as usize, "the deck's data")?;
        let value: serde_json::Value = serde_json::from_slice(&json)
            .map_err(|_| "the deck's data is damaged (not the JSON of a deck)")?;
        let title = value["title"].as_str().unwrap_or_default().to_owned();
        let slides = value["slides"]
            .as_array()
            .ok_or("the deck's data is damaged (it has no slides)")?;
        check_count(slides.len())?;
        let entries = slides
            .iter()
            .map(
                |slide| match serde_json::from_value::<(String, String, String)>(slide.clone()) {
                    Ok((title, note, body)) => entry(title, note, &body),
                    Err(_) => Entry {
                        slide: None,
                        problem: Some("not a slide ([title, note, setup])".to_owned()),
                    },
                },
            )
            .collect();
        Ok(OpenedDeck {
            title,
            problem: (!frame_problems.is_empty()).then(|| frame_problems.join("; ")),
            entries,
        })
    }
}

/// Whether `text` is a deck's link rather than a setup's: what the app asks of a pasted or
/// opened link before reading it.
pub fn is_deck_link(text: &str) -> bool {
    frame(text).is_ok_and(|(segments, _)| segments.first().is_some_and(|id| id == DECK_ID))
}

fn check_count(slides: usize) -> Result<(), String> {
    if slides > MAX_SLIDES {
        return Err(format!(
            "a deck holds at most {MAX_SLIDES} slides; this has {}",
            crate::num::count(slides as u64)
        ));
    }
    Ok(())
}

/// A slide read from its title, note and link: whatever the link opens, named when it opens in
/// part or not at all.
fn entry(title: String, note: String, link: &str) -> Entry {
    let parsed = match parse(link) {
        Ok(parsed) => parsed,
        Err(why) => {
            return Entry {
                slide: None,
                problem: Some(why),
            };
        }
    };
    let base = Setup::default_of(parsed.lesson());
    let (link, problems) = parsed.open_with_problems(base);
    Entry {
        slide: Some(Slide {
            title,
            note,
            setup: link.setup,
        }),
        problem: (!problems.is_empty()).then(|| problems.join("; ")),
    }
}

/// A setup as the shortest text [`parse`] reads back to it: `lines/step=3`.
fn compact(setup: &Setup) -> String {
    fields_text(setup.lesson().id(), &setup.short_fields())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lessons::registry::LessonId;
    use crate::link::v1;

    fn figure_1_at(step: u64) -> Setup {
        let mut setup = v1::default_of(LessonId::Lines);
        if let Setup::Lines(s) = &mut setup {
            s.step = step;
        }
        setup
    }

    #[test]
    fn a_setup_is_written_as_what_differs_from_v1() {
        assert_eq!(compact(&figure_1_at(0)), "lines");
        assert_eq!(compact(&figure_1_at(3)), "lines/step=3");
    }
}
