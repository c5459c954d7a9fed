//! `lock=from,to`: fields of a linked setup that its readers cannot change.
//!
//! A teacher who sends "step this line" may want the line itself to stay the one sent. The
//! locked fields are named by their link keys (or `lock=all`, every field of the lesson), and
//! [`Lock::hold`] puts their linked values back over any setup that changed them, whatever
//! changed them: a control, a drag on the canvas, a preset, undo.

use super::text::Fields;
use super::{Out, Setup};
use crate::lessons::registry::LessonId;

/// The locked fields of a lesson, as bits over its keys in [`Setup::keys`] order.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Lock {
    lesson: LessonId,
    bits: u32,
}

impl Lock {
    /// Reads `from,to` or `all` for `lesson`: at least one key, each one of the lesson's.
    pub(super) fn parse(text: &str, lesson: LessonId) -> Result<Lock, String> {
        let keys = Setup::default_of(lesson).keys();
        if text == "all" {
            let bits = (1u32 << keys.len()) - 1;
            return Ok(Lock { lesson, bits });
        }
        let mut bits = 0;
        for key in text.split(',') {
            let i = keys.iter().position(|k| *k == key).ok_or_else(|| {
                format!(
                    "'{key}' is not a field of {} (one of {}, or all)",
                    lesson.title(),
                    keys.join(", ")
                )
            })?;
            bits |= 1 << i;
        }
        Ok(Lock { lesson, bits })
    }

    /// `from,to`, as a link writes it.
    pub(super) fn write(self) -> String {
        self.keys().join(",")
    }

    /// The lesson whose fields are locked.
    pub fn lesson(self) -> LessonId {
        self.lesson
    }

    /// The locked keys, in the order the lesson's links write them.
    pub fn keys(self) -> Vec<&'static str> {
        let keys = Setup::default_of(self.lesson).keys();
        keys.into_iter()
            .enumerate()
            .filter(|(i, _)| self.bits & 1 << i != 0)
            .map(|(_, k)| k)
            .collect()
    }

    /// Whether the field `key` is locked.
    pub fn holds(self, key: &str) -> bool {
        self.keys().contains(&key)
    }

    /// `now` with the locked fields put back as `linked` has them, or `None` if they are as
    /// linked already. Fields that no longer make a setup together with the rest (a locked
    /// step past the end of a line made shorter) give back `linked` whole.
    pub fn hold(self, linked: &Setup, now: &Setup) -> Option<Setup> {
        let lesson = self.lesson;
        if linked.lesson() != lesson || now.lesson() != lesson {
            return None;
        }
        let locked = self.keys();
        let written = |s: &Setup| {
            let mut out = Out::new();
            s.write(&mut out);
            out
        };
        let (pinned, current) = (written(linked), written(now));
        let of = |out: &Out, key: &str| out.iter().find(|(k, _)| *k == key).cloned();
        if locked.iter().all(|k| of(&pinned, k) == of(&current, k)) {
            return None;
        }
        let held: Vec<String> = current
            .iter()
            .filter(|(k, _)| !locked.contains(k))
            .chain(pinned.iter().filter(|(k, _)| locked.contains(k)))
            .map(|(k, v)| format!("{k}={v}"))
            .collect();
        let mut fields = Fields::new(held.iter().map(String::as_str));
        let mut setup = Setup::default_of(lesson);
        // Read over the fresh lesson, as a link is: a field left out is the lesson's own.
        setup.read(&mut fields);
        fields.finish();
        Some(if fields.problems.is_empty() && setup.check().is_ok() {
            setup
        } else {
            linked.clone()
        })
    }
}

#[cfg(test)]
mod tests {
    use glam::IVec2;

    use super::*;
    use crate::link::decode;

    fn lines(link: &str) -> (Setup, Lock) {
        let opened = decode(link).unwrap();
        assert_eq!(opened.problem, None, "{link}");
        (opened.link.setup, opened.link.options.lock.unwrap())
    }

    #[test]
    fn locked_fields_come_back_and_the_rest_stays_as_edited() {
        let (linked, lock) = lines("#v1/lines/from=0,0/to=8,3/step=2/lock=from,to");
        assert_eq!(lock.keys(), ["from", "to"]);
        assert!(lock.holds("to") && !lock.holds("step"));
        let Setup::Lines(mut edited) = linked.clone() else {
            unreachable!()
        };
        edited.step = 5;
        assert_eq!(
            lock.hold(&linked, &Setup::Lines(edited)),
            None,
            "step is free"
        );
        edited.setup.to = IVec2::new(20, 3);
        edited.setup.show_reverse = true;
        let Some(Setup::Lines(held)) = lock.hold(&linked, &Setup::Lines(edited)) else {
            panic!("the moved endpoint is put back")
        };
        assert_eq!(held.setup.to, IVec2::new(8, 3));
        assert_eq!((held.step, held.setup.show_reverse), (5, true));
    }

    #[test]
    fn a_locked_field_left_out_of_the_link_is_held_too() {
        let (linked, lock) = lines("#v1/lines/lock=all");
        let Setup::Lines(mut edited) = linked.clone() else {
            unreachable!()
        };
        edited.setup.show_reverse = true;
        assert_eq!(
            lock.hold(&linked, &Setup::Lines(edited)),
            Some(linked.clone())
        );
    }

    #[test]
    fn a_lock_that_cannot_stand_with_the_edit_gives_back_the_link() {
        let (linked, lock) = lines("#v1/lines/from=0,0/to=8,3/step=7/lock=step");
        let Setup::Lines(mut edited) = linked.clone() else {
            unreachable!()
        };
        edited.setup.to = IVec2::new(2, 1);
        edited.step = 1;
        assert_eq!(lock.hold(&linked, &Setup::Lines(edited)), Some(linked));
    }

    #[test]
    fn unknown_keys_are_refused_by_name() {
        let opened = decode("#v1/lines/lock=from,colour").unwrap();
        assert_eq!(opened.link.options.lock, None);
        let problem = opened.problem.unwrap();
        assert!(
            problem.contains("lock: 'colour' is not a field of Lines"),
            "{problem}"
        );
        let fragment = decode("#v1/circles/lock=r").unwrap().link.fragment();
        assert!(fragment.contains("/lock=r/"), "{fragment}");
    }
}
