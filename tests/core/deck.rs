//! Decks: a lecture round-trips through its file and its link, a damaged deck opens what it can
//! and names the rest, and the sample deck opens in full.

use proptest::prelude::*;
use rasterlab::lessons::registry::LessonId;
use rasterlab::link::deck::{Deck, MAX_DECK_BYTES, MAX_SLIDES, OpenedDeck, Slide, is_deck_link};
use rasterlab::link::{Setup, decode};

/// The sample deck shipped for §1–§2.
const SAMPLE: &str = include_str!("../../assets/decks/lines_and_circles.ron");

/// Any short text: titles and notes hold anything, quotes, newlines and slashes included.
fn words() -> impl Strategy<Value = String> {
    prop_oneof![Just(String::new()), ".{0,40}", "[ -~\n\"/\\\\#%]{0,20}"]
}

fn deck() -> impl Strategy<Value = Deck> {
    let slide = (words(), words(), crate::link::setup()).prop_map(|(title, note, setup)| Slide {
        title,
        note,
        setup,
    });
    (words(), prop::collection::vec(slide, 0..6)).prop_map(|(title, slides)| Deck { title, slides })
}

/// The deck of `opened`, which must have been read in full.
fn whole(opened: OpenedDeck) -> Deck {
    assert_eq!(opened.problems(), Vec::<String>::new());
    opened.deck()
}

proptest! {
    #![proptest_config(crate::proptest_config_with_cases(200))]

    #[test]
    fn a_deck_round_trips_through_its_link_and_its_file(deck in deck()) {
        let link = deck.link();
        prop_assert!(is_deck_link(&link), "{}", link);
        prop_assert_eq!(&whole(Deck::from_link(&link).expect("a deck link")), &deck);
        let file = deck.to_ron();
        prop_assert_eq!(&whole(Deck::from_ron(&file).expect("a deck file")), &deck);
    }

    #[test]
    fn any_text_is_a_deck_or_refused_without_panicking(text in ".{0,300}") {
        for read in [Deck::from_ron(&text), Deck::from_link(&text)] {
            match read {
                Ok(opened) => prop_assert!(opened.problems().iter().all(|p| !p.contains('\n'))),
                Err(why) => prop_assert!(!why.is_empty()),
            }
        }
    }
}

#[test]
fn the_sample_deck_opens_in_full_and_each_slide_as_its_own_link() {
    let opened = Deck::from_ron(SAMPLE).expect("the sample deck");
    let deck = whole(opened);
    assert_eq!(deck.slides.len(), 5);
    let lessons: Vec<LessonId> = deck.slides.iter().map(|s| s.setup.lesson()).collect();
    assert_eq!(
        lessons,
        [
            LessonId::Lines,
            LessonId::Lines,
            LessonId::Lines,
            LessonId::Circles,
            LessonId::Circles
        ]
    );
    for slide in &deck.slides {
        assert!(!slide.title.is_empty() && !slide.note.is_empty());
        let opened = decode(&slide.link()).expect("opens");
        assert_eq!(opened.problem, None, "{}", slide.title);
        assert_eq!(opened.link.setup, slide.setup);
    }
    // The second slide is Figure 1's line at its tie: the decision about to be made has d = 0.
    let Setup::Lines(tie) = &deck.slides[1].setup else {
        panic!("Lines")
    };
    let trace =
        rasterlab::raster::line::LineTrace::new(tie.setup.from, tie.setup.to, tie.setup.tie);
    let decision = trace
        .step(tie.step)
        .and_then(|s| s.decision)
        .expect("a decision");
    assert_eq!(decision.d, 0);
}

#[test]
fn a_deck_of_shipped_cases_has_a_short_link() {
    let deck = whole(Deck::from_ron(SAMPLE).expect("the sample deck"));
    let link = deck.link();
    // Every setup of the sample is a few fields away from v1's; the titles and notes are most
    // of it. A chat message or a QR code holds this.
    assert!(link.len() < 900, "{} bytes: {link}", link.len());
}

#[test]
fn a_damaged_slide_is_named_and_the_rest_opens() {
    let text = SAMPLE
        .replace("step=3", "step=99")
        .replace("#v1/circles/center=0,0/r=10", "#v1/nothing/r=10");
    let opened = Deck::from_ron(&text).expect("still a deck");
    let problems = opened.problems();
    assert_eq!(problems.len(), 2, "{problems:?}");
    assert!(
        problems[0].starts_with("slide 2 (") && problems[0].contains("step: 99"),
        "{}",
        problems[0]
    );
    assert!(
        problems[1].starts_with("slide 4: ") && problems[1].contains("'nothing'"),
        "{}",
        problems[1]
    );
    let deck = opened.deck();
    assert_eq!(
        deck.slides.len(),
        4,
        "the unreadable slide is left out, the others kept"
    );
    assert_eq!(deck.slides[1].title, "Figure 1's line at the tie");

    // An entry that is not a slide at all is named the same way.
    let text = SAMPLE.replacen("title: \"The circle with R = 10\"", "titel: \"R = 10\"", 1);
    let problems = Deck::from_ron(&text).expect("still a deck").problems();
    assert_eq!(problems.len(), 1, "{problems:?}");
    assert!(
        problems[0].starts_with("slide 4: not a slide"),
        "{}",
        problems[0]
    );
}

#[test]
fn a_changed_deck_link_still_opens_and_says_so() {
    let deck = whole(Deck::from_ron(SAMPLE).expect("the sample deck"));
    let link = deck.link();
    let (body, _) = link.rsplit_once("/check=").expect("a check");
    let opened = Deck::from_link(&format!("{body}/check=000000")).expect("still a deck");
    assert_eq!(opened.deck(), deck);
    let problems = opened.problems();
    assert_eq!(problems.len(), 1);
    assert!(problems[0].starts_with("the deck: ") && problems[0].contains("check"));
    // Cut short, the packed data no longer inflates: refused, not guessed at.
    let cut = &body[..body.len() - 10];
    assert!(Deck::from_link(cut).unwrap_err().contains("deck's data"));
}

#[test]
fn what_is_not_a_deck_is_refused_in_one_line() {
    for (text, needle) in [
        ("", "not a deck"),
        ("(version: 1)", "not a deck"),
        ("(version: 2, slides: [])", "newer"),
        ("#v1/lines/step=3", ""),
    ] {
        let why = Deck::from_ron(text).expect_err(text);
        assert!(why.contains(needle) && !why.contains('\n'), "{text}: {why}");
    }
    assert!(!is_deck_link("#v1/lines/step=3"));
    assert!(
        Deck::from_link("#v1/lines/step=3")
            .unwrap_err()
            .contains("not a deck")
    );
    let huge = " ".repeat(MAX_DECK_BYTES as usize + 1);
    assert!(Deck::from_ron(&huge).unwrap_err().contains("at most"));
    let many = format!(
        "(version: 1, slides: [{}])",
        "(title: \"\", link: \"lines\"),".repeat(MAX_SLIDES + 1)
    );
    assert!(Deck::from_ron(&many).unwrap_err().contains("slides"));
}
