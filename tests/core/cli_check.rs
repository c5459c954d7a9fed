//! `rasterlab check line` and `check circle`, run as a user would, the table on standard input.

use std::process::Output;
use std::time::{Duration, Instant};

/// Runs `rasterlab ARGS…` with `table` on standard input.
fn check(args: &[&str], table: &[u8]) -> Output {
    crate::run::rasterlab_with_input(args, table)
}

/// The table `rasterlab trace ARGS…` prints.
fn trace(args: &[&str]) -> Vec<u8> {
    let out = crate::run::rasterlab(&[&["trace"], args].concat());
    assert!(out.status.success());
    out.stdout
}

fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

const LINE: [&str; 6] = ["check", "line", "0", "0", "8", "3"];

#[test]
fn the_trace_s_own_tables_check_right() {
    for format in ["table", "csv"] {
        let table = trace(&["line", "0", "0", "8", "3", "--format", format]);
        let out = check(&LINE, &table);
        assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
        let expected = if format == "table" {
            "9 of 9"
        } else {
            "8 of 8"
        };
        assert_eq!(text(&out.stdout), format!("{expected} rows right\n"));
    }
    let args = ["circle", "7", "--center=-5,3", "--variant", "integer"];
    let table = trace(&args);
    let out = check(&[&["check"], &args[..]].concat(), &table);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
}

#[test]
fn a_wrong_row_exits_1_and_explains_that_step() {
    // The notes' Figure 3 for R = 10 by hand, with d += 2x + 3 slipped at (2, 10): 7 − 0.75
    // written as 5.25.
    let table = "x y d choice\n0 10 -35/4 E\n1 10 −5.75 E\n2 10 -0.75 E\n3 10 5.25 SE\n";
    let out = check(&["check", "circle", "10"], table.as_bytes());
    assert_eq!(out.status.code(), Some(1), "{}", text(&out.stderr));
    let stdout = text(&out.stdout);
    let mut lines = stdout.lines();
    assert_eq!(lines.next(), Some("row 4: d is 6.25, not '5.25'"));
    assert_eq!(lines.next(), Some("Step 3 of 7"));
    assert!(stdout.contains("(3, 10)"), "{stdout}");
    assert!(
        stdout.ends_with("3 of 7 rows right; the table stops after row 4\n"),
        "{stdout}"
    );
    // The default tie rule is the notes': at k = 3 a straight step is wrong.
    let figure_1 = text(&trace(&["line", "0", "0", "8", "3"])).replace(" 0  NE", " 0  E");
    let out = check(&LINE, figure_1.as_bytes());
    assert_eq!(out.status.code(), Some(1));
    assert!(
        text(&out.stdout).starts_with("row 4: choice is NE, not 'E'\n"),
        "{}",
        text(&out.stdout)
    );
    let straight = [&LINE[..], &["--tie", "straight"]].concat();
    let out = check(&straight, figure_1.as_bytes());
    assert_eq!(out.status.code(), Some(1));
    assert!(
        text(&out.stdout).starts_with("row 5: "),
        "{}",
        text(&out.stdout)
    );
}

#[test]
fn a_table_that_cannot_be_read_exits_2_with_one_line() {
    let ten_mb = vec![b'7'; 10 << 20];
    let cases: [(&[u8], &str); 6] = [
        (&ten_mb, "larger than 1 MiB"),
        (b"", "the table is empty"),
        (b"k x y d choice\n", "a header and no rows"),
        (b"\x89PNG\r\n\x1a\n\0\0\0\rIHDR", "not UTF-8"),
        (b"0 0 0\n", "line 1 has 3 cells"),
        (b"0 0 0 1e308 E\n", "column d: '1e308' is not a number"),
    ];
    for (table, needle) in cases {
        let start = Instant::now();
        let out = check(&LINE, table);
        assert!(start.elapsed() < Duration::from_secs(1), "{needle}");
        assert_eq!(out.status.code(), Some(2), "{needle}");
        assert!(out.stdout.is_empty(), "{needle}");
        let err = text(&out.stderr);
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(
            err.starts_with("rasterlab: ") && err.contains(needle),
            "{needle}: {err}"
        );
    }
}
