//! A hand-in code read back, as `rasterlab verify` prints it and the app's Help → Read a
//! hand-in code shows it: the exercise, the time, each question with the answer given and
//! whether it was right, and the first mistake with the lesson's explanation. One builder for
//! both, so a teacher reads the same report at the terminal and in the app.

use std::fmt;

use super::code::HandIn;
use crate::lessons::explain::Explanation;

/// One answer as the report lists it.
#[derive(Clone, Debug, PartialEq)]
pub struct Answered {
    /// The question, as it was asked ([`super::Question::text`]).
    pub question: String,
    /// The answer given, in its short form.
    pub answer: String,
    /// Whether it was right.
    pub right: bool,
}

/// What a code holds, line by line.
#[derive(Clone, Debug, PartialEq)]
pub struct Report {
    /// The exercise, the time and the score, one line each.
    pub heading: Vec<String>,
    /// Each answer given, in order.
    pub answers: Vec<Answered>,
    /// The first mistake and its right answer, or that there is none.
    pub verdict: String,
    /// The lesson's explanation of the first mistake's step.
    pub explanation: Option<Explanation>,
}

impl Report {
    /// The report of `hand_in`.
    pub fn of(hand_in: &HandIn) -> Report {
        let attempt = &hand_in.attempt;
        let exercise = attempt.exercise();
        let questions = &attempt.case().questions;
        let heading = vec![
            format!(
                "Lesson {}, seed {}, name \"{}\", level {}",
                exercise.lesson().id(),
                exercise.seed(),
                exercise.name(),
                exercise.level().number()
            ),
            format!("Time: {} s", hand_in.seconds),
            format!(
                "{} of {} answered, {} right",
                attempt.answers().len(),
                questions.len(),
                attempt.score()
            ),
        ];
        let answers = questions
            .iter()
            .zip(attempt.answers())
            .zip(attempt.marks())
            .map(|((question, answer), &right)| Answered {
                question: question.text(),
                answer: answer.clone(),
                right,
            })
            .collect();
        let (verdict, explanation) = match attempt.first_mistake() {
            Some(i) => (
                format!(
                    "First mistake: question {}, the answer is {}.",
                    i + 1,
                    questions[i].expected.right_answer()
                ),
                Some(questions[i].explanation.clone()),
            ),
            None if attempt.finished() => ("No mistakes.".to_owned(), None),
            None => (
                format!(
                    "No mistakes in the {} answers given; {} not answered.",
                    attempt.answers().len(),
                    questions.len() - attempt.answers().len()
                ),
                None,
            ),
        };
        Report {
            heading,
            answers,
            verdict,
            explanation,
        }
    }
}

impl Answered {
    /// `answered NE: right`, the line under the question.
    pub fn mark_line(&self) -> String {
        let mark = if self.right { "right" } else { "wrong" };
        format!("answered {}: {mark}", self.answer)
    }
}

impl fmt::Display for Report {
    /// The report as `rasterlab verify` prints it.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for line in &self.heading {
            writeln!(f, "{line}")?;
        }
        for (i, answered) in self.answers.iter().enumerate() {
            writeln!(f, "{}. {}", i + 1, answered.question)?;
            writeln!(f, "   {}", answered.mark_line())?;
        }
        writeln!(f, "{}", self.verdict)?;
        if let Some(explanation) = &self.explanation {
            write!(f, "{explanation}")?;
        }
        Ok(())
    }
}
