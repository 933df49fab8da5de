//! The fast fill kernel for the commonest triangle state: untextured, no
//! fog, alpha test, logic op, colour sum, polygon stipple or occlusion
//! query — the depth test (any function, with or without the write), the
//! stencil test, linear blending and the colour mask. Each depth function
//! gets its own instantiation, and a block of 8 pixels is tested, shaded,
//! blended and written with whole-block selects, so the loops become vector
//! code (the stencil test runs per fragment). Textured triangles the 8-lane
//! textured kernel handles (textured/fast.rs) run through the same loop
//! with that kernel as their shading. The arithmetic is the generic path's
//! (`raster_tri` in mod.rs), so images are bit-identical whichever runs
//! (tests/invariance.rs, tests/textured_fast.rs).

use super::fragment::{mul8, Blend, BlendEq, FragState};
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

/// Whether the kernel's per-fragment operations (depth test, colour mask)
/// are all that `st` needs after shading (textured triangles then shade
/// with the textured kernel, textured/fast.rs).
#[inline]
pub(super) fn fits_ops(st: &FragState) -> bool {
    st.fog.is_none()
        && st.alpha_test.is_none()
        && st.logic_op.is_none()
        && st.blend.is_none_or(|b| LinearBlend::new(&b).is_some())
        && !st.varyings.color_sum
        && st.stipple.is_none()
        // An occlusion query counts in the generic path's write_color.
        && st.samples.is_none()
}

/// Rasterizes `t` within `r` (already clipped to the tile). `flat` is the
/// converted colour of a flat-shaded triangle.
#[inline(always)]
pub(super) fn raster_tri(
    t: &Tri,
    p: &[Plane],
    st: &FragState,
    tile: &mut Tile,
    r: Rect,
    flat: Option<[u8; 4]>,
) {
    let flat = flat.map(u32::from_le_bytes);
    by_depth_func(t, st, tile, r, Plain { t, p, flat })
}

/// The colours of a block of 8 pixels from `x` in row `fy` (`fx`: the
/// pixels' x as floats). A trait with always-inlined methods rather than
/// a closure, so that the shading is compiled with the tile loop's target
/// features.
pub(super) trait Shade: Copy {
    fn shade(&self, x: i32, fy: f32, fx: &[f32; BLOCK]) -> [u32; BLOCK];
}

/// Untextured: the flat colour or the smooth one.
#[derive(Clone, Copy)]
struct Plain<'a> {
    t: &'a Tri,
    p: &'a [Plane],
    flat: Option<u32>,
}

impl Shade for Plain<'_> {
    #[inline(always)]
    fn shade(&self, _: i32, fy: f32, fx: &[f32; BLOCK]) -> [u32; BLOCK] {
        match self.flat {
            Some(c) => [c; BLOCK],
            None => smooth(self.t, self.p, fx, fy),
        }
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
    fn shade(&self, x: i32, fy: f32, _: &[f32; BLOCK]) -> [u32; BLOCK] {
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
    by_depth_func(t, st, tile, r, Textured { t, p, tex })
}

/// [`run`] instantiated for the depth function.
#[inline(always)]
fn by_depth_func(t: &Tri, st: &FragState, tile: &mut Tile, r: Rect, shade: impl Shade) {
    if !st.depth_test {
        return run(t, st, tile, r, shade, false, |_, _| true);
    }
    let w = st.depth_write;
    match st.depth_func {
        CompareFunc::Never => {}
        CompareFunc::Less => run(t, st, tile, r, shade, w, |z, d| z < d),
        CompareFunc::Equal => run(t, st, tile, r, shade, w, |z, d| z == d),
        CompareFunc::Lequal => run(t, st, tile, r, shade, w, |z, d| z <= d),
        CompareFunc::Greater => run(t, st, tile, r, shade, w, |z, d| z > d),
        CompareFunc::Notequal => run(t, st, tile, r, shade, w, |z, d| z != d),
        CompareFunc::Gequal => run(t, st, tile, r, shade, w, |z, d| z >= d),
        CompareFunc::Always => run(t, st, tile, r, shade, w, |_, _| true),
    }
}

// Lane loops index several per-lane arrays at once.
#[allow(clippy::needless_range_loop, clippy::too_many_arguments)]
#[inline(always)]
fn run(
    t: &Tri,
    st: &FragState,
    tile: &mut Tile,
    r: Rect,
    shade: impl Shade,
    write_z: bool,
    test: impl Fn(u32, u32) -> bool + Copy,
) {
    let [e0, e1, e2] = t.edges;
    let (tx0, ty0, tw) = (tile.x0, tile.y0, tile.w);
    let Tile {
        color,
        depth,
        stencil,
        ..
    } = tile;
    let depth_on = st.depth_test;
    let cmask = st.color_mask;
    let lanes: [f32; BLOCK] = std::array::from_fn(|l| l as f32);
    // The edge functions' per-lane offsets (no 64-bit multiply per pixel).
    let o0: [i64; BLOCK] = std::array::from_fn(|l| e0.a * l as i64);
    let o1: [i64; BLOCK] = std::array::from_fn(|l| e1.a * l as i64);
    let o2: [i64; BLOCK] = std::array::from_fn(|l| e2.a * l as i64);
    let blend = st.blend.as_ref().and_then(LinearBlend::new);
    let step = BLOCK as i64;
    for y in r.y0..r.y1 {
        let mut v0 = e0.eval(r.x0, y);
        let mut v1 = e1.eval(r.x0, y);
        let mut v2 = e2.eval(r.x0, y);
        let fy = y as f32;
        let row = ((y - ty0) * tw - tx0) as isize;
        let mut x = r.x0;
        while x < r.x1 {
            let n = ((r.x1 - x) as usize).min(BLOCK);
            // Lane masks are all-ones or zero, so every step is a select.
            let mut m = [0u32; BLOCK];
            for l in 0..BLOCK {
                let s = (v0 + o0[l]) | (v1 + o1[l]) | (v2 + o2[l]);
                m[l] = (((!s as u64) >> 63) as u32).wrapping_neg() & LANES_BELOW[n][l];
            }
            v0 += e0.a * step;
            v1 += e1.a * step;
            v2 += e2.a * step;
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
                tail(t, st, bufs, i0, bx, fy, &m, shade, write_z, test);
                continue;
            }
            let mut fx = [0.0f32; BLOCK];
            for l in 0..BLOCK {
                fx[l] = bx as f32 + lanes[l];
            }
            if st.stencil.is_some() {
                // The stencil test and its operations with the depth
                // result (§4.1.5–4.1.6), one fragment at a time as the
                // generic path runs them.
                for l in 0..BLOCK {
                    if m[l] != 0 {
                        let z = unorm24_v(t.z.eval(fx[l], fy));
                        if !st.depth_pass(depth, stencil, i0 + l, z) {
                            m[l] = 0;
                        }
                    }
                }
                if !any(&m) {
                    continue;
                }
            } else if depth_on {
                let mut z = [0u32; BLOCK];
                for l in 0..BLOCK {
                    z[l] = unorm24_v(t.z.eval(fx[l], fy));
                }
                let d: &mut [u32; BLOCK] = (&mut depth[i0..i0 + BLOCK]).try_into().unwrap();
                for l in 0..BLOCK {
                    m[l] &= (test(z[l], d[l]) as u32).wrapping_neg();
                }
                if write_z {
                    for l in 0..BLOCK {
                        d[l] = (z[l] & m[l]) | (d[l] & !m[l]);
                    }
                }
                if !any(&m) {
                    continue;
                }
            }
            let c = shade.shade(bx, fy, &fx);
            let cb: &mut [u32; BLOCK] = (&mut color[i0..i0 + BLOCK]).try_into().unwrap();
            let c = match &blend {
                Some(b) => b.apply(&c, cb),
                None => c,
            };
            for l in 0..BLOCK {
                let w = m[l] & cmask;
                cb[l] = (c[l] & w) | (cb[l] & !w);
            }
        }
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

/// The smooth colour of 8 lanes: each plane divided by 1/w, then unorm8.
#[allow(clippy::needless_range_loop)]
#[inline(always)]
fn smooth(t: &Tri, p: &[Plane], fx: &[f32; BLOCK], fy: f32) -> [u32; BLOCK] {
    let mut c = [0u32; BLOCK];
    for l in 0..BLOCK {
        let w = 1.0f32 / t.oow.eval(fx[l], fy);
        let r = unorm8_v(p[0].eval(fx[l], fy) * w);
        let g = unorm8_v(p[1].eval(fx[l], fy) * w);
        let b = unorm8_v(p[2].eval(fx[l], fy) * w);
        let a = unorm8_v(p[3].eval(fx[l], fy) * w);
        c[l] = r | (g << 8) | (b << 16) | (a << 24);
    }
    c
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
    write_z: bool,
    test: impl Fn(u32, u32) -> bool,
) {
    let fxs: [f32; BLOCK] = std::array::from_fn(|l| (x + l as i32) as f32);
    let cs = shade.shade(x, fy, &fxs);
    for (l, &inl) in inside.iter().enumerate() {
        if inl == 0 {
            continue;
        }
        let i = i0 + l;
        let fx = (x + l as i32) as f32;
        if st.stencil.is_some() {
            let z = unorm24_v(t.z.eval(fx, fy));
            if !st.depth_pass(depth, stencil, i, z) {
                continue;
            }
        } else if st.depth_test {
            let z = unorm24_v(t.z.eval(fx, fy));
            if !test(z, depth[i]) {
                continue;
            }
            if write_z {
                depth[i] = z;
            }
        }
        let c = match st.blend.as_ref().and_then(LinearBlend::new) {
            Some(b) => b.apply(&[cs[l]; BLOCK], &[color[i]; BLOCK])[0],
            None => cs[l],
        };
        color[i] = (c & st.color_mask) | (color[i] & !st.color_mask);
    }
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
