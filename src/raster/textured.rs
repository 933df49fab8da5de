//! Shading of textured fragments (GL 1.5 §3.8, §3.9): per pixel, the
//! interpolated colours and texture coordinates (divided by q), the level
//! of detail of the pixel's 2×2 quad (llvmpipe: finite differences from
//! the quad's top-left pixel, FINDINGS §6.3), the filtered texel of every
//! textured unit, the texture environments in unit order (§3.8.13), then
//! the colour sum (§3.9).

use super::fragment::FragState;
use super::setup::Plane;
use crate::math::unorm8;
use crate::texture::sample::{Coord, Sampler};
use crate::texture::{Stage, MAX_UNITS};

/// Everything a textured triangle's pixels need besides the planes.
pub struct TexShader<'a> {
    stages: &'a [Stage],
    /// Plane index of each stage's s (t, r, q follow).
    first: [usize; MAX_UNITS],
    color_sum: bool,
    flat: bool,
}

impl<'a> TexShader<'a> {
    pub fn new(st: &'a FragState, flat: bool) -> Option<Self> {
        let stages = &st.tex.as_ref()?.0 .0[..];
        let mut first = [0; MAX_UNITS];
        let mut next = st.varyings.color_planes();
        for (i, _) in stages.iter().enumerate() {
            first[i] = next;
            next += 4;
        }
        Some(TexShader {
            stages,
            first,
            color_sum: st.varyings.color_sum,
            flat,
        })
    }

    /// Texture coordinates of stage `i` at pixel (x, y), divided by q.
    #[inline]
    fn coord(&self, p: &[Plane], oow: &Plane, i: usize, x: f32, y: f32) -> Coord {
        let w = 1.0 / oow.eval(x, y);
        let b = self.first[i];
        let q = p[b + 3].eval(x, y) * w;
        let iq = 1.0 / q;
        [
            p[b].eval(x, y) * w * iq,
            p[b + 1].eval(x, y) * w * iq,
            p[b + 2].eval(x, y) * w * iq,
        ]
    }

    /// The fragment colour at raster pixel (x, y) as RGBA8.
    pub fn shade(&self, p: &[Plane], oow: &Plane, x: i32, y: i32) -> [u8; 4] {
        let (fx, fy) = (x as f32, y as f32);
        let w = 1.0 / oow.eval(fx, fy);
        let attr = |k: usize| {
            if self.flat {
                p[k].a0
            } else {
                p[k].eval(fx, fy) * w
            }
        };
        let cf = [attr(0), attr(1), attr(2), attr(3)];
        // The quad's top-left pixel and its neighbours give the derivatives.
        let (qx, qy) = ((x & !1) as f32, (y & !1) as f32);
        let mut texels: [Option<([f32; 4], crate::texture::format::BaseFormat)>; MAX_UNITS] =
            [None; MAX_UNITS];
        for (i, s) in self.stages.iter().enumerate() {
            let sampler = Sampler {
                obj: &s.obj,
                target: s.target,
                unit_bias: s.env.lod_bias,
            };
            let c00 = self.coord(p, oow, i, qx, qy);
            let c10 = self.coord(p, oow, i, qx + 1.0, qy);
            let c01 = self.coord(p, oow, i, qx, qy + 1.0);
            let lambda = sampler.lambda(c00, c10, c01);
            let c = self.coord(p, oow, i, fx, fy);
            let t = sampler.sample(c, lambda);
            texels[s.unit] = Some((t.map(|v| v as f32 * (1.0 / 255.0)), s.base));
        }
        let mut cp = cf;
        for s in self.stages {
            let (ct, base) = texels[s.unit].expect("sampled above");
            cp = s.env.apply(base, cf, cp, ct, &texels);
        }
        if self.color_sum {
            for (k, c) in cp.iter_mut().take(3).enumerate() {
                *c += attr(4 + k);
            }
        }
        cp.map(unorm8)
    }
}
