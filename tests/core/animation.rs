//! Animations of a stepped run: every exported frame is the lesson's canvas at that step, in
//! both formats, and a run past the work budget is refused before any frame is drawn.

use glam::UVec2;
use image::AnimationDecoder;
use rasterlab::animation::{Animation, CAMERA_STEPS, Export, Format, Run, camera_at, circle_view};
use rasterlab::canvas::circles::{self, CircleCanvas};
use rasterlab::canvas::grid::GridView;
use rasterlab::canvas::lines::{self, LineCanvas};
use rasterlab::canvas::palette::CanvasStyle;
use rasterlab::canvas::transforms::{self, TransformCanvas};
use rasterlab::canvas::triangle::{self, TriangleCanvas};
use rasterlab::canvas::viewing::{ViewCanvas, render_scene};
use rasterlab::lessons::shading::TRACE_GRID;
use rasterlab::lessons::transforms::Reading;
use rasterlab::lessons::viewing::{Projection, ViewingLesson};
use rasterlab::link::{Setup, decode};

/// The run of `link`, which must read in full, at `w × h`.
fn run_of(link: &str, w: u32, h: u32) -> Run {
    let opened = decode(link).expect("a link");
    assert_eq!(opened.problem, None, "{link}");
    Run::new(&opened.link, UVec2::new(w, h)).expect("a run")
}

/// `link`'s canvas at `step`, `w × h` large, drawn as the lesson draws it (not by the export),
/// as un-premultiplied RGBA bytes.
fn canvas_at(link: &str, w: u32, h: u32, step: u64) -> Vec<u8> {
    let link = decode(link).expect("a link").link;
    let size = UVec2::new(w, h);
    let style = CanvasStyle {
        dark: link.options.dark.unwrap_or(false),
        presentation: link.options.presentation.unwrap_or(false),
    };
    let pixmap = match link.setup {
        Setup::Lines(s) => lines::render(&LineCanvas {
            setup: s.setup,
            position: step,
            view: GridView::fit(s.setup.from, s.setup.to, size.as_dvec2()),
            size,
            style,
        }),
        Setup::Circles(s) => circles::render(&CircleCanvas {
            setup: s.setup,
            position: step,
            view: circle_view(s.setup.center, s.setup.radius, size.as_dvec2()),
            size,
            style,
        }),
        Setup::Shading(lesson) => triangle::render(&TriangleCanvas {
            trace: lesson.trace(),
            position: step,
            grid: TRACE_GRID,
            cell_px: (w / TRACE_GRID.0).min(h / TRACE_GRID.1),
            style,
        }),
        Setup::Transforms(s) => transforms::render(&TransformCanvas {
            width: w,
            height: h,
            style,
            object: s.lesson.object,
            matrix: s.lesson.animation(Reading::Points, step as usize).0,
            yaw_deg: s.camera.yaw_deg,
            pitch_deg: s.camera.pitch_deg,
            zoom: s.camera.zoom,
        }),
        other => panic!("{other:?} has no canvas here"),
    };
    rasterlab::export::rgba8_from_pixmap(&pixmap.expect("drawn")).expect("bytes")
}

/// Every frame of an APNG file, as RGBA bytes.
fn apng_frames(bytes: &[u8]) -> Vec<Vec<u8>> {
    let mut reader = png::Decoder::new(std::io::Cursor::new(bytes))
        .read_info()
        .expect("a PNG");
    let count = reader
        .info()
        .animation_control()
        .expect("animated")
        .num_frames;
    let mut frames = Vec::new();
    for _ in 0..count {
        let mut buf = vec![0; reader.output_buffer_size().expect("a size")];
        let info = reader.next_frame(&mut buf).expect("a frame");
        assert_eq!(info.color_type, png::ColorType::Rgba);
        buf.truncate(info.buffer_size());
        frames.push(buf);
    }
    frames
}

/// Every frame of a GIF file, as RGBA bytes.
fn gif_frames(bytes: &[u8]) -> Vec<Vec<u8>> {
    let decoder = image::codecs::gif::GifDecoder::new(std::io::Cursor::new(bytes)).expect("a GIF");
    decoder
        .into_frames()
        .map(|f| f.expect("a frame").into_buffer().into_raw())
        .collect()
}

fn colours(rgba: &[u8]) -> usize {
    let mut set: Vec<&[u8]> = rgba.chunks(4).collect();
    set.sort_unstable();
    set.dedup();
    set.len()
}

#[test]
fn figure_1_from_0_to_8_is_nine_frames_each_the_canvas_at_its_step() {
    let link = "#v1/lines/step=3";
    let animation = Animation::new(run_of(link, 160, 100), 0, 8).expect("within budget");
    assert_eq!(animation.frame_count(), 9);
    let bytes = Export::encode(animation, Format::Apng, 250).expect("encoded");
    let frames = apng_frames(&bytes);
    assert_eq!(frames.len(), 9);
    for (k, frame) in frames.iter().enumerate() {
        assert!(
            *frame == canvas_at(link, 160, 100, k as u64),
            "frame {k} is not the canvas at step {k}"
        );
    }
    assert_ne!(frames[0], frames[8], "the run moves");
}

#[test]
fn every_lesson_with_a_run_exports_its_canvas_frame_for_frame_in_both_formats() {
    for (link, from, to) in [
        ("#v1/circles/r=7/duplicates=on", 0, 5),
        ("#v1/shading/step=4", 10, 16),
        ("#v1/transforms/steps=T(3,0,0)*Rz(30)*!S(2,1,1)", 0, 2),
        (
            "#v1/lines/from=8,3/to=0,0/reverse=on/theme=dark/present=on",
            2,
            6,
        ),
    ] {
        let animation = Animation::new(run_of(link, 120, 90), from, to).expect("within budget");
        let expected: Vec<Vec<u8>> = (from..=to).map(|k| canvas_at(link, 120, 90, k)).collect();
        let apng =
            apng_frames(&Export::encode(animation.clone(), Format::Apng, 100).expect("APNG"));
        assert!(
            apng == expected,
            "{link}: the APNG's frames are the canvas's"
        );
        let gif = gif_frames(&Export::encode(animation, Format::Gif, 100).expect("GIF"));
        assert_eq!(gif.len(), expected.len(), "{link}");
        for (i, (got, want)) in gif.iter().zip(&expected).enumerate() {
            assert_eq!(got.len(), want.len(), "{link}: frame {i}'s size");
            if colours(want) <= 256 {
                assert!(
                    got == want,
                    "{link}: frame {i} has few colours and is exact"
                );
            } else {
                // Reduced to 256 colours: close, pixel for pixel on average.
                let error: u64 = got
                    .iter()
                    .zip(want)
                    .map(|(a, b)| u64::from(a.abs_diff(*b)))
                    .sum();
                let mean = error as f64 / want.len() as f64;
                assert!(
                    mean < 2.0,
                    "{link}: frame {i} is {mean} levels off on average"
                );
            }
        }
    }
}

#[test]
fn export_goes_one_frame_at_a_time_and_finishes_only_when_done() {
    let run = run_of("#v1/lines", 40, 30);
    let mut export = Export::new(
        Animation::new(run, 0, 8).expect("budget"),
        Format::Apng,
        100,
    )
    .expect("started");
    assert_eq!(export.progress(), (0, 9));
    assert!(export.step().expect("a frame"));
    assert_eq!(export.progress(), (1, 9));
    let err = export.finish().expect_err("eight frames are missing");
    assert!(err.to_string().contains("1 of 9"), "{err}");

    let run = run_of("#v1/lines", 40, 30);
    let mut export =
        Export::new(Animation::new(run, 0, 8).expect("budget"), Format::Gif, 100).expect("started");
    let mut steps = 0;
    while export.step().expect("a frame") {
        steps += 1;
    }
    assert_eq!((steps, export.progress()), (8, (9, 9)));
    assert_eq!(gif_frames(&export.finish().expect("done")).len(), 9);
}

#[test]
fn a_run_past_the_budget_or_the_setup_is_refused_before_drawing() {
    // Figure 1's nine steps at 4000 × 3000: 108 million pixels.
    let err = Animation::new(run_of("#v1/lines", 4000, 3000), 0, 8).expect_err("too large");
    assert!(err.to_string().contains("work budget"), "{err}");
    assert!(
        Animation::new(run_of("#v1/lines", 4000, 3000), 0, 7).is_ok(),
        "96 million fit"
    );
    let err = Animation::new(run_of("#v1/lines", 40, 30), 0, 9).expect_err("past the end");
    assert!(err.to_string().contains("0 to 8"), "{err}");
    assert!(Animation::new(run_of("#v1/lines", 40, 30), 5, 4).is_err());
    // The whole i32 range has 2³² decisions: refused by count, whatever the size.
    let whole = "#v1/lines/from=-2147483648,-2147483648/to=2147483647,1000000007";
    let run = run_of(whole, 1, 1);
    assert!(Animation::new(run.clone(), 0, run.last_step()).is_err());
    let colour = decode("#v1/colour").expect("a link").link;
    let err = Run::new(&colour, UVec2::new(10, 10)).expect_err("no run");
    assert!(err.to_string().contains("no stepped run"), "{err}");
}

#[test]
fn the_viewing_camera_move_runs_from_the_opening_view_to_the_links() {
    let link = "#v1/viewing/d=2.5/yaw=-40/pitch=30/z=-3";
    let opened = decode(link).expect("a link");
    assert_eq!(opened.problem, None);
    let Setup::Viewing(end) = opened.link.setup.clone() else {
        panic!("a Viewing link")
    };
    let run = run_of(link, 120, 90);
    assert_eq!(run.last_step(), CAMERA_STEPS);
    let drawn = |lesson: ViewingLesson| {
        let canvas = ViewCanvas {
            width: 120,
            height: 90,
            style: CanvasStyle::default(),
            lesson,
            projection: Projection::Perspective,
        };
        let pixmap = render_scene(&canvas).0.expect("drawn");
        rasterlab::export::rgba8_from_pixmap(&pixmap).expect("bytes")
    };
    let animation = Animation::new(run, 0, CAMERA_STEPS).expect("within budget");
    let frames = apng_frames(&Export::encode(animation, Format::Apng, 100).expect("APNG"));
    assert_eq!(frames.len() as u64, CAMERA_STEPS + 1);
    assert!(
        frames[0] == drawn(ViewingLesson::default()),
        "it starts where the lesson opens"
    );
    assert!(
        frames[CAMERA_STEPS as usize] == drawn(end.clone()),
        "and ends at the link's view"
    );
    let halfway = camera_at(
        &ViewingLesson::default(),
        &end,
        CAMERA_STEPS / 2,
        CAMERA_STEPS,
    );
    assert_eq!(halfway.d, (ViewingLesson::default().d + end.d) / 2.0);
    assert!(frames[CAMERA_STEPS as usize / 2] == drawn(halfway));
    assert!(
        frames.windows(2).all(|w| w[0] != w[1]),
        "every step moves the camera"
    );
}
