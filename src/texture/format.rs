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
    fn texels_follow_table_3_15() {
        let c = [0.25, 0.5, 0.75, 0.125];
        assert_eq!(BaseFormat::Luminance.texel(c), [0.25, 0.25, 0.25, 1.0]);
        assert_eq!(BaseFormat::Intensity.texel(c), [0.25; 4]);
        assert_eq!(BaseFormat::Alpha.texel(c), [0.0, 0.0, 0.0, 0.125]);
        assert_eq!(BaseFormat::Rgb.texel(c), [0.25, 0.5, 0.75, 1.0]);
    }
}
