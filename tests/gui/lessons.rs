//! The real app, driven through egui_kittest: the lessons as a student uses them.

use egui::{Key, Modifiers, Pos2, Role, Vec2};
use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT, Queryable};
use glam::{DVec2, IVec2};
use rasterlab::app::RasterlabApp;
use rasterlab::lessons::registry::LessonId;

const SIZE: Vec2 = Vec2::new(1280.0, 820.0);

fn harness() -> Harness<'static, RasterlabApp> {
    harness_of_size(SIZE)
}

fn harness_of_size(size: Vec2) -> Harness<'static, RasterlabApp> {
    crate::common::harness_at(LessonId::Lines, size)
}

fn click(harness: &mut Harness<'static, RasterlabApp>, label: &str) {
    harness.get_by_label(label).click();
    harness.run();
}

/// The screen position of grid point `p` on the Lines canvas.
fn canvas_point(harness: &Harness<'static, RasterlabApp>, p: IVec2) -> Pos2 {
    let rect = harness.get_by_label_contains("line from").rect();
    let view = harness.state().lines.view;
    let size = DVec2::new(f64::from(rect.width()), f64::from(rect.height()));
    let s = view.canvas_from_grid(size, p.as_dvec2());
    rect.min + Vec2::new(s.x as f32, s.y as f32)
}

/// The cells of the step table's row `k` as drawn, left to right: the labels between the k and
/// choice headers level with the label `k` nearest below the k header, in its column.
fn step_table_row(harness: &Harness<'static, RasterlabApp>, k: &str) -> Vec<String> {
    let text = |n: &egui_kittest::Node<'_>| n.accesskit_node().value().unwrap_or_default();
    let labels: Vec<_> = harness.query_all_by_role(Role::Label).collect();
    let choice = labels
        .iter()
        .find(|n| text(n) == "choice")
        .expect("the step table's choice header")
        .rect();
    let k_header = labels
        .iter()
        .filter(|n| text(n) == "k")
        .map(|n| n.rect())
        .find(|r| (r.center().y - choice.center().y).abs() < 1.0)
        .expect("the step table's k header");
    let cell = labels
        .iter()
        .filter(|n| text(n) == k)
        .map(|n| n.rect())
        .filter(|r| r.center().y > k_header.max.y && k_header.x_range().contains(r.center().x))
        .min_by(|a, b| a.center().y.total_cmp(&b.center().y))
        .unwrap_or_else(|| panic!("row k = {k} in the step table"));
    let mut row: Vec<_> = labels
        .iter()
        .filter(|n| {
            let r = n.rect();
            (r.center().y - cell.center().y).abs() < 1.0
                && (k_header.min.x..=choice.max.x).contains(&r.center().x)
        })
        .map(|n| (n.rect().min.x, text(n)))
        .collect();
    row.sort_by(|a, b| a.0.total_cmp(&b.0));
    row.into_iter().map(|(_, t)| t).collect()
}

#[test]
fn three_steps_fill_three_table_rows_with_their_d_values() {
    let mut harness = harness();
    for _ in 0..3 {
        click(&mut harness, "Step");
    }
    assert_eq!(harness.state().lines.lesson.stepper.position, 3);
    // The Figure 1 case (0,0)→(8,3): d = −2, 4, −6 for the first three decisions.
    for (k, d, choice) in [("0", "-2", "E"), ("1", "4", "NE"), ("2", "-6", "E")] {
        let row = step_table_row(&harness, k);
        assert_eq!(row.len(), 5, "k, x, y, d, choice in row {k}: {row:?}");
        assert_eq!((row[3].as_str(), row[4].as_str()), (d, choice), "row {k}");
    }
    assert!(harness.query_by_label("Step table (3 decisions)").is_some());
    harness
        .get_by_label_contains("line from (0,0) to (8,3), step 3 of 8")
        .hover();
}

#[test]
fn stepping_back_is_exact_and_keys_step_too() {
    let mut harness = harness();
    harness.key_press(Key::ArrowRight);
    harness.key_press(Key::ArrowRight);
    harness.run();
    assert_eq!(harness.state().lines.lesson.stepper.position, 2);
    click(&mut harness, "Back");
    assert_eq!(harness.state().lines.lesson.stepper.position, 1);
    assert_eq!(
        harness.state().lines.lesson.current().pixel,
        IVec2::new(1, 0)
    );
    harness.key_press(Key::End);
    harness.run();
    assert_eq!(harness.state().lines.lesson.stepper.position, 8);
    harness.key_press(Key::Home);
    harness.run();
    assert_eq!(harness.state().lines.lesson.stepper.position, 0);
}

#[test]
fn dragging_an_endpoint_snaps_it_to_a_pixel_and_undo_restores_it() {
    let mut harness = harness();
    let start = canvas_point(&harness, IVec2::new(8, 3));
    let target = canvas_point(&harness, IVec2::new(6, 5));
    harness.drag_at(start);
    harness.run();
    let steps = 6;
    for i in 1..=steps {
        let t = i as f32 / steps as f32;
        harness.hover_at(start + (target - start) * t);
        harness.run();
    }
    harness.drop_at(target + Vec2::new(3.0, -2.0));
    harness.run();
    assert_eq!(harness.state().lines.lesson.to, IVec2::new(6, 5));
    assert_eq!(harness.state().lines.lesson.from, IVec2::new(0, 0));
    harness.key_press_modifiers(Modifiers::COMMAND, Key::Z);
    harness.run();
    assert_eq!(harness.state().lines.lesson.to, IVec2::new(8, 3));
    harness.key_press_modifiers(Modifiers::COMMAND | Modifiers::SHIFT, Key::Z);
    harness.run();
    assert_eq!(harness.state().lines.lesson.to, IVec2::new(6, 5));
}

#[test]
fn presentation_mode_enlarges_the_ui() {
    let mut harness = harness();
    click(&mut harness, "Presentation");
    assert!(harness.state().settings.presentation);
    harness.run();
    assert_eq!(harness.ctx.zoom_factor(), 1.5);
}

#[test]
fn a_preset_is_one_click_and_the_quiz_keeps_score() {
    let mut harness = harness();
    click(&mut harness, "Slope ½ (ties)");
    let lesson = &harness.state().lines.lesson;
    assert_eq!((lesson.from, lesson.to), (IVec2::ZERO, IVec2::new(10, 5)));
    assert!(lesson.show_reverse);
    click(&mut harness, "Quiz mode");
    // d = 0 at the first decision: the notes' rule steps diagonally.
    for _ in 0..2 {
        harness.get_by_role_and_label(Role::Button, "NE").click();
        harness.run();
    }
    let quiz = &harness.state().lines.lesson.quiz;
    assert_eq!((quiz.asked, quiz.correct), (2, 1));
    assert!(harness.query_by_label("Score: 1 of 2").is_some());
}

#[test]
fn the_canvas_is_not_rendered_again_when_nothing_changes() {
    let mut harness = harness();
    let before = harness.state().lines.preview.renders;
    harness.run_steps(5);
    assert_eq!(harness.state().lines.preview.renders, before);
    click(&mut harness, "Step");
    assert_eq!(harness.state().lines.preview.renders, before + 1);
}

#[test]
fn snapshot_of_the_lines_lesson_in_light_mode() {
    let mut harness = harness();
    for _ in 0..3 {
        click(&mut harness, "Step");
    }
    harness.snapshot("lines_light_step_3");
}

#[test]
/// A 1920×1080 projector: presentation mode makes it 1280×720 points.
fn snapshot_of_the_lines_lesson_in_presentation_mode_on_a_projector() {
    let mut app = RasterlabApp::default();
    app.settings.presentation = true;
    app.settings.welcomed = true;
    // Measured times differ from run to run: a snapshot shows none.
    app.settings.show_timings = false;
    let mut harness = Harness::builder()
        .with_size(Vec2::new(1280.0, 720.0))
        .with_context_setup(rasterlab::app::setup_context)
        .build_ui_state(|ui, app: &mut RasterlabApp| app.show(ui), app);
    harness.run();
    click(&mut harness, "Slope ½ (ties)");
    for _ in 0..3 {
        click(&mut harness, "Step");
    }
    harness.snapshot("lines_presentation_slope_half_step_3");
}

#[test]
fn the_circles_lesson_steps_with_its_mirrors() {
    // Tall enough that the side panel's last sections are on screen.
    let mut harness = harness_of_size(Vec2::new(1280.0, 1400.0));
    click(&mut harness, "§2  Circles");
    assert_eq!(harness.state().current, LessonId::Circles);
    click(&mut harness, "Even R = 10");
    for _ in 0..3 {
        click(&mut harness, "Step");
    }
    let lesson = &harness.state().circles.lesson;
    assert_eq!((lesson.radius, lesson.stepper.position), (10, 3));
    assert!(harness.query_by_label("Step table (3 decisions)").is_some());
    // 7 first-octant decisions; with the mirrors, each boundary pixel counted once: 56 pixels.
    assert!(
        harness
            .query_by_label("7 first-octant decisions, 56 distinct pixels")
            .is_some()
    );
    harness
        .get_by_label_contains("circle of radius 10 around (0,0), step 3 of 7")
        .hover();
    // The comparison runs in the background: give it frames, one at a time, until it has
    // finished (run-until-settled would fail while the job reports progress).
    harness.get_by_label("Variants side by side").click();
    for _ in 0..2000 {
        if harness.query_all_by_label("same pixels").count() == 4 {
            break;
        }
        harness.step();
    }
    assert_eq!(harness.query_all_by_label("same pixels").count(), 4);
    harness.key_press(Key::ArrowLeft);
    harness.run();
    assert_eq!(harness.state().circles.lesson.stepper.position, 2);
    harness.snapshot("circles_light_r10_step_2");
}

/// Fit sizes the view by the canvas itself, not by the toolbar's row: in presentation mode the
/// whole circle of radius 10 fits, centred, after the view was panned away.
#[test]
fn fit_circle_shows_the_whole_circle_in_presentation_mode() {
    let mut harness = crate::common::harness_at(LessonId::Circles, SIZE);
    click(&mut harness, "Presentation");
    harness.state_mut().circles.view.center = DVec2::new(40.0, -30.0);
    harness.run();
    click(&mut harness, "Fit circle");
    let rect = harness.get_by_label_contains("circle of radius 10").rect();
    let view = harness.state().circles.view;
    assert_eq!(view.center, DVec2::ZERO);
    let span = view.cell * 23.0;
    assert!(
        span <= f64::from(rect.width().min(rect.height())) + 1e-9,
        "a span of {span} pt in a canvas of {rect:?}"
    );
}

/// A first start opens the first page; a lesson chosen there opens and the page stays closed.
#[test]
fn the_first_page_lists_every_lesson_and_opens_the_one_chosen() {
    let mut app = rasterlab::app::RasterlabApp::default();
    app.settings.show_timings = false;
    let mut harness = Harness::builder()
        .with_size(Vec2::new(1280.0, 900.0))
        .with_context_setup(rasterlab::app::setup_context)
        .build_ui_state(|ui, app: &mut RasterlabApp| app.show(ui), app);
    let _ = harness.try_run();
    assert!(harness.query_by_label("Welcome to rasterlab").is_some());
    assert!(
        harness
            .query_by_label_contains("Things to try in Lines")
            .is_some()
    );
    for lesson in LessonId::ALL {
        let name = format!("{}  {}", lesson.section(), lesson.title());
        assert!(
            harness.query_all_by_label(&name).count() >= 2,
            "{name} on the page"
        );
    }
    harness
        .query_all_by_label("§4  Viewing")
        .last()
        .expect("the page's Viewing button")
        .click();
    let _ = harness.try_run();
    assert_eq!(harness.state().current, LessonId::Viewing);
    assert!(harness.state().settings.welcomed);
    assert!(harness.query_by_label("Welcome to rasterlab").is_none());
}

/// The theme control says what it is: a "Dark theme" toggle that is on in the dark theme, not a
/// button named after the current state.
#[test]
fn the_theme_control_is_a_dark_theme_toggle() {
    let mut harness = harness();
    assert!(harness.query_by_label("Light").is_none());
    let toggled = |harness: &Harness<'static, RasterlabApp>| {
        harness
            .get_by_label("Dark theme")
            .accesskit_node()
            .toggled()
            .is_some_and(|t| t == egui::accesskit::Toggled::True)
    };
    assert!(!toggled(&harness));
    harness.get_by_label("Dark theme").click();
    harness.run();
    assert!(harness.state().settings.dark);
    assert!(toggled(&harness));
}

/// At 1024×700 the listing's live values are shown whole, beside or under their line, never
/// cut off at the listing's edge.
#[test]
fn the_listing_values_are_never_cut_off() {
    let harness = harness_of_size(Vec2::new(1024.0, 700.0));
    let table = harness.get_by_label_contains("Step table").rect().left();
    let mut found = 0;
    for values in harness.query_all_by_label_contains("// ") {
        let rect = values.rect();
        assert!(
            rect.right() < table,
            "values end at {} past {table}",
            rect.right()
        );
        found += 1;
    }
    assert!(found >= 5, "the listing shows its values");
}

#[test]
fn the_step_tables_fit_their_column_at_1024_by_700() {
    for lesson in [LessonId::Lines, LessonId::Circles] {
        let harness = crate::common::harness_at(lesson, Vec2::new(1024.0, 700.0));
        let canvas = harness.state().layout.unwrap().canvas;
        for label in ["Copy CSV", "choice"] {
            let rect = harness.get_by_label(label).rect();
            assert!(
                rect.right() <= canvas.right(),
                "{lesson:?}: {label} {rect:?} past {canvas:?}"
            );
        }
    }
}

/// Edit → Reset this lesson shows the lesson as it first opens, and Ctrl+Z brings the work
/// back; Reset all lessons does the same for every lesson.
#[test]
fn reset_is_an_undoable_edit() {
    let mut harness = harness();
    let fresh = harness.state().lines.lesson.to;
    harness.state_mut().lines.lesson.to = IVec2::new(40, 7);
    harness.state_mut().illumination.lesson.scene.global_ambient = [0.5, 0.5, 0.5, 1.0];
    harness.run();
    harness.get_by_label("Edit").click();
    harness.run();
    harness.get_by_label("Reset this lesson").click();
    harness.run();
    assert_eq!(harness.state().lines.lesson.to, fresh);
    harness.key_press_modifiers(Modifiers::COMMAND, Key::Z);
    harness.run();
    assert_eq!(harness.state().lines.lesson.to, IVec2::new(40, 7));

    harness.get_by_label("Edit").click();
    harness.run();
    harness.get_by_label("Reset all lessons").click();
    harness.run();
    assert_eq!(harness.state().lines.lesson.to, fresh);
    let first = rasterlab::lessons::illumination::IlluminationLesson::default().scene;
    assert_eq!(harness.state().illumination.lesson.scene, first);
}

/// The Lines grid's size in screen pixels (points × zoom).
fn grid_pixels(harness: &Harness<'static, RasterlabApp>) -> Vec2 {
    harness.get_by_label_contains("line from").rect().size() * harness.ctx.zoom_factor()
}

#[test]
fn presentation_mode_never_shrinks_the_canvas_and_gives_back_the_panels_as_they_were() {
    for size in [
        Vec2::new(1024.0, 700.0),
        Vec2::new(1366.0, 768.0),
        Vec2::new(1920.0, 1080.0),
    ] {
        let mut harness = harness_of_size(size);
        harness.run();
        let normal = grid_pixels(&harness);
        let controls = harness.state().layout.unwrap().controls;
        harness.key_press(Key::P);
        harness.run();
        harness.run();
        assert!(harness.state().settings.presentation);
        let presented = grid_pixels(&harness);
        // The lesson tabs fold into the bar, or into its ☰ menu where they would not fit.
        let tabs = harness.query_by_label("§2").is_some();
        let menu = harness.query_by_label_contains("☰").is_some();
        assert!(tabs != menu, "at {size:?}: tabs {tabs}, menu {menu}");
        if size.x <= 1024.0 {
            assert!(menu, "at {size:?} the tabs would run off the bar");
        }
        assert!(
            presented.min_elem() >= normal.min_elem(),
            "at {size:?} presentation mode shows a {presented:?} grid, normal mode {normal:?}"
        );
        harness.key_press(Key::P);
        harness.run();
        harness.run();
        assert_eq!(
            harness.state().layout.unwrap().controls,
            controls,
            "at {size:?} the controls panel is as it was"
        );
        assert_eq!(grid_pixels(&harness), normal, "at {size:?}");
    }
}

#[test]
fn a_fitted_view_fits_again_when_the_canvas_changes_size_and_a_panned_one_stays() {
    let mut harness = harness_of_size(Vec2::new(1280.0, 820.0));
    harness.run();
    let wide = harness.state().lines.view;
    harness.set_size(Vec2::new(900.0, 820.0));
    harness.run();
    harness.run();
    let narrower = harness.state().lines.view;
    assert!(
        narrower.cell < wide.cell,
        "fitted again: {wide:?} then {narrower:?}"
    );
    // A pan is the student's own view: another size keeps it.
    harness.get_by_label("Go to current pixel").click();
    harness.run();
    let chosen = harness.state().lines.view;
    harness.set_size(Vec2::new(1280.0, 820.0));
    harness.run();
    harness.run();
    assert_eq!(harness.state().lines.view, chosen);
}
