//! Conversions of single elements between client types and GL values, as
//! Mesa 22.3 (llvmpipe) performs them. Each rule was measured on OSMesa by
//! the probes in `harness/c-tests/probes/` (file and section named at
//! each rule); the spec formula is given where Mesa departs from it.

use crate::math::{rne, unorm8};

/// 2^n − 1 (n ≤ 32).
#[inline]
fn max_bits(n: u32) -> u64 {
    (1u64 << n) - 1
}

/// An n-bit unsigned normalized value to 8 bits the way Mesa converts
/// integer data straight into an 8-bit texel, without a float step
/// (`_mesa_unorm_to_unorm(x, n, 8)`): narrower fields replicate their bits
/// (5-bit 3 → 24, where rne(3/31·255) = 25), wider ones round half up.
/// Measured: pixel_unpack.c A and D (every packed field, every 8/16-bit
/// value, 4096 32-bit values: 0 misses).
#[inline]
pub fn bits_to_unorm8(x: u32, n: u32) -> u8 {
    let x = x as u64;
    let v = match n {
        0..=7 => {
            let rep = if !8u32.is_multiple_of(n) {
                x >> (n - 8 % n)
            } else {
                0
            };
            x * (255 / max_bits(n)) + rep
        }
        8 => x,
        _ => (x * 255 + (1u64 << (n - 1)) - 1) / max_bits(n),
    };
    v as u8
}

/// An 8-bit unsigned normalized value to n bits as Mesa packs an RGBA8
/// source into client memory (`_mesa_unorm_to_unorm(c, 8, n)`): narrower
/// results round half up, wider ones replicate the bits (10-bit:
/// 4c + c/64, where rne(c/255·1023) differs for 126 of 256 values).
/// Measured: pixel_pack.c J (every byte, every type: 0 misses).
#[inline]
pub fn unorm8_to_bits(c: u8, n: u32) -> u32 {
    let c = c as u64;
    let v = match n {
        0..=7 => (c * max_bits(n) + 127) / 255,
        8 => c,
        _ => {
            let rep = if !n.is_multiple_of(8) {
                c >> (8 - n % 8)
            } else {
                0
            };
            c * (max_bits(n) / 255) + rep
        }
    };
    v as u32
}

/// A float already clamped to [0,1] to n bits: rne(f·(2^n − 1)) in f32
/// (table 4.6; Mesa `_mesa_float_to_unorm`, pixel_pack.c M: 0 misses).
/// For n = 32 the f32 product of 1.0 is 2^32: Mesa's conversion overflows
/// to 0 there (pixel_pack.c E2, M); softgl saturates to 2^32 − 1 as table
/// 4.6 asks.
#[inline]
pub fn float_to_bits(f: f32, n: u32) -> u32 {
    rne(f * max_bits(n) as f32) as u32
}

/// One client element type (GL 1.5 table 3.5) and its conversions.
pub trait Elem: Copy {
    /// Bytes of one element.
    const SIZE: usize;
    /// Reads an element from `b` (`SIZE` bytes), swapping its bytes first
    /// with SWAP_BYTES (table 3.7).
    fn get(b: &[u8], swap: bool) -> Self;
    /// Stores the element into `b`, bytes swapped with SWAP_BYTES.
    fn put(self, b: &mut [u8], swap: bool);
    /// A colour component as a float (table 2.9 as Mesa applies it to
    /// pixel data).
    fn to_float(self) -> f32;
    /// A colour component straight to 8 bits (Mesa's integer path).
    fn to_unorm8(self) -> u8;
    /// A depth component as a float, not clamped (the clamp follows the
    /// pixel transfer operations, §3.6.4 "Final Conversion").
    fn to_depth(self) -> f32;
    /// A colour or stencil index (§3.6.5 "Arithmetic on Indices").
    #[allow(dead_code)] // for `unpack::unpack_index`
    fn to_index(self) -> u32;
    /// An 8-bit colour component into this type (Mesa's integer path).
    fn from_unorm8(c: u8) -> Self;
    /// A colour component clamped to [0,1] into this type (table 4.6).
    fn from_float(f: f32) -> Self;
    /// A depth value clamped to [0,1] into this type (Mesa's
    /// `_mesa_pack_depth_span`).
    fn from_depth(z: f32) -> Self;
    /// An index, masked as table 4.5 says (floats are not masked).
    fn from_index(i: u32) -> Self;
}

macro_rules! bytes_io {
    ($t:ty) => {
        const SIZE: usize = std::mem::size_of::<$t>();
        #[inline]
        fn get(b: &[u8], swap: bool) -> Self {
            let mut a = [0u8; std::mem::size_of::<$t>()];
            a.copy_from_slice(&b[..Self::SIZE]);
            if swap {
                a.reverse();
            }
            <$t>::from_ne_bytes(a)
        }
        #[inline]
        fn put(self, b: &mut [u8], swap: bool) {
            let mut a = self.to_ne_bytes();
            if swap {
                a.reverse();
            }
            b[..Self::SIZE].copy_from_slice(&a);
        }
    };
}

// Colour → float, measured in pixel_unpack.c A (every 8/16-bit value and
// 4096 32-bit values through an RGBA32F texture, 0 misses):
//   unsigned: c · (1/(2^b − 1)) in f32 (c/255 differs for 126 of 256 bytes);
//   signed:   max(c · (1/(2^(b−1) − 1)), −1) in f32
//             (Mesa `_mesa_snorm_to_float`; table 2.9's (2c+1)/(2^b − 1)
//             misses 254 of 256 bytes).
// The f32 constant 4294967295.0 and 2147483647.0 round to 2^32 and 2^31,
// as C's (float)MAX_UINT(32) does.
//
// Colour → 8 bits (Mesa's integer path, measured in pixel_unpack.c A):
// equal to unorm8 of the float for 8- and 16-bit types, but not for
// 32-bit ones (22 of 4096 UNSIGNED_INT values differ: 2^31 − 1 → 127
// while its float is exactly 0.5 → 128).
//
// Depth → float, measured in pixel_unpack.c H2 (DEPTH_COMPONENT32F, 0
// misses): Mesa's old macros, BYTE_TO_FLOATZ = c == 0 ? 0 : (2c+1)/255,
// UBYTE_TO_FLOAT = c/255, UINT_TO_FLOAT in double, INT_TO_FLOAT =
// (2.0f·c + 1) · (1/4294967294.0).
//
// Index from an element: pixel_pack.c G (signed types sign-extend; FLOAT
// truncates through a 64-bit integer, −1.0 → 255 in an 8-bit stencil).
//
// Pack from 8 bits: pixel_pack.c J; from float: pixel_pack.c M; depth:
// pixel_pack.c K2 (0 misses each).

impl Elem for u8 {
    bytes_io!(u8);
    fn to_float(self) -> f32 {
        self as f32 * (1.0 / 255.0)
    }
    fn to_unorm8(self) -> u8 {
        self
    }
    fn to_depth(self) -> f32 {
        self as f32 / 255.0
    }
    fn to_index(self) -> u32 {
        self as u32
    }
    fn from_unorm8(c: u8) -> Self {
        c
    }
    fn from_float(f: f32) -> Self {
        float_to_bits(f, 8) as u8
    }
    fn from_depth(z: f32) -> Self {
        (z * 255.0) as i32 as u8
    }
    fn from_index(i: u32) -> Self {
        i as u8
    }
}

impl Elem for i8 {
    bytes_io!(i8);
    fn to_float(self) -> f32 {
        if self <= -127 {
            -1.0
        } else {
            self as f32 * (1.0 / 127.0)
        }
    }
    fn to_unorm8(self) -> u8 {
        bits_to_unorm8(self.max(0) as u32, 7)
    }
    fn to_depth(self) -> f32 {
        if self == 0 {
            0.0
        } else {
            (2.0 * self as f32 + 1.0) * (1.0 / 255.0)
        }
    }
    fn to_index(self) -> u32 {
        self as i32 as u32
    }
    fn from_unorm8(c: u8) -> Self {
        unorm8_to_bits(c, 7) as i8
    }
    fn from_float(f: f32) -> Self {
        float_to_bits(f, 7) as i8
    }
    fn from_depth(z: f32) -> Self {
        (((255.0 * z) as i32 - 1) / 2) as i8
    }
    fn from_index(i: u32) -> Self {
        (i & 0x7f) as i8
    }
}

impl Elem for u16 {
    bytes_io!(u16);
    fn to_float(self) -> f32 {
        self as f32 * (1.0 / 65535.0)
    }
    fn to_unorm8(self) -> u8 {
        bits_to_unorm8(self as u32, 16)
    }
    fn to_depth(self) -> f32 {
        self.to_float()
    }
    fn to_index(self) -> u32 {
        self as u32
    }
    fn from_unorm8(c: u8) -> Self {
        unorm8_to_bits(c, 16) as u16
    }
    fn from_float(f: f32) -> Self {
        float_to_bits(f, 16) as u16
    }
    fn from_depth(z: f32) -> Self {
        rne(z * 65535.0) as u16
    }
    fn from_index(i: u32) -> Self {
        i as u16
    }
}

impl Elem for i16 {
    bytes_io!(i16);
    fn to_float(self) -> f32 {
        if self <= -32767 {
            -1.0
        } else {
            self as f32 * (1.0 / 32767.0)
        }
    }
    fn to_unorm8(self) -> u8 {
        bits_to_unorm8(self.max(0) as u32, 15)
    }
    fn to_depth(self) -> f32 {
        if self == 0 {
            0.0
        } else {
            (2.0 * self as f32 + 1.0) * (1.0 / 65535.0)
        }
    }
    fn to_index(self) -> u32 {
        self as i32 as u32
    }
    fn from_unorm8(c: u8) -> Self {
        unorm8_to_bits(c, 15) as i16
    }
    fn from_float(f: f32) -> Self {
        float_to_bits(f, 15) as i16
    }
    fn from_depth(z: f32) -> Self {
        (((65535.0 * z) as i32 - 1) / 2) as i16
    }
    fn from_index(i: u32) -> Self {
        (i & 0x7fff) as i16
    }
}

impl Elem for u32 {
    bytes_io!(u32);
    fn to_float(self) -> f32 {
        self as f32 * (1.0 / 4_294_967_295.0)
    }
    fn to_unorm8(self) -> u8 {
        bits_to_unorm8(self, 32)
    }
    fn to_depth(self) -> f32 {
        (self as f64 * (1.0 / 4_294_967_295.0)) as f32
    }
    fn to_index(self) -> u32 {
        self
    }
    fn from_unorm8(c: u8) -> Self {
        unorm8_to_bits(c, 32)
    }
    fn from_float(f: f32) -> Self {
        float_to_bits(f, 32)
    }
    fn from_depth(z: f32) -> Self {
        (z as f64 * 4_294_967_295.0) as u32
    }
    fn from_index(i: u32) -> Self {
        i
    }
}

impl Elem for i32 {
    bytes_io!(i32);
    fn to_float(self) -> f32 {
        if self <= -2_147_483_647 {
            -1.0
        } else {
            self as f32 * (1.0 / 2_147_483_647.0)
        }
    }
    fn to_unorm8(self) -> u8 {
        bits_to_unorm8(self.max(0) as u32, 31)
    }
    fn to_depth(self) -> f32 {
        ((2.0f32 * self as f32 + 1.0) as f64 * (1.0 / 4_294_967_294.0)) as f32
    }
    fn to_index(self) -> u32 {
        self as u32
    }
    fn from_unorm8(c: u8) -> Self {
        unorm8_to_bits(c, 31) as i32
    }
    fn from_float(f: f32) -> Self {
        // rne(f · 2^31) saturates to 2^31 − 1 (Mesa overflows to −2^31 at 1.0).
        rne(f * 2_147_483_647.0) as i32
    }
    fn from_depth(z: f32) -> Self {
        (2_147_483_647.0 * z as f64) as i32
    }
    fn from_index(i: u32) -> Self {
        (i & 0x7fff_ffff) as i32
    }
}

impl Elem for f32 {
    bytes_io!(f32);
    fn to_float(self) -> f32 {
        self
    }
    fn to_unorm8(self) -> u8 {
        unorm8(self)
    }
    fn to_depth(self) -> f32 {
        self
    }
    fn to_index(self) -> u32 {
        // C's (GLuint)f on x86-64: truncation through a 64-bit integer.
        self as i64 as u32
    }
    fn from_unorm8(c: u8) -> Self {
        c.to_float()
    }
    fn from_float(f: f32) -> Self {
        f
    }
    fn from_depth(z: f32) -> Self {
        z
    }
    fn from_index(i: u32) -> Self {
        i as f32
    }
}

/// Clamps to [0,1]; NaN becomes 0 (§4.3.2 "Final Conversion").
#[inline]
pub fn clamp01(f: f32) -> f32 {
    if f > 0.0 {
        f.min(1.0)
    } else {
        0.0
    }
}

/// Reads a packed element of `bytes` bytes (SWAP_BYTES applies to the
/// whole element before the fields are extracted, §3.6.4).
#[inline]
pub fn get_packed(b: &[u8], bytes: usize, swap: bool) -> u32 {
    match bytes {
        1 => b[0] as u32,
        2 => u16::get(b, swap) as u32,
        _ => u32::get(b, swap),
    }
}

/// Stores a packed element of `bytes` bytes.
#[inline]
pub fn put_packed(v: u32, b: &mut [u8], bytes: usize, swap: bool) {
    match bytes {
        1 => b[0] = v as u8,
        2 => (v as u16).put(b, swap),
        _ => v.put(b, swap),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bit_replication_matches_mesa_formulas() {
        // Mesa's EXTEND_NORMALIZED_INT for narrow fields (pixel_unpack.c D):
        // 5 bits 3 → 24, 7 → 57, 24 → 198; 6 bits 4x + x/16; 1 bit 255x.
        assert_eq!([3, 7, 24].map(|x| bits_to_unorm8(x, 5)), [24, 57, 198]);
        for x in 0..64 {
            assert_eq!(bits_to_unorm8(x, 6) as u32, 4 * x + x / 16);
        }
        assert_eq!((bits_to_unorm8(1, 1), bits_to_unorm8(2, 2)), (255, 170));
        // Wide values round half up (pixel_unpack.c A).
        for c in 0..=u16::MAX as u32 {
            assert_eq!(bits_to_unorm8(c, 16) as u32, (255 * c + 32767) / 65535);
        }
        assert_eq!(bits_to_unorm8(0x7fff_ffff, 32), 127);
        assert_eq!(bits_to_unorm8(0x8000_0000, 32), 128);
    }

    #[test]
    fn unorm8_to_bits_matches_mesa_formulas() {
        // pixel_pack.c J: every byte value, 0 misses for each formula.
        for c in 0..=255u8 {
            let k = c as u32;
            assert_eq!(unorm8_to_bits(c, 7), (127 * k + 127) / 255);
            assert_eq!(unorm8_to_bits(c, 15), (32767 * k + 127) / 255);
            assert_eq!(unorm8_to_bits(c, 16), 257 * k);
            assert_eq!(unorm8_to_bits(c, 31), 8_421_504 * k + k / 2);
            assert_eq!(unorm8_to_bits(c, 32), 0x0101_0101 * k);
            assert_eq!(unorm8_to_bits(c, 10), 4 * k + k / 64);
            assert_eq!(unorm8_to_bits(c, 5), (31 * k + 127) / 255);
        }
        // The 10-bit values where rounding would differ (pixel_pack.c J).
        assert_eq!([49, 56, 63].map(|c| unorm8_to_bits(c, 10)), [196, 224, 252]);
    }

    #[test]
    fn float_to_bits_saturates_at_one() {
        assert_eq!(float_to_bits(1.0, 32), u32::MAX);
        assert_eq!(float_to_bits(0.5, 32), 1 << 31);
        assert_eq!(i32::from_float(1.0), i32::MAX);
        assert_eq!(float_to_bits(0.5, 8), 128);
    }

    #[test]
    fn swap_bytes_reverses_elements() {
        // Table 3.7.
        assert_eq!(
            u16::get(&[0x12, 0x34], true),
            u16::from_ne_bytes([0x34, 0x12])
        );
        assert_eq!(
            u32::get(&[1, 2, 3, 4], true),
            u32::from_ne_bytes([4, 3, 2, 1])
        );
        let mut b = [0u8; 4];
        1.0f32.put(&mut b, true);
        assert_eq!(b, {
            let mut r = 1.0f32.to_ne_bytes();
            r.reverse();
            r
        });
        assert_eq!(get_packed(&[0xab], 1, true), 0xab);
    }
}
