//! The triangle stages of Mesa's draw pipeline that llvmpipe relies on for
//! polygon modes LINE and POINT (GL 1.5 §3.5.4) and the polygon stipple,
//! in its order — after clipping: cull (from the float determinant of the
//! window coordinates), polygon offset (per vertex, §3.5.5), then unfilled:
//! FILL triangles go on to setup, LINE draws the triangle's boundary edges
//! whose edge flag is set (from the third vertex round: 2→0, 0→1, 1→2;
//! the stipple restarts where the decomposition says, see prim.rs `RESET`),
//! POINT their first vertices (0, 1, 2). Lines and points are the ordinary
//! line and point primitives of §3.4 and §3.3, with the polygon's colours
//! (the provoking vertex's under flat shading).
//!
//! One departure from Mesa: with GL_POLYGON_STIPPLE on, Mesa's pstipple
//! stage also stipples the lines and points of LINE/POINT polygons; §3.5.4
//! rasterizes them as lines and points, which the polygon stipple does not
//! touch, and so does softgl.

use super::{Assembler, PolygonMode, WinVert};
use crate::enums::{Face, FrontFace};
use crate::raster::setup::{slot, NV};

impl Assembler<'_> {
    /// One post-clip triangle through cull, offset and unfilled; `reset`
    /// restarts the line stipple of a LINE-mode outline.
    pub(super) fn pipeline_tri(
        &mut self,
        w: &[WinVert; 3],
        a: [&[f32]; 3],
        flat: Option<&[f32]>,
        edges: [bool; 3],
        reset: bool,
    ) {
        // draw_pipe_cull: det < 0 ⇔ counter-clockwise in GL window
        // coordinates (raster y runs down); a zero-area triangle counts as
        // back-facing (and LINE/POINT still draw it).
        let (ex, ey) = (w[0].x - w[2].x, w[0].y - w[2].y);
        let (fx, fy) = (w[1].x - w[2].x, w[1].y - w[2].y);
        let det = ex * fy - ey * fx;
        let front = det != 0.0 && (det < 0.0) == (self.ps.front_face == FrontFace::Ccw);
        let culled = match self.ps.cull {
            Some(Face::Front) => front,
            Some(Face::Back) => !front,
            Some(Face::FrontAndBack) => true,
            None => false,
        };
        if culled {
            return;
        }
        // draw_pipe_unfilled picks the mode by det ≥ 0 (clockwise), which
        // also decides a zero-area triangle (and a NaN one) as Mesa does.
        let ccw_front = self.ps.front_face == FrontFace::Ccw;
        let [front_mode, back_mode] = self.ps.poly_mode;
        let mode = if (det >= 0.0) == ccw_front {
            back_mode
        } else {
            front_mode
        };
        let mut w = *w;
        let (factor, units, on) = self.ps.pipe_offset;
        let offset_on = match mode {
            PolygonMode::Fill => on[0],
            PolygonMode::Line => on[1],
            PolygonMode::Point => on[2],
        };
        if offset_on {
            offset_vertices(&mut w, det, factor, units);
        }
        match mode {
            PolygonMode::Fill => self.emit_tri(&w, a, flat),
            PolygonMode::Line => {
                // Mesa's unfilled stage restarts the pattern only on a
                // triangle flagged to (prim.rs `RESET`): a quad's or a
                // polygon's outline is one run.
                if reset {
                    self.stipple_counter = 0.0;
                }
                // Feedback reports the restart on the first edge drawn
                // (draw_pipe_feedback keeps the flag until a line passes).
                let mut first = reset;
                for (s, e) in [(2, 0), (0, 1), (1, 2)] {
                    if edges[s] {
                        self.emit_line(&w[s], &w[e], [a[s], a[e]], flat, first);
                        first = false;
                    }
                }
                // No edge drawn (clipped away, or edge flags clear): Mesa's
                // feedback stage keeps the restart for the next line, so a
                // clipped quad's second triangle reports it on its own edge.
                if first {
                    if let Some(s) = self.sink.as_deref_mut() {
                        s.reset_pending();
                    }
                }
            }
            PolygonMode::Point => {
                for k in 0..3 {
                    if edges[k] {
                        match flat {
                            Some(f) => {
                                // The flat-shade stage gave every vertex
                                // the provoking vertex's colours.
                                let mut p = [0.0f32; NV];
                                let n = a[k].len().min(NV);
                                p[..n].copy_from_slice(&a[k][..n]);
                                let c = slot::FOG.min(f.len());
                                p[..c].copy_from_slice(&f[..c]);
                                self.emit_point(&w[k], &p[..n], self.ps.point_size, false);
                            }
                            None => self.emit_point(&w[k], a[k], self.ps.point_size, false),
                        }
                    }
                }
            }
        }
    }
}

/// draw_pipe_offset: the offset of §3.5.5 from the window-space plane of
/// the triangle, added to each vertex's z and clamped to [0, 1]; units are
/// 2 LSB of the 24-bit depth buffer, as llvmpipe's own offset (FINDINGS §3.5).
fn offset_vertices(w: &mut [WinVert; 3], det: f32, factor: f32, units: f32) {
    let inv_det = 1.0f32 / det;
    let (ex, ey, ez) = (w[0].x - w[2].x, w[0].y - w[2].y, w[0].z - w[2].z);
    let (fx, fy, fz) = (w[1].x - w[2].x, w[1].y - w[2].y, w[1].z - w[2].z);
    let a = ey * fz - ez * fy;
    let b = ez * fx - ex * fz;
    let dzdx = (a * inv_det).abs();
    let dzdy = (b * inv_det).abs();
    // Mesa's MAX2 and CLAMP macros, whose comparisons decide what a NaN
    // (from a zero-area triangle) becomes: CLAMP(NaN, 0, 1) = 0.
    let max2 = |p: f32, q: f32| if p > q { p } else { q };
    let clamp = |x: f32| {
        if x > 0.0 {
            if x > 1.0 {
                1.0
            } else {
                x
            }
        } else {
            0.0
        }
    };
    let mult = max2(dzdx, dzdy) * factor;
    let zoffset = (units as f64 * (2.0 / 16_777_215.0)) as f32 + mult;
    for v in w.iter_mut() {
        v.z = clamp(v.z + zoffset);
    }
}
