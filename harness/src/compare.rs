//! Image comparison for the C-example test (`harness/tests/compare.rs`):
//! reading the PAM files the examples write, the metrics, the pass rule, the
//! side-by-side diff picture, running an example with a time limit.
//!
//! Metric (per scene, expected = Mesa or its committed reference, actual =
//! softgl), all over RGBA8 pixels:
//! - share of pixels whose four channels are all within ±1, and within ±3;
//! - mean absolute error per channel, and the largest channel error;
//! - for edge scenes, "coverage": a pixel is covered when it differs from
//!   the clear colour in any channel; the sets of covered pixels must be
//!   identical.
//!
//! A scene passes when the images have the same size, at least
//! [`PASS_WITHIN3_PERMILLE`]‰ of the pixels are within ±3, the mean absolute
//! error of every channel is at most [`PASS_MEAN_ERROR`], and (edge scenes
//! only) no pixel differs in coverage.

use image::{Rgb, RgbImage, RgbaImage};
use std::io::Read;
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// Pass threshold: share of pixels within ±3 on every channel, in ‰ (99.5 %).
pub const PASS_WITHIN3_PERMILLE: u64 = 995;

/// Pass threshold: mean absolute error per channel (the lighting issue's
/// bar: ≤ 1.0).
pub const PASS_MEAN_ERROR: f64 = 1.0;

/// Amplification of the absolute difference in the diff panel.
pub const DIFF_GAIN: u32 = 8;

/// Per-channel error above which the diff panel shows pure magenta.
pub const DIFF_TOLERANCE: u8 = 3;

/// The result of comparing two RGBA images.
#[derive(Clone, Debug, PartialEq)]
pub struct Metrics {
    /// Pixels compared (0 when the sizes differ).
    pub pixels: u64,
    /// Pixels equal in all four channels.
    pub exact: u64,
    /// Pixels with all four channels within ±1.
    pub within1: u64,
    /// Pixels with all four channels within ±3.
    pub within3: u64,
    /// Mean absolute error of R, G, B, A.
    pub mean_abs: [f64; 4],
    /// Largest absolute channel error anywhere.
    pub max_err: u8,
    /// Pixels covered in one image but not the other; `None` when coverage
    /// was not checked.
    pub coverage_diff: Option<u64>,
    /// Set when the two images differ in size: "expected WxH, actual WxH".
    pub size_mismatch: Option<String>,
}

impl Metrics {
    /// Share of pixels within ±1, in percent.
    pub fn pct_within1(&self) -> f64 {
        pct(self.within1, self.pixels)
    }

    /// Share of pixels within ±3, in percent.
    pub fn pct_within3(&self) -> f64 {
        pct(self.within3, self.pixels)
    }

    /// The pass rule (see the module documentation).
    pub fn passes(&self) -> bool {
        self.size_mismatch.is_none()
            && self.pixels > 0
            && self.within3 * 1000 >= self.pixels * PASS_WITHIN3_PERMILLE
            && self.mean_abs.iter().all(|&m| m <= PASS_MEAN_ERROR)
            && self.coverage_diff.unwrap_or(0) == 0
    }

    /// True when the two images were identical.
    pub fn identical(&self) -> bool {
        self.size_mismatch.is_none() && self.max_err == 0 && self.coverage_diff.unwrap_or(0) == 0
    }
}

fn pct(n: u64, d: u64) -> f64 {
    if d == 0 {
        0.0
    } else {
        n as f64 * 100.0 / d as f64
    }
}

/// Compares `actual` against `expected`. With `coverage_clear = Some(c)` the
/// coverage sets (pixels != `c`) are compared too.
pub fn compare(
    expected: &RgbaImage,
    actual: &RgbaImage,
    coverage_clear: Option<[u8; 4]>,
) -> Metrics {
    if expected.dimensions() != actual.dimensions() {
        let (ew, eh) = expected.dimensions();
        let (aw, ah) = actual.dimensions();
        return Metrics {
            pixels: 0,
            exact: 0,
            within1: 0,
            within3: 0,
            mean_abs: [0.0; 4],
            max_err: 255,
            coverage_diff: coverage_clear.map(|_| 0),
            size_mismatch: Some(format!("expected {ew}x{eh}, actual {aw}x{ah}")),
        };
    }
    let mut m = Metrics {
        pixels: 0,
        exact: 0,
        within1: 0,
        within3: 0,
        mean_abs: [0.0; 4],
        max_err: 0,
        coverage_diff: coverage_clear.map(|_| 0),
        size_mismatch: None,
    };
    let mut sum = [0u64; 4];
    for (e, a) in expected.pixels().zip(actual.pixels()) {
        let mut worst = 0u8;
        for (s, (x, y)) in sum.iter_mut().zip(e.0.iter().zip(a.0.iter())) {
            let d = x.abs_diff(*y);
            *s += d as u64;
            worst = worst.max(d);
        }
        m.pixels += 1;
        m.exact += (worst == 0) as u64;
        m.within1 += (worst <= 1) as u64;
        m.within3 += (worst <= 3) as u64;
        m.max_err = m.max_err.max(worst);
        if let (Some(clear), Some(n)) = (coverage_clear, m.coverage_diff.as_mut()) {
            if (e.0 != clear) != (a.0 != clear) {
                *n += 1;
            }
        }
    }
    for (mean, s) in m.mean_abs.iter_mut().zip(sum) {
        *mean = if m.pixels == 0 {
            0.0
        } else {
            s as f64 / m.pixels as f64
        };
    }
    m
}

/// One table row: scene, %±1, %±3, mean error (r/g/b/a), max error,
/// coverage diffs ("-" when not checked), verdict (PASS when `pass`).
pub fn table_row(scene: &str, m: &Metrics, pass: bool) -> String {
    let cov = match m.coverage_diff {
        None => "-".to_string(),
        Some(n) => n.to_string(),
    };
    let mean = format!(
        "{:.3}/{:.3}/{:.3}/{:.3}",
        m.mean_abs[0], m.mean_abs[1], m.mean_abs[2], m.mean_abs[3]
    );
    let verdict = if pass { "PASS" } else { "FAIL" };
    let mut row = format!(
        "{scene:<18} {:>8.3} {:>8.3} {mean:>27} {:>4} {cov:>8}  {verdict}",
        m.pct_within1(),
        m.pct_within3(),
        m.max_err
    );
    if let Some(s) = &m.size_mismatch {
        row.push_str(&format!(" (size: {s})"));
    }
    row
}

/// Header matching [`table_row`].
pub fn table_header() -> String {
    format!(
        "{:<18} {:>8} {:>8} {:>27} {:>4} {:>8}  {}",
        "scene", "%±1", "%±3", "mean err r/g/b/a", "max", "coverage", "result"
    )
}

/// The picture a person looks at: expected | actual | diff, side by side,
/// separated by 2-pixel grey bars. Expected and actual show RGB (alpha
/// dropped); the diff shows the absolute difference ×[`DIFF_GAIN`] per
/// colour channel (an alpha difference brightens all three), and pure
/// magenta where any channel is off by more than [`DIFF_TOLERANCE`] or the
/// pixel exists in only one image. `actual = None` (the program produced
/// nothing) shows a black actual panel and an all-magenta diff.
pub fn side_by_side(expected: &RgbaImage, actual: Option<&RgbaImage>) -> RgbImage {
    const GAP: u32 = 2;
    let (ew, eh) = expected.dimensions();
    let (aw, ah) = actual.map_or((0, 0), |a| a.dimensions());
    let (pw, ph) = (ew.max(aw).max(1), eh.max(ah).max(1));
    let mut out = RgbImage::from_pixel(3 * pw + 2 * GAP, ph, Rgb([96, 96, 96]));
    let get = |img: Option<&RgbaImage>, x: u32, y: u32| {
        img.filter(|i| x < i.width() && y < i.height())
            .map(|i| i.get_pixel(x, y).0)
    };
    for y in 0..ph {
        for x in 0..pw {
            let e = get(Some(expected), x, y);
            let a = get(actual, x, y);
            let rgb = |p: Option<[u8; 4]>| p.map_or(Rgb([0, 0, 0]), |p| Rgb([p[0], p[1], p[2]]));
            out.put_pixel(x, y, rgb(e));
            out.put_pixel(pw + GAP + x, y, rgb(a));
            let d = match (e, a) {
                (Some(e), Some(a)) => {
                    let dc: [u8; 4] = std::array::from_fn(|c| e[c].abs_diff(a[c]));
                    if dc.iter().any(|&d| d > DIFF_TOLERANCE) {
                        Rgb([255, 0, 255])
                    } else {
                        let amp = |c: usize| (dc[c].max(dc[3]) as u32 * DIFF_GAIN).min(255) as u8;
                        Rgb([amp(0), amp(1), amp(2)])
                    }
                }
                _ => Rgb([255, 0, 255]),
            };
            out.put_pixel(2 * (pw + GAP) + x, y, d);
        }
    }
    out
}

/// Reads a binary PAM (P7, DEPTH 4, MAXVAL 255, TUPLTYPE RGB_ALPHA) as the
/// C examples write it: top row first, like an image file.
pub fn parse_pam(bytes: &[u8]) -> Result<RgbaImage, String> {
    let mut pos = 0;
    let mut line = || -> Result<&str, String> {
        let rest = &bytes[pos..];
        let n = rest
            .iter()
            .position(|&b| b == b'\n')
            .ok_or("PAM header not terminated")?;
        pos += n + 1;
        std::str::from_utf8(&rest[..n]).map_err(|_| "PAM header is not text".to_string())
    };
    if line()?.trim() != "P7" {
        return Err("not a PAM file (no P7 magic)".into());
    }
    let (mut w, mut h, mut depth, mut maxval, mut tupl) = (None, None, None, None, None);
    loop {
        let l = line()?.trim().to_string();
        if l.is_empty() || l.starts_with('#') {
            continue;
        }
        if l == "ENDHDR" {
            break;
        }
        let (k, v) = l
            .split_once(char::is_whitespace)
            .ok_or_else(|| format!("bad PAM header line {l:?}"))?;
        let v = v.trim();
        let num = || {
            v.parse::<u32>()
                .map_err(|_| format!("bad number in PAM header line {l:?}"))
        };
        match k {
            "WIDTH" => w = Some(num()?),
            "HEIGHT" => h = Some(num()?),
            "DEPTH" => depth = Some(num()?),
            "MAXVAL" => maxval = Some(num()?),
            "TUPLTYPE" => tupl = Some(v.to_string()),
            _ => return Err(format!("unknown PAM header line {l:?}")),
        }
    }
    let (w, h) = (
        w.ok_or("PAM without WIDTH")?,
        h.ok_or("PAM without HEIGHT")?,
    );
    if depth != Some(4) || maxval != Some(255) || tupl.as_deref() != Some("RGB_ALPHA") {
        return Err(format!(
            "PAM must be DEPTH 4, MAXVAL 255, TUPLTYPE RGB_ALPHA (got {depth:?}, {maxval:?}, {tupl:?})"
        ));
    }
    let need = w as usize * h as usize * 4;
    let data = &bytes[pos..];
    if data.len() != need {
        return Err(format!(
            "PAM {w}x{h} needs {need} bytes of pixels, file has {}",
            data.len()
        ));
    }
    RgbaImage::from_raw(w, h, data.to_vec()).ok_or_else(|| "PAM size overflow".to_string())
}

/// [`parse_pam`] on a file.
pub fn read_pam(path: &Path) -> Result<RgbaImage, String> {
    let bytes = std::fs::read(path).map_err(|e| format!("reading {}: {e}", path.display()))?;
    parse_pam(&bytes).map_err(|e| format!("{}: {e}", path.display()))
}

/// Reads an RGBA8 PNG (a committed reference).
pub fn read_png(path: &Path) -> Result<RgbaImage, String> {
    Ok(image::open(path)
        .map_err(|e| format!("reading {}: {e}", path.display()))?
        .to_rgba8())
}

/// Runs `cmd` with `args`, stdout/stderr going to `log`, killing it after
/// `limit`. Ok when it exited with status 0; Err with a description
/// (exit status or signal, and the end of its output) otherwise.
pub fn run_with_timeout(cmd: Command, log: &Path, limit: Duration) -> Result<(), String> {
    run_capturing(cmd, None, log, limit)
}

/// Like [`run_with_timeout`], with the program's standard output written to
/// `stdout` apart from its standard error (which goes to `log`), so that the
/// printed text can be compared.
pub fn run_with_timeout_stdout(
    cmd: Command,
    stdout: &Path,
    log: &Path,
    limit: Duration,
) -> Result<(), String> {
    run_capturing(cmd, Some(stdout), log, limit)
}

fn run_capturing(
    mut cmd: Command,
    stdout: Option<&Path>,
    log: &Path,
    limit: Duration,
) -> Result<(), String> {
    let f = std::fs::File::create(log).map_err(|e| format!("creating {}: {e}", log.display()))?;
    let f2 = f.try_clone().map_err(|e| e.to_string())?;
    let out = match stdout {
        Some(p) => {
            std::fs::File::create(p).map_err(|e| format!("creating {}: {e}", p.display()))?
        }
        None => f2.try_clone().map_err(|e| e.to_string())?,
    };
    cmd.stdin(Stdio::null()).stdout(out).stderr(f2);
    let mut child = cmd
        .spawn()
        .map_err(|e| format!("starting {:?}: {e}", cmd.get_program()))?;
    let start = Instant::now();
    let status = loop {
        if let Some(st) = child.try_wait().map_err(|e| e.to_string())? {
            break st;
        }
        if start.elapsed() > limit {
            let _ = child.kill();
            let _ = child.wait();
            return Err(format!(
                "timed out after {} s{}",
                limit.as_secs(),
                log_tail(log)
            ));
        }
        std::thread::sleep(Duration::from_millis(10));
    };
    if status.success() {
        Ok(())
    } else {
        Err(format!("{status}{}", log_tail(log)))
    }
}

/// The last lines of a log file, prefixed with ": ", or "" when empty.
fn log_tail(log: &Path) -> String {
    let mut s = String::new();
    if let Ok(mut f) = std::fs::File::open(log) {
        let _ = f.read_to_string(&mut s);
    }
    let lines: Vec<&str> = s.lines().collect();
    let tail = &lines[lines.len().saturating_sub(6)..];
    if tail.is_empty() {
        String::new()
    } else {
        format!(": {}", tail.join(" | "))
    }
}

/// Where the dynamic loader would take `libOSMesa.so.8` from when running
/// `cmd` (asks ld.so with LD_TRACE_LOADED_OBJECTS, without running the
/// program). Used to make sure a "softgl" run really loads softgl.
pub fn resolved_libosmesa(mut cmd: Command) -> Option<String> {
    let out = cmd.env("LD_TRACE_LOADED_OBJECTS", "1").output().ok()?;
    let text = String::from_utf8_lossy(&out.stdout);
    text.lines()
        .find(|l| l.trim_start().starts_with("libOSMesa.so"))
        .and_then(|l| l.split("=>").nth(1))
        .map(|r| r.split(" (").next().unwrap_or("").trim().to_string())
}

/// Where two program outputs first differ, for a report line: None when
/// they are identical.
pub fn text_difference(expected: &str, actual: &str) -> Option<String> {
    if expected == actual {
        return None;
    }
    let (e, a): (Vec<&str>, Vec<&str>) = (expected.lines().collect(), actual.lines().collect());
    let n = e.len().max(a.len());
    let i = (0..n).find(|&i| e.get(i) != a.get(i)).unwrap_or(n);
    let show = |l: Option<&&str>| l.map_or("(no line)".to_string(), |l| format!("{l:?}"));
    Some(format!(
        "printed output differs at line {}: expected {}, got {} ({} vs {} lines)",
        i + 1,
        show(e.get(i)),
        show(a.get(i)),
        e.len(),
        a.len()
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use image::Rgba;

    fn gradient(w: u32, h: u32) -> RgbaImage {
        RgbaImage::from_fn(w, h, |x, y| {
            Rgba([(x * 7) as u8, (y * 5) as u8, ((x + y) * 3) as u8, 255])
        })
    }

    #[test]
    fn identical_images_are_100_percent() {
        let a = gradient(40, 30);
        let m = compare(&a, &a.clone(), Some([0, 0, 0, 0]));
        assert_eq!(m.pixels, 1200);
        assert_eq!((m.within1, m.within3), (1200, 1200));
        assert_eq!(m.pct_within1(), 100.0);
        assert_eq!(m.mean_abs, [0.0; 4]);
        assert_eq!(m.max_err, 0);
        assert_eq!(m.coverage_diff, Some(0));
        assert!(m.passes() && m.identical());
    }

    #[test]
    fn one_changed_pixel_is_counted_per_tolerance() {
        let a = gradient(10, 10);
        // off by 2 in green: outside ±1, inside ±3
        let mut b = a.clone();
        b.get_pixel_mut(3, 4).0[1] = b.get_pixel(3, 4).0[1].wrapping_add(2);
        let m = compare(&a, &b, None);
        assert_eq!((m.exact, m.within1, m.within3, m.max_err), (99, 99, 100, 2));
        assert_eq!(m.mean_abs, [0.0, 0.02, 0.0, 0.0]);
        assert_eq!(m.coverage_diff, None);
        assert!(m.passes() && !m.identical());
        // off by 4 in alpha (255 -> 251): outside ±3 as well
        let mut c = a.clone();
        c.get_pixel_mut(9, 9).0[3] = 251;
        let m = compare(&a, &c, None);
        assert_eq!((m.within1, m.within3, m.max_err), (99, 99, 4));
        assert!((m.mean_abs[3] - 0.04).abs() < 1e-12);
        // 1 bad pixel in 100 is 99 %, below the 99.5 % threshold
        assert!(!m.passes());
    }

    #[test]
    fn pass_threshold_is_99_5_percent_within_3() {
        let a = RgbaImage::from_pixel(100, 10, Rgba([100, 100, 100, 255]));
        let with_bad = |n: u32| {
            let mut b = a.clone();
            for i in 0..n {
                b.put_pixel(i, 0, Rgba([110, 100, 100, 255]));
            }
            compare(&a, &b, None)
        };
        assert!(with_bad(5).passes()); // 995/1000
        assert!(!with_bad(6).passes()); // 994/1000
        assert_eq!(with_bad(6).max_err, 10);
    }

    #[test]
    fn mean_error_above_one_fails_even_within_3() {
        let a = RgbaImage::from_pixel(10, 10, Rgba([100, 100, 100, 255]));
        // Every pixel off by 2 in blue: all within ±3, mean 2.0.
        let b = RgbaImage::from_pixel(10, 10, Rgba([100, 100, 102, 255]));
        let m = compare(&a, &b, None);
        assert_eq!(m.within3, 100);
        assert!(!m.passes());
        // Off by 1 everywhere: mean exactly 1.0 passes.
        let c = RgbaImage::from_pixel(10, 10, Rgba([100, 100, 101, 255]));
        assert!(compare(&a, &c, None).passes());
    }

    #[test]
    fn coverage_difference_is_detected_even_when_colours_are_close() {
        let clear = [0, 0, 0, 0];
        let mut a = RgbaImage::from_pixel(50, 50, Rgba(clear));
        for y in 10..40 {
            for x in 10..40 {
                a.put_pixel(x, y, Rgba([2, 1, 1, 1]));
            }
        }
        // b misses one pixel of the shape (a gap: within ±3 of the colour!)
        let mut b = a.clone();
        b.put_pixel(10, 25, Rgba(clear));
        // and covers one extra pixel
        b.put_pixel(45, 45, Rgba([1, 0, 0, 0]));
        let m = compare(&a, &b, Some(clear));
        assert_eq!(m.within3, 2500);
        assert_eq!(m.coverage_diff, Some(2));
        assert!(!m.passes());
        // without the coverage check the same pair passes
        assert!(compare(&a, &b, None).passes());
    }

    #[test]
    fn size_mismatch_fails() {
        let m = compare(&gradient(10, 10), &gradient(10, 11), None);
        assert!(m.size_mismatch.is_some());
        assert!(!m.passes() && !m.identical());
    }

    #[test]
    fn pam_is_parsed_top_row_first() {
        let mut f =
            b"P7\nWIDTH 2\nHEIGHT 3\nDEPTH 4\nMAXVAL 255\nTUPLTYPE RGB_ALPHA\nENDHDR\n".to_vec();
        f.extend((0..24u8).collect::<Vec<_>>());
        let img = parse_pam(&f).unwrap();
        assert_eq!(img.dimensions(), (2, 3));
        assert_eq!(img.get_pixel(0, 0).0, [0, 1, 2, 3]);
        assert_eq!(img.get_pixel(1, 0).0, [4, 5, 6, 7]);
        assert_eq!(img.get_pixel(1, 2).0, [20, 21, 22, 23]);
        // short data, wrong depth, wrong magic
        assert!(parse_pam(&f[..f.len() - 1]).is_err());
        let mut bad =
            b"P7\nWIDTH 2\nHEIGHT 3\nDEPTH 3\nMAXVAL 255\nTUPLTYPE RGB\nENDHDR\n".to_vec();
        bad.extend([0u8; 18]);
        assert!(parse_pam(&bad).is_err());
        assert!(parse_pam(b"P6\n2 3\n255\n").is_err());
    }

    #[test]
    fn diff_panel_marks_large_errors_magenta_and_amplifies_small_ones() {
        let a = RgbaImage::from_pixel(4, 2, Rgba([100, 100, 100, 255]));
        let mut b = a.clone();
        b.put_pixel(0, 0, Rgba([102, 100, 100, 255])); // +2 red
        b.put_pixel(1, 0, Rgba([100, 100, 104, 255])); // +4 blue
        b.put_pixel(2, 0, Rgba([100, 100, 100, 254])); // -1 alpha
        let p = side_by_side(&a, Some(&b));
        assert_eq!(p.dimensions(), (3 * 4 + 4, 2));
        let d = |x: u32, y: u32| p.get_pixel(2 * (4 + 2) + x, y).0;
        assert_eq!(d(0, 0), [16, 0, 0]);
        assert_eq!(d(1, 0), [255, 0, 255]);
        assert_eq!(d(2, 0), [8, 8, 8]);
        assert_eq!(d(3, 1), [0, 0, 0]);
        assert_eq!(p.get_pixel(0, 0).0, [100, 100, 100]); // expected panel
        assert_eq!(p.get_pixel(4 + 2, 0).0, [102, 100, 100]); // actual panel
                                                              // no actual image: all magenta diff
        let p = side_by_side(&a, None);
        assert_eq!(p.get_pixel(2 * 6 + 1, 1).0, [255, 0, 255]);
    }

    #[test]
    fn text_difference_names_the_first_differing_line() {
        assert_eq!(text_difference("a\nb\n", "a\nb\n"), None);
        let d = text_difference("a\nb\n", "a\nc\n").unwrap();
        assert!(
            d.contains("line 2") && d.contains("\"b\"") && d.contains("\"c\""),
            "{d}"
        );
        let d = text_difference("a\n", "a\nextra\n").unwrap();
        assert!(d.contains("line 2") && d.contains("(no line)"), "{d}");
    }
}
