//! The fast fill kernel for the commonest triangle state: no fog, alpha
//! test, logic op, colour sum, polygon stipple or occlusion query — the
//! depth test (any function, with or without the write), the stencil test
//! and its operations, linear blending and the colour mask. A block of 8
//! pixels is tested, shaded, blended and written with whole-block selects.
//! Where the CPU has AVX2, `avx2::run` keeps a block's masks, edge values
//! and pixels in registers, with the depth test as a type parameter (none,
//! GL_LESS or GL_LEQUAL with the write, any other) and flat and smooth
//! shading as two types, so the commonest blocks are straight-line code;
//! with no stencil, blend or colour mask ("plain") a block's lanes pass by
//! one sign bit (edges, the rectangle's right edge and the depth
//! difference), and the rows clear of the buffers' end run without any
//! call, so their vectors stay in registers; elsewhere `run_portable`
//! matches the uniform state once per block.
//! Both divide the edges by 256 (same signs, 32-bit lanes even for
//! full-window triangles, `Cover`) and limit long rows to the span the
//! edges allow (`SpanBounds::span`). Textured triangles the 8-lane textured
//! kernel handles (textured/fast.rs) run through the same loops with that
//! kernel as their shading. The arithmetic is the generic path's
//! (`raster_tri` in mod.rs), so images are bit-identical whichever runs
//! (tests/fast_sweep.rs, tests/invariance.rs, tests/textured_fast.rs).

use super::fragment::{mul8, Blend, BlendEq, FragState, StencilOp, StencilState};
use super::setup::{Plane, Rect, Tri};
use super::{unorm24_v, unorm8_v, BLOCK};
use crate::enums::BlendFactor;
use crate::enums::CompareFunc;
use crate::framebuffer::Tile;

/// Whether the fast kernel handles triangles drawn with `st`.
#[inline]
pub(super) fn fits(st: &FragState) -> bool {
    st.tex.is_none() && fits_ops(st)
}

/// Whether the kernel's per-fragment operations (depth and stencil tests,
/// linear blending, colour mask) are all that `st` needs after shading (textured triangles then shade
/// with the textured kernel, textured/fast.rs).
#[inline]
pub(super) fn fits_ops(st: &FragState) -> bool {
    st.fog.is_none()
        && st.alpha_test.is_none()
        && st.logic_op.is_none()
        && st.blend.is_none_or(|b| LinearBlend::exists(&b))
        && !st.varyings.color_sum
        && st.stipple.is_none()
        // An occlusion query counts in the generic path's write_color.
        && st.samples.is_none()
}

/// Rasterizes `t` within `r` (already clipped to the tile); `flat`: it is
/// flat-shaded.
#[inline(always)]
pub(super) fn raster_tri(
    t: &Tri,
    p: &[Plane],
    st: &FragState,
    tile: &mut Tile,
    r: Rect,
    flat: bool,
) {
    match flat {
        // The colour planes of a flat triangle are its constant colour
        // (no colour sum here: `fits`): `setup::flat_rgba`'s `unorm8` on
        // each, as `unorm8_v` (the same results) in four lanes.
        true => {
            let c: [u32; 4] = std::array::from_fn(|k| unorm8_v(p[k].a0));
            run(
                t,
                st,
                tile,
                r,
                Flat(c[0] | c[1] << 8 | c[2] << 16 | c[3] << 24),
            )
        }
        false => {
            let w = (t.oow.dadx == 0.0 && t.oow.dady == 0.0).then(|| 1.0f32 / t.oow.a0);
            // The four colour planes as an array: no bounds checks per block.
            let p: &[Plane; 4] = p[..4].try_into().unwrap();
            run(t, st, tile, r, Smooth { t, p, w })
        }
    }
}

/// The colours of a block of 8 pixels from `x` in row `fy` (`fx`: the
/// pixels' x as floats; `simd`: the AVX2 forms may run). A trait with
/// always-inlined methods rather than a closure, so that the shading is
/// compiled with the tile loop's target features.
pub(super) trait Shade: Copy {
    fn shade(&self, x: i32, fy: f32, fx: &[f32; BLOCK], simd: bool) -> [u32; BLOCK];
}

/// Untextured, flat: the converted colour. Flat and smooth are two types
/// (not an `Option` matched per block) so that each has its own loop.
#[derive(Clone, Copy)]
struct Flat(u32);

impl Shade for Flat {
    #[inline(always)]
    fn shade(&self, _: i32, _: f32, _: &[f32; BLOCK], _: bool) -> [u32; BLOCK] {
        [self.0; BLOCK]
    }
}

/// Untextured, smooth: the colour planes.
#[derive(Clone, Copy)]
struct Smooth<'a> {
    t: &'a Tri,
    p: &'a [Plane; 4],
    /// The constant 1/w, if it is constant.
    w: Option<f32>,
}

impl Shade for Smooth<'_> {
    #[inline(always)]
    fn shade(&self, _: i32, fy: f32, fx: &[f32; BLOCK], simd: bool) -> [u32; BLOCK] {
        smooth(self.t, self.p, fx, fy, self.w, simd)
    }
}

/// Textured, by the textured kernel.
#[derive(Clone, Copy)]
struct Textured<'a, 'b> {
    t: &'a Tri,
    p: &'a [Plane],
    tex: &'a super::textured::Fast<'b>,
}

impl Shade for Textured<'_, '_> {
    #[inline(always)]
    fn shade(&self, x: i32, fy: f32, _: &[f32; BLOCK], _: bool) -> [u32; BLOCK] {
        let mut o = [[0u8; 4]; BLOCK];
        self.tex.shade(self.p, &self.t.oow, x, fy as i32, &mut o);
        o.map(u32::from_le_bytes)
    }
}

/// [`raster_tri`] for a textured triangle, shaded by `tex`.
#[inline(always)]
pub(super) fn raster_tri_tex(
    t: &Tri,
    p: &[Plane],
    st: &FragState,
    tile: &mut Tile,
    r: Rect,
    tex: &super::textured::Fast,
) {
    run(t, st, tile, r, Textured { t, p, tex })
}

/// Rasterizes `t` within `r` with the per-fragment operations of `st`,
/// 8 pixels at a time: by `avx2::run` where the CPU has AVX2 (and the
/// edge values fit 32 bits, as they do but for huge triangles on large
/// tiles), else by the portable loop.
#[inline(always)]
fn run(t: &Tri, st: &FragState, tile: &mut Tile, r: Rect, shade: impl Shade) {
    let Some(cover) = Cover::new(&t.edges, &r) else {
        return;
    };
    let sten = st.stencil.as_ref().map(StencilBlock::new);
    let blend = st.blend.as_ref().and_then(Blender::new);
    #[cfg(target_arch = "x86_64")]
    if avx2_available()
        && cover.narrow
        // The AVX2 loop reads the depth and stencil buffers unchecked
        // where the colour index is in range.
        && (!st.depth_test || tile.depth.len() == tile.color.len())
        && (sten.is_none() || tile.stencil.len() == tile.color.len())
    {
        // SAFETY: the CPU has AVX2 and FMA (`avx2_available`).
        return unsafe { avx2::run(t, st, tile, r, shade, &cover, blend.as_ref(), sten.as_ref()) };
    }
    run_portable(t, st, tile, r, shade, &cover, blend.as_ref(), sten.as_ref())
}

/// The portable form of [`run`]. The uniform state (depth function,
/// stencil function and operations, blend) is matched once per block, so
/// each arm is straight-line lane code the compiler turns into vector
/// instructions.
// Lane loops index several per-lane arrays at once.
#[allow(clippy::needless_range_loop, clippy::too_many_arguments)]
#[inline(always)]
fn run_portable(
    t: &Tri,
    st: &FragState,
    tile: &mut Tile,
    r: Rect,
    shade: impl Shade,
    cover: &Cover,
    blend: Option<&Blender>,
    sten: Option<&StencilBlock>,
) {
    let (tx0, ty0, tw) = (tile.x0, tile.y0, tile.w);
    let Tile {
        color,
        depth,
        stencil,
        ..
    } = tile;
    let ztest = st.depth_test.then_some(st.depth_func);
    let write_z = st.depth_test && st.depth_write;
    let cmask = st.color_mask;
    let lanes: [f32; BLOCK] = std::array::from_fn(|l| l as f32);
    let simd = false;
    let o = cover.offsets();
    let bounds = Cover::skips(&r).then(|| cover.bounds());
    for y in r.y0..r.y1 {
        let mut v64 = cover.row64(r.x0, y);
        let (mut x, mut x_end) = (r.x0, r.x1);
        if let Some(b) = &bounds {
            // Only the blocks that may be covered.
            let (kx, end) = b.span(v64.map(|v| v as f64), r.x1 - r.x0);
            for i in 0..3 {
                v64[i] += cover.e[i].a * kx as i64;
            }
            x += kx;
            x_end = r.x0 + end;
        }
        let mut v = cover.vals(v64);
        let fy = y as f32;
        let row = ((y - ty0) * tw - tx0) as isize;
        while x < x_end {
            let n = ((r.x1 - x) as usize).min(BLOCK);
            let mut m = cover.block(&mut v, n, &o);
            let bx = x;
            let i0 = (row + x as isize) as usize;
            x += BLOCK as i32;
            if !any(&m) {
                continue;
            }
            // Whole-block loads and stores need 8 pixels in the buffer;
            // lanes past the span's end are written back unchanged (they
            // are this tile's, which this thread owns).
            if i0 + BLOCK > color.len() {
                let bufs = (&mut color[..], &mut depth[..], &mut stencil[..]);
                tail(t, st, bufs, i0, bx, fy, &m, shade, blend, simd);
                continue;
            }
            let mut fx = [0.0f32; BLOCK];
            for l in 0..BLOCK {
                fx[l] = bx as f32 + lanes[l];
            }
            let z = match ztest {
                Some(_) => zvals(&t.z, &fx, fy),
                None => [0; BLOCK],
            };
            if let Some(s) = sten {
                // The stencil test and its operations with the depth
                // result (§4.1.5–4.1.6).
                let sb: &mut [u8; BLOCK] = (&mut stencil[i0..i0 + BLOCK]).try_into().unwrap();
                let d = ztest
                    .map(|_| <&mut [u32; BLOCK]>::try_from(&mut depth[i0..i0 + BLOCK]).unwrap());
                s.run(sb, d, ztest, write_z, &z, &mut m);
            } else if let Some(f) = ztest {
                let d: &mut [u32; BLOCK] = (&mut depth[i0..i0 + BLOCK]).try_into().unwrap();
                depth_block(f, &z, d, write_z, &mut m);
            }
            // No colour to write (a stencil or depth-only pass): no
            // shading either.
            if cmask == 0 || !any(&m) {
                continue;
            }
            let c = shade.shade(bx, fy, &fx, simd);
            let cb: &mut [u32; BLOCK] = (&mut color[i0..i0 + BLOCK]).try_into().unwrap();
            let c = match blend {
                Some(b) => b.apply(&c, cb, simd),
                None => c,
            };
            write_block(cb, &c, &m, cmask);
        }
    }
}

/// Whether the explicit AVX2 forms of the block steps can run.
#[inline(always)]
fn avx2_available() -> bool {
    crate::cpu::has_fma() && !super::SIMD_OFF.load(std::sync::atomic::Ordering::Relaxed)
}

/// The block's depth values: unorm24 of the z plane.
#[allow(clippy::needless_range_loop)]
#[inline(always)]
fn zvals(zp: &Plane, fx: &[f32; BLOCK], fy: f32) -> [u32; BLOCK] {
    let mut z = [0u32; BLOCK];
    for l in 0..BLOCK {
        z[l] = unorm24_v(zp.eval(fx[l], fy));
    }
    z
}

/// The depth test of the lanes `m` (cleared where it fails) and, with
/// `write`, the depth write of those that pass.
#[allow(clippy::needless_range_loop)]
#[inline(always)]
fn depth_block(
    f: CompareFunc,
    z: &[u32; BLOCK],
    d: &mut [u32; BLOCK],
    write: bool,
    m: &mut [u32; BLOCK],
) {
    let pass = compare(f, z, d);
    for l in 0..BLOCK {
        m[l] &= pass[l];
    }
    if write {
        for l in 0..BLOCK {
            d[l] = (z[l] & m[l]) | (d[l] & !m[l]);
        }
    }
}

/// The masked colour write: lanes in `m`, bytes in `cmask`.
#[allow(clippy::needless_range_loop)]
#[inline(always)]
fn write_block(cb: &mut [u32; BLOCK], c: &[u32; BLOCK], m: &[u32; BLOCK], cmask: u32) {
    for l in 0..BLOCK {
        let w = m[l] & cmask;
        cb[l] = (c[l] & w) | (cb[l] & !w);
    }
}

/// The edge tests of a triangle over one rectangle (its bounding box in a
/// tile). An edge that the whole rectangle is inside of is dropped (made
/// zero: its lanes all pass); the others are evaluated in 32 bits when
/// their values over the rectangle fit (an edge crossing a tile spans at
/// most |a|·w + |b|·h), else in 64 bits. Signs, and so coverage, are the
/// set-up edge functions' exactly.
struct Cover {
    /// The edges, divided by 256 where that keeps their signs (see
    /// [`Cover::new`]); zero for dropped edges.
    e: [super::setup::Edge; 3],
    narrow: bool,
}

/// The factors [`SpanBounds::span`] limits a row's blocks by, made only
/// for rectangles whose rows are worth it ([`Cover::skips`]): most small
/// triangles never need their three divisions.
struct SpanBounds {
    /// −1/a of the edges whose value grows along a row (a > 0), where a
    /// row's covered run starts; 0 for the others.
    neg_inv_a: [f64; 3],
    /// 1/−a of the edges whose value falls along a row (a < 0), where the
    /// run ends, and 0 for the others, which add +∞ instead (`end_inf`).
    inv_neg_a: [f64; 3],
    end_inf: [f64; 3],
}

/// An edge's values along a row: 32-bit or 64-bit.
#[derive(Clone, Copy)]
enum RowVals {
    Narrow([i32; 3]),
    Wide([i64; 3]),
}

impl Cover {
    /// None when the rectangle is wholly outside an edge.
    #[inline(always)]
    fn new(edges: &[super::setup::Edge; 3], r: &Rect) -> Option<Self> {
        let mut narrow = true;
        let mut e = *edges;
        for e in &mut e {
            // Set-up edges have a and b in whole pixels (multiples of 256),
            // E = 256·k + c with k = (a·x + b·y)/256 an integer, so
            // E ≥ 0 ⟺ k ≥ −c/256 ⟺ k + ⌊c/256⌋ ≥ 0: the same sign with
            // values 256 times smaller, which fit 32 bits even for
            // full-window triangles.
            if (e.a | e.b) & 255 == 0 {
                // (Exact shifts: a and b are multiples of 256, c rounds
                // down.)
                *e = super::setup::Edge {
                    a: e.a >> 8,
                    b: e.b >> 8,
                    c: e.c >> 8,
                };
            }
            // E is linear, so its extremes over the rectangle are at
            // corners: the first corner's value plus the negative (for
            // the minimum) or positive (maximum) steps across it.
            let c0 = e.eval(r.x0, r.y0);
            let (dx, dy) = (
                e.a * (r.x1 - 1 - r.x0) as i64,
                e.b * (r.y1 - 1 - r.y0) as i64,
            );
            let lo = c0 + dx.min(0) + dy.min(0);
            let hi = c0 + dx.max(0) + dy.max(0);
            if lo >= 0 {
                *e = super::setup::Edge { a: 0, b: 0, c: 0 };
            } else if hi < 0 {
                return None;
            } else if lo.abs().max(hi.abs()) + e.a.abs() * 2 * BLOCK as i64 >= 1 << 31 {
                narrow = false;
            }
        }
        Some(Cover { e, narrow })
    }

    /// The factors of [`SpanBounds::span`] for these edges.
    fn bounds(&self) -> SpanBounds {
        let e = &self.e;
        SpanBounds {
            neg_inv_a: e.map(|e| if e.a > 0 { -1.0 / e.a as f64 } else { 0.0 }),
            inv_neg_a: e.map(|e| if e.a < 0 { 1.0 / -e.a as f64 } else { 0.0 }),
            end_inf: e.map(|e| if e.a < 0 { 0.0 } else { f64::INFINITY }),
        }
    }

    /// Whether rows of `r` are worth [`SpanBounds::span`]: wider than five
    /// blocks (it costs about as much as four empty blocks, so on narrower
    /// rows, as most of glxgears' are, it costs more than it saves).
    #[inline(always)]
    fn skips(r: &Rect) -> bool {
        r.x1 - r.x0 > 5 * BLOCK as i32
    }

    /// Per-lane offsets a·l of each edge, for the 32-bit lanes.
    fn offsets(&self) -> [[i32; BLOCK]; 3] {
        std::array::from_fn(|i| std::array::from_fn(|l| (self.e[i].a * l as i64) as i32))
    }

    /// The edge values at (x, y).
    #[inline(always)]
    fn row64(&self, x: i32, y: i32) -> [i64; 3] {
        std::array::from_fn(|i| self.e[i].eval(x, y))
    }

    /// Edge values `v` in the cover's width.
    #[inline(always)]
    fn vals(&self, v: [i64; 3]) -> RowVals {
        if self.narrow {
            RowVals::Narrow(v.map(|v| v as i32))
        } else {
            RowVals::Wide(v)
        }
    }

    /// The 32-bit edge values at (x, y) (for a `narrow` cover).
    #[inline(always)]
    fn row32(&self, x: i32, y: i32) -> [i32; 3] {
        std::array::from_fn(|i| self.e[i].eval(x, y) as i32)
    }

    /// The coverage masks of the block at `v` (its first `n` lanes in the
    /// rectangle; `o`: [`Cover::offsets`]), stepping `v` to the next block.
    #[allow(clippy::needless_range_loop)]
    #[inline(always)]
    fn block(&self, v: &mut RowVals, n: usize, o: &[[i32; BLOCK]; 3]) -> [u32; BLOCK] {
        let mut m = [0u32; BLOCK];
        let step = |i: usize| self.e[i].a * BLOCK as i64;
        match v {
            RowVals::Narrow(v) => {
                for l in 0..BLOCK {
                    let s = (v[0] + o[0][l]) | (v[1] + o[1][l]) | (v[2] + o[2][l]);
                    m[l] = !((s >> 31) as u32) & LANES_BELOW[n][l];
                }
                // The step past the rectangle's last block may leave the
                // range; that value is never used.
                for i in 0..3 {
                    v[i] = v[i].wrapping_add(step(i) as i32);
                }
            }
            RowVals::Wide(v) => {
                for l in 0..BLOCK {
                    let e = |i: usize| v[i] + self.e[i].a * l as i64;
                    let s = e(0) | e(1) | e(2);
                    m[l] = (((!s as u64) >> 63) as u32).wrapping_neg() & LANES_BELOW[n][l];
                }
                for i in 0..3 {
                    v[i] += step(i);
                }
            }
        }
        m
    }
}

impl SpanBounds {
    /// The pixels of a row of `width` pixels (`v`: the edge values at its
    /// first pixel) that may be covered: from 8k (whole blocks before it
    /// hold none) to `end` (exclusive). An edge with a > 0 and v < 0 is
    /// first inside at pixel s = ⌈−v/a⌉; t = `v·(−1/a)` in f64 is within
    /// 2^-40 of −v/a while it is below `width` (at most 256), so
    /// 8k ≤ t − 1 < s for k = ⌊(t − 1)/8⌋; and t ≥ `width` means
    /// s ≥ `width` > 8k for k = ⌊(width − 1)/8⌋. Likewise an edge with
    /// a < 0 is last inside at ⌊v/−a⌋ < ⌊t'⌋ + 2 for its t' = `v·(1/−a)`.
    #[inline(always)]
    fn span(&self, v: [f64; 3], width: i32) -> (i32, i32) {
        // Plain compares: no value is NaN (v and the factors are finite).
        let max = |a: f64, b: f64| if a > b { a } else { b };
        let min = |a: f64, b: f64| if a < b { a } else { b };
        let (n, r, inf) = (&self.neg_inv_a, &self.inv_neg_a, &self.end_inf);
        let w = width as f64;
        let t = max(max(v[0] * n[0], v[1] * n[1]), v[2] * n[2]);
        // (× 1/8 is exact, and truncation floors the non-negative value.)
        let k = (max(min(t, w) - 1.0, 0.0) * 0.125) as i32;
        let e = |i: usize| v[i] * r[i] + inf[i];
        let t = min(min(e(0), e(1)), e(2));
        let end = max(min(t.floor() + 2.0, w), 0.0) as i32;
        (k * BLOCK as i32, end)
    }
}

/// `LANES_BELOW[n][l]`: all ones for the lanes `l < n` of a block.
const LANES_BELOW: [[u32; BLOCK]; BLOCK + 1] = {
    let mut t = [[0u32; BLOCK]; BLOCK + 1];
    let mut n = 0;
    while n <= BLOCK {
        let mut l = 0;
        while l < n {
            t[n][l] = !0;
            l += 1;
        }
        n += 1;
    }
    t
};

#[inline(always)]
fn any(m: &[u32; BLOCK]) -> bool {
    m.iter().fold(0, |a, &b| a | b) != 0
}

/// Lane masks of `f(a, b)` (a incoming, b stored). Depth values are 24-bit
/// and stencil values 8-bit, so the signed compare (which AVX2 has) gives
/// the unsigned result.
#[allow(clippy::needless_range_loop)]
#[inline(always)]
fn compare(f: CompareFunc, a: &[u32; BLOCK], b: &[u32; BLOCK]) -> [u32; BLOCK] {
    let mut o = [0u32; BLOCK];
    macro_rules! lanes {
        ($op:tt) => {
            for l in 0..BLOCK {
                o[l] = (((a[l] as i32) $op (b[l] as i32)) as u32).wrapping_neg();
            }
        };
    }
    match f {
        CompareFunc::Never => {}
        CompareFunc::Less => lanes!(<),
        CompareFunc::Equal => lanes!(==),
        CompareFunc::Lequal => lanes!(<=),
        CompareFunc::Greater => lanes!(>),
        CompareFunc::Notequal => lanes!(!=),
        CompareFunc::Gequal => lanes!(>=),
        CompareFunc::Always => o = [!0; BLOCK],
    }
    o
}

/// The stencil test and operations of a block (§4.1.5), the operations'
/// results computed for all lanes and selected by the outcome, as
/// `FragState::depth_pass` computes them one fragment at a time.
struct StencilBlock {
    s: StencilState,
    /// Whether any operation can change the buffer.
    writes: bool,
}

impl StencilBlock {
    fn new(s: &StencilState) -> Self {
        let writes = s.write_mask != 0 && s.ops.iter().any(|&o| o != StencilOp::Keep);
        StencilBlock { s: *s, writes }
    }

    /// Tests the covered lanes `m` (cleared where the stencil or depth test
    /// fails), updates the stencil and, with `write_z`, the depth values.
    #[allow(clippy::needless_range_loop, clippy::too_many_arguments)]
    #[inline(always)]
    fn run(
        &self,
        sb: &mut [u8; BLOCK],
        d: Option<&mut [u32; BLOCK]>,
        ztest: Option<CompareFunc>,
        write_z: bool,
        z: &[u32; BLOCK],
        m: &mut [u32; BLOCK],
    ) {
        let s = &self.s;
        let v: [u32; BLOCK] = std::array::from_fn(|l| sb[l] as u32);
        let vm = s.value_mask as u32;
        let r = [(s.reference & s.value_mask) as u32; BLOCK];
        let vv: [u32; BLOCK] = std::array::from_fn(|l| v[l] & vm);
        let spass = compare(s.func, &r, &vv);
        let zpass = match (ztest, &d) {
            (Some(f), Some(d)) => compare(f, z, d),
            _ => [!0; BLOCK],
        };
        if self.writes {
            let reference = s.reference as u32;
            let [n0, n1, n2] = s.ops.map(|op| stencil_op(op, &v, reference));
            let wm = s.write_mask as u32;
            for l in 0..BLOCK {
                let nz = (n2[l] & zpass[l]) | (n1[l] & !zpass[l]);
                let n = (nz & spass[l]) | (n0[l] & !spass[l]);
                let w = ((n & wm) | (v[l] & !wm)) & m[l] | (v[l] & !m[l]);
                sb[l] = w as u8;
            }
        }
        for l in 0..BLOCK {
            m[l] &= spass[l] & zpass[l];
        }
        if let (true, Some(d)) = (write_z, d) {
            for l in 0..BLOCK {
                d[l] = (z[l] & m[l]) | (d[l] & !m[l]);
            }
        }
    }
}

/// `StencilOp::apply` on 8 lanes of 8-bit values.
#[inline(always)]
fn stencil_op(op: StencilOp, v: &[u32; BLOCK], reference: u32) -> [u32; BLOCK] {
    match op {
        StencilOp::Keep => *v,
        StencilOp::Zero => [0; BLOCK],
        StencilOp::Replace => [reference; BLOCK],
        StencilOp::Incr => v.map(|x| (x + 1).min(255)),
        StencilOp::Decr => v.map(|x| x.max(1) - 1),
        StencilOp::Invert => v.map(|x| !x & 255),
        StencilOp::IncrWrap => v.map(|x| (x + 1) & 255),
        StencilOp::DecrWrap => v.map(|x| x.wrapping_sub(1) & 255),
    }
}

/// The smooth colour of 8 lanes: each plane divided by 1/w, then unorm8.
/// `w`: 1/w when it is the same for the whole triangle (its plane has no
/// slope, so every pixel would compute exactly this).
#[allow(clippy::needless_range_loop)]
#[inline(always)]
fn smooth(
    t: &Tri,
    p: &[Plane; 4],
    fx: &[f32; BLOCK],
    fy: f32,
    w: Option<f32>,
    simd: bool,
) -> [u32; BLOCK] {
    #[cfg(target_arch = "x86_64")]
    if simd {
        // SAFETY: `simd` is set only when the CPU has AVX2 and FMA.
        return unsafe { avx2::smooth(t, p, fx, fy, w) };
    }
    let _ = simd;
    // One loop per quantity over the lanes (not one pixel's four channels
    // at a time), so each becomes a single 8-lane vector operation.
    let w: [f32; BLOCK] = match w {
        Some(w) => [w; BLOCK],
        None => std::array::from_fn(|l| 1.0f32 / t.oow.eval(fx[l], fy)),
    };
    let mut c = [0u32; BLOCK];
    for k in 0..4 {
        let pk = p[k];
        let mut ch = [0u32; BLOCK];
        for l in 0..BLOCK {
            ch[l] = unorm8_v(pk.eval(fx[l], fy) * w[l]);
        }
        for l in 0..BLOCK {
            c[l] |= ch[l] << (8 * k);
        }
    }
    c
}

/// Explicit 8-lane code for the shading the compiler vectorizes across a
/// pixel's channels instead of across pixels. Each intrinsic is the
/// operation the portable code does, lane for lane: `mul_add` is a fused
/// multiply-add, the division is IEEE, `max`/`min` with the constant
/// second operand map NaN to it as `f32::max`/`min` do, and rounding is to
/// nearest even; so the results are identical.
#[cfg(target_arch = "x86_64")]
pub(super) mod avx2 {
    use super::{
        Blender, CompareFunc, Cover, FragState, Plane, Rect, Shade, StencilBlock, StencilOp,
        StencilState, Tile, Tri, BLOCK,
    };
    use std::arch::x86_64::*;

    #[inline(always)]
    fn load(v: &[u32; BLOCK]) -> __m256i {
        // SAFETY: 8 u32s, read unaligned.
        unsafe { _mm256_loadu_si256(v.as_ptr() as *const __m256i) }
    }

    #[inline(always)]
    fn store(v: &mut [u32; BLOCK], x: __m256i) {
        // SAFETY: 8 u32s, written unaligned.
        unsafe { _mm256_storeu_si256(v.as_mut_ptr() as *mut __m256i, x) }
    }

    /// `super::run` on AVX2, for 32-bit edge values (`cover.narrow`) and
    /// depth and stencil buffers as long as the colour buffer (both
    /// checked by the caller). The block's masks, edge values and pixels
    /// stay in registers; the depth function is a type parameter (the
    /// commonest two as their compare, see [`run_depth`]), so the block
    /// loop is straight-line code for them.
    #[target_feature(enable = "avx2,fma")]
    #[allow(clippy::too_many_arguments)]
    pub(super) fn run<S: Shade>(
        t: &Tri,
        st: &FragState,
        tile: &mut Tile,
        r: Rect,
        shade: S,
        cover: &Cover,
        blend: Option<&Blender>,
        sten: Option<&StencilBlock>,
    ) {
        let args = (t, st, tile, r, shade, cover, blend, sten);
        // Plain: nothing between the depth test and the write of every
        // channel (no stencil, no blend, the whole colour mask), so the
        // block needs no per-block checks of them (`run_depth`'s `P`).
        let plain = sten.is_none() && blend.is_none() && st.color_mask == !0;
        match (
            st.depth_test.then_some(st.depth_func),
            st.depth_write,
            plain,
        ) {
            (None, _, true) => run_depth::<S, NO_DEPTH, true>(args),
            (None, _, false) => run_depth::<S, NO_DEPTH, false>(args),
            (Some(CompareFunc::Less), true, true) => run_depth::<S, LESS_WRITE, true>(args),
            (Some(CompareFunc::Less), true, false) => run_depth::<S, LESS_WRITE, false>(args),
            (Some(CompareFunc::Lequal), true, true) => run_depth::<S, LEQUAL_WRITE, true>(args),
            (Some(CompareFunc::Lequal), true, false) => run_depth::<S, LEQUAL_WRITE, false>(args),
            (Some(_), _, _) => run_depth::<S, OTHER, false>(args),
        }
    }

    /// `run_depth`'s depth-test forms: none, GL_LESS or GL_LEQUAL with the
    /// depth write, any function with or without it (matched per block).
    const NO_DEPTH: u8 = 0;
    const LESS_WRITE: u8 = 1;
    const LEQUAL_WRITE: u8 = 2;
    const OTHER: u8 = 3;

    type RunArgs<'a, 'b, S> = (
        &'a Tri,
        &'a FragState,
        &'b mut Tile,
        Rect,
        S,
        &'a Cover,
        Option<&'a Blender>,
        Option<&'a StencilBlock>,
    );

    /// [`run`] with the depth test `D`; `P`: plain (see [`run`]; never
    /// with `OTHER`), where a block's lanes are tested as one sign bit per
    /// lane (see the block loop).
    #[target_feature(enable = "avx2,fma")]
    fn run_depth<S: Shade, const D: u8, const P: bool>(
        (t, st, tile, r, shade, cover, blend, sten): RunArgs<'_, '_, S>,
    ) {
        let (tx0, ty0, tw) = (tile.x0, tile.y0, tile.w);
        let Tile {
            color,
            depth,
            stencil,
            ..
        } = tile;
        let len = color.len();
        let ztest = st.depth_test.then_some(st.depth_func);
        let write_z = st.depth_test && st.depth_write;
        let cmask = st.color_mask;
        let cm = _mm256_set1_epi32(cmask as i32);
        let lanes = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
        let eight = _mm256_set1_epi32(BLOCK as i32);
        let x1 = _mm256_set1_epi32(r.x1);
        let x1f = _mm256_set1_ps(r.x1 as f32);
        let eight_f = _mm256_set1_ps(BLOCK as f32);
        let one_i = _mm256_set1_epi32(1);
        // Narrow: a·l and a·8 fit 32 bits; the step past the rectangle's
        // last block may wrap, and that value is never used.
        let a: [__m256i; 3] = std::array::from_fn(|i| _mm256_set1_epi32(cover.e[i].a as i32));
        let o = a.map(|a| _mm256_mullo_epi32(a, lanes));
        let step = a.map(|a| _mm256_slli_epi32::<3>(a));
        let zp = &t.z;
        let (zdx, za0, zdy) = (
            _mm256_set1_ps(zp.dadx),
            _mm256_set1_ps(zp.a0),
            _mm256_set1_ps(zp.dady),
        );
        // The edge values at the first pixel of a row, stepped by b from
        // row to row, and to the first block by a (32-bit wrapping
        // arithmetic gives the exact values, which fit).
        // The rows' lane values are kept as vectors and stepped by
        // vector adds (wrapping adds commute, so they are the values
        // `v + a·k + a·l` exactly): no per-row broadcasts of scalars.
        let v0 = cover.row32(r.x0, r.y0);
        let ea = cover.e.map(|e| e.a as i32);
        let eb: [__m256i; 3] = std::array::from_fn(|i| _mm256_set1_epi32(cover.e[i].b as i32));
        let mut e_row: [__m256i; 3] =
            std::array::from_fn(|i| _mm256_add_epi32(_mm256_set1_epi32(v0[i]), o[i]));
        let xv0 = _mm256_add_epi32(_mm256_set1_epi32(r.x0), lanes);
        // The row's y as floats, stepped by 1.0: the same exact integers
        // as `y as f32` (below 2^24).
        let mut vy = _mm256_set1_ps(r.y0 as f32);
        let one = _mm256_set1_ps(1.0);
        let mut row = ((r.y0 - ty0) * tw - tx0) as isize;
        let bounds = Cover::skips(&r).then(|| cover.bounds());
        // The rows whose blocks all lie in the buffers (the blocks of a row
        // end by r.x0 + 8·⌈(r.x1 − r.x0)/8⌉, spans or not): every row but
        // those at the end of the tile's buffers, whose last block needs
        // `tail`. These run the plain loop (with `P`), which makes no call,
        // so LLVM keeps its vectors in registers; the others run the
        // general loop.
        let reach =
            r.x0 as isize + ((r.x1 - r.x0) as usize).div_ceil(BLOCK) as isize * BLOCK as isize;
        let m = len as isize - reach + tx0 as isize;
        let y_plain = if P && m >= 0 && tw > 0 {
            (ty0 as isize + m / tw as isize + 1).clamp(r.y0 as isize, r.y1 as isize) as i32
        } else {
            r.y0
        };
        // The row loop, with the plain block loop or the general one.
        macro_rules! rows {
            ($plain:literal, $ys:expr) => {
                // The buffers' pointers in locals: LLVM would reload them
                // from `tile` after each store through them.
                #[allow(unused_variables)]
                let (cbase, dbase) = (color.as_mut_ptr(), depth.as_mut_ptr());
                for _ in $ys {
                    let mut e = e_row;
                    for i in 0..3 {
                        e_row[i] = _mm256_add_epi32(e_row[i], eb[i]);
                    }
                    let (mut x, mut x_end) = (r.x0, r.x1);
                    let mut xv = xv0;
                    if let Some(b) = &bounds {
                        // Only the blocks that may be covered (lane 0 holds the
                        // row's first edge values: a·0 = 0).
                        let v = [
                            _mm256_cvtsi256_si32(e[0]),
                            _mm256_cvtsi256_si32(e[1]),
                            _mm256_cvtsi256_si32(e[2]),
                        ];
                        let (kx, end) = b.span(v.map(|v| v as f64), r.x1 - r.x0);
                        for i in 0..3 {
                            e[i] =
                                _mm256_add_epi32(e[i], _mm256_set1_epi32(ea[i].wrapping_mul(kx)));
                        }
                        x += kx;
                        x_end = r.x0 + end;
                        xv = _mm256_add_epi32(xv, _mm256_set1_epi32(kx));
                    }
                    let this_row = row;
                    row += tw as isize;
                    let fy = _mm256_cvtss_f32(vy);
                    let vy_row = vy;
                    vy = _mm256_add_ps(vy, one);
                    let vy = vy_row;
                    // The pixels' x as floats (`bx as f32 + l` in the portable
                    // loop: the same exact integers, coordinates being below
                    // context::MAX_SIZE = 16384 < 2^24), stepped by 8.0.
                    let mut fxv = _mm256_cvtepi32_ps(xv);
                    while $plain && x < x_end {
                        // One sign bit per lane, set where it passes: inside every
                        // edge (s ≥ 0), left of r.x1 (x − x1 < 0, exact in
                        // floats) and (below) through the depth test.
                        let s = _mm256_or_si256(_mm256_or_si256(e[0], e[1]), e[2]);
                        let (bx, bfx) = (x, fxv);
                        x += BLOCK as i32;
                        fxv = _mm256_add_ps(fxv, eight_f);
                        for i in 0..3 {
                            e[i] = _mm256_add_epi32(e[i], step[i]);
                        }
                        // All lanes outside an edge (the rectangle's right edge
                        // waits for the covered blocks).
                        if _mm256_testc_si256(s, _mm256_set1_epi32(i32::MIN)) != 0 {
                            continue;
                        }
                        // (In the float domain: one `vandnps`.)
                        let cq = _mm256_castps_si256(_mm256_andnot_ps(
                            _mm256_castsi256_ps(s),
                            _mm256_sub_ps(bfx, x1f),
                        ));
                        // In the buffers: i0 + 8 <= len (`y_plain`).
                        let i0 = (this_row + bx as isize) as usize;
                        let q = if D == NO_DEPTH {
                            cq
                        } else {
                            let zv = zvals(zdx, za0, zdy, bfx, vy);
                            // SAFETY: i0 + 8 <= len (`y_plain`), the depth buffer's
                            // length (checked by the caller with the depth test on).
                            let dp = unsafe { dbase.add(i0) } as *mut __m256i;
                            // SAFETY: 8 u32s in the buffer from `dp`, unaligned.
                            let dv = unsafe { _mm256_loadu_si256(dp) };
                            // z < d ⟺ z − d < 0 and z ≤ d ⟺ z − (d + 1) < 0:
                            // depth values are 24-bit, so no difference overflows.
                            let diff = if D == LESS_WRITE {
                                _mm256_sub_epi32(zv, dv)
                            } else {
                                _mm256_sub_epi32(zv, _mm256_add_epi32(dv, one_i))
                            };
                            let q = _mm256_and_si256(cq, diff);
                            if _mm256_movemask_ps(_mm256_castsi256_ps(q)) == 0 {
                                continue;
                            }
                            // SAFETY: as the load.
                            unsafe { _mm256_storeu_si256(dp, blend_sign(q, zv, dv)) };
                            q
                        };
                        let mut fx = [0.0f32; BLOCK];
                        // SAFETY: `fx` is 8 floats, written unaligned.
                        unsafe { _mm256_storeu_ps(fx.as_mut_ptr(), bfx) };
                        let c = load(&shade.shade(bx, fy, &fx, true));
                        // SAFETY: i0 + 8 <= len (`y_plain`), the colour buffer's length.
                        let cp = unsafe { cbase.add(i0) } as *mut __m256i;
                        // SAFETY: 8 u32s in the buffer from `cp`, unaligned.
                        let dc = unsafe { _mm256_loadu_si256(cp) };
                        // The whole lanes as a byte blend: a float blend by the
                        // sign bits here, after the load from the same address,
                        // becomes a masked store, slow on some CPUs.
                        let w = _mm256_srai_epi32::<31>(q);
                        // SAFETY: as the load.
                        unsafe { _mm256_storeu_si256(cp, select_lanes(w, c, dc)) };
                    }
                    while !$plain && x < x_end {
                        // Inside iff no edge value is negative, and in the rectangle.
                        let s = _mm256_or_si256(_mm256_or_si256(e[0], e[1]), e[2]);
                        let mut m = _mm256_andnot_si256(
                            _mm256_srai_epi32::<31>(s),
                            _mm256_cmpgt_epi32(x1, xv),
                        );
                        let (bx, bxv) = (x, xv);
                        x += BLOCK as i32;
                        xv = _mm256_add_epi32(xv, eight);
                        for i in 0..3 {
                            e[i] = _mm256_add_epi32(e[i], step[i]);
                        }
                        if none(m) {
                            continue;
                        }
                        let i0 = (this_row + bx as isize) as usize;
                        if i0 + BLOCK > len {
                            let mut ma = [0u32; BLOCK];
                            store(&mut ma, m);
                            let bufs = (&mut color[..], &mut depth[..], &mut stencil[..]);
                            super::tail(t, st, bufs, i0, bx, fy, &ma, shade, blend, true);
                            continue;
                        }
                        // The pixels' x: `bx as f32 + l` in the portable loop, the
                        // same exact integers (coordinates are below
                        // context::MAX_SIZE = 16384 < 2^24).
                        let fxv = _mm256_cvtepi32_ps(bxv);
                        let zv = if D == NO_DEPTH {
                            _mm256_setzero_si256()
                        } else {
                            zvals(zdx, za0, zdy, fxv, vy)
                        };
                        if let Some(sb) = sten {
                            // The stencil test and its operations with the depth
                            // result (§4.1.5–4.1.6).
                            let sbuf: &mut [u8; BLOCK] =
                                (&mut stencil[i0..i0 + BLOCK]).try_into().unwrap();
                            let d = ztest.map(|_| {
                                <&mut [u32; BLOCK]>::try_from(&mut depth[i0..i0 + BLOCK]).unwrap()
                            });
                            m = stencil_block(&sb.s, sb.writes, sbuf, d, ztest, write_z, zv, m);
                        } else if D != NO_DEPTH {
                            // SAFETY: i0 + 8 <= len, the depth buffer's length
                            // (checked by the caller with the depth test on).
                            let dp = unsafe { depth.as_mut_ptr().add(i0) } as *mut __m256i;
                            // SAFETY: 8 u32s in the buffer from `dp`, unaligned.
                            let dv = unsafe { _mm256_loadu_si256(dp) };
                            let pass = match D {
                                LESS_WRITE => _mm256_cmpgt_epi32(dv, zv),
                                LEQUAL_WRITE => _mm256_xor_si256(
                                    _mm256_cmpgt_epi32(zv, dv),
                                    _mm256_set1_epi32(-1),
                                ),
                                _ => compare(st.depth_func, zv, dv),
                            };
                            m = _mm256_and_si256(m, pass);
                            if D != OTHER || write_z {
                                // SAFETY: as the load.
                                unsafe { _mm256_storeu_si256(dp, select_lanes(m, zv, dv)) };
                            }
                        }
                        // No colour to write (a stencil or depth-only pass): no
                        // shading either.
                        if cmask == 0 || none(m) {
                            continue;
                        }
                        let mut fx = [0.0f32; BLOCK];
                        // SAFETY: `fx` is 8 floats, written unaligned.
                        unsafe { _mm256_storeu_ps(fx.as_mut_ptr(), fxv) };
                        let c = load(&shade.shade(bx, fy, &fx, true));
                        // SAFETY: i0 + 8 <= len, the colour buffer's length.
                        let cp = unsafe { color.as_mut_ptr().add(i0) } as *mut __m256i;
                        // SAFETY: 8 u32s in the buffer from `cp`, unaligned.
                        let dc = unsafe { _mm256_loadu_si256(cp) };
                        let c = match blend {
                            None => c,
                            Some(Blender::Over) => blend_v(true, c, dc),
                            Some(Blender::Additive) => blend_v(false, c, dc),
                            Some(Blender::Linear(lb)) => {
                                let (mut sa, mut da) = ([0u32; BLOCK], [0u32; BLOCK]);
                                store(&mut sa, c);
                                store(&mut da, dc);
                                load(&lb.apply(&sa, &da))
                            }
                        };
                        let w = _mm256_and_si256(m, cm);
                        // SAFETY: as the load.
                        unsafe { _mm256_storeu_si256(cp, select_lanes(w, c, dc)) };
                    }
                }
            };
        }
        rows!(true, r.y0..y_plain);
        rows!(false, y_plain..r.y1);
    }

    /// Whether no lane of the mask `m` (each all ones or zeros) is set. The
    /// sign bits by `movemask`: LLVM turns `_mm256_testz_si256` on masks
    /// into a longer reduction.
    #[target_feature(enable = "avx2")]
    #[inline]
    pub(in crate::raster) fn none(m: __m256i) -> bool {
        _mm256_movemask_ps(_mm256_castsi256_ps(m)) == 0
    }

    /// `unorm24_v` of the z plane at the lanes (x, y).
    #[target_feature(enable = "avx2,fma")]
    #[inline]
    fn zvals(dadx: __m256, a0: __m256, dady: __m256, x: __m256, y: __m256) -> __m256i {
        let v = _mm256_fmadd_ps(dadx, x, a0);
        unorm24_lanes(_mm256_fmadd_ps(dady, y, v))
    }

    /// `unorm24_v` of each lane: z clamped to [0, 1], scaled and rounded
    /// to nearest even.
    #[target_feature(enable = "avx2")]
    #[inline]
    pub(in crate::raster) fn unorm24_lanes(v: __m256) -> __m256i {
        let v = _mm256_min_ps(_mm256_max_ps(v, _mm256_setzero_ps()), _mm256_set1_ps(1.0));
        let v = _mm256_mul_ps(v, _mm256_set1_ps(16_777_215.0));
        let v = _mm256_round_ps::<{ _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC }>(v);
        _mm256_cvtps_epi32(v)
    }

    /// `super::compare` (a incoming, b stored; values below 2^31).
    #[target_feature(enable = "avx2")]
    #[inline]
    pub(in crate::raster) fn compare(f: CompareFunc, a: __m256i, b: __m256i) -> __m256i {
        let ones = _mm256_set1_epi32(-1);
        match f {
            CompareFunc::Never => _mm256_setzero_si256(),
            CompareFunc::Less => _mm256_cmpgt_epi32(b, a),
            CompareFunc::Equal => _mm256_cmpeq_epi32(a, b),
            CompareFunc::Lequal => _mm256_xor_si256(_mm256_cmpgt_epi32(a, b), ones),
            CompareFunc::Greater => _mm256_cmpgt_epi32(a, b),
            CompareFunc::Notequal => _mm256_xor_si256(_mm256_cmpeq_epi32(a, b), ones),
            CompareFunc::Gequal => _mm256_xor_si256(_mm256_cmpgt_epi32(b, a), ones),
            CompareFunc::Always => ones,
        }
    }

    /// `select(m, x, y)` for masks whose bytes are each all ones or all
    /// zeros (lane masks, and those ANDed with the colour mask, whose
    /// bytes are 0 or 0xFF): one byte blend by the bytes' top bits.
    #[inline(always)]
    pub(in crate::raster) fn select_lanes(m: __m256i, x: __m256i, y: __m256i) -> __m256i {
        // SAFETY: only called from functions compiled with AVX2.
        unsafe { _mm256_blendv_epi8(y, x, m) }
    }

    /// Per lane, `x` where the sign bit of `m` is set, else `y` (a bitwise
    /// choice: the float blend moves the bits unchanged).
    #[inline(always)]
    fn blend_sign(m: __m256i, x: __m256i, y: __m256i) -> __m256i {
        // SAFETY: only called from functions compiled with AVX2.
        unsafe {
            _mm256_castps_si256(_mm256_blendv_ps(
                _mm256_castsi256_ps(y),
                _mm256_castsi256_ps(x),
                _mm256_castsi256_ps(m),
            ))
        }
    }

    /// `(x & m) | (y & !m)`.
    #[inline(always)]
    fn select(m: __m256i, x: __m256i, y: __m256i) -> __m256i {
        // SAFETY: only called from functions compiled with AVX2.
        unsafe { _mm256_or_si256(_mm256_and_si256(x, m), _mm256_andnot_si256(m, y)) }
    }

    /// `StencilBlock::run`: the same tests, operations and selects, on
    /// the depth values `zv` and the covered lanes `mv`; returns the lanes
    /// that pass.
    #[target_feature(enable = "avx2")]
    #[inline]
    #[allow(clippy::too_many_arguments)]
    fn stencil_block(
        s: &StencilState,
        writes: bool,
        sb: &mut [u8; BLOCK],
        d: Option<&mut [u32; BLOCK]>,
        ztest: Option<CompareFunc>,
        write_z: bool,
        zv: __m256i,
        mv: __m256i,
    ) -> __m256i {
        // SAFETY: `sb` is 8 bytes, read unaligned.
        let v = _mm256_cvtepu8_epi32(unsafe { _mm_loadl_epi64(sb.as_ptr() as *const __m128i) });
        let vm = _mm256_set1_epi32(s.value_mask as i32);
        let r = _mm256_set1_epi32((s.reference & s.value_mask) as i32);
        let spass = compare(s.func, r, _mm256_and_si256(v, vm));
        let zpass = match (ztest, &d) {
            (Some(f), Some(d)) => compare(f, zv, load(d)),
            _ => _mm256_set1_epi32(-1),
        };
        if writes {
            let c255 = _mm256_set1_epi32(255);
            let one = _mm256_set1_epi32(1);
            let op = |op: StencilOp| match op {
                StencilOp::Keep => v,
                StencilOp::Zero => _mm256_setzero_si256(),
                StencilOp::Replace => _mm256_set1_epi32(s.reference as i32),
                StencilOp::Incr => _mm256_min_epi32(_mm256_add_epi32(v, one), c255),
                StencilOp::Decr => _mm256_sub_epi32(_mm256_max_epi32(v, one), one),
                StencilOp::Invert => _mm256_xor_si256(v, c255),
                StencilOp::IncrWrap => _mm256_and_si256(_mm256_add_epi32(v, one), c255),
                StencilOp::DecrWrap => _mm256_and_si256(_mm256_sub_epi32(v, one), c255),
            };
            let nz = select(zpass, op(s.ops[2]), op(s.ops[1]));
            let n = select(spass, nz, op(s.ops[0]));
            let w = select(_mm256_set1_epi32(s.write_mask as i32), n, v);
            // Each lane's low byte (`as u8`), in lane order: bytes 0, 4,
            // 8, 12 of each 128-bit half, then the halves' first words.
            let lo_bytes = _mm256_setr_epi8(
                0, 4, 8, 12, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, 0, 4, 8, 12, -1, -1,
                -1, -1, -1, -1, -1, -1, -1, -1, -1, -1,
            );
            let b = _mm256_shuffle_epi8(select(mv, w, v), lo_bytes);
            let b = _mm_unpacklo_epi32(_mm256_castsi256_si128(b), _mm256_extracti128_si256::<1>(b));
            // SAFETY: `sb` is 8 bytes, written unaligned.
            unsafe { _mm_storel_epi64(sb.as_mut_ptr() as *mut __m128i, b) };
        }
        let mv = _mm256_and_si256(mv, _mm256_and_si256(spass, zpass));
        if let (true, Some(d)) = (write_z, d) {
            let dv = load(d);
            store(d, select(mv, zv, dv));
        }
        mv
    }

    #[target_feature(enable = "avx2,fma")]
    #[inline]
    pub(super) fn smooth(
        t: &Tri,
        p: &[Plane; 4],
        fx: &[f32; BLOCK],
        fy: f32,
        w: Option<f32>,
    ) -> [u32; BLOCK] {
        // SAFETY: `fx` is 8 floats, read unaligned.
        let x = unsafe { _mm256_loadu_ps(fx.as_ptr()) };
        let y = _mm256_set1_ps(fy);
        let eval = |pl: &Plane| {
            let v = _mm256_fmadd_ps(_mm256_set1_ps(pl.dadx), x, _mm256_set1_ps(pl.a0));
            _mm256_fmadd_ps(_mm256_set1_ps(pl.dady), y, v)
        };
        let w = match w {
            Some(w) => _mm256_set1_ps(w),
            None => _mm256_div_ps(_mm256_set1_ps(1.0), eval(&t.oow)),
        };
        let (zero, one, s255) = (
            _mm256_setzero_ps(),
            _mm256_set1_ps(1.0),
            _mm256_set1_ps(255.0),
        );
        let mut c = _mm256_setzero_si256();
        for (k, pl) in p.iter().enumerate() {
            let v = _mm256_mul_ps(eval(pl), w);
            let v = _mm256_mul_ps(_mm256_min_ps(_mm256_max_ps(v, zero), one), s255);
            let v = _mm256_round_ps::<{ _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC }>(v);
            let i = _mm256_cvtps_epi32(v);
            let sh = _mm256_sllv_epi32(i, _mm256_set1_epi32(8 * k as i32));
            c = _mm256_or_si256(c, sh);
        }
        let mut out = [0u32; BLOCK];
        // SAFETY: `out` is 8 u32s, written unaligned.
        unsafe { _mm256_storeu_si256(out.as_mut_ptr() as *mut __m256i, c) };
        out
    }

    /// `Blender::Over` (`over`) or `Blender::Additive`, as their portable
    /// code computes them: bytes widened to 16 bits (pixels 0, 1, 4, 5 in
    /// `lo`, 2, 3, 6, 7 in `hi`; packing back undoes it), `mul8` exactly,
    /// the sum saturated to 255 by the unsigned pack.
    #[target_feature(enable = "avx2")]
    #[inline]
    pub(super) fn blend(over: bool, s: &[u32; BLOCK], d: &[u32; BLOCK]) -> [u32; BLOCK] {
        let mut out = [0u32; BLOCK];
        store(&mut out, blend_v(over, load(s), load(d)));
        out
    }

    /// [`blend`] on registers.
    #[target_feature(enable = "avx2")]
    #[inline]
    fn blend_v(over: bool, sv: __m256i, dv: __m256i) -> __m256i {
        if over {
            let z = _mm256_setzero_si256();
            let (c128, c255) = (_mm256_set1_epi16(128), _mm256_set1_epi16(255));
            let mul8 = |x: __m256i, y: __m256i| {
                let t = _mm256_mullo_epi16(x, y);
                let t = _mm256_add_epi16(_mm256_add_epi16(t, _mm256_srli_epi16::<8>(t)), c128);
                _mm256_srli_epi16::<8>(t)
            };
            let half = |s: __m256i, d: __m256i| {
                // Each pixel's alpha (16-bit element 3 of its four) in all four.
                let a = _mm256_shufflehi_epi16::<0xFF>(_mm256_shufflelo_epi16::<0xFF>(s));
                _mm256_add_epi16(mul8(s, a), mul8(d, _mm256_sub_epi16(c255, a)))
            };
            let lo = half(_mm256_unpacklo_epi8(sv, z), _mm256_unpacklo_epi8(dv, z));
            let hi = half(_mm256_unpackhi_epi8(sv, z), _mm256_unpackhi_epi8(dv, z));
            _mm256_packus_epi16(lo, hi)
        } else {
            _mm256_adds_epu8(sv, dv)
        }
    }
}

/// A block at the very end of the tile buffer, one pixel at a time.
#[allow(clippy::too_many_arguments)]
#[inline(never)]
fn tail(
    t: &Tri,
    st: &FragState,
    (color, depth, stencil): (&mut [u32], &mut [u32], &mut [u8]),
    i0: usize,
    x: i32,
    fy: f32,
    inside: &[u32; BLOCK],
    shade: impl Shade,
    blend: Option<&Blender>,
    simd: bool,
) {
    let fxs: [f32; BLOCK] = std::array::from_fn(|l| (x + l as i32) as f32);
    let cs = shade.shade(x, fy, &fxs, simd);
    for (l, &inl) in inside.iter().enumerate() {
        if inl == 0 {
            continue;
        }
        let i = i0 + l;
        let z = unorm24_v(t.z.eval(fxs[l], fy));
        if !st.depth_pass(depth, stencil, i, z) {
            continue;
        }
        let c = match blend {
            Some(b) => b.apply(&[cs[l]; BLOCK], &[color[i]; BLOCK], simd)[0],
            None => cs[l],
        };
        color[i] = (c & st.color_mask) | (color[i] & !st.color_mask);
    }
}

/// The blend of a block, by kind: the two commonest as their own byte
/// arithmetic, every other linear one through [`LinearBlend`].
enum Blender {
    /// GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA on colour and alpha, GL_FUNC_ADD.
    Over,
    /// GL_ONE, GL_ONE on colour and alpha, GL_FUNC_ADD.
    Additive,
    Linear(LinearBlend),
}

impl Blender {
    fn new(b: &Blend) -> Option<Self> {
        use BlendFactor::*;
        let same = |s, d| b.src_rgb == s && b.src_a == s && b.dst_rgb == d && b.dst_a == d;
        Some(match b.eq {
            BlendEq::Add if same(SrcAlpha, OneMinusSrcAlpha) => Blender::Over,
            BlendEq::Add if same(One, One) => Blender::Additive,
            _ => Blender::Linear(LinearBlend::new(b)?),
        })
    }

    /// Source colours `s` blended over destination colours `d` (`simd`:
    /// the AVX2 forms may run).
    #[allow(clippy::needless_range_loop)]
    #[inline(always)]
    fn apply(&self, s: &[u32; BLOCK], d: &[u32; BLOCK], simd: bool) -> [u32; BLOCK] {
        match self {
            Blender::Linear(lb) => lb.apply(s, d),
            #[cfg(target_arch = "x86_64")]
            Blender::Additive | Blender::Over if simd => {
                // SAFETY: `simd` is set only when the CPU has AVX2 and FMA.
                unsafe { avx2::blend(matches!(self, Blender::Over), s, d) }
            }
            Blender::Additive => {
                // mul8(x, 255) = x: the sum of the two, saturated.
                let (sb, db) = (bytes(s), bytes(d));
                let mut o = [0u8; 4 * BLOCK];
                for i in 0..4 * BLOCK {
                    o[i] = sb[i].saturating_add(db[i]);
                }
                words(&o)
            }
            Blender::Over => {
                // mul8(Cs, As) + mul8(Cd, 255 − As), saturated, in 16-bit
                // lanes (x·y + (x·y >> 8) + 128 < 65536 for bytes).
                let (sb, db) = (bytes(s), bytes(d));
                let mut o = [0u8; 4 * BLOCK];
                for i in 0..4 * BLOCK {
                    let (sv, dv, sa) = (sb[i] as u16, db[i] as u16, sb[i | 3] as u16);
                    let ts = mul8_16(sv, sa);
                    let td = mul8_16(dv, 255 - sa);
                    o[i] = (ts + td).min(255) as u8;
                }
                words(&o)
            }
        }
    }
}

/// `fragment::mul8` in 16 bits.
#[inline(always)]
fn mul8_16(x: u16, y: u16) -> u16 {
    let t = x * y;
    (t + (t >> 8) + 128) >> 8
}

/// The block's RGBA8 words as their 32 bytes in memory order.
#[inline(always)]
fn bytes(w: &[u32; BLOCK]) -> [u8; 4 * BLOCK] {
    let mut o = [0u8; 4 * BLOCK];
    for (l, v) in w.iter().enumerate() {
        o[4 * l..4 * l + 4].copy_from_slice(&v.to_le_bytes());
    }
    o
}

/// The inverse of [`bytes`].
#[inline(always)]
fn words(b: &[u8; 4 * BLOCK]) -> [u32; BLOCK] {
    std::array::from_fn(|l| {
        u32::from_le_bytes([b[4 * l], b[4 * l + 1], b[4 * l + 2], b[4 * l + 3]])
    })
}

/// A blend whose factors are all linear in the source and destination
/// colour and alpha (every factor but GL_SRC_ALPHA_SATURATE): per channel
/// `k[0] + k[1]·As + k[2]·Ad + k[3]·Cs + k[4]·Cd`, so 8 lanes blend as
/// plain integer vector code. The arithmetic is `fragment::blend`'s (each
/// term `mul8`'d — `mul8(x, 0) = 0` and `mul8(x, 255) = x` make its
/// shortcuts the same — then the equation, saturating).
struct LinearBlend {
    src: [[i32; 5]; 4],
    dst: [[i32; 5]; 4],
    eq: BlendEq,
}

impl LinearBlend {
    /// Whether [`LinearBlend::new`] has a form for `b` (without building
    /// it): GL_SRC_ALPHA_SATURATE is linear on alpha only.
    fn exists(b: &Blend) -> bool {
        b.src_rgb != BlendFactor::SrcAlphaSaturate && b.dst_rgb != BlendFactor::SrcAlphaSaturate
    }

    fn new(b: &Blend) -> Option<Self> {
        let k = |f: BlendFactor, ch: usize| -> Option<[i32; 5]> {
            let c = b.color[ch] as i32;
            Some(match f {
                BlendFactor::Zero => [0, 0, 0, 0, 0],
                BlendFactor::One => [255, 0, 0, 0, 0],
                BlendFactor::SrcColor => [0, 0, 0, 1, 0],
                BlendFactor::OneMinusSrcColor => [255, 0, 0, -1, 0],
                BlendFactor::DstColor => [0, 0, 0, 0, 1],
                BlendFactor::OneMinusDstColor => [255, 0, 0, 0, -1],
                BlendFactor::SrcAlpha => [0, 1, 0, 0, 0],
                BlendFactor::OneMinusSrcAlpha => [255, -1, 0, 0, 0],
                BlendFactor::DstAlpha => [0, 0, 1, 0, 0],
                BlendFactor::OneMinusDstAlpha => [255, 0, -1, 0, 0],
                BlendFactor::ConstantColor => [c, 0, 0, 0, 0],
                BlendFactor::OneMinusConstantColor => [255 - c, 0, 0, 0, 0],
                BlendFactor::ConstantAlpha => [b.color[3] as i32, 0, 0, 0, 0],
                BlendFactor::OneMinusConstantAlpha => [255 - b.color[3] as i32, 0, 0, 0, 0],
                // On alpha it is 1; on colour min(As, 1 − Ad): not linear.
                BlendFactor::SrcAlphaSaturate if ch == 3 => [255, 0, 0, 0, 0],
                BlendFactor::SrcAlphaSaturate => return None,
            })
        };
        let (mut src, mut dst) = ([[0; 5]; 4], [[0; 5]; 4]);
        for ch in 0..4 {
            let (sf, df) = if ch == 3 {
                (b.src_a, b.dst_a)
            } else {
                (b.src_rgb, b.dst_rgb)
            };
            src[ch] = k(sf, ch)?;
            dst[ch] = k(df, ch)?;
        }
        Some(LinearBlend { src, dst, eq: b.eq })
    }

    /// Source colours `s` blended over destination colours `d`.
    #[allow(clippy::needless_range_loop)]
    #[inline(always)]
    fn apply(&self, s: &[u32; BLOCK], d: &[u32; BLOCK]) -> [u32; BLOCK] {
        let mut out = [0u32; BLOCK];
        for ch in 0..4 {
            let sh = 8 * ch as u32;
            let (ks, kd) = (self.src[ch], self.dst[ch]);
            let mut o = [0u32; BLOCK];
            for l in 0..BLOCK {
                let (sv, dv) = ((s[l] >> sh) & 255, (d[l] >> sh) & 255);
                let (sa, da) = ((s[l] >> 24) as i32, (d[l] >> 24) as i32);
                let f = |k: [i32; 5]| {
                    (k[0] + k[1] * sa + k[2] * da + k[3] * sv as i32 + k[4] * dv as i32) as u32
                };
                let (ts, td) = (mul8(sv, f(ks)), mul8(dv, f(kd)));
                o[l] = match self.eq {
                    BlendEq::Add => (ts + td).min(255),
                    BlendEq::Subtract => ts.saturating_sub(td),
                    BlendEq::ReverseSubtract => td.saturating_sub(ts),
                    BlendEq::Min => sv.min(dv),
                    BlendEq::Max => sv.max(dv),
                };
            }
            for l in 0..BLOCK {
                out[l] |= o[l] << sh;
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `Cover`'s block masks, with the edges divided by 256 and in 32-bit
    /// lanes (when they fit) or 64-bit ones, and the span of a row it
    /// limits the blocks to, against the set-up edge
    /// functions themselves, over random triangles from a few pixels to
    /// far past any window (subpixel coordinates up to ±2^30) and random
    /// rectangles.
    #[test]
    #[allow(clippy::needless_range_loop)]
    fn cover_is_the_edge_functions() {
        let mut x = 0x9E37_79B9u32;
        let mut rnd = move || {
            x ^= x << 13;
            x ^= x >> 17;
            x ^= x << 5;
            x
        };
        let (mut narrow, mut only_wide, mut inside, mut skipped) = (0, 0, 0, 0);
        for k in 0..3000 {
            let span = 1i64 << (10 + k % 21);
            let mut v = |far: bool| {
                // The first vertex near the rectangles, so that long
                // edges cross them too.
                if far {
                    (rnd() as i64 % span) - span / 2 + 16 * 256
                } else {
                    (rnd() % (128 * 256)) as i64
                }
            };
            let (sx, sy) = ([v(false), v(true), v(true)], [v(false), v(true), v(true)]);
            let area = (sx[0] - sx[1]) * (sy[2] - sy[0]) - (sx[2] - sx[0]) * (sy[0] - sy[1]);
            let mut edges = super::super::setup::make_edges(&sx, &sy, area > 0);
            if k % 7 == 0 {
                // Not whole pixels: the undivided form.
                edges[0].a += 1;
            }
            let (x0, y0) = ((rnd() % 64) as i32, (rnd() % 64) as i32);
            let r = Rect {
                x0,
                y0,
                x1: x0 + 1 + (rnd() % 64) as i32,
                y1: y0 + 1 + (rnd() % 64) as i32,
            };
            let want = |x: i32, y: i32| edges.iter().all(|e| e.eval(x, y) >= 0);
            let Some(c) = Cover::new(&edges, &r) else {
                for y in r.y0..r.y1 {
                    for x in r.x0..r.x1 {
                        assert!(!want(x, y), "culled but ({x}, {y}) is inside");
                    }
                }
                continue;
            };
            only_wide += !c.narrow as usize;
            let forms = [c.narrow.then_some(true), Some(false)];
            for narrow_form in forms.into_iter().flatten() {
                let c = Cover {
                    narrow: narrow_form,
                    ..c
                };
                narrow += narrow_form as usize;
                let o = c.offsets();
                let b = c.bounds();
                for y in r.y0..r.y1 {
                    // The pixels outside `span` are not covered.
                    let (kx, end) = b.span(c.row64(r.x0, y).map(|v| v as f64), r.x1 - r.x0);
                    assert!(kx % BLOCK as i32 == 0 && kx >= 0 && end <= r.x1 - r.x0);
                    skipped += (kx + (r.x1 - r.x0 - end)) as usize;
                    for px in r.x0..r.x1 {
                        if px < r.x0 + kx || px >= r.x0 + end {
                            assert!(!want(px, y), "outside the span: ({px}, {y})");
                        }
                    }
                    let mut v = c.vals(c.row64(r.x0, y));
                    let mut x = r.x0;
                    while x < r.x1 {
                        let n = ((r.x1 - x) as usize).min(BLOCK);
                        let m = c.block(&mut v, n, &o);
                        for l in 0..BLOCK {
                            let px = x + l as i32;
                            let w = px < r.x1 && want(px, y);
                            inside += w as usize;
                            assert_eq!(m[l] != 0, w, "({px}, {y}) narrow {narrow_form}");
                        }
                        x += BLOCK as i32;
                    }
                }
            }
        }
        // Both forms ran (the 64-bit one on every rectangle, and alone
        // where the values do not fit 32 bits), on covered pixels.
        assert!(
            narrow > 300 && only_wide > 50 && inside > 100_000 && skipped > 1000,
            "{narrow} {only_wide} {inside} {skipped}"
        );
    }

    /// Every factor pair and equation against `fragment::blend` on a
    /// spread of colours.
    #[test]
    fn linear_blend_is_fragment_blend() {
        use BlendFactor::*;
        let factors = [
            Zero,
            One,
            SrcColor,
            OneMinusSrcColor,
            DstColor,
            OneMinusDstColor,
            SrcAlpha,
            OneMinusSrcAlpha,
            DstAlpha,
            OneMinusDstAlpha,
            ConstantColor,
            OneMinusConstantColor,
            ConstantAlpha,
            OneMinusConstantAlpha,
            SrcAlphaSaturate,
        ];
        let eqs = [
            BlendEq::Add,
            BlendEq::Subtract,
            BlendEq::ReverseSubtract,
            BlendEq::Min,
            BlendEq::Max,
        ];
        let mut x = 0x1234_5678u32;
        let mut rnd = || {
            x ^= x << 13;
            x ^= x >> 17;
            x ^= x << 5;
            x
        };
        for &sf in &factors {
            for &df in &factors {
                for &eq in &eqs {
                    let b = Blend {
                        src_rgb: sf,
                        dst_rgb: df,
                        src_a: df,
                        dst_a: sf,
                        eq,
                        color: [10, 128, 250, 77],
                    };
                    assert_eq!(LinearBlend::new(&b).is_some(), LinearBlend::exists(&b));
                    let Some(lb) = LinearBlend::new(&b) else {
                        assert!(sf == SrcAlphaSaturate || df == SrcAlphaSaturate);
                        continue;
                    };
                    let s: [u32; BLOCK] = std::array::from_fn(|_| rnd());
                    let d: [u32; BLOCK] = std::array::from_fn(|_| rnd());
                    let got = lb.apply(&s, &d);
                    for l in 0..BLOCK {
                        let want = super::super::fragment::blend(
                            &b,
                            s[l].to_le_bytes(),
                            d[l].to_le_bytes(),
                        );
                        assert_eq!(got[l].to_le_bytes(), want, "{sf:?} {df:?} {eq:?}");
                    }
                }
            }
        }
    }
}
