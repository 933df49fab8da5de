//! Texture internal formats (GL 1.5 §3.8.1, tables 3.15–3.16): which base
//! format each accepted `internalformat` names, and the component
//! resolutions softgl stores (8 bits per colour component, as llvmpipe
//! stores the unsized and 8-bit formats; depth as 32-bit float).

use crate::error::{Error, GlResult};
use crate::gl::*;

/// Base internal formats (table 3.15).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum BaseFormat {
    Alpha,
    Luminance,
    LuminanceAlpha,
    Intensity,
    Rgb,
    Rgba,
    Depth,
}

impl BaseFormat {
    pub fn gl(self) -> u32 {
        match self {
            BaseFormat::Alpha => GL_ALPHA,
            BaseFormat::Luminance => GL_LUMINANCE,
            BaseFormat::LuminanceAlpha => GL_LUMINANCE_ALPHA,
            BaseFormat::Intensity => GL_INTENSITY,
            BaseFormat::Rgb => GL_RGB,
            BaseFormat::Rgba => GL_RGBA,
            BaseFormat::Depth => GL_DEPTH_COMPONENT,
        }
    }

    /// Bits of R, G, B, A, L, I, depth stored (GL_TEXTURE_*_SIZE).
    pub fn sizes(self) -> [u32; 7] {
        match self {
            BaseFormat::Alpha => [0, 0, 0, 8, 0, 0, 0],
            BaseFormat::Luminance => [0, 0, 0, 0, 8, 0, 0],
            BaseFormat::LuminanceAlpha => [0, 0, 0, 8, 8, 0, 0],
            BaseFormat::Intensity => [0, 0, 0, 0, 0, 8, 0],
            BaseFormat::Rgb => [8, 8, 8, 0, 0, 0, 0],
            BaseFormat::Rgba => [8, 8, 8, 8, 0, 0, 0],
            BaseFormat::Depth => [0, 0, 0, 0, 0, 0, 32],
        }
    }

    /// The texel stored for an RGBA group after unpacking (table 3.15:
    /// L takes R, I takes R; components the format lacks read back as 0
    /// for colour and 1 for alpha, as sampling treats them, §3.8.13).
    #[inline]
    pub fn texel(self, c: [f32; 4]) -> [f32; 4] {
        self.texel_of(c, 0.0, 1.0)
    }

    /// [`BaseFormat::texel`] for any component type, with its 0 and 1
    /// (RGBA8 texels: 0 and 255).
    #[inline]
    pub fn texel_of<T: Copy>(self, c: [T; 4], zero: T, one: T) -> [T; 4] {
        match self {
            BaseFormat::Alpha => [zero, zero, zero, c[3]],
            BaseFormat::Luminance => [c[0], c[0], c[0], one],
            BaseFormat::LuminanceAlpha => [c[0], c[0], c[0], c[3]],
            BaseFormat::Intensity => [c[0]; 4],
            BaseFormat::Rgb => [c[0], c[1], c[2], one],
            BaseFormat::Rgba | BaseFormat::Depth => c,
        }
    }
}

/// The base format of an `internalformat` argument: 1–4, the base
/// formats, the sized formats of table 3.16 and the generic compressed
/// formats (stored uncompressed, as GL 1.3 allows). GL_INVALID_VALUE for
/// anything else (the glTexImage reference pages).
pub fn base_of(internal: i32) -> GlResult<BaseFormat> {
    use BaseFormat::*;
    let v = internal as u32;
    Ok(match v {
        1 => Luminance,
        2 => LuminanceAlpha,
        3 => Rgb,
        4 => Rgba,
        GL_ALPHA | GL_ALPHA4 | GL_ALPHA8 | GL_ALPHA12 | GL_ALPHA16 | GL_COMPRESSED_ALPHA => Alpha,
        GL_LUMINANCE
        | GL_LUMINANCE4
        | GL_LUMINANCE8
        | GL_LUMINANCE12
        | GL_LUMINANCE16
        | GL_COMPRESSED_LUMINANCE => Luminance,
        GL_LUMINANCE_ALPHA
        | GL_LUMINANCE4_ALPHA4
        | GL_LUMINANCE6_ALPHA2
        | GL_LUMINANCE8_ALPHA8
        | GL_LUMINANCE12_ALPHA4
        | GL_LUMINANCE12_ALPHA12
        | GL_LUMINANCE16_ALPHA16
        | GL_COMPRESSED_LUMINANCE_ALPHA => LuminanceAlpha,
        GL_INTENSITY
        | GL_INTENSITY4
        | GL_INTENSITY8
        | GL_INTENSITY12
        | GL_INTENSITY16
        | GL_COMPRESSED_INTENSITY => Intensity,
        GL_RGB | GL_R3_G3_B2 | GL_RGB4 | GL_RGB5 | GL_RGB8 | GL_RGB10 | GL_RGB12 | GL_RGB16
        | GL_COMPRESSED_RGB => Rgb,
        GL_RGBA | GL_RGBA2 | GL_RGBA4 | GL_RGB5_A1 | GL_RGBA8 | GL_RGB10_A2 | GL_RGBA12
        | GL_RGBA16 | GL_COMPRESSED_RGBA => Rgba,
        GL_DEPTH_COMPONENT | GL_DEPTH_COMPONENT16 | GL_DEPTH_COMPONENT24 | GL_DEPTH_COMPONENT32 => {
            Depth
        }
        _ => return Err(Error::InvalidValue),
    })
}

/// How an internal format's texels are stored: its base format and the
/// bits kept of each of R, G, B, A (8: the whole byte). llvmpipe stores
/// the sized formats below 8 bits per component in formats of that
/// resolution (B4G4R4A4, B5G5R5A1, R3G3B2, L4A4, B10G10R10A2's 2-bit
/// alpha), so their texels sample, filter and read back quantized; softgl
/// keeps the 8-bit expansion of the quantized value, which is what its
/// 8-bit sampler reads from those formats (measured: every 8-bit input,
/// each such format, bit-identical). Every other format stores 8 bits
/// (llvmpipe's 10- and 16-bit formats keep more; softgl does not).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Storage {
    pub base: BaseFormat,
    bits: [u8; 4],
}

/// The storage of an `internalformat` argument ([`base_of`]'s errors).
pub fn storage_of(internal: i32) -> GlResult<Storage> {
    let base = base_of(internal)?;
    let bits = match internal as u32 {
        GL_RGB5_A1 => [5, 5, 5, 1],
        GL_RGBA4 | GL_RGBA2 => [4; 4],
        GL_R3_G3_B2 => [3, 3, 2, 8],
        GL_RGB4 => [4, 4, 4, 8],
        GL_RGB5 => [5, 5, 5, 8],
        GL_RGB10_A2 => [8, 8, 8, 2],
        GL_LUMINANCE4_ALPHA4 => [4, 8, 8, 4],
        _ => [8; 4],
    };
    Ok(Storage { base, bits })
}

impl Storage {
    /// 8 bits of every component of `base`.
    pub fn full(base: BaseFormat) -> Storage {
        Storage { base, bits: [8; 4] }
    }

    /// The texel stored for an RGBA8 group: each component quantized to
    /// its bits, then the base format's layout ([`BaseFormat::texel_of`]).
    #[inline]
    pub fn store(self, c: [u8; 4]) -> [u8; 4] {
        let q = [0, 1, 2, 3].map(|k| requantize(c[k], self.bits[k]));
        self.base.texel_of(q, 0, 255)
    }

    /// [`Storage::store`] for a float group (GL_FLOAT data, or after pixel
    /// transfer): each component clamped and rounded straight to its bits,
    /// as Mesa packs floats (`c·(2^n − 1) + 0.5` truncated: an exact tie
    /// rounds up); going through 8 bits first would round twice
    /// (measured: 0.0162 in 5 bits is 1, through 8 bits 0).
    #[inline]
    pub fn store_float(self, c: [f32; 4]) -> [u8; 4] {
        let q = [0, 1, 2, 3].map(|k| {
            let bits = self.bits[k];
            if bits >= 8 {
                return crate::math::unorm8(c[k]);
            }
            let m = (1u32 << bits) - 1;
            let v = if c[k].is_nan() || c[k] <= 0.0 {
                0.0
            } else {
                c[k].min(1.0)
            };
            expand((v * m as f32 + 0.5) as u32, bits)
        });
        self.base.texel_of(q, 0, 255)
    }

    /// [`Storage::store`] for texels that llvmpipe *renders* into the
    /// texture: glCopyTexImage/glCopyTexSubImage and GL_GENERATE_MIPMAP
    /// are blits, and its blend stage converts the 8-bit colour to the
    /// packed formats (B5G5R5A1, B5G5R5X1, R3G3B2) by `scale_bits` rather
    /// than by rounding (measured: every component of 16384 copied pixels
    /// and of 4096 generated texels, each format, bit-identical). The other
    /// formats, B4G4R4A4 (4 bits round as floats there) and RGB10_A2
    /// included, store as an upload does.
    #[inline]
    pub fn store_rendered(self, c: [u8; 4]) -> [u8; 4] {
        if self.bits[..3].iter().any(|&b| b >= 8) {
            return self.store(c);
        }
        let q = [0, 1, 2, 3].map(|k| match self.bits[k] {
            b @ (4 | 8..) => requantize(c[k], b),
            b => expand(scale_down(c[k], b), b),
        });
        self.base.texel_of(q, 0, 255)
    }

    /// Whether a component keeps fewer than 8 bits.
    #[inline]
    pub fn reduced(self) -> bool {
        self.bits.iter().any(|&b| b < 8)
    }

    /// Bits of R, G, B, A, L, I, depth stored (GL_TEXTURE_*_SIZE): L and
    /// I are kept in the red component.
    pub fn sizes(self) -> [u32; 7] {
        let mut s = self.base.sizes();
        for (k, b) in [0, 1, 2, 3, 0, 0].into_iter().enumerate() {
            if s[k] != 0 {
                s[k] = u32::from(self.bits[b]);
            }
        }
        s
    }
}

/// `v` (of 255) to the nearest of `bits` bits, as llvmpipe packs an n-bit
/// unorm component (the rounding never meets a tie: 255 and 2^n − 1 are
/// odd), and back to 8 bits by replicating the bits, as its sampler
/// unpacks them (5 bits: 3 → 24, where the nearest would be 25).
#[inline]
fn requantize(v: u8, bits: u8) -> u8 {
    if bits >= 8 {
        return v;
    }
    let m = (1u32 << bits) - 1;
    expand((2 * u32::from(v) * m + 255) / 510, bits)
}

/// llvmpipe's 8-bit to `bits`-bit conversion for packed render targets
/// (`scale_bits` in lp_state_fs.c): 5 to 7 bits drop the low bits (it
/// truncates: 7 is 0 of 31, where rounding gives 1); below that
/// `((v >> n)·(2^n − 1) + 2^(7−n)) >> (8 − n)` (3 bits: 239 is 6 of 7).
#[inline]
fn scale_down(v: u8, bits: u8) -> u32 {
    let (v, n) = (u32::from(v), u32::from(bits));
    let d = 8 - n;
    if d <= n {
        v >> d
    } else {
        ((v >> n) * ((1 << n) - 1) + (1 << (d - 1))) >> d
    }
}

/// The `bits`-bit value `q` as 8 bits, its bits replicated.
#[inline]
fn expand(q: u32, bits: u8) -> u8 {
    let mut out = 0;
    let mut shift = 8 - i32::from(bits);
    while shift > -i32::from(bits) {
        out |= if shift >= 0 { q << shift } else { q >> -shift };
        shift -= i32::from(bits);
    }
    out as u8
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn internal_formats_map_to_their_base() {
        assert_eq!(base_of(3), Ok(BaseFormat::Rgb));
        assert_eq!(base_of(GL_RGB5_A1 as i32), Ok(BaseFormat::Rgba));
        assert_eq!(base_of(GL_INTENSITY8 as i32), Ok(BaseFormat::Intensity));
        assert_eq!(base_of(GL_DEPTH_COMPONENT24 as i32), Ok(BaseFormat::Depth));
        assert_eq!(base_of(0), Err(Error::InvalidValue));
        assert_eq!(base_of(5), Err(Error::InvalidValue));
        assert_eq!(base_of(GL_BGRA as i32), Err(Error::InvalidValue));
        assert_eq!(base_of(GL_COLOR_INDEX as i32), Err(Error::InvalidValue));
    }

    #[test]
    fn reduced_formats_quantize_as_llvmpipe() {
        // Thresholds measured on llvmpipe (GL_RGBA/GL_UNSIGNED_BYTE input
        // 0..255, sampled NEAREST): 4 bits 0..8 → 0, 9..25 → 17; 5 bits
        // 0..4 → 0, 5..12 → 8, 21 → 24, 29 → 33; 3 bits 18 → 0, 19 → 36, 55 → 73;
        // 2 bits 42 → 0, 43 → 85, 128 → 170; 1 bit 127 → 0, 128 → 255.
        let q = |v, b| requantize(v, b);
        assert_eq!([q(8, 4), q(9, 4), q(25, 4), q(26, 4)], [0, 17, 17, 34]);
        assert_eq!(
            [q(4, 5), q(5, 5), q(12, 5), q(13, 5), q(21, 5), q(29, 5)],
            [0, 8, 8, 16, 24, 33]
        );
        assert_eq!([q(18, 3), q(19, 3), q(55, 3), q(237, 3)], [0, 36, 73, 255]);
        assert_eq!(
            [q(42, 2), q(43, 2), q(128, 2), q(213, 2)],
            [0, 85, 170, 255]
        );
        assert_eq!([q(127, 1), q(128, 1)], [0, 255]);
        assert!((0..=255).all(|v| q(v, 8) == v));
        let s = storage_of(GL_RGB5_A1 as i32).unwrap();
        assert_eq!(s.store([9, 5, 4, 128]), [8, 8, 0, 255]);
        assert_eq!(s.sizes(), [5, 5, 5, 1, 0, 0, 0]);
        let la = storage_of(GL_LUMINANCE4_ALPHA4 as i32).unwrap();
        assert_eq!(la.store([9, 200, 0, 8]), [17, 17, 17, 0]);
        assert_eq!(la.sizes(), [0, 0, 0, 4, 4, 0, 0]);
        let rgb = storage_of(GL_R3_G3_B2 as i32).unwrap();
        assert_eq!(rgb.store([19, 55, 43, 0]), [36, 73, 85, 255]);
        assert_eq!(rgb.sizes(), [3, 3, 2, 0, 0, 0, 0]);
        assert_eq!(
            storage_of(GL_RGBA8 as i32).unwrap().store([1, 2, 3, 4]),
            [1, 2, 3, 4]
        );
        assert_eq!(
            storage_of(GL_ALPHA4 as i32).unwrap().sizes(),
            [0, 0, 0, 8, 0, 0, 0]
        );
    }

    #[test]
    fn float_texels_quantize_once() {
        let s = storage_of(GL_RGB5_A1 as i32).unwrap();
        // 0.0162·31 = 0.502 → 1 (→ 8); through 8 bits: 4 → 0.
        assert_eq!(s.store_float([0.0162, 0.0, 1.5, 0.49]), [8, 0, 255, 0]);
        assert_eq!(
            s.store([crate::math::unorm8(0.0162), 0, 255, 125]),
            [0, 0, 255, 0]
        );
        // An exact tie in f32 (34/255 · ¼ · 15 = 0.5) rounds up, as Mesa.
        let t = 34.0f32 / 255.0 * 0.25;
        assert_eq!((t * 15.0).to_bits(), 0.5f32.to_bits());
        let r4 = storage_of(GL_RGBA4 as i32).unwrap();
        assert_eq!(r4.store_float([t, f32::NAN, -1.0, 1.0]), [17, 0, 0, 255]);
        // 8-bit components round as every float → unorm8 does.
        let full = storage_of(GL_RGBA8 as i32).unwrap();
        assert_eq!(full.store_float([0.5, 0.25, 1.0, 0.0]), [128, 64, 255, 0]);
    }

    #[test]
    fn texels_follow_table_3_15() {
        let c = [0.25, 0.5, 0.75, 0.125];
        assert_eq!(BaseFormat::Luminance.texel(c), [0.25, 0.25, 0.25, 1.0]);
        assert_eq!(BaseFormat::Intensity.texel(c), [0.25; 4]);
        assert_eq!(BaseFormat::Alpha.texel(c), [0.0, 0.0, 0.0, 0.125]);
        assert_eq!(BaseFormat::Rgb.texel(c), [0.25, 0.5, 0.75, 1.0]);
    }
}
