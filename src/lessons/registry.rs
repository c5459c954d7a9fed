//! The one list of lessons: each has a stable id (used in links, saved state and tests), a title
//! and the notes' section, in the navigator's order. Adding a lesson starts with one entry in
//! [`LessonId::ALL`] and its arm in [`LessonId::info`]; the compiler then points at every match
//! that must learn about it.
//!
//! Ids are never renumbered or reused: a saved state or a link names its lesson by
//! [`LessonId::id`], not by position, so reordering the navigator breaks nothing.

use serde::{Deserialize, Deserializer, Serialize, Serializer};

/// A lesson of the course.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum LessonId {
    /// §1, the midpoint line.
    #[default]
    Lines,
    /// §2, the midpoint circle.
    Circles,
    /// §3, transformations.
    Transforms,
    /// §4, viewing and projection.
    Viewing,
    /// §5.1, achromatic light.
    Achromatic,
    /// §5.2, colour.
    Colour,
    /// §5.3–5.4, illumination.
    Illumination,
    /// §5.5, shading.
    Shading,
    /// Every section: the cost of accuracy.
    Accuracy,
}

/// What the navigator, links and the CLI say about a lesson.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LessonInfo {
    /// The stable id: lower case, no spaces, as links and saved state write it.
    pub id: &'static str,
    /// The navigator's label.
    pub title: &'static str,
    /// The notes' section, e.g. "§1".
    pub section: &'static str,
}

impl LessonId {
    /// Every lesson, in the navigator's order (Ctrl+1 … Ctrl+9 follow it).
    pub const ALL: [LessonId; 9] = [
        LessonId::Lines,
        LessonId::Circles,
        LessonId::Transforms,
        LessonId::Viewing,
        LessonId::Achromatic,
        LessonId::Colour,
        LessonId::Illumination,
        LessonId::Shading,
        LessonId::Accuracy,
    ];

    /// The lesson's id, title and section.
    pub const fn info(self) -> LessonInfo {
        let (id, title, section) = match self {
            LessonId::Lines => ("lines", "Lines", "§1"),
            LessonId::Circles => ("circles", "Circles", "§2"),
            LessonId::Transforms => ("transforms", "Transforms", "§3"),
            LessonId::Viewing => ("viewing", "Viewing", "§4"),
            LessonId::Achromatic => ("achromatic", "Achromatic light", "§5.1"),
            LessonId::Colour => ("colour", "Colour", "§5.2"),
            LessonId::Illumination => ("illumination", "Illumination", "§5.3"),
            LessonId::Shading => ("shading", "Shading", "§5.5"),
            LessonId::Accuracy => ("accuracy", "Cost of accuracy", "§1–5"),
        };
        LessonInfo { id, title, section }
    }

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
    pub fn position(self) -> usize {
        // Every variant is in ALL (checked by a test), so the fallback is never taken.
        LessonId::ALL.iter().position(|&l| l == self).unwrap_or(0)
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
