//! `rasterlab exercise` and `rasterlab verify`: an exercise answered at the terminal, one
//! answer a line, ending in its hand-in code; and a code read back, answer by answer.

use std::io::{self, BufRead, Read, Write};
use web_time::Instant;

use clap::Args;

use super::Failure;
use crate::lessons::exercise::answer::MAX_ANSWER_CHARS;
use crate::lessons::exercise::report::Report;
use crate::lessons::exercise::{Attempt, Exercise, Level, code, lessons};
use crate::lessons::registry::LessonId;

/// Bytes of one line of standard input read at most; the rest of a longer line is skipped.
const MAX_LINE_BYTES: u64 = 4 * MAX_ANSWER_CHARS as u64;

/// `rasterlab exercise LESSON --seed N [--name NAME] [--level L]`.
#[derive(Debug, Args)]
pub struct ExerciseArgs {
    /// The lesson's id: lines, circles, transforms, viewing, achromatic, colour, illumination,
    /// shading or accuracy.
    pub lesson: String,
    /// The teacher's seed: the same seed, name and level always deal the same case.
    #[arg(long)]
    pub seed: u64,
    /// Your name or student number, so that each student gets a case of their own.
    #[arg(long, default_value = "")]
    pub name: String,
    /// 1: a first case; 2: any octant or setting, ties; 3: large values.
    #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u8).range(1..=3))]
    pub level: u8,
}

/// `rasterlab verify CODE`.
#[derive(Debug, Args)]
pub struct VerifyArgs {
    /// The hand-in code; pieces split by the shell are joined.
    #[arg(required = true, num_args = 1..)]
    pub code: Vec<String>,
}

/// Runs the exercise on standard input; `Ok(false)` when the input ended before the last
/// question (the code of what was answered is printed all the same).
pub fn run(args: ExerciseArgs, out: &mut impl Write) -> Result<bool, Failure> {
    let stdin = io::stdin();
    answer_from(args, &mut stdin.lock(), out)
}

/// [`run`] with the answers read from `input`.
fn answer_from(
    args: ExerciseArgs,
    input: &mut impl BufRead,
    out: &mut impl Write,
) -> Result<bool, Failure> {
    let lesson = LessonId::from_id(&args.lesson).ok_or_else(|| {
        Failure::Input(format!(
            "{} is not a lesson; these are: {}",
            crate::num::quote(&args.lesson),
            lessons().map(LessonId::id).collect::<Vec<_>>().join(", ")
        ))
    })?;
    // clap admits only 1 to 3.
    let level = Level::from_number(args.level).unwrap_or_default();
    let mut attempt = Attempt::new(Exercise::new(lesson, args.seed, &args.name, level)?);
    let start = Instant::now();
    for line in &attempt.case().setup {
        writeln!(out, "{line}")?;
    }
    let total = attempt.case().questions.len();
    while let Some(question) = attempt.question() {
        writeln!(
            out,
            "{}/{total}. {}",
            attempt.answers().len() + 1,
            question.text()
        )?;
        out.flush()?;
        let Some(line) = bounded_line(input)? else {
            writeln!(
                out,
                "The input ended after {} of {total} answers.",
                attempt.answers().len()
            )?;
            writeln!(out, "{}", code::encode(&attempt, elapsed(start)))?;
            return Ok(false);
        };
        match attempt.answer(&line) {
            Ok(feedback) if feedback.right => writeln!(out, "Right.")?,
            Ok(feedback) => {
                writeln!(out, "Wrong: the answer is {}.", feedback.right_answer)?;
                write!(out, "{}", feedback.explanation)?;
            }
            Err(why) => writeln!(out, "Cannot read that ({why}); answer again.")?,
        }
    }
    writeln!(
        out,
        "{} of {total} right. Hand this code in:",
        attempt.score()
    )?;
    writeln!(out, "{}", code::encode(&attempt, elapsed(start)))?;
    Ok(true)
}

/// Whole seconds since `start`, saturating.
fn elapsed(start: Instant) -> u32 {
    u32::try_from(start.elapsed().as_secs()).unwrap_or(u32::MAX)
}

/// The next line of `input` without its line break, at most [`MAX_LINE_BYTES`] bytes of it
/// (the rest is skipped), invalid UTF-8 replaced; `None` at the end of the input.
fn bounded_line(input: &mut impl BufRead) -> io::Result<Option<String>> {
    let mut line = Vec::new();
    if input.take(MAX_LINE_BYTES).read_until(b'\n', &mut line)? == 0 {
        return Ok(None);
    }
    if line.last() != Some(&b'\n') {
        let mut skipped = Vec::new();
        while input.take(MAX_LINE_BYTES).read_until(b'\n', &mut skipped)? > 0
            && skipped.last() != Some(&b'\n')
        {
            skipped.clear();
        }
    }
    Ok(Some(String::from_utf8_lossy(&line).trim().to_owned()))
}

/// Reads a code and prints the attempt it holds.
pub fn verify(args: VerifyArgs, out: &mut impl Write) -> Result<(), Failure> {
    let text = args.code.join(" ");
    let hand_in = code::decode(&text)?;
    write!(out, "{}", Report::of(&hand_in))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn long_lines_are_cut_and_skipped() {
        let long = "x".repeat(3 * MAX_LINE_BYTES as usize);
        let text = format!("{long}\nE\n");
        let mut input = text.as_bytes();
        let first = bounded_line(&mut input).unwrap().unwrap();
        assert_eq!(first.len(), MAX_LINE_BYTES as usize);
        assert_eq!(bounded_line(&mut input).unwrap().as_deref(), Some("E"));
        assert_eq!(bounded_line(&mut input).unwrap(), None);
    }
}
