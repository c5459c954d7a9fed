//! `rasterlab export`, run as a user would.

use crate::run::{assert_refused, rasterlab};

/// A fresh folder of its own for `name`'s files.
fn folder(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!(
        "rasterlab-cli-export-{}-{name}",
        std::process::id()
    ));
    std::fs::create_dir_all(&dir).expect("temp dir");
    dir
}

#[test]
fn figure_1_from_0_to_8_is_nine_frames_in_either_format() {
    let dir = folder("nine");
    let apng = dir.join("figure1.png");
    let gif = dir.join("figure1.gif");
    for (flag, path) in [("--apng", &apng), ("--gif", &gif)] {
        let path_text = path.to_str().expect("utf-8");
        let out = rasterlab(&[
            "export",
            "#v1/lines/from=0,0/to=8,3",
            flag,
            path_text,
            "--from",
            "0",
            "--to",
            "8",
            "--size",
            "160x100",
        ]);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let stdout = String::from_utf8(out.stdout).expect("utf-8");
        assert_eq!(stdout, format!("{path_text}: 9 frames, steps 0 to 8\n"));
    }
    let reader = png::Decoder::new(std::io::BufReader::new(
        std::fs::File::open(&apng).expect("written"),
    ))
    .read_info()
    .expect("a PNG");
    assert_eq!(
        reader
            .info()
            .animation_control()
            .expect("animated")
            .num_frames,
        9
    );
    assert_eq!((reader.info().width, reader.info().height), (160, 100));
    use image::AnimationDecoder;
    let decoder = image::codecs::gif::GifDecoder::new(std::io::BufReader::new(
        std::fs::File::open(&gif).expect("written"),
    ))
    .expect("a GIF");
    assert_eq!(decoder.into_frames().count(), 9);
    assert_eq!(
        std::fs::read_dir(&dir).expect("list").count(),
        2,
        "no temporary file is left"
    );
    std::fs::remove_dir_all(&dir).expect("cleanup");
}

#[test]
fn png_alone_writes_the_links_picture_at_its_step() {
    let dir = folder("png");
    let path = dir.join("tie.png");
    let path_text = path.to_str().expect("utf-8");
    let link = "#v1/lines/step=3";
    let out = rasterlab(&["export", link, "--png", path_text, "--size", "160x100"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert_eq!(
        String::from_utf8(out.stdout).expect("utf-8"),
        format!("{path_text}: step 3, 160×100\n")
    );
    let written = image::open(&path).expect("a PNG").to_rgba8().into_raw();
    let rasterlab::link::Setup::Lines(lines) =
        rasterlab::link::decode(link).expect("a link").link.setup
    else {
        panic!("a Lines link")
    };
    let size = glam::UVec2::new(160, 100);
    let pixmap = rasterlab::canvas::lines::render(&rasterlab::canvas::lines::LineCanvas {
        setup: lines.setup,
        position: 3,
        view: rasterlab::canvas::grid::GridView::fit(
            lines.setup.from,
            lines.setup.to,
            size.as_dvec2(),
        ),
        size,
        style: rasterlab::canvas::palette::CanvasStyle::default(),
    })
    .expect("drawn");
    let canvas = rasterlab::export::rgba8_from_pixmap(&pixmap).expect("bytes");
    assert!(written == canvas, "the picture is the canvas at step 3");
    std::fs::remove_dir_all(&dir).expect("cleanup");
}

#[test]
fn what_cannot_be_exported_is_refused_in_one_line_and_writes_nothing() {
    let dir = folder("refused");
    let path = dir.join("out.gif");
    let out = path.to_str().expect("utf-8");
    assert_refused(
        &["export", "#v1/lines", "--gif", out, "--size", "8000x8000"],
        "work budget",
    );
    assert_refused(
        &["export", "#v1/lines", "--gif", out, "--to", "9"],
        "0 to 8",
    );
    assert_refused(
        &["export", "#v1/lines/step=99", "--gif", out],
        "nothing was exported",
    );
    assert_refused(&["export", "#v1/colour", "--gif", out], "no stepped run");
    assert_refused(&["export", "#v1/nothing", "--gif", out], "names no lesson");
    assert_refused(&["export", "#v1/lines"], "--gif");
    assert_refused(
        &["export", "#v1/lines", "--png", out, "--from", "2"],
        "--from",
    );
    assert_eq!(std::fs::read_dir(&dir).expect("list").count(), 0);
    std::fs::remove_dir_all(&dir).expect("cleanup");
}
