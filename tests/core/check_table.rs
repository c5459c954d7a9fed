//! "Check my table" on whole tables: the trace's own rows, written in every form the reader
//! accepts, always check right; one changed cell is reported at exactly its row and column.

use glam::IVec2;
use proptest::prelude::*;
use rasterlab::cli::{Format, write_circle_trace, write_line_trace};
use rasterlab::lessons::check::{CheckTable, Column, Report, Wrong, check};
use rasterlab::raster::circle::{CircleTrace, CircleVariant};
use rasterlab::raster::line::{Choice, LineTrace, TieRule};
use rasterlab::raster::step_table::{DecisionRow, StepTrace};

/// How a student lays a table out.
#[derive(Clone, Copy, Debug)]
struct Style {
    separator: &'static str,
    header: bool,
    k: bool,
    end_row: bool,
}

fn style() -> impl Strategy<Value = Style> {
    (
        prop::sample::select(vec![" ", "  ", "\t", ",", ", ", ";"]),
        any::<bool>(),
        any::<bool>(),
        any::<bool>(),
    )
        .prop_map(|(separator, header, k, end_row)| Style {
            separator,
            header,
            k,
            end_row,
        })
}

/// Each row's cells `k x y d choice`, from the step table's own rows (and the last pixel's,
/// `k x y - end`, when `end_row`).
fn cells<T: StepTrace<Row = DecisionRow<D>>, D: std::fmt::Display>(
    trace: &T,
    end: Option<(u64, IVec2)>,
) -> Vec<Vec<String>> {
    let mut rows: Vec<Vec<String>> = trace.rows().map(|(k, row)| row.cells(k).to_vec()).collect();
    if let Some((k, at)) = end {
        rows.push(vec![
            k.to_string(),
            at.x.to_string(),
            at.y.to_string(),
            "-".into(),
            "end".into(),
        ]);
    }
    rows
}

fn written(rows: &[Vec<String>], style: Style) -> String {
    let skip = usize::from(!style.k);
    let mut text = String::new();
    if style.header {
        text += &["k", "x", "y", "d", "choice"][skip..].join(style.separator);
        text += "\n";
    }
    for row in rows {
        text += &row[skip..].join(style.separator);
        text += "\n";
    }
    text
}

fn checked<T: CheckTable>(trace: &T, text: &str) -> Result<Report, TestCaseError> {
    check(trace, text).map_err(|e| TestCaseError::fail(format!("{e}\n{text}")))
}

/// `rows` with the cell at (`row`, `column`) changed to another value of its kind.
fn changed(
    rows: &[Vec<String>],
    row: usize,
    column: usize,
    other_choice: &str,
) -> Vec<Vec<String>> {
    let mut rows = rows.to_vec();
    let cell = &mut rows[row][column];
    *cell = match column {
        3 if cell.as_str() == "-" => "0".to_owned(),
        3 => cell
            .parse::<f64>()
            .map(|d| (d + 1.0).to_string())
            .unwrap_or_default(),
        4 if cell.as_str() == "end" => "E".to_owned(),
        4 => other_choice.to_owned(),
        _ => (cell.parse::<i64>().unwrap_or_default() + 1).to_string(),
    };
    rows
}

/// Checks both properties for one trace written in `style`.
fn check_both<T: CheckTable>(
    trace: &T,
    rows: &[Vec<String>],
    style: Style,
    pick: (usize, usize),
    other_choice: impl Fn(&str) -> String,
) -> Result<(), TestCaseError> {
    let text = written(rows, style);
    let report = checked(trace, &text)?;
    prop_assert!(report.all_right(), "{report}\n{text}");
    prop_assert_eq!(report.right, rows.len());
    let row = pick.0 % rows.len();
    let first = usize::from(!style.k);
    let column = first + pick.1 % (5 - first);
    let other = other_choice(&rows[row][4]);
    let wrong = written(&changed(rows, row, column, &other), style);
    let report = checked(trace, &wrong)?;
    let mistake = report.mistake.clone();
    prop_assert!(mistake.is_some(), "{report}\n{wrong}");
    let mistake = mistake.unwrap_or_else(|| unreachable!("asserted"));
    prop_assert_eq!(mistake.row, row + 1, "{}\n{}", report, wrong);
    match mistake.wrong {
        Wrong::Cell {
            index, column: c, ..
        } => {
            prop_assert_eq!(index, column - first, "{}\n{}", report, wrong);
            let names = [Column::K, Column::X, Column::Y, Column::D, Column::Choice];
            prop_assert_eq!(c, names[column]);
        }
        other => prop_assert!(false, "{:?}\n{}", other, wrong),
    }
    prop_assert_eq!(report.right, rows.len() - 1);
    Ok(())
}

fn tie_rule() -> impl Strategy<Value = TieRule> {
    prop::sample::select(TieRule::ALL.to_vec())
}

fn variant() -> impl Strategy<Value = CircleVariant> {
    prop::sample::select(CircleVariant::ALL.to_vec())
}

proptest! {
    #![proptest_config(crate::proptest_config_with_cases(300))]

    #[test]
    fn a_line_s_own_table_checks_right_and_one_change_is_found(
        from in (-30i32..30, -30i32..30),
        to in (-30i32..30, -30i32..30),
        tie in tie_rule(),
        style in style(),
        pick in (any::<usize>(), any::<usize>()),
    ) {
        let trace = LineTrace::new(IVec2::from(from), IVec2::from(to), tie);
        let end_row = style.end_row || trace.decision_count() == 0;
        let end = trace.step(trace.decision_count()).filter(|_| end_row).map(|s| (s.k, s.pixel));
        let rows = cells(&trace, end);
        let other = |choice: &str| {
            let [straight, diagonal] = [Choice::Straight, Choice::Diagonal]
                .map(|c| trace.choice_name(c));
            if choice == straight { diagonal } else { straight }.to_owned()
        };
        check_both(&trace, &rows, style, pick, other)?;
        // The CLI's own aligned table, last row and all.
        let mut cli = Vec::new();
        write_line_trace(&mut cli, &trace, Format::Table)
            .map_err(|e| TestCaseError::fail(e.to_string()))?;
        let report = checked(&trace, &String::from_utf8_lossy(&cli))?;
        prop_assert!(report.all_right(), "{}", report);
    }

    #[test]
    fn a_circle_s_own_table_checks_right_and_one_change_is_found(
        radius in 0i64..60,
        center in (-30i32..30, -30i32..30),
        variant in variant(),
        style in style(),
        pick in (any::<usize>(), any::<usize>()),
    ) {
        let trace = CircleTrace::new(IVec2::from(center), radius, variant)
            .map_err(|e| TestCaseError::fail(e.to_string()))?;
        let end_row = style.end_row || trace.decision_count() == 0;
        let end = trace.step(trace.decision_count()).filter(|_| end_row).map(|s| (s.k, s.offset));
        let rows = cells(&trace, end);
        let other = |choice: &str| if choice == "E" { "SE" } else { "E" }.to_owned();
        check_both(&trace, &rows, style, pick, other)?;
        let mut cli = Vec::new();
        write_circle_trace(&mut cli, &trace, Format::Table)
            .map_err(|e| TestCaseError::fail(e.to_string()))?;
        let report = checked(&trace, &String::from_utf8_lossy(&cli))?;
        prop_assert!(report.all_right(), "{}", report);
    }
}
