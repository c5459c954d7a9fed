//! The QR code of a link reads back to the link with an independent decoder, and a link too
//! long to read at a distance is offered in its short form.

use rasterlab::lessons::registry::LessonId;
use rasterlab::link::qr::{ClassCode, MAX_DISTANCE_VERSION, QUIET_ZONE, QrMatrix};
use rasterlab::link::{LessonSet, Link, decode};

/// The code drawn as a grey picture, `module` pixels a module, with its quiet zone, and read
/// back by rqrr.
fn scan(matrix: &QrMatrix, module: usize) -> String {
    let side = (matrix.width() + 2 * QUIET_ZONE) * module;
    let mut image = rqrr::PreparedImage::prepare_from_greyscale(side, side, |x, y| {
        let (mx, my) = (x / module, y / module);
        let dark =
            mx >= QUIET_ZONE && my >= QUIET_ZONE && matrix.dark(mx - QUIET_ZONE, my - QUIET_ZONE);
        if dark { 0 } else { 255 }
    });
    let grids = image.detect_grids();
    assert_eq!(grids.len(), 1, "one code in the picture");
    grids[0].decode().expect("decodes").1
}

#[test]
fn a_links_code_reads_back_to_the_link() {
    for text in [
        "rasterlab:#v1/lines/from=0,0/to=8,3/tie=diagonal/step=3/check=055fba",
        "https://example.org/rasterlab/#v1/circles/center=0,0/r=7/variant=float/step=5/duplicates=on",
    ] {
        let matrix = QrMatrix::of(text).expect("a code");
        assert!(
            matrix.readable_at_a_distance(),
            "{text}: version {}",
            matrix.version()
        );
        assert_eq!(scan(&matrix, 4), text);
        assert_eq!(matrix.width(), 17 + 4 * matrix.version() as usize);
        assert!(!matrix.dark(matrix.width(), 0), "outside the code is light");
    }
}

#[test]
fn a_link_too_long_for_the_back_row_is_offered_in_its_short_form() {
    let address = "https://www.example.edu/courses/computer-graphics/lectures/rasterlab/index.html";
    let mut link = decode("#v1/transforms/steps=T(3,0,0)*Rz(30)*S(2,1,1)")
        .expect("a link")
        .link;
    link.options.lessons = Some(LessonSet::of(LessonId::ALL));
    let full = format!("{address}{}", link.fragment());
    assert!(
        QrMatrix::of(&full).expect("a code").version() > MAX_DISTANCE_VERSION,
        "the full link ({} bytes) is past the distance limit",
        full.len()
    );
    let code = ClassCode::of(address, &link).expect("a code");
    assert!(code.shortened);
    assert!(
        code.matrix.readable_at_a_distance(),
        "version {}",
        code.matrix.version()
    );
    assert_eq!(scan(&code.matrix, 3), code.text);
    // The short form opens the same setup, in full.
    let opened = decode(&code.text).expect("opens");
    assert_eq!(opened.problem, None);
    assert_eq!(opened.link, link);

    let short = decode("#v1/lines/step=3").expect("a link").link;
    let code = ClassCode::of("rasterlab:", &short).expect("a code");
    assert!(!code.shortened, "a short link is shown whole");
    assert_eq!(code.text, format!("rasterlab:{}", short.fragment()));
}

#[test]
fn a_text_no_qr_code_holds_is_refused_in_one_line() {
    let why = QrMatrix::of(&"x".repeat(3000)).expect_err("past version 40");
    assert!(why.contains("too long") && !why.contains('\n'), "{why}");
}

#[test]
fn the_short_fragment_opens_the_same_setup_as_the_full_one() {
    let link: Link = decode("#v1/lines/from=0,0/to=8,3/tie=diagonal/step=3/theme=dark")
        .expect("a link")
        .link;
    let short = link.short_fragment();
    assert!(
        short.starts_with("#v1/lines/step=3/theme=dark/check="),
        "{short}"
    );
    assert_eq!(decode(&short).expect("opens").link, link);
}
