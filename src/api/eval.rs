//! Evaluator commands (GL 1.5 §5.1): glMap1/glMap2, glGetMap, glEvalCoord,
//! glMapGrid, glEvalMesh, glEvalPoint. Evaluation feeds the immediate-mode
//! vertex path with the evaluated values standing in for the current
//! ones, which it leaves unchanged. All of these but glGetMap are compiled
//! into display lists (§5.4).

use crate::api::GetKind;
use crate::context::Context;
use crate::dlist::compile;
use crate::enums::Primitive;
use crate::error::{Error, GlResult};
use crate::eval::{Evaluated, Grid1, Map1, Map2, MapKind, MapQuery, MapTarget, MeshMode};
use crate::eval::{Grid2, MAX_EVAL_ORDER};
use crate::gl::*;

/// The control points of a map, gathered from `points` (`stride` values
/// apart in u, `vstride` in v) into u-major order. The caller has checked
/// the orders and strides; `points` too short is GL_INVALID_VALUE.
fn gather<T: Copy>(
    points: &[T],
    k: usize,
    (ustride, uorder): (usize, usize),
    (vstride, vorder): (usize, usize),
    conv: impl Fn(T) -> f32,
) -> GlResult<Vec<f32>> {
    let need = (uorder - 1) * ustride + (vorder - 1) * vstride + k;
    if points.len() < need {
        return Err(Error::InvalidValue);
    }
    let mut out = Vec::with_capacity(uorder * vorder * k);
    for i in 0..uorder {
        for j in 0..vorder {
            let at = i * ustride + j * vstride;
            out.extend(points[at..at + k].iter().map(|&x| conv(x)));
        }
    }
    Ok(out)
}

impl Context {
    /// The checks glMap1 and glMap2 share (Mesa's order): domain, orders,
    /// strides, then the active texture unit (§5.1).
    fn map_check(&self, k: usize, dims: &[(f32, f32, i32, i32)]) -> GlResult {
        self.outside_begin_end()?;
        for &(a, b, stride, order) in dims {
            if a == b || !(1..=MAX_EVAL_ORDER).contains(&order) || stride < k as i32 {
                return Err(Error::InvalidValue);
            }
        }
        if self.st.texture.active != 0 {
            return Err(Error::InvalidOperation);
        }
        Ok(())
    }

    /// GL_INVALID_OPERATION when the active texture unit is not
    /// GL_TEXTURE0 (glMap1/glMap2, §5.1). Not checked while a list is
    /// being compiled: the compiled command checks it when it runs.
    pub fn check_eval_unit(&self) -> GlResult {
        if !self.dl.compiling() && self.st.texture.active != 0 {
            return Err(Error::InvalidOperation);
        }
        Ok(())
    }

    fn map1_any<T: Copy>(
        &mut self,
        kind: MapKind,
        (u1, u2): (f32, f32),
        stride: i32,
        order: i32,
        points: &[T],
        conv: impl Fn(T) -> f32,
    ) -> GlResult {
        let k = kind.k();
        self.map_check(k, &[(u1, u2, stride, order)])?;
        let pts = gather(points, k, (stride as usize, order as usize), (0, 1), conv)?;
        self.st.eval.map1[kind as usize] = Map1::new(u1, u2, order as usize, pts);
        Ok(())
    }

    /// glMap1f: `order` control points of the map `kind`, `stride` floats
    /// apart in `points`, over [u1, u2]. GL_INVALID_VALUE if u1 = u2, the
    /// order is outside 1..=GL_MAX_EVAL_ORDER, the stride is below k or
    /// `points` is too short; GL_INVALID_OPERATION inside glBegin/glEnd or
    /// with GL_ACTIVE_TEXTURE not GL_TEXTURE0.
    pub fn map1f(
        &mut self,
        kind: MapKind,
        u1: f32,
        u2: f32,
        stride: i32,
        order: i32,
        points: &[f32],
    ) -> GlResult {
        compile!(self, [points = points.to_vec()], |c| c
            .map1f(kind, u1, u2, stride, order, &points));
        self.map1_any(kind, (u1, u2), stride, order, points, |x| x)
    }

    /// glMap1d: as [`Context::map1f`]; the values are kept as floats (as Mesa does).
    pub fn map1d(
        &mut self,
        kind: MapKind,
        u1: f64,
        u2: f64,
        stride: i32,
        order: i32,
        points: &[f64],
    ) -> GlResult {
        compile!(self, [points = points.to_vec()], |c| c
            .map1d(kind, u1, u2, stride, order, &points));
        self.map1_any(kind, (u1 as f32, u2 as f32), stride, order, points, |x| {
            x as f32
        })
    }

    fn map2_any<T: Copy>(
        &mut self,
        kind: MapKind,
        u: (f32, f32, i32, i32),
        v: (f32, f32, i32, i32),
        points: &[T],
        conv: impl Fn(T) -> f32,
    ) -> GlResult {
        let k = kind.k();
        self.map_check(k, &[u, v])?;
        let (ud, vd) = ((u.2 as usize, u.3 as usize), (v.2 as usize, v.3 as usize));
        let pts = gather(points, k, ud, vd, conv)?;
        self.st.eval.map2[kind as usize] = Map2::new((u.0, u.1, ud.1), (v.0, v.1, vd.1), pts);
        Ok(())
    }

    /// glMap2f: uorder × vorder control points R_ij at
    /// `points[i·ustride + j·vstride..]`, over [u1, u2] × [v1, v2]; errors
    /// as [`Context::map1f`] for either dimension.
    #[allow(clippy::too_many_arguments)]
    pub fn map2f(
        &mut self,
        kind: MapKind,
        u1: f32,
        u2: f32,
        ustride: i32,
        uorder: i32,
        v1: f32,
        v2: f32,
        vstride: i32,
        vorder: i32,
        points: &[f32],
    ) -> GlResult {
        compile!(self, [points = points.to_vec()], |c| c.map2f(
            kind, u1, u2, ustride, uorder, v1, v2, vstride, vorder, &points
        ));
        let (u, v) = ((u1, u2, ustride, uorder), (v1, v2, vstride, vorder));
        self.map2_any(kind, u, v, points, |x| x)
    }

    /// glMap2d: as [`Context::map2f`], kept as floats.
    #[allow(clippy::too_many_arguments)]
    pub fn map2d(
        &mut self,
        kind: MapKind,
        u1: f64,
        u2: f64,
        ustride: i32,
        uorder: i32,
        v1: f64,
        v2: f64,
        vstride: i32,
        vorder: i32,
        points: &[f64],
    ) -> GlResult {
        compile!(self, [points = points.to_vec()], |c| c.map2d(
            kind, u1, u2, ustride, uorder, v1, v2, vstride, vorder, &points
        ));
        let u = (u1 as f32, u2 as f32, ustride, uorder);
        let v = (v1 as f32, v2 as f32, vstride, vorder);
        self.map2_any(kind, u, v, points, |x| x as f32)
    }

    /// glGetMap: the control points (u-major), the order(s) or the domain
    /// of a map.
    pub fn get_map(&self, target: MapTarget, query: MapQuery) -> GlResult<Vec<f32>> {
        self.outside_begin_end()?;
        let ev = &self.st.eval;
        Ok(match (target, query) {
            (MapTarget::Map1(k), q) => {
                let m = &ev.map1[k as usize];
                match q {
                    MapQuery::Coeff => m.points.clone(),
                    MapQuery::Order => vec![m.order as f32],
                    MapQuery::Domain => vec![m.u1, m.u2],
                }
            }
            (MapTarget::Map2(k), q) => {
                let m = &ev.map2[k as usize];
                match q {
                    MapQuery::Coeff => m.points.clone(),
                    MapQuery::Order => vec![m.uorder as f32, m.vorder as f32],
                    MapQuery::Domain => vec![m.u1, m.u2, m.v1, m.v2],
                }
            }
        })
    }

    /// Issues an evaluated vertex: its attributes replace the current
    /// ones for this vertex only; the current colour, normal and texture
    /// coordinates, and the GL_COLOR_MATERIAL-tracked material, stay as
    /// they were (§5.1).
    fn emit_evaluated(&mut self, e: Evaluated) {
        let cur = &mut self.st.current;
        let saved = (cur.color, cur.normal, cur.texcoord[0]);
        if let Some(c) = e.color {
            cur.color = c;
        }
        if let Some(n) = e.normal {
            cur.normal = n;
        }
        if let Some(t) = e.tex {
            cur.texcoord[0] = t;
        }
        let [x, y, z, w] = e.vertex;
        self.vertex(x, y, z, w);
        let cur = &mut self.st.current;
        (cur.color, cur.normal, cur.texcoord[0]) = saved;
    }

    /// glEvalCoord1f: evaluates the enabled one-dimensional maps at u and
    /// issues the vertex (nothing without an enabled vertex map). Legal
    /// inside glBegin/glEnd; outside it the vertex has no effect.
    pub fn eval_coord1(&mut self, u: f32) {
        compile!(self, |c| c.eval_coord1(u));
        if let Some(e) = self.st.eval.eval1(u) {
            self.emit_evaluated(e);
        }
    }

    /// glEvalCoord2f: evaluates the enabled two-dimensional maps at (u, v).
    pub fn eval_coord2(&mut self, u: f32, v: f32) {
        compile!(self, |c| c.eval_coord2(u, v));
        if let Some(e) = self.st.eval.eval2(u, v) {
            self.emit_evaluated(e);
        }
    }

    /// glMapGrid1f: n partitions of [u1, u2]; GL_INVALID_VALUE if n ≤ 0.
    pub fn map_grid1(&mut self, n: i32, u1: f32, u2: f32) -> GlResult {
        compile!(self, |c| c.map_grid1(n, u1, u2));
        self.outside_begin_end()?;
        if n <= 0 {
            return Err(Error::InvalidValue);
        }
        self.st.eval.grid1 = Grid1 { n, u1, u2 };
        Ok(())
    }

    /// glMapGrid2f; GL_INVALID_VALUE if nu ≤ 0 or nv ≤ 0.
    pub fn map_grid2(&mut self, nu: i32, u1: f32, u2: f32, nv: i32, v1: f32, v2: f32) -> GlResult {
        compile!(self, |c| c.map_grid2(nu, u1, u2, nv, v1, v2));
        self.outside_begin_end()?;
        if nu <= 0 || nv <= 0 {
            return Err(Error::InvalidValue);
        }
        self.st.eval.grid2 = Grid2 {
            u: Grid1 { n: nu, u1, u2 },
            v: Grid1 {
                n: nv,
                u1: v1,
                u2: v2,
            },
        };
        Ok(())
    }

    /// glEvalPoint1: glEvalCoord1 at grid point i.
    pub fn eval_point1(&mut self, i: i32) {
        compile!(self, |c| c.eval_point1(i));
        let u = self.st.eval.grid1.at(i);
        self.eval_coord1(u);
    }

    /// glEvalPoint2: glEvalCoord2 at grid point (i, j).
    pub fn eval_point2(&mut self, i: i32, j: i32) {
        compile!(self, |c| c.eval_point2(i, j));
        let g = self.st.eval.grid2;
        self.eval_coord2(g.u.at(i), g.v.at(j));
    }

    /// glEvalMesh1: GL_POINT → GL_POINTS, GL_LINE → GL_LINE_STRIP over
    /// grid points i1..=i2. GL_INVALID_ENUM for GL_FILL,
    /// GL_INVALID_OPERATION inside glBegin/glEnd.
    pub fn eval_mesh1(&mut self, mode: MeshMode, i1: i32, i2: i32) -> GlResult {
        compile!(self, |c| c.eval_mesh1(mode, i1, i2));
        self.outside_begin_end()?;
        let prim = match mode {
            MeshMode::Point => Primitive::Points,
            MeshMode::Line => Primitive::LineStrip,
            MeshMode::Fill => return Err(Error::InvalidEnum),
        };
        if !self.st.eval.has_vertex(false) {
            return Ok(());
        }
        self.begin(prim)?;
        for i in i1..=i2 {
            self.eval_point1(i);
        }
        self.end()
    }

    /// glEvalMesh2 over grid points [i1, i2] × [j1, j2] (§5.1). GL_FILL
    /// draws each row as a GL_TRIANGLE_STRIP with the QUAD_STRIP's vertex
    /// order, as Mesa does: the same quads, split the way Mesa splits them.
    pub fn eval_mesh2(&mut self, mode: MeshMode, i1: i32, i2: i32, j1: i32, j2: i32) -> GlResult {
        compile!(self, |c| c.eval_mesh2(mode, i1, i2, j1, j2));
        self.outside_begin_end()?;
        if !self.st.eval.has_vertex(true) {
            return Ok(());
        }
        match mode {
            MeshMode::Fill => {
                for j in j1..j2 {
                    self.begin(Primitive::TriangleStrip)?;
                    for i in i1..=i2 {
                        self.eval_point2(i, j);
                        self.eval_point2(i, j + 1);
                    }
                    self.end()?;
                }
            }
            MeshMode::Line => {
                for j in j1..=j2 {
                    self.begin(Primitive::LineStrip)?;
                    for i in i1..=i2 {
                        self.eval_point2(i, j);
                    }
                    self.end()?;
                }
                for i in i1..=i2 {
                    self.begin(Primitive::LineStrip)?;
                    for j in j1..=j2 {
                        self.eval_point2(i, j);
                    }
                    self.end()?;
                }
            }
            MeshMode::Point => {
                self.begin(Primitive::Points)?;
                for j in j1..=j2 {
                    for i in i1..=i2 {
                        self.eval_point2(i, j);
                    }
                }
                self.end()?;
            }
        }
        Ok(())
    }

    /// The evaluator state of glGet (table 6.23), for `get`.
    pub(crate) fn eval_get(&self, pname: u32) -> Option<(GetKind, Vec<f64>)> {
        let ev = &self.st.eval;
        let (g1, g2) = (&ev.grid1, &ev.grid2);
        Some(match pname {
            GL_MAP1_GRID_DOMAIN => (GetKind::Float, vec![g1.u1 as f64, g1.u2 as f64]),
            GL_MAP1_GRID_SEGMENTS => (GetKind::Int, vec![g1.n as f64]),
            GL_MAP2_GRID_DOMAIN => (
                GetKind::Float,
                [g2.u.u1, g2.u.u2, g2.v.u1, g2.v.u2]
                    .map(|x| x as f64)
                    .to_vec(),
            ),
            GL_MAP2_GRID_SEGMENTS => (GetKind::Int, vec![g2.u.n as f64, g2.v.n as f64]),
            GL_MAX_EVAL_ORDER => (GetKind::Int, vec![MAX_EVAL_ORDER as f64]),
            _ => return None,
        })
    }
}
