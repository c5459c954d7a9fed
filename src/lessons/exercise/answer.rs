//! Reading a typed answer: tolerant of how people write (`E`, `e`, `east`; `−` or `-`; `0.25`,
//! `-35/4`; `3, 4` or `(3 4)`), strict about what it accepts. Every reader is bounded: a line
//! longer than [`MAX_ANSWER_CHARS`] is refused before it is looked at, and NaN, infinities and
//! numbers past `f64` are refused by [`crate::num::parse`], so no text makes a check panic.

/// The longest answer read, in characters; longer text is refused unread.
pub const MAX_ANSWER_CHARS: usize = 80;

/// `text` trimmed, with the typographic minus and the multiplication signs people paste
/// replaced by ASCII, or a refusal when it is empty or too long.
fn cleaned(text: &str) -> Result<String, String> {
    if text.chars().count() > MAX_ANSWER_CHARS {
        return Err(format!(
            "the answer is longer than {MAX_ANSWER_CHARS} characters"
        ));
    }
    let text = text.trim().replace(['−', '–'], "-");
    if text.is_empty() {
        return Err("the answer is empty".to_owned());
    }
    Ok(text)
}

/// One number: a decimal (`-8.75`, `1e-3`) or a fraction of two decimals (`-35/4`).
pub fn number(text: &str) -> Result<f64, String> {
    let text = cleaned(text)?;
    let text = text.replace(' ', "");
    match text.split_once('/') {
        Some((num, den)) => {
            let (num, den) = (crate::num::parse(num)?, crate::num::parse(den)?);
            if den == 0.0 {
                return Err(format!("{} divides by zero", crate::num::quote(&text)));
            }
            let x = num / den;
            if x.is_finite() {
                Ok(x)
            } else {
                Err(format!("{} is too large", crate::num::quote(&text)))
            }
        }
        None => crate::num::parse(&text),
    }
}

/// Exactly `count` numbers, separated by commas, semicolons or spaces, optionally in
/// parentheses: `3, 4`, `(3 4)`, `-1/2; 7`.
pub fn numbers(text: &str, count: usize) -> Result<Vec<f64>, String> {
    let text = cleaned(text)?;
    let inner = text
        .strip_prefix('(')
        .and_then(|t| t.strip_suffix(')'))
        .unwrap_or(&text);
    let parts: Vec<&str> = inner
        .split([',', ';', ' ', '\t'])
        .filter(|p| !p.is_empty())
        .collect();
    if parts.len() != count {
        return Err(format!(
            "{} numbers were expected, not {}",
            count,
            parts.len()
        ));
    }
    parts.into_iter().map(number).collect()
}

/// The index of the option `text` names, case-insensitively, with the compass directions also
/// accepted in words (`east`, `north-east`, `South East`).
pub fn choice(text: &str, options: &[String]) -> Result<usize, String> {
    let text = cleaned(text)?;
    let key = folded(&text);
    options
        .iter()
        .position(|option| folded(option) == key)
        .ok_or_else(|| {
            format!(
                "{} is not one of {}",
                crate::num::quote(&text),
                options.join(", ")
            )
        })
}

/// The labels of `n` items (at most 26): `A`, `B`, ….
pub fn letters(n: usize) -> Vec<String> {
    (b'A'..=b'Z')
        .take(n)
        .map(|b| char::from(b).to_string())
        .collect()
}

/// An ordering of `n` items labelled by [`letters`], each once: `B, A, C`, `b a c` or `BAC`.
pub fn order(text: &str, n: usize) -> Result<Vec<usize>, String> {
    let text = cleaned(text)?;
    let labels = letters(n);
    let order: Vec<usize> = text
        .chars()
        .filter(|c| !matches!(c, ' ' | ',' | ';' | '<' | '-' | '>'))
        .map(|c| {
            labels
                .iter()
                .position(|l| l.eq_ignore_ascii_case(&c.to_string()))
                .ok_or_else(|| {
                    format!(
                        "{} is not one of {}",
                        crate::num::quote(&c.to_string()),
                        labels.join(", ")
                    )
                })
        })
        .collect::<Result<_, _>>()?;
    let mut seen = order.clone();
    seen.sort_unstable();
    if seen != (0..n).collect::<Vec<_>>() {
        return Err(format!("give each of {} once", labels.join(", ")));
    }
    Ok(order)
}

/// Lower case without spaces, hyphens or underscores, compass words shortened to letters.
fn folded(text: &str) -> String {
    let squeezed: String = text
        .to_lowercase()
        .chars()
        .filter(|c| !matches!(c, ' ' | '-' | '_' | '·' | '*' | '.' | ',' | '+'))
        .collect();
    squeezed
        .replace("north", "n")
        .replace("south", "s")
        .replace("east", "e")
        .replace("west", "w")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_read_as_people_write_them() {
        assert_eq!(number("−8.75"), Ok(-8.75));
        assert_eq!(number(" -35/4 "), Ok(-8.75));
        assert_eq!(number("3"), Ok(3.0));
        assert_eq!(numbers("(3, -4)", 2), Ok(vec![3.0, -4.0]));
        assert_eq!(numbers("1/2 ; 7", 2), Ok(vec![0.5, 7.0]));
    }

    #[test]
    fn hostile_numbers_are_refused() {
        for text in [
            "NaN",
            "inf",
            "1e309",
            "1/0",
            "1e308/1e-308",
            "",
            "   ",
            "2^31",
            "0x10",
            "1/2/3",
        ] {
            assert!(number(text).is_err(), "{text}");
        }
        assert!(number(&"9".repeat(MAX_ANSWER_CHARS + 1)).is_err());
        assert!(numbers("1, 2, 3", 2).is_err());
    }

    #[test]
    fn orders_are_permutations_of_the_letters() {
        assert_eq!(order("B, a, C", 3), Ok(vec![1, 0, 2]));
        assert_eq!(order("cab", 3), Ok(vec![2, 0, 1]));
        assert_eq!(order("C < A < B", 3), Ok(vec![2, 0, 1]));
        for text in ["A, B", "A, A, B", "A, B, D", "A, B, C, C", ""] {
            assert!(order(text, 3).is_err(), "{text}");
        }
    }

    #[test]
    fn choices_accept_letters_and_words() {
        let options = ["E".to_owned(), "NE".to_owned()];
        for (text, index) in [("e", 0), ("East", 0), ("north-east", 1), (" NE ", 1)] {
            assert_eq!(choice(text, &options), Ok(index), "{text}");
        }
        assert!(choice("SE", &options).is_err());
        assert!(choice("", &options).is_err());
    }
}
