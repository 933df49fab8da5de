//! User clip planes (GL 1.5 §2.12): the eye-space plane equations given
//! with glClipPlane, their enables, and the clip-space equations the
//! clipper tests vertices against.
//!
//! As in Mesa, a plane is transformed by the inverse of the modelview when
//! it is specified (stored in eye coordinates, which glGetClipPlane
//! returns), and by the inverse of the projection when drawing, so that
//! the clipper works in clip coordinates: p_eye · e = (p_eye · P⁻¹) · c for
//! c = P·e. Mesa's draw module tests the user planes after the six view
//! volume planes, in plane order (clip-mask bit 6 + i).

use crate::math::Mat4;
use crate::texture::texgen::eye_plane;

/// GL_MAX_CLIP_PLANES: 8, as Mesa 22 llvmpipe reports (GL 1.5 asks ≥ 6).
pub const MAX_CLIP_PLANES: usize = 8;

/// The user clip planes of the transform group (table 6.7).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ClipPlanes {
    /// GL_CLIP_PLANEi equations in eye coordinates (default 0 0 0 0).
    pub eye: [[f32; 4]; MAX_CLIP_PLANES],
    /// Bit i: GL_CLIP_PLANEi is enabled.
    pub enabled: u8,
}

impl Default for ClipPlanes {
    fn default() -> Self {
        ClipPlanes {
            eye: [[0.0; 4]; MAX_CLIP_PLANES],
            enabled: 0,
        }
    }
}

/// The clip-space planes a batch is clipped against: the enabled planes
/// only, in plane order, each with its plane number.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct UserClip {
    pub planes: [[f32; 4]; MAX_CLIP_PLANES],
    /// How many of `planes` are in use.
    pub count: usize,
}

/// Mesa's dot4: ((a₀b₀ + a₁b₁) + a₂b₂) + a₃b₃, without fused multiply-adds.
#[inline]
pub fn dot4(a: &[f32; 4], b: &[f32; 4]) -> f32 {
    ((a[0] * b[0] + a[1] * b[1]) + a[2] * b[2]) + a[3] * b[3]
}

impl ClipPlanes {
    /// glClipPlane: stores `eq` transformed by the inverse of `modelview`
    /// (a singular modelview leaves the equation as given, as Mesa does).
    pub fn set(&mut self, i: usize, eq: [f64; 4], modelview: &Mat4) {
        let p = eq.map(|c| c as f32);
        self.eye[i] = eye_plane(p, modelview);
    }

    /// The enabled planes in clip coordinates under `projection`.
    pub fn clip_space(&self, projection: &Mat4) -> UserClip {
        let mut u = UserClip::default();
        let mut m = self.enabled;
        while m != 0 {
            let i = m.trailing_zeros() as usize;
            m &= m - 1;
            u.planes[u.count] = eye_plane(self.eye[i], projection);
            u.count += 1;
        }
        u
    }

    /// Whether eye-space point `eye` lies inside every enabled plane
    /// (p · e ≥ 0, §2.12) — for the current raster position (§2.13).
    pub fn eye_inside(&self, eye: [f32; 4]) -> bool {
        let mut m = self.enabled;
        while m != 0 {
            let i = m.trailing_zeros() as usize;
            m &= m - 1;
            let d = dot4(&self.eye[i], &eye);
            if d.is_nan() || d < 0.0 {
                return false;
            }
        }
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn plane_follows_the_modelview_at_specification_time() {
        let mut c = ClipPlanes::default();
        // x ≥ 0 given under a translation by +2 in x: in eye space x ≥ 2.
        let mv = Mat4::IDENTITY.translate(2.0, 0.0, 0.0);
        c.set(0, [1.0, 0.0, 0.0, 0.0], &mv);
        assert_eq!(c.eye[0], [1.0, 0.0, 0.0, -2.0]);
        c.enabled = 1;
        assert!(c.eye_inside([2.5, 0.0, 0.0, 1.0]));
        assert!(!c.eye_inside([1.5, 0.0, 0.0, 1.0]));
        // Disabled planes do not clip.
        c.enabled = 0;
        assert!(c.eye_inside([1.5, 0.0, 0.0, 1.0]));
    }

    #[test]
    fn clip_space_planes_give_the_eye_space_distance() {
        let mut c = ClipPlanes::default();
        c.set(3, [0.0, 1.0, 0.0, 0.5], &Mat4::IDENTITY);
        c.set(5, [1.0, 1.0, 0.0, 0.0], &Mat4::IDENTITY);
        c.enabled = (1 << 3) | (1 << 5);
        let p = Mat4::frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0);
        let u = c.clip_space(&p);
        assert_eq!(u.count, 2);
        let e = [0.3f32, -0.2, -3.0, 1.0];
        let clip = p.transform(e);
        for (k, i) in [3usize, 5].into_iter().enumerate() {
            let want = dot4(&c.eye[i], &e);
            let got = dot4(&u.planes[k], &clip);
            assert!((want - got).abs() < 1e-5, "{want} {got}");
        }
    }
}
