//! `bench --scaling`: how frame time grows with the work, and how the fill
//! workloads scale with threads (issue 7's scaling criteria).
//!
//! Three measurements, each point run on Mesa and softgl alternately
//! (`Options::runs` rounds, the median taken), as the table does:
//! 1. frame time against pixels: `fill_blend` and `textured` at 320×240 …
//!    3840×2160 (fill-bound: the time should be a straight line in pixels);
//! 2. frame time against triangles: `tiny_200k` and `tiny_200k_arrays` with
//!    10k … 1M triangles (their fourth argument) at 640×480 (geometry-bound:
//!    1–2 px triangles, so the time should be a straight line in triangles);
//! 3. threads: `fill_blend` and `textured` at 640×480 and 1920×1080 with
//!    1 and 2 threads (`SOFTGL_THREADS` / `LP_NUM_THREADS`), the speed-up.
//!
//! Frame counts follow from a work budget per run (megapixels or triangles
//! drawn), so that every point takes a similar time and the whole run
//! about 3 minutes on an idle 2-core machine (~7 with other jobs keeping
//! both cores busy). Writes `target/bench/scaling.md` (the tables,
//! least-squares lines) and `target/bench/scaling.png` (the two curves).

use super::{
    catch, cores, fmt_fps, machine_lines, run_once, selected, Extra, Options, Outcome, Setup,
};
use image::Rgb;
use softgl_harness::plot::{self, Labels, Panel, Series};
use softgl_harness::RunOn;
use std::fmt::Write;
use std::path::PathBuf;
use std::time::{Duration, Instant};

/// A workload and the work one run of it should do: megapixels drawn
/// (frames × window pixels) for the fill sweeps, triangles for the geometry
/// sweep. Budgets are set so one softgl run takes ~0.5 s on 2 cores
/// (idle: fill_blend ~25 Mpixel/s, textured ~14 Mpixel/s, tiny triangles
/// ~2.3 M/s) and the whole `--scaling` run about 3 minutes when the
/// machine is idle.
struct Swept {
    name: &'static str,
    work_per_run: f64,
}

const FILL: &[Swept] = &[
    Swept {
        name: "fill_blend",
        work_per_run: 12.0,
    },
    Swept {
        name: "textured",
        work_per_run: 6.0,
    },
];

const GEOMETRY: &[Swept] = &[
    Swept {
        name: "tiny_200k",
        work_per_run: 1.5e6,
    },
    Swept {
        name: "tiny_200k_arrays",
        work_per_run: 1.5e6,
    },
];

/// Frames of a run are never fewer than this, so that one slow frame does
/// not make the whole sample.
pub const MIN_FRAMES: u32 = 3;

/// Frames for a run that should do `work_per_run` when a frame does
/// `work_per_frame`.
pub fn frames_for(work_per_frame: f64, work_per_run: f64) -> u32 {
    let f = (work_per_run / work_per_frame).ceil();
    if f.is_finite() && f > MIN_FRAMES as f64 {
        f.min(1_000_000.0) as u32
    } else {
        MIN_FRAMES
    }
}

/// What the run measures.
pub struct Plan {
    pub fill_sizes: Vec<(u32, u32)>,
    pub tri_counts: Vec<u32>,
    /// Window of the triangle sweep.
    pub tri_size: (u32, u32),
    pub thread_sizes: Vec<(u32, u32)>,
    pub thread_counts: [u32; 2],
    /// Multiplies every work budget (a quarter for `--quick`).
    pub budget: f64,
}

impl Plan {
    pub fn new(quick: bool) -> Plan {
        let fill_sizes = vec![
            (320, 240),
            (640, 480),
            (1280, 720),
            (1920, 1080),
            (2560, 1440),
            (3840, 2160),
        ];
        let tri_counts = vec![10_000, 30_000, 100_000, 300_000, 1_000_000];
        let thread_sizes = vec![(640, 480), (1920, 1080)];
        if quick {
            Plan {
                fill_sizes: fill_sizes[..3].to_vec(),
                tri_counts: tri_counts[..3].to_vec(),
                tri_size: (640, 480),
                thread_sizes: thread_sizes[..1].to_vec(),
                thread_counts: [1, 2],
                budget: 0.25,
            }
        } else {
            Plan {
                fill_sizes,
                tri_counts,
                tri_size: (640, 480),
                thread_sizes,
                thread_counts: [1, 2],
                budget: 1.0,
            }
        }
    }
}

fn megapixels((w, h): (u32, u32)) -> f64 {
    w as f64 * h as f64 / 1e6
}

/// A least-squares line y = a + b·x and its coefficient of determination.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fit {
    pub a: f64,
    pub b: f64,
    pub r2: f64,
}

/// The least-squares line through `pts`; `None` with fewer than two points
/// or when every x is the same.
pub fn linear_fit(pts: &[(f64, f64)]) -> Option<Fit> {
    let n = pts.len() as f64;
    if pts.len() < 2 {
        return None;
    }
    let mx = pts.iter().map(|p| p.0).sum::<f64>() / n;
    let my = pts.iter().map(|p| p.1).sum::<f64>() / n;
    let sxx: f64 = pts.iter().map(|p| (p.0 - mx).powi(2)).sum();
    let sxy: f64 = pts.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    let syy: f64 = pts.iter().map(|p| (p.1 - my).powi(2)).sum();
    if sxx <= 0.0 {
        return None;
    }
    let b = sxy / sxx;
    let a = my - b * mx;
    let ss_res: f64 = pts.iter().map(|p| (p.1 - a - b * p.0).powi(2)).sum();
    let r2 = if syy > 0.0 { 1.0 - ss_res / syy } else { 1.0 };
    Some(Fit { a, b, r2 })
}

/// The order of the configurations in round `round`: rotated by one each
/// round, so that each goes first as often as the others (with two, they
/// alternate as in the table).
pub fn round_order(n: usize, round: usize) -> Vec<usize> {
    (0..n).map(|i| (i + round) % n).collect()
}

/// One library with a thread setting.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
struct Config {
    on: RunOn,
    threads: Option<u32>,
}

impl Config {
    fn name(&self) -> String {
        let lib = match self.on {
            RunOn::Mesa => "mesa",
            RunOn::Softgl => "softgl",
        };
        match self.threads {
            Some(t) => format!("{lib} T={t}"),
            None => lib.into(),
        }
    }
}

const SWEEP_CONFIGS: [Config; 2] = [
    Config {
        on: RunOn::Mesa,
        threads: None,
    },
    Config {
        on: RunOn::Softgl,
        threads: None,
    },
];

/// One measured point: a workload at one size or count, every config.
struct Point {
    workload: &'static str,
    size: (u32, u32),
    count: Option<u32>,
    frames: u32,
    /// Indexed like the configs it was measured with.
    outcomes: Vec<Outcome>,
}

impl Point {
    /// Median milliseconds per frame of config `k`.
    fn ms(&self, k: usize) -> Option<f64> {
        self.outcomes[k].median().map(|fps| 1000.0 / fps)
    }
}

struct Runner<'a> {
    opts: &'a Options,
    setup: &'a Setup,
    done: usize,
    total: usize,
    started: Instant,
}

impl Runner<'_> {
    /// Runs `exe` at one point on each config, `opts.runs` rounds.
    #[allow(clippy::too_many_arguments)]
    fn measure(
        &mut self,
        workload: &'static str,
        exe: &Result<PathBuf, String>,
        configs: &[Config],
        size: (u32, u32),
        count: Option<u32>,
        frames: u32,
    ) -> Point {
        let n = configs.len();
        let skipped: Vec<Option<String>> = configs
            .iter()
            .map(|c| match exe {
                Err(e) => Some(e.clone()),
                Ok(_) => self.setup.unavailable(c.on),
            })
            .collect();
        let mut samples = vec![Vec::new(); n];
        let mut fail: Vec<Option<String>> = vec![None; n];
        if let Ok(exe) = exe {
            for round in 0..self.opts.runs {
                for k in round_order(n, round) {
                    if skipped[k].is_some() || fail[k].is_some() {
                        continue;
                    }
                    let extra = Extra {
                        count,
                        threads: configs[k].threads,
                    };
                    let r = run_once(
                        exe,
                        configs[k].on,
                        &self.setup.softgl_dir,
                        size.0,
                        size.1,
                        frames,
                        extra,
                        self.opts.timeout,
                    );
                    self.done += 1;
                    let msg = match &r {
                        Ok(s) => format!("{} fps", fmt_fps(s.fps)),
                        Err(e) => format!("FAILED: {e}"),
                    };
                    let what = match count {
                        Some(c) => format!("{workload} {}x{} {c} tris", size.0, size.1),
                        None => format!("{workload} {}x{}", size.0, size.1),
                    };
                    eprintln!(
                        "scaling: [{}/{} {:.0} s] {what} ({frames} frames) run {}/{} {:10} {msg}",
                        self.done,
                        self.total,
                        self.started.elapsed().as_secs_f64(),
                        round + 1,
                        self.opts.runs,
                        configs[k].name(),
                    );
                    match r {
                        Ok(s) => samples[k].push(s),
                        Err(e) => fail[k] = Some(e),
                    }
                }
            }
        }
        let outcomes = samples
            .into_iter()
            .enumerate()
            .map(|(k, s)| match (&skipped[k], &fail[k]) {
                (Some(e), _) => Outcome::Skipped(e.clone()),
                (None, Some(f)) => Outcome::Failed(f.clone()),
                (None, None) => Outcome::Ok(s),
            })
            .collect();
        Point {
            workload,
            size,
            count,
            frames,
            outcomes,
        }
    }
}

fn thread_configs(plan: &Plan) -> Vec<Config> {
    let mut v = Vec::new();
    for on in [RunOn::Mesa, RunOn::Softgl] {
        for t in plan.thread_counts {
            v.push(Config {
                on,
                threads: Some(t),
            });
        }
    }
    v
}

/// Everything measured.
struct Results {
    fill: Vec<Point>,
    geometry: Vec<Point>,
    threads: Vec<Point>,
}

pub fn run(opts: &Options, setup: &Setup) {
    let plan = Plan::new(opts.quick);
    let fill: Vec<&Swept> = FILL
        .iter()
        .filter(|w| selected(w.name, &opts.filter))
        .collect();
    let geometry: Vec<&Swept> = GEOMETRY
        .iter()
        .filter(|w| selected(w.name, &opts.filter))
        .collect();
    if fill.is_empty() && geometry.is_empty() {
        eprintln!(
            "no scaling workload matches --filter {}; they are: fill_blend, textured, tiny_200k, tiny_200k_arrays",
            opts.filter.as_deref().unwrap_or("")
        );
        std::process::exit(2);
    }
    let names: Vec<&str> = fill.iter().chain(&geometry).map(|w| w.name).collect();
    let exes = setup.compile_workloads(&names);
    let (fill_exes, geo_exes) = exes.split_at(fill.len());

    let tconfigs = thread_configs(&plan);
    // Runs planned, for the progress count (libraries that cannot run left out).
    let runnable = |cs: &[Config]| {
        cs.iter()
            .filter(|c| setup.unavailable(c.on).is_none())
            .count()
    };
    let total = opts.runs
        * (fill.len() * plan.fill_sizes.len() * runnable(&SWEEP_CONFIGS)
            + geometry.len() * plan.tri_counts.len() * runnable(&SWEEP_CONFIGS)
            + fill.len() * plan.thread_sizes.len() * runnable(&tconfigs));
    let mut runner = Runner {
        opts,
        setup,
        done: 0,
        total,
        started: Instant::now(),
    };
    let mut res = Results {
        fill: Vec::new(),
        geometry: Vec::new(),
        threads: Vec::new(),
    };
    for (w, exe) in fill.iter().zip(fill_exes) {
        for &size in &plan.fill_sizes {
            let frames = frames_for(megapixels(size), w.work_per_run * plan.budget);
            res.fill
                .push(runner.measure(w.name, exe, &SWEEP_CONFIGS, size, None, frames));
        }
    }
    for (w, exe) in geometry.iter().zip(geo_exes) {
        for &n in &plan.tri_counts {
            let frames = frames_for(n as f64, w.work_per_run * plan.budget);
            res.geometry.push(runner.measure(
                w.name,
                exe,
                &SWEEP_CONFIGS,
                plan.tri_size,
                Some(n),
                frames,
            ));
        }
    }
    for (w, exe) in fill.iter().zip(fill_exes) {
        for &size in &plan.thread_sizes {
            let frames = frames_for(megapixels(size), w.work_per_run * plan.budget);
            res.threads
                .push(runner.measure(w.name, exe, &tconfigs, size, None, frames));
        }
    }
    let took = runner.started.elapsed();

    let report = render(&res, &plan, &tconfigs, opts, setup, took);
    println!("{report}");
    let md = setup.bench_dir.join("scaling.md");
    match std::fs::write(&md, &report) {
        Ok(()) => eprintln!("bench: wrote {}", md.display()),
        Err(e) => eprintln!("bench: cannot write {}: {e}", md.display()),
    }
    let png = setup.bench_dir.join("scaling.png");
    let drawn = catch(|| draw(&res, &plan, setup.have_mesa).save(&png));
    match drawn {
        Ok(Ok(())) => eprintln!("bench: wrote {}", png.display()),
        Ok(Err(e)) => eprintln!("bench: cannot write {}: {e}", png.display()),
        Err(e) => eprintln!("bench: drawing the plot failed: {e}"),
    }
}

// ---------------------------------------------------------------- report

fn fmt_ms(ms: Option<f64>) -> String {
    match ms {
        Some(v) if v >= 100.0 => format!("{v:.0}"),
        Some(v) if v >= 10.0 => format!("{v:.1}"),
        Some(v) => format!("{v:.2}"),
        None => "—".into(),
    }
}

fn fmt_ratio(a: Option<f64>, b: Option<f64>) -> String {
    match (a, b) {
        (Some(a), Some(b)) if b > 0.0 => format!("{:.2}", a / b),
        _ => "—".into(),
    }
}

/// A failed or skipped cell's text, else the formatted value.
fn cell(o: &Outcome, v: String) -> String {
    match o {
        Outcome::Ok(_) => v,
        Outcome::Failed(_) => "**failed**".into(),
        Outcome::Skipped(_) => "not run".into(),
    }
}

/// Notes for the failed runs of `points`.
fn failures(points: &[Point], configs: &[Config], notes: &mut Vec<String>) {
    for p in points {
        for (o, c) in p.outcomes.iter().zip(configs) {
            if let Outcome::Failed(e) = o {
                let at = match p.count {
                    Some(n) => format!("{} triangles", n),
                    None => format!("{}×{}", p.size.0, p.size.1),
                };
                notes.push(format!("{} {at}, {}: {e}", p.workload, c.name()));
            }
        }
    }
}

/// The sweep table of `points` and the least-squares lines of each
/// workload and library. `x` gives a point's size in `unit`s
/// (pixels or triangles).
fn sweep_section(
    s: &mut String,
    points: &[Point],
    have_mesa: bool,
    unit: &str,
    x_of: impl Fn(&Point) -> f64,
    head: &str,
    size_of: impl Fn(&Point) -> String,
) {
    let libs: Vec<(usize, &str)> = if have_mesa {
        vec![(0, "Mesa"), (1, "softgl")]
    } else {
        vec![(1, "softgl")]
    };
    let mut h = format!("| workload | {head} | frames |");
    let mut rule = String::from("|---|--:|--:|");
    for (_, l) in &libs {
        let _ = write!(h, " {l} ms/frame |");
        rule.push_str("--:|");
    }
    for (_, l) in &libs {
        let _ = write!(h, " {l} ns/{unit} |");
        rule.push_str("--:|");
    }
    if have_mesa {
        h.push_str(" softgl/Mesa speed |");
        rule.push_str("--:|");
    }
    let _ = writeln!(s, "{h}\n{rule}");
    for p in points {
        let mut row = format!("| {} | {} | {} |", p.workload, size_of(p), p.frames);
        for &(k, _) in &libs {
            let _ = write!(row, " {} |", cell(&p.outcomes[k], fmt_ms(p.ms(k))));
        }
        for &(k, _) in &libs {
            let per = p.ms(k).map(|ms| ms * 1e6 / x_of(p));
            let _ = write!(row, " {} |", cell(&p.outcomes[k], fmt_ms(per)));
        }
        if have_mesa {
            // Speed ratio = Mesa's time / softgl's (>1: softgl faster).
            let _ = write!(row, " {} |", fmt_ratio(p.ms(0), p.ms(1)));
        }
        let _ = writeln!(s, "{row}");
    }

    let mut workloads: Vec<&str> = points.iter().map(|p| p.workload).collect();
    workloads.dedup();
    let mut fits = Vec::new();
    for w in &workloads {
        for &(k, l) in &libs {
            let pts: Vec<(f64, f64)> = points
                .iter()
                .filter(|p| p.workload == *w)
                .filter_map(|p| p.ms(k).map(|ms| (x_of(p), ms)))
                .collect();
            if let Some(f) = linear_fit(&pts) {
                fits.push(format!(
                    "| {w} | {l} | {:.2} | {:.1} | {:.4} |",
                    f.a,
                    f.b * 1e6,
                    f.r2
                ));
            }
        }
    }
    if !fits.is_empty() {
        let _ = writeln!(
            s,
            "\nLeast-squares line through each curve, ms per frame = a + b × {unit}s \
             (R² = 1: exactly linear; a: the fixed cost of a frame):\n"
        );
        let _ = writeln!(
            s,
            "| workload | library | a (ms) | b (ns per {unit}) | R² |"
        );
        let _ = writeln!(s, "|---|---|--:|--:|--:|");
        for f in fits {
            let _ = writeln!(s, "{f}");
        }
    }
}

fn render(
    res: &Results,
    plan: &Plan,
    tconfigs: &[Config],
    opts: &Options,
    setup: &Setup,
    took: Duration,
) -> String {
    let have_mesa = setup.have_mesa;
    let mut s = String::new();
    let _ = writeln!(s, "# softgl scaling\n");
    s.push_str(&machine_lines(opts, have_mesa, &setup.softgl_err));
    let _ = writeln!(
        s,
        "- {} run{} per point and library, libraries alternating; median; run cap {:.0} s; took {:.0} s{}\n",
        opts.runs,
        if opts.runs == 1 { "" } else { "s" },
        opts.timeout.as_secs_f64(),
        took.as_secs_f64(),
        if opts.quick { " (`--quick`: fewer sizes and frames)" } else { "" }
    );
    let args: Vec<String> = std::env::args().skip(1).collect();
    let _ = writeln!(
        s,
        "Reproduce: `cargo run --release -p softgl-harness --bin bench -- {}`; \
         the plot of the two sweeps is `target/bench/scaling.png`. \
         ms/frame = 1000 / median fps.\n",
        args.join(" ")
    );

    let mut notes = Vec::new();
    if !res.fill.is_empty() {
        let _ = writeln!(
            s,
            "## Frame time against pixels (fill-bound)\n\n\
             `fill_blend`: 10 blended, depth-tested full-window layers; `textured`: 4 lit, \
             trilinear-textured layers. Each frame clears and draws the whole window.\n"
        );
        sweep_section(
            &mut s,
            &res.fill,
            have_mesa,
            "pixel",
            |p| p.size.0 as f64 * p.size.1 as f64,
            "size",
            |p| format!("{}×{}", p.size.0, p.size.1),
        );
        failures(&res.fill, &SWEEP_CONFIGS, &mut notes);
        let _ = writeln!(s);
    }
    if !res.geometry.is_empty() {
        let _ = writeln!(
            s,
            "## Frame time against triangles (geometry-bound)\n\n\
             `tiny_200k` (immediate mode) and `tiny_200k_arrays` (one `glDrawArrays`) with the \
             triangle count as their fourth argument, at {}×{}: triangles of 1–2 px, so \
             transform, setup and binning dominate.\n",
            plan.tri_size.0, plan.tri_size.1
        );
        sweep_section(
            &mut s,
            &res.geometry,
            have_mesa,
            "triangle",
            |p| p.count.unwrap_or(1) as f64,
            "triangles",
            |p| {
                p.count
                    .map(|n| plot::tick_label(n as f64, Labels::Si))
                    .unwrap_or_default()
            },
        );
        failures(&res.geometry, &SWEEP_CONFIGS, &mut notes);
        let _ = writeln!(s);
    }
    if !res.threads.is_empty() {
        let [t1, t2] = plan.thread_counts;
        let _ = writeln!(
            s,
            "## Threads: {t1} against {t2}\n\n\
             `SOFTGL_THREADS` and `LP_NUM_THREADS` set to {t1}, then {t2}; this machine has {} \
             core{}. Target of issue 7: softgl's fill and textured workloads ≥ 1.8× faster with \
             2 threads.\n",
            cores(),
            if cores() == 1 { "" } else { "s" }
        );
        let _ = writeln!(
            s,
            "| workload | size | frames | library | fps, {t1} thread{} | fps, {t2} threads | speed-up |",
            if t1 == 1 { "" } else { "s" }
        );
        let _ = writeln!(s, "|---|---|--:|---|--:|--:|--:|");
        for p in &res.threads {
            for on in [RunOn::Mesa, RunOn::Softgl] {
                if on == RunOn::Mesa && !have_mesa {
                    continue;
                }
                let k = |t: u32| {
                    tconfigs
                        .iter()
                        .position(|c| c.on == on && c.threads == Some(t))
                        .unwrap()
                };
                let (k1, k2) = (k(t1), k(t2));
                let fps = |k: usize| {
                    cell(
                        &p.outcomes[k],
                        p.outcomes[k].median().map(fmt_fps).unwrap_or_default(),
                    )
                };
                let speedup = match (p.outcomes[k1].median(), p.outcomes[k2].median()) {
                    (Some(a), Some(b)) if a > 0.0 => format!("{:.2}×", b / a),
                    _ => "—".into(),
                };
                let _ = writeln!(
                    s,
                    "| {} | {}×{} | {} | {} | {} | {} | {} |",
                    p.workload,
                    p.size.0,
                    p.size.1,
                    p.frames,
                    if on == RunOn::Mesa { "Mesa" } else { "softgl" },
                    fps(k1),
                    fps(k2),
                    speedup,
                );
            }
        }
        failures(&res.threads, tconfigs, &mut notes);
        let _ = writeln!(s);
    }
    if !notes.is_empty() {
        let _ = writeln!(s, "\nNotes:");
        for n in notes {
            let _ = writeln!(s, "- {n}");
        }
    }
    s
}

// ---------------------------------------------------------------- plot

/// Line colour per workload; softgl solid, Mesa (llvmpipe) dashed.
fn color_of(workload: &str) -> Rgb<u8> {
    match workload {
        "fill_blend" => Rgb([31, 96, 196]),
        "textured" => Rgb([222, 110, 20]),
        "tiny_200k" => Rgb([30, 150, 60]),
        "tiny_200k_arrays" => Rgb([150, 50, 170]),
        _ => Rgb([90, 90, 90]),
    }
}

/// One series per (workload, library) of `points`, x from `x_of`.
fn series(points: &[Point], have_mesa: bool, x_of: impl Fn(&Point) -> f64) -> Vec<Series> {
    let mut workloads: Vec<&str> = points.iter().map(|p| p.workload).collect();
    workloads.dedup();
    let mut out = Vec::new();
    for w in workloads {
        for (k, lib) in [(1usize, "softgl"), (0, "Mesa")] {
            if k == 0 && !have_mesa {
                continue;
            }
            out.push(Series {
                label: format!("{lib} {w}"),
                color: color_of(w),
                dashed: k == 0,
                points: points
                    .iter()
                    .filter(|p| p.workload == w)
                    .filter_map(|p| p.ms(k).map(|ms| (x_of(p), ms)))
                    .collect(),
            });
        }
    }
    out
}

fn draw(res: &Results, plan: &Plan, have_mesa: bool) -> image::RgbImage {
    let guide = Some("slope 1 (linear)".to_string());
    let panels = [
        Panel {
            title: "Fill-bound: frame time against pixels".into(),
            x_label: "megapixels per frame".into(),
            y_label: "ms per frame".into(),
            x_labels: Labels::Plain,
            y_labels: Labels::Plain,
            series: series(&res.fill, have_mesa, |p| megapixels(p.size)),
            guide: guide.clone(),
        },
        Panel {
            title: format!(
                "Geometry-bound: frame time against triangles ({}x{})",
                plan.tri_size.0, plan.tri_size.1
            ),
            x_label: "triangles per frame".into(),
            y_label: "ms per frame".into(),
            x_labels: Labels::Si,
            y_labels: Labels::Plain,
            series: series(&res.geometry, have_mesa, |p| p.count.unwrap_or(1) as f64),
            guide,
        },
    ];
    // 840 wide: two legend columns fit "softgl tiny_200k_arrays".
    plot::render(&panels, 840, 560)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frames_follow_the_budget_with_a_floor() {
        // 8 Mpixel at 640×480 (0.3072 Mpixel) → 27 frames.
        assert_eq!(frames_for(0.3072, 8.0), 27);
        assert_eq!(frames_for(0.0768, 8.0), 105);
        // 3840×2160 is more than the budget in one frame: the floor.
        assert_eq!(frames_for(8.2944, 8.0), MIN_FRAMES);
        assert_eq!(frames_for(1e6, 1e6), MIN_FRAMES);
        assert_eq!(frames_for(10_000.0, 1e6), 100);
        assert_eq!(frames_for(0.0, 1.0), MIN_FRAMES);
    }

    #[test]
    fn plans_measure_what_issue_7_names() {
        let full = Plan::new(false);
        assert_eq!(full.fill_sizes.first(), Some(&(320, 240)));
        assert_eq!(full.fill_sizes.last(), Some(&(3840, 2160)));
        assert_eq!(full.fill_sizes.len(), 6);
        assert_eq!(
            full.tri_counts,
            [10_000, 30_000, 100_000, 300_000, 1_000_000]
        );
        assert_eq!(full.thread_sizes, [(640, 480), (1920, 1080)]);
        assert_eq!(full.thread_counts, [1, 2]);
        let quick = Plan::new(true);
        assert!(quick.fill_sizes.len() < full.fill_sizes.len());
        assert!(quick.budget < full.budget);
        // Sizes grow, so the plot's lines run left to right.
        assert!(full
            .fill_sizes
            .windows(2)
            .all(|w| megapixels(w[0]) < megapixels(w[1])));
    }

    #[test]
    fn linear_fit_recovers_a_line() {
        let pts: Vec<(f64, f64)> = (1..=6).map(|i| (i as f64, 2.0 + 0.5 * i as f64)).collect();
        let f = linear_fit(&pts).unwrap();
        assert!(
            (f.a - 2.0).abs() < 1e-12 && (f.b - 0.5).abs() < 1e-12,
            "{f:?}"
        );
        assert!((f.r2 - 1.0).abs() < 1e-12);
        // Off the line: R² below 1, slope still the trend.
        let bent = [(1.0, 1.0), (2.0, 2.0), (3.0, 9.0), (4.0, 4.0)];
        let g = linear_fit(&bent).unwrap();
        assert!(g.r2 < 0.6 && g.r2 > 0.0, "{g:?}");
        assert!(g.b > 0.0);
        // Known values: y = x² on 0, 1, 2 → b = 2, a = −1/3, R² = 12/13 (regression sum 8 of total 26/3).
        let sq = linear_fit(&[(0.0, 0.0), (1.0, 1.0), (2.0, 4.0)]).unwrap();
        assert!((sq.b - 2.0).abs() < 1e-12);
        assert!((sq.a + 1.0 / 3.0).abs() < 1e-12);
        assert!((sq.r2 - 12.0 / 13.0).abs() < 1e-12, "{sq:?}");
        assert_eq!(linear_fit(&[(1.0, 1.0)]), None);
        assert_eq!(linear_fit(&[(1.0, 1.0), (1.0, 2.0)]), None);
        // A flat line is exactly linear.
        assert_eq!(linear_fit(&[(1.0, 3.0), (2.0, 3.0)]).unwrap().r2, 1.0);
    }

    #[test]
    fn round_order_gives_each_config_each_place() {
        assert_eq!(round_order(2, 0), [0, 1]);
        assert_eq!(round_order(2, 1), [1, 0]);
        for n in 1..=4 {
            for place in 0..n {
                let firsts: Vec<usize> = (0..n).map(|r| round_order(n, r)[place]).collect();
                let mut sorted = firsts.clone();
                sorted.sort();
                assert_eq!(sorted, (0..n).collect::<Vec<_>>(), "n {n} place {place}");
            }
        }
    }

    fn point(workload: &'static str, size: (u32, u32), count: Option<u32>, fps: [f64; 2]) -> Point {
        let ok = |f: f64| {
            Outcome::Ok(vec![super::super::Sample {
                fps: f,
                nonbg: None,
            }])
        };
        Point {
            workload,
            size,
            count,
            frames: 3,
            outcomes: vec![ok(fps[0]), ok(fps[1])],
        }
    }

    #[test]
    fn the_plot_has_a_line_per_workload_and_library() {
        let plan = Plan::new(true);
        let res = Results {
            fill: plan
                .fill_sizes
                .iter()
                .map(|&sz| {
                    point(
                        "fill_blend",
                        sz,
                        None,
                        [1e4 / megapixels(sz).max(1e-3), 50.0],
                    )
                })
                .collect(),
            geometry: plan
                .tri_counts
                .iter()
                .map(|&n| {
                    point(
                        "tiny_200k",
                        plan.tri_size,
                        Some(n),
                        [1e6 / n as f64, 2e6 / n as f64],
                    )
                })
                .collect(),
            threads: Vec::new(),
        };
        // softgl and Mesa of each workload, drawn softgl first.
        let s = series(&res.fill, true, |p| megapixels(p.size));
        assert_eq!(s.len(), 2);
        assert_eq!(s[0].label, "softgl fill_blend");
        assert!(!s[0].dashed && s[1].dashed);
        // softgl's median fps is outcomes[1] = 50 → 20 ms at every size.
        assert!(s[0].points.iter().all(|&(_, ms)| (ms - 20.0).abs() < 1e-9));
        assert_eq!(
            series(&res.geometry, false, |p| p.count.unwrap() as f64).len(),
            1
        );

        let img = draw(&res, &plan, true);
        assert_eq!(img.width(), 2 * 840);
        let has = |c: Rgb<u8>, x0: u32, x1: u32| {
            (x0..x1).any(|x| (0..img.height()).any(|y| *img.get_pixel(x, y) == c))
        };
        assert!(has(color_of("fill_blend"), 0, 840));
        assert!(!has(color_of("fill_blend"), 840, 1680));
        assert!(has(color_of("tiny_200k"), 840, 1680));
        assert!(!has(color_of("textured"), 0, 1680));
    }

    #[test]
    fn thread_configs_cover_both_libraries_and_counts() {
        let c = thread_configs(&Plan::new(false));
        assert_eq!(c.len(), 4);
        for on in [RunOn::Mesa, RunOn::Softgl] {
            for t in [1, 2] {
                assert!(c.contains(&Config {
                    on,
                    threads: Some(t)
                }));
            }
        }
    }
}
