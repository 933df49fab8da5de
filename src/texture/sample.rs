//! Texture sampling (GL 1.5 §3.8.6–3.8.9, §3.8.14) in llvmpipe's
//! arithmetic (FINDINGS §6): level of detail from the finite differences
//! of a 2×2 quad with a piecewise-linear log2, nearest texels by float
//! floor, bilinear weights of 8 bits (ties to even) with the products
//! rounded to 8 bits after each direction, wrap modes, mipmap level
//! selection, cube-map faces, 3D textures and depth comparison.

use super::format::BaseFormat;
use super::object::{Filter, Params, TexImage, TexObject, TexTarget, Texels, Wrap};
use super::sample_float;
use crate::math::{rne, unorm8};

/// GL_MAX_TEXTURE_LOD_BIAS (as llvmpipe).
pub const MAX_LOD_BIAS: f32 = 16.0;

/// `e + (m − 1)` for x = m·2^e, m ∈ [1,2): the piecewise-linear log2
/// llvmpipe uses for the level of detail (FINDINGS §6.3).
#[inline(always)]
pub fn fast_log2(x: f32) -> f32 {
    if x <= 0.0 || x.is_nan() {
        return -1000.0;
    }
    if x.is_infinite() {
        return 1000.0;
    }
    let bits = x.to_bits();
    let e = ((bits >> 23) & 0xff) as i32 - 127;
    let m = f32::from_bits((bits & 0x007f_ffff) | 0x3f80_0000);
    e as f32 + (m - 1.0)
}

/// The LOD bias a draw applies (§3.8.8: the texture object's plus the
/// unit's GL_TEXTURE_LOD_BIAS, clamped to ±GL_MAX_TEXTURE_LOD_BIAS),
/// rounded to a multiple of 1/256 as Mesa's state tracker does before
/// handing it to llvmpipe (`st_convert_sampler`: "only the values that AMD
/// GCN can represent", `roundf(bias·256)/256`). Measured: a bias of 0.7
/// acts as 179/256, 0.3 as 77/256, −0.2 as −51/256 (the lerp weights of a
/// LINEAR_MIPMAP_LINEAR ramp follow these to the last bit; 0.7 itself is
/// off by one in 1 of 3 pixels).
#[inline]
pub fn lod_bias(object: f32, unit: f32) -> f32 {
    let b = (object + unit).clamp(-MAX_LOD_BIAS, MAX_LOD_BIAS);
    (b * 256.0).round() / 256.0
}

/// A sampler: one texture object bound to one target, as a draw sees it.
pub struct Sampler<'a> {
    pub obj: &'a TexObject,
    pub target: TexTarget,
    /// The unit's GL_TEXTURE_LOD_BIAS (GL_TEXTURE_FILTER_CONTROL).
    pub unit_bias: f32,
    /// q of §3.8.8, the last mipmap level used.
    q: usize,
    /// Whether llvmpipe filters this texture in float (`sample_float`).
    float: bool,
    /// On the float path, whether the minification and magnification
    /// filters differ in kind (one LINEAR, the other NEAREST): then a
    /// NEAREST fragment's result depends on its vector neighbour quad
    /// (see `sample_f32`).
    mixed: bool,
}

/// Texture coordinates of one fragment after the division by q: s, t, r
/// (the cube-map direction for cube maps).
pub type Coord = [f32; 3];

impl<'a> Sampler<'a> {
    pub fn new(obj: &'a TexObject, target: TexTarget, unit_bias: f32) -> Self {
        let base = obj.params.base_level.max(0) as usize;
        let float = sample_float::takes_float_path(obj, target);
        Sampler {
            obj,
            target,
            unit_bias,
            q: obj.last_level().unwrap_or(base),
            float,
            mixed: float
                && min_linear(obj.params.min_filter) != (obj.params.mag_filter == Filter::Linear),
        }
    }

    /// Whether `sample_f32` reads its `partner` λ.
    pub fn needs_partner(&self) -> bool {
        self.mixed
    }

    #[inline(always)]
    fn params(&self) -> &Params {
        &self.obj.params
    }

    /// The base level image of face 0 (present: the texture is complete).
    #[inline(always)]
    fn base_image(&self) -> &TexImage {
        let base = self.params().base_level as usize;
        self.obj.image(0, base).expect("complete texture")
    }

    /// The cube face and face coordinates for a direction (table 3.20);
    /// ties go to the x, then the y axis.
    pub fn cube_face(r: Coord) -> (usize, [f32; 2]) {
        let [rx, ry, rz] = r;
        let (ax, ay, az) = (rx.abs(), ry.abs(), rz.abs());
        let (face, sc, tc, ma) = if ax >= ay && ax >= az {
            if rx >= 0.0 {
                (0, -rz, -ry, ax)
            } else {
                (1, rz, -ry, ax)
            }
        } else if ay >= az {
            if ry >= 0.0 {
                (2, rx, rz, ay)
            } else {
                (3, rx, -rz, ay)
            }
        } else if rz >= 0.0 {
            (4, rx, -ry, az)
        } else {
            (5, -rx, -ry, az)
        };
        let inv = if ma > 0.0 { 1.0 / ma } else { 0.0 };
        (face, [0.5 * (sc * inv + 1.0), 0.5 * (tc * inv + 1.0)])
    }

    /// λ of §3.8.8 for a quad whose coordinates at its top-left pixel and
    /// its right and lower neighbours are `c00`, `c10`, `c01`:
    /// ρ² = max of the squared texel-space derivative lengths (Euclidean),
    /// λ = ½·fastlog2(ρ²) + biases (clamped to ±GL_MAX_TEXTURE_LOD_BIAS),
    /// clamped to [GL_TEXTURE_MIN_LOD, GL_TEXTURE_MAX_LOD].
    #[inline(always)]
    pub fn lambda(&self, c00: Coord, c10: Coord, c01: Coord) -> f32 {
        let (c00, c10, c01) = if self.target == TexTarget::CubeMap {
            // Derivatives of the face coordinates, on the reference
            // pixel's face.
            let (f, a) = Self::cube_face(c00);
            let on_face = |c: Coord| face_coords(f, c);
            let b = on_face(c10);
            let d = on_face(c01);
            ([a[0], a[1], 0.0], [b[0], b[1], 0.0], [d[0], d[1], 0.0])
        } else {
            (c00, c10, c01)
        };
        let img = self.base_image();
        let dims = self.target.dims();
        let size = [
            img.inner(0, dims) as f32,
            img.inner(1, dims) as f32,
            img.inner(2, dims) as f32,
        ];
        let n = if self.target == TexTarget::CubeMap {
            2
        } else {
            dims
        };
        let mut rx = 0.0f32;
        let mut ry = 0.0f32;
        for k in 0..n {
            let dx = (c10[k] - c00[k]) * size[k];
            let dy = (c01[k] - c00[k]) * size[k];
            rx += dx * dx;
            ry += dy * dy;
        }
        let rho2 = rx.max(ry);
        let p = self.params();
        let bias = lod_bias(p.lod_bias, self.unit_bias);
        let l = 0.5 * fast_log2(rho2) + bias;
        l.max(p.min_lod).min(p.max_lod)
    }

    /// The filtered texel for coordinates `c` at level of detail `lambda`,
    /// as RGBA8 laid out by `BaseFormat::texel` (depth textures: the
    /// comparison result or the depth, by GL_DEPTH_TEXTURE_MODE), in
    /// llvmpipe's 8-bit arithmetic (its AoS path).
    #[inline(always)]
    pub fn sample(&self, c: Coord, lambda: f32) -> [u8; 4] {
        self.select_levels(
            c,
            lambda,
            |face, level, st, linear| self.filter_level(face, level, st, linear),
            |t1, t2, f| {
                let w = mip_weight8(f);
                std::array::from_fn(|k| lerp8(t1[k], t2[k], w))
            },
        )
    }

    /// The filtered texel as the texture function receives it (§3.8.13:
    /// components on [0, 1]), from the path llvmpipe takes for this
    /// texture: the 8-bit texel k as `k·(1/255)` (gallivm's unorm8 →
    /// float), or, for the wrap modes llvmpipe filters in float
    /// (`sample_float`), the unrounded float result.
    ///
    /// `partner` is the λ of the other quad llvmpipe shades in the same
    /// 8-wide vector (the 2×2 quads of one half of a 4×4 block, side by
    /// side: pixel columns x & !3 … + 3; computed from the same
    /// primitive's planes, covered or not). On the float path with a
    /// LINEAR and a NEAREST filter (`lp_build_sample_general` with more
    /// than one LOD per vector): when either quad of the vector filters linearly, the whole
    /// vector goes through `lp_build_sample_mipmap_both`, which gives the
    /// NEAREST fragments the linear texel pair with the weights forced to
    /// 1 (weight > ½) or 0 — so GL_CLAMP's s·n ≤ 0 selects the border, and
    /// an s·n on a texel boundary the lower texel. Pass `lambda` itself
    /// where there is no such neighbour.
    #[inline(always)]
    pub fn sample_f32(&self, c: Coord, lambda: f32, partner: f32) -> [f32; 4] {
        if self.float {
            let p = self.params();
            let lin = |l: f32| {
                if l > MAG_SWITCH {
                    min_linear(p.min_filter)
                } else {
                    p.mag_filter == Filter::Linear
                }
            };
            let partner_linear = self.mixed && lin(partner);
            return self.select_levels(
                c,
                lambda,
                |face, level, st, linear| {
                    self.filter_level_f32(face, level, st, linear, !linear && partner_linear)
                },
                |t1, t2, f| sample_float::lerp4(f, t1, t2),
            );
        }
        self.sample(c, lambda).map(|v| v as f32 * (1.0 / 255.0))
    }

    /// The mipmap level(s) for `lambda` (§3.8.9) and the filter within
    /// each: `level(face, level, coords, linear)` filters one level,
    /// `mix(τ1, τ2, frac λ)` blends two (equations 3.24–3.25).
    #[inline(always)]
    fn select_levels<T>(
        &self,
        c: Coord,
        lambda: f32,
        level: impl Fn(usize, usize, Coord, bool) -> T,
        mix: impl Fn(T, T, f32) -> T,
    ) -> T {
        let p = self.params();
        let (face, st) = if self.target == TexTarget::CubeMap {
            let (f, a) = Self::cube_face(c);
            (f, [a[0], a[1], 0.0])
        } else {
            (0, c)
        };
        let base = p.base_level as usize;
        if lambda <= MAG_SWITCH {
            return level(face, base, st, p.mag_filter == Filter::Linear);
        }
        let q = self.q;
        let linear = min_linear(p.min_filter);
        match p.min_filter {
            Filter::Nearest | Filter::Linear => level(face, base, st, linear),
            Filter::NearestMipmapNearest | Filter::LinearMipmapNearest => {
                // Equation 3.23.
                let d = if lambda <= 0.5 {
                    base
                } else {
                    let d = ((base as f32 + lambda + 0.5).ceil() - 1.0).max(base as f32);
                    (d as usize).min(q)
                };
                level(face, d, st, linear)
            }
            Filter::NearestMipmapLinear | Filter::LinearMipmapLinear => {
                // Equations 3.24–3.25, then τ = (1 − frac λ)·τ1 + frac λ·τ2.
                let lb = base as f32 + lambda;
                if lb >= q as f32 {
                    return level(face, q, st, linear);
                }
                let d1 = (lb.floor() as usize).max(base);
                let t1 = level(face, d1, st, linear);
                let t2 = level(face, (d1 + 1).min(q), st, linear);
                mix(t1, t2, lambda - lambda.floor())
            }
        }
    }

    /// One level filtered by the float path (`sample_float`); `forced`:
    /// NEAREST by the linear texel pair with 0/1 weights (`sample_f32`).
    #[inline(always)]
    fn filter_level_f32(
        &self,
        face: usize,
        level: usize,
        c: Coord,
        linear: bool,
        forced: bool,
    ) -> [f32; 4] {
        let Some(img) = self.obj.image(face, level) else {
            return [0.0, 0.0, 0.0, 1.0];
        };
        let fetch = sample_float::FloatFetch {
            img,
            p: self.params(),
            dims: self.target.dims(),
        };
        if linear || forced {
            fetch.linear(c, forced)
        } else {
            fetch.nearest(c)
        }
    }

    #[inline(always)]
    fn filter_level(&self, face: usize, level: usize, c: Coord, linear: bool) -> [u8; 4] {
        let Some(img) = self.obj.image(face, level) else {
            return [0, 0, 0, 255];
        };
        let dims = if self.target == TexTarget::CubeMap {
            2
        } else {
            self.target.dims()
        };
        let p = self.params();
        // llvmpipe samples cube maps with CLAMP_TO_EDGE whatever their
        // wrap modes (`lp_build_sample_soa_code`: gallium drops texture
        // borders and seamless filtering ignores the modes; measured:
        // REPEAT and CLAMP on a cube map give CLAMP_TO_EDGE's pixels).
        let wrap = if self.target == TexTarget::CubeMap {
            [Wrap::ClampToEdge; 3]
        } else {
            p.wrap
        };
        let fetch = Fetch {
            img,
            p,
            wrap,
            dims,
            r: c[2],
        };
        if linear {
            fetch.linear(c)
        } else {
            fetch.nearest(c)
        }
    }
}

/// Whether a minification filter filters each level linearly.
#[inline(always)]
fn min_linear(f: Filter) -> bool {
    matches!(
        f,
        Filter::Linear | Filter::LinearMipmapNearest | Filter::LinearMipmapLinear
    )
}

/// Face coordinates of direction `c` on face `f` (table 3.20), without
/// choosing the face.
fn face_coords(f: usize, c: Coord) -> [f32; 2] {
    let [rx, ry, rz] = c;
    let (sc, tc, ma) = match f {
        0 => (-rz, -ry, rx),
        1 => (rz, -ry, -rx),
        2 => (rx, rz, ry),
        3 => (rx, -rz, -ry),
        4 => (rx, -ry, rz),
        _ => (-rx, -ry, -rz),
    };
    let inv = if ma != 0.0 { 1.0 / ma.abs() } else { 0.0 };
    [0.5 * (sc * inv + 1.0), 0.5 * (tc * inv + 1.0)]
}

/// An 8-bit interpolation weight: rne(f·256) (FINDINGS §6.2).
#[inline(always)]
fn weight8(f: f32) -> u32 {
    rne(f * 256.0).clamp(0.0, 256.0) as u32
}

/// The 8-bit weight of the second mipmap level of LINEAR_MIPMAP_*
/// filtering in llvmpipe's 8-bit path (`lp_build_sample_mipmap` of
/// lp_bld_sample_aos.c): frac(λ)·256 truncated (`fptosi`), not rounded as
/// the texel weights are. Measured: rounding instead leaves ±1 in about a
/// third of the pixels of LINEAR_MIPMAP_LINEAR and NEAREST_MIPMAP_LINEAR
/// cells of `c-examples/tex_wrap_filters.c`.
#[inline(always)]
fn mip_weight8(f: f32) -> u32 {
    ((f * 256.0) as u32).min(256)
}

/// The switch-over point c between magnification (λ ≤ c) and
/// minification. GL 1.5 §3.8.9 makes c 0.5 for a LINEAR magnification
/// filter with a NEAREST_MIPMAP_NEAREST or NEAREST_MIPMAP_LINEAR
/// minification filter; gallium has no c and llvmpipe switches at λ = 0
/// for every pair (measured: NEAREST_MIPMAP_LINEAR at λ = 0.25 blends the
/// first two levels, NEAREST_MIPMAP_NEAREST samples level 0 by NEAREST),
/// and its pixels are the reference.
pub const MAG_SWITCH: f32 = 0.0;

/// `(a·(256 − w) + b·w + 128) >> 8` (FINDINGS §6.2).
#[inline(always)]
fn lerp8(a: u8, b: u8, w: u32) -> u8 {
    ((a as u32 * (256 - w) + b as u32 * w + 128) >> 8) as u8
}

/// Texel addressing of one image.
struct Fetch<'a> {
    img: &'a TexImage,
    p: &'a Params,
    /// The wrap modes of s, t, r.
    wrap: [Wrap; 3],
    dims: usize,
    /// The r coordinate (depth comparison reference).
    r: f32,
}

/// A texel index along one axis, or None for the border colour.
type Idx = Option<i32>;

impl Fetch<'_> {
    #[inline(always)]
    fn size(&self, k: usize) -> i32 {
        self.img.inner(k, self.dims)
    }

    /// Nearest texel index of coordinate `s` along axis `k` (§3.8.8
    /// equations 3.19–3.21, FINDINGS §6.1: floor in float).
    #[inline(always)]
    fn nearest_index(&self, s: f32, k: usize) -> Idx {
        let n = self.size(k);
        let wrap = self.wrap[k];
        let s = match wrap {
            Wrap::Clamp | Wrap::ClampToEdge => s.clamp(0.0, 1.0),
            Wrap::MirroredRepeat => mirror(s),
            Wrap::ClampToBorder => clamp_to_border(s, n),
            _ => s,
        };
        let i = floor_i(s * n as f32);
        match wrap {
            Wrap::Repeat => Some(i.rem_euclid(n)),
            Wrap::ClampToBorder => self.in_border(i, n),
            _ => Some(i.clamp(0, n - 1)),
        }
    }

    /// The two texel indices and the 8-bit weight of the second for
    /// linear filtering along axis `k` (u = s·size − ½, equation 3.22).
    #[inline(always)]
    fn linear_index(&self, s: f32, k: usize) -> (Idx, Idx, u32) {
        let n = self.size(k);
        let wrap = self.wrap[k];
        let s = match wrap {
            Wrap::Clamp => s.clamp(0.0, 1.0),
            Wrap::ClampToEdge => s.clamp(0.0, 1.0),
            Wrap::MirroredRepeat => mirror(s),
            Wrap::ClampToBorder => clamp_to_border(s, n),
            _ => s,
        };
        let mut u = s * n as f32 - 0.5;
        if matches!(wrap, Wrap::ClampToEdge | Wrap::MirroredRepeat) {
            u = u.clamp(0.0, (n - 1) as f32);
        }
        let i0 = floor_i(u);
        let w = weight8(u - i0 as f32);
        let i1 = i0.wrapping_add(1);
        let pick = |i: i32| -> Idx {
            match wrap {
                Wrap::Repeat => Some(i.rem_euclid(n)),
                Wrap::Clamp | Wrap::ClampToBorder => self.in_border(i, n),
                _ => Some(i.clamp(0, n - 1)),
            }
        };
        (pick(i0), pick(i1), w)
    }

    /// Index `i` along an axis of `n` texels for the clamping wraps: inside
    /// the image, or on its border when the image has one (its border
    /// texels then stand where the border colour would, §3.8.7–3.8.8);
    /// None for the border colour. (Mesa's gallium drivers drop texture
    /// borders; softgl keeps the spec's.)
    #[inline(always)]
    fn in_border(&self, i: i32, n: i32) -> Idx {
        let b = self.img.border;
        (-b..n + b).contains(&i).then_some(i)
    }

    /// The texel at (i, j, k), or the border colour.
    #[inline(always)]
    fn texel(&self, i: Idx, j: Idx, k: Idx) -> [u8; 4] {
        let b = self.img.border;
        match (i, j, k) {
            (Some(i), Some(j), Some(k)) => {
                let idx = self.img.index(
                    i + b,
                    j + b * (self.dims > 1) as i32,
                    k + b * (self.dims > 2) as i32,
                );
                match &self.img.texels {
                    Texels::Rgba8(t) => t[idx],
                    Texels::Depth(d) => self.depth_texel(d[idx]),
                }
            }
            _ => self.border(),
        }
    }

    fn border(&self) -> [u8; 4] {
        match &self.img.texels {
            Texels::Depth(_) => self.depth_texel(self.p.border_color[0]),
            Texels::Rgba8(_) => self.img.base.texel(self.p.border_color).map(unorm8),
        }
    }

    /// A depth texel as a colour: compared with r under
    /// GL_COMPARE_R_TO_TEXTURE (§3.8.14), then spread by
    /// GL_DEPTH_TEXTURE_MODE (§3.8.5).
    fn depth_texel(&self, d: f32) -> [u8; 4] {
        let v = if self.p.compare {
            let r = self.r.clamp(0.0, 1.0);
            if self.p.compare_func.test(r, d) {
                255
            } else {
                0
            }
        } else {
            unorm8(d)
        };
        match self.p.depth_mode {
            BaseFormat::Intensity => [v; 4],
            BaseFormat::Alpha => [0, 0, 0, v],
            _ => [v, v, v, 255],
        }
    }

    #[inline(always)]
    fn nearest(&self, c: Coord) -> [u8; 4] {
        let i = self.nearest_index(c[0], 0);
        let j = if self.dims > 1 {
            self.nearest_index(c[1], 1)
        } else {
            Some(0)
        };
        let k = if self.dims > 2 {
            self.nearest_index(c[2], 2)
        } else {
            Some(0)
        };
        self.texel(i, j, k)
    }

    /// Bilinear (trilinear in 3D): along s within each row first, rounded
    /// to 8 bits, then along t, then r (FINDINGS §6.2).
    #[inline(always)]
    fn linear(&self, c: Coord) -> [u8; 4] {
        let (i0, i1, ws) = self.linear_index(c[0], 0);
        if self.dims == 2 {
            let (j0, j1, wt) = self.linear_index(c[1], 1);
            // The common case: four texels inside an RGBA8 image.
            if let (Some(i0), Some(i1), Some(j0), Some(j1), Texels::Rgba8(t)) =
                (i0, i1, j0, j1, &self.img.texels)
            {
                let b = self.img.border;
                let at = |i: i32, j: i32| t[self.img.index(i + b, j + b, 0)];
                let (a, bb, cc, d) = (at(i0, j0), at(i1, j0), at(i0, j1), at(i1, j1));
                return std::array::from_fn(|n| {
                    lerp8(lerp8(a[n], bb[n], ws), lerp8(cc[n], d[n], ws), wt)
                });
            }
        }
        let (j0, j1, wt) = if self.dims > 1 {
            self.linear_index(c[1], 1)
        } else {
            (Some(0), Some(0), 0)
        };
        let (k0, k1, wr) = if self.dims > 2 {
            self.linear_index(c[2], 2)
        } else {
            (Some(0), Some(0), 0)
        };
        let row = |j: Idx, k: Idx| -> [u8; 4] {
            let a = self.texel(i0, j, k);
            let b = self.texel(i1, j, k);
            std::array::from_fn(|n| lerp8(a[n], b[n], ws))
        };
        let slice = |k: Idx| -> [u8; 4] {
            if self.dims == 1 {
                return row(Some(0), k);
            }
            let a = row(j0, k);
            let b = row(j1, k);
            std::array::from_fn(|n| lerp8(a[n], b[n], wt))
        };
        if self.dims < 3 {
            return slice(Some(0));
        }
        let a = slice(k0);
        let b = slice(k1);
        std::array::from_fn(|n| lerp8(a[n], b[n], wr))
    }
}

/// GL_CLAMP_TO_BORDER's clamp of s to [−1/2N, 1 + 1/2N] (§3.8.7): at
/// most half a texel beyond the edge, so a sample reaches the border
/// texel (or colour) but no further.
#[inline(always)]
fn clamp_to_border(s: f32, n: i32) -> f32 {
    let h = 0.5 / n as f32;
    s.clamp(-h, 1.0 + h)
}

/// GL_MIRRORED_REPEAT's coordinate folding (§3.8.7): frac(s) on even
/// periods, 1 − frac(s) on odd ones.
fn mirror(s: f32) -> f32 {
    let f = s.floor();
    let fr = s - f;
    if (f as i64) & 1 == 0 {
        fr
    } else {
        1.0 - fr
    }
}

/// floor(x) as an integer, saturating (NaN → 0), without a libm call.
#[inline(always)]
fn floor_i(x: f32) -> i32 {
    let t = x as i32;
    if (t as f32) > x {
        t - 1
    } else {
        t
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gl::*;
    use std::sync::Arc;

    fn tex2d(w: i32, h: i32, f: impl Fn(i32, i32) -> [u8; 4]) -> TexObject {
        let mut o = TexObject::new(TexTarget::T2D);
        let mut t = Vec::new();
        for j in 0..h {
            for i in 0..w {
                t.push(f(i, j));
            }
        }
        o.faces[0][0] = Some(Arc::new(TexImage {
            size: [w, h, 1],
            border: 0,
            internal_format: GL_RGBA as i32,
            base: BaseFormat::Rgba,
            texels: Texels::Rgba8(t),
        }));
        o.params.min_filter = Filter::Nearest;
        o.params.mag_filter = Filter::Nearest;
        o
    }

    fn sampler(o: &TexObject) -> Sampler<'_> {
        Sampler::new(o, TexTarget::T2D, 0.0)
    }

    #[test]
    fn fast_log2_is_piecewise_linear() {
        assert_eq!(fast_log2(1.0), 0.0);
        assert_eq!(fast_log2(4.0), 2.0);
        assert_eq!(fast_log2(3.0), 1.5);
        // FINDINGS §6.3: f = 1.25 → ½·fastlog2(1.5625) = 0.28125.
        assert!((0.5 * fast_log2(1.5625) - 0.28125).abs() < 1e-6);
    }

    #[test]
    fn nearest_takes_the_upper_texel_on_a_boundary() {
        // FINDINGS §6.1: s exactly on a texel boundary → the upper texel.
        let o = tex2d(8, 1, |i, _| [i as u8 * 10, 0, 0, 255]);
        let s = sampler(&o);
        assert_eq!(s.sample([3.0 / 8.0, 0.5, 0.0], -1.0)[0], 30);
        assert_eq!(s.sample([3.0 / 8.0 - 1.0 / 4096.0, 0.5, 0.0], -1.0)[0], 20);
        // REPEAT wraps, CLAMP_TO_EDGE clamps.
        assert_eq!(s.sample([1.0 + 1.0 / 16.0, 0.5, 0.0], -1.0)[0], 0);
    }

    #[test]
    fn bilinear_weights_are_8_bit_ties_to_even() {
        // A 2×1 black/white texture magnified: (255·w + 128) >> 8.
        let mut o = tex2d(2, 1, |i, _| [if i == 1 { 255 } else { 0 }, 0, 0, 255]);
        o.params.mag_filter = Filter::Linear;
        o.params.wrap = [Wrap::ClampToEdge; 3];
        let s = sampler(&o);
        // u = s·2 − 0.5 = 0.25 → w = 64 → (255·64 + 128) >> 8 = 64.
        assert_eq!(s.sample([0.375, 0.5, 0.0], -1.0)[0], 64);
        // frac = (k + 5/8)/256 with k even rounds up, odd rounds down
        // only at exact ties; check a tie: frac = 0.5/256 → w = 0 (even).
        let u = 0.5 / 256.0;
        let sc = (u + 0.5) / 2.0;
        assert_eq!(s.sample([sc, 0.5, 0.0], -1.0)[0], 0);
    }

    #[test]
    fn mipmap_levels_follow_lambda() {
        let mut o = TexObject::new(TexTarget::T2D);
        for (l, size) in [(0, 8), (1, 4), (2, 2), (3, 1)] {
            o.faces[0][l] = Some(Arc::new(TexImage {
                size: [size, size, 1],
                border: 0,
                internal_format: GL_RGBA as i32,
                base: BaseFormat::Rgba,
                texels: Texels::Rgba8(vec![[l as u8 * 60, 0, 0, 255]; (size * size) as usize]),
            }));
        }
        o.params.min_filter = Filter::NearestMipmapNearest;
        let s = sampler(&o);
        let c = [0.5, 0.5, 0.0];
        assert_eq!(s.sample(c, 0.4)[0], 0);
        assert_eq!(s.sample(c, 0.6)[0], 60);
        assert_eq!(s.sample(c, 1.6)[0], 120);
        assert_eq!(s.sample(c, 9.0)[0], 180);
        o.params.min_filter = Filter::NearestMipmapLinear;
        let s = sampler(&o);
        // With a LINEAR magnification filter §3.8.9's c would be 0.5 and
        // λ = 0.5 would still magnify (0); llvmpipe minifies past λ = 0
        // (`MAG_SWITCH`): w = 128 → (60·128 + 128) >> 8 = 30.
        assert_eq!(s.sample(c, 0.5)[0], 30);
        // λ = 0.75 between levels 0 and 1: w = 192 → (60·192 + 128) >> 8 = 45.
        assert_eq!(s.sample(c, 0.75)[0], 45);
        // The level weight is truncated (llvmpipe's fptosi): λ = 0.5921875
        // → 151.6 → w = 151 → (60·151 + 128) >> 8 = 35 (rounded, 152 would
        // give 36).
        assert_eq!(s.sample(c, 0.592_187_5)[0], 35);
        // λ from a quad minifying by 2: ρ = 2 → λ = 1.
        let l = s.lambda([0.0; 3], [2.0 / 8.0, 0.0, 0.0], [0.0, 2.0 / 8.0, 0.0]);
        assert!((l - 1.0).abs() < 1e-6);
    }

    #[test]
    fn lod_bias_is_rounded_to_256ths() {
        // Measured against llvmpipe (a LINEAR_MIPMAP_LINEAR ramp).
        assert_eq!(lod_bias(0.7, 0.0), 179.0 / 256.0);
        assert_eq!(lod_bias(0.3, 0.0), 77.0 / 256.0);
        assert_eq!(lod_bias(-0.2, 0.0), -51.0 / 256.0);
        // The sum is rounded, not each part: 0.35 + 0.35 → 179.2/256.
        assert_eq!(lod_bias(0.35, 0.35), 179.0 / 256.0);
        assert_eq!(lod_bias(20.0, 3.0), MAX_LOD_BIAS);
        assert_eq!(lod_bias(0.0, 0.0), 0.0);
    }

    fn ramp_2x1(wrap: Wrap, min: Filter, mag: Filter) -> TexObject {
        let mut o = tex2d(2, 1, |i, _| [if i == 1 { 255 } else { 0 }, 0, 0, 255]);
        o.params.wrap = [wrap; 3];
        o.params.min_filter = min;
        o.params.mag_filter = mag;
        o.params.border_color = [0.0, 0.0, 1.0, 1.0];
        o
    }

    #[test]
    fn non_simple_wraps_filter_in_float() {
        // GL_CLAMP: s = 0.5 → u = 0.5, halfway between 0 and 255 texels:
        // exactly 0.5 in float (the 8-bit path would give 128/255).
        let o = ramp_2x1(Wrap::Clamp, Filter::Linear, Filter::Linear);
        let s = sampler(&o);
        let t = s.sample_f32([0.5, 0.5, 0.0], -1.0, -1.0);
        assert_eq!(t, [0.5, 0.0, 0.0, 1.0]);
        // Beyond the right edge s·2 is clamped to 2: u = 1.5, half the
        // last texel, half the (float, unquantized) border colour.
        let t = s.sample_f32([1.2, 0.5, 0.0], -1.0, -1.0);
        assert_eq!(t, [0.5, 0.0, 0.5, 1.0]);
        // REPEAT stays on the 8-bit path: (0·128 + 255·128 + 128) >> 8.
        let o = ramp_2x1(Wrap::Repeat, Filter::Linear, Filter::Linear);
        let t = sampler(&o).sample_f32([0.5, 0.5, 0.0], -1.0, -1.0);
        assert_eq!(t[0], 128.0 * (1.0 / 255.0));
    }

    #[test]
    fn float_path_choice_follows_the_used_axes() {
        use sample_float::takes_float_path as float;
        let mut o = tex2d(2, 2, |_, _| [0; 4]);
        assert!(!float(&o, TexTarget::T2D));
        o.params.wrap = [Wrap::Repeat, Wrap::ClampToEdge, Wrap::Clamp];
        assert!(!float(&o, TexTarget::T2D), "r is not used by a 2D image");
        assert!(float(&o, TexTarget::T3D));
        o.params.wrap = [Wrap::Repeat, Wrap::MirroredRepeat, Wrap::Repeat];
        assert!(float(&o, TexTarget::T2D));
        assert!(!float(&o, TexTarget::T1D), "t is not used by a 1D image");
        o.params.wrap = [Wrap::ClampToBorder; 3];
        assert!(
            !float(&o, TexTarget::CubeMap),
            "llvmpipe forces CLAMP_TO_EDGE"
        );
    }

    #[test]
    fn nearest_beside_a_linear_quad_uses_the_linear_texels() {
        // GL_CLAMP with a NEAREST minification and a LINEAR magnification
        // filter: a minified fragment at s ≤ 0 samples texel 0 — unless the
        // quad beside it in llvmpipe's vector magnifies: then its NEAREST
        // is the linear pair (border, texel 0) at weight ½ → 0, the border.
        let o = ramp_2x1(Wrap::Clamp, Filter::Nearest, Filter::Linear);
        let s = sampler(&o);
        let c = [-0.3, 0.5, 0.0];
        assert_eq!(s.sample_f32(c, 0.5, 0.5), [0.0, 0.0, 0.0, 1.0]);
        assert_eq!(s.sample_f32(c, 0.5, -0.5), [0.0, 0.0, 1.0, 1.0]);
        // On a texel boundary (s·2 = 1) the lower texel instead of the upper.
        let c = [0.5, 0.5, 0.0];
        assert_eq!(s.sample_f32(c, 0.5, 0.5)[0], 1.0);
        assert_eq!(s.sample_f32(c, 0.5, -0.5)[0], 0.0);
        // The linear fragment itself filters as usual.
        assert_eq!(s.sample_f32(c, -0.5, 0.5)[0], 0.5);
    }

    #[test]
    fn cube_maps_clamp_to_edge_whatever_their_wrap_modes() {
        // A 2×2 +X face, red ramp along s; s = 0.95 on the face is u = 1.4
        // in texels: CLAMP_TO_EDGE gives texel 1, REPEAT would blend in
        // texel 0 (40 %).
        let mut o = TexObject::new(TexTarget::CubeMap);
        for f in 0..6 {
            o.faces[f][0] = Some(Arc::new(TexImage {
                size: [2, 2, 1],
                border: 0,
                internal_format: GL_RGBA as i32,
                base: BaseFormat::Rgba,
                texels: Texels::Rgba8(vec![
                    [0, 0, 0, 255],
                    [200, 0, 0, 255],
                    [0, 0, 0, 255],
                    [200, 0, 0, 255],
                ]),
            }));
        }
        o.params.min_filter = Filter::Linear;
        o.params.mag_filter = Filter::Linear;
        // +X: s = 0.5·(−rz/rx + 1) = 0.95 → rz = −0.9.
        let dir = [1.0, 0.0, -0.9];
        let edge = Sampler::new(&o, TexTarget::CubeMap, 0.0).sample(dir, -1.0);
        assert_eq!(edge[0], 200);
        for w in [
            Wrap::Repeat,
            Wrap::Clamp,
            Wrap::ClampToBorder,
            Wrap::MirroredRepeat,
        ] {
            o.params.wrap = [w; 3];
            let s = Sampler::new(&o, TexTarget::CubeMap, 0.0);
            assert_eq!(s.sample(dir, -1.0), edge, "{w:?}");
        }
    }

    #[test]
    fn cube_faces_follow_table_3_20() {
        assert_eq!(Sampler::cube_face([1.0, 0.0, 0.0]), (0, [0.5, 0.5]));
        assert_eq!(Sampler::cube_face([-1.0, 0.5, 0.0]).0, 1);
        assert_eq!(Sampler::cube_face([0.0, 2.0, 1.0]), (2, [0.5, 0.75]));
        assert_eq!(Sampler::cube_face([0.0, 0.0, -3.0]).0, 5);
    }

    #[test]
    fn border_texels_stand_in_for_the_border_colour() {
        // 2×2 red inside a green border (4×4 stored).
        let mut o = tex2d(4, 4, |i, j| {
            if (1..3).contains(&i) && (1..3).contains(&j) {
                [255, 0, 0, 255]
            } else {
                [0, 255, 0, 255]
            }
        });
        let img = Arc::make_mut(o.faces[0][0].as_mut().unwrap());
        img.border = 1;
        o.params.wrap = [Wrap::ClampToBorder; 3];
        o.params.border_color = [0.0, 0.0, 1.0, 1.0];
        let s = sampler(&o);
        assert_eq!(s.sample([0.5, 0.5, 0.0], -1.0), [255, 0, 0, 255]);
        assert_eq!(
            s.sample([1.2, 0.5, 0.0], -1.0),
            [0, 255, 0, 255],
            "border texel"
        );
        // Further out the clamp keeps s on the border (§3.8.7).
        assert_eq!(
            s.sample([1.9, 0.5, 0.0], -1.0),
            [0, 255, 0, 255],
            "clamped to it"
        );
    }

    #[test]
    fn border_colour_outside_clamp_to_border() {
        let mut o = tex2d(4, 4, |_, _| [255, 255, 255, 255]);
        o.params.wrap = [Wrap::ClampToBorder; 3];
        o.params.border_color = [0.0, 0.0, 1.0, 1.0];
        let s = sampler(&o);
        assert_eq!(s.sample([1.2, 0.5, 0.0], -1.0), [0, 0, 255, 255]);
        assert_eq!(s.sample([0.5, 0.5, 0.0], -1.0), [255; 4]);
    }
}
