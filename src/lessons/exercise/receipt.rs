//! The receipt of an attempt: a PNG a student keeps or uploads beside the hand-in code. The
//! core draws no text, so the receipt's picture is the code as a QR code (a phone or
//! `zbarimg` reads it back) over one square per question, green when right, red when wrong,
//! grey when not answered; the words are in the file's text chunks, which image viewers and
//! `exiftool` list: `Hand-in code` and `Score` as tEXt (ASCII), `Exercise` and `Case` as iTXt,
//! since a name and the notes' symbols (`′`, `±`) are not Latin-1.

use tiny_skia::{Color, Paint, Pixmap, Rect, Transform};

use super::Attempt;
use crate::error::Error;
use crate::link::qr::{QUIET_ZONE, QrMatrix};

/// Pixels per QR module.
const MODULE: u32 = 4;

/// Pixels of one question's square, and the gap after it.
const MARK: u32 = 12;

/// The keywords of the text chunks, as readers list them.
pub const CODE_KEY: &str = "Hand-in code";
/// The score: `5 of 6 right`.
pub const SCORE_KEY: &str = "Score";
/// The lesson, seed, name and level.
pub const EXERCISE_KEY: &str = "Exercise";
/// The case's lines and its questions.
pub const CASE_KEY: &str = "Case";

/// The receipt of `attempt`, whose hand-in code is `code`.
pub fn receipt_png(attempt: &Attempt, code: &str) -> Result<Vec<u8>, Error> {
    let pixmap = picture(attempt, code)?;
    let rgba = crate::export::rgba8_from_pixmap(&pixmap)?;
    let exercise = attempt.exercise();
    let total = attempt.case().questions.len();
    let mut case = attempt.case().setup.clone();
    case.extend(
        attempt
            .case()
            .questions
            .iter()
            .enumerate()
            .map(|(i, q)| format!("{}/{total}. {}", i + 1, q.text())),
    );
    let encoding = |e: png::EncodingError| Error::Input(format!("cannot encode the receipt: {e}"));
    let mut bytes = Vec::new();
    {
        let mut encoder = png::Encoder::new(&mut bytes, pixmap.width(), pixmap.height());
        encoder.set_color(png::ColorType::Rgba);
        encoder.set_depth(png::BitDepth::Eight);
        encoder
            .add_text_chunk(CODE_KEY.to_owned(), code.to_owned())
            .map_err(encoding)?;
        encoder
            .add_text_chunk(
                SCORE_KEY.to_owned(),
                format!("{} of {total} right", attempt.score()),
            )
            .map_err(encoding)?;
        encoder
            .add_itxt_chunk(
                EXERCISE_KEY.to_owned(),
                format!(
                    "lesson {}, seed {}, name \"{}\", level {}",
                    exercise.lesson().id(),
                    exercise.seed(),
                    exercise.name(),
                    exercise.level().number()
                ),
            )
            .map_err(encoding)?;
        encoder
            .add_itxt_chunk(CASE_KEY.to_owned(), case.join("\n"))
            .map_err(encoding)?;
        let mut writer = encoder.write_header().map_err(encoding)?;
        writer.write_image_data(&rgba).map_err(encoding)?;
        writer.finish().map_err(encoding)?;
    }
    Ok(bytes)
}

/// The QR code of `code` over a row of squares, one per question.
fn picture(attempt: &Attempt, code: &str) -> Result<Pixmap, Error> {
    let qr = QrMatrix::of(code).map_err(Error::Input)?;
    let side = (qr.width() + 2 * QUIET_ZONE) as u32;
    let questions = attempt.case().questions.len() as u32;
    let width = (side * MODULE).max(questions * 2 * MARK + 2 * MARK);
    let height = side * MODULE + 3 * MARK;
    let mut pixmap = Pixmap::new(width, height)
        .ok_or_else(|| Error::Input("the receipt has no size".to_owned()))?;
    pixmap.fill(Color::WHITE);
    let mut paint = Paint::default();
    let mut square = |pixmap: &mut Pixmap, x: u32, y: u32, size: u32, rgb: [u8; 3]| {
        paint.set_color_rgba8(rgb[0], rgb[1], rgb[2], 255);
        if let Some(rect) = Rect::from_xywh(x as f32, y as f32, size as f32, size as f32) {
            pixmap.fill_rect(rect, &paint, Transform::identity(), None);
        }
    };
    let left = (width - side * MODULE) / 2;
    for y in 0..qr.width() {
        for x in 0..qr.width() {
            if qr.dark(x, y) {
                let at = |i: usize| (i + QUIET_ZONE) as u32 * MODULE;
                square(&mut pixmap, left + at(x), at(y), MODULE, [0, 0, 0]);
            }
        }
    }
    let top = side * MODULE + MARK;
    let marks = attempt.marks();
    for i in 0..questions {
        let rgb = match marks.get(i as usize) {
            Some(true) => [0, 140, 60],
            Some(false) => [200, 30, 30],
            None => [170, 170, 170],
        };
        square(&mut pixmap, MARK + 2 * MARK * i, top, MARK, rgb);
    }
    Ok(pixmap)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lessons::exercise::{Exercise, Level, code};
    use crate::lessons::registry::LessonId;

    #[test]
    fn the_receipt_carries_the_code_and_the_score() {
        let exercise = Exercise::new(LessonId::Colour, 7, "Ada", Level::Any).unwrap();
        let mut attempt = Attempt::new(exercise);
        let right = attempt.question().unwrap().expected.right_answer();
        attempt.answer(&right).unwrap();
        let code = code::encode(&attempt, 12);
        let png = receipt_png(&attempt, &code).unwrap();
        let reader = png::Decoder::new(std::io::Cursor::new(png))
            .read_info()
            .unwrap();
        let info = reader.info();
        let text = |key: &str| {
            info.uncompressed_latin1_text
                .iter()
                .find(|c| c.keyword == key)
                .map(|c| c.text.clone())
        };
        assert_eq!(text(CODE_KEY), Some(code));
        let total = attempt.case().questions.len();
        assert_eq!(text(SCORE_KEY), Some(format!("1 of {total} right")));
        let case = info
            .utf8_text
            .iter()
            .find(|c| c.keyword == CASE_KEY)
            .unwrap()
            .get_text()
            .unwrap();
        assert!(case.starts_with(&attempt.case().setup[0]), "{case}");
    }
}
