//! State commands of this milestone: glEnable/glDisable, glViewport,
//! glDepthRange, glDepthFunc/Mask, glColorMask, glScissor, glCullFace,
//! glFrontFace, glShadeModel, glBlendFunc, glHint, glClear*, glFinish, glFlush.

use crate::context::Context;
use crate::dlist::compile;
use crate::enums::*;
use crate::error::{Error, GlResult};
use crate::framebuffer::pack_rgba;
use crate::gl::*;
use crate::math::{unorm24, unorm8};
use crate::raster::Clear;
use crate::state::MAX_VIEWPORT_DIM;

impl Context {
    pub(crate) fn set_cap(&mut self, cap: Cap, on: bool) -> GlResult {
        self.outside_begin_end()?;
        let e = &mut self.st.enables;
        let l = &mut self.st.light;
        match cap {
            Cap::DepthTest => e.depth_test = on,
            Cap::CullFace => e.cull_face = on,
            Cap::ScissorTest => e.scissor_test = on,
            Cap::Blend => e.blend = on,
            Cap::Dither => e.dither = on,
            Cap::ColorSum => e.color_sum = on,
            Cap::Lighting => l.enabled = on,
            Cap::Light(i) => {
                l.lights
                    .get_mut(i as usize)
                    .ok_or(Error::InvalidEnum)?
                    .enabled = on
            }
            Cap::ColorMaterial => {
                l.color_material = on;
                // The material takes the current colour from now on (§2.14.3).
                l.track_color(self.st.current.color);
            }
            Cap::Normalize => l.normalize = on,
            Cap::RescaleNormal => l.rescale_normal = on,
            Cap::Texture(t) => {
                let u = self.st.texture.active;
                self.st.texture.units[u].enabled[t.index()] = on;
            }
            Cap::TexGen(i) => {
                let u = self.st.texture.active;
                self.st.texture.units[u].gen.coords[i as usize & 3].enabled = on;
            }
            Cap::Fog => self.st.fog.enabled = on,
            Cap::AlphaTest => self.st.enables.alpha_test = on,
            Cap::ColorLogicOp => self.st.color.logic_op_enabled = on,
            Cap::IndexLogicOp => self.st.color.index_logic_op_enabled = on,
            Cap::PolygonOffset(i) => self.st.polygon.offset[i as usize % 3] = on,
            Cap::StencilTest => self.st.stencil.enabled = on,
            Cap::Map(t) => self.st.eval.set_enabled(t, on),
            Cap::AutoNormal => self.st.eval.auto_normal = on,
            Cap::ClipPlane(i) => {
                let c = &mut self.st.transform.clip;
                c.enabled = (c.enabled & !(1 << i)) | ((on as u8) << i);
            }
            Cap::PolygonStipple => self.st.polygon.stipple.enabled = on,
            Cap::PolygonSmooth => self.st.polygon.smooth = on,
            Cap::Multisample => self.st.multisample.enabled = on,
            Cap::SampleAlphaToCoverage => self.st.multisample.alpha_to_coverage = on,
            Cap::SampleAlphaToOne => self.st.multisample.alpha_to_one = on,
            Cap::SampleCoverage => self.st.multisample.coverage = on,
            Cap::LineSmooth => self.st.raster.line_smooth = on,
            Cap::LineStipple => self.st.raster.line_stipple = on,
            Cap::PointSmooth => self.st.raster.point_smooth = on,
        }
        Ok(())
    }

    /// glEnable.
    pub fn enable(&mut self, cap: Cap) -> GlResult {
        compile!(self, |c| c.enable(cap));
        self.set_cap(cap, true)
    }

    /// glDisable.
    pub fn disable(&mut self, cap: Cap) -> GlResult {
        compile!(self, |c| c.disable(cap));
        self.set_cap(cap, false)
    }

    /// glIsEnabled for an implemented capability.
    pub fn is_enabled(&self, cap: Cap) -> bool {
        let e = &self.st.enables;
        let l = &self.st.light;
        match cap {
            Cap::DepthTest => e.depth_test,
            Cap::CullFace => e.cull_face,
            Cap::ScissorTest => e.scissor_test,
            Cap::Blend => e.blend,
            Cap::Dither => e.dither,
            Cap::ColorSum => e.color_sum,
            Cap::Lighting => l.enabled,
            Cap::Light(i) => l.lights.get(i as usize).is_some_and(|s| s.enabled),
            Cap::ColorMaterial => l.color_material,
            Cap::Normalize => l.normalize,
            Cap::RescaleNormal => l.rescale_normal,
            Cap::Texture(t) => {
                let u = &self.st.texture.units[self.st.texture.active];
                u.enabled[t.index()]
            }
            Cap::TexGen(i) => {
                let u = &self.st.texture.units[self.st.texture.active];
                u.gen.coords[i as usize & 3].enabled
            }
            Cap::Fog => self.st.fog.enabled,
            Cap::AlphaTest => e.alpha_test,
            Cap::ColorLogicOp => self.st.color.logic_op_enabled,
            Cap::IndexLogicOp => self.st.color.index_logic_op_enabled,
            Cap::PolygonOffset(i) => self.st.polygon.offset[i as usize % 3],
            Cap::StencilTest => self.st.stencil.enabled,
            Cap::Map(t) => self.st.eval.is_enabled(t),
            Cap::AutoNormal => self.st.eval.auto_normal,
            Cap::ClipPlane(i) => self.st.transform.clip.enabled & (1 << i) != 0,
            Cap::PolygonStipple => self.st.polygon.stipple.enabled,
            Cap::PolygonSmooth => self.st.polygon.smooth,
            Cap::Multisample => self.st.multisample.enabled,
            Cap::SampleAlphaToCoverage => self.st.multisample.alpha_to_coverage,
            Cap::SampleAlphaToOne => self.st.multisample.alpha_to_one,
            Cap::SampleCoverage => self.st.multisample.coverage,
            Cap::LineSmooth => self.st.raster.line_smooth,
            Cap::LineStipple => self.st.raster.line_stipple,
            Cap::PointSmooth => self.st.raster.point_smooth,
        }
    }

    /// glViewport: GL_INVALID_VALUE for a negative width or height; sizes
    /// are clamped to GL_MAX_VIEWPORT_DIMS (GL 1.5 §2.11.1).
    pub fn viewport(&mut self, x: i32, y: i32, w: i32, h: i32) -> GlResult {
        compile!(self, |c| c.viewport(x, y, w, h));
        self.outside_begin_end()?;
        if w < 0 || h < 0 {
            return Err(Error::InvalidValue);
        }
        let v = &mut self.st.viewport;
        v.x = x;
        v.y = y;
        v.w = w.min(MAX_VIEWPORT_DIM);
        v.h = h.min(MAX_VIEWPORT_DIM);
        Ok(())
    }

    /// glDepthRange: both values clamped to [0,1].
    pub fn depth_range(&mut self, near: f64, far: f64) -> GlResult {
        compile!(self, |c| c.depth_range(near, far));
        self.outside_begin_end()?;
        self.st.viewport.near = near.clamp(0.0, 1.0);
        self.st.viewport.far = far.clamp(0.0, 1.0);
        Ok(())
    }

    /// glDepthFunc.
    pub fn depth_func(&mut self, f: CompareFunc) -> GlResult {
        compile!(self, |c| c.depth_func(f));
        self.outside_begin_end()?;
        self.st.depth.func = f;
        Ok(())
    }

    /// glDepthMask.
    pub fn depth_mask(&mut self, on: bool) -> GlResult {
        compile!(self, |c| c.depth_mask(on));
        self.outside_begin_end()?;
        self.st.depth.mask = on;
        Ok(())
    }

    /// glColorMask.
    pub fn color_mask(&mut self, r: bool, g: bool, b: bool, a: bool) -> GlResult {
        compile!(self, |c| c.color_mask(r, g, b, a));
        self.outside_begin_end()?;
        self.st.color.mask = [r, g, b, a];
        Ok(())
    }

    /// glScissor: GL_INVALID_VALUE for a negative width or height.
    pub fn scissor(&mut self, x: i32, y: i32, w: i32, h: i32) -> GlResult {
        compile!(self, |c| c.scissor(x, y, w, h));
        self.outside_begin_end()?;
        if w < 0 || h < 0 {
            return Err(Error::InvalidValue);
        }
        self.st.scissor = crate::state::Scissor { x, y, w, h };
        Ok(())
    }

    /// glCullFace.
    pub fn cull_face(&mut self, f: Face) -> GlResult {
        compile!(self, |c| c.cull_face(f));
        self.outside_begin_end()?;
        self.st.polygon.cull_face = f;
        Ok(())
    }

    /// glFrontFace.
    pub fn front_face(&mut self, f: FrontFace) -> GlResult {
        compile!(self, |c| c.front_face(f));
        self.outside_begin_end()?;
        self.st.polygon.front_face = f;
        Ok(())
    }

    /// glShadeModel.
    pub fn shade_model(&mut self, m: ShadeModel) -> GlResult {
        compile!(self, |c| c.shade_model(m));
        self.outside_begin_end()?;
        self.st.polygon.shade_model = m;
        Ok(())
    }

    /// glBlendFunc (GL 1.5 §4.1.8). GL_SRC_ALPHA_SATURATE is a source
    /// factor only; the constant-colour factors need glBlendColor, which is
    /// not implemented yet (GL_INVALID_OPERATION rather than a silent
    /// wrong blend).
    pub fn blend_func(&mut self, src: BlendFactor, dst: BlendFactor) -> GlResult {
        compile!(self, |c| c.blend_func(src, dst));
        self.blend_func_separate(src, dst, src, dst)
    }

    /// glBlendFuncSeparate (GL 1.4): GL_SRC_ALPHA_SATURATE is a source
    /// factor only (GL_INVALID_ENUM as a destination, GL 1.5 table 4.2).
    pub fn blend_func_separate(
        &mut self,
        src_rgb: BlendFactor,
        dst_rgb: BlendFactor,
        src_alpha: BlendFactor,
        dst_alpha: BlendFactor,
    ) -> GlResult {
        compile!(self, |c| c
            .blend_func_separate(src_rgb, dst_rgb, src_alpha, dst_alpha));
        self.outside_begin_end()?;
        if dst_rgb == BlendFactor::SrcAlphaSaturate || dst_alpha == BlendFactor::SrcAlphaSaturate {
            return Err(Error::InvalidEnum);
        }
        let c = &mut self.st.color;
        c.blend_src = src_rgb;
        c.blend_dst = dst_rgb;
        c.blend_src_alpha = src_alpha;
        c.blend_dst_alpha = dst_alpha;
        Ok(())
    }

    /// glBlendEquation (GL 1.4): GL_FUNC_ADD, GL_FUNC_SUBTRACT,
    /// GL_FUNC_REVERSE_SUBTRACT, GL_MIN, GL_MAX; else GL_INVALID_ENUM.
    pub fn blend_equation(&mut self, mode: u32) -> GlResult {
        compile!(self, |c| c.blend_equation(mode));
        use crate::raster::fragment::BlendEq;
        self.outside_begin_end()?;
        self.st.color.blend_eq = match mode {
            GL_FUNC_ADD => BlendEq::Add,
            GL_FUNC_SUBTRACT => BlendEq::Subtract,
            GL_FUNC_REVERSE_SUBTRACT => BlendEq::ReverseSubtract,
            GL_MIN => BlendEq::Min,
            GL_MAX => BlendEq::Max,
            _ => return Err(Error::InvalidEnum),
        };
        Ok(())
    }

    /// glBlendColor (GL 1.4): clamped to [0,1].
    pub fn blend_color(&mut self, r: f32, g: f32, b: f32, a: f32) -> GlResult {
        compile!(self, |c| c.blend_color(r, g, b, a));
        self.outside_begin_end()?;
        self.st.color.blend_color = [r, g, b, a].map(|x| x.clamp(0.0, 1.0));
        Ok(())
    }

    /// glHint.
    pub fn hint(&mut self, target: HintTarget, mode: HintMode) -> GlResult {
        compile!(self, |c| c.hint(target, mode));
        self.outside_begin_end()?;
        let h = &mut self.st.hints;
        match target {
            HintTarget::PerspectiveCorrection => h.perspective_correction = mode,
            HintTarget::PointSmooth => h.point_smooth = mode,
            HintTarget::LineSmooth => h.line_smooth = mode,
            HintTarget::PolygonSmooth => h.polygon_smooth = mode,
            HintTarget::Fog => h.fog = mode,
            HintTarget::GenerateMipmap => h.generate_mipmap = mode,
            HintTarget::TextureCompression => h.texture_compression = mode,
        }
        Ok(())
    }

    /// glClearColor: values clamped to [0,1] (GL 1.5 §4.2.3).
    pub fn clear_color(&mut self, r: f32, g: f32, b: f32, a: f32) {
        compile!(self, |c| c.clear_color(r, g, b, a));
        if self.begin.is_some() {
            self.record_error(Error::InvalidOperation);
            return;
        }
        self.st.color.clear = [r, g, b, a].map(|c| c.clamp(0.0, 1.0));
    }

    /// glClearDepth: clamped to [0,1].
    pub fn clear_depth(&mut self, d: f64) -> GlResult {
        compile!(self, |c| c.clear_depth(d));
        self.outside_begin_end()?;
        self.st.depth.clear = d.clamp(0.0, 1.0);
        Ok(())
    }

    /// glClearStencil.
    pub fn clear_stencil(&mut self, s: i32) -> GlResult {
        compile!(self, |c| c.clear_stencil(s));
        self.outside_begin_end()?;
        self.st.stencil.clear = s;
        Ok(())
    }

    /// glClearIndex (stored; softgl contexts are RGBA).
    pub fn clear_index(&mut self, c: f32) -> GlResult {
        compile!(self, |g| g.clear_index(c));
        self.outside_begin_end()?;
        self.st.color.clear_index = c;
        Ok(())
    }

    /// glClear: GL_INVALID_VALUE for bits other than colour, depth, stencil
    /// and accumulation. Honours the scissor and the write masks.
    pub fn clear(&mut self, mask: u32) -> GlResult {
        compile!(self, |c| c.clear(mask));
        self.outside_begin_end()?;
        let all =
            GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT;
        if mask & !all != 0 {
            return Err(Error::InvalidValue);
        }
        if mask & GL_ACCUM_BUFFER_BIT != 0 {
            self.clear_accum_buffer();
        }
        let fs = self.frag_state();
        let color = if mask & GL_COLOR_BUFFER_BIT != 0 && fs.color_mask != 0 {
            Some((pack_rgba(self.st.color.clear.map(unorm8)), fs.color_mask))
        } else {
            None
        };
        let depth =
            if mask & GL_DEPTH_BUFFER_BIT != 0 && self.fb.depth_bits > 0 && self.st.depth.mask {
                Some(unorm24(self.st.depth.clear as f32))
            } else {
                None
            };
        let stencil = if mask & GL_STENCIL_BUFFER_BIT != 0 && self.fb.stencil_bits > 0 {
            // glClear honours glStencilMask (§4.2.3).
            Some((
                (self.st.stencil.clear & 0xff) as u8,
                self.st.stencil.write_mask as u8,
            ))
        } else {
            None
        };
        if color.is_none() && depth.is_none() && stencil.is_none() {
            return Ok(());
        }
        let rect = self.draw_rect(false);
        self.scene.add_clear(Clear {
            rect,
            color,
            depth,
            stencil,
        });
        self.maybe_flush();
        Ok(())
    }

    /// glFlush: softgl completes the drawing (OSMesa makes the image
    /// visible in the caller's buffer at this point).
    pub fn flush(&mut self) -> GlResult {
        self.outside_begin_end()?;
        self.flush_scene();
        Ok(())
    }

    /// glFinish.
    pub fn finish(&mut self) -> GlResult {
        self.flush()
    }
}

impl Context {
    /// glAlphaFunc (GL 1.5 §4.1.4): the reference is clamped to [0,1].
    pub fn alpha_func(&mut self, func: CompareFunc, reference: f32) -> GlResult {
        compile!(self, |c| c.alpha_func(func, reference));
        self.outside_begin_end()?;
        self.st.color.alpha_func = func;
        self.st.color.alpha_ref = reference.clamp(0.0, 1.0);
        Ok(())
    }
}

impl Context {
    /// glLogicOp (GL 1.5 §4.1.10): GL_INVALID_ENUM for a value outside
    /// GL_CLEAR..GL_SET.
    pub fn logic_op(&mut self, opcode: u32) -> GlResult {
        compile!(self, |c| c.logic_op(opcode));
        self.outside_begin_end()?;
        self.st.color.logic_op =
            crate::raster::fragment::LogicOp::from_gl(opcode).ok_or(Error::InvalidEnum)?;
        Ok(())
    }

    /// glPolygonOffset (GL 1.5 §3.5.5).
    pub fn polygon_offset(&mut self, factor: f32, units: f32) -> GlResult {
        compile!(self, |c| c.polygon_offset(factor, units));
        self.outside_begin_end()?;
        self.st.polygon.offset_factor = factor;
        self.st.polygon.offset_units = units;
        Ok(())
    }
}

impl Context {
    /// glStencilFunc (GL 1.5 §4.1.5): the reference is clamped to the
    /// 8-bit buffer's range (at once, as Mesa does, so glGet reports it
    /// clamped).
    pub fn stencil_func(&mut self, func: CompareFunc, reference: i32, mask: u32) -> GlResult {
        compile!(self, |c| c.stencil_func(func, reference, mask));
        self.outside_begin_end()?;
        let s = &mut self.st.stencil;
        s.func = func;
        s.reference = reference.clamp(0, 255);
        s.value_mask = mask;
        Ok(())
    }

    /// glStencilOp: stencil fail, depth fail, depth pass; each KEEP, ZERO,
    /// REPLACE, INCR, DECR, INVERT, INCR_WRAP or DECR_WRAP, else
    /// GL_INVALID_ENUM.
    pub fn stencil_op(&mut self, sfail: u32, dpfail: u32, dppass: u32) -> GlResult {
        compile!(self, |c| c.stencil_op(sfail, dpfail, dppass));
        use crate::raster::fragment::StencilOp;
        self.outside_begin_end()?;
        let op = |v| StencilOp::from_gl(v).ok_or(Error::InvalidEnum);
        let ops = [op(sfail)?, op(dpfail)?, op(dppass)?];
        self.st.stencil.ops = ops;
        Ok(())
    }

    /// glStencilMask.
    pub fn stencil_mask(&mut self, mask: u32) -> GlResult {
        compile!(self, |c| c.stencil_mask(mask));
        self.outside_begin_end()?;
        self.st.stencil.write_mask = mask;
        Ok(())
    }
}

impl Context {
    /// glPointSize (GL 1.5 §3.3): GL_INVALID_VALUE unless size > 0.
    /// Non-antialiased points are squares of the size rounded (half down).
    /// glSampleCoverage (§4.1.3): the value clamped to [0, 1]. With no
    /// multisample buffer it has no effect on fragments.
    pub fn sample_coverage(&mut self, value: f32, invert: bool) -> GlResult {
        compile!(self, |c| c.sample_coverage(value, invert));
        self.outside_begin_end()?;
        self.st.multisample.coverage_value = value.clamp(0.0, 1.0);
        self.st.multisample.coverage_invert = invert;
        Ok(())
    }

    pub fn point_size(&mut self, size: f32) -> GlResult {
        compile!(self, |c| c.point_size(size));
        self.outside_begin_end()?;
        if size.is_nan() || size <= 0.0 {
            return Err(Error::InvalidValue);
        }
        self.st.raster.point_size = size;
        Ok(())
    }
}
