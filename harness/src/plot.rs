//! Log-log line plots drawn into an `image::RgbImage`, for the bench's
//! scaling picture (`bench --scaling` writes `target/bench/scaling.png`).
//!
//! Log-log because the measured ranges span two decades on both axes
//! (0.08–8.3 megapixels, 10k–1M triangles, ~1–1000 ms): on linear axes the
//! small sizes would sit in one corner. On log-log axes "time grows linearly
//! with size" reads as a line of slope 1, so each panel can carry a grey
//! slope-1 guide to compare against.
//!
//! The pure parts (axis range, ticks, labels, value → pixel) are separate
//! functions with unit tests; `render` only draws.

use crate::font::{self, draw_text, draw_text_up, text_width, GLYPH_ASCENT, GLYPH_H};
use image::{Rgb, RgbImage};

/// The 1-2-5 value (1, 2 or 5 × 10^k) at or below `v` (`v` > 0).
pub fn floor_125(v: f64) -> f64 {
    let e = v.log10().floor();
    let p = 10f64.powf(e);
    let m = v / p;
    // Tolerance: v = 0.3 gives m = 2.9999999999999996, which must not
    // fall to 2 because of rounding in log10/powf.
    let eps = 1e-9;
    let step = if m + eps >= 5.0 {
        5.0
    } else if m + eps >= 2.0 {
        2.0
    } else if m + eps >= 1.0 {
        1.0
    } else {
        0.5
    };
    step * p
}

/// The 1-2-5 value at or above `v` (`v` > 0).
pub fn ceil_125(v: f64) -> f64 {
    let e = v.log10().floor();
    let p = 10f64.powf(e);
    let m = v / p;
    let eps = 1e-9;
    let step = if m <= 1.0 + eps {
        1.0
    } else if m <= 2.0 + eps {
        2.0
    } else if m <= 5.0 + eps {
        5.0
    } else {
        10.0
    };
    step * p
}

/// The next 1-2-5 value above the 1-2-5 value `v`.
fn next_125(v: f64) -> f64 {
    ceil_125(v * 1.5)
}

/// How tick values are written.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Labels {
    /// Plain decimals: 0.05, 1, 20, 1000.
    Plain,
    /// With k/M suffixes: 10k, 200k, 1M.
    Si,
}

/// Up to three significant digits, trailing zeros dropped.
fn short_number(x: f64) -> String {
    if (x - x.round()).abs() < 1e-9 * x.abs().max(1.0) {
        return format!("{:.0}", x.round());
    }
    let decimals = (2 - x.abs().log10().floor() as i32).clamp(0, 9) as usize;
    let s = format!("{x:.decimals$}");
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

/// The label of tick value `v`.
pub fn tick_label(v: f64, labels: Labels) -> String {
    match labels {
        Labels::Si if v >= 1e6 => format!("{}M", short_number(v / 1e6)),
        Labels::Si if v >= 1e3 => format!("{}k", short_number(v / 1e3)),
        _ => short_number(v),
    }
}

/// A logarithmic axis from `lo` to `hi` (both 1-2-5 values, `lo` < `hi`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LogAxis {
    pub lo: f64,
    pub hi: f64,
}

/// A tick: its value and whether it carries a label.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tick {
    pub value: f64,
    pub labeled: bool,
}

impl LogAxis {
    /// The smallest 1-2-5 range holding every positive finite value of
    /// `values`; one value (or none) still gives a range around it.
    pub fn covering(values: impl IntoIterator<Item = f64>) -> LogAxis {
        let (mut min, mut max) = (f64::INFINITY, 0.0f64);
        for v in values {
            if v.is_finite() && v > 0.0 {
                min = min.min(v);
                max = max.max(v);
            }
        }
        if max == 0.0 {
            return LogAxis { lo: 1.0, hi: 10.0 };
        }
        let lo = floor_125(min);
        let mut hi = ceil_125(max);
        if hi <= lo * (1.0 + 1e-9) {
            hi = next_125(lo);
        }
        LogAxis { lo, hi }
    }

    /// Where `v` falls between `lo` (0) and `hi` (1), on the log scale.
    pub fn frac(&self, v: f64) -> f64 {
        (v.ln() - self.lo.ln()) / (self.hi.ln() - self.lo.ln())
    }

    /// The 1-2-5 values from `lo` to `hi`, all labelled when there are at
    /// most 9, else only the powers of ten labelled (the 2s and 5s stay as
    /// unlabelled grid lines).
    pub fn ticks(&self) -> Vec<Tick> {
        let mut vals = Vec::new();
        let mut v = self.lo;
        while v <= self.hi * (1.0 + 1e-9) {
            vals.push(v);
            v = next_125(v);
        }
        let all = vals.len() <= 9;
        vals.into_iter()
            .map(|value| {
                let m = value / 10f64.powf(value.log10().floor());
                Tick {
                    value,
                    labeled: all || (m - 1.0).abs() < 1e-6,
                }
            })
            .collect()
    }
}

/// One line of a panel.
pub struct Series {
    pub label: String,
    pub color: Rgb<u8>,
    pub dashed: bool,
    /// (x, y) points in drawing order; non-positive values are left out.
    pub points: Vec<(f64, f64)>,
}

/// One log-log chart.
pub struct Panel {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub x_labels: Labels,
    pub y_labels: Labels,
    pub series: Vec<Series>,
    /// Legend text of the grey slope-1 guide (y ∝ x) through the middle
    /// of the chart; `None` draws no guide.
    pub guide: Option<String>,
}

/// Pixel rectangle: left, top, right, bottom (inclusive).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rect {
    pub x0: f64,
    pub y0: f64,
    pub x1: f64,
    pub y1: f64,
}

impl Rect {
    /// The pixel of (`x`, `y`) on axes `ax`, `ay` (y grows upwards).
    pub fn map(&self, ax: &LogAxis, ay: &LogAxis, x: f64, y: f64) -> (f64, f64) {
        (
            self.x0 + ax.frac(x) * (self.x1 - self.x0),
            self.y1 - ay.frac(y) * (self.y1 - self.y0),
        )
    }
    fn contains(&self, x: f64, y: f64) -> bool {
        x >= self.x0 && x <= self.x1 && y >= self.y0 && y <= self.y1
    }
}

const SCALE: u32 = 2;
const WHITE: Rgb<u8> = Rgb([255, 255, 255]);
const BLACK: Rgb<u8> = Rgb([0, 0, 0]);
const GRID: Rgb<u8> = Rgb([228, 228, 228]);
const TEXT: Rgb<u8> = Rgb([50, 50, 50]);
const GUIDE: Rgb<u8> = Rgb([150, 150, 150]);
const LINE_W: f64 = 2.5;
const DASH: (f64, f64) = (12.0, 7.0);
const GUIDE_W: f64 = 1.5;
const GUIDE_DASH: (f64, f64) = (4.0, 4.0);

fn fill_rect(img: &mut RgbImage, x0: i64, y0: i64, x1: i64, y1: i64, c: Rgb<u8>) {
    for y in y0.max(0)..=y1.min(img.height() as i64 - 1) {
        for x in x0.max(0)..=x1.min(img.width() as i64 - 1) {
            img.put_pixel(x as u32, y as u32, c);
        }
    }
}

/// A disc of diameter `w` at (`x`, `y`), clipped to `clip`.
fn stamp(img: &mut RgbImage, x: f64, y: f64, w: f64, c: Rgb<u8>, clip: &Rect) {
    let r = w / 2.0;
    for py in (y - r).floor() as i64..=(y + r).ceil() as i64 {
        for px in (x - r).floor() as i64..=(x + r).ceil() as i64 {
            let (fx, fy) = (px as f64, py as f64);
            if (fx - x).powi(2) + (fy - y).powi(2) <= r * r
                && clip.contains(fx, fy)
                && px >= 0
                && py >= 0
                && (px as u32) < img.width()
                && (py as u32) < img.height()
            {
                img.put_pixel(px as u32, py as u32, c);
            }
        }
    }
}

/// A polyline `w` wide, optionally dashed (the dash pattern runs on across
/// vertices), clipped to `clip`.
fn polyline(
    img: &mut RgbImage,
    pts: &[(f64, f64)],
    w: f64,
    c: Rgb<u8>,
    dash: Option<(f64, f64)>,
    clip: &Rect,
) {
    let mut travelled = 0.0;
    for seg in pts.windows(2) {
        let ((x0, y0), (x1, y1)) = (seg[0], seg[1]);
        let len = ((x1 - x0).powi(2) + (y1 - y0).powi(2)).sqrt();
        let steps = (len * 4.0).ceil().max(1.0) as usize;
        for i in 0..=steps {
            let t = i as f64 / steps as f64;
            let on = match dash {
                None => true,
                Some((a, b)) => (travelled + t * len) % (a + b) < a,
            };
            if on {
                stamp(img, x0 + t * (x1 - x0), y0 + t * (y1 - y0), w, c, clip);
            }
        }
        travelled += len;
    }
}

/// One legend line: a sample of the line and its text.
struct Entry<'a> {
    label: &'a str,
    color: Rgb<u8>,
    dash: Option<(f64, f64)>,
    width: f64,
}

/// The points of `sr` that a log axis can show.
fn drawable(sr: &Series) -> Vec<(f64, f64)> {
    sr.points
        .iter()
        .copied()
        .filter(|&(x, y)| x.is_finite() && y.is_finite() && x > 0.0 && y > 0.0)
        .collect()
}

/// The legend of `p`: its series that have points, then the guide.
fn entries(p: &Panel) -> Vec<Entry<'_>> {
    let mut v: Vec<Entry> = p
        .series
        .iter()
        .filter(|sr| !drawable(sr).is_empty())
        .map(|sr| Entry {
            label: &sr.label,
            color: sr.color,
            dash: sr.dashed.then_some(DASH),
            width: LINE_W,
        })
        .collect();
    if let Some(g) = &p.guide {
        v.push(Entry {
            label: g,
            color: GUIDE,
            dash: Some(GUIDE_DASH),
            width: GUIDE_W,
        });
    }
    v
}

/// Width of the line sample in front of a legend text, and the gaps.
const SAMPLE_W: u32 = 40;
const SAMPLE_GAP: u32 = 10;
const COLUMN_GAP: u32 = 24;
/// Height of a legend row.
const ROW_H: u32 = (GLYPH_H + 3) * SCALE;

/// Width of a legend entry with text `label`.
fn entry_width(label: &str) -> u32 {
    SAMPLE_W + SAMPLE_GAP + text_width(label, SCALE)
}

/// Columns and rows of a legend of `n` entries at most `entry_w` wide in
/// `avail_w` pixels: two columns (softgl and Mesa of a workload side by
/// side, as the series come in pairs) when they fit, else one.
pub fn legend_grid(n: usize, entry_w: u32, avail_w: u32) -> (usize, usize) {
    let cols = if n > 1 && 2 * entry_w + COLUMN_GAP <= avail_w {
        2
    } else {
        1
    };
    (cols, n.div_ceil(cols))
}

/// Draws the panels side by side, each `panel_w` wide and `panel_h` tall
/// down to its x-axis label, with the legends below (as many rows as the
/// fullest legend needs); the legends sit outside the charts so that they
/// never hide a line.
pub fn render(panels: &[Panel], panel_w: u32, panel_h: u32) -> RgbImage {
    let chart_w = {
        let r = chart_rect(0.0, panel_w, panel_h);
        (r.x1 - r.x0) as u32
    };
    let rows = panels
        .iter()
        .map(|p| {
            let e = entries(p);
            let w = e.iter().map(|e| entry_width(e.label)).max().unwrap_or(0);
            legend_grid(e.len(), w, chart_w).1
        })
        .max()
        .unwrap_or(0) as u32;
    let legend_h = if rows > 0 { rows * ROW_H + 12 } else { 0 };
    let mut img = RgbImage::from_pixel(
        panel_w * panels.len().max(1) as u32,
        panel_h + legend_h,
        WHITE,
    );
    for (i, p) in panels.iter().enumerate() {
        draw_panel(&mut img, p, (i as u32 * panel_w) as f64, panel_w, panel_h);
    }
    img
}

/// The chart area of a panel whose left edge is at `left`, in a panel
/// `panel_h` tall down to its x-axis label.
pub fn chart_rect(left: f64, panel_w: u32, panel_h: u32) -> Rect {
    let s = SCALE as f64;
    let line = (GLYPH_H as f64 + 4.0) * s;
    Rect {
        x0: left + 2.0 * line + 5.0 * font::ADVANCE as f64 * s,
        y0: 2.0 * line,
        x1: left + panel_w as f64 - 3.0 * line / 2.0,
        y1: panel_h as f64 - 2.5 * line,
    }
}

fn draw_panel(img: &mut RgbImage, p: &Panel, left: f64, panel_w: u32, panel_h: u32) {
    let s = SCALE;
    let glyph_px = (GLYPH_ASCENT * s) as i64;
    let ax = LogAxis::covering(
        p.series
            .iter()
            .flat_map(|sr| drawable(sr).into_iter().map(|q| q.0)),
    );
    let ay = LogAxis::covering(
        p.series
            .iter()
            .flat_map(|sr| drawable(sr).into_iter().map(|q| q.1)),
    );
    let r = chart_rect(left, panel_w, panel_h);
    let everywhere = Rect {
        x0: 0.0,
        y0: 0.0,
        x1: img.width() as f64,
        y1: img.height() as f64,
    };

    // Grid and tick labels.
    for t in ax.ticks() {
        let (x, _) = r.map(&ax, &ay, t.value, ay.lo);
        let xi = x.round() as i64;
        fill_rect(img, xi, r.y0 as i64, xi, r.y1 as i64, GRID);
        fill_rect(img, xi, r.y1 as i64, xi, r.y1 as i64 + 6, BLACK);
        if t.labeled {
            let l = tick_label(t.value, p.x_labels);
            let tx = xi - text_width(&l, s) as i64 / 2;
            draw_text(img, tx, r.y1 as i64 + 12, &l, s, TEXT);
        }
    }
    for t in ay.ticks() {
        let (_, y) = r.map(&ax, &ay, ax.lo, t.value);
        let yi = y.round() as i64;
        fill_rect(img, r.x0 as i64, yi, r.x1 as i64, yi, GRID);
        fill_rect(img, r.x0 as i64 - 6, yi, r.x0 as i64, yi, BLACK);
        if t.labeled {
            let l = tick_label(t.value, p.y_labels);
            let tx = r.x0 as i64 - 12 - text_width(&l, s) as i64;
            draw_text(img, tx, yi - glyph_px / 2, &l, s, TEXT);
        }
    }

    // Title and axis labels.
    let cx = ((r.x0 + r.x1) / 2.0) as i64;
    let tw = text_width(&p.title, s) as i64;
    draw_text(
        img,
        cx - tw / 2,
        (r.y0 as i64 - glyph_px) / 2,
        &p.title,
        s,
        BLACK,
    );
    let xw = text_width(&p.x_label, s) as i64;
    let xl_y = r.y1 as i64 + 12 + (GLYPH_H * s) as i64 + 10;
    draw_text(img, cx - xw / 2, xl_y, &p.x_label, s, BLACK);
    let cy = ((r.y0 + r.y1) / 2.0) as i64;
    let yw = text_width(&p.y_label, s) as i64;
    draw_text_up(img, left as i64 + 8, cy + yw / 2, &p.y_label, s, BLACK);

    // Guide: y = k·x through the centre of the chart.
    if p.guide.is_some() {
        let xm = (ax.lo * ax.hi).sqrt();
        let ym = (ay.lo * ay.hi).sqrt();
        let k = ym / xm;
        let a = r.map(&ax, &ay, ax.lo, k * ax.lo);
        let b = r.map(&ax, &ay, ax.hi, k * ax.hi);
        polyline(img, &[a, b], GUIDE_W, GUIDE, Some(GUIDE_DASH), &r);
    }

    // Series: line, then a square marker at each measured point.
    for sr in &p.series {
        let px: Vec<(f64, f64)> = drawable(sr)
            .into_iter()
            .map(|(x, y)| r.map(&ax, &ay, x, y))
            .collect();
        polyline(img, &px, LINE_W, sr.color, sr.dashed.then_some(DASH), &r);
        for &(x, y) in &px {
            let (xi, yi) = (x.round() as i64, y.round() as i64);
            fill_rect(img, xi - 3, yi - 3, xi + 3, yi + 3, sr.color);
        }
    }

    // Frame, over the ends of the lines.
    let (x0, y0, x1, y1) = (r.x0 as i64, r.y0 as i64, r.x1 as i64, r.y1 as i64);
    fill_rect(img, x0, y0, x1, y0, BLACK);
    fill_rect(img, x0, y1, x1, y1, BLACK);
    fill_rect(img, x0, y0, x0, y1, BLACK);
    fill_rect(img, x1, y0, x1, y1, BLACK);

    // Legend, below the x-axis label, row by row.
    let e = entries(p);
    let entry_w = e.iter().map(|e| entry_width(e.label)).max().unwrap_or(0);
    let (cols, _) = legend_grid(e.len(), entry_w, (x1 - x0) as u32);
    let top = panel_h as i64 + 4;
    for (i, en) in e.iter().enumerate() {
        let (col, row) = ((i % cols) as i64, (i / cols) as i64);
        let ex = x0 + col * (entry_w + COLUMN_GAP) as i64;
        let ty = top + row * ROW_H as i64;
        let my = (ty + glyph_px / 2) as f64;
        let a = (ex as f64, my);
        let b = ((ex + SAMPLE_W as i64) as f64, my);
        polyline(img, &[a, b], en.width, en.color, en.dash, &everywhere);
        draw_text(
            img,
            ex + (SAMPLE_W + SAMPLE_GAP) as i64,
            ty,
            en.label,
            s,
            TEXT,
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() <= 1e-9 * a.abs().max(b.abs()).max(1e-12)
    }

    #[test]
    fn rounding_to_one_two_five() {
        let cases = [
            // v, floor, ceil
            (1.0, 1.0, 1.0),
            (0.0768, 0.05, 0.1),
            (8.2944, 5.0, 10.0),
            (3.0, 2.0, 5.0),
            (0.3, 0.2, 0.5),
            (2.0, 2.0, 2.0),
            (5.0, 5.0, 5.0),
            (7.9, 5.0, 10.0),
            (10_000.0, 10_000.0, 10_000.0),
            (1_000_000.0, 1_000_000.0, 1_000_000.0),
            (1.2e6, 1e6, 2e6),
            (0.0011, 0.001, 0.002),
        ];
        for (v, f, c) in cases {
            assert!(close(floor_125(v), f), "floor_125({v}) = {}", floor_125(v));
            assert!(close(ceil_125(v), c), "ceil_125({v}) = {}", ceil_125(v));
        }
    }

    #[test]
    fn axis_covers_the_data_with_one_two_five_ends() {
        // The megapixels of 320×240 … 3840×2160.
        let mp = [0.0768, 0.3072, 0.9216, 2.0736, 3.6864, 8.2944];
        let ax = LogAxis::covering(mp);
        assert!(close(ax.lo, 0.05) && close(ax.hi, 10.0), "{ax:?}");
        let t: Vec<f64> = ax.ticks().iter().map(|t| t.value).collect();
        let want = [0.05, 0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0];
        assert_eq!(t.len(), want.len(), "{t:?}");
        for (a, b) in t.iter().zip(want) {
            assert!(close(*a, b), "{t:?}");
        }
        assert!(ax.ticks().iter().all(|t| t.labeled));
        // Non-positive and non-finite values are ignored.
        let ax2 = LogAxis::covering([0.0, -3.0, f64::NAN, 0.3, 40.0, f64::INFINITY]);
        assert!(close(ax2.lo, 0.2) && close(ax2.hi, 50.0), "{ax2:?}");
    }

    #[test]
    fn degenerate_axes_still_have_a_range() {
        let one = LogAxis::covering([2.0]);
        assert!(close(one.lo, 2.0) && close(one.hi, 5.0), "{one:?}");
        let none = LogAxis::covering(std::iter::empty());
        assert_eq!(none, LogAxis { lo: 1.0, hi: 10.0 });
        let zeros = LogAxis::covering([0.0, 0.0]);
        assert_eq!(zeros, LogAxis { lo: 1.0, hi: 10.0 });
    }

    #[test]
    fn wide_axes_label_only_the_decades() {
        let ax = LogAxis {
            lo: 1.0,
            hi: 10_000.0,
        };
        let ticks = ax.ticks();
        assert_eq!(ticks.len(), 13); // 1 2 5 10 … 5000 10000
        let labeled: Vec<f64> = ticks
            .iter()
            .filter(|t| t.labeled)
            .map(|t| t.value)
            .collect();
        assert_eq!(labeled.len(), 5);
        for (a, b) in labeled.iter().zip([1.0, 10.0, 100.0, 1000.0, 10_000.0]) {
            assert!(close(*a, b), "{labeled:?}");
        }
    }

    #[test]
    fn frac_is_logarithmic() {
        let ax = LogAxis {
            lo: 10.0,
            hi: 1000.0,
        };
        assert!(close(ax.frac(10.0), 0.0));
        assert!(close(ax.frac(100.0), 0.5));
        assert!(close(ax.frac(1000.0), 1.0));
        assert!(ax.frac(20.0) > 0.15 && ax.frac(20.0) < 0.151); // log10(2)/2
        let r = Rect {
            x0: 100.0,
            y0: 50.0,
            x1: 300.0,
            y1: 250.0,
        };
        // x right, y up: the low corner is bottom-left.
        assert_eq!(r.map(&ax, &ax, 10.0, 10.0), (100.0, 250.0));
        assert_eq!(r.map(&ax, &ax, 1000.0, 1000.0), (300.0, 50.0));
        let (x, y) = r.map(&ax, &ax, 100.0, 100.0);
        assert!(close(x, 200.0) && close(y, 150.0));
    }

    #[test]
    fn tick_labels() {
        let cases = [
            (0.05, Labels::Plain, "0.05"),
            (0.1, Labels::Plain, "0.1"),
            (0.2, Labels::Plain, "0.2"),
            (1.0, Labels::Plain, "1"),
            (2.5, Labels::Plain, "2.5"),
            (20.0, Labels::Plain, "20"),
            (1000.0, Labels::Plain, "1000"),
            (0.002, Labels::Plain, "0.002"),
            (500.0, Labels::Si, "500"),
            (10_000.0, Labels::Si, "10k"),
            (20_000.0, Labels::Si, "20k"),
            (500_000.0, Labels::Si, "500k"),
            (1_000_000.0, Labels::Si, "1M"),
            (2_500_000.0, Labels::Si, "2.5M"),
        ];
        for (v, l, want) in cases {
            assert_eq!(tick_label(v, l), want, "{v}");
        }
        // Every label the axes above produce is drawable with the font.
        for v in (LogAxis { lo: 0.001, hi: 2e6 }).ticks() {
            for l in [Labels::Plain, Labels::Si] {
                let s = tick_label(v.value, l);
                assert!(s.chars().all(|c| font::glyph(c).is_some()), "{s}");
            }
        }
    }

    #[test]
    fn legends_take_two_columns_when_they_fit() {
        assert_eq!(legend_grid(5, 300, 624), (2, 3));
        assert_eq!(legend_grid(4, 300, 624), (2, 2));
        assert_eq!(legend_grid(5, 301, 624), (1, 5));
        assert_eq!(legend_grid(1, 10, 624), (1, 1));
        assert_eq!(legend_grid(0, 0, 624), (1, 0));
    }

    #[test]
    fn render_draws_each_series_in_its_colour_inside_its_panel() {
        let red = Rgb([220, 30, 30]);
        let blue = Rgb([30, 30, 220]);
        let panel = |color, dashed| Panel {
            title: "t".into(),
            x_label: "x".into(),
            y_label: "y".into(),
            x_labels: Labels::Plain,
            y_labels: Labels::Plain,
            series: vec![Series {
                label: "a".into(),
                color,
                dashed,
                points: vec![(1.0, 1.0), (10.0, 10.0), (100.0, 100.0)],
            }],
            guide: Some("slope 1".into()),
        };
        let (w, h) = (400, 300);
        let img = render(&[panel(red, false), panel(blue, true)], w, h);
        // Below the panels, the legend: one column here ("slope 1" with its
        // sample does not fit twice in the chart's width), two rows.
        assert_eq!(img.dimensions(), (800, 300 + 2 * ROW_H + 12));
        let count = |c: Rgb<u8>, x0: u32, x1: u32, y0: u32, y1: u32| {
            (x0..x1)
                .flat_map(|x| (y0..y1).map(move |y| (x, y)))
                .filter(|&(x, y)| *img.get_pixel(x, y) == c)
                .count()
        };
        let full = img.height();
        assert!(count(red, 0, w, 0, h) > 100);
        assert!(count(red, 0, w, h, full) > 20, "legend sample");
        assert_eq!(count(red, w, 2 * w, 0, full), 0);
        assert!(count(blue, w, 2 * w, 0, h) > 100);
        assert_eq!(count(blue, 0, w, 0, full), 0);
        // The dashed line has gaps: less ink than the solid one.
        assert!(count(blue, w, 2 * w, 0, h) < count(red, 0, w, 0, h));
        // The marker of the middle point sits where the axes put it.
        let r = chart_rect(0.0, w, h);
        let ax = LogAxis::covering([1.0, 10.0, 100.0]);
        let (x, y) = r.map(&ax, &ax, 10.0, 10.0);
        assert_eq!(
            *img.get_pixel(x.round() as u32 + 2, y.round() as u32 - 2),
            red
        );
        // The frame of the chart is black at its corners.
        assert_eq!(*img.get_pixel(r.x0 as u32, r.y1 as u32), BLACK);
        assert_eq!(*img.get_pixel(r.x1 as u32, r.y0 as u32), BLACK);
    }
}
