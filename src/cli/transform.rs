//! `rasterlab transform EXPR`: the 4×4 matrix of a product such as `T(1,2,3) * Rz(90) * S(2)`,
//! its inverse, and optionally its action on a point (w = 1) and a vector (w = 0), as a table or
//! JSON. With a perspective factor `P(d)` the point is also homogenized; if its `w` is below the
//! near plane ([`crate::space::projection::W_MIN`]) the report is still printed, with
//! `"homogenized": null` and an `"error"` (a line in the table), and the command exits 2. CSV is
//! refused: the output is a matrix and two 4-vectors, not a table of records.
//!
//! Table cells are separated by two spaces and use scientific notation for `|x| < 10⁻⁴`
//! (non-zero) and `|x| ≥ 10⁷`, so tiny entries do not print as 0 nor huge ones run together;
//! the factors are echoed with the shortest digits that read back as the numbers given.

use std::io::Write;

use clap::Args;
use glam::{DMat4, DVec3, DVec4};
use serde_json::{Value, json};

use super::{Failure, TableOrJson};
use crate::space::expr::{Factor, parse, product};
use crate::space::projection::homogenize;
use crate::space::transform::{rows, try_inverse};

/// The arguments of `transform`.
#[derive(Debug, Args)]
pub struct TransformArgs {
    /// The product, e.g. "T(1,2,3) * Rz(90) * S(2,2,2)": factors T(x,y,z), S(s) or S(x,y,z),
    /// Rx/Ry/Rz(degrees), P(d) (the notes' perspective) and M(16 numbers, row-major), separated
    /// by '*', '·' or nothing.
    pub expr: String,
    /// A point "X,Y,Z" to transform as (x, y, z, 1).
    #[arg(long, value_parser = parse_xyz, allow_hyphen_values = true)]
    pub point: Option<DVec3>,
    /// A vector "X,Y,Z" to transform as (x, y, z, 0).
    #[arg(long, value_parser = parse_xyz, allow_hyphen_values = true)]
    pub vector: Option<DVec3>,
    /// Output format: table or json (csv is refused).
    #[arg(long, value_enum, default_value_t = TableOrJson::Table)]
    pub format: TableOrJson,
}

fn parse_xyz(text: &str) -> Result<DVec3, String> {
    let malformed = || format!("'{text}' is not X,Y,Z (three finite numbers)");
    let parts: Vec<&str> = text.split(',').collect();
    if parts.len() != 3 {
        return Err(malformed());
    }
    let mut xyz = [0.0; 3];
    for (slot, part) in xyz.iter_mut().zip(parts) {
        let value: f64 = part
            .trim()
            .replace('−', "-")
            .parse()
            .map_err(|_| malformed())?;
        if !value.is_finite() {
            return Err(malformed());
        }
        *slot = value;
    }
    Ok(DVec3::from_array(xyz))
}

/// What the command computed.
struct Report {
    label: String,
    matrix: DMat4,
    inverse: Option<DMat4>,
    point: Option<(DVec3, DVec4)>,
    /// The homogenized point (with `P(d)` and a point), or why it has none.
    homogenized: Option<Result<DVec3, String>>,
    vector: Option<(DVec3, DVec4)>,
}

/// A number for output: `-0` printed as `0`.
fn clean(x: f64) -> f64 {
    x + 0.0
}

/// A number for the table: up to 6 decimals, tiny values in scientific notation.
fn cell(x: f64) -> String {
    crate::num::general(x, 6)
}

fn evaluate(args: &TransformArgs) -> Result<Report, Failure> {
    let factors =
        parse(&args.expr).map_err(|e| Failure::Input(format!("cannot read EXPR at {e}")))?;
    let matrix = product(&factors);
    if !matrix.is_finite() {
        return Err(Failure::Input(
            "the product overflows f64 (an entry is infinite)".to_owned(),
        ));
    }
    let overflow = |what: &str| Failure::Input(format!("M·{what} overflows f64"));
    let point = match args.point {
        Some(p) => {
            let h = matrix * p.extend(1.0);
            if !h.is_finite() {
                return Err(overflow("p"));
            }
            Some((p, h))
        }
        None => None,
    };
    let has_perspective = factors.iter().any(|f| matches!(f, Factor::Perspective(_)));
    let homogenized = match point {
        Some((_, h)) if has_perspective => {
            Some(homogenize(h).map_err(|e| format!("the point cannot be homogenized: {e}")))
        }
        _ => None,
    };
    let vector = match args.vector {
        Some(v) => {
            let h = matrix * v.extend(0.0);
            if !h.is_finite() {
                return Err(overflow("v"));
            }
            Some((v, h))
        }
        None => None,
    };
    Ok(Report {
        label: factors
            .iter()
            .map(Factor::to_string)
            .collect::<Vec<_>>()
            .join("·"),
        matrix,
        inverse: try_inverse(&matrix),
        point,
        homogenized,
        vector,
    })
}

fn json_rows(m: &DMat4) -> Value {
    json!(rows(m).map(|row| row.map(clean)))
}

fn write_rows(out: &mut impl Write, m: &DMat4) -> std::io::Result<()> {
    let cells = rows(m).map(|row| row.map(cell));
    let width = cells.iter().flatten().map(|c| c.chars().count()).max();
    let width = width.unwrap_or(1);
    for row in cells {
        let padded: Vec<String> = row.iter().map(|c| format!("{c:>width$}")).collect();
        writeln!(out, "{}", padded.join("  "))?;
    }
    Ok(())
}

fn tuple(v: &[f64]) -> String {
    let cells: Vec<String> = v.iter().map(|&x| cell(x)).collect();
    format!("({})", cells.join(", "))
}

/// Evaluates the product and prints it.
pub fn run(args: TransformArgs, out: &mut impl Write) -> Result<(), Failure> {
    let report = evaluate(&args)?;
    match args.format {
        TableOrJson::Json => {
            let h4 = |h: DVec4| json!(h.to_array().map(clean));
            let mut value = json!({
                "matrix": json_rows(&report.matrix),
                "point": report.point.map(|(_, h)| h4(h)),
                "vector": report.vector.map(|(_, h)| h4(h)),
                "inverse": report.inverse.as_ref().map(json_rows),
            });
            match &report.homogenized {
                Some(Ok(p)) => value["homogenized"] = json!(p.to_array().map(clean)),
                Some(Err(why)) => {
                    value["homogenized"] = Value::Null;
                    value["error"] = json!(why);
                }
                None => {}
            }
            writeln!(out, "{value}")?;
        }
        TableOrJson::Table => {
            writeln!(out, "M = {}", report.label)?;
            write_rows(out, &report.matrix)?;
            match &report.inverse {
                Some(inverse) => {
                    writeln!(out, "M⁻¹")?;
                    write_rows(out, inverse)?;
                }
                None => writeln!(out, "M⁻¹: none (M is singular or too close to it)")?,
            }
            if let Some((p, h)) = report.point {
                writeln!(
                    out,
                    "M·p = {}   for p = {}",
                    tuple(&h.to_array()),
                    tuple(&p.extend(1.0).to_array())
                )?;
            }
            match &report.homogenized {
                Some(Ok(p)) => writeln!(out, "homogenized (÷w) = {}", tuple(&p.to_array()))?,
                Some(Err(why)) => writeln!(out, "homogenized (÷w): none, {why}")?,
                None => {}
            }
            if let Some((v, h)) = report.vector {
                writeln!(
                    out,
                    "M·v = {}   for v = {}",
                    tuple(&h.to_array()),
                    tuple(&v.extend(0.0).to_array())
                )?;
            }
        }
    }
    match report.homogenized {
        Some(Err(why)) => Err(Failure::Input(why)),
        _ => Ok(()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tiny_and_huge_cells_are_scientific_and_labels_echo_the_input() {
        assert_eq!(cell(1e-9), "1e-9");
        assert_eq!(cell(-2.5e-5), "-0.000025");
        assert_eq!(cell(-2.5e-7), "-2.5e-7");
        assert_eq!(cell(1e9), "1000000000");
        assert_eq!(cell(12345678.9), "12345678.9");
        assert_eq!(cell(1e300), "1e300");
        assert_eq!(cell(0.5), "0.5");
        assert_eq!(cell(-0.0), "0");
        assert_eq!(cell(1e-4), "0.0001");
        let label = |x| Factor::RotateZ(x).to_string();
        assert_eq!(label(1.23456789), "Rz(1.23456789)");
        assert_eq!(label(1e-9), "Rz(1e-9)");
        assert_eq!(label(1e-300), "Rz(1e-300)");
        assert_eq!(label(33.0), "Rz(33)");
        assert_eq!(
            Factor::Translate(DVec3::new(1e9, 0.1234567, -0.0)).to_string(),
            "T(1000000000, 0.1234567, 0)"
        );
    }
}
