//! The text of a link's fields: numbers written so they read back bit for bit, and a reader that
//! takes fields one by one, keeping the base value and noting the reason for every field it
//! could not take.

/// A number written so that it reads back bit for bit ([`crate::num::exact`]).
pub fn number(x: f64) -> String {
    crate::num::exact(x)
}

/// Numbers joined by commas: `1,2.5,-3`.
pub fn numbers(xs: &[f64]) -> String {
    xs.iter().map(|&x| number(x)).collect::<Vec<_>>().join(",")
}

pub use crate::num::parse as parse_number;

/// Exactly `N` comma-separated finite numbers.
pub fn parse_numbers<const N: usize>(text: &str) -> Result<[f64; N], String> {
    let values = parse_list(text)?;
    values
        .try_into()
        .map_err(|v: Vec<f64>| format!("{} numbers where {N} belong", v.len()))
}

/// Any count of comma-separated finite numbers.
pub fn parse_list(text: &str) -> Result<Vec<f64>, String> {
    text.split(',').map(parse_number).collect()
}

/// A 32-bit integer.
pub fn parse_i32(text: &str) -> Result<i32, String> {
    text.parse()
        .map_err(|_| format!("'{text}' is not a 32-bit integer"))
}

/// Two 32-bit integers, `x,y`.
pub fn parse_i32_pair(text: &str) -> Result<glam::IVec2, String> {
    match text.split_once(',') {
        Some((x, y)) => Ok(glam::IVec2::new(parse_i32(x)?, parse_i32(y)?)),
        None => Err(format!("'{text}' is not two integers x,y")),
    }
}

/// A count or position, `0` to `u64::MAX`.
pub fn parse_u64(text: &str) -> Result<u64, String> {
    text.parse()
        .map_err(|_| format!("'{text}' is not a whole number"))
}

/// `on` or `off`.
pub fn parse_flag(text: &str) -> Result<bool, String> {
    match text {
        "on" => Ok(true),
        "off" => Ok(false),
        _ => Err(format!("'{text}' is neither on nor off")),
    }
}

/// How a flag is written.
pub fn flag(on: bool) -> &'static str {
    if on { "on" } else { "off" }
}

/// One of the names `names` lists, as `(name, value)` pairs.
pub fn parse_name<T: Copy>(text: &str, names: &[(&str, T)]) -> Result<T, String> {
    names
        .iter()
        .find(|(name, _)| *name == text)
        .map(|&(_, value)| value)
        .ok_or_else(|| {
            let known: Vec<&str> = names.iter().map(|(name, _)| *name).collect();
            format!("'{text}' is not one of {}", known.join(", "))
        })
}

/// The name `value` has in `names`.
pub fn name_of<T: PartialEq>(value: &T, names: &[(&'static str, T)]) -> &'static str {
    names
        .iter()
        .find(|(_, v)| v == value)
        .map_or("", |(name, _)| name)
}

/// `bytes` deflated and written in base64url (RFC 4648 §5, no padding): how data too long to
/// read as fields (a scene's patch, a deck) rides in a link.
pub fn pack(bytes: &[u8]) -> String {
    use base64::Engine;
    let packed = miniz_oxide::deflate::compress_to_vec(bytes, 9);
    base64::engine::general_purpose::URL_SAFE_NO_PAD.encode(packed)
}

/// [`pack`]'s text back, refused when it is not base64url, does not inflate, or inflates past
/// `limit` bytes; `what` names the data in the reason ("the scene's data").
pub fn unpack(text: &str, limit: usize, what: &str) -> Result<Vec<u8>, String> {
    use base64::Engine;
    let packed = base64::engine::general_purpose::URL_SAFE_NO_PAD
        .decode(text)
        .map_err(|_| format!("{what} is damaged (not base64url)"))?;
    miniz_oxide::inflate::decompress_to_vec_with_limit(&packed, limit)
        .map_err(|_| format!("{what} is damaged or cut short (it does not inflate)"))
}

/// The `key=value` fields of a link, read one at a time.
#[derive(Debug, Default)]
pub struct Fields {
    /// Each field, and whether it was read.
    entries: Vec<(String, String, bool)>,
    /// One short phrase per field that could not be taken.
    pub problems: Vec<String>,
}

impl Fields {
    /// Fields from `key=value` segments; a segment without `=` is a problem, a repeated key
    /// keeps its first value.
    pub fn new<'a>(segments: impl IntoIterator<Item = &'a str>) -> Fields {
        let mut fields = Fields::default();
        for segment in segments {
            match segment.split_once('=') {
                Some((key, _)) if fields.entries.iter().any(|(k, _, _)| k == key) => {
                    fields.problems.push(format!("{key} is given twice"));
                }
                Some((key, value)) => {
                    fields
                        .entries
                        .push((key.to_owned(), value.to_owned(), false));
                }
                None => fields
                    .problems
                    .push(format!("'{segment}' is not a key=value field")),
            }
        }
        fields
    }

    /// The value of `key`, marking it read.
    pub fn take(&mut self, key: &str) -> Option<String> {
        self.entries
            .iter_mut()
            .find(|(k, _, read)| k == key && !*read)
            .map(|(_, value, read)| {
                *read = true;
                value.clone()
            })
    }

    /// Sets `target` from `key` if it is there and `parse` accepts it; a refused value keeps
    /// `target` and notes why, a missing key keeps it without a word (`target` holds what the
    /// link format gives a field left out). Returns whether `target` was set.
    pub fn read<T>(
        &mut self,
        key: &str,
        target: &mut T,
        parse: impl FnOnce(&str) -> Result<T, String>,
    ) -> bool {
        match self.take(key) {
            None => false,
            Some(text) => self.set(key, target, parse(&text)),
        }
    }

    fn set<T>(&mut self, key: &str, target: &mut T, value: Result<T, String>) -> bool {
        match value {
            Ok(value) => {
                *target = value;
                true
            }
            Err(why) => {
                self.refuse(key, &why);
                false
            }
        }
    }

    /// Notes that `key` was not taken, and why.
    pub fn refuse(&mut self, key: &str, why: &str) {
        self.problems.push(format!("{key}: {why}"));
    }

    /// Notes every field nobody read.
    pub fn finish(&mut self) {
        let unread: Vec<String> = self
            .entries
            .iter()
            .filter(|(_, _, read)| !read)
            .map(|(key, _, _)| format!("{key} is not a field of this lesson"))
            .collect();
        self.problems.extend(unread);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_read_back_bit_for_bit() {
        for x in [
            0.0,
            -0.0,
            0.1,
            1.0 / 3.0,
            1e-300,
            -2.5e300,
            f64::MAX,
            f64::MIN_POSITIVE,
        ] {
            let back = parse_number(&number(x)).unwrap();
            assert_eq!(back.to_bits(), x.to_bits(), "{x}");
        }
        assert_eq!(number(1e-13), "1e-13");
        assert_eq!(number(6000.0), "6000");
        assert_eq!(number(0.25), "0.25");
        assert_eq!(number(3.0), "3");
    }

    #[test]
    fn non_numbers_are_refused_by_name() {
        assert!(parse_number("NaN").unwrap_err().contains("not a number"));
        assert!(parse_number("inf").unwrap_err().contains("not a number"));
        assert!(parse_number("1e309").unwrap_err().contains("too large"));
        assert!(parse_number("").is_err());
        assert_eq!(parse_number("1e308").unwrap(), 1e308);
        assert!(parse_numbers::<3>("1,2").unwrap_err().contains("2 numbers"));
        assert!(parse_i32("2147483648").is_err());
        assert!(parse_i32_pair("1").is_err());
    }

    #[test]
    fn fields_note_missing_bad_repeated_and_unknown_keys() {
        let mut fields = Fields::new(["a=1", "b=x", "a=2", "c", "d=4"]);
        let (mut a, mut b, mut e) = (0, 7, 9);
        assert!(fields.read("a", &mut a, parse_i32));
        assert!(!fields.read("b", &mut b, parse_i32));
        assert!(!fields.read("e", &mut e, parse_i32));
        fields.finish();
        assert_eq!(
            (a, b, e),
            (1, 7, 9),
            "refused and missing fields keep their value"
        );
        assert_eq!(
            fields.problems,
            [
                "a is given twice",
                "'c' is not a key=value field",
                "b: 'x' is not a 32-bit integer",
                "d is not a field of this lesson"
            ]
        );
    }
}
