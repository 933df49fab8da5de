//! The 8-lane textured shading kernel for the commonest textured state:
//! one 2D texture of RGBA8 texels without border, GL_REPEAT (power-of-two
//! sizes) or GL_CLAMP_TO_EDGE, any of the six filters, GL_MODULATE,
//! GL_REPLACE or GL_DECAL, no colour sum and no fog. The level of detail,
//! the level choice, the texel addresses and weights, the filtering and
//! the environment each run as one loop over the 8 lanes of a block (the
//! texels are gathered 8 at a time: one AVX2 gather when the CPU has it,
//! else unchecked loads of indices that wrapping or clamping put inside
//! the level), with the same operations in the same
//! order as the general path (`Sampler::lambda`, `Sampler::sample`,
//! `TexEnv::apply`, `fragment_color`), so the images are bit-identical
//! whichever path runs (tests/textured_fast.rs).

use super::super::setup::Plane;
use super::super::unorm8_v;
use crate::texture::env::EnvMode;
use crate::texture::format::BaseFormat;
use crate::texture::object::{Filter, TexTarget, Texels, Wrap, MAX_LEVELS};
use crate::texture::sample::{lod_bias, MAG_SWITCH};
use crate::texture::Stage;
use std::cell::Cell;

/// Lanes of a block (the rasterizer's `BLOCK`).
pub const N: usize = 8;

/// Level-table entries: every level index a lane can hold (masked to it).
const LEVELS: usize = 16;
const _: () = assert!(MAX_LEVELS <= LEVELS);

/// How the minification filter picks levels (§3.8.8).
#[derive(Clone, Copy, PartialEq, Eq)]
enum Mip {
    None,
    Nearest,
    Linear,
}

/// A triangle's texturing, prepared once for all its blocks.
pub struct Fast<'a> {
    /// Plane index of s (t follows; q is `first + 3`).
    first: usize,
    flat: bool,
    /// The level of detail matters (the filters differ).
    need_lod: bool,
    /// Base image size (for ρ).
    size: [f32; 2],
    bias: f32,
    min_lod: f32,
    max_lod: f32,
    mag_lin: u32,
    min_lin: u32,
    mip: Mip,
    base: f32,
    q: f32,
    repeat: [bool; 2],
    /// Per level: width, height (as integers and floats), texels.
    w: [i32; LEVELS],
    h: [i32; LEVELS],
    /// log2 of the widths (exact where REPEAT along s: powers of two).
    lw: [u32; LEVELS],
    wf: [f32; LEVELS],
    hf: [f32; LEVELS],
    /// The largest width and height of the levels (as floats).
    wmax: f32,
    hmax: f32,
    texels: [&'a [[u8; 4]]; LEVELS],
    mode: EnvMode,
    base_format: BaseFormat,
    /// The CPU has AVX2: texels are gathered 8 at a time.
    avx2: bool,
    /// What blocks of even rows computed for the blocks below them: this
    /// thread's [`BELOW`] (a kernel is built for every triangle and tile,
    /// so it borrows the slots rather than carrying 2 KB of them), and
    /// this kernel's tag in them.
    below: *const [Cell<Below>; SLOTS],
    generation: u64,
}

thread_local! {
    /// The remembered blocks of the kernels of this thread.
    static BELOW: [Cell<Below>; SLOTS] = const { [const { Cell::new(Below::NONE) }; SLOTS] };
    /// The tag of the last kernel built on this thread.
    static GENERATION: Cell<u64> = const { Cell::new(0) };
}

/// Blocks remembered per row: one per block of a 64-pixel tile row
/// (wider tiles share slots; a block whose slot another overwrote is
/// computed afresh).
const SLOTS: usize = 8;

/// The coordinates and levels of the block below a block of an even row
/// at an even x: the other row of the same 2×2 quads, so the same level
/// of detail (`lod_even` evaluates it from both rows, at the same
/// points), and its coordinates, which that row evaluated for the level
/// of detail anyway (at the same x and y, so the same values).
#[derive(Clone, Copy)]
struct Below {
    /// The block it is for: x, y and its kernel's generation (from 1).
    x: i32,
    y: i32,
    generation: u64,
    s: F,
    t: F,
    w: F,
    /// Per lane: `levels` of its quad's λ, and whether they are `same`.
    d1: [i32; N],
    d2: [i32; N],
    wm: [u32; N],
    lin: [u32; N],
    uniform: bool,
}

impl Below {
    /// A slot for no block (a remembered block's y is odd).
    const NONE: Below = Below {
        x: 0,
        y: 0,
        generation: 0,
        s: [0.0; N],
        t: [0.0; N],
        w: [0.0; N],
        d1: [0; N],
        d2: [0; N],
        wm: [0; N],
        lin: [0; N],
        uniform: false,
    };
}

impl<'a> Fast<'a> {
    /// The kernel for `stages` (with `first` the plane of the first
    /// stage's s), or None if the state is not one it handles.
    pub fn new(
        stages: &'a [Stage],
        first: usize,
        flat: bool,
        color_sum: bool,
        fog: bool,
    ) -> Option<Self> {
        let [s] = stages else { return None };
        if color_sum || fog || s.target != TexTarget::T2D {
            return None;
        }
        if !matches!(
            s.env.mode,
            EnvMode::Modulate | EnvMode::Replace | EnvMode::Decal
        ) {
            return None;
        }
        let obj = &*s.obj;
        let p = &obj.params;
        let repeat = [p.wrap[0] == Wrap::Repeat, p.wrap[1] == Wrap::Repeat];
        if !p.wrap[..2]
            .iter()
            .all(|w| matches!(w, Wrap::Repeat | Wrap::ClampToEdge))
        {
            return None;
        }
        // `max_c`/`min_c` clamp λ by these (a NaN bound takes the general
        // path, whose `f32::max` ignores it).
        if p.min_lod.is_nan() || p.max_lod.is_nan() {
            return None;
        }
        let base = p.base_level.max(0) as usize;
        let q = obj.last_level().unwrap_or(base);
        let mip = match p.min_filter {
            Filter::Nearest | Filter::Linear => Mip::None,
            Filter::NearestMipmapNearest | Filter::LinearMipmapNearest => Mip::Nearest,
            Filter::NearestMipmapLinear | Filter::LinearMipmapLinear => Mip::Linear,
        };
        let last = if mip == Mip::None { base } else { q };
        if base != p.base_level as usize || last >= LEVELS || base > last {
            return None;
        }
        let mut w = [1; LEVELS];
        let mut h = [1; LEVELS];
        let mut texels: [&[[u8; 4]]; LEVELS] = [&[]; LEVELS];
        for d in base..=last {
            let img = obj.image(0, d)?;
            let Texels::Rgba8(t) = &img.texels else {
                return None;
            };
            let (iw, ih) = (img.size[0], img.size[1]);
            let pot = |n: i32| n > 0 && n & (n - 1) == 0;
            if img.border != 0 || !pot(iw) && repeat[0] || !pot(ih) && repeat[1] {
                return None;
            }
            if iw <= 0 || ih <= 0 || t.len() < (iw * ih) as usize {
                return None;
            }
            w[d] = iw;
            h[d] = ih;
            texels[d] = t;
        }
        // Unused entries repeat the nearest used level, so that any index
        // a lane holds addresses real texels.
        for d in 0..LEVELS {
            let k = d.clamp(base, last);
            (w[d], h[d], texels[d]) = (w[k], h[k], texels[k]);
        }
        let lin = |f: Filter| {
            if matches!(
                f,
                Filter::Linear | Filter::LinearMipmapNearest | Filter::LinearMipmapLinear
            ) {
                !0
            } else {
                0
            }
        };
        let img = obj.image(0, base)?;
        Some(Fast {
            first,
            flat,
            need_lod: p.min_filter != p.mag_filter,
            size: [img.size[0] as f32, img.size[1] as f32],
            bias: lod_bias(p.lod_bias, s.env.lod_bias),
            min_lod: p.min_lod,
            max_lod: p.max_lod,
            mag_lin: lin(p.mag_filter),
            min_lin: lin(p.min_filter),
            mip,
            base: base as f32,
            q: q as f32,
            repeat,
            w,
            h,
            lw: w.map(|v| v.trailing_zeros()),
            wf: w.map(|v| v as f32),
            hf: h.map(|v| v as f32),
            wmax: w.iter().copied().max().unwrap_or(1) as f32,
            hmax: h.iter().copied().max().unwrap_or(1) as f32,
            texels,
            mode: s.env.mode,
            base_format: s.base,
            avx2: has_avx2(),
            below: BELOW.with(|b| b as *const _),
            generation: GENERATION.with(|g| {
                g.set(g.get() + 1);
                g.get()
            }),
        })
    }

    /// s, t and w (the 1/(1/w) colours are multiply by) of M pixels of
    /// row `fy` at `fx` (`TexShader::coord`: s and t divided by q). The
    /// planes are copied out first so the lane loops are plain vector code.
    #[allow(clippy::needless_range_loop, clippy::type_complexity)]
    #[inline(always)]
    fn coord<const M: usize>(
        &self,
        p: &[Plane],
        oow: &Plane,
        fx: &[f32; M],
        fy: f32,
    ) -> ([f32; M], [f32; M], [f32; M]) {
        let b = self.first;
        // One bounds check for the four planes of the unit.
        let pl = &p[b..b + 4];
        let (ps, pt, pq, po) = (pl[0], pl[1], pl[3], *oow);
        let (vo, vq) = (eval8(po, fx, fy), eval8(pq, fx, fy));
        let (vs, vt) = (eval8(ps, fx, fy), eval8(pt, fx, fy));
        let mut s = [0.0f32; M];
        let mut t = [0.0f32; M];
        let mut w = [0.0f32; M];
        for l in 0..M {
            w[l] = 1.0 / vo[l];
            let iq = 1.0 / (vq[l] * w[l]);
            s[l] = vs[l] * w[l] * iq;
            t[l] = vt[l] * w[l] * iq;
        }
        (s, t, w)
    }

    /// The fragment colours of the 8 pixels of row `y` from `x` (every
    /// lane computed; the caller keeps the covered ones).
    #[allow(clippy::needless_range_loop)]
    #[inline(always)]
    pub fn shade(&self, p: &[Plane], oow: &Plane, x: i32, y: i32, out: &mut [[u8; 4]; N]) {
        let fy = y as f32;
        let fx: F = std::array::from_fn(|l| (x + l as i32) as f32);
        // SAFETY: `below` is this thread's `BELOW`, which lives as long as
        // the thread; the raw pointer keeps the kernel on it (neither Send
        // nor Sync), and the kernel, a value of one rasterizer call, ends
        // before the thread does.
        let slots = unsafe { &*self.below };
        let slot = &slots[(x >> 3) as usize % SLOTS];
        let quads = self.need_lod && x & 1 == 0;
        // A block of an odd row whose upper neighbour was shaded takes its
        // coordinates and levels from it.
        let prev = slot.get();
        let from_above =
            quads && y & 1 != 0 && (prev.x, prev.y, prev.generation) == (x, y, self.generation);
        // Each lane's coordinates (and 1/w for its colour), the levels,
        // weights and filters: when x is even (the usual case) lane pairs
        // share a quad, so the LOD and the level choice run once per quad
        // (4 lanes; in 8 lanes LLVM computes the 4 distinct values anyway,
        // and shuffles them between the steps).
        let wide = |v: &[u32; N / 2]| -> [u32; N] { std::array::from_fn(|l| v[l / 2]) };
        let widei = |v: &[i32; N / 2]| -> [i32; N] { std::array::from_fn(|l| v[l / 2]) };
        let (s, t, pw, d1, d2, wm, lin, uniform) = if from_above {
            let b = prev;
            (b.s, b.t, b.w, b.d1, b.d2, b.wm, b.lin, b.uniform)
        } else if quads {
            let (s, t, pw) = self.coord(p, oow, &fx, fy);
            let (ns, nt, nw);
            let (d1, d2, wm, lin) = if y & 1 == 0 {
                // The row below: all 8 lanes, for its own blocks.
                (ns, nt, nw) = self.coord(p, oow, &fx, fy + 1.0);
                self.levels(&self.lod_even(&s, &t, &ns, &nt))
            } else {
                (ns, nt, nw) = ([0.0; N], [0.0; N], [0.0; N]);
                let (ps, pt, _) = self.coord(p, oow, &fx, fy - 1.0);
                self.levels(&self.lod_even(&ps, &pt, &s, &t))
            };
            let uniform = same(&d1, &lin);
            let (d1, d2, wm, lin) = (widei(&d1), widei(&d2), wide(&wm), wide(&lin));
            if y & 1 == 0 {
                slot.set(Below {
                    x,
                    y: y + 1,
                    generation: self.generation,
                    s: ns,
                    t: nt,
                    w: nw,
                    d1,
                    d2,
                    wm,
                    lin,
                    uniform,
                });
            }
            (s, t, pw, d1, d2, wm, lin, uniform)
        } else {
            let (s, t, pw) = self.coord(p, oow, &fx, fy);
            let lambda = if self.need_lod {
                self.lod_odd(p, oow, x, y)
            } else {
                [0.0; N]
            };
            let (d1, d2, wm, lin) = self.levels(&lambda);
            let uniform = same(&d1, &lin);
            (s, t, pw, d1, d2, wm, lin, uniform)
        };
        // Every lane's coordinates are of moderate size (not NaN) at the
        // largest level, so at every level (|s·w| grows with w). The bits
        // of |v| order as the values do, and a NaN's are above all of them:
        // |v| < 2²¹ is bits(|v|) < bits(2²¹), one integer maximum of lanes.
        let mut top = 0u32;
        for l in 0..N {
            let a = (s[l] * self.wmax).to_bits() & 0x7fff_ffff;
            let b = (t[l] * self.hmax).to_bits() & 0x7fff_ffff;
            top = top.max(a.max(b));
        }
        let small = top < 2_097_152.0f32.to_bits();
        let t1 = self.filter(&s, &t, &d1, &lin, uniform, small);
        let two = wm.iter().fold(0, |a, &b| a | b) != 0;
        let mut tx = t1;
        if two {
            // d2 is uniform when d1 is (see `levels`).
            let t2 = self.filter(&s, &t, &d2, &lin, uniform, small);
            for l in 0..N {
                tx[l] = lerp_px(t1[l], t2[l], wm[l]);
            }
        }
        self.env(p, &pw, &fx, fy, &tx, out);
    }

    /// The level of detail of the 4 quads of a block at an even `x`
    /// (FINDINGS §6.3: from each quad's top-left pixel and that pixel's
    /// right and lower neighbours), from the coordinates of the quads'
    /// upper row (`s0`, `t0`) and lower row (`s1`, `t1`): the general
    /// path's per-quad evaluation at the same (x, y), so the same values.
    #[inline(always)]
    fn lod_even(&self, s0: &F, t0: &F, s1: &F, t1: &F) -> Q {
        let even = |v: &F| -> Q { std::array::from_fn(|j| v[2 * j]) };
        let odd = |v: &F| -> Q { std::array::from_fn(|j| v[2 * j + 1]) };
        self.lambda(
            &even(s0),
            &even(t0),
            &odd(s0),
            &odd(t0),
            &even(s1),
            &even(t1),
        )
    }

    /// The level of detail of each lane's quad at an odd `x` (lane l's
    /// quad starts at x + l rounded down to even).
    #[inline(always)]
    fn lod_odd(&self, p: &[Plane], oow: &Plane, x: i32, y: i32) -> F {
        let qy = (y & !1) as f32;
        let qx: F = std::array::from_fn(|l| ((x + l as i32) & !1) as f32);
        let qx1: F = std::array::from_fn(|l| qx[l] + 1.0);
        let (a, b, _) = self.coord(p, oow, &qx, qy);
        let (c, d, _) = self.coord(p, oow, &qx1, qy);
        let (e, f, _) = self.coord(p, oow, &qx, qy + 1.0);
        self.lambda(&a, &b, &c, &d, &e, &f)
    }

    /// λ (`Sampler::lambda`) from a quad's top-left (00), top-right (10)
    /// and bottom-left (01) coordinates, per lane.
    #[allow(clippy::needless_range_loop, clippy::too_many_arguments)]
    #[inline(always)]
    fn lambda<const M: usize>(
        &self,
        s00: &[f32; M],
        t00: &[f32; M],
        s10: &[f32; M],
        t10: &[f32; M],
        s01: &[f32; M],
        t01: &[f32; M],
    ) -> [f32; M] {
        let (sz0, sz1) = (self.size[0], self.size[1]);
        let (bias, lo, hi) = (self.bias, self.min_lod, self.max_lod);
        let mut lambda = [0.0f32; M];
        for l in 0..M {
            let dx0 = (s10[l] - s00[l]) * sz0;
            let dy0 = (s01[l] - s00[l]) * sz0;
            let dx1 = (t10[l] - t00[l]) * sz1;
            let dy1 = (t01[l] - t00[l]) * sz1;
            // `Sampler::lambda` sums from 0.0: 0 + a² is a² (a square is
            // never −0), so the first addition is left out.
            let rx = dx0 * dx0 + dx1 * dx1;
            let ry = dy0 * dy0 + dy1 * dy1;
            let v = 0.5 * fast_log2(rx.max(ry)) + bias;
            lambda[l] = min_c(max_c(v, lo), hi);
        }
        lambda
    }

    /// Levels, the mipmap weight and the filter of each lane (§3.8.8–9).
    ///
    /// The general path's choices (`Sampler::sample`) without its
    /// branches, by identities that hold for every λ (NaN and ±∞
    /// included), so the lanes stay vector code:
    /// - a magnified lane (λ ≤ c ≤ ½) picks the base level either way:
    ///   ⌈base + λ + ½⌉ − 1 ≤ base and ⌊base + λ⌋ ≤ base;
    /// - equation 3.23's `λ ≤ ½ → base` is the same: then ⌈base + λ + ½⌉ − 1
    ///   ≤ base, and max(·, base) makes it base;
    /// - at the top (base + λ ≥ q, q an integer) ⌊base + λ⌋ ≥ q, so d1 =
    ///   min(max(⌊base + λ⌋, base), q) and d2 = min(d1 + 1, q) are both q;
    /// - a magnified lane's d2 is never used: its weight is 0.
    #[allow(clippy::needless_range_loop, clippy::type_complexity)]
    #[inline(always)]
    fn levels<const M: usize>(
        &self,
        lambda: &[f32; M],
    ) -> ([i32; M], [i32; M], [u32; M], [u32; M]) {
        let mut a = [0.0f32; M];
        let mut b = [0.0f32; M];
        let mut w = [0u32; M];
        let (base, q) = (self.base, self.q);
        let (cs, mag_lin, min_lin) = (MAG_SWITCH, self.mag_lin, self.min_lin);
        match self.mip {
            Mip::None => {
                a = [base; M];
                b = [base; M];
            }
            Mip::Nearest => {
                for l in 0..M {
                    a[l] = min_c(max_c((base + lambda[l] + 0.5).ceil() - 1.0, base), q);
                }
                b = a;
            }
            Mip::Linear => {
                for l in 0..M {
                    let lm = lambda[l];
                    let lb = base + lm;
                    let d = max_c(lb.floor(), base);
                    a[l] = min_c(d, q);
                    b[l] = min_c(d + 1.0, q);
                    // Zero at the top and when magnified.
                    let keep = !((lb >= q) | (lm <= cs)) as u32;
                    w[l] = mip_weight8(lm - lm.floor()) & keep.wrapping_neg();
                }
            }
        }
        let mut d1 = [0i32; M];
        let mut d2 = [0i32; M];
        let mut lin = [0u32; M];
        for l in 0..M {
            // Selected levels are integers in [base, q] ⊂ [0, 15].
            d1[l] = small_int(a[l]);
            d2[l] = small_int(b[l]);
            let m = ((lambda[l] <= cs) as u32).wrapping_neg();
            lin[l] = (mag_lin & m) | (min_lin & !m);
        }
        (d1, d2, w, lin)
    }

    /// The (bi)linear or nearest texel of every lane at its level `d`
    /// (`Fetch::linear` / `Fetch::nearest`: a nearest texel is a bilinear
    /// one with equal corners and zero weights).
    #[allow(clippy::needless_range_loop)]
    #[inline(always)]
    fn filter(
        &self,
        s: &F,
        t: &F,
        d: &[i32; N],
        lin: &[u32; N],
        uniform: bool,
        small: bool,
    ) -> [u32; N] {
        // Usually every lane of a block reads the same level with the same
        // filter (`uniform`): then the sizes and wrap modes are constants
        // of the loops.
        if uniform {
            let k = d[0] as usize & (LEVELS - 1);
            return match (self.repeat, lin[0] != 0) {
                ([true, true], true) => self.filter_at::<true, true, true>(s, t, k, small),
                ([true, true], false) => self.filter_at::<true, true, false>(s, t, k, small),
                ([true, false], true) => self.filter_at::<true, false, true>(s, t, k, small),
                ([true, false], false) => self.filter_at::<true, false, false>(s, t, k, small),
                ([false, true], true) => self.filter_at::<false, true, true>(s, t, k, small),
                ([false, true], false) => self.filter_at::<false, true, false>(s, t, k, small),
                ([false, false], true) => self.filter_at::<false, false, true>(s, t, k, small),
                ([false, false], false) => self.filter_at::<false, false, false>(s, t, k, small),
            };
        }
        self.filter_mixed(s, t, d, lin)
    }

    /// [`Fast::filter`] for a block whose lanes differ in level or filter,
    /// one lane at a time.
    #[allow(clippy::needless_range_loop)]
    #[inline(never)]
    fn filter_mixed(&self, s: &F, t: &F, d: &[i32; N], lin: &[u32; N]) -> [u32; N] {
        let mut out = [0u32; N];
        for l in 0..N {
            let k = d[l] as usize & (LEVELS - 1);
            let lin = lin[l] != 0;
            let (i0, i1, ws) = axis(s[l], self.w[k], self.wf[k], self.repeat[0], lin);
            let (j0, j1, wt) = axis(t[l], self.h[k], self.hf[k], self.repeat[1], lin);
            let tx = self.texels[k];
            let w = self.w[k];
            let at = |i: i32, j: i32| u32::from_le_bytes(tx[(j * w + i) as usize]);
            let a = at(i0, j0);
            let b = at(i1, j0);
            let c = at(i0, j1);
            let e = at(i1, j1);
            out[l] = lerp_px(lerp_px(a, b, ws), lerp_px(c, e, ws), wt);
        }
        out
    }

    /// [`Fast::filter`] with every lane at level `k`, REPEAT along s
    /// (`RS`) and t (`RT`), linear filtering (`LIN`) or nearest (one
    /// texel: the bilinear blend of four equal texels with zero weights).
    #[allow(clippy::needless_range_loop)]
    #[inline(always)]
    fn filter_at<const RS: bool, const RT: bool, const LIN: bool>(
        &self,
        s: &F,
        t: &F,
        k: usize,
        small: bool,
    ) -> [u32; N] {
        let (w, wf, h, hf) = (self.w[k], self.wf[k], self.h[k], self.hf[k]);
        let tx = self.texels[k];
        let mut a0 = [0i32; N];
        let mut a1 = [0i32; N];
        let mut b0 = [0i32; N];
        let mut b1 = [0i32; N];
        let mut ws = [0u32; N];
        let mut wt = [0u32; N];
        // Coordinates of moderate size (not NaN) take the float floor.
        if small {
            for l in 0..N {
                (a0[l], a1[l], ws[l]) = axis_small(s[l], w, wf, RS, LIN);
                (b0[l], b1[l], wt[l]) = axis_small(t[l], h, hf, RT, LIN);
            }
        } else {
            for l in 0..N {
                (a0[l], a1[l], ws[l]) = axis(s[l], w, wf, RS, LIN);
                (b0[l], b1[l], wt[l]) = axis(t[l], h, hf, RT, LIN);
            }
        }
        // Texel indices: `axis` wraps or clamps every index into [0, n),
        // so j·w + i is below w·h, which `Fast::new` checked is at most
        // the level's texel count.
        let mut i00 = [0i32; N];
        let mut i10 = [0i32; N];
        let mut i01 = [0i32; N];
        let mut i11 = [0i32; N];
        // Row starts: REPEAT along s admits only power-of-two widths, whose
        // products are shifts.
        let lw = self.lw[k];
        let row = |j: i32| if RS { j << lw } else { j * w };
        for l in 0..N {
            i00[l] = row(b0[l]) + a0[l];
            i10[l] = row(b0[l]) + a1[l];
            i01[l] = row(b1[l]) + a0[l];
            i11[l] = row(b1[l]) + a1[l];
        }
        if !LIN {
            return self.gather(tx, &i00);
        }
        // Usually every lane's second texel of a row is the one after its
        // first in memory (not at the right edge: there REPEAT wraps to 0
        // and CLAMP_TO_EDGE repeats the last): then each row's two texels
        // are one 8-byte load, half the loads of four gathers.
        // And usually the second row is the one after the first (not at
        // the bottom edge): then both rows' loads share one extraction of
        // each lane's index.
        let mut apart = 0u32;
        let mut below = 0u32;
        for l in 0..N {
            apart |= (a1[l] ^ a0[l].wrapping_add(1)) as u32;
            below |= (b1[l] ^ b0[l].wrapping_add(1)) as u32;
        }
        let (ta, tb, tc, te) = if apart | below == 0 {
            self.quads(tx, &i00, w as usize)
        } else if apart == 0 {
            let (ta, tb) = self.pairs(tx, &i00);
            let (tc, te) = self.pairs(tx, &i01);
            (ta, tb, tc, te)
        } else {
            let ta = self.gather(tx, &i00);
            let tb = self.gather(tx, &i10);
            let tc = self.gather(tx, &i01);
            let te = self.gather(tx, &i11);
            (ta, tb, tc, te)
        };
        let mut out = [0u32; N];
        for l in 0..N {
            out[l] = lerp_px(
                lerp_px(ta[l], tb[l], ws[l]),
                lerp_px(tc[l], te[l], ws[l]),
                wt[l],
            );
        }
        out
    }

    /// The texels of a level at 8 indices, each in [0, w·h) of the level
    /// (see `texel`).
    #[inline(always)]
    fn gather(&self, t: &[[u8; 4]], idx: &[i32; N]) -> [u32; N] {
        #[cfg(target_arch = "x86_64")]
        if self.avx2 {
            // SAFETY: the CPU has AVX2 (`has_avx2`), and every index is
            // in bounds of `t` (the callers' indices, as for `texel`).
            return unsafe { gather_avx2(t, idx) };
        }
        std::array::from_fn(|l| texel(t, idx[l] as u32 as usize))
    }

    /// [`pairs`], by vector loads and shuffles when the CPU has AVX2.
    #[inline(always)]
    fn pairs(&self, t: &[[u8; 4]], idx: &[i32; N]) -> ([u32; N], [u32; N]) {
        #[cfg(target_arch = "x86_64")]
        if self.avx2 {
            // SAFETY: the CPU has AVX2 (`has_avx2`), and every index and
            // its successor are in bounds of `t` (the caller's indices,
            // as for `pairs`).
            return unsafe { pairs_avx2(t, idx) };
        }
        pairs(t, idx)
    }

    /// [`pairs`] at `idx` and at `idx + w` (the next row), by vector loads
    /// and shuffles when the CPU has AVX2.
    #[inline(always)]
    fn quads(&self, t: &[[u8; 4]], idx: &[i32; N], w: usize) -> Quad {
        #[cfg(target_arch = "x86_64")]
        if self.avx2 {
            // SAFETY: the CPU has AVX2 (`has_avx2`), and every index, its
            // successor and the two in the next row are in bounds of `t`
            // (the caller's indices, as for `quads`).
            return unsafe { quads_avx2(t, idx, w) };
        }
        quads(t, idx, w)
    }

    /// The texture environment (`TexEnv::apply` for one stage) and the
    /// conversion of the fragment colour (`fragment_color` without colour
    /// sum or fog).
    #[allow(clippy::needless_range_loop)]
    #[inline(always)]
    fn env(&self, p: &[Plane], pw: &F, fx: &F, fy: f32, t: &[u32; N], out: &mut [[u8; 4]; N]) {
        let p = &p[..4];
        let mut cf = [[0.0f32; N]; 4];
        for k in 0..4 {
            if self.flat {
                cf[k] = [p[k].a0; N];
            } else {
                let v = eval8(p[k], fx, fy);
                for l in 0..N {
                    cf[k][l] = v[l] * pw[l];
                }
            }
        }
        // Channel k of the texel (only the channels the environment uses
        // are converted).
        let ct = |k: usize| -> F {
            std::array::from_fn(|l| ((t[l] >> (8 * k)) & 0xff) as i32 as f32 * (1.0 / 255.0))
        };
        let base = if self.base_format == BaseFormat::Depth {
            BaseFormat::Luminance
        } else {
            self.base_format
        };
        let has_color = base != BaseFormat::Alpha;
        let has_alpha = !matches!(base, BaseFormat::Luminance | BaseFormat::Rgb);
        // Whether the texture supplies channel k (colour or alpha).
        let from_tex = |k: usize| if k < 3 { has_color } else { has_alpha };
        // Channel-outer loops with the format tests outside them: every
        // channel is one plain 8-lane loop (lane-outer loops with the tests
        // inside vectorized across channels, with blends).
        let mut c = cf;
        match self.mode {
            EnvMode::Modulate => {
                for k in 0..4 {
                    if from_tex(k) {
                        let tk = ct(k);
                        for l in 0..N {
                            c[k][l] = tk[l] * cf[k][l];
                        }
                    }
                }
            }
            EnvMode::Replace => {
                for k in 0..4 {
                    if from_tex(k) {
                        c[k] = ct(k);
                    }
                }
            }
            _ => match self.base_format {
                // DECAL (table 3.22; other formats pass the fragment on).
                BaseFormat::Rgb => {
                    for k in 0..3 {
                        c[k] = ct(k);
                    }
                }
                BaseFormat::Rgba => {
                    let at = ct(3);
                    for k in 0..3 {
                        let tk = ct(k);
                        for l in 0..N {
                            c[k][l] = tk[l] * at[l] + cf[k][l] * (1.0 - at[l]);
                        }
                    }
                }
                _ => {}
            },
        }
        let mut u = [0u32; N];
        for l in 0..N {
            u[l] = unorm8_v(c[0][l])
                | unorm8_v(c[1][l]) << 8
                | unorm8_v(c[2][l]) << 16
                | unorm8_v(c[3][l]) << 24;
        }
        for l in 0..N {
            out[l] = u[l].to_le_bytes();
        }
    }
}

/// Eight lanes of f32.
type F = [f32; N];

/// One f32 per 2×2 quad of a block at an even x.
type Q = [f32; N / 2];

/// Whether every lane has the same level and filter.
#[allow(clippy::needless_range_loop)]
#[inline(always)]
fn same<const M: usize>(d: &[i32; M], lin: &[u32; M]) -> bool {
    let mut diff = 0;
    for l in 0..M {
        diff |= (d[l] ^ d[0]) as u32 | (lin[l] ^ lin[0]);
    }
    diff == 0
}

/// `Plane::eval` of M pixels of row `fy` at `fx`.
#[allow(clippy::needless_range_loop)]
#[inline(always)]
fn eval8<const M: usize>(pl: Plane, fx: &[f32; M], fy: f32) -> [f32; M] {
    let mut o = [0.0f32; M];
    for l in 0..M {
        o[l] = pl.eval(fx[l], fy);
    }
    o
}

/// Texel `i` of a level, as packed RGBA.
#[inline(always)]
fn texel(t: &[[u8; 4]], i: usize) -> u32 {
    debug_assert!(i < t.len());
    // SAFETY: every caller's index is j·w + i with i in [0, w) and j in
    // [0, h) (wrapped or clamped by `axis`/`axis_small`), and `Fast::new`
    // admits a level only if it holds at least w·h texels.
    u32::from_le_bytes(unsafe { *t.get_unchecked(i) })
}

/// Texels `idx[l]` and `idx[l] + 1` of a level for every lane, each
/// index with its successor in the same row (`filter_at` checked
/// `i1 = i0 + 1`, so idx + 1 = j·w + i0 + 1 is below w·h).
#[allow(clippy::needless_range_loop)]
#[inline(always)]
fn pairs(t: &[[u8; 4]], idx: &[i32; N]) -> ([u32; N], [u32; N]) {
    let mut v = [0u64; N];
    for l in 0..N {
        v[l] = texel_pair(t, idx[l] as u32 as usize);
    }
    (
        std::array::from_fn(|l| v[l] as u32),
        std::array::from_fn(|l| (v[l] >> 32) as u32),
    )
}

/// The four texels of each lane's bilinear footprint: texels `idx[l]`,
/// `idx[l] + 1` and the two below them, `w` further.
type Quad = ([u32; N], [u32; N], [u32; N], [u32; N]);

/// [`pairs`] at `idx` and `idx + w`, each index and the one below it with
/// their successors in the same row (`filter_at` checked i1 = i0 + 1 and
/// j1 = j0 + 1, so idx + w + 1 = j1·w + i1 is below w·h).
#[inline(always)]
fn quads(t: &[[u8; 4]], idx: &[i32; N], w: usize) -> Quad {
    let (ta, tb) = pairs(t, idx);
    let (tc, te) = pairs(&t[w.min(t.len())..], idx);
    (ta, tb, tc, te)
}

/// Texels `i` and `i + 1` of a level as one little-endian u64 (texel `i`
/// in the low half, as `texel` packs it).
#[inline(always)]
fn texel_pair(t: &[[u8; 4]], i: usize) -> u64 {
    debug_assert!(i + 1 < t.len());
    // SAFETY: the caller's i + 1 is below w·h (see `pairs`), which
    // `Fast::new` checked is at most `t.len()`: the 8 bytes from texel i
    // are inside `t` ([u8; 4] has alignment 1, the read is unaligned).
    let b = unsafe { (t.as_ptr().add(i) as *const [u8; 8]).read_unaligned() };
    u64::from_le_bytes(b)
}

/// Whether the CPU has AVX2 (the detection is cached by std).
fn has_avx2() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        std::arch::is_x86_feature_detected!("avx2")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

/// `texel` of 8 indices by one AVX2 gather. Inlined into the tile loop
/// compiled with AVX2 (`run_tile_fma`); the portable loop calls it only
/// on a CPU that has AVX2.
///
/// # Safety
/// The CPU has AVX2 and every index is in `0..t.len()`.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
#[inline]
unsafe fn gather_avx2(t: &[[u8; 4]], idx: &[i32; N]) -> [u32; N] {
    use std::arch::x86_64::{__m256i, _mm256_i32gather_epi32, _mm256_loadu_si256};
    debug_assert!(idx.iter().all(|&i| (i as u32 as usize) < t.len()));
    // SAFETY: `idx` is 32 bytes (unaligned load); the gather reads the
    // 4-byte texels at t + 4·idx[l], each in bounds (the caller's
    // contract); __m256i and [u32; 8] have the same size.
    unsafe {
        let vi = _mm256_loadu_si256(idx.as_ptr() as *const __m256i);
        let v = _mm256_i32gather_epi32::<4>(t.as_ptr() as *const i32, vi);
        std::mem::transmute::<__m256i, [u32; N]>(v)
    }
}

/// [`pairs`] with AVX2: two lanes' 8-byte pairs per 128-bit load pair,
/// then one shuffle picks the first texels and one the second ones (LLVM
/// otherwise splits the u64s in general registers).
///
/// # Safety
/// The CPU has AVX2 and every `idx[l] + 1` is in `0..t.len()`.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
#[inline]
unsafe fn pairs_avx2(t: &[[u8; 4]], idx: &[i32; N]) -> ([u32; N], [u32; N]) {
    use std::arch::x86_64::*;
    debug_assert!(idx.iter().all(|&i| (i as u32 as usize) + 1 < t.len()));
    let p = t.as_ptr();
    // SAFETY: every load reads the 8 bytes of texels idx[l] and
    // idx[l] + 1, in bounds (the caller's contract; unaligned loads);
    // __m256i and [u32; 8] have the same size.
    unsafe {
        let ld = |l: usize| _mm_loadl_epi64(p.add(idx[l] as u32 as usize) as *const __m128i);
        let two = |l: usize| _mm_unpacklo_epi64(ld(l), ld(l + 1));
        // 128-bit halves: lanes 0, 1 | 4, 5 and 2, 3 | 6, 7, so that the
        // in-half shuffles below leave the lanes in order.
        let lo = _mm256_castsi128_si256(two(0));
        let v0 = _mm256_inserti128_si256::<1>(lo, two(4));
        let lo = _mm256_castsi128_si256(two(2));
        let v1 = _mm256_inserti128_si256::<1>(lo, two(6));
        let (f0, f1) = (_mm256_castsi256_ps(v0), _mm256_castsi256_ps(v1));
        let a = _mm256_castps_si256(_mm256_shuffle_ps::<0x88>(f0, f1));
        let b = _mm256_castps_si256(_mm256_shuffle_ps::<0xdd>(f0, f1));
        (
            std::mem::transmute::<__m256i, [u32; N]>(a),
            std::mem::transmute::<__m256i, [u32; N]>(b),
        )
    }
}

/// [`quads`] with AVX2: [`pairs_avx2`] from the row and from the row
/// below, one index extraction per lane for both.
///
/// # Safety
/// The CPU has AVX2 and every `idx[l] + w + 1` is in `0..t.len()`.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
#[inline]
unsafe fn quads_avx2(t: &[[u8; 4]], idx: &[i32; N], w: usize) -> Quad {
    debug_assert!(idx.iter().all(|&i| (i as u32 as usize) + w + 1 < t.len()));
    // SAFETY: the texels from t + w are the level's from row j + 1 on, to
    // its end: every idx[l] + 1 is in bounds of them (the contract).
    unsafe {
        let below = std::slice::from_raw_parts(t.as_ptr().add(w), t.len() - w);
        let (ta, tb) = pairs_avx2(t, idx);
        let (tc, te) = pairs_avx2(below, idx);
        (ta, tb, tc, te)
    }
}

/// `fast_log2` of sample.rs without branches.
#[inline(always)]
fn fast_log2(x: f32) -> f32 {
    let bits = x.to_bits();
    let e = ((bits >> 23) & 0xff) as i32 - 127;
    let m = f32::from_bits((bits & 0x007f_ffff) | 0x3f80_0000);
    let v = e as f32 + (m - 1.0);
    let v = sel(x == f32::INFINITY, 1000.0, v);
    // x ≤ 0 or NaN.
    sel(x > 0.0, v, -1000.0)
}

/// `if c { a } else { b }` as bit operations: LLVM turns a plain `if`
/// between computed values into a branch, which keeps lane loops scalar.
#[inline(always)]
fn sel(c: bool, a: f32, b: f32) -> f32 {
    f32::from_bits(sel_u(c, a.to_bits(), b.to_bits()))
}

/// `x.max(c)` for a `c` that is not NaN (a NaN `x` gives `c`, as
/// `f32::max` does): one `maxps`, where `f32::max` of a runtime `c` adds
/// a NaN test and a blend. Of two zeros it returns `c`, whose sign no
/// caller's result depends on (λ and the level numbers only feed
/// comparisons, floors and integer conversions, which treat −0 as +0).
#[inline(always)]
fn max_c(x: f32, c: f32) -> f32 {
    if x > c {
        x
    } else {
        c
    }
}

/// `x.min(c)` for a `c` that is not NaN (see [`max_c`]).
#[inline(always)]
fn min_c(x: f32, c: f32) -> f32 {
    if x < c {
        x
    } else {
        c
    }
}

/// [`sel`] of integers.
#[inline(always)]
fn sel_u(c: bool, a: u32, b: u32) -> u32 {
    let m = (c as u32).wrapping_neg();
    (a & m) | (b & !m)
}

/// `weight8` of sample.rs: rne(f·256) clamped to [0, 256] (NaN → 0);
/// clamping first is the same (the bounds are integers), and adding 2²³
/// rounds to the nearest integer, ties to even, into the low mantissa bits.
#[allow(clippy::manual_clamp)]
#[inline(always)]
fn weight8(f: f32) -> u32 {
    ((f * 256.0).max(0.0).min(256.0) + 8_388_608.0).to_bits() - 0x4B00_0000
}

/// `mip_weight8` of sample.rs: frac(λ)·256 truncated (llvmpipe's 8-bit
/// path converts the level weight with `fptosi`), clamped to [0, 256];
/// a NaN becomes 0 (the caller masks such lanes anyway). Truncation of
/// the clamped value is its floor: `weight8`'s round to nearest, less one
/// where that rounded up (plain lane code, no saturating conversion).
#[allow(clippy::manual_clamp)]
#[inline(always)]
fn mip_weight8(f: f32) -> u32 {
    let x = (f * 256.0).max(0.0).min(256.0);
    let r = (x + 8_388_608.0).to_bits() - 0x4B00_0000;
    r - ((r as i32 as f32) > x) as u32
}

/// An integer-valued `v` with |v| < 2²² as an i32 (without the saturating
/// conversion, which does not vectorize).
#[inline(always)]
fn small_int(v: f32) -> i32 {
    (v + 12_582_912.0).to_bits() as i32 - 0x4B40_0000
}

/// `floor_i` of sample.rs (release arithmetic: the saturated minimum
/// minus one wraps).
#[inline(always)]
fn floor_i(x: f32) -> i32 {
    let t = x as i32;
    if (t as f32) > x {
        t.wrapping_sub(1)
    } else {
        t
    }
}

/// The two texel indices and the weight of the second along one axis of
/// `n` texels (`Fetch::linear_index`, or `Fetch::nearest_index` with both
/// indices equal and weight 0 when `!lin`), for REPEAT (`n` a power of
/// two) or CLAMP_TO_EDGE.
#[inline(always)]
fn axis(s: f32, n: i32, nf: f32, repeat: bool, lin: bool) -> (i32, i32, u32) {
    let s = if repeat { s } else { s.clamp(0.0, 1.0) };
    let u = s * nf;
    let ul = u - 0.5;
    let ul = if repeat {
        ul
    } else {
        ul.clamp(0.0, (n - 1) as f32)
    };
    let u = if lin { ul } else { u };
    let i0 = floor_i(u);
    let w = if lin { weight8(u - i0 as f32) } else { 0 };
    let i1 = if lin { i0.wrapping_add(1) } else { i0 };
    let wrap = |i: i32| {
        if repeat {
            i & (n - 1)
        } else {
            i.clamp(0, n - 1)
        }
    };
    (wrap(i0), wrap(i1), w)
}

/// [`axis`] for coordinates with |s·n| < 2²¹ (so the floor is a small
/// integer and `floor_i` is the float floor).
#[inline(always)]
fn axis_small(s: f32, n: i32, nf: f32, repeat: bool, lin: bool) -> (i32, i32, u32) {
    let s = if repeat { s } else { s.clamp(0.0, 1.0) };
    let u = s * nf;
    let ul = u - 0.5;
    // The clamps are `f32::clamp` and `Ord::clamp` without their
    // `min <= max` assertions (n ≥ 1), whose panic branches kept the
    // CLAMP_TO_EDGE lane loops scalar.
    let ul = if repeat {
        ul
    } else {
        let hi = (n - 1) as f32;
        let ul = if ul < 0.0 { 0.0 } else { ul };
        if ul > hi {
            hi
        } else {
            ul
        }
    };
    let u = if lin { ul } else { u };
    let f = u.floor();
    let i0 = small_int(f);
    let w = if lin { weight8(u - f) } else { 0 };
    let i1 = if lin { i0 + 1 } else { i0 };
    let wrap = |i: i32| {
        if repeat {
            i & (n - 1)
        } else {
            i.max(0).min(n - 1)
        }
    };
    (wrap(i0), wrap(i1), w)
}

/// `lerp8` of sample.rs on the four channels of a packed texel at once:
/// each channel's `a·(256 − w) + b·w + 128` is at most 65 408, so two
/// channels share a 32-bit word without carries.
#[inline(always)]
fn lerp_px(a: u32, b: u32, w: u32) -> u32 {
    let iw = 256 - w;
    let lo = (((a & 0x00ff_00ff) * iw + (b & 0x00ff_00ff) * w + 0x0080_0080) >> 8) & 0x00ff_00ff;
    let hi =
        (((a >> 8) & 0x00ff_00ff) * iw + ((b >> 8) & 0x00ff_00ff) * w + 0x0080_0080) & 0xff00_ff00;
    lo | hi
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The next value of the tests' linear congruential generator.
    fn lcg(r: &mut u32) -> u32 {
        *r = r.wrapping_mul(1664525).wrapping_add(1013904223);
        *r
    }

    /// `n` texels of scattered bytes.
    fn texels(n: u32) -> Vec<[u8; 4]> {
        (0..n).map(|i| (i * 2_654_435_761).to_le_bytes()).collect()
    }

    #[test]
    fn packed_lerp_is_lerp8_per_channel() {
        let lerp8 = |a: u32, b: u32, w: u32| (a * (256 - w) + b * w + 128) >> 8;
        let mut r = 12345u32;
        for _ in 0..20000 {
            let a = lcg(&mut r);
            let b = lcg(&mut r);
            let w = (r >> 7) % 257;
            let got = lerp_px(a, b, w);
            for k in 0..4 {
                let (x, y) = ((a >> (8 * k)) & 0xff, (b >> (8 * k)) & 0xff);
                assert_eq!((got >> (8 * k)) & 0xff, lerp8(x, y, w), "{a:x} {b:x} {w}");
            }
        }
        assert_eq!(lerp_px(0xffff_ffff, 0xffff_ffff, 0), 0xffff_ffff);
        assert_eq!(lerp_px(0, 0xffff_ffff, 256), 0xffff_ffff);
    }

    #[test]
    fn texel_pair_is_two_texels() {
        let t = texels(64);
        let idx: [i32; N] = [0, 5, 17, 62, 31, 1, 40, 8];
        let (a, b) = pairs(&t, &idx);
        for l in 0..N {
            let i = idx[l] as usize;
            assert_eq!((a[l], b[l]), (texel(&t, i), texel(&t, i + 1)));
        }
    }

    #[cfg(target_arch = "x86_64")]
    #[test]
    fn avx2_pairs_are_pairs() {
        if !has_avx2() {
            return;
        }
        let t = texels(1000);
        let mut r = 4321u32;
        for _ in 0..1000 {
            let idx: [i32; N] =
                std::array::from_fn(|_| ((lcg(&mut r) >> 8) % (t.len() as u32 - 1)) as i32);
            // SAFETY: the CPU has AVX2 (checked above); indices + 1 < t.len().
            let got = unsafe { pairs_avx2(&t, &idx) };
            assert_eq!(got, pairs(&t, &idx));
        }
    }

    #[test]
    fn quads_are_two_rows_of_pairs() {
        let t = texels(1000);
        let mut r = 99u32;
        for _ in 0..1000 {
            let w = 1 + (lcg(&mut r) >> 8) as usize % 40;
            let idx: [i32; N] =
                std::array::from_fn(|_| ((lcg(&mut r) >> 8) % (t.len() - w - 1) as u32) as i32);
            let (a, b, c, e) = quads(&t, &idx, w);
            for l in 0..N {
                let i = idx[l] as usize;
                let want = [i, i + 1, i + w, i + w + 1].map(|i| texel(&t, i));
                assert_eq!([a[l], b[l], c[l], e[l]], want);
            }
            #[cfg(target_arch = "x86_64")]
            if has_avx2() {
                // SAFETY: the CPU has AVX2; idx + w + 1 < t.len().
                assert_eq!(unsafe { quads_avx2(&t, &idx, w) }, (a, b, c, e));
            }
        }
    }

    #[cfg(target_arch = "x86_64")]
    #[test]
    fn avx2_gather_is_texel() {
        if !has_avx2() {
            return;
        }
        let t = texels(1000);
        let mut r = 777u32;
        for _ in 0..1000 {
            let idx: [i32; N] =
                std::array::from_fn(|_| ((lcg(&mut r) >> 8) % t.len() as u32) as i32);
            // SAFETY: the CPU has AVX2 (checked above); indices < t.len().
            let got = unsafe { gather_avx2(&t, &idx) };
            let want: [u32; N] = std::array::from_fn(|l| texel(&t, idx[l] as usize));
            assert_eq!(got, want);
        }
    }

    #[test]
    fn branchless_helpers_match_the_sampler() {
        use crate::texture::sample::fast_log2 as log2;
        for x in [
            0.0f32,
            -0.0,
            -1.0,
            1.0,
            3.0,
            1.5625,
            1e-40,
            f32::MIN_POSITIVE,
            f32::MAX,
            f32::INFINITY,
            f32::NEG_INFINITY,
            f32::NAN,
        ] {
            assert_eq!(fast_log2(x).to_bits(), log2(x).to_bits(), "{x}");
        }
        for f in [0.0f32, 0.5 / 256.0, 1.5 / 256.0, 0.999, -0.1, 1.2, f32::NAN] {
            let want = crate::math::rne(f * 256.0).clamp(0.0, 256.0) as u32;
            assert_eq!(weight8(f), want, "{f}");
        }
        for k in 0..=300_000 {
            let f = k as f32 / 262_144.0 - 0.1;
            let want = crate::math::rne(f * 256.0).clamp(0.0, 256.0) as u32;
            assert_eq!(weight8(f), want, "{f}");
        }
        // The mipmap weight truncates (sample.rs `mip_weight8`).
        for k in 0..=300_000 {
            let f = k as f32 / 262_144.0 - 0.1;
            let want = ((f * 256.0) as u32).min(256);
            assert_eq!(mip_weight8(f), want, "{f}");
        }
        assert_eq!(mip_weight8(f32::NAN), 0);
        for v in [0.0f32, -0.0, 1.0, -1.0, 15.0, 4_194_303.0, -4_194_303.0] {
            assert_eq!(small_int(v), v as i32, "{v}");
        }
    }
}
