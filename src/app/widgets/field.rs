//! Number fields, the one way the app takes a typed number.
//!
//! - Typing is applied on Enter or when the field loses focus, never per keystroke, so `123`
//!   is never applied as 1, then 12: a widget above the field that changes with the value
//!   cannot steal the rest of the keys.
//! - The value is shown by [`crate::num`] within its fixed width, and the field keeps its width
//!   while typing, so no value widens a panel; nor does a slider, whose track takes only the
//!   room its row has beside the value (down to 60 points).
//! - Text that is not a finite number in the field's range (`NaN`, `1e308`, letters, a pasted
//!   page) is refused: the value stays as it was and [`take_refusal`] gives a one-line notice,
//!   which goes once the field takes a value ([`answered`]). Dragging is clamped to the range.
//! - On a touch screen every field has − and + buttons beside it, a step each: a finger's drag
//!   is coarse, and a phone's keyboard in the app is text only.

use std::cell::RefCell;
use std::ops::RangeInclusive;

use egui::emath::Numeric;
use egui::{DragValue, Response, Slider, Ui, Widget};

use super::hint::{self, Hint};
use crate::num;

const REFUSAL: &str = "rasterlab-field-refusal";
const ACCEPTED: &str = "rasterlab-field-accepted";

/// The shortest slider track, in points, however narrow its row.
const MIN_TRACK: f32 = 60.0;

/// A typed number field over `value`, limited to `range`.
pub fn drag<N: Numeric>(value: &mut N, range: RangeInclusive<N>) -> Field<'_, N> {
    Field {
        value,
        range,
        speed: 0.05,
        step: None,
        decimals: 3,
        prefix: String::new(),
        suffix: String::new(),
        name: String::new(),
        slider: None,
    }
}

/// A slider over `value` with a typed number box, limited to `range`.
pub fn slider<N: Numeric>(value: &mut N, range: RangeInclusive<N>) -> Field<'_, N> {
    Field {
        slider: Some(SliderKind::Linear),
        ..drag(value, range)
    }
}

#[derive(Clone, Copy)]
enum SliderKind {
    Linear,
    /// Logarithmic, with the smallest positive value shown.
    Logarithmic(f64),
}

/// See [`drag`] and [`slider`].
#[must_use = "add it with ui.add"]
pub struct Field<'a, N: Numeric> {
    value: &'a mut N,
    range: RangeInclusive<N>,
    speed: f64,
    step: Option<f64>,
    decimals: usize,
    prefix: String,
    suffix: String,
    name: String,
    slider: Option<SliderKind>,
}

impl<N: Numeric> Field<'_, N> {
    /// Change per point dragged.
    pub fn speed(mut self, speed: f64) -> Self {
        self.speed = speed;
        self
    }

    /// Change per tap of − or +; by default a round number near ten points' drag.
    pub fn step(mut self, step: f64) -> Self {
        self.step = Some(step);
        self
    }

    /// Most decimals shown (trailing zeros dropped).
    pub fn decimals(mut self, decimals: usize) -> Self {
        self.decimals = decimals;
        self
    }

    /// Text before the value, which also names the field in a refusal.
    pub fn prefix(mut self, prefix: impl Into<String>) -> Self {
        self.prefix = prefix.into();
        self
    }

    /// Text after the value (a unit).
    pub fn suffix(mut self, suffix: impl Into<String>) -> Self {
        self.suffix = suffix.into();
        self
    }

    /// The field's name in a refusal, when the prefix does not say it (`tx`, `light 0 k_c`).
    pub fn name(mut self, name: impl Into<String>) -> Self {
        self.name = name.into();
        self
    }

    /// A logarithmic slider whose lowest positive value is `smallest`.
    pub fn logarithmic(mut self, smallest: f64) -> Self {
        self.slider = Some(SliderKind::Logarithmic(smallest));
        self
    }
}

impl<N: Numeric> Widget for Field<'_, N> {
    fn ui(mut self, ui: &mut Ui) -> Response {
        if !hint::touch(ui.ctx()) {
            return self.value_ui(ui);
        }
        let (low, high) = (self.range.start().to_f64(), self.range.end().to_f64());
        let step = self.step.unwrap_or_else(|| round_step(self.speed * 10.0));
        let step = if N::INTEGRAL {
            step.round().max(1.0)
        } else {
            step
        };
        ui.horizontal(|ui| {
            let minus = ui.button("−").hint(format!("− {}", num::exact(step)));
            let mut response = self.value_ui(ui);
            let plus = ui.button("+").hint(format!("+ {}", num::exact(step)));
            let up = match (minus.clicked(), plus.clicked()) {
                (true, false) => false,
                (false, true) => true,
                _ => return response,
            };
            let next = stepped(self.value.to_f64(), step, up).clamp(low, high);
            if next != self.value.to_f64() {
                *self.value = N::from_f64(next);
                response.mark_changed();
            }
            response
        })
        .inner
    }
}

/// The next multiple of `step` above `x` (or below it), so that taps land on round values.
fn stepped(x: f64, step: f64, up: bool) -> f64 {
    // Within a millionth of a step, `x` is on a multiple already.
    let k = x / step;
    let k = if up {
        (k + 1e-6).floor() + 1.0
    } else {
        (k - 1e-6).ceil() - 1.0
    };
    // k / 10 is the nearest double to a tenth of k; k × 0.1 often is not.
    let inverse = (1.0 / step).round();
    if step < 1.0 && (inverse * step - 1.0).abs() < 1e-9 {
        k / inverse
    } else {
        k * step
    }
}

/// The number of 1, 2, 5, 10, 20, 50, … × 10ⁿ nearest to `x` from above.
fn round_step(x: f64) -> f64 {
    let scale = 10f64.powf(x.log10().floor());
    [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|m| m * scale)
        .find(|s| *s >= x * (1.0 - 1e-9))
        .unwrap_or(10.0 * scale)
}

impl<N: Numeric> Field<'_, N> {
    /// The value box or slider alone.
    fn value_ui(&mut self, ui: &mut Ui) -> Response {
        let (low, high) = (self.range.start().to_f64(), self.range.end().to_f64());
        let decimals = if N::INTEGRAL { 0 } else { self.decimals };
        let before = self.value.to_f64();
        let refused = RefCell::new(None);
        let parser = |text: &str| match read(text, low, high, N::INTEGRAL) {
            Ok(x) => Some(x),
            Err(why) => {
                *refused.borrow_mut() = Some(why);
                None
            }
        };
        let formatter = |x: f64, _: RangeInclusive<usize>| num::fixed(x, decimals);
        let response = match self.slider {
            None => DragValue::new(&mut *self.value)
                .range(self.range.clone())
                .speed(self.speed)
                .prefix(self.prefix.clone())
                .suffix(self.suffix.clone())
                .update_while_editing(false)
                .clip_text(true)
                .custom_formatter(formatter)
                .custom_parser(parser)
                .ui(ui),
            Some(kind) => {
                // The track takes the room the row has beside the value box, up to the width
                // asked for: a slider wider than its row would widen the panel's layout, and
                // every label after it would run past the panel's edge.
                let asked = ui.spacing().slider_width;
                let room = ui.available_size_before_wrap().x
                    - 2.0 * ui.spacing().interact_size.x
                    - ui.spacing().item_spacing.x;
                ui.spacing_mut().slider_width = asked.min(room).max(MIN_TRACK);
                let slider = Slider::new(&mut *self.value, self.range.clone())
                    .prefix(self.prefix.clone())
                    .suffix(self.suffix.clone())
                    .update_while_editing(false)
                    .custom_formatter(formatter)
                    .custom_parser(parser);
                let response = match kind {
                    SliderKind::Linear => slider,
                    SliderKind::Logarithmic(smallest) => {
                        slider.logarithmic(true).smallest_positive(smallest)
                    }
                }
                .ui(ui);
                ui.spacing_mut().slider_width = asked;
                response
            }
        };
        // The shown text is rounded to fit; the hover gives the value itself.
        let response = response.hint(format!("= {}", num::exact(before)));
        let name = || {
            let name = if self.name.is_empty() {
                self.prefix.trim().trim_end_matches('=').trim().to_owned()
            } else {
                self.name.clone()
            };
            if name.is_empty() {
                "the field".to_owned()
            } else {
                name
            }
        };
        if let Some(why) = refused.into_inner() {
            let message = format!("{}: {why}; kept {}", name(), num::fixed(before, decimals));
            ui.ctx()
                .data_mut(|d| d.insert_temp(egui::Id::unique(REFUSAL), message));
        } else if response.changed() {
            // A value the field took answers its earlier refusal.
            ui.ctx()
                .data_mut(|d| d.insert_temp(egui::Id::unique(ACCEPTED), name()));
        }
        response
    }
}

/// The last refusal of any field since the previous call, for the app's notice line.
pub fn take_refusal(ctx: &egui::Context) -> Option<String> {
    ctx.data_mut(|d| d.remove_temp::<String>(egui::Id::unique(REFUSAL)))
}

/// Whether `notice` is the refusal of a field that took a value since the previous call (call
/// once a frame, notice or not): then the notice has been answered and can go.
pub fn answered(ctx: &egui::Context, notice: Option<&str>) -> bool {
    let accepted = ctx.data_mut(|d| d.remove_temp::<String>(egui::Id::unique(ACCEPTED)));
    accepted
        .zip(notice)
        .is_some_and(|(name, notice)| notice.starts_with(&format!("{name}: ")))
}

/// `text` as a number from `low` to `high` (a whole one if `integral`), or why not.
fn read(text: &str, low: f64, high: f64, integral: bool) -> Result<f64, String> {
    let cleaned: String = text
        .chars()
        .filter(|c| !c.is_whitespace())
        .map(|c| if c == '−' { '-' } else { c })
        .collect();
    let x = num::parse(&cleaned)?;
    if integral && x.fract() != 0.0 {
        return Err(format!("{} is not a whole number", num::quote(&cleaned)));
    }
    if !(low..=high).contains(&x) {
        return Err(format!(
            "{} is outside {} to {}",
            num::quote(&cleaned),
            num::general(low, 6),
            num::general(high, 6)
        ));
    }
    Ok(x)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_touch_screen_gives_every_field_minus_and_plus() {
        use egui_kittest::Harness;
        use egui_kittest::kittest::Queryable;
        let mut harness = Harness::builder()
            .with_context_setup(crate::app::setup_context)
            .build_ui_state(
                |ui, x: &mut f64| {
                    ui.add(drag(x, -1.0..=1.0).prefix("x = "));
                },
                0.9,
            );
        assert!(harness.query_by_label("+").is_none(), "a mouse gets none");
        super::super::hint::tests::touched(&mut harness);
        harness.get_by_label("+").click();
        harness.run();
        assert_eq!(*harness.state(), 1.0, "+ stops at the range's end");
        harness.get_by_label("−").click();
        harness.run();
        harness.get_by_label("−").click();
        harness.run();
        assert_eq!(*harness.state(), 0.0);
    }

    #[test]
    fn taps_land_on_round_multiples_of_the_step() {
        assert_eq!(stepped(0.2, 0.1, true), 0.3);
        assert_eq!(stepped(0.33, 0.1, true), 0.4);
        assert_eq!(stepped(0.33, 0.1, false), 0.3);
        assert_eq!(stepped(-3.0, 1.0, false), -4.0);
        assert_eq!(stepped(45.0, 15.0, true), 60.0);
        assert_eq!(round_step(0.5), 0.5);
        assert_eq!(round_step(0.1), 0.1);
        assert_eq!(round_step(0.2), 0.2);
        assert_eq!(round_step(3.0), 5.0);
        assert_eq!(round_step(10.0), 10.0);
    }

    #[test]
    fn typed_text_is_read_within_the_range_or_refused_with_why() {
        assert_eq!(read(" −2.5 ", -10.0, 10.0, false), Ok(-2.5));
        assert_eq!(read("7", 0.0, 10.0, true), Ok(7.0));
        assert_eq!(
            read("2.5", 0.0, 10.0, true),
            Err("'2.5' is not a whole number".to_owned())
        );
        assert_eq!(
            read("1e308", -1e6, 1e6, false),
            Err("'1e308' is outside -1000000 to 1000000".to_owned())
        );
        assert_eq!(
            read("NaN", 0.0, 1.0, false),
            Err("'NaN' is not a number".to_owned())
        );
    }
}
