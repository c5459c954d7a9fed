//! Predict-the-choice mode, shared by the stepped lessons: the student guesses each decision
//! before it is revealed, and the score is kept.
//!
//! Generic over the lesson's choice type `C` (E/NE for lines, E/SE for circles) and the type of
//! its decision value `D`, so each lesson records its own exact `d`.

use serde::{Deserialize, Serialize};

/// Quiz mode and its score.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Quiz<C, D = i64> {
    /// Whether the step buttons are replaced by the two choices.
    pub enabled: bool,
    /// Decisions predicted so far.
    pub asked: u32,
    /// Predictions that were right.
    pub correct: u32,
    /// The last answer, shown until the next one.
    pub last: Option<QuizFeedback<C, D>>,
}

impl<C, D> Default for Quiz<C, D> {
    fn default() -> Self {
        Quiz {
            enabled: false,
            asked: 0,
            correct: 0,
            last: None,
        }
    }
}

impl<C: PartialEq + Copy, D: Copy> Quiz<C, D> {
    /// Starts counting again.
    pub fn reset_score(&mut self) {
        self.asked = 0;
        self.correct = 0;
        self.last = None;
    }

    /// Scores one answer and keeps it as the last.
    pub fn record(&mut self, feedback: QuizFeedback<C, D>) {
        self.asked += 1;
        if feedback.correct() {
            self.correct += 1;
        }
        self.last = Some(feedback);
    }
}

/// What the student guessed at step `k`, and the truth.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct QuizFeedback<C, D = i64> {
    /// The decision's step index.
    pub k: u64,
    /// The student's prediction.
    pub guess: C,
    /// What the algorithm chose.
    pub answer: C,
    /// The decision value that decided it.
    pub d: D,
}

impl<C: PartialEq, D> QuizFeedback<C, D> {
    /// Whether the guess was right.
    pub fn correct(&self) -> bool {
        self.guess == self.answer
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn record_counts_right_and_wrong() {
        let mut quiz: Quiz<bool> = Quiz::default();
        for guess in [true, false, true] {
            quiz.record(QuizFeedback {
                k: 0,
                guess,
                answer: true,
                d: 0,
            });
        }
        assert_eq!((quiz.asked, quiz.correct), (3, 2));
        quiz.reset_score();
        assert_eq!((quiz.asked, quiz.last), (0, None));
    }
}
