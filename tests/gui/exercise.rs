//! "Your turn": an exercise started by name and seed, answered right and wrong, retried and
//! finished, its shown code read back by the core; Help → Read a hand-in code; the toggle in
//! every lesson; a link's `exercise=`.

use egui::{Key, Modifiers, Vec2};
use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT, Queryable};
use rasterlab::app::RasterlabApp;
use rasterlab::lessons::exercise::{Attempt, Exercise, Expected, Level, code, lessons};
use rasterlab::lessons::registry::LessonId;

use crate::common::harness_at;

/// Tall enough that the whole controls panel is laid out.
const TALL: Vec2 = Vec2::new(1280.0, 2400.0);

/// Runs frames until the app settles (a lesson's first frames may keep repainting a while).
fn go(harness: &mut Harness<'static, RasterlabApp>) {
    let _ = harness.try_run();
}

/// Clicks what is labelled `label`, scrolled into view first (a phone's sheet shows a part of
/// the controls).
fn press(harness: &mut Harness<'static, RasterlabApp>, label: &str) {
    harness.get_by_label(label).scroll_to_me();
    go(harness);
    harness.get_by_label(label).click();
    go(harness);
}

/// Replaces the text of the field labelled `label` with `text`.
fn type_into(harness: &mut Harness<'static, RasterlabApp>, label: &str, text: &str) {
    press(harness, label);
    harness.key_press_modifiers(Modifiers::COMMAND, Key::A);
    go(harness);
    harness.get_by_label(label).type_text(text);
    go(harness);
}

/// Turns on "Your turn" and starts the exercise for `name` and `seed` at level 1.
fn start(harness: &mut Harness<'static, RasterlabApp>, name: &str, seed: u64) {
    press(harness, "✍ Your turn");
    type_into(harness, "Name", name);
    type_into(harness, "Seed", &seed.to_string());
    press(harness, "Start");
}

/// Types `text` as the answer and presses Enter.
fn answer(harness: &mut Harness<'static, RasterlabApp>, text: &str) {
    type_into(harness, "Answer", text);
    harness.key_press(Key::Enter);
    go(harness);
}

/// An answer the core reads but judges wrong.
fn wrong_answer(expected: &Expected) -> String {
    match expected {
        Expected::Choice { options, right } => options[(right + 1) % options.len()].clone(),
        Expected::Number { value, tolerance } => format!("{}", value + 10.0 * tolerance + 1.0),
        Expected::Numbers {
            values, tolerance, ..
        } => values
            .iter()
            .map(|v| format!("{}", v + 10.0 * tolerance + 1.0))
            .collect::<Vec<_>>()
            .join(", "),
        Expected::Order { keys, .. } => {
            // Most to least: wrong unless every key is equal.
            let mut order: Vec<usize> = (0..keys.len()).collect();
            order.sort_by_key(|&i| std::cmp::Reverse(keys[i]));
            order
                .iter()
                .map(|&i| char::from(b'A' + i as u8).to_string())
                .collect::<Vec<_>>()
                .join(", ")
        }
    }
}

/// The code the finished panel shows.
fn shown_code(harness: &Harness<'static, RasterlabApp>) -> String {
    harness
        .query_by_label_contains("RL1-")
        .expect("the hand-in code is shown")
        .accesskit_node()
        .value()
        .expect("the code as text")
}

#[test]
fn an_exercise_in_lines_is_answered_retried_finished_and_its_code_reads_back() {
    let (name, seed) = ("Ada Lovelace", 2024);
    let exercise = Exercise::new(LessonId::Lines, seed, name, Level::First).unwrap();
    let case = Attempt::new(exercise).case().clone();
    let total = case.questions.len();
    assert!(total >= 3, "a Lines case asks several questions");

    let mut harness = harness_at(LessonId::Lines, TALL);
    start(&mut harness, name, seed);
    assert!(harness.query_by_label(&case.setup[0]).is_some());
    assert!(harness.query_by_label(&case.questions[0].text()).is_some());

    // 1: right.
    let first = case.questions[0].expected.right_answer();
    answer(&mut harness, &first);
    assert!(harness.query_by_label("1: right.").is_some());
    assert!(harness.query_by_label(&case.questions[1].text()).is_some());

    // 2: wrong, answered with the right answer and the step's explanation.
    let q2 = &case.questions[1];
    let wrong = wrong_answer(&q2.expected);
    answer(&mut harness, &wrong);
    let right = q2.expected.right_answer();
    let kept = q2.expected.normalize(&wrong).unwrap();
    let judged = format!("2: wrong. You answered {kept}; the answer is {right}.");
    assert!(harness.query_by_label(&judged).is_some(), "{judged}");
    assert!(harness.query_by_label(&q2.explanation.title).is_some());
    let line = &q2.explanation.lines[0].text;
    assert!(harness.query_by_label(line).is_some(), "{line}");
    // The next question is asked from the correct state.
    assert!(harness.query_by_label(&case.questions[2].text()).is_some());

    // Retry: question 2 again, its answer hidden until Reveal; the code keeps the first.
    harness.get_by_label("Retry").click();
    go(&mut harness);
    assert!(
        harness
            .query_by_label("Question 2 again, for practice")
            .is_some()
    );
    assert!(harness.query_by_label(&q2.explanation.title).is_none());
    type_into(&mut harness, "Try again", &right);
    harness.key_press(Key::Enter);
    go(&mut harness);
    assert!(harness.query_by_label("Right this time.").is_some());
    harness.get_by_label("Reveal").click();
    go(&mut harness);
    assert!(
        harness
            .query_by_label(&format!("The answer is {right}."))
            .is_some()
    );
    harness.get_by_label("Go on").click();
    go(&mut harness);

    // The rest right, to the end.
    let mut given = vec![first, wrong];
    for question in &case.questions[2..] {
        let text = question.expected.right_answer();
        answer(&mut harness, &text);
        given.push(text);
    }
    assert!(
        harness
            .query_by_label(&format!("{} of {total} right.", total - 1))
            .is_some()
    );

    let hand_in = code::decode(&shown_code(&harness)).expect("the shown code reads");
    let attempt = &hand_in.attempt;
    assert_eq!(attempt.exercise().seed(), seed);
    assert_eq!(attempt.exercise().name(), "ada lovelace");
    let mut marks = vec![true; total];
    marks[1] = false;
    assert_eq!(attempt.marks(), marks.as_slice());
    for (i, (kept, typed)) in attempt.answers().iter().zip(&given).enumerate() {
        let expected = &case.questions[i].expected;
        assert_eq!(
            kept,
            &expected.normalize(typed).unwrap(),
            "answer {}",
            i + 1
        );
    }
}

#[test]
fn answers_that_cannot_be_read_get_one_line_and_are_asked_again() {
    let mut harness = harness_at(LessonId::Lines, TALL);
    start(&mut harness, "b", 3);
    for bad in ["NaN", "1e308", &"9".repeat(10_000)] {
        answer(&mut harness, bad);
        assert!(
            harness
                .query_by_label_contains("Cannot read that")
                .is_some(),
            "{}",
            &bad[..bad.len().min(8)]
        );
        assert!(harness.query_by_label_contains("Question 1 of").is_some());
    }
    harness.get_by_label("New exercise").click();
    go(&mut harness);
    type_into(&mut harness, "Seed", "1e308");
    harness.get_by_label("Start").click();
    go(&mut harness);
    assert!(harness.query_by_label_contains("is not a seed").is_some());
}

/// A finished attempt's code, made by the core.
fn a_code(wrong_at: usize) -> String {
    let exercise = Exercise::new(LessonId::Circles, 5, "grace", Level::Any).expect("an exercise");
    let mut attempt = Attempt::new(exercise);
    let mut i = 0;
    while let Some(question) = attempt.question() {
        let text = if i == wrong_at {
            wrong_answer(&question.expected)
        } else {
            question.expected.right_answer()
        };
        attempt.answer(&text).expect("an answer the core reads");
        i += 1;
    }
    code::encode(&attempt, 61)
}

#[test]
fn help_reads_a_hand_in_code_and_refuses_a_damaged_one() {
    let code = a_code(1);
    let hand_in = code::decode(&code).unwrap();
    let questions = &hand_in.attempt.case().questions;
    let mut harness = harness_at(LessonId::Lines, Vec2::new(1280.0, 1600.0));
    harness.get_by_label("Help").click();
    go(&mut harness);
    harness.get_by_label("Read a hand-in code…").click();
    go(&mut harness);
    harness.get_by_label("Code").focus();
    go(&mut harness);
    harness.event(egui::Event::Paste(code.clone()));
    go(&mut harness);
    assert!(
        harness
            .query_by_label("Lesson circles, seed 5, name \"grace\", level 2")
            .is_some()
    );
    assert!(harness.query_by_label("Time: 61 s").is_some());
    assert!(
        harness
            .query_by_label(&format!("2. {}", questions[1].text()))
            .is_some()
    );
    assert!(harness.query_by_label_contains(": wrong").is_some());
    assert!(
        harness
            .query_by_label(&format!(
                "First mistake: question 2, the answer is {}.",
                questions[1].expected.right_answer()
            ))
            .is_some()
    );
    assert!(
        harness
            .query_by_label(&questions[1].explanation.title)
            .is_some()
    );

    // One character changed: one line, nothing else.
    let mut damaged: Vec<char> = code.chars().collect();
    let at = damaged.len() - 3;
    damaged[at] = if damaged[at] == 'Z' { 'Y' } else { 'Z' };
    harness.get_by_label("Code").focus();
    go(&mut harness);
    harness.key_press_modifiers(Modifiers::COMMAND, Key::A);
    go(&mut harness);
    harness.event(egui::Event::Paste(damaged.into_iter().collect()));
    go(&mut harness);
    assert!(
        harness
            .query_by_label_contains("not a valid hand-in code")
            .is_some()
    );
    assert!(harness.query_by_label("Time: 61 s").is_none());
    // A 10 kB paste: one line too.
    harness.key_press_modifiers(Modifiers::COMMAND, Key::A);
    go(&mut harness);
    harness.event(egui::Event::Paste("RL1-".to_owned() + &"A".repeat(10_000)));
    go(&mut harness);
    assert!(
        harness
            .query_by_label_contains("not a valid hand-in code")
            .is_some()
    );
}

#[test]
fn every_lesson_has_your_turn_and_takes_a_first_right_answer() {
    for lesson in lessons() {
        let exercise = Exercise::new(lesson, 11, "sam", Level::First).unwrap();
        let case = Attempt::new(exercise).case().clone();
        let mut harness = harness_at(lesson, TALL);
        start(&mut harness, "sam", 11);
        assert!(
            harness.query_by_label(&case.questions[0].text()).is_some(),
            "{}: the first question",
            lesson.id()
        );
        answer(&mut harness, &case.questions[0].expected.right_answer());
        assert!(
            harness.query_by_label("1: right.").is_some(),
            "{}: judged right",
            lesson.id()
        );
    }
}

#[test]
fn a_link_opens_the_exercise_with_its_seed_and_asks_for_the_name() {
    let mut harness = harness_at(LessonId::Lines, TALL);
    harness
        .state_mut()
        .open_link("#v1/circles/exercise=77/level=2");
    go(&mut harness);
    go(&mut harness);
    assert_eq!(harness.state().current, LessonId::Circles);
    assert!(
        harness
            .query_by_label_contains("The link set this exercise")
            .is_some()
    );
    assert!(harness.get_by_label("Start").accesskit_node().is_disabled());
    // The name field has the focus: typing and Enter start.
    assert!(harness.get_by_label("Name").is_focused());
    harness.get_by_label("Name").type_text("Kim");
    go(&mut harness);
    harness.key_press(Key::Enter);
    go(&mut harness);
    let exercise = Exercise::new(LessonId::Circles, 77, "kim", Level::Any).unwrap();
    let case = Attempt::new(exercise).case().clone();
    assert!(
        harness
            .query_by_label("Seed 77, level 2, for kim")
            .is_some()
    );
    assert!(harness.query_by_label(&case.questions[0].text()).is_some());
}

/// On a phone a link's exercise is not left under the closed controls sheet: the sheet opens
/// and the name field is in view, with the focus.
#[test]
fn on_a_phone_a_link_opens_the_sheet_at_the_exercise() {
    const PHONE: Vec2 = Vec2::new(390.0, 844.0);
    let mut harness = harness_at(LessonId::Lines, PHONE);
    harness.state_mut().open_link("#v1/shading/exercise=5");
    go(&mut harness);
    go(&mut harness);
    assert_eq!(harness.state().current, LessonId::Shading);
    assert!(harness.query_by_label("▾  Hide the controls").is_some());
    let name = harness.get_by_label("Name");
    assert!(name.is_focused());
    let rect = name.rect();
    assert!(
        rect.top() >= 0.0 && rect.bottom() <= PHONE.y,
        "the name field at {rect:?}"
    );
}

#[test]
fn on_a_narrow_touch_screen_a_question_is_answered_with_taps() {
    let exercise = Exercise::new(LessonId::Lines, 4, "pat", Level::First).unwrap();
    let case = Attempt::new(exercise).case().clone();
    let mut harness = harness_at(LessonId::Lines, Vec2::new(390.0, 844.0));
    // A touch outside the UI: the harness then reports a touch screen.
    for phase in [egui::TouchPhase::Start, egui::TouchPhase::End] {
        harness.event(egui::Event::Touch {
            device_id: egui::TouchDeviceId(7),
            id: egui::TouchId(0),
            phase,
            pos: egui::Pos2::new(-10.0, -10.0),
            force: None,
        });
    }
    go(&mut harness);
    harness.get_by_label("▴  Controls and explanations").click();
    go(&mut harness);
    start(&mut harness, "pat", 4);
    assert!(harness.query_by_label(&case.questions[0].text()).is_some());
    press(&mut harness, "Answer");
    harness
        .get_by_label("Answer")
        .type_text(&case.questions[0].expected.right_answer());
    go(&mut harness);
    harness.get_by_label("Check").scroll_to_me();
    go(&mut harness);
    let check = harness.get_by_label("Check").rect().center();
    crate::common::click_at(&harness, check);
    go(&mut harness);
    assert!(harness.query_by_label("1: right.").is_some());
    // Nothing of the panel is wider than the phone.
    let right = harness.get_by_label("1: right.").rect().right();
    assert!(right <= 390.0, "{right}");
}

#[test]
fn the_receipt_is_saved_as_a_png_holding_the_shown_code() {
    let exercise = Exercise::new(LessonId::Viewing, 8, "lee", Level::First).unwrap();
    let case = Attempt::new(exercise).case().clone();
    let mut harness = harness_at(LessonId::Viewing, TALL);
    start(&mut harness, "lee", 8);
    for question in &case.questions {
        answer(&mut harness, &question.expected.right_answer());
    }
    let code = shown_code(&harness);
    let dir = std::env::temp_dir().join(format!("rasterlab-receipt-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("mine.png");
    type_into(&mut harness, "Receipt file", &path.display().to_string());
    press(&mut harness, "Save receipt PNG");
    assert!(harness.query_by_label_contains("Saved ").is_some());
    let png = std::fs::read(&path).unwrap();
    let reader = png::Decoder::new(std::io::Cursor::new(png))
        .read_info()
        .unwrap();
    let chunk = reader
        .info()
        .uncompressed_latin1_text
        .iter()
        .find(|c| c.keyword == "Hand-in code")
        .map(|c| c.text.clone());
    assert_eq!(chunk, Some(code));
    std::fs::remove_dir_all(&dir).unwrap();
}

/// The first seed from 1 whose level-1 case in `lesson` opens with a next-pixel question.
fn seed_asking_a_pixel_first(lesson: LessonId) -> (u64, rasterlab::lessons::exercise::Case) {
    (1..200)
        .map(|seed| {
            let exercise = Exercise::new(lesson, seed, "", Level::First).expect("an exercise");
            (seed, Attempt::new(exercise).case().clone())
        })
        .find(|(_, case)| case.questions[0].next_pixel.is_some())
        .expect("a seed asks the next pixel first")
}

#[test]
fn a_next_pixel_question_is_answered_by_a_click_on_its_pixel() {
    for (lesson, right) in [(LessonId::Lines, true), (LessonId::Circles, false)] {
        let (seed, case) = seed_asking_a_pixel_first(lesson);
        let question = &case.questions[0];
        let pixels = question.next_pixel.as_ref().unwrap();
        let Expected::Choice { options, right: r } = &question.expected else {
            panic!("a next-pixel question is a choice");
        };
        let i = if right { *r } else { 1 - r };
        let [x, y] = pixels.candidates[i];
        let mut harness = harness_at(lesson, TALL);
        start(&mut harness, "", seed);
        press(&mut harness, &format!("pixel ({x}, {y}): {}", options[i]));
        let judged = if right {
            "1: right.".to_owned()
        } else {
            format!(
                "1: wrong. You answered {}; the answer is {}.",
                options[i], options[*r]
            )
        };
        assert!(
            harness.query_by_label(&judged).is_some(),
            "{}: {judged}",
            lesson.id()
        );
        // The next answer is typed: a digit goes to the field, not to the lesson keys.
        harness.key_press(egui::Key::Num5);
        harness.run();
        assert_eq!(harness.state().current, lesson, "5 did not switch lessons");
    }
}

#[test]
fn after_start_the_first_answer_is_typed_at_once() {
    let mut harness = harness_at(LessonId::Lines, TALL);
    start(&mut harness, "ada", 1);
    // A digit goes to the answer field, not to the lesson keys.
    harness.key_press(Key::Num5);
    harness.run();
    assert_eq!(
        harness.state().current,
        LessonId::Lines,
        "5 did not switch lessons"
    );
}
