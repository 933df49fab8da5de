//! Pixel storage and readback (GL 1.5 §3.6.1, §4.3.2): glPixelStore,
//! glReadPixels, and the copies between the framebuffer and an OSMesa
//! caller's buffer or an `image::RgbaImage`.

use crate::context::Context;
use crate::enums::{PixelFormat, PixelType};
use crate::error::{Error, GlResult};
use crate::framebuffer::unpack_rgba;
use crate::gl::*;
use crate::state::PixelStore;

/// Layouts of an OSMesa colour buffer (all 8 bits per channel except 565).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BufferFormat {
    Rgba,
    Bgra,
    Argb,
    Rgb,
    Bgr,
    /// 16-bit 5-6-5, red in the high bits, native byte order.
    Rgb565,
}

impl BufferFormat {
    pub fn bytes_per_pixel(self) -> usize {
        match self {
            BufferFormat::Rgba | BufferFormat::Bgra | BufferFormat::Argb => 4,
            BufferFormat::Rgb | BufferFormat::Bgr => 3,
            BufferFormat::Rgb565 => 2,
        }
    }
}

/// Components per pixel of a client format, or None for the index formats
/// handled separately.
fn components(f: PixelFormat) -> usize {
    match f {
        PixelFormat::ColorIndex
        | PixelFormat::StencilIndex
        | PixelFormat::DepthComponent
        | PixelFormat::Red
        | PixelFormat::Green
        | PixelFormat::Blue
        | PixelFormat::Alpha
        | PixelFormat::Luminance => 1,
        PixelFormat::LuminanceAlpha => 2,
        PixelFormat::Rgb | PixelFormat::Bgr => 3,
        PixelFormat::Rgba | PixelFormat::Bgra => 4,
    }
}

/// Bit layout of a packed type: component widths from the most significant
/// bits down (or from the least significant up for the _REV types).
fn packed_layout(t: PixelType) -> Option<(usize, &'static [u32], bool)> {
    use PixelType::*;
    Some(match t {
        UnsignedByte332 => (1, &[3, 3, 2], false),
        UnsignedByte233Rev => (1, &[3, 3, 2], true),
        UnsignedShort565 => (2, &[5, 6, 5], false),
        UnsignedShort565Rev => (2, &[5, 6, 5], true),
        UnsignedShort4444 => (2, &[4, 4, 4, 4], false),
        UnsignedShort4444Rev => (2, &[4, 4, 4, 4], true),
        UnsignedShort5551 => (2, &[5, 5, 5, 1], false),
        UnsignedShort1555Rev => (2, &[5, 5, 5, 1], true),
        UnsignedInt8888 => (4, &[8, 8, 8, 8], false),
        UnsignedInt8888Rev => (4, &[8, 8, 8, 8], true),
        UnsignedInt1010102 => (4, &[10, 10, 10, 2], false),
        UnsignedInt2101010Rev => (4, &[10, 10, 10, 2], true),
        _ => return None,
    })
}

fn type_size(t: PixelType) -> usize {
    match t {
        PixelType::UnsignedByte | PixelType::Byte | PixelType::Bitmap => 1,
        PixelType::UnsignedShort | PixelType::Short => 2,
        PixelType::UnsignedInt | PixelType::Int | PixelType::Float => 4,
        p => packed_layout(p).map(|l| l.0).unwrap_or(1),
    }
}

/// Where each row of a client image starts (GL 1.5 §3.6.4, §4.3.2).
pub(crate) struct ClientLayout {
    pub offset: usize,
    pub stride: usize,
    pub group: usize,
    pub elem: usize,
    /// Bytes the client buffer must hold.
    pub size: usize,
}

pub(crate) fn client_layout(
    ps: &PixelStore,
    w: usize,
    h: usize,
    f: PixelFormat,
    t: PixelType,
) -> ClientLayout {
    let elem = type_size(t);
    let group = if packed_layout(t).is_some() {
        elem
    } else {
        elem * components(f)
    };
    let l = if ps.row_length > 0 {
        ps.row_length as usize
    } else {
        w
    };
    let a = ps.alignment as usize;
    let row_bytes = l * group;
    let stride = if elem >= a {
        row_bytes
    } else {
        row_bytes.div_ceil(a) * a
    };
    let offset = ps.skip_rows as usize * stride + ps.skip_pixels as usize * group;
    let size = if w == 0 || h == 0 {
        0
    } else {
        offset + (h - 1) * stride + w * group
    };
    ClientLayout {
        offset,
        stride,
        group,
        elem,
        size,
    }
}

/// Packs one float component (already in [0,1], or [-1,1]) into `t`.
fn put_component(out: &mut [u8], t: PixelType, c: f32, swap: bool) {
    let bytes: Vec<u8> = match t {
        PixelType::UnsignedByte => vec![crate::math::unorm8(c)],
        PixelType::Byte => vec![(((255.0 * c) as i32 - 1) / 2) as i8 as u8],
        PixelType::UnsignedShort => ((c.clamp(0.0, 1.0) * 65535.0).round_ties_even() as u16)
            .to_ne_bytes()
            .to_vec(),
        PixelType::Short => ((((65535.0 * c) as i32 - 1) / 2) as i16)
            .to_ne_bytes()
            .to_vec(),
        PixelType::UnsignedInt => ((c.clamp(0.0, 1.0) as f64 * 4_294_967_295.0).round() as u32)
            .to_ne_bytes()
            .to_vec(),
        PixelType::Int => ((2_147_483_647.0 * c as f64) as i32).to_ne_bytes().to_vec(),
        PixelType::Float => c.to_ne_bytes().to_vec(),
        _ => vec![0],
    };
    put_bytes(out, &bytes, swap);
}

/// Stores one element's native-endian bytes, reversed with GL_PACK_SWAP_BYTES.
fn put_bytes(dst: &mut [u8], b: &[u8], swap: bool) {
    let n = b.len();
    for i in 0..n {
        dst[i] = if swap { b[n - 1 - i] } else { b[i] };
    }
}

impl Context {
    /// glPixelStore{i,f}. Booleans: non-zero is true; integers are rounded.
    /// GL_INVALID_VALUE for negative sizes and skips, or an alignment other
    /// than 1, 2, 4 or 8.
    pub fn pixel_store(&mut self, pname: u32, value: f64) -> GlResult {
        self.outside_begin_end()?;
        let (pack, which) = match pname {
            GL_PACK_SWAP_BYTES | GL_PACK_LSB_FIRST | GL_PACK_ROW_LENGTH | GL_PACK_IMAGE_HEIGHT
            | GL_PACK_SKIP_ROWS | GL_PACK_SKIP_PIXELS | GL_PACK_SKIP_IMAGES | GL_PACK_ALIGNMENT => {
                (true, pname)
            }
            GL_UNPACK_SWAP_BYTES => (false, GL_PACK_SWAP_BYTES),
            GL_UNPACK_LSB_FIRST => (false, GL_PACK_LSB_FIRST),
            GL_UNPACK_ROW_LENGTH => (false, GL_PACK_ROW_LENGTH),
            GL_UNPACK_IMAGE_HEIGHT => (false, GL_PACK_IMAGE_HEIGHT),
            GL_UNPACK_SKIP_ROWS => (false, GL_PACK_SKIP_ROWS),
            GL_UNPACK_SKIP_PIXELS => (false, GL_PACK_SKIP_PIXELS),
            GL_UNPACK_SKIP_IMAGES => (false, GL_PACK_SKIP_IMAGES),
            GL_UNPACK_ALIGNMENT => (false, GL_PACK_ALIGNMENT),
            _ => return Err(Error::InvalidEnum),
        };
        let iv = value.round();
        if !(iv.is_finite()) || iv.abs() > i32::MAX as f64 {
            return Err(Error::InvalidValue);
        }
        let iv = iv as i32;
        let ps = if pack {
            &mut self.st.pack
        } else {
            &mut self.st.unpack
        };
        match which {
            GL_PACK_SWAP_BYTES => ps.swap_bytes = value != 0.0,
            GL_PACK_LSB_FIRST => ps.lsb_first = value != 0.0,
            GL_PACK_ALIGNMENT => {
                if ![1, 2, 4, 8].contains(&iv) {
                    return Err(Error::InvalidValue);
                }
                ps.alignment = iv;
            }
            _ => {
                if iv < 0 {
                    return Err(Error::InvalidValue);
                }
                match which {
                    GL_PACK_ROW_LENGTH => ps.row_length = iv,
                    GL_PACK_IMAGE_HEIGHT => ps.image_height = iv,
                    GL_PACK_SKIP_ROWS => ps.skip_rows = iv,
                    GL_PACK_SKIP_PIXELS => ps.skip_pixels = iv,
                    _ => ps.skip_images = iv,
                }
            }
        }
        Ok(())
    }

    /// Bytes a glReadPixels destination must hold for these arguments with
    /// the current pack parameters (0 for invalid arguments).
    pub fn read_pixels_size(&self, w: i32, h: i32, format: PixelFormat, ty: PixelType) -> usize {
        if w <= 0 || h <= 0 {
            return 0;
        }
        client_layout(&self.st.pack, w as usize, h as usize, format, ty).size
    }

    fn check_read(&self, w: i32, h: i32, format: PixelFormat, ty: PixelType) -> GlResult {
        self.outside_begin_end()?;
        if w < 0 || h < 0 {
            return Err(Error::InvalidValue);
        }
        if ty == PixelType::Bitmap
            && !matches!(format, PixelFormat::ColorIndex | PixelFormat::StencilIndex)
        {
            return Err(Error::InvalidEnum);
        }
        if let Some((_, bits, _)) = packed_layout(ty) {
            let ok = match bits.len() {
                3 => matches!(format, PixelFormat::Rgb),
                _ => matches!(format, PixelFormat::Rgba | PixelFormat::Bgra),
            };
            if !ok {
                return Err(Error::InvalidOperation);
            }
        }
        match format {
            // RGBA contexts have no colour indices (GL 1.5 §4.3.2).
            PixelFormat::ColorIndex => Err(Error::InvalidOperation),
            PixelFormat::StencilIndex if self.fb.stencil_bits == 0 => Err(Error::InvalidOperation),
            PixelFormat::DepthComponent if self.fb.depth_bits == 0 => Err(Error::InvalidOperation),
            _ if ty == PixelType::Bitmap => Err(Error::InvalidOperation),
            _ => Ok(()),
        }
    }

    /// glReadPixels into `out`, which must hold at least
    /// [`Context::read_pixels_size`] bytes (else GL_INVALID_OPERATION).
    /// Pixels outside the framebuffer leave `out` untouched.
    #[allow(clippy::too_many_arguments)]
    pub fn read_pixels(
        &mut self,
        x: i32,
        y: i32,
        w: i32,
        h: i32,
        format: PixelFormat,
        ty: PixelType,
        out: &mut [u8],
    ) -> GlResult {
        self.check_read(w, h, format, ty)?;
        if w == 0 || h == 0 {
            return Ok(());
        }
        let lay = client_layout(&self.st.pack, w as usize, h as usize, format, ty);
        if out.len() < lay.size {
            return Err(Error::InvalidOperation);
        }
        self.flush_scene();
        let swap = self.st.pack.swap_bytes && lay.elem > 1;
        let fb_h = self.fb.height;
        let fb_w = self.fb.width;
        // Visible part of the rectangle, GL window coordinates.
        let gx0 = x.max(0);
        let gx1 = x.saturating_add(w).min(fb_w);
        let gy0 = y.max(0);
        let gy1 = y.saturating_add(h).min(fb_h);
        if gx0 >= gx1 || gy0 >= gy1 {
            return Ok(());
        }
        for gy in gy0..gy1 {
            let row = fb_h - 1 - gy;
            let dst_row = lay.offset + (gy - y) as usize * lay.stride;
            self.fb
                .for_each_span(gx0, row, gx1 - gx0, 1, |tile, _, sx, n, i| {
                    for k in 0..n as usize {
                        let px = sx + k as i32;
                        let o = dst_row + (px - x) as usize * lay.group;
                        let dst = &mut out[o..o + lay.group];
                        match format {
                            PixelFormat::DepthComponent => {
                                let z = tile.depth[i + k];
                                pack_depth(dst, ty, z, swap);
                            }
                            PixelFormat::StencilIndex => {
                                let s = tile.stencil[i + k] as u32;
                                pack_index(dst, ty, s, swap);
                            }
                            _ => pack_color(dst, format, ty, unpack_rgba(tile.color[i + k]), swap),
                        }
                    }
                });
        }
        Ok(())
    }

    /// The colour buffer as an image, top row first. Finishes drawing first.
    pub fn read_image(&mut self) -> image::RgbaImage {
        self.flush_scene();
        let (w, h) = (self.fb.width as u32, self.fb.height as u32);
        let mut img = image::RgbaImage::new(w, h);
        let buf: &mut [u8] = &mut img;
        self.fb
            .for_each_span(0, 0, w as i32, h as i32, |tile, row, sx, n, i| {
                let o = (row as usize * w as usize + sx as usize) * 4;
                for k in 0..n as usize {
                    buf[o + 4 * k..o + 4 * k + 4].copy_from_slice(&unpack_rgba(tile.color[i + k]));
                }
            });
        img
    }

    /// Saves the colour buffer to an image file (PNG by extension).
    pub fn save_png(&mut self, path: impl AsRef<std::path::Path>) -> image::ImageResult<()> {
        self.read_image().save(path)
    }

    /// Copies the colour buffer into an OSMesa-style caller buffer: `dst`
    /// holds rows of `row_pixels` pixels in `fmt`; with `y_up` the first
    /// row is the bottom of the image. Finishes drawing first.
    pub fn copy_color_out(
        &mut self,
        dst: &mut [u8],
        fmt: BufferFormat,
        row_pixels: usize,
        y_up: bool,
    ) {
        self.flush_scene();
        let (w, h) = (self.fb.width, self.fb.height);
        let bpp = fmt.bytes_per_pixel();
        self.fb.for_each_span(0, 0, w, h, |tile, row, sx, n, i| {
            let brow = if y_up {
                (h - 1 - row) as usize
            } else {
                row as usize
            };
            let o = (brow * row_pixels + sx as usize) * bpp;
            if o + n as usize * bpp > dst.len() {
                return;
            }
            let d = &mut dst[o..o + n as usize * bpp];
            let src = &tile.color[i..i + n as usize];
            match fmt {
                BufferFormat::Rgba => {
                    for (p, s) in d.chunks_exact_mut(4).zip(src) {
                        p.copy_from_slice(&s.to_le_bytes());
                    }
                }
                _ => {
                    for (p, s) in d.chunks_exact_mut(bpp).zip(src) {
                        let [r, g, b, a] = unpack_rgba(*s);
                        match fmt {
                            BufferFormat::Bgra => p.copy_from_slice(&[b, g, r, a]),
                            BufferFormat::Argb => p.copy_from_slice(&[a, r, g, b]),
                            BufferFormat::Rgb => p.copy_from_slice(&[r, g, b]),
                            BufferFormat::Bgr => p.copy_from_slice(&[b, g, r]),
                            BufferFormat::Rgb565 => {
                                let v = ((r as u16 >> 3) << 11)
                                    | ((g as u16 >> 2) << 5)
                                    | (b as u16 >> 3);
                                p.copy_from_slice(&v.to_ne_bytes());
                            }
                            BufferFormat::Rgba => unreachable!(),
                        }
                    }
                }
            }
        });
    }

    /// Loads the colour buffer from an OSMesa-style caller buffer (the
    /// inverse of [`Context::copy_color_out`]); drawing then continues on
    /// top of what the caller's buffer held.
    pub fn copy_color_in(&mut self, src: &[u8], fmt: BufferFormat, row_pixels: usize, y_up: bool) {
        self.flush_scene();
        let (w, h) = (self.fb.width, self.fb.height);
        let bpp = fmt.bytes_per_pixel();
        self.fb.for_each_span(0, 0, w, h, |tile, row, sx, n, i| {
            let brow = if y_up {
                (h - 1 - row) as usize
            } else {
                row as usize
            };
            let o = (brow * row_pixels + sx as usize) * bpp;
            if o + n as usize * bpp > src.len() {
                return;
            }
            let s = &src[o..o + n as usize * bpp];
            for (k, p) in s.chunks_exact(bpp).enumerate() {
                let c = match fmt {
                    BufferFormat::Rgba => [p[0], p[1], p[2], p[3]],
                    BufferFormat::Bgra => [p[2], p[1], p[0], p[3]],
                    BufferFormat::Argb => [p[1], p[2], p[3], p[0]],
                    BufferFormat::Rgb => [p[0], p[1], p[2], 255],
                    BufferFormat::Bgr => [p[2], p[1], p[0], 255],
                    BufferFormat::Rgb565 => {
                        let v = u16::from_ne_bytes([p[0], p[1]]);
                        let (r, g, b) = ((v >> 11) & 31, (v >> 5) & 63, v & 31);
                        [
                            ((r << 3) | (r >> 2)) as u8,
                            ((g << 2) | (g >> 4)) as u8,
                            ((b << 3) | (b >> 2)) as u8,
                            255,
                        ]
                    }
                };
                tile.color[i + k] = u32::from_le_bytes(c);
            }
        });
    }

    /// The depth buffer as 24-bit values in `u32`s, bottom row first
    /// (OSMesaGetDepthBuffer). Empty without a depth buffer.
    pub fn depth_buffer(&mut self) -> Vec<u32> {
        self.flush_scene();
        if self.fb.depth_bits == 0 {
            return Vec::new();
        }
        let (w, h) = (self.fb.width, self.fb.height);
        let mut out = vec![0u32; (w * h) as usize];
        self.fb.for_each_span(0, 0, w, h, |tile, row, sx, n, i| {
            let o = ((h - 1 - row) * w + sx) as usize;
            out[o..o + n as usize].copy_from_slice(&tile.depth[i..i + n as usize]);
        });
        out
    }
}

fn pack_color(dst: &mut [u8], format: PixelFormat, ty: PixelType, c: [u8; 4], swap: bool) {
    let f = c.map(|v| v as f32 / 255.0);
    let comps: &[f32] = &match format {
        PixelFormat::Red => [f[0], 0.0, 0.0, 0.0],
        PixelFormat::Green => [f[1], 0.0, 0.0, 0.0],
        PixelFormat::Blue => [f[2], 0.0, 0.0, 0.0],
        PixelFormat::Alpha => [f[3], 0.0, 0.0, 0.0],
        // GL 1.5 §4.3.2: L = R + G + B, clamped.
        PixelFormat::Luminance => [(f[0] + f[1] + f[2]).min(1.0), 0.0, 0.0, 0.0],
        PixelFormat::LuminanceAlpha => [(f[0] + f[1] + f[2]).min(1.0), f[3], 0.0, 0.0],
        PixelFormat::Rgb | PixelFormat::Rgba => f,
        PixelFormat::Bgr | PixelFormat::Bgra => [f[2], f[1], f[0], f[3]],
        _ => [0.0; 4],
    };
    let n = components(format);
    if let Some((size, bits, rev)) = packed_layout(ty) {
        let mut v: u32 = 0;
        let mut shift = 0u32;
        // Non-REV: the first component takes the most significant bits.
        let order: Vec<usize> = if rev {
            (0..bits.len()).collect()
        } else {
            (0..bits.len()).rev().collect()
        };
        for &k in &order {
            let b = bits[k];
            let max = (1u32 << b) - 1;
            let q = (comps[k].clamp(0.0, 1.0) * max as f32).round_ties_even() as u32;
            v |= q << shift;
            shift += b;
        }
        let elem: Vec<u8> = match size {
            1 => vec![v as u8],
            2 => (v as u16).to_ne_bytes().to_vec(),
            _ => v.to_ne_bytes().to_vec(),
        };
        put_bytes(dst, &elem, swap);
        return;
    }
    let es = type_size(ty);
    if ty == PixelType::UnsignedByte {
        for k in 0..n {
            dst[k] = match format {
                PixelFormat::Luminance | PixelFormat::LuminanceAlpha if k == 0 => {
                    crate::math::unorm8(comps[0])
                }
                _ => (comps[k] * 255.0).round() as u8,
            };
        }
        return;
    }
    for k in 0..n {
        put_component(&mut dst[k * es..(k + 1) * es], ty, comps[k], swap);
    }
}

fn pack_depth(dst: &mut [u8], ty: PixelType, z24: u32, swap: bool) {
    // FINDINGS §3.1: UINT = (z << 8) | (z >> 16); FLOAT = z / (2^24 − 1).
    let put = |dst: &mut [u8], b: &[u8]| put_bytes(dst, b, swap);
    match ty {
        PixelType::UnsignedInt => put(dst, &((z24 << 8) | (z24 >> 16)).to_ne_bytes()),
        PixelType::UnsignedShort => put(dst, &((z24 >> 8) as u16).to_ne_bytes()),
        PixelType::UnsignedByte => dst[0] = (z24 >> 16) as u8,
        _ => {
            let f = (z24 as f64 / 16_777_215.0) as f32;
            put_component(dst, ty, f, swap)
        }
    }
}

fn pack_index(dst: &mut [u8], ty: PixelType, s: u32, swap: bool) {
    let put = |dst: &mut [u8], b: &[u8]| put_bytes(dst, b, swap);
    match ty {
        PixelType::UnsignedByte | PixelType::Byte => dst[0] = s as u8,
        PixelType::UnsignedShort | PixelType::Short => put(dst, &(s as u16).to_ne_bytes()),
        PixelType::UnsignedInt | PixelType::Int => put(dst, &s.to_ne_bytes()),
        PixelType::Float => put(dst, &(s as f32).to_ne_bytes()),
        _ => {}
    }
}
