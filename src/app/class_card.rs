//! View → Show link to the class: the link of what is shown (the setup, or the deck being
//! presented) as a QR code a room of phones can scan from the back of a hall, the link in large
//! text, and Copy link. The code's modules come from the core ([`crate::link::qr`]); this
//! module draws them, dark on white in either theme, on whole pixels so that they stay sharp.

use egui::{Color32, Context, Rect, RichText, Vec2};

use super::widgets::hint::Hint;
use crate::link::Link;
use crate::link::qr::{ClassCode, QUIET_ZONE, QrMatrix};

/// The card's key, alone while no field is being typed in (Esc also closes it).
pub const CARD_KEY: egui::Key = egui::Key::L;

/// What the card shows: made when its text changes, not every frame.
#[derive(Clone, Debug, PartialEq)]
pub struct Card {
    /// The code, or why there is none (a link past any QR code's size).
    pub code: Result<ClassCode, String>,
    /// What the code opens: "this setup", "this deck".
    pub what: String,
    /// A line on the code's form: the shorter link, the slide alone, a desktop-only address.
    pub remarks: Vec<String>,
}

impl Card {
    /// The card of `link` at the address `base`; with `deck` (a deck's fragment), of the deck
    /// when its code reads at a distance, else of the slide shown.
    pub fn make(base: &str, link: &Link, deck: Option<&str>) -> Card {
        let mut remarks = Vec::new();
        let mut what = "this setup";
        let deck_code = deck.and_then(|fragment| {
            let text = format!("{base}{fragment}");
            let matrix = QrMatrix::of(&text).ok();
            match matrix.filter(QrMatrix::readable_at_a_distance) {
                Some(matrix) => Some(ClassCode {
                    text,
                    matrix,
                    shortened: false,
                }),
                None => {
                    remarks.push(
                        "The deck's link is too long for a code read from the back of the hall: \
                         this code opens this slide alone."
                            .to_owned(),
                    );
                    None
                }
            }
        });
        let code = match deck_code {
            Some(code) => {
                what = "this deck";
                Ok(code)
            }
            None => ClassCode::of(base, link),
        };
        if code.as_ref().is_ok_and(|c| c.shortened) {
            remarks.push(
                "The code holds the link's short form: the same setup, fewer characters."
                    .to_owned(),
            );
        }
        if code
            .as_ref()
            .is_ok_and(|c| !c.matrix.readable_at_a_distance())
        {
            remarks
                .push("This code is dense: it may not scan from the back of the hall.".to_owned());
        }
        if !(base.starts_with("https://") || base.starts_with("http://")) {
            remarks.push(
                "Phones need the web version: set Edit → Link address to its address.".to_owned(),
            );
        }
        Card {
            code,
            what: what.to_owned(),
            remarks,
        }
    }
}

/// The card's state in the app: whether it is open, and the card last made with the text it was
/// made from.
#[derive(Default)]
pub struct CardState {
    /// Whether the card is shown.
    pub open: bool,
    made: Option<(String, Card)>,
}

impl CardState {
    /// The card for `key` (the text every part of the card depends on), made by `make` only
    /// when `key` differs from the last one.
    pub fn card(&mut self, key: String, make: impl FnOnce() -> Card) -> &Card {
        if self.made.as_ref().is_some_and(|(k, _)| *k != key) {
            self.made = None;
        }
        &self.made.get_or_insert_with(|| (key, make())).1
    }
}

/// What a click on the card asked for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Action {
    /// Copy the code's text.
    Copy,
    /// Put the card away.
    Close,
}

/// Draws `card` over the whole window.
pub fn card_ui(ctx: &Context, card: &Card) -> Option<Action> {
    let screen = ctx.content_rect();
    let mut action = None;
    egui::Area::new(egui::Id::unique("class card"))
        .order(egui::Order::Foreground)
        .fixed_pos(screen.min)
        .show(ctx, |ui| {
            ui.set_min_size(screen.size());
            ui.painter()
                .rect_filled(screen, 0.0, ui.visuals().panel_fill);
            ui.vertical_centered(|ui| {
                ui.add_space(12.0);
                ui.label(RichText::new(format!("Scan to open {}", card.what)).size(28.0));
                // Room under the code for the link, two remarks and the buttons.
                let below = 110.0 + 24.0 * card.remarks.len() as f32;
                let side = (screen.width() - 48.0)
                    .min(screen.height() - below - 60.0)
                    .max(120.0);
                match &card.code {
                    Ok(code) => {
                        let (rect, _) =
                            ui.allocate_exact_size(Vec2::splat(side), egui::Sense::hover());
                        paint_code(ui, rect, &code.matrix);
                        ui.add_space(8.0);
                        ui.add(
                            egui::Label::new(RichText::new(&code.text).monospace().size(20.0))
                                .wrap(),
                        );
                    }
                    Err(why) => {
                        ui.add_space(side / 3.0);
                        ui.colored_label(ui.visuals().error_fg_color, why);
                    }
                }
                for remark in &card.remarks {
                    ui.label(RichText::new(remark).weak());
                }
                ui.add_space(8.0);
                ui.horizontal(|ui| {
                    // Centred: the row is as wide as its two buttons.
                    let width = 260.0f32.min(ui.available_width());
                    ui.add_space(((ui.available_width() - width) / 2.0).max(0.0));
                    if ui
                        .add_enabled(card.code.is_ok(), egui::Button::new("Copy link"))
                        .clicked()
                    {
                        action = Some(Action::Copy);
                    }
                    if ui
                        .button("Close  (L, Esc)")
                        .hint("Back to the lesson")
                        .clicked()
                    {
                        action = Some(Action::Close);
                    }
                });
            });
        });
    action
}

impl super::RasterlabApp {
    /// The class card, while it is open.
    pub(super) fn class_card_ui(&mut self, ctx: &Context) {
        if !self.class_card.open {
            return;
        }
        let link = self.link();
        let base = self.page.base(&self.settings.link_base);
        // While a deck is presented, the card opens the deck.
        let deck = self.deck.presenting().map(|_| self.deck.deck.link());
        let key = format!("{base}{}{}", link.fragment(), deck.as_deref().unwrap_or(""));
        let card = self
            .class_card
            .card(key, || Card::make(&base, &link, deck.as_deref()));
        match card_ui(ctx, card) {
            Some(Action::Copy) => {
                if let Ok(code) = &card.code {
                    ctx.copy_text(code.text.clone());
                    self.notice = Some(format!("Copied: {}", code.text));
                }
            }
            Some(Action::Close) => self.class_card.open = false,
            None => {}
        }
    }
}

/// The code's modules in `rect`, with their quiet zone, as large as fit on whole pixels.
fn paint_code(ui: &egui::Ui, rect: Rect, matrix: &QrMatrix) {
    let per_point = ui.ctx().pixels_per_point();
    let modules = matrix.width() + 2 * QUIET_ZONE;
    let module_px = ((rect.width() * per_point) / modules as f32)
        .floor()
        .max(1.0);
    let module = module_px / per_point;
    let side = module * modules as f32;
    // Snapped to the pixel grid, so that every module edge falls on a pixel edge.
    let origin = ((rect.center() - Vec2::splat(side / 2.0)) * per_point).round() / per_point;
    let painter = ui.painter();
    painter.rect_filled(
        Rect::from_min_size(origin, Vec2::splat(side)),
        0.0,
        Color32::WHITE,
    );
    for y in 0..matrix.width() {
        // Runs of dark modules in a row, one rectangle each.
        let mut x = 0;
        while x < matrix.width() {
            if !matrix.dark(x, y) {
                x += 1;
                continue;
            }
            let start = x;
            while x < matrix.width() && matrix.dark(x, y) {
                x += 1;
            }
            let min = origin
                + Vec2::new(
                    (start + QUIET_ZONE) as f32 * module,
                    (y + QUIET_ZONE) as f32 * module,
                );
            let size = Vec2::new((x - start) as f32 * module, module);
            painter.rect_filled(Rect::from_min_size(min, size), 0.0, Color32::BLACK);
        }
    }
}
