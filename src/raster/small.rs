//! Small triangles: a triangle whose rectangle in a tile (its bounding box
//! clipped to the tile) is at most 8 × 8 pixels, in the fast kernel's
//! state (`fast::fits`) with no stencil and no blend, is rasterized in a
//! few 8-lane steps with next to no set-up: the lanes are a 4 × 2 or 8 × 1
//! patch of the rectangle, stepped down it. The tile loop of `fast.rs`
//! (`Cover::new`, the span bounds, its row loops and their dispatch) is
//! built for large triangles; for the 1–4 pixel triangles of small-batch
//! geometry its set-up cost as much as all of the front end.
//!
//! Every lane computes what `fast.rs` computes for its pixel, the same
//! operations in the same order: the edges divided by 256 (`Cover::new`,
//! the same signs), the z plane by two fused multiply-adds on the pixel's
//! (x, y) as floats, `unorm24_v`, the depth compare and write, the flat
//! colour `unorm8_v(a0)` or each colour plane times 1/w (constant when the
//! 1/w plane has no slope, as `fast::raster_tri` decides), the colour mask.
//! Which pixels share a vector does not change any pixel's value, so the
//! image is bit-identical (the test below compares the two on random small
//! triangles). Lanes outside the rectangle are read and written back
//! unchanged: they are this tile's pixels, which only this thread touches.

use super::fragment::FragState;
use super::setup::{Plane, Rect, Tri};
use crate::framebuffer::Tile;

/// The largest rectangle (width and height) this path takes.
const MAX_SIDE: i32 = 8;

/// Whether this path may take the triangles of `st` in `tile` (checked
/// once per state by the tile loop): the fast kernel's state
/// (`fast::fits`, which the caller has checked) without stencil or blend,
/// and the AVX2 forms on.
#[inline]
pub(super) fn takes(st: &FragState, tile: &Tile) -> bool {
    cfg!(target_arch = "x86_64")
        && st.stencil.is_none()
        && st.blend.is_none()
        && st.varyings.count() >= 4
        && (!st.depth_test || tile.depth.len() == tile.color.len())
        && crate::cpu::has_fma()
        && !super::SIMD_OFF.load(std::sync::atomic::Ordering::Relaxed)
}

/// Rasterizes `t` within `r` (non-empty, clipped to the tile) if this path
/// handles it, and returns whether it did; `p`: its planes, `flat`: it is
/// flat-shaded. The caller has checked [`takes`] for `st` and `tile` and
/// that `t` has no antialiasing coverage.
#[inline(always)]
pub(super) fn raster_tri(
    t: &Tri,
    p: &[Plane],
    st: &FragState,
    tile: &mut Tile,
    r: Rect,
    flat: bool,
) -> bool {
    let (w, h) = (r.x1 - r.x0, r.y1 - r.y0);
    if w > MAX_SIDE || h > MAX_SIDE {
        return false;
    }
    #[cfg(target_arch = "x86_64")]
    {
        // SAFETY: the CPU has AVX2 and FMA (`takes`: `has_fma`).
        // Two rows of four pixels for the narrow rectangles of more than
        // one row (most tiny triangles: one or two steps), else one row
        // of eight.
        unsafe {
            if w <= 4 && h >= 2 {
                avx2::steps::<4>(t, p, st, tile, r, flat)
            } else {
                avx2::steps::<8>(t, p, st, tile, r, flat)
            }
        }
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        let _ = (t, p, st, tile, flat);
        false
    }
}

#[cfg(target_arch = "x86_64")]
mod avx2 {
    use super::super::fast::avx2::{compare, none, select_lanes as sel, unorm24_lanes};
    use super::super::{unorm8_v, Rect};
    use super::{FragState, Plane, Tile, Tri};
    use std::arch::x86_64::*;

    /// [`super::raster_tri`] on AVX2 with `C` lanes per row (4 or 8) and
    /// 8 / `C` rows per step: false (having written nothing) when the
    /// edges are not in whole pixels or their values might not fit 32
    /// bits, or a step's pixels would reach past the end of the buffers.
    #[target_feature(enable = "avx2,fma")]
    pub(super) fn steps<const C: usize>(
        t: &Tri,
        p: &[Plane],
        st: &FragState,
        tile: &mut Tile,
        r: Rect,
        flat: bool,
    ) -> bool {
        let rows = 8 / C;
        let (w, h) = (r.x1 - r.x0, r.y1 - r.y0);
        let tw = tile.w as isize;
        let i0 = (r.y0 - tile.y0) as isize * tw + (r.x0 - tile.x0) as isize;
        let n = (h as usize).div_ceil(rows);
        // The last pixel any step reads: its last row, C lanes from r.x0.
        let last = i0 + ((n * rows - 1) as isize) * tw + C as isize;
        let len = tile.color.len();
        if i0 < 0 || last > len as isize {
            return false;
        }
        // The edges as `fast::Cover` divides them (a and b in whole
        // pixels: E ≥ 0 ⟺ a'x + b'y + ⌊c/256⌋ ≥ 0), at (r.x0, r.y0). Every
        // lane value is c0 + a'·lx + b'·ly with lx, ly < 8: in 32 bits
        // when |c0| < 2^30 and |a'|, |b'| < 2^26 (one test for all: the
        // bits above those ranges of the offset values).
        let mut e0 = [0i32; 3];
        let mut ea = [0i32; 3];
        let mut eb = [0i32; 3];
        let (mut frac, mut big) = (0i64, 0u64);
        for i in 0..3 {
            let e = &t.edges[i];
            frac |= e.a | e.b;
            let (a, b) = (e.a >> 8, e.b >> 8);
            let c0 = a * r.x0 as i64 + b * r.y0 as i64 + (e.c >> 8);
            big |= (c0 + (1 << 30)) as u64 >> 31
                | (a + (1 << 26)) as u64 >> 27
                | (b + (1 << 26)) as u64 >> 27;
            (e0[i], ea[i], eb[i]) = (c0 as i32, a as i32, b as i32);
        }
        if frac & 255 != 0 || big != 0 {
            return false;
        }
        let mask_c = (C - 1) as i32;
        let sh = C.trailing_zeros() as i32;
        let l = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
        let lx = _mm256_and_si256(l, _mm256_set1_epi32(mask_c));
        let mut ly = _mm256_srlv_epi32(l, _mm256_set1_epi32(sh));
        let mut ev: [__m256i; 3] = std::array::from_fn(|i| {
            let ax = _mm256_mullo_epi32(_mm256_set1_epi32(ea[i]), lx);
            let by = _mm256_mullo_epi32(_mm256_set1_epi32(eb[i]), ly);
            _mm256_add_epi32(_mm256_set1_epi32(e0[i]), _mm256_add_epi32(ax, by))
        });
        let estep: [__m256i; 3] =
            std::array::from_fn(|i| _mm256_set1_epi32(eb[i].wrapping_mul(rows as i32)));
        let rows_v = _mm256_set1_epi32(rows as i32);
        // Lanes left of r.x1 and (per step) above r.y1.
        let x_in = _mm256_cmpgt_epi32(_mm256_set1_epi32(w), lx);
        let hv = _mm256_set1_epi32(h);
        // The pixels' coordinates as floats: the exact integers `fast.rs`
        // converts (below context::MAX_SIZE = 16384 < 2^24), the rows
        // stepped by whole numbers, exactly.
        let fx = _mm256_cvtepi32_ps(_mm256_add_epi32(_mm256_set1_epi32(r.x0), lx));
        let mut fy = _mm256_cvtepi32_ps(_mm256_add_epi32(_mm256_set1_epi32(r.y0), ly));
        let rows_f = _mm256_set1_ps(rows as f32);
        let zp = &t.z;
        let depth = st.depth_test.then_some((st.depth_func, st.depth_write));
        let cmask = st.color_mask;
        let cm = _mm256_set1_epi32(cmask as i32);
        let shade = Shade::new(t, p, flat);
        let tw = tw as usize;
        let mut i = i0 as usize;
        for _ in 0..n {
            let s = _mm256_or_si256(_mm256_or_si256(ev[0], ev[1]), ev[2]);
            let inside = _mm256_and_si256(x_in, _mm256_cmpgt_epi32(hv, ly));
            let mut m = _mm256_andnot_si256(_mm256_srai_epi32::<31>(s), inside);
            let (bi, bfy) = (i, fy);
            for k in 0..3 {
                ev[k] = _mm256_add_epi32(ev[k], estep[k]);
            }
            ly = _mm256_add_epi32(ly, rows_v);
            fy = _mm256_add_ps(fy, rows_f);
            i += rows * tw;
            if none(m) {
                continue;
            }
            if let Some((f, write)) = depth {
                let zv = zvals(zp, fx, bfy);
                // SAFETY: bi + (rows − 1)·tw + C ≤ last ≤ len, the depth
                // buffer's length (checked by the caller with the depth
                // test on).
                let dv = unsafe { load::<C>(tile.depth.as_ptr().add(bi), tw) };
                m = _mm256_and_si256(m, compare(f, zv, dv));
                if write {
                    // SAFETY: as the load.
                    unsafe { store::<C>(tile.depth.as_mut_ptr().add(bi), tw, sel(m, zv, dv)) };
                }
            }
            if cmask == 0 || none(m) {
                continue;
            }
            let c = shade.colors(fx, bfy);
            // SAFETY: bi + (rows − 1)·tw + C ≤ last ≤ len (checked above).
            let dc = unsafe { load::<C>(tile.color.as_ptr().add(bi), tw) };
            let wm = _mm256_and_si256(m, cm);
            // SAFETY: as the load.
            unsafe { store::<C>(tile.color.as_mut_ptr().add(bi), tw, sel(wm, c, dc)) };
        }
        true
    }

    /// The colours of a step's lanes: flat (converted once) or smooth.
    enum Shade<'a> {
        Flat(u32),
        Smooth {
            p: &'a [Plane],
            oow: &'a Plane,
            /// 1/w when its plane has no slope (`fast::raster_tri`'s test).
            w: Option<f32>,
        },
    }

    impl<'a> Shade<'a> {
        // No target features (nothing here needs them), so that it can be
        // inlined into the steps.
        #[inline(always)]
        fn new(t: &'a Tri, p: &'a [Plane], flat: bool) -> Self {
            if flat {
                let c = |k: usize| unorm8_v(p[k].a0) << (8 * k);
                Shade::Flat(c(0) | c(1) | c(2) | c(3))
            } else {
                let w = (t.oow.dadx == 0.0 && t.oow.dady == 0.0).then(|| 1.0f32 / t.oow.a0);
                Shade::Smooth { p, oow: &t.oow, w }
            }
        }

        /// `fast.rs`'s `smooth` (its AVX2 form) at the lanes (x, y).
        #[target_feature(enable = "avx2,fma")]
        #[inline]
        fn colors(&self, x: __m256, y: __m256) -> __m256i {
            let (p, oow, w) = match self {
                Shade::Flat(c) => return _mm256_set1_epi32(*c as i32),
                Shade::Smooth { p, oow, w } => (p, oow, w),
            };
            let w = match w {
                Some(w) => _mm256_set1_ps(*w),
                None => _mm256_div_ps(_mm256_set1_ps(1.0), eval(oow, x, y)),
            };
            let (zero, one, s255) = (
                _mm256_setzero_ps(),
                _mm256_set1_ps(1.0),
                _mm256_set1_ps(255.0),
            );
            let mut c = _mm256_setzero_si256();
            for (k, pl) in p[..4].iter().enumerate() {
                let v = _mm256_mul_ps(eval(pl, x, y), w);
                let v = _mm256_mul_ps(_mm256_min_ps(_mm256_max_ps(v, zero), one), s255);
                let v = _mm256_round_ps::<{ _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC }>(v);
                let i = _mm256_cvtps_epi32(v);
                c = _mm256_or_si256(c, _mm256_sllv_epi32(i, _mm256_set1_epi32(8 * k as i32)));
            }
            c
        }
    }

    /// `Plane::eval` at the lanes: fma(dady, y, fma(dadx, x, a0)).
    #[target_feature(enable = "avx2,fma")]
    #[inline]
    fn eval(pl: &Plane, x: __m256, y: __m256) -> __m256 {
        let v = _mm256_fmadd_ps(_mm256_set1_ps(pl.dadx), x, _mm256_set1_ps(pl.a0));
        _mm256_fmadd_ps(_mm256_set1_ps(pl.dady), y, v)
    }

    /// `unorm24_v` of the z plane at the lanes.
    #[target_feature(enable = "avx2,fma")]
    #[inline]
    fn zvals(zp: &Plane, x: __m256, y: __m256) -> __m256i {
        unorm24_lanes(eval(zp, x, y))
    }

    /// The step's pixels from `p`: 8 in a row, or two rows of 4 (`tw`
    /// apart) in the low and high halves.
    ///
    /// # Safety
    /// `p` points to `(8 / C − 1)·tw + C` readable u32s.
    #[target_feature(enable = "avx2")]
    #[inline]
    unsafe fn load<const C: usize>(p: *const u32, tw: usize) -> __m256i {
        // SAFETY: by the contract, unaligned loads within it.
        unsafe {
            if C == 8 {
                _mm256_loadu_si256(p as *const __m256i)
            } else {
                let lo = _mm_loadu_si128(p as *const __m128i);
                let hi = _mm_loadu_si128(p.add(tw) as *const __m128i);
                _mm256_inserti128_si256::<1>(_mm256_castsi128_si256(lo), hi)
            }
        }
    }

    /// The inverse of [`load`].
    ///
    /// # Safety
    /// `p` points to `(8 / C − 1)·tw + C` writable u32s.
    #[target_feature(enable = "avx2")]
    #[inline]
    unsafe fn store<const C: usize>(p: *mut u32, tw: usize, v: __m256i) {
        // SAFETY: by the contract, unaligned stores within it.
        unsafe {
            if C == 8 {
                _mm256_storeu_si256(p as *mut __m256i, v)
            } else {
                _mm_storeu_si128(p as *mut __m128i, _mm256_castsi256_si128(v));
                _mm_storeu_si128(p.add(tw) as *mut __m128i, _mm256_extracti128_si256::<1>(v));
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::fragment::FragState;
    use super::super::setup::{self, Rect, Varyings, WinVert, NV};
    use crate::enums::CompareFunc;
    use crate::framebuffer::Tile;

    const FUNCS: [CompareFunc; 8] = [
        CompareFunc::Never,
        CompareFunc::Less,
        CompareFunc::Equal,
        CompareFunc::Lequal,
        CompareFunc::Greater,
        CompareFunc::Notequal,
        CompareFunc::Gequal,
        CompareFunc::Always,
    ];

    fn state(depth_test: bool, func: CompareFunc, write: bool, cmask: u32) -> FragState {
        FragState {
            depth_test,
            depth_func: func,
            depth_write: write,
            color_mask: cmask,
            blend: None,
            varyings: Varyings::default(),
            tex: None,
            fog: None,
            stencil: None,
            logic_op: None,
            alpha_test: None,
            samples: None,
            stipple: None,
        }
    }

    /// The small path against the fast kernel's tile loop
    /// (`fast::raster_tri`, today's path for these triangles) on random
    /// triangles of up to ~9 pixels, with vertices often on pixel centres
    /// and half pixels (edges through centres: fill-rule ties), clipped by
    /// the tile's sides, flat and smooth (constant and varying 1/w), every
    /// depth function with and without the write, depth off, colour masks:
    /// the colour and depth buffers must be identical.
    #[test]
    fn small_is_the_fast_kernel() {
        if !crate::cpu::has_fma() {
            return;
        }
        let mut x = 0x2545_F491u32;
        let mut rnd = move || {
            x ^= x << 13;
            x ^= x >> 17;
            x ^= x << 5;
            x
        };
        let (tw, th) = (16, 16);
        let (tx0, ty0) = (32, 48);
        let tile_rect = Rect {
            x0: tx0,
            y0: ty0,
            x1: tx0 + tw,
            y1: ty0 + th,
        };
        let (mut taken, mut written, mut clipped, mut four) = (0, 0, 0, 0);
        for k in 0..60_000u32 {
            // Coordinates on a quarter-pixel grid (centres and edges
            // exactly on them) or anywhere, around the tile's edges too.
            let mut coord = |o: i32| {
                if rnd() % 2 == 0 {
                    o as f32 - 3.0 + (rnd() % ((tw as u32 + 6) * 4)) as f32 / 4.0
                } else {
                    o as f32 - 3.0 + (rnd() % 1_000_000) as f32 / 1_000_000.0 * (tw + 6) as f32
                }
            };
            let (cx, cy) = (coord(tx0), coord(ty0));
            let size = [1.0f32, 2.0, 4.0, 8.0][(k % 4) as usize];
            let mut v = [WinVert {
                x: 0.0,
                y: 0.0,
                z: 0.0,
                oow: 1.0,
            }; 3];
            let persp = rnd() % 2 == 0;
            for vv in &mut v {
                let q = |r: u32| (r % 33) as f32 / 32.0 * size - size / 2.0;
                vv.x = cx
                    + if rnd() % 3 == 0 {
                        (q(rnd()) * 2.0).round() / 2.0
                    } else {
                        q(rnd())
                    };
                vv.y = cy
                    + if rnd() % 3 == 0 {
                        (q(rnd()) * 2.0).round() / 2.0
                    } else {
                        q(rnd())
                    };
                // z sometimes outside [0, 1] (the clamp).
                vv.z = (rnd() % 1400) as f32 / 1000.0 - 0.2;
                if persp {
                    vv.oow = 0.25 + (rnd() % 1000) as f32 / 500.0;
                }
            }
            let attrs: Vec<[f32; NV]> = (0..3)
                .map(|_| std::array::from_fn(|_| (rnd() % 1300) as f32 / 1000.0 - 0.15))
                .collect();
            let flat = k % 5 == 0;
            let mut pool = Vec::new();
            let Some(t) = setup::setup_tri(
                &v,
                [&attrs[0][..], &attrs[1][..], &attrs[2][..]],
                flat.then_some(&attrs[2][..]),
                &Varyings::default(),
                None,
                Rect {
                    x0: 0,
                    y0: 0,
                    x1: 1024,
                    y1: 1024,
                },
                0,
                &mut pool,
            ) else {
                continue;
            };
            let r = t.bbox.intersect(&tile_rect);
            if r.is_empty() {
                continue;
            }
            let depth_test = rnd() % 4 != 0;
            let func = FUNCS[(rnd() % 8) as usize];
            let cmask = [!0u32, !0, 0, 0x00FF_00FF, 0xFF00_0000][(rnd() % 5) as usize];
            let st = state(depth_test, func, rnd() % 3 != 0, cmask);
            let mut a = Tile {
                x0: tx0,
                y0: ty0,
                w: tw,
                h: th,
                color: (0..tw * th).map(|_| rnd()).collect(),
                // Depth values near the triangle's, so that tests go
                // both ways (and some are equal).
                depth: (0..tw * th)
                    .map(|_| match rnd() % 3 {
                        0 => rnd() & 0xFF_FFFF,
                        1 => {
                            let (x, y) = (r.x0 + (rnd() % 3) as i32, r.y0 + (rnd() % 3) as i32);
                            super::super::unorm24_v(t.z.eval(x as f32, y as f32))
                        }
                        _ => rnd() % 3 * 0x7F_FFFF,
                    })
                    .collect(),
                stencil: Vec::new(),
                pending: Default::default(),
            };
            let mut b = Tile {
                color: a.color.clone(),
                depth: a.depth.clone(),
                stencil: Vec::new(),
                ..a
            };
            let before = a.color.clone();
            if !(super::takes(&st, &a) && super::raster_tri(&t, &pool, &st, &mut a, r, t.flat)) {
                continue;
            }
            taken += 1;
            written += (a.color != before) as usize;
            clipped += (r != t.bbox) as usize;
            four += (r.x1 - r.x0 <= 4 && r.y1 - r.y0 >= 2) as usize;
            super::super::fast::raster_tri(&t, &pool, &st, &mut b, r, t.flat);
            assert_eq!(a.color, b.color, "colour, case {k}: {t:?} {st:?}");
            assert_eq!(a.depth, b.depth, "depth, case {k}: {t:?} {st:?}");
        }
        // Both layouts ran, on clipped triangles too, and wrote pixels.
        assert!(
            taken > 20_000 && written > 5_000 && clipped > 2_000 && four > 5_000,
            "{taken} {written} {clipped} {four}"
        );
    }
}
