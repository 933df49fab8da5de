//! 4×4 matrices as GL and Mesa build them. Column-major `[f32; 16]`
//! (element (row r, column c) at `m[c * 4 + r]`, as glLoadMatrix takes them).
//! The arithmetic order follows Mesa's `m_matrix.c` so that matrices, and
//! therefore vertex positions, match llvmpipe bit for bit (FINDINGS §0.1).

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mat4(pub [f32; 16]);

impl Default for Mat4 {
    fn default() -> Self {
        Mat4::IDENTITY
    }
}

impl Mat4 {
    pub const IDENTITY: Mat4 = Mat4([
        1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0,
    ]);

    #[inline]
    pub fn at(&self, r: usize, c: usize) -> f32 {
        self.0[c * 4 + r]
    }

    /// self × b, each element summed left to right in f32 (no fma).
    pub fn mul(&self, b: &Mat4) -> Mat4 {
        let mut p = [0.0f32; 16];
        for i in 0..4 {
            let ai0 = self.at(i, 0);
            let ai1 = self.at(i, 1);
            let ai2 = self.at(i, 2);
            let ai3 = self.at(i, 3);
            for j in 0..4 {
                p[j * 4 + i] =
                    ai0 * b.at(0, j) + ai1 * b.at(1, j) + ai2 * b.at(2, j) + ai3 * b.at(3, j);
            }
        }
        Mat4(p)
    }

    pub fn transpose(&self) -> Mat4 {
        let mut p = [0.0f32; 16];
        for r in 0..4 {
            for c in 0..4 {
                p[c * 4 + r] = self.at(c, r);
            }
        }
        Mat4(p)
    }

    /// glTranslate (Mesa `_math_matrix_translate`: updates the last column).
    pub fn translate(&self, x: f32, y: f32, z: f32) -> Mat4 {
        let mut m = self.0;
        m[12] += m[0] * x + m[4] * y + m[8] * z;
        m[13] += m[1] * x + m[5] * y + m[9] * z;
        m[14] += m[2] * x + m[6] * y + m[10] * z;
        m[15] += m[3] * x + m[7] * y + m[11] * z;
        Mat4(m)
    }

    /// glScale (Mesa `_math_matrix_scale`: scales the first three columns).
    pub fn scale(&self, x: f32, y: f32, z: f32) -> Mat4 {
        let mut m = self.0;
        for i in 0..4 {
            m[i] *= x;
            m[4 + i] *= y;
            m[8 + i] *= z;
        }
        Mat4(m)
    }

    /// The matrix of glRotate(angle, x, y, z) (GL 1.5 §2.11.2), built like
    /// Mesa's `_math_matrix_rotate`: exact entries for rotations about a
    /// coordinate axis, the general formula otherwise.
    pub fn rotation(angle_deg: f32, x: f32, y: f32, z: f32) -> Mat4 {
        let rad = angle_deg as f64 * std::f64::consts::PI / 180.0;
        let s = rad.sin() as f32;
        let c = rad.cos() as f32;
        let mut m = Mat4::IDENTITY.0;
        let set = |m: &mut [f32; 16], r: usize, col: usize, v: f32| m[col * 4 + r] = v;
        let mut optimized = false;
        if x == 0.0 {
            if y == 0.0 {
                if z != 0.0 {
                    optimized = true;
                    // rotate about z
                    set(&mut m, 0, 0, c);
                    set(&mut m, 1, 1, c);
                    if z < 0.0 {
                        set(&mut m, 0, 1, s);
                        set(&mut m, 1, 0, -s);
                    } else {
                        set(&mut m, 0, 1, -s);
                        set(&mut m, 1, 0, s);
                    }
                }
            } else if z == 0.0 {
                optimized = true;
                // rotate about y
                set(&mut m, 0, 0, c);
                set(&mut m, 2, 2, c);
                if y < 0.0 {
                    set(&mut m, 0, 2, -s);
                    set(&mut m, 2, 0, s);
                } else {
                    set(&mut m, 0, 2, s);
                    set(&mut m, 2, 0, -s);
                }
            }
        } else if y == 0.0 && z == 0.0 {
            optimized = true;
            // rotate about x
            set(&mut m, 1, 1, c);
            set(&mut m, 2, 2, c);
            if x < 0.0 {
                set(&mut m, 1, 2, s);
                set(&mut m, 2, 1, -s);
            } else {
                set(&mut m, 1, 2, -s);
                set(&mut m, 2, 1, s);
            }
        }
        if !optimized {
            let mag = (x * x + y * y + z * z).sqrt();
            if mag <= 1.0e-4 {
                // No rotation: leave the identity (as Mesa does).
                return Mat4::IDENTITY;
            }
            let (x, y, z) = (x / mag, y / mag, z / mag);
            let xx = x * x;
            let yy = y * y;
            let zz = z * z;
            let xy = x * y;
            let yz = y * z;
            let zx = z * x;
            let xs = x * s;
            let ys = y * s;
            let zs = z * s;
            let one_c = 1.0f32 - c;
            set(&mut m, 0, 0, (one_c * xx) + c);
            set(&mut m, 0, 1, (one_c * xy) - zs);
            set(&mut m, 0, 2, (one_c * zx) + ys);
            set(&mut m, 1, 0, (one_c * xy) + zs);
            set(&mut m, 1, 1, (one_c * yy) + c);
            set(&mut m, 1, 2, (one_c * yz) - xs);
            set(&mut m, 2, 0, (one_c * zx) - ys);
            set(&mut m, 2, 1, (one_c * yz) + xs);
            set(&mut m, 2, 2, (one_c * zz) + c);
        }
        Mat4(m)
    }

    /// The matrix of glFrustum (GL 1.5 §2.11.2), in f32 like Mesa.
    pub fn frustum(l: f32, r: f32, b: f32, t: f32, n: f32, f: f32) -> Mat4 {
        let x = (2.0 * n) / (r - l);
        let y = (2.0 * n) / (t - b);
        let a = (r + l) / (r - l);
        let bb = (t + b) / (t - b);
        let c = -(f + n) / (f - n);
        let d = -(2.0 * f * n) / (f - n);
        Mat4([
            x, 0.0, 0.0, 0.0, 0.0, y, 0.0, 0.0, a, bb, c, -1.0, 0.0, 0.0, d, 0.0,
        ])
    }

    /// The matrix of glOrtho (GL 1.5 §2.11.2), in f32 like Mesa.
    pub fn ortho(l: f32, r: f32, b: f32, t: f32, n: f32, f: f32) -> Mat4 {
        let mut m = Mat4::IDENTITY.0;
        m[0] = 2.0 / (r - l);
        m[12] = -(r + l) / (r - l);
        m[5] = 2.0 / (t - b);
        m[13] = -(t + b) / (t - b);
        m[10] = -2.0 / (f - n);
        m[14] = -(f + n) / (f - n);
        Mat4(m)
    }

    /// clip = M·v, each row summed left to right in f32 (no fma), as
    /// llvmpipe's vertex stage does (FINDINGS §0.1).
    #[inline]
    pub fn transform(&self, v: [f32; 4]) -> [f32; 4] {
        let m = &self.0;
        let mut o = [0.0f32; 4];
        for (r, out) in o.iter_mut().enumerate() {
            *out = ((m[r] * v[0] + m[4 + r] * v[1]) + m[8 + r] * v[2]) + m[12 + r] * v[3];
        }
        o
    }
}

/// Round to nearest, ties to even (C `rintf`), the rounding llvmpipe uses.
/// Adding and subtracting 2²³ rounds in the FPU's default mode, so this
/// compiles to two adds where `round_ties_even` would call `rintf` on CPUs
/// without SSE4.1 in the target (exact for every f32: beyond 2²³ all
/// values are integers already; NaN and infinities pass through).
#[inline]
pub fn rne(x: f32) -> f32 {
    const TWO23: f32 = 8_388_608.0;
    let a = x.abs();
    if a < TWO23 {
        ((a + TWO23) - TWO23).copysign(x)
    } else {
        x
    }
}

/// float → unorm8 as llvmpipe does it: `rne(clamp(c,0,1)·255)` (FINDINGS §2.1).
#[inline]
pub fn unorm8(c: f32) -> u8 {
    if c.is_nan() || c <= 0.0 {
        return 0;
    }
    let c = if c > 1.0 { 1.0 } else { c };
    rne(c * 255.0) as u8
}

/// float → 24-bit depth: `rne(clamp(z,0,1)·(2^24−1))` (FINDINGS §3.2).
#[inline]
pub fn unorm24(z: f32) -> u32 {
    if z.is_nan() || z <= 0.0 {
        return 0;
    }
    let z = if z > 1.0 { 1.0 } else { z };
    rne(z * 16_777_215.0) as u32
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rne_matches_round_ties_even() {
        for x in [
            0.5f32, 1.5, 2.5, -0.5, -1.5, -2.5, 0.49999997, 8388607.5, -8388607.5, 8388608.0,
            1.0e9, -0.3, 0.0, -0.0, 254.5, 255.5, 127.49999,
        ] {
            assert_eq!(rne(x).to_bits(), x.round_ties_even().to_bits(), "{x}");
        }
        let mut v = 1u32;
        for _ in 0..200_000 {
            v = v.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
            let x = f32::from_bits(v);
            if x.is_finite() {
                assert_eq!(rne(x).to_bits(), x.round_ties_even().to_bits(), "{x}");
            }
        }
        assert!(rne(f32::NAN).is_nan());
        assert_eq!(rne(f32::INFINITY), f32::INFINITY);
    }

    #[test]
    fn unorm8_matches_llvmpipe_thresholds() {
        assert_eq!(unorm8(0.5), 128); // 127.5 ties to even
        assert_eq!(unorm8(0.001_960_784_7), 1);
        assert_eq!(unorm8(-1.0), 0);
        assert_eq!(unorm8(1.001), 255);
        assert_eq!(unorm8(f32::NAN), 0);
        assert_eq!(unorm8(0.2), 51);
    }

    #[test]
    fn unorm24_matches_llvmpipe() {
        assert_eq!(unorm24(0.5), 8_388_608);
        assert_eq!(unorm24(0.25), 4_194_304);
        assert_eq!(unorm24(0.1), 1_677_722);
        assert_eq!(unorm24(1.0), 16_777_215);
    }

    #[test]
    fn rotate_about_z_is_exact() {
        let m = Mat4::rotation(90.0, 0.0, 0.0, 1.0);
        let v = m.transform([1.0, 0.0, 0.0, 1.0]);
        assert!((v[0]).abs() < 1e-7 && (v[1] - 1.0).abs() < 1e-7);
    }
}
