//! Which entry points the C ABI crate implements by hand: every
//! `extern "C" fn NAME` in `capi/src/**/*.rs` except the generated files.

use std::collections::BTreeSet;
use std::path::Path;

/// Files glgen writes itself; what they define is not "implemented".
const GENERATED: [&str; 2] = ["missing.rs", "types.rs"];

fn walk(dir: &Path, out: &mut Vec<std::path::PathBuf>) {
    let Ok(rd) = std::fs::read_dir(dir) else {
        return;
    };
    let mut entries: Vec<_> = rd.filter_map(Result::ok).map(|e| e.path()).collect();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            walk(&p, out);
        } else if p.extension().is_some_and(|e| e == "rs") {
            out.push(p);
        }
    }
}

/// The names of `extern "C" fn`s defined in `src` (line comments ignored, so
/// a commented-out function does not count as implemented).
pub fn extern_fns(src: &str) -> Vec<String> {
    let mut out = Vec::new();
    for line in src.lines() {
        let code = match line.find("//") {
            Some(i) => &line[..i],
            None => line,
        };
        let mut rest = code;
        while let Some(i) = rest.find("extern \"C\" fn ") {
            rest = &rest[i + "extern \"C\" fn ".len()..];
            let name: String = rest
                .chars()
                .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
                .collect();
            if !name.is_empty() {
                out.push(name);
            }
        }
    }
    out
}

pub fn implemented(root: &Path) -> BTreeSet<String> {
    let dir = root.join("capi/src");
    let top_generated: Vec<_> = GENERATED.iter().map(|g| dir.join(g)).collect();
    let mut files = Vec::new();
    walk(&dir, &mut files);
    let mut set = BTreeSet::new();
    for f in files {
        if top_generated.contains(&f) {
            continue;
        }
        let s = std::fs::read_to_string(&f).unwrap_or_else(|e| panic!("{}: {e}", f.display()));
        set.extend(extern_fns(&s));
    }
    set
}

#[cfg(test)]
mod tests {
    #[test]
    fn finds_extern_fns() {
        let src = "#[no_mangle]\npub unsafe extern \"C\" fn glVertex3f(x: f32) {}\n\
                   // pub extern \"C\" fn glNope() {}\nextern \"C\" fn OSMesaFoo() {}";
        assert_eq!(super::extern_fns(src), vec!["glVertex3f", "OSMesaFoo"]);
    }
}
