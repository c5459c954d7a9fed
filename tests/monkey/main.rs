//! The monkey test: every lesson driven by a seeded random stream of clicks, drags, shortcut
//! keys, typed and pasted text (digits, signs, `e308`, `NaN`, letters, a long paste), window
//! resizes from 1024×700 to 1920×1080 and presentation mode on and off; and, from a second
//! stream of the same seed, once a batch, an item of the Edit or View menu, or a link opened
//! (the current setup's, cut short, or with one byte changed). After each batch:
//! no panic, every lesson's state within its documented ranges ([`Check`]), the controls
//! panel within its bound and the canvas at least its minimum; at the end, undoing every
//! lesson's edits returns it to where it started.
//!
//! CI runs a short stream per seed. A long run, by hand:
//! `RASTERLAB_MONKEY_EVENTS=20000 RASTERLAB_MONKEY_SEEDS=1,2,3 cargo test --test monkey`.
//! A failing seed is printed; keep it as a named test below with its event count.
//!
//! One test binary of its own: it works in a temporary folder set as the
//! current directory, so that a scene the monkey saves lands there; it clicks the menu bar
//! only to choose Edit and View items by name, since File → Export would write into the home
//! folder.
#![cfg(feature = "gui")]

use egui::{Event, Key, Modifiers, Pos2, Vec2};
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use rasterlab::app::RasterlabApp;
use rasterlab::app::lessons::{CONTROLS_MIN, CONTROLS_SHARE};
use rasterlab::lessons::registry::LessonId;
use rasterlab::link::Setup;

/// Events per seed in CI.
const CI_EVENTS: usize = 1500;

/// The menu bar's height, in points, which the monkey leaves alone.
const MENU_BAR: f32 = 28.0;

/// Events between checks.
const BATCH: usize = 50;

/// xorshift64*: a tiny seeded stream, so a seed names the same run on every machine.
struct Stream(u64);

impl Stream {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }

    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }

    fn unit(&mut self) -> f32 {
        (self.next() >> 40) as f32 / (1u64 << 24) as f32
    }
}

const TEXTS: [&str; 12] = [
    "7",
    "123",
    "-3",
    "0.5",
    "1e308",
    "-1e308",
    "e308",
    "NaN",
    "inf",
    "abc",
    "−2",
    "2147483648",
];

const KEYS: [Key; 12] = [
    Key::ArrowRight,
    Key::ArrowLeft,
    Key::Space,
    Key::Home,
    Key::End,
    Key::Enter,
    Key::Escape,
    Key::Tab,
    Key::Backspace,
    Key::F1,
    Key::F5,
    Key::A,
];

const COMMAND_KEYS: [Key; 8] = [
    Key::Z,
    Key::Y,
    Key::Num1,
    Key::Num4,
    Key::Num7,
    Key::Num9,
    Key::Minus,
    Key::Num0,
];

fn harness() -> Harness<'static, RasterlabApp> {
    let mut app = RasterlabApp::default();
    app.settings.show_timings = false;
    app.settings.welcomed = true;
    Harness::builder()
        .with_size(Vec2::new(1280.0, 800.0))
        .with_max_steps(64)
        .with_context_setup(rasterlab::app::setup_context)
        .build_ui_state(|ui, app: &mut RasterlabApp| app.show(ui), app)
}

/// The state undo restores, per lesson (the Lines and Circles steps are not edits).
fn undoable(app: &mut RasterlabApp, lesson: LessonId) -> Option<Setup> {
    match app.link_setup(lesson) {
        Setup::Lines(mut s) => {
            s.step = 0;
            Some(Setup::Lines(s))
        }
        Setup::Circles(mut s) => {
            s.step = 0;
            Some(Setup::Circles(s))
        }
        // Switching the topic is not an edit there.
        Setup::Accuracy(_) => None,
        setup => Some(setup),
    }
}

fn checked(app: &RasterlabApp) -> Result<(), String> {
    for lesson in LessonId::ALL {
        app.check(lesson)
            .map_err(|why| format!("{}: {why}", lesson.title()))?;
    }
    Ok(())
}

/// The layout bounds: the controls panel no wider than its share, the canvas at least a
/// quarter of the window, whenever the zoom leaves room for both (at the largest UI zooms a
/// 1024-pixel window is narrower than the navigator and the panel's minimum together).
fn laid_out(harness: &Harness<'static, RasterlabApp>) -> Result<(), String> {
    let app = harness.state();
    let Some(layout) = app.layout else {
        return Ok(());
    };
    let width = harness.ctx.content_rect().width();
    let controls = layout.controls.width();
    let limit = (width * CONTROLS_SHARE).max(CONTROLS_MIN) + 1.0;
    if controls > limit {
        return Err(format!(
            "the controls panel is {controls} wide, over {limit}"
        ));
    }
    if harness.ctx.zoom_factor() <= 1.5 && layout.canvas.width() < width * 0.25 {
        return Err(format!(
            "the canvas is {} wide in a window of {width}",
            layout.canvas.width()
        ));
    }
    Ok(())
}

fn act(harness: &mut Harness<'static, RasterlabApp>, s: &mut Stream, size: &mut Vec2) {
    // Below the menu bar: File → Export would write into the user's home folder.
    let at = |s: &mut Stream, size: Vec2| {
        Pos2::new(s.unit() * size.x, MENU_BAR + s.unit() * (size.y - MENU_BAR))
    };
    let zoom = harness.ctx.zoom_factor();
    let points = *size / zoom;
    match s.below(20) {
        0..=6 => {
            let pos = at(s, points);
            harness.hover_at(pos);
            harness.drag_at(pos);
            harness.drop_at(pos);
        }
        7..=8 => {
            let (from, to) = (at(s, points), at(s, points));
            harness.hover_at(from);
            harness.drag_at(from);
            harness.step();
            harness.hover_at(from.lerp(to, 0.5));
            harness.step();
            harness.hover_at(to);
            harness.drop_at(to);
        }
        9 => {
            let pos = at(s, points);
            harness.event(Event::PointerMoved(pos));
            harness.event(Event::MouseWheel {
                unit: egui::MouseWheelUnit::Line,
                delta: Vec2::new(0.0, s.unit() * 6.0 - 3.0),
                phase: egui::TouchPhase::Move,
                modifiers: Modifiers::NONE,
                source: egui::MouseWheelSource::Wheel,
            });
        }
        10..=12 => harness.key_press(KEYS[s.below(KEYS.len())]),
        13 => {
            let key = COMMAND_KEYS[s.below(COMMAND_KEYS.len())];
            let shift = s.below(4) == 0;
            let modifiers = if shift {
                Modifiers::COMMAND.plus(Modifiers::SHIFT)
            } else {
                Modifiers::COMMAND
            };
            harness.key_press_modifiers(modifiers, key);
        }
        14..=16 => harness.event(Event::Text(TEXTS[s.below(TEXTS.len())].to_owned())),
        17 => harness.event(Event::Paste("9".repeat(5000 + s.below(5000)))),
        18 => {
            *size = Vec2::new(
                1024.0 + s.unit() * (1920.0 - 1024.0),
                700.0 + s.unit() * (1080.0 - 700.0),
            );
            harness.set_size(*size);
        }
        _ => {
            let app = harness.state_mut();
            app.settings.presentation = !app.settings.presentation;
        }
    }
    harness.step();
}

/// The Edit and View menus' items, by the start of their labels.
const MENU_ITEMS: [(&str, &str); 10] = [
    ("Edit", "Undo"),
    ("Edit", "Redo"),
    ("Edit", "Reset this lesson"),
    ("Edit", "Reset all lessons"),
    ("Edit", "Copy link to this setup"),
    ("View", "Presentation mode"),
    ("View", "Show measured times"),
    ("View", "Zoom in"),
    ("View", "Zoom out"),
    ("View", "Actual size"),
];

/// Once a batch: a menu item, or a link opened whole, cut short or with one byte changed.
fn menus_and_links(harness: &mut Harness<'static, RasterlabApp>, s: &mut Stream) {
    if s.below(2) == 0 {
        let (menu, item) = MENU_ITEMS[s.below(MENU_ITEMS.len())];
        let opened = harness
            .query_all_by_label(menu)
            .next()
            .map(|node| node.click());
        if opened.is_some() {
            // The menu opens in the next frame, its items laid out in the one after.
            harness.step();
            harness.step();
            if let Some(node) = harness.query_all_by_label_contains(item).next() {
                node.click();
            }
            harness.step();
            harness.key_press(Key::Escape);
        }
    } else {
        let link = harness.state_mut().link().fragment();
        let mut bytes = link.into_bytes();
        let at = s.below(bytes.len());
        match s.below(3) {
            0 => {}
            1 => bytes.truncate(at),
            _ => bytes[at] = b"/=,~!%#x09"[s.below(10)],
        }
        harness
            .state_mut()
            .open_link(&String::from_utf8_lossy(&bytes));
    }
    harness.step();
}

fn monkey(seed: u64, events: usize) {
    let dir = std::env::temp_dir().join(format!("rasterlab-monkey-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a temporary folder");
    std::env::set_current_dir(&dir).expect("the temporary folder as the current directory");
    let mut harness = harness();
    let mut start = Vec::new();
    for lesson in LessonId::ALL {
        start.push(undoable(harness.state_mut(), lesson));
    }
    let mut s = Stream(seed.wrapping_mul(0x9e37_79b9_7f4a_7c15) | 1);
    // A stream of its own, so that the first one's runs (named tests below) stay as they were.
    let mut menus = Stream(seed.wrapping_mul(0xd1b5_4a32_d192_ed03) | 1);
    let mut size = Vec2::new(1280.0, 800.0);
    for event in 0..events {
        // Each lesson gets its share of the stream.
        if event % (events / LessonId::ALL.len()).max(1) == 0 {
            harness.state_mut().current = LessonId::ALL[s.below(LessonId::ALL.len())];
        }
        act(&mut harness, &mut s, &mut size);
        if event % BATCH == BATCH - 1 {
            menus_and_links(&mut harness, &mut menus);
            let state = checked(harness.state()).and_then(|()| laid_out(&harness));
            if let Err(why) = state {
                panic!("monkey seed {seed}, after event {event}: {why}");
            }
        }
    }
    for (lesson, start) in LessonId::ALL.into_iter().zip(start) {
        let app = harness.state_mut();
        while app.lesson_mut(lesson).can_undo() {
            app.lesson_mut(lesson).undo();
        }
        assert_eq!(
            undoable(app, lesson),
            start,
            "monkey seed {seed}: undoing every edit returns {} to its start",
            lesson.title()
        );
    }
}

/// Seed 2 once dragged past the chromaticity diagram's axes and picked y = −0.543.
#[test]
fn monkey_seed_2_picks_no_chromaticity_off_the_diagram() {
    monkey(2, 1500);
}

/// Seed 3 once zoomed a wide canvas past the largest texture the GPU takes (2242 > 2048).
#[test]
fn monkey_seed_3_keeps_every_texture_within_the_gpu_limit() {
    monkey(3, 1500);
}

#[test]
fn monkey_seeds() {
    let events = std::env::var("RASTERLAB_MONKEY_EVENTS")
        .ok()
        .and_then(|n| n.parse().ok())
        .unwrap_or(CI_EVENTS);
    let seeds: Vec<u64> = std::env::var("RASTERLAB_MONKEY_SEEDS")
        .ok()
        .map(|list| list.split(',').filter_map(|s| s.parse().ok()).collect())
        .unwrap_or_else(|| vec![1, 4]);
    for seed in seeds {
        eprintln!("monkey seed {seed}, {events} events");
        monkey(seed, events);
    }
}
