//! include/GL/gl.h and include/GL/osmesa.h must compile cleanly as strict
//! C89 and C++98, alone and together with the system's Mesa headers (in
//! either order), since C programs include them in all those ways.

use std::path::{Path, PathBuf};
use std::process::Command;

fn include_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../include")
}

/// Compiles `src` with `compiler` and `flags`; panics with the diagnostics.
fn compile(compiler: &str, flags: &[&str], name: &str, src: &str) {
    let dir = std::env::temp_dir().join(format!("glgen-headers-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join(name);
    std::fs::write(&file, src).unwrap();
    let out = Command::new(compiler)
        .args(flags)
        .arg("-I")
        .arg(include_dir())
        .arg("-c")
        .arg(&file)
        .arg("-o")
        .arg(dir.join(format!("{name}.o")))
        .output()
        .unwrap_or_else(|e| panic!("running {compiler}: {e}"));
    assert!(
        out.status.success(),
        "{compiler} {flags:?} {name} failed:\n{}\n--- source ---\n{src}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// Uses a token and entry point of every section, and the OSMesa API, so
/// a broken declaration anywhere is an error (not just an unused one).
const USE_ALL: &str = r#"
#include <GL/gl.h>
#include <GL/osmesa.h>
int use_all(void)
{
    const GLubyte *v = glGetString(GL_VERSION);
    PFNGLBLENDCOLORPROC bc = glBlendColor;
    PFNGLMAPBUFFERPROC mb = glMapBuffer;
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    OSMESAproc p = OSMesaGetProcAddress("glClear");
    GLsizeiptr size = 4;
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 1, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glActiveTexture(GL_TEXTURE1);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE, GL_ONE, GL_ZERO);
    glBufferData(GL_ARRAY_BUFFER, size, NULL, GL_STATIC_DRAW);
    glColorTable(GL_COLOR_TABLE, GL_RGBA, 256, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    return (v != NULL) + (bc != NULL) + (mb != NULL) + (c != NULL) + (p != NULL)
        + GL_VERSION_1_1 + GL_VERSION_1_2 + GL_VERSION_1_3 + GL_VERSION_1_4
        + GL_VERSION_1_5 + GL_ARB_imaging + OSMESA_MAJOR_VERSION;
}
"#;

const C89: [&str; 4] = ["-std=c89", "-pedantic", "-Wall", "-Werror"];
const CXX98: [&str; 4] = ["-std=c++98", "-pedantic", "-Wall", "-Werror"];

#[test]
fn strict_c89() {
    compile("gcc", &C89, "use_all.c", USE_ALL);
    compile(
        "gcc",
        &[&C89[..], &["-Wextra"]].concat(),
        "use_all_extra.c",
        USE_ALL,
    );
}

#[test]
fn strict_cxx98() {
    compile("g++", &CXX98, "use_all.cpp", USE_ALL);
}

#[test]
fn twice_is_harmless() {
    let src = format!("#include <GL/gl.h>\n#include <GL/gl.h>\n#include <GL/osmesa.h>\n{USE_ALL}");
    compile("gcc", &C89, "twice.c", &src);
}

/// Ours first, then the system's glext.h (later versions only) and Mesa's
/// gl.h (skipped by the shared guard); and the system's gl.h first, which
/// must make ours a no-op. Skipped where Mesa's headers are not installed.
#[test]
fn coexists_with_system_headers() {
    let sys_gl = Path::new("/usr/include/GL/gl.h");
    let sys_ext = Path::new("/usr/include/GL/glext.h");
    if !sys_gl.exists() || !sys_ext.exists() {
        eprintln!("no system GL headers; skipped");
        return;
    }
    let ours = include_dir().join("GL/gl.h");
    let ours_first = format!(
        "#include \"{}\"\n#include \"{}\"\n#include \"{}\"\n\
         int f(void) {{ PFNGLUSEPROGRAMPROC p = 0; return (p == 0) + GL_TRIANGLES; }}\n",
        ours.display(),
        sys_ext.display(),
        sys_gl.display()
    );
    let sys_first = format!(
        "#include \"{}\"\n#include \"{}\"\nint f(void) {{ return GL_TRIANGLES; }}\n",
        sys_gl.display(),
        ours.display()
    );
    for (name, src) in [("ours_first", &ours_first), ("sys_first", &sys_first)] {
        compile("gcc", &C89, &format!("{name}.c"), src);
        compile("g++", &CXX98, &format!("{name}.cpp"), src);
    }
}
