//! The table reader: pasted text → rows of cells under known columns, or one line saying why
//! not.
//!
//! The text's size is checked before anything else, so ten megabytes are refused at once;
//! rows are counted as they are read and refused past [`MAX_TABLE_ROWS`]. A line is split at
//! commas, semicolons and white space, empty cells dropped, so `0, 0, -2, E` and `0\t0\t-2\tE`
//! read alike. The first line is a header when its first cell names a column
//! ([`Column::from_header`]); the header then fixes the columns, which must be one of the
//! layouts the trace accepts. Without a header the number of cells picks the layout.
//!
//! Numbers are exact fractions `num/den` of at most [`MAX_DIGITS`] digits a side: an integer,
//! a decimal (`-8.75`, with an ASCII or a Unicode minus), or a fraction of integers
//! (`-35/4`). Exponents, `NaN` and `inf` are not numbers a hand-traced table holds.

use std::fmt;

use super::{Column, MAX_TABLE_BYTES, MAX_TABLE_ROWS, column_names, layout_names};
use crate::error::Error;
use crate::num::{count, quote};

/// The most digits a number may have on either side of its `/`: 30, so that every product the
/// comparison forms stays within `i128`.
pub const MAX_DIGITS: usize = 30;

/// A number as written, exactly: `num / den` in lowest terms, `den > 0`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Number {
    /// The numerator.
    pub num: i128,
    /// The denominator, positive.
    pub den: i128,
}

impl Number {
    /// `num / den` in lowest terms; `None` for `den = 0`.
    pub fn new(num: i128, den: i128) -> Option<Number> {
        if den == 0 {
            return None;
        }
        let g = gcd(num.unsigned_abs(), den.unsigned_abs()) as i128;
        let sign = den.signum();
        Some(Number {
            num: sign * num / g,
            den: sign * den / g,
        })
    }

    /// Whether the number is the integer `i`.
    pub fn is_int(self, i: i64) -> bool {
        self.den == 1 && self.num == i128::from(i)
    }

    /// Whether the number is exactly `x`. Every finite `f64` is `m·2^e`; the written number
    /// equals it when, both in lowest terms, numerators and denominators agree.
    pub fn is_exactly(self, x: f64) -> bool {
        if !x.is_finite() {
            return false;
        }
        if x == 0.0 {
            return self.num == 0;
        }
        let bits = x.to_bits();
        let exponent = ((bits >> 52) & 0x7ff) as i32;
        let fraction = (bits & ((1 << 52) - 1)) as i128;
        let (mut m, mut e) = if exponent == 0 {
            (fraction, -1074)
        } else {
            (fraction | (1 << 52), exponent - 1075)
        };
        while m % 2 == 0 && e < 0 {
            m /= 2;
            e += 1;
        }
        if x < 0.0 {
            m = -m;
        }
        if e >= 0 {
            // Past 2⁷⁴ no written number (30 digits) can reach it.
            e <= 74 && self.den == 1 && self.num == m << e
        } else {
            -e <= 126 && self.num == m && self.den == 1 << -e
        }
    }

    /// The nearest `f64` (close enough for a tolerance; both parts are below 10³⁰).
    pub fn as_f64(self) -> f64 {
        self.num as f64 / self.den as f64
    }
}

fn gcd(mut a: u128, mut b: u128) -> u128 {
    while b != 0 {
        (a, b) = (b, a % b);
    }
    a.max(1)
}

/// One cell as read.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Cell {
    /// A number, exactly.
    Number(Number),
    /// A dash, `-` or `–`: no value, as the CLI's last row writes `d`.
    Dash,
    /// A word: a move (`NE`), a step's kind (`edge`).
    Word(String),
}

/// One data row: where it was in the text, its cells as written and as read.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Row {
    /// The line of the text it was on, from 1.
    pub line: usize,
    /// Each cell's text, as written.
    pub written: Vec<String>,
    /// Each cell, read.
    pub cells: Vec<Cell>,
}

/// A table as read: its columns and its data rows, in order.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Table {
    /// The columns, from the header or from the number of cells.
    pub columns: &'static [Column],
    /// The data rows.
    pub rows: Vec<Row>,
}

/// Reads `text` as a step table in one of `layouts` (each a list of columns with a distinct
/// count; the first is the one messages suggest).
pub fn read_table(text: &str, layouts: &[&'static [Column]]) -> Result<Table, Error> {
    let refuse = |message: String| Err(Error::Input(message));
    if text.len() > MAX_TABLE_BYTES {
        return refuse(format!(
            "the table has more than {} MiB of text; a table traced by hand is a few kilobytes",
            MAX_TABLE_BYTES >> 20
        ));
    }
    if text
        .chars()
        .any(|c| c.is_control() && !matches!(c, '\t' | '\n' | '\r'))
    {
        return refuse(
            "the table holds control characters, as a binary file does; paste the rows as text"
                .to_owned(),
        );
    }
    let expected = || layout_names(layouts);
    let mut lines = text
        .lines()
        .enumerate()
        .map(|(i, line)| (i + 1, split(line)))
        .filter(|(_, cells)| !cells.is_empty());
    let Some((first_line, first)) = lines.next() else {
        return refuse(format!(
            "the table is empty: write one step a line, {}",
            expected()
        ));
    };
    let header = first.first().and_then(|c| Column::from_header(c)).is_some();
    let columns = if header {
        let named: Vec<Column> = first
            .iter()
            .map(|cell| {
                Column::from_header(cell).ok_or_else(|| {
                    Error::Input(format!(
                        "the header names {}, which is not a column of this table ({})",
                        quote(cell),
                        expected()
                    ))
                })
            })
            .collect::<Result<_, _>>()?;
        layouts.iter().find(|l| **l == named).ok_or_else(|| {
            Error::Input(format!(
                "the header's columns are {}; this table's are {}",
                column_names(&named),
                expected()
            ))
        })?
    } else {
        layout_of(layouts, first.len()).ok_or_else(|| {
            Error::Input(format!(
                "line {first_line} has {} cells; this table's columns are {}",
                first.len(),
                expected()
            ))
        })?
    };
    let mut rows = Vec::new();
    let data = (!header)
        .then_some((first_line, first))
        .into_iter()
        .chain(lines);
    for (line, written) in data {
        if rows.len() == MAX_TABLE_ROWS {
            return refuse(format!(
                "the table has more than {} rows",
                count(MAX_TABLE_ROWS as u64)
            ));
        }
        if written.len() != columns.len() {
            return refuse(format!(
                "line {line} has {} cells, not {} ({})",
                written.len(),
                columns.len(),
                column_names(columns)
            ));
        }
        let cells = written
            .iter()
            .zip(columns)
            .map(|(text, column)| {
                cell(text, *column).map_err(|why| {
                    Error::Input(format!("line {line}, column {}: {why}", column.name()))
                })
            })
            .collect::<Result<_, _>>()?;
        let written = written.into_iter().map(str::to_owned).collect();
        rows.push(Row {
            line,
            written,
            cells,
        });
    }
    if rows.is_empty() {
        return refuse("the table has a header and no rows".to_owned());
    }
    Ok(Table { columns, rows })
}

/// The layout with `n` columns.
fn layout_of(layouts: &[&'static [Column]], n: usize) -> Option<&'static [Column]> {
    layouts.iter().copied().find(|l| l.len() == n)
}

/// A line's cells: split at commas, semicolons and white space, empty ones dropped.
fn split(line: &str) -> Vec<&str> {
    line.split(|c: char| c == ',' || c == ';' || c.is_whitespace())
        .filter(|cell| !cell.is_empty())
        .collect()
}

/// One cell of `column`: a word in a word column; a number or a dash in the others.
fn cell(text: &str, column: Column) -> Result<Cell, String> {
    if column.holds_words() {
        return Ok(Cell::Word(text.to_owned()));
    }
    if matches!(text, "-" | "–" | "—") {
        return Ok(Cell::Dash);
    }
    number(text).map(Cell::Number)
}

/// An integer, a decimal or a fraction of integers, exactly.
pub fn number(text: &str) -> Result<Number, String> {
    let not_a_number = || {
        format!(
            "{} is not a number (write an integer, a decimal or a fraction: -8.75, -35/4)",
            quote(text)
        )
    };
    let (negative, rest) = match text.strip_prefix(['-', '−']) {
        Some(rest) => (true, rest),
        None => (false, text.strip_prefix('+').unwrap_or(text)),
    };
    let value = match rest.split_once('/') {
        Some((num, den)) => {
            let (num, den) = (digits(num, false), digits(den, false));
            let (Some(num), Some(den)) = (num.transpose()?, den.transpose()?) else {
                return Err(not_a_number());
            };
            Number::new(num.num, den.num).ok_or_else(|| format!("{} divides by 0", quote(text)))?
        }
        None => digits(rest, true).transpose()?.ok_or_else(not_a_number)?,
    };
    Ok(if negative {
        Number {
            num: -value.num,
            ..value
        }
    } else {
        value
    })
}

/// Unsigned digits with at most one point (when `point`): `None` if `text` is not of that
/// form, an error if it has too many digits.
fn digits(text: &str, point: bool) -> Option<Result<Number, String>> {
    let (whole, fraction) = match text.split_once('.') {
        Some((whole, fraction)) if point => (whole, fraction),
        Some(_) => return None,
        None => (text, ""),
    };
    let all = || whole.chars().chain(fraction.chars());
    if all().next().is_none() || !all().all(|c| c.is_ascii_digit()) {
        return None;
    }
    if all().count() > MAX_DIGITS {
        return Some(Err(format!(
            "{} has more than {MAX_DIGITS} digits",
            quote(text)
        )));
    }
    // At most 30 digits: both parts fit in i128 (< 10³⁸).
    let value = all().fold(0i128, |v, c| v * 10 + i128::from(c as u8 - b'0'));
    Number::new(value, 10i128.pow(fraction.len() as u32)).map(Ok)
}

impl fmt::Display for Number {
    /// `n` or `n/d`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.den == 1 {
            write!(f, "{}", self.num)
        } else {
            write!(f, "{}/{}", self.num, self.den)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const LINE: &[&[Column]] = &[
        &[Column::K, Column::X, Column::Y, Column::D, Column::Choice],
        &[Column::X, Column::Y, Column::D, Column::Choice],
    ];

    fn n(num: i128, den: i128) -> Number {
        Number::new(num, den).unwrap_or_else(|| unreachable!("den is not 0"))
    }

    #[test]
    fn numbers_read_exactly_in_every_form() {
        for text in ["-8.75", "−8.75", "-35/4", "−35/4", "-8.750", "-70/8"] {
            assert_eq!(number(text), Ok(n(-35, 4)), "{text}");
        }
        assert_eq!(number("+6"), Ok(n(6, 1)));
        assert_eq!(number(".5"), Ok(n(1, 2)));
        assert_eq!(number("2147483648"), Ok(n(1 << 31, 1)));
        assert!(n(-35, 4).is_exactly(-8.75));
        assert!(!n(-35, 4).is_exactly(-8.5));
        assert!(n(5, 1).is_exactly(5.0) && n(5, 1).is_int(5));
        // 0.1 is not a tenth in binary.
        assert!(!n(1, 10).is_exactly(0.1));
    }

    #[test]
    fn what_is_not_a_number_is_refused_by_name() {
        for text in [
            "NaN", "inf", "1e308", "2^31", "8,75x", "1.2.3", "-", "3/", "/4", "1.5/2",
        ] {
            let err = number(text).expect_err(text);
            assert!(err.contains("is not a number"), "{text}: {err}");
        }
        assert!(number("1/0").is_err_and(|e| e.contains("divides by 0")));
        let long = "9".repeat(31);
        assert!(number(&long).is_err_and(|e| e.contains("more than 30 digits")));
    }

    #[test]
    fn separators_and_headers_are_all_read() {
        let tables = [
            "k x y d choice\n0 0 0 -2 E\n",
            "0,0,0,-2,E\n",
            "0\t0\t0\t-2\tE\r\n",
            "  K ,  X_p, y_p ; d , choice\n\n0, 0, 0, -2, E\n",
            "x y d choice\n0 0 -2 E",
            "0 0 -2 E",
        ];
        for text in tables {
            let table = read_table(text, LINE).unwrap_or_else(|e| panic!("{text:?}: {e}"));
            assert_eq!(table.rows.len(), 1, "{text:?}");
            let d = table.columns.iter().position(|c| *c == Column::D);
            let d = d.map(|i| table.rows[0].cells[i].clone());
            assert_eq!(d, Some(Cell::Number(n(-2, 1))), "{text:?}");
        }
    }

    #[test]
    fn hostile_text_is_refused_in_one_line() {
        let ten_mb = "0 0 0 -2 E\n".repeat(1 << 20);
        let start = web_time::Instant::now();
        let cases: [(&str, &str); 9] = [
            (&ten_mb, "more than 1 MiB"),
            ("", "empty"),
            ("\n \n\t\n", "empty"),
            ("k x y d choice\n", "a header and no rows"),
            ("0 0 0 \0 E", "control characters"),
            ("0 0 0", "has 3 cells"),
            ("0 0 0 -2 E extra", "has 6 cells"),
            ("0 0 0 NaN E", "column d: 'NaN' is not a number"),
            ("k x y D move q\n", "'q', which is not a column"),
        ];
        for (text, needle) in cases {
            let err = read_table(text, LINE).expect_err(needle).to_string();
            assert!(err.contains(needle), "{needle}: {err}");
            assert_eq!(err.lines().count(), 1, "{err}");
        }
        assert!(start.elapsed().as_secs_f64() < 1.0);
        let rows = "0 0 0 -2 E\n".repeat(MAX_TABLE_ROWS + 1);
        let err = read_table(&rows, LINE).expect_err("too many rows");
        assert!(err.to_string().contains("more than 10,000 rows"), "{err}");
        let wrong_header = read_table("k x y choice\n0 0 0 E", LINE).expect_err("header");
        assert!(
            wrong_header
                .to_string()
                .contains("k x y d choice, or x y d choice"),
            "{wrong_header}"
        );
        let row = read_table("0 0 0 -2 E\n1 0 0 E", LINE).expect_err("short row");
        assert!(
            row.to_string().contains("line 2 has 4 cells, not 5"),
            "{row}"
        );
    }
}
