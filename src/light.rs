//! The lighting model (GL 1.5 §2.14): light sources, materials, the light
//! model and colour material as state, and the per-vertex lighting equation
//! evaluated over whole batches of vertices.
//!
//! Lighting runs once per glEnd (or array draw) over the batch, struct of
//! arrays: eye-space normals for every vertex first, eye positions only when
//! a positional light, a spotlight or the local viewer needs them, then one
//! pass per enabled light accumulating into the colour arrays.

use crate::enums::{ColorMaterialMode, Face};
use crate::math::Mat4;
use crate::tnl::Vertex;

/// GL_MAX_LIGHTS (Mesa: 8).
pub const MAX_LIGHTS: usize = 8;

/// One light source (GL 1.5 table 6.10), positions already in eye space.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LightSource {
    pub enabled: bool,
    pub ambient: [f32; 4],
    pub diffuse: [f32; 4],
    pub specular: [f32; 4],
    /// Eye coordinates (transformed by the modelview of the glLight call).
    pub position: [f32; 4],
    /// Eye coordinates (upper 3×3 of that modelview).
    pub spot_direction: [f32; 3],
    pub spot_exponent: f32,
    pub spot_cutoff: f32,
    /// Constant, linear, quadratic.
    pub attenuation: [f32; 3],
}

impl LightSource {
    /// The initial state of light `i` (GL 1.5 §2.14.1 table 2.10): light 0
    /// is white, the others black.
    pub fn new(i: usize) -> Self {
        let c = if i == 0 {
            [1.0; 4]
        } else {
            [0.0, 0.0, 0.0, 1.0]
        };
        LightSource {
            enabled: false,
            ambient: [0.0, 0.0, 0.0, 1.0],
            diffuse: c,
            specular: c,
            position: [0.0, 0.0, 1.0, 0.0],
            spot_direction: [0.0, 0.0, -1.0],
            spot_exponent: 0.0,
            spot_cutoff: 180.0,
            attenuation: [1.0, 0.0, 0.0],
        }
    }
}

/// Material parameters of one face (table 6.9).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Material {
    pub ambient: [f32; 4],
    pub diffuse: [f32; 4],
    pub specular: [f32; 4],
    pub emission: [f32; 4],
    pub shininess: f32,
    /// Ambient, diffuse, specular colour indexes (stored for glGet only:
    /// softgl is RGBA-only).
    pub indexes: [f32; 3],
}

impl Default for Material {
    fn default() -> Self {
        Material {
            ambient: [0.2, 0.2, 0.2, 1.0],
            diffuse: [0.8, 0.8, 0.8, 1.0],
            specular: [0.0, 0.0, 0.0, 1.0],
            emission: [0.0, 0.0, 0.0, 1.0],
            shininess: 0.0,
            indexes: [0.0, 1.0, 1.0],
        }
    }
}

impl Material {
    /// Sets the parameter(s) `mode` tracks to `c` (GL 1.5 §2.14.3).
    pub fn track(&mut self, mode: ColorMaterialMode, c: [f32; 4]) {
        match mode {
            ColorMaterialMode::Ambient => self.ambient = c,
            ColorMaterialMode::Diffuse => self.diffuse = c,
            ColorMaterialMode::Specular => self.specular = c,
            ColorMaterialMode::Emission => self.emission = c,
            ColorMaterialMode::AmbientAndDiffuse => {
                self.ambient = c;
                self.diffuse = c;
            }
        }
    }
}

/// The lighting attribute group (tables 6.9–6.11).
#[derive(Clone, Debug, PartialEq)]
pub struct Lighting {
    pub enabled: bool,
    pub lights: [LightSource; MAX_LIGHTS],
    /// Front and back material.
    pub material: [Material; 2],
    pub model_ambient: [f32; 4],
    pub local_viewer: bool,
    pub two_side: bool,
    /// GL_SEPARATE_SPECULAR_COLOR (else GL_SINGLE_COLOR).
    pub separate_specular: bool,
    pub color_material: bool,
    pub color_material_face: Face,
    pub color_material_mode: ColorMaterialMode,
    pub normalize: bool,
    pub rescale_normal: bool,
}

impl Default for Lighting {
    fn default() -> Self {
        Lighting {
            enabled: false,
            lights: std::array::from_fn(LightSource::new),
            material: [Material::default(); 2],
            model_ambient: [0.2, 0.2, 0.2, 1.0],
            local_viewer: false,
            two_side: false,
            separate_specular: false,
            color_material: false,
            color_material_face: Face::FrontAndBack,
            color_material_mode: ColorMaterialMode::AmbientAndDiffuse,
            normalize: false,
            rescale_normal: false,
        }
    }
}

impl Lighting {
    /// Faces (0 front, 1 back) colour material applies to.
    pub fn tracked_faces(&self) -> &'static [usize] {
        match self.color_material_face {
            Face::Front => &[0],
            Face::Back => &[1],
            Face::FrontAndBack => &[0, 1],
        }
    }

    /// Copies `c` into the tracked material parameters when colour material
    /// is on: the material follows the current colour "at all times"
    /// (GL 1.5 §2.14.3).
    pub fn track_color(&mut self, c: [f32; 4]) {
        if self.color_material {
            let mode = self.color_material_mode;
            for &f in self.tracked_faces() {
                self.material[f].track(mode, c);
            }
        }
    }
}

/// A run of vertices lit with one material pair: `start` is the first
/// vertex index it applies to (glMaterial between glBegin and glEnd starts
/// a new run).
#[derive(Clone, Copy, Debug)]
pub struct MaterialRun {
    pub start: usize,
    pub material: [Material; 2],
}

/// The colours lighting produces for one vertex and face: primary RGBA and
/// secondary RGB, already clamped to [0,1] (§2.14.8).
pub type LitColor = [f32; 7];

/// Products of a material's and a light's colours (RGB), the constant
/// factors of the lighting equation's three terms.
#[derive(Clone, Copy, Debug, Default)]
struct Products {
    amb: [f32; 3],
    dif: [f32; 3],
    spc: [f32; 3],
}

impl Products {
    fn new(m: &Material, s: &LightSource) -> Self {
        let p = |a: [f32; 4], b: [f32; 4]| [a[0] * b[0], a[1] * b[1], a[2] * b[2]];
        Products {
            amb: p(m.ambient, s.ambient),
            dif: p(m.diffuse, s.diffuse),
            spc: p(m.specular, s.specular),
        }
    }
}

/// Per-batch constants of one enabled light, in eye space.
struct LightSetup {
    /// Positional: eye position (dehomogenized); directional: unit VP.
    pos: [f32; 3],
    positional: bool,
    /// Unit half vector for a directional light with an infinite viewer.
    h_inf: [f32; 3],
    /// Unit spot direction, cos(cutoff), exponent; None for cutoff 180.
    spot: Option<([f32; 3], f32, f32)>,
    att: [f32; 3],
    src: LightSource,
}

fn dot3(a: [f32; 3], b: [f32; 3]) -> f32 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn normalize3(v: [f32; 3]) -> [f32; 3] {
    let len2 = dot3(v, v);
    if len2 > 0.0 {
        let s = 1.0 / len2.sqrt();
        [v[0] * s, v[1] * s, v[2] * s]
    } else {
        v
    }
}

/// The matrix normals are transformed with: the transpose of the inverse
/// of the modelview's upper 3×3 (GL 1.5 §2.11.3), rows of `n_eye = N·n`.
/// A singular modelview gives zero normals (Mesa leaves its inverse
/// undefined too).
pub fn normal_matrix(mv: &Mat4) -> [[f32; 3]; 3] {
    let m = |r: usize, c: usize| mv.at(r, c) as f64;
    let cof = |r: usize, c: usize| {
        let (r0, r1) = ((r + 1) % 3, (r + 2) % 3);
        let (c0, c1) = ((c + 1) % 3, (c + 2) % 3);
        m(r0, c0) * m(r1, c1) - m(r0, c1) * m(r1, c0)
    };
    let det = m(0, 0) * cof(0, 0) + m(0, 1) * cof(0, 1) + m(0, 2) * cof(0, 2);
    if det == 0.0 || !det.is_finite() {
        return [[0.0; 3]; 3];
    }
    // inverse(i, j) = cof(j, i) / det, and N = inverse^T, so N(i, j) = cof(i, j) / det.
    std::array::from_fn(|i| std::array::from_fn(|j| (cof(i, j) / det) as f32))
}

/// GL_RESCALE_NORMAL's factor: 1 / |third row of the inverse's upper 3×3|
/// (GL 1.5 §2.11.3), i.e. 1 / |third column of N|.
pub fn rescale_factor(n: &[[f32; 3]; 3]) -> f32 {
    let l2 = n[0][2] * n[0][2] + n[1][2] * n[1][2] + n[2][2] * n[2][2];
    if l2 > 0.0 {
        1.0 / l2.sqrt()
    } else {
        1.0
    }
}

/// Everything one batch's lighting needs, captured from the state.
pub struct Lighter {
    lights: Vec<LightSetup>,
    mv: Mat4,
    normal: [[f32; 3]; 3],
    normalize: bool,
    rescale: Option<f32>,
    needs_eye: bool,
    local_viewer: bool,
    two_side: bool,
    separate_specular: bool,
    model_ambient: [f32; 4],
    color_material: Option<(ColorMaterialMode, &'static [usize])>,
}

impl Lighter {
    pub fn new(l: &Lighting, mv: &Mat4) -> Self {
        let normal = normal_matrix(mv);
        let mut needs_eye = l.local_viewer;
        let lights: Vec<LightSetup> = l
            .lights
            .iter()
            .filter(|s| s.enabled)
            .map(|s| {
                let p = s.position;
                let positional = p[3] != 0.0;
                let pos = if positional {
                    [p[0] / p[3], p[1] / p[3], p[2] / p[3]]
                } else {
                    normalize3([p[0], p[1], p[2]])
                };
                let h_inf = normalize3([pos[0], pos[1], pos[2] + 1.0]);
                let spot = (s.spot_cutoff != 180.0).then(|| {
                    let cos = (s.spot_cutoff as f64).to_radians().cos() as f32;
                    (normalize3(s.spot_direction), cos, s.spot_exponent)
                });
                needs_eye |= positional || spot.is_some();
                LightSetup {
                    pos,
                    positional,
                    h_inf,
                    spot,
                    att: s.attenuation,
                    src: *s,
                }
            })
            .collect();
        // GL_NORMALIZE wins over GL_RESCALE_NORMAL: normalizing already
        // gives unit normals (§2.11.3).
        let rescale = (l.rescale_normal && !l.normalize).then(|| rescale_factor(&normal));
        Lighter {
            lights,
            mv: *mv,
            normal,
            normalize: l.normalize,
            rescale,
            needs_eye,
            local_viewer: l.local_viewer,
            two_side: l.two_side,
            separate_specular: l.separate_specular,
            model_ambient: l.model_ambient,
            color_material: l
                .color_material
                .then(|| (l.color_material_mode, l.tracked_faces())),
        }
    }

    /// Lights a batch; material runs in vertex order (the first starts at
    /// 0). Writes the front colours, and the back colours when two-sided
    /// lighting is on.
    pub fn shade(
        &self,
        verts: &[Vertex],
        runs: &[MaterialRun],
        front: &mut Vec<LitColor>,
        back: &mut Vec<LitColor>,
    ) {
        let n = verts.len();
        // Eye-space normals.
        let nm = &self.normal;
        let mut eye_n: Vec<[f32; 3]> = verts
            .iter()
            .map(|v| {
                let v = v.normal;
                let t =
                    std::array::from_fn(|i| nm[i][0] * v[0] + nm[i][1] * v[1] + nm[i][2] * v[2]);
                if self.normalize {
                    normalize3(t)
                } else if let Some(f) = self.rescale {
                    t.map(|c| c * f)
                } else {
                    t
                }
            })
            .collect();
        // Eye positions, dehomogenized.
        let eye: Vec<[f32; 3]> = if self.needs_eye {
            verts
                .iter()
                .map(|v| {
                    let e = self.mv.transform(v.obj);
                    if e[3] != 0.0 && e[3] != 1.0 {
                        [e[0] / e[3], e[1] / e[3], e[2] / e[3]]
                    } else {
                        [e[0], e[1], e[2]]
                    }
                })
                .collect()
        } else {
            Vec::new()
        };
        front.clear();
        back.clear();
        front.resize(n, [0.0; 7]);
        if self.two_side {
            back.resize(n, [0.0; 7]);
        }
        let faces = if self.two_side { 2 } else { 1 };
        for (ri, run) in runs.iter().enumerate() {
            let end = runs.get(ri + 1).map_or(n, |r| r.start).min(n);
            let range = run.start.min(end)..end;
            for face in 0..faces {
                let out = if face == 0 {
                    &mut front[range.clone()]
                } else {
                    &mut back[range.clone()]
                };
                if face == 1 {
                    for v in &mut eye_n[range.clone()] {
                        *v = v.map(|c| -c);
                    }
                }
                self.shade_face(
                    face,
                    &run.material[face],
                    &eye_n[range.clone()],
                    if eye.is_empty() {
                        &[]
                    } else {
                        &eye[range.clone()]
                    },
                    &verts[range.clone()],
                    out,
                );
                if face == 1 {
                    for v in &mut eye_n[range.clone()] {
                        *v = v.map(|c| -c);
                    }
                }
            }
        }
    }

    /// The lighting equation of GL 1.5 §2.14.1 for one face over a run:
    ///
    /// c = e_cm + a_cm·a_cs + Σ att·spot·(a_cm·a_cl + (n⊙VP)·d_cm·d_cl
    ///     + f·(n⊙ĥ)^s_rm·s_cm·s_cl),
    ///
    /// with f = 1 iff n·VP > 0 and 0⁰ = 1 (FINDINGS §8); the specular sum
    /// goes to the secondary colour under GL_SEPARATE_SPECULAR_COLOR
    /// (§2.14.1, "c_sec"). Alpha is the diffuse material alpha.
    fn shade_face(
        &self,
        face: usize,
        mat: &Material,
        eye_n: &[[f32; 3]],
        eye: &[[f32; 3]],
        verts: &[Vertex],
        out: &mut [LitColor],
    ) {
        let track = self
            .color_material
            .filter(|(_, faces)| faces.contains(&face))
            .map(|(mode, _)| mode);
        let mut m = *mat;
        let mut prods = [Products::default(); MAX_LIGHTS];
        let fill = |m: &Material, prods: &mut [Products; MAX_LIGHTS]| {
            for (p, l) in prods.iter_mut().zip(&self.lights) {
                *p = Products::new(m, &l.src);
            }
        };
        fill(&m, &mut prods);
        for (i, o) in out.iter_mut().enumerate() {
            if let Some(mode) = track {
                // The material differs per vertex: its products too.
                m.track(mode, verts[i].color);
                fill(&m, &mut prods);
            }
            let n = eye_n[i];
            let mut pri = [0, 1, 2].map(|k| m.emission[k] + m.ambient[k] * self.model_ambient[k]);
            let mut sec = [0.0f32; 3];
            for (l, p) in self.lights.iter().zip(&prods) {
                let (vp, att) = if l.positional {
                    let v = eye[i];
                    let d = [l.pos[0] - v[0], l.pos[1] - v[1], l.pos[2] - v[2]];
                    let dist = dot3(d, d).sqrt();
                    let inv = if dist > 0.0 { 1.0 / dist } else { 0.0 };
                    let vp = d.map(|c| c * inv);
                    let k = l.att;
                    (vp, 1.0 / (k[0] + k[1] * dist + k[2] * dist * dist))
                } else {
                    (l.pos, 1.0)
                };
                let mut factor = att;
                if let Some((dir, cos_cut, exp)) = l.spot {
                    let sd = -dot3(vp, dir);
                    if sd < cos_cut {
                        continue;
                    }
                    factor *= sd.max(0.0).powf(exp);
                }
                let ndotl = dot3(n, vp);
                let (mut d, mut sp) = (0.0f32, 0.0f32);
                if ndotl > 0.0 {
                    d = ndotl;
                    let h = if l.positional || self.local_viewer {
                        let ve = if self.local_viewer {
                            normalize3(eye[i].map(|c| -c))
                        } else {
                            [0.0, 0.0, 1.0]
                        };
                        normalize3([vp[0] + ve[0], vp[1] + ve[1], vp[2] + ve[2]])
                    } else {
                        l.h_inf
                    };
                    sp = dot3(n, h).max(0.0).powf(m.shininess);
                }
                let spec_out = if self.separate_specular {
                    &mut sec
                } else {
                    &mut pri
                };
                for (o, s) in spec_out.iter_mut().zip(p.spc) {
                    *o += factor * (sp * s);
                }
                for ((o, a), df) in pri.iter_mut().zip(p.amb).zip(p.dif) {
                    *o += factor * (a + d * df);
                }
            }
            let c = |x: f32| x.clamp(0.0, 1.0);
            *o = [
                c(pri[0]),
                c(pri[1]),
                c(pri[2]),
                c(m.diffuse[3]),
                c(sec[0]),
                c(sec[1]),
                c(sec[2]),
            ];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn vtx(obj: [f32; 4], normal: [f32; 3], color: [f32; 4]) -> Vertex {
        Vertex { obj, color, normal }
    }

    fn lit(l: &Lighting, mv: &Mat4, obj: [f32; 4], n: [f32; 3]) -> (LitColor, LitColor) {
        let lt = Lighter::new(l, mv);
        let (mut f, mut b) = (Vec::new(), Vec::new());
        let runs = [MaterialRun {
            start: 0,
            material: l.material,
        }];
        lt.shade(&[vtx(obj, n, [1.0; 4])], &runs, &mut f, &mut b);
        (f[0], b.first().copied().unwrap_or([0.0; 7]))
    }

    fn close(a: &[f32], b: &[f32]) {
        for (x, y) in a.iter().zip(b) {
            assert!((x - y).abs() < 1e-5, "{a:?} vs {b:?}");
        }
    }

    fn one_light() -> Lighting {
        let mut l = Lighting {
            enabled: true,
            ..Default::default()
        };
        l.lights[0].enabled = true;
        l
    }

    #[test]
    fn default_state_is_the_spec_table() {
        let l = Lighting::default();
        assert_eq!(l.lights[0].diffuse, [1.0; 4]);
        assert_eq!(l.lights[1].diffuse, [0.0, 0.0, 0.0, 1.0]);
        assert_eq!(l.material[0].diffuse, [0.8, 0.8, 0.8, 1.0]);
        assert_eq!(l.model_ambient, [0.2, 0.2, 0.2, 1.0]);
    }

    #[test]
    fn default_light_on_facing_normal() {
        // e 0 + a_cm·a_cs = 0.04; light 0 directional along +z, n·VP = 1:
        // diffuse 0.8, specular material is black.
        let (f, _) = lit(
            &one_light(),
            &Mat4::IDENTITY,
            [0.0, 0.0, 0.0, 1.0],
            [0.0, 0.0, 1.0],
        );
        close(&f, &[0.84, 0.84, 0.84, 1.0, 0.0, 0.0, 0.0]);
    }

    #[test]
    fn lambert_cosine() {
        let mut l = one_light();
        l.model_ambient = [0.0; 4];
        l.material[0].ambient = [0.0; 4];
        l.lights[0].position = [0.0, 0.6, 0.8, 0.0];
        let (f, _) = lit(&l, &Mat4::IDENTITY, [0.0; 4], [0.0, 0.0, 1.0]);
        close(&f[..3], &[0.8 * 0.8; 3]);
    }

    #[test]
    fn specular_half_vector_and_shininess() {
        // Light direction (0, 0.6, 0.8), infinite viewer: ĥ = normalize(0,0.6,1.8).
        let mut l = one_light();
        l.model_ambient = [0.0; 4];
        l.material[0] = Material {
            ambient: [0.0; 4],
            diffuse: [0.0, 0.0, 0.0, 1.0],
            specular: [1.0, 0.5, 0.25, 1.0],
            shininess: 10.0,
            ..Default::default()
        };
        l.lights[0].position = [0.0, 0.6, 0.8, 0.0];
        let (f, _) = lit(&l, &Mat4::IDENTITY, [0.0; 4], [0.0, 0.0, 1.0]);
        let ndoth = 1.8f32 / (0.36f32 + 3.24).sqrt();
        let s = ndoth.powf(10.0);
        close(&f[..3], &[s, 0.5 * s, 0.25 * s]);
    }

    #[test]
    fn shininess_zero_gives_full_specular_when_lit() {
        // FINDINGS §8: n·l = 0.6, n·h < 0 still gives 0⁰ = 1.
        let mut l = one_light();
        l.model_ambient = [0.0; 4];
        l.material[0] = Material {
            ambient: [0.0; 4],
            diffuse: [0.0, 0.0, 0.0, 1.0],
            specular: [1.0, 0.5, 0.25, 1.0],
            shininess: 0.0,
            ..Default::default()
        };
        // Normal tilted so n·VP = 0.6 with VP = +z, and n·ĥ = n·z = 0.6 > 0:
        // any positive n·l gives (n⊙ĥ)⁰ = 1.
        l.lights[0].position = [0.0, 0.0, 1.0, 0.0];
        let (f, _) = lit(&l, &Mat4::IDENTITY, [0.0; 4], [0.8, 0.0, 0.6]);
        close(&f[..3], &[1.0, 0.5, 0.25]);
        // Facing away: nothing.
        let (f, _) = lit(&l, &Mat4::IDENTITY, [0.0; 4], [0.0, 0.0, -1.0]);
        close(&f[..3], &[0.0; 3]);
    }

    #[test]
    fn attenuation_and_spot() {
        let mut l = one_light();
        l.model_ambient = [0.0; 4];
        l.material[0].ambient = [0.0; 4];
        l.material[0].diffuse = [1.0; 4];
        l.lights[0].position = [0.0, 0.0, 2.0, 1.0];
        l.lights[0].attenuation = [1.0, 0.5, 0.25];
        // Vertex at origin, d = 2: att = 1 / (1 + 1 + 1).
        let (f, _) = lit(&l, &Mat4::IDENTITY, [0.0, 0.0, 0.0, 1.0], [0.0, 0.0, 1.0]);
        close(&f[..3], &[1.0 / 3.0; 3]);
        // Spot pointing at the vertex, exponent 2, cutoff 30: spot = 1.
        l.lights[0].attenuation = [1.0, 0.0, 0.0];
        l.lights[0].spot_cutoff = 30.0;
        l.lights[0].spot_exponent = 2.0;
        let (f, _) = lit(&l, &Mat4::IDENTITY, [0.0, 0.0, 0.0, 1.0], [0.0, 0.0, 1.0]);
        close(&f[..3], &[1.0; 3]);
        // Vertex at (1,0,0): light→vertex (1,0,-2)/√5, cos = 2/√5 = 0.894 ≥
        // cos 30° = 0.866: spot = 0.8; n·VP = 2/√5.
        let (f, _) = lit(&l, &Mat4::IDENTITY, [1.0, 0.0, 0.0, 1.0], [0.0, 0.0, 1.0]);
        let c = 2.0 / 5f32.sqrt();
        close(&f[..3], &[0.8 * c; 3]);
        // Outside the cone (x = 2: cos = 0.707): nothing, not even ambient.
        l.lights[0].ambient = [1.0; 4];
        l.material[0].ambient = [1.0; 4];
        let (f, _) = lit(&l, &Mat4::IDENTITY, [2.0, 0.0, 0.0, 1.0], [0.0, 0.0, 1.0]);
        close(&f[..3], &[0.0; 3]);
    }

    #[test]
    fn two_sided_uses_back_material_and_reversed_normal() {
        let mut l = one_light();
        l.two_side = true;
        l.model_ambient = [0.0; 4];
        for m in &mut l.material {
            m.ambient = [0.0; 4];
        }
        l.material[1].diffuse = [0.0, 1.0, 0.0, 0.5];
        let (f, b) = lit(&l, &Mat4::IDENTITY, [0.0; 4], [0.0, 0.0, -1.0]);
        close(&f[..4], &[0.0, 0.0, 0.0, 1.0]);
        close(&b[..4], &[0.0, 1.0, 0.0, 0.5]);
    }

    #[test]
    fn separate_specular_goes_to_secondary() {
        let mut l = one_light();
        l.separate_specular = true;
        l.material[0].specular = [1.0; 4];
        let (f, _) = lit(&l, &Mat4::IDENTITY, [0.0; 4], [0.0, 0.0, 1.0]);
        close(&f, &[0.84, 0.84, 0.84, 1.0, 1.0, 1.0, 1.0]);
    }

    #[test]
    fn normals_use_inverse_transpose_and_rescale() {
        // A non-uniform scale: the normal of the plane x + y = 0 stays
        // perpendicular to the scaled plane.
        let mv = Mat4::IDENTITY.scale(2.0, 1.0, 1.0);
        let n = normal_matrix(&mv);
        close(&n[0], &[0.5, 0.0, 0.0]);
        close(&n[1], &[0.0, 1.0, 0.0]);
        // Uniform scale 2: rescale factor 2 turns N·n back into unit length.
        let n = normal_matrix(&Mat4::IDENTITY.scale(2.0, 2.0, 2.0));
        assert!((rescale_factor(&n) - 2.0).abs() < 1e-6);
    }

    #[test]
    fn color_material_tracks_vertex_colour() {
        let mut l = one_light();
        l.color_material = true;
        l.model_ambient = [0.0; 4];
        let lt = Lighter::new(&l, &Mat4::IDENTITY);
        let (mut f, mut b) = (Vec::new(), Vec::new());
        let runs = [MaterialRun {
            start: 0,
            material: l.material,
        }];
        lt.shade(
            &[
                vtx([0.0; 4], [0.0, 0.0, 1.0], [1.0, 0.0, 0.0, 0.5]),
                vtx([0.0; 4], [0.0, 0.0, 1.0], [0.0, 0.5, 0.0, 1.0]),
            ],
            &runs,
            &mut f,
            &mut b,
        );
        close(&f[0][..4], &[1.0, 0.0, 0.0, 0.5]);
        close(&f[1][..4], &[0.0, 0.5, 0.0, 1.0]);
    }

    #[test]
    fn material_runs_split_the_batch() {
        let l = one_light();
        let mut red = l.material;
        red[0].diffuse = [1.0, 0.0, 0.0, 1.0];
        red[0].ambient = [0.0; 4];
        let runs = [
            MaterialRun {
                start: 0,
                material: l.material,
            },
            MaterialRun {
                start: 1,
                material: red,
            },
        ];
        let lt = Lighter::new(&l, &Mat4::IDENTITY);
        let (mut f, mut b) = (Vec::new(), Vec::new());
        lt.shade(
            &[vtx([0.0; 4], [0.0, 0.0, 1.0], [1.0; 4]); 2],
            &runs,
            &mut f,
            &mut b,
        );
        close(&f[0][..3], &[0.84; 3]);
        close(&f[1][..3], &[1.0, 0.0, 0.0]);
    }
}
