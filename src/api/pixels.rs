//! Pixel storage and readback (GL 1.5 §3.6.1, §4.3.2): glPixelStore,
//! glReadPixels (placement and conversions in `crate::pixel`), and the
//! copies between the framebuffer and an OSMesa caller's buffer or an
//! `image::RgbaImage`.

use crate::context::Context;
use crate::dlist::compile;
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

/// The channel type of an OSMesa colour buffer (OSMesaMakeCurrent's
/// `type`): GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT (0..65535) or GL_FLOAT
/// (0..1) per channel, in native byte order. softgl renders 8 bits per
/// channel whatever the buffer holds (GL_RED_BITS says 8): the wider
/// buffers receive the 8-bit values exactly widened (v·257, v/255).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BufferChannel {
    U8,
    U16,
    F32,
}

impl BufferChannel {
    /// Bytes of one channel.
    pub fn bytes(self) -> usize {
        match self {
            BufferChannel::U8 => 1,
            BufferChannel::U16 => 2,
            BufferChannel::F32 => 4,
        }
    }

    /// The 8-bit channel value `v` in this type, native byte order.
    fn widen(self, v: u8, out: &mut [u8]) {
        match self {
            BufferChannel::U8 => out[0] = v,
            BufferChannel::U16 => out.copy_from_slice(&(u16::from(v) * 257).to_ne_bytes()),
            BufferChannel::F32 => out.copy_from_slice(&(f32::from(v) / 255.0).to_ne_bytes()),
        }
    }

    /// The channel at `p` to 8 bits, rounded to nearest (floats clamped).
    fn narrow(self, p: &[u8]) -> u8 {
        match self {
            BufferChannel::U8 => p[0],
            BufferChannel::U16 => {
                let v = u32::from(u16::from_ne_bytes([p[0], p[1]]));
                ((v * 255 + 32767) / 65535) as u8
            }
            BufferChannel::F32 => crate::math::unorm8(f32::from_ne_bytes([p[0], p[1], p[2], p[3]])),
        }
    }
}

impl Context {
    /// [`Context::copy_color_out`] into a buffer of `ch` channels: rows of
    /// `row_pixels` pixels of `fmt`'s channel order, each channel `ch`.
    /// `fmt` must have 8-bit channels (not [`BufferFormat::Rgb565`], which
    /// is only written as U8 words here).
    pub fn copy_color_out_channels(
        &mut self,
        dst: &mut [u8],
        fmt: BufferFormat,
        ch: BufferChannel,
        row_pixels: usize,
        y_up: bool,
    ) {
        if ch == BufferChannel::U8 || fmt == BufferFormat::Rgb565 {
            return self.copy_color_out(dst, fmt, row_pixels, y_up);
        }
        let n = dst.len() / ch.bytes();
        let mut narrow = vec![0u8; n];
        self.copy_color_out(&mut narrow, fmt, row_pixels, y_up);
        for (v, out) in narrow.iter().zip(dst.chunks_exact_mut(ch.bytes())) {
            ch.widen(*v, out);
        }
    }

    /// [`Context::copy_color_in`] from a buffer of `ch` channels (the
    /// inverse of [`Context::copy_color_out_channels`]).
    pub fn copy_color_in_channels(
        &mut self,
        src: &[u8],
        fmt: BufferFormat,
        ch: BufferChannel,
        row_pixels: usize,
        y_up: bool,
    ) {
        if ch == BufferChannel::U8 || fmt == BufferFormat::Rgb565 {
            return self.copy_color_in(src, fmt, row_pixels, y_up);
        }
        let narrow: Vec<u8> = src.chunks_exact(ch.bytes()).map(|p| ch.narrow(p)).collect();
        self.copy_color_in(&narrow, fmt, row_pixels, y_up);
    }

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
        let color = !matches!(
            format,
            PixelFormat::StencilIndex | PixelFormat::DepthComponent
        );
        if color && self.st.pixel_rect.read_buffer == GL_NONE {
            // glReadBuffer(GL_NONE): no colour buffer to read (as Mesa).
            return Err(Error::InvalidOperation);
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
    /// Pixels outside the framebuffer leave `out` untouched. The
    /// conversions are `pixel::pack`'s, Mesa's (L = R + G + B).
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
            // Pixel transfer (§4.3.2 applies §3.6.5) only when it is not
            // the identity: the 8-bit paths are Mesa's exact conversions.
            PixelFormat::DepthComponent if !self.st.transfer.depth_identity() => {
                let tr = &self.st.transfer;
                let z = self.gather(vx, vy, vw, vh, |t, i| {
                    tr.depth(t.depth[i] as f32 / 16_777_215.0).clamp(0.0, 1.0)
                });
                pack::pack_depth(&ps, &vis, &z, out)
            }
            PixelFormat::DepthComponent => {
                let z = self.gather(vx, vy, vw, vh, |t, i| t.depth[i]);
                pack::pack_depth24(&ps, &vis, &z, out)
            }
            PixelFormat::StencilIndex => {
                let tr = &self.st.transfer;
                let s = self.gather(vx, vy, vw, vh, |t, i| tr.stencil(t.stencil[i] as u32));
                pack::pack_index(&ps, &vis, &s, out)
            }
            _ if !self.st.transfer.color_identity() => {
                let tr = &self.st.transfer;
                let c = self.gather(vx, vy, vw, vh, |t, i| {
                    let f = unpack_rgba(t.color[i]).map(|x| x as f32 * (1.0 / 255.0));
                    tr.color(f).map(|x| x.clamp(0.0, 1.0))
                });
                pack::pack_rgba(&ps, &vis, &c, Luminance::Sum, out)
            }
            _ => {
                let c = self.gather(vx, vy, vw, vh, |t, i| unpack_rgba(t.color[i]));
                pack::pack_rgba8(&ps, &vis, &c, Luminance::Sum, out)
            }
        }
    }

    /// One value per pixel of the GL window rectangle (x, y, w, h), which
    /// lies inside the framebuffer: rows bottom first, as client images.
    pub(crate) fn gather<T: Copy + Default>(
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
        use crate::raster::copy_out::{pack_span, OutBuffer, OutLayout};
        let (w, h) = (self.fb.width, self.fb.height);
        let layout = OutLayout {
            fmt,
            row_pixels,
            y_up,
            height: h,
        };
        if row_pixels >= w as usize {
            // The usual case: the workers write each tile as it is done.
            let out = OutBuffer::new(dst, layout);
            self.pool.finish_into(&mut self.scene, &self.fb, out);
            return;
        }
        // Rows shorter than the image overlap: written in order, here.
        self.flush_scene();
        let bpp = fmt.bytes_per_pixel();
        self.fb.for_each_span(0, 0, w, h, |tile, row, sx, n, i| {
            let o = layout.offset(sx, row);
            if o + n as usize * bpp > dst.len() {
                return;
            }
            let d = &mut dst[o..o + n as usize * bpp];
            pack_span(fmt, &tile.color[i..i + n as usize], d);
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

impl Context {
    /// glPixelTransfer{if} (GL 1.5 §3.6.5).
    pub fn pixel_transfer(&mut self, pname: u32, value: f32) -> GlResult {
        compile!(self, |c| c.pixel_transfer(pname, value));
        self.outside_begin_end()?;
        self.st.transfer.set(pname, value)
    }

    /// glPixelMap{fv,uiv,usv} with values already as floats (colour maps'
    /// integer forms normalized by the caller).
    pub fn pixel_map(&mut self, map: u32, values: &[f32]) -> GlResult {
        compile!(self, [values = values.to_vec()], |c| c
            .pixel_map(map, &values));
        self.outside_begin_end()?;
        self.st.transfer.set_map(map, values)
    }

    /// glGetPixelMap*: the entries of `map`.
    pub fn get_pixel_map(&self, map: u32) -> GlResult<Vec<f32>> {
        self.outside_begin_end()?;
        let i = crate::pixel::transfer::map_index(map)?;
        Ok(self.st.transfer.maps[i].clone())
    }
}
