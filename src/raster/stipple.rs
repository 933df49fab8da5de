//! Polygon stipple (GL 1.5 §3.5.2): a 32×32 bit pattern, window-aligned,
//! that masks the fragments of filled polygons. Fragment (x, y) survives
//! iff bit (x mod 32, y mod 32) of the pattern is 1, counting x from the
//! first bit of a row and y from the first (bottom) row, in GL window
//! coordinates (y up) — measured on Mesa: pattern row 0 is window row 0.

/// The GL_POLYGON_STIPPLE enable and pattern (polygon stipple group).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Stipple {
    pub enabled: bool,
    /// Row y (0 = bottom): bit x is the pattern bit of column x.
    pub rows: [u32; 32],
}

impl Default for Stipple {
    /// Disabled, every bit 1 (table 6.13's initial pattern).
    fn default() -> Self {
        Stipple {
            enabled: false,
            rows: [u32::MAX; 32],
        }
    }
}

impl Stipple {
    /// The pattern from 1024 bits (0 or 1), first row first, each row
    /// first bit first — the order glPolygonStipple unpacks them in.
    pub fn set_bits(&mut self, bits: &[u32]) {
        for (y, row) in self.rows.iter_mut().enumerate() {
            *row = (0..32).fold(0u32, |r, x| r | ((bits[y * 32 + x] & 1) << x));
        }
    }

    /// The 1024 bits of the pattern in [`Stipple::set_bits`] order.
    pub fn bits(&self) -> Vec<u32> {
        (0..1024)
            .map(|i| (self.rows[i / 32] >> (i % 32)) & 1)
            .collect()
    }
}

/// The pattern as the rasterizer reads it: rows by raster y (y down) of a
/// framebuffer `fb_h` rows high.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StippleMask {
    rows: [u32; 32],
}

impl StippleMask {
    pub fn new(p: &Stipple, fb_h: i32) -> Self {
        // Raster row y is GL row fb_h − 1 − y.
        StippleMask {
            rows: std::array::from_fn(|y| p.rows[(fb_h - 1 - y as i32).rem_euclid(32) as usize]),
        }
    }

    /// Coverage bits of the pixels x, x+1, … (bit l ↔ pixel x + l) in
    /// raster row y, for up to 32 pixels.
    #[inline(always)]
    pub fn bits(&self, x: i32, y: i32) -> u32 {
        self.rows[(y & 31) as usize].rotate_right((x & 31) as u32)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pattern_is_window_aligned_with_gl_rows() {
        let mut s = Stipple::default();
        let mut bits = vec![0u32; 1024];
        bits[0] = 1; // GL row 0, column 0
        bits[32 + 1] = 1; // GL row 1, column 1
        s.set_bits(&bits);
        assert_eq!(s.bits(), bits);
        let m = StippleMask::new(&s, 64);
        // GL row 0 is raster row 63 (and every 32 rows up from it).
        assert_eq!(m.bits(0, 63) & 1, 1);
        assert_eq!(m.bits(32, 31) & 1, 1);
        assert_eq!(m.bits(1, 63) & 1, 0);
        assert_eq!(m.bits(0, 62) & 0b11, 0b10);
        assert_eq!(m.bits(33, 62) & 1, 1);
        assert_eq!(m.bits(0, 61), 0);
    }
}
