//! Fog commands (GL 1.5 §3.10, §2.7): glFog{if}[v] and glFogCoord.

use crate::context::Context;
use crate::dlist::compile;
use crate::error::{Error, GlResult};
use crate::gl::*;
use crate::raster::fragment::FogMode;

impl Context {
    /// glFog{if}[v]: `params` holds one value (four for GL_FOG_COLOR,
    /// integer colours already mapped by table 2.9); enums as floats.
    /// GL_INVALID_VALUE for a negative density, GL_INVALID_ENUM for an
    /// unknown pname or mode.
    pub fn fog(&mut self, pname: u32, params: &[f32]) -> GlResult {
        compile!(self, [params = params.to_vec()], |c| c.fog(pname, &params));
        self.outside_begin_end()?;
        let n = if pname == GL_FOG_COLOR { 4 } else { 1 };
        let v = params.get(..n).ok_or(Error::InvalidValue)?;
        let e = || v[0] as u32;
        let f = &mut self.st.fog;
        match pname {
            GL_FOG_MODE => {
                f.params.mode = match e() {
                    GL_LINEAR => FogMode::Linear,
                    GL_EXP => FogMode::Exp,
                    GL_EXP2 => FogMode::Exp2,
                    _ => return Err(Error::InvalidEnum),
                }
            }
            GL_FOG_DENSITY => {
                if v[0] < 0.0 || v[0].is_nan() {
                    return Err(Error::InvalidValue);
                }
                f.params.density = v[0];
            }
            GL_FOG_START => f.params.start = v[0],
            GL_FOG_END => f.params.end = v[0],
            GL_FOG_INDEX => f.index = v[0],
            // Each component clamped to [0,1] when specified (§3.10).
            GL_FOG_COLOR => f.params.color = [v[0], v[1], v[2], v[3]].map(|c| c.clamp(0.0, 1.0)),
            GL_FOG_COORD_SRC => {
                f.coord_src = match e() {
                    GL_FRAGMENT_DEPTH => false,
                    GL_FOG_COORD => true,
                    _ => return Err(Error::InvalidEnum),
                }
            }
            _ => return Err(Error::InvalidEnum),
        }
        Ok(())
    }

    /// glFogCoordf: the current fog coordinate (legal anywhere).
    pub fn fog_coord(&mut self, c: f32) {
        compile!(self, |g| g.fog_coord(c));
        self.st.current.fog_coord = c;
    }
}
