//! The one table of lessons: each has a stable id (used in links, saved state, storage keys,
//! the app's field and module, and its docs/lessons page), a title and the notes' section, in
//! the navigator's order. Adding a lesson is one entry in [`lesson_table`]; the enum, the
//! navigator, the shortcuts, the link [`crate::link::Setup`] and the app's saved state are made
//! from it, and the compiler points at every other `match` that must learn about the lesson.
//!
//! Ids are never renumbered or reused: a saved state or a link names its lesson by
//! [`LessonId::id`], not by position, so reordering the navigator breaks nothing.

use serde::{Deserialize, Deserializer, Serialize, Serializer};

/// Hands every lesson's entry, in the navigator's order, to the macro `$then`.
///
/// An entry is `Variant { id, title, section, setup, ui, saved }`: `id` is the stable id
/// (lower case, never changed: links and saved state hold it), `setup` the type a link carries
/// ([`crate::link::LinkSetup`]), `ui` and `saved` the app's lesson and its saved form in
/// `crate::app::lessons::<id>` (named only by the `gui` feature's code).
macro_rules! lesson_table {
    ($then:ident) => {
        $then! {
            /// §1, the midpoint line.
            Lines { id: lines, title: "Lines", section: "§1",
                setup: LinesSetup, ui: LinesUi, saved: LinesSaved },
            /// §2, the midpoint circle.
            Circles { id: circles, title: "Circles", section: "§2",
                setup: CirclesSetup, ui: CirclesUi, saved: CirclesSaved },
            /// §3, transformations.
            Transforms { id: transforms, title: "Transforms", section: "§3",
                setup: TransformsSetup, ui: TransformsUi, saved: TransformsSaved },
            /// §4, viewing and projection.
            Viewing { id: viewing, title: "Viewing", section: "§4",
                setup: ViewingLesson, ui: ViewingUi, saved: ViewingSaved },
            /// §5.1, achromatic light.
            Achromatic { id: achromatic, title: "Achromatic light", section: "§5.1",
                setup: AchromaticLesson, ui: AchromaticUi, saved: AchromaticSaved },
            /// §5.2, colour.
            Colour { id: colour, title: "Colour", section: "§5.2",
                setup: ColourLesson, ui: ColourUi, saved: ColourSaved },
            /// §5.3–5.4, illumination: a link carries the scene.
            Illumination { id: illumination, title: "Illumination", section: "§5.3",
                setup: Scene, ui: IlluminationUi, saved: IlluminationSaved },
            /// §5.5, shading.
            Shading { id: shading, title: "Shading", section: "§5.5",
                setup: ShadingLesson, ui: ShadingUi, saved: ShadingSaved },
            /// Every section: the cost of accuracy; a link carries the topic shown.
            Accuracy { id: accuracy, title: "Cost of accuracy", section: "§1–5",
                setup: Topic, ui: AccuracyUi, saved: AccuracySaved },
        }
    };
}
pub(crate) use lesson_table;

/// What the navigator, links and the CLI say about a lesson.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LessonInfo {
    /// The stable id: lower case, no spaces, as links and saved state write it.
    pub id: &'static str,
    /// The navigator's label.
    pub title: &'static str,
    /// The notes' section, e.g. "§1".
    pub section: &'static str,
    /// The lesson's page, docs/lessons/<id>.md, compiled in.
    pub page: &'static str,
}

/// The registry's part of [`lesson_table`]: the enum, its order and its info.
macro_rules! lesson_ids {
    ($($(#[$doc:meta])* $lesson:ident {
        id: $id:ident, title: $title:literal, section: $section:literal,
        setup: $setup:ty, ui: $ui:ident, saved: $saved:ident $(,)?
    }),+ $(,)?) => {
        /// A lesson of the course; the variants' order is the table's, so a lesson's
        /// discriminant is its position in [`LessonId::ALL`].
        #[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
        pub enum LessonId {
            #[default]
            $($(#[$doc])* $lesson,)+
        }

        impl LessonId {
            /// Every lesson, in the navigator's order (Ctrl+1 … follow it).
            pub const ALL: [LessonId; [$(LessonId::$lesson),+].len()] = [$(LessonId::$lesson),+];

            /// The lesson's id, title, section and page.
            pub const fn info(self) -> LessonInfo {
                match self {
                    $(LessonId::$lesson => LessonInfo {
                        id: stringify!($id),
                        title: $title,
                        section: $section,
                        page: include_str!(concat!("../../docs/lessons/", stringify!($id), ".md")),
                    },)+
                }
            }
        }
    };
}

lesson_table!(lesson_ids);

// Each lesson's position is its place in ALL, which the navigator, the guide and the
// shortcuts index by.
const _: () = {
    let mut i = 0;
    while i < LessonId::ALL.len() {
        assert!(LessonId::ALL[i].position() == i);
        i += 1;
    }
};

impl LessonId {
    /// The stable id, e.g. "lines".
    pub const fn id(self) -> &'static str {
        self.info().id
    }

    /// The navigator's label, e.g. "Lines".
    pub const fn title(self) -> &'static str {
        self.info().title
    }

    /// The notes' section, e.g. "§1".
    pub const fn section(self) -> &'static str {
        self.info().section
    }

    /// The lesson with this [`LessonId::id`], if any.
    pub fn from_id(id: &str) -> Option<LessonId> {
        LessonId::ALL.into_iter().find(|l| l.id() == id)
    }

    /// The position in [`LessonId::ALL`]: 0 for the first lesson.
    pub const fn position(self) -> usize {
        // The enum and ALL are made from the same table in the same order.
        self as usize
    }
}

/// Saved as its id, a string, so a reordered or extended registry still reads old saves.
impl Serialize for LessonId {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.id())
    }
}

/// Never fails: anything but a known id (an older save's numeric index, an id from a newer
/// version, a typo) reads as Lines, so one unreadable field never costs the rest of a saved
/// state.
impl<'de> Deserialize<'de> for LessonId {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(AnyLesson)
    }
}

/// Reads any value as a lesson, falling back to Lines.
struct AnyLesson;

impl<'de> serde::de::Visitor<'de> for AnyLesson {
    type Value = LessonId;

    fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str("a lesson id")
    }

    fn visit_str<E: serde::de::Error>(self, v: &str) -> Result<LessonId, E> {
        Ok(LessonId::from_id(v).unwrap_or_default())
    }

    fn visit_bool<E: serde::de::Error>(self, _: bool) -> Result<LessonId, E> {
        Ok(LessonId::default())
    }

    fn visit_i64<E: serde::de::Error>(self, _: i64) -> Result<LessonId, E> {
        Ok(LessonId::default())
    }

    fn visit_u64<E: serde::de::Error>(self, _: u64) -> Result<LessonId, E> {
        Ok(LessonId::default())
    }

    fn visit_f64<E: serde::de::Error>(self, _: f64) -> Result<LessonId, E> {
        Ok(LessonId::default())
    }

    fn visit_unit<E: serde::de::Error>(self) -> Result<LessonId, E> {
        Ok(LessonId::default())
    }

    fn visit_none<E: serde::de::Error>(self) -> Result<LessonId, E> {
        Ok(LessonId::default())
    }

    fn visit_some<D: Deserializer<'de>>(self, d: D) -> Result<LessonId, D::Error> {
        d.deserialize_any(AnyLesson)
    }

    fn visit_seq<A: serde::de::SeqAccess<'de>>(self, mut seq: A) -> Result<LessonId, A::Error> {
        while seq.next_element::<serde::de::IgnoredAny>()?.is_some() {}
        Ok(LessonId::default())
    }

    fn visit_map<A: serde::de::MapAccess<'de>>(self, mut map: A) -> Result<LessonId, A::Error> {
        while map
            .next_entry::<serde::de::IgnoredAny, serde::de::IgnoredAny>()?
            .is_some()
        {}
        Ok(LessonId::default())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ids_are_unique_and_read_back() {
        for (i, lesson) in LessonId::ALL.into_iter().enumerate() {
            assert_eq!(LessonId::from_id(lesson.id()), Some(lesson));
            assert_eq!(lesson.position(), i);
            let id = lesson.id();
            assert!(id.bytes().all(|b| b.is_ascii_lowercase()), "{id}");
        }
        assert_eq!(LessonId::from_id("Lines"), None);
    }

    /// The app saves with RON (eframe's storage); older versions saved the lesson as an index.
    #[derive(Debug, Default, Serialize, Deserialize)]
    #[serde(default)]
    struct SavedLike {
        current: LessonId,
        other: u32,
    }

    #[test]
    fn saved_ids_read_back_and_anything_else_reads_as_lines() {
        let text = ron::to_string(&SavedLike {
            current: LessonId::Shading,
            other: 7,
        })
        .unwrap();
        assert_eq!(text, r#"(current:"shading",other:7)"#);
        let back: SavedLike = ron::from_str(&text).unwrap();
        assert_eq!((back.current, back.other), (LessonId::Shading, 7));
        for old in [
            "(current:3,other:7)",
            r#"(current:"nine",other:7)"#,
            "(current:-1,other:7)",
            "(current:[1,2],other:7)",
            "(current:Shading,other:7)",
            "(current:(a:1),other:7)",
        ] {
            let back: SavedLike = ron::from_str(old).unwrap();
            assert_eq!((back.current, back.other), (LessonId::Lines, 7), "{old}");
        }
    }
}
