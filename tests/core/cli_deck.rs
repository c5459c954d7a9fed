//! `rasterlab deck FILE`, run as a user would.

use crate::run::{assert_refused, rasterlab};

const SAMPLE: &str = "assets/decks/lines_and_circles.ron";

/// A file in a fresh folder of its own, holding `text`.
fn file_with(name: &str, text: &str) -> std::path::PathBuf {
    let dir =
        std::env::temp_dir().join(format!("rasterlab-cli-deck-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let path = dir.join(format!("{name}.ron"));
    std::fs::write(&path, text).expect("written");
    path
}

#[test]
fn the_sample_deck_prints_one_line_per_slide() {
    let out = rasterlab(&["deck", SAMPLE]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(out.stderr.is_empty());
    let text = String::from_utf8(out.stdout).expect("utf-8");
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 5, "{text}");
    assert!(lines[0].starts_with("1  Figure 1's line, before the first decision  #v1/lines/"));
    assert!(
        lines[1].starts_with("2  ") && lines[1].contains("/step=3/"),
        "{}",
        lines[1]
    );
    assert!(lines[3].starts_with("4  The circle with R = 10  #v1/circles/"));
    for line in lines {
        let link = line.rsplit("  ").next().expect("a link");
        let opened = rasterlab::link::decode(link).expect("opens");
        assert_eq!(opened.problem, None, "{line}");
    }
}

#[test]
fn a_damaged_slide_is_named_and_the_rest_prints_with_status_1() {
    let text = std::fs::read_to_string(SAMPLE)
        .expect("the sample")
        .replace("#v1/circles/center=0,0/r=10", "#v1/nothing/r=10");
    let path = file_with("damaged", &text);
    let out = rasterlab(&["deck", path.to_str().expect("utf-8")]);
    assert_eq!(out.status.code(), Some(1));
    let stdout = String::from_utf8(out.stdout).expect("utf-8");
    let numbers: Vec<&str> = stdout
        .lines()
        .filter_map(|l| l.split("  ").next())
        .collect();
    assert_eq!(numbers, ["1", "2", "3", "5"], "{stdout}");
    let stderr = String::from_utf8(out.stderr).expect("utf-8");
    assert_eq!(stderr.lines().count(), 1, "{stderr}");
    assert!(
        stderr.contains("slide 4: ") && stderr.contains("'nothing'"),
        "{stderr}"
    );
    std::fs::remove_dir_all(path.parent().expect("folder")).expect("cleanup");
}

#[test]
fn a_title_with_line_breaks_is_still_one_line() {
    let path = file_with(
        "breaks",
        "(version: 1, slides: [(title: \"Two\\nlines\", link: \"#v1/lines/step=3\")])",
    );
    let out = rasterlab(&["deck", path.to_str().expect("utf-8")]);
    assert_eq!(out.status.code(), Some(0));
    let stdout = String::from_utf8(out.stdout).expect("utf-8");
    assert_eq!(stdout.lines().count(), 1, "{stdout}");
    assert!(stdout.starts_with("1  Two lines  #v1/lines/"), "{stdout}");
    std::fs::remove_dir_all(path.parent().expect("folder")).expect("cleanup");
}

#[test]
fn a_file_that_is_not_a_deck_is_refused_in_one_line() {
    assert_refused(&["deck", "assets/scenes/teapot.ron"], "not a deck");
    assert_refused(&["deck", "no/such/deck.ron"], "deck.ron");
}

#[test]
fn with_link_the_whole_decks_link_follows_and_opens_the_same_slides() {
    let out = rasterlab(&["deck", SAMPLE, "--link"]);
    assert_eq!(out.status.code(), Some(0));
    let text = String::from_utf8(out.stdout).expect("utf-8");
    let last = text.lines().last().expect("a line");
    let link = last.strip_prefix("deck  ").expect("the deck's line last");
    let opened = rasterlab::link::deck::Deck::from_link(link).expect("a deck's link");
    let file = rasterlab::link::deck::Deck::load(std::path::Path::new(SAMPLE)).expect("sample");
    assert_eq!(opened.deck(), file.deck());
    assert_eq!(text.lines().count(), 6, "{text}");
}
