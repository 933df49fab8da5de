//! Texture coordinate generation (GL 1.5 §2.11.4): the per-unit state set
//! by glTexGen and the GL_TEXTURE_GEN_S..Q enables, its queries, and the
//! generation functions applied to a batch of vertices.
//!
//! The arithmetic follows the vertex program Mesa's `ffvertex_prog.c`
//! builds for fixed-function texgen (every step a separately rounded f32
//! operation, dot products summed x, y, z, w in order), checked with
//! `harness/c-tests/probes/texgen_probe.c` through GL_FEEDBACK.

use crate::error::{Error, GlResult};
use crate::gl::*;
use crate::math::Mat4;

/// GL_TEXTURE_GEN_MODE (§2.11.4).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum GenMode {
    ObjectLinear,
    EyeLinear,
    /// S and T only.
    SphereMap,
    /// S, T and R only.
    ReflectionMap,
    /// S, T and R only.
    NormalMap,
}

impl GenMode {
    pub fn gl(self) -> u32 {
        match self {
            GenMode::ObjectLinear => GL_OBJECT_LINEAR,
            GenMode::EyeLinear => GL_EYE_LINEAR,
            GenMode::SphereMap => GL_SPHERE_MAP,
            GenMode::ReflectionMap => GL_REFLECTION_MAP,
            GenMode::NormalMap => GL_NORMAL_MAP,
        }
    }
    /// The mode for coordinate `coord` (0..4 = S, T, R, Q), None where the
    /// spec makes it GL_INVALID_ENUM.
    pub fn from_gl(v: u32, coord: usize) -> Option<Self> {
        Some(match v {
            GL_OBJECT_LINEAR => GenMode::ObjectLinear,
            GL_EYE_LINEAR => GenMode::EyeLinear,
            GL_SPHERE_MAP if coord < 2 => GenMode::SphereMap,
            GL_REFLECTION_MAP if coord < 3 => GenMode::ReflectionMap,
            GL_NORMAL_MAP if coord < 3 => GenMode::NormalMap,
            _ => return None,
        })
    }
}

/// The generation state of one coordinate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CoordGen {
    /// GL_TEXTURE_GEN_S..Q.
    pub enabled: bool,
    pub mode: GenMode,
    pub object_plane: [f32; 4],
    /// Stored in eye coordinates: p · M⁻¹ with the modelview M at the time
    /// of glTexGen.
    pub eye_plane: [f32; 4],
}

/// Texture coordinate generation state of one texture unit. Initially
/// every coordinate is disabled and EYE_LINEAR; both planes are
/// (1, 0, 0, 0) for S, (0, 1, 0, 0) for T and zero for R and Q (§2.11.4).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TexGen {
    /// S, T, R, Q.
    pub coords: [CoordGen; 4],
}

impl Default for TexGen {
    fn default() -> Self {
        // S: (1, 0, 0, 0), T: (0, 1, 0, 0), R and Q: zero.
        let plane = |i: usize| std::array::from_fn(|j| if i == j && i < 2 { 1.0 } else { 0.0 });
        TexGen {
            coords: std::array::from_fn(|i| CoordGen {
                enabled: false,
                mode: GenMode::EyeLinear,
                object_plane: plane(i),
                eye_plane: plane(i),
            }),
        }
    }
}

/// GL_S..GL_Q → 0..4.
fn coord_index(coord: u32) -> GlResult<usize> {
    match coord {
        GL_S => Ok(0),
        GL_T => Ok(1),
        GL_R => Ok(2),
        GL_Q => Ok(3),
        _ => Err(Error::InvalidEnum),
    }
}

/// The coordinate a GL_TEXTURE_GEN_S..Q capability enables.
pub fn cap_index(cap: u32) -> Option<usize> {
    match cap {
        GL_TEXTURE_GEN_S => Some(0),
        GL_TEXTURE_GEN_T => Some(1),
        GL_TEXTURE_GEN_R => Some(2),
        GL_TEXTURE_GEN_Q => Some(3),
        _ => None,
    }
}

impl TexGen {
    /// glTexGen{ifd}[v]. `params` holds the mode (an enum as a number) or,
    /// for GL_OBJECT_PLANE / GL_EYE_PLANE, four coefficients (stored as
    /// f32, as Mesa stores them). `modelview` is the current modelview,
    /// which GL_EYE_PLANE is transformed by (p · M⁻¹; a singular M leaves
    /// the plane as given, as Mesa's identity fallback does). Errors per
    /// the glTexGen reference page: GL_INVALID_ENUM for a bad coord, pname
    /// or mode, for SPHERE_MAP on R or Q, REFLECTION_MAP or NORMAL_MAP on Q
    /// (§2.11.4), and for a plane given with fewer than four values (the
    /// scalar forms accept GL_TEXTURE_GEN_MODE only). Nothing changes on
    /// error.
    pub fn set(&mut self, coord: u32, pname: u32, params: &[f64], modelview: &Mat4) -> GlResult {
        let i = coord_index(coord)?;
        let plane = || -> GlResult<[f32; 4]> {
            let p = params.get(..4).ok_or(Error::InvalidEnum)?;
            Ok(std::array::from_fn(|k| p[k] as f32))
        };
        let c = &mut self.coords[i];
        match pname {
            GL_TEXTURE_GEN_MODE => {
                let v = *params.first().ok_or(Error::InvalidValue)?;
                // Mesa: (GLenum)(GLint) of the value.
                c.mode = GenMode::from_gl(v as i32 as u32, i).ok_or(Error::InvalidEnum)?;
            }
            GL_OBJECT_PLANE => c.object_plane = plane()?,
            GL_EYE_PLANE => c.eye_plane = eye_plane(plane()?, modelview),
            _ => return Err(Error::InvalidEnum),
        }
        Ok(())
    }

    /// glGetTexGen{ifd}v: the mode (one enum) or the four coefficients of a
    /// plane (GL_EYE_PLANE in eye coordinates). GL_INVALID_ENUM for a bad
    /// coord or pname (glGetTexGen reference page).
    pub fn get(&self, coord: u32, pname: u32) -> GlResult<Vec<f64>> {
        let c = &self.coords[coord_index(coord)?];
        let v = |p: [f32; 4]| p.iter().map(|&x| x as f64).collect();
        match pname {
            GL_TEXTURE_GEN_MODE => Ok(vec![c.mode.gl() as f64]),
            GL_OBJECT_PLANE => Ok(v(c.object_plane)),
            GL_EYE_PLANE => Ok(v(c.eye_plane)),
            _ => Err(Error::InvalidEnum),
        }
    }

    /// Whether any coordinate is generated.
    pub fn any_enabled(&self) -> bool {
        self.coords.iter().any(|c| c.enabled)
    }

    fn uses(&self, f: impl Fn(GenMode) -> bool) -> bool {
        self.coords.iter().any(|c| c.enabled && f(c.mode))
    }

    /// Whether `generate` reads eye coordinates (EYE_LINEAR, SPHERE_MAP,
    /// REFLECTION_MAP on an enabled coordinate).
    pub fn needs_eye(&self) -> bool {
        self.uses(|m| !matches!(m, GenMode::ObjectLinear | GenMode::NormalMap))
    }

    /// Whether `generate` reads eye normals (SPHERE_MAP, REFLECTION_MAP,
    /// NORMAL_MAP on an enabled coordinate).
    pub fn needs_normal(&self) -> bool {
        self.uses(|m| !matches!(m, GenMode::ObjectLinear | GenMode::EyeLinear))
    }

    /// Generates texture coordinates for a batch of vertices (§2.11.4):
    /// `out[v]` is `current[v]` with every enabled coordinate replaced by
    /// its generated value. `obj` are object coordinates, `eye` eye
    /// coordinates (M·obj as `Mat4::transform` computes it, which matches
    /// Mesa bit for bit), `eye_normal` the normals in eye coordinates as
    /// lighting uses them (§2.11.3: transformed, normalized under
    /// GL_NORMALIZE or rescaled). `eye` and `eye_normal` are read only when
    /// `needs_eye` / `needs_normal` say so and may be empty otherwise;
    /// the other slices have one entry per vertex of `out`. The texture
    /// matrix is applied to the result afterwards (§2.11.2). Mesa only
    /// generates coordinates for units whose texturing is enabled; other
    /// units' coordinates are not used anyway.
    pub fn generate(
        &self,
        obj: &[[f32; 4]],
        eye: &[[f32; 4]],
        eye_normal: &[[f32; 3]],
        current: &[[f32; 4]],
        out: &mut [[f32; 4]],
    ) {
        let need_reflect = self.uses(|m| matches!(m, GenMode::SphereMap | GenMode::ReflectionMap));
        let r = &self.coords[2];
        let rz_used = r.enabled && r.mode == GenMode::ReflectionMap;
        for (v, o) in out.iter_mut().enumerate().take(current.len()) {
            *o = current[v];
            // The reflection vector and the sphere-map factor, once per vertex.
            let (refl, sphere) = match need_reflect {
                true => {
                    let (r, rz1) = reflection(eye[v], eye_normal[v], rz_used);
                    (Some(r), Some(sphere_factor(r, rz1)))
                }
                false => (None, None),
            };
            for (k, c) in self.coords.iter().enumerate() {
                if !c.enabled {
                    continue;
                }
                // Component k of r or n (k < 3 for these modes, §2.11.4).
                let r_k = || refl.and_then(|r| r.get(k).copied()).unwrap_or(0.0);
                o[k] = match c.mode {
                    GenMode::ObjectLinear => dot4(obj[v], c.object_plane),
                    GenMode::EyeLinear => dot4(eye[v], c.eye_plane),
                    // s = rx·f + ½, t = ry·f + ½ with f = ½ / √(rx² + ry² + (rz+1)²).
                    GenMode::SphereMap => r_k() * sphere.unwrap_or(0.0) + 0.5,
                    GenMode::ReflectionMap => r_k(),
                    GenMode::NormalMap => eye_normal[v].get(k).copied().unwrap_or(0.0),
                };
            }
        }
    }
}

/// a·b as llvmpipe evaluates a DP4: the products summed w, z, y, x
/// (NIR's fdot lowering; measured: 128/128 OBJECT_LINEAR coordinates
/// exact, 88/128 summing x first).
#[inline]
fn dot4(a: [f32; 4], b: [f32; 4]) -> f32 {
    ((a[3] * b[3] + a[2] * b[2]) + a[1] * b[1]) + a[0] * b[0]
}

/// a·b as a DP3: summed z, y, x.
#[inline]
fn dot3(a: [f32; 3], b: [f32; 3]) -> f32 {
    (a[2] * b[2] + a[1] * b[1]) + a[0] * b[0]
}

/// The reflection vector r = u − 2n(n·u) of §2.11.4, u the unit vector
/// from the eye to the vertex (Mesa normalizes eye.xyz, ignoring w, with
/// 1/√ then a multiply; a vertex at the eye gives NaN as in Mesa). Also
/// SPHERE_MAP's rz + 1, summed as llvmpipe sums it: NIR reassociates
/// (−2(n·u)·nz + uz) + 1 into (−2(n·u)·nz + 1) + uz (measured: 64/64
/// SPHERE_MAP coordinates exact, 56/64 adding 1 to rz) — unless rz is
/// also an output (REFLECTION_MAP on R), `rz_used`, when the sum is not
/// rewritten (measured: SPHERE_ST_REFLECTION_R 32/32, 29/32 otherwise).
#[inline]
fn reflection(eye: [f32; 4], n: [f32; 3], rz_used: bool) -> ([f32; 3], f32) {
    let e = [eye[0], eye[1], eye[2]];
    let inv = 1.0 / dot3(e, e).sqrt();
    let u = e.map(|x| x * inv);
    let nu = dot3(n, u);
    let two_nu = nu + nu;
    let m: [f32; 3] = std::array::from_fn(|k| -two_nu * n[k]);
    let r: [f32; 3] = std::array::from_fn(|k| m[k] + u[k]);
    let rz1 = if rz_used {
        r[2] + 1.0
    } else {
        (m[2] + 1.0) + u[2]
    };
    (r, rz1)
}

/// SPHERE_MAP's 1/m = ½ / √(rx² + ry² + (rz+1)²) (§2.11.4), as Mesa
/// computes it: a reciprocal square root times ½. `rz1` is rz + 1.
#[inline]
fn sphere_factor(r: [f32; 3], rz1: f32) -> f32 {
    let t = [r[0], r[1], rz1];
    (1.0 / dot3(t, t).sqrt()) * 0.5
}

/// The eye plane p · M⁻¹ (§2.11.4), summed like Mesa's
/// `_mesa_transform_vector`; singular M: p unchanged.
pub(crate) fn eye_plane(p: [f32; 4], m: &Mat4) -> [f32; 4] {
    match inverse(m) {
        Some(inv) => std::array::from_fn(|j| {
            ((p[0] * inv.at(0, j) + p[1] * inv.at(1, j)) + p[2] * inv.at(2, j))
                + p[3] * inv.at(3, j)
        }),
        None => p,
    }
}

/// M⁻¹ by cofactors in f64, rounded to f32; None when M is singular.
fn inverse(m: &Mat4) -> Option<Mat4> {
    let a = |r: usize, c: usize| m.at(r, c) as f64;
    // 3×3 minor of M without row r and column c.
    let others =
        |x: usize| -> [usize; 3] { std::array::from_fn(|i| if i < x { i } else { i + 1 }) };
    let minor = |r: usize, c: usize| {
        let (rows, cols) = (others(r), others(c));
        let e = |i: usize, j: usize| a(rows[i], cols[j]);
        e(0, 0) * (e(1, 1) * e(2, 2) - e(1, 2) * e(2, 1))
            - e(0, 1) * (e(1, 0) * e(2, 2) - e(1, 2) * e(2, 0))
            + e(0, 2) * (e(1, 0) * e(2, 1) - e(1, 1) * e(2, 0))
    };
    let sign = |r: usize, c: usize| if (r + c).is_multiple_of(2) { 1.0 } else { -1.0 };
    let det: f64 = (0..4).map(|c| a(0, c) * sign(0, c) * minor(0, c)).sum();
    if det == 0.0 || !det.is_finite() {
        return None;
    }
    let mut inv = [0.0f32; 16];
    for r in 0..4 {
        for c in 0..4 {
            // inverse(r, c) = cofactor(c, r) / det.
            inv[c * 4 + r] = (sign(c, r) * minor(c, r) / det) as f32;
        }
    }
    Some(Mat4(inv))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::light::normal_matrix;

    fn f(hex: &str) -> f32 {
        f32::from_bits(u32::from_str_radix(hex, 16).unwrap())
    }
    fn fs<const N: usize>(w: &[&str]) -> [f32; N] {
        std::array::from_fn(|i| f(w[i]))
    }

    /// Eye normals as Mesa's vertex program computes them: DP3s with the
    /// rows of the inverse transpose (light.rs's matrix), then under
    /// GL_NORMALIZE a DP3, 1/√ and a multiply.
    fn eye_normal(mv: &Mat4, n: [f32; 3], normalize: bool) -> [f32; 3] {
        let nm = normal_matrix(mv);
        let t: [f32; 3] = std::array::from_fn(|i| dot3(nm[i], n));
        if normalize {
            let l = 1.0 / dot3(t, t).sqrt();
            t.map(|x| x * l)
        } else {
            t
        }
    }

    struct Case {
        name: String,
        mv: Mat4,
        normalize: bool,
        gen: TexGen,
        /// obj, normal (xyz + unused), current, generated, Mesa's eye
        /// normal (xyz + unused).
        v: Vec<[[f32; 4]; 5]>,
    }

    /// A "plane" line: modelview at glTexGen, plane given, plane read back.
    type Plane = (Mat4, [f32; 4], [f32; 4]);

    /// Parses the output of harness/c-tests/probes/texgen_probe.c.
    fn parse(text: &str) -> (Vec<Case>, Vec<Plane>) {
        let (mut cases, mut planes) = (Vec::new(), Vec::new());
        let mut cur: Option<Case> = None;
        for line in text.lines() {
            let w: Vec<&str> = line.split_whitespace().collect();
            let c = cur.as_mut();
            match w.first().copied() {
                Some("cfg") => {
                    cur = Some(Case {
                        name: w[1].into(),
                        mv: Mat4::IDENTITY,
                        normalize: false,
                        gen: TexGen::default(),
                        v: Vec::new(),
                    })
                }
                Some("mv") => c.unwrap().mv = Mat4(fs(&w[1..])),
                Some("normalize") => c.unwrap().normalize = w[1] == "1",
                Some("gen") => {
                    let k: usize = w[1].parse().unwrap();
                    let mode = u32::from_str_radix(w[3], 16).unwrap();
                    c.unwrap().gen.coords[k] = CoordGen {
                        enabled: w[2] == "1",
                        mode: GenMode::from_gl(mode, k).unwrap(),
                        object_plane: fs(&w[4..]),
                        eye_plane: fs(&w[8..]),
                    };
                }
                Some("v") => {
                    let n: [f32; 3] = fs(&w[5..]);
                    let ne: [f32; 3] = fs(&w[16..]);
                    c.unwrap().v.push([
                        fs(&w[1..]),
                        [n[0], n[1], n[2], 0.0],
                        fs(&w[8..]),
                        fs(&w[12..]),
                        [ne[0], ne[1], ne[2], 0.0],
                    ]);
                }
                Some("end") => cases.push(cur.take().unwrap()),
                Some("plane") => planes.push((Mat4(fs(&w[1..])), fs(&w[17..]), fs(&w[21..]))),
                _ => {}
            }
        }
        (cases, planes)
    }

    fn probe() -> (Vec<Case>, Vec<Plane>) {
        parse(include_str!("testdata/texgen_mesa.txt"))
    }

    /// Generated coordinates measured on Mesa 22.3.6 llvmpipe with
    /// glRenderMode(GL_FEEDBACK) (texgen_probe.c): 18 set-ups of all five
    /// modes and mixes, 16 or 32 points each, identity and general
    /// modelviews, unit and non-unit normals. Eye coordinates are
    /// `Mat4::transform` of the object coordinates; the eye normals are
    /// Mesa's own, measured by a second NORMAL_MAP pass, so the check is
    /// of `generate` alone. All 544 points agree bit for bit.
    #[test]
    fn generate_matches_mesa_feedback() {
        let (cases, _) = probe();
        assert_eq!(cases.len(), 18);
        for c in &cases {
            let obj: Vec<[f32; 4]> = c.v.iter().map(|v| v[0]).collect();
            let eye: Vec<[f32; 4]> = obj.iter().map(|&o| c.mv.transform(o)).collect();
            let n: Vec<[f32; 3]> = c.v.iter().map(|v| [v[4][0], v[4][1], v[4][2]]).collect();
            let cur: Vec<[f32; 4]> = c.v.iter().map(|v| v[2]).collect();
            let mut out = vec![[0.0; 4]; obj.len()];
            c.gen.generate(&obj, &eye, &n, &cur, &mut out);
            for (i, (o, v)) in out.iter().zip(&c.v).enumerate() {
                assert_eq!(o, &v[3], "{} vertex {i}", c.name);
            }
        }
    }

    /// Eye normals from light.rs's normal matrix with DP3s summed z, y, x
    /// reproduce Mesa's for the modelviews whose inverse Mesa forms
    /// exactly (identity, translations, rotations by 90° and 180°, uniform
    /// scale by 2).
    #[test]
    fn eye_normals_of_simple_modelviews_match_mesa() {
        let (cases, _) = probe();
        let mut checked = 0;
        // Excluded: the probe's translate·rotate(33°, 1, 2, 3)·scale (Mesa
        // inverts it in f32, invert_matrix_3d_general) and
        // translate·rotate(−20°, y) (Mesa transposes the rotation); their
        // normals differ from light.rs's f64 inverse in the last bits.
        for c in cases.iter().filter(|c| !c.name.contains("general")) {
            for v in &c.v {
                let n = eye_normal(&c.mv, [v[1][0], v[1][1], v[1][2]], c.normalize);
                assert_eq!(n, [v[4][0], v[4][1], v[4][2]], "{}", c.name);
                checked += 1;
            }
        }
        assert_eq!(checked, 544 - 6 * 32);
    }

    /// Eye planes as glGetTexGenfv reads them back after glTexGenfv under
    /// twelve modelviews: bit for bit where Mesa's inverse is exact
    /// (identity, translation, scales, axis rotations, a shear, singular:
    /// the plane is kept), within a relative 1e-6 for the general ones (Mesa inverts
    /// in f32 by a method chosen from the matrix's history, softgl in f64;
    /// the glFrustum one is 6 ulp off).
    #[test]
    fn eye_planes_match_mesa() {
        let (_, planes) = probe();
        assert_eq!(planes.len(), 12);
        let mut exact = 0;
        for (mv, p, want) in &planes {
            let got = eye_plane(*p, mv);
            exact += (got == *want) as usize;
            for k in 0..4 {
                let d = (got[k] - want[k]).abs();
                assert!(
                    d <= 1e-6 * want[k].abs().max(0.1),
                    "{got:?} vs Mesa {want:?}"
                );
            }
        }
        assert_eq!(exact, 10);
    }

    #[test]
    fn initial_state_and_queries() {
        let g = TexGen::default();
        for (i, coord) in [GL_S, GL_T, GL_R, GL_Q].into_iter().enumerate() {
            assert_eq!(
                g.get(coord, GL_TEXTURE_GEN_MODE),
                Ok(vec![GL_EYE_LINEAR as f64])
            );
            let want: Vec<f64> = (0..4).map(|j| (i == j && i < 2) as u8 as f64).collect();
            assert_eq!(g.get(coord, GL_OBJECT_PLANE).as_ref(), Ok(&want));
            assert_eq!(g.get(coord, GL_EYE_PLANE), Ok(want));
            assert!(!g.coords[i].enabled);
        }
        assert!(!g.any_enabled() && !g.needs_eye() && !g.needs_normal());
        assert_eq!(cap_index(GL_TEXTURE_GEN_R), Some(2));
        assert_eq!(cap_index(GL_TEXTURE_2D), None);
    }

    #[test]
    fn set_and_get() {
        let mut g = TexGen::default();
        let mv = Mat4::IDENTITY.translate(1.5, -2.0, 3.25);
        g.set(GL_T, GL_TEXTURE_GEN_MODE, &[GL_SPHERE_MAP as f64], &mv)
            .unwrap();
        g.set(GL_R, GL_TEXTURE_GEN_MODE, &[GL_NORMAL_MAP as f64], &mv)
            .unwrap();
        // Truncated like Mesa: 9216.9 is GL_EYE_LINEAR.
        g.set(GL_Q, GL_TEXTURE_GEN_MODE, &[9216.9], &mv).unwrap();
        // Doubles are stored as f32 (Mesa reads 0.1 back as 0.10000000149…).
        g.set(GL_S, GL_OBJECT_PLANE, &[0.1, 2.7, -3.5, 1e-3], &mv)
            .unwrap();
        assert_eq!(g.get(GL_S, GL_OBJECT_PLANE).unwrap()[0], 0.1f32 as f64);
        // Measured: under glTranslatef(1.5, -2, 3.25) the plane
        // (0.5, -0.25, 0.125, 0.75) reads back (0.5, -0.25, 0.125, -0.90625).
        g.set(GL_S, GL_EYE_PLANE, &[0.5, -0.25, 0.125, 0.75], &mv)
            .unwrap();
        assert_eq!(
            g.get(GL_S, GL_EYE_PLANE),
            Ok(vec![0.5, -0.25, 0.125, -0.90625])
        );
        assert_eq!(g.coords[1].mode, GenMode::SphereMap);
        assert_eq!(g.coords[2].mode, GenMode::NormalMap);
        assert_eq!(g.coords[3].mode, GenMode::EyeLinear);
        g.coords[1].enabled = true;
        assert!(g.any_enabled() && g.needs_eye() && g.needs_normal());
        g.coords[1].mode = GenMode::ObjectLinear;
        assert!(!g.needs_eye() && !g.needs_normal());
    }

    /// The glTexGen / glGetTexGen reference pages' errors, measured on Mesa
    /// too unless marked.
    #[test]
    fn errors() {
        let mut g = TexGen::default();
        let before = g;
        let id = Mat4::IDENTITY;
        let e = Err(Error::InvalidEnum);
        let mode = |g: &mut TexGen, c: u32, m: u32| g.set(c, GL_TEXTURE_GEN_MODE, &[m as f64], &id);
        assert_eq!(mode(&mut g, GL_R, GL_SPHERE_MAP), e);
        assert_eq!(mode(&mut g, GL_Q, GL_SPHERE_MAP), e);
        assert_eq!(mode(&mut g, GL_Q, GL_REFLECTION_MAP), e);
        assert_eq!(mode(&mut g, GL_Q, GL_NORMAL_MAP), e);
        assert_eq!(mode(&mut g, GL_S, GL_LINEAR), e);
        assert_eq!(mode(&mut g, GL_TEXTURE_GEN_S, GL_EYE_LINEAR), e);
        assert_eq!(
            g.set(GL_S, GL_TEXTURE_GEN_S, &[GL_EYE_LINEAR as f64], &id),
            e
        );
        // Not on Mesa, which takes glTexGenf(GL_S, GL_OBJECT_PLANE, 1) as a
        // plane: the reference page allows only GL_TEXTURE_GEN_MODE there.
        assert_eq!(g.set(GL_S, GL_OBJECT_PLANE, &[1.0], &id), e);
        assert_eq!(g, before);
        assert_eq!(mode(&mut g, GL_R, GL_REFLECTION_MAP), Ok(()));
        assert_eq!(mode(&mut g, GL_R, GL_NORMAL_MAP), Ok(()));
        assert_eq!(mode(&mut g, GL_T, GL_SPHERE_MAP), Ok(()));
        assert_eq!(mode(&mut g, GL_Q, GL_OBJECT_LINEAR), Ok(()));
        assert_eq!(g.get(GL_S, GL_TEXTURE_GEN_S), Err(Error::InvalidEnum));
        assert_eq!(
            g.get(GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_MODE),
            Err(Error::InvalidEnum)
        );
    }
}
