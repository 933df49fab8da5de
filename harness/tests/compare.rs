//! The C-example comparison: every `c-examples/*.c` program renders one scene
//! on softgl and is compared with what Mesa's OSMesa (llvmpipe) renders.
//!
//! - Where the system libOSMesa is present (Debian `libosmesa6-dev`), each
//!   program is compiled once against `-lOSMesa` and run twice: on Mesa, and
//!   on softgl through `LD_LIBRARY_PATH=target/release/osmesa` (the live
//!   comparison). The Mesa image is also checked against the committed
//!   reference `tests/reference/<scene>.png`; a difference is reported, and
//!   fails the scene if the reference would not even pass the metric.
//! - Elsewhere each program is linked with `-lsoftgl` and compared with the
//!   committed reference.
//! - `REPLACE=1` rewrites the committed references from live Mesa (and then
//!   runs the comparison as usual); without libOSMesa it is an error.
//!
//! - What a program prints on standard output must be identical on both
//!   libraries (text); `tests/reference/<scene>.txt` keeps Mesa's output for
//!   the scenes that print anything (written by `REPLACE=1`), used without
//!   libOSMesa and checked against live Mesa like the image.
//!
//! Metric and pass rule: see `softgl_harness::compare`. Every scene leaves
//! `target/compare/<scene>.png` (expected | actual | diff) and the table is in
//! `target/compare/report.txt`.
//!
//! Run: `cargo test -p softgl-harness --release --test compare -- --nocapture`

use image::RgbaImage;
use softgl_harness::compare::{
    compare, read_pam, read_png, resolved_libosmesa, run_with_timeout_stdout, side_by_side,
    table_header, table_row, text_difference, Metrics,
};
use softgl_harness::{
    build_softgl, command, compile_c, out_dir, root, system_osmesa_available, LinkWith, RunOn,
};
use std::path::{Path, PathBuf};
use std::time::Duration;

/// Scenes whose covered pixel set (pixels != the clear colour given here)
/// must be identical, not merely close: the ones about edges and clipping.
/// Every scene with "edge" in its name must be listed.
const EDGE_SCENES: &[(&str, [u8; 4])] = &[
    ("fan_edges", [0, 0, 0, 0]),
    ("clipping", [0, 0, 0, 0]),
    ("pixel_edges", [0, 0, 0, 0]),
];

/// `compile_c`, with its panic (a compile or link error) turned into an Err.
fn try_compile(
    src: &Path,
    exe: &Path,
    link: LinkWith,
    softgl_dir: &Path,
    includes: &[PathBuf],
) -> Result<(), String> {
    std::panic::catch_unwind(|| compile_c(src, exe, link, softgl_dir, includes))
        .map_err(|e| format!("build ({link:?}) failed: {}", panic_message(e)))
}

/// `build_softgl`, with its panic turned into an Err, so that the Mesa side
/// and the report are still produced while the core does not build.
fn try_build_softgl() -> Result<PathBuf, String> {
    std::panic::catch_unwind(build_softgl).map_err(|e| {
        format!(
            "softgl build failed: {} (see the cargo output above)",
            panic_message(e)
        )
    })
}

/// The first lines of a panic's message, on one line.
fn panic_message(e: Box<dyn std::any::Any + Send>) -> String {
    let msg = e
        .downcast_ref::<String>()
        .cloned()
        .or_else(|| e.downcast_ref::<&str>().map(|s| s.to_string()))
        .unwrap_or_default();
    let lines: Vec<&str> = msg
        .lines()
        .filter(|l| !l.trim().is_empty())
        .take(6)
        .collect();
    lines.join(" | ")
}

/// A scene program that runs longer than this has hung.
const RUN_LIMIT: Duration = Duration::from_secs(60);

fn scenes() -> Vec<(String, PathBuf)> {
    let dir = root().join("c-examples");
    let mut v: Vec<(String, PathBuf)> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("reading {}: {e}", dir.display()))
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "c"))
        .map(|p| (p.file_stem().unwrap().to_string_lossy().into_owned(), p))
        .collect();
    v.sort();
    v
}

fn coverage_clear(scene: &str) -> Option<[u8; 4]> {
    EDGE_SCENES
        .iter()
        .find(|(s, _)| *s == scene)
        .map(|&(_, c)| c)
}

/// A scene's result: the image and what the program printed.
struct Rendered {
    image: RgbaImage,
    stdout: String,
}

/// Runs `exe` on `on`, writing to `pam`; returns the image and the output.
fn render(exe: &Path, on: RunOn, softgl_dir: &Path, pam: &Path) -> Result<Rendered, String> {
    let _ = std::fs::remove_file(pam);
    let mut cmd = command(exe, on, softgl_dir);
    cmd.arg(pam);
    let out = pam.with_extension("stdout");
    run_with_timeout_stdout(cmd, &out, &pam.with_extension("log"), RUN_LIMIT)?;
    let stdout =
        std::fs::read_to_string(&out).map_err(|e| format!("reading {}: {e}", out.display()))?;
    Ok(Rendered {
        image: read_pam(pam)?,
        stdout,
    })
}

/// The committed printed output of `scene` ("" for a scene that prints nothing).
fn reference_text(ref_dir: &Path, scene: &str) -> Result<String, String> {
    let p = ref_dir.join(format!("{scene}.txt"));
    match std::fs::read_to_string(&p) {
        Ok(s) => Ok(s),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(String::new()),
        Err(e) => Err(format!("reading {}: {e}", p.display())),
    }
}

struct Outcome {
    scene: String,
    metrics: Option<Metrics>,
    /// Why the scene fails, besides the metric.
    problems: Vec<String>,
    /// State of the committed reference for this scene.
    reference: String,
}

impl Outcome {
    fn passes(&self) -> bool {
        self.problems.is_empty() && self.metrics.as_ref().is_some_and(Metrics::passes)
    }
}

#[test]
fn c_examples_match_osmesa() {
    // COMPARE_OFFLINE=1 takes the path of a machine without libOSMesa.
    let offline = std::env::var("COMPARE_OFFLINE").is_ok_and(|v| !v.is_empty() && v != "0");
    let live = system_osmesa_available() && !offline;
    let replace = std::env::var("REPLACE").is_ok_and(|v| !v.is_empty() && v != "0");
    // CI installs libOSMesa and must run the live comparison, never fall
    // back to the committed references silently.
    let require_live =
        std::env::var("SOFTGL_REQUIRE_LIVE").is_ok_and(|v| !v.is_empty() && v != "0");
    assert!(
        live || !require_live,
        "SOFTGL_REQUIRE_LIVE is set but the system libOSMesa is not available for a live comparison"
    );
    assert!(
        !replace || live,
        "REPLACE=1 rewrites tests/reference/ from the system libOSMesa, which is not installed here \
         (Debian 12: apt-get install libosmesa6-dev); the references cannot be regenerated on this machine"
    );

    let scenes = scenes();
    assert!(!scenes.is_empty(), "no c-examples/*.c found");
    for (edge, _) in EDGE_SCENES {
        assert!(
            scenes.iter().any(|(s, _)| s == edge),
            "EDGE_SCENES lists {edge}, which has no c-examples/{edge}.c"
        );
    }
    for (s, _) in &scenes {
        assert!(
            !s.contains("edge") || coverage_clear(s).is_some(),
            "scene {s} is about edges by its name but is missing from EDGE_SCENES"
        );
    }

    let ref_dir = root().join("tests").join("reference");
    let out = out_dir("compare");
    let work = out.join("work");
    std::fs::create_dir_all(&work).unwrap();
    // No stale pictures or report from an earlier run.
    for e in std::fs::read_dir(&out).unwrap().flatten() {
        let p = e.path();
        if p.extension().is_some_and(|x| x == "png" || x == "txt") {
            std::fs::remove_file(&p).unwrap();
        }
    }
    let includes = [root().join("c-examples")];
    let exe_of = |scene: &str| work.join(scene);

    // Expected images: live Mesa, or the committed references.
    let mut expected: Vec<Result<Rendered, String>> = Vec::new();
    let mut built_ok: Vec<Result<(), String>> = Vec::new();
    let softgl_build;
    if live {
        // Compiling against the system's -lOSMesa needs no softgl yet; do the
        // Mesa side first so that REPLACE=1 works while softgl is broken.
        let unused = softgl_harness::target_dir().join("release");
        for (scene, src) in &scenes {
            let built = try_compile(
                src,
                &exe_of(scene),
                LinkWith::SystemOsmesa,
                &unused,
                &includes,
            );
            built_ok.push(built.clone());
            let img = built.and_then(|()| {
                render(
                    &exe_of(scene),
                    RunOn::Mesa,
                    &unused,
                    &work.join(format!("{scene}.mesa.pam")),
                )
                .map_err(|e| format!("Mesa run failed: {e}"))
            });
            expected.push(img);
        }
        if replace {
            std::fs::create_dir_all(&ref_dir).unwrap();
            for ((scene, _), img) in scenes.iter().zip(&expected) {
                let r = img
                    .as_ref()
                    .unwrap_or_else(|e| panic!("{scene}: {e}; reference not rewritten"));
                r.image.save(ref_dir.join(format!("{scene}.png"))).unwrap();
                let txt = ref_dir.join(format!("{scene}.txt"));
                if r.stdout.is_empty() {
                    let _ = std::fs::remove_file(&txt);
                } else {
                    std::fs::write(&txt, &r.stdout).unwrap();
                }
            }
            println!(
                "REPLACE=1: rewrote {} references in {}",
                scenes.len(),
                ref_dir.display()
            );
        }
        softgl_build = try_build_softgl();
    } else {
        softgl_build = try_build_softgl();
        let dir = softgl_build
            .clone()
            .unwrap_or_else(|_| softgl_harness::target_dir().join("release"));
        for (scene, src) in &scenes {
            built_ok.push(match &softgl_build {
                Ok(_) => try_compile(src, &exe_of(scene), LinkWith::Softgl, &dir, &includes),
                Err(e) => Err(e.clone()),
            });
            let path = ref_dir.join(format!("{scene}.png"));
            let image = read_png(&path).map_err(|e| {
                format!("no usable committed reference ({e}); generate it with REPLACE=1 where libOSMesa is installed")
            });
            expected.push(image.and_then(|image| {
                Ok(Rendered {
                    image,
                    stdout: reference_text(&ref_dir, scene)?,
                })
            }));
        }
    }
    let softgl_dir = softgl_build
        .clone()
        .unwrap_or_else(|_| softgl_harness::target_dir().join("release"));
    if let (true, Ok(_), Some(Ok(()))) = (live, &softgl_build, built_ok.first()) {
        // Make sure the two runs really use two different libraries.
        let exe = exe_of(&scenes[0].0);
        let on_softgl = resolved_libosmesa(command(&exe, RunOn::Softgl, &softgl_dir));
        let on_mesa = resolved_libosmesa(command(&exe, RunOn::Mesa, &softgl_dir));
        let softgl_lib = softgl_dir.join("osmesa");
        let is_softgl = |p: &Option<String>| {
            p.as_ref()
                .and_then(|p| std::fs::canonicalize(p).ok())
                .is_some_and(|p| {
                    p.parent().and_then(|d| std::fs::canonicalize(d).ok())
                        == std::fs::canonicalize(&softgl_lib).ok()
                })
        };
        assert!(
            is_softgl(&on_softgl),
            "softgl run would load libOSMesa from {on_softgl:?}, not {}",
            softgl_lib.display()
        );
        assert!(
            !is_softgl(&on_mesa) && on_mesa.is_some(),
            "Mesa run would load libOSMesa from {on_mesa:?}"
        );
    }

    let mut outcomes = Vec::new();
    for (((scene, _), exp), built) in scenes.iter().zip(&expected).zip(&built_ok) {
        let cov = coverage_clear(scene);
        let mut o = Outcome {
            scene: scene.clone(),
            metrics: None,
            problems: Vec::new(),
            reference: String::new(),
        };
        let actual = softgl_build.clone().and(built.clone()).and_then(|()| {
            render(
                &exe_of(scene),
                RunOn::Softgl,
                &softgl_dir,
                &work.join(format!("{scene}.softgl.pam")),
            )
            .map_err(|e| format!("softgl run failed: {e}"))
        });
        if let Err(e) = &actual {
            o.problems.push(e.clone());
        }
        match exp {
            Err(e) if o.problems.contains(e) => {}
            Err(e) => o.problems.push(e.clone()),
            Ok(Rendered {
                image: exp,
                stdout: exp_text,
            }) => {
                if let Ok(act) = &actual {
                    if let Some(d) = text_difference(exp_text, &act.stdout) {
                        o.problems.push(d);
                    }
                }
                if let Some(clear) = cov {
                    // A coverage check on an image that is all background or
                    // all foreground would check nothing.
                    let bg = exp.pixels().filter(|p| p.0 == clear).count();
                    if bg == 0 || bg == exp.pixels().len() {
                        o.problems.push(format!("expected image has {bg} clear pixels: wrong clear colour in EDGE_SCENES?"));
                    }
                }
                if let Ok(act) = &actual {
                    o.metrics = Some(compare(exp, &act.image, cov));
                }
                side_by_side(exp, actual.as_ref().ok().map(|r| &r.image))
                    .save(out.join(format!("{scene}.png")))
                    .unwrap();
            }
        }
        o.reference = if !live {
            "used".into()
        } else if replace {
            "rewritten".into()
        } else {
            match (exp, read_png(&ref_dir.join(format!("{scene}.png")))) {
                (Err(_), _) => "-".into(),
                (Ok(_), Err(_)) => {
                    o.problems
                        .push("no committed reference: run with REPLACE=1".into());
                    "missing".into()
                }
                (Ok(exp), Ok(r)) => {
                    match reference_text(&ref_dir, scene) {
                        Ok(t) => {
                            if text_difference(&exp.stdout, &t).is_some() {
                                o.problems.push(format!(
                                    "committed tests/reference/{scene}.txt differs from what live Mesa prints: run with REPLACE=1"
                                ));
                            }
                        }
                        Err(e) => o.problems.push(e),
                    }
                    let exp = &exp.image;
                    let m = compare(exp, &r, cov);
                    if m.identical() {
                        "= Mesa".into()
                    } else {
                        if !m.passes() {
                            o.problems.push(format!(
                                "committed reference is stale: vs live Mesa {}",
                                table_row("", &m, false).trim_start()
                            ));
                        }
                        match &m.size_mismatch {
                            Some(s) => format!("size differs from Mesa: {s}"),
                            None => format!("{} px differ from Mesa", m.pixels - m.exact),
                        }
                    }
                }
            }
        };
        outcomes.push(o);
    }

    // The table.
    let mut report = format!(
        "expected = {}; actual = softgl ({})\n{}  reference\n",
        if live {
            "live Mesa libOSMesa"
        } else {
            "committed references (tests/reference)"
        },
        softgl_dir.display(),
        table_header()
    );
    for o in &outcomes {
        let row = match &o.metrics {
            Some(m) => table_row(&o.scene, m, o.passes()),
            None => format!("{:<18} {:>59}  FAIL", o.scene, "(no comparison)"),
        };
        report.push_str(&format!("{row}  {}\n", o.reference));
    }
    let failing: Vec<&Outcome> = outcomes.iter().filter(|o| !o.passes()).collect();
    for o in &failing {
        for p in &o.problems {
            report.push_str(&format!("  {}: {p}\n", o.scene));
        }
    }
    report.push_str(&format!(
        "diff images: {}/<scene>.png (expected | actual | diff)\n",
        out.display()
    ));
    std::fs::write(out.join("report.txt"), &report).unwrap();
    println!("{report}");

    let names: Vec<&str> = failing.iter().map(|o| o.scene.as_str()).collect();
    assert!(
        failing.is_empty(),
        "{} of {} scenes fail: {}\n\n{report}",
        names.len(),
        outcomes.len(),
        names.join(", ")
    );
}
