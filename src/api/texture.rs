//! Texture object and parameter commands (GL 1.5 §3.8.4, §3.8.12,
//! §3.8.15, §2.7): glGenTextures, glBindTexture, glDeleteTextures,
//! glIsTexture, glPrioritizeTextures, glAreTexturesResident,
//! glTexParameter, glGetTexParameter, glActiveTexture,
//! glClientActiveTexture.

use std::sync::Arc;

use crate::api::get::GetKind;
use crate::context::Context;
use crate::dlist::compile;
use crate::enums::CompareFunc;
use crate::error::{Error, GlResult};
use crate::gl::*;
use crate::texture::format::BaseFormat;
use crate::texture::object::{Filter, TexObject, TexTarget, Wrap};
use crate::texture::MAX_UNITS;

impl Context {
    /// glGenTextures: `n` unused names (GL_INVALID_VALUE for n < 0).
    pub fn gen_textures(&mut self, n: i32) -> GlResult<Vec<u32>> {
        self.outside_begin_end()?;
        if n < 0 {
            return Err(Error::InvalidValue);
        }
        Ok(self.tex_ns.lock().gen(n as usize))
    }

    /// glBindTexture: binds `name` to `target` of the active unit, creating
    /// the object at its first binding. GL_INVALID_OPERATION if the object
    /// was created with another target.
    pub fn bind_texture(&mut self, target: TexTarget, name: u32) -> GlResult {
        compile!(self, |c| c.bind_texture(target, name));
        self.outside_begin_end()?;
        if name != 0 {
            let mut ns = self.tex_ns.lock();
            match ns.get(name) {
                Some(o) if o.target != target => return Err(Error::InvalidOperation),
                Some(_) => {}
                None => ns.insert(name, TexObject::new(target)),
            }
        }
        let unit = self.st.texture.active;
        self.st.texture.units[unit].bound[target.index()] = name;
        Ok(())
    }

    /// glDeleteTextures: bindings of a deleted texture in this context
    /// revert to the default texture (§3.8.12); 0 and unused names are
    /// ignored.
    pub fn delete_textures(&mut self, names: &[u32]) -> GlResult {
        self.outside_begin_end()?;
        let mut ns = self.tex_ns.lock();
        for &name in names.iter().filter(|&&n| n != 0) {
            if ns.is_texture(name) {
                for u in &mut self.st.texture.units {
                    for b in &mut u.bound {
                        if *b == name {
                            *b = 0;
                        }
                    }
                }
            }
            ns.delete(name);
        }
        Ok(())
    }

    /// glIsTexture.
    pub fn is_texture(&self, name: u32) -> GlResult<bool> {
        self.outside_begin_end()?;
        Ok(name != 0 && self.tex_ns.lock().is_texture(name))
    }

    /// glPrioritizeTextures: priorities clamped to [0,1]; names that are
    /// not textures, and 0, are ignored.
    pub fn prioritize_textures(&mut self, names: &[u32], priorities: &[f32]) -> GlResult {
        compile!(
            self,
            [names = names.to_vec(), priorities = priorities.to_vec()],
            |c| c.prioritize_textures(&names, &priorities)
        );
        self.outside_begin_end()?;
        let mut ns = self.tex_ns.lock();
        for (&name, &p) in names.iter().zip(priorities) {
            if let Some(o) = ns.get_mut(name).filter(|_| name != 0) {
                Arc::make_mut(o).params.priority = p.clamp(0.0, 1.0);
            }
        }
        Ok(())
    }

    /// glAreTexturesResident: every texture is resident in softgl, so the
    /// answer is true; GL_INVALID_VALUE if a name is 0 or no texture.
    pub fn are_textures_resident(&self, names: &[u32]) -> GlResult<bool> {
        self.outside_begin_end()?;
        let ns = self.tex_ns.lock();
        if names.iter().any(|&n| n == 0 || !ns.is_texture(n)) {
            return Err(Error::InvalidValue);
        }
        Ok(true)
    }

    /// The texture object bound to `target` of the active unit.
    pub(crate) fn bound_texture(&self, target: TexTarget) -> Arc<TexObject> {
        self.texture_of(self.st.texture.active, target)
    }

    /// The texture object bound to `target` of `unit` (a deleted or
    /// foreign name reads as the default texture).
    pub(crate) fn texture_of(&self, unit: usize, target: TexTarget) -> Arc<TexObject> {
        let name = self.st.texture.units[unit].bound[target.index()];
        if name != 0 {
            if let Some(o) = self.tex_ns.lock().get(name) {
                return o.clone();
            }
        }
        self.tex_defaults[target.index()].clone()
    }

    /// Runs `f` on the object bound to `target` of the active unit, copying
    /// it first if a queued draw still holds it (copy on write).
    pub(crate) fn with_bound_texture<R>(
        &mut self,
        target: TexTarget,
        f: impl FnOnce(&mut TexObject) -> GlResult<R>,
    ) -> GlResult<R> {
        let unit = self.st.texture.active;
        let name = self.st.texture.units[unit].bound[target.index()];
        if name != 0 {
            let mut ns = self.tex_ns.lock();
            if let Some(o) = ns.get_mut(name) {
                return f(Arc::make_mut(o));
            }
        }
        f(Arc::make_mut(&mut self.tex_defaults[target.index()]))
    }

    /// glTexParameter{if}[v]: `params` holds one value (four for
    /// GL_TEXTURE_BORDER_COLOR; integer colours already mapped by table
    /// 2.9). Enumerated values are passed as floats. Errors per the
    /// reference page: GL_INVALID_ENUM for a bad pname or value,
    /// GL_INVALID_VALUE for a negative base or maximum level (§3.8.8).
    pub fn tex_parameter(&mut self, target: TexTarget, pname: u32, params: &[f32]) -> GlResult {
        compile!(self, [params = params.to_vec()], |c| c
            .tex_parameter(target, pname, &params));
        self.outside_begin_end()?;
        let n = if pname == GL_TEXTURE_BORDER_COLOR {
            4
        } else {
            1
        };
        let v = params.get(..n).ok_or(Error::InvalidValue)?;
        let e = || -> GlResult<u32> {
            let x = v[0];
            if x >= 0.0 && x == x.trunc() && x <= u32::MAX as f32 {
                Ok(x as u32)
            } else {
                Err(Error::InvalidEnum)
            }
        };
        // Validate on a copy; the object changes only if all is well.
        let mut p = self.bound_texture(target).params;
        match pname {
            GL_TEXTURE_MIN_FILTER => {
                p.min_filter = Filter::from_gl(e()?).ok_or(Error::InvalidEnum)?;
            }
            GL_TEXTURE_MAG_FILTER => {
                p.mag_filter = Filter::from_gl(e()?)
                    .filter(|f| !f.uses_mipmaps())
                    .ok_or(Error::InvalidEnum)?;
            }
            GL_TEXTURE_WRAP_S | GL_TEXTURE_WRAP_T | GL_TEXTURE_WRAP_R => {
                let i = match pname {
                    GL_TEXTURE_WRAP_S => 0,
                    GL_TEXTURE_WRAP_T => 1,
                    _ => 2,
                };
                p.wrap[i] = Wrap::from_gl(e()?).ok_or(Error::InvalidEnum)?;
            }
            // §3.8.4: each border colour component is clamped to [0,1].
            GL_TEXTURE_BORDER_COLOR => {
                p.border_color = [v[0], v[1], v[2], v[3]].map(|x| x.clamp(0.0, 1.0))
            }
            GL_TEXTURE_PRIORITY => p.priority = v[0].clamp(0.0, 1.0),
            GL_TEXTURE_MIN_LOD => p.min_lod = v[0],
            GL_TEXTURE_MAX_LOD => p.max_lod = v[0],
            GL_TEXTURE_LOD_BIAS => p.lod_bias = v[0],
            GL_TEXTURE_BASE_LEVEL | GL_TEXTURE_MAX_LEVEL => {
                if v[0] < 0.0 || v[0].is_nan() {
                    return Err(Error::InvalidValue);
                }
                // An integer parameter given as a float rounds.
                let l = v[0].round().min(i32::MAX as f32) as i32;
                if pname == GL_TEXTURE_BASE_LEVEL {
                    p.base_level = l;
                } else {
                    p.max_level = l;
                }
            }
            GL_GENERATE_MIPMAP => p.generate_mipmap = v[0] != 0.0,
            GL_TEXTURE_COMPARE_MODE => {
                p.compare = match e()? {
                    GL_NONE => false,
                    GL_COMPARE_R_TO_TEXTURE => true,
                    _ => return Err(Error::InvalidEnum),
                };
            }
            GL_TEXTURE_COMPARE_FUNC => p.compare_func = CompareFunc::try_from(e()?)?,
            GL_DEPTH_TEXTURE_MODE => {
                p.depth_mode = match e()? {
                    GL_LUMINANCE => BaseFormat::Luminance,
                    GL_INTENSITY => BaseFormat::Intensity,
                    GL_ALPHA => BaseFormat::Alpha,
                    _ => return Err(Error::InvalidEnum),
                };
            }
            _ => return Err(Error::InvalidEnum),
        }
        self.with_bound_texture(target, |o| {
            o.params = p;
            Ok(())
        })
    }

    /// glGetTexParameter{if}v of the texture bound to `target`.
    pub fn get_tex_parameter(
        &self,
        target: TexTarget,
        pname: u32,
    ) -> GlResult<(GetKind, Vec<f64>)> {
        use GetKind::*;
        self.outside_begin_end()?;
        let o = self.bound_texture(target);
        let p = &o.params;
        let e = |v: u32| (Enum, vec![v as f64]);
        let f = |v: f32| (Float, vec![v as f64]);
        Ok(match pname {
            GL_TEXTURE_MIN_FILTER => e(p.min_filter.gl()),
            GL_TEXTURE_MAG_FILTER => e(p.mag_filter.gl()),
            GL_TEXTURE_WRAP_S => e(p.wrap[0].gl()),
            GL_TEXTURE_WRAP_T => e(p.wrap[1].gl()),
            GL_TEXTURE_WRAP_R => e(p.wrap[2].gl()),
            GL_TEXTURE_BORDER_COLOR => (
                Normalized,
                p.border_color.iter().map(|&c| c as f64).collect(),
            ),
            GL_TEXTURE_PRIORITY => f(p.priority),
            GL_TEXTURE_RESIDENT => (Bool, vec![1.0]),
            GL_TEXTURE_MIN_LOD => f(p.min_lod),
            GL_TEXTURE_MAX_LOD => f(p.max_lod),
            GL_TEXTURE_LOD_BIAS => f(p.lod_bias),
            GL_TEXTURE_BASE_LEVEL => (Int, vec![p.base_level as f64]),
            GL_TEXTURE_MAX_LEVEL => (Int, vec![p.max_level as f64]),
            GL_GENERATE_MIPMAP => (Bool, vec![if p.generate_mipmap { 1.0 } else { 0.0 }]),
            GL_TEXTURE_COMPARE_MODE => e(if p.compare {
                GL_COMPARE_R_TO_TEXTURE
            } else {
                GL_NONE
            }),
            GL_TEXTURE_COMPARE_FUNC => e(p.compare_func.gl()),
            GL_DEPTH_TEXTURE_MODE => e(p.depth_mode.gl()),
            _ => return Err(Error::InvalidEnum),
        })
    }

    /// glActiveTexture(GL_TEXTURE0 + unit): GL_INVALID_ENUM beyond
    /// GL_MAX_TEXTURE_UNITS.
    pub fn active_texture(&mut self, texture: u32) -> GlResult {
        compile!(self, |c| c.active_texture(texture));
        self.outside_begin_end()?;
        self.st.texture.active = unit_of(texture)?;
        Ok(())
    }

    /// glClientActiveTexture (the unit glTexCoordPointer and the client
    /// state of texture coordinate arrays refer to). Legal anywhere.
    pub fn client_active_texture(&mut self, texture: u32) -> GlResult {
        // Client state: illegal between glBegin and glEnd (as in Mesa).
        self.outside_begin_end()?;
        self.st.texture.client_active = unit_of(texture)?;
        Ok(())
    }
}

/// `GL_TEXTUREi` → i, for i < GL_MAX_TEXTURE_UNITS.
pub(crate) fn unit_of(texture: u32) -> GlResult<usize> {
    texture
        .checked_sub(GL_TEXTURE0)
        .map(|u| u as usize)
        .filter(|&u| u < MAX_UNITS)
        .ok_or(Error::InvalidEnum)
}

impl Context {
    /// Units that texture the next primitive: a target enabled and its
    /// texture complete (§3.8.10: otherwise it is as if the unit were
    /// disabled), as a bit mask.
    pub(crate) fn textured_units(&self) -> u8 {
        let mut m = 0u8;
        for (u, unit) in self.st.texture.units.iter().enumerate() {
            if let Some(t) = unit.active_target() {
                if self.texture_of(u, t).complete() {
                    m |= 1 << u;
                }
            }
        }
        m
    }
}

impl Context {
    /// The snapshot of the textured units in `mask` for a draw.
    pub(crate) fn tex_stages(&self, mask: u8) -> Option<crate::texture::StagesRef> {
        if mask == 0 {
            return None;
        }
        let mut v = Vec::new();
        for (u, unit) in self.st.texture.units.iter().enumerate() {
            if mask & (1 << u) == 0 {
                continue;
            }
            let Some(target) = unit.active_target() else {
                continue;
            };
            let obj = self.texture_of(u, target);
            let img_base = obj
                .image(0, obj.params.base_level as usize)
                .map(|i| i.base)
                .unwrap_or(BaseFormat::Rgba);
            let base = if img_base == BaseFormat::Depth {
                obj.params.depth_mode
            } else {
                img_base
            };
            v.push(crate::texture::Stage {
                unit: u,
                obj,
                target,
                base,
                env: unit.env,
            });
        }
        Some(crate::texture::StagesRef(Arc::new(crate::texture::Stages(
            v,
        ))))
    }
}

impl Context {
    /// glTexEnv{if}[v] for the active unit (`target` GL_TEXTURE_ENV or
    /// GL_TEXTURE_FILTER_CONTROL; enums as floats, integer colours already
    /// mapped by table 2.9).
    pub fn tex_env(&mut self, target: u32, pname: u32, params: &[f32]) -> GlResult {
        compile!(self, [params = params.to_vec()], |c| c
            .tex_env(target, pname, &params));
        self.outside_begin_end()?;
        let u = self.st.texture.active;
        let mut env = self.st.texture.units[u].env;
        env.set(target, pname, params, MAX_UNITS)?;
        self.st.texture.units[u].env = env;
        Ok(())
    }

    /// glGetTexEnv{if}v of the active unit.
    pub fn get_tex_env(&self, target: u32, pname: u32) -> GlResult<(GetKind, Vec<f64>)> {
        self.outside_begin_end()?;
        self.st.texture.units[self.st.texture.active]
            .env
            .get(target, pname)
    }

    /// glTexGen{ifd}[v] for the active unit: GL_EYE_PLANE is transformed
    /// by the inverse of the current modelview (§2.11.4).
    pub fn tex_gen(&mut self, coord: u32, pname: u32, params: &[f64]) -> GlResult {
        compile!(self, [params = params.to_vec()], |c| c
            .tex_gen(coord, pname, &params));
        self.outside_begin_end()?;
        let mv = *self.st.transform.modelview.top();
        let u = self.st.texture.active;
        let mut g = self.st.texture.units[u].gen;
        g.set(coord, pname, params, &mv)?;
        self.st.texture.units[u].gen = g;
        Ok(())
    }

    /// glGetTexGen{ifd}v of the active unit.
    pub fn get_tex_gen(&self, coord: u32, pname: u32) -> GlResult<Vec<f64>> {
        self.outside_begin_end()?;
        self.st.texture.units[self.st.texture.active]
            .gen
            .get(coord, pname)
    }
}
