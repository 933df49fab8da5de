//! The float filtering path of llvmpipe's sampler, for the wrap modes it
//! does not filter in 8 bits.
//!
//! llvmpipe (Mesa 22.3, `lp_build_sample_soa_code`) filters a colour
//! texture in 8-bit fixed point (the AoS path, which `sample.rs` copies)
//! only when every wrap mode of the image's dimensions is "simple"
//! (`lp_is_simple_wrap_mode`: GL_REPEAT or GL_CLAMP_TO_EDGE); with
//! GL_CLAMP, GL_CLAMP_TO_BORDER or GL_MIRRORED_REPEAT on any used axis the
//! whole texture goes through its SoA path, in float: texels k as
//! `k·(1/255)`, the per-axis coordinate arithmetic of
//! `lp_build_sample_wrap_linear` / `_nearest`, weights `frac(u)` in float,
//! lerps `a + w·(b − a)` as one fused multiply-add (`lp_build_lerp` →
//! `llvm.fmuladd`), along s first, then t, then r, then between the two
//! mipmap levels with `frac(λ)`; the result reaches the texture function
//! unrounded. Cube maps never take it (llvmpipe forces their wraps to
//! CLAMP_TO_EDGE, as `sample.rs` does). GL 1.5 §3.8.7 (wrap modes), §3.8.8 (equations
//! 3.19–3.22 and the border), §3.8.9 (equations 3.23–3.25).
//!
//! Measured against live Mesa by `c-examples/tex_wrap_filters.c`
//! (`harness/tests/tex_float.rs` requires every pixel to be equal).

use super::object::{Params, TexImage, TexObject, TexTarget, Texels, Wrap};

/// Whether llvmpipe filters `obj` bound to `target` in float: a wrap mode
/// other than REPEAT and CLAMP_TO_EDGE on one of the image's dimensions.
/// (Depth textures keep softgl's 8-bit model for now.)
pub fn takes_float_path(obj: &TexObject, target: TexTarget) -> bool {
    if target == TexTarget::CubeMap {
        return false;
    }
    if let Some(img) = obj.image(0, obj.params.base_level.max(0) as usize) {
        if matches!(img.texels, Texels::Depth(_)) {
            return false;
        }
    }
    obj.params.wrap[..target.dims()]
        .iter()
        .any(|w| !matches!(w, Wrap::Repeat | Wrap::ClampToEdge))
}

/// `a + w·(b − a)` as llvmpipe's float lerp computes it: one fused
/// multiply-add (`lp_build_lerp_simple` → `lp_build_mad` → `llvm.fmuladd`,
/// an FMA on the x86-64 CPUs softgl is measured on).
#[inline(always)]
pub fn lerp(w: f32, a: f32, b: f32) -> f32 {
    w.mul_add(b - a, a)
}

/// [`lerp`] per component.
#[inline(always)]
pub fn lerp4(w: f32, a: [f32; 4], b: [f32; 4]) -> [f32; 4] {
    std::array::from_fn(|k| lerp(w, a[k], b[k]))
}

/// x86's float → int conversion (cvttps2dq): truncation, and the
/// "integer indefinite" i32::MIN for NaN and out-of-range values.
#[inline(always)]
fn itrunc(x: f32) -> i32 {
    if x.is_nan() || !(-2_147_483_648.0..2_147_483_648.0).contains(&x) {
        i32::MIN
    } else {
        x as i32
    }
}

/// floor(x) as an integer (SSE4.1 round-down, then `itrunc`).
#[inline(always)]
fn ifloor(x: f32) -> i32 {
    itrunc(x.floor())
}

/// `x − floor(x)` (`lp_build_fract`).
#[inline(always)]
fn fract(x: f32) -> f32 {
    x - x.floor()
}

/// GL_MIRRORED_REPEAT's fold (§3.8.7) as `lp_build_coord_mirror`:
/// |2·(s/2 − rne(s/2))|, NaN → 0.
#[inline(always)]
fn mirror(s: f32) -> f32 {
    let h = s * 0.5;
    let m = (2.0 * (h - h.round_ties_even())).abs();
    if m.is_nan() {
        0.0
    } else {
        m
    }
}

/// `max(x, lo)` then `min(·, hi)` as SSE's maxps/minps order them: a NaN
/// `x` comes out as `hi`.
#[inline(always)]
fn clamp_f(x: f32, lo: f32, hi: f32) -> f32 {
    let m = if x > lo { x } else { lo };
    if m < hi {
        m
    } else {
        hi
    }
}

/// The two texel indices along one axis of `n` texels and the weight of
/// the second, for linear filtering (`lp_build_sample_wrap_linear`).
/// Indices outside [0, n) select the border.
#[inline(always)]
fn linear_axis(wrap: Wrap, s: f32, n: i32) -> (i32, i32, f32) {
    let nf = n as f32;
    let floor_fract = |u: f32| (ifloor(u), u - u.floor());
    match wrap {
        Wrap::Repeat if n & (n - 1) == 0 => {
            let (i0, w) = floor_fract(s * nf - 0.5);
            (i0 & (n - 1), i0.wrapping_add(1) & (n - 1), w)
        }
        Wrap::Repeat => {
            // Non-power-of-two: fract first, the wrap by selects.
            let u = fract(s) * nf - 0.5;
            let (i0, w) = floor_fract(u);
            let i0 = if u < 0.0 { n - 1 } else { i0 };
            let i1 = if i0 != n - 1 { i0 + 1 } else { 0 };
            (i0, i1, w)
        }
        Wrap::ClampToEdge => {
            // min(s·n, n) (a NaN becomes n), − ½, max(·, 0).
            let u = s * nf;
            let u = if u < nf { u } else { nf } - 0.5;
            let u = if u > 0.0 { u } else { 0.0 };
            let (i0, w) = floor_fract(u);
            (i0, (i0 + 1).min(n - 1), w)
        }
        Wrap::Clamp => {
            // Clamped to [0, n] before the −½: half a texel of the border
            // colour blends into each edge texel.
            let (i0, w) = floor_fract(clamp_f(s * nf, 0.0, nf) - 0.5);
            (i0, i0.wrapping_add(1), w)
        }
        Wrap::ClampToBorder => {
            let (i0, w) = floor_fract(s * nf - 0.5);
            (i0, i0.wrapping_add(1), w)
        }
        Wrap::MirroredRepeat => {
            // The integer indices are clamped, not u.
            let (i0, w) = floor_fract(mirror(s) * nf - 0.5);
            (i0.max(0), i0.wrapping_add(1).min(n - 1), w)
        }
    }
}

/// The texel index along one axis of `n` texels for nearest filtering
/// (`lp_build_sample_wrap_nearest`); outside [0, n) is the border.
#[inline(always)]
fn nearest_axis(wrap: Wrap, s: f32, n: i32) -> i32 {
    let nf = n as f32;
    match wrap {
        Wrap::Repeat if n & (n - 1) == 0 => ifloor(s * nf) & (n - 1),
        Wrap::Repeat => {
            // lp_build_fract_safe: fract kept below 1.
            let f = fract(s).min(1.0 - f32::EPSILON / 2.0);
            itrunc(f * nf).clamp(0, n - 1)
        }
        Wrap::Clamp | Wrap::ClampToEdge => itrunc(s * nf).clamp(0, n - 1),
        Wrap::ClampToBorder => ifloor(s * nf),
        Wrap::MirroredRepeat => itrunc(mirror(s) * nf).clamp(0, n - 1),
    }
}

/// One image's texels as float RGBA.
pub struct FloatFetch<'a> {
    pub img: &'a TexImage,
    pub p: &'a Params,
    /// 1, 2 or 3.
    pub dims: usize,
}

impl FloatFetch<'_> {
    #[inline(always)]
    fn size(&self, k: usize) -> i32 {
        self.img.inner(k, self.dims)
    }

    /// The texel at (i, j, k) (indices without the border), the image's
    /// border texel where it has one (softgl keeps GL's borders; gallium
    /// drops them), else the border colour, clamped, in float (llvmpipe's
    /// `border_color_clamped`, laid out by the base format).
    #[inline(always)]
    fn texel(&self, i: i32, j: i32, k: i32) -> [f32; 4] {
        let b = self.img.border;
        let inside = |x: i32, d: usize| {
            let lim = if d < self.dims { b } else { 0 };
            x >= -lim && x < self.size(d) + lim
        };
        if inside(i, 0) && inside(j, 1) && inside(k, 2) {
            let bj = b * (self.dims > 1) as i32;
            let bk = b * (self.dims > 2) as i32;
            let idx = self.img.index(i + b, j + bj, k + bk);
            if let Texels::Rgba8(t) = &self.img.texels {
                return t[idx].map(|v| v as f32 * (1.0 / 255.0));
            }
        }
        self.img
            .base
            .texel(self.p.border_color)
            .map(|c| c.clamp(0.0, 1.0))
    }

    /// Nearest filtering: one texel (§3.8.8 equations 3.19–3.21).
    #[inline(always)]
    pub fn nearest(&self, c: [f32; 3]) -> [f32; 4] {
        let idx = |k: usize| {
            if k < self.dims {
                nearest_axis(self.p.wrap[k], c[k], self.size(k))
            } else {
                0
            }
        };
        self.texel(idx(0), idx(1), idx(2))
    }

    /// Linear filtering (equation 3.22 and its 3D form): along s within
    /// each row, then t, then r, every step a float lerp. `forced`: each
    /// weight replaced by 1 if it is above ½, else 0 (llvmpipe's NEAREST
    /// inside `lp_build_sample_mipmap_both`).
    #[inline(always)]
    pub fn linear(&self, c: [f32; 3], forced: bool) -> [f32; 4] {
        let axis = |k: usize| {
            if k < self.dims {
                let (i0, i1, w) = linear_axis(self.p.wrap[k], c[k], self.size(k));
                let w = if forced { (w > 0.5) as u32 as f32 } else { w };
                (i0, i1, w)
            } else {
                (0, 0, 0.0)
            }
        };
        let (i0, i1, ws) = axis(0);
        let row = |j: i32, k: i32| lerp4(ws, self.texel(i0, j, k), self.texel(i1, j, k));
        if self.dims == 1 {
            return row(0, 0);
        }
        let (j0, j1, wt) = axis(1);
        let slice = |k: i32| lerp4(wt, row(j0, k), row(j1, k));
        if self.dims == 2 {
            return slice(0);
        }
        let (k0, k1, wr) = axis(2);
        lerp4(wr, slice(k0), slice(k1))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clamp_blends_half_a_texel_of_border_at_the_edges() {
        // s·n clamped to [0, n] before −½: at and beyond either edge
        // the weight is ½ between the border (−1 or n) and the edge texel.
        assert_eq!(linear_axis(Wrap::Clamp, -3.0, 4), (-1, 0, 0.5));
        assert_eq!(linear_axis(Wrap::Clamp, 1.0, 4), (3, 4, 0.5));
        assert_eq!(linear_axis(Wrap::Clamp, 7.5, 4), (3, 4, 0.5));
        assert_eq!(linear_axis(Wrap::Clamp, 0.25, 4), (0, 1, 0.5));
    }

    #[test]
    fn clamp_to_border_does_not_clamp() {
        assert_eq!(linear_axis(Wrap::ClampToBorder, -0.25, 4), (-2, -1, 0.5));
        assert_eq!(nearest_axis(Wrap::ClampToBorder, -0.1, 4), -1);
        assert_eq!(nearest_axis(Wrap::ClampToBorder, 1.0, 4), 4);
    }

    #[test]
    fn mirrored_repeat_clamps_the_indices_not_u() {
        // s = 1.05: mirror 0.95 → u = 3.3: texels 3 and 3 (4 clamped),
        // weight 0.3 kept (it blends a texel with itself).
        let (i0, i1, w) = linear_axis(Wrap::MirroredRepeat, 1.05, 4);
        assert_eq!((i0, i1), (3, 3));
        assert!((w - 0.3).abs() < 1e-5);
        // s = −0.05 mirrors to 0.05: u = −0.3 → indices 0, 0.
        assert_eq!(linear_axis(Wrap::MirroredRepeat, -0.05, 4).0, 0);
        assert_eq!(linear_axis(Wrap::MirroredRepeat, -0.05, 4).1, 0);
        // rne at the odd integers: mirror(1) = 1, mirror(3) = 1, mirror(2) = 0.
        assert_eq!(mirror(1.0), 1.0);
        assert_eq!(mirror(3.0), 1.0);
        assert_eq!(mirror(2.0), 0.0);
        assert_eq!(nearest_axis(Wrap::MirroredRepeat, 1.0, 4), 3);
    }

    #[test]
    fn npot_repeat_wraps_after_fract() {
        // 6 texels, s = −0.01: fract 0.99 → u = 5.44, texels 5 and 0.
        let (i0, i1, _) = linear_axis(Wrap::Repeat, -0.01, 6);
        assert_eq!((i0, i1), (5, 0));
        // s = 0.05 → u = −0.2: texel 5 and 0, weight 0.8.
        let (i0, i1, w) = linear_axis(Wrap::Repeat, 0.05, 6);
        assert_eq!((i0, i1), (5, 0));
        assert!((w - 0.8).abs() < 1e-5);
    }
}
