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

#[inline(always)]
fn dot3(a: [f32; 3], b: [f32; 3]) -> f32 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

#[inline(always)]
fn normalize3(v: [f32; 3]) -> [f32; 3] {
    let len2 = dot3(v, v);
    let s = if len2 > 0.0 { 1.0 / len2.sqrt() } else { 1.0 };
    [v[0] * s, v[1] * s, v[2] * s]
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

/// The transformation of normals to eye space (GL 1.5 §2.11.3): the
/// inverse transpose of the modelview, then GL_NORMALIZE or
/// GL_RESCALE_NORMAL. Lighting and texture coordinate generation share it.
#[derive(Clone, Copy, Debug)]
pub struct NormalXform {
    m: [[f32; 3]; 3],
    normalize: bool,
    rescale: Option<f32>,
}

impl NormalXform {
    pub fn new(l: &Lighting, mv: &Mat4) -> Self {
        let m = normal_matrix(mv);
        // GL_NORMALIZE wins over GL_RESCALE_NORMAL: normalizing already
        // gives unit normals.
        let rescale = (l.rescale_normal && !l.normalize).then(|| rescale_factor(&m));
        NormalXform {
            m,
            normalize: l.normalize,
            rescale,
        }
    }

    #[inline]
    pub fn apply(&self, v: [f32; 3]) -> [f32; 3] {
        let nm = &self.m;
        let t: [f32; 3] =
            std::array::from_fn(|r| nm[r][0] * v[0] + nm[r][1] * v[1] + nm[r][2] * v[2]);
        if self.normalize {
            normalize3(t)
        } else if let Some(f) = self.rescale {
            t.map(|c| c * f)
        } else {
            t
        }
    }
}

/// Everything one batch's lighting needs, captured from the state.
pub struct Lighter {
    lights: Vec<LightSetup>,
    mv: Mat4,
    xform: NormalXform,
    needs_eye: bool,
    local_viewer: bool,
    two_side: bool,
    separate_specular: bool,
    model_ambient: [f32; 4],
    color_material: Option<(ColorMaterialMode, &'static [usize])>,
}

impl Lighter {
    pub fn new(l: &Lighting, mv: &Mat4) -> Self {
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
        Lighter {
            lights,
            mv: *mv,
            xform: NormalXform::new(l, mv),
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
    // SoA loops write the same index of several arrays.
    #[allow(clippy::needless_range_loop)]
    pub fn shade(
        &self,
        verts: &[Vertex],
        runs: &[MaterialRun],
        front: &mut Vec<LitColor>,
        back: &mut Vec<LitColor>,
    ) {
        self.shade_with(verts, runs, front, back, &mut LightScratch::default())
    }

    /// [`Self::shade`] with the working arrays in `scratch`, kept by the
    /// caller so that small batches do not allocate them each time.
    pub fn shade_with(
        &self,
        verts: &[Vertex],
        runs: &[MaterialRun],
        front: &mut Vec<LitColor>,
        back: &mut Vec<LitColor>,
        scratch: &mut LightScratch,
    ) {
        if crate::cpu::has_fma() {
            // SAFETY: the CPU has FMA, SSE4.1 and AVX2 (checked at run time).
            unsafe { self.shade_fma(verts, runs, front, back, &mut scratch.0) }
        } else {
            self.shade_soa(verts, runs, front, back, &mut scratch.0)
        }
    }

    /// [`Self::shade_soa`] compiled for AVX2: the same operations on wider
    /// vectors (nothing here is a `mul_add`, and Rust does not contract).
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "fma,sse4.1,avx2")]
    unsafe fn shade_fma(
        &self,
        verts: &[Vertex],
        runs: &[MaterialRun],
        front: &mut Vec<LitColor>,
        back: &mut Vec<LitColor>,
        s: &mut Soa,
    ) {
        self.shade_soa(verts, runs, front, back, s)
    }

    #[cfg(not(target_arch = "x86_64"))]
    unsafe fn shade_fma(
        &self,
        verts: &[Vertex],
        runs: &[MaterialRun],
        front: &mut Vec<LitColor>,
        back: &mut Vec<LitColor>,
        s: &mut Soa,
    ) {
        self.shade_soa(verts, runs, front, back, s)
    }

    #[allow(clippy::needless_range_loop)]
    #[inline(always)]
    fn shade_soa(
        &self,
        verts: &[Vertex],
        runs: &[MaterialRun],
        front: &mut Vec<LitColor>,
        back: &mut Vec<LitColor>,
        s: &mut Soa,
    ) {
        let n = verts.len();
        s.prepare(n);
        let s = &mut *s;
        for (i, v) in verts.iter().enumerate() {
            let t = self.xform.apply(v.normal);
            for k in 0..3 {
                s.n[k][i] = t[k];
            }
        }
        // Eye positions, dehomogenized, where a light needs them.
        if self.needs_eye {
            for (i, v) in verts.iter().enumerate() {
                let e = self.mv.transform(v.obj);
                let w = if e[3] != 0.0 { e[3] } else { 1.0 };
                for k in 0..3 {
                    s.e[k][i] = if w == 1.0 { e[k] } else { e[k] / w };
                }
            }
        }
        front.clear();
        back.clear();
        let faces = if self.two_side { 2 } else { 1 };
        for face in 0..faces {
            self.fill_materials(face, verts, runs, s);
            let sign = if face == 0 { 1.0 } else { -1.0 };
            for (k, acc) in s.pri.iter_mut().enumerate() {
                for i in 0..n {
                    acc[i] = s.emi[k][i] + s.amb[k][i] * self.model_ambient[k];
                }
            }
            for acc in &mut s.sec {
                acc.iter_mut().for_each(|c| *c = 0.0);
            }
            for l in &self.lights {
                match (l.positional, l.spot.is_some(), self.local_viewer) {
                    (false, false, false) => accumulate::<false, false, false>(self, l, sign, s),
                    (false, false, true) => accumulate::<false, false, true>(self, l, sign, s),
                    (false, true, false) => accumulate::<false, true, false>(self, l, sign, s),
                    (false, true, true) => accumulate::<false, true, true>(self, l, sign, s),
                    (true, false, false) => accumulate::<true, false, false>(self, l, sign, s),
                    (true, false, true) => accumulate::<true, false, true>(self, l, sign, s),
                    (true, true, false) => accumulate::<true, true, false>(self, l, sign, s),
                    (true, true, true) => accumulate::<true, true, true>(self, l, sign, s),
                }
            }
            let out = if face == 0 { &mut *front } else { &mut *back };
            let c = |x: f32| x.clamp(0.0, 1.0);
            // Cut to n first, so that the loop has no bounds checks.
            let [p0, p1, p2] = [&s.pri[0][..n], &s.pri[1][..n], &s.pri[2][..n]];
            let [s0, s1, s2] = [&s.sec[0][..n], &s.sec[1][..n], &s.sec[2][..n]];
            let al = &s.alpha[..n];
            out.reserve(n);
            for i in 0..n {
                out.push([
                    c(p0[i]),
                    c(p1[i]),
                    c(p2[i]),
                    c(al[i]),
                    c(s0[i]),
                    c(s1[i]),
                    c(s2[i]),
                ]);
            }
        }
    }

    /// The material of every vertex for `face`: its run's, with the
    /// tracked parameters taken from the vertex colour under colour
    /// material (§2.14.3).
    #[allow(clippy::needless_range_loop)]
    #[inline(always)]
    fn fill_materials(&self, face: usize, verts: &[Vertex], runs: &[MaterialRun], s: &mut Soa) {
        let n = verts.len();
        let track = self
            .color_material
            .filter(|(_, faces)| faces.contains(&face))
            .map(|(mode, _)| mode);
        for (ri, run) in runs.iter().enumerate() {
            let end = runs.get(ri + 1).map_or(n, |r| r.start).min(n);
            let start = run.start.min(end);
            if track.is_none() {
                // One material for the whole run.
                let m = &run.material[face];
                for k in 0..3 {
                    s.amb[k][start..end].fill(m.ambient[k]);
                    s.dif[k][start..end].fill(m.diffuse[k]);
                    s.spc[k][start..end].fill(m.specular[k]);
                    s.emi[k][start..end].fill(m.emission[k]);
                }
                s.alpha[start..end].fill(m.diffuse[3]);
                s.shin[start..end].fill(m.shininess);
                continue;
            }
            for i in start..end {
                let mut m = run.material[face];
                if let Some(mode) = track {
                    m.track(mode, verts[i].color);
                }
                for k in 0..3 {
                    s.amb[k][i] = m.ambient[k];
                    s.dif[k][i] = m.diffuse[k];
                    s.spc[k][i] = m.specular[k];
                    s.emi[k][i] = m.emission[k];
                }
                s.alpha[i] = m.diffuse[3];
                s.shin[i] = m.shininess;
            }
        }
    }
}

/// Struct-of-arrays working set of one batch: eye normals and positions,
/// per-vertex material, and the colour sums.
#[derive(Default)]
struct Soa {
    n: [Vec<f32>; 3],
    e: [Vec<f32>; 3],
    amb: [Vec<f32>; 3],
    dif: [Vec<f32>; 3],
    spc: [Vec<f32>; 3],
    emi: [Vec<f32>; 3],
    alpha: Vec<f32>,
    shin: Vec<f32>,
    pri: [Vec<f32>; 3],
    sec: [Vec<f32>; 3],
}

impl Soa {
    /// Zeroed arrays for `n` vertices, padded to whole chunks of lanes
    /// (reusing the allocations of earlier batches).
    fn prepare(&mut self, n: usize) {
        let len = n.div_ceil(LANES) * LANES;
        let Soa {
            n,
            e,
            amb,
            dif,
            spc,
            emi,
            alpha,
            shin,
            pri,
            sec,
        } = self;
        let arrays = [n, e, amb, dif, spc, emi, pri, sec]
            .into_iter()
            .flat_map(|a| a.iter_mut())
            .chain([alpha, shin]);
        for v in arrays {
            v.clear();
            v.resize(len, 0.0);
        }
    }
}

/// The lighting working set a context keeps between batches.
#[derive(Default)]
pub struct LightScratch(Soa);

/// Lanes of the lighting loops: the SoA arrays are padded to a multiple,
/// and each chunk is processed as fixed-size arrays the compiler vectorizes.
const LANES: usize = 8;

type Lanes = [f32; LANES];

#[inline(always)]
fn lanes(v: &[f32], base: usize) -> &Lanes {
    v[base..base + LANES].try_into().unwrap()
}

#[inline(always)]
fn lanes_mut(v: &mut [f32], base: usize) -> &mut Lanes {
    (&mut v[base..base + LANES]).try_into().unwrap()
}

/// One light's contribution to every vertex of the batch — the lighting
/// equation of GL 1.5 §2.14.1:
///
/// c = e_cm + a_cm·a_cs + Σ att·spot·(a_cm·a_cl + (n⊙VP)·d_cm·d_cl
///     + f·(n⊙ĥ)^s_rm·s_cm·s_cl),
///
/// with f = 1 iff n·VP > 0 and 0⁰ = 1 (FINDINGS §8); the specular sum goes
/// to the secondary colour under GL_SEPARATE_SPECULAR_COLOR (§2.14.1). The
/// per-vertex body is branch-free (one variant per light kind), so each
/// chunk of lanes vectorizes.
#[allow(clippy::needless_range_loop)]
#[inline(always)]
fn accumulate<const POSITIONAL: bool, const SPOT: bool, const LOCAL: bool>(
    lt: &Lighter,
    l: &LightSetup,
    sign: f32,
    s: &mut Soa,
) {
    let src = &l.src;
    let (spot_dir, cos_cut, spot_exp) = l.spot.unwrap_or(([0.0; 3], 0.0, 0.0));
    let [k0, k1, k2] = l.att;
    let separate = lt.separate_specular;
    let len = s.alpha.len();
    for base in (0..len).step_by(LANES) {
        let nn = [0, 1, 2].map(|k| *lanes(&s.n[k], base));
        let e = [0, 1, 2].map(|k| *lanes(&s.e[k], base));
        let shin = *lanes(&s.shin, base);
        let mut diff_w = [0.0f32; LANES];
        let mut spec_w = [0.0f32; LANES];
        let mut factor = [0.0f32; LANES];
        for j in 0..LANES {
            let (vp, att) = if POSITIONAL {
                let d = [l.pos[0] - e[0][j], l.pos[1] - e[1][j], l.pos[2] - e[2][j]];
                let d2 = dot3(d, d);
                let inv = if d2 > 0.0 { 1.0 / d2.sqrt() } else { 0.0 };
                let dist = d2 * inv;
                (d.map(|c| c * inv), 1.0 / (k0 + k1 * dist + k2 * d2))
            } else {
                (l.pos, 1.0)
            };
            let mut f = att;
            if SPOT {
                let sd = -dot3(vp, spot_dir);
                let p = pow(sd.max(0.0), spot_exp);
                f *= if sd >= cos_cut { p } else { 0.0 };
            }
            let nv = [nn[0][j] * sign, nn[1][j] * sign, nn[2][j] * sign];
            let ndotl = dot3(nv, vp);
            let h = if POSITIONAL || LOCAL {
                let ve = if LOCAL {
                    normalize3([-e[0][j], -e[1][j], -e[2][j]])
                } else {
                    [0.0, 0.0, 1.0]
                };
                normalize3([vp[0] + ve[0], vp[1] + ve[1], vp[2] + ve[2]])
            } else {
                l.h_inf
            };
            let sp = pow(dot3(nv, h).max(0.0), shin[j]);
            let lit = ndotl > 0.0;
            diff_w[j] = if lit { ndotl } else { 0.0 };
            spec_w[j] = if lit { sp } else { 0.0 };
            factor[j] = f;
        }
        for k in 0..3 {
            let amb = *lanes(&s.amb[k], base);
            let dif = *lanes(&s.dif[k], base);
            let spc = *lanes(&s.spc[k], base);
            let pri = lanes_mut(&mut s.pri[k], base);
            for j in 0..LANES {
                pri[j] +=
                    factor[j] * (amb[j] * src.ambient[k] + diff_w[j] * (dif[j] * src.diffuse[k]));
            }
            let out = if separate {
                lanes_mut(&mut s.sec[k], base)
            } else {
                lanes_mut(&mut s.pri[k], base)
            };
            for j in 0..LANES {
                out[j] += factor[j] * (spec_w[j] * (spc[j] * src.specular[k]));
            }
        }
    }
}

/// x^y for x ≥ 0 as the lighting equation needs it, with 0⁰ = 1: exp2 of
/// y·log2(x) from short polynomials (relative error ~1e-6), branch-free so
/// that the per-vertex loops vectorize. llvmpipe also evaluates pow as
/// exp2(log2) approximations.
#[inline(always)]
pub fn pow(x: f32, y: f32) -> f32 {
    let r = exp2(y * log2(x));
    if y == 0.0 {
        1.0
    } else if x <= 0.0 {
        0.0
    } else {
        r
    }
}

/// log2 for x > 0 (finite, normal): exponent plus log2 of the mantissa in
/// [√½, √2) by the atanh series in s = (m − 1)/(m + 1), |s| ≤ 0.172.
#[inline(always)]
fn log2(x: f32) -> f32 {
    let bits = x.max(f32::MIN_POSITIVE).to_bits();
    // Split so that the mantissa lies in [√½, √2): offset by √½'s bits.
    let off = bits.wrapping_sub(0x3f35_04f3);
    let e = (off as i32) >> 23;
    let m = f32::from_bits(bits.wrapping_sub((e as u32) << 23));
    let s = (m - 1.0) / (m + 1.0);
    let s2 = s * s;
    // 2/ln2 · (s + s³/3 + s⁵/5 + s⁷/7 + s⁹/9)
    let p = 1.0 + s2 * (1.0 / 3.0 + s2 * (1.0 / 5.0 + s2 * (1.0 / 7.0 + s2 * (1.0 / 9.0))));
    e as f32 + s * p * (2.0 / std::f32::consts::LN_2)
}

/// 2^z, flushed to 0 below 2^−126 and clamped at 2^127.
#[inline(always)]
fn exp2(z: f32) -> f32 {
    let z = z.clamp(-127.0, 127.0);
    // floor without a libm call: truncate, then step down for negatives.
    let t = z as i32 as f32;
    let fl = if t > z { t - 1.0 } else { t };
    let f = z - fl - 0.5; // in [−0.5, 0.5)
    let u = f * std::f32::consts::LN_2;
    // e^u, Taylor to u⁷ (|u| ≤ 0.347: error < 1e-8), times √2 = 2^0.5.
    let p = 1.0
        + u * (1.0
            + u * (0.5
                + u * (1.0 / 6.0
                    + u * (1.0 / 24.0
                        + u * (1.0 / 120.0 + u * (1.0 / 720.0 + u * (1.0 / 5040.0)))))));
    let scale = if fl <= -127.0 {
        0.0
    } else {
        f32::from_bits((((fl as i32) + 127) as u32) << 23)
    };
    p * std::f32::consts::SQRT_2 * scale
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
    fn fast_pow_is_close_to_powf() {
        assert_eq!(pow(0.0, 0.0), 1.0);
        assert_eq!(pow(0.0, 5.0), 0.0);
        assert_eq!(pow(0.3, 0.0), 1.0);
        let mut worst = 0.0f64;
        for i in 1..=1000 {
            let x = i as f32 / 1000.0;
            for y in [0.5f32, 1.0, 2.0, 5.0, 20.0, 50.0, 127.5, 128.0] {
                let want = (x as f64).powf(y as f64);
                let got = pow(x, y) as f64;
                // Absolute error on the [0,1] colour scale, in 1/255 units.
                worst = worst.max((got - want).abs() * 255.0);
            }
        }
        assert!(worst < 0.01, "worst error {worst} / 255");
        assert!((pow(2.0, 3.0) - 8.0).abs() < 1e-5);
        assert!((pow(0.9962, 128.0) - 0.9962f32.powf(128.0)).abs() < 1e-5);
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
