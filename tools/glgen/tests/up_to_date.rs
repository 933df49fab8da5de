//! The committed generated files must be exactly what glgen produces now,
//! so a registry, entry-point or capi change cannot leave them stale.

use std::path::Path;

#[test]
fn generated_files_are_up_to_date() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let mut stale = Vec::new();
    for (rel, want) in glgen::generate(&root) {
        let have = std::fs::read_to_string(root.join(&rel)).unwrap_or_default();
        if have != want {
            stale.push(rel.display().to_string());
        }
    }
    assert!(
        stale.is_empty(),
        "out of date: {} — run `cargo run -p glgen` from the workspace root and commit the result",
        stale.join(", ")
    );
}
