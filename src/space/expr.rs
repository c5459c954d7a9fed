//! Products of the basic transformations written as text, e.g. `T(1,2,3) * Rz(90) * S(2,2,2)`:
//! the notation of the `transform` command.
//!
//! Grammar (whitespace anywhere between tokens; names are case-insensitive):
//!
//! ```text
//! product := factor (("*" | "·")? factor)*
//! factor  := "T" "(" x "," y "," z ")"          translation
//!          | "S" "(" s ")" | "S" "(" x "," y "," z ")"   uniform or per-axis scale
//!          | ("Rx" | "Ry" | "Rz") "(" angle_deg ")"     counterclockwise rotation
//!          | "P" "(" d ")"                       the notes' perspective, d ≠ 0
//!          | "M" "(" 16 numbers ")"              a free matrix, row-major as the notes write it
//! ```
//!
//! Numbers are Rust's decimal floats (`-1.5`, `2e-3`; `−` is accepted for `-`); NaN, infinities
//! and numbers too large for `f64` are refused. The product reads as the notes write it: the
//! rightmost factor acts on a point first.

use std::fmt;

use glam::DMat4;

use glam::DVec3;

use super::projection::perspective;
use super::transform::{
    from_rows, rotation_x_deg, rotation_y_deg, rotation_z_deg, scale, translation,
};

/// One factor of a product.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Factor {
    /// `T(x, y, z)`: translation by the vector.
    Translate(DVec3),
    /// `S(x, y, z)`: scale each axis.
    Scale(DVec3),
    /// `Rx(θ)`, θ in degrees.
    RotateX(f64),
    /// `Ry(θ)`, θ in degrees.
    RotateY(f64),
    /// `Rz(θ)`, θ in degrees.
    RotateZ(f64),
    /// `P(d)`: the notes' perspective matrix, eye at distance `d ≠ 0`.
    Perspective(f64),
    /// `M(…)`: a free matrix.
    Matrix(DMat4),
}

impl Factor {
    /// The 4×4 matrix of the factor.
    pub fn matrix(&self) -> DMat4 {
        match *self {
            Factor::Translate(t) => translation(t),
            Factor::Scale(s) => scale(s),
            Factor::RotateX(a) => rotation_x_deg(a),
            Factor::RotateY(a) => rotation_y_deg(a),
            Factor::RotateZ(a) => rotation_z_deg(a),
            Factor::Perspective(d) => perspective(d),
            Factor::Matrix(m) => m,
        }
    }

    /// The factor's symbol in a product: "T", "S", "Rx", "Ry", "Rz", "P" or "M".
    pub fn symbol(&self) -> &'static str {
        match self {
            Factor::Translate(_) => "T",
            Factor::Scale(_) => "S",
            Factor::RotateX(_) => "Rx",
            Factor::RotateY(_) => "Ry",
            Factor::RotateZ(_) => "Rz",
            Factor::Perspective(_) => "P",
            Factor::Matrix(_) => "M",
        }
    }
}

/// The factor in the notation [`parse`] reads, `T(1, 2, 3)`, `Rz(90)` (degrees), `P(5)`, with a
/// free matrix shortened to `M(…)`: the one printer of the notation, for the CLI, the app and
/// links. Numbers are exact, the shortest digits that read back ([`crate::num::exact`]), so the
/// CLI echoes what was typed, and `-0` prints as `0`; with a precision, `{:.3}`, they have at
/// most that many places ([`crate::num::fixed`]), for labels of values a slider set. The
/// alternate form `{:#}` is a link's: no spaces, a matrix's 16 numbers in full, and every
/// number reading back bit for bit, `-0` too.
impl fmt::Display for Factor {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let link = f.alternate();
        let number = |x: f64| match f.precision() {
            Some(places) => crate::num::fixed(x, places),
            None if link => crate::num::exact(x),
            None => crate::num::exact(x + 0.0),
        };
        let list = |xs: &[f64]| {
            let texts: Vec<String> = xs.iter().map(|&x| number(x)).collect();
            texts.join(if link { "," } else { ", " })
        };
        let arguments = match self {
            Factor::Translate(v) | Factor::Scale(v) => list(&v.to_array()),
            Factor::RotateX(a)
            | Factor::RotateY(a)
            | Factor::RotateZ(a)
            | Factor::Perspective(a) => number(*a),
            Factor::Matrix(m) if link => list(super::transform::rows(m).as_flattened()),
            Factor::Matrix(_) => "…".to_owned(),
        };
        write!(f, "{}({arguments})", self.symbol())
    }
}

/// A syntax error, with the 1-based character column where it was found.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ExprError {
    /// 1-based column, in characters (not bytes).
    pub column: usize,
    /// What is wrong there.
    pub message: String,
}

impl fmt::Display for ExprError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "column {}: {}", self.column, self.message)
    }
}

impl std::error::Error for ExprError {}

struct Parser {
    chars: Vec<char>,
    at: usize,
}

impl Parser {
    fn error(&self, at: usize, message: impl Into<String>) -> ExprError {
        ExprError {
            column: at + 1,
            message: message.into(),
        }
    }

    fn skip_space(&mut self) {
        while self.chars.get(self.at).is_some_and(|c| c.is_whitespace()) {
            self.at += 1;
        }
    }

    fn peek(&mut self) -> Option<char> {
        self.skip_space();
        self.chars.get(self.at).copied()
    }

    fn describe(&self) -> String {
        match self.chars.get(self.at) {
            Some(c) => format!("'{c}'"),
            None => "the end".to_owned(),
        }
    }

    fn expect(&mut self, wanted: char, what: &str) -> Result<(), ExprError> {
        if self.peek() == Some(wanted) {
            self.at += 1;
            Ok(())
        } else {
            Err(self.error(
                self.at,
                format!("expected {what}, found {}", self.describe()),
            ))
        }
    }

    /// A name: the letters at the cursor.
    fn name(&mut self) -> Result<(usize, String), ExprError> {
        self.skip_space();
        let start = self.at;
        while self.chars.get(self.at).is_some_and(|c| c.is_alphabetic()) {
            self.at += 1;
        }
        if start == self.at {
            return Err(self.error(
                start,
                format!(
                    "expected a factor (T, S, Rx, Ry, Rz, P or M), found {}",
                    self.describe()
                ),
            ));
        }
        Ok((start, self.chars[start..self.at].iter().collect()))
    }

    /// One number, up to the next separator.
    fn number(&mut self) -> Result<(usize, f64), ExprError> {
        self.skip_space();
        let start = self.at;
        while self
            .chars
            .get(self.at)
            .is_some_and(|&c| !(c.is_whitespace() || c == ',' || c == ')' || c == '('))
        {
            self.at += 1;
        }
        let text: String = self.chars[start..self.at].iter().collect();
        if text.is_empty() {
            return Err(self.error(
                start,
                format!("expected a number, found {}", self.describe()),
            ));
        }
        let value: f64 = text.replace('−', "-").parse().map_err(|_| {
            self.error(
                start,
                format!("{} is not a number", crate::num::quote(&text)),
            )
        })?;
        if !value.is_finite() {
            return Err(self.error(
                start,
                format!("{} is not a finite number", crate::num::quote(&text)),
            ));
        }
        Ok((start, value))
    }

    /// `( n, n, … )`, with the columns of the numbers.
    fn arguments(&mut self, name: &str) -> Result<Vec<(usize, f64)>, ExprError> {
        self.expect('(', &format!("'(' after {name}"))?;
        let mut values = vec![self.number()?];
        loop {
            match self.peek() {
                Some(',') => {
                    self.at += 1;
                    values.push(self.number()?);
                }
                Some(')') => {
                    self.at += 1;
                    return Ok(values);
                }
                _ => {
                    return Err(self.error(
                        self.at,
                        format!("expected ',' or ')', found {}", self.describe()),
                    ));
                }
            }
        }
    }

    fn factor(&mut self) -> Result<Factor, ExprError> {
        let (start, name) = self.name()?;
        let open = self.at;
        let canonical = name.to_lowercase();
        let known = ["t", "s", "rx", "ry", "rz", "p", "m"];
        if !known.contains(&canonical.as_str()) {
            return Err(self.error(
                start,
                format!(
                    "unknown factor {} (expected T, S, Rx, Ry, Rz, P or M)",
                    crate::num::quote(&name)
                ),
            ));
        }
        let args = self.arguments(&name)?;
        let values: Vec<f64> = args.iter().map(|&(_, v)| v).collect();
        let count_error = |wanted: &str| ExprError {
            column: open + 1,
            message: format!("{name} takes {wanted}, not {}", values.len()),
        };
        let vec3 = || DVec3::new(values[0], values[1], values[2]);
        Ok(match (canonical.as_str(), values.len()) {
            ("t", 3) => Factor::Translate(vec3()),
            ("t", _) => return Err(count_error("3 numbers (x, y, z)")),
            ("s", 1) => Factor::Scale(DVec3::splat(values[0])),
            ("s", 3) => Factor::Scale(vec3()),
            ("s", _) => return Err(count_error("1 or 3 numbers")),
            ("rx", 1) => Factor::RotateX(values[0]),
            ("ry", 1) => Factor::RotateY(values[0]),
            ("rz", 1) => Factor::RotateZ(values[0]),
            ("rx" | "ry" | "rz", _) => return Err(count_error("1 angle in degrees")),
            ("p", 1) if values[0] == 0.0 => {
                return Err(ExprError {
                    column: args[0].0 + 1,
                    message: "P needs d ≠ 0 (the eye's distance from the screen)".to_owned(),
                });
            }
            ("p", 1) => Factor::Perspective(values[0]),
            ("p", _) => return Err(count_error("1 number (d)")),
            ("m", 16) => {
                let mut rows = [[0.0; 4]; 4];
                for (i, v) in values.iter().enumerate() {
                    rows[i / 4][i % 4] = *v;
                }
                Factor::Matrix(from_rows(rows))
            }
            _ => return Err(count_error("16 numbers, row by row")),
        })
    }
}

/// The factors of `expr` in written order; an error names the column of the first problem.
pub fn parse(expr: &str) -> Result<Vec<Factor>, ExprError> {
    let mut parser = Parser {
        chars: expr.chars().collect(),
        at: 0,
    };
    let mut factors = vec![parser.factor()?];
    while let Some(c) = parser.peek() {
        if c == '*' || c == '·' {
            parser.at += 1;
        }
        factors.push(parser.factor()?);
    }
    Ok(factors)
}

/// The product of `factors` in written order (`F1·F2·…·Fn`; the identity for none).
pub fn product(factors: &[Factor]) -> DMat4 {
    factors.iter().fold(DMat4::IDENTITY, |m, f| m * f.matrix())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn column(expr: &str) -> usize {
        parse(expr).expect_err("invalid").column
    }

    #[test]
    fn factors_print_in_the_notation_they_parse_from() {
        let t = Factor::Translate(DVec3::new(1.0, 1.0 / 3.0, -0.0));
        assert_eq!(t.to_string(), "T(1, 0.3333333333333333, 0)");
        assert_eq!(format!("{t:.3}"), "T(1, 0.333, 0)");
        assert_eq!(format!("{t:#}"), "T(1,0.3333333333333333,-0)");
        assert_eq!(Factor::RotateZ(90.0).to_string(), "Rz(90)");
        let m = Factor::Matrix(DMat4::from_cols_array(&[2.0; 16]));
        assert_eq!(m.to_string(), "M(…)");
        for factor in [t, Factor::RotateY(-1e-9), Factor::Perspective(5.0), m] {
            let link = format!("{factor:#}");
            let back = parse(&link).expect("a factor");
            assert_eq!(back.len(), 1, "{link}");
            assert_eq!(format!("{:#}", back[0]), link);
        }
    }

    #[test]
    fn products_parse_with_any_separator() {
        let expected = vec![
            Factor::Translate(DVec3::new(1.0, 2.0, 3.0)),
            Factor::RotateZ(90.0),
            Factor::Scale(DVec3::splat(2.0)),
        ];
        for text in [
            "T(1,2,3) * Rz(90) * S(2,2,2)",
            "  t( 1 , 2 ,3 )·RZ(90)S(2)",
            "T(1,2,3)Rz(90)*S(2, 2, 2)  ",
        ] {
            assert_eq!(parse(text), Ok(expected.clone()), "{text}");
        }
        assert_eq!(parse("P(−2.5)"), Ok(vec![Factor::Perspective(-2.5)]));
    }

    #[test]
    fn matrices_are_row_major() {
        let f = parse("M(1,0,0,5, 0,1,0,6, 0,0,1,7, 0,0,0,1)").expect("valid");
        let t = translation(DVec3::new(5.0, 6.0, 7.0));
        assert_eq!(f, vec![Factor::Matrix(t)]);
        assert_eq!(product(&f), t);
    }

    #[test]
    fn errors_name_the_column() {
        assert_eq!(column(""), 1);
        assert_eq!(column("T(1,2,3) *"), 11);
        assert_eq!(column("T(1,2,3) * Q(1)"), 12);
        assert_eq!(column("T(1,x,3)"), 5);
        assert_eq!(column("T(1,2)"), 2);
        assert_eq!(column("Rz 90"), 4);
        assert_eq!(column("·· T(1,2,3)"), 1);
        assert_eq!(column("Rz(90"), 6);
        assert_eq!(column("P(0)"), 3);
        assert_eq!(column("S(1e999)"), 3);
        assert_eq!(column("Rz(NaN)"), 4);
        assert_eq!(column("Rz(inf)"), 4);
        let e = parse("Rz(90) * Rx(1,2)").expect_err("too many");
        assert_eq!(
            e.to_string(),
            "column 12: Rx takes 1 angle in degrees, not 2"
        );
        // Columns count characters, not bytes: '·' is two bytes.
        assert_eq!(column("Rz(90)·Rz(a)"), 11);
    }
}
