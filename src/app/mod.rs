//! The egui app (feature `gui`): a lesson navigator, the current lesson, and the shell around
//! them — presentation mode, themes, UI zoom, keyboard shortcuts, undo, PNG export, persistence.
//!
//! The app owns no lesson logic: each lesson's state is core data (`crate::lessons`), its canvas
//! is rasterized by `crate::canvas` and shown through [`preview::Preview`].

pub mod animation;
mod class_card;
pub mod deck;
pub mod files;
pub mod history;
pub mod job;
mod keys;
pub mod lessons;
mod menu;
pub mod page;
pub mod preview;
#[cfg(target_arch = "wasm32")]
mod render_worker;
pub mod scene_view;
pub mod trace;
#[cfg(target_arch = "wasm32")]
pub mod web;
pub mod welcome;
pub mod widgets;

use std::path::PathBuf;

use egui::{Context, Key, ThemePreference};
use serde::{Deserialize, Serialize};

use crate::canvas::palette::CanvasStyle;
use crate::lessons::Check;
use crate::lessons::registry::{LessonId, lesson_table};
use crate::link::{self, Link, Options, Setup};
use lessons::{Lesson, LessonEnv, Linked};
use widgets::hint::Hint;
use widgets::stepper::TOUCH_TARGET;

pub use keys::{PRESENT_KEY, lesson_key};

/// Opens the app in a native window; with `link`, at that link's setup (see [`crate::link`]).
#[cfg(not(target_arch = "wasm32"))]
pub fn run_native(link: Option<String>) -> eframe::Result {
    let options = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default()
            .with_title("rasterlab")
            .with_inner_size([1280.0, 800.0])
            .with_min_inner_size([720.0, 480.0]),
        renderer: eframe::Renderer::Glow,
        ..Default::default()
    };
    eframe::run_native(
        "rasterlab",
        options,
        Box::new(|cc| {
            let mut app = RasterlabApp::new(cc);
            if let Some(link) = link {
                app.open_link(&link);
            }
            Ok(Box::new(app))
        }),
    )
}

/// Installs the app's fonts: DejaVu covers the notes' symbols (½, ², ·, −, →, ≤) that egui's
/// default font lacks, and reads well on a projector; a one-glyph font draws egui's 📋. Call
/// once per context before the first frame.
pub fn setup_context(ctx: &Context) {
    let mut fonts = egui::FontDefinitions::default();
    for (name, bytes, family) in [
        (
            "DejaVuSans",
            &include_bytes!("../../assets/fonts/DejaVuSans.ttf")[..],
            egui::FontFamily::Proportional,
        ),
        (
            "DejaVuSansMono",
            &include_bytes!("../../assets/fonts/DejaVuSansMono.ttf")[..],
            egui::FontFamily::Monospace,
        ),
    ] {
        fonts
            .font_data
            .insert(name.to_owned(), egui::FontData::from_static(bytes).into());
        fonts
            .families
            .entry(family)
            .or_default()
            .insert(0, name.to_owned());
    }
    // The one glyph egui draws that no font above has: its colour picker's copy button, 📋
    // (assets/fonts/clipboard-icon.txt). Last in the list, it is asked for nothing else.
    fonts.font_data.insert(
        "clipboard-icon".to_owned(),
        egui::FontData::from_static(include_bytes!("../../assets/fonts/clipboard-icon.ttf")).into(),
    );
    for family in [egui::FontFamily::Proportional, egui::FontFamily::Monospace] {
        fonts
            .families
            .entry(family)
            .or_default()
            .push("clipboard-icon".to_owned());
    }
    ctx.set_fonts(fonts);
}

/// App-wide settings, saved between runs.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Settings {
    /// Projector mode: larger text and widgets, thicker canvas lines.
    pub presentation: bool,
    /// Dark theme instead of light.
    pub dark: bool,
    /// UI zoom chosen with Ctrl +/−/0, before presentation mode's enlargement.
    pub ui_zoom: f32,
    /// Whether measured times are shown beside pictures (off for a calm projector, or for
    /// pictures that must not change from run to run).
    pub show_timings: bool,
    /// Whether the first page has been closed once; until then it opens at every start.
    pub welcomed: bool,
    /// What Edit → Copy link puts before the `#`: on the desktop [`DESKTOP_LINK_BASE`] unless
    /// the teacher gives the address of the web version; on the web, the page's own address.
    pub link_base: String,
    /// Whether the web version speaks what gains focus or changes (egui's screen reader,
    /// through the browser's speech synthesis); the desktop has AccessKit and the system's
    /// own screen reader instead.
    pub read_aloud: bool,
}

/// The desktop's link address: `rasterlab:#v1/lines/…` opens with `rasterlab open` (or as the
/// only argument), and anything before the `#` is ignored, so the fragment can also be put
/// after any web copy's address.
pub const DESKTOP_LINK_BASE: &str = "rasterlab:";

impl Default for Settings {
    fn default() -> Self {
        Settings {
            presentation: false,
            dark: false,
            ui_zoom: 1.0,
            show_timings: true,
            welcomed: false,
            link_base: DESKTOP_LINK_BASE.to_owned(),
            read_aloud: false,
        }
    }
}

impl Settings {
    /// Presentation mode enlarges everything by this factor.
    pub const PRESENTATION_ZOOM: f32 = 1.5;
    /// The range of [`Settings::ui_zoom`].
    pub const ZOOM_RANGE: std::ops::RangeInclusive<f32> = 0.5..=3.0;

    /// The narrowest presentation mode makes a screen, in points: it enlarges less on a
    /// small screen rather than turn a wide layout into the narrow one.
    pub const PRESENTATION_MIN_WIDTH: f32 = lessons::NARROW_WIDTH + 60.0;

    /// The zoom factor egui should use on a screen `width` points wide at zoom 1.
    pub fn effective_zoom(&self, width: f32) -> f32 {
        if !self.presentation {
            return self.ui_zoom;
        }
        let fits = width / Self::PRESENTATION_MIN_WIDTH;
        (self.ui_zoom * Self::PRESENTATION_ZOOM).min(fits.max(self.ui_zoom))
    }

    /// How canvases should look.
    pub fn canvas_style(&self) -> CanvasStyle {
        CanvasStyle {
            dark: self.dark,
            presentation: self.presentation,
        }
    }
}

/// The app's part of [`lesson_table`]: each lesson's field in [`RasterlabApp`] and in the
/// saved state (under the lesson's id), and the one mapping from [`LessonId`] and [`Setup`] to
/// them.
macro_rules! app_lessons {
    ($($(#[$doc:meta])* $lesson:ident {
        id: $id:ident, title: $title:literal, section: $section:literal,
        setup: $setup:ty, ui: $ui:ident, saved: $saved:ident $(,)?
    }),+ $(,)?) => {
        /// What is saved between runs.
        #[derive(Default, Serialize, Deserialize)]
        #[serde(default)]
        struct Saved {
            settings: Settings,
            current: LessonId,
            deck: deck::DeckSaved,
            $($id: lessons::$id::$saved,)+
        }

        impl Saved {
            /// Reads the settings and every lesson's part ([`load_part`]).
            fn load_parts(
                &mut self,
                get: &impl Fn(&str) -> Option<String>,
                dropped: &mut Vec<String>,
            ) {
                load_part(&mut self.settings, "settings", "the settings", get, dropped);
                load_part(&mut self.deck, "deck", "the deck", get, dropped);
                $(load_part(&mut self.$id, stringify!($id), $title, get, dropped);)+
            }

            /// Writes the settings and every lesson's part ([`store_part`]).
            fn store_parts(&self, mut set: impl FnMut(&str, String)) {
                store_part("settings", &self.settings, &mut set);
                store_part("deck", &self.deck, &mut set);
                $(store_part(stringify!($id), &self.$id, &mut set);)+
            }
        }

        /// The whole app.
        pub struct RasterlabApp {
            /// Theme, zoom and presentation mode.
            pub settings: Settings,
            /// The lesson shown.
            pub current: LessonId,
            $(#[doc = concat!("The ", $title, " lesson.")] pub $id: lessons::$id::$ui,)+
            /// The lecture's slides, and the one shown.
            pub deck: deck::DeckState,
            export: ExportDialog,
            show_shortcuts: bool,
            show_welcome: bool,
            /// Frames drawn, for the frame log ([`trace::frame`]).
            frames: u64,
            /// The one-line notice under the menu: what a link could not restore, that a link
            /// was copied, or a typed number that was refused.
            pub notice: Option<String>,
            /// Where the last frame put the lesson's controls and canvas.
            pub layout: Option<lessons::Layout>,
            /// Whether the styles have been made for touch (see `apply_settings`).
            touch_sized: bool,
            /// Embedded in a course page by a link's `embed=on`: for this visit only.
            pub embed: bool,
            /// The lessons a link's `lessons=` offers; `None` offers all. For this visit only.
            pub offered: Option<link::LessonSet>,
            /// A link's `lock=` and the setup it holds the locked fields to. For this visit
            /// only.
            pub locked: Option<(link::Lock, Setup)>,
            /// The UI zoom a pinch outside the canvases has reached, unrounded, while it lasts.
            pinch: Option<f32>,
            /// Whether View → Embed this setup is open.
            show_embed: bool,
            /// View → Show link to the class.
            class_card: class_card::CardState,
            /// File → Export animation.
            pub animation: animation::AnimationExport,
            page: page::Page,
            /// Help → Read a hand-in code, and a link's exercise on its way to its lesson.
            exercises: widgets::exercise::Exercises,
        }

        impl RasterlabApp {
            fn from_saved(saved: Saved) -> Self {
                let default_path = std::env::var_os("HOME")
                    .map(PathBuf::from)
                    .unwrap_or_else(|| PathBuf::from("."))
                    .join("rasterlab.png");
                let mut settings = saved.settings;
                settings.ui_zoom = settings
                    .ui_zoom
                    .clamp(*Settings::ZOOM_RANGE.start(), *Settings::ZOOM_RANGE.end());
                RasterlabApp {
                    settings,
                    current: saved.current,
                    $($id: lessons::$id::$ui::from_saved(saved.$id),)+
                    deck: deck::DeckState::from_saved(saved.deck),
                    export: ExportDialog {
                        open: false,
                        path: default_path.display().to_string(),
                        outcome: None,
                    },
                    show_shortcuts: false,
                    show_welcome: false,
                    frames: 0,
                    notice: None,
                    layout: None,
                    touch_sized: false,
                    embed: false,
                    offered: None,
                    locked: None,
                    pinch: None,
                    show_embed: false,
                    class_card: class_card::CardState::default(),
                    animation: animation::AnimationExport::default(),
                    page: page::Page::default(),
                    exercises: widgets::exercise::Exercises::default(),
                }
            }

            fn saved(&self) -> Saved {
                Saved {
                    settings: self.settings.clone(),
                    current: self.current,
                    deck: self.deck.saved(),
                    $($id: self.$id.saved(),)+
                }
            }

            /// The lesson `id`.
            pub fn lesson_mut(&mut self, id: LessonId) -> &mut dyn Lesson {
                match id {
                    $(LessonId::$lesson => &mut self.$id,)+
                }
            }

            /// The setup a link to lesson `id` carries.
            pub fn link_setup(&self, id: LessonId) -> Setup {
                match id {
                    $(LessonId::$lesson => Setup::$lesson(self.$id.link_setup()),)+
                }
            }

            /// Shows `setup` in its own lesson as one undoable edit of that lesson.
            pub fn open_setup(&mut self, setup: Setup) {
                match setup {
                    $(Setup::$lesson(setup) => self.$id.open_setup(setup),)+
                }
            }

            /// Lesson `id`'s state and view against their documented ranges: the check its
            /// saved state passes at every start.
            pub fn check(&self, id: LessonId) -> Result<(), String> {
                match id {
                    $(LessonId::$lesson => self.$id.saved().check(),)+
                }
            }
        }
    };
}

lesson_table!(app_lessons);

/// Where the state was saved as one value, before each part had its own key.
const STORAGE_KEY: &str = "rasterlab";

/// The longest text field kept from saved state (a folder, the link address).
pub const MAX_SAVED_TEXT: usize = 4096;

impl Check for Settings {
    fn check(&self) -> Result<(), String> {
        if self.link_base.len() > MAX_SAVED_TEXT {
            return Err("the link address is longer than any address".to_owned());
        }
        Ok(())
    }
}

impl Saved {
    /// The saved state from `get` (the storage's text under a key): each part under its own
    /// key, read and checked alone, so that a part that cannot be read, or holds a value its
    /// lesson could never have produced, is dropped (with a line saying which and why) and
    /// the rest kept. State saved as one value under [`STORAGE_KEY`] is read as the base.
    fn load(get: impl Fn(&str) -> Option<String>) -> (Saved, Vec<String>) {
        let mut saved = get(STORAGE_KEY)
            .and_then(|text| ron::from_str::<Saved>(&text).ok())
            .unwrap_or_default();
        let mut dropped = Vec::new();
        saved.load_parts(&get, &mut dropped);
        if let Some(current) = get(&part_key("current")).and_then(|t| ron::from_str(&t).ok()) {
            saved.current = current;
        }
        (saved, dropped)
    }

    /// Writes each part under its own key with `set`: only a part that passes the checks a
    /// start applies, so that no state written here can fail the next start.
    fn store(&self, mut set: impl FnMut(&str, String)) {
        self.store_parts(&mut set);
        if let Ok(text) = ron::to_string(&self.current) {
            set(&part_key("current"), text);
        }
        // The parts replace the old single value.
        set(STORAGE_KEY, String::new());
    }
}

/// The most of a notice shown on its line; the rest is on hover.
pub const NOTICE_CHARS: usize = 200;

/// `message` cut to [`NOTICE_CHARS`] characters, with `…` where it was cut.
fn notice_line(message: &str) -> String {
    let mut chars = message.chars();
    let head: String = chars.by_ref().take(NOTICE_CHARS).collect();
    if chars.next().is_some() {
        format!("{}…", head.trim_end())
    } else {
        head
    }
}

/// The storage key of one part of the saved state.
fn part_key(field: &str) -> String {
    format!("{STORAGE_KEY}.{field}")
}

/// Reads the part `field` of the saved state over `part` (the value under [`STORAGE_KEY`], or
/// the default), then checks it: a part that cannot be read keeps that value, and one that
/// fails its check is reset to its default; either adds a line naming it (`name`) and why.
fn load_part<T: serde::de::DeserializeOwned + Check + Default>(
    part: &mut T,
    field: &str,
    name: &str,
    get: impl Fn(&str) -> Option<String>,
    dropped: &mut Vec<String>,
) {
    if let Some(text) = get(&part_key(field)) {
        match ron::from_str(&text) {
            Ok(read) => *part = read,
            Err(_) => dropped.push(format!("{name} (unreadable)")),
        }
    }
    if let Err(why) = part.check() {
        dropped.push(format!("{name} ({why})"));
        *part = T::default();
    }
}

/// Writes `part` under its key, if it passes the check a start applies: a part that fails or
/// cannot be written keeps what was saved before.
fn store_part<T: Serialize + Check>(field: &str, part: &T, mut set: impl FnMut(&str, String)) {
    if let (Ok(()), Ok(text)) = (part.check(), ron::to_string(part)) {
        set(&part_key(field), text);
    }
}

/// The PNG export window's state.
struct ExportDialog {
    open: bool,
    path: String,
    outcome: Option<Result<String, String>>,
}

impl Default for RasterlabApp {
    fn default() -> Self {
        Self::from_saved(Saved::default())
    }
}

impl RasterlabApp {
    /// The app as saved last time, or fresh.
    pub fn new(cc: &eframe::CreationContext<'_>) -> Self {
        setup_context(&cc.egui_ctx);
        let (saved, dropped) = cc
            .storage
            .map(|s| Saved::load(|key| s.get_string(key)))
            .unwrap_or_default();
        let mut app = Self::from_saved(saved);
        if !dropped.is_empty() {
            app.notice = Some(format!(
                "Saved state that could not be used was reset: {}. Everything else was kept.",
                dropped.join("; ")
            ));
        }
        app
    }

    fn lesson(&mut self) -> &mut dyn Lesson {
        self.lesson_mut(self.current)
    }

    /// Opens a link (a full address or the bare fragment): switches to its lesson and shows its
    /// setup as one undoable edit, then applies its options. What could not be read is kept
    /// from the lesson as it was and named in [`RasterlabApp::notice`]; a link that names
    /// no lesson changes nothing but the message.
    pub fn open_link(&mut self, text: &str) {
        if link::deck::is_deck_link(text) {
            self.open_deck_link(text);
            return;
        }
        match link::parse(text) {
            Err(message) => {
                let notice = format!("Cannot open the link: {message}.");
                trace::notice(&notice);
                self.notice = Some(notice);
            }
            Ok(parsed) => {
                // A link is a prepared case: it opens on the case, not on the first page.
                self.settings.welcomed = true;
                let lesson = parsed.lesson();
                let opened = parsed.open(self.link_setup(lesson));
                self.current = lesson;
                let Options {
                    presentation,
                    dark,
                    embed,
                    lessons,
                    lock,
                    exercise,
                } = opened.link.options;
                self.exercises.open_link(lesson, exercise);
                // A new link brings its own lock, or none.
                self.locked = lock.map(|lock| (lock, opened.link.setup.clone()));
                self.open_setup(opened.link.setup);
                self.settings.presentation = presentation.unwrap_or(self.settings.presentation);
                self.settings.dark = dark.unwrap_or(self.settings.dark);
                self.embed = embed.unwrap_or(self.embed);
                self.offered = lessons.or(self.offered).map(|set| set.with(lesson));
                if let Some(problem) = &opened.problem {
                    trace::notice(problem);
                }
                self.notice = opened.problem;
            }
        }
    }

    fn close_welcome(&mut self) {
        self.settings.welcomed = true;
        self.show_welcome = false;
    }

    /// Shows lesson `id` as it first opens, as one undoable edit of that lesson.
    pub fn reset(&mut self, id: LessonId) {
        self.open_setup(Setup::default_of(id));
    }

    /// The link to the current lesson's setup; presentation mode, the dark theme and the
    /// embedding are carried only when on, so a link never turns them off for its reader.
    pub fn link(&mut self) -> Link {
        Link {
            setup: self.link_setup(self.current),
            options: Options {
                presentation: self.settings.presentation.then_some(true),
                dark: self.settings.dark.then_some(true),
                embed: self.embed.then_some(true),
                lessons: self.offered,
                lock: self.lock(),
                exercise: None,
            },
        }
    }

    /// The current lesson's lock, if a link locked it.
    fn lock(&self) -> Option<link::Lock> {
        self.locked
            .as_ref()
            .map(|(lock, _)| *lock)
            .filter(|lock| lock.lesson() == self.current)
    }

    /// Puts back the locked fields an edit, undo or preset changed, with a notice naming them.
    fn hold_lock(&mut self) {
        let Some((lock, linked)) = self
            .locked
            .as_ref()
            .filter(|(l, _)| l.lesson() == self.current)
        else {
            return;
        };
        let now = self.link_setup(self.current);
        if let Some(held) = lock.hold(linked, &now) {
            let notice = format!(
                "The link locks {}: they stay as it set them.",
                lock.keys().join(", ")
            );
            self.open_setup(held);
            self.notice = Some(notice);
        }
    }

    /// Whether `lesson` is one the list offers.
    fn offers(&self, lesson: LessonId) -> bool {
        self.offered.is_none_or(|set| set.contains(lesson))
    }

    /// The link as copied: the base address and the fragment.
    pub fn link_text(&mut self) -> String {
        let link = self.link();
        self.address(&link)
    }

    /// `link` as copied: the base address (the page's, or Edit → Link address) and its fragment.
    fn address(&self, link: &Link) -> String {
        let base = self.page.base(&self.settings.link_base);
        format!("{base}{}", link.fragment())
    }

    /// Draws one frame: call from `eframe::App::ui` or a test harness.
    pub fn show(&mut self, ui: &mut egui::Ui) {
        let started = web_time::Instant::now();
        let ctx = ui.ctx().clone();
        if let Some(link) = self.page.link_to_open(&ctx) {
            self.open_link(&link);
        }
        self.apply_settings(&ctx);
        self.shortcuts(&ctx);
        self.page.show_title(&ctx, self.current.title());
        let env = LessonEnv {
            style: self.settings.canvas_style(),
            timings: self.settings.show_timings,
            narrow: lessons::narrow(&ctx),
            lock: self.lock(),
        };

        // Embedded in a course page, the lesson is alone: no menu, and a list only when the
        // link offers several lessons.
        let several = self.offered.is_none_or(|set| set.iter().nth(1).is_some());
        if !self.embed {
            egui::Panel::top("menu").show(ui, |ui| self.menu_ui(ui, env.narrow));
        }
        // On a projector every point of width counts: the navigator folds into the top bar; on
        // a narrow screen it is a menu.
        if !self.settings.presentation && !env.narrow && (!self.embed || several) {
            egui::Panel::left("lessons")
                .resizable(false)
                .show(ui, |ui| {
                    ui.heading("Lessons");
                    ui.add_space(4.0);
                    self.navigator_ui(ui, false);
                });
        }
        self.layout = Some(self.lesson().show(ui, &env));
        self.pinch_zoom(&ctx);
        self.notice_ui(&ctx);
        let answered = widgets::field::answered(&ctx, self.notice.as_deref());
        if let Some(refusal) = widgets::field::take_refusal(&ctx) {
            self.notice = Some(refusal);
            ctx.request_repaint();
        } else if answered {
            self.notice = None;
        }
        self.export_ui(&ctx);
        if self.animation.open || self.animation.busy() {
            let link = self.link();
            self.animation.ui(&ctx, &link);
        }
        self.exercises.ui(&ctx);
        self.embed_ui(&ctx);
        self.shortcuts_ui(&ctx);
        self.deck_ui(&ctx);
        self.class_card_ui(&ctx);
        if !self.settings.welcomed || self.show_welcome {
            match welcome::welcome_ui(&ctx, self.current, env.narrow) {
                Some(welcome::Choice::Open(lesson)) => {
                    self.current = lesson;
                    self.close_welcome();
                }
                Some(welcome::Choice::Close) => self.close_welcome(),
                None => {}
            }
        }
        self.hold_lock();
        self.deck.end_frame(&ctx);
        self.lesson().end_frame(&ctx);
        self.log_frame(started.elapsed());
    }

    fn apply_settings(&mut self, ctx: &Context) {
        let read_aloud = cfg!(target_arch = "wasm32") && self.settings.read_aloud;
        ctx.options_mut(|o| {
            o.zoom_with_keyboard = false;
            o.screen_reader = read_aloud;
        });
        // On a finger's screen every control is large enough for one, in both themes' styles.
        if !self.touch_sized && widgets::hint::touch(ctx) {
            self.touch_sized = true;
            ctx.all_styles_mut(|style| {
                let spacing = &mut style.spacing;
                spacing.interact_size.y = spacing.interact_size.y.max(TOUCH_TARGET);
                spacing.button_padding = spacing.button_padding.max(egui::vec2(10.0, 8.0));
                spacing.item_spacing.y = spacing.item_spacing.y.max(6.0);
            });
            // Panels are placed at last pass's size: lay this one out again at the new sizes,
            // or the first touch leaves panels overlapping until something else repaints.
            ctx.request_discard("controls sized for a finger");
        }
        let width = ctx.content_rect().width() * ctx.zoom_factor();
        let zoom = self.settings.effective_zoom(width);
        if (ctx.zoom_factor() - zoom).abs() > 1e-4 {
            ctx.set_zoom_factor(zoom);
        }
        let theme = if self.settings.dark {
            ThemePreference::Dark
        } else {
            ThemePreference::Light
        };
        if ctx.options(|o| o.theme_preference) != theme {
            ctx.set_theme(theme);
        }
    }

    /// A two-finger pinch that no canvas took zooms the whole UI, as pinching a web page
    /// would; the page itself never zooms (web/index.html), so nothing else is lost.
    fn pinch_zoom(&mut self, ctx: &Context) {
        let taken = widgets::canvas::pinch_taken(ctx);
        let Some(touch) = ctx.input(|i| i.multi_touch()) else {
            self.pinch = None;
            return;
        };
        if taken || touch.zoom_delta == 1.0 {
            return;
        }
        let zoom = self.pinch.unwrap_or(self.settings.ui_zoom) * touch.zoom_delta;
        let (low, high) = (*Settings::ZOOM_RANGE.start(), *Settings::ZOOM_RANGE.end());
        self.pinch = Some(zoom.clamp(low, high));
        self.set_zoom(zoom);
    }

    fn set_zoom(&mut self, zoom: f32) {
        let (low, high) = (*Settings::ZOOM_RANGE.start(), *Settings::ZOOM_RANGE.end());
        self.settings.ui_zoom = ((zoom * 10.0).round() / 10.0).clamp(low, high);
    }

    fn undo(&mut self) {
        self.lesson().undo();
    }

    fn redo(&mut self) {
        self.lesson().redo();
    }

    /// The notice, one line over the foot of the canvas area, with a button to dismiss it: at
    /// most [`NOTICE_CHARS`] characters of it, the whole text on hover. Over the lesson, not
    /// in a bar above it, so that nothing moves under the pointer when a notice comes or goes;
    /// at the foot, where it covers the end of the listing rather than the canvas's buttons.
    fn notice_ui(&mut self, ctx: &Context) {
        let (Some(message), Some(area)) = (&self.notice, self.layout.map(|l| l.canvas)) else {
            return;
        };
        let mut dismiss = false;
        let line = |ui: &mut egui::Ui| {
            ui.set_width(area.width() - 40.0);
            ui.horizontal(|ui| {
                dismiss = ui.small_button("✕").hint("Dismiss").clicked();
                let short = notice_line(message);
                // One line, whatever the window's width.
                let label = ui.add(egui::Label::new(short.as_str()).truncate());
                if short != *message {
                    label.hint(message.as_str());
                }
            });
        };
        egui::Area::new(egui::Id::unique("notice"))
            .order(egui::Order::Foreground)
            .pivot(egui::Align2::LEFT_BOTTOM)
            .fixed_pos(area.left_bottom() + egui::vec2(8.0, -8.0))
            .show(ctx, |ui| egui::Frame::popup(ui.style()).show(ui, line));
        if dismiss {
            self.notice = None;
        }
    }

    /// View → Embed this setup: an iframe of the current setup with `embed=on`, to paste into
    /// a course page (an LMS's HTML editor), and a button that copies it.
    fn embed_ui(&mut self, ctx: &Context) {
        if !self.show_embed {
            return;
        }
        let mut link = self.link();
        link.options.embed = Some(true);
        let src = self.address(&link);
        // An iframe needs the web version's address, not the desktop's `rasterlab:`.
        let on_the_web = src.starts_with("https://") || src.starts_with("http://");
        let mut html = embed_html(&src);
        let mut open = true;
        egui::Window::new("Embed this setup")
            .open(&mut open)
            .collapsible(false)
            .default_width(520.0)
            .show(ctx, |ui| {
                ui.label(
                    "Paste this into a course page's HTML: the lesson shows alone, as it is now, \
                     without the menu or the first page. Students can still step and edit it; \
                     nothing they do changes the page.",
                );
                ui.add(
                    egui::TextEdit::multiline(&mut html)
                        .code_editor()
                        .desired_width(f32::INFINITY)
                        .desired_rows(4),
                );
                if ui.button("Copy").clicked() {
                    ctx.copy_text(html.clone());
                    self.notice = Some("Copied the HTML that embeds this setup.".to_owned());
                }
                if !on_the_web {
                    ui.label(
                        egui::RichText::new(
                            "Set Edit → Link address to the web version's address first: a \
                             course page needs it.",
                        )
                        .weak(),
                    );
                }
            });
        self.show_embed = open;
    }

    fn export_ui(&mut self, ctx: &Context) {
        if !self.export.open {
            return;
        }
        let mut open = self.export.open;
        let mut save = false;
        egui::Window::new("Export PNG")
            .open(&mut open)
            .collapsible(false)
            .resizable(false)
            .show(ctx, |ui| {
                ui.label("Saves the canvas as shown, at screen resolution.");
                ui.horizontal(|ui| {
                    ui.label("File:");
                    let edit = ui.add(
                        egui::TextEdit::singleline(&mut self.export.path).desired_width(360.0),
                    );
                    if edit.lost_focus() && ui.input(|i| i.key_pressed(Key::Enter)) {
                        save = true;
                    }
                });
                if ui.button("Save").clicked() {
                    save = true;
                }
                widgets::outcome_ui(ui, self.export.outcome.as_ref());
            });
        if save {
            self.export.outcome = Some(self.save_png());
        }
        self.export.open = open;
    }

    fn save_png(&mut self) -> Result<String, String> {
        let path = PathBuf::from(self.export.path.trim());
        let path = if path.extension().is_none() {
            path.with_extension("png")
        } else {
            path
        };
        let pixmap = self.lesson().export_pixmap().ok_or_else(|| {
            "Nothing to export yet: this lesson has not drawn a picture.".to_owned()
        })?;
        let png = crate::export::png_from_pixmap(&pixmap)
            .map_err(|e| format!("{}: {e}", path.display()))?;
        let saved = files::save(&path, &png, "image/png")?;
        Ok(format!(
            "{saved} ({}×{} pixels)",
            pixmap.width(),
            pixmap.height()
        ))
    }

    /// Edit → Copy picture: the canvas as last shown, as an image on the clipboard (the
    /// system's, or the browser's, which asks for a secure page).
    fn copy_picture(&mut self, ctx: &Context) {
        let Some(pixmap) = self.lesson().export_pixmap() else {
            self.notice = Some("Nothing to copy yet: this lesson has not drawn a picture.".into());
            return;
        };
        let size = [pixmap.width() as usize, pixmap.height() as usize];
        match crate::export::rgba8_from_pixmap(&pixmap) {
            Ok(rgba) => {
                ctx.copy_image(egui::ColorImage::from_rgba_unmultiplied(size, &rgba));
                self.notice = Some(format!(
                    "Copied the picture ({}×{} pixels): paste it into a slide.",
                    size[0], size[1]
                ));
            }
            Err(e) => self.notice = Some(format!("Cannot copy the picture: {e}")),
        }
    }

    fn log_frame(&mut self, update: web_time::Duration) {
        self.frames += 1;
        trace::frame(self.frames, update);
    }
}

/// The iframe that embeds the app at `src`: a size that suits a course page's column, no
/// border, and leave to use the clipboard (Copy link, Copy CSV).
fn embed_html(src: &str) -> String {
    let src = src.replace('&', "&amp;").replace('"', "&quot;");
    format!(
        "<iframe src=\"{src}\" width=\"800\" height=\"520\" style=\"border: 0; max-width: 100%\" \
         allow=\"clipboard-write\" title=\"rasterlab\"></iframe>"
    )
}

impl eframe::App for RasterlabApp {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        self.show(ui);
    }

    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        self.saved()
            .store(|key, text| storage.set_string(key, text));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// eframe saves with RON; versions before the registry saved the lesson as an index.
    #[test]
    fn an_old_numeric_lesson_index_opens_lines_and_keeps_every_lesson_saved() {
        let mut saved = Saved {
            current: LessonId::Viewing,
            ..Saved::default()
        };
        saved.lines.lesson.to = glam::IVec2::new(5, 5);
        saved.viewing.lesson.d = 9.0;
        let text = ron::to_string(&saved).unwrap();
        assert!(text.contains(r#"current:"viewing""#), "{text}");
        for current in ["current:3", r#"current:"painting""#] {
            let old = text.replace(r#"current:"viewing""#, current);
            let app = RasterlabApp::from_saved(ron::from_str(&old).unwrap());
            assert_eq!(app.current, LessonId::Lines, "{current}");
            assert_eq!(app.lines.lesson.to, glam::IVec2::new(5, 5));
            assert_eq!(app.viewing.lesson.d, 9.0);
        }
        let app = RasterlabApp::from_saved(ron::from_str(&text).unwrap());
        assert_eq!(app.current, LessonId::Viewing);
    }

    /// A part that cannot be read or holds an impossible value is dropped alone, and says why.
    #[test]
    fn bad_saved_parts_are_dropped_one_by_one_and_the_rest_kept() {
        let mut good = Saved::default();
        good.lines.lesson.to = glam::IVec2::new(5, 5);
        good.viewing.lesson.d = 9.0;
        let mut store = std::collections::HashMap::new();
        good.store(|key, text| {
            store.insert(key.to_owned(), text);
        });
        let mut bad = good.transforms.clone();
        bad.lesson.point = [1e308, 0.0, 0.0];
        store.insert(part_key("transforms"), ron::to_string(&bad).unwrap());
        store.insert(part_key("colour"), "(lesson: (kelvin: \"hot\"))".to_owned());
        let (saved, dropped) = Saved::load(|key| store.get(key).cloned());
        assert_eq!(saved.lines.lesson.to, glam::IVec2::new(5, 5));
        assert_eq!(saved.viewing.lesson.d, 9.0);
        assert_eq!(
            saved.transforms.lesson,
            lessons::transforms::TransformsSaved::default().lesson
        );
        assert_eq!(dropped.len(), 2, "{dropped:?}");
        assert!(dropped[1].contains("Colour (unreadable)"), "{dropped:?}");
        assert!(
            dropped[0].contains("p is 1e308; it must be between"),
            "{dropped:?}"
        );

        // A scene valid field by field but far past the work budget, written by hand: the
        // lesson starts fresh, says why, and the budget's refusal is never written back.
        let mut heavy = lessons::illumination::IlluminationSaved::default();
        let sphere = crate::scene::Object {
            shape: crate::scene::Shape::Sphere {
                stacks: 1024,
                slices: 1024,
            },
            ..crate::scene::Object::default()
        };
        heavy.scene.objects = vec![sphere; 200];
        store.insert(part_key("illumination"), ron::to_string(&heavy).unwrap());
        let (saved, dropped) = Saved::load(|key| store.get(key).cloned());
        assert!(
            dropped
                .iter()
                .any(|d| d.contains("Illumination") && d.contains("419,020,800 triangles")),
            "{dropped:?}"
        );
        assert_eq!(
            saved.illumination.scene,
            lessons::illumination::IlluminationSaved::default().scene
        );
        let written = Saved {
            illumination: heavy,
            ..Saved::default()
        };
        let mut keys = Vec::new();
        written.store(|key, _| keys.push(key.to_owned()));
        assert!(!keys.contains(&part_key("illumination")), "{keys:?}");
        assert!(keys.contains(&part_key("lines")), "{keys:?}");

        // State saved as one value before the parts had keys still opens.
        let old = ron::to_string(&good).unwrap();
        let (saved, dropped) = Saved::load(|key| (key == STORAGE_KEY).then(|| old.clone()));
        assert!(dropped.is_empty());
        assert_eq!(saved.viewing.lesson.d, 9.0);
    }
}
