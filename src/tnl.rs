//! Transform (GL 1.5 §2.11): object → clip coordinates with the combined
//! projection × modelview matrix, and the per-vertex colour clamp of
//! §2.14.8 (colours are clamped at the vertex, before interpolation —
//! FINDINGS §8).

use crate::math::Mat4;
use crate::raster::setup::NV;

/// A vertex as glVertex captured it: object position and current attributes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Vertex {
    pub obj: [f32; 4],
    pub color: [f32; 4],
}

/// A vertex after transformation: clip coordinates and attributes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ClipVert {
    pub clip: [f32; 4],
    pub v: [f32; NV],
}

/// Transforms a batch of vertices with `mvp` (= P·MV, built once per batch
/// as llvmpipe does).
pub fn transform(mvp: &Mat4, verts: &[Vertex], out: &mut Vec<ClipVert>) {
    out.clear();
    out.extend(verts.iter().map(|v| ClipVert {
        clip: mvp.transform(v.obj),
        v: v.color.map(|c| c.clamp(0.0, 1.0)),
    }));
}
