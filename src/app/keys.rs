//! The keyboard: the shortcuts the shell handles, each also named in a menu, and the list F1
//! shows. Keys a browser keeps for itself (F5, Ctrl+digit) have a second key that works there.

use egui::{Context, Key, KeyboardShortcut, Modifiers};

use super::{RasterlabApp, widgets};
use crate::lessons::registry::LessonId;

/// Keys that act on the current lesson's stepper.
const STEP_KEYS: [Key; 5] = [
    Key::Space,
    Key::ArrowRight,
    Key::ArrowLeft,
    Key::Home,
    Key::End,
];

const UNDO: KeyboardShortcut = KeyboardShortcut::new(Modifiers::COMMAND, Key::Z);
const REDO: KeyboardShortcut =
    KeyboardShortcut::new(Modifiers::COMMAND.plus(Modifiers::SHIFT), Key::Z);
const REDO_Y: KeyboardShortcut = KeyboardShortcut::new(Modifiers::COMMAND, Key::Y);
const ZOOM_IN: KeyboardShortcut = KeyboardShortcut::new(Modifiers::COMMAND, Key::Plus);
const ZOOM_IN_EQUALS: KeyboardShortcut = KeyboardShortcut::new(Modifiers::COMMAND, Key::Equals);
const ZOOM_OUT: KeyboardShortcut = KeyboardShortcut::new(Modifiers::COMMAND, Key::Minus);
const ZOOM_RESET: KeyboardShortcut = KeyboardShortcut::new(Modifiers::COMMAND, Key::Num0);
const PRESENT: KeyboardShortcut = KeyboardShortcut::new(Modifiers::NONE, Key::F5);
const EXPORT: KeyboardShortcut = KeyboardShortcut::new(Modifiers::COMMAND, Key::E);
/// Blanks the screen while presenting, as presentation programs do.
const BLANK: Key = Key::B;
const COPY_PICTURE: KeyboardShortcut =
    KeyboardShortcut::new(Modifiers::COMMAND.plus(Modifiers::SHIFT), Key::C);
const QUIT: KeyboardShortcut = KeyboardShortcut::new(Modifiers::COMMAND, Key::Q);
const HELP: KeyboardShortcut = KeyboardShortcut::new(Modifiers::NONE, Key::F1);
/// Ctrl+1 … opens the lessons in the navigator's order.
const LESSON_KEYS: [Key; 9] = [
    Key::Num1,
    Key::Num2,
    Key::Num3,
    Key::Num4,
    Key::Num5,
    Key::Num6,
    Key::Num7,
    Key::Num8,
    Key::Num9,
];

// A lesson past the last key would have no shortcut, while its tooltip names one.
const _: () = assert!(LessonId::ALL.len() <= LESSON_KEYS.len());

/// Presentation mode and the lessons again, on keys no browser keeps for itself (F5 reloads
/// the page, Ctrl+digit switches its tabs): P, and the digits alone, while no field is being
/// typed in. Both sets work everywhere.
const PRESENT_ALONE: KeyboardShortcut = KeyboardShortcut::new(Modifiers::NONE, Key::P);

/// The presentation key as the texts name it: the one that works where the app runs.
pub const PRESENT_KEY: &str = if cfg!(target_arch = "wasm32") {
    "P"
} else {
    "F5"
};

/// The key of the lesson at `position` (0 the first) as the texts name it, as [`PRESENT_KEY`].
pub fn lesson_key(position: usize) -> String {
    let digit = position + 1;
    if cfg!(target_arch = "wasm32") {
        digit.to_string()
    } else {
        format!("Ctrl+{digit}")
    }
}

impl RasterlabApp {
    pub(super) fn shortcuts(&mut self, ctx: &Context) {
        // A focused canvas takes only the arrows (it moves its handles with them): the other
        // single keys act as if nothing had focus.
        let canvas = widgets::handles::canvas_focused(ctx);
        let typing = ctx.egui_wants_keyboard_input() && !canvas;
        let consume = |s: &KeyboardShortcut| ctx.input_mut(|i| i.consume_shortcut(s));
        if !typing {
            // Over the deck's panel, undo is the deck's. Every press counts, as steps do
            // below; Ctrl+Shift+Z is taken first, as Ctrl+Z would match it too.
            let deck = self.deck.has_pointer(ctx);
            let count = |s: &KeyboardShortcut| {
                ctx.input_mut(|i| i.count_and_consume_key(s.modifiers, s.logical_key))
            };
            let redos = count(&REDO) + count(&REDO_Y);
            for _ in 0..count(&UNDO) {
                if deck {
                    self.deck.undo();
                } else {
                    self.undo();
                }
            }
            for _ in 0..redos {
                if deck {
                    self.deck.redo();
                } else {
                    self.redo();
                }
            }
        }
        if consume(&ZOOM_IN) || consume(&ZOOM_IN_EQUALS) {
            self.set_zoom(self.settings.ui_zoom + 0.1);
        }
        if consume(&ZOOM_OUT) {
            self.set_zoom(self.settings.ui_zoom - 0.1);
        }
        if consume(&ZOOM_RESET) {
            self.settings.ui_zoom = 1.0;
        }
        if consume(&PRESENT) {
            self.settings.presentation = !self.settings.presentation;
        }
        if consume(&COPY_PICTURE) {
            self.copy_picture(ctx);
        }
        if consume(&EXPORT) {
            self.export.open = true;
        }
        if consume(&QUIT) {
            ctx.send_viewport_cmd(egui::ViewportCommand::Close);
        }
        if consume(&HELP) {
            self.show_shortcuts = !self.show_shortcuts;
        }
        for (lesson, key) in LessonId::ALL.into_iter().zip(LESSON_KEYS) {
            if consume(&KeyboardShortcut::new(Modifiers::COMMAND, key)) && self.offers(lesson) {
                self.current = lesson;
            }
        }
        if self.class_card.open && ctx.input_mut(|i| i.consume_key(Modifiers::NONE, Key::Escape)) {
            self.class_card.open = false;
        }
        if typing {
            return;
        }
        if ctx.input_mut(|i| i.consume_key(Modifiers::NONE, super::class_card::CARD_KEY)) {
            self.class_card.open = !self.class_card.open;
        }
        // What presentation clickers send. Presses are counted, as steps are below.
        for (key, forward) in [(Key::PageDown, true), (Key::PageUp, false)] {
            for _ in 0..ctx.input_mut(|i| i.count_and_consume_key(Modifiers::NONE, key)) {
                self.page(forward);
            }
        }
        if self.settings.presentation && ctx.input_mut(|i| i.consume_key(Modifiers::NONE, BLANK)) {
            self.deck.blank = !self.deck.blank;
        }
        if self.deck.blank && ctx.input_mut(|i| i.consume_key(Modifiers::NONE, Key::Escape)) {
            self.deck.blank = false;
        }
        if consume(&PRESENT_ALONE) {
            self.settings.presentation = !self.settings.presentation;
        }
        for (lesson, key) in LessonId::ALL.into_iter().zip(LESSON_KEYS) {
            if ctx.input_mut(|i| i.consume_key(Modifiers::NONE, key)) && self.offers(lesson) {
                self.current = lesson;
            }
        }
        // Every press counts: on a slow frame (a busy laptop, a software renderer) three
        // quick → arrive together and are three steps, not one.
        for key in STEP_KEYS {
            let arrow = matches!(key, Key::ArrowLeft | Key::ArrowRight);
            if canvas && arrow {
                continue;
            }
            for _ in 0..ctx.input_mut(|i| i.count_and_consume_key(Modifiers::NONE, key)) {
                self.lesson().step_key(key);
            }
        }
    }

    pub(super) fn shortcuts_ui(&mut self, ctx: &Context) {
        let mut open = self.show_shortcuts;
        egui::Window::new("Keyboard shortcuts")
            .open(&mut open)
            .collapsible(false)
            .show(ctx, |ui| {
                egui::Grid::new("shortcuts").striped(true).show(ui, |ui| {
                    let last = LessonId::ALL.len();
                    let (lesson_keys, lesson_what) = (
                        format!("{} … {last}, or 1 … {last}", lesson_key(0)),
                        format!("go to lesson 1 … {last}"),
                    );
                    let present_keys = "F5, or P";
                    let keys = [
                        ("Space", "play / pause"),
                        ("→", "step"),
                        ("←", "step back"),
                        ("Home", "reset"),
                        ("End", "run to the end"),
                        ("Ctrl+Z", "undo an edit (over the deck's panel, the deck's)"),
                        ("Ctrl+Shift+Z, Ctrl+Y", "redo"),
                        ("Ctrl + / − / 0", "UI zoom in / out / reset"),
                        (present_keys, "presentation mode"),
                        ("Ctrl+E", "export the canvas as PNG"),
                        ("Ctrl+Shift+C", "copy the canvas as a picture, for a slide"),
                        ("L", "show the link to the class, as a QR code"),
                        ("Page Down, Page Up", "the deck's next / previous slide"),
                        ("B", "presenting: blank the screen, and back"),
                        ("Ctrl+Q", "quit (the lessons are saved)"),
                        (lesson_keys.as_str(), lesson_what.as_str()),
                        ("Mouse wheel", "zoom the canvas"),
                        ("Drag", "move an endpoint, or pan the canvas"),
                        ("Tab", "reach the canvas (and every control)"),
                        (
                            "N, Shift+N",
                            "on the canvas: pick the next / previous handle",
                        ),
                        (
                            "Arrows, Shift+arrows",
                            "on the canvas: move the handle by 1 / 10",
                        ),
                        ("Esc", "leave the canvas: the arrows step again"),
                        ("F1", "this list"),
                    ];
                    for (key, what) in keys {
                        ui.strong(key);
                        ui.label(what);
                        ui.end_row();
                    }
                });
            });
        self.show_shortcuts = open;
    }
}
