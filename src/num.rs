//! Every number the app and the CLI show, written by one set of rules, so that the same value
//! reads the same everywhere and no value can widen a panel: whatever `x` is, the shown text
//! has at most [`MAX_WIDTH`] characters. Past that range (1e308, 1e-300) the text switches to
//! scientific notation with four significant digits; [`exact`] gives the full value (for a
//! tooltip, a link or a file).
//!
//! The forms:
//! - [`fixed`]: up to `decimals` places, trailing zeros dropped (`0.25`, `3`, `-1.5`): inputs,
//!   coordinates, matrix entries.
//! - [`general`]: as `fixed`, but tiny non-zero values in scientific notation (`1e-9`).
//! - [`kept`]: exactly `decimals` places (`0.250`): results whose last digit states the
//!   precision.
//! - [`sig`]: `digits` significant digits (`4170`, `0.0123`, `1.23e7`): measured values.
//! - [`ns`]: nanoseconds for the timing tables.
//! - [`exact`]: the shortest text that reads back bit for bit.
//! - [`count`]: a whole count with its digits grouped (`61,438`).
//!
//! None of them writes `-0`; NaN and the infinities are written `NaN`, `∞`, `-∞`.

/// The widest text any form but [`exact`] returns, in characters (`-1.235e-308` is 11).
pub const MAX_WIDTH: usize = 12;

/// Significant digits of the scientific form.
const SCIENTIFIC_DIGITS: usize = 4;

/// Up to `decimals` places (at most 15), trailing zeros and a trailing point dropped.
pub fn fixed(x: f64, decimals: usize) -> String {
    plain(x, decimals.min(15), true)
}

/// Exactly `decimals` places (at most 15).
pub fn kept(x: f64, decimals: usize) -> String {
    plain(x, decimals.min(15), false)
}

/// As [`fixed`], but a non-zero value too small to show in `decimals` places goes scientific
/// (`1e-9`, not `0`): for tools where the user asked about tiny values.
pub fn general(x: f64, decimals: usize) -> String {
    let decimals = decimals.min(15);
    if x != 0.0 && x.abs() < 0.5 * 10f64.powi(-(decimals as i32)) {
        scientific(x, SCIENTIFIC_DIGITS)
    } else {
        fixed(x, decimals)
    }
}

/// `digits` significant digits (1 to 15): integers below 10⁶ whole, small and large values in
/// scientific notation past 10⁻³ and 10⁶.
pub fn sig(x: f64, digits: usize) -> String {
    let digits = digits.clamp(1, 15);
    if !x.is_finite() || x == 0.0 {
        return plain(x, 0, true);
    }
    let a = x.abs();
    if !(1e-3..1e6).contains(&a) {
        return scientific(x, digits.min(SCIENTIFIC_DIGITS));
    }
    if x.fract() == 0.0 {
        // A count (an error metric's pixels) or another whole number: no ".0" to misread.
        return plain(x, 0, false);
    }
    let magnitude = a.log10().floor() as i64;
    let decimals = (digits as i64 - 1 - magnitude).max(0) as usize;
    plain(x, decimals, false)
}

/// Nanoseconds: three or four significant digits (`12.30`, `417.0`, `4170`, `1.234e6`).
pub fn ns(x: f64) -> String {
    let a = x.abs();
    if !x.is_finite() {
        plain(x, 0, true)
    } else if a >= 1e6 {
        scientific(x, SCIENTIFIC_DIGITS)
    } else if a >= 1000.0 {
        plain(x, 0, false)
    } else if a >= 100.0 {
        plain(x, 1, false)
    } else {
        plain(x, 2, false)
    }
}

/// `n` with a comma between each group of three digits: `61,438`. A count is a `u64`, so at
/// most 26 characters: counts are shown whole, as the numbers a user compares.
pub fn count(n: u64) -> String {
    let digits = n.to_string();
    let mut out = String::with_capacity(digits.len() + digits.len() / 3);
    for (i, d) in digits.chars().enumerate() {
        if i > 0 && (digits.len() - i).is_multiple_of(3) {
            out.push(',');
        }
        out.push(d);
    }
    out
}

/// A decimal text that reads back as `x` bit for bit, as short as is readable: the exponent
/// form for non-zero values below 10⁻⁴ (`1e-9`), otherwise Rust's plain form (`0.25`, `6000`)
/// up to 12 characters, and past that the shorter of the two. Unlike the other forms it keeps
/// `-0`, since it must read back exactly.
pub fn exact(x: f64) -> String {
    let plain = format!("{x}");
    let exp = format!("{x:e}");
    let tiny = x != 0.0 && x.abs() < 1e-4;
    if !tiny && (plain.len() <= 12 || plain.len() <= exp.len()) {
        plain
    } else {
        exp
    }
}

/// A finite `f64` in decimal, the one reader of typed and linked numbers: NaN, infinities and
/// numbers too large for `f64` are refused, with the text (shortened to [`quote`]) in the message.
pub fn parse(text: &str) -> Result<f64, String> {
    let is_decimal = !text.is_empty()
        && text
            .bytes()
            .all(|b| b.is_ascii_digit() || matches!(b, b'-' | b'+' | b'.' | b'e' | b'E'));
    match text.parse::<f64>() {
        Ok(x) if is_decimal && x.is_finite() => Ok(x),
        Ok(_) if is_decimal => Err(format!("{} is too large", quote(text))),
        _ => Err(format!("{} is not a number", quote(text))),
    }
}

/// Longest quoted text in a message, in characters.
const QUOTE_CHARS: usize = 20;

/// `text` in quotes for a one-line message, cut to its first 20 characters and `…`, so that a
/// pasted megabyte cannot grow a message.
pub fn quote(text: &str) -> String {
    let mut chars = text.chars();
    let head: String = chars.by_ref().take(QUOTE_CHARS).collect();
    let more = if chars.next().is_some() { "…" } else { "" };
    format!("'{head}{more}'")
}

/// `x` to `decimals` places, or in scientific notation when that would be wider than
/// [`MAX_WIDTH`].
fn plain(x: f64, decimals: usize, trim: bool) -> String {
    if x.is_nan() {
        return "NaN".to_owned();
    }
    if x.is_infinite() {
        return if x > 0.0 { "∞" } else { "-∞" }.to_owned();
    }
    if x.abs() >= 1e15 {
        return scientific(x, SCIENTIFIC_DIGITS);
    }
    let mut text = format!("{:.*}", decimals, x + 0.0);
    if trim && text.contains('.') {
        text.truncate(text.trim_end_matches('0').trim_end_matches('.').len());
    }
    if text.starts_with('-') && text[1..].bytes().all(|b| b == b'0' || b == b'.') {
        text.remove(0);
    }
    if text.chars().count() > MAX_WIDTH {
        // Lose the decimals a field of MAX_WIDTH cannot hold, then go scientific.
        let whole = format!("{:.0}", x).len();
        return if whole + 1 < MAX_WIDTH && decimals > 0 {
            plain(x, (MAX_WIDTH - whole - 1).min(decimals - 1), trim)
        } else if whole <= MAX_WIDTH {
            plain(x, 0, trim)
        } else {
            scientific(x, SCIENTIFIC_DIGITS)
        };
    }
    text
}

/// `x` as `m.mmm e±k` with `digits` significant digits, trailing zeros of `m` dropped.
fn scientific(x: f64, digits: usize) -> String {
    let text = format!("{:.*e}", digits.saturating_sub(1), x);
    let (mantissa, exponent) = text.split_once('e').unwrap_or((&text, "0"));
    let mantissa = if mantissa.contains('.') {
        mantissa.trim_end_matches('0').trim_end_matches('.')
    } else {
        mantissa
    };
    format!("{mantissa}e{exponent}")
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn counts_are_grouped_by_thousands() {
        let cases = [(0, "0"), (999, "999"), (1000, "1,000"), (61_438, "61,438")];
        for (n, text) in cases.into_iter().chain([(1_234_567, "1,234,567")]) {
            assert_eq!(count(n), text);
        }
        assert_eq!(count(u64::MAX), "18,446,744,073,709,551,615");
    }

    #[test]
    fn the_forms() {
        assert_eq!(fixed(0.25, 3), "0.25");
        assert_eq!(fixed(3.0, 3), "3");
        assert_eq!(fixed(-0.0001, 3), "0");
        assert_eq!(fixed(1e308, 3), "1e308");
        assert_eq!(fixed(-1.23456e-300, 6), "0");
        assert_eq!(general(1e-9, 6), "1e-9");
        assert_eq!(general(-2.5e-5, 4), "-2.5e-5");
        assert_eq!(general(1e-4, 4), "0.0001");
        assert_eq!(kept(0.25, 3), "0.250");
        assert_eq!(kept(-0.0, 3), "0.000");
        assert_eq!(sig(4170.4, 3), "4170");
        assert_eq!(sig(300.0, 4), "300");
        assert_eq!(sig(2.0, 4), "2");
        assert_eq!(sig(0.012345, 3), "0.0123");
        assert_eq!(sig(12_345_678.0, 3), "1.23e7");
        assert_eq!(sig(1.5e-9, 4), "1.5e-9");
        assert_eq!(ns(12.3), "12.30");
        assert_eq!(ns(4170.4), "4170");
        assert_eq!(ns(1_234_567.0), "1.235e6");
        assert_eq!(fixed(f64::NAN, 2), "NaN");
        assert_eq!(sig(f64::NEG_INFINITY, 2), "-∞");
        assert_eq!(exact(1e-300), "1e-300");
        assert_eq!(exact(0.1), "0.1");
    }

    #[test]
    fn typed_text_is_read_or_refused_in_one_short_line() {
        assert_eq!(parse("1e-3"), Ok(0.001));
        assert_eq!(parse("NaN"), Err("'NaN' is not a number".to_owned()));
        assert_eq!(parse("1e999"), Err("'1e999' is too large".to_owned()));
        let pasted = "9".repeat(100_000);
        let message = parse(&pasted).expect_err("too large");
        assert!(message.chars().count() < 50, "{message}");
    }

    #[test]
    fn wide_values_lose_decimals_before_they_go_scientific() {
        assert_eq!(fixed(123_456.123_456, 6), "123456.12346");
        assert_eq!(kept(-99_999_999.5, 3), "-99999999.5");
        assert_eq!(fixed(123_456_789_012.0, 3), "123456789012");
        assert_eq!(fixed(-123_456_789_012.0, 3), "-1.235e11");
    }

    proptest! {
        #[test]
        fn no_form_is_wider_than_max_width(bits in any::<u64>(), d in 0usize..20) {
            let x = f64::from_bits(bits);
            for text in [fixed(x, d), general(x, d), kept(x, d), sig(x, d), ns(x)] {
                prop_assert!(text.chars().count() <= MAX_WIDTH, "{x:e} as {text}");
                prop_assert_ne!(text.as_str(), "-0");
            }
        }

        #[test]
        fn exact_reads_back(bits in any::<u64>()) {
            let x = f64::from_bits(bits);
            prop_assume!(x.is_finite());
            prop_assert_eq!(exact(x).parse::<f64>().expect("a number").to_bits(), x.to_bits());
        }

        #[test]
        fn fixed_is_the_value_to_its_places(x in -1e5f64..1e5, d in 0usize..6) {
            let back: f64 = fixed(x, d).parse().expect("a number");
            prop_assert!((back - x).abs() <= 0.5 * 10f64.powi(-(d as i32)) * (1.0 + 1e-9));
        }
    }
}
