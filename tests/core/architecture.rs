//! docs/ARCHITECTURE.md's code map names every module under `src/`, and nothing that is gone:
//! each folder holding Rust files has one row, whose modules are exactly its files.

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

const ARCHITECTURE: &str = include_str!("../../docs/ARCHITECTURE.md");

/// The code map's rows: folder (`src/shade/render/`) → the modules its second column names.
fn map_rows() -> BTreeMap<String, BTreeSet<String>> {
    let ticked = |cell: &str| -> Vec<String> {
        cell.split('`')
            .skip(1)
            .step_by(2)
            .map(str::to_string)
            .collect()
    };
    ARCHITECTURE
        .lines()
        .filter(|line| line.starts_with("| `src/"))
        .filter_map(|line| {
            let cells: Vec<&str> = line.split('|').collect();
            let folder = ticked(cells.get(1)?).into_iter().next()?;
            Some((folder, ticked(cells.get(2)?).into_iter().collect()))
        })
        .collect()
}

/// Every folder under `dir` that holds Rust files → its modules (file stems).
fn folders(dir: &Path, name: &str, out: &mut BTreeMap<String, BTreeSet<String>>) {
    let mut modules = BTreeSet::new();
    let mut entries: Vec<_> = std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|entry| entry.expect("a directory entry").path())
        .collect();
    entries.sort();
    for path in entries {
        let file = path
            .file_name()
            .and_then(|f| f.to_str())
            .unwrap_or_default();
        if path.is_dir() {
            folders(&path, &format!("{name}{file}/"), out);
        } else if let Some(stem) = file.strip_suffix(".rs") {
            modules.insert(stem.to_string());
        }
    }
    if !modules.is_empty() {
        out.insert(name.to_string(), modules);
    }
}

#[test]
fn the_code_map_names_every_module_and_no_other() {
    let mut actual = BTreeMap::new();
    folders(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join("src"),
        "src/",
        &mut actual,
    );
    let map = map_rows();
    assert!(actual.len() > 10, "src/ was read: {actual:?}");
    for (folder, modules) in &actual {
        let Some(named) = map.get(folder) else {
            panic!("docs/ARCHITECTURE.md's code map has no row for {folder}");
        };
        let missing: Vec<_> = modules.difference(named).collect();
        let gone: Vec<_> = named.difference(modules).collect();
        assert!(
            missing.is_empty() && gone.is_empty(),
            "{folder}: the code map does not name {missing:?}, and names {gone:?}, which are not there"
        );
    }
    let stale: Vec<_> = map.keys().filter(|f| !actual.contains_key(*f)).collect();
    assert!(
        stale.is_empty(),
        "the code map names folders that are gone: {stale:?}"
    );
}
