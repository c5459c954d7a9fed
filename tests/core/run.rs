//! The `rasterlab` binary run as a user would, for the `cli*` modules.

use std::io::Write;
use std::process::{Command, Output, Stdio};

/// Runs `rasterlab ARGS…` and returns what it printed and its status.
pub fn rasterlab(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_rasterlab"))
        .args(args)
        .output()
        .expect("the binary runs")
}

/// Runs `rasterlab ARGS…` with `input` on standard input, written from a thread that stops
/// quietly when the program has read enough and closed it.
pub fn rasterlab_with_input(args: &[&str], input: &[u8]) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_rasterlab"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the binary runs");
    let mut stdin = child.stdin.take().expect("piped");
    let input = input.to_vec();
    let writer = std::thread::spawn(move || {
        let _closed_early = stdin.write_all(&input);
    });
    let out = child.wait_with_output().expect("the binary ends");
    writer.join().expect("the writer ends");
    out
}

/// Runs `rasterlab ARGS…`, which must succeed, and parses its standard output as JSON.
pub fn json(args: &[&str]) -> serde_json::Value {
    let out = rasterlab(args);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("valid JSON")
}

/// Runs `rasterlab ARGS…`, which must be refused as every command refuses bad input: exit
/// status 2, nothing on standard output, one line on standard error naming the program. Returns
/// that line.
pub fn refusal(args: &[&str]) -> String {
    let out = rasterlab(args);
    assert_eq!(out.status.code(), Some(2), "{args:?}");
    assert!(out.stdout.is_empty(), "{args:?}");
    let err = String::from_utf8(out.stderr).expect("utf-8");
    assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
    assert!(err.starts_with("rasterlab: "), "{args:?}: {err}");
    err
}

/// [`refusal`], whose message must contain `needle`.
pub fn assert_refused(args: &[&str], needle: &str) {
    let err = refusal(args);
    assert!(err.contains(needle), "{args:?}: {err}");
}
