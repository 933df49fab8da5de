//! glgen: generates softgl's GL constants, C header, C ABI stubs and README
//! feature table from the vendored Khronos registry (`registry/gl.xml`) and
//! the GL 1.0–1.5 entry-point list (`registry/gl15-entry-points.txt`).
//!
//! Everything is computed in memory by [`generate`], so the `up_to_date`
//! test can compare it with the committed files.

use std::collections::{BTreeSet, HashSet};
use std::path::{Path, PathBuf};

mod c_header;
mod ctype;
mod readme;
pub mod registry;
mod rust_out;
mod scan;

use registry::{Command, EnumDef, Registry};

/// The OSMesa entry points the C library must export (Mesa's osmesa.h).
pub const OSMESA_FUNCTIONS: [&str; 13] = [
    "OSMesaCreateContext",
    "OSMesaCreateContextExt",
    "OSMesaCreateContextAttribs",
    "OSMesaDestroyContext",
    "OSMesaMakeCurrent",
    "OSMesaGetCurrentContext",
    "OSMesaPixelStore",
    "OSMesaGetIntegerv",
    "OSMesaGetDepthBuffer",
    "OSMesaGetColorBuffer",
    "OSMesaGetProcAddress",
    "OSMesaColorClamp",
    "OSMesaPostprocess",
];

/// A group of tokens and entry points that the header guards as a unit
/// (`GL_VERSION_1_2`, `GL_ARB_imaging`, ...).
pub struct Section {
    /// The guard macro, e.g. `GL_VERSION_1_1`.
    pub macro_name: &'static str,
    /// Heading used in the README.
    pub title: &'static str,
    /// Tokens first introduced here, in registry order.
    pub enums: Vec<EnumDef>,
    /// Entry points of the list tagged with this section, in list order.
    pub commands: Vec<Command>,
}

/// The GL 1.0–1.5 API as glgen sees it.
pub struct Api {
    pub sections: Vec<Section>,
}

/// Sections in header order. GL 1.0 has no macro of its own in gl.h (Mesa
/// folds it into GL_VERSION_1_1, and so does the entry-point list), and
/// ARB_imaging comes last so that tokens it shares with core 1.4
/// (GL_BLEND_COLOR, GL_FUNC_ADD, ...) stay in their core section.
const SECTIONS: [(&str, &str, &[&str], &str); 6] = [
    ("GL_VERSION_1_1", "OpenGL 1.0 / 1.1", &["1.0", "1.1"], "1.1"),
    ("GL_VERSION_1_2", "OpenGL 1.2", &["1.2"], "1.2"),
    ("GL_VERSION_1_3", "OpenGL 1.3", &["1.3"], "1.3"),
    ("GL_VERSION_1_4", "OpenGL 1.4", &["1.4"], "1.4"),
    ("GL_VERSION_1_5", "OpenGL 1.5", &["1.5"], "1.5"),
    (
        "GL_ARB_imaging",
        "ARB_imaging (optional imaging subset)",
        &[],
        "imaging",
    ),
];

/// Reads `registry/gl15-entry-points.txt`: `(tag, name)` per line.
pub fn entry_points(root: &Path) -> Vec<(String, String)> {
    let p = root.join("registry/gl15-entry-points.txt");
    let s = std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
    s.lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.starts_with('#'))
        .map(|l| {
            let mut it = l.split_whitespace();
            let tag = it.next().unwrap().to_string();
            let name = it.next().unwrap_or_else(|| panic!("bad line {l:?}"));
            (tag, name.to_string())
        })
        .collect()
}

impl Api {
    pub fn load(root: &Path) -> Api {
        let p = root.join("registry/gl.xml");
        let xml = std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
        let reg = Registry::parse(&xml);
        let list = entry_points(root);

        let known_tags: HashSet<&str> = SECTIONS.iter().map(|s| s.3).collect();
        for (tag, name) in &list {
            assert!(
                known_tags.contains(tag.as_str()),
                "unknown tag {tag:?} for {name} in gl15-entry-points.txt"
            );
        }

        let mut seen = HashSet::new();
        let mut sections = Vec::new();
        for (macro_name, title, numbers, tag) in SECTIONS {
            let mut names: Vec<&str> = Vec::new();
            for n in numbers {
                let f = reg
                    .features
                    .get(*n)
                    .unwrap_or_else(|| panic!("gl.xml has no GL {n} feature"));
                names.extend(f.enums.iter().map(String::as_str));
            }
            if macro_name == "GL_ARB_imaging" {
                let e = reg
                    .extensions
                    .get("GL_ARB_imaging")
                    .expect("gl.xml has no GL_ARB_imaging");
                names.extend(e.enums.iter().map(String::as_str));
            }
            let enums = names
                .into_iter()
                .filter(|n| seen.insert(n.to_string()))
                .map(|n| {
                    reg.enums
                        .get(n)
                        .unwrap_or_else(|| panic!("enum {n} required but not defined"))
                        .clone()
                })
                .collect();
            let commands = list
                .iter()
                .filter(|(t, _)| t == tag)
                .map(|(_, n)| {
                    reg.commands
                        .get(n)
                        .unwrap_or_else(|| panic!("{n} is not a command in gl.xml"))
                        .clone()
                })
                .collect();
            sections.push(Section {
                macro_name,
                title,
                enums,
                commands,
            });
        }
        Api { sections }
    }

    pub fn all_enums(&self) -> impl Iterator<Item = &EnumDef> {
        self.sections.iter().flat_map(|s| s.enums.iter())
    }

    pub fn all_commands(&self) -> impl Iterator<Item = &Command> {
        self.sections.iter().flat_map(|s| s.commands.iter())
    }
}

/// Formats generated Rust with the workspace's rustfmt (run from `root` so
/// any rustfmt.toml there applies): `cargo fmt` must leave the committed
/// files unchanged, or the up-to-date test would fail after every format.
fn rustfmt(root: &Path, src: String) -> String {
    use std::io::Write;
    use std::process::{Command, Stdio};
    let mut child = Command::new(std::env::var_os("RUSTFMT").unwrap_or_else(|| "rustfmt".into()))
        .args(["--edition", "2021", "--emit", "stdout"])
        .current_dir(root)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("running rustfmt (rustup component add rustfmt)");
    let mut stdin = child.stdin.take().unwrap();
    // Written from a thread so a large output cannot dead-lock on full pipes.
    let writer = std::thread::spawn(move || stdin.write_all(src.as_bytes()));
    let out = child.wait_with_output().expect("waiting for rustfmt");
    writer.join().unwrap().expect("writing to rustfmt");
    assert!(
        out.status.success(),
        "rustfmt rejected generated code:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).expect("rustfmt output is UTF-8")
}

/// Computes every generated file: `(path relative to root, contents)`.
pub fn generate(root: &Path) -> Vec<(PathBuf, String)> {
    let api = Api::load(root);
    let implemented: BTreeSet<String> = scan::implemented(root);
    let readme_path = root.join("README.md");
    let readme_old = std::fs::read_to_string(&readme_path).ok();
    vec![
        (
            PathBuf::from("src/gl.rs"),
            rustfmt(root, rust_out::gl_rs(&api)),
        ),
        (
            PathBuf::from("capi/src/types.rs"),
            rustfmt(root, rust_out::types_rs()),
        ),
        (PathBuf::from("include/GL/gl.h"), c_header::gl_h(&api)),
        (
            PathBuf::from("capi/src/missing.rs"),
            rustfmt(root, rust_out::missing_rs(&api, &implemented)),
        ),
        (
            PathBuf::from("README.md"),
            readme::update(readme_old.as_deref(), &api, &implemented),
        ),
    ]
}
