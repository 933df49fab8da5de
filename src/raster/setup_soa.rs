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

/// Lane `l` with `swap[l]` takes vertex 1 as its first and vertex 0 as its
/// second: setup order, as `setup_snapped` reorders a clockwise triangle.
#[inline(always)]
fn ordered(v: &[Lanes; 3], swap: &[bool; LANES]) -> [Lanes; 3] {
    let mut o = *v;
    for l in 0..LANES {
        if swap[l] {
            o[0][l] = v[1][l];
            o[1][l] = v[0][l];
        }
    }
    o
}

/// The planes of every lane (`swap[l]`: lane `l`'s area is negative).
#[inline(always)]
pub fn setup_lanes(t: &TriLanes, swap: &[bool; LANES]) -> SetupLanes {
    let x = ordered(&t.x, swap);
    let y = ordered(&t.y, swap);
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
        let dx01 = x[0][l] - x[1][l];
        let dy01 = y[0][l] - y[1][l];
        let dx20 = x[2][l] - x[0][l];
        let dy20 = y[2][l] - y[0][l];
        let e = dx01 * dy20;
        let f = dy01 * dx20;
        let ooa = 1.0f32 / (e - f);
        r.ok[l] = ooa.is_finite();
        terms.x0c[l] = x[0][l] - 0.5;
        terms.y0c[l] = y[0][l] - 0.5;
        terms.dx01o[l] = dx01 * ooa;
        terms.dy01o[l] = dy01 * ooa;
        terms.dx20o[l] = dx20 * ooa;
        terms.dy20o[l] = dy20 * ooa;
    }
    let z = ordered(&t.z, swap);
    r.z = plane(&terms, [&z[0], &z[1], &z[2]]);
    let w = ordered(&t.oow, swap);
    r.oow = plane(&terms, [&w[0], &w[1], &w[2]]);
    for c in 0..4 {
        let a = ordered(&[t.rgba[0][c], t.rgba[1][c], t.rgba[2][c]], swap);
        // `rgba_plane`: each vertex's component times its 1/w.
        let mut aw = [[0.0f32; LANES]; 3];
        for k in 0..3 {
            for l in 0..LANES {
                aw[k][l] = a[k][l] * w[k][l];
            }
        }
        r.rgba[c] = plane(&terms, [&aw[0], &aw[1], &aw[2]]);
    }
    r
}
