//! Primitive assembly (GL 1.5 §2.6.1) for all ten modes, homogeneous
//! clipping (§2.12), the perspective divide and viewport transform
//! (§2.11.1), face culling (§3.5.1) and the provoking vertex of flat shading
//! (§2.14.7) — then setup and binning of what survives.
//!
//! Triangles are split the way Mesa's draw module does it with the last
//! vertex provoking, so that attribute planes start at the same vertex as
//! llvmpipe's: strips (i, i+1, i+2) / (i+1, i, i+2), fans (0, i+1, i+2),
//! quads (0,1,2) (0,2,3) — or (0,1,3) (1,2,3) in a batch that needs clipping —, quad strips (i+2, i, i+3) (i, i+1, i+3), polygons
//! (i+1, i+2, 0).

use crate::enums::{Face, FrontFace, Primitive};
use crate::math::Mat4;
use crate::raster::fragment::FragState;
use crate::raster::setup::{self, Rect, WinVert, NV};
use crate::raster::Scene;
use crate::tnl::ClipVert;

/// What primitive processing needs of the GL state, captured per batch.
#[derive(Clone, Copy, Debug)]
pub struct PrimState {
    pub viewport: [f32; 4],
    pub depth_range: [f32; 2],
    pub fb_h: i32,
    /// Pixels that may be written (framebuffer ∩ viewport ∩ scissor), raster coordinates.
    pub clip: Rect,
    pub cull: Option<Face>,
    pub front_face: FrontFace,
    pub flat: bool,
    pub frag: FragState,
}

/// Vertices within ±GUARD·w in x and y are rasterized without clipping
/// against the side planes (the rasterizer scissors to the viewport).
const GUARD: f32 = 2.0;

const OUT_LEFT: u8 = 1;
const OUT_RIGHT: u8 = 2;
const OUT_BOTTOM: u8 = 4;
const OUT_TOP: u8 = 8;
const OUT_NEAR: u8 = 16;
const OUT_FAR: u8 = 32;
const OUT_GUARD: u8 = 64;
const OUT_VIEW: u8 = OUT_LEFT | OUT_RIGHT | OUT_BOTTOM | OUT_TOP | OUT_NEAR | OUT_FAR;

fn outcode(c: &[f32; 4]) -> u8 {
    let [x, y, z, w] = *c;
    let mut o = 0;
    if x < -w {
        o |= OUT_LEFT;
    }
    if x > w {
        o |= OUT_RIGHT;
    }
    if y < -w {
        o |= OUT_BOTTOM;
    }
    if y > w {
        o |= OUT_TOP;
    }
    if z < -w {
        o |= OUT_NEAR;
    }
    if z > w {
        o |= OUT_FAR;
    }
    let g = GUARD * w;
    // NaN coordinates fail every comparison: treat them as outside the guard band.
    if !(x.abs() <= g && y.abs() <= g) {
        o |= OUT_GUARD;
    }
    o
}

/// Perspective divide and viewport transform in llvmpipe's float order
/// (FINDINGS §0.1): reciprocal first, fused multiply-adds for the viewport.
fn to_window(ps: &PrimState, c: &ClipVert) -> WinVert {
    let [vx, vy, vw, vh] = ps.viewport;
    let oow = 1.0f32 / c.clip[3];
    let nx = c.clip[0] * oow;
    let ny = c.clip[1] * oow;
    let nz = c.clip[2] * oow;
    let hw = vw * 0.5;
    let hh = vh * 0.5;
    let x = nx.mul_add(hw, vx + hw);
    let y = ny.mul_add(-hh, (ps.fb_h as f32 - vy) - hh);
    let [n, f] = ps.depth_range;
    let z = nz.mul_add((f - n) * 0.5, (f + n) * 0.5);
    WinVert {
        x,
        y,
        z,
        oow,
        v: c.v,
    }
}

/// Processes one batch of transformed vertices drawn with `mode`.
pub struct Assembler<'a> {
    pub ps: &'a PrimState,
    pub scene: &'a mut Scene,
    pub state: u32,
    win: Vec<WinVert>,
    codes: Vec<u8>,
}

impl<'a> Assembler<'a> {
    pub fn new(ps: &'a PrimState, scene: &'a mut Scene) -> Self {
        let state = scene.state_index(&ps.frag);
        Assembler {
            ps,
            scene,
            state,
            win: Vec::new(),
            codes: Vec::new(),
        }
    }

    pub fn run(&mut self, mode: Primitive, v: &[ClipVert]) {
        self.codes.clear();
        self.codes.extend(v.iter().map(|c| outcode(&c.clip)));
        self.win.clear();
        let ps = self.ps;
        self.win.extend(v.iter().zip(&self.codes).map(|(c, &o)| {
            if o & (OUT_GUARD | OUT_NEAR | OUT_FAR) == 0 {
                to_window(ps, c)
            } else {
                WinVert {
                    x: f32::NAN,
                    y: f32::NAN,
                    z: 0.0,
                    oow: 0.0,
                    v: c.v,
                }
            }
        }));
        let n = v.len();
        // Mesa's draw module sends a batch with any vertex outside the view
        // volume through its clipping pipeline, which splits quads along
        // the 1–3 diagonal; unclipped batches go to llvmpipe's own quad
        // split along 0–2. The diagonal changes colours, so follow it.
        let any_outside = self.codes.iter().any(|&c| c & OUT_VIEW != 0);
        match mode {
            Primitive::Points => {
                for i in 0..n {
                    self.point(v, i);
                }
            }
            Primitive::Lines => {
                for i in (0..n / 2 * 2).step_by(2) {
                    self.line(v, i, i + 1);
                }
            }
            Primitive::LineStrip | Primitive::LineLoop => {
                if n >= 2 {
                    for i in 0..n - 1 {
                        self.line(v, i, i + 1);
                    }
                    if mode == Primitive::LineLoop {
                        self.line(v, n - 1, 0);
                    }
                }
            }
            Primitive::Triangles => {
                for i in (0..n / 3 * 3).step_by(3) {
                    self.tri(v, [i, i + 1, i + 2], i + 2);
                }
            }
            Primitive::TriangleStrip => {
                for i in 0..n.saturating_sub(2) {
                    if i & 1 == 1 {
                        self.tri(v, [i + 1, i, i + 2], i + 2);
                    } else {
                        self.tri(v, [i, i + 1, i + 2], i + 2);
                    }
                }
            }
            Primitive::TriangleFan => {
                for i in 0..n.saturating_sub(2) {
                    self.tri(v, [0, i + 1, i + 2], i + 2);
                }
            }
            Primitive::Quads => {
                for i in (0..n / 4 * 4).step_by(4) {
                    if any_outside {
                        self.tri(v, [i, i + 1, i + 3], i + 3);
                        self.tri(v, [i + 1, i + 2, i + 3], i + 3);
                    } else {
                        self.tri(v, [i, i + 1, i + 2], i + 3);
                        self.tri(v, [i, i + 2, i + 3], i + 3);
                    }
                }
            }
            Primitive::QuadStrip => {
                let mut i = 0;
                while i + 3 < n {
                    self.tri(v, [i + 2, i, i + 3], i + 3);
                    self.tri(v, [i, i + 1, i + 3], i + 3);
                    i += 2;
                }
            }
            Primitive::Polygon => {
                // GL 1.5 §2.14.7: the first vertex provokes a polygon.
                for i in 0..n.saturating_sub(2) {
                    self.tri(v, [i + 1, i + 2, 0], 0);
                }
            }
        }
    }

    fn flat_color(&self, v: &[ClipVert], pv: usize) -> Option<[f32; 4]> {
        if self.ps.flat {
            Some(v[pv].v)
        } else {
            None
        }
    }

    fn point(&mut self, v: &[ClipVert], i: usize) {
        // A point is clipped by its vertex alone (GL 1.5 §2.12).
        if self.codes[i] & OUT_VIEW != 0 {
            return;
        }
        if let Some(p) =
            setup::setup_point(&self.win[i], v[i].v, self.ps.clip, self.ps.fb_h, self.state)
        {
            self.scene.add_point(p);
        }
    }

    fn line(&mut self, v: &[ClipVert], a: usize, b: usize) {
        let (ca, cb) = (self.codes[a], self.codes[b]);
        if ca & cb & OUT_VIEW != 0 {
            return;
        }
        let flat = self.flat_color(v, b);
        let (wa, wb) = if (ca | cb) & OUT_VIEW == 0 {
            (self.win[a], self.win[b])
        } else {
            // Clip the segment against the view volume (GL 1.5 §2.12).
            let (mut t0, mut t1) = (0.0f32, 1.0f32);
            let (p, q) = (v[a].clip, v[b].clip);
            for plane in PLANES {
                let d0 = plane_dist(&plane, &p, 1.0);
                let d1 = plane_dist(&plane, &q, 1.0);
                if d0 < 0.0 && d1 < 0.0 {
                    return;
                }
                if d0 < 0.0 {
                    t0 = t0.max(d0 / (d0 - d1));
                } else if d1 < 0.0 {
                    t1 = t1.min(d0 / (d0 - d1));
                }
            }
            if t0 >= t1 {
                return;
            }
            let ea = if t0 > 0.0 {
                lerp_vert(&v[a], &v[b], t0)
            } else {
                v[a]
            };
            let eb = if t1 < 1.0 {
                lerp_vert(&v[a], &v[b], t1)
            } else {
                v[b]
            };
            (to_window(self.ps, &ea), to_window(self.ps, &eb))
        };
        if let Some(l) = setup::setup_line(&wa, &wb, flat, self.ps.clip, self.ps.fb_h, self.state) {
            self.scene.add_line(l);
        }
    }

    fn tri(&mut self, v: &[ClipVert], idx: [usize; 3], pv: usize) {
        let c = idx.map(|i| self.codes[i]);
        if c[0] & c[1] & c[2] & OUT_VIEW != 0 {
            return;
        }
        let flat = self.flat_color(v, pv);
        if (c[0] | c[1] | c[2]) & (OUT_GUARD | OUT_NEAR | OUT_FAR) == 0 {
            let w = idx.map(|i| self.win[i]);
            self.emit_tri(&w, flat);
            return;
        }
        // Clip against the near and far planes, and against the guard band
        // where a vertex lies beyond it (GL 1.5 §2.12).
        let mut poly: Vec<ClipVert> = idx.iter().map(|&i| v[i]).collect();
        let or = c[0] | c[1] | c[2];
        for plane in PLANES {
            let needed = match plane.kind {
                PlaneKind::Near => or & OUT_NEAR != 0,
                PlaneKind::Far => or & OUT_FAR != 0,
                PlaneKind::Side => or & OUT_GUARD != 0,
            };
            if needed {
                poly = clip_poly(
                    &poly,
                    &plane,
                    if plane.kind == PlaneKind::Side {
                        GUARD
                    } else {
                        1.0
                    },
                );
                if poly.len() < 3 {
                    return;
                }
            }
        }
        let w: Vec<WinVert> = poly.iter().map(|p| to_window(self.ps, p)).collect();
        for i in 1..w.len() - 1 {
            self.emit_tri(&[w[0], w[i], w[i + 1]], flat);
        }
    }

    fn emit_tri(&mut self, w: &[WinVert; 3], flat: Option<[f32; 4]>) {
        if let Some(cull) = self.ps.cull {
            let area = setup::snapped_area(w);
            // area > 0 ⇔ counter-clockwise in GL window coordinates.
            let front = (area > 0) == (self.ps.front_face == FrontFace::Ccw);
            let culled = match cull {
                Face::Front => front,
                Face::Back => !front,
                Face::FrontAndBack => true,
            };
            if culled {
                return;
            }
        }
        if let Some(t) = setup::setup_tri(w, flat, self.ps.clip, self.state) {
            self.scene.add_tri(t);
        }
    }
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum PlaneKind {
    Near,
    Far,
    Side,
}

/// A clip plane `s·coord + w·k ≥ 0` on axis `axis` (k = 1 for the view
/// volume, GUARD for the guard band).
#[derive(Clone, Copy)]
struct ClipPlane {
    axis: usize,
    sign: f32,
    kind: PlaneKind,
}

const PLANES: [ClipPlane; 6] = [
    ClipPlane {
        axis: 2,
        sign: 1.0,
        kind: PlaneKind::Near,
    },
    ClipPlane {
        axis: 2,
        sign: -1.0,
        kind: PlaneKind::Far,
    },
    ClipPlane {
        axis: 0,
        sign: 1.0,
        kind: PlaneKind::Side,
    },
    ClipPlane {
        axis: 0,
        sign: -1.0,
        kind: PlaneKind::Side,
    },
    ClipPlane {
        axis: 1,
        sign: 1.0,
        kind: PlaneKind::Side,
    },
    ClipPlane {
        axis: 1,
        sign: -1.0,
        kind: PlaneKind::Side,
    },
];

#[inline]
fn plane_dist(p: &ClipPlane, c: &[f32; 4], k: f32) -> f32 {
    p.sign * c[p.axis] + k * c[3]
}

fn lerp_vert(a: &ClipVert, b: &ClipVert, t: f32) -> ClipVert {
    ClipVert {
        clip: std::array::from_fn(|i| a.clip[i] + t * (b.clip[i] - a.clip[i])),
        v: std::array::from_fn(|i| a.v[i] + t * (b.v[i] - a.v[i])),
    }
}

/// Sutherland–Hodgman against one plane; attributes are linear in clip space.
fn clip_poly(poly: &[ClipVert], plane: &ClipPlane, k: f32) -> Vec<ClipVert> {
    let mut out = Vec::with_capacity(poly.len() + 1);
    let n = poly.len();
    for i in 0..n {
        let a = &poly[i];
        let b = &poly[(i + 1) % n];
        let da = plane_dist(plane, &a.clip, k);
        let db = plane_dist(plane, &b.clip, k);
        if da >= 0.0 {
            out.push(*a);
        }
        if (da >= 0.0) != (db >= 0.0) {
            // Interpolate from the inside vertex for a consistent result.
            let t = da / (da - db);
            out.push(lerp_vert(a, b, t));
        }
    }
    out
}

/// The combined matrix vertices are transformed with.
pub fn mvp(projection: &Mat4, modelview: &Mat4) -> Mat4 {
    projection.mul(modelview)
}

#[allow(dead_code)]
const _: () = assert!(NV == 4);
