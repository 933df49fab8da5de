//! Memory checking of softgl through its C ABI: the random-call mode of
//! `harness/c-tests/fuzz.c` and the display-list fuzz
//! `harness/c-tests/dlist_fuzz.c`, run under
//! `valgrind --error-exitcode=1 --leak-check=full
//! --errors-for-leak-kinds=definite` against libsoftgl: any invalid read or
//! write, use of uninitialised memory, or definitely lost block fails.
//!
//! Skipped (with a message) where valgrind is not installed; `.ci/run`
//! installs it. Run: `cargo test -p softgl-harness --release --test valgrind`

use softgl_harness::compare::run_with_timeout;
use softgl_harness::{build_softgl, compile_c, out_dir, root, LinkWith};
use std::process::Command;
use std::time::Duration;

fn valgrind_available() -> bool {
    Command::new("valgrind")
        .arg("--version")
        .output()
        .map(|o| o.status.success())
        .unwrap_or(false)
}

/// Builds `harness/c-tests/<name>.c` against softgl and runs it with `args`
/// under valgrind; panics on a valgrind error, a definite leak or a failed
/// check.
fn memcheck(name: &str, args: &[&str]) {
    if !valgrind_available() {
        eprintln!("valgrind is not installed: {name} not checked (apt-get install valgrind)");
        return;
    }
    let lib = build_softgl();
    let out = out_dir("valgrind");
    let src = root().join("harness/c-tests");
    let exe = out.join(name);
    compile_c(
        &src.join(format!("{name}.c")),
        &exe,
        LinkWith::Softgl,
        &lib,
        std::slice::from_ref(&src),
    );
    let log = out.join(format!("{name}-{}.log", args.join("-")));
    let mut cmd = Command::new("valgrind");
    cmd.args([
        "--error-exitcode=1",
        "--leak-check=full",
        "--errors-for-leak-kinds=definite",
        "--show-leak-kinds=definite",
        "--quiet",
    ])
    .arg(&exe)
    .args(args)
    .env_remove("LD_LIBRARY_PATH");
    let status = run_with_timeout(cmd, &log, Duration::from_secs(300));
    let text = std::fs::read_to_string(&log).unwrap_or_default();
    let fails: Vec<&str> = text.lines().filter(|l| l.starts_with("FAIL")).collect();
    assert!(
        fails.is_empty(),
        "{name} {args:?}: failed checks:\n{}",
        fails.join("\n")
    );
    if let Err(e) = status {
        panic!("{name} {args:?} under valgrind: {e}\n{text}");
    }
    assert!(
        !text.contains("definitely lost") && !text.contains("Invalid "),
        "valgrind reported:\n{text}"
    );
    assert!(text.contains("checks: "), "no summary line:\n{text}");
}

#[test]
fn the_random_call_sequence_is_memory_clean() {
    memcheck("fuzz", &["fuzz", "7"]);
}

#[test]
fn the_display_list_fuzz_is_memory_clean() {
    memcheck("dlist_fuzz", &["4", "300"]);
}
