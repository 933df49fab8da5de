//! Evaluators (GL 1.5 §5.1): the maps of glMap1/glMap2, the grids of
//! glMapGrid, their enables, and the evaluation of Bézier curves and
//! surfaces (Horner's scheme as Mesa's m_eval.c, de Casteljau where the
//! partial derivatives are needed for GL_AUTO_NORMAL).

use crate::error::Error;
use crate::gl::*;

/// GL_MAX_EVAL_ORDER (Mesa: 30).
pub const MAX_EVAL_ORDER: i32 = 30;

/// What a map produces (table 5.1), in the order of the GLenums
/// GL_MAP1_COLOR_4 … GL_MAP1_VERTEX_4 (and GL_MAP2_*).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum MapKind {
    Color4,
    Index,
    Normal,
    TexCoord1,
    TexCoord2,
    TexCoord3,
    TexCoord4,
    Vertex3,
    Vertex4,
}

impl MapKind {
    const ALL: [MapKind; 9] = [
        MapKind::Color4,
        MapKind::Index,
        MapKind::Normal,
        MapKind::TexCoord1,
        MapKind::TexCoord2,
        MapKind::TexCoord3,
        MapKind::TexCoord4,
        MapKind::Vertex3,
        MapKind::Vertex4,
    ];

    /// k of table 5.1: the values per control point.
    pub fn k(self) -> usize {
        match self {
            MapKind::Index | MapKind::TexCoord1 => 1,
            MapKind::TexCoord2 => 2,
            MapKind::Normal | MapKind::TexCoord3 | MapKind::Vertex3 => 3,
            MapKind::Color4 | MapKind::TexCoord4 | MapKind::Vertex4 => 4,
        }
    }

    /// The initial constant value of every map of this kind (§5.1, end).
    fn initial(self) -> [f32; 4] {
        match self {
            MapKind::Color4 => [1.0; 4],
            MapKind::Index => [1.0, 0.0, 0.0, 0.0],
            MapKind::Normal => [0.0, 0.0, 1.0, 0.0],
            _ => [0.0, 0.0, 0.0, 1.0],
        }
    }

    fn index(self) -> usize {
        self as usize
    }
}

/// A map target: GL_MAP1_* or GL_MAP2_*.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum MapTarget {
    Map1(MapKind),
    Map2(MapKind),
}

impl TryFrom<u32> for MapTarget {
    type Error = Error;
    fn try_from(v: u32) -> Result<Self, Error> {
        if (GL_MAP1_COLOR_4..=GL_MAP1_VERTEX_4).contains(&v) {
            Ok(MapTarget::Map1(
                MapKind::ALL[(v - GL_MAP1_COLOR_4) as usize],
            ))
        } else if (GL_MAP2_COLOR_4..=GL_MAP2_VERTEX_4).contains(&v) {
            Ok(MapTarget::Map2(
                MapKind::ALL[(v - GL_MAP2_COLOR_4) as usize],
            ))
        } else {
            Err(Error::InvalidEnum)
        }
    }
}

impl MapTarget {
    /// The GLenum.
    pub fn gl(self) -> u32 {
        match self {
            MapTarget::Map1(k) => GL_MAP1_COLOR_4 + k as u32,
            MapTarget::Map2(k) => GL_MAP2_COLOR_4 + k as u32,
        }
    }
}

/// glGetMap's `query`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum MapQuery {
    Coeff,
    Order,
    Domain,
}

impl TryFrom<u32> for MapQuery {
    type Error = Error;
    fn try_from(v: u32) -> Result<Self, Error> {
        match v {
            GL_COEFF => Ok(MapQuery::Coeff),
            GL_ORDER => Ok(MapQuery::Order),
            GL_DOMAIN => Ok(MapQuery::Domain),
            _ => Err(Error::InvalidEnum),
        }
    }
}

/// glEvalMesh's `mode`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum MeshMode {
    Point,
    Line,
    Fill,
}

impl TryFrom<u32> for MeshMode {
    type Error = Error;
    fn try_from(v: u32) -> Result<Self, Error> {
        match v {
            GL_POINT => Ok(MeshMode::Point),
            GL_LINE => Ok(MeshMode::Line),
            GL_FILL => Ok(MeshMode::Fill),
            _ => Err(Error::InvalidEnum),
        }
    }
}

/// A one-dimensional map: `order` control points of k values, domain
/// [u1, u2].
#[derive(Clone, Debug, PartialEq)]
pub struct Map1 {
    pub order: usize,
    pub u1: f32,
    pub u2: f32,
    /// 1 / (u2 − u1), as Mesa precomputes it.
    du: f32,
    /// order × k values.
    pub points: Vec<f32>,
}

impl Map1 {
    fn initial(kind: MapKind) -> Self {
        Map1 {
            order: 1,
            u1: 0.0,
            u2: 1.0,
            du: 1.0,
            points: kind.initial()[..kind.k()].to_vec(),
        }
    }

    /// A map from validated arguments; `points` holds order × k values.
    pub fn new(u1: f32, u2: f32, order: usize, points: Vec<f32>) -> Self {
        Map1 {
            order,
            u1,
            u2,
            du: 1.0 / (u2 - u1),
            points,
        }
    }

    /// p'(u) = p((u − u1)/(u2 − u1)) into the first k values of
    /// (0, 0, 0, 1).
    pub fn eval(&self, u: f32, k: usize) -> [f32; 4] {
        let mut out = [0.0, 0.0, 0.0, 1.0];
        horner_curve(
            &self.points,
            &mut out[..k],
            (u - self.u1) * self.du,
            k,
            self.order,
        );
        out
    }
}

/// A two-dimensional map: uorder × vorder control points R_ij stored
/// u-major ((i·vorder + j)·k), domain [u1, u2] × [v1, v2].
#[derive(Clone, Debug, PartialEq)]
pub struct Map2 {
    pub uorder: usize,
    pub vorder: usize,
    pub u1: f32,
    pub u2: f32,
    pub v1: f32,
    pub v2: f32,
    du: f32,
    dv: f32,
    pub points: Vec<f32>,
}

/// A point of a surface and its partial derivatives in the unit square's
/// parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SurfacePoint {
    pub p: [f32; 4],
    pub du: [f32; 4],
    pub dv: [f32; 4],
}

impl Map2 {
    fn initial(kind: MapKind) -> Self {
        Map2 {
            uorder: 1,
            vorder: 1,
            u1: 0.0,
            u2: 1.0,
            v1: 0.0,
            v2: 1.0,
            du: 1.0,
            dv: 1.0,
            points: kind.initial()[..kind.k()].to_vec(),
        }
    }

    /// A map from validated arguments; `points` holds uorder × vorder × k
    /// values, u-major.
    pub fn new(u: (f32, f32, usize), v: (f32, f32, usize), points: Vec<f32>) -> Self {
        Map2 {
            uorder: u.2,
            vorder: v.2,
            u1: u.0,
            u2: u.1,
            v1: v.0,
            v2: v.1,
            du: 1.0 / (u.1 - u.0),
            dv: 1.0 / (v.1 - v.0),
            points,
        }
    }

    fn unit(&self, u: f32, v: f32) -> (f32, f32) {
        ((u - self.u1) * self.du, (v - self.v1) * self.dv)
    }

    /// p'(u, v) into the first k values of (0, 0, 0, 1), by Horner's
    /// scheme (Mesa's _math_horner_bezier_surf).
    pub fn eval(&self, u: f32, v: f32, k: usize) -> [f32; 4] {
        let (s, t) = self.unit(u, v);
        let mut out = [0.0, 0.0, 0.0, 1.0];
        let (uo, vo) = (self.uorder, self.vorder);
        let mut tmp = [0.0f32; 4 * MAX_EVAL_ORDER as usize];
        if vo > uo {
            // Reduce along u for each j, then evaluate the v curve.
            if uo >= 2 {
                let mut col = [0.0f32; 4 * MAX_EVAL_ORDER as usize];
                for j in 0..vo {
                    for i in 0..uo {
                        col[i * k..i * k + k]
                            .copy_from_slice(&self.points[(i * vo + j) * k..][..k]);
                    }
                    horner_curve(&col, &mut tmp[j * k..j * k + k], s, k, uo);
                }
                horner_curve(&tmp, &mut out[..k], t, k, vo);
            } else {
                horner_curve(&self.points, &mut out[..k], t, k, vo);
            }
        } else if vo > 1 {
            // Each row i is a v curve in consecutive memory.
            for i in 0..uo {
                let row = &self.points[i * vo * k..][..vo * k];
                horner_curve(row, &mut tmp[i * k..i * k + k], t, k, vo);
            }
            horner_curve(&tmp, &mut out[..k], s, k, uo);
        } else {
            horner_curve(&self.points, &mut out[..k], s, k, uo);
        }
        out
    }

    /// p'(u, v) with ∂p/∂u and ∂p/∂v (in the unit-square parameters, as
    /// §5.1's normal formula uses them), by de Casteljau's algorithm.
    pub fn eval_derivs(&self, u: f32, v: f32, k: usize) -> SurfacePoint {
        let (s, t) = self.unit(u, v);
        let (uo, vo) = (self.uorder, self.vorder);
        // For each row i: the v curve's point and derivative at t, packed
        // k apart for the u curves.
        let mut fp = [0.0f32; 4 * MAX_EVAL_ORDER as usize];
        let mut fd = [0.0f32; 4 * MAX_EVAL_ORDER as usize];
        for i in 0..uo {
            let row = &self.points[i * vo * k..][..vo * k];
            let (p, d) = casteljau(row, t, k, vo);
            fp[i * k..i * k + k].copy_from_slice(&p[..k]);
            fd[i * k..i * k + k].copy_from_slice(&d[..k]);
        }
        let (p, du) = casteljau(&fp, s, k, uo);
        let (dv, _) = casteljau(&fd, s, k, uo);
        let mut out = SurfacePoint {
            p: [0.0, 0.0, 0.0, 1.0],
            du: [0.0; 4],
            dv: [0.0; 4],
        };
        out.p[..k].copy_from_slice(&p[..k]);
        out.du[..k].copy_from_slice(&du[..k]);
        out.dv[..k].copy_from_slice(&dv[..k]);
        out
    }
}

/// `out` = the Bézier curve of `order` control points of `dim` values in
/// `cp` at t, by Horner's scheme with the binomial coefficients built up
/// incrementally (Mesa's _math_horner_bezier_curve, the same arithmetic).
pub fn horner_curve(cp: &[f32], out: &mut [f32], t: f32, dim: usize, order: usize) {
    if order < 2 {
        out[..dim].copy_from_slice(&cp[..dim]);
        return;
    }
    let s = 1.0 - t;
    let mut bincoeff = (order - 1) as f32;
    for k in 0..dim {
        out[k] = s * cp[k] + bincoeff * t * cp[dim + k];
    }
    let mut powert = t * t;
    for i in 2..order {
        bincoeff *= (order - i) as f32;
        bincoeff *= 1.0 / i as f32;
        for k in 0..dim {
            out[k] = s * out[k] + bincoeff * powert * cp[i * dim + k];
        }
        powert *= t;
    }
}

/// The point and first derivative of a Bézier curve at t by de Casteljau
/// (the derivative is (order − 1)·(b − a) of the last two points).
// Points and their neighbours are indexed together.
#[allow(clippy::needless_range_loop)]
fn casteljau(cp: &[f32], t: f32, dim: usize, order: usize) -> ([f32; 4], [f32; 4]) {
    let mut w = [[0.0f32; 4]; MAX_EVAL_ORDER as usize];
    for (i, p) in w.iter_mut().enumerate().take(order) {
        p[..dim].copy_from_slice(&cp[i * dim..][..dim]);
    }
    let s = 1.0 - t;
    let mut n = order;
    while n > 2 {
        for i in 0..n - 1 {
            for k in 0..dim {
                w[i][k] = s * w[i][k] + t * w[i + 1][k];
            }
        }
        n -= 1;
    }
    let (mut p, mut d) = ([0.0f32; 4], [0.0f32; 4]);
    if order == 1 {
        p = w[0];
    } else {
        let m = (order - 1) as f32;
        for k in 0..dim {
            p[k] = s * w[0][k] + t * w[1][k];
            d[k] = m * (w[1][k] - w[0][k]);
        }
    }
    (p, d)
}

/// A glMapGrid1 grid: n partitions of [u1, u2].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Grid1 {
    pub n: i32,
    pub u1: f32,
    pub u2: f32,
}

impl Grid1 {
    /// The domain value of grid point i: exactly u1 at 0 and u2 at n (§5.1).
    pub fn at(&self, i: i32) -> f32 {
        grid_at(i, self.n, self.u1, self.u2)
    }
}

fn grid_at(i: i32, n: i32, a: f32, b: f32) -> f32 {
    if i == n {
        b
    } else {
        a + i as f32 * ((b - a) / n as f32)
    }
}

/// A glMapGrid2 grid.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Grid2 {
    pub u: Grid1,
    pub v: Grid1,
}

/// The evaluator state (the "eval" attribute group, table 6.23).
#[derive(Clone, Debug, PartialEq)]
pub struct EvalState {
    pub map1: [Map1; 9],
    pub map2: [Map2; 9],
    /// Enabled maps, one bit per MapKind.
    pub enabled1: u16,
    pub enabled2: u16,
    pub auto_normal: bool,
    pub grid1: Grid1,
    pub grid2: Grid2,
}

impl Default for EvalState {
    fn default() -> Self {
        let g = Grid1 {
            n: 1,
            u1: 0.0,
            u2: 1.0,
        };
        EvalState {
            map1: MapKind::ALL.map(Map1::initial),
            map2: MapKind::ALL.map(Map2::initial),
            enabled1: 0,
            enabled2: 0,
            auto_normal: false,
            grid1: g,
            grid2: Grid2 { u: g, v: g },
        }
    }
}

/// What one evaluation sends on (§5.1): the vertex, and the attributes
/// that replace the current values for that vertex.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Evaluated {
    pub vertex: [f32; 4],
    pub color: Option<[f32; 4]>,
    pub normal: Option<[f32; 3]>,
    pub tex: Option<[f32; 4]>,
}

impl EvalState {
    pub fn is_enabled(&self, t: MapTarget) -> bool {
        match t {
            MapTarget::Map1(k) => self.enabled1 & (1 << k.index()) != 0,
            MapTarget::Map2(k) => self.enabled2 & (1 << k.index()) != 0,
        }
    }

    pub fn set_enabled(&mut self, t: MapTarget, on: bool) {
        let (bits, k) = match t {
            MapTarget::Map1(k) => (&mut self.enabled1, k),
            MapTarget::Map2(k) => (&mut self.enabled2, k),
        };
        if on {
            *bits |= 1 << k.index();
        } else {
            *bits &= !(1 << k.index());
        }
    }

    /// The enabled map of `kinds` listed first (the one with the most
    /// coordinates: §5.1).
    fn pick(bits: u16, kinds: &[MapKind]) -> Option<MapKind> {
        kinds.iter().copied().find(|k| bits & (1 << k.index()) != 0)
    }

    const VERTEX: [MapKind; 2] = [MapKind::Vertex4, MapKind::Vertex3];
    const TEX: [MapKind; 4] = [
        MapKind::TexCoord4,
        MapKind::TexCoord3,
        MapKind::TexCoord2,
        MapKind::TexCoord1,
    ];

    /// Whether a vertex map of this dimension is enabled (otherwise
    /// evaluation does nothing: §5.1, end).
    pub fn has_vertex(&self, dim2: bool) -> bool {
        let bits = if dim2 { self.enabled2 } else { self.enabled1 };
        Self::pick(bits, &Self::VERTEX).is_some()
    }

    /// glEvalCoord1 at u. None without an enabled vertex map. The colour
    /// index map is evaluated by nothing: softgl contexts are RGBA, where
    /// the index has no effect (as in Mesa).
    pub fn eval1(&self, u: f32) -> Option<Evaluated> {
        let b = self.enabled1;
        let vk = Self::pick(b, &Self::VERTEX)?;
        let m = |k: MapKind| self.map1[k.index()].eval(u, k.k());
        let on = |k: MapKind| b & (1 << k.index()) != 0;
        Some(Evaluated {
            vertex: m(vk),
            color: on(MapKind::Color4).then(|| m(MapKind::Color4)),
            normal: on(MapKind::Normal).then(|| {
                let n = m(MapKind::Normal);
                [n[0], n[1], n[2]]
            }),
            tex: Self::pick(b, &Self::TEX).map(m),
        })
    }

    /// glEvalCoord2 at (u, v), with the analytic normal of §5.1 when
    /// GL_AUTO_NORMAL is on.
    pub fn eval2(&self, u: f32, v: f32) -> Option<Evaluated> {
        let b = self.enabled2;
        let vk = Self::pick(b, &Self::VERTEX)?;
        let m = |k: MapKind| self.map2[k.index()].eval(u, v, k.k());
        let on = |k: MapKind| b & (1 << k.index()) != 0;
        let mut normal = on(MapKind::Normal).then(|| {
            let n = m(MapKind::Normal);
            [n[0], n[1], n[2]]
        });
        let vertex = if self.auto_normal {
            let sp = self.map2[vk.index()].eval_derivs(u, v, vk.k());
            normal = Some(auto_normal(&sp, vk == MapKind::Vertex4));
            sp.p
        } else {
            m(vk)
        };
        Some(Evaluated {
            vertex,
            color: on(MapKind::Color4).then(|| m(MapKind::Color4)),
            normal,
            tex: Self::pick(b, &Self::TEX).map(m),
        })
    }
}

/// n = m/‖m‖ with m = ∂q/∂u × ∂q/∂v, q = p (VERTEX_3) or p's projection
/// (VERTEX_4, by the quotient rule up to the positive factor 1/w²); a zero
/// m stays zero (GL 1.5 §5.1; Mesa's arithmetic).
pub fn auto_normal(sp: &SurfacePoint, homogeneous: bool) -> [f32; 3] {
    let (mut du, mut dv) = (sp.du, sp.dv);
    if homogeneous {
        let p = sp.p;
        for k in 0..3 {
            du[k] = du[k] * p[3] - sp.du[3] * p[k];
            dv[k] = dv[k] * p[3] - sp.dv[3] * p[k];
        }
    }
    let n = [
        du[1] * dv[2] - du[2] * dv[1],
        du[2] * dv[0] - du[0] * dv[2],
        du[0] * dv[1] - du[1] * dv[0],
    ];
    let len = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
    if len == 0.0 {
        return n;
    }
    let inv = 1.0 / len.sqrt();
    n.map(|x| x * inv)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f32, b: f32) -> bool {
        (a - b).abs() <= 1e-6 * b.abs().max(1.0)
    }

    #[test]
    fn horner_matches_bernstein_by_hand() {
        // Cubic, 1-D: control values 0, 1, 3, 2; at t = 0.25:
        // B = (27, 27, 9, 1)/64 → (0·27 + 1·27 + 3·9 + 2·1)/64 = 56/64.
        let mut out = [0.0];
        horner_curve(&[0.0, 1.0, 3.0, 2.0], &mut out, 0.25, 1, 4);
        assert!(close(out[0], 0.875), "{}", out[0]);
        // Endpoints interpolate.
        horner_curve(&[0.0, 1.0, 3.0, 2.0], &mut out, 1.0, 1, 4);
        assert_eq!(out[0], 2.0);
        // Order 1: the constant.
        horner_curve(&[7.0], &mut out, 0.3, 1, 1);
        assert_eq!(out[0], 7.0);
        // Quadratic, 2-D: (0,0) (1,2) (2,0) at 0.5 → (1, 1).
        let mut o2 = [0.0; 2];
        horner_curve(&[0.0, 0.0, 1.0, 2.0, 2.0, 0.0], &mut o2, 0.5, 2, 3);
        assert!(close(o2[0], 1.0) && close(o2[1], 1.0), "{o2:?}");
    }

    #[test]
    fn map1_domain_is_mapped_to_unit_interval() {
        // Linear map from 10 to 20 over u in [2, 4]: u = 3 → 15.
        let m = Map1::new(2.0, 4.0, 2, vec![10.0, 20.0]);
        assert!(close(m.eval(3.0, 1)[0], 15.0));
        // Beyond the domain it extrapolates: u = 5 → 25.
        assert!(close(m.eval(5.0, 1)[0], 25.0));
        // Unused components keep (0, 0, 0, 1).
        assert_eq!(&m.eval(3.0, 1)[1..], &[0.0, 0.0, 1.0]);
    }

    #[test]
    fn map2_bilinear_and_orders() {
        // R00 = 0, R01 = 1 (v), R10 = 2 (u), R11 = 4, at (0.5, 0.25):
        // (1−u)(1−v)·0 + (1−u)v·1 + u(1−v)·2 + uv·4 = 0.125 + 0.75 + 0.5.
        let m = Map2::new((0.0, 1.0, 2), (0.0, 1.0, 2), vec![0.0, 1.0, 2.0, 4.0]);
        assert!(close(m.eval(0.5, 0.25, 1)[0], 1.375));
        // vorder > uorder takes the other branch: uorder 2, vorder 3 with
        // R_i,j = i + j² … at (u, v) = (0.5, 0.5): E[i] = 0.5;
        // Σ B_j(0.5) j² = (0·1 + 1·2 + 4·1)/4 = 1.5 → 2.0.
        let pts: Vec<f32> = (0..2)
            .flat_map(|i| (0..3).map(move |j| (i + j * j) as f32))
            .collect();
        let m = Map2::new((0.0, 1.0, 2), (0.0, 1.0, 3), pts.clone());
        assert!(close(m.eval(0.5, 0.5, 1)[0], 2.0));
        let d = m.eval_derivs(0.5, 0.5, 1);
        assert!(close(d.p[0], 2.0));
        // ∂/∂u = Σ_j B_j(v)·(R1j − R0j) = 1; ∂/∂v = 2·Σ (R_i,j+1 − R_ij)B
        // = 2·((1 + 3)/2)·… : d/dv of v-quadratic 0,1,4 at 0.5 is 2·(0.5·1 + 0.5·3) = 4.
        assert!(close(d.du[0], 1.0), "{:?}", d.du);
        assert!(close(d.dv[0], 4.0), "{:?}", d.dv);
        // uorder > vorder: the transpose gives the same surface.
        let mut tp = vec![0.0; 6];
        for i in 0..2 {
            for j in 0..3 {
                tp[j * 2 + i] = pts[i * 3 + j];
            }
        }
        let m = Map2::new((0.0, 1.0, 3), (0.0, 1.0, 2), tp);
        assert!(close(m.eval(0.5, 0.5, 1)[0], 2.0));
    }

    #[test]
    fn auto_normal_of_a_plane() {
        // The plane z = 0 spanned by u → x, v → y: normal +z.
        let pts = vec![
            0.0, 0.0, 0.0, //
            0.0, 1.0, 0.0, //
            1.0, 0.0, 0.0, //
            1.0, 1.0, 0.0,
        ];
        let m = Map2::new((0.0, 1.0, 2), (0.0, 1.0, 2), pts);
        let n = auto_normal(&m.eval_derivs(0.3, 0.6, 3), false);
        assert_eq!(n, [0.0, 0.0, 1.0]);
        // A degenerate (order 1 in v) map gives the zero normal.
        let m = Map2::new(
            (0.0, 1.0, 2),
            (0.0, 1.0, 1),
            vec![0.0, 0.0, 0.0, 1.0, 0.0, 0.0],
        );
        assert_eq!(auto_normal(&m.eval_derivs(0.5, 0.5, 3), false), [0.0; 3]);
        // Homogeneous: the same plane with w = 2 everywhere.
        let pts = vec![
            0.0, 0.0, 0.0, 2.0, //
            0.0, 2.0, 0.0, 2.0, //
            2.0, 0.0, 0.0, 2.0, //
            2.0, 2.0, 0.0, 2.0,
        ];
        let m = Map2::new((0.0, 1.0, 2), (0.0, 1.0, 2), pts);
        assert_eq!(
            auto_normal(&m.eval_derivs(0.5, 0.5, 4), true),
            [0.0, 0.0, 1.0]
        );
    }

    #[test]
    fn grid_endpoints_are_exact() {
        let g = Grid1 {
            n: 3,
            u1: 0.1,
            u2: 0.7,
        };
        assert_eq!(g.at(0), 0.1);
        assert_eq!(g.at(3), 0.7);
        assert!(close(g.at(1), 0.3));
    }

    #[test]
    fn highest_texture_map_and_vertex4_win() {
        let mut e = EvalState::default();
        assert!(e.eval1(0.5).is_none());
        e.set_enabled(MapTarget::Map1(MapKind::TexCoord1), true);
        e.set_enabled(MapTarget::Map1(MapKind::TexCoord3), true);
        e.set_enabled(MapTarget::Map1(MapKind::Vertex3), true);
        e.map1[MapKind::TexCoord3 as usize] = Map1::new(0.0, 1.0, 1, vec![5.0, 6.0, 7.0]);
        e.map1[MapKind::Vertex3 as usize] = Map1::new(0.0, 1.0, 1, vec![1.0, 2.0, 3.0]);
        let r = e.eval1(0.5).unwrap();
        assert_eq!(r.tex, Some([5.0, 6.0, 7.0, 1.0]));
        assert_eq!(r.vertex, [1.0, 2.0, 3.0, 1.0]);
        assert_eq!(r.color, None);
        e.set_enabled(MapTarget::Map1(MapKind::Vertex4), true);
        assert_eq!(e.eval1(0.5).unwrap().vertex, [0.0, 0.0, 0.0, 1.0]);
    }

    #[test]
    fn targets_decode() {
        assert_eq!(
            MapTarget::try_from(GL_MAP2_TEXTURE_COORD_2),
            Ok(MapTarget::Map2(MapKind::TexCoord2))
        );
        assert_eq!(MapTarget::Map1(MapKind::Vertex4).gl(), GL_MAP1_VERTEX_4);
        assert_eq!(MapTarget::try_from(GL_TEXTURE_2D), Err(Error::InvalidEnum));
    }
}
