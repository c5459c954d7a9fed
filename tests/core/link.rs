//! Links to a setup: every lesson's setup round-trips through its link, and a damaged link opens
//! what it can and says, in one line, what it could not.

use glam::IVec2;
use proptest::prelude::*;
use rasterlab::accuracy::Topic;
use rasterlab::achromatic::halftone::Method;
use rasterlab::cli::open::{check, link_argument};
use rasterlab::colour::cie::Rule;
use rasterlab::lessons::achromatic::{AchromaticLesson, Source as Picture};
use rasterlab::lessons::circles::CircleLesson;
use rasterlab::lessons::colour::{ColourLesson, DRAWN_SAMPLES, Source as Light};
use rasterlab::lessons::exercise::Level;
use rasterlab::lessons::lines::LineLesson;
use rasterlab::lessons::registry::LessonId;
use rasterlab::lessons::shading::ShadingLesson;
use rasterlab::lessons::transforms::{Camera, Object, Step, StepKind, TransformLesson};
use rasterlab::lessons::viewing::ViewingLesson;
use rasterlab::link::{
    CirclesSetup, ExerciseLink, LessonSet, LinesSetup, Link, Options, Setup, TransformsSetup,
    decode, parse,
};
use rasterlab::raster::circle::{CircleTrace, CircleVariant};
use rasterlab::raster::line::{LineTrace, TieRule};
use rasterlab::scene::{Output, Overflow, Scene, Shading, SpecularModel, Technique, presets};

use crate::run::assert_refused;

/// Opens `link`'s fragment over the named lesson's default, which must read in full.
fn round_trip(link: &Link) -> Link {
    let text = link.fragment();
    let opened = decode(&text).unwrap_or_else(|e| panic!("{text}: {e}"));
    assert_eq!(opened.problem, None, "{text}");
    opened.link
}

/// Any coordinate in the documented range, its ends included.
fn finite() -> impl Strategy<Value = f64> {
    prop_oneof![
        -1e6..=1e6f64,
        Just(-1e6),
        Just(1e6),
        Just(-0.0),
        Just(0.1),
        Just(1e-300),
    ]
}

/// Any angle in the documented range, degrees.
fn angle() -> impl Strategy<Value = f64> {
    prop_oneof![-360.0..=360.0f64, Just(360.0), Just(-0.0)]
}

/// Any options but a lock; the lessons offered are any set, to which a link adds the lesson it
/// opens; any exercise seed, with or without a level (every lesson has an exercise).
fn options() -> impl Strategy<Value = Options> {
    let lessons = prop::option::of(prop::sample::subsequence(LessonId::ALL.to_vec(), 1..=9));
    let exercise = prop::option::of((any::<u64>(), prop::option::of(0..3usize)));
    (
        any::<Option<bool>>(),
        any::<Option<bool>>(),
        any::<Option<bool>>(),
        lessons,
        exercise,
    )
        .prop_map(|(presentation, dark, embed, lessons, exercise)| Options {
            presentation,
            dark,
            embed,
            lessons: lessons.map(LessonSet::of),
            // A lock names its lesson's keys; `link::lock`'s tests round-trip it.
            lock: None,
            exercise: exercise.map(|(seed, level)| ExerciseLink {
                seed,
                level: level.map(|l| Level::ALL[l]),
            }),
        })
}

fn lines() -> impl Strategy<Value = Setup> {
    let end = || (any::<i32>(), any::<i32>()).prop_map(|(x, y)| IVec2::new(x, y));
    let small = || (-50..50, -50..50).prop_map(|(x, y)| IVec2::new(x, y));
    let ends = prop_oneof![(small(), small()), (end(), end())];
    (ends, 0..3usize, any::<bool>(), any::<u64>()).prop_map(|((from, to), tie, reverse, step)| {
        let tie = TieRule::ALL[tie];
        let len = LineTrace::new(from, to, tie).decision_count();
        let mut setup = LineLesson::default().setup();
        (setup.from, setup.to, setup.tie, setup.show_reverse) = (from, to, tie, reverse);
        Setup::Lines(LinesSetup {
            setup,
            step: step % (len + 1),
        })
    })
}

fn circles() -> impl Strategy<Value = Setup> {
    let center = (-1000..1000, -1000..1000).prop_map(|(x, y)| IVec2::new(x, y));
    (center, 0i64..3000, 0..4usize, any::<bool>(), any::<u64>()).prop_map(
        |(center, radius, variant, duplicates, step)| {
            let variant = CircleVariant::ALL[variant];
            let len = CircleTrace::new(center, radius, variant)
                .expect("a valid circle")
                .decision_count();
            let mut setup = CircleLesson::default().setup();
            (setup.center, setup.radius, setup.variant) = (center, radius, variant);
            setup.show_duplicates = duplicates;
            Setup::Circles(CirclesSetup {
                setup,
                step: step % (len + 1),
            })
        },
    )
}

fn step_kind() -> impl Strategy<Value = StepKind> {
    let triple = || [finite(), finite(), finite()];
    prop_oneof![
        triple().prop_map(|t| StepKind::Translate { t }),
        triple().prop_map(|s| StepKind::Scale { s }),
        angle().prop_map(|angle_deg| StepKind::RotateX { angle_deg }),
        angle().prop_map(|angle_deg| StepKind::RotateY { angle_deg }),
        angle().prop_map(|angle_deg| StepKind::RotateZ { angle_deg }),
        proptest::array::uniform16(finite()).prop_map(|m| {
            let rows = std::array::from_fn(|r| std::array::from_fn(|c| m[4 * r + c]));
            StepKind::Matrix { rows }
        }),
    ]
}

fn transforms() -> impl Strategy<Value = Setup> {
    let steps = proptest::collection::vec(
        (step_kind(), any::<bool>()).prop_map(|(kind, enabled)| Step { kind, enabled }),
        0..6,
    );
    let pair = || [finite(), finite()];
    let triple = || [finite(), finite(), finite()];
    (
        steps,
        any::<bool>(),
        (triple(), triple()),
        (pair(), pair(), -1.0..=2.0f64, pair(), pair()),
        any::<bool>(),
        (-1e6..=1e6f64, -90.0..=90.0f64, 1e-3..=1e3f64),
    )
        .prop_map(
            |(steps, cube, (point, vector), (p, q, alpha, u, v), reversed, view)| {
                let (yaw_deg, pitch_deg, zoom) = view;
                Setup::Transforms(TransformsSetup {
                    lesson: TransformLesson {
                        steps,
                        object: if cube { Object::Cube } else { Object::LetterF },
                        point,
                        vector,
                        p,
                        q,
                        alpha,
                        u,
                        v,
                        compare_reversed: reversed,
                    },
                    camera: Camera {
                        yaw_deg,
                        pitch_deg,
                        zoom,
                    },
                })
            },
        )
}

fn shading() -> impl Strategy<Value = Setup> {
    (
        scene(),
        0.0..=1.0f64,
        any::<bool>(),
        any::<bool>(),
        any::<prop::sample::Index>(),
    )
        .prop_map(|(scene, scanline, show_normals, trace_normals, step)| {
            let mut lesson = ShadingLesson {
                scene,
                scanline,
                show_normals,
                trace_normals,
                ..ShadingLesson::default()
            };
            lesson.stepper.position = step.index(lesson.trace().len() as usize + 1) as u64;
            Setup::Shading(lesson)
        })
}

fn viewing() -> impl Strategy<Value = Setup> {
    (
        0.25..=40.0f64,
        0..32usize,
        [finite(), finite()],
        (-180.0..=180.0f64, -89.0..=89.0f64, -20.0..=20.0f64),
    )
        .prop_map(|(d, picked, figure_point, (yaw_deg, pitch_deg, scene_z))| {
            Setup::Viewing(ViewingLesson {
                d,
                picked,
                figure_point,
                yaw_deg,
                pitch_deg,
                scene_z,
            })
        })
}

fn achromatic() -> impl Strategy<Value = Setup> {
    let picture = prop_oneof![
        Just(Picture::Gradient),
        Just(Picture::TestChart),
        (0.0..=1.0f32).prop_map(Picture::Flat),
    ];
    (
        (1e-3..0.99f64, 2..=256u32),
        (1.0..=3.0f64, 0.05..=4.0f64),
        2..=8u32,
        0..4usize,
        picture,
    )
        .prop_map(|((i0, k), (gamma, k_crt), n, method, source)| {
            Setup::Achromatic(AchromaticLesson {
                i0,
                k,
                gamma,
                k_crt,
                n,
                method: Method::ALL[method],
                source,
            })
        })
}

fn colour() -> impl Strategy<Value = Setup> {
    let drawn = prop_oneof![
        Just(ColourLesson::default().drawn),
        proptest::collection::vec(0.0..100.0f64, DRAWN_SAMPLES),
    ];
    (
        0..6usize,
        360.0..=830.0f64,
        1000.0..=25_000.0f64,
        (0..4usize, any::<bool>()),
        drawn,
        proptest::option::of([0.0..1.0f64, 0.0..1.0f64]),
    )
        .prop_map(|(light, nm, kelvin, (step, trapezoid), drawn, picked_xy)| {
            Setup::Colour(ColourLesson {
                source: Light::ALL[light],
                wavelength_nm: nm,
                kelvin,
                drawn,
                step_nm: [1, 5, 10, 20][step],
                rule: if trapezoid {
                    Rule::Trapezoid
                } else {
                    Rule::Rectangle
                },
                picked_xy,
            })
        })
}

/// A shipped scene with a few of its numbers and choices changed, as a student edits one.
fn scene() -> impl Strategy<Value = Scene> {
    let count = presets().len();
    (
        0..count,
        proptest::option::of(0.0..1e4f64),
        proptest::option::of([0.0..2.0f64, 0.0..2.0, 0.0..2.0, 0.0..1.0]),
        proptest::option::of([-10.0..10.0f64, -10.0..10.0, -10.0..10.0]),
        (0..3usize, 0..8usize, any::<bool>(), any::<bool>()),
        proptest::option::of(0.1..=10.0f64),
    )
        .prop_map(
            |(i, shininess, diffuse, position, (shading, technique, blinn, scale), gamma)| {
                let mut scene = presets().swap_remove(i).2;
                if let Some(object) = scene.objects.first_mut() {
                    object.material.shininess = shininess.unwrap_or(object.material.shininess);
                    object.material.diffuse = diffuse.unwrap_or(object.material.diffuse);
                }
                if let Some(light) = scene.lights.last_mut() {
                    light.position = position.unwrap_or(light.position);
                }
                scene.shading = [Shading::Flat, Shading::Gouraud, Shading::Phong][shading];
                scene.technique = Technique::ALL[technique];
                if blinn {
                    scene.specular_model = SpecularModel::BlinnPhong;
                }
                if scale {
                    scene.overflow = Overflow::ScaleToMax;
                    scene.output = Output::Grey;
                }
                scene.gamma = gamma.unwrap_or(scene.gamma);
                scene
            },
        )
}

/// Any setup of `lesson`.
fn setup_of(lesson: LessonId) -> BoxedStrategy<Setup> {
    match lesson {
        LessonId::Lines => lines().boxed(),
        LessonId::Circles => circles().boxed(),
        LessonId::Transforms => transforms().boxed(),
        LessonId::Viewing => viewing().boxed(),
        LessonId::Achromatic => achromatic().boxed(),
        LessonId::Colour => colour().boxed(),
        LessonId::Illumination => scene().prop_map(Setup::Illumination).boxed(),
        LessonId::Shading => shading().boxed(),
        LessonId::Accuracy => (0..Topic::ALL.len())
            .prop_map(|i| Setup::Accuracy(Topic::ALL[i]))
            .boxed(),
    }
}

/// Any setup of any lesson in the registry.
pub fn setup() -> impl Strategy<Value = Setup> {
    prop::sample::select(LessonId::ALL.to_vec()).prop_flat_map(setup_of)
}

proptest! {
    #![proptest_config(crate::proptest_config_with_cases(400))]

    #[test]
    fn every_setup_round_trips_through_its_link(setup in setup(), mut options in options()) {
        // A link always offers the lesson it opens.
        options.lessons = options.lessons.map(|set| set.with(setup.lesson()));
        let link = Link { setup, options };
        prop_assert_eq!(&round_trip(&link), &link);
        // The short form, for a QR code, opens the same setup in full.
        let short = link.short_fragment();
        let opened = decode(&short).unwrap_or_else(|e| panic!("{short}: {e}"));
        prop_assert_eq!(opened.problem, None, "{}", short);
        prop_assert_eq!(opened.link, link);
    }

    #[test]
    fn any_text_opens_or_is_refused_without_panicking(text in ".{0,200}") {
        if let Ok(opened) = decode(&text) {
            prop_assert!(opened.problem.is_none_or(|p| !p.contains('\n')));
        }
    }

    #[test]
    fn a_cut_or_altered_link_never_panics_and_is_never_silent(
        setup in setup(), cut in any::<prop::sample::Index>(), byte in 0x21u8..0x7f,
    ) {
        let text = Link { setup, options: Options::default() }.fragment();
        let at = cut.index(text.len());
        let mut altered = text.clone().into_bytes();
        altered[at] = byte;
        let altered = String::from_utf8_lossy(&altered).into_owned();
        // A link cut before its check is one typed by hand as far as anyone can tell: it opens
        // what it says, without a word. Cut within the check, or changed anywhere, it says so.
        let check_at = text.rfind("/check=").unwrap_or(0);
        let cut_short = (text[..at].to_owned(), at > check_at + 1);
        for (damaged, must_say) in [cut_short, (altered, true)] {
            if damaged != text && let Ok(opened) = decode(&damaged) {
                prop_assert!(
                    !must_say || opened.problem.is_some(),
                    "{} opened silently",
                    damaged
                );
            }
        }
    }
}

#[test]
fn every_shipped_scene_fits_in_a_chat_message() {
    for (name, _, scene) in presets() {
        let shading = ShadingLesson {
            scene: scene.clone(),
            ..ShadingLesson::default()
        };
        for link in [Setup::Illumination(scene), Setup::Shading(shading)] {
            let text = Link {
                setup: link,
                options: Options::default(),
            }
            .fragment();
            assert!(text.len() < 80, "{name}: {text}");
        }
    }
}

/// Opens `text`, which must name `lesson`, and returns its one-line problem.
fn problem(text: &str) -> String {
    let opened = decode(text).unwrap_or_else(|e| panic!("{text}: {e}"));
    let problem = opened
        .problem
        .unwrap_or_else(|| panic!("{text} read in full"));
    assert!(!problem.contains('\n'), "{problem}");
    problem
}

#[test]
fn refused_values_are_named_and_the_rest_is_read() {
    let opened = decode("#v1/lines/from=1,2/to=8,NaN/tie=diagonal/step=3").expect("a lesson");
    let Setup::Lines(s) = opened.link.setup else {
        panic!("Lines")
    };
    assert_eq!(s.setup.from, IVec2::new(1, 2), "what could be read is read");
    assert_eq!(
        s.setup.to,
        IVec2::new(8, 3),
        "the base keeps the refused field"
    );
    assert_eq!(s.setup.tie, TieRule::Diagonal);
    let p = opened.problem.expect("a problem");
    assert!(p.contains("to: 'NaN' is not a 32-bit integer"), "{p}");
    for (link, needle) in [
        (
            "#v1/lines/from=0,0/to=8,3/tie=sideways/step=0",
            "tie: 'sideways'",
        ),
        (
            "#v1/lines/from=0,0/to=8,3/tie=diagonal/step=9",
            "step: 9 is past",
        ),
        (
            "#v1/lines/from=0,0/to=8,3/tie=diagonal/step=1/colour=red",
            "colour is not a field",
        ),
        (
            "#v1/lines/from=0,0/to=8,3/tie=diagonal/step=1/present=maybe",
            "present: 'maybe'",
        ),
        ("#v1/circles/center=0,0/r=-1/variant=integer/step=0", "r: "),
        (
            "#v1/viewing/d=0/pick=6/p=1.5,3/yaw=25/pitch=15/z=0",
            "d must be greater than 0",
        ),
        (
            "#v1/viewing/d=1e309/pick=6/p=1.5,3/yaw=25/pitch=15/z=0",
            "'1e309' is too large",
        ),
        (
            "#v1/viewing/d=4/pick=32/p=1.5,3/yaw=25/pitch=15/z=0",
            "32 is not a vertex",
        ),
        (
            "#v1/viewing/d=4/pick=6/p=1.5,NaN/yaw=25/pitch=15/z=0",
            "'NaN' is not a number",
        ),
        ("#v1/transforms/steps=T(1,2,3)*Q(4)/object=f", "step 2"),
        (
            "#v1/transforms/steps=P(4)/object=f",
            "step 1: 'P(4)' is not one step",
        ),
        (
            "#v1/achromatic/i0=2/k=64/gamma=2.2/K=1/n=4/method=bayer/picture=chart",
            "I0",
        ),
        (
            "#v1/achromatic/i0=0.02/k=64/gamma=9/K=1/n=4/method=bayer/picture=file",
            "γ",
        ),
        (
            "#v1/achromatic/i0=0.02/k=64/gamma=2/K=1/n=40/method=bayer/picture=chart",
            "n: ",
        ),
        (
            "#v1/colour/light=mono/nm=1e308/kelvin=6000/step=5/rule=trapezoid",
            "outside the CIE",
        ),
        (
            "#v1/colour/light=mono/nm=580/kelvin=-1/step=3/rule=trapezoid",
            "step: '3'",
        ),
        (
            "#v1/colour/light=mono/nm=580/kelvin=1/step=5/rule=trapezoid/drawn=1,2",
            "2 samples",
        ),
        (
            "#v1/illumination/scene=nowhere",
            "no prepared scene is called 'nowhere'",
        ),
        ("#v1/shading/scene=teapot~AAAA", "damaged"),
        (
            "#v1/shading/scene=mach_bands/step=100000",
            "past the last decision",
        ),
        ("#v1/shading/scene=mach_bands/scanline=1.5", "scanline"),
        (
            "#v1/shading/scene=mach_bands/trace=colours",
            "trace: 'colours'",
        ),
        ("#v1/transforms/view=30,95,1", "pitch"),
        ("#v1/transforms/view=30,20", "view"),
        ("#v1/accuracy/topic=everything", "topic: 'everything'"),
        ("#v9/accuracy/topic=lines", "version 9, newer"),
    ] {
        let p = problem(link);
        assert!(p.contains(needle), "{link}: {p}");
    }
}

#[test]
fn the_transforms_view_and_the_shading_stepper_are_in_their_links() {
    let opened = decode("#v1/transforms/view=-40,10,2").expect("a lesson");
    let Setup::Transforms(s) = opened.link.setup else {
        panic!("not Transforms")
    };
    assert_eq!(
        (s.camera.yaw_deg, s.camera.pitch_deg, s.camera.zoom),
        (-40.0, 10.0, 2.0)
    );
    let opened = decode("#v1/shading/scene=mach_bands/scanline=0.25/trace=normals/step=7")
        .expect("a lesson");
    let Setup::Shading(l) = opened.link.setup else {
        panic!("not Shading")
    };
    assert_eq!(
        (l.scanline, l.trace_normals, l.stepper.position),
        (0.25, true, 7)
    );
}

#[test]
fn a_refused_circle_keeps_the_base_circle() {
    let opened = decode("#v1/circles/center=5,5/r=-3/variant=f32/step=0").expect("a lesson");
    let Setup::Circles(s) = opened.link.setup else {
        panic!("Circles")
    };
    assert_eq!(s.setup, CircleLesson::default().setup());
}

#[test]
fn a_link_that_names_no_lesson_is_refused() {
    for text in ["", "#", "#v1", "#v1/painting/x=1", "https://example.org/"] {
        let err = parse(text).expect_err(text);
        assert!(err.contains("names no lesson"), "{text}: {err}");
        assert!(err.contains("lines, circles"), "{err}");
    }
    let long = format!("#v1/lines/{}", "x".repeat(20_000));
    assert!(parse(&long).expect_err("too long").contains("bytes long"));
}

#[test]
fn a_course_page_link_embeds_the_lesson_and_offers_only_its_lessons() {
    let text = "#v1/circles/embed=on/lessons=lines,circles";
    let opened = decode(text).expect("a lesson");
    assert_eq!(opened.problem, None, "typed by hand, without a check");
    let options = opened.link.options;
    assert_eq!(options.embed, Some(true));
    let offered: Vec<LessonId> = options.lessons.expect("a set").iter().collect();
    assert_eq!(offered, [LessonId::Lines, LessonId::Circles]);
    // The lesson opened is offered even when the list leaves it out.
    let opened = decode("#v1/shading/lessons=lines").expect("a lesson");
    let offered: Vec<LessonId> = opened.link.options.lessons.expect("a set").iter().collect();
    assert_eq!(offered, [LessonId::Lines, LessonId::Shading]);
    let refused = decode("#v1/lines/lessons=lines,painting").expect("a lesson");
    let problem = refused.problem.expect("a problem");
    assert!(
        problem.contains("'painting' is not one of lines, circles"),
        "{problem}"
    );
    assert_eq!(refused.link.options.lessons, None);
}

#[test]
fn options_travel_with_any_lesson() {
    let options = Options {
        presentation: Some(true),
        dark: Some(false),
        ..Options::default()
    };
    let link = Link {
        setup: Setup::Accuracy(Topic::Colour),
        options,
    };
    let text = link.fragment();
    assert!(text.contains("/present=on/theme=light/"), "{text}");
    let opened = decode(&text).expect("a lesson");
    assert_eq!((opened.problem, opened.link), (None, link));
}

#[test]
fn a_short_link_typed_by_hand_opens_without_a_note() {
    for (typed, lesson) in [
        (
            "#lines/from=0,0/to=8,3/tie=diagonal/step=3",
            LessonId::Lines,
        ),
        ("#v1/lines/step=3", LessonId::Lines),
        ("#v1/lines", LessonId::Lines),
        ("#v1/transforms/steps=Rz(30)", LessonId::Transforms),
        ("#v1/circles/r=25", LessonId::Circles),
        ("#v1/illumination/scene=techniques", LessonId::Illumination),
    ] {
        let opened = decode(typed).expect("a lesson");
        assert_eq!(opened.problem, None, "{typed}");
        assert_eq!(opened.link.setup.lesson(), lesson, "{typed}");
    }
    // What a short link leaves out is v1's setup of the lesson, whoever opens it.
    let Setup::Lines(s) = decode("#v1/lines/step=3").expect("a lesson").link.setup else {
        panic!("Lines")
    };
    assert_eq!(
        (s.setup.from, s.setup.to, s.step),
        (IVec2::ZERO, IVec2::new(8, 3), 3)
    );
    assert_eq!(s.setup.tie, TieRule::Diagonal, "Figure 1's tie rule");
    let Setup::Transforms(t) = decode("#v1/transforms/steps=Rz(30)")
        .expect("a lesson")
        .link
        .setup
    else {
        panic!("Transforms")
    };
    assert_eq!(t.lesson.steps.len(), 1);
    assert_eq!(t.lesson.point, TransformLesson::default().point);
}

/// Moves what v1 links mean to this release's presets and defaults, when asked to on purpose
/// (`RASTERLAB_MOVE_LINK_V1=1`): every v1 link that relied on a changed one changes with it.
fn move_v1_if_asked() {
    if std::env::var_os("RASTERLAB_MOVE_LINK_V1").is_none() {
        return;
    }
    let folder = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("src/link/v1");
    for (name, _, scene) in presets() {
        let path = folder.join("scenes").join(format!("{name}.ron"));
        std::fs::write(path, scene.to_ron()).expect("written");
    }
    std::fs::write(folder.join("default_scene.ron"), Scene::default().to_ron()).expect("written");
}

#[test]
fn a_v1_link_means_what_it_meant_when_v1_was_fixed() {
    move_v1_if_asked();
    let how = "a v1 link's meaning would change: keep the preset or default as it was, or move \
               src/link/v1/ on purpose (RASTERLAB_MOVE_LINK_V1=1 cargo test --test core v1; \
               default_of by hand) knowing every v1 link relying on it changes, or start v2";
    for (name, _, scene) in presets() {
        let kept = rasterlab::link::v1::scene(name);
        assert_eq!(
            kept,
            Some(&scene),
            "the shipped preset {name} differs from v1's: {how}"
        );
    }
    assert_eq!(
        rasterlab::link::v1::default_scene(),
        &Scene::default(),
        "Scene::default() differs from v1's: {how}"
    );
    for lesson in LessonId::ALL {
        assert_eq!(
            rasterlab::link::v1::default_of(lesson),
            Setup::default_of(lesson),
            "{} opens differently from v1's setup: {how}",
            lesson.title()
        );
    }
    // The snapshot is complete: a field added to Scene later takes its own default, but every
    // field v1 knew is written out, so no default of this release decides an old link.
    let kept = include_str!("../../src/link/v1/scenes/phong_sphere.ron");
    for field in [
        "global_ambient:",
        "local_viewer:",
        "clamp_attenuation:",
        "background:",
    ] {
        assert!(kept.contains(field), "{field}");
    }
}

/// The link to Lines (0,0)→(8,3) with the notes' tie rule at step 3.
fn figure_1_at_step_3() -> String {
    let mut setup = LineLesson::default().setup();
    setup.tie = TieRule::Diagonal;
    Link {
        setup: Setup::Lines(LinesSetup { setup, step: 3 }),
        options: Options::default(),
    }
    .fragment()
}

#[test]
fn open_reads_the_link_first_and_names_what_it_could_not_restore() {
    let checked = check(&format!("rasterlab:{}", figure_1_at_step_3())).expect("ok");
    assert_eq!((checked.lesson, checked.problem), (LessonId::Lines, None));
    let checked = check("#v1/circles/center=0,0/r=oops/variant=integer/step=0").expect("ok");
    assert_eq!(checked.lesson, LessonId::Circles);
    assert!(checked.problem.expect("a problem").contains("r: 'oops'"));
    assert!(
        check("#v1/nothing")
            .expect_err("no lesson")
            .starts_with("cannot open the link")
    );
    assert_eq!(link_argument(&["#v1/lines".to_owned()]), Some("#v1/lines"));
    assert_eq!(link_argument(&["trace".to_owned()]), None);
    assert_eq!(link_argument(&["#a".to_owned(), "#b".to_owned()]), None);
}

#[test]
fn rasterlab_open_refuses_a_link_to_no_lesson_before_any_window() {
    assert_refused(&["open", "#v1/painting/x=1"], "names no lesson");
    assert_refused(&["rasterlab:#v1/painting"], "names no lesson");
    assert_refused(&["open"], "LINK");
}

#[test]
fn every_link_in_the_docs_opens_in_full_as_the_app_writes_it() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut pages = vec![root.join("README.md")];
    for entry in std::fs::read_dir(root.join("docs/lessons")).expect("the lesson pages") {
        pages.push(entry.expect("a page").path());
    }
    let mut seen = std::collections::HashSet::new();
    for page in pages {
        let text = std::fs::read_to_string(&page).expect("a page");
        for line in text.lines().filter(|l| l.starts_with("rasterlab:#v1/")) {
            let opened = decode(line).unwrap_or_else(|e| panic!("{page:?}: {line}: {e}"));
            assert_eq!(opened.problem, None, "{page:?}: {line}");
            assert_eq!(
                opened.link.fragment(),
                line["rasterlab:".len()..],
                "{page:?}"
            );
            seen.insert(opened.link.setup.lesson());
        }
    }
    assert_eq!(
        seen.len(),
        LessonId::ALL.len(),
        "every lesson's page shows its link"
    );
}

#[test]
fn a_link_to_a_setup_out_of_its_lessons_range_changes_nothing() {
    for (link, needle) in [
        (
            "#v1/viewing/d=1e308",
            "d is 1e308; it must be between 0.25 and 40",
        ),
        (
            "#v1/viewing/yaw=1e9",
            "yaw is 1000000000; it must be between -180 and 180",
        ),
    ] {
        let opened = decode(link).unwrap_or_else(|e| panic!("{link}: {e}"));
        assert_eq!(
            opened.link.setup,
            Setup::default_of(LessonId::Viewing),
            "{link}"
        );
        let p = opened
            .problem
            .unwrap_or_else(|| panic!("{link} read in full"));
        assert!(p.contains(needle), "{p}");
    }
}

#[test]
fn the_lesson_pages_example_links_open_in_full() {
    // As docs/lessons/transforms.md and shading.md print them.
    for link in [
        "rasterlab:#v1/transforms/steps=T(3,0,0)*Rz(30)/object=cube/point=1,1,0/vector=1,1,0/\
         p=-2,-1/q=2,1.5/alpha=0.25/u=2,0.5/v=0.5,2/view=0,89,0.75/check=87796a",
        "rasterlab:#v1/shading/scene=mach_bands/scanline=0.3/trace=normals/step=12/\
         present=on/check=f390ab",
    ] {
        let opened = decode(link).unwrap_or_else(|e| panic!("{link}: {e}"));
        assert_eq!(opened.problem, None, "{link}");
    }
}

#[test]
fn every_link_written_inline_in_the_docs_opens_without_a_problem() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut pages = vec![root.join("README.md"), root.join("docs/ranges.md")];
    for entry in std::fs::read_dir(root.join("docs/lessons")).expect("the lesson pages") {
        pages.push(entry.expect("a page").path());
    }
    let mut seen = 0;
    for page in pages {
        let text = std::fs::read_to_string(&page).expect("a page");
        // Only the prose: a fenced block's links are lines the test above reads, or a command's
        // output around them.
        let prose: String = text.split("```").step_by(2).collect();
        // `#v1/…` in backticks, as the prose quotes a link.
        for quoted in prose.split('`').skip(1).step_by(2) {
            let Some(at) = quoted.find("#v1/") else {
                continue;
            };
            let link = &quoted[at..];
            // The README's example of a link that names no lesson.
            if link.starts_with("#v1/painting") || link.contains('<') || link.contains('…') {
                continue;
            }
            let opened = decode(link).unwrap_or_else(|e| panic!("{page:?}: {link}: {e}"));
            assert_eq!(opened.problem, None, "{page:?}: {link}");
            seen += 1;
        }
    }
    assert!(seen >= 2, "{seen} inline links");
    // "`#v1/lines/step=3` is the line above at step 3": the README's Figure 1 link.
    let short = decode("#v1/lines/step=3").expect("opens").link;
    let full = decode("rasterlab:#v1/lines/from=0,0/to=8,3/tie=diagonal/step=3/check=055fba")
        .expect("opens")
        .link;
    assert_eq!(short, full);
}

#[test]
fn an_exercise_seed_and_level_travel_with_a_link_and_read_back() {
    let link = Link {
        setup: Setup::default_of(LessonId::Circles),
        options: Options {
            exercise: Some(ExerciseLink {
                seed: u64::MAX,
                level: Some(Level::Large),
            }),
            ..Options::default()
        },
    };
    let text = link.fragment();
    assert!(
        text.contains(&format!("/exercise={}/level=3/", u64::MAX)),
        "{text}"
    );
    let opened = decode(&text).expect("a lesson");
    assert_eq!((opened.problem, opened.link), (None, link));
    // Typed by hand, without a level: the panel keeps its own.
    let typed = decode("#v1/lines/exercise=42").expect("a lesson");
    assert_eq!(typed.problem, None);
    assert_eq!(
        typed.link.options.exercise,
        Some(ExerciseLink {
            seed: 42,
            level: None
        })
    );
}

#[test]
fn a_bad_exercise_seed_or_level_is_named_and_the_rest_opens() {
    for (fragment, named) in [
        (
            "#v1/lines/from=1,2/exercise=NaN",
            "exercise: 'NaN' is not a seed",
        ),
        (
            "#v1/lines/from=1,2/exercise=1e308",
            "exercise: '1e308' is not a seed",
        ),
        (
            "#v1/lines/from=1,2/exercise=-1",
            "exercise: '-1' is not a seed",
        ),
        (
            "#v1/lines/from=1,2/exercise=3/level=4",
            "level: '4' is not a level",
        ),
        (
            "#v1/lines/from=1,2/level=2",
            "level: a level goes with an exercise=SEED",
        ),
    ] {
        let opened = decode(fragment).expect("a lesson");
        let problem = opened.problem.unwrap_or_default();
        assert!(problem.contains(named), "{fragment}: {problem}");
        assert_eq!(opened.link.options.exercise, None, "{fragment}");
        let Setup::Lines(lines) = opened.link.setup else {
            panic!("{fragment} opens Lines");
        };
        assert_eq!(lines.setup.from, IVec2::new(1, 2), "{fragment}");
    }
    let long = format!("#v1/lines/exercise={}", "9".repeat(10_000));
    let problem = decode(&long).map(|o| o.problem.unwrap_or_default());
    // Either the link is refused as too long or the seed is named, never a panic.
    assert!(
        problem
            .as_ref()
            .map_or(true, |p| p.contains("is not a seed")),
        "{problem:?}"
    );
}
