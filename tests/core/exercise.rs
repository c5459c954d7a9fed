//! Exercises dealt from seeds: the right answers check right, perturbed ones wrong, the same
//! seed and name deal the same case, and hand-in codes round-trip and refuse tampering.

use proptest::prelude::*;
use rasterlab::lessons::exercise::answer::MAX_ANSWER_CHARS;
use rasterlab::lessons::exercise::code::{self, MAX_CODE_CHARS};
use rasterlab::lessons::exercise::{Attempt, Exercise, Expected, Level, lessons};
use rasterlab::lessons::registry::LessonId;
use rasterlab::num;

const SEEDS: u64 = 150;

fn exercise(lesson: LessonId, seed: u64, name: &str, level: Level) -> Exercise {
    Exercise::new(lesson, seed, name, level).expect("the lesson has an exercise")
}

/// Every dealt exercise of every lesson and level for the first `SEEDS` seeds.
fn all_dealt() -> impl Iterator<Item = Exercise> {
    lessons().flat_map(|lesson| {
        Level::ALL
            .into_iter()
            .flat_map(move |level| (0..SEEDS).map(move |seed| exercise(lesson, seed, "", level)))
    })
}

/// Answers that must check wrong: the other choices; each number off by one, by twice its
/// tolerance, with its sign flipped; two numbers swapped.
fn wrong_answers(expected: &Expected) -> Vec<String> {
    match expected {
        Expected::Choice { options, right } => options
            .iter()
            .enumerate()
            .filter(|&(i, _)| i != *right)
            .map(|(_, o)| o.clone())
            .collect(),
        Expected::Number { value, tolerance } => {
            let mut wrong = vec![
                num::exact(value + 1.0),
                num::exact(value - 1.0),
                num::exact(value + 2.0 * tolerance + 1e-9 * value.abs().max(1.0)),
            ];
            if value.abs() > *tolerance {
                wrong.push(num::exact(-value));
            }
            wrong
        }
        Expected::Numbers {
            values, tolerance, ..
        } => {
            let join = |vs: &[f64]| {
                vs.iter()
                    .map(|&v| num::exact(v))
                    .collect::<Vec<_>>()
                    .join(", ")
            };
            let mut wrong = Vec::new();
            for i in 0..values.len() {
                for delta in [1.0, -1.0, 2.0 * tolerance + 1e-6] {
                    let mut vs = values.clone();
                    vs[i] += delta;
                    wrong.push(join(&vs));
                }
                if values[i].abs() > *tolerance {
                    let mut vs = values.clone();
                    vs[i] = -vs[i];
                    wrong.push(join(&vs));
                }
            }
            if (values[0] - values[1]).abs() > *tolerance {
                let mut vs = values.clone();
                vs.swap(0, 1);
                wrong.push(join(&vs));
            }
            wrong
        }
        Expected::Order { keys, .. } => {
            // The right order with two neighbours of different keys swapped.
            let mut order: Vec<usize> = (0..keys.len()).collect();
            order.sort_by_key(|&i| keys[i]);
            let letters = rasterlab::lessons::exercise::answer::letters(keys.len());
            (1..order.len())
                .filter(|&i| keys[order[i - 1]] != keys[order[i]])
                .map(|i| {
                    let mut swapped = order.clone();
                    swapped.swap(i - 1, i);
                    swapped
                        .iter()
                        .map(|&k| letters[k].clone())
                        .collect::<Vec<_>>()
                        .join(" ")
                })
                .collect()
        }
    }
}

#[test]
fn right_answers_check_right_and_perturbed_ones_wrong() {
    for exercise in all_dealt() {
        let case = exercise.deal();
        assert!(!case.questions.is_empty(), "{exercise:?}");
        for q in &case.questions {
            let text = q.text();
            assert!(text.ends_with('?') && !text.contains('\n'), "{text}");
            let right = q.expected.right_answer();
            assert_eq!(
                q.expected.check(&right),
                Ok(true),
                "{exercise:?}: {text} {right}"
            );
            for wrong in wrong_answers(&q.expected) {
                assert_eq!(
                    q.expected.check(&wrong),
                    Ok(false),
                    "{exercise:?}: {text} {wrong}"
                );
            }
        }
    }
}

#[test]
fn answers_within_the_tolerance_check_right() {
    for exercise in all_dealt() {
        for q in exercise.deal().questions {
            let inside = match &q.expected {
                Expected::Number { value, tolerance } if *tolerance > 0.0 => {
                    num::exact(value + 0.5 * tolerance)
                }
                Expected::Numbers {
                    values, tolerance, ..
                } if *tolerance > 0.0 => values
                    .iter()
                    .map(|v| num::exact(v - 0.5 * tolerance))
                    .collect::<Vec<_>>()
                    .join(" "),
                _ => continue,
            };
            assert_eq!(q.expected.check(&inside), Ok(true), "{}", q.text());
        }
    }
}

#[test]
fn the_same_seed_and_name_deal_the_same_case_and_another_name_another() {
    for lesson in lessons() {
        for level in Level::ALL {
            let mut differ = 0;
            for seed in 0..40 {
                let ada = exercise(lesson, seed, "Ada", level).deal();
                assert_eq!(ada, exercise(lesson, seed, "  ada ", level).deal());
                if ada != exercise(lesson, seed, "Grace", level).deal() {
                    differ += 1;
                }
            }
            assert!(differ >= 35, "{lesson:?} {level:?}: {differ} of 40 differ");
        }
    }
}

/// The dealt cases of fixed seeds, word for word: dealing is integer arithmetic, so every
/// platform (native, wasm) must print exactly these.
#[test]
fn fixed_seeds_deal_the_stated_cases() {
    let lines = exercise(LessonId::Lines, 2, "", Level::First).deal();
    insta_like(&lines.setup, &lines.questions, GOLDEN_LINES);
    let circles = exercise(LessonId::Circles, 1, "Ada", Level::Any).deal();
    insta_like(&circles.setup, &circles.questions, GOLDEN_CIRCLES);
    let transforms = exercise(LessonId::Transforms, 7, "", Level::Any).deal();
    insta_like(&transforms.setup, &transforms.questions, GOLDEN_TRANSFORMS);
    let achromatic = exercise(LessonId::Achromatic, 1, "", Level::First).deal();
    insta_like(&achromatic.setup, &achromatic.questions, GOLDEN_ACHROMATIC);
    let viewing = exercise(LessonId::Viewing, 1, "", Level::Any).deal();
    insta_like(&viewing.setup, &viewing.questions, GOLDEN_VIEWING);
    let illumination = exercise(LessonId::Illumination, 1, "", Level::Any).deal();
    insta_like(
        &illumination.setup,
        &illumination.questions,
        GOLDEN_ILLUMINATION,
    );
    let shading = exercise(LessonId::Shading, 1, "", Level::First).deal();
    insta_like(&shading.setup, &shading.questions, GOLDEN_SHADING);
    let accuracy = exercise(LessonId::Accuracy, 1, "", Level::First).deal();
    insta_like(&accuracy.setup, &accuracy.questions, GOLDEN_ACCURACY);
    let colour = exercise(LessonId::Colour, 1, "", Level::First).deal();
    insta_like(&colour.setup, &colour.questions, GOLDEN_COLOUR);
}

fn insta_like(
    setup: &[String],
    questions: &[rasterlab::lessons::exercise::Question],
    golden: &str,
) {
    let mut text = setup.join("\n");
    for q in questions {
        text.push('\n');
        text.push_str(&q.text());
        text.push_str(" -> ");
        text.push_str(&q.expected.right_answer());
    }
    assert_eq!(text, golden.trim());
}

const GOLDEN_LINES: &str = "
Midpoint line from (x0, y0) = (1, 0) to (x1, y1) = (7, 1).
Ties: diagonal (the notes' Figure 1): d = 0 is treated like d > 0.
At each step, give d = 2F(M) at the midpoint after the plotted pixel, or the next pixel.
Step 0, plotted (1, 0): the next pixel (E or NE)? -> E
Step 1, plotted (2, 0): the next pixel (E or NE)? -> E
Step 2, plotted (3, 0): the next pixel (E or NE)? -> NE
Step 3, plotted (4, 1): d = 2F(M) (exact)? -> -10
Step 4, plotted (5, 1): d = 2F(M) (exact)? -> -8
Step 5, plotted (6, 1): d = 2F(M) (exact)? -> -6
";

const GOLDEN_CIRCLES: &str = "
Midpoint circle of radius R = 20 around (0, 3), the first octant from (0, R) clockwise to the diagonal.
Decision variable: float (the notes): d = 1.25 − R in double precision.
At each step, give d at the midpoint M = (x_p + 1, y_p − ½), or the next pixel.
Step 0, plotted (x_p, y_p) = (0, 20) from the centre, pixel (0, 23): the next pixel (E or SE)? -> E
Step 1, plotted (x_p, y_p) = (1, 20) from the centre, pixel (1, 23): d (exact)? -> -15.75
Step 2, plotted (x_p, y_p) = (2, 20) from the centre, pixel (2, 23): the next pixel (E or SE)? -> E
Step 3, plotted (x_p, y_p) = (3, 20) from the centre, pixel (3, 23): d (exact)? -> -3.75
Step 4, plotted (x_p, y_p) = (4, 20) from the centre, pixel (4, 23): the next pixel (E or SE)? -> SE
Step 5, plotted (x_p, y_p) = (5, 19) from the centre, pixel (5, 22): d (exact)? -> -21.75
Step 6, plotted (x_p, y_p) = (6, 19) from the centre, pixel (6, 22): the next pixel (E or SE)? -> E
Step 7, plotted (x_p, y_p) = (7, 19) from the centre, pixel (7, 22): the next pixel (E or SE)? -> SE
The pixel (x_p, y_p) = (5, 19) from the centre, drawn in octant 1 (numbered clockwise from 0 at the top): its pixel x, y (x, y, exact)? -> 19, 8
";

const GOLDEN_ACHROMATIC: &str = "
4 intensity levels I_0 … I_3 from I0 = 0.008 to white (1), with a constant ratio r between neighbours.
A CRT with K = 1 and γ = 2.2 shows intensity I at grid voltage V (0 to 1).
The ratio r (to ±0.0001)? -> 5
The intensity I_1 of level 1 (to ±0.0001)? -> 0.04
The voltage V that shows I_1 (to ±0.001)? -> 0.2315
Which 2 × 2 pattern shows level 1 (■ black, □ white, rows left to right): A: ■■ ■■;  B: □■ ■□;  C: □■ ■■;  D: □■ □□ (A or B or C or D)? -> C
";

const GOLDEN_VIEWING: &str = "
The notes' perspective P(d) with d = 5: the eye at (0, 0, −d), the screen z = 0; vertices A = (5, -4, -3), B = (-1, -4, 5).
A vertex on or behind the eye (w = z/d + 1 ≤ 0) is clipped; a kept one lands at (x′, y′, z′) = (x, y, z)·d/(z + d).
A = (5, -4, -3) after clipping (kept or clipped)? -> kept
Where P(d) takes A = (5, -4, -3) (x′, y′, z′, each to ±0.01)? -> 12.5, -10, -7.5
B = (-1, -4, 5) after clipping (kept or clipped)? -> kept
Where P(d) takes B = (-1, -4, 5) (x′, y′, z′, each to ±0.01)? -> -0.5, -2, 2.5
";

const GOLDEN_ILLUMINATION: &str = "
Technique #7 at the point P = (-2, 3, -6) with N = (0, 0, 1), the eye at the origin (V from P to the eye).
One positional light at (-2, -3, -1), I_p = (1.3, 1.2, 1.4), f = 1/(1 + 0·d); ambient I_a = (0.3, 0.3, 0.1).
Material: k_a = 0.6, k_d = 0.3, k_s = 0.1, n = 4, O_d = (0.7, 0.4, 0.8), O_s = (0.9, 0.6, 0.8).
The ambient term I_a k_a O_d in R (to ±0.001)? -> 0.126
The light's attenuation f (to ±0.001)? -> 1
The diffuse term I_p k_d O_d (N·L) in R, before f (to ±0.001)? -> 0.1748
The specular term I_p k_s O_s (R·V)^n in R, before f (to ±0.001)? -> 0.0003
Which channels of the sum exceed 1 (none or R or G or RG or B or RB or GB or RGB)? -> none
";

const GOLDEN_SHADING: &str = "
Gouraud shading of a triangle on a 12 × 12 grid (y down, pixel centres at + ½): vertex 0 at (4, 7) with I = 0.1; vertex 1 at (1, 1) with I = 0.7; vertex 2 at (4, 0) with I = 0.4.
Along a scanline, I is interpolated along each crossed edge, then along the span between the crossings.
Scanline y = 0, the edge from vertex 1 to vertex 2: I where it crosses y + ½ (to ±0.01)? -> 0.55
Pixel (2, 0) of the span: I at its centre (to ±0.01)? -> 0.55
Pixel (3, 0) of the span: I at its centre (to ±0.01)? -> 0.436
";

const GOLDEN_ACCURACY: &str = "
A circle of radius R = 36 around the origin, drawn four ways: A = sqrt per column, B = parametric 8R, C = parametric 64, D = integer.
sqrt per column: two pixels per column from √(R² − x²); parametric N: N samples of (R cos θ, R sin θ), 8R of them for parametric 8R; integer: the midpoint algorithm.
The four ordered by gaps left, fewest first (the letters A, B, C, D in order)? -> B, D, A, C
The four ordered by duplicate plots, fewest first (the letters A, B, C, D in order)? -> C, D, A, B
";

const GOLDEN_COLOUR: &str = "
A colour (X, Y, Z) = (0.68, 0.75, 0.7), Y = 1 being the display's white.
A pixel with gamma-encoded (R′, G′, B′) = (106, 27, 232)/255.
The chromaticity of (X, Y, Z) = (0.68, 0.75, 0.7) (x, y, each to ±0.001)? -> 0.3192, 0.3521
Is (X, Y, Z) = (0.68, 0.75, 0.7) inside the sRGB gamut (in or out)? -> in
The Y of YIQ for the pixel (to ±0.001)? -> 0.2902
";

const GOLDEN_TRANSFORMS: &str = "
In the plane: P = (-1, -4), S = S(2, -3, 1), T = T(5, 4, 0).
Rotations are counterclockwise in degrees; products read as the notes write them, the rightmost factor acting first.
T·P, the point after T(5, 4, 0) (x, y, each to ±0.01)? -> 4, 0
P′ = S·T·P, the point after both (x, y, each to ±0.01)? -> 8, 0
Which product takes P = (-1, -4) to (3, 16) (S·T or T·S)? -> T·S
";

#[test]
fn colours_are_dealt_in_and_out_of_the_gamut() {
    let mut seen = [false; 2];
    for seed in 0..SEEDS {
        let case = exercise(LessonId::Colour, seed, "", Level::Any).deal();
        if let Expected::Choice { right, .. } = case.questions[1].expected {
            seen[right] = true;
        }
    }
    assert_eq!(seen, [true, true]);
}

#[test]
fn vertices_are_dealt_kept_and_clipped() {
    let mut seen = [false; 2];
    for seed in 0..SEEDS {
        for q in exercise(LessonId::Viewing, seed, "", Level::Any)
            .deal()
            .questions
        {
            if let Expected::Choice { right, .. } = q.expected {
                seen[right] = true;
            }
        }
    }
    assert_eq!(seen, [true, true]);
}

#[test]
fn lights_are_dealt_with_and_without_overflow() {
    let mut seen = std::collections::BTreeSet::new();
    for seed in 0..SEEDS {
        let case = exercise(LessonId::Illumination, seed, "", Level::Any).deal();
        if let Expected::Choice { right, .. } = case.questions[4].expected {
            seen.insert(right);
        }
    }
    assert!(seen.contains(&0) && seen.len() >= 4, "{seen:?}");
}

#[test]
fn every_dealt_triangle_asks_about_an_edge_and_its_span() {
    for level in Level::ALL {
        for seed in 0..SEEDS {
            let case = exercise(LessonId::Shading, seed, "", level).deal();
            assert!(case.questions.len() >= 2, "{level:?} {seed}");
            assert!(case.questions[0].prompt.contains("the edge from"));
        }
    }
}

#[test]
fn an_intensity_one_level_off_is_wrong() {
    for level in Level::ALL {
        for seed in 0..SEEDS {
            let case = exercise(LessonId::Achromatic, seed, "", level).deal();
            let (Expected::Number { value: r, .. }, Expected::Number { value: i_j, .. }) =
                (&case.questions[0].expected, &case.questions[1].expected)
            else {
                panic!("the ratio and the intensity are numbers")
            };
            let i_level = &case.questions[1].expected;
            for neighbour in [i_j * r, i_j / r] {
                assert_eq!(i_level.check(&num::exact(neighbour)), Ok(false), "{seed}");
            }
        }
    }
}

#[test]
fn lines_deal_every_octant_and_every_tie_rule_at_a_tie() {
    let mut octants = std::collections::BTreeSet::new();
    let mut ties = std::collections::BTreeSet::new();
    for seed in 0..SEEDS {
        for q in exercise(LessonId::Lines, seed, "", Level::Any)
            .deal()
            .questions
        {
            if let Expected::Choice { options, .. } = &q.expected {
                octants.insert(options.join("/"));
            }
            let text = q.explanation.to_string();
            if let Some(at) = text.find("a tie; the ") {
                ties.insert(text[at..].split_whitespace().nth(3).map(str::to_owned));
            }
        }
    }
    let all = [
        "E/NE", "N/NE", "N/NW", "W/NW", "W/SW", "S/SW", "S/SE", "E/SE",
    ];
    assert!(all.iter().all(|o| octants.contains(*o)), "{octants:?}");
    assert_eq!(ties.len(), 3, "{ties:?}");
}

#[test]
fn circles_deal_every_octant_and_ties() {
    let mut octants = std::collections::BTreeSet::new();
    let mut ties = 0;
    for seed in 0..SEEDS {
        for q in exercise(LessonId::Circles, seed, "", Level::Any)
            .deal()
            .questions
        {
            if let Some(at) = q.prompt.find("octant ") {
                octants.insert(q.prompt[at + 7..at + 8].to_owned());
            }
            if q.explanation
                .to_string()
                .contains("→ SE: d ← d + ΔSE = 0 +")
            {
                ties += 1;
            }
        }
    }
    assert_eq!(octants.len(), 7, "{octants:?}");
    assert!(ties > 0);
}

#[test]
fn an_attempt_all_right_then_one_wrong_is_marked_so() {
    let exercise = exercise(LessonId::Lines, 3, "ada", Level::Any);
    let mut attempt = Attempt::new(exercise.clone());
    let questions = attempt.case().questions.clone();
    for (i, q) in questions.iter().enumerate() {
        let text = if i == 1 {
            wrong_answers(&q.expected).remove(0)
        } else {
            q.expected.right_answer()
        };
        let feedback = attempt.answer(&text).expect("readable");
        assert_eq!(feedback.right, i != 1);
        assert_eq!(feedback.explanation, q.explanation);
    }
    assert!(attempt.finished());
    assert_eq!(attempt.first_mistake(), Some(1));
    assert_eq!(attempt.score(), questions.len() - 1);
    assert!(attempt.answer("E").is_err());
}

#[test]
fn answers_are_kept_in_a_short_form_that_checks_the_same() {
    for exercise in all_dealt() {
        let mut attempt = Attempt::new(exercise.clone());
        while let Some(q) = attempt.question() {
            // The right answer written long: numbers with leading zeros, then spaces up to the
            // longest answer read.
            let expected = q.expected.clone();
            let right = expected.right_answer();
            let padded: Vec<String> = right
                .split(", ")
                .map(|t| match (&expected, t.strip_prefix('-')) {
                    (Expected::Choice { .. } | Expected::Order { .. }, _) => t.to_owned(),
                    (_, Some(rest)) => format!("-000{rest}"),
                    (_, None) => format!("000{t}"),
                })
                .collect();
            let long = format!("{:<width$}", padded.join(" , "), width = MAX_ANSWER_CHARS);
            let short = expected.normalize(&right).expect("readable");
            attempt.answer(&long).expect("readable");
            assert_eq!(attempt.answers().last(), Some(&short), "{long}");
        }
        let text = code::encode(&attempt, u32::MAX);
        assert!(
            text.len() < MAX_CODE_CHARS / 2,
            "{exercise:?}: {}",
            text.len()
        );
        assert_eq!(code::decode(&text).map(|h| h.attempt).ok(), Some(attempt));
    }
}

/// A dealt attempt with some answers, right or wrong as `marks` says.
fn answered(lesson: LessonId, seed: u64, name: &str, level: Level, marks: &[bool]) -> Attempt {
    let mut attempt = Attempt::new(exercise(lesson, seed, name, level));
    for &right in marks {
        let Some(q) = attempt.question() else { break };
        let text = if right {
            q.expected.right_answer()
        } else {
            wrong_answers(&q.expected).remove(0)
        };
        attempt.answer(&text).expect("readable");
    }
    attempt
}

fn any_attempt() -> impl Strategy<Value = (Attempt, u32)> {
    let lesson = proptest::sample::select(lessons().collect::<Vec<_>>());
    let level = proptest::sample::select(Level::ALL.to_vec());
    (
        lesson,
        any::<u64>(),
        "[ -~]{0,12}",
        level,
        proptest::collection::vec(any::<bool>(), 0..10),
        any::<u32>(),
    )
        .prop_map(|(lesson, seed, name, level, marks, seconds)| {
            (answered(lesson, seed, &name, level, &marks), seconds)
        })
}

/// The positions of base32 digits in a code (after the prefix, not hyphens).
fn digit_positions(code: &str) -> Vec<usize> {
    code.char_indices()
        .skip(code::PREFIX.len())
        .filter(|&(_, c)| c != '-')
        .map(|(i, _)| i)
        .collect()
}

const DIGITS: &str = "0123456789ABCDEFGHJKMNPQRSTVWXYZ";

proptest! {
    #![proptest_config(crate::proptest_config_with_cases(64))]

    #[test]
    fn codes_round_trip((attempt, seconds) in any_attempt()) {
        let text = code::encode(&attempt, seconds);
        prop_assert!(text.starts_with("RL1-"));
        prop_assert!(text.bytes().all(|b| b.is_ascii_digit() || b.is_ascii_uppercase() || b == b'-'));
        let read = code::decode(&text).expect("its own code reads");
        prop_assert_eq!(&read.attempt, &attempt);
        prop_assert_eq!(read.seconds, seconds);
        // Pasted in lower case, wrapped over lines and indented, it still reads.
        let pasted: String = text
            .to_lowercase()
            .chars()
            .enumerate()
            .flat_map(|(i, c)| if i % 17 == 16 { vec!['\n', ' ', c] } else { vec![c] })
            .collect();
        let read = code::decode(&format!("  {pasted}\r\n")).ok().map(|h| h.attempt);
        prop_assert_eq!(read, Some(attempt));
    }

    #[test]
    fn any_one_changed_lost_or_added_digit_is_refused(
        (attempt, seconds) in any_attempt(),
        at in any::<prop::sample::Index>(),
        digit in 0..32usize,
    ) {
        let text = code::encode(&attempt, seconds);
        let positions = digit_positions(&text);
        let i = positions[at.index(positions.len())];
        let old = text.as_bytes()[i] as char;
        let new = DIGITS.as_bytes()[digit] as char;
        if new != old {
            let changed = format!("{}{new}{}", &text[..i], &text[i + 1..]);
            prop_assert!(code::decode(&changed).is_err(), "{changed}");
        }
        let added = format!("{}{new}{}", &text[..i], &text[i..]);
        prop_assert!(code::decode(&added).is_err(), "{added}");
        let lost = format!("{}{}", &text[..i], &text[i + 1..]);
        prop_assert!(code::decode(&lost).is_err(), "{lost}");
        prop_assert!(code::decode(&text[..i]).is_err());
    }
}

#[test]
fn hostile_code_text_is_refused_fast() {
    let start = std::time::Instant::now();
    let huge = format!("RL1-{}", "A".repeat(10 << 20));
    assert!(code::decode(&huge).is_err());
    let binary: String = (0..=255u8).map(char::from).collect();
    for text in [
        "",
        "RL1-",
        "RL1",
        "RL2-00000",
        "rl1-!!!!",
        &binary,
        "RL1-UUUUU",
        &format!("RL1-{}", "Z".repeat(MAX_CODE_CHARS)),
    ] {
        assert!(code::decode(text).is_err(), "{text:?}");
    }
    assert!(start.elapsed().as_secs_f64() < 1.0);
}

#[test]
fn next_pixel_questions_place_their_options_on_the_grid() {
    let mut asked = 0;
    for e in all_dealt().filter(|e| matches!(e.lesson(), LessonId::Lines | LessonId::Circles)) {
        for q in e.deal().questions {
            let Expected::Choice { options, .. } = &q.expected else {
                assert_eq!(q.next_pixel, None, "{}", q.prompt);
                continue;
            };
            let pixels = q
                .next_pixel
                .as_ref()
                .expect("a next-pixel question has its pixels");
            assert_eq!(pixels.candidates.len(), options.len(), "{}", q.prompt);
            let [x, y] = pixels.plotted;
            let [a, b] = [&pixels.candidates[0], &pixels.candidates[1]];
            if e.lesson() == LessonId::Lines {
                // The explanation names the same candidates, each after its option.
                let named = format!(
                    "Candidates: {} = ({}, {}) and {} = ({}, {})",
                    options[0], a[0], a[1], options[1], b[0], b[1]
                );
                assert!(
                    q.explanation.lines.iter().any(|l| l.text == named),
                    "{named}"
                );
                assert!(
                    q.prompt.contains(&format!("plotted ({x}, {y})")),
                    "{}",
                    q.prompt
                );
            } else {
                assert_eq!((a[0] - x, a[1] - y), (1, 0), "E: {}", q.prompt);
                assert_eq!((b[0] - x, b[1] - y), (1, -1), "SE: {}", q.prompt);
                assert!(
                    q.prompt.contains(&format!("pixel ({x}, {y})")),
                    "{}",
                    q.prompt
                );
            }
            asked += 1;
        }
    }
    assert!(asked > 20, "{asked} next-pixel questions");
}

/// The pattern question's right option has exactly the asked level's white dots, and the other
/// three do not, at every level and for many seeds.
#[test]
fn exactly_one_pattern_shows_the_asked_level() {
    for level in Level::ALL {
        for seed in 0..200 {
            let case = exercise(LessonId::Achromatic, seed, "", level).deal();
            let question = case.questions.last().expect("the pattern question");
            let text = question.text();
            let m: usize = text
                .split("shows level ")
                .nth(1)
                .and_then(|rest| rest.split(' ').next())
                .and_then(|m| m.parse().ok())
                .expect("the level in the prompt");
            let right = question.expected.right_answer();
            let whites: Vec<(String, usize)> = ["A", "B", "C", "D"]
                .iter()
                .map(|label| {
                    let drawn = text
                        .split(&format!("{label}: "))
                        .nth(1)
                        .and_then(|rest| rest.split(';').next())
                        .expect("a pattern")
                        .split(" (")
                        .next()
                        .expect("a pattern")
                        .to_owned();
                    (label.to_string(), drawn.matches('□').count())
                })
                .collect();
            for (label, white) in whites {
                assert_eq!(white == m, label == right, "seed {seed}, {level:?}: {text}");
            }
        }
    }
}
