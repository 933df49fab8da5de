//! Immediate mode (GL 1.5 §2.6–2.7): glBegin/glEnd, glVertex, the current
//! colour, normal and texture coordinates, glRect.

use crate::context::{Context, CHUNK_VERTS};
use crate::dlist::{compile, Item};
use crate::enums::Primitive;
use crate::error::{Error, GlResult};
use crate::tnl::Vertex;

impl Context {
    /// glBegin. GL_INVALID_OPERATION when a glBegin is already open.
    pub fn begin(&mut self, mode: Primitive) -> GlResult {
        compile!(self, |c| c.begin(mode));
        if self.begin.is_some() {
            return Err(Error::InvalidOperation);
        }
        self.begin = Some(mode);
        self.verts.clear();
        self.mat_runs.clear();
        self.tex_capture = self.textured_units() | self.feedback_units();
        self.fog_capture = self.st.fog.enabled && self.st.fog.coord_src;
        self.fog_verts.clear();
        self.sec_capture = !self.st.light.enabled && self.st.enables.color_sum;
        self.sec_verts.clear();
        self.edge_flag_capture = self.st.polygon.mode != [crate::enums::PolygonMode::Fill; 2];
        self.edge_flag_verts.clear();
        for t in &mut self.tex_verts {
            t.clear();
        }
        // Nothing can change these until glEnd: every command that would
        // is an error inside glBegin/glEnd, and so are glNewList/glEndList.
        self.stream_verts = self.plain_vertex()
            && !self.dl.building()
            && matches!(
                mode,
                Primitive::Triangles | Primitive::Lines | Primitive::Points
            )
            && !self.st.light.enabled
            && !(mode == Primitive::Points && self.st.raster.point.attenuated());
        if self.stream_verts {
            self.verts.reserve(CHUNK_VERTS);
        }
        self.update_vert_room();
        Ok(())
    }

    /// Sets [`Context::vert_room`]: how many vertices [`Self::vertex_fast`]
    /// may hold (0: none, it declines), so that its per-vertex test is one
    /// compare. It is the vector's capacity (the fast path never
    /// allocates), or a chunk when the batch streams.
    #[inline]
    fn update_vert_room(&mut self) {
        // A list being built (also while glBegin ran under
        // GL_COMPILE_AND_EXECUTE, with its recording suppressed) records
        // every vertex: the general path.
        self.vert_room = if self.plain_vertex() && !self.dl.building() {
            if self.stream_verts {
                CHUNK_VERTS.min(self.verts.capacity())
            } else {
                self.verts.capacity()
            }
        } else {
            0
        };
    }

    /// Draws the vertices of a streaming batch so far when they fill a
    /// chunk (see [`Context::stream_verts`]).
    #[inline]
    fn stream_chunk(&mut self) {
        if !self.stream_verts || self.verts.len() < CHUNK_VERTS {
            return;
        }
        let Some(mode) = self.begin else {
            return;
        };
        let verts = std::mem::take(&mut self.verts);
        self.draw_vertices(mode, &verts);
        self.verts = verts;
        self.verts.clear();
    }

    /// glEnd: draws the vertices since glBegin. GL_INVALID_OPERATION
    /// without an open glBegin.
    pub fn end(&mut self) -> GlResult {
        compile!(self, |c| c.end());
        let Some(mode) = self.begin.take() else {
            return Err(Error::InvalidOperation);
        };
        self.vert_room = 0;
        self.stream_verts = false;
        let verts = std::mem::take(&mut self.verts);
        self.draw_vertices(mode, &verts);
        self.verts = verts;
        self.verts.clear();
        self.mat_runs.clear();
        self.tex_capture = 0;
        Ok(())
    }

    /// glVertex4f. Outside glBegin/glEnd a vertex has no effect (the spec
    /// leaves it undefined; Mesa ignores it too).
    #[inline]
    pub fn vertex(&mut self, x: f32, y: f32, z: f32, w: f32) {
        if !self.vertex_fast(x, y, z, w) {
            self.vertex_general(x, y, z, w)
        }
    }

    /// A glBegin is open and glVertex records nothing beyond position,
    /// colour and normal (no texture, fog, secondary colour or edge flag
    /// capture): the case of [`Self::vertex_fast`].
    #[inline]
    fn plain_vertex(&self) -> bool {
        self.begin.is_some()
            && !self.fog_capture
            && !self.sec_capture
            && !self.edge_flag_capture
            && self.tex_capture == 0
    }

    /// The common case of [`Self::vertex`], inlined into the C entry
    /// points: inside glBegin/glEnd with nothing but position, colour and
    /// normal to record, no list being built, and room for the vertex
    /// ([`Context::vert_room`], which glBegin sets, says all of it). False
    /// (having done nothing) when the general path must run. It cannot
    /// panic, so the C layer may call it outside its `catch_unwind`.
    #[inline]
    pub fn vertex_fast(&mut self, x: f32, y: f32, z: f32, w: f32) -> bool {
        // Within the capacity, so this path never allocates (the general
        // path grows the vector, or draws a streamed chunk).
        // (The capacity test is implied by `vert_room`, but spelled out it
        // lets the compiler drop `push`'s growth call, and with it the
        // spills of the arguments around it.)
        let n = self.verts.len();
        if n >= self.vert_room || n >= self.verts.capacity() {
            return false;
        }
        self.verts.push(Vertex {
            obj: [x, y, z, w],
            color: self.st.current.color,
            normal: self.st.current.normal,
        });
        true
    }

    /// The common case of [`Self::color`] (no list being built, no colour
    /// material), as [`Self::vertex_fast`]: false when it did nothing;
    /// cannot panic.
    #[inline]
    pub fn color_fast(&mut self, r: f32, g: f32, b: f32, a: f32) -> bool {
        if self.dl.compiling() || self.st.light.color_material {
            return false;
        }
        self.st.current.color = [r, g, b, a];
        true
    }

    /// The common case of [`Self::normal`] (no list being built), as
    /// [`Self::vertex_fast`].
    #[inline]
    pub fn normal_fast(&mut self, x: f32, y: f32, z: f32) -> bool {
        if self.dl.compiling() {
            return false;
        }
        self.st.current.normal = [x, y, z];
        true
    }

    /// [`Self::vertex`] in every other case.
    fn vertex_general(&mut self, x: f32, y: f32, z: f32, w: f32) {
        if self.dl.compiling() && !self.dl_attr(Item::Vertex([x, y, z, w])) {
            return;
        }
        if self.begin.is_some() {
            self.stream_chunk();
            self.verts.push(Vertex {
                obj: [x, y, z, w],
                color: self.st.current.color,
                normal: self.st.current.normal,
            });
            if self.fog_capture {
                self.fog_verts.push(self.st.current.fog_coord);
            }
            if self.sec_capture {
                let s = self.st.current.secondary_color;
                self.sec_verts.push([s[0], s[1], s[2]]);
            }
            if self.edge_flag_capture {
                self.edge_flag_verts.push(self.st.current.edge_flag);
            }
            let mut m = self.tex_capture;
            while m != 0 {
                let u = m.trailing_zeros() as usize;
                m &= m - 1;
                self.tex_verts[u].push(self.st.current.texcoord[u]);
            }
            self.update_vert_room();
        }
    }

    /// glEdgeFlag: the current edge flag (GL 1.5 §2.6.2), legal anywhere.
    pub fn edge_flag(&mut self, flag: bool) {
        compile!(self, |c| c.edge_flag(flag));
        self.st.current.edge_flag = flag;
    }

    /// glColor4f: the current colour (GL 1.5 §2.7).
    #[inline]
    pub fn color(&mut self, r: f32, g: f32, b: f32, a: f32) {
        if self.dl.compiling() && !self.dl_attr(Item::Color([r, g, b, a])) {
            return;
        }
        self.st.current.color = [r, g, b, a];
        if self.st.light.color_material {
            self.st.light.track_color([r, g, b, a]);
        }
    }

    /// The current colour.
    pub fn current_color(&self) -> [f32; 4] {
        self.st.current.color
    }

    /// glNormal3f: the current normal.
    #[inline]
    pub fn normal(&mut self, x: f32, y: f32, z: f32) {
        if self.dl.compiling() && !self.dl_attr(Item::Normal([x, y, z])) {
            return;
        }
        self.st.current.normal = [x, y, z];
    }

    /// glTexCoord4f: texture coordinates of unit 0.
    pub fn tex_coord(&mut self, s: f32, t: f32, r: f32, q: f32) {
        if self.dl.compiling() && !self.dl_attr(Item::TexCoord([s, t, r, q])) {
            return;
        }
        self.st.current.texcoord[0] = [s, t, r, q];
    }

    /// glMultiTexCoord4f(GL_TEXTUREi, …): texture coordinates of unit i
    /// (GL_INVALID_ENUM beyond GL_MAX_TEXTURE_UNITS). Legal anywhere.
    pub fn multi_tex_coord(&mut self, target: u32, s: f32, t: f32, r: f32, q: f32) -> GlResult {
        compile!(self, |c| c.multi_tex_coord(target, s, t, r, q));
        let u = crate::api::texture::unit_of(target)?;
        self.st.current.texcoord[u] = [s, t, r, q];
        Ok(())
    }

    /// glRectf: the polygon (x1,y1) (x2,y1) (x2,y2) (x1,y2) (GL 1.5 §2.10).
    pub fn rect(&mut self, x1: f32, y1: f32, x2: f32, y2: f32) -> GlResult {
        compile!(self, |c| c.rect(x1, y1, x2, y2));
        self.outside_begin_end()?;
        // GL 1.5 §2.10: a polygon; drawn as Mesa's vbo does, as a quad (the
        // same four edges and one colour, Mesa's triangle split).
        self.begin(Primitive::Quads)?;
        self.vertex(x1, y1, 0.0, 1.0);
        self.vertex(x2, y1, 0.0, 1.0);
        self.vertex(x2, y2, 0.0, 1.0);
        self.vertex(x1, y2, 0.0, 1.0);
        self.end()
    }
}

/// Conversions of integer colour components to float (GL 1.5 table 2.9),
/// with Mesa's arithmetic so that colours match llvmpipe exactly.
pub mod convert {
    /// GLubyte → [0,1]: c / 255.
    #[inline]
    pub fn ubyte(c: u8) -> f32 {
        c as f32 / 255.0
    }
    /// GLbyte → [-1,1]: (2c + 1) / 255.
    #[inline]
    pub fn byte(c: i8) -> f32 {
        (2.0 * c as f32 + 1.0) * (1.0 / 255.0)
    }
    /// GLushort → [0,1].
    #[inline]
    pub fn ushort(c: u16) -> f32 {
        c as f32 * (1.0 / 65535.0)
    }
    /// GLshort → [-1,1].
    #[inline]
    pub fn short(c: i16) -> f32 {
        (2.0 * c as f32 + 1.0) * (1.0 / 65535.0)
    }
    /// GLuint → [0,1].
    #[inline]
    pub fn uint(c: u32) -> f32 {
        (c as f64 * (1.0 / 4_294_967_295.0)) as f32
    }
    /// GLint → [-1,1].
    #[inline]
    pub fn int(c: i32) -> f32 {
        ((2.0 * c as f64 + 1.0) * (1.0 / 4_294_967_295.0)) as f32
    }

    /// A queried value as an integer (GL 1.5 §6.1.2): colours and other
    /// normalized values map [-1,1] linearly to the integer range (ties to
    /// even so that 0.0 reads as 0, as in Mesa); others round to nearest.
    pub fn to_int(x: f64, normalized: bool) -> i32 {
        let y = if normalized {
            (x * 2_147_483_647.5 - 0.5).round_ties_even()
        } else {
            x.round()
        };
        y.clamp(i32::MIN as f64, i32::MAX as f64) as i32
    }
}
