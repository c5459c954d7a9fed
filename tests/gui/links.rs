//! Links to a setup, opened in the real app: one undoable edit, and a damaged link says what it
//! could not restore while every lesson keeps its work.

use egui::{Key, Modifiers, Vec2};
use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT, Queryable};
use glam::IVec2;
use rasterlab::app::RasterlabApp;
use rasterlab::lessons::lines::LineLesson;
use rasterlab::lessons::registry::LessonId;
use rasterlab::link::{LinesSetup, Link, Options, Setup};
use rasterlab::raster::line::TieRule;

use crate::common::harness_at;

const SIZE: Vec2 = Vec2::new(1280.0, 820.0);

fn click(harness: &mut Harness<'static, RasterlabApp>, label: &str) {
    harness.get_by_label(label).click();
    harness.run();
}

/// The link to the notes' Figure 1 line (0,0)→(8,3), with the notes' tie rule, at step 3.
fn figure_1_at_step_3() -> String {
    let mut setup = LineLesson::default().setup();
    setup.tie = TieRule::Diagonal;
    let link = Link {
        setup: Setup::Lines(LinesSetup { setup, step: 3 }),
        options: Options::default(),
    };
    format!("https://example.org/rasterlab/{}", link.fragment())
}

#[test]
fn a_link_opens_its_setup_and_one_undo_returns_to_the_work_before() {
    let mut harness = harness_at(LessonId::Circles, SIZE);
    click(&mut harness, "§1  Lines");
    click(&mut harness, "Slope 1");
    assert_eq!(harness.state().lines.lesson.to, IVec2::new(8, 8));
    let tie_before = harness.state().lines.lesson.tie;

    harness.state_mut().open_link(&figure_1_at_step_3());
    harness.run();
    let app = harness.state();
    assert_eq!(app.current, LessonId::Lines);
    assert_eq!(app.notice, None, "the whole link was read");
    let lesson = &app.lines.lesson;
    assert_eq!((lesson.from, lesson.to), (IVec2::ZERO, IVec2::new(8, 3)));
    assert_eq!(lesson.tie, TieRule::Diagonal);
    assert_eq!(lesson.stepper.position, 3);
    // After E, NE, E (d = −2, 4, −6) the pixel plotted last is (3, 1).
    assert_eq!(lesson.current().pixel, IVec2::new(3, 1));
    harness
        .get_by_label_contains("line from (0,0) to (8,3), step 3 of 8")
        .hover();

    harness.key_press_modifiers(Modifiers::COMMAND, Key::Z);
    harness.run();
    let lesson = &harness.state().lines.lesson;
    assert_eq!(lesson.to, IVec2::new(8, 8), "one undo step back");
    assert_eq!(lesson.tie, tie_before);
}

#[test]
fn a_damaged_link_says_what_it_could_not_read_and_every_lesson_keeps_its_work() {
    let mut harness = harness_at(LessonId::Lines, SIZE);
    harness
        .state_mut()
        .circles
        .lesson
        .set_circle(IVec2::new(4, -2), 17, Default::default())
        .expect("a valid circle");
    let circles_before = harness.state().circles.lesson.clone();
    let accuracy_before = harness.state().link_setup(LessonId::Accuracy);

    harness
        .state_mut()
        .open_link("#v1/lines/from=2,2/to=9,x/tie=diagonal/step=1");
    harness.run();
    let message = harness.state().notice.clone().expect("a message");
    assert!(
        message.contains("to: 'x' is not a 32-bit integer"),
        "{message}"
    );
    assert!(!message.contains('\n'), "{message}");
    harness.get_by_label_contains("could not be read in full");
    let app = harness.state();
    assert_eq!(
        app.lines.lesson.from,
        IVec2::new(2, 2),
        "what could be read"
    );
    assert_eq!(
        app.lines.lesson.to,
        IVec2::new(8, 3),
        "the refused field is kept"
    );
    assert_eq!(app.circles.lesson, circles_before);

    harness.state_mut().open_link("#v1/painting/brush=wide");
    harness.run();
    let app = harness.state_mut();
    assert_eq!(app.current, LessonId::Lines, "nothing is opened");
    let message = app.notice.clone().expect("a message");
    assert!(message.starts_with("Cannot open the link"), "{message}");
    assert_eq!(app.lines.lesson.from, IVec2::new(2, 2));
    assert_eq!(app.link_setup(LessonId::Accuracy), accuracy_before);
    click(&mut harness, "✕");
    assert_eq!(harness.state().notice, None);
}

#[test]
fn copy_link_copies_the_setup_as_it_is() {
    let mut harness = harness_at(LessonId::Lines, SIZE);
    for _ in 0..3 {
        click(&mut harness, "Step");
    }
    click(&mut harness, "Edit");
    click(&mut harness, "Copy link to this setup");
    let message = harness.state().notice.clone().expect("a message");
    let copied = message.strip_prefix("Copied: ").expect("the link");
    assert!(
        copied.starts_with("rasterlab:#v1/lines/from=0,0/to=8,3/"),
        "{copied}"
    );
    assert!(copied.contains("/step=3/"), "{copied}");
    // The copied link opens the same setup in a fresh app.
    let mut other = harness_at(LessonId::Shading, SIZE);
    other.state_mut().open_link(copied);
    other.run();
    assert_eq!(other.state().notice, None);
    assert_eq!(other.state().lines.lesson.stepper.position, 3);
}

/// A link to the Illumination lesson whose scene is `count` spheres of 1024 × 1024: valid field
/// by field, and a few hundred characters long.
fn heavy_link(count: usize) -> String {
    let sphere = rasterlab::scene::Object {
        shape: rasterlab::scene::Shape::Sphere {
            stacks: 1024,
            slices: 1024,
        },
        ..rasterlab::scene::Object::default()
    };
    let mut scene = rasterlab::scene::preset("phong_sphere").expect("shipped");
    scene.objects = vec![sphere; count];
    Link {
        setup: Setup::Illumination(scene),
        options: Options::default(),
    }
    .fragment()
}

#[test]
fn a_link_to_a_scene_far_past_the_work_budget_is_refused_and_nothing_runs_away() {
    let link = heavy_link(100);
    assert!(link.len() < 1000, "{} characters", link.len());
    let mut harness = harness_at(LessonId::Illumination, SIZE);
    let before = harness.state().illumination.lesson.scene.clone();
    harness.state_mut().open_link(&link);
    // The kept scene's render may still be waking the UI: a frame need not settle.
    let _ = harness.try_run();
    let app = harness.state();
    let notice = app.notice.clone().expect("a notice");
    assert!(
        notice.contains("the scene has 209,510,400 triangles; at most 1,000,000"),
        "{notice}"
    );
    assert_eq!(app.illumination.lesson.scene, before, "the scene is kept");
    // What renders is the scene kept, which finishes as always.
    for _ in 0..200 {
        if !harness.state().illumination.rendering() {
            break;
        }
        std::thread::sleep(std::time::Duration::from_millis(20));
        harness.step();
    }
    let shown = harness
        .state()
        .illumination
        .shown_render()
        .map(|r| r.scene.clone());
    assert_eq!(shown, Some(before));
}

#[test]
fn a_notice_shows_at_most_200_characters_and_the_rest_on_hover() {
    let mut harness = harness_at(LessonId::Lines, SIZE);
    let bad: String = (0..30).map(|i| format!("/x{i}=1")).collect();
    harness.state_mut().open_link(&format!("#v1/lines{bad}"));
    harness.run();
    let notice = harness.state().notice.clone().expect("a notice");
    assert!(notice.chars().count() > 200, "{notice}");
    let shown = harness.get_by_label_contains("could not be read in full");
    let node = shown.accesskit_node();
    let text = node.label().or(node.value()).unwrap_or_default();
    assert!(
        text.chars().count() <= 201,
        "{} characters: {text}",
        text.chars().count()
    );
    assert!(text.ends_with('…'), "{text}");
}

#[test]
fn resetting_a_lesson_cancels_the_render_under_way() {
    let mut harness = harness_at(LessonId::Illumination, SIZE);
    // The first render may still be waking the UI: a frame need not settle.
    let _ = harness.try_run();
    // Within the budget but far from quick: a million triangles.
    let mut scene = rasterlab::scene::preset("phong_sphere").expect("shipped");
    scene.objects.truncate(1);
    scene.objects[0].shape = rasterlab::scene::Shape::Sphere {
        stacks: 1024,
        slices: 488,
    };
    harness.state_mut().illumination.lesson.scene = scene;
    harness.step();
    assert!(
        harness.state().illumination.rendering(),
        "the render started"
    );
    harness.state_mut().reset(LessonId::Illumination);
    assert!(
        !harness.state().illumination.rendering(),
        "the render of the replaced scene was cancelled"
    );
}

#[test]
fn an_embedding_link_shows_the_lesson_alone_and_offers_only_its_lessons() {
    let mut harness = harness_at(LessonId::Lines, Vec2::new(1280.0, 820.0));
    harness
        .state_mut()
        .open_link("#v1/circles/embed=on/lessons=lines,circles");
    harness.run();
    assert_eq!(harness.state().current, LessonId::Circles);
    assert!(harness.query_by_label("File").is_none(), "no menu bar");
    assert!(harness.query_by_label("§1  Lines").is_some());
    assert!(harness.query_by_label("§3  Transforms").is_none());
    harness.key_press_modifiers(Modifiers::COMMAND, Key::Num3);
    harness.run();
    assert_eq!(harness.state().current, LessonId::Circles, "not offered");
    harness.key_press_modifiers(Modifiers::COMMAND, Key::Num1);
    harness.run();
    assert_eq!(harness.state().current, LessonId::Lines);
    // One lesson: no list at all.
    harness
        .state_mut()
        .open_link("#v1/lines/embed=on/lessons=lines");
    harness.run();
    assert!(harness.query_by_label("§1  Lines").is_none());
    let link = harness.state_mut().link().fragment();
    assert!(link.contains("/embed=on/lessons=lines/"), "{link}");
}

#[test]
fn a_locking_link_shows_its_locked_fields_disabled_and_holds_them_through_undo() {
    let mut harness = harness_at(LessonId::Lines, SIZE);
    harness
        .state_mut()
        .open_link("#v1/lines/from=2,1/to=9,4/lock=from,to");
    harness.run();
    assert!(
        harness
            .query_by_label("Locked by the link: from, to")
            .is_some()
    );
    // The first field labelled "x =" is From x.
    let from_x = |harness: &Harness<'static, RasterlabApp>| {
        let field = harness.query_all_by_label("x =").next().unwrap();
        field.accesskit_node().is_disabled()
    };
    assert!(from_x(&harness), "the locked endpoint's field");
    assert!(
        !harness
            .get_by_label("Overlay the line drawn backwards (to → from)")
            .accesskit_node()
            .is_disabled(),
        "a field left free"
    );
    // Undo reaches back to the setup before the link; the lock puts the endpoints back.
    harness.key_press_modifiers(Modifiers::COMMAND, Key::Z);
    harness.run();
    harness.run();
    let lesson = &harness.state().lines.lesson;
    assert_eq!(
        (lesson.from, lesson.to),
        (IVec2::new(2, 1), IVec2::new(9, 4))
    );
    let notice = harness.state().notice.clone().unwrap_or_default();
    assert!(notice.contains("The link locks from, to"), "{notice}");
    // Stepping is free, and a copied link keeps the lock.
    click(&mut harness, "Step");
    assert_eq!(harness.state().lines.lesson.stepper.position, 1);
    let link = harness.state_mut().link().fragment();
    assert!(link.contains("/lock=from,to/"), "{link}");
    // Another link brings its own lock, or none.
    harness.state_mut().open_link("#v1/lines/from=0,0/to=3,3");
    harness.run();
    assert!(!from_x(&harness));
}
