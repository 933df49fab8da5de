//! The float work of triangle setup ([`super::setup_snapped`]) for eight
//! triangles at once, one triangle per lane: the snap to 1/256 px and the
//! depth, 1/w and RGBA planes. Written as loops over arrays of eight so
//! that the assembler's AVX2 variant (`Assembler::run_fma`) computes them
//! in vector registers; every lane performs the scalar code's float
//! operations in the scalar code's order (Rust never contracts `a * b + c`),
//! so the results are bit-identical to [`super::Snapped::new`],
//! [`super::PlaneSetup`] and `rgba_plane`. The integer part (area, bounding
//! box, edge functions) stays scalar, per lane: it needs 64-bit products.

// Lane loops index several arrays by the lane: written as index loops so
// that each reads as the scalar code it mirrors.
#![allow(clippy::needless_range_loop)]

use super::{Plane, MAX_FIXED};
use crate::math::rne;

/// Triangles per group.
pub const LANES: usize = 8;

/// One value per lane.
pub type Lanes = [f32; LANES];

/// Window positions and RGBA of up to eight triangles: `x[k][l]` is vertex
/// `k` of the triangle in lane `l`, `rgba[k][c][l]` its colour component `c`.
#[derive(Clone, Copy, Debug, Default)]
pub struct TriLanes {
    pub x: [Lanes; 3],
    pub y: [Lanes; 3],
    pub z: [Lanes; 3],
    pub oow: [Lanes; 3],
    pub rgba: [[Lanes; 4]; 3],
}

/// Four-float records of eight lanes as four lane arrays: `out[j][l] =
/// recs[l][j]`. With AVX, eight 128-bit loads and a 4×4 transpose in each
/// half of four 256-bit registers, instead of 32 scalar stores that the
/// lane-wise setup then reads back as vectors (stalling on the store
/// forwarding). Only moves values: the results are the scalar gather's.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx")]
#[inline]
pub fn transpose_lanes(recs: [[f32; 4]; LANES]) -> [Lanes; 4] {
    use std::arch::x86_64::*;
    let ld = |a: [f32; 4]| _mm_set_ps(a[3], a[2], a[1], a[0]);
    // Register j holds record j in its low half and record j + 4 in its high.
    let r0 = _mm256_set_m128(ld(recs[4]), ld(recs[0]));
    let r1 = _mm256_set_m128(ld(recs[5]), ld(recs[1]));
    let r2 = _mm256_set_m128(ld(recs[6]), ld(recs[2]));
    let r3 = _mm256_set_m128(ld(recs[7]), ld(recs[3]));
    // Per half: a0 a1 b0 b1, c0 c1 d0 d1 (records 0, 1), likewise 2, 3.
    let t0 = _mm256_unpacklo_ps(r0, r1);
    let t1 = _mm256_unpackhi_ps(r0, r1);
    let t2 = _mm256_unpacklo_ps(r2, r3);
    let t3 = _mm256_unpackhi_ps(r2, r3);
    let cols = [
        _mm256_shuffle_ps::<0x44>(t0, t2),
        _mm256_shuffle_ps::<0xEE>(t0, t2),
        _mm256_shuffle_ps::<0x44>(t1, t3),
        _mm256_shuffle_ps::<0xEE>(t1, t3),
    ];
    let mut out = [[0.0f32; LANES]; 4];
    for (o, c) in out.iter_mut().zip(cols) {
        // SAFETY: `o` is eight writable f32s; the store is unaligned.
        unsafe { _mm256_storeu_ps(o.as_mut_ptr(), c) };
    }
    out
}

/// The portable [`transpose_lanes`].
#[cfg(any(test, not(target_arch = "x86_64")))]
#[inline(always)]
pub fn transpose_lanes_scalar(recs: [[f32; 4]; LANES]) -> [Lanes; 4] {
    let mut out = [[0.0f32; LANES]; 4];
    for (l, r) in recs.iter().enumerate() {
        for j in 0..4 {
            out[j][l] = r[j];
        }
    }
    out
}

/// Each lane's vertices snapped as [`super::snap`] snaps them: `sx[k][l]`,
/// `sy[k][l]`, exact where `ok[l]` — all six values of lane `l` are numbers
/// within ±[`MAX_FIXED`], the only ones lane-wise setup takes (the scalar
/// code rejects larger ones and snaps NaN to 0: those lanes go to it).
#[derive(Clone, Copy, Debug)]
pub struct SnapLanes {
    pub sx: [[i32; LANES]; 3],
    pub sy: [[i32; LANES]; 3],
    pub ok: [bool; LANES],
}

#[inline(always)]
fn snap_one(v: &Lanes, s: &mut [i32; LANES], ok: &mut [bool; LANES]) {
    for l in 0..LANES {
        // `snap`'s arithmetic.
        let f = rne((v[l] - 0.5) * 256.0);
        let keep = f.abs() <= MAX_FIXED as f32;
        ok[l] &= keep;
        // The lanes kept hold integers within ±2²⁸, exactly an i32; the
        // others (NaN included) are replaced by 0 before the conversion.
        // (`as i32` would saturate, which takes scalar code per lane.)
        let g = if keep { f } else { 0.0 };
        // SAFETY: `g` is an integer within ±2²⁸, not NaN or infinite:
        // representable in i32.
        s[l] = unsafe { g.to_int_unchecked::<i32>() };
    }
}

/// Snaps the x and y of every vertex of every lane.
#[inline(always)]
pub fn snap_lanes(t: &TriLanes) -> SnapLanes {
    let mut r = SnapLanes {
        sx: [[0; LANES]; 3],
        sy: [[0; LANES]; 3],
        ok: [true; LANES],
    };
    for k in 0..3 {
        snap_one(&t.x[k], &mut r.sx[k], &mut r.ok);
        snap_one(&t.y[k], &mut r.sy[k], &mut r.ok);
    }
    r
}

/// Planes of one attribute, lane-wise ([`Plane`] per lane).
#[derive(Clone, Copy, Debug, Default)]
pub struct PlaneLanes {
    pub a0: Lanes,
    pub dadx: Lanes,
    pub dady: Lanes,
}

impl PlaneLanes {
    /// Lane `l`'s plane.
    #[inline(always)]
    pub fn get(&self, l: usize) -> Plane {
        Plane {
            a0: self.a0[l],
            dadx: self.dadx[l],
            dady: self.dady[l],
        }
    }
}

/// The planes of each lane's triangle: where `ok[l]` (the triangle's
/// reciprocal area is finite, as `PlaneSetup::new` requires), its depth,
/// 1/w and perspective-corrected RGBA planes.
#[derive(Clone, Copy, Debug, Default)]
pub struct SetupLanes {
    pub ok: [bool; LANES],
    pub z: PlaneLanes,
    pub oow: PlaneLanes,
    pub rgba: [PlaneLanes; 4],
}

/// `PlaneSetup`'s shared terms, lane-wise.
struct Terms {
    x0c: Lanes,
    y0c: Lanes,
    dx01o: Lanes,
    dy01o: Lanes,
    dx20o: Lanes,
    dy20o: Lanes,
}

/// `PlaneSetup::plane` of values `a` (in setup order), lane-wise.
#[inline(always)]
fn plane(t: &Terms, a: [&Lanes; 3]) -> PlaneLanes {
    let mut p = PlaneLanes::default();
    for l in 0..LANES {
        let da01 = a[0][l] - a[1][l];
        let da20 = a[2][l] - a[0][l];
        let dadx = da01 * t.dy20o[l] - da20 * t.dy01o[l];
        let dady = da20 * t.dx01o[l] - da01 * t.dx20o[l];
        let s = dadx * t.x0c[l] + dady * t.y0c[l];
        p.a0[l] = a[0][l] - s;
        p.dadx[l] = dadx;
        p.dady[l] = dady;
    }
    p
}

/// Vertices 0 and 1 of one value in setup order: lane `l` with `swap[l]`
/// takes vertex 1 as its first and vertex 0 as its second, as
/// `setup_snapped` reorders a clockwise triangle (vertex 2 stays). `swap`
/// as lane masks (all ones: swapped): a bitwise select moves the values
/// unchanged, in vector registers, where a branch per lane was
/// mispredicted for half the triangles.
#[inline(always)]
fn ordered(v0: &Lanes, v1: &Lanes, swap: &[u32; LANES]) -> (Lanes, Lanes) {
    let mut o0 = [0.0f32; LANES];
    let mut o1 = [0.0f32; LANES];
    for l in 0..LANES {
        let m = swap[l];
        let (a, b) = (v0[l].to_bits(), v1[l].to_bits());
        o0[l] = f32::from_bits((a & !m) | (b & m));
        o1[l] = f32::from_bits((b & !m) | (a & m));
    }
    (o0, o1)
}

/// The planes of every lane (`swap[l]`: lane `l`'s area is negative).
#[inline(always)]
pub fn setup_lanes(t: &TriLanes, swap: &[bool; LANES]) -> SetupLanes {
    let swap: [u32; LANES] = std::array::from_fn(|l| 0u32.wrapping_sub(swap[l] as u32));
    let swap = &swap;
    let (x0, x1) = ordered(&t.x[0], &t.x[1], swap);
    let (y0, y1) = ordered(&t.y[0], &t.y[1], swap);
    let (x2, y2) = (&t.x[2], &t.y[2]);
    let mut r = SetupLanes::default();
    let mut terms = Terms {
        x0c: [0.0; LANES],
        y0c: [0.0; LANES],
        dx01o: [0.0; LANES],
        dy01o: [0.0; LANES],
        dx20o: [0.0; LANES],
        dy20o: [0.0; LANES],
    };
    for l in 0..LANES {
        let dx01 = x0[l] - x1[l];
        let dy01 = y0[l] - y1[l];
        let dx20 = x2[l] - x0[l];
        let dy20 = y2[l] - y0[l];
        let e = dx01 * dy20;
        let f = dy01 * dx20;
        let ooa = 1.0f32 / (e - f);
        r.ok[l] = ooa.is_finite();
        terms.x0c[l] = x0[l] - 0.5;
        terms.y0c[l] = y0[l] - 0.5;
        terms.dx01o[l] = dx01 * ooa;
        terms.dy01o[l] = dy01 * ooa;
        terms.dx20o[l] = dx20 * ooa;
        terms.dy20o[l] = dy20 * ooa;
    }
    let (z0, z1) = ordered(&t.z[0], &t.z[1], swap);
    r.z = plane(&terms, [&z0, &z1, &t.z[2]]);
    let w = &t.oow;
    let (w0, w1) = ordered(&w[0], &w[1], swap);
    r.oow = plane(&terms, [&w0, &w1, &w[2]]);
    for c in 0..4 {
        // `rgba_plane`: each vertex's component times its 1/w — the
        // products of each vertex, put in setup order after (the same
        // values: a lane's two vertices trade places, each with its own
        // 1/w).
        let mut aw = [[0.0f32; LANES]; 3];
        for k in 0..3 {
            for l in 0..LANES {
                aw[k][l] = t.rgba[k][c][l] * w[k][l];
            }
        }
        let (aw0, aw1) = ordered(&aw[0], &aw[1], swap);
        r.rgba[c] = plane(&terms, [&aw0, &aw1, &aw[2]]);
    }
    r
}

/// The integer part of setup ([`super::edges_bbox`]) of every lane:
/// signed area, the three edge functions (`a[k][l]`, `b[k][l]`, `c[k][l]`
/// of edge k) and the bounding box within the clip rectangle. `ok[l]`:
/// the area is not zero and the box is not empty, i.e. `edges_bbox` gives
/// these edges and this box (for a lane `SnapLanes::ok` holds: its
/// coordinates are within ±[`MAX_FIXED`], which `edges_bbox` checks
/// first). Exact integer arithmetic, so the values are the scalar
/// code's whatever the order; written per lane over arrays so that the
/// products (of 30-bit differences by 29-bit coordinates) are 32×32→64
/// multiplies in vector registers.
#[derive(Clone, Copy, Debug)]
pub struct EdgeLanes {
    pub area: [i64; LANES],
    pub a: [[i64; LANES]; 3],
    pub b: [[i64; LANES]; 3],
    pub c: [[i64; LANES]; 3],
    pub x0: [i32; LANES],
    pub y0: [i32; LANES],
    pub x1: [i32; LANES],
    pub y1: [i32; LANES],
    pub ok: [bool; LANES],
}

impl EdgeLanes {
    /// Lane `l`'s edges and box (meaningful where `ok[l]`).
    #[inline(always)]
    pub fn get(&self, l: usize) -> ([super::Edge; 3], super::Rect) {
        let e = |k: usize| super::Edge {
            a: self.a[k][l],
            b: self.b[k][l],
            c: self.c[k][l],
        };
        let r = super::Rect {
            x0: self.x0[l],
            y0: self.y0[l],
            x1: self.x1[l],
            y1: self.y1[l],
        };
        ([e(0), e(1), e(2)], r)
    }
}

/// [`EdgeLanes`] of snapped lanes `s` within `clip`.
#[inline(always)]
pub fn edges_lanes(s: &SnapLanes, clip: super::Rect) -> EdgeLanes {
    let mut r = EdgeLanes {
        area: [0; LANES],
        a: [[0; LANES]; 3],
        b: [[0; LANES]; 3],
        c: [[0; LANES]; 3],
        x0: [0; LANES],
        y0: [0; LANES],
        x1: [0; LANES],
        y1: [0; LANES],
        ok: [false; LANES],
    };
    let (sx, sy) = (&s.sx, &s.sy);
    for l in 0..LANES {
        // Every coordinate is within ±2²⁸ (or was zeroed by the snap):
        // differences fit an i32 exactly.
        let d = |v: &[[i32; LANES]; 3], i: usize, j: usize| v[j][l].wrapping_sub(v[i][l]) as i64;
        // `Snapped::from_fixed`: (x0 − x1)(y2 − y0) − (x2 − x0)(y0 − y1).
        let area = -d(sx, 0, 1) * d(sy, 0, 2) - d(sx, 0, 2) * -d(sy, 0, 1);
        r.area[l] = area;
        let neg = area > 0;
        for k in 0..3 {
            let j = (k + 1) % 3;
            // `edge` with sign −1 when `neg`, else 1: a = −dy·sign,
            // b = dx·sign, c = (dy·sxi − dx·syi)·sign.
            let dx = d(sx, k, j);
            let dy = d(sy, k, j);
            let (xi, yi) = (sx[k][l] as i64, sy[k][l] as i64);
            let c0 = dy * xi - dx * yi;
            let (a, b, c) = if neg { (dy, -dx, -c0) } else { (-dy, dx, c0) };
            let tie_in = (a > 0) | ((a == 0) & (b < 0));
            r.a[k][l] = a * 256;
            r.b[k][l] = b * 256;
            r.c[k][l] = c - (!tie_in) as i64;
        }
        // `bbox3` (in i32: the coordinates fit), then `Rect::intersect`.
        let (x0, x1, x2) = (sx[0][l], sx[1][l], sx[2][l]);
        let (y0, y1, y2) = (sy[0][l], sy[1][l], sy[2][l]);
        let ceil = |a: i32| -((-a) >> 8);
        let bx0 = ceil(x0.min(x1).min(x2)).max(clip.x0);
        let by0 = ceil(y0.min(y1).min(y2)).max(clip.y0);
        let bx1 = ((x0.max(x1).max(x2) >> 8) + 1).min(clip.x1);
        let by1 = ((y0.max(y1).max(y2) >> 8) + 1).min(clip.y1);
        r.x0[l] = bx0;
        r.y0[l] = by0;
        r.x1[l] = bx1;
        r.y1[l] = by1;
        r.ok[l] = (area != 0) & (bx0 < bx1) & (by0 < by1);
    }
    r
}
