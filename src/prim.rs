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

use crate::clip_planes::{dot4, UserClip};
use crate::enums::{Face, FrontFace, PolygonMode, Primitive};
use crate::light::LitColor;
use crate::math::Mat4;
use crate::raster::fragment::FragState;
use crate::raster::setup::soa::{TriLanes, LANES};
use crate::raster::setup::{self, slot, Plane, Rect, Varyings, WinVert};
use crate::raster::Scene;
use crate::tnl::ClipVert;

/// What primitive processing needs of the GL state, captured per batch.
#[derive(Clone, Debug)]
pub struct PrimState {
    pub viewport: [f32; 4],
    pub depth_range: [f32; 2],
    pub fb_h: i32,
    /// Pixels a triangle may write (framebuffer ∩ viewport ∩ scissor),
    /// raster coordinates: llvmpipe holds triangles to the viewport.
    pub clip: Rect,
    /// Pixels a point or line may write (framebuffer ∩ scissor): once its
    /// vertices pass the clip volume, a wide point or line is rasterized
    /// whole, also past the viewport's edges (the viewport does not
    /// scissor, GL 1.5 §2.11, §3.3, §3.4; measured on llvmpipe), and so are
    /// the points and lines of POINT- and LINE-mode polygons.
    pub point_line_clip: Rect,
    pub cull: Option<Face>,
    pub front_face: FrontFace,
    pub flat: bool,
    /// glPointSize, clamped to the glPointParameter range.
    pub point_size: f32,
    /// GL_POINT_SMOOTH.
    pub point_smooth: bool,
    /// glLineWidth, GL_LINE_SMOOTH, glLineStipple.
    pub line: crate::raster::lines::LineStyle,
    /// Polygon offset (factor, units) for filled polygons, when enabled
    /// and applied by setup (outside the draw pipeline).
    pub offset: Option<(f32, f32)>,
    pub frag: FragState,
    /// glPolygonMode of front and back faces (§3.5.4).
    pub poly_mode: [PolygonMode; 2],
    /// Triangles take the stages of Mesa's draw pipeline (unfilled polygons
    /// or the polygon stipple on: see `prim_unfilled.rs`).
    pub pipeline: bool,
    /// Mesa's state tracker turns smooth-shaded GL_QUADS of glBegin/glEnd
    /// and glDrawArrays into indexed triangles (0,1,2), (0,2,3); flat ones,
    /// glDrawElements' and display lists' stay quads, which llvmpipe
    /// splits (0,1,3), (1,2,3) (measured with a fogged non-planar quad).
    pub quads_as_triangles: bool,
    /// In the pipeline: offset factor, units and the FILL/LINE/POINT enables.
    pub pipe_offset: (f32, f32, [bool; 3]),
    /// The enabled user clip planes in clip coordinates (§2.12).
    pub user_clip: UserClip,
}

#[path = "prim_unfilled.rs"]
mod unfilled;

/// Edge k of a triangle (from its vertex k to vertex k+1 mod 3) is a
/// boundary edge of the primitive it came from (Mesa's DRAW_PIPE_EDGE_FLAG_k).
const E0: u8 = 1;
const E1: u8 = 2;
const E2: u8 = 4;
const E_ALL: u8 = 7;
/// Restart the line stipple in LINE mode (Mesa's DRAW_PIPE_RESET_STIPPLE):
/// set on every independent, strip and fan triangle, but only on the first
/// triangle of a quad, of a quad-strip pair and of a polygon, so a quad's
/// or polygon's outline is one stipple run.
const RESET: u8 = 8;

// Clip-mask bit k is plane k of Mesa's draw module, in the order its
// clipper visits them: right, left, top, bottom, near, far.

/// Plane `k` as (axis, sign): distance = sign·coord[axis] + w.
const PLANES: [(usize, f32); 6] = [
    (0, -1.0),
    (0, 1.0),
    (1, -1.0),
    (1, 1.0),
    (2, 1.0),
    (2, -1.0),
];

#[inline(always)]
fn plane_dist(k: usize, c: &[f32; 4]) -> f32 {
    let (axis, sign) = PLANES[k];
    sign * c[axis] + c[3]
}

/// Bits 0–5 of [`outcode`]: the view volume planes.
// `!(d >= 0.0)` is meant: it is true for NaN.
#[allow(clippy::neg_cmp_op_on_partial_ord)]
#[cfg(any(test, not(target_arch = "x86_64")))]
#[inline(always)]
fn view_code_scalar(c: &[f32; 4]) -> u16 {
    let mut o = 0;
    for k in 0..6 {
        // Outside when d < 0 or d is NaN, i.e. when not d ≥ 0 (one compare).
        let d = plane_dist(k, c);
        o |= (!(d >= 0.0) as u16) << k;
    }
    o
}

#[cfg(not(target_arch = "x86_64"))]
#[inline(always)]
fn view_code(c: &[f32; 4]) -> u16 {
    view_code_scalar(c)
}

/// [`view_code_scalar`] with SSE (baseline on x86_64), six planes in two vector
/// compares instead of six scalar ones: lane k computes plane k's
/// `sign * c[axis] + c[3]` exactly as [`plane_dist`] does (a multiply,
/// then an add: no contraction), and `cmpnge` is `!(d >= 0.0)`, true for
/// NaN — the same bits.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn view_code(c: &[f32; 4]) -> u16 {
    use std::arch::x86_64::*;
    // SAFETY: SSE is part of the x86_64 baseline: every x86_64 CPU has
    // these instructions, and they only read and write registers.
    unsafe {
        // Lanes x, y, z, w (`_mm_set_ps` takes them highest first).
        let v = _mm_set_ps(c[3], c[2], c[1], c[0]);
        let w = _mm_shuffle_ps::<0xFF>(v, v);
        // Planes 0–3: axes x x y y, signs − + − + (PLANES).
        let xxyy = _mm_shuffle_ps::<0b01_01_00_00>(v, v);
        let d03 = _mm_add_ps(_mm_mul_ps(_mm_set_ps(1.0, -1.0, 1.0, -1.0), xxyy), w);
        // Planes 4–5: axis z, signs + − (lanes 2 and 3 are ignored).
        let zz = _mm_shuffle_ps::<0b10_10_10_10>(v, v);
        let d45 = _mm_add_ps(_mm_mul_ps(_mm_set_ps(1.0, 1.0, -1.0, 1.0), zz), w);
        let zero = _mm_setzero_ps();
        let m03 = _mm_movemask_ps(_mm_cmpnge_ps(d03, zero));
        let m45 = _mm_movemask_ps(_mm_cmpnge_ps(d45, zero)) & 3;
        (m03 | m45 << 4) as u16
    }
}

/// Bits 0–5: the view volume planes; bit 6 + i: the i-th enabled user
/// plane (Mesa's clip-mask layout).
// `!(d >= 0.0)` is meant: it is true for NaN.
#[allow(clippy::neg_cmp_op_on_partial_ord)]
#[inline(always)]
fn outcode(c: &[f32; 4], user: &UserClip) -> u16 {
    let mut o = view_code(c);
    for (i, p) in user.planes[..user.count].iter().enumerate() {
        let d = dot4(p, c);
        o |= (!(d >= 0.0) as u16) << (6 + i);
    }
    o
}

/// The viewport transform's terms (§2.11.1), computed once per batch:
/// the same values the window transform computed per vertex (each is one
/// float operation on the batch's constants), so hoisting them changes no
/// result.
#[derive(Clone, Copy)]
struct ViewTerms {
    /// Half the viewport width and height.
    hw: f32,
    hh: f32,
    /// `vx + hw`, `(fb_h − vy) − hh`: the window centre.
    cx: f32,
    cy: f32,
    /// `(f − n)/2`, `(f + n)/2` of the depth range.
    zs: f32,
    zc: f32,
}

impl ViewTerms {
    #[inline(always)]
    fn new(ps: &PrimState) -> Self {
        let [vx, vy, vw, vh] = ps.viewport;
        let hw = vw * 0.5;
        let hh = vh * 0.5;
        let [n, f] = ps.depth_range;
        ViewTerms {
            hw,
            hh,
            cx: vx + hw,
            cy: (ps.fb_h as f32 - vy) - hh,
            zs: (f - n) * 0.5,
            zc: (f + n) * 0.5,
        }
    }

    /// Perspective divide and viewport transform in llvmpipe's float order
    /// (FINDINGS §0.1): reciprocal first, fused multiply-adds for the viewport.
    #[inline(always)]
    fn window<const N: usize>(&self, c: &ClipVert<N>) -> WinVert {
        let oow = 1.0f32 / c.clip[3];
        let nx = c.clip[0] * oow;
        let ny = c.clip[1] * oow;
        let nz = c.clip[2] * oow;
        let x = nx.mul_add(self.hw, self.cx);
        let y = ny.mul_add(-self.hh, self.cy);
        let z = nz.mul_add(self.zs, self.zc);
        WinVert { x, y, z, oow }
    }
}

/// Each vertex's clip mask, and its window position when it is inside (one
/// pass over the batch).
#[inline(always)]
fn window_pass<const N: usize>(
    ps: &PrimState,
    v: &[ClipVert<N>],
    codes: &mut Vec<u16>,
    win: &mut Vec<WinVert>,
) {
    const OUTSIDE: WinVert = WinVert {
        x: f32::NAN,
        y: f32::NAN,
        z: 0.0,
        oow: 0.0,
    };
    // Sized first, then written in place: no capacity check per vertex.
    codes.clear();
    win.clear();
    codes.resize(v.len(), 0);
    win.resize(v.len(), OUTSIDE);
    let user = &ps.user_clip;
    let vt = ViewTerms::new(ps);
    let pairs = v.iter().zip(codes.iter_mut()).zip(win.iter_mut());
    if user.count == 0 {
        // No user planes (the usual case): the view volume alone, without
        // the plane loop's per-vertex test.
        for ((c, code), w) in pairs {
            let o = view_code(&c.clip);
            *code = o;
            if o == 0 {
                *w = vt.window(c);
            }
        }
        return;
    }
    for ((c, code), w) in pairs {
        let o = outcode(&c.clip, user);
        *code = o;
        if o == 0 {
            *w = vt.window(c);
        }
    }
}

/// Where primitives that survive clipping and culling go instead of setup
/// and binning in GL_SELECT and GL_FEEDBACK mode (GL 1.5 §5.2, §5.3):
/// window coordinates (y down, as setup takes them) and attribute slots.
pub trait PrimSink {
    fn point(&mut self, w: &WinVert, a: &[f32]);
    /// `reset`: the line stipple restarts with this line (GL_LINE_RESET_TOKEN).
    fn line(&mut self, w: [&WinVert; 2], a: [&[f32]; 2], reset: bool);
    fn triangle(&mut self, w: [&WinVert; 3], a: [&[f32]; 3]);
    /// A LINE-mode polygon asked for a stipple restart but drew no edge:
    /// the restart carries over to the next line (draw_pipe_feedback).
    fn reset_pending(&mut self) {}
}

/// An assembler's per-vertex working arrays (window positions, clip
/// masks), kept by the context between batches so that small batches do
/// not allocate them.
#[derive(Default)]
pub struct AsmBuffers {
    win: Vec<WinVert>,
    codes: Vec<u16>,
}

/// Processes one batch of transformed vertices drawn with `mode`.
pub struct Assembler<'a> {
    pub ps: &'a PrimState,
    pub scene: &'a mut Scene,
    pub state: u32,
    win: Vec<WinVert>,
    codes: Vec<u16>,
    /// Back-face colours of two-sided lighting, per vertex.
    back: Option<&'a [LitColor]>,
    /// Selection or feedback instead of rasterization.
    sink: Option<&'a mut dyn PrimSink>,
    /// glEdgeFlag of each vertex (None: all true).
    edge_flags: Option<&'a [bool]>,
    /// Derived point sizes per vertex, when attenuated (GL 1.5 §3.3).
    point_sizes: Option<&'a [f32]>,
    /// The line stipple counter (GL 1.5 §3.4.3).
    stipple_counter: f32,
    /// Where a full scene is rasterized mid-batch (see `Scene::is_full`).
    flush: Option<(
        &'a mut crate::raster::pool::Pool,
        &'a std::sync::Arc<crate::framebuffer::Framebuffer>,
    )>,
}

impl<'a> Assembler<'a> {
    pub fn new(ps: &'a PrimState, scene: &'a mut Scene) -> Self {
        let state = scene.state_index(&ps.frag);
        Self::with_state(ps, scene, state, None)
    }

    /// An assembler whose primitives go to `sink`, never to the scene.
    pub fn with_sink(ps: &'a PrimState, scene: &'a mut Scene, sink: &'a mut dyn PrimSink) -> Self {
        Self::with_state(ps, scene, 0, Some(sink))
    }

    fn with_state(
        ps: &'a PrimState,
        scene: &'a mut Scene,
        state: u32,
        sink: Option<&'a mut dyn PrimSink>,
    ) -> Self {
        Assembler {
            ps,
            scene,
            state,
            win: Vec::new(),
            codes: Vec::new(),
            back: None,
            sink,
            edge_flags: None,
            point_sizes: None,
            stipple_counter: 0.0,
            flush: None,
        }
    }

    /// Uses `b`'s allocations for the per-vertex arrays.
    pub fn with_buffers(mut self, b: AsmBuffers) -> Self {
        self.win = b.win;
        self.codes = b.codes;
        self
    }

    /// The per-vertex arrays, to reuse for the next batch.
    pub fn into_buffers(self) -> AsmBuffers {
        AsmBuffers {
            win: self.win,
            codes: self.codes,
        }
    }

    /// The edge flag of each vertex (§2.6.2), for polygon modes LINE and POINT.
    pub fn with_edge_flags(mut self, flags: &'a [bool]) -> Self {
        self.edge_flags = Some(flags);
        self
    }

    /// Distance of clip-space `c` to clip-mask plane `k`.
    #[inline]
    fn dist(&self, k: usize, c: &[f32; 4]) -> f32 {
        if k < 6 {
            plane_dist(k, c)
        } else {
            dot4(&self.ps.user_clip.planes[k - 6], c)
        }
    }

    /// Submits the scene to `pool` (to rasterize into `fb`) whenever it is
    /// full, so that a large batch does not build one huge scene, and goes
    /// on binning while the pool rasterizes.
    pub fn with_flush(
        mut self,
        pool: &'a mut crate::raster::pool::Pool,
        fb: &'a std::sync::Arc<crate::framebuffer::Framebuffer>,
    ) -> Self {
        self.flush = Some((pool, fb));
        self
    }

    /// The flush of [`Self::with_flush`]: everything binned so far runs
    /// (in order), and the batch goes on in an empty scene.
    #[inline]
    fn flush_if_full(&mut self) {
        if let Some((pool, fb)) = &mut self.flush {
            if pool.submit_if_due(self.scene, fb) {
                self.state = self.scene.state_index(&self.ps.frag);
            }
        }
    }

    /// Attenuated points: each vertex's derived size.
    pub fn with_point_sizes(mut self, sizes: &'a [f32]) -> Self {
        self.point_sizes = Some(sizes);
        self
    }

    /// Two-sided lighting: polygons facing back take these colours (§2.14.1).
    pub fn with_back_colors(mut self, back: &'a [LitColor]) -> Self {
        self.back = Some(back);
        self
    }

    pub fn run<const N: usize>(&mut self, mode: Primitive, v: &[ClipVert<N>]) {
        if crate::cpu::has_fma() {
            // SAFETY: the CPU has FMA, SSE4.1 and AVX2 (checked at run time).
            unsafe { self.run_fma(mode, v) }
        } else {
            self.run_modes::<N, false>(mode, v)
        }
    }

    /// [`Self::run`] with hardware FMA, SSE4.1 and AVX2: the window pass,
    /// assembly and the common case of triangle setup are inlined here, so
    /// `ViewTerms::window`'s `mul_add`s are single instructions (fused either way)
    /// and the snap's round-to-nearest-even is SSE4.1's `roundss` — the
    /// same results in fewer instructions.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "fma,sse4.1,avx2")]
    unsafe fn run_fma<const N: usize>(&mut self, mode: Primitive, v: &[ClipVert<N>]) {
        self.run_modes::<N, true>(mode, v)
    }

    #[cfg(not(target_arch = "x86_64"))]
    unsafe fn run_fma<const N: usize>(&mut self, mode: Primitive, v: &[ClipVert<N>]) {
        self.run_modes::<N, true>(mode, v)
    }

    /// `LANEWISE`: independent triangles take the lane-wise setup
    /// ([`Self::triangles_lanewise`]) where they can — only when compiled
    /// for AVX2, where it is faster; the results are the same.
    #[inline(always)]
    fn run_modes<const N: usize, const LANEWISE: bool>(
        &mut self,
        mode: Primitive,
        v: &[ClipVert<N>],
    ) {
        window_pass(self.ps, v, &mut self.codes, &mut self.win);
        let n = v.len();
        // Mesa's draw module sends a batch with any vertex outside the view
        // volume through its clipping pipeline, which splits quads along
        // the 1–3 diagonal; unclipped batches go to llvmpipe's own quad
        // split along 0–2. The diagonal changes colours, so follow it.
        // Mesa's pipeline (unfilled polygons, stipple) splits them the same
        // way, and selection and feedback always take it.
        let any_outside =
            self.sink.is_some() || self.ps.pipeline || self.codes.iter().any(|&c| c != 0);
        match mode {
            Primitive::Points => {
                for i in 0..n {
                    self.point(v, i);
                }
            }
            Primitive::Lines => {
                for i in (0..n / 2 * 2).step_by(2) {
                    // The stipple restarts with every segment (§3.4.3).
                    self.stipple_counter = 0.0;
                    self.line(v, i, i + 1);
                }
            }
            Primitive::LineStrip | Primitive::LineLoop => {
                self.stipple_counter = 0.0;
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
                let mut i = 0;
                if LANEWISE && self.lanewise_ok() {
                    while i + 3 * LANES <= n {
                        self.eight_tris(v, i);
                        i += 3 * LANES;
                    }
                }
                while i + 3 <= n {
                    self.tri(v, [i, i + 1, i + 2], i + 2, E_ALL | RESET);
                    i += 3;
                }
            }
            Primitive::TriangleStrip => {
                for i in 0..n.saturating_sub(2) {
                    // Every edge of a strip or fan triangle is a boundary
                    // edge. GL 1.5 §2.6.2 gives edge flags to polygons,
                    // triangles and quads only, but Mesa applies each
                    // vertex's flag here too (measured), and so do we.
                    if i & 1 == 1 {
                        self.tri(v, [i + 1, i, i + 2], i + 2, E_ALL | RESET);
                    } else {
                        self.tri(v, [i, i + 1, i + 2], i + 2, E_ALL | RESET);
                    }
                }
            }
            Primitive::TriangleFan => {
                for i in 0..n.saturating_sub(2) {
                    self.tri(v, [0, i + 1, i + 2], i + 2, E_ALL | RESET);
                }
            }
            Primitive::Quads => {
                let split_13 = any_outside || !self.ps.quads_as_triangles;
                for i in (0..n / 4 * 4).step_by(4) {
                    // The diagonal is not an edge of the quad.
                    if split_13 {
                        self.tri(v, [i, i + 1, i + 3], i + 3, E0 | E2 | RESET);
                        self.tri(v, [i + 1, i + 2, i + 3], i + 3, E0 | E1);
                    } else {
                        self.tri(v, [i, i + 1, i + 2], i + 3, E0 | E1 | RESET);
                        self.tri(v, [i, i + 2, i + 3], i + 3, E1 | E2);
                    }
                }
            }
            Primitive::QuadStrip => {
                let mut i = 0;
                while i + 3 < n {
                    // The same two triangles, in the draw pipeline's order
                    // (draw_decompose) or in llvmpipe's own (lp_setup_vbuf):
                    // it shows where they overlap, in a twisted quad.
                    if any_outside {
                        self.tri(v, [i + 2, i, i + 3], i + 3, E0 | E2 | RESET);
                        self.tri(v, [i, i + 1, i + 3], i + 3, E0 | E1);
                    } else {
                        self.tri(v, [i, i + 1, i + 3], i + 3, E0 | E1 | RESET);
                        self.tri(v, [i + 2, i, i + 3], i + 3, E0 | E2);
                    }
                    i += 2;
                }
            }
            Primitive::Polygon => {
                // GL 1.5 §2.14.7: the first vertex provokes a polygon.
                // Edges of the fan's interior diagonals are not drawn:
                // (i+1 → i+2) always is, (i+2 → 0) on the last, (0 → i+1)
                // on the first triangle.
                for i in 0..n.saturating_sub(2) {
                    let mut e = E0;
                    if i == 0 {
                        e |= E2 | RESET;
                    }
                    if i + 3 == n {
                        e |= E1;
                    }
                    self.tri(v, [i + 1, i + 2, 0], 0, e);
                }
            }
        }
    }

    /// Whether triangles that need no clipping go straight to setup with
    /// plain RGBA planes and no polygon offset: what
    /// [`Self::eight_tris`] implements.
    #[inline(always)]
    fn lanewise_ok(&self) -> bool {
        self.sink.is_none()
            && self.back.is_none()
            && !self.ps.pipeline
            && self.ps.offset.is_none()
            && self.ps.frag.varyings == Varyings::default()
    }

    /// Whether a triangle of snapped `area` is culled (GL 1.5 §3.5.1).
    #[inline(always)]
    fn culled(&self, area: i64) -> bool {
        let Some(cull) = self.ps.cull else {
            return false;
        };
        // area > 0 ⇔ counter-clockwise in GL window coordinates.
        let front = (area > 0) == (self.ps.front_face == FrontFace::Ccw);
        match cull {
            Face::Front => front,
            Face::Back => !front,
            Face::FrontAndBack => true,
        }
    }

    /// The eight GL_TRIANGLES triangles from vertex `base` on, each as
    /// [`Self::tri`] does it: those wholly inside with in-range coordinates
    /// are culled and set up lane-wise ([`setup::soa`]: the snap and the
    /// planes of all eight at once, the integer part per triangle), the
    /// others by `tri`. They are binned in order, each after its own
    /// `flush_if_full` as in `tri`.
    #[inline(always)]
    fn eight_tris<const N: usize>(&mut self, v: &[ClipVert<N>], base: usize) {
        let codes = &self.codes[base..base + 3 * LANES];
        let win = &self.win[base..base + 3 * LANES];
        let verts = &v[base..base + 3 * LANES];
        let mut inside = [false; LANES];
        for l in 0..LANES {
            inside[l] = codes[3 * l] | codes[3 * l + 1] | codes[3 * l + 2] == 0;
        }
        let mut t = TriLanes::default();
        for k in 0..3 {
            let pos: [[f32; 4]; LANES] = std::array::from_fn(|l| {
                let w = &win[3 * l + k];
                [w.x, w.y, w.z, w.oow]
            });
            let rgba: [[f32; 4]; LANES] = std::array::from_fn(|l| {
                let a = &verts[3 * l + k].v;
                std::array::from_fn(|c| a[slot::COLOR + c])
            });
            #[cfg(target_arch = "x86_64")]
            // SAFETY: `eight_tris` runs only with `LANEWISE`, i.e. inside
            // `run_fma`, whose CPU has AVX2 (checked at run time).
            let (pos, rgba) = unsafe {
                (
                    setup::soa::transpose_lanes(pos),
                    setup::soa::transpose_lanes(rgba),
                )
            };
            #[cfg(not(target_arch = "x86_64"))]
            let (pos, rgba) = (
                setup::soa::transpose_lanes_scalar(pos),
                setup::soa::transpose_lanes_scalar(rgba),
            );
            [t.x[k], t.y[k], t.z[k], t.oow[k]] = pos;
            t.rgba[k] = rgba;
        }
        let snapped = setup::soa::snap_lanes(&t);
        // The integer part of setup (area, edges, box) and the planes of
        // all eight; a lane is taken when it is inside with coordinates in
        // range (else `tri` does it).
        let geo = setup::soa::edges_lanes(&snapped, self.ps.clip);
        let take: [bool; LANES] = std::array::from_fn(|l| inside[l] & snapped.ok[l]);
        let swap: [bool; LANES] = std::array::from_fn(|l| geo.area[l] < 0);
        let planes = setup::soa::setup_lanes(&t, &swap);
        // Once for the group rather than before each triangle as `tri`
        // does: a scene may end up to seven triangles past its limit,
        // which changes nothing but where it is split (the image does not
        // depend on that).
        self.flush_if_full();
        for (l, &taken) in take.iter().enumerate() {
            let i = base + 3 * l;
            if !taken {
                self.tri(v, [i, i + 1, i + 2], i + 2, E_ALL);
                continue;
            }
            // As `edges_bbox` and `setup_snapped` drop them: culled, zero
            // area or no pixel in the clip rectangle, 1/area not finite.
            if self.culled(geo.area[l]) || !geo.ok[l] || !planes.ok[l] {
                continue;
            }
            let (edges, bbox) = geo.get(l);
            let pool = &mut self.scene.planes;
            let start = pool.len() as u32;
            if self.ps.flat {
                // Constant colour planes: the provoking (last) vertex's.
                let c = &v[i + 2].v;
                let k = |a0: f32| Plane {
                    a0,
                    dadx: 0.0,
                    dady: 0.0,
                };
                pool.extend_from_slice(&[k(c[0]), k(c[1]), k(c[2]), k(c[3])]);
            } else {
                let p = &planes.rgba;
                pool.extend_from_slice(&[p[0].get(l), p[1].get(l), p[2].get(l), p[3].get(l)]);
            }
            self.scene.add_tri(setup::Tri {
                edges,
                bbox,
                z: planes.z.get(l),
                oow: planes.oow.get(l),
                planes: start,
                flat: self.ps.flat,
                state: self.state,
                aa: setup::NO_AA,
            });
        }
    }

    fn flat_color<const N: usize>(&self, v: &[ClipVert<N>], pv: usize) -> Option<[f32; N]> {
        if self.ps.flat {
            Some(v[pv].v)
        } else {
            None
        }
    }

    fn point<const N: usize>(&mut self, v: &[ClipVert<N>], i: usize) {
        self.flush_if_full();
        // A point is clipped by its vertex alone (GL 1.5 §2.12).
        if self.codes[i] != 0 {
            return;
        }
        let w = self.win[i];
        let size = self.point_sizes.map_or(self.ps.point_size, |s| s[i]);
        self.emit_point(&w, &v[i].v, size, self.point_sizes.is_some());
    }

    /// Sets up and bins a point of `size` at a window-space vertex (or
    /// hands it to the selection/feedback sink).
    fn emit_point(&mut self, w: &WinVert, attrs: &[f32], size: f32, attenuated: bool) {
        if let Some(s) = self.sink.as_deref_mut() {
            s.point(w, attrs);
            return;
        }
        if self.ps.point_smooth {
            crate::raster::points::smooth_point(
                self.scene,
                w,
                attrs,
                size,
                attenuated,
                &self.ps.frag.varyings,
                self.ps.point_line_clip,
                self.state,
            );
        } else if let Some(p) = setup::setup_point(
            w,
            attrs,
            size,
            self.ps.point_line_clip,
            self.ps.fb_h,
            self.state,
        ) {
            self.scene.add_point(p);
        }
    }

    fn line<const N: usize>(&mut self, v: &[ClipVert<N>], a: usize, b: usize) {
        self.flush_if_full();
        let (ca, cb) = (self.codes[a], self.codes[b]);
        if ca & cb != 0 {
            return;
        }
        let flat = self.flat_color(v, b);
        let (mut pa, mut pb) = (v[a].v, v[b].v);
        let (wa, wb) = if ca | cb == 0 {
            (self.win[a], self.win[b])
        } else {
            // GL 1.5 §2.12, in the arithmetic of Mesa's line clipper: the
            // largest cut from each end over all planes either end is out of.
            let (p, q) = (&v[a], &v[b]);
            let (mut t0, mut t1) = (0.0f32, 0.0f32);
            let mut mask = ca | cb;
            while mask != 0 {
                let k = mask.trailing_zeros() as usize;
                mask &= mask - 1;
                let d0 = self.dist(k, &p.clip);
                let d1 = self.dist(k, &q.clip);
                if d0.is_nan() || d1.is_nan() {
                    return;
                }
                if d1 < 0.0 {
                    t1 = t1.max(d1 / (d1 - d0));
                }
                if d0 < 0.0 {
                    t0 = t0.max(d0 / (d0 - d1));
                }
                if t0 + t1 >= 1.0 {
                    return;
                }
            }
            let ea = if ca != 0 {
                let c = interp(t0, p, q);
                pa = c.v;
                self.clip_window(&c)
            } else {
                self.win[a]
            };
            let eb = if cb != 0 {
                let c = interp(t1, q, p);
                pb = c.v;
                self.clip_window(&c)
            } else {
                self.win[b]
            };
            (ea, eb)
        };
        self.emit_line(&wa, &wb, [&pa, &pb], flat.as_ref().map(|f| &f[..]), false);
    }

    /// Draws a line between window-space vertices (wide, stippled, smooth
    /// as the line state says), or hands it to the selection/feedback sink
    /// (`reset`: the first outline edge of a triangle flagged to restart
    /// the stipple, which feedback reports; line primitives pass false, as
    /// Mesa never reports a reset for them).
    fn emit_line(
        &mut self,
        wa: &WinVert,
        wb: &WinVert,
        attrs: [&[f32]; 2],
        flat: Option<&[f32]>,
        reset: bool,
    ) {
        if let Some(s) = self.sink.as_deref_mut() {
            match flat {
                Some(f) => {
                    let (pa, pb) = (with_flat(attrs[0], f), with_flat(attrs[1], f));
                    s.line(
                        [wa, wb],
                        [&pa[..attrs[0].len()], &pb[..attrs[1].len()]],
                        reset,
                    );
                }
                None => s.line([wa, wb], attrs, reset),
            }
            return;
        }
        use crate::raster::lines::{draw_line, LineCtx, LineEnd};
        let cx = LineCtx {
            style: &self.ps.line,
            var: &self.ps.frag.varyings,
            flat,
            clip: self.ps.point_line_clip,
            state: self.state,
        };
        let (ea, eb) = (LineEnd::new(*wa, attrs[0]), LineEnd::new(*wb, attrs[1]));
        draw_line(self.scene, &cx, &ea, &eb, &mut self.stipple_counter);
    }

    /// Window coordinates of a vertex made by the clipper: Mesa computes
    /// these in C without fused multiply-adds, unlike the vertex stage.
    fn clip_window<const N: usize>(&self, c: &ClipVert<N>) -> WinVert {
        let [vx, vy, vw, vh] = self.ps.viewport;
        let oow = 1.0f32 / c.clip[3];
        let (hw, hh) = (vw * 0.5, vh * 0.5);
        let [n, f] = self.ps.depth_range;
        WinVert {
            x: c.clip[0] * oow * hw + (vx + hw),
            y: c.clip[1] * oow * -hh + ((self.ps.fb_h as f32 - vy) - hh),
            z: c.clip[2] * oow * ((f - n) * 0.5) + (f + n) * 0.5,
            oow,
        }
    }

    /// Whether triangle `idx` faces back, for two-sided lighting: from the
    /// snapped window area when no vertex needs clipping (the test culling
    /// uses), else from the sign of det[x y w] of the clip coordinates,
    /// which is the orientation of the triangle's visible part in the
    /// window (GL 1.5 §2.14.1 uses the polygon's facing of §3.5.1).
    fn back_facing<const N: usize>(
        &self,
        v: &[ClipVert<N>],
        idx: [usize; 3],
        unclipped: bool,
    ) -> bool {
        let ccw = if unclipped {
            setup::snapped_area(&idx.map(|i| self.win[i])) > 0
        } else {
            let [a, b, c] = idx.map(|i| v[i].clip);
            let det = a[0] * (b[1] * c[3] - b[3] * c[1]) - a[1] * (b[0] * c[3] - b[3] * c[0])
                + a[3] * (b[0] * c[1] - b[1] * c[0]);
            det >= 0.0
        };
        ccw != (self.ps.front_face == FrontFace::Ccw)
    }

    #[inline(always)]
    fn tri<const N: usize>(&mut self, v: &[ClipVert<N>], idx: [usize; 3], pv: usize, flags: u8) {
        self.flush_if_full();
        let c = idx.map(|i| self.codes[i]);
        if c[0] & c[1] & c[2] != 0 {
            return;
        }
        let mask = c[0] | c[1] | c[2];
        if mask == 0 && self.back.is_none() && !self.ps.pipeline {
            // The common case: wholly inside, one colour set, filled — no
            // edge flags, straight to culling and setup.
            let win = [self.win[idx[0]], self.win[idx[1]], self.win[idx[2]]];
            let a: [&[f32]; 3] = [&v[idx[0]].v, &v[idx[1]].v, &v[idx[2]].v];
            if self.ps.flat {
                self.emit_tri(&win, a, Some(&v[pv].v));
            } else {
                self.emit_tri(&win, a, None);
            }
            return;
        }
        self.tri_general(v, idx, pv, flags, mask)
    }

    /// [`Self::tri`] of a triangle to clip, light two-sided or send
    /// through the pipeline stages (kept out of line: it is rare).
    #[inline(never)]
    fn tri_general<const N: usize>(
        &mut self,
        v: &[ClipVert<N>],
        idx: [usize; 3],
        pv: usize,
        flags: u8,
        mask: u16,
    ) {
        // Edge k is drawn in LINE/POINT mode when it is a boundary edge and
        // its first vertex's edge flag is set (Mesa's unfilled stage).
        let edges: [bool; 3] = std::array::from_fn(|k| {
            flags & (1 << k) != 0 && self.edge_flags.is_none_or(|f| f[idx[k]])
        });
        let reset = flags & RESET != 0;
        if let Some(back) = self.back {
            if self.back_facing(v, idx, mask == 0) {
                // Re-run this triangle with the back colours in place.
                // Only the colour slots change: texture coordinates and
                // fog stay the vertex's.
                let bv: [ClipVert<N>; 3] = idx.map(|i| {
                    let colors = setup::slot::SECONDARY + 3;
                    let mut a = v[i].v;
                    let b: [f32; N] = crate::tnl::lit_attrs(&back[i]);
                    a[..colors].copy_from_slice(&b[..colors]);
                    ClipVert {
                        clip: v[i].clip,
                        v: a,
                    }
                });
                let pvk = idx.iter().position(|&i| i == pv).unwrap_or(2);
                let flat = self.ps.flat.then(|| bv[pvk].v);
                let win = idx.map(|i| self.win[i]);
                if mask == 0 {
                    self.post_clip_tri(
                        &win,
                        [&bv[0].v, &bv[1].v, &bv[2].v],
                        flat.as_ref().map(|f| &f[..]),
                        edges,
                        reset,
                    );
                } else {
                    self.clip_tri(&bv, &win, mask, flat.as_ref(), edges);
                }
                return;
            }
        }
        let flat = self.flat_color(v, pv);
        let win = idx.map(|i| self.win[i]);
        if mask == 0 {
            self.post_clip_tri(
                &win,
                idx.map(|i| &v[i].v[..]),
                flat.as_ref().map(|f| &f[..]),
                edges,
                reset,
            );
            return;
        }
        let cv = idx.map(|i| v[i]);
        self.clip_tri(&cv, &win, mask, flat.as_ref(), edges);
    }

    /// Clips triangle `v` (window coordinates `win` where a vertex is
    /// inside) against the planes in `mask`, then emits the pieces.
    /// `edges[k]`: the edge from vertex k is drawn in LINE/POINT mode.
    fn clip_tri<const N: usize>(
        &mut self,
        v: &[ClipVert<N>; 3],
        win: &[WinVert; 3],
        mut mask: u16,
        flat: Option<&[f32; N]>,
        edges: [bool; 3],
    ) {
        // Sutherland–Hodgman against each plane a vertex is out of, in
        // plane order, as Mesa's draw_pipe_clip does it (GL 1.5 §2.12):
        // new vertices interpolate from the vertex nearer the plane, and
        // original vertices keep their window coordinates. Each vertex
        // carries whether the edge starting at it is drawn: a vertex coming
        // back in continues the edge it lies on; the new edge along a user
        // plane is drawn, but the one along a view-volume plane is not —
        // Mesa departs there from §2.12, which flags every edge introduced
        // by clipping as boundary, and its pixels are the reference.
        let mut poly: Vec<(ClipVert<N>, Option<WinVert>, bool)> =
            (0..3).map(|i| (v[i], Some(win[i]), edges[i])).collect();
        let mut out = Vec::with_capacity(8);
        while mask != 0 && poly.len() >= 3 {
            let k = mask.trailing_zeros() as usize;
            mask &= mask - 1;
            out.clear();
            let n = poly.len();
            let mut prev = poly[0];
            let mut dp_prev = self.dist(k, &prev.0.clip);
            if dp_prev.is_nan() {
                return;
            }
            for i in 1..=n {
                let cur = poly[i % n];
                let dp = self.dist(k, &cur.0.clip);
                if dp.is_nan() {
                    return;
                }
                if dp_prev >= 0.0 {
                    out.push(prev);
                }
                if (dp < 0.0) != (dp_prev < 0.0) {
                    let denom = dp - dp_prev;
                    let (nv, edge) = if dp < 0.0 {
                        // Going out.
                        let nv = if -dp < dp_prev {
                            interp(dp / denom, &cur.0, &prev.0)
                        } else {
                            interp(-dp_prev / denom, &prev.0, &cur.0)
                        };
                        (nv, k >= 6)
                    } else if -dp_prev < dp {
                        // Coming back in.
                        (interp(-dp_prev / denom, &prev.0, &cur.0), prev.2)
                    } else {
                        (interp(dp / denom, &cur.0, &prev.0), prev.2)
                    };
                    out.push((nv, None, edge));
                }
                prev = cur;
                dp_prev = dp;
            }
            std::mem::swap(&mut poly, &mut out);
        }
        if poly.len() < 3 {
            return;
        }
        let w: Vec<WinVert> = poly
            .iter()
            .map(|(c, w, _)| w.unwrap_or_else(|| self.clip_window(c)))
            .collect();
        // Mesa emits the clipped polygon as (i−1, i, 0) so the provoking
        // vertex stays last; of its edges, (i−1 → i) belongs to every
        // triangle, (0 → 1) to the first and (n−1 → 0) to the last.
        let n = poly.len();
        for i in 2..n {
            let a: [&[f32]; 3] = [&poly[i - 1].0.v, &poly[i].0.v, &poly[0].0.v];
            let e = [poly[i - 1].2, i == n - 1 && poly[i].2, i == 2 && poly[0].2];
            // draw_pipe_clip's emit_poly restarts the stipple on the first
            // triangle of every clipped polygon, whatever the original's
            // flag, and never on the others.
            let reset = i == 2;
            self.post_clip_tri(&[w[i - 1], w[i], w[0]], a, flat.map(|f| &f[..]), e, reset);
        }
    }

    /// A triangle past clipping: through the pipeline stages when they are
    /// on, else straight to setup. `reset`: it restarts the line stipple
    /// in LINE mode (`RESET`).
    fn post_clip_tri(
        &mut self,
        w: &[WinVert; 3],
        a: [&[f32]; 3],
        flat: Option<&[f32]>,
        edges: [bool; 3],
        reset: bool,
    ) {
        if self.ps.pipeline {
            self.pipeline_tri(w, a, flat, edges, reset);
        } else {
            self.emit_tri(w, a, flat);
        }
    }

    #[inline(always)]
    fn emit_tri(&mut self, w: &[WinVert; 3], a: [&[f32]; 3], flat: Option<&[f32]>) {
        // Snapped once for culling and setup both.
        let snapped = setup::Snapped::new(w);
        if let Some(cull) = self.ps.cull {
            let area = snapped.area;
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
        if let Some(s) = self.sink.as_deref_mut() {
            match flat {
                Some(f) => {
                    let p = a.map(|x| with_flat(x, f));
                    s.triangle(
                        [&w[0], &w[1], &w[2]],
                        std::array::from_fn(|k| &p[k][..a[k].len()]),
                    );
                }
                None => s.triangle([&w[0], &w[1], &w[2]], a),
            }
            return;
        }
        let var = self.ps.frag.varyings;
        let (clip, state) = (self.ps.clip, self.state);
        let offset = self.ps.offset;
        if let Some(t) = setup::setup_snapped(
            &snapped,
            w,
            a,
            flat,
            &var,
            offset,
            clip,
            state,
            &mut self.scene.planes,
        ) {
            self.scene.add_tri(t);
        }
    }
}

/// A vertex's attributes with the flat-shaded colours `f` in place, for
/// the selection/feedback sink: GL 1.5 §2.14.8 clips colours after
/// flatshading and §5.3 feeds back those clipped colours, so every vertex
/// of a flat-shaded primitive (clipper-made ones too) reports the
/// provoking vertex's colour. Mesa 22.3's draw module departs from this
/// for filled triangles and line primitives (each vertex's own colour;
/// a clipper-made vertex gets the provoking colour, or zeros), but not for
/// LINE/POINT polygons; classic Mesa's swrast feedback followed §2.14.8.
fn with_flat(a: &[f32], f: &[f32]) -> [f32; setup::NV] {
    let mut p = [0.0f32; setup::NV];
    let n = a.len().min(setup::NV);
    p[..n].copy_from_slice(&a[..n]);
    let c = setup::slot::FOG.min(f.len()).min(n);
    p[..c].copy_from_slice(&f[..c]);
    p
}

/// `out + t·(in − out)` for every component (Mesa's LINTERP).
fn interp<const N: usize>(t: f32, out: &ClipVert<N>, inn: &ClipVert<N>) -> ClipVert<N> {
    ClipVert {
        clip: std::array::from_fn(|i| out.clip[i] + t * (inn.clip[i] - out.clip[i])),
        v: std::array::from_fn(|i| out.v[i] + t * (inn.v[i] - out.v[i])),
    }
}

/// The combined matrix vertices are transformed with.
pub fn mvp(projection: &Mat4, modelview: &Mat4) -> Mat4 {
    projection.mul(modelview)
}

#[cfg(test)]
#[path = "prim_tests.rs"]
mod tests;
