//! Shading of textured fragments (GL 1.5 §3.8, §3.9): per pixel, the
//! interpolated colours and texture coordinates (divided by q), the level
//! of detail of the pixel's 2×2 quad (llvmpipe: finite differences from
//! the quad's top-left pixel, FINDINGS §6.3), the filtered texel of every
//! textured unit, the texture environments in unit order (§3.8.13), then
//! the colour sum (§3.9).

use super::fragment::fragment_color;
use super::fragment::FragState;
use super::setup::Plane;
use crate::texture::sample::{Coord, Sampler};
use crate::texture::{Stage, MAX_UNITS};

mod fast;
pub use fast::Fast;

/// Everything a textured triangle's pixels need besides the planes.
pub struct TexShader<'a> {
    stages: &'a [Stage],
    samplers: [Option<Sampler<'a>>; MAX_UNITS],
    /// Plane index of each stage's s (t, r, q follow).
    first: [usize; MAX_UNITS],
    color_sum: bool,
    flat: bool,
    /// Fog and the fog distance's plane.
    fog: Option<(super::fragment::Fog, usize)>,
    /// The 8-lane kernel, when the state is one it handles.
    fast: Option<fast::Fast<'a>>,
    /// Whether a sampler needs the λ of each quad's vector neighbour
    /// (`Sampler::sample_f32`).
    partners: bool,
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
        let samplers = std::array::from_fn(|i| {
            stages
                .get(i)
                .map(|s| Sampler::new(&s.obj, s.target, s.env.lod_bias))
        });
        let color_sum = st.varyings.color_sum;
        let fog = st.fog.zip(st.varyings.fog_plane());
        let partners = samplers.iter().flatten().any(Sampler::needs_partner);
        Some(TexShader {
            partners,
            stages,
            samplers,
            first,
            color_sum,
            flat,
            fog,
            fast: fast::Fast::new(stages, first[0], flat, color_sum, fog.is_some()),
        })
    }

    /// The 8-lane kernel, when the state is one it handles.
    pub fn fast(&self) -> Option<&Fast<'a>> {
        self.fast.as_ref()
    }

    /// Texture coordinates of stage `i` at pixel (x, y), divided by q.
    #[inline(always)]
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

    /// λ of every stage for the quad whose top-left pixel is (qx, qy).
    #[inline(always)]
    fn quad_lambda(&self, p: &[Plane], oow: &Plane, qx: f32, qy: f32) -> [f32; MAX_UNITS] {
        let mut l = [0.0; MAX_UNITS];
        for (i, s) in self.samplers.iter().enumerate() {
            if let Some(s) = s {
                l[i] = s.lambda(
                    self.coord(p, oow, i, qx, qy),
                    self.coord(p, oow, i, qx + 1.0, qy),
                    self.coord(p, oow, i, qx, qy + 1.0),
                );
            }
        }
        l
    }

    /// The fragment colours of a block of `BLOCK` pixels of row `y` from
    /// `x` (only the lanes in `mask`): the level of detail once per 2×2
    /// quad, from the finite differences at the quad's top-left pixel
    /// (FINDINGS §6.3: constant per quad), and, where a sampler needs it,
    /// that of the quad llvmpipe shades beside it in one vector (columns
    /// x & !3 … + 3, `Sampler::sample_f32`).
    #[inline(always)]
    pub fn shade_block<const BLOCK: usize>(
        &self,
        p: &[Plane],
        oow: &Plane,
        x: i32,
        y: i32,
        mask: u32,
        out: &mut [[u8; 4]; BLOCK],
    ) {
        if let (Some(f), Ok(out8)) = (
            &self.fast,
            <&mut [[u8; 4]; fast::N]>::try_from(&mut out[..]),
        ) {
            return f.shade(p, oow, x, y, out8);
        }
        let qy = (y & !1) as f32;
        let q0 = x & !1;
        let mut lod = [[0.0f32; MAX_UNITS]; BLOCK];
        let mut partner = [[0.0f32; MAX_UNITS]; BLOCK];
        let nq = ((x + BLOCK as i32 - 1 - q0) / 2 + 1) as usize;
        for (j, l) in lod.iter_mut().enumerate().take(nq.min(BLOCK)) {
            // Skip quads no covered lane belongs to.
            let qx = q0 + 2 * j as i32;
            let lanes = [qx - x, qx + 1 - x];
            if !lanes
                .iter()
                .any(|&k| (0..BLOCK as i32).contains(&k) && mask & (1 << k) != 0)
            {
                continue;
            }
            *l = self.quad_lambda(p, oow, qx as f32, qy);
            partner[j] = if self.partners {
                self.quad_lambda(p, oow, (qx ^ 2) as f32, qy)
            } else {
                *l
            };
        }
        let fy = y as f32;
        for (k, o) in out.iter_mut().enumerate() {
            if mask & (1 << k) == 0 {
                continue;
            }
            let px = x + k as i32;
            let fx = px as f32;
            let w = 1.0 / oow.eval(fx, fy);
            let attr = |k: usize| {
                if self.flat {
                    p[k].a0
                } else {
                    p[k].eval(fx, fy) * w
                }
            };
            let cf = [attr(0), attr(1), attr(2), attr(3)];
            let sec = if self.color_sum {
                [attr(4), attr(5), attr(6)]
            } else {
                [0.0; 3]
            };
            let j = ((px - q0) / 2) as usize;
            let mut coords = [([0.0; 3], 0.0, 0.0); MAX_UNITS];
            for (i, c) in coords.iter_mut().enumerate().take(self.stages.len()) {
                *c = (self.coord(p, oow, i, fx, fy), lod[j][i], partner[j][i]);
            }
            let z = self.fog.map_or(0.0, |(_, fp)| p[fp].eval(fx, fy) * w);
            *o = self.fragment(cf, sec, &coords, z);
        }
    }

    /// The fragment colour of a line or point: `attrs` holds the
    /// fragment's attributes (slot layout), `next` those one pixel further
    /// along the line's major axis (the same for a point, which then
    /// samples at magnification).
    pub fn shade_attrs(&self, attrs: &[f32], next: &[f32]) -> [u8; 4] {
        use super::setup::slot;
        let cf = [attrs[0], attrs[1], attrs[2], attrs[3]];
        let sec = if self.color_sum {
            [attrs[4], attrs[5], attrs[6]]
        } else {
            [0.0; 3]
        };
        let proj = |a: &[f32], u: usize| -> Coord {
            let b = slot::TEX + 4 * u;
            let iq = 1.0 / a[b + 3];
            [a[b] * iq, a[b + 1] * iq, a[b + 2] * iq]
        };
        let mut coords = [([0.0; 3], 0.0, 0.0); MAX_UNITS];
        for (i, (c, st)) in coords.iter_mut().zip(self.stages).enumerate() {
            let v = proj(attrs, st.unit);
            let lambda = self.samplers[i]
                .as_ref()
                .map_or(0.0, |s| s.lambda(v, proj(next, st.unit), v));
            // No neighbour quad here: its own λ stands for it.
            *c = (v, lambda, lambda);
        }
        self.fragment(cf, sec, &coords, attrs[slot::FOG])
    }

    /// Texturing of one fragment: every stage's texel (coordinates, λ and
    /// the vector neighbour's λ from `coords[stage]`), the environments in
    /// unit order, the colour sum.
    #[inline(always)]
    fn fragment(
        &self,
        cf: [f32; 4],
        sec: [f32; 3],
        coords: &[(Coord, f32, f32); MAX_UNITS],
        fog_z: f32,
    ) -> [u8; 4] {
        let mut texels: [Option<([f32; 4], crate::texture::format::BaseFormat)>; MAX_UNITS] =
            [None; MAX_UNITS];
        for (i, (s, sampler)) in self.stages.iter().zip(&self.samplers).enumerate() {
            let Some(sampler) = sampler else { continue };
            let (c, lambda, partner) = coords[i];
            texels[s.unit] = Some((sampler.sample_f32(c, lambda, partner), s.base));
        }
        let mut cp = cf;
        for s in self.stages {
            let (ct, base) = texels[s.unit].expect("sampled above");
            cp = s.env.apply(base, cf, cp, ct, &texels);
        }
        // The colour sum follows texturing (§3.9), fog follows both (§3.10).
        let a = |k: usize| if k < 4 { cp[k] } else { sec[k - 4] };
        fragment_color(
            a,
            self.color_sum,
            self.fog.as_ref().map(|(f, _)| (f, fog_z)),
        )
    }
}
