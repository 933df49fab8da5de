//! Point sizes and smooth points (GL 1.5 §3.3).
//!
//! The derived size of §3.3 (glPointParameter's distance attenuation and
//! clamps) is computed per vertex as Mesa's fixed-function vertex program
//! does; point fade (§3.12) applies only with multisampling, which an
//! OSMesa buffer never has, so the threshold is state only (Mesa draws no
//! fade either). Aliased points stay squares (`setup::setup_point`);
//! smooth points are the two triangles of Mesa's draw_pipe_aapoint with a
//! disc coverage attribute ([`Aa::Point`]).

use super::setup::{linear_plane, setup_tri, Aa, Rect, Varyings, WinVert};
use super::Scene;

/// glPointParameter state (GL 1.5 §3.3, table 6.11).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PointParams {
    pub size_min: f32,
    pub size_max: f32,
    pub fade_threshold: f32,
    /// a, b, c of 1/√(a + b·d + c·d²).
    pub attenuation: [f32; 3],
}

impl Default for PointParams {
    fn default() -> Self {
        PointParams {
            size_min: 0.0,
            // Mesa's initial GL_POINT_SIZE_MAX: the largest point size.
            size_max: MAX_POINT_SIZE,
            fade_threshold: 1.0,
            attenuation: [1.0, 0.0, 0.0],
        }
    }
}

/// The largest point size (aliased and smooth), as llvmpipe reports it.
pub const MAX_POINT_SIZE: f32 = 255.0;

impl PointParams {
    /// Whether sizes depend on the eye distance (attenuation ≠ (1, 0, 0)).
    pub fn attenuated(&self) -> bool {
        self.attenuation != [1.0, 0.0, 0.0]
    }

    /// The derived point size of §3.3 at eye-space depth `z_eye`. Mesa
    /// takes d = |z_eye| rather than the Euclidean distance (measured:
    /// a point off the axis gets the size of its depth), then clamps to
    /// [size_min, size_max].
    pub fn derived_size(&self, size: f32, z_eye: f32) -> f32 {
        let d = z_eye.abs();
        let [a, b, c] = self.attenuation;
        let f = d.mul_add(c, b).mul_add(d, a);
        let s = size * (1.0 / f.sqrt());
        s.max(self.size_min).min(self.size_max)
    }

    /// The size of an unattenuated point: glPointSize clamped to the
    /// parameters' range (Mesa clamps it too).
    pub fn clamped(&self, size: f32) -> f32 {
        size.max(self.size_min).min(self.size_max)
    }
}

/// Draws a smooth point of `size` at `v`. `per_vertex` is whether the
/// size was attenuated per vertex: then the disc's radius is half the
/// size, otherwise at least 1 (draw_pipe_aapoint).
#[allow(clippy::too_many_arguments)]
pub fn smooth_point(
    scene: &mut Scene,
    v: &WinVert,
    attrs: &[f32],
    size: f32,
    per_vertex: bool,
    var: &Varyings,
    clip: Rect,
    state: u32,
) {
    if !(v.x.is_finite() && v.y.is_finite()) || v.x.abs() > 1.0e6 || v.y.abs() > 1.0e6 {
        return;
    }
    let r = if per_vertex {
        0.5 * size
    } else if size <= 2.0 {
        1.0
    } else {
        0.5 * size
    };
    if r.is_nan() || r <= 0.0 {
        return;
    }
    let kr = 1.0 / r;
    let k = 1.0 - 2.0 * kr + kr * kr;
    let at = |dx: f32, dy: f32| WinVert {
        x: if dx < 0.0 { v.x - r } else { v.x + r },
        y: if dy < 0.0 { v.y - r } else { v.y + r },
        ..*v
    };
    let q = [at(-1.0, -1.0), at(1.0, -1.0), at(1.0, 1.0), at(-1.0, 1.0)];
    let s = [-1.0, 1.0, 1.0, -1.0];
    let t = [-1.0, -1.0, 1.0, 1.0];
    for idx in [[0, 1, 2], [0, 2, 3]] {
        let tv = idx.map(|i| q[i]);
        let (Some(ps), Some(pt)) = (
            linear_plane(&tv, idx.map(|i| s[i])),
            linear_plane(&tv, idx.map(|i| t[i])),
        ) else {
            continue;
        };
        if let Some(tri) = setup_tri(
            &tv,
            [attrs; 3],
            None,
            var,
            None,
            clip,
            state,
            &mut scene.planes,
        ) {
            scene.add_tri_aa(tri, Aa::Point { s: ps, t: pt, k });
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn attenuation_uses_the_depth_and_clamps() {
        let mut p = PointParams::default();
        assert!(!p.attenuated());
        assert_eq!(p.derived_size(8.0, -30.0), 8.0);
        p.attenuation = [0.5, 0.0, 0.01];
        assert!(p.attenuated());
        // 8 / √(0.5 + 0.01·100) = 6.53…
        assert!((p.derived_size(8.0, -10.0) - 6.531_973).abs() < 1e-4);
        p.size_max = 5.0;
        assert_eq!(p.derived_size(8.0, -10.0), 5.0);
        p.size_min = 7.0;
        assert_eq!(p.clamped(2.0), 5.0);
    }
}
