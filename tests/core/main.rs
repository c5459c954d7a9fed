//! The core library and the CLI, one module per topic. One test binary, so the crate and its
//! dependencies are linked once.

mod accuracy;
mod achromatic;
mod animation;
mod architecture;
mod check_table;
mod circles;
mod cli_bench;
mod cli_check;
mod cli_color;
mod cli_deck;
mod cli_exercise;
mod cli_export;
mod cli_numbers;
mod cli_shade;
mod cli_trace;
mod cli_transform;
mod colour;
mod deck;
mod exercise;
mod explain;
mod lanes;
mod lines;
mod link;
mod qr;
mod reshade;
mod run;
mod shade;
mod space;
mod transforms;
mod viewing;

/// proptest's configuration for these tests: its defaults, with the failing cases it finds kept
/// in proptest-regressions/tests/ beside the library's (proptest-regressions/<module>.txt) rather
/// than in tests/proptest-regressions/, where its default puts them for a test binary whose root
/// is tests/core/main.rs. One folder holds every seed to commit, and each is re-run first.
pub fn proptest_config() -> proptest::test_runner::Config {
    use proptest::test_runner::{Config, FileFailurePersistence};
    Config {
        // Relative to tests/, the parent of this binary's root folder.
        failure_persistence: Some(Box::new(FileFailurePersistence::SourceParallel(
            "../proptest-regressions/tests",
        ))),
        ..Config::default()
    }
}

/// [`proptest_config`] with `cases` cases.
pub fn proptest_config_with_cases(cases: u32) -> proptest::test_runner::Config {
    proptest::test_runner::Config {
        cases,
        ..proptest_config()
    }
}

#[test]
fn the_committed_regressions_of_these_tests_are_read() {
    let persistence = proptest_config()
        .failure_persistence
        .expect("persistence is on");
    // What the proptest! macro passes for tests/core/lanes.rs, whose seeds are committed.
    let seeds = persistence.load_persisted_failures2(Some("tests/core/lanes.rs"));
    assert!(
        !seeds.is_empty(),
        "proptest reads proptest-regressions/tests/lanes.txt"
    );
}
