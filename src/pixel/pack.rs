//! Groups → client memory (GL 1.5 §4.3.2 from "Conversion to L" on):
//! L from RGB, clamp, convert to the client type (table 4.6), place in
//! memory by the PACK parameters. Only the elements of each group are
//! written; padding and skipped bytes keep their contents.
//!
//! Sources are row-major, image after image, bottom row first, as the
//! unpack functions produce them.

use super::convert::{clamp01, float_to_bits, put_packed, unorm8_to_bits, Elem};
use super::layout::{channels, is_color, is_index, is_luminance, packed, Layout, Packed};
use super::ClientImage;
use crate::enums::{PixelFormat, PixelType};
use crate::error::{Error, GlResult};
use crate::state::PixelStore;

/// Where GL_LUMINANCE and GL_LUMINANCE_ALPHA take L from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Luminance {
    /// L = R + G + B, clamped to [0,1] (§4.3.2 "Conversion to L"):
    /// glReadPixels. Mesa sums the float components (R·(1/255) …) and
    /// converts the whole group from float (pixel_pack.c E, E2, E3:
    /// (10,20,30) → 60 and 60·(1/255)-ish 0x1.e1e1e4p-3 as FLOAT).
    Sum,
    /// L = R: glGetTexImage of a colour texture (Mesa: (10,20,30) → 10,
    /// pixel_pack.c E), converted like any component.
    Red,
}

/// Packs RGBA8 groups (a framebuffer or an 8-bit texture) into `dst`.
/// Colour formats convert each byte straight to the client type as Mesa
/// does (pixel_pack.c J): FLOAT c·(1/255), UNSIGNED_SHORT 257c, UNSIGNED_INT
/// 0x01010101c, BYTE (127c + 127)/255, SHORT (32767c + 127)/255, INT
/// 8421504c + c/2, bitfields of n < 8 bits (c(2^n − 1) + 127)/255, 10-bit
/// fields 4c + c/64. Luminance with [`Luminance::Sum`] goes through float
/// (see [`pack_rgba`]). GL_INVALID_OPERATION for a non-colour format, a
/// short `dst` or fewer source groups than the image has.
pub fn pack_rgba8(
    ps: &PixelStore,
    img: &ClientImage,
    src: &[[u8; 4]],
    lum: Luminance,
    dst: &mut [u8],
) -> GlResult {
    let lay = color_layout(ps, img, src.len(), dst)?;
    if lum == Luminance::Sum && is_luminance(img.format) {
        let f: Vec<[f32; 4]> = src.iter().map(|c| c.map(u8::to_float)).collect();
        return pack_rgba(ps, img, &f, lum, dst);
    }
    if img.ty == PixelType::UnsignedByte && fast_ubyte(&lay, img.format, src, dst) {
        return Ok(());
    }
    let ch = channels(img.format);
    if let Some(p) = packed(img.ty) {
        packed_rows(&lay, &p, ch, src, dst, |c: &[u8; 4], k| {
            unorm8_to_bits(c[ch[k]], p.bits[k])
        });
        return Ok(());
    }
    match img.ty {
        PixelType::UnsignedByte => rows(&lay, ch, src, dst, u8::from_unorm8),
        PixelType::Byte => rows(&lay, ch, src, dst, i8::from_unorm8),
        PixelType::UnsignedShort => rows(&lay, ch, src, dst, u16::from_unorm8),
        PixelType::Short => rows(&lay, ch, src, dst, i16::from_unorm8),
        PixelType::UnsignedInt => rows(&lay, ch, src, dst, u32::from_unorm8),
        PixelType::Int => rows(&lay, ch, src, dst, i32::from_unorm8),
        _ => rows(&lay, ch, src, dst, f32::from_unorm8),
    }
    Ok(())
}

/// Packs RGBA float groups (after the pixel transfer operations) into
/// `dst`: each component clamped to [0,1] (§4.3.2 "Final Conversion"), L
/// per `lum`, then table 4.6 as Mesa rounds it: rne(f·(2^b − 1)) in f32
/// for unsigned types and bitfields, rne(f·(2^(b−1) − 1)) for signed ones
/// (pixel_pack.c M). GL_INVALID_OPERATION as for [`pack_rgba8`].
///
/// Two choices where Mesa and the GL 1.5 text differ once scale or bias
/// push components out of [0,1]: L = R + G + B sums the *clamped*
/// components and clamps again, as Mesa does (R = −0.3, G = 0.6, B = 0.2
/// read back as L = 0.8, not 0.5: pixel_lum_clamp.c); GL_FLOAT results
/// are clamped as §4.3.2 says, where Mesa returns −0.3 (its GL 3.0
/// default CLAMP_READ_COLOR = FIXED_ONLY).
pub fn pack_rgba(
    ps: &PixelStore,
    img: &ClientImage,
    src: &[[f32; 4]],
    lum: Luminance,
    dst: &mut [u8],
) -> GlResult {
    let lay = color_layout(ps, img, src.len(), dst)?;
    let ch = channels(img.format);
    let sum = lum == Luminance::Sum && is_luminance(img.format);
    // The group as stored: clamped, with L in R when summing.
    let group = |c: &[f32; 4]| {
        let mut c = c.map(clamp01);
        if sum {
            c[0] = clamp01((c[0] + c[1]) + c[2]);
        }
        c
    };
    if let Some(p) = packed(img.ty) {
        packed_rows(&lay, &p, ch, src, dst, |c: &[f32; 4], k| {
            float_to_bits(clamp01(c[ch[k]]), p.bits[k])
        });
        return Ok(());
    }
    let g = &group;
    match img.ty {
        PixelType::UnsignedByte => float_rows(&lay, ch, src, dst, g, u8::from_float),
        PixelType::Byte => float_rows(&lay, ch, src, dst, g, i8::from_float),
        PixelType::UnsignedShort => float_rows(&lay, ch, src, dst, g, u16::from_float),
        PixelType::Short => float_rows(&lay, ch, src, dst, g, i16::from_float),
        PixelType::UnsignedInt => float_rows(&lay, ch, src, dst, g, u32::from_float),
        PixelType::Int => float_rows(&lay, ch, src, dst, g, i32::from_float),
        _ => float_rows(&lay, ch, src, dst, g, f32::from_float),
    }
    Ok(())
}

/// Packs depth values (after DEPTH_SCALE/BIAS) into a GL_DEPTH_COMPONENT
/// image: clamped to [0,1], then Mesa's `_mesa_pack_depth_span`
/// conversions (pixel_pack.c K2): UNSIGNED_BYTE ⌊255z⌋, BYTE
/// (⌊255z⌋ − 1)/2, UNSIGNED_SHORT rne(65535z), SHORT (⌊65535z⌋ − 1)/2,
/// UNSIGNED_INT ⌊(2^32 − 1)z⌋, INT ⌊(2^31 − 1)z⌋ (the last two in double).
pub fn pack_depth(ps: &PixelStore, img: &ClientImage, src: &[f32], dst: &mut [u8]) -> GlResult {
    let lay = scalar_layout(ps, img, src.len(), dst)?;
    if img.format != PixelFormat::DepthComponent {
        return Err(Error::InvalidOperation);
    }
    let z = |v: f32| clamp01(v);
    match img.ty {
        PixelType::UnsignedByte => scalar_rows(&lay, src, dst, |v| u8::from_depth(z(v))),
        PixelType::Byte => scalar_rows(&lay, src, dst, |v| i8::from_depth(z(v))),
        PixelType::UnsignedShort => scalar_rows(&lay, src, dst, |v| u16::from_depth(z(v))),
        PixelType::Short => scalar_rows(&lay, src, dst, |v| i16::from_depth(z(v))),
        PixelType::UnsignedInt => scalar_rows(&lay, src, dst, |v| u32::from_depth(z(v))),
        PixelType::Int => scalar_rows(&lay, src, dst, |v| i32::from_depth(z(v))),
        _ => scalar_rows(&lay, src, dst, |v| f32::from_depth(z(v))),
    }
    Ok(())
}

/// Packs 24-bit depth buffer values. UNSIGNED_INT replicates the bits,
/// (z << 8) | (z >> 16) (FINDINGS §3.1); every other type converts the
/// float z / (2^24 − 1) as [`pack_depth`] does (pixel_pack.c K, K2).
pub fn pack_depth24(ps: &PixelStore, img: &ClientImage, src: &[u32], dst: &mut [u8]) -> GlResult {
    if img.ty == PixelType::UnsignedInt {
        let lay = scalar_layout(ps, img, src.len(), dst)?;
        if img.format != PixelFormat::DepthComponent {
            return Err(Error::InvalidOperation);
        }
        scalar_rows(&lay, src, dst, |z: u32| (z << 8) | (z >> 16));
        return Ok(());
    }
    let f: Vec<f32> = src
        .iter()
        .map(|&z| (z as f64 / 16_777_215.0) as f32)
        .collect();
    pack_depth(ps, img, &f, dst)
}

/// Packs colour or stencil indices (after the index arithmetic and maps),
/// masked as table 4.5 says: UNSIGNED_BYTE 2^8 − 1, BYTE 2^7 − 1 (stencil
/// 200 → 72, pixel_pack.c G2), UNSIGNED_SHORT 2^16 − 1, SHORT 2^15 − 1, INT
/// 2^31 − 1, GL_BITMAP 1 (one bit each, PACK_LSB_FIRST order); FLOAT is
/// not masked. GL_INVALID_OPERATION for another format or short buffers.
pub fn pack_index(ps: &PixelStore, img: &ClientImage, src: &[u32], dst: &mut [u8]) -> GlResult {
    let lay = scalar_layout(ps, img, src.len(), dst)?;
    if !is_index(img.format) {
        return Err(Error::InvalidOperation);
    }
    match img.ty {
        PixelType::Bitmap => bitmap_rows(&lay, src, dst),
        PixelType::UnsignedByte => scalar_rows(&lay, src, dst, u8::from_index),
        PixelType::Byte => scalar_rows(&lay, src, dst, i8::from_index),
        PixelType::UnsignedShort => scalar_rows(&lay, src, dst, u16::from_index),
        PixelType::Short => scalar_rows(&lay, src, dst, i16::from_index),
        PixelType::UnsignedInt => scalar_rows(&lay, src, dst, u32::from_index),
        PixelType::Int => scalar_rows(&lay, src, dst, i32::from_index),
        _ => scalar_rows(&lay, src, dst, f32::from_index),
    }
    Ok(())
}

/// The layout of `img`, checked against the destination and `n` groups.
fn scalar_layout(ps: &PixelStore, img: &ClientImage, n: usize, dst: &[u8]) -> GlResult<Layout> {
    let lay = Layout::new(ps, img)?;
    lay.check_len(dst.len())?;
    if n < lay.groups() {
        return Err(Error::InvalidOperation);
    }
    Ok(lay)
}

/// [`scalar_layout`] for a colour format.
fn color_layout(ps: &PixelStore, img: &ClientImage, n: usize, dst: &[u8]) -> GlResult<Layout> {
    let lay = scalar_layout(ps, img, n, dst)?;
    if !is_color(img.format) {
        return Err(Error::InvalidOperation);
    }
    Ok(lay)
}

/// Calls `f` with each destination row and its source groups.
fn for_rows<S>(lay: &Layout, src: &[S], dst: &mut [u8], mut f: impl FnMut(&[S], &mut [u8])) {
    let w = lay.width;
    lay.for_each_row_mut(dst, |r, row| f(&src[r * w..(r + 1) * w], row));
}

/// One-element groups.
fn scalar_rows<S: Copy, T: Elem>(lay: &Layout, src: &[S], dst: &mut [u8], conv: impl Fn(S) -> T) {
    let swap = lay.swap;
    for_rows(lay, src, dst, |s, row| {
        for (g, &v) in row.chunks_exact_mut(T::SIZE).zip(s) {
            conv(v).put(g, swap);
        }
    });
}

/// RGBA8 groups, element k = `conv(c[ch[k]])`.
fn rows<T: Elem>(
    lay: &Layout,
    ch: &[usize],
    src: &[[u8; 4]],
    dst: &mut [u8],
    conv: impl Fn(u8) -> T,
) {
    let swap = lay.swap;
    for_rows(lay, src, dst, |s, row| {
        for (g, c) in row.chunks_exact_mut(lay.group).zip(s) {
            for (e, &k) in g.chunks_exact_mut(T::SIZE).zip(ch) {
                conv(c[k]).put(e, swap);
            }
        }
    });
}

/// Float groups, prepared by `group` (L, clamp), element k = `conv(c[ch[k]])`.
fn float_rows<T: Elem>(
    lay: &Layout,
    ch: &[usize],
    src: &[[f32; 4]],
    dst: &mut [u8],
    group: impl Fn(&[f32; 4]) -> [f32; 4],
    conv: impl Fn(f32) -> T,
) {
    let swap = lay.swap;
    for_rows(lay, src, dst, |s, row| {
        for (g, c) in row.chunks_exact_mut(lay.group).zip(s) {
            let c = group(c);
            for (e, &k) in g.chunks_exact_mut(T::SIZE).zip(ch) {
                conv(c[k]).put(e, swap);
            }
        }
    });
}

/// Packed types: field k = `field(group, k)`, placed at its shift.
fn packed_rows<S>(
    lay: &Layout,
    p: &Packed,
    ch: &[usize],
    src: &[S],
    dst: &mut [u8],
    field: impl Fn(&S, usize) -> u32,
) {
    debug_assert!(ch.len() == p.n);
    let swap = lay.swap;
    for_rows(lay, src, dst, |s, row| {
        for (g, c) in row.chunks_exact_mut(p.bytes).zip(s) {
            let v = (0..p.n).fold(0u32, |v, k| v | (field(c, k) << p.shift[k]));
            put_packed(v, g, p.bytes, swap);
        }
    });
}

/// GL_BITMAP: bit i of a row set to index & 1; the other bits of the
/// bytes touched keep their values.
fn bitmap_rows(lay: &Layout, src: &[u32], dst: &mut [u8]) {
    for_rows(lay, src, dst, |s, row| {
        for (i, &v) in s.iter().enumerate() {
            let (b, m) = lay.bit(i);
            if v & 1 != 0 {
                row[b] |= m;
            } else {
                row[b] &= !m;
            }
        }
    });
}

/// GL_UNSIGNED_BYTE in the common formats: bytes copied into place.
/// Returns false for the formats it leaves to the general path.
fn fast_ubyte(lay: &Layout, f: PixelFormat, src: &[[u8; 4]], dst: &mut [u8]) -> bool {
    match f {
        PixelFormat::Rgba => for_rows(lay, src, dst, |s, row| {
            for (d, c) in row.chunks_exact_mut(4).zip(s) {
                d.copy_from_slice(c);
            }
        }),
        PixelFormat::Rgb => for_rows(lay, src, dst, |s, row| {
            for (d, c) in row.chunks_exact_mut(3).zip(s) {
                d.copy_from_slice(&c[..3]);
            }
        }),
        PixelFormat::Bgra => for_rows(lay, src, dst, |s, row| {
            for (d, c) in row.chunks_exact_mut(4).zip(s) {
                d.copy_from_slice(&[c[2], c[1], c[0], c[3]]);
            }
        }),
        _ => return false,
    }
    true
}
