//! Polygon rasterization state (GL 1.5 §3.5) and user clip planes (§2.12):
//! glPolygonMode, glPolygonStipple, glGetPolygonStipple, glClipPlane,
//! glGetClipPlane. glEdgeFlag is in `begin_end` (legal inside glBegin).

use crate::clip_planes::MAX_CLIP_PLANES;
use crate::context::Context;
use crate::dlist::compile;
use crate::enums::{Face, PixelFormat, PixelType, PolygonMode};
use crate::error::{Error, GlResult};
use crate::gl::GL_CLIP_PLANE0;
use crate::pixel::layout::Layout;
use crate::pixel::{pack, unpack, ClientImage};

/// The stipple pattern as a client image: a 32×32 GL_BITMAP of colour
/// indices (§3.5.2 unpacks it like glBitmap's image).
fn stipple_image() -> ClientImage {
    ClientImage::new_2d(PixelFormat::ColorIndex, PixelType::Bitmap, 32, 32)
}

/// The plane index of GL_CLIP_PLANEi; GL_INVALID_ENUM beyond the maximum.
fn plane_index(plane: u32) -> GlResult<usize> {
    plane
        .checked_sub(GL_CLIP_PLANE0)
        .map(|i| i as usize)
        .filter(|&i| i < MAX_CLIP_PLANES)
        .ok_or(Error::InvalidEnum)
}

impl Context {
    /// glPolygonMode (§3.5.4): how front, back or both faces rasterize.
    pub fn polygon_mode(&mut self, face: Face, mode: PolygonMode) -> GlResult {
        compile!(self, |c| c.polygon_mode(face, mode));
        self.outside_begin_end()?;
        let m = &mut self.st.polygon.mode;
        match face {
            Face::Front => m[0] = mode,
            Face::Back => m[1] = mode,
            Face::FrontAndBack => *m = [mode; 2],
        }
        Ok(())
    }

    /// Bytes of client memory the stipple pattern spans under the unpack
    /// (`pack == false`) or pack parameters: what glPolygonStipple reads
    /// and glGetPolygonStipple writes.
    pub fn polygon_stipple_bytes(&self, pack: bool) -> usize {
        let ps = if pack { &self.st.pack } else { &self.st.unpack };
        Layout::new(ps, &stipple_image()).map_or(0, |l| l.size)
    }

    /// glPolygonStipple (§3.5.2): `pattern` is the 32×32 bitmap as the
    /// unpack parameters place it (SKIP_*, ROW_LENGTH, ALIGNMENT,
    /// LSB_FIRST). A buffer shorter than that is GL_INVALID_OPERATION.
    pub fn polygon_stipple(&mut self, pattern: &[u8]) -> GlResult {
        // A list keeps the pattern as the unpack state of compile time read
        // it (§5.4); a short buffer's error comes when the list runs.
        compile!(self, [rows = self.unpack_polygon_stipple(pattern)], |c| c
            .polygon_stipple_rows(rows?));
        self.outside_begin_end()?;
        let rows = self.unpack_polygon_stipple(pattern)?;
        self.polygon_stipple_rows(rows)
    }

    /// The pattern of glPolygonStipple unpacked under the current unpack
    /// parameters: row y (0 = bottom), bit x = column x. A display list
    /// unpacks when it compiles the command (§5.4) and replays
    /// [`Context::polygon_stipple_rows`].
    pub fn unpack_polygon_stipple(&self, pattern: &[u8]) -> GlResult<[u32; 32]> {
        let mut bits = Vec::with_capacity(1024);
        unpack::unpack_index(&self.st.unpack, &stipple_image(), pattern, &mut bits)?;
        let mut s = crate::raster::stipple::Stipple::default();
        s.set_bits(&bits);
        Ok(s.rows)
    }

    /// glPolygonStipple with the pattern already unpacked (see
    /// [`Context::unpack_polygon_stipple`]).
    pub fn polygon_stipple_rows(&mut self, rows: [u32; 32]) -> GlResult {
        self.outside_begin_end()?;
        self.st.polygon.stipple.rows = rows;
        Ok(())
    }

    /// glGetPolygonStipple (§6.1.6): the pattern into `out` under the pack
    /// parameters; GL_INVALID_OPERATION if `out` is too short.
    pub fn get_polygon_stipple(&self, out: &mut [u8]) -> GlResult {
        self.outside_begin_end()?;
        let bits = self.st.polygon.stipple.bits();
        pack::pack_index(&self.st.pack, &stipple_image(), &bits, out)
    }

    /// glClipPlane (§2.12): GL_CLIP_PLANEi's equation, given in object
    /// coordinates and stored in eye coordinates (times the inverse of the
    /// current modelview).
    pub fn clip_plane(&mut self, plane: u32, equation: [f64; 4]) -> GlResult {
        compile!(self, |c| c.clip_plane(plane, equation));
        self.outside_begin_end()?;
        let i = plane_index(plane)?;
        let mv = *self.st.transform.modelview.top();
        self.st.transform.clip.set(i, equation, &mv);
        Ok(())
    }

    /// glGetClipPlane: the eye-space equation of GL_CLIP_PLANEi.
    pub fn get_clip_plane(&self, plane: u32) -> GlResult<[f64; 4]> {
        self.outside_begin_end()?;
        let i = plane_index(plane)?;
        Ok(self.st.transform.clip.eye[i].map(|c| c as f64))
    }

    /// Whether eye-space point `eye` is inside every enabled user clip
    /// plane (for the current raster position, §2.13).
    pub fn eye_point_inside_clip_planes(&self, eye: [f32; 4]) -> bool {
        self.st.transform.clip.eye_inside(eye)
    }
}
