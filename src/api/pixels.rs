//! Pixel storage and readback (GL 1.5 §3.6.1, §4.3.2): glPixelStore,
//! glReadPixels, and the copies between the framebuffer and an OSMesa
//! caller's buffer or an `image::RgbaImage`.

use crate::context::Context;
use crate::enums::{PixelFormat, PixelType};
use crate::error::{Error, GlResult};
use crate::framebuffer::{unpack_rgba, Tile};
use crate::gl::*;
use crate::pixel::layout::{self, Layout};
use crate::pixel::pack::{self, Luminance};
use crate::pixel::ClientImage;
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
        let img = ClientImage::new_2d(format, ty, w as usize, h as usize);
        Layout::new(&self.st.pack, &img).map_or(0, |l| l.size)
    }

    fn check_read(&self, w: i32, h: i32, format: PixelFormat, ty: PixelType) -> GlResult {
        self.outside_begin_end()?;
        if w < 0 || h < 0 {
            return Err(Error::InvalidValue);
        }
        layout::validate(format, ty)?;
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
        let img = ClientImage::new_2d(format, ty, w as usize, h as usize);
        Layout::new(&self.st.pack, &img)?.check_len(out.len())?;
        self.flush_scene();
        // Visible part of the rectangle, GL window coordinates.
        let gx0 = x.max(0);
        let gx1 = x.saturating_add(w).min(self.fb.width);
        let gy0 = y.max(0);
        let gy1 = y.saturating_add(h).min(self.fb.height);
        if gx0 >= gx1 || gy0 >= gy1 {
            return Ok(());
        }
        // Pack just the visible groups, as a sub-image of the client's.
        let ps = visible_store(&self.st.pack, w, gx0 - x, gy0 - y);
        let vis = ClientImage::new_2d(format, ty, (gx1 - gx0) as usize, (gy1 - gy0) as usize);
        let (vx, vy, vw, vh) = (gx0, gy0, gx1 - gx0, gy1 - gy0);
        match format {
            PixelFormat::DepthComponent => {
                let z = self.gather(vx, vy, vw, vh, |t, i| t.depth[i]);
                if legacy_differs(format, ty) {
                    legacy::pack(&ps, &vis, legacy::Src::Depth(&z), out)
                } else {
                    pack::pack_depth24(&ps, &vis, &z, out)
                }
            }
            PixelFormat::StencilIndex => {
                let s = self.gather(vx, vy, vw, vh, |t, i| t.stencil[i] as u32);
                if legacy_differs(format, ty) {
                    legacy::pack(&ps, &vis, legacy::Src::Index(&s), out)
                } else {
                    pack::pack_index(&ps, &vis, &s, out)
                }
            }
            _ => {
                let c = self.gather(vx, vy, vw, vh, |t, i| unpack_rgba(t.color[i]));
                if legacy_differs(format, ty) {
                    legacy::pack(&ps, &vis, legacy::Src::Color(&c), out)
                } else {
                    pack::pack_rgba8(&ps, &vis, &c, Luminance::Sum, out)
                }
            }
        }
    }

    /// One value per pixel of the GL window rectangle (x, y, w, h), which
    /// lies inside the framebuffer: rows bottom first, as client images.
    fn gather<T: Copy + Default>(
        &self,
        x: i32,
        y: i32,
        w: i32,
        h: i32,
        get: impl Fn(&Tile, usize) -> T,
    ) -> Vec<T> {
        let fb_h = self.fb.height;
        let mut v = vec![T::default(); (w * h) as usize];
        // GL rows y..y+h are raster rows fb_h-y-h .. fb_h-y-1.
        self.fb
            .for_each_span(x, fb_h - y - h, w, h, |tile, row, sx, n, i| {
                let o = ((fb_h - 1 - row - y) * w + (sx - x)) as usize;
                for k in 0..n as usize {
                    v[o + k] = get(tile, i + k);
                }
            });
        v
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

/// The pack parameters that place the visible (dx, dy)-offset part of a
/// `w`-wide glReadPixels rectangle where the whole rectangle would put it.
fn visible_store(ps: &PixelStore, w: i32, dx: i32, dy: i32) -> PixelStore {
    PixelStore {
        row_length: if ps.row_length > 0 { ps.row_length } else { w },
        skip_pixels: ps.skip_pixels.saturating_add(dx),
        skip_rows: ps.skip_rows.saturating_add(dy),
        ..*ps
    }
}

/// Format/type pairs whose glReadPixels output softgl keeps from before
/// `crate::pixel` existed, although Mesa gives other values (measured by
/// harness/c-tests/probes/pixel_pack.c, sections J, K2, G2): colour as
/// FLOAT (k/255 where Mesa has k·(1/255)), UNSIGNED_INT, BYTE, SHORT, INT
/// and the 10-bit packed types; depth as UNSIGNED_BYTE and UNSIGNED_SHORT;
/// stencil as BYTE (unmasked). Every other pair goes through
/// `pixel::pack`, whose output for them is the old one.
fn legacy_differs(format: PixelFormat, ty: PixelType) -> bool {
    use PixelType as T;
    match format {
        PixelFormat::DepthComponent => matches!(ty, T::UnsignedByte | T::UnsignedShort),
        PixelFormat::StencilIndex => ty == T::Byte,
        _ => matches!(
            ty,
            T::Float
                | T::UnsignedInt
                | T::Byte
                | T::Short
                | T::Int
                | T::UnsignedInt1010102
                | T::UnsignedInt2101010Rev
        ),
    }
}

/// The conversions glReadPixels used before `crate::pixel`, unchanged
/// (GL 1.5 table 4.6 literally, f = k/255): used for the pairs of
/// [`legacy_differs`], and in the tests as the oracle that the other pairs
/// did not change.
mod legacy {
    use super::*;

    pub enum Src<'a> {
        Color(&'a [[u8; 4]]),
        Depth(&'a [u32]),
        Index(&'a [u32]),
    }

    pub fn pack(ps: &PixelStore, img: &ClientImage, src: Src, out: &mut [u8]) -> GlResult {
        let lay = Layout::new(ps, img)?;
        lay.check_len(out.len())?;
        let swap = lay.swap;
        let w = lay.width;
        lay.for_each_row_mut(out, |r, row| {
            for (k, dst) in row.chunks_exact_mut(lay.group).enumerate() {
                let g = r * w + k;
                match &src {
                    Src::Color(c) => pack_color(dst, img.format, img.ty, c[g], swap),
                    Src::Depth(z) => pack_depth(dst, img.ty, z[g], swap),
                    Src::Index(s) => pack_index(dst, img.ty, s[g], swap),
                }
            }
        });
        Ok(())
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
}

#[cfg(test)]
mod tests {
    use super::*;

    const FORMATS: [PixelFormat; 12] = [
        PixelFormat::StencilIndex,
        PixelFormat::DepthComponent,
        PixelFormat::Red,
        PixelFormat::Green,
        PixelFormat::Blue,
        PixelFormat::Alpha,
        PixelFormat::Rgb,
        PixelFormat::Rgba,
        PixelFormat::Bgr,
        PixelFormat::Bgra,
        PixelFormat::Luminance,
        PixelFormat::LuminanceAlpha,
    ];

    fn types() -> Vec<PixelType> {
        (0..0x9000u32)
            .filter_map(|v| PixelType::try_from(v).ok())
            .filter(|&t| t != PixelType::Bitmap)
            .collect()
    }

    /// xorshift bytes.
    fn noise(n: usize) -> Vec<u8> {
        let mut s = 0x2545_f491u32;
        (0..n)
            .map(|_| {
                s ^= s << 13;
                s ^= s >> 17;
                s ^= s << 5;
                (s >> 8) as u8
            })
            .collect()
    }

    #[test]
    fn pixel_pack_reproduces_the_old_readback_where_it_is_used() {
        // Every pair glReadPixels sends through `pixel::pack` gives the bytes
        // the old conversions gave: every byte value in every channel, 4096
        // random pixels (luminance sums), depths and stencil values.
        let mut colors: Vec<[u8; 4]> = (0..=255u8)
            .map(|i| [i, i.wrapping_mul(7), i.wrapping_mul(13), 255 - i])
            .collect();
        colors.extend(
            noise(4 * 4096)
                .chunks_exact(4)
                .map(|c| [c[0], c[1], c[2], c[3]]),
        );
        let n = colors.len();
        let depths: Vec<u32> = noise(4 * n)
            .chunks_exact(4)
            .map(|c| u32::from_le_bytes([c[0], c[1], c[2], 0]))
            .chain([0, 0xff_ffff, 0x80_0000, 0x40_0000])
            .take(n)
            .collect();
        let stencil: Vec<u32> = (0..n as u32).map(|i| i & 0xff).collect();
        let mut checked = 0;
        for swap in [false, true] {
            let ps = PixelStore {
                swap_bytes: swap,
                alignment: 1,
                ..PixelStore::default()
            };
            for f in FORMATS {
                for t in types() {
                    if layout::validate(f, t).is_err() || legacy_differs(f, t) {
                        continue;
                    }
                    let img = ClientImage::new_2d(f, t, n, 1);
                    let size = Layout::new(&ps, &img).unwrap().size;
                    let (mut new, mut old) = (vec![0u8; size], vec![0u8; size]);
                    let (a, b) = match f {
                        PixelFormat::DepthComponent => (
                            pack::pack_depth24(&ps, &img, &depths, &mut new),
                            legacy::pack(&ps, &img, legacy::Src::Depth(&depths), &mut old),
                        ),
                        PixelFormat::StencilIndex => (
                            pack::pack_index(&ps, &img, &stencil, &mut new),
                            legacy::pack(&ps, &img, legacy::Src::Index(&stencil), &mut old),
                        ),
                        _ => (
                            pack::pack_rgba8(&ps, &img, &colors, Luminance::Sum, &mut new),
                            legacy::pack(&ps, &img, legacy::Src::Color(&colors), &mut old),
                        ),
                    };
                    a.unwrap();
                    b.unwrap();
                    assert!(new == old, "{f:?} {t:?} swap {swap}");
                    checked += 1;
                }
            }
        }
        // Colour: UB, US in 10 formats, 4 + 6·2 packed pairs; depth 5 types;
        // stencil 6 types; with and without swapping.
        assert_eq!(checked, 2 * (20 + 16 + 5 + 6));
    }
}
