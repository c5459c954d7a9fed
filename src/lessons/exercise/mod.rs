//! "Your turn": an exercise in a lesson, dealt from a seed and a name, checked one answer at a
//! time by the core's own algorithms, and summed up in a hand-in code ([`code`]).
//!
//! An [`Exercise`] (lesson, seed, name, [`Level`]) deals a [`Case`]: a few lines that set the
//! problem and the [`Question`]s about it, in order. Each question states the kind of answer it
//! wants ([`Expected`]: one of a few choices, a number within a printed tolerance, several numbers,
//! or an ordering) and carries the lesson's [`Explanation`] of that step, shown when the answer is
//! wrong. Every question is computed from the true state of the algorithm, so after a wrong answer
//! the exercise goes on from the correct state, as the notes' tables do.
//!
//! **Dealing is integer arithmetic only.** The seed, the lesson id, the level and the name
//! (trimmed and case-folded, so "Ada " and "ada" get the same case) are hashed with FNV-1a
//! (`digest`) into the seed of a [`SplitMix64`], and every dealt number is an integer or a
//! ratio of integers drawn with [`SplitMix64::below`]. Floating point only evaluates the dealt
//! case, never decides it, so native and wasm builds deal the same cases (a golden test fixes a
//! few).
//!
//! [`Attempt`] is the state the CLI and the app drive: it takes one typed answer at a time and
//! says whether it was right, with the right answer and the explanation.

mod accuracy;
mod achromatic;
pub mod answer;
mod circles;
pub mod code;
mod colour;
mod illumination;
mod lines;
pub mod receipt;
pub mod report;
mod shading;
mod transforms;
mod viewing;

use serde::{Deserialize, Serialize};

use super::explain::Explanation;
use super::registry::LessonId;
use crate::error::Error;
use crate::num;
use crate::random::SplitMix64;

/// The longest name kept, in bytes of its folded form; a longer one is cut at a character
/// boundary, so that codes stay short.
pub const MAX_NAME_BYTES: usize = 40;

/// How hard the dealt case is.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Level {
    /// A first case: the notes' own octant or setting, small numbers.
    #[default]
    First,
    /// Any octant or setting, ties included.
    Any,
    /// Large values, and steps taken from the middle of a long run.
    Large,
}

impl Level {
    /// Every level, easiest first.
    pub const ALL: [Level; 3] = [Level::First, Level::Any, Level::Large];

    /// The level's number, 1 to 3, as the CLI takes it and a code stores it.
    pub fn number(self) -> u8 {
        match self {
            Level::First => 1,
            Level::Any => 2,
            Level::Large => 3,
        }
    }

    /// The level numbered `n` (1 to 3).
    pub fn from_number(n: u8) -> Option<Level> {
        Level::ALL.into_iter().find(|l| l.number() == n)
    }
}

/// A lesson's dealer: a case for the level from the generator.
type Deal = fn(&mut SplitMix64, Level) -> Case;

/// The lessons that have an exercise, in the registry's order, with their dealers: adding an
/// exercise is one entry here.
const DEALERS: [(LessonId, Deal); 9] = [
    (LessonId::Lines, lines::deal),
    (LessonId::Circles, circles::deal),
    (LessonId::Transforms, transforms::deal),
    (LessonId::Viewing, viewing::deal),
    (LessonId::Achromatic, achromatic::deal),
    (LessonId::Colour, colour::deal),
    (LessonId::Illumination, illumination::deal),
    (LessonId::Shading, shading::deal),
    (LessonId::Accuracy, accuracy::deal),
];

/// The lessons that have an exercise, in the registry's order.
pub fn lessons() -> impl Iterator<Item = LessonId> {
    DEALERS.into_iter().map(|(lesson, _)| lesson)
}

/// What deals a case: the lesson, the seed, the student's name and the level. Made by
/// [`Exercise::new`] only (also when read back), so its lesson always has a dealer.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(try_from = "ExerciseRecord")]
pub struct Exercise {
    lesson: LessonId,
    seed: u64,
    name: String,
    level: Level,
}

/// An [`Exercise`] as saved.
#[derive(Deserialize)]
struct ExerciseRecord {
    lesson: LessonId,
    seed: u64,
    name: String,
    level: Level,
}

impl TryFrom<ExerciseRecord> for Exercise {
    type Error = Error;

    fn try_from(r: ExerciseRecord) -> Result<Exercise, Error> {
        Exercise::new(r.lesson, r.seed, &r.name, r.level)
    }
}

impl Exercise {
    /// The exercise of `lesson` for `seed`, `name` (folded by [`fold_name`]) and `level`, or a
    /// refusal for a lesson that has no exercise yet.
    pub fn new(lesson: LessonId, seed: u64, name: &str, level: Level) -> Result<Exercise, Error> {
        if !lessons().any(|l| l == lesson) {
            return Err(Error::Input(format!(
                "the {} lesson has no exercise yet; these do: {}",
                lesson.id(),
                lessons().map(LessonId::id).collect::<Vec<_>>().join(", ")
            )));
        }
        Ok(Exercise {
            lesson,
            seed,
            name: fold_name(name),
            level,
        })
    }

    /// The lesson asked about.
    pub fn lesson(&self) -> LessonId {
        self.lesson
    }

    /// The teacher's seed: the same seed deals the same case to everyone with the same name.
    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// The name as [`fold_name`] keeps it (may be empty).
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The level.
    pub fn level(&self) -> Level {
        self.level
    }

    /// The dealt case: always the same for the same exercise.
    pub fn deal(&self) -> Case {
        let mut bytes = b"rasterlab exercise\0".to_vec();
        bytes.extend_from_slice(self.lesson.id().as_bytes());
        bytes.push(0);
        bytes.extend_from_slice(&self.seed.to_le_bytes());
        bytes.push(self.level.number());
        bytes.extend_from_slice(self.name.as_bytes());
        let Some((_, deal)) = DEALERS.into_iter().find(|&(l, _)| l == self.lesson) else {
            unreachable!("Exercise::new admits only lessons with a dealer")
        };
        deal(&mut SplitMix64::new(digest(&bytes)), self.level)
    }
}

/// A name as dealing and codes use it: without control characters (so a code cannot carry
/// terminal escapes), trimmed, inner runs of white space made one space, lower case, at most
/// [`MAX_NAME_BYTES`] bytes.
pub fn fold_name(name: &str) -> String {
    let printable: String = name
        .chars()
        .map(|c| if c.is_control() { ' ' } else { c })
        .collect();
    let mut folded = printable
        .split_whitespace()
        .collect::<Vec<_>>()
        .join(" ")
        .to_lowercase();
    let mut end = folded.len().min(MAX_NAME_BYTES);
    while !folded.is_char_boundary(end) {
        end -= 1;
    }
    folded.truncate(end);
    folded
}

/// FNV-1a over `bytes`, finished with SplitMix64's mixer so that every input bit reaches every
/// output bit: the one hash of dealing and of codes. Integer only, so every platform agrees.
pub(crate) fn digest(bytes: &[u8]) -> u64 {
    let fnv = bytes.iter().fold(0xcbf2_9ce4_8422_2325_u64, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
    });
    SplitMix64::new(fnv).next_u64()
}

/// A uniform integer in `lo..=hi` (`lo ≤ hi`, a span below 2³²).
pub(crate) fn pick(rng: &mut SplitMix64, lo: i64, hi: i64) -> i64 {
    lo + i64::from(rng.below((hi - lo + 1) as u32))
}

/// A fair coin.
pub(crate) fn coin(rng: &mut SplitMix64) -> bool {
    rng.below(2) == 1
}

/// A dealt case: what it is and what is asked about it.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Case {
    /// The setting, one line each, e.g. "Line from (0, 0) to (8, 3)".
    pub setup: Vec<String>,
    /// The questions, in the order they are asked.
    pub questions: Vec<Question>,
}

/// One question: what is asked, what answer it wants, and the step's explanation.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Question {
    /// What is asked, in the notes' terms, without the answer's form: "Step 2, plotted (2, 1):
    /// d".
    pub prompt: String,
    /// The answer wanted.
    pub expected: Expected,
    /// The lesson's explanation of this step with the case's numbers.
    pub explanation: Explanation,
    /// For a "next pixel" question of a stepped lesson, where its candidates lie, so that a
    /// grid can take a click as the answer; `None` for every other question.
    pub next_pixel: Option<NextPixel>,
}

/// The pixels of a "next pixel" question: the plotted one and each option's pixel, in the
/// order of [`Expected::Choice`]'s options (a click on `candidates[i]` answers `options[i]`).
/// Whole pixel coordinates, y up, in 64 bits (a line at the edge of the 32-bit grid has a
/// candidate one past it).
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct NextPixel {
    /// The pixel plotted last, `[x, y]`.
    pub plotted: [i64; 2],
    /// Each option's pixel, `[x, y]`, in the options' order.
    pub candidates: Vec<[i64; 2]>,
}

impl Question {
    /// The question as one line: the prompt, the form of the answer, and `?`.
    pub fn text(&self) -> String {
        format!("{} ({})?", self.prompt, self.expected.form())
    }
}

/// The answer a question wants, with the truth.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub enum Expected {
    /// One of `options` (compass names such as `E`, `NE`; a product's order such as `T·R`);
    /// `right` is the index of the right one.
    Choice {
        /// The options, as printed.
        options: Vec<String>,
        /// The index of the right option.
        right: usize,
    },
    /// A number within `tolerance` of `value` (0: exactly).
    Number {
        /// The true value.
        value: f64,
        /// The largest accepted distance from it.
        tolerance: f64,
    },
    /// Several numbers, each within `tolerance` of its value.
    Numbers {
        /// What the numbers are, e.g. `["x′", "y′"]`.
        names: Vec<String>,
        /// The true values.
        values: Vec<f64>,
        /// The largest accepted distance of each.
        tolerance: f64,
    },
    /// An ordering of `items`, labelled `A`, `B`, … in the order given, by `keys` from least
    /// to most; items with equal keys may come in either order.
    Order {
        /// The items, as printed after their letters.
        items: Vec<String>,
        /// What orders them, e.g. a count of gaps.
        keys: Vec<u64>,
    },
}

impl Expected {
    /// How the answer is to be given, printed with the question: "E or NE", "exact", "to
    /// ±0.01", "x′, y′ each to ±0.01".
    pub fn form(&self) -> String {
        let within = |tolerance: f64| {
            if tolerance == 0.0 {
                "exact".to_owned()
            } else {
                format!("to ±{}", num::general(tolerance, 6))
            }
        };
        match self {
            Expected::Choice { options, .. } => options.join(" or "),
            Expected::Order { items, .. } => format!(
                "the letters {} in order",
                answer::letters(items.len()).join(", ")
            ),
            Expected::Number { tolerance, .. } => within(*tolerance),
            Expected::Numbers {
                names, tolerance, ..
            } => format!(
                "{}, {}",
                names.join(", "),
                if *tolerance == 0.0 {
                    "exact".to_owned()
                } else {
                    format!("each to ±{}", num::general(*tolerance, 6))
                }
            ),
        }
    }

    /// Whether `text` is a right answer; `Err` when it cannot be read as this kind of answer
    /// (the student is asked again, nothing is recorded).
    pub fn check(&self, text: &str) -> Result<bool, String> {
        let close = |x: f64, value: f64, tolerance: f64| (x - value).abs() <= tolerance;
        match self {
            Expected::Choice { options, right } => Ok(answer::choice(text, options)? == *right),
            Expected::Order { keys, .. } => {
                let order = answer::order(text, keys.len())?;
                Ok(order.windows(2).all(|w| keys[w[0]] <= keys[w[1]]))
            }
            Expected::Number { value, tolerance } => {
                Ok(close(answer::number(text)?, *value, *tolerance))
            }
            Expected::Numbers {
                values, tolerance, ..
            } => {
                let xs = answer::numbers(text, values.len())?;
                Ok(xs
                    .iter()
                    .zip(values)
                    .all(|(&x, &v)| close(x, v, *tolerance)))
            }
        }
    }

    /// `text` read as this kind of answer and written back in one short form (`NE`, `-8.75`
    /// for `-35/4`, `3, -4`, `B, A, C`), as an attempt keeps it; `Err` when it cannot be read.
    /// The form checks exactly as `text` does, and keeps hand-in codes short whatever was typed.
    pub fn normalize(&self, text: &str) -> Result<String, String> {
        let join = |parts: Vec<String>| parts.join(", ");
        Ok(match self {
            Expected::Choice { options, .. } => options[answer::choice(text, options)?].clone(),
            Expected::Number { .. } => num::exact(answer::number(text)?),
            Expected::Numbers { values, .. } => join(
                answer::numbers(text, values.len())?
                    .into_iter()
                    .map(num::exact)
                    .collect(),
            ),
            Expected::Order { keys, .. } => {
                let letters = answer::letters(keys.len());
                join(
                    answer::order(text, keys.len())?
                        .into_iter()
                        .map(|i| letters[i].clone())
                        .collect(),
                )
            }
        })
    }

    /// The right answer, in a form [`Expected::check`] accepts: `NE`, `-8.75`, `3, -4`. Numbers
    /// with a tolerance are printed to a tenth of it.
    pub fn right_answer(&self) -> String {
        let shown = |x: f64, tolerance: f64| {
            if tolerance == 0.0 {
                num::exact(x)
            } else {
                let decimals = (-(tolerance / 10.0).log10()).ceil().max(0.0) as usize;
                num::fixed(x, decimals)
            }
        };
        match self {
            Expected::Choice { options, right } => options[*right].clone(),
            Expected::Order { keys, .. } => {
                let mut order: Vec<usize> = (0..keys.len()).collect();
                order.sort_by_key(|&i| keys[i]);
                let letters = answer::letters(keys.len());
                order
                    .iter()
                    .map(|&i| letters[i].clone())
                    .collect::<Vec<_>>()
                    .join(", ")
            }
            Expected::Number { value, tolerance } => shown(*value, *tolerance),
            Expected::Numbers {
                values, tolerance, ..
            } => values
                .iter()
                .map(|&v| shown(v, *tolerance))
                .collect::<Vec<_>>()
                .join(", "),
        }
    }
}

/// What [`Attempt::answer`] says about one answer.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Feedback {
    /// Whether the answer was right.
    pub right: bool,
    /// The right answer ([`Expected::right_answer`]).
    pub right_answer: String,
    /// The explanation of the step, to show when the answer was wrong.
    pub explanation: Explanation,
}

/// An exercise being answered: the case, and the answers so far. Serialized as the exercise and
/// the answers; the case is dealt again when it is read.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(from = "AttemptRecord", into = "AttemptRecord")]
pub struct Attempt {
    exercise: Exercise,
    case: Case,
    answers: Vec<String>,
    marks: Vec<bool>,
}

/// What an [`Attempt`] saves.
#[derive(Serialize, Deserialize)]
struct AttemptRecord {
    exercise: Exercise,
    answers: Vec<String>,
}

impl From<AttemptRecord> for Attempt {
    fn from(record: AttemptRecord) -> Attempt {
        Attempt::replay(record.exercise, &record.answers).0
    }
}

impl From<Attempt> for AttemptRecord {
    fn from(attempt: Attempt) -> AttemptRecord {
        AttemptRecord {
            exercise: attempt.exercise,
            answers: attempt.answers,
        }
    }
}

impl Attempt {
    /// A new attempt at `exercise`, its case dealt, nothing answered.
    pub fn new(exercise: Exercise) -> Attempt {
        let case = exercise.deal();
        Attempt {
            exercise,
            case,
            answers: Vec::new(),
            marks: Vec::new(),
        }
    }

    /// The attempt after `answers`, given in order, and how many of them could be read: a
    /// code's answers are re-checked this way.
    pub fn replay(exercise: Exercise, answers: &[String]) -> (Attempt, usize) {
        let mut attempt = Attempt::new(exercise);
        let read = answers
            .iter()
            .take_while(|a| attempt.answer(a).is_ok())
            .count();
        (attempt, read)
    }

    /// The exercise.
    pub fn exercise(&self) -> &Exercise {
        &self.exercise
    }

    /// The dealt case.
    pub fn case(&self) -> &Case {
        &self.case
    }

    /// The question to answer now; `None` when all are answered.
    pub fn question(&self) -> Option<&Question> {
        self.case.questions.get(self.answers.len())
    }

    /// Checks `text` as the answer to the current question and records it; `Err` (nothing
    /// recorded) when it cannot be read, or when every question is answered.
    pub fn answer(&mut self, text: &str) -> Result<Feedback, String> {
        let question = self
            .question()
            .ok_or_else(|| "every question is answered".to_owned())?;
        let given = question.expected.normalize(text)?;
        let right = question.expected.check(&given)?;
        let feedback = Feedback {
            right,
            right_answer: question.expected.right_answer(),
            explanation: question.explanation.clone(),
        };
        self.answers.push(given);
        self.marks.push(right);
        Ok(feedback)
    }

    /// The answers given, as [`Expected::normalize`] writes them.
    pub fn answers(&self) -> &[String] {
        &self.answers
    }

    /// Whether each answer given was right, in order.
    pub fn marks(&self) -> &[bool] {
        &self.marks
    }

    /// Whether every question is answered.
    pub fn finished(&self) -> bool {
        self.question().is_none()
    }

    /// Right answers so far.
    pub fn score(&self) -> usize {
        self.marks.iter().filter(|&&m| m).count()
    }

    /// The index of the first wrong answer, if any.
    pub fn first_mistake(&self) -> Option<usize> {
        self.marks.iter().position(|&m| !m)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_fold_to_one_case() {
        assert_eq!(fold_name("  Ada   LOVELACE \n"), "ada lovelace");
        assert_eq!(fold_name("ada\u{1b}[31m"), "ada [31m");
        assert_eq!(fold_name(&"é".repeat(50)).len(), MAX_NAME_BYTES);
    }

    #[test]
    fn the_digest_is_fnv_then_mixed() {
        // FNV-1a of the empty input is its offset basis.
        assert_eq!(
            digest(b""),
            SplitMix64::new(0xcbf2_9ce4_8422_2325).next_u64()
        );
        assert_ne!(digest(b"a"), digest(b"b"));
    }

    #[test]
    fn an_attempt_goes_on_after_a_wrong_answer() {
        let exercise = Exercise::new(LessonId::Lines, 1, "", Level::First).unwrap();
        let mut attempt = Attempt::new(exercise.clone());
        let first = attempt.question().unwrap().expected.clone();
        assert!(attempt.answer("what?").is_err());
        assert!(attempt.answers().is_empty());
        let wrong = match &first {
            Expected::Choice { options, right } => options[1 - right].clone(),
            Expected::Number { value, .. } => num::exact(value + 1.0),
            Expected::Numbers { .. } | Expected::Order { .. } => {
                unreachable!("lines ask no pairs and no orders")
            }
        };
        let feedback = attempt.answer(&wrong).unwrap();
        assert!(!feedback.right);
        assert_eq!(attempt.first_mistake(), Some(0));
        assert_eq!(attempt.question(), attempt.case().questions.get(1));
        let json = serde_json::to_string(&attempt).unwrap();
        let back: Attempt = serde_json::from_str(&json).unwrap();
        assert_eq!(back, attempt);
    }
}
