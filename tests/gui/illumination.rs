//! The Illumination lesson driven through egui_kittest.

use crate::common::{click_at, harness_at, settle};
use egui::{Role, Vec2};
use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT, Queryable};
use rasterlab::app::RasterlabApp;
use rasterlab::lessons::registry::LessonId;

const ILLUMINATION: LessonId = LessonId::Illumination;

fn illumination_busy(app: &RasterlabApp) -> bool {
    app.illumination.rendering() || app.illumination.shown_render().is_none()
}

/// The Illumination lesson on the `techniques` scene under technique #7, the notes' formula,
/// where the k's act, settled; with the picture it shows.
fn technique_7() -> (
    Harness<'static, RasterlabApp>,
    rasterlab::shade::render::Render,
) {
    let mut harness = harness_at(ILLUMINATION, Vec2::new(1280.0, 1400.0));
    harness.get_by_label("Techniques").click();
    // The scene renders in the background: run-until-settled would fail while it runs.
    settle(&mut harness, illumination_busy);
    harness.get_by_label("Technique #7").click();
    settle(&mut harness, illumination_busy);
    let shown = harness
        .state()
        .illumination
        .shown_render()
        .expect("a render")
        .clone();
    (harness, shown)
}

#[test]
fn dragging_k_s_to_zero_changes_the_picture_and_drops_specular_from_the_plan() {
    let (mut harness, before) = technique_7();
    assert!(
        before.plan.lights.iter().any(|l| l.terms.specular),
        "technique #7 with k_s > 0 evaluates specular"
    );

    let slider = harness.get_by_role_and_label(Role::Slider, "k_s (specular)");
    let rect = slider.rect();
    // Each move of the drag starts a render in the background, which asks for repaints while it
    // runs: one frame per move, as a user's drag gives, rather than running until settled.
    harness.drag_at(rect.center());
    harness.step();
    for i in 1..=6 {
        let t = i as f32 / 6.0;
        harness.hover_at(rect.center() + (rect.left_center() - rect.center()) * t * 1.2);
        harness.step();
    }
    harness.drop_at(rect.left_center() - Vec2::new(20.0, 0.0));
    settle(&mut harness, illumination_busy);

    assert_eq!(
        harness.state().illumination.lesson.scene.objects[0]
            .material
            .k_s,
        0.0
    );
    let after = harness
        .state()
        .illumination
        .shown_render()
        .expect("a render");
    assert!(
        after.plan.lights.iter().all(|l| !l.terms.specular),
        "with k_s = 0 every specular product is zero, so the plan skips it"
    );
    let specular_runs: u64 = after.counters.terms.per_light.iter().map(|t| t[2]).sum();
    assert_eq!(specular_runs, 0, "and no specular term ran");
    assert_ne!(
        before.pixmap.data(),
        after.pixmap.data(),
        "the preview changed"
    );
}

#[test]
fn dragging_k_d_re_shades_from_the_visibility_buffer_and_rasterizes_nothing() {
    let (mut harness, before) = technique_7();

    let slider = harness.get_by_role_and_label(Role::Slider, "k_d (diffuse)");
    let rect = slider.rect();
    // One frame per move while the background re-shades run, as in a user's drag.
    harness.drag_at(rect.center());
    harness.step();
    for i in 1..=6 {
        let t = i as f32 / 6.0;
        harness.hover_at(rect.center() + (rect.left_center() - rect.center()) * t * 0.8);
        harness.step();
    }
    harness.drop_at(rect.center() + (rect.left_center() - rect.center()) * 0.8);
    settle(&mut harness, illumination_busy);

    let after = harness
        .state()
        .illumination
        .shown_render()
        .expect("a render");
    assert_ne!(
        after.scene.objects[0].material.k_d, before.scene.objects[0].material.k_d,
        "the drag moved k_d"
    );
    assert!(after.reshaded, "a k_d edit re-shades");
    let c = &after.counters;
    assert_eq!(
        (c.vertices_transformed, c.triangles_rasterized, c.fragments),
        (0, 0, 0)
    );
    assert!(c.pixels_shaded > 0);
    assert_ne!(
        before.pixmap.data(),
        after.pixmap.data(),
        "the preview changed"
    );
    let summary = after.summary();
    assert!(summary.ends_with("rasterized 0 triangles"), "{summary}");
    harness.run();
    assert!(
        harness
            .query_by_label(&format!("Last frame: {summary}."))
            .is_some(),
        "the plan panel says what the last frame reused"
    );
}

#[test]
fn clicking_the_picture_takes_its_colour_apart() {
    let mut harness = harness_at(ILLUMINATION, Vec2::new(1280.0, 1000.0));
    settle(&mut harness, illumination_busy);
    harness.get_by_label_contains("rendered scene").click();
    harness.run();
    assert!(
        harness
            .query_by_label("sum before the overflow rule")
            .is_some()
    );
    assert!(
        harness
            .query_by_label("At the point picked on the picture:")
            .is_some()
    );
}

#[test]
fn snapshot_of_the_illumination_lesson() {
    let mut harness = harness_at(ILLUMINATION, Vec2::new(1280.0, 820.0));
    settle(&mut harness, illumination_busy);
    harness.snapshot("illumination_phong_sphere");
}

/// Under OpenGL the notes' k coefficients cannot change the picture, so their sliders are off;
/// technique #3 reads k_a and k_d, and turns those two on (and not k_s).
#[test]
fn sliders_a_technique_does_not_read_are_disabled() {
    let mut harness = harness_at(ILLUMINATION, Vec2::new(1280.0, 3000.0));
    let disabled = |harness: &Harness<'static, RasterlabApp>, label: &str| {
        let nodes: Vec<bool> = harness
            .query_all_by_label(label)
            .map(|n| n.accesskit_node().is_disabled())
            .collect();
        assert!(!nodes.is_empty(), "{label}");
        nodes.iter().any(|d| *d)
    };
    assert!(
        disabled(&harness, "k_d (diffuse)"),
        "OpenGL does not read k_d"
    );
    assert!(!disabled(&harness, "Diffuse O_d"), "OpenGL reads O_d");
    harness.get_by_label("Technique #3").click();
    settle(&mut harness, illumination_busy);
    assert!(!disabled(&harness, "k_d (diffuse)"));
    assert!(!disabled(&harness, "k_a (ambient)"));
    assert!(disabled(&harness, "k_s (specular)"));
    assert!(disabled(&harness, "Diffuse O_d"));
}

/// The clicked spot is kept as a direction from the camera, so presentation mode (a larger,
/// wider picture) probes the same point of the sphere: N·L there stays what it was.
#[test]
fn the_probe_stays_on_its_spot_when_presentation_mode_resizes_the_picture() {
    // Tall, so that the probe's numbers are on screen in the controls.
    let mut harness = harness_at(ILLUMINATION, Vec2::new(1600.0, 2400.0));
    settle(&mut harness, illumination_busy);
    let rect = harness.get_by_label_contains("rendered scene").rect();
    // The field of view spans the picture's smaller side, and the sphere with it.
    let side = rect.width().min(rect.height());
    let at = rect.center() + Vec2::new(side * 0.12, -side * 0.1);
    click_at(&harness, at);
    settle(&mut harness, illumination_busy);
    let n_dot_l = |harness: &Harness<'static, RasterlabApp>| -> f64 {
        let label = harness
            .query_all_by_label_contains("N·L = ")
            .next()
            .and_then(|n| n.accesskit_node().value())
            .expect("the probe's N·L");
        label
            .trim_start_matches("N·L = ")
            .parse()
            .expect("a number")
    };
    let before = n_dot_l(&harness);
    harness.state_mut().settings.presentation = true;
    settle(&mut harness, illumination_busy);
    let after = n_dot_l(&harness);
    assert!((after - before).abs() < 0.02, "N·L {before} then {after}");
}

/// egui's colour picker has a copy button, 📋, that the app's own fonts must draw: the
/// harness panics on a glyph no font has (the app would show a box).
#[test]
fn a_colour_picker_opens_with_every_glyph_drawn() {
    let mut harness = harness_at(ILLUMINATION, Vec2::new(1280.0, 3000.0));
    settle(&mut harness, illumination_busy);
    let well = harness
        .query_all_by_role(Role::ColorWell)
        .next()
        .expect("a colour of the scene");
    well.click();
    let _ = harness.try_run();
    assert!(harness.query_by_label("📋").is_some(), "the picker is open");
}
