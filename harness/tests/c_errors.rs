//! C-level robustness and error tests: `harness/c-tests/errorder.c` (which
//! error a call records when several apply, Mesa's order; colour-index
//! textures; per-level size limits), `harness/c-tests/fuzz.c` (no current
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
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;
use std::time::Duration;

/// The C test programs in harness/c-tests/ (`<name>.c`), and whether each
/// also runs on the system libOSMesa (with the argument "mesa": checks where
/// softgl follows the spec and Mesa does not are skipped there).
const PROGRAMS: &[(&str, bool)] = &[
    ("fuzz", false),
    ("threads", false),
    ("lighting", true),
    ("texture", true),
    ("select", true),
    ("polygon", true),
    ("eval_query", true),
    ("pixels", true),
    ("lines_points", true),
    ("arrays", true),
    ("dlist_fuzz", false),
    ("errorder", true),
    ("osmesa_buffers", true),
];

struct Built {
    /// name → (linked with softgl, linked with the system libOSMesa).
    exes: HashMap<&'static str, (PathBuf, Option<PathBuf>)>,
    out: PathBuf,
}

/// Builds libsoftgl.so and every program once per test process.
fn built() -> &'static Built {
    static B: OnceLock<Built> = OnceLock::new();
    B.get_or_init(|| {
        let lib = build_softgl();
        let out = out_dir("c-tests");
        let src = root().join("harness/c-tests");
        let inc = vec![src.clone()];
        let mut exes = HashMap::new();
        for &(name, on_mesa) in PROGRAMS {
            let c = src.join(format!("{name}.c"));
            let exe = out.join(name);
            compile_c(&c, &exe, LinkWith::Softgl, &lib, &inc);
            let mesa = (on_mesa && system_osmesa_available()).then(|| {
                let exe = out.join(format!("{name}-mesa"));
                compile_c(&c, &exe, LinkWith::SystemOsmesa, &lib, &inc);
                exe
            });
            exes.insert(name, (exe, mesa));
        }
        Built { exes, out }
    })
}

/// The program `name` linked with softgl.
fn exe(name: &str) -> &'static Path {
    &built().exes[name].0
}

/// Runs program `name` on the system libOSMesa with "mesa" and at least
/// `min_checks` checks, where libOSMesa is installed.
fn run_on_mesa(name: &str, min_checks: usize) {
    match &built().exes[name].1 {
        Some(exe) => {
            run(exe, &["mesa"], min_checks);
        }
        None => eprintln!("system libOSMesa not installed: {name} checks not run on Mesa"),
    }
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
    let out = run(exe("fuzz"), &["nocontext"], 19);
    assert!(out.contains("ok glGetError without a context"));
}

#[test]
fn osmesa_misuse_is_refused() {
    let out = run(exe("fuzz"), &["osmesa"], 60);
    assert!(out.contains("ok MakeCurrent with 2^30 x 2^30 fails"));
    assert!(out.contains("ok errors belong to their context"));
}

#[test]
fn every_entry_point_reports_its_spec_errors() {
    let out = run(exe("fuzz"), &["errors"], 160);
    for want in [
        "ok glBegin(bad mode)",
        "ok the first of three errors is kept",
        "ok glGetError inside glBegin returns 0",
        "ok glEnable(bad) inside begin/end",
        "ok one more push on the modelview stack",
        "ok one more push on the projection stack",
        "ok one more push on the texture stack",
        "ok glReadPixels(2^30 x 2^30, NULL)",
        "ok glAccum without an accumulation buffer",
    ] {
        assert!(out.contains(want), "missing check {want:?}");
    }
}

#[test]
fn lighting_errors_and_queries() {
    let out = run(exe("lighting"), &[], 60);
    assert!(out.contains("ok spot direction rotated, not translated"));
}

/// The same expectations hold on Mesa (minus the few where softgl follows
/// the reference pages and Mesa does not, skipped there).
#[test]
fn lighting_expectations_hold_on_mesa() {
    run_on_mesa("lighting", 60);
}

#[test]
fn evaluator_and_occlusion_query_errors() {
    let out = run(exe("eval_query"), &[], 110);
    assert!(out.contains("ok glEvalMesh2(GL_FILL) of the grid covers each pixel once"));
    assert!(out.contains("ok fragments failing the depth test do not count"));
}

/// The evaluator and query expectations hold on Mesa too.
#[test]
fn evaluator_and_occlusion_query_expectations_hold_on_mesa() {
    run_on_mesa("eval_query", 110);
}

#[test]
fn texture_errors_and_queries() {
    let out = run(exe("texture"), &[], 70);
    assert!(out.contains("ok a texture of the share list is a texture here"));
}

/// The texture expectations hold on Mesa too (minus the marked ones).
#[test]
fn texture_expectations_hold_on_mesa() {
    run_on_mesa("texture", 70);
}

#[test]
fn array_buffer_and_secondary_color_errors_and_queries() {
    let out = run(exe("arrays"), &[], 140);
    assert!(out.contains("ok a write through a READ_ONLY mapping is discarded"));
    assert!(out.contains("ok a buffer of the share list is a buffer here"));
}

/// The array expectations hold on Mesa too (minus the marked ones).
#[test]
fn array_expectations_hold_on_mesa() {
    run_on_mesa("arrays", 135);
}

#[test]
fn selection_and_feedback_errors_and_results() {
    let out = run(exe("select"), &[], 73);
    assert!(out.contains("ok z 0 and 1 scale to 0 and 2^32-1"));
    assert!(out.contains("ok one more glPushName"));
}

/// The selection and feedback expectations hold on Mesa too (minus the
/// marked ones).
#[test]
fn selection_and_feedback_expectations_hold_on_mesa() {
    run_on_mesa("select", 69);
}

#[test]
fn polygon_and_clip_plane_errors_and_queries() {
    let out = run(exe("polygon"), &[], 46);
    assert!(out.contains("ok glEdgeFlag(2) is true"));
    assert!(out.contains("ok the plane is stored times the inverse modelview"));
}

/// The polygon expectations hold on Mesa too (minus the marked one).
#[test]
fn polygon_expectations_hold_on_mesa() {
    run_on_mesa("polygon", 45);
}

/// Raster position, pixel rectangles, bitmaps, buffers and the
/// accumulation buffer (harness/c-tests/pixels.c).
#[test]
fn pixel_rectangle_errors_and_queries() {
    run(exe("pixels"), &[], 80);
}

/// The pixel-rectangle expectations hold on Mesa too.
#[test]
fn pixel_rectangle_expectations_hold_on_mesa() {
    run_on_mesa("pixels", 80);
}

#[test]
fn lines_points_errors_and_queries() {
    let out = run(exe("lines_points"), &[], 62);
    assert!(out.contains("ok glPointParameterf(GL_POINT_DISTANCE_ATTENUATION)"));
}

/// The line and point expectations hold on Mesa too (minus the marked ones).
#[test]
fn lines_points_expectations_hold_on_mesa() {
    run_on_mesa("lines_points", 60);
}

#[test]
fn read_pixels_with_null_still_reports_errors() {
    run(exe("fuzz"), &["nullread"], 6);
}

#[test]
fn destroying_the_current_context() {
    run(exe("fuzz"), &["destroy"], 12);
}

#[test]
fn random_call_sequences() {
    for seed in ["0", "1", "2", "3"] {
        let args: &[&str] = if seed == "0" {
            &["fuzz"]
        } else {
            &["fuzz", seed]
        };
        let out = run(exe("fuzz"), args, 7);
        let line = out
            .lines()
            .find(|l| l.starts_with("fuzz: "))
            .expect("fuzz statistics line");
        assert!(line.contains("6000 calls"), "{line}");
    }
}

#[test]
fn two_threads_render_concurrently() {
    let out = run(exe("threads"), &[], 28);
    assert!(
        out.contains("ok different scenes: thread 1's 25 frames equal the single-thread render")
    );
}

/// Pseudo-random call sequences (300 seeds of 600 calls) give the same pixels, state and first
/// error executed directly, compiled then called, and compiled with
/// GL_COMPILE_AND_EXECUTE (not on Mesa: its glEndList crashes on some of
/// these sequences).
#[test]
fn display_lists_replay_what_direct_calls_do() {
    let out = run(exe("dlist_fuzz"), &["300", "600"], 300 * 6 + 2);
    assert!(out.contains("seeds drew a non-uniform image"));
}

/// When several errors apply, the one Mesa records (the spec names no
/// order); the argument checks differential fuzzing found (per-level
/// texture sizes, 3D levels, colour-index texture images).
#[test]
fn the_first_of_several_errors_is_mesas() {
    let out = run(exe("errorder"), &[], 91);
    assert!(out.contains("ok glGetQueryObjectiv(no query, bad pname)"));
    assert!(out.contains("ok glTexImage1D(level 14, width 2)"));
    assert!(out.contains("ok index 1 → map entry 1"));
}

/// The same expectations hold on Mesa (minus the marked ones).
#[test]
fn error_order_expectations_hold_on_mesa() {
    run_on_mesa("errorder", 88);
}

/// OSMesa buffers without alpha (OSMESA_RGB, RGB_565) and of 16-bit and
/// float channels (`harness/c-tests/osmesa_buffers.c`).
#[test]
fn osmesa_buffers_without_alpha_and_of_wide_channels() {
    let out = run(exe("osmesa_buffers"), &[], 33);
    assert!(out.contains("ok OSMESA_RGB: DST_ALPHA blends as 1"));
    assert!(out.contains("ok RGBA/GL_FLOAT: first pixel"));
}

/// The same on Mesa (minus the marked differences).
#[test]
fn osmesa_buffer_expectations_hold_on_mesa() {
    run_on_mesa("osmesa_buffers", 19);
}
