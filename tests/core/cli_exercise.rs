//! `rasterlab exercise` and `rasterlab verify`, run as a user would, answers on standard input.

use std::process::Output;

use rasterlab::lessons::exercise::{Exercise, Level};
use rasterlab::lessons::registry::LessonId;

use crate::run::{rasterlab, refusal};

/// Runs `rasterlab ARGS…` with `input` on standard input.
fn with_input(args: &[&str], input: &str) -> Output {
    crate::run::rasterlab_with_input(args, input.as_bytes())
}

/// The right answers of the exercise, one a line, with question `wrong` (if any) answered
/// with the other choice.
fn answers(exercise: &Exercise, wrong: Option<usize>) -> Vec<String> {
    exercise
        .deal()
        .questions
        .iter()
        .enumerate()
        .map(|(i, q)| match (&q.expected, wrong == Some(i)) {
            (rasterlab::lessons::exercise::Expected::Choice { options, right }, true) => {
                options[1 - right].clone()
            }
            (_, true) => panic!("question {i} is not a choice"),
            _ => q.expected.right_answer(),
        })
        .collect()
}

const ARGS: [&str; 8] = [
    "exercise", "lines", "--seed", "5", "--name", "Ada", "--level", "2",
];

fn lines_exercise() -> Exercise {
    Exercise::new(LessonId::Lines, 5, "Ada", Level::Any).expect("lines has an exercise")
}

/// The last line of standard output: the code.
fn last_line(out: &Output) -> String {
    let text = String::from_utf8(out.stdout.clone()).expect("utf-8");
    text.lines().last().expect("a line").to_owned()
}

#[test]
fn all_right_exits_0_with_a_code_that_verify_accepts() {
    let exercise = lines_exercise();
    let input = answers(&exercise, None).join("\n") + "\n";
    let out = with_input(&ARGS, &input);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout.clone()).unwrap();
    let questions = exercise.deal().questions.len();
    assert_eq!(text.lines().filter(|l| l.ends_with('?')).count(), questions);
    assert_eq!(text.matches("Right.").count(), questions);
    let code = last_line(&out);
    assert!(code.starts_with("RL1-"), "{code}");
    let verified = rasterlab(&["verify", &code]);
    assert_eq!(verified.status.code(), Some(0));
    let report = String::from_utf8(verified.stdout).unwrap();
    assert!(
        report.contains("Lesson lines, seed 5, name \"ada\", level 2"),
        "{report}"
    );
    assert!(report.contains(&format!(
        "{questions} of {questions} answered, {questions} right"
    )));
    assert!(report.contains("No mistakes."), "{report}");
}

#[test]
fn the_same_seed_and_name_print_the_same_case_and_another_name_another() {
    let first = |name: &str| {
        let mut args = ARGS;
        args[5] = name;
        let out = with_input(&args, "");
        let text = String::from_utf8(out.stdout).unwrap();
        text.lines().take(4).collect::<Vec<_>>().join("\n")
    };
    assert_eq!(first("Ada"), first(" ada"));
    assert_ne!(first("Ada"), first("Grace"));
}

#[test]
fn one_wrong_answer_is_explained_and_verify_names_it_first() {
    let exercise = lines_exercise();
    let questions = exercise.deal().questions;
    let wrong = questions
        .iter()
        .position(|q| {
            matches!(
                q.expected,
                rasterlab::lessons::exercise::Expected::Choice { .. }
            )
        })
        .expect("a choice is asked");
    // An unreadable line first: asked again, not counted.
    let input = format!("what?\n{}\n", answers(&exercise, Some(wrong)).join("\n"));
    let out = with_input(&ARGS, &input);
    assert_eq!(out.status.code(), Some(0));
    let text = String::from_utf8(out.stdout.clone()).unwrap();
    assert!(text.contains("Cannot read that"), "{text}");
    let right = questions[wrong].expected.right_answer();
    assert!(
        text.contains(&format!("Wrong: the answer is {right}.")),
        "{text}"
    );
    assert!(text.contains("d = 2F(M)"), "{text}");
    let report = rasterlab(&["verify", &last_line(&out)]);
    assert_eq!(report.status.code(), Some(0));
    let report = String::from_utf8(report.stdout).unwrap();
    assert!(
        report.contains(&format!(
            "First mistake: question {}, the answer is {right}.",
            wrong + 1
        )),
        "{report}"
    );
    assert_eq!(report.matches(": wrong").count(), 1, "{report}");
}

#[test]
fn input_ending_early_exits_1_with_the_code_of_what_was_answered() {
    let exercise = lines_exercise();
    let first_two = answers(&exercise, None)[..2].join("\n");
    let out = with_input(&ARGS, &first_two);
    assert_eq!(out.status.code(), Some(1));
    let code = last_line(&out);
    let report = String::from_utf8(rasterlab(&["verify", &code]).stdout).unwrap();
    let total = exercise.deal().questions.len();
    assert!(
        report.contains(&format!("2 of {total} answered, 2 right")),
        "{report}"
    );
}

#[test]
fn a_tampered_code_is_refused_in_one_line() {
    let out = with_input(&ARGS, &answers(&lines_exercise(), None).join("\n"));
    let code = last_line(&out);
    // A digit in the middle, which holds the answers, not the check.
    let at = (code.len() / 2..code.len())
        .find(|&i| code.as_bytes()[i] != b'-')
        .unwrap();
    let other = if code.as_bytes()[at] == b'0' {
        '1'
    } else {
        '0'
    };
    let tampered = format!("{}{other}{}", &code[..at], &code[at + 1..]);
    assert!(refusal(&["verify", &tampered]).contains("not a valid hand-in code"));
    refusal(&["verify", "hello"]);
    refusal(&["exercise", "painting", "--seed", "1"]);
    refusal(&["exercise", "lines", "--seed", "1", "--level", "4"]);
}
