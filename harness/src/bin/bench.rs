//! The softgl bench: runs the C workloads of `bench/workloads/` on softgl
//! and on the system's OSMesa (llvmpipe), alternating, and prints a Markdown
//! table of median fps and the ratio softgl/Mesa; also writes it to
//! `target/bench/results.md`. With `--scaling` it measures instead how
//! frame time grows with pixels and triangles and how the fill workloads
//! scale from 1 to 2 threads (`scaling.rs`), writing
//! `target/bench/scaling.md` and the plot `target/bench/scaling.png`.
//! See `bench/README.md`.
//!
//! `cargo run --release -p softgl-harness --bin bench -- [--scaling]
//! [--quick] [--runs N] [--filter NAME] [--timeout SECONDS] [--no-mesa]`

use softgl_harness::{
    build_softgl, command, compile_c, out_dir, root, system_osmesa_available, target_dir, LinkWith,
    RunOn,
};
use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

// In a folder of its own: a file directly in src/bin/ would be a binary.
#[path = "bench/scaling.rs"]
mod scaling;

/// One workload: the C file `bench/workloads/<name>.c` and its frame count
/// at each of `SIZES` (chosen so that one Mesa run takes about a second on
/// a 2-core machine).
struct Workload {
    name: &'static str,
    frames: [u32; 2],
}

const WORKLOADS: &[Workload] = &[
    Workload {
        name: "tris_100k",
        frames: [8, 5],
    },
    Workload {
        name: "tiny_200k",
        frames: [10, 10],
    },
    Workload {
        name: "tiny_200k_arrays",
        frames: [10, 10],
    },
    Workload {
        name: "overdraw_10x",
        frames: [200, 35],
    },
    Workload {
        name: "overdraw_10x_ftb",
        frames: [400, 60],
    },
    Workload {
        name: "fill_blend",
        frames: [150, 25],
    },
    Workload {
        name: "stencil_multipass",
        frames: [150, 25],
    },
    Workload {
        name: "mesh_strips",
        frames: [80, 50],
    },
    Workload {
        name: "lit_spheres",
        frames: [100, 60],
    },
    Workload {
        name: "lit_vbo",
        frames: [100, 60],
    },
    Workload {
        name: "textured",
        frames: [150, 30],
    },
    Workload {
        name: "gears_imm",
        frames: [800, 300],
    },
    Workload {
        name: "gears_lists",
        frames: [800, 300],
    },
];

const SIZES: [(u32, u32); 2] = [(640, 480), (1920, 1080)];

struct Options {
    runs: usize,
    quick: bool,
    scaling: bool,
    filter: Option<String>,
    timeout: Duration,
    no_mesa: bool,
}

fn usage() -> ! {
    eprintln!(
        "usage: bench [--scaling] [--quick] [--runs N] [--filter NAME] [--timeout SECONDS] [--no-mesa]\n\
         \x20 (default)        the table: every workload at 640x480 and 1920x1080 on Mesa and\n\
         \x20                  softgl, alternating; writes target/bench/results.md\n\
         \x20 --scaling        scaling instead (~3 min idle): frame time against pixels\n\
         \x20                  (fill_blend, textured at 320x240 .. 3840x2160), against\n\
         \x20                  triangles (tiny_200k, tiny_200k_arrays with 10k .. 1M at\n\
         \x20                  640x480), and the speed-up from 1 to 2 threads (SOFTGL_THREADS,\n\
         \x20                  LP_NUM_THREADS) of fill_blend and textured at 640x480 and\n\
         \x20                  1920x1080; writes target/bench/scaling.md and scaling.png\n\
         \x20 --quick          table: 3 runs per (workload, size, library) instead of 5;\n\
         \x20                  --scaling: 1 run instead of 3, the 3 smallest sizes and counts,\n\
         \x20                  threads at 640x480 only, a quarter of the frames (a test run)\n\
         \x20 --runs N         N runs each (overrides --quick)\n\
         \x20 --filter NAME    only workloads whose name contains NAME (repeatable)\n\
         \x20 --timeout S      cap on one run, seconds (default 120)\n\
         \x20 --no-mesa        run softgl alone even when the system libOSMesa is present"
    );
    std::process::exit(2)
}

fn parse_args() -> Options {
    let mut runs = None;
    let mut quick = false;
    let mut scaling = false;
    let mut no_mesa = false;
    let mut filter: Option<String> = None;
    let mut timeout = Duration::from_secs(120);
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let mut value = |what: &str| {
            args.next().unwrap_or_else(|| {
                eprintln!("{a} needs {what}");
                usage()
            })
        };
        match a.as_str() {
            "--quick" => quick = true,
            "--scaling" => scaling = true,
            "--no-mesa" => no_mesa = true,
            "--runs" => {
                let v = value("a number");
                runs = Some(
                    v.parse::<usize>()
                        .ok()
                        .filter(|&n| n > 0)
                        .unwrap_or_else(|| usage()),
                );
            }
            "--filter" => {
                let v = value("a name");
                filter = Some(match filter {
                    Some(f) => format!("{f},{v}"),
                    None => v,
                });
            }
            "--timeout" => {
                let v = value("seconds");
                let s = v
                    .parse::<f64>()
                    .ok()
                    .filter(|&s| s > 0.0)
                    .unwrap_or_else(|| usage());
                timeout = Duration::from_secs_f64(s);
            }
            "-h" | "--help" => usage(),
            _ => {
                eprintln!("unknown argument {a}");
                usage()
            }
        }
    }
    let default_runs = match (scaling, quick) {
        (false, false) => 5,
        (false, true) => 3,
        (true, false) => 3,
        (true, true) => 1,
    };
    Options {
        runs: runs.unwrap_or(default_runs),
        quick,
        scaling,
        filter,
        timeout,
        no_mesa,
    }
}

fn selected(name: &str, filter: &Option<String>) -> bool {
    match filter {
        None => true,
        Some(f) => f.split(',').any(|p| name.contains(p)),
    }
}

/// Runs `f`, turning a panic into `Err(message)` without the default
/// panic report (the bench prints its own).
fn catch<T>(f: impl FnOnce() -> T) -> Result<T, String> {
    let hook = std::panic::take_hook();
    std::panic::set_hook(Box::new(|_| {}));
    let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(f));
    std::panic::set_hook(hook);
    r.map_err(|e| {
        e.downcast_ref::<String>()
            .cloned()
            .or_else(|| e.downcast_ref::<&str>().map(|s| s.to_string()))
            .unwrap_or_else(|| "panic".into())
    })
}

// ---------------------------------------------------------------- machine

fn cpu_model() -> String {
    std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split_once(':'))
                .map(|(_, v)| v.trim().to_string())
        })
        .unwrap_or_else(|| "unknown CPU".into())
}

fn cores() -> usize {
    std::thread::available_parallelism()
        .map(|n| n.get())
        .unwrap_or(1)
}

fn cpuinfo_processors() -> usize {
    std::fs::read_to_string("/proc/cpuinfo")
        .map(|s| s.lines().filter(|l| l.starts_with("processor")).count())
        .unwrap_or(0)
}

fn threads_desc(var: &str) -> String {
    match std::env::var(var) {
        Ok(v) if !v.is_empty() => format!("{v} (`{var}={v}`)"),
        _ => format!("{} (all cores; `{var}` unset)", cores()),
    }
}

fn shell_line(cmd: &str, args: &[&str]) -> Option<String> {
    let o = Command::new(cmd)
        .args(args)
        .current_dir(root())
        .stderr(Stdio::null())
        .output()
        .ok()?;
    let s = String::from_utf8_lossy(&o.stdout).trim().to_string();
    (o.status.success() && !s.is_empty()).then_some(s)
}

fn mesa_version() -> String {
    shell_line("dpkg-query", &["-W", "-f", "${Version}", "libosmesa6"])
        .map(|v| format!("libosmesa6 {v}"))
        .unwrap_or_else(|| "version unknown".into())
}

fn softgl_revision() -> String {
    match shell_line("git", &["rev-parse", "--short", "HEAD"]) {
        Some(rev) => {
            let dirty =
                shell_line("git", &["status", "--porcelain", "--untracked-files=no"]).is_some();
            if dirty {
                format!("{rev} + uncommitted changes")
            } else {
                rev
            }
        }
        None => "no commit yet".into(),
    }
}

// ---------------------------------------------------------------- runs

#[derive(Clone, Copy)]
struct Sample {
    fps: f64,
    nonbg: Option<f64>,
}

/// What a run sets beyond `width height frames`; the default is nothing
/// (the table's runs).
#[derive(Clone, Copy, Default)]
struct Extra {
    /// The workload's fourth argument (triangles; see `bench.h`).
    count: Option<u32>,
    /// Threads for both libraries (`SOFTGL_THREADS`, `LP_NUM_THREADS`);
    /// `None` leaves the environment as it is.
    threads: Option<u32>,
}

/// Runs one workload once, capped at `timeout`.
#[allow(clippy::too_many_arguments)]
fn run_once(
    exe: &Path,
    on: RunOn,
    softgl_dir: &Path,
    w: u32,
    h: u32,
    frames: u32,
    extra: Extra,
    timeout: Duration,
) -> Result<Sample, String> {
    let mut cmd = command(exe, on, softgl_dir);
    cmd.arg(w.to_string())
        .arg(h.to_string())
        .arg(frames.to_string());
    if let Some(n) = extra.count {
        cmd.arg(n.to_string());
    }
    if let Some(t) = extra.threads {
        cmd.env("SOFTGL_THREADS", t.to_string())
            .env("LP_NUM_THREADS", t.to_string());
    }
    cmd.stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped());
    let mut child = cmd.spawn().map_err(|e| format!("cannot start: {e}"))?;
    let mut out = child.stdout.take().unwrap();
    let mut err = child.stderr.take().unwrap();
    let t_out = std::thread::spawn(move || {
        let mut s = String::new();
        let _ = out.read_to_string(&mut s);
        s
    });
    let t_err = std::thread::spawn(move || {
        let mut s = Vec::new();
        let _ = err.read_to_end(&mut s);
        String::from_utf8_lossy(&s).into_owned()
    });
    let start = Instant::now();
    let status = loop {
        match child.try_wait() {
            Ok(Some(st)) => break Some(st),
            Ok(None) if start.elapsed() >= timeout => {
                let _ = child.kill();
                let _ = child.wait();
                break None;
            }
            Ok(None) => std::thread::sleep(Duration::from_millis(10)),
            Err(e) => return Err(format!("wait failed: {e}")),
        }
    };
    let stdout = t_out.join().unwrap_or_default();
    let stderr = t_err.join().unwrap_or_default();
    let exe_s = exe.display().to_string();
    let exe_name = exe
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let last_err = stderr
        .lines()
        .rev()
        .find(|l| !l.trim().is_empty())
        .unwrap_or("")
        .trim()
        .replace(&exe_s, &exe_name);
    let why = |what: String| -> String {
        if last_err.is_empty() {
            what
        } else {
            let mut e = last_err.clone();
            if e.len() > 160 {
                let mut cut = 160;
                while !e.is_char_boundary(cut) {
                    cut -= 1;
                }
                e.truncate(cut);
                e.push('…');
            }
            format!("{what}: {e}")
        }
    };
    let Some(status) = status else {
        return Err(format!("timed out after {:.1} s", timeout.as_secs_f64()));
    };
    if !status.success() {
        use std::os::unix::process::ExitStatusExt;
        let what = match (status.code(), status.signal()) {
            (Some(c), _) => format!("exit {c}"),
            (None, Some(s)) => format!("signal {s}"),
            _ => "failed".into(),
        };
        return Err(why(what));
    }
    let line = stdout
        .lines()
        .find(|l| l.starts_with("fps "))
        .ok_or_else(|| why("no `fps` line".into()))?;
    let words: Vec<&str> = line.split_whitespace().collect();
    let field = |k: &str| {
        words
            .iter()
            .position(|w| *w == k)
            .and_then(|i| words.get(i + 1))
            .and_then(|v| v.parse::<f64>().ok())
    };
    let fps = field("fps")
        .filter(|f| f.is_finite() && *f > 0.0)
        .ok_or_else(|| format!("bad line `{line}`"))?;
    Ok(Sample {
        fps,
        nonbg: field("nonbg"),
    })
}

/// The outcome of all runs of one (workload, size) on one library.
enum Outcome {
    Ok(Vec<Sample>),
    Failed(String),
    /// Not run (library unavailable, build or compile failed); the reason.
    Skipped(String),
}

impl Outcome {
    fn median(&self) -> Option<f64> {
        match self {
            Outcome::Ok(s) if !s.is_empty() => {
                let mut v: Vec<f64> = s.iter().map(|s| s.fps).collect();
                v.sort_by(|a, b| a.partial_cmp(b).unwrap());
                let n = v.len();
                Some(if n % 2 == 1 {
                    v[n / 2]
                } else {
                    0.5 * (v[n / 2 - 1] + v[n / 2])
                })
            }
            _ => None,
        }
    }
    fn nonbg(&self) -> Option<f64> {
        match self {
            Outcome::Ok(s) => s.last().and_then(|s| s.nonbg),
            _ => None,
        }
    }
    fn cell(&self) -> String {
        match self {
            Outcome::Ok(s) => {
                let med = self.median().unwrap_or(0.0);
                let lo = s.iter().map(|s| s.fps).fold(f64::INFINITY, f64::min);
                let hi = s.iter().map(|s| s.fps).fold(0.0, f64::max);
                if s.len() > 1 {
                    format!("{} ({}–{})", fmt_fps(med), fmt_fps(lo), fmt_fps(hi))
                } else {
                    fmt_fps(med)
                }
            }
            Outcome::Failed(_) => "**failed**".into(),
            Outcome::Skipped(_) => "not run".into(),
        }
    }
}

fn fmt_fps(f: f64) -> String {
    if f >= 100.0 {
        format!("{f:.0}")
    } else if f >= 10.0 {
        format!("{f:.1}")
    } else {
        format!("{f:.2}")
    }
}

struct Row {
    workload: &'static str,
    size: (u32, u32),
    frames: u32,
    mesa: Outcome,
    softgl: Outcome,
}

fn lib_name(on: RunOn) -> &'static str {
    match on {
        RunOn::Mesa => "mesa",
        RunOn::Softgl => "softgl",
    }
}

/// What both modes share: where things are, which libraries can run.
struct Setup {
    have_mesa: bool,
    bench_dir: PathBuf,
    bin_dir: PathBuf,
    src_dir: PathBuf,
    softgl_dir: PathBuf,
    /// Why softgl cannot run (its build failed), if so.
    softgl_err: Option<String>,
}

impl Setup {
    /// Builds softgl and finds Mesa.
    fn prepare(opts: &Options) -> Setup {
        let have_mesa = !opts.no_mesa && system_osmesa_available();
        let bench_dir = out_dir("bench");
        let bin_dir = bench_dir.join("bin");
        std::fs::create_dir_all(&bin_dir).unwrap();
        let src_dir = root().join("bench").join("workloads");
        eprintln!("bench: building softgl (cargo build --release -p softgl-capi)");
        let (softgl_dir, softgl_err) = match catch(build_softgl) {
            Ok(d) => (d, None),
            Err(e) => {
                eprintln!("bench: softgl build failed: {e}");
                (
                    target_dir().join("release"),
                    Some(format!("softgl build failed: {e}")),
                )
            }
        };
        if opts.no_mesa {
            eprintln!("bench: --no-mesa: running softgl alone");
        } else if !have_mesa {
            eprintln!("bench: system libOSMesa not found (Debian: apt-get install libosmesa6-dev); running softgl alone");
        }
        Setup {
            have_mesa,
            bench_dir,
            bin_dir,
            src_dir,
            softgl_dir,
            softgl_err,
        }
    }

    /// Why a run on `on` of a program that compiled cannot happen, if so.
    fn unavailable(&self, on: RunOn) -> Option<String> {
        match on {
            RunOn::Mesa if !self.have_mesa => Some("libOSMesa missing".into()),
            RunOn::Softgl => self.softgl_err.clone(),
            _ => None,
        }
    }

    /// Compiles each workload once: against the system -lOSMesa when
    /// present (runs on both libraries), else against -lsoftgl.
    fn compile_workloads(&self, names: &[&str]) -> Vec<Result<PathBuf, String>> {
        let link = if self.have_mesa {
            LinkWith::SystemOsmesa
        } else {
            LinkWith::Softgl
        };
        let mut exes = Vec::new();
        for name in names {
            let src = self.src_dir.join(format!("{name}.c"));
            let exe = self.bin_dir.join(name);
            let r = if !self.have_mesa && self.softgl_err.is_some() {
                Err("nothing to link against".to_string())
            } else {
                let _ = std::fs::remove_file(&exe);
                catch(|| {
                    compile_c(
                        &src,
                        &exe,
                        link,
                        &self.softgl_dir,
                        std::slice::from_ref(&self.src_dir),
                    )
                })
                .map(|_| exe)
            };
            if let Err(e) = &r {
                eprintln!("bench: {name}: compile failed: {e}");
            }
            exes.push(r.map_err(|e| {
                // The first compiler or linker error line, if any.
                let first = e
                    .lines()
                    .skip(1)
                    .find(|l| l.contains("error") || l.contains("undefined reference"))
                    .unwrap_or("")
                    .trim()
                    .to_string();
                format!("compile failed: {first}")
            }));
        }
        exes
    }
}

fn main() {
    let opts = parse_args();
    if opts.scaling {
        let setup = Setup::prepare(&opts);
        scaling::run(&opts, &setup);
        return;
    }

    let workloads: Vec<&Workload> = WORKLOADS
        .iter()
        .filter(|w| selected(w.name, &opts.filter))
        .collect();
    if workloads.is_empty() {
        eprintln!(
            "no workload matches --filter {}; workloads: {}",
            opts.filter.as_deref().unwrap_or(""),
            WORKLOADS
                .iter()
                .map(|w| w.name)
                .collect::<Vec<_>>()
                .join(", ")
        );
        std::process::exit(2);
    }
    let setup = Setup::prepare(&opts);
    let names: Vec<&str> = workloads.iter().map(|w| w.name).collect();
    let exes = setup.compile_workloads(&names);
    let (have_mesa, softgl_err) = (setup.have_mesa, &setup.softgl_err);

    let t_all = Instant::now();
    let mut rows = Vec::new();
    for (w, exe) in workloads.iter().zip(&exes) {
        for (si, &(width, height)) in SIZES.iter().enumerate() {
            let frames = w.frames[si];
            let mut samples: [Vec<Sample>; 2] = [Vec::new(), Vec::new()];
            let mut fail: [Option<String>; 2] = [None, None];
            let skip = |on: RunOn| -> Option<String> {
                match exe {
                    Err(e) => Some(e.clone()),
                    Ok(_) => setup.unavailable(on),
                }
            };
            let skipped = [skip(RunOn::Mesa), skip(RunOn::Softgl)];
            if let Ok(exe) = exe {
                for run in 0..opts.runs {
                    // Alternate which library goes first in each round.
                    let order = if run % 2 == 0 {
                        [RunOn::Mesa, RunOn::Softgl]
                    } else {
                        [RunOn::Softgl, RunOn::Mesa]
                    };
                    for on in order {
                        let k = (on == RunOn::Softgl) as usize;
                        // After a failure, the remaining runs of that library are skipped.
                        if skipped[k].is_some() || fail[k].is_some() {
                            continue;
                        }
                        let r = run_once(
                            exe,
                            on,
                            &setup.softgl_dir,
                            width,
                            height,
                            frames,
                            Extra::default(),
                            opts.timeout,
                        );
                        let msg = match &r {
                            Ok(s) => format!("{} fps", fmt_fps(s.fps)),
                            Err(e) => format!("FAILED: {e}"),
                        };
                        eprintln!(
                            "bench: {} {}x{} run {}/{} {:6} {}",
                            w.name,
                            width,
                            height,
                            run + 1,
                            opts.runs,
                            lib_name(on),
                            msg
                        );
                        match r {
                            Ok(s) => samples[k].push(s),
                            Err(e) => fail[k] = Some(e),
                        }
                    }
                }
            }
            let outcome = |k: usize, samples: Vec<Sample>| match (&skipped[k], &fail[k]) {
                (Some(s), _) => Outcome::Skipped(s.clone()),
                (None, Some(f)) => Outcome::Failed(f.clone()),
                (None, None) => Outcome::Ok(samples),
            };
            let [ms, ss] = samples;
            rows.push(Row {
                workload: w.name,
                size: (width, height),
                frames,
                mesa: outcome(0, ms),
                softgl: outcome(1, ss),
            });
        }
    }

    let report = render(&rows, &opts, have_mesa, softgl_err, t_all.elapsed());
    println!("{report}");
    let path = setup.bench_dir.join("results.md");
    match std::fs::write(&path, &report) {
        Ok(()) => eprintln!("bench: wrote {}", path.display()),
        Err(e) => eprintln!("bench: cannot write {}: {e}", path.display()),
    }
}

/// The report lines that say what ran where: machine, softgl revision,
/// Mesa version, threads (Markdown list items).
fn machine_lines(opts: &Options, have_mesa: bool, softgl_err: &Option<String>) -> String {
    use std::fmt::Write;
    let mut s = String::new();
    let nproc = cpuinfo_processors();
    let _ = writeln!(
        s,
        "- machine: {} — {} cores available{}",
        cpu_model(),
        cores(),
        if nproc > 0 && nproc != cores() {
            format!(" ({nproc} in /proc/cpuinfo)")
        } else {
            String::new()
        }
    );
    let _ = writeln!(
        s,
        "- softgl: {} — threads: {}",
        softgl_revision(),
        threads_desc("SOFTGL_THREADS")
    );
    if have_mesa {
        let _ = writeln!(
            s,
            "- Mesa OSMesa llvmpipe: {} — threads: {}",
            mesa_version(),
            threads_desc("LP_NUM_THREADS")
        );
        if let Ok(d) = std::env::var("GALLIUM_DRIVER") {
            let _ = writeln!(
                s,
                "- note: `GALLIUM_DRIVER={d}` is set, Mesa may not be running llvmpipe"
            );
        }
    } else {
        let why = if opts.no_mesa {
            "`--no-mesa` given"
        } else {
            "**system libOSMesa not found**"
        };
        let _ = writeln!(s, "- Mesa: {why} — softgl alone, no ratios");
    }
    if let Some(e) = softgl_err {
        let _ = writeln!(s, "- softgl: **{}**", e.lines().next().unwrap_or(""));
    }
    s
}

fn render(
    rows: &[Row],
    opts: &Options,
    have_mesa: bool,
    softgl_err: &Option<String>,
    took: Duration,
) -> String {
    use std::fmt::Write;
    let mut s = String::new();
    let _ = writeln!(s, "# softgl bench\n");
    s.push_str(&machine_lines(opts, have_mesa, softgl_err));
    let _ = writeln!(
        s,
        "- {} run{} per (workload, size, library), libraries alternating; median fps (min–max); run cap {:.0} s; took {:.0} s\n",
        opts.runs,
        if opts.runs == 1 { "" } else { "s" },
        opts.timeout.as_secs_f64(),
        took.as_secs_f64()
    );

    let mut notes: Vec<String> = Vec::new();
    let mut log_ratios = Vec::new();
    if have_mesa {
        let _ = writeln!(
            s,
            "| workload | size | frames | Mesa fps | softgl fps | softgl/Mesa |"
        );
        let _ = writeln!(s, "|---|---|--:|--:|--:|--:|");
    } else {
        let _ = writeln!(s, "| workload | size | frames | softgl fps |");
        let _ = writeln!(s, "|---|---|--:|--:|");
    }
    for r in rows {
        let size = format!("{}×{}", r.size.0, r.size.1);
        let key = format!("{} {}", r.workload, size);
        for (lib, o) in [("Mesa", &r.mesa), ("softgl", &r.softgl)] {
            if let Outcome::Failed(e) = o {
                notes.push(format!("{key}, {lib}: {e}"));
            }
        }
        if let Outcome::Skipped(e) = &r.softgl {
            if softgl_err.is_none() {
                notes.push(format!("{key}: not run: {e}"));
            }
        }
        if have_mesa {
            let ratio = match (r.softgl.median(), r.mesa.median()) {
                (Some(a), Some(b)) if b > 0.0 => {
                    log_ratios.push((a / b).ln());
                    format!("{:.2}", a / b)
                }
                _ => "—".into(),
            };
            if let (Some(a), Some(b)) = (r.softgl.nonbg(), r.mesa.nonbg()) {
                if (a - b).abs() > 0.02 {
                    notes.push(format!(
                        "{key}: softgl covered {:.1}% of the pixels, Mesa {:.1}%: the ratio is suspect",
                        100.0 * a,
                        100.0 * b
                    ));
                }
            }
            let _ = writeln!(
                s,
                "| {} | {} | {} | {} | {} | {} |",
                r.workload,
                size,
                r.frames,
                r.mesa.cell(),
                r.softgl.cell(),
                ratio
            );
        } else {
            let _ = writeln!(
                s,
                "| {} | {} | {} | {} |",
                r.workload,
                size,
                r.frames,
                r.softgl.cell()
            );
        }
    }
    if have_mesa && !log_ratios.is_empty() {
        let g = (log_ratios.iter().sum::<f64>() / log_ratios.len() as f64).exp();
        let _ = writeln!(
            s,
            "\nGeometric mean of softgl/Mesa over {} rows: **{:.2}** (>1 = softgl faster).",
            log_ratios.len(),
            g
        );
    }
    if !notes.is_empty() {
        let _ = writeln!(s, "\nNotes:");
        for n in notes {
            let _ = writeln!(s, "- {n}");
        }
    }
    s
}
