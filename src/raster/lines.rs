//! Line rasterization (GL 1.5 §3.4) as llvmpipe does it: every aliased
//! line, of width 1 or wider, is a quadrilateral rasterized with the
//! triangle fill rule (lp_setup_line.c), whose ends are moved so that the
//! diamond-exit rule of §3.4.1 holds at the end points and whose minor-axis
//! extent is the width rounded to an integer (§3.4.2's x-major/y-major
//! rule); line stipple (§3.4.3) cuts a line into its drawn pieces first,
//! as Mesa's draw module does (draw_pipe_stipple.c); smooth lines (§3.4.2)
//! become two triangles one pixel longer and wider than the line, with a
//! coverage attribute applied to alpha (draw_pipe_aaline.c).
//!
//! Everything here is in raster coordinates (x right, y down, pixel
//! centres at +0.5); [`draw_line`] is the single entry point, for line
//! primitives and (later) polygon edges alike.

use super::setup::{
    make_edges, setup_tri, snapped_bbox, Aa, Plane, Quad, Rect, Varyings, WinVert, MAX_FIXED, NV,
};
use super::Scene;

/// glLineStipple state in force (GL 1.5 §3.4.3).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Stipple {
    pub pattern: u16,
    /// 1..=256.
    pub factor: u16,
}

/// How lines of a batch are rasterized.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LineStyle {
    /// glLineWidth, as specified (> 0).
    pub width: f32,
    pub smooth: bool,
    pub stipple: Option<Stipple>,
}

/// One end of a line: raster position and attributes (not divided by w).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LineEnd {
    pub w: WinVert,
    pub a: [f32; NV],
}

impl LineEnd {
    pub fn new(w: WinVert, attrs: &[f32]) -> Self {
        LineEnd {
            w,
            a: std::array::from_fn(|k| attrs.get(k).copied().unwrap_or(0.0)),
        }
    }

    /// `self + t·(o − self)` for position, 1/w and every attribute, in
    /// screen space (draw_pipe_stipple's screen_interp).
    fn lerp(&self, o: &LineEnd, t: f32) -> LineEnd {
        let l = |a: f32, b: f32| a + t * (b - a);
        LineEnd {
            w: WinVert {
                x: l(self.w.x, o.w.x),
                y: l(self.w.y, o.w.y),
                z: l(self.w.z, o.w.z),
                oow: l(self.w.oow, o.w.oow),
            },
            a: std::array::from_fn(|k| l(self.a[k], o.a[k])),
        }
    }
}

/// What a line needs besides its ends.
pub struct LineCtx<'a> {
    pub style: &'a LineStyle,
    pub var: &'a Varyings,
    /// The provoking vertex's attributes under flat shading.
    pub flat: Option<&'a [f32]>,
    pub clip: Rect,
    pub state: u32,
}

/// Draws one line segment from `a` to `b` into `scene`. `counter` is the
/// stipple counter (GL 1.5 §3.4.3): the caller zeroes it where the
/// pattern restarts (each glBegin, each GL_LINES segment).
pub fn draw_line(scene: &mut Scene, cx: &LineCtx, a: &LineEnd, b: &LineEnd, counter: &mut f32) {
    match cx.style.stipple {
        None => draw_piece(scene, cx, a, b),
        Some(st) => {
            for (t0, t1) in stipple_pieces(a, b, st, cx.style.smooth, counter) {
                let p0 = if t0 > 0.0 { a.lerp(b, t0) } else { *a };
                let p1 = if t1 < 1.0 { a.lerp(b, t1) } else { *b };
                draw_piece(scene, cx, &p0, &p1);
            }
        }
    }
}

fn draw_piece(scene: &mut Scene, cx: &LineCtx, a: &LineEnd, b: &LineEnd) {
    if cx.style.smooth {
        smooth_line(scene, cx, a, b);
    } else if let Some(q) = setup_line(a, b, cx, &mut scene.planes) {
        scene.add_quad(q);
    }
}

/// The parameter ranges [t0, t1] of a line's drawn pieces under `st`,
/// advancing `counter` by the line's length rounded up: one pattern bit
/// per pixel of length along the major axis (the Euclidean length for
/// smooth lines), as Mesa's draw_pipe_stipple counts it.
fn stipple_pieces(
    a: &LineEnd,
    b: &LineEnd,
    st: Stipple,
    rectangular: bool,
    counter: &mut f32,
) -> Vec<(f32, f32)> {
    let (dx, dy) = (b.w.x - a.w.x, b.w.y - a.w.y);
    let length = if rectangular {
        (dx * dx + dy * dy).sqrt()
    } else {
        dx.abs().max(dy.abs())
    };
    let n = if length.is_finite() {
        length.ceil().min(1.0e7) as i64
    } else {
        0
    };
    let base = *counter as i64;
    let on = |i: i64| {
        let bit = ((base + i) / st.factor as i64) & 15;
        st.pattern & (1 << bit) != 0
    };
    let mut out = Vec::new();
    let (mut start, mut state) = (0.0f32, false);
    for i in 0..n {
        let r = on(i);
        if r != state {
            if state {
                out.push((start / length, i as f32 / length));
            } else {
                start = i as f32;
            }
            state = r;
        }
    }
    if state && start < length {
        out.push((start / length, 1.0));
    }
    // Whole pixels: the next line of a strip starts at the bit after the
    // last one this line tested (measured on Mesa: a strip vertex at
    // x + 4.25 continues the pattern at x + 5).
    *counter += n as f32;
    out
}

/// The fractional part f − floor(f) (lp_setup_line's `fracf`).
#[inline]
fn fracf(f: f32) -> f32 {
    f - f.floor()
}

/// `x >= 0` (lp_setup_line's `sign`).
#[inline]
fn sign(x: f32) -> bool {
    x >= 0.0
}

/// The four corners (1/256 px, relative to pixel 0's centre) of an aliased
/// line's quadrilateral, in lp_setup_line's arithmetic: the diamond-exit
/// decision at both ends (GL 1.5 §3.4.1), the end moved by half a pixel
/// along the major axis where the plain quad would get it wrong, and the
/// integer width across the minor axis (§3.4.2).
fn corners(p: [f32; 2], q: [f32; 2], width: f32) -> Option<([i64; 4], [i64; 4])> {
    let dx = p[0] - q[0];
    let dy = p[1] - q[1];
    if dx * dx + dy * dy == 0.0 {
        return None;
    }
    let (mut v1, mut v2) = (p, q);
    let x1diff = v1[0] - v1[0].floor() - 0.5;
    let y1diff = v1[1] - v1[1].floor() - 0.5;
    let mut x2diff = v2[0] - v2[0].floor() - 0.5;
    let mut y2diff = v2[1] - v2[1].floor() - 0.5;
    // Width rounded half up to an integer (measured: 1.5 → 2, 2.5 → 3).
    let fw = ((width.max(1.0) + 0.5).floor() as i64) * 256;
    let (mut xo, mut yo, mut xoe, mut yoe) = (0.0f32, 0.0f32, 0.0f32, 0.0f32);
    let s = super::setup::snap_iround;
    if dx.abs() >= dy.abs() {
        let dydx = dy / dx;
        if y2diff == -0.5 && dy < 0.0 {
            y2diff = 0.5;
        }
        let draw_start = if x1diff.abs() + y1diff.abs() < 0.5 {
            true
        } else if sign(x1diff) == sign(-dx) {
            false
        } else if sign(-y1diff) != sign(dy) {
            true
        } else {
            let yi = fracf(v1[1]) + x1diff * dydx;
            yi < 1.0 && yi > 0.0
        };
        let draw_end = if x2diff.abs() + y2diff.abs() < 0.5 || sign(x2diff) != sign(-dx) {
            false
        } else if sign(-y2diff) == sign(dy) {
            true
        } else {
            let yi = fracf(v2[1]) + x2diff * dydx;
            yi < 1.0 && yi > 0.0
        };
        // Whether the quad ending at the vertex already includes the end
        // pixel; where that differs from the diamond-exit decision, the
        // end moves half a pixel along the major axis.
        let will_start = sign(-x1diff) != sign(dx);
        let will_end = sign(x2diff) == sign(-dx) || x2diff == 0.0;
        if dx < 0.0 {
            std::mem::swap(&mut v1, &mut v2);
            if will_start != draw_start {
                xoe = -x1diff - 0.5;
                yoe = xoe * dydx;
            }
            if will_end != draw_end {
                xo = -x2diff - 0.5;
                yo = xo * dydx;
            }
        } else {
            if will_start != draw_start {
                xo = -x1diff + 0.5;
                yo = xo * dydx;
            }
            if will_end != draw_end {
                xoe = -x2diff + 0.5;
                yoe = xoe * dydx;
            }
        }
        let (x0, x1) = (s(v1[0] + xo), s(v2[0] + xoe));
        let (y0, y1) = (s(v1[1] + yo), s(v2[1] + yoe));
        Some((
            [x0, x1, x1, x0],
            [y0 - fw / 2, y1 - fw / 2, y1 + fw / 2, y0 + fw / 2],
        ))
    } else {
        let dxdy = dx / dy;
        if x2diff == -0.5 && dx < 0.0 {
            x2diff = 0.5;
        }
        let draw_start = if x1diff.abs() + y1diff.abs() < 0.5 {
            true
        } else if sign(-y1diff) == sign(dy) {
            false
        } else if sign(x1diff) != sign(-dx) {
            true
        } else {
            let xi = fracf(v1[0]) + y1diff * dxdy;
            xi < 1.0 && xi > 0.0
        };
        let draw_end = if x2diff.abs() + y2diff.abs() < 0.5 || sign(-y2diff) != sign(dy) {
            false
        } else if sign(x2diff) == sign(-dx) {
            true
        } else {
            let xi = fracf(v2[0]) + y2diff * dxdy;
            (0.0..1.0).contains(&xi)
        };
        let will_start = sign(y1diff) == sign(dy);
        let will_end = sign(-y2diff) == sign(dy) || y2diff == 0.0;
        if dy > 0.0 {
            std::mem::swap(&mut v1, &mut v2);
            if will_start != draw_start {
                yoe = -y1diff + 0.5;
                xoe = yoe * dxdy;
            }
            if will_end != draw_end {
                yo = -y2diff + 0.5;
                xo = yo * dxdy;
            }
        } else {
            if will_start != draw_start {
                yo = -y1diff - 0.5;
                xo = yo * dxdy;
            }
            if will_end != draw_end {
                yoe = -y2diff - 0.5;
                xoe = yoe * dxdy;
            }
        }
        let (x0, x1) = (s(v1[0] + xo), s(v2[0] + xoe));
        let (y0, y1) = (s(v1[1] + yo), s(v2[1] + yoe));
        Some((
            [x0 - fw / 2, x1 - fw / 2, x1 + fw / 2, x0 + fw / 2],
            [y0, y1, y1, y0],
        ))
    }
}

/// Sets up an aliased line as llvmpipe's quadrilateral, appending its
/// attribute planes to `pool`. The planes vary along the major axis only
/// (lp_setup_line's "preferred wide-lines formula"), with their origin at
/// the first vertex.
pub fn setup_line(a: &LineEnd, b: &LineEnd, cx: &LineCtx, pool: &mut Vec<Plane>) -> Option<Quad> {
    let (p, q) = (&a.w, &b.w);
    if ![p.x, p.y, q.x, q.y]
        .iter()
        .all(|c| c.is_finite() && c.abs() < 1.0e6)
    {
        return None;
    }
    let (sx, sy) = corners([p.x, p.y], [q.x, q.y], cx.style.width)?;
    if sx.iter().chain(sy.iter()).any(|c| c.abs() > MAX_FIXED) {
        return None;
    }
    // Orientation as setup_tri measures it (−shoelace sum).
    let area: i64 = -(0..4)
        .map(|i| sx[i] * sy[(i + 1) % 4] - sx[(i + 1) % 4] * sy[i])
        .sum::<i64>();
    if area == 0 {
        return None;
    }
    let bbox = snapped_bbox(&sx, &sy).intersect(&cx.clip);
    if bbox.is_empty() {
        return None;
    }
    let edges = make_edges(&sx, &sy, area > 0);

    let dx = p.x - q.x;
    let dy = p.y - q.y;
    let ooa = 1.0f32 / (dx * dx + dy * dy);
    let (pdx, pdy) = if dx.abs() >= dy.abs() {
        let dydx = dy / dx;
        (dx * (1.0 + dydx * dydx), 0.0)
    } else {
        let dxdy = dx / dy;
        (0.0, dy * (1.0 + dxdy * dxdy))
    };
    let plane = |a1: f32, a2: f32| {
        let da = a1 - a2;
        let dadx = da * pdx * ooa;
        let dady = da * pdy * ooa;
        Plane {
            a0: a1 - (dadx * (p.x - 0.5) + dady * (p.y - 0.5)),
            dadx,
            dady,
        }
    };
    let start = pool.len() as u32;
    let ncol = cx.var.color_planes();
    for (n, k) in cx.var.slots().enumerate() {
        pool.push(match cx.flat {
            Some(c) if n < ncol => Plane {
                a0: c[k],
                dadx: 0.0,
                dady: 0.0,
            },
            _ => plane(a.a[k] * p.oow, b.a[k] * q.oow),
        });
    }
    Some(Quad {
        edges,
        bbox,
        z: plane(p.z, q.z),
        oow: plane(p.oow, q.oow),
        planes: start,
        flat: cx.flat.is_some(),
        state: cx.state,
        aa: super::setup::NO_AA,
    })
}

/// A smooth line (GL 1.5 §3.4.2) as draw_pipe_aaline makes it: a
/// rectangle half a pixel longer at each end and `hw` = max(1, w/2 + ½)
/// wide on each side, as two triangles with a coverage attribute.
fn smooth_line(scene: &mut Scene, cx: &LineCtx, a: &LineEnd, b: &LineEnd) {
    let w = cx.style.width;
    let hw = if w <= 1.0 { 1.0 } else { 0.5 * w + 0.5 };
    let dx = b.w.x - a.w.x;
    let dy = b.w.y - a.w.y;
    let length = (dx * dx + dy * dy).sqrt();
    let (c, s) = (dx / length, dy / length);
    if !(c.is_finite() && s.is_finite()) {
        return;
    }
    let hl = 0.5 * length + 0.5;
    let tl = 0.5f32;
    let at = |e: &LineEnd, ox: f32, oy: f32| WinVert {
        x: e.w.x + ox,
        y: e.w.y + oy,
        ..e.w
    };
    let v = [
        at(a, -tl * c - hw * s, -tl * s + hw * c),
        at(a, -tl * c - -hw * s, -tl * s + -hw * c),
        at(b, tl * c - hw * s, tl * s + hw * c),
        at(b, tl * c - -hw * s, tl * s + -hw * c),
    ];
    // The coverage attribute (x, z components; y = hw, w = hl).
    let u = [-hw, hw, -hw, hw];
    let l = [-hl, -hl, hl, hl];
    let attrs = [&a.a[..], &a.a[..], &b.a[..], &b.a[..]];
    for idx in [[2, 1, 0], [3, 1, 2]] {
        let tv = idx.map(|i| v[i]);
        // Planes of u/w and l/w: the coverage attribute is interpolated
        // perspective-correctly like any other (measured under glFrustum).
        let (Some(pu), Some(pl)) = (
            super::setup::linear_plane(&tv, idx.map(|i| u[i] * v[i].oow)),
            super::setup::linear_plane(&tv, idx.map(|i| l[i] * v[i].oow)),
        ) else {
            continue;
        };
        if let Some(t) = setup_tri(
            &tv,
            idx.map(|i| attrs[i]),
            cx.flat,
            cx.var,
            None,
            cx.clip,
            cx.state,
            &mut scene.planes,
        ) {
            let aa = Aa::Line {
                u: pu,
                v: pl,
                hw,
                hl,
            };
            scene.add_tri_aa(t, aa);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn wv(x: f32, y: f32) -> WinVert {
        WinVert {
            x,
            y,
            z: 0.5,
            oow: 1.0,
        }
    }

    /// The pixels (raster x, y) a quad covers.
    fn covered(q: &Quad) -> Vec<(i32, i32)> {
        let mut v = Vec::new();
        for y in q.bbox.y0..q.bbox.y1 {
            for x in q.bbox.x0..q.bbox.x1 {
                if q.edges.iter().all(|e| e.eval(x, y) >= 0) {
                    v.push((x, y));
                }
            }
        }
        v
    }

    const BIG: Rect = Rect {
        x0: -100,
        y0: -100,
        x1: 100,
        y1: 100,
    };

    fn line(p: (f32, f32), q: (f32, f32), width: f32) -> Vec<(i32, i32)> {
        let style = LineStyle {
            width,
            smooth: false,
            stipple: None,
        };
        let var = Varyings::default();
        let cx = LineCtx {
            style: &style,
            var: &var,
            flat: None,
            clip: BIG,
            state: 0,
        };
        let a = LineEnd::new(wv(p.0, p.1), &[]);
        let b = LineEnd::new(wv(q.0, q.1), &[]);
        setup_line(&a, &b, &cx, &mut Vec::new())
            .map(|q| covered(&q))
            .unwrap_or_default()
    }

    #[test]
    fn width_one_follows_diamond_exit() {
        // Raster row 5 is centred on y = 5.5 (FINDINGS §4.2, y flipped).
        let xs = |v: Vec<(i32, i32)>| v.into_iter().map(|(x, _)| x).collect::<Vec<_>>();
        assert_eq!(
            xs(line((0.5, 5.5), (8.5, 5.5), 1.0)),
            (0..8).collect::<Vec<_>>()
        );
        assert_eq!(
            xs(line((8.5, 5.5), (0.5, 5.5), 1.0)),
            (1..9).collect::<Vec<_>>()
        );
        assert_eq!(
            xs(line((1.75, 5.5), (5.75, 5.5), 1.0)),
            (1..5).collect::<Vec<_>>()
        );
        // 0.6 px long, inside one pixel's diamond: nothing.
        assert!(line((3.2, 5.5), (3.8, 5.5), 1.0).is_empty());
    }

    #[test]
    fn wide_lines_span_the_rounded_width_across_the_minor_axis() {
        // x-major width 3 at y = 5.5: rows 4..6 for every column 2..9.
        let v = line((2.5, 5.5), (10.5, 5.5), 3.0);
        assert_eq!(v.len(), 8 * 3);
        assert!(v
            .iter()
            .all(|&(x, y)| (2..10).contains(&x) && (4..7).contains(&y)));
        // 2.5 rounds up to 3, 1.4 down to 1.
        assert_eq!(line((2.5, 5.5), (10.5, 5.5), 2.5).len(), 8 * 3);
        assert_eq!(line((2.5, 5.5), (10.5, 5.5), 1.4).len(), 8);
        // y-major width 2: two columns per row.
        let v = line((5.5, 1.5), (5.5, 9.5), 2.0);
        assert_eq!(v.len(), 8 * 2);
    }

    #[test]
    fn stipple_counts_pixels_along_the_major_axis() {
        let a = LineEnd::new(wv(0.5, 0.5), &[]);
        let b = LineEnd::new(wv(32.5, 0.5), &[]);
        let st = Stipple {
            pattern: 0x00FF,
            factor: 1,
        };
        let mut c = 0.0;
        let p = stipple_pieces(&a, &b, st, false, &mut c);
        assert_eq!(p, vec![(0.0, 8.0 / 32.0), (16.0 / 32.0, 24.0 / 32.0)]);
        assert_eq!(c, 32.0);
        // The counter carries on: the next 32 px repeat the same pieces.
        let p2 = stipple_pieces(&a, &b, st, false, &mut c);
        assert_eq!(p, p2);
        let st2 = Stipple {
            pattern: 0x00FF,
            factor: 2,
        };
        let mut c = 0.0;
        assert_eq!(
            stipple_pieces(&a, &b, st2, false, &mut c),
            vec![(0.0, 16.0 / 32.0)]
        );
    }
}
