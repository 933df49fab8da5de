//! The attribute stacks (GL 1.5 §6.1.14): glPushAttrib/glPopAttrib for the
//! server attribute groups of tables 6.x, glPushClientAttrib/
//! glPopClientAttrib for the client groups.
//!
//! A push saves the whole server state (it is small: matrices excluded from
//! every group are copied along but never restored) with the mask; a pop
//! restores only the groups the mask names. The enables of a group are
//! restored through the same switch glEnable uses, so every capability —
//! including ones added later — is covered by walking the GL 1.5
//! capability tokens ([`ENABLE_TOKENS`]).

use crate::context::Context;
use crate::dlist::compile;
use crate::enums::Cap;
use crate::error::{Error, GlResult};
use crate::gl::*;
use crate::state::State;
use crate::texture::object::{Params, TexTarget};

/// GL_MAX_ATTRIB_STACK_DEPTH and GL_MAX_CLIENT_ATTRIB_STACK_DEPTH (Mesa: 16).
pub const MAX_ATTRIB_STACK_DEPTH: usize = 16;

/// Every glEnable capability of GL 1.5 (table 6.x "enable" entries) that is
/// not per texture unit; those are [`UNIT_ENABLE_TOKENS`].
const ENABLE_TOKENS: &[u32] = &[
    GL_ALPHA_TEST,
    GL_AUTO_NORMAL,
    GL_BLEND,
    GL_CLIP_PLANE0,
    GL_CLIP_PLANE1,
    GL_CLIP_PLANE2,
    GL_CLIP_PLANE3,
    GL_CLIP_PLANE4,
    GL_CLIP_PLANE5,
    GL_COLOR_LOGIC_OP,
    GL_COLOR_MATERIAL,
    GL_COLOR_SUM,
    GL_CULL_FACE,
    GL_DEPTH_TEST,
    GL_DITHER,
    GL_FOG,
    GL_INDEX_LOGIC_OP,
    GL_LIGHT0,
    GL_LIGHT1,
    GL_LIGHT2,
    GL_LIGHT3,
    GL_LIGHT4,
    GL_LIGHT5,
    GL_LIGHT6,
    GL_LIGHT7,
    GL_LIGHTING,
    GL_LINE_SMOOTH,
    GL_LINE_STIPPLE,
    GL_MAP1_COLOR_4,
    GL_MAP1_INDEX,
    GL_MAP1_NORMAL,
    GL_MAP1_TEXTURE_COORD_1,
    GL_MAP1_TEXTURE_COORD_2,
    GL_MAP1_TEXTURE_COORD_3,
    GL_MAP1_TEXTURE_COORD_4,
    GL_MAP1_VERTEX_3,
    GL_MAP1_VERTEX_4,
    GL_MAP2_COLOR_4,
    GL_MAP2_INDEX,
    GL_MAP2_NORMAL,
    GL_MAP2_TEXTURE_COORD_1,
    GL_MAP2_TEXTURE_COORD_2,
    GL_MAP2_TEXTURE_COORD_3,
    GL_MAP2_TEXTURE_COORD_4,
    GL_MAP2_VERTEX_3,
    GL_MAP2_VERTEX_4,
    GL_MULTISAMPLE,
    GL_NORMALIZE,
    GL_POINT_SMOOTH,
    GL_POLYGON_OFFSET_FILL,
    GL_POLYGON_OFFSET_LINE,
    GL_POLYGON_OFFSET_POINT,
    GL_POLYGON_SMOOTH,
    GL_POLYGON_STIPPLE,
    GL_RESCALE_NORMAL,
    GL_SAMPLE_ALPHA_TO_COVERAGE,
    GL_SAMPLE_ALPHA_TO_ONE,
    GL_SAMPLE_COVERAGE,
    GL_SCISSOR_TEST,
    GL_STENCIL_TEST,
];

/// The per-unit capabilities (of the active texture unit).
const UNIT_ENABLE_TOKENS: &[u32] = &[
    GL_TEXTURE_1D,
    GL_TEXTURE_2D,
    GL_TEXTURE_3D,
    GL_TEXTURE_CUBE_MAP,
    GL_TEXTURE_GEN_S,
    GL_TEXTURE_GEN_T,
    GL_TEXTURE_GEN_R,
    GL_TEXTURE_GEN_Q,
];

/// Which enables belong to which group besides GL_ENABLE_BIT (tables
/// 6.5–6.31, the "attribute" column).
fn group_of(token: u32) -> u32 {
    match token {
        GL_ALPHA_TEST | GL_BLEND | GL_COLOR_LOGIC_OP | GL_INDEX_LOGIC_OP | GL_DITHER => {
            GL_COLOR_BUFFER_BIT
        }
        GL_AUTO_NORMAL
        | GL_MAP1_COLOR_4..=GL_MAP1_VERTEX_4
        | GL_MAP2_COLOR_4..=GL_MAP2_VERTEX_4 => GL_EVAL_BIT,
        GL_CLIP_PLANE0..=GL_CLIP_PLANE5 | GL_NORMALIZE | GL_RESCALE_NORMAL => GL_TRANSFORM_BIT,
        GL_COLOR_MATERIAL | GL_LIGHTING | GL_LIGHT0..=GL_LIGHT7 => GL_LIGHTING_BIT,
        GL_COLOR_SUM => GL_FOG_BIT,
        GL_CULL_FACE
        | GL_POLYGON_OFFSET_FILL
        | GL_POLYGON_OFFSET_LINE
        | GL_POLYGON_OFFSET_POINT
        | GL_POLYGON_SMOOTH
        | GL_POLYGON_STIPPLE => GL_POLYGON_BIT,
        GL_DEPTH_TEST => GL_DEPTH_BUFFER_BIT,
        GL_FOG => GL_FOG_BIT,
        GL_LINE_SMOOTH | GL_LINE_STIPPLE => GL_LINE_BIT,
        GL_POINT_SMOOTH => GL_POINT_BIT,
        GL_MULTISAMPLE
        | GL_SAMPLE_ALPHA_TO_COVERAGE
        | GL_SAMPLE_ALPHA_TO_ONE
        | GL_SAMPLE_COVERAGE => GL_MULTISAMPLE_BIT,
        GL_SCISSOR_TEST => GL_SCISSOR_BIT,
        GL_STENCIL_TEST => GL_STENCIL_BUFFER_BIT,
        _ => GL_TEXTURE_BIT,
    }
}

/// One glPushAttrib.
pub(crate) struct AttribFrame {
    mask: u32,
    state: Box<State>,
    /// GL_LIST_BIT: glListBase.
    list_base: u32,
    /// GL_TEXTURE_BIT: the parameters of every unit's bound objects.
    tex_params: Vec<[Params; 4]>,
}

/// One glPushClientAttrib.
pub(crate) struct ClientFrame {
    mask: u32,
    pack: crate::state::PixelStore,
    unpack: crate::state::PixelStore,
    client_active: usize,
    /// The vertex-array group (tables 6.6–6.8): every array and the
    /// ARRAY_BUFFER / ELEMENT_ARRAY_BUFFER bindings.
    arrays: crate::array::ClientArrays,
}

/// The two stacks.
#[derive(Default)]
pub(crate) struct AttribStacks {
    server: Vec<AttribFrame>,
    client: Vec<ClientFrame>,
}

impl AttribStacks {
    pub(crate) fn depths(&self) -> (usize, usize) {
        (self.server.len(), self.client.len())
    }
}

impl Context {
    /// glPushAttrib.
    pub fn push_attrib(&mut self, mask: u32) -> GlResult {
        compile!(self, |c| c.push_attrib(mask));
        self.outside_begin_end()?;
        if self.attrib.server.len() >= MAX_ATTRIB_STACK_DEPTH {
            return Err(Error::StackOverflow);
        }
        let tex_params = if mask & GL_TEXTURE_BIT != 0 {
            (0..self.st.texture.units.len())
                .map(|u| TexTarget::ALL.map(|t| self.texture_of(u, t).params))
                .collect()
        } else {
            Vec::new()
        };
        self.attrib.server.push(AttribFrame {
            mask,
            state: Box::new(self.st.clone()),
            list_base: self.dl.base,
            tex_params,
        });
        Ok(())
    }

    /// glPopAttrib: the groups of the matching glPushAttrib come back.
    pub fn pop_attrib(&mut self) -> GlResult {
        compile!(self, |c| c.pop_attrib());
        self.outside_begin_end()?;
        let Some(f) = self.attrib.server.pop() else {
            return Err(Error::StackUnderflow);
        };
        let m = f.mask;
        let s = *f.state;
        // Enables first (per group, or all of them for GL_ENABLE_BIT),
        // read from the saved state through glIsEnabled's own switch.
        let enables = self.enables_of(&s, m);
        let st = &mut self.st;
        if m & GL_CURRENT_BIT != 0 {
            st.current = s.current.clone();
            st.raster_pos = s.raster_pos;
        }
        if m & GL_POINT_BIT != 0 {
            // Table 6.12: size and the point parameters (enables below).
            st.raster.point_size = s.raster.point_size;
            st.raster.point = s.raster.point;
        }
        if m & GL_LINE_BIT != 0 {
            // Table 6.12: width and stipple (enables below).
            st.raster.line_width = s.raster.line_width;
            st.raster.stipple_factor = s.raster.stipple_factor;
            st.raster.stipple_pattern = s.raster.stipple_pattern;
        }
        if m & GL_POLYGON_BIT != 0 {
            // The shade model is lighting state, the pattern its own group.
            let (shade, rows) = (st.polygon.shade_model, st.polygon.stipple.rows);
            st.polygon = s.polygon;
            st.polygon.shade_model = shade;
            st.polygon.stipple.rows = rows;
        }
        if m & GL_POLYGON_STIPPLE_BIT != 0 {
            st.polygon.stipple.rows = s.polygon.stipple.rows;
        }
        if m & GL_LIGHTING_BIT != 0 {
            st.light = s.light.clone();
            st.polygon.shade_model = s.polygon.shade_model;
        }
        if m & GL_FOG_BIT != 0 {
            st.fog = s.fog;
        }
        if m & GL_DEPTH_BUFFER_BIT != 0 {
            st.depth = s.depth;
        }
        if m & GL_STENCIL_BUFFER_BIT != 0 {
            st.stencil = s.stencil;
        }
        if m & GL_VIEWPORT_BIT != 0 {
            st.viewport = s.viewport;
        }
        if m & GL_TRANSFORM_BIT != 0 {
            st.transform.mode = s.transform.mode;
            st.transform.clip.eye = s.transform.clip.eye;
        }
        if m & GL_COLOR_BUFFER_BIT != 0 {
            st.color = s.color;
            st.pixel_rect.draw_buffer = s.pixel_rect.draw_buffer;
        }
        if m & GL_ACCUM_BUFFER_BIT != 0 {
            st.accum_clear = s.accum_clear;
        }
        if m & GL_HINT_BIT != 0 {
            st.hints = s.hints;
        }
        if m & GL_SCISSOR_BIT != 0 {
            st.scissor = s.scissor;
        }
        if m & GL_PIXEL_MODE_BIT != 0 {
            st.transfer = s.transfer.clone();
            st.pixel_rect.zoom = s.pixel_rect.zoom;
            st.pixel_rect.read_buffer = s.pixel_rect.read_buffer;
        }
        if m & GL_EVAL_BIT != 0 {
            // Maps, grids and their enables (table 6.23).
            st.eval = s.eval.clone();
        }
        if m & GL_MULTISAMPLE_BIT != 0 {
            st.multisample = s.multisample;
        }
        if m & GL_LIST_BIT != 0 {
            self.dl.base = f.list_base;
        }
        if m & GL_TEXTURE_BIT != 0 {
            let client_active = self.st.texture.client_active;
            self.st.texture = s.texture.clone();
            self.st.texture.client_active = client_active;
            self.restore_tex_params(&f.tex_params);
        }
        for (unit, cap, on) in enables {
            let active = self.st.texture.active;
            self.st.texture.active = unit;
            // Only a change goes through glEnable's switch (as Mesa's
            // TEST_AND_UPDATE): enabling GL_COLOR_MATERIAL again would
            // re-track the current colour.
            if self.is_enabled(cap) != on {
                let r = self.set_cap(cap, on);
                debug_assert!(r.is_ok());
            }
            self.st.texture.active = active;
        }
        if m & GL_TEXTURE_BIT != 0 {
            self.st.texture.active = s.texture.active;
        }
        Ok(())
    }

    /// The enables glPopAttrib(`mask`) restores: (texture unit, capability,
    /// saved value) for every implemented capability in a restored group.
    fn enables_of(&mut self, saved: &State, mask: u32) -> Vec<(usize, Cap, bool)> {
        let all = mask & GL_ENABLE_BIT != 0;
        let mut out = Vec::new();
        let mut saved = saved.clone();
        std::mem::swap(&mut self.st, &mut saved);
        for &t in ENABLE_TOKENS {
            if all || mask & group_of(t) != 0 {
                if let Ok(cap) = Cap::try_from(t) {
                    out.push((0, cap, self.is_enabled(cap)));
                }
            }
        }
        if all || mask & GL_TEXTURE_BIT != 0 {
            let active = self.st.texture.active;
            for u in 0..self.st.texture.units.len() {
                self.st.texture.active = u;
                for &t in UNIT_ENABLE_TOKENS {
                    if let Ok(cap) = Cap::try_from(t) {
                        out.push((u, cap, self.is_enabled(cap)));
                    }
                }
            }
            self.st.texture.active = active;
        }
        std::mem::swap(&mut self.st, &mut saved);
        out
    }

    /// Puts the saved parameters back into the objects bound now.
    fn restore_tex_params(&mut self, saved: &[[Params; 4]]) {
        let active = self.st.texture.active;
        for (u, params) in saved.iter().enumerate() {
            self.st.texture.active = u;
            for t in TexTarget::ALL {
                let p = params[t.index()];
                if self.texture_of(u, t).params != p {
                    let _ = self.with_bound_texture(t, |o| {
                        o.params = p;
                        Ok(())
                    });
                }
            }
        }
        self.st.texture.active = active;
    }

    /// glPushClientAttrib (executed immediately, not compiled: §5.4).
    pub fn push_client_attrib(&mut self, mask: u32) -> GlResult {
        self.outside_begin_end()?;
        if self.attrib.client.len() >= MAX_ATTRIB_STACK_DEPTH {
            return Err(Error::StackOverflow);
        }
        self.attrib.client.push(ClientFrame {
            mask,
            pack: self.st.pack,
            unpack: self.st.unpack,
            client_active: self.st.texture.client_active,
            arrays: self.arrays.clone(),
        });
        Ok(())
    }

    /// glPopClientAttrib.
    pub fn pop_client_attrib(&mut self) -> GlResult {
        self.outside_begin_end()?;
        let Some(f) = self.attrib.client.pop() else {
            return Err(Error::StackUnderflow);
        };
        if f.mask & GL_CLIENT_PIXEL_STORE_BIT != 0 {
            self.st.pack = f.pack;
            self.st.unpack = f.unpack;
        }
        if f.mask & GL_CLIENT_VERTEX_ARRAY_BIT != 0 {
            self.st.texture.client_active = f.client_active;
            self.arrays = f.arrays;
        }
        Ok(())
    }
}
