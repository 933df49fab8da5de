//! `cargo run -p glgen`: regenerates the committed generated files.
//! `cargo run -p glgen -- src/gl.rs ...` rewrites only the files named.

use std::path::Path;

fn main() {
    // tools/glgen -> workspace root, so this works from any current directory.
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let root = root.canonicalize().expect("workspace root");
    let only: Vec<String> = std::env::args().skip(1).collect();
    for (rel, content) in glgen::generate(&root) {
        if !only.is_empty() && !only.iter().any(|o| Path::new(o) == rel) {
            continue;
        }
        let path = root.join(&rel);
        let old = std::fs::read_to_string(&path).ok();
        if old.as_deref() == Some(content.as_str()) {
            continue;
        }
        if let Some(dir) = path.parent() {
            std::fs::create_dir_all(dir).expect("creating output folder");
        }
        std::fs::write(&path, &content).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        println!("wrote {}", rel.display());
    }
}
