//! Transform (GL 1.5 §2.11): object → clip coordinates with the combined
//! projection × modelview matrix, and the vertex colours: lit colours from
//! `light`, or the current colour clamped at the vertex (§2.14.8: colours
//! are clamped before interpolation — FINDINGS §8).

use crate::light::LitColor;
use crate::math::Mat4;
use crate::raster::setup::{slot, NV};

/// A vertex as glVertex captured it: object position and current attributes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Vertex {
    pub obj: [f32; 4],
    pub color: [f32; 4],
    pub normal: [f32; 3],
}

/// A vertex after transformation: clip coordinates and attributes.
#[derive(Clone, Copy, Debug, PartialEq)]
/// `N` attribute slots: [`NV`] with textured units, [`slot::TEX`] without,
/// so untextured draws move a third of the bytes.
pub struct ClipVert<const N: usize = NV> {
    pub clip: [f32; 4],
    pub v: [f32; N],
}

/// The attribute vector of a lit vertex: primary RGBA, secondary RGB.
#[inline]
pub fn lit_attrs<const N: usize>(c: &LitColor) -> [f32; N] {
    let mut v = [0.0; N];
    v[slot::COLOR..slot::COLOR + 4].copy_from_slice(&c[..4]);
    v[slot::SECONDARY..slot::SECONDARY + 3].copy_from_slice(&c[4..]);
    v
}

/// Transforms a batch of vertices with `mvp` (= P·MV, built once per batch
/// as llvmpipe does). `lit` holds the lit front colours when lighting is on.
pub fn transform<const N: usize>(
    mvp: &Mat4,
    verts: &[Vertex],
    lit: Option<&[LitColor]>,
    out: &mut Vec<ClipVert<N>>,
) {
    out.clear();
    match lit {
        Some(lit) => {
            // Sized first and each vertex written in place: built on the
            // stack and copied, the lit attribute vector (7 floats, written
            // as two overlapping 16-byte stores) stalled every vertex on
            // store-to-load forwarding. (Unlit vertices are faster built
            // whole: there the zero fill would be the extra cost.)
            let n = verts.len().min(lit.len());
            out.resize(
                n,
                ClipVert {
                    clip: [0.0; 4],
                    v: [0.0; N],
                },
            );
            for ((o, v), c) in out.iter_mut().zip(verts).zip(lit) {
                o.clip = mvp.transform(v.obj);
                o.v[slot::COLOR..slot::COLOR + 4].copy_from_slice(&c[..4]);
                o.v[slot::SECONDARY..slot::SECONDARY + 3].copy_from_slice(&c[4..]);
            }
        }
        None => out.extend(verts.iter().map(|v| {
            let mut a = [0.0; N];
            for k in 0..4 {
                a[slot::COLOR + k] = v.color[k].clamp(0.0, 1.0);
            }
            ClipVert {
                clip: mvp.transform(v.obj),
                v: a,
            }
        })),
    }
}
