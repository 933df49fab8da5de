//! C-level robustness and error tests: `harness/c-tests/fuzz.c` (no current
//! context, OSMesa misuse, the exact error of each implemented entry point
//! through the C ABI, a destroyed current context, a pseudo-random sequence
//! of thousands of calls) and `harness/c-tests/threads.c` (two threads with
//! a context each, rendering at the same time), linked against softgl.
//!
//! Each program prints one "ok …"/"FAIL …" line per check and a final
//! "checks: N failed: M"; a test passes when the program exits 0, printed no
//! FAIL line and made at least the expected number of checks.
//!
//! Run: `cargo test -p softgl-harness --release --test c_errors`

use softgl_harness::compare::run_with_timeout;
use softgl_harness::{build_softgl, compile_c, out_dir, root, system_osmesa_available, LinkWith};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;
use std::time::Duration;

struct Built {
    fuzz: PathBuf,
    threads: PathBuf,
    lighting: PathBuf,
    /// lighting.c linked with the system libOSMesa, where installed.
    lighting_mesa: Option<PathBuf>,
    texture: PathBuf,
    texture_mesa: Option<PathBuf>,
    arrays: PathBuf,
    arrays_mesa: Option<PathBuf>,
    select: PathBuf,
    select_mesa: Option<PathBuf>,
    out: PathBuf,
}

/// Builds libsoftgl.so and both programs once per test process.
fn built() -> &'static Built {
    static B: OnceLock<Built> = OnceLock::new();
    B.get_or_init(|| {
        let lib = build_softgl();
        let out = out_dir("c-tests");
        let src = root().join("harness/c-tests");
        let inc = vec![src.clone()];
        let fuzz = out.join("fuzz");
        let threads = out.join("threads");
        compile_c(&src.join("fuzz.c"), &fuzz, LinkWith::Softgl, &lib, &inc);
        compile_c(
            &src.join("threads.c"),
            &threads,
            LinkWith::Softgl,
            &lib,
            &inc,
        );
        let lighting = out.join("lighting");
        compile_c(
            &src.join("lighting.c"),
            &lighting,
            LinkWith::Softgl,
            &lib,
            &inc,
        );
        let lighting_mesa = system_osmesa_available().then(|| {
            let exe = out.join("lighting-mesa");
            compile_c(
                &src.join("lighting.c"),
                &exe,
                LinkWith::SystemOsmesa,
                &lib,
                &inc,
            );
            exe
        });
        let texture = out.join("texture");
        compile_c(
            &src.join("texture.c"),
            &texture,
            LinkWith::Softgl,
            &lib,
            &inc,
        );
        let texture_mesa = system_osmesa_available().then(|| {
            let exe = out.join("texture-mesa");
            compile_c(
                &src.join("texture.c"),
                &exe,
                LinkWith::SystemOsmesa,
                &lib,
                &inc,
            );
            exe
        });
        let arrays = out.join("arrays");
        compile_c(&src.join("arrays.c"), &arrays, LinkWith::Softgl, &lib, &inc);
        let arrays_mesa = system_osmesa_available().then(|| {
            let exe = out.join("arrays-mesa");
            compile_c(
                &src.join("arrays.c"),
                &exe,
                LinkWith::SystemOsmesa,
                &lib,
                &inc,
            );
            exe
        });
        let select = out.join("select");
        compile_c(&src.join("select.c"), &select, LinkWith::Softgl, &lib, &inc);
        let select_mesa = system_osmesa_available().then(|| {
            let exe = out.join("select-mesa");
            compile_c(
                &src.join("select.c"),
                &exe,
                LinkWith::SystemOsmesa,
                &lib,
                &inc,
            );
            exe
        });
        Built {
            arrays,
            arrays_mesa,
            fuzz,
            select,
            select_mesa,
            threads,
            lighting,
            lighting_mesa,
            texture,
            texture_mesa,
            out,
        }
    })
}

/// Runs `exe args`, returns its output; panics unless it exited 0 with no
/// FAIL line and at least `min_checks` checks.
fn run(exe: &Path, args: &[&str], min_checks: usize) -> String {
    let b = built();
    let log = b.out.join(format!(
        "{}-{}.log",
        exe.file_name().unwrap().to_string_lossy(),
        args.join("-")
    ));
    let mut cmd = Command::new(exe);
    cmd.args(args).env_remove("LD_LIBRARY_PATH");
    let status = run_with_timeout(cmd, &log, Duration::from_secs(120));
    let text = std::fs::read_to_string(&log).unwrap_or_default();
    let fails: Vec<&str> = text.lines().filter(|l| l.starts_with("FAIL")).collect();
    assert!(
        fails.is_empty(),
        "{} {args:?}: {} failed check(s):\n{}",
        exe.display(),
        fails.len(),
        fails.join("\n")
    );
    if let Err(e) = status {
        panic!("{} {args:?} did not exit 0: {e}\n{text}", exe.display());
    }
    let summary = text
        .lines()
        .rev()
        .find_map(|l| l.strip_prefix("checks: "))
        .unwrap_or_else(|| panic!("no summary line in the output:\n{text}"));
    let (n, failed) = summary.split_once(" failed: ").expect("summary format");
    let n: usize = n.parse().unwrap();
    assert_eq!(failed.trim(), "0", "{summary}");
    let oks = text.lines().filter(|l| l.starts_with("ok ")).count();
    assert_eq!(oks, n, "every check printed its line");
    assert!(
        n >= min_checks,
        "only {n} checks ran, expected ≥ {min_checks}"
    );
    text
}

#[test]
fn gl_calls_without_a_context_do_nothing() {
    let out = run(&built().fuzz, &["nocontext"], 19);
    assert!(out.contains("ok glGetError without a context"));
}

#[test]
fn osmesa_misuse_is_refused() {
    let out = run(&built().fuzz, &["osmesa"], 60);
    assert!(out.contains("ok MakeCurrent with 2^30 x 2^30 fails"));
    assert!(out.contains("ok errors belong to their context"));
}

#[test]
fn every_entry_point_reports_its_spec_errors() {
    let out = run(&built().fuzz, &["errors"], 160);
    for want in [
        "ok glBegin(bad mode)",
        "ok the first of three errors is kept",
        "ok glGetError inside glBegin returns 0",
        "ok glEnable(bad) inside begin/end",
        "ok one more push on the modelview stack",
        "ok one more push on the projection stack",
        "ok one more push on the texture stack",
        "ok glReadPixels(2^30 x 2^30, NULL)",
        "ok unimplemented glAccum",
    ] {
        assert!(out.contains(want), "missing check {want:?}");
    }
}

#[test]
fn lighting_errors_and_queries() {
    let out = run(&built().lighting, &[], 60);
    assert!(out.contains("ok spot direction rotated, not translated"));
}

/// The same expectations hold on Mesa (minus the few where softgl follows
/// the reference pages and Mesa does not, skipped there).
#[test]
fn lighting_expectations_hold_on_mesa() {
    match &built().lighting_mesa {
        Some(exe) => {
            run(exe, &["mesa"], 60);
        }
        None => eprintln!("system libOSMesa not installed: lighting checks not run on Mesa"),
    }
}

#[test]
fn texture_errors_and_queries() {
    let out = run(&built().texture, &[], 70);
    assert!(out.contains("ok a texture of the share list is a texture here"));
}

/// The texture expectations hold on Mesa too (minus the marked ones).
#[test]
fn texture_expectations_hold_on_mesa() {
    match &built().texture_mesa {
        Some(exe) => {
            run(exe, &["mesa"], 70);
        }
        None => eprintln!("system libOSMesa not installed: texture checks not run on Mesa"),
    }
}

#[test]
fn array_buffer_and_secondary_color_errors_and_queries() {
    let out = run(&built().arrays, &[], 140);
    assert!(out.contains("ok a write through a READ_ONLY mapping is discarded"));
    assert!(out.contains("ok a buffer of the share list is a buffer here"));
}

/// The array expectations hold on Mesa too (minus the marked ones).
#[test]
fn array_expectations_hold_on_mesa() {
    match &built().arrays_mesa {
        Some(exe) => {
            run(exe, &["mesa"], 135);
        }
        None => eprintln!("system libOSMesa not installed: array checks not run on Mesa"),
    }
}

#[test]
fn selection_and_feedback_errors_and_results() {
    let out = run(&built().select, &[], 73);
    assert!(out.contains("ok z 0 and 1 scale to 0 and 2^32-1"));
    assert!(out.contains("ok one more glPushName"));
}

/// The selection and feedback expectations hold on Mesa too (minus the
/// marked ones).
#[test]
fn selection_and_feedback_expectations_hold_on_mesa() {
    match &built().select_mesa {
        Some(exe) => {
            run(exe, &["mesa"], 69);
        }
        None => eprintln!("system libOSMesa not installed: selection checks not run on Mesa"),
    }
}

#[test]
fn read_pixels_with_null_still_reports_errors() {
    run(&built().fuzz, &["nullread"], 6);
}

#[test]
fn destroying_the_current_context() {
    run(&built().fuzz, &["destroy"], 12);
}

#[test]
fn random_call_sequences() {
    for seed in ["0", "1", "2", "3"] {
        let args: &[&str] = if seed == "0" {
            &["fuzz"]
        } else {
            &["fuzz", seed]
        };
        let out = run(&built().fuzz, args, 7);
        let line = out
            .lines()
            .find(|l| l.starts_with("fuzz: "))
            .expect("fuzz statistics line");
        assert!(line.contains("6000 calls"), "{line}");
    }
}

#[test]
fn two_threads_render_concurrently() {
    let out = run(&built().threads, &[], 28);
    assert!(
        out.contains("ok different scenes: thread 1's 25 frames equal the single-thread render")
    );
}
