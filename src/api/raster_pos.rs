//! The current raster position (GL 1.5 §2.13): glRasterPos (a point
//! through transform, lighting, texture coordinate generation and the
//! view-volume clip test) and glWindowPos (GL 1.4, window coordinates
//! directly), and the raster state glBitmap and glDrawPixels read.

use crate::context::Context;
use crate::dlist::compile;
use crate::error::GlResult;
use crate::light::{Lighter, MaterialRun};
use crate::math::Mat4;
use crate::texture::MAX_UNITS;
use crate::tnl::Vertex;

/// The current raster position and its associated data (table 6.5).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RasterPos {
    /// Window x, y, z (z after the depth range) and the clip w.
    pub pos: [f32; 4],
    /// GL_CURRENT_RASTER_DISTANCE: the eye distance (or fog coordinate).
    pub distance: f32,
    /// Primary colour as computed (lit, or the current colour), clamped
    /// to [0, 1] (§2.14.6).
    pub color: [f32; 4],
    /// Secondary colour (lit specular under GL_SEPARATE_SPECULAR_COLOR).
    pub secondary: [f32; 4],
    pub index: f32,
    pub texcoord: [[f32; 4]; MAX_UNITS],
    /// GL_CURRENT_RASTER_POSITION_VALID.
    pub valid: bool,
}

impl Default for RasterPos {
    fn default() -> Self {
        RasterPos {
            pos: [0.0, 0.0, 0.0, 1.0],
            distance: 0.0,
            color: [1.0; 4],
            secondary: [0.0, 0.0, 0.0, 1.0],
            index: 1.0,
            texcoord: [[0.0, 0.0, 0.0, 1.0]; MAX_UNITS],
            valid: true,
        }
    }
}

impl Context {
    /// glRasterPos{234}{sifd}[v]: (x, y, z, w) in object coordinates is
    /// transformed like a vertex; a position outside the view volume makes
    /// the raster position invalid and leaves the rest of it unchanged
    /// (§2.13), and so does one outside an enabled user clip plane (§2.12).
    pub fn raster_pos(&mut self, x: f32, y: f32, z: f32, w: f32) -> GlResult {
        compile!(self, |c| c.raster_pos(x, y, z, w));
        self.outside_begin_end()?;
        let obj = [x, y, z, w];
        let t = &self.st.transform;
        let mv = *t.modelview.top();
        let mvp = crate::prim::mvp(t.projection.top(), &mv);
        let clip = mvp.transform(obj);
        let cw = clip[3];
        let eye = mv.transform(obj);
        let inside = (0..3).all(|k| -cw <= clip[k] && clip[k] <= cw);
        if !inside || !self.eye_point_inside_clip_planes(eye) {
            self.st.raster_pos.valid = false;
            return Ok(());
        }
        let v = &self.st.viewport;
        let (vx, vy, vw, vh) = (v.x as f32, v.y as f32, v.w as f32, v.h as f32);
        let (n, f) = (v.near as f32, v.far as f32);
        let oow = 1.0f32 / cw;
        let (nx, ny, nz) = (clip[0] * oow, clip[1] * oow, clip[2] * oow);
        let pos = [
            nx.mul_add(vw * 0.5, vx + vw * 0.5),
            ny.mul_add(vh * 0.5, vy + vh * 0.5),
            nz.mul_add((f - n) * 0.5, (f + n) * 0.5),
            cw,
        ];
        let cur = &self.st.current;
        let (color, secondary) = if self.st.light.enabled {
            let vert = Vertex {
                obj,
                color: cur.color,
                normal: cur.normal,
            };
            let lighter = Lighter::new(&self.st.light, &mv);
            let runs = [MaterialRun {
                start: 0,
                material: self.st.light.material,
            }];
            let (mut front, mut back) = (Vec::new(), Vec::new());
            lighter.shade(&[vert], &runs, &mut front, &mut back);
            let c = front[0];
            let sec = if self.st.light.separate_specular {
                [c[4], c[5], c[6], 1.0]
            } else {
                [0.0, 0.0, 0.0, 1.0]
            };
            ([c[0], c[1], c[2], c[3]], sec)
        } else {
            (cur.color, [0.0, 0.0, 0.0, 1.0])
        };
        // §2.13 generates the colours "just as is done for a vertex", and
        // §2.14.6 clamps a vertex's colours to [0, 1] after lighting,
        // whether lighting is enabled or not. (Mesa 22.3's glRasterPos
        // keeps the current colour unclamped when lighting is off: 1.5
        // reads back as 1.5 there, while its vertices feed back 1.)
        let color = color.map(|c| c.clamp(0.0, 1.0));
        let texcoord = self.raster_texcoords(obj, eye, &mv);
        // Mesa: the fog coordinate when it is the fog source, else the
        // Euclidean eye distance (measured: eye (3, 4, −12) → 13).
        let distance = if self.st.fog.coord_src {
            cur.fog_coord
        } else {
            (eye[0] * eye[0] + eye[1] * eye[1] + eye[2] * eye[2]).sqrt()
        };
        self.st.raster_pos = RasterPos {
            pos,
            distance,
            color,
            secondary,
            index: cur.index,
            texcoord,
            valid: true,
        };
        self.select_raster_pos_hit(pos[2]);
        Ok(())
    }

    /// The raster texture coordinates: the current ones, generated where
    /// texgen is on (§2.11.4), through each unit's texture matrix.
    fn raster_texcoords(&self, obj: [f32; 4], eye: [f32; 4], mv: &Mat4) -> [[f32; 4]; MAX_UNITS] {
        std::array::from_fn(|u| {
            let cur = self.st.current.texcoord[u];
            let g = &self.st.texture.units[u].gen;
            let mut t = cur;
            if g.any_enabled() {
                let n = crate::light::NormalXform::new(&self.st.light, mv)
                    .apply(self.st.current.normal);
                let mut out = [[0.0; 4]];
                g.generate(&[obj], &[eye], &[n], &[cur], &mut out);
                t = out[0];
            }
            let tm = self.st.transform.texture[u].top();
            if *tm == Mat4::IDENTITY {
                t
            } else {
                tm.transform(t)
            }
        })
    }

    /// glWindowPos{23}{sifd}[v] (GL 1.4 §2.13): window coordinates taken
    /// as they are, z mapped through the depth range after clamping to
    /// [0, 1]; always valid; the colours are the current ones clamped,
    /// the texture coordinates the current ones, the distance the fog
    /// coordinate when that is the fog source, else 0 (as Mesa).
    pub fn window_pos(&mut self, x: f32, y: f32, z: f32) -> GlResult {
        compile!(self, |c| c.window_pos(x, y, z));
        self.outside_begin_end()?;
        let v = &self.st.viewport;
        let (n, f) = (v.near as f32, v.far as f32);
        let zw = n + z.clamp(0.0, 1.0) * (f - n);
        let cur = &self.st.current;
        self.st.raster_pos = RasterPos {
            pos: [x, y, zw, 1.0],
            distance: if self.st.fog.coord_src {
                cur.fog_coord
            } else {
                0.0
            },
            color: cur.color.map(|c| c.clamp(0.0, 1.0)),
            secondary: [0.0, 0.0, 0.0, 1.0],
            index: cur.index,
            texcoord: cur.texcoord,
            valid: true,
        };
        let z = self.st.raster_pos.pos[2];
        self.select_raster_pos_hit(z);
        Ok(())
    }
}
