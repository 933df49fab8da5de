//! Client memory → groups (GL 1.5 §3.6.4 "Unpacking" through "Final
//! Expansion to RGBA"): swap bytes, extract elements or bitfields, convert
//! to float (or straight to 8 bits), luminance to RGB, expand to RGBA.
//!
//! Groups come out row-major, image after image, in client memory order
//! (for images: bottom row first). The pixel transfer operations (§3.6.5)
//! are not applied: a caller with non-identity scale, bias or maps takes
//! the float path ([`unpack_rgba`], [`unpack_depth`]) and applies them to
//! its output before the final conversion (clamp, then `unorm8`/`unorm24`).

use super::convert::{bits_to_unorm8, get_packed, Elem};
use super::layout::{channels, is_color, is_index, is_luminance, packed, Layout, Packed};
use super::ClientImage;
use crate::enums::{PixelFormat, PixelType};
use crate::error::{Error, GlResult};
use crate::state::PixelStore;

/// Unpacks a colour image to RGBA floats (§3.6.4 up to "Final Expansion
/// to RGBA"), unclamped: the place for the pixel transfer operations.
/// GL_INVALID_OPERATION for an index or depth format, or a short `src`.
pub fn unpack_rgba(
    ps: &PixelStore,
    img: &ClientImage,
    src: &[u8],
    out: &mut Vec<[f32; 4]>,
) -> GlResult {
    let lay = color_layout(ps, img, src)?;
    start(out, &lay);
    let rgb = Rgba {
        ch: channels(img.format),
        lum: is_luminance(img.format),
        zero: 0.0,
        one: 1.0,
    };
    if let Some(p) = packed(img.ty) {
        let conv = |x: u32, n: u32| x as f32 * (1.0 / ((1u32 << n) - 1) as f32);
        rgb.packed_rows(&lay, &p, src, conv, out);
        return Ok(());
    }
    match img.ty {
        PixelType::UnsignedByte => rgb.rows(&lay, src, u8::to_float, out),
        PixelType::Byte => rgb.rows(&lay, src, i8::to_float, out),
        PixelType::UnsignedShort => rgb.rows(&lay, src, u16::to_float, out),
        PixelType::Short => rgb.rows(&lay, src, i16::to_float, out),
        PixelType::UnsignedInt => rgb.rows(&lay, src, u32::to_float, out),
        PixelType::Int => rgb.rows(&lay, src, i32::to_float, out),
        _ => rgb.rows(&lay, src, f32::to_float, out),
    }
    Ok(())
}

/// Unpacks a colour image straight to RGBA8, as Mesa stores client data
/// into an 8-bit texture or draws it when no pixel transfer operation is
/// active. GL_UNSIGNED_BYTE formats are copied; for every other type the
/// bytes equal `unorm8` of [`unpack_rgba`]'s floats, except where Mesa's
/// integer conversion rounds differently (measured, pixel_unpack.c A, D
/// and pixel_pack.c L): bitfields of 5 and 6 bits replicate their bits
/// (5_6_5 red 3 → 24, not 25: 10 of 32 five-bit values and 10 of 64
/// six-bit values differ), and UNSIGNED_INT/INT round in integers
/// (2^31 − 1 → 127 while its float 0.5 → 128; 22 in 4096 random
/// UNSIGNED_INT values, 1 in 4096 INT values differ).
pub fn unpack_rgba8(
    ps: &PixelStore,
    img: &ClientImage,
    src: &[u8],
    out: &mut Vec<[u8; 4]>,
) -> GlResult {
    let lay = color_layout(ps, img, src)?;
    start(out, &lay);
    if img.ty == PixelType::UnsignedByte && fast_ubyte(&lay, img.format, src, out) {
        return Ok(());
    }
    let rgb = Rgba {
        ch: channels(img.format),
        lum: is_luminance(img.format),
        zero: 0u8,
        one: 255u8,
    };
    if let Some(p) = packed(img.ty) {
        rgb.packed_rows(&lay, &p, src, bits_to_unorm8, out);
        return Ok(());
    }
    match img.ty {
        PixelType::UnsignedByte => rgb.rows(&lay, src, u8::to_unorm8, out),
        PixelType::Byte => rgb.rows(&lay, src, i8::to_unorm8, out),
        PixelType::UnsignedShort => rgb.rows(&lay, src, u16::to_unorm8, out),
        PixelType::Short => rgb.rows(&lay, src, i16::to_unorm8, out),
        PixelType::UnsignedInt => rgb.rows(&lay, src, u32::to_unorm8, out),
        PixelType::Int => rgb.rows(&lay, src, i32::to_unorm8, out),
        _ => rgb.rows(&lay, src, f32::to_unorm8, out),
    }
    Ok(())
}

/// Unpacks a GL_DEPTH_COMPONENT image to floats, unclamped (the clamp to
/// [0,1] follows DEPTH_SCALE/BIAS, §3.6.4 "Final Conversion"). Signed and
/// unsigned integers convert as Mesa's depth path does (see `convert`).
/// GL_INVALID_OPERATION for another format or a short `src`.
pub fn unpack_depth(
    ps: &PixelStore,
    img: &ClientImage,
    src: &[u8],
    out: &mut Vec<f32>,
) -> GlResult {
    if img.format != PixelFormat::DepthComponent {
        return Err(Error::InvalidOperation);
    }
    let lay = checked(ps, img, src)?;
    start(out, &lay);
    match img.ty {
        PixelType::UnsignedByte => scalar_rows(&lay, src, u8::to_depth, out),
        PixelType::Byte => scalar_rows(&lay, src, i8::to_depth, out),
        PixelType::UnsignedShort => scalar_rows(&lay, src, u16::to_depth, out),
        PixelType::Short => scalar_rows(&lay, src, i16::to_depth, out),
        PixelType::UnsignedInt => scalar_rows(&lay, src, u32::to_depth, out),
        PixelType::Int => scalar_rows(&lay, src, i32::to_depth, out),
        _ => scalar_rows(&lay, src, f32::to_depth, out),
    }
    Ok(())
}

/// Unpacks a GL_COLOR_INDEX or GL_STENCIL_INDEX image to indices, before
/// INDEX_SHIFT/OFFSET and masking (§3.6.5). Signed elements sign-extend,
/// FLOAT truncates toward zero (pixel_pack.c G), GL_BITMAP gives 0 or 1
/// per bit (UNPACK_LSB_FIRST chooses the bit order, §3.6.4).
/// GL_INVALID_OPERATION for another format or a short `src`.
pub fn unpack_index(
    ps: &PixelStore,
    img: &ClientImage,
    src: &[u8],
    out: &mut Vec<u32>,
) -> GlResult {
    if !is_index(img.format) {
        return Err(Error::InvalidOperation);
    }
    let lay = checked(ps, img, src)?;
    start(out, &lay);
    match img.ty {
        PixelType::Bitmap => lay.for_each_row(src, |row| {
            out.extend((0..lay.width).map(|i| {
                let (b, m) = lay.bit(i);
                (row[b] & m != 0) as u32
            }))
        }),
        PixelType::UnsignedByte => scalar_rows(&lay, src, u8::to_index, out),
        PixelType::Byte => scalar_rows(&lay, src, i8::to_index, out),
        PixelType::UnsignedShort => scalar_rows(&lay, src, u16::to_index, out),
        PixelType::Short => scalar_rows(&lay, src, i16::to_index, out),
        PixelType::UnsignedInt => scalar_rows(&lay, src, u32::to_index, out),
        PixelType::Int => scalar_rows(&lay, src, i32::to_index, out),
        _ => scalar_rows(&lay, src, f32::to_index, out),
    }
    Ok(())
}

/// The layout of `img`, checked against `src`.
fn checked(ps: &PixelStore, img: &ClientImage, src: &[u8]) -> GlResult<Layout> {
    let lay = Layout::new(ps, img)?;
    lay.check_len(src.len())?;
    Ok(lay)
}

/// [`checked`] for a colour image.
fn color_layout(ps: &PixelStore, img: &ClientImage, src: &[u8]) -> GlResult<Layout> {
    let lay = checked(ps, img, src)?;
    if !is_color(img.format) {
        return Err(Error::InvalidOperation);
    }
    Ok(lay)
}

fn start<T>(out: &mut Vec<T>, lay: &Layout) {
    out.clear();
    out.reserve(lay.groups());
}

/// One-element groups (depth, index) converted by `conv`.
fn scalar_rows<T: Elem, V>(lay: &Layout, src: &[u8], conv: impl Fn(T) -> V, out: &mut Vec<V>) {
    lay.for_each_row(src, |row| {
        out.extend(row.chunks_exact(T::SIZE).map(|e| conv(T::get(e, lay.swap))))
    });
}

/// How elements of one colour format land in an RGBA group.
struct Rgba<V> {
    /// The channel of each element (or bitfield).
    ch: &'static [usize],
    /// LUMINANCE or LUMINANCE_ALPHA: R is copied to G and B.
    lum: bool,
    /// Missing R, G, B ("Final Expansion to RGBA").
    zero: V,
    /// Missing A.
    one: V,
}

impl<V: Copy> Rgba<V> {
    #[inline]
    fn empty(&self) -> [V; 4] {
        [self.zero, self.zero, self.zero, self.one]
    }

    /// "Conversion to RGB": L → R = G = B.
    #[inline]
    fn finish(&self, mut c: [V; 4]) -> [V; 4] {
        if self.lum {
            c[1] = c[0];
            c[2] = c[0];
        }
        c
    }

    /// Non-packed types: each element converted by `conv`.
    fn rows<T: Elem>(
        &self,
        lay: &Layout,
        src: &[u8],
        conv: impl Fn(T) -> V,
        out: &mut Vec<[V; 4]>,
    ) {
        lay.for_each_row(src, |row| {
            for g in row.chunks_exact(lay.group) {
                let mut c = self.empty();
                for (e, &ch) in g.chunks_exact(T::SIZE).zip(self.ch) {
                    c[ch] = conv(T::get(e, lay.swap));
                }
                out.push(self.finish(c));
            }
        });
    }

    /// Packed types: each bitfield converted by `conv(value, bits)`.
    fn packed_rows(
        &self,
        lay: &Layout,
        p: &Packed,
        src: &[u8],
        conv: impl Fn(u32, u32) -> V,
        out: &mut Vec<[V; 4]>,
    ) {
        lay.for_each_row(src, |row| {
            for g in row.chunks_exact(p.bytes) {
                let v = get_packed(g, p.bytes, lay.swap);
                let mut c = self.empty();
                for k in 0..p.n {
                    c[self.ch[k]] = conv(p.field(v, k), p.bits[k]);
                }
                out.push(c);
            }
        });
    }
}

/// GL_UNSIGNED_BYTE in the common formats: bytes copied into place.
/// Returns false for the formats it leaves to the general path.
fn fast_ubyte(lay: &Layout, f: PixelFormat, src: &[u8], out: &mut Vec<[u8; 4]>) -> bool {
    match f {
        PixelFormat::Rgba => lay.for_each_row(src, |row| {
            out.extend(row.chunks_exact(4).map(|p| [p[0], p[1], p[2], p[3]]))
        }),
        PixelFormat::Rgb => lay.for_each_row(src, |row| {
            out.extend(row.chunks_exact(3).map(|p| [p[0], p[1], p[2], 255]))
        }),
        PixelFormat::Bgra => lay.for_each_row(src, |row| {
            out.extend(row.chunks_exact(4).map(|p| [p[2], p[1], p[0], p[3]]))
        }),
        PixelFormat::Luminance => {
            lay.for_each_row(src, |row| out.extend(row.iter().map(|&l| [l, l, l, 255])))
        }
        _ => return false,
    }
    true
}
