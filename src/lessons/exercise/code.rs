//! The hand-in code: a short text holding an attempt — lesson, seed, name, level, every answer
//! given and the time taken — with a check, for a student to paste into mail, a chat or an
//! LMS text box and a teacher to read with `rasterlab verify`.
//!
//! The text is `RL1-` (the version) and then Crockford base32 (`0–9`, `A–Z` without `I L O U`)
//! in groups of five joined by hyphens: upper-case letters, digits and hyphens survive every
//! channel that does not eat text. Reading is forgiving where pasting is careless — white space
//! and line breaks anywhere, lower case, and `O`, `I`, `L` for `0`, `1`, `1`, as Crockford
//! allows — and strict about everything else: no padding bits, no bytes after the last field,
//! nothing longer than [`MAX_CODE_CHARS`] looked at.
//!
//! The bytes are the fields, lengths and integers as LEB128, then 64 bits of a keyed hash of them
//! (the exercise module's `digest`, FNV-1a over a fixed key and the fields, then mixed). FNV-1a
//! changes its state bijectively with each byte, so a change of any one byte always changes the
//! check; any other change goes unnoticed with probability 2⁻⁶⁴.
//!
//! **What a code proves:** that these answers were given to the case that this lesson, seed,
//! name and level deal, in this time, as the program's checker judges them — reading it deals
//! the case again and re-checks every answer. **What it does not prove:** who typed them, or
//! that they were not made up: there is no server and no secret, so anyone who reads this
//! source can compute the check for any answers and time they like.

use super::{Attempt, Exercise, Level, digest};
use crate::error::Error;
use crate::lessons::registry::LessonId;

/// The version prefix; a new layout gets a new one.
pub const PREFIX: &str = "RL1-";

/// The longest text read as a code, in bytes; longer text is refused before it is looked at.
pub const MAX_CODE_CHARS: usize = 4096;

/// Characters per group between hyphens.
const GROUP: usize = 5;

/// Crockford's base32 digits, in value order.
const ALPHABET: &[u8; 32] = b"0123456789ABCDEFGHJKMNPQRSTVWXYZ";

/// Bytes of the check.
const CHECK_BYTES: usize = 8;

/// The hash's key: codes of another program or layout do not check as these.
const KEY: &[u8] = b"rasterlab hand-in code 1\0";

/// An attempt read from a code, with the time it took.
#[derive(Clone, Debug, PartialEq)]
pub struct HandIn {
    /// The attempt, its answers re-checked against the dealt case.
    pub attempt: Attempt,
    /// The time taken, in whole seconds.
    pub seconds: u32,
}

/// The code of `attempt` after `seconds`.
pub fn encode(attempt: &Attempt, seconds: u32) -> String {
    let exercise = attempt.exercise();
    let mut bytes = Vec::new();
    put_bytes(&mut bytes, exercise.lesson().id().as_bytes());
    put_uint(&mut bytes, exercise.seed());
    bytes.push(exercise.level().number());
    put_bytes(&mut bytes, exercise.name().as_bytes());
    put_uint(&mut bytes, u64::from(seconds));
    put_uint(&mut bytes, attempt.answers().len() as u64);
    for answer in attempt.answers() {
        put_bytes(&mut bytes, answer.as_bytes());
    }
    let check = check(&bytes);
    bytes.extend_from_slice(&check);
    let digits = base32(&bytes);
    let groups: Vec<&str> = digits
        .as_bytes()
        .chunks(GROUP)
        // Base32 digits are ASCII.
        .map(|g| std::str::from_utf8(g).unwrap_or_default())
        .collect();
    format!("{PREFIX}{}", groups.join("-"))
}

/// Reads a code: the attempt it holds, dealt again and re-checked, or why it is not a valid
/// code (damaged in transit, or changed by hand).
pub fn decode(text: &str) -> Result<HandIn, Error> {
    let refuse = |why: &str| Error::Input(format!("not a valid hand-in code: {why}"));
    if text.len() > MAX_CODE_CHARS {
        return Err(refuse(&format!("longer than {MAX_CODE_CHARS} characters")));
    }
    let squeezed: String = text
        .chars()
        .filter(|c| !c.is_whitespace())
        .collect::<String>()
        .to_ascii_uppercase();
    let body = squeezed
        .strip_prefix(PREFIX)
        .ok_or_else(|| refuse(&format!("it does not start with {PREFIX}")))?;
    let bytes = unbase32(body).ok_or_else(|| refuse("a character is not a code character"))?;
    if bytes.len() < CHECK_BYTES {
        return Err(refuse("too short"));
    }
    let (fields, sum) = bytes.split_at(bytes.len() - CHECK_BYTES);
    if check(fields) != sum {
        return Err(refuse(
            "the check does not match (a character was changed or lost)",
        ));
    }
    let malformed = || refuse("its fields do not read");
    let mut r = Reader(fields);
    let lesson = std::str::from_utf8(r.bytes().ok_or_else(malformed)?)
        .ok()
        .and_then(LessonId::from_id)
        .ok_or_else(malformed)?;
    let seed = r.uint().ok_or_else(malformed)?;
    let level = r
        .byte()
        .and_then(Level::from_number)
        .ok_or_else(malformed)?;
    let name = std::str::from_utf8(r.bytes().ok_or_else(malformed)?).map_err(|_| malformed())?;
    let seconds = r
        .uint()
        .and_then(|s| u32::try_from(s).ok())
        .ok_or_else(malformed)?;
    let count = r.uint().ok_or_else(malformed)?;
    let mut answers = Vec::new();
    for _ in 0..count {
        let answer = std::str::from_utf8(r.bytes().ok_or_else(malformed)?);
        answers.push(answer.map_err(|_| malformed())?.to_owned());
    }
    if !r.0.is_empty() {
        return Err(malformed());
    }
    let exercise = Exercise::new(lesson, seed, name, level).map_err(|_| malformed())?;
    if exercise.name() != name {
        return Err(malformed());
    }
    let (attempt, read) = Attempt::replay(exercise, &answers);
    if read != answers.len() {
        return Err(refuse("an answer does not fit its question"));
    }
    Ok(HandIn { attempt, seconds })
}

/// The check of `fields`.
fn check(fields: &[u8]) -> [u8; CHECK_BYTES] {
    let mut keyed = KEY.to_vec();
    keyed.extend_from_slice(fields);
    digest(&keyed).to_le_bytes()
}

/// Appends `n` as LEB128: seven bits a byte, low first, the top bit set on all but the last.
fn put_uint(out: &mut Vec<u8>, mut n: u64) {
    while n >= 0x80 {
        out.push((n as u8 & 0x7f) | 0x80);
        n >>= 7;
    }
    out.push(n as u8);
}

/// Appends `bytes` after their length.
fn put_bytes(out: &mut Vec<u8>, bytes: &[u8]) {
    put_uint(out, bytes.len() as u64);
    out.extend_from_slice(bytes);
}

/// Reads the fields [`put_uint`] and [`put_bytes`] wrote, `None` at any malformed one.
struct Reader<'a>(&'a [u8]);

impl<'a> Reader<'a> {
    fn byte(&mut self) -> Option<u8> {
        let (&b, rest) = self.0.split_first()?;
        self.0 = rest;
        Some(b)
    }

    /// A LEB128 integer in its shortest form, at most 64 bits.
    fn uint(&mut self) -> Option<u64> {
        let mut n = 0u64;
        for shift in (0..64).step_by(7) {
            let b = self.byte()?;
            let bits = u64::from(b & 0x7f);
            if shift == 63 && bits > 1 {
                return None;
            }
            n |= bits << shift;
            if b & 0x80 == 0 {
                // A zero last byte after others is an overlong form.
                return (b != 0 || shift == 0).then_some(n);
            }
        }
        None
    }

    fn bytes(&mut self) -> Option<&'a [u8]> {
        let len = usize::try_from(self.uint()?).ok()?;
        if len > self.0.len() {
            return None;
        }
        let (head, rest) = self.0.split_at(len);
        self.0 = rest;
        Some(head)
    }
}

/// `bytes` in base32 digits, five bits each, high bits first, the last digit padded with zeros.
fn base32(bytes: &[u8]) -> String {
    let mut out = String::with_capacity(bytes.len() * 8 / 5 + 1);
    let (mut acc, mut bits) = (0u32, 0u32);
    for &b in bytes {
        acc = (acc << 8) | u32::from(b);
        bits += 8;
        while bits >= 5 {
            bits -= 5;
            out.push(char::from(ALPHABET[(acc >> bits) as usize & 31]));
        }
    }
    if bits > 0 {
        out.push(char::from(ALPHABET[(acc << (5 - bits)) as usize & 31]));
    }
    out
}

/// The bytes of base32 `text` (upper case, hyphens anywhere), `None` for a character outside
/// the alphabet or its aliases, or for padding that is not the shortest and zero.
fn unbase32(text: &str) -> Option<Vec<u8>> {
    let mut out = Vec::with_capacity(text.len() * 5 / 8);
    let (mut acc, mut bits) = (0u32, 0u32);
    for c in text.bytes().filter(|&c| c != b'-') {
        let c = match c {
            b'O' => b'0',
            b'I' | b'L' => b'1',
            c => c,
        };
        let value = ALPHABET.iter().position(|&a| a == c)? as u32;
        acc = ((acc << 5) | value) & 0xffff;
        bits += 5;
        if bits >= 8 {
            bits -= 8;
            out.push((acc >> bits) as u8);
        }
    }
    (bits < 5 && acc & ((1 << bits) - 1) == 0).then_some(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn base32_round_trips_and_refuses_padding() {
        for bytes in [&b""[..], b"f", b"fo", b"foo", b"foob", b"fooba", b"foobar"] {
            assert_eq!(unbase32(&base32(bytes)).as_deref(), Some(bytes));
        }
        // Crockford's "foobar" is CSQPYRK1E8.
        assert_eq!(base32(b"foobar"), "CSQPYRK1E8");
        // A digit with padding bits set, and one digit too many.
        assert_eq!(unbase32("CSQPYRK1E9"), None);
        assert_eq!(unbase32("CSQPYRK1E80"), None);
    }

    #[test]
    fn leb128_is_read_in_its_shortest_form_only() {
        let mut bytes = Vec::new();
        put_uint(&mut bytes, u64::MAX);
        put_uint(&mut bytes, 300);
        let mut r = Reader(&bytes);
        assert_eq!(
            (r.uint(), r.uint(), r.uint()),
            (Some(u64::MAX), Some(300), None)
        );
        assert_eq!(Reader(&[0x80, 0x00]).uint(), None);
        assert_eq!(Reader(&[0xff; 11]).uint(), None);
    }
}
