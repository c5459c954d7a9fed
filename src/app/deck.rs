//! The deck: a lecture's slides beside the lessons ([`crate::link::deck`]), built with Add this
//! setup, reordered and retitled in its panel with its own undo, saved and opened as a file,
//! and presented with a clicker's Page Down and Page Up.
//!
//! The deck is state of its own: opening a slide shows its setup in its lesson as one undoable
//! edit there, as a link does, so a student who follows a deck keeps their own work one undo
//! away. This module draws the panel, the slide's label in the menu bar, the teacher's note and the
//! blanked screen; the shell opens the setups ([`Action`]).

use std::path::Path;

use egui::{Context, RichText};
use serde::{Deserialize, Serialize};

use super::files::{self, Inbox, OpenField};
use super::history::History;
use super::widgets::hint::Hint;
use crate::lessons::Check;
use crate::link::Setup;
use crate::link::deck::{Deck, MAX_DECK_BYTES, OpenedDeck, Slide};

/// The longest title kept, in characters: a corner of the projector, not a paragraph.
pub const MAX_TITLE_CHARS: usize = 120;
/// The longest teacher's note kept, in characters.
pub const MAX_NOTE_CHARS: usize = 2000;

/// What the panel or a key asked the shell to do.
#[derive(Clone, Debug, PartialEq)]
pub enum Action {
    /// Show slide `n` (from 0): open its setup.
    Show(usize),
    /// Add the setup shown now as a slide after the current one.
    AddCurrent,
    /// Copy the deck's link.
    CopyLink,
    /// Say this in the notice line.
    Say(String),
}

/// The deck as saved between runs: its file's text and the slide shown.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct DeckSaved {
    /// The deck file's RON (empty: no slides).
    pub file: String,
    /// The slide shown last.
    pub slide: Option<usize>,
}

impl Check for DeckSaved {
    fn check(&self) -> Result<(), String> {
        if self.file.is_empty() {
            return Ok(());
        }
        if self.file.len() as u64 > MAX_DECK_BYTES {
            return Err("the deck is larger than any deck".to_owned());
        }
        Deck::from_ron(&self.file).map(|_| ())
    }
}

/// The deck, the slide shown, and the panel's state.
pub struct DeckState {
    /// The slides.
    pub deck: Deck,
    history: History<Deck>,
    /// The slide shown last, from 0.
    pub slide: Option<usize>,
    /// Whether the deck's panel is open.
    pub open: bool,
    /// Whether the screen is blanked (B), as presentation programs do.
    pub blank: bool,
    /// Whether the teacher's note shows in a strip over the lesson.
    pub show_note: bool,
    /// The file's path (desktop) or name (browser).
    path: String,
    files: Inbox,
    /// What the last Save or Open said.
    said: Option<Result<String, String>>,
    /// Where the panel was drawn last.
    panel: Option<egui::Rect>,
    /// Whether presentation mode was on at the last frame.
    was_presenting: bool,
    /// Whether turning presentation mode on closed the panel, to open it again after.
    closed_for_presenting: bool,
}

impl DeckState {
    /// The deck as saved.
    pub fn from_saved(saved: DeckSaved) -> DeckState {
        let deck = if saved.file.is_empty() {
            Deck::default()
        } else {
            Deck::from_ron(&saved.file)
                .map(|opened| opened.deck())
                .unwrap_or_default()
        };
        let slide = saved.slide.filter(|&n| n < deck.slides.len());
        let path = std::env::var_os("HOME")
            .map(std::path::PathBuf::from)
            .unwrap_or_else(|| ".".into())
            .join("lecture.ron");
        DeckState {
            history: History::new(deck.clone()),
            deck,
            slide,
            open: false,
            blank: false,
            show_note: false,
            path: if files::PATHS {
                path.display().to_string()
            } else {
                "lecture.ron".to_owned()
            },
            files: Inbox::default(),
            said: None,
            panel: None,
            was_presenting: false,
            closed_for_presenting: false,
        }
    }

    /// On a projector the lesson fills the screen: turning presentation mode on closes the
    /// panel (it would cover the explanation), and turning it off opens it again if that
    /// closed it, as presentation programs go back to their editing view.
    pub fn follow_presentation(&mut self, on: bool) {
        if on == self.was_presenting {
            return;
        }
        self.was_presenting = on;
        if on {
            self.closed_for_presenting = self.open;
            self.open = false;
        } else if std::mem::take(&mut self.closed_for_presenting) {
            self.open = true;
        }
    }

    /// What to save.
    pub fn saved(&self) -> DeckSaved {
        DeckSaved {
            file: if self.deck.slides.is_empty() && self.deck.title.is_empty() {
                String::new()
            } else {
                self.deck.to_ron()
            },
            slide: self.slide,
        }
    }

    /// Whether a slide of the deck is being shown: the corner label and Page Down are live.
    pub fn presenting(&self) -> Option<(usize, &Slide)> {
        let n = self.slide?;
        self.deck.slides.get(n).map(|slide| (n, slide))
    }

    /// The slide after (`forward`) or before the one shown, if there is one: the first slide
    /// when none is shown yet.
    pub fn next(&self, forward: bool) -> Option<usize> {
        let last = self.deck.slides.len().checked_sub(1)?;
        match (self.slide, forward) {
            (None, _) => Some(0),
            (Some(n), true) => (n < last).then_some(n + 1),
            (Some(n), false) => n.checked_sub(1),
        }
    }

    /// Replaces the deck with `opened` as one undoable edit, at its first slide; says what
    /// could not be read.
    pub fn replace(&mut self, opened: &OpenedDeck) -> Option<usize> {
        self.history.replace(&mut self.deck, opened.deck());
        self.slide = None;
        self.next(true)
    }

    /// Adds `setup` after the slide shown (at the end when none is), titled `title`, and makes
    /// it the slide shown.
    pub fn add(&mut self, setup: Setup, title: String) -> Result<usize, String> {
        if self.deck.slides.len() >= crate::link::deck::MAX_SLIDES {
            return Err(format!(
                "A deck holds at most {} slides.",
                crate::link::deck::MAX_SLIDES
            ));
        }
        let at = self.slide.map_or(self.deck.slides.len(), |n| n + 1);
        let at = at.min(self.deck.slides.len());
        self.deck.slides.insert(
            at,
            Slide {
                title,
                note: String::new(),
                setup,
            },
        );
        self.slide = Some(at);
        self.history.commit(&self.deck);
        Ok(at)
    }

    /// Whether the pointer is over the open panel: Ctrl+Z there undoes the deck's edits.
    pub fn has_pointer(&self, ctx: &Context) -> bool {
        self.open
            && self
                .panel
                .zip(ctx.pointer_hover_pos())
                .is_some_and(|(panel, at)| panel.contains(at))
    }

    /// Undoes the deck's last edit; false when there is none.
    pub fn undo(&mut self) -> bool {
        let done = self.history.undo_into(&mut self.deck);
        self.keep_slide_in_range();
        done
    }

    /// Redoes the deck's edit undone last; false when there is none.
    pub fn redo(&mut self) -> bool {
        let done = self.history.redo_into(&mut self.deck);
        self.keep_slide_in_range();
        done
    }

    fn keep_slide_in_range(&mut self) {
        if self.slide.is_some_and(|n| n >= self.deck.slides.len()) {
            self.slide = self.deck.slides.len().checked_sub(1);
        }
    }

    /// Commits the frame's edits as one undo step once no title is being typed.
    pub fn end_frame(&mut self, ctx: &Context) {
        self.history.commit_finished(ctx, &self.deck);
    }

    /// The deck's panel, while it is open.
    pub fn panel_ui(&mut self, ctx: &Context) -> Vec<Action> {
        let mut actions = Vec::new();
        if !self.open {
            return actions;
        }
        let mut open = true;
        let shown = egui::Window::new("Deck")
            .open(&mut open)
            .default_width(420.0)
            .max_width(ctx.content_rect().width().min(560.0))
            .default_pos(ctx.content_rect().right_top() + egui::vec2(-400.0, 60.0))
            .show(ctx, |ui| self.contents_ui(ui, &mut actions));
        self.panel = shown.map(|r| r.response.rect);
        self.open = open;
        actions
    }

    fn contents_ui(&mut self, ui: &mut egui::Ui, actions: &mut Vec<Action>) {
        ui.horizontal(|ui| {
            ui.label("Lecture");
            ui.add(
                egui::TextEdit::singleline(&mut self.deck.title)
                    .char_limit(MAX_TITLE_CHARS)
                    .hint_text("its title")
                    .desired_width(ui.available_width()),
            );
        });
        ui.horizontal_wrapped(|ui| {
            if ui
                .button("Add this setup")
                .hint("The lesson as it is now, as a slide after the one shown")
                .clicked()
            {
                actions.push(Action::AddCurrent);
            }
            let back = self.next(false).filter(|_| self.slide.is_some());
            if ui
                .add_enabled(back.is_some(), egui::Button::new("◀"))
                .hint("The slide before (Page Up)")
                .clicked()
                && let Some(n) = back
            {
                actions.push(Action::Show(n));
            }
            let on = self.next(true);
            if ui
                .add_enabled(on.is_some(), egui::Button::new("▶"))
                .hint("The next slide (Page Down)")
                .clicked()
                && let Some(n) = on
            {
                actions.push(Action::Show(n));
            }
            if ui
                .add_enabled(self.history.can_undo(), egui::Button::new("↶"))
                .hint("Undo the deck's last edit")
                .clicked()
            {
                self.undo();
            }
            if ui
                .add_enabled(self.history.can_redo(), egui::Button::new("↷"))
                .hint("Redo")
                .clicked()
            {
                self.redo();
            }
            if ui
                .add_enabled(
                    !self.deck.slides.is_empty(),
                    egui::Button::new("Copy deck link"),
                )
                .hint("One link that opens the whole deck, for students' devices")
                .clicked()
            {
                actions.push(Action::CopyLink);
            }
        });
        ui.separator();
        if self.deck.slides.is_empty() {
            ui.label(
                "No slides yet. Set a lesson up as you want to show it, then Add this setup; \
                 or open a deck file.",
            );
        }
        egui::ScrollArea::vertical()
            .max_height(ui.available_height() - 90.0)
            .auto_shrink([false, true])
            .show(ui, |ui| self.slides_ui(ui, actions));
        ui.separator();
        self.file_ui(ui, actions);
    }

    fn slides_ui(&mut self, ui: &mut egui::Ui, actions: &mut Vec<Action>) {
        let count = self.deck.slides.len();
        let mut moved = None;
        let mut removed = None;
        for (n, slide) in self.deck.slides.iter_mut().enumerate() {
            let shown = self.slide == Some(n);
            ui.horizontal(|ui| {
                if ui
                    .selectable_label(shown, format!("{}", n + 1))
                    .hint(format!("Show slide {}", n + 1))
                    .clicked()
                {
                    actions.push(Action::Show(n));
                }
                ui.label(RichText::new(slide.setup.lesson().section()).weak())
                    .hint(slide.setup.lesson().title());
                // The buttons at the right, the title filling what is left.
                ui.with_layout(egui::Layout::right_to_left(egui::Align::Center), |ui| {
                    if ui.button("✕").hint("Remove this slide").clicked() {
                        removed = Some(n);
                    }
                    if ui
                        .add_enabled(n + 1 < count, egui::Button::new("▼"))
                        .hint("Later")
                        .clicked()
                    {
                        moved = Some((n, n + 1));
                    }
                    if ui
                        .add_enabled(n > 0, egui::Button::new("▲"))
                        .hint("Earlier")
                        .clicked()
                    {
                        moved = Some((n, n - 1));
                    }
                    ui.add(
                        egui::TextEdit::singleline(&mut slide.title)
                            .char_limit(MAX_TITLE_CHARS)
                            .desired_width(ui.available_width()),
                    )
                    .hint("The slide's title, shown in the corner while presenting");
                });
            });
            if shown {
                ui.add(
                    egui::TextEdit::multiline(&mut slide.note)
                        .char_limit(MAX_NOTE_CHARS)
                        .hint_text("A note for you, not shown to the class unless asked")
                        .desired_rows(2)
                        .desired_width(ui.available_width()),
                );
            }
        }
        if let Some((from, to)) = moved {
            self.deck.slides.swap(from, to);
            if self.slide == Some(from) {
                self.slide = Some(to);
            } else if self.slide == Some(to) {
                self.slide = Some(from);
            }
        }
        if let Some(n) = removed {
            self.deck.slides.remove(n);
            self.slide = match self.slide {
                Some(s) if s > n => Some(s - 1),
                Some(s) if s == n => None,
                other => other,
            };
        }
    }

    /// Open and Save: a path on the desktop, the picker and a download in a browser.
    fn file_ui(&mut self, ui: &mut egui::Ui, actions: &mut Vec<Action>) {
        self.files.collect_dropped(ui.ctx());
        ui.horizontal_wrapped(|ui| {
            let field = OpenField {
                label: "Deck file",
                button: "Open",
                accept: ".ron",
                hint: "A deck's .ron file",
                width: 200.0,
            };
            if let Some(path) = files::open_ui(ui, &self.files, &mut self.path, &field) {
                let read = Deck::load(&path).map_err(|e| e.to_string());
                self.take_opened(read, &path, actions);
            }
            if ui
                .add_enabled(!self.deck.slides.is_empty(), egui::Button::new("Save"))
                .clicked()
            {
                let name = self.path.trim();
                let name = if name.is_empty() { "lecture.ron" } else { name };
                let file = self.deck.to_ron();
                self.said = Some(files::save(Path::new(name), file.as_bytes(), "text/plain"));
            }
        });
        for file in self.files.take() {
            match file {
                Ok(file) => {
                    let text = String::from_utf8(file.bytes.to_vec())
                        .map_err(|_| format!("{}: not a text file", file.path.display()));
                    let read = text.and_then(|t| {
                        Deck::from_ron(&t).map_err(|e| format!("{}: {e}", file.path.display()))
                    });
                    self.path = file.path.display().to_string();
                    self.take_opened(read, &file.path.clone(), actions);
                }
                Err(e) => self.said = Some(Err(e)),
            }
        }
        super::widgets::outcome_ui(ui, self.said.as_ref());
    }

    /// Takes a deck read from `path`, or says why not; the deck shown is kept on a refusal.
    fn take_opened(
        &mut self,
        read: Result<OpenedDeck, String>,
        path: &Path,
        actions: &mut Vec<Action>,
    ) {
        match read {
            Ok(opened) => {
                let problems = opened.problems();
                let first = self.replace(&opened);
                let slides = self.deck.slides.len();
                self.said = Some(Ok(format!(
                    "Opened {} ({slides} slide{})",
                    path.display(),
                    if slides == 1 { "" } else { "s" }
                )));
                if !problems.is_empty() {
                    actions.push(Action::Say(format!(
                        "The deck opened in part: {}.",
                        problems.join("; ")
                    )));
                }
                if let Some(n) = first {
                    actions.push(Action::Show(n));
                }
            }
            Err(e) => self.said = Some(Err(e)),
        }
    }
}

/// The width the menu bar keeps for the slide's label before it folds the lesson tabs.
pub const SLIDE_LABEL_ROOM: f32 = 260.0;

/// The slide's number and (`titled`) title at the menu bar's right end, in the window's top-right
/// corner where they cover nothing, large enough for the back row.
pub fn slide_label_ui(ui: &mut egui::Ui, state: &DeckState, titled: bool) {
    let Some((n, slide)) = state.presenting() else {
        return;
    };
    let count = state.deck.slides.len();
    let text = if slide.title.is_empty() || !titled {
        format!("{} / {count}", n + 1)
    } else {
        format!("{} / {count}  {}", n + 1, slide.title)
    };
    let size = egui::TextStyle::Heading.resolve(ui.style()).size;
    ui.with_layout(egui::Layout::right_to_left(egui::Align::Center), |ui| {
        ui.add(egui::Label::new(RichText::new(text).size(size).strong()).truncate());
    });
}

/// The teacher's note over the lesson's top left, when asked for.
pub fn note_ui(ctx: &Context, area: egui::Rect, state: &DeckState) {
    let Some((_, slide)) = state.presenting() else {
        return;
    };
    if state.show_note && !slide.note.is_empty() {
        egui::Area::new(egui::Id::unique("deck note"))
            .order(egui::Order::Foreground)
            .fixed_pos(area.left_top() + egui::vec2(8.0, 8.0))
            .interactable(false)
            .show(ctx, |ui| {
                egui::Frame::popup(ui.style()).show(ui, |ui| {
                    ui.set_max_width(area.width() - 40.0);
                    ui.label(RichText::new(format!("Note: {}", slide.note)).italics());
                });
            });
    }
}

/// The blanked screen: black over everything; true when a click asks to come back.
pub fn blank_ui(ctx: &Context) -> bool {
    let screen = ctx.content_rect();
    let response = egui::Area::new(egui::Id::unique("deck blank"))
        .order(egui::Order::Tooltip)
        .fixed_pos(screen.min)
        .show(ctx, |ui| {
            let (rect, response) = ui.allocate_exact_size(screen.size(), egui::Sense::click());
            ui.painter().rect_filled(rect, 0.0, egui::Color32::BLACK);
            response
        })
        .inner;
    response.clicked()
}

impl super::RasterlabApp {
    /// Shows slide `n`: its setup in its lesson, as one undoable edit there (a link's lock
    /// ends, as it does when another link opens).
    pub fn show_slide(&mut self, n: usize) {
        let Some(slide) = self.deck.deck.slides.get(n) else {
            return;
        };
        let setup = slide.setup.clone();
        let lesson = setup.lesson();
        self.deck.slide = Some(n);
        self.deck.blank = false;
        self.locked = None;
        self.offered = self.offered.map(|set| set.with(lesson));
        self.current = lesson;
        self.open_setup(setup);
    }

    /// Page Down or Page Up: the next or previous slide, if there is one.
    pub(super) fn page(&mut self, forward: bool) {
        if let Some(n) = self.deck.next(forward) {
            self.show_slide(n);
        }
    }

    /// Opens a deck's link: the deck replaces the one held (one undo in the deck's panel
    /// brings it back) and its first slide shows; what could not be read is named.
    pub(super) fn open_deck_link(&mut self, text: &str) {
        match Deck::from_link(text) {
            Err(why) => self.notice = Some(format!("Cannot open the deck: {why}.")),
            Ok(opened) => {
                self.settings.welcomed = true;
                let problems = opened.problems();
                if let Some(n) = self.deck.replace(&opened) {
                    self.show_slide(n);
                }
                self.deck.open = !self.settings.presentation;
                self.notice = (!problems.is_empty())
                    .then(|| format!("The deck opened in part: {}.", problems.join("; ")));
            }
        }
    }

    /// The deck's panel, corner label, note and blank screen, and what the panel asked for.
    pub(super) fn deck_ui(&mut self, ctx: &Context) {
        self.deck.follow_presentation(self.settings.presentation);
        for action in self.deck.panel_ui(ctx) {
            match action {
                Action::Show(n) => self.show_slide(n),
                Action::AddCurrent => self.add_to_deck(),
                Action::CopyLink => {
                    let base = self.page.base(&self.settings.link_base);
                    let text = format!("{base}{}", self.deck.deck.link());
                    ctx.copy_text(text);
                    self.notice = Some(format!(
                        "Copied the link to the deck's {} slides.",
                        self.deck.deck.slides.len()
                    ));
                }
                Action::Say(text) => self.notice = Some(text),
            }
        }
        if let Some(area) = self.layout.map(|l| l.canvas) {
            note_ui(ctx, area, &self.deck);
        }
        if self.deck.blank && blank_ui(ctx) {
            self.deck.blank = false;
        }
    }

    /// Edit → Add this setup to the deck: the lesson as it is now, titled by its section and
    /// title, after the slide shown; the panel opens to retitle it.
    pub fn add_to_deck(&mut self) {
        let lesson = self.current;
        let title = format!("{}  {}", lesson.section(), lesson.title());
        let setup = self.link_setup(lesson);
        match self.deck.add(setup, title) {
            Ok(n) => {
                self.deck.open = true;
                self.notice = Some(format!(
                    "Added slide {} of {}: retitle it in the deck's panel.",
                    n + 1,
                    self.deck.deck.slides.len()
                ));
            }
            Err(why) => self.notice = Some(why),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lessons::registry::LessonId;

    fn three() -> DeckState {
        let mut state = DeckState::from_saved(DeckSaved::default());
        for lesson in [LessonId::Lines, LessonId::Circles, LessonId::Transforms] {
            state
                .add(Setup::default_of(lesson), lesson.title().to_owned())
                .expect("room");
        }
        state
    }

    #[test]
    fn slides_are_added_after_the_one_shown_and_paged_in_order() {
        let mut state = three();
        assert_eq!(state.slide, Some(2));
        assert_eq!(state.next(true), None, "past the last slide there is none");
        state.slide = Some(0);
        state
            .add(Setup::default_of(LessonId::Viewing), "V".into())
            .expect("room");
        let lessons: Vec<_> = state.deck.slides.iter().map(|s| s.setup.lesson()).collect();
        assert_eq!(
            lessons,
            [
                LessonId::Lines,
                LessonId::Viewing,
                LessonId::Circles,
                LessonId::Transforms
            ]
        );
        assert_eq!((state.next(false), state.next(true)), (Some(0), Some(2)));
        state.slide = None;
        assert_eq!(
            state.next(true),
            Some(0),
            "the first Page Down shows the first"
        );
    }

    #[test]
    fn undo_takes_back_an_add_and_keeps_the_slide_shown_in_range() {
        let mut state = three();
        assert!(state.undo());
        assert_eq!(state.deck.slides.len(), 2);
        assert_eq!(state.slide, Some(1));
        assert!(state.redo());
        assert_eq!(state.deck.slides.len(), 3);
    }

    #[test]
    fn a_saved_deck_opens_again_and_a_damaged_one_is_refused_by_its_check() {
        let state = three();
        let saved = state.saved();
        assert_eq!(saved.check(), Ok(()));
        let again = DeckState::from_saved(saved.clone());
        assert_eq!(again.deck, state.deck);
        assert_eq!(again.slide, Some(2));
        let damaged = DeckSaved {
            file: "(version: 9, slides: [])".into(),
            slide: None,
        };
        assert!(damaged.check().is_err());
        let past = DeckSaved {
            slide: Some(99),
            ..saved
        };
        assert_eq!(DeckState::from_saved(past).slide, None);
    }
}
