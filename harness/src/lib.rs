//! Shared plumbing for the C-level tests and the bench: build softgl's C
//! library (`libsoftgl.so` plus the `osmesa/libOSMesa.so.8` alias), find the
//! system's libOSMesa, compile C programs, run them on either library.

pub mod compare;
pub mod font;
pub mod plot;

use std::path::{Path, PathBuf};
use std::process::Command;

/// The workspace root (this crate lives in `harness/`).
pub fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .unwrap()
        .to_path_buf()
}

/// `target/` of the workspace (honours CARGO_TARGET_DIR).
pub fn target_dir() -> PathBuf {
    match std::env::var_os("CARGO_TARGET_DIR") {
        Some(d) => {
            let p = PathBuf::from(d);
            if p.is_absolute() {
                p
            } else {
                root().join(p)
            }
        }
        None => root().join("target"),
    }
}

/// Folder for test and bench outputs that a person may want to look at.
pub fn out_dir(name: &str) -> PathBuf {
    let d = target_dir().join(name);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Builds softgl's C library in release mode and returns the folder that
/// holds `libsoftgl.so`; `osmesa/libOSMesa.so.8` inside it is the same
/// library under Mesa's name (what `make` also lays out).
///
/// Built once per process: tests of one binary run on several threads, and
/// two concurrent builds would race on the copies below.
pub fn build_softgl() -> PathBuf {
    static BUILT: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();
    BUILT.get_or_init(build_softgl_now).clone()
}

fn build_softgl_now() -> PathBuf {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let st = Command::new(cargo)
        .args(["build", "--release", "-p", "softgl-capi"])
        .current_dir(root())
        .status()
        .expect("running cargo build");
    assert!(st.success(), "cargo build -p softgl-capi failed");
    let dir = target_dir().join("release");
    let lib = dir.join("libsoftgl.so");
    assert!(lib.exists(), "{} missing after build", lib.display());
    // The soname (capi/build.rs), which programs linked with -lsoftgl load.
    let so0 = dir.join("libsoftgl.so.0");
    let tmp0 = dir.join("libsoftgl.so.0.tmp");
    std::fs::copy(&lib, &tmp0).unwrap();
    std::fs::rename(&tmp0, &so0).unwrap();
    let os = dir.join("osmesa");
    std::fs::create_dir_all(&os).unwrap();
    let alias = os.join("libOSMesa.so.8");
    // Copy, not symlink, so that a running program never sees a half-written file.
    let tmp = os.join("libOSMesa.so.8.tmp");
    std::fs::copy(&lib, &tmp).unwrap();
    std::fs::rename(&tmp, &alias).unwrap();
    let _ = std::fs::remove_file(os.join("libOSMesa.so"));
    std::os::unix::fs::symlink("libOSMesa.so.8", os.join("libOSMesa.so")).ok();
    dir
}

/// True when the system's libOSMesa (Debian `libosmesa6-dev`) can be linked.
pub fn system_osmesa_available() -> bool {
    [
        "/usr/lib/x86_64-linux-gnu/libOSMesa.so",
        "/usr/lib/libOSMesa.so",
        "/usr/lib64/libOSMesa.so",
    ]
    .iter()
    .any(|p| Path::new(p).exists())
}

/// Which library a C program is linked against at build time.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LinkWith {
    /// `-lOSMesa` from the system: runs on Mesa, or on softgl via LD_LIBRARY_PATH.
    SystemOsmesa,
    /// `-lsoftgl` from `lib_dir`: runs on softgl only.
    Softgl,
}

/// Compiles one C file (with `include/` of this project on the include path
/// and `extra_includes`) into `out`, linked as `link` says.
pub fn compile_c(
    src: &Path,
    out: &Path,
    link: LinkWith,
    softgl_dir: &Path,
    extra_includes: &[PathBuf],
) {
    let mut cmd = Command::new("cc");
    cmd.arg("-O2").arg("-std=c99").arg("-Wall").arg("-Werror");
    cmd.arg("-I").arg(root().join("include"));
    for i in extra_includes {
        cmd.arg("-I").arg(i);
    }
    cmd.arg(src).arg("-o").arg(out);
    match link {
        LinkWith::SystemOsmesa => {
            cmd.arg("-lOSMesa");
        }
        LinkWith::Softgl => {
            cmd.arg("-L").arg(softgl_dir).arg("-lsoftgl");
            cmd.arg(format!("-Wl,-rpath,{}", softgl_dir.display()));
        }
    }
    cmd.arg("-lm");
    let o = cmd.output().expect("running cc");
    assert!(
        o.status.success(),
        "compiling {} failed:\n{}",
        src.display(),
        String::from_utf8_lossy(&o.stderr)
    );
}

/// Which library a program runs on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RunOn {
    Mesa,
    Softgl,
}

/// A command for `exe` that runs on the given library. For `RunOn::Softgl`
/// a program linked with `-lOSMesa` is pointed at softgl's
/// `osmesa/libOSMesa.so.8` through LD_LIBRARY_PATH.
pub fn command(exe: &Path, on: RunOn, softgl_dir: &Path) -> Command {
    let mut cmd = Command::new(exe);
    cmd.env_remove("LD_LIBRARY_PATH");
    if on == RunOn::Softgl {
        cmd.env("LD_LIBRARY_PATH", softgl_dir.join("osmesa"));
    }
    cmd
}
