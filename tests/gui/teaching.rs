//! Teaching with the app: decks built, presented and undone, the link to the class as a QR code,
//! and the canvas copied as a picture for a slide.

use egui::{Key, Modifiers, Vec2};
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use rasterlab::app::RasterlabApp;
use rasterlab::lessons::registry::LessonId;
use rasterlab::link::Setup;

use crate::common::harness_at;

const SIZE: Vec2 = Vec2::new(1280.0, 820.0);

/// Every QR code in the harness's rendered picture, decoded by rqrr.
fn scan(harness: &mut Harness<'static, RasterlabApp>) -> Vec<String> {
    let image = harness.render().expect("rendered");
    let (w, h) = image.dimensions();
    let mut prepared =
        rqrr::PreparedImage::prepare_from_greyscale(w as usize, h as usize, |x, y| {
            let p = image.get_pixel(x as u32, y as u32).0;
            ((u32::from(p[0]) + u32::from(p[1]) + u32::from(p[2])) / 3) as u8
        });
    prepared
        .detect_grids()
        .into_iter()
        .filter_map(|grid| grid.decode().ok().map(|(_, text)| text))
        .collect()
}

fn card_shown(harness: &Harness<'static, RasterlabApp>) -> bool {
    harness.query_by_label_contains("Scan to open").is_some()
}

#[test]
fn the_class_card_opens_with_its_key_and_its_drawn_code_scans_to_the_link() {
    for dark in [false, true] {
        let mut harness = harness_at(LessonId::Circles, SIZE);
        harness.state_mut().settings.dark = dark;
        harness.run();
        assert!(!card_shown(&harness));
        assert!(scan(&mut harness).is_empty(), "no code before the key");

        harness.key_press(Key::L);
        harness.run();
        assert!(card_shown(&harness), "L opens the card");
        let link = harness.state_mut().link_text();
        assert_eq!(scan(&mut harness), vec![link.clone()], "dark theme: {dark}");
        assert!(
            harness.query_by_label_contains(&link).is_some(),
            "the link is written under the code"
        );

        harness.key_press(Key::L);
        harness.run();
        assert!(!card_shown(&harness), "L puts it away");
        harness.key_press(Key::L);
        harness.run();
        harness.key_press(Key::Escape);
        harness.run();
        assert!(!card_shown(&harness), "so does Esc");
    }
}

#[test]
fn the_class_card_follows_the_setup_and_copies_its_link() {
    let mut harness = harness_at(LessonId::Lines, SIZE);
    harness.get_by_label("View").click();
    harness.run();
    harness
        .get_by_label_contains("Show link to the class")
        .click();
    harness.run();
    assert!(card_shown(&harness));
    let before = scan(&mut harness);

    harness.state_mut().lines.lesson.to = glam::IVec2::new(5, 9);
    harness.run();
    let after = scan(&mut harness);
    assert_ne!(before, after, "the code follows an edit");
    assert_eq!(after, vec![harness.state_mut().link_text()]);

    harness.get_by_label("Copy link").click();
    harness.step();
    let copied = harness
        .output()
        .platform_output
        .commands
        .iter()
        .any(|c| matches!(c, egui::OutputCommand::CopyText(text) if *text == after[0]));
    assert!(copied, "Copy link puts the code's text on the clipboard");
}

#[test]
fn ctrl_shift_c_copies_the_canvas_as_a_picture() {
    let mut harness = harness_at(LessonId::Lines, SIZE);
    harness.run();
    let pixmap = {
        use rasterlab::app::lessons::Lesson;
        harness
            .state()
            .lines
            .export_pixmap()
            .expect("a canvas drawn")
    };
    // One frame with the key in it, so that its output is the harness's last.
    let modifiers = Modifiers::COMMAND | Modifiers::SHIFT;
    harness.input_mut().events.push(egui::Event::Key {
        key: Key::C,
        physical_key: None,
        pressed: true,
        repeat: false,
        modifiers,
    });
    harness.step();
    let image = harness
        .output()
        .platform_output
        .commands
        .iter()
        .find_map(|c| match c {
            egui::OutputCommand::CopyImage(image) => Some(image.clone()),
            _ => None,
        })
        .expect("an image on the clipboard");
    assert_eq!(
        image.size,
        [pixmap.width() as usize, pixmap.height() as usize]
    );
    let first = pixmap.pixel(0, 0).expect("a pixel").demultiply();
    assert_eq!(
        image.pixels[0],
        egui::Color32::from_rgba_unmultiplied(
            first.red(),
            first.green(),
            first.blue(),
            first.alpha()
        )
    );
    harness.run();
    let notice = harness.state().notice.clone().unwrap_or_default();
    assert!(notice.starts_with("Copied the picture"), "{notice}");
}

fn click(harness: &mut Harness<'static, RasterlabApp>, label: &str) {
    harness.get_by_label(label).click();
    harness.run();
}

/// The lesson and setup each slide of the app's deck holds.
fn slide_setups(app: &RasterlabApp) -> Vec<Setup> {
    app.deck
        .deck
        .slides
        .iter()
        .map(|s| s.setup.clone())
        .collect()
}

#[test]
fn a_deck_of_three_setups_is_built_presented_with_page_keys_stepped_and_undone() {
    let mut harness = harness_at(LessonId::Lines, SIZE);
    harness.state_mut().lines.lesson.stepper.position = 2;
    click(&mut harness, "Edit");
    click(&mut harness, "Add this setup to the deck");
    assert!(harness.state().deck.open, "adding opens the deck's panel");
    click(&mut harness, "§2  Circles");
    click(&mut harness, "Add this setup");
    click(&mut harness, "§3  Transforms");
    click(&mut harness, "Add this setup");
    let setups = slide_setups(harness.state());
    let lessons: Vec<_> = setups.iter().map(Setup::lesson).collect();
    assert_eq!(
        lessons,
        [LessonId::Lines, LessonId::Circles, LessonId::Transforms]
    );
    let lines_at_2 = setups[0].clone();

    // Presenting: F5 puts the panel away; Page Up goes back a slide and opens its setup in
    // its lesson.
    harness.key_press(Key::F5);
    harness.run();
    assert!(harness.state().settings.presentation);
    assert!(!harness.state().deck.open, "presenting closes the panel");
    assert!(harness.query_by_label("Add this setup").is_none());
    harness.state_mut().lines.lesson.stepper.position = 7;
    harness.run();
    for (key, lesson) in [
        (Key::PageUp, LessonId::Circles),
        (Key::PageUp, LessonId::Lines),
        (Key::PageUp, LessonId::Lines),
    ] {
        harness.key_press(key);
        harness.run();
        assert_eq!(harness.state().current, lesson);
    }
    assert_eq!(
        harness.state().deck.slide,
        Some(0),
        "no slide before the first"
    );
    assert_eq!(harness.state().link_setup(LessonId::Lines), lines_at_2);
    assert!(
        harness.query_by_label_contains("1 / 3").is_some(),
        "the corner names the slide"
    );

    // → steps inside the slide; Page Down goes on to the next.
    harness.key_press(Key::ArrowRight);
    harness.run();
    assert_eq!(harness.state().lines.lesson.stepper.position, 3);
    assert_eq!(harness.state().deck.slide, Some(0));
    harness.key_press(Key::PageDown);
    harness.run();
    assert_eq!(harness.state().current, LessonId::Circles);
    assert!(harness.query_by_label_contains("2 / 3").is_some());

    // F5 again ends presenting and brings the panel back; a removed slide comes back with
    // the deck's undo.
    harness.key_press(Key::F5);
    harness.run();
    assert!(!harness.state().settings.presentation);
    assert!(
        harness.state().deck.open,
        "the panel is back after presenting"
    );
    harness.state_mut().notice = None;
    harness.run();
    let remove = harness.get_all_by_label("✕").count();
    assert_eq!(remove, 3, "one ✕ a slide");
    harness
        .get_all_by_label("✕")
        .nth(1)
        .expect("the second")
        .click();
    harness.run();
    assert_eq!(harness.state().deck.deck.slides.len(), 2);
    click(&mut harness, "↶");
    assert_eq!(slide_setups(harness.state()), setups);
    // Ctrl+Z over the panel undoes the deck's edits, elsewhere the lesson's.
    click(&mut harness, "↷");
    assert_eq!(harness.state().deck.deck.slides.len(), 2);
    let circles_before = harness.state().circles.lesson.clone();
    harness.state_mut().circles.lesson.radius += 3;
    harness.run();
    let over = harness.get_by_label("Add this setup").rect().center();
    harness.hover_at(over);
    harness.key_press_modifiers(Modifiers::COMMAND, Key::Z);
    harness.run();
    assert_eq!(slide_setups(harness.state()), setups, "the deck's undo");
    assert_ne!(harness.state().circles.lesson, circles_before);
    harness.hover_at(egui::pos2(300.0, 300.0));
    harness.key_press_modifiers(Modifiers::COMMAND, Key::Z);
    harness.run();
    assert_eq!(
        harness.state().circles.lesson,
        circles_before,
        "the lesson's undo"
    );
    assert_eq!(slide_setups(harness.state()), setups);
}

#[test]
fn a_deck_link_opens_its_slides_and_the_students_work_is_one_undo_away() {
    let file = std::fs::read_to_string("assets/decks/lines_and_circles.ron").expect("sample");
    let deck = rasterlab::link::deck::Deck::from_ron(&file)
        .expect("a deck")
        .deck();
    let mut harness = harness_at(LessonId::Lines, SIZE);
    harness.state_mut().lines.lesson.to = glam::IVec2::new(5, 5);
    harness.run();
    harness
        .state_mut()
        .open_link(&format!("https://example.org/rasterlab/{}", deck.link()));
    harness.run();
    let app = harness.state();
    assert_eq!(app.notice, None);
    assert_eq!(app.deck.deck, deck);
    assert_eq!(app.deck.slide, Some(0));
    assert_eq!(app.link_setup(LessonId::Lines), deck.slides[0].setup);
    harness.key_press_modifiers(Modifiers::COMMAND, Key::Z);
    harness.run();
    assert_eq!(harness.state().lines.lesson.to, glam::IVec2::new(5, 5));

    harness.state_mut().open_link("#v1/deck/AAAA/check=000000");
    harness.run();
    let notice = harness.state().notice.clone().unwrap_or_default();
    assert!(notice.starts_with("Cannot open the deck"), "{notice}");
    assert_eq!(harness.state().deck.deck, deck, "a bad link keeps the deck");
}

#[test]
fn b_blanks_the_screen_while_presenting_and_b_or_a_click_brings_it_back() {
    let mut harness = harness_at(LessonId::Lines, SIZE);
    harness.key_press(Key::B);
    harness.run();
    assert!(
        !harness.state().deck.blank,
        "B is a letter outside presentation mode"
    );
    harness.state_mut().settings.presentation = true;
    harness.run();
    harness.key_press(Key::B);
    harness.run();
    assert!(harness.state().deck.blank);
    let image = harness.render().expect("rendered");
    assert!(
        image.pixels().all(|p| p.0[..3] == [0, 0, 0]),
        "nothing but black shows"
    );
    harness.key_press(Key::B);
    harness.run();
    assert!(!harness.state().deck.blank);
    harness.key_press(Key::B);
    harness.run();
    crate::common::click_at(&harness, egui::pos2(300.0, 300.0));
    harness.run();
    assert!(!harness.state().deck.blank, "a click brings it back");
}

#[test]
fn while_a_deck_is_presented_the_card_opens_the_deck_or_says_why_the_slide() {
    let mut harness = harness_at(LessonId::Lines, SIZE);
    for lesson in [LessonId::Lines, LessonId::Circles] {
        harness.state_mut().current = lesson;
        harness.state_mut().add_to_deck();
    }
    harness.state_mut().show_slide(0);
    harness.run();
    harness.key_press(Key::L);
    harness.run();
    let deck_link = format!("rasterlab:{}", harness.state().deck.deck.link());
    assert_eq!(scan(&mut harness), vec![deck_link]);
    assert!(
        harness
            .query_by_label_contains("Scan to open this deck")
            .is_some()
    );

    // Five slides with notes make a link too dense for the back of the hall.
    let file = std::fs::read_to_string("assets/decks/lines_and_circles.ron").expect("sample");
    let deck = rasterlab::link::deck::Deck::from_ron(&file)
        .expect("a deck")
        .deck();
    harness.state_mut().open_link(&deck.link());
    harness.run();
    let slide = harness.state_mut().link_text();
    assert_eq!(scan(&mut harness), vec![slide]);
    assert!(
        harness
            .query_by_label_contains("this code opens this slide alone")
            .is_some()
    );
}

#[test]
fn export_animation_writes_one_frame_a_step_and_says_what_lessons_have_runs() {
    let path = std::env::temp_dir().join(format!("rasterlab-gui-anim-{}.png", std::process::id()));
    let mut harness = harness_at(LessonId::Colour, SIZE);
    click(&mut harness, "File");
    click(&mut harness, "Export animation…");
    assert!(
        harness
            .query_by_label_contains("has no stepped run")
            .is_some(),
        "Colour says it has no run"
    );
    click(&mut harness, "§1  Lines");
    click(&mut harness, "Animated PNG");
    harness.state_mut().animation.set_path(&path);
    click(&mut harness, "Export");
    crate::common::settle(&mut harness, |app| app.animation.busy());
    let bytes = std::fs::read(&path).expect("the file was written");
    std::fs::remove_file(&path).ok();
    let decoder = png::Decoder::new(std::io::Cursor::new(bytes));
    let reader = decoder.read_info().expect("a PNG");
    let frames = reader
        .info()
        .animation_control()
        .expect("animated")
        .num_frames;
    let steps = rasterlab::raster::line::LineTrace::new(
        harness.state().lines.lesson.from,
        harness.state().lines.lesson.to,
        harness.state().lines.lesson.tie,
    )
    .decision_count();
    assert_eq!(u64::from(frames), steps + 1, "steps 0 to the last");
    assert_eq!((reader.info().width, reader.info().height), (640, 400));
    assert!(
        harness.query_by_label_contains("frames,").is_some(),
        "it says what it saved"
    );
}

/// Presses of `key` arriving together, as on a slow frame; one frame takes them in.
fn presses_in_one_frame(
    harness: &mut Harness<'static, RasterlabApp>,
    modifiers: Modifiers,
    key: Key,
    count: usize,
) {
    for pressed in [true, false].repeat(count) {
        harness.input_mut().events.push(egui::Event::Key {
            key,
            physical_key: None,
            pressed,
            repeat: false,
            modifiers,
        });
    }
    harness.step();
    harness.run();
}

/// A slow frame takes in every press that came during it: three → are three steps, two Page
/// Down two slides, three Ctrl+Z three undos.
#[test]
fn presses_that_arrive_in_one_frame_each_count() {
    let mut harness = harness_at(LessonId::Lines, SIZE);
    for lesson in [LessonId::Lines, LessonId::Circles, LessonId::Transforms] {
        harness.state_mut().current = lesson;
        harness.state_mut().add_to_deck();
    }
    harness.state_mut().deck.open = false;
    harness.state_mut().show_slide(0);
    harness.run();
    assert_eq!(harness.state().lines.lesson.stepper.position, 0);
    presses_in_one_frame(&mut harness, Modifiers::NONE, Key::ArrowRight, 3);
    assert_eq!(harness.state().lines.lesson.stepper.position, 3);
    presses_in_one_frame(&mut harness, Modifiers::NONE, Key::PageDown, 2);
    assert_eq!(harness.state().deck.slide, Some(2));
    assert_eq!(harness.state().current, LessonId::Transforms);

    // Three edits, and three Ctrl+Z in one frame take back all three.
    harness.state_mut().current = LessonId::Circles;
    harness.run();
    let before = harness.state().circles.lesson.clone();
    for _ in 0..3 {
        harness.state_mut().circles.lesson.radius += 1;
        harness.run();
    }
    presses_in_one_frame(&mut harness, Modifiers::COMMAND, Key::Z, 3);
    assert_eq!(harness.state().circles.lesson, before);
}
