//! libsoftgl.so must export every GL 1.0–1.5 entry point of
//! registry/gl15-entry-points.txt (implemented or a GL_INVALID_OPERATION
//! stub from capi/src/missing.rs) and the 13 OSMesa functions: a program
//! linked against Mesa must never fail to load on softgl for lack of a
//! symbol.

use std::collections::BTreeSet;
use std::process::Command;

const OSMESA: [&str; 13] = [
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

/// Names of the defined dynamic function symbols of `lib`.
fn exported(lib: &std::path::Path) -> BTreeSet<String> {
    let out = Command::new("nm")
        .args(["-D", "--defined-only"])
        .arg(lib)
        .output()
        .expect("running nm (binutils)");
    assert!(
        out.status.success(),
        "nm failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout)
        .lines()
        .filter_map(|l| {
            // "ADDRESS TYPE NAME"; functions are T (text) or i (ifunc).
            let mut f = l.split_whitespace();
            let (_, ty, name) = (f.next()?, f.next()?, f.next()?);
            matches!(ty, "T" | "t" | "i").then(|| name.split('@').next().unwrap().to_string())
        })
        .collect()
}

fn check(lib: &std::path::Path) {
    let list =
        std::fs::read_to_string(softgl_harness::root().join("registry/gl15-entry-points.txt"))
            .expect("reading registry/gl15-entry-points.txt");
    let want: Vec<&str> = list
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.starts_with('#'))
        .filter_map(|l| l.split_whitespace().nth(1))
        .chain(OSMESA)
        .collect();
    assert!(
        want.len() > 400,
        "entry-point list looks truncated ({} names)",
        want.len()
    );
    let have = exported(lib);
    let missing: Vec<&str> = want
        .iter()
        .copied()
        .filter(|n| !have.contains(*n))
        .collect();
    assert!(
        missing.is_empty(),
        "{} does not export {} of {} required functions: {}",
        lib.display(),
        missing.len(),
        want.len(),
        missing.join(" ")
    );
}

#[test]
fn libsoftgl_exports_every_entry_point() {
    let dir = softgl_harness::build_softgl();
    check(&dir.join("libsoftgl.so"));
    // Mesa's name for the same library, which -lOSMesa programs load.
    check(&dir.join("osmesa/libOSMesa.so.8"));
}

/// Every GL 1.0–1.5 core entry point (all but the optional imaging subset)
/// is implemented: none is one of capi/src/missing.rs's placeholders that
/// only record GL_INVALID_OPERATION (softgl issue 6: 452 of 452).
#[test]
fn no_core_entry_point_is_a_placeholder() {
    let root = softgl_harness::root();
    let list = std::fs::read_to_string(root.join("registry/gl15-entry-points.txt"))
        .expect("reading registry/gl15-entry-points.txt");
    let core: Vec<&str> = list
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.starts_with('#'))
        .filter_map(|l| {
            let mut f = l.split_whitespace();
            let (version, name) = (f.next()?, f.next()?);
            (version != "imaging").then_some(name)
        })
        .collect();
    assert_eq!(core.len(), 452, "GL 1.5 has 452 core entry points");
    let missing = std::fs::read_to_string(root.join("capi/src/missing.rs"))
        .expect("reading capi/src/missing.rs");
    let stubs: BTreeSet<&str> = missing
        .lines()
        .filter_map(|l| l.split("extern \"C\" fn ").nth(1))
        .filter_map(|r| r.split('(').next())
        .collect();
    assert!(
        stubs.len() >= 32,
        "missing.rs parse found {} stubs",
        stubs.len()
    );
    let placeholders: Vec<&str> = core.iter().copied().filter(|n| stubs.contains(n)).collect();
    assert!(
        placeholders.is_empty(),
        "core entry points still placeholders: {}",
        placeholders.join(" ")
    );
}
