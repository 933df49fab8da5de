//! Pixel rectangles and bitmaps (GL 1.5 §3.6, §3.7, §4.3.1, §4.3.3):
//! glDrawPixels, glCopyPixels, glBitmap, glPixelZoom, and the colour
//! buffer selection of §4.2.1 (glDrawBuffer, glReadBuffer).
//!
//! The groups of a rectangle become fragments at the (zoomed) window
//! positions; each fragment takes the raster position's associated data
//! where the group has none (texture coordinates, fog distance, depth or
//! colour), is textured and fogged like a point's fragment
//! (`raster::textured`, `raster::fragment`), then goes through every
//! per-fragment operation with `FragState::apply`. Drawing is finished
//! first, so the fragments are applied in order on the calling thread.
//!
//! Measured against Mesa 22.3.6's OSMesa, which draws pixel rectangles as
//! textured quads: the raster position is rounded to whole pixels first
//! (as here); where a zoomed group boundary falls exactly on a pixel centre
//! Mesa's choice follows its texture-coordinate rounding (here: the spec's
//! half-open rule). Where Mesa departs from GL 1.5, softgl follows the
//! spec: Mesa fogs glDrawPixels fragments at distance 0 instead of the
//! raster distance, ignores INDEX_SHIFT/OFFSET for GL_COLOR_INDEX and
//! GL_STENCIL_INDEX glDrawPixels and the pixel transfer of depth and
//! stencil glCopyPixels, and looks MAP_COLOR tables up through a 256-entry
//! texture; textured glBitmap crashes it.

use crate::context::Context;
use crate::dlist::compile;
use crate::enums::{PixelFormat, PixelType};
use crate::error::{Error, GlResult};
use crate::framebuffer::unpack_rgba;
use crate::gl::*;
use crate::math::unorm24;
use crate::pixel::layout;
use crate::pixel::unpack;
use crate::pixel::ClientImage;
use crate::raster::fragment::FragState;
use crate::raster::setup::{slot, NV};

/// Pixel-rectangle state: glPixelZoom and the colour buffers selected.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PixelRect {
    /// GL_ZOOM_X, GL_ZOOM_Y.
    pub zoom: [f32; 2],
    /// GL_DRAW_BUFFER, GL_READ_BUFFER as set (every accepted name but
    /// GL_NONE selects the single colour buffer).
    pub draw_buffer: u32,
    pub read_buffer: u32,
}

impl Default for PixelRect {
    fn default() -> Self {
        PixelRect {
            zoom: [1.0, 1.0],
            draw_buffer: GL_FRONT,
            read_buffer: GL_FRONT,
        }
    }
}

/// The colour buffer names an OSMesa context accepts (measured on Mesa
/// 22.3.6: its one buffer is front-left and not double-buffered, and
/// GL_BACK, GL_BACK_LEFT and GL_FRONT_AND_BACK name it too). Right and
/// auxiliary buffers do not exist: GL_INVALID_OPERATION; anything else is
/// GL_INVALID_ENUM.
fn check_buffer(buf: u32) -> GlResult {
    match buf {
        GL_NONE | GL_FRONT_LEFT | GL_FRONT | GL_LEFT | GL_BACK | GL_BACK_LEFT
        | GL_FRONT_AND_BACK => Ok(()),
        GL_FRONT_RIGHT | GL_BACK_RIGHT | GL_RIGHT | GL_AUX0 | GL_AUX1 | GL_AUX2 | GL_AUX3 => {
            Err(Error::InvalidOperation)
        }
        _ => Err(Error::InvalidEnum),
    }
}

/// The groups of a pixel rectangle, rows bottom first.
enum Groups {
    /// Final RGBA colours (after pixel transfer).
    Color(Vec<[f32; 4]>),
    /// Depth values in [0, 1]; the colour is the raster colour.
    Depth(Vec<f32>),
    /// Stencil indices (after shift, offset and map), written directly.
    Stencil(Vec<u32>),
}

/// For each window column (or row) from `lo`, the group index covering
/// its pixel centre (§3.6.5 "Final Conversion" / §4.3.1: group n covers
/// the centres in [o + n·z, o + (n+1)·z), mirrored for z < 0), if any.
fn zoom_map(origin: f32, zoom: f32, n: usize, lo: i32, hi: i32) -> Vec<Option<usize>> {
    (lo..hi)
        .map(|p| {
            let g = ((p as f32 + 0.5 - origin) / zoom).floor();
            (g >= 0.0 && g < n as f32).then_some(g as usize)
        })
        .collect()
}

impl Context {
    /// glPixelZoom.
    pub fn pixel_zoom(&mut self, x: f32, y: f32) -> GlResult {
        compile!(self, |c| c.pixel_zoom(x, y));
        self.outside_begin_end()?;
        self.st.pixel_rect.zoom = [x, y];
        Ok(())
    }

    /// glDrawBuffer (§4.2.1); GL_NONE discards colour writes.
    pub fn draw_buffer(&mut self, buf: u32) -> GlResult {
        compile!(self, |c| c.draw_buffer(buf));
        self.outside_begin_end()?;
        check_buffer(buf)?;
        self.st.pixel_rect.draw_buffer = buf;
        Ok(())
    }

    /// glReadBuffer (§4.3.2); with GL_NONE, colour reads are
    /// GL_INVALID_OPERATION.
    pub fn read_buffer(&mut self, buf: u32) -> GlResult {
        compile!(self, |c| c.read_buffer(buf));
        self.outside_begin_end()?;
        check_buffer(buf)?;
        self.st.pixel_rect.read_buffer = buf;
        Ok(())
    }

    /// The fragment state for pixel-rectangle fragments: the current
    /// state with the enabled texture units textured (they sample at the
    /// raster texture coordinates).
    fn pixel_frag_state(&mut self) -> FragState {
        let saved = self.tex_capture;
        self.tex_capture = self.textured_units();
        let st = self.frag_state();
        self.tex_capture = saved;
        st
    }

    /// Bytes glDrawPixels reads from client memory for these arguments
    /// under the current unpack parameters (0 for invalid arguments).
    pub fn draw_pixels_size(&self, w: i32, h: i32, format: PixelFormat, ty: PixelType) -> usize {
        if w <= 0 || h <= 0 {
            return 0;
        }
        let img = ClientImage::new_2d(format, ty, w as usize, h as usize);
        layout::Layout::new(&self.st.unpack, &img).map_or(0, |l| l.size)
    }

    /// glDrawPixels (§3.6.4, §4.3.1): `data` holds the image under the
    /// unpack parameters (GL_INVALID_OPERATION if shorter). Colour
    /// indices go through INDEX_SHIFT/OFFSET and the I_TO_RGBA maps.
    pub fn draw_pixels(
        &mut self,
        w: i32,
        h: i32,
        format: PixelFormat,
        ty: PixelType,
        data: &[u8],
    ) -> GlResult {
        // §5.4: the image is taken as the unpack store of compile time reads it.
        compile!(self, [data = data.to_vec(), unpack = self.st.unpack], |c| c
            .with_unpack(unpack, |c| c.draw_pixels(w, h, format, ty, &data)));
        self.outside_begin_end()?;
        if w < 0 || h < 0 {
            return Err(Error::InvalidValue);
        }
        layout::validate(format, ty)?;
        match format {
            PixelFormat::StencilIndex if self.fb.stencil_bits == 0 => {
                return Err(Error::InvalidOperation)
            }
            PixelFormat::DepthComponent if self.fb.depth_bits == 0 => {
                return Err(Error::InvalidOperation)
            }
            _ => {}
        }
        if self.pixel_feedback(GL_DRAW_PIXEL_TOKEN) {
            return Ok(());
        }
        if w == 0 || h == 0 || !self.st.raster_pos.valid {
            return Ok(());
        }
        let img = ClientImage::new_2d(format, ty, w as usize, h as usize);
        let ps = self.st.unpack;
        let tr = &self.st.transfer;
        let groups = match format {
            PixelFormat::DepthComponent => {
                let mut z = Vec::new();
                unpack::unpack_depth(&ps, &img, data, &mut z)?;
                Groups::Depth(z.into_iter().map(|d| tr.depth(d).clamp(0.0, 1.0)).collect())
            }
            PixelFormat::StencilIndex => {
                let mut s = Vec::new();
                unpack::unpack_index(&ps, &img, data, &mut s)?;
                Groups::Stencil(s.into_iter().map(|i| tr.stencil(i)).collect())
            }
            PixelFormat::ColorIndex => {
                let mut s = Vec::new();
                unpack::unpack_index(&ps, &img, data, &mut s)?;
                Groups::Color(s.into_iter().map(|i| tr.index_to_rgba(i)).collect())
            }
            _ if tr.color_identity() => {
                let mut c = Vec::new();
                unpack::unpack_rgba8(&ps, &img, data, &mut c)?;
                Groups::Color(
                    c.into_iter()
                        .map(|p| p.map(|x| x as f32 * (1.0 / 255.0)))
                        .collect(),
                )
            }
            _ => {
                let mut c = Vec::new();
                unpack::unpack_rgba(&ps, &img, data, &mut c)?;
                Groups::Color(
                    c.into_iter()
                        .map(|p| tr.color(p).map(|x| x.clamp(0.0, 1.0)))
                        .collect(),
                )
            }
        };
        let rp = self.st.raster_pos.pos;
        // Mesa rounds the raster position to whole pixels first.
        let origin = [rp[0].round(), rp[1].round()];
        self.draw_groups(origin, w as usize, h as usize, &groups);
        Ok(())
    }

    /// glCopyPixels (§4.3.3): the rectangle at (x, y) of the read buffer
    /// (colour), the depth or the stencil buffer, through pixel transfer,
    /// drawn as glDrawPixels would draw it. The source is read whole
    /// before anything is drawn, so overlapping rectangles copy as if
    /// through a temporary image. Source pixels outside the framebuffer
    /// are skipped with their destination (as Mesa clips them).
    pub fn copy_pixels(&mut self, x: i32, y: i32, w: i32, h: i32, ty: u32) -> GlResult {
        compile!(self, |c| c.copy_pixels(x, y, w, h, ty));
        self.outside_begin_end()?;
        if w < 0 || h < 0 {
            return Err(Error::InvalidValue);
        }
        match ty {
            GL_COLOR if self.st.pixel_rect.read_buffer == GL_NONE => {
                return Err(Error::InvalidOperation)
            }
            GL_COLOR => {}
            GL_DEPTH if self.fb.depth_bits == 0 => return Err(Error::InvalidOperation),
            GL_STENCIL if self.fb.stencil_bits == 0 => return Err(Error::InvalidOperation),
            GL_DEPTH | GL_STENCIL => {}
            _ => return Err(Error::InvalidEnum),
        }
        if self.pixel_feedback(GL_COPY_PIXEL_TOKEN) {
            return Ok(());
        }
        if w == 0 || h == 0 || !self.st.raster_pos.valid {
            return Ok(());
        }
        let gx0 = x.max(0);
        let gx1 = x.saturating_add(w).min(self.fb.width);
        let gy0 = y.max(0);
        let gy1 = y.saturating_add(h).min(self.fb.height);
        if gx0 >= gx1 || gy0 >= gy1 {
            return Ok(());
        }
        self.flush_scene();
        let (vw, vh) = (gx1 - gx0, gy1 - gy0);
        let tr = self.st.transfer.clone();
        let groups = match ty {
            GL_COLOR => Groups::Color(self.gather(gx0, gy0, vw, vh, |t, i| {
                let f = unpack_rgba(t.color[i]).map(|x| x as f32 * (1.0 / 255.0));
                tr.color(f).map(|x| x.clamp(0.0, 1.0))
            })),
            GL_DEPTH => Groups::Depth(self.gather(gx0, gy0, vw, vh, |t, i| {
                tr.depth(t.depth[i] as f32 / 16_777_215.0).clamp(0.0, 1.0)
            })),
            _ => Groups::Stencil(
                self.gather(gx0, gy0, vw, vh, |t, i| tr.stencil(t.stencil[i] as u32)),
            ),
        };
        let rp = self.st.raster_pos.pos;
        let [zx, zy] = self.st.pixel_rect.zoom;
        let origin = [
            rp[0].round() + (gx0 - x) as f32 * zx,
            rp[1].round() + (gy0 - y) as f32 * zy,
        ];
        self.draw_groups(origin, vw as usize, vh as usize, &groups);
        Ok(())
    }

    /// glBitmap (§3.7): each set bit of the `w × h` bitmap (unpacked as a
    /// GL_COLOR_INDEX/GL_BITMAP image; `None` draws nothing) becomes a
    /// fragment with the raster position's data, the lower-left corner at
    /// (⌊xr − xorig⌋, ⌊yr − yorig⌋), zoom ignored; then the raster position
    /// advances by (xmove, ymove). With an invalid raster position nothing
    /// happens.
    #[allow(clippy::too_many_arguments)]
    pub fn bitmap(
        &mut self,
        w: i32,
        h: i32,
        xorig: f32,
        yorig: f32,
        xmove: f32,
        ymove: f32,
        data: Option<&[u8]>,
    ) -> GlResult {
        compile!(
            self,
            [data = data.map(<[u8]>::to_vec), unpack = self.st.unpack],
            |c| c.with_unpack(unpack, |c| c.bitmap(
                w,
                h,
                xorig,
                yorig,
                xmove,
                ymove,
                data.as_deref()
            ))
        );
        self.outside_begin_end()?;
        if w < 0 || h < 0 {
            return Err(Error::InvalidValue);
        }
        if !self.st.raster_pos.valid {
            return Ok(());
        }
        let fed_back = self.pixel_feedback(GL_BITMAP_TOKEN);
        if let (Some(data), true, false) = (data, w > 0 && h > 0, fed_back) {
            let img = ClientImage::new_2d(
                PixelFormat::ColorIndex,
                PixelType::Bitmap,
                w as usize,
                h as usize,
            );
            let mut bits = Vec::new();
            unpack::unpack_index(&self.st.unpack, &img, data, &mut bits)?;
            let rp = self.st.raster_pos.pos;
            let x0 = (rp[0] - xorig).floor();
            let y0 = (rp[1] - yorig).floor();
            self.draw_bitmap(x0, y0, w as usize, h as usize, &bits);
        }
        let p = &mut self.st.raster_pos.pos;
        p[0] += xmove;
        p[1] += ymove;
        Ok(())
    }

    /// Selection and feedback of a pixel command (§5.2, §5.3): with a valid
    /// raster position, feedback records `token` and the raster position
    /// as a vertex; in either mode nothing is drawn (true).
    fn pixel_feedback(&mut self, token: u32) -> bool {
        let rp = self.st.raster_pos;
        rp.valid && self.feedback_raster_item(token, rp.pos, rp.color, rp.texcoord[0])
    }

    /// Fragments with the raster colour at the set bits.
    fn draw_bitmap(&mut self, x0: f32, y0: f32, w: usize, h: usize, bits: &[u32]) {
        let st = self.pixel_frag_state();
        let c = self.st.raster_pos.color.map(|x| x.clamp(0.0, 1.0));
        let rgba = self.shade_pixel(&st, c);
        let z = unorm24(self.st.raster_pos.pos[2]);
        self.flush_scene();
        let (x0, y0) = (x0 as i32, y0 as i32);
        self.for_each_covered(
            &st,
            (
                x0,
                y0,
                x0.saturating_add(w as i32),
                y0.saturating_add(h as i32),
            ),
            |x, y| {
                let g = (y - y0) as usize * w + (x - x0) as usize;
                (bits[g] != 0).then_some((rgba, z))
            },
        );
    }

    /// A pixel-rectangle fragment's colour: `c` textured at the raster
    /// texture coordinates, the colour sum with the raster secondary
    /// colour, fog at the raster distance.
    fn shade_pixel(&self, st: &FragState, c: [f32; 4]) -> [u8; 4] {
        let rp = &self.st.raster_pos;
        let mut a = [0.0f32; NV];
        a[slot::COLOR..slot::COLOR + 4].copy_from_slice(&c);
        for k in 0..3 {
            a[slot::SECONDARY + k] = rp.secondary[k].clamp(0.0, 1.0);
        }
        a[slot::FOG] = rp.distance;
        for (u, t) in rp
            .texcoord
            .iter()
            .enumerate()
            .take(crate::raster::setup::TEX_UNITS)
        {
            a[slot::TEX + 4 * u..slot::TEX + 4 * u + 4].copy_from_slice(t);
        }
        match crate::raster::textured::TexShader::new(st, false) {
            Some(sh) => sh.shade_attrs(&a, &a),
            None => st.shade_color(|k| a[k], a[slot::FOG]),
        }
    }

    /// Draws `w × h` groups with the lower-left group's corner at `origin`
    /// (window coordinates) under the pixel zoom.
    fn draw_groups(&mut self, origin: [f32; 2], w: usize, h: usize, groups: &Groups) {
        let st = self.pixel_frag_state();
        let [zx, zy] = self.st.pixel_rect.zoom;
        if zx == 0.0 || zy == 0.0 {
            return;
        }
        let ends = |o: f32, z: f32, n: usize| {
            let e = o + z * n as f32;
            let (a, b) = (o.min(e), o.max(e));
            (a.floor() as i32 - 1, b.ceil() as i32 + 1)
        };
        let (xa, xb) = ends(origin[0], zx, w);
        let (ya, yb) = ends(origin[1], zy, h);
        let r = self.draw_rect(false);
        let fb_h = self.fb.height;
        // Clip to the drawable rectangle (GL window coordinates).
        let (xa, xb) = (xa.max(r.x0), xb.min(r.x1));
        let (ya, yb) = (ya.max(fb_h - r.y1), yb.min(fb_h - r.y0));
        if xa >= xb || ya >= yb {
            return;
        }
        let cols = zoom_map(origin[0], zx, w, xa, xb);
        let rows = zoom_map(origin[1], zy, h, ya, yb);
        let group = |x: i32, y: i32| -> Option<usize> {
            let c = cols[(x - xa) as usize]?;
            let r = rows[(y - ya) as usize]?;
            Some(r * w + c)
        };
        let rz = unorm24(self.st.raster_pos.pos[2].clamp(0.0, 1.0));
        match groups {
            Groups::Color(c) => {
                let shaded: Vec<[u8; 4]> = c.iter().map(|&c| self.shade_pixel(&st, c)).collect();
                self.flush_scene();
                self.for_each_covered(&st, (xa, ya, xb, yb), |x, y| {
                    group(x, y).map(|g| (shaded[g], rz))
                });
            }
            Groups::Depth(z) => {
                let c = self.st.raster_pos.color.map(|x| x.clamp(0.0, 1.0));
                let rgba = self.shade_pixel(&st, c);
                let z: Vec<u32> = z.iter().map(|&d| unorm24(d)).collect();
                self.flush_scene();
                self.for_each_covered(&st, (xa, ya, xb, yb), |x, y| {
                    group(x, y).map(|g| (rgba, z[g]))
                });
            }
            Groups::Stencil(s) => {
                // §4.3.1: stencil indices are written directly, subject to
                // the scissor test and the stencil write mask only.
                let wm = self.st.stencil.write_mask as u8;
                self.flush_scene();
                self.fb
                    .for_each_span(xa, fb_h - yb, xb - xa, yb - ya, |tile, row, sx, n, i| {
                        let y = fb_h - 1 - row;
                        for k in 0..n {
                            if let Some(g) = group(sx + k, y) {
                                let p = &mut tile.stencil[i + k as usize];
                                *p = (s[g] as u8 & wm) | (*p & !wm);
                            }
                        }
                    });
            }
        }
    }

    /// Applies the per-fragment operations to a fragment at each window
    /// pixel of [x0, x1) × [y0, y1) (inside the drawable rectangle) for
    /// which `frag(x, y)` gives a colour and depth. Drawing must be
    /// finished.
    fn for_each_covered(
        &self,
        st: &FragState,
        (x0, y0, x1, y1): (i32, i32, i32, i32),
        frag: impl Fn(i32, i32) -> Option<([u8; 4], u32)>,
    ) {
        let r = self.draw_rect(false);
        let fb_h = self.fb.height;
        let (x0, x1) = (x0.max(r.x0), x1.min(r.x1));
        let (y0, y1) = (y0.max(fb_h - r.y1), y1.min(fb_h - r.y0));
        if x0 >= x1 || y0 >= y1 {
            return;
        }
        self.fb
            .for_each_span(x0, fb_h - y1, x1 - x0, y1 - y0, |tile, row, sx, n, i| {
                let y = fb_h - 1 - row;
                let crate::framebuffer::Tile {
                    color,
                    depth,
                    stencil,
                    ..
                } = tile;
                for k in 0..n {
                    if let Some((rgba, z)) = frag(sx + k, y) {
                        st.apply(color, depth, stencil, i + k as usize, z, rgba);
                    }
                }
            });
    }
}

/// The colour of an index group in RGBA mode (§3.6.5 "Color Index
/// Lookup"), for glDrawPixels of GL_COLOR_INDEX.
impl crate::pixel::transfer::PixelTransfer {
    pub fn index_to_rgba(&self, i: u32) -> [f32; 4] {
        let v = self.shift_offset(i);
        std::array::from_fn(|k| {
            let m = &self.maps[2 + k];
            m[(v as usize) & (m.len() - 1)].clamp(0.0, 1.0)
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn zoom_maps_cover_the_spec_rectangles() {
        // Zoom 2.2 from x = 10: groups 0, 1, 2 cover centres in
        // [10, 12.2), [12.2, 14.4), [14.4, 16.6).
        let m = zoom_map(10.0, 2.2, 3, 9, 18);
        let want = [
            None,
            Some(0),
            Some(0),
            Some(1),
            Some(1),
            Some(2),
            Some(2),
            Some(2),
            None,
        ];
        assert_eq!(m, want);
        // Zoom −1.4 from x = 21: group 0 covers (19.6, 21], group 1
        // (18.2, 19.6].
        let m = zoom_map(21.0, -1.4, 2, 17, 22);
        assert_eq!(m, [None, Some(1), Some(1), Some(0), None]);
    }

    #[test]
    fn buffer_names() {
        assert_eq!(check_buffer(GL_BACK), Ok(()));
        assert_eq!(check_buffer(GL_FRONT_RIGHT), Err(Error::InvalidOperation));
        assert_eq!(check_buffer(GL_AUX0), Err(Error::InvalidOperation));
        assert_eq!(check_buffer(GL_TEXTURE_2D), Err(Error::InvalidEnum));
    }
}
