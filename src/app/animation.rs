//! File → Export animation: the lesson's stepped run from one step to another as an animated
//! PNG or GIF for a slide ([`crate::animation`]), encoded a frame at a time as background work
//! with progress and Cancel, then saved (in a browser, downloaded).

use std::path::{Path, PathBuf};

use glam::UVec2;

use super::files;
use super::job::{Job, Poll, progress_ui};
use super::widgets::field;
use super::widgets::hint::Hint;
use crate::animation::{Animation, Export, Format, Run};
use crate::link::Link;
use crate::work::{Step, Task};

/// The largest side of an exported frame, in pixels: a slide's picture, not a poster (the
/// frames × pixels budget also applies).
pub const MAX_SIDE: u32 = 4096;

/// The export window's state.
pub struct AnimationExport {
    /// Whether the window is open.
    pub open: bool,
    from: u64,
    to: u64,
    width: u32,
    height: u32,
    delay_ms: u16,
    format: Format,
    path: String,
    /// The run's last step for the link it was read from, or why the lesson has no run.
    run: Option<(String, Result<u64, String>)>,
    job: Option<Job<Result<Vec<u8>, String>>>,
    said: Option<Result<String, String>>,
}

impl Default for AnimationExport {
    fn default() -> Self {
        let home = std::env::var_os("HOME").map_or_else(|| PathBuf::from("."), PathBuf::from);
        let path = if files::PATHS {
            home.join("rasterlab.gif").display().to_string()
        } else {
            "rasterlab.gif".to_owned()
        };
        AnimationExport {
            open: false,
            from: 0,
            to: 0,
            width: 640,
            height: 400,
            delay_ms: 500,
            format: Format::Gif,
            path,
            run: None,
            job: None,
            said: None,
        }
    }
}

/// An [`Export`] as a background task: a frame a step.
struct Encoding(Option<Export>);

impl Task for Encoding {
    type Output = Result<Vec<u8>, String>;

    fn step(&mut self) -> Step<Self::Output> {
        let Some(export) = &mut self.0 else {
            return Step::Done(Err("the animation was already encoded".to_owned()));
        };
        match export.step() {
            Ok(true) => {
                let (done, all) = export.progress();
                Step::Pending(done as f32 / all.max(1) as f32)
            }
            Ok(false) => match self.0.take() {
                Some(export) => Step::Done(export.finish().map_err(|e| e.to_string())),
                None => Step::Done(Err("the animation was already encoded".to_owned())),
            },
            Err(e) => Step::Done(Err(e.to_string())),
        }
    }
}

impl AnimationExport {
    /// The window for `link` (the lesson shown); a finished export is saved from here.
    pub fn ui(&mut self, ctx: &egui::Context, link: &Link) {
        self.poll();
        if !self.open {
            return;
        }
        let last = self.last_step(link);
        let mut open = true;
        egui::Window::new("Export animation")
            .open(&mut open)
            .pivot(egui::Align2::CENTER_CENTER)
            .default_pos(ctx.content_rect().center())
            .collapsible(false)
            .resizable(false)
            .show(ctx, |ui| match last {
                Err(why) => {
                    ui.label(why);
                }
                Ok(last) => self.fields_ui(ui, ctx, link, last),
            });
        self.open = open;
    }

    /// The run's last step, read again only when the link changed; a new lesson's run starts
    /// with every step.
    fn last_step(&mut self, link: &Link) -> Result<u64, String> {
        let fragment = link.fragment();
        if self.run.as_ref().is_none_or(|(f, _)| *f != fragment) {
            let lesson = |f: &str| f.split('/').nth(1).map(str::to_owned);
            let same_lesson = self
                .run
                .as_ref()
                .is_some_and(|(f, _)| lesson(f) == lesson(&fragment));
            let last = Run::new(link, UVec2::new(64, 64))
                .map(|run| run.last_step())
                .map_err(|e| e.to_string());
            if let Ok(last) = last
                && (!same_lesson || self.to > last)
            {
                (self.from, self.to) = (0, last);
            }
            self.run = Some((fragment, last));
        }
        self.run
            .as_ref()
            .map_or_else(|| Err(String::new()), |(_, last)| last.clone())
    }

    fn fields_ui(&mut self, ui: &mut egui::Ui, ctx: &egui::Context, link: &Link, last: u64) {
        ui.label("The canvas at each step, one frame a step, looping: for a slide.");
        egui::Grid::new("animation fields").show(ui, |ui| {
            ui.label("Steps");
            ui.horizontal(|ui| {
                ui.add(field::drag(&mut self.from, 0..=last).name("From step"));
                ui.label("to");
                ui.add(field::drag(&mut self.to, 0..=last).name("To step"));
                ui.label(format!("(of 0 to {last})"));
            });
            ui.end_row();
            ui.label("Size");
            ui.horizontal(|ui| {
                ui.add(field::drag(&mut self.width, 16..=MAX_SIDE).name("Width"));
                ui.label("×");
                ui.add(field::drag(&mut self.height, 16..=MAX_SIDE).name("Height"));
                ui.label("pixels");
            });
            ui.end_row();
            ui.label("Each frame");
            ui.add(
                field::drag(&mut self.delay_ms, 20..=10_000)
                    .suffix(" ms")
                    .name("Each frame"),
            );
            ui.end_row();
            ui.label("Format");
            ui.horizontal(|ui| {
                let before = self.format;
                ui.radio_value(&mut self.format, Format::Gif, "GIF")
                    .hint("Plays everywhere; at most 256 colours a frame");
                ui.radio_value(&mut self.format, Format::Apng, "Animated PNG")
                    .hint("Every pixel as drawn");
                if self.format != before {
                    self.path = with_extension(&self.path, self.format);
                }
            });
            ui.end_row();
            let label = ui.label(if files::PATHS { "File" } else { "Name" });
            ui.add(egui::TextEdit::singleline(&mut self.path).desired_width(320.0))
                .labelled_by(label.id);
            ui.end_row();
        });
        if self.from > self.to {
            self.to = self.from;
        }
        match &mut self.job {
            Some(job) => {
                let label = job.label.clone();
                if progress_ui(ui, &label, job.fraction()) {
                    job.cancel();
                }
            }
            None => {
                if ui.button("Export").clicked() {
                    self.start(ctx, link);
                }
            }
        }
        super::widgets::outcome_ui(ui, self.said.as_ref());
    }

    /// Starts encoding, or says why not (past the budget, an empty file name).
    fn start(&mut self, ctx: &egui::Context, link: &Link) {
        if self.path.trim().is_empty() {
            self.said = Some(Err("Give the file a name first.".to_owned()));
            return;
        }
        let size = UVec2::new(self.width, self.height);
        let export = Run::new(link, size)
            .and_then(|run| Animation::new(run, self.from, self.to))
            .and_then(|animation| Export::new(animation, self.format, self.delay_ms));
        match export {
            Ok(export) => {
                let frames = self.to - self.from + 1;
                let label = format!("Encoding {frames} frames");
                self.job = Some(Job::start(ctx, label, Encoding(Some(export))));
                self.said = None;
            }
            Err(e) => self.said = Some(Err(e.to_string())),
        }
    }

    /// Saves a finished export, or says it stopped.
    fn poll(&mut self) {
        let Some(job) = &mut self.job else {
            return;
        };
        let outcome = match job.poll() {
            Poll::Running(_) => return,
            Poll::Done(Ok(bytes)) => {
                let path = PathBuf::from(self.path.trim());
                let mime = match self.format {
                    Format::Gif => "image/gif",
                    Format::Apng => "image/apng",
                };
                files::save(&path, &bytes, mime).map(|saved| {
                    format!(
                        "{saved} ({} frames, {} KiB)",
                        self.to - self.from + 1,
                        bytes.len().div_ceil(1024)
                    )
                })
            }
            Poll::Done(Err(e)) | Poll::Failed(e) => Err(e),
            Poll::Stopped => Err("Cancelled: nothing was saved.".to_owned()),
        };
        self.said = Some(outcome);
        self.job = None;
    }

    /// Whether an export is being encoded (for tests).
    pub fn busy(&self) -> bool {
        self.job.is_some()
    }

    /// The path the next export is saved at (for tests).
    pub fn set_path(&mut self, path: &Path) {
        self.path = path.display().to_string();
    }
}

/// `path` with the extension of `format`, when it had the other one.
fn with_extension(path: &str, format: Format) -> String {
    let (from, to) = match format {
        Format::Gif => (".png", ".gif"),
        Format::Apng => (".gif", ".png"),
    };
    match path.strip_suffix(from) {
        Some(stem) => format!("{stem}{to}"),
        None => path.to_owned(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_extension_follows_the_format_and_other_names_are_kept() {
        assert_eq!(with_extension("a/run.gif", Format::Apng), "a/run.png");
        assert_eq!(with_extension("a/run.png", Format::Gif), "a/run.gif");
        assert_eq!(with_extension("run.apng", Format::Gif), "run.apng");
    }

    #[test]
    fn an_encoding_task_yields_the_whole_file() {
        let link = crate::link::decode("#v1/lines/from=0,0/to=8,3")
            .expect("a link")
            .link;
        let run = Run::new(&link, UVec2::new(80, 60)).expect("a run");
        let animation = Animation::new(run, 0, 8).expect("steps");
        let whole = Export::encode(animation.clone(), Format::Gif, 100).expect("encoded");
        let mut task = Encoding(Some(
            Export::new(animation, Format::Gif, 100).expect("started"),
        ));
        let sliced = crate::work::run(&mut task, |_| true).expect("finished");
        assert_eq!(sliced, Ok(whole));
    }
}
