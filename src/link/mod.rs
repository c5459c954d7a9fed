//! Links to a lesson's setup: the fragment after `#` in the page's address names the lesson and
//! everything the student set up in it, so a teacher can send "open this, press → and watch d".
//!
//! # Format
//!
//! ```text
//! #v1/lines/from=0,0/to=8,3/tie=diagonal/step=3/check=…
//! #v1/circles/center=0,0/r=10/variant=float/step=2/duplicates=on/check=…
//! #v1/transforms/steps=T(3,0,0)*Rz(30)*!S(2,1,1)/object=f/point=1,1,0/…/view=0,89,1/check=…
//! #v1/illumination/scene=phong_sphere~<patch>/present=on/theme=dark/check=…
//! #v1/shading/scene=mach_bands/scanline=0.3/trace=normals/step=12/check=…
//! ```
//!
//! Segments are separated by `/`: the version `v1` ([`LINK_VERSION`]), the lesson's id from the
//! registry ([`LessonId::id`]), then `key=value` fields in any order. Values are readable where
//! they can be: integers, numbers written so they read back bit for bit ([`text::number`]),
//! the names the CLI takes, the transform stack in the notes' product notation (`!` marks a step
//! left out of the product); a scene is a shipped preset's name plus a compact patch
//! ([`scene`]). The options `present=on|off` (presentation mode), `theme=light|dark`,
//! `embed=on|off` (the lesson alone, for a course page's iframe), `lessons=lines,circles`
//! (the lessons the list offers), `lock=from,to` (fields its readers cannot change, see
//! [`Lock`]) and `exercise=SEED` with an optional `level=1|2|3` (the lesson's "Your turn"
//! exercise with that seed, see [`ExerciseLink`]) may follow any lesson. The last field, `check=`, is a short hash of the rest: a link changed on
//! the way still opens, but says so. Percent-encoding, which some mail and chat programs add
//! to the whole link, `#` included, is undone before anything else is read; anything before the
//! `#` (the page's address, or `rasterlab:` on the desktop) is ignored.
//!
//! # A link means the same setup for years
//!
//! A field a link leaves out has the value [`v1`] fixed for it, and a scene name means the
//! scene [`v1`] keeps under that name: what a link opens depends on the link alone, not on the
//! reader's own work nor on this release's presets and defaults. So `#v1/lines/step=3`, typed
//! by hand, is Figure 1's line at step 3 for everyone.
//!
//! # Reading never loses work silently
//!
//! [`parse`] fails only when the link names no lesson. Otherwise [`Parsed::open`] reads the
//! fields: each is checked with the lesson's own rules (NaN, too large, out of range, unknown
//! names are refused by name); a refused or unknown field keeps v1's value and is named in
//! [`Opened::problem`], one line, as are a check that does not match and a link from a newer
//! version (read as far as it can be). Fields that each read well but together make a setup
//! the lesson cannot show leave the reader's setup as it was.
//!
//! Writing then reading gives back the same setup ([`Link::fragment`], tested by property over
//! generated setups in `tests/core/link.rs`).

pub mod deck;
mod lock;
pub mod qr;
pub use lock::Lock;
pub mod scene;
mod setups;
pub use setups::LinkSetup;
use setups::Out;
pub mod text;
pub mod v1;

use crate::accuracy::Topic;
#[cfg(doc)]
use crate::lessons::Check;
use crate::lessons::achromatic::AchromaticLesson;
use crate::lessons::circles::CircleSetup;
use crate::lessons::colour::ColourLesson;
use crate::lessons::exercise::Level;
use crate::lessons::lines::LineSetup;
use crate::lessons::registry::{LessonId, lesson_table};
use crate::lessons::shading::ShadingLesson;
use crate::lessons::transforms::{Camera, TransformLesson};
use crate::lessons::viewing::ViewingLesson;
use crate::scene::Scene;
use text::{Fields, flag, parse_flag, parse_name};

/// The link format this version writes, and the newest it reads in full.
pub const LINK_VERSION: u32 = 1;

/// The longest link read: far beyond any setup, short enough that reading costs nothing.
pub const MAX_LINK_BYTES: usize = 16 * 1024;

/// The Lines lesson's linked setup: what undo restores, and the step shown.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LinesSetup {
    /// Endpoints, tie rule, reverse overlay.
    pub setup: LineSetup,
    /// Decisions made, at most the line's decision count.
    pub step: u64,
}

/// The Circles lesson's linked setup: what undo restores, and the step shown.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct CirclesSetup {
    /// Centre, radius, variant, duplicates overlay.
    pub setup: CircleSetup,
    /// Decisions made, at most the circle's decision count.
    pub step: u64,
}

/// The Transforms lesson's linked setup: the lesson state (what undo restores) and the view.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TransformsSetup {
    /// The step stack and the affine-space inputs.
    pub lesson: TransformLesson,
    /// How the cube view looks at the object.
    pub camera: Camera,
}

/// The link's part of [`lesson_table`]: one [`Setup`] variant per lesson, holding the type
/// its entry names.
macro_rules! setups {
    ($($(#[$doc:meta])* $lesson:ident {
        id: $id:ident, title: $title:literal, section: $section:literal,
        setup: $setup:ty, ui: $ui:ident, saved: $saved:ident $(,)?
    }),+ $(,)?) => {
        /// One lesson's setup, as a link carries it.
        #[derive(Clone, Debug, PartialEq)]
        pub enum Setup {
            $($(#[$doc])* $lesson($setup),)+
        }

        impl Setup {
            /// The lesson this setup belongs to.
            pub fn lesson(&self) -> LessonId {
                match self {
                    $(Setup::$lesson(_) => LessonId::$lesson,)+
                }
            }

            /// A fresh lesson's setup: the lesson as it first opens (what Reset shows, and
            /// the base a link to another lesson is read over).
            pub fn default_of(lesson: LessonId) -> Setup {
                match lesson {
                    $(LessonId::$lesson => Setup::$lesson(LinkSetup::fresh()),)+
                }
            }

            /// The setup as its lesson checks it ([`Check`]).
            pub fn check(&self) -> Result<(), String> {
                match self {
                    $(Setup::$lesson(s) => s.check_setup(),)+
                }
            }

            fn write(&self, out: &mut setups::Out) {
                match self {
                    $(Setup::$lesson(s) => s.write(out),)+
                }
            }

            fn read(&mut self, fields: &mut Fields) {
                match self {
                    $(Setup::$lesson(s) => s.read(fields),)+
                }
            }

            fn keys(&self) -> Vec<&'static str> {
                match self {
                    $(Setup::$lesson(s) => s.keys(),)+
                }
            }
        }
    };
}

lesson_table!(setups);

/// The app-wide options a link may set; `None` leaves the reader's own choice.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Options {
    /// Presentation mode on or off.
    pub presentation: Option<bool>,
    /// The dark theme (`true`) or the light one.
    pub dark: Option<bool>,
    /// Embedded in a course page (`embed=on`): the lesson alone, without the menu bar, the
    /// lesson list or the first page.
    pub embed: Option<bool>,
    /// The lessons the list offers (`lessons=lines,circles`); `None` offers all.
    pub lessons: Option<LessonSet>,
    /// The fields of the setup that its readers cannot change (`lock=from,to`).
    pub lock: Option<Lock>,
    /// The exercise the lesson opens in (`exercise=SEED`, `level=N`).
    pub exercise: Option<ExerciseLink>,
}

/// A link's exercise: the lesson opens in its "Your turn" mode with the teacher's seed (and
/// level) filled in, and asks for the student's name, which deals each student a case of their
/// own.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ExerciseLink {
    /// The teacher's seed (`exercise=SEED`, any `u64`).
    pub seed: u64,
    /// The level (`level=1|2|3`); `None` leaves the panel's own.
    pub level: Option<Level>,
}

impl ExerciseLink {
    /// Reads `exercise=` and `level=`'s values: a seed in `0..=u64::MAX`, a level 1 to 3;
    /// refused in one line for a lesson with no exercise.
    fn parse(
        seed: &str,
        level: Option<&str>,
        lesson: LessonId,
    ) -> Result<ExerciseLink, (&'static str, String)> {
        if !crate::lessons::exercise::lessons().any(|l| l == lesson) {
            return Err(("exercise", "this lesson has no exercise".to_owned()));
        }
        let seed = seed.trim().parse::<u64>().map_err(|_| {
            (
                "exercise",
                format!(
                    "{} is not a seed (a whole number from 0 to {})",
                    crate::num::quote(seed),
                    u64::MAX
                ),
            )
        })?;
        let level = level
            .map(|text| {
                text.trim()
                    .parse::<u8>()
                    .ok()
                    .and_then(Level::from_number)
                    .ok_or_else(|| {
                        (
                            "level",
                            format!("{} is not a level (1, 2 or 3)", crate::num::quote(text)),
                        )
                    })
            })
            .transpose()?;
        Ok(ExerciseLink { seed, level })
    }
}

/// Every lesson's id, for the line that says a link's lesson is not one: `lines, circles, …`.
fn lesson_ids() -> String {
    let ids: Vec<&str> = LessonId::ALL.iter().map(|l| l.id()).collect();
    ids.join(", ")
}

/// A set of lessons, as a link's `lessons=` names them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LessonSet(u16);

const _: () = assert!(LessonId::ALL.len() <= 16, "a LessonSet holds 16 lessons");

impl LessonSet {
    /// The set of `lessons`.
    pub fn of(lessons: impl IntoIterator<Item = LessonId>) -> LessonSet {
        LessonSet(
            lessons
                .into_iter()
                .fold(0, |set, l| set | 1 << l.position()),
        )
    }

    /// Whether `lesson` is in the set.
    pub fn contains(self, lesson: LessonId) -> bool {
        self.0 & 1 << lesson.position() != 0
    }

    /// The set with `lesson` in it too.
    pub fn with(self, lesson: LessonId) -> LessonSet {
        LessonSet(self.0 | 1 << lesson.position())
    }

    /// The lessons in the set, in the navigator's order.
    pub fn iter(self) -> impl Iterator<Item = LessonId> {
        LessonId::ALL.into_iter().filter(move |&l| self.contains(l))
    }

    /// `lines,circles`, as a link writes it.
    fn write(self) -> String {
        self.iter().map(LessonId::id).collect::<Vec<_>>().join(",")
    }

    /// Reads `lines,circles`: at least one lesson, each by its id.
    fn parse(text: &str) -> Result<LessonSet, String> {
        let mut set = LessonSet(0);
        for id in text.split(',') {
            let lesson = LessonId::from_id(id)
                .ok_or_else(|| format!("'{id}' is not one of {}", lesson_ids()))?;
            set = set.with(lesson);
        }
        Ok(set)
    }
}

/// A lesson's setup and the options to open it with.
#[derive(Clone, Debug, PartialEq)]
pub struct Link {
    /// The lesson and its setup.
    pub setup: Setup,
    /// Presentation mode and theme.
    pub options: Options,
}

impl Link {
    /// The fragment, `#` included: `#v1/lines/from=0,0/to=8,3/tie=diagonal/step=0`.
    pub fn fragment(&self) -> String {
        let mut out = Vec::new();
        self.setup.write(&mut out);
        self.fragment_of(out)
    }

    /// The shortest fragment that opens the same setup: the fields whose text differs from
    /// [`v1`]'s setup of the lesson (a field left out reads as v1's), `#v1/lines/step=3/check=…`.
    /// For a QR code, where every character makes the code denser.
    pub fn short_fragment(&self) -> String {
        self.fragment_of(self.setup.short_fields())
    }

    /// The fragment of the setup's fields `out` and the options.
    fn fragment_of(&self, mut out: Out) -> String {
        if let Some(on) = self.options.presentation {
            out.push(("present", flag(on).to_owned()));
        }
        if let Some(dark) = self.options.dark {
            out.push(("theme", if dark { "dark" } else { "light" }.to_owned()));
        }
        if let Some(on) = self.options.embed {
            out.push(("embed", flag(on).to_owned()));
        }
        if let Some(lessons) = self.options.lessons {
            out.push(("lessons", lessons.write()));
        }
        if let Some(lock) = self.options.lock {
            out.push(("lock", lock.write()));
        }
        if let Some(exercise) = self.options.exercise {
            out.push(("exercise", exercise.seed.to_string()));
            if let Some(level) = exercise.level {
                out.push(("level", level.number().to_string()));
            }
        }
        let body = format!(
            "v{LINK_VERSION}/{}",
            fields_text(self.setup.lesson().id(), &out)
        );
        format!("#{body}/check={}", check(&body))
    }
}

impl Setup {
    /// The setup's fields whose text differs from [`v1`]'s setup of the lesson: with the
    /// lesson's id, what [`parse`] reads back to this setup.
    fn short_fields(&self) -> Out {
        let mut fields = Vec::new();
        self.write(&mut fields);
        let mut fresh = Vec::new();
        v1::default_of(self.lesson()).write(&mut fresh);
        fields.retain(|f| !fresh.contains(f));
        fields
    }
}

/// `lines/from=0,0/step=3`: an id and its fields, as a link writes them.
fn fields_text(id: &str, fields: &Out) -> String {
    let mut text = id.to_owned();
    for (key, value) in fields {
        text.push('/');
        text.push_str(key);
        text.push('=');
        text.push_str(value);
    }
    text
}

/// The check at the end of a link: 24 bits of FNV-1a over the text before it, in hex. It
/// catches a link cut short or changed on its way (a chat program wrapping or truncating it);
/// it is no protection against anyone, and a link edited by hand still opens, with a note.
fn check(body: &str) -> String {
    let hash = body.bytes().fold(0x811c_9dc5u32, |h, b| {
        (h ^ u32::from(b)).wrapping_mul(0x0100_0193)
    });
    format!("{:06x}", hash & 0xff_ffff)
}

/// A link whose lesson is known, its fields not yet read.
#[derive(Debug)]
pub struct Parsed {
    lesson: LessonId,
    fields: Fields,
    options: Options,
}

/// What opening a link gives: the setup to show, and one line on what could not be read.
#[derive(Clone, Debug, PartialEq)]
pub struct Opened {
    /// The setup, every unreadable field kept from the base.
    pub link: Link,
    /// `None` when the whole link was read; otherwise what was not, in one line.
    pub problem: Option<String>,
}

/// The segments of a link after its version (the lesson's id first), with what was wrong with
/// its frame: a check that does not match, a newer version. Undoes percent-encoding, ignores
/// anything before the `#`, and refuses a text too long to be a link.
fn frame(text: &str) -> Result<(Vec<String>, Vec<String>), String> {
    if text.len() > 3 * MAX_LINK_BYTES {
        return Err(format!(
            "the link is {} bytes long; a setup's link is at most {MAX_LINK_BYTES}",
            crate::num::count(text.len() as u64)
        ));
    }
    // First, since the `#` itself may be encoded; no field of a link holds a `#`, so the
    // fragment is what follows the last one.
    let decoded = percent_encoding::percent_decode_str(text).decode_utf8_lossy();
    let fragment = decoded
        .rsplit_once('#')
        .map_or(&*decoded, |(_, f)| f)
        .trim();
    if fragment.len() > MAX_LINK_BYTES {
        return Err(format!(
            "the link is {} bytes long; a setup's link is at most {MAX_LINK_BYTES}",
            crate::num::count(fragment.len() as u64)
        ));
    }
    let mut problems = Vec::new();
    // A link without a check is one typed by hand: it is read as it is, without a word.
    let body = match fragment.rsplit_once("/check=") {
        Some((body, sum)) if sum == check(body) => body,
        Some((body, _)) => {
            problems.push(
                "the link was changed or cut short after it was made (its check does not \
                 match), so its fields were read as they are"
                    .to_owned(),
            );
            body
        }
        None => fragment,
    };
    let mut segments = body.split('/').filter(|s| !s.is_empty()).peekable();
    let version = segments
        .peek()
        .and_then(|s| s.strip_prefix('v'))
        .and_then(|v| v.parse::<u32>().ok());
    if let Some(version) = version {
        segments.next();
        if version > LINK_VERSION {
            problems.push(format!(
                "the link is version {version}, newer than this rasterlab reads in full \
                 ({LINK_VERSION})"
            ));
        }
    }
    Ok((segments.map(str::to_owned).collect(), problems))
}

/// Reads the lesson, version and options of a link: a full address (anything before `#` is
/// ignored) or the bare fragment, either of them percent-encoded or not. Fails, with one line,
/// only when no lesson can be named.
pub fn parse(text: &str) -> Result<Parsed, String> {
    let (segments, problems) = frame(text)?;
    let mut segments = segments.iter().map(String::as_str);
    let lesson = match segments.next() {
        None => {
            return Err(format!(
                "the link names no lesson (one of {})",
                lesson_ids()
            ));
        }
        Some(id) => LessonId::from_id(id).ok_or_else(|| {
            format!(
                "the link names no lesson: '{id}' is not one of {}",
                lesson_ids()
            )
        })?,
    };
    let mut fields = Fields::new(segments);
    fields.problems.splice(0..0, problems);
    let mut options = Options::default();
    if let Some(text) = fields.take("present") {
        match parse_flag(&text) {
            Ok(on) => options.presentation = Some(on),
            Err(why) => fields.refuse("present", &why),
        }
    }
    if let Some(text) = fields.take("theme") {
        match parse_name(&text, &[("light", false), ("dark", true)]) {
            Ok(dark) => options.dark = Some(dark),
            Err(why) => fields.refuse("theme", &why),
        }
    }
    if let Some(text) = fields.take("embed") {
        match parse_flag(&text) {
            Ok(on) => options.embed = Some(on),
            Err(why) => fields.refuse("embed", &why),
        }
    }
    if let Some(text) = fields.take("lessons") {
        match LessonSet::parse(&text) {
            // The lesson the link opens is always offered.
            Ok(set) => options.lessons = Some(set.with(lesson)),
            Err(why) => fields.refuse("lessons", &why),
        }
    }
    if let Some(text) = fields.take("lock") {
        match Lock::parse(&text, lesson) {
            Ok(lock) => options.lock = Some(lock),
            Err(why) => fields.refuse("lock", &why),
        }
    }
    let level = fields.take("level");
    match (fields.take("exercise"), level) {
        (Some(seed), level) => match ExerciseLink::parse(&seed, level.as_deref(), lesson) {
            Ok(exercise) => options.exercise = Some(exercise),
            Err((key, why)) => fields.refuse(key, &why),
        },
        (None, Some(_)) => fields.refuse("level", "a level goes with an exercise=SEED"),
        (None, None) => {}
    }
    Ok(Parsed {
        lesson,
        fields,
        options,
    })
}

impl Parsed {
    /// The lesson the link names.
    pub fn lesson(&self) -> LessonId {
        self.lesson
    }

    /// Reads the setup over v1's setup of the lesson ([`v1::default_of`]); `base`, the
    /// lesson's setup as the reader has it, is kept whole when the fields together make a
    /// setup the lesson cannot show.
    pub fn open(self, base: Setup) -> Opened {
        let lesson = self.lesson;
        let (link, problems) = self.open_with_problems(base);
        let problem = (!problems.is_empty()).then(|| {
            format!(
                "The link to {} could not be read in full: {}. The rest was opened; Ctrl+Z \
                 goes back.",
                lesson.title(),
                problems.join("; ")
            )
        });
        Opened { link, problem }
    }

    /// [`Parsed::open`], giving each problem as a short phrase ("step: 9 is past the last
    /// decision (8)") for a reader that words the line itself, as a deck does.
    fn open_with_problems(mut self, base: Setup) -> (Link, Vec<String>) {
        let mut setup = v1::default_of(self.lesson);
        setup.read(&mut self.fields);
        self.fields.finish();
        // Fields that each read well may still make a setup the lesson cannot show.
        if let Err(why) = setup.check() {
            self.fields
                .problems
                .push(format!("{why}, so none of its fields were taken"));
            setup = if base.lesson() == self.lesson {
                base
            } else {
                Setup::default_of(self.lesson)
            };
        }
        let link = Link {
            setup,
            options: self.options,
        };
        (link, self.fields.problems)
    }
}

/// Parses and opens `text` over the named lesson's default setup: what a link means by itself,
/// for the CLI and tests.
pub fn decode(text: &str) -> Result<Opened, String> {
    let parsed = parse(text)?;
    let base = Setup::default_of(parsed.lesson());
    Ok(parsed.open(base))
}

#[cfg(test)]
mod tests {
    use glam::IVec2;

    use super::*;

    #[test]
    fn the_figure_1_link_reads_as_written() {
        let written = "#v1/lines/from=0,0/to=8,3/tie=diagonal/step=3";
        let opened = decode(written).unwrap();
        assert_eq!(opened.problem, None, "a link typed by hand has no check");
        let Setup::Lines(s) = opened.link.setup else {
            panic!("not Lines")
        };
        assert_eq!(
            (s.setup.from, s.setup.to, s.step),
            (IVec2::ZERO, IVec2::new(8, 3), 3)
        );
        let fragment = opened.link.fragment();
        assert_eq!(
            fragment,
            format!("{written}/check={}", check(&written[1..]))
        );
        assert_eq!(decode(&fragment).unwrap().problem, None);
    }

    #[test]
    fn anything_before_the_hash_is_ignored_and_percent_encoding_undone() {
        let sum = check("v1/accuracy/topic=shading");
        for text in [
            format!("https://example.org/rasterlab/?x=1#v1/accuracy/topic=shading/check={sum}"),
            format!("rasterlab:#v1/accuracy/topic=shading/check={sum}"),
            format!("  v1/accuracy/topic%3Dshading/check%3D{sum} "),
            format!("%23v1%2Faccuracy%2Ftopic%3Dshading%2Fcheck%3D{sum}"),
            "https%3A%2F%2Fexample.org%2F%3Fq%3D%2523%23v1%2Faccuracy%2Ftopic%3Dshading".to_owned(),
        ] {
            let text = text.as_str();
            let opened = decode(text).unwrap();
            assert_eq!(opened.problem, None, "{text}");
            assert_eq!(opened.link.setup, Setup::Accuracy(Topic::Shading), "{text}");
        }
    }
}
