//! State queries (GL 1.5 §6.1): glGet{Boolean,Integer,Float,Double}v,
//! glIsEnabled, glGetString, with the conversions of §6.1.2.

use crate::context::Context;
use crate::enums::{Cap, HintMode, MatrixMode, StringName};
use crate::error::{Error, GlResult};
use crate::gl::*;
use crate::math::Mat4;
use crate::state::PixelStore;

/// How a queried value converts between the four glGet types (GL 1.5 §6.1.2).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GetKind {
    Bool,
    Int,
    Enum,
    Float,
    /// Colours, normals, depth range and clear depth: mapped linearly to
    /// the full integer range by glGetIntegerv.
    Normalized,
}

/// glGetString values.
pub const VENDOR: &str = "softgl\0";
pub const RENDERER: &str = "softgl tiled software rasterizer\0";
pub const VERSION: &str = "1.5 softgl 0.1.0\0";
/// Extensions whose functionality is GL 1.5 core here and that add no
/// entry points of their own (so a program that checks the string finds
/// what it needs, and never a suffixed function softgl lacks).
pub const EXTENSIONS: &str = "GL_ARB_depth_texture GL_ARB_shadow GL_ARB_texture_border_clamp \
GL_ARB_texture_cube_map GL_ARB_texture_env_add GL_ARB_texture_env_combine \
GL_ARB_texture_env_crossbar GL_ARB_texture_env_dot3 GL_ARB_texture_mirrored_repeat \
GL_ARB_texture_non_power_of_two GL_EXT_bgra GL_EXT_packed_pixels GL_EXT_rescale_normal \
GL_EXT_separate_specular_color GL_EXT_texture_edge_clamp GL_EXT_texture_env_add \
GL_EXT_texture_env_combine GL_EXT_texture_env_dot3 GL_EXT_texture_lod_bias \
GL_SGIS_generate_mipmap GL_SGIS_texture_edge_clamp GL_SGIS_texture_lod\0";

impl Context {
    /// glGetString (the string has a trailing NUL for the C ABI).
    pub fn get_string(&self, name: StringName) -> GlResult<&'static str> {
        self.outside_begin_end()?;
        Ok(match name {
            StringName::Vendor => VENDOR,
            StringName::Renderer => RENDERER,
            StringName::Version => VERSION,
            StringName::Extensions => EXTENSIONS,
        })
    }

    /// glIsEnabled. Valid capabilities softgl does not implement cannot be
    /// enabled, so they report false; unknown values are GL_INVALID_ENUM.
    pub fn is_enabled_raw(&self, cap: u32) -> GlResult<bool> {
        self.outside_begin_end()?;
        if let Ok(a) = crate::array::ClientArray::try_from(cap) {
            return Ok(self.is_client_state_enabled(a));
        }
        match Cap::try_from(cap) {
            Ok(c) => Ok(self.is_enabled(c)),
            Err(Error::InvalidOperation) => Ok(false),
            Err(e) => Err(e),
        }
    }

    /// The value(s) of `pname` as doubles, with their conversion kind.
    pub fn get(&self, pname: u32) -> GlResult<(GetKind, Vec<f64>)> {
        use GetKind::*;
        self.outside_begin_end()?;
        let st = &self.st;
        let b = |v: bool| if v { 1.0 } else { 0.0 };
        let e = |v: u32| v as f64;
        let f4 = |v: [f32; 4]| v.iter().map(|&x| x as f64).collect::<Vec<_>>();
        let mat = |m: &Mat4| m.0.iter().map(|&x| x as f64).collect::<Vec<_>>();
        let hint = |h: HintMode| h.gl() as f64;
        let t = &st.transform;
        if let Some(v) = pixel_store_get(&st.pack, &st.unpack, pname) {
            return Ok(v);
        }
        if let Some(v) = st.transfer.get(pname) {
            let kind = match pname {
                GL_MAP_COLOR | GL_MAP_STENCIL => Bool,
                GL_INDEX_SHIFT | GL_INDEX_OFFSET => Int,
                _ => Float,
            };
            return Ok((kind, vec![v]));
        }
        if (GL_PIXEL_MAP_I_TO_I_SIZE..=GL_PIXEL_MAP_A_TO_A_SIZE).contains(&pname) {
            // The size pnames follow the map enums in the same order.
            let i = (pname - GL_PIXEL_MAP_I_TO_I_SIZE) as usize;
            return Ok((Int, vec![st.transfer.maps[i].len() as f64]));
        }
        if let Some(v) = self.get_array_state(pname) {
            return Ok(v);
        }
        if let Some(v) = self.eval_get(pname) {
            return Ok(v);
        }
        if let Some(v) = self.render_mode_get(pname) {
            return Ok(v);
        }
        if pname == GL_MAX_PIXEL_MAP_TABLE {
            return Ok((Int, vec![crate::pixel::transfer::MAX_MAP as f64]));
        }
        // GL 1.5 §6.2: state queried with IsEnabled can also be queried with
        // Get*; the capabilities softgl cannot enable are always false.
        match Cap::try_from(pname) {
            Ok(cap) => return Ok((Bool, vec![b(self.is_enabled(cap))])),
            Err(Error::InvalidOperation) => return Ok((Bool, vec![0.0])),
            Err(_) => {}
        }
        Ok(match pname {
            GL_CURRENT_COLOR => (Normalized, f4(st.current.color)),
            GL_CURRENT_NORMAL => (
                Normalized,
                st.current.normal.iter().map(|&x| x as f64).collect(),
            ),
            GL_CURRENT_TEXTURE_COORDS => (Float, f4(st.current.texcoord[st.texture.active])),
            GL_CURRENT_INDEX => (Float, vec![st.current.index as f64]),
            GL_EDGE_FLAG => (Bool, vec![b(st.current.edge_flag)]),
            GL_MATRIX_MODE => (Enum, vec![e(t.mode.gl())]),
            GL_MODELVIEW_MATRIX => (Float, mat(t.modelview.top())),
            GL_PROJECTION_MATRIX => (Float, mat(t.projection.top())),
            GL_TEXTURE_MATRIX => (Float, mat(t.texture[st.texture.active].top())),
            GL_TRANSPOSE_MODELVIEW_MATRIX => (Float, mat(&t.modelview.top().transpose())),
            GL_TRANSPOSE_PROJECTION_MATRIX => (Float, mat(&t.projection.top().transpose())),
            GL_TRANSPOSE_TEXTURE_MATRIX => {
                (Float, mat(&t.texture[st.texture.active].top().transpose()))
            }
            GL_MODELVIEW_STACK_DEPTH => (Int, vec![t.modelview.stack.len() as f64]),
            GL_PROJECTION_STACK_DEPTH => (Int, vec![t.projection.stack.len() as f64]),
            GL_TEXTURE_STACK_DEPTH => (Int, vec![t.texture[st.texture.active].stack.len() as f64]),
            GL_MAX_MODELVIEW_STACK_DEPTH => (Int, vec![t.modelview.max as f64]),
            GL_MAX_PROJECTION_STACK_DEPTH => (Int, vec![t.projection.max as f64]),
            GL_MAX_TEXTURE_STACK_DEPTH => (Int, vec![t.texture[0].max as f64]),
            GL_VIEWPORT => {
                let v = &st.viewport;
                (Int, vec![v.x as f64, v.y as f64, v.w as f64, v.h as f64])
            }
            GL_DEPTH_RANGE => (Normalized, vec![st.viewport.near, st.viewport.far]),
            GL_MAX_VIEWPORT_DIMS => (Int, vec![crate::state::MAX_VIEWPORT_DIM as f64; 2]),
            GL_CULL_FACE_MODE => (Enum, vec![e(st.polygon.cull_face.gl())]),
            GL_FRONT_FACE => (Enum, vec![e(st.polygon.front_face.gl())]),
            GL_SHADE_MODEL => (Enum, vec![e(st.polygon.shade_model.gl())]),
            GL_POLYGON_MODE => (Enum, st.polygon.mode.iter().map(|m| e(m.gl())).collect()),
            GL_MAX_CLIP_PLANES => (Int, vec![crate::clip_planes::MAX_CLIP_PLANES as f64]),
            GL_LIGHT_MODEL_AMBIENT => (Normalized, f4(st.light.model_ambient)),
            GL_LIGHT_MODEL_LOCAL_VIEWER => (Bool, vec![b(st.light.local_viewer)]),
            GL_LIGHT_MODEL_TWO_SIDE => (Bool, vec![b(st.light.two_side)]),
            GL_LIGHT_MODEL_COLOR_CONTROL => (
                Enum,
                vec![e(if st.light.separate_specular {
                    GL_SEPARATE_SPECULAR_COLOR
                } else {
                    GL_SINGLE_COLOR
                })],
            ),
            GL_COLOR_MATERIAL_FACE => (Enum, vec![e(st.light.color_material_face.gl())]),
            GL_COLOR_MATERIAL_PARAMETER => (Enum, vec![e(st.light.color_material_mode.gl())]),
            GL_MAX_LIGHTS => (Int, vec![crate::light::MAX_LIGHTS as f64]),
            GL_SAMPLE_COVERAGE_VALUE => (Float, vec![st.multisample.coverage_value as f64]),
            GL_SAMPLE_COVERAGE_INVERT => (Bool, vec![b(st.multisample.coverage_invert)]),
            // No multisample buffer (OSMesa buffers are single-sampled).
            GL_SAMPLE_BUFFERS | GL_SAMPLES => (Int, vec![0.0]),
            GL_LIST_BASE => (Int, vec![self.list_state().0 as f64]),
            GL_LIST_INDEX => (Int, vec![self.list_state().1 as f64]),
            GL_LIST_MODE => (Enum, vec![e(self.list_state().2)]),
            GL_MAX_LIST_NESTING => (Int, vec![crate::dlist::MAX_LIST_NESTING as f64]),
            GL_ATTRIB_STACK_DEPTH => (Int, vec![self.attrib.depths().0 as f64]),
            GL_CLIENT_ATTRIB_STACK_DEPTH => (Int, vec![self.attrib.depths().1 as f64]),
            GL_MAX_ATTRIB_STACK_DEPTH | GL_MAX_CLIENT_ATTRIB_STACK_DEPTH => {
                (Int, vec![crate::api::attrib::MAX_ATTRIB_STACK_DEPTH as f64])
            }
            GL_FOG_MODE => (
                Enum,
                vec![e(match st.fog.params.mode {
                    crate::raster::fragment::FogMode::Linear => GL_LINEAR,
                    crate::raster::fragment::FogMode::Exp => GL_EXP,
                    crate::raster::fragment::FogMode::Exp2 => GL_EXP2,
                })],
            ),
            GL_FOG_DENSITY => (Float, vec![st.fog.params.density as f64]),
            GL_FOG_START => (Float, vec![st.fog.params.start as f64]),
            GL_FOG_END => (Float, vec![st.fog.params.end as f64]),
            GL_FOG_INDEX => (Float, vec![st.fog.index as f64]),
            GL_FOG_COLOR => (Normalized, f4(st.fog.params.color)),
            GL_FOG_COORD_SRC => (
                Enum,
                vec![e(if st.fog.coord_src {
                    GL_FOG_COORD
                } else {
                    GL_FRAGMENT_DEPTH
                })],
            ),
            GL_CURRENT_FOG_COORD => (Float, vec![st.current.fog_coord as f64]),
            GL_MAX_TEXTURE_UNITS => (Int, vec![crate::texture::MAX_UNITS as f64]),
            GL_ACTIVE_TEXTURE => (Enum, vec![e(GL_TEXTURE0 + st.texture.active as u32)]),
            GL_CLIENT_ACTIVE_TEXTURE => {
                (Enum, vec![e(GL_TEXTURE0 + st.texture.client_active as u32)])
            }
            GL_TEXTURE_BINDING_1D
            | GL_TEXTURE_BINDING_2D
            | GL_TEXTURE_BINDING_3D
            | GL_TEXTURE_BINDING_CUBE_MAP => {
                let t = match pname {
                    GL_TEXTURE_BINDING_1D => 0,
                    GL_TEXTURE_BINDING_2D => 1,
                    GL_TEXTURE_BINDING_3D => 2,
                    _ => 3,
                };
                let name = st.texture.units[st.texture.active].bound[t];
                (Int, vec![name as f64])
            }
            GL_MAX_TEXTURE_SIZE | GL_MAX_CUBE_MAP_TEXTURE_SIZE => {
                (Int, vec![crate::texture::object::MAX_SIZE as f64])
            }
            GL_MAX_3D_TEXTURE_SIZE => (Int, vec![crate::texture::object::MAX_SIZE_3D as f64]),
            GL_MAX_TEXTURE_LOD_BIAS => (Float, vec![crate::texture::sample::MAX_LOD_BIAS as f64]),
            GL_NUM_COMPRESSED_TEXTURE_FORMATS => (Int, vec![0.0]),
            GL_COMPRESSED_TEXTURE_FORMATS => (Int, vec![]),
            GL_DEPTH_FUNC => (Enum, vec![e(st.depth.func.gl())]),
            GL_DEPTH_WRITEMASK => (Bool, vec![b(st.depth.mask)]),
            GL_DEPTH_CLEAR_VALUE => (Normalized, vec![st.depth.clear]),
            GL_COLOR_CLEAR_VALUE => (Normalized, f4(st.color.clear)),
            GL_COLOR_WRITEMASK => (Bool, st.color.mask.iter().map(|&m| b(m)).collect()),
            GL_INDEX_WRITEMASK => (Int, vec![st.color.index_mask as i32 as f64]),
            GL_INDEX_CLEAR_VALUE => (Float, vec![st.color.clear_index as f64]),
            GL_BLEND_SRC => (Enum, vec![e(st.color.blend_src.gl())]),
            GL_LOGIC_OP_MODE => (Enum, vec![e(st.color.logic_op.gl())]),
            GL_POLYGON_OFFSET_FACTOR => (Float, vec![st.polygon.offset_factor as f64]),
            GL_POLYGON_OFFSET_UNITS => (Float, vec![st.polygon.offset_units as f64]),
            GL_BLEND_SRC_RGB => (Enum, vec![e(st.color.blend_src.gl())]),
            GL_BLEND_DST_RGB => (Enum, vec![e(st.color.blend_dst.gl())]),
            GL_BLEND_SRC_ALPHA => (Enum, vec![e(st.color.blend_src_alpha.gl())]),
            GL_BLEND_DST_ALPHA => (Enum, vec![e(st.color.blend_dst_alpha.gl())]),
            GL_BLEND_COLOR => (Normalized, f4(st.color.blend_color)),
            GL_BLEND_EQUATION => {
                use crate::raster::fragment::BlendEq;
                (
                    Enum,
                    vec![e(match st.color.blend_eq {
                        BlendEq::Add => GL_FUNC_ADD,
                        BlendEq::Subtract => GL_FUNC_SUBTRACT,
                        BlendEq::ReverseSubtract => GL_FUNC_REVERSE_SUBTRACT,
                        BlendEq::Min => GL_MIN,
                        BlendEq::Max => GL_MAX,
                    })],
                )
            }
            GL_ALPHA_TEST_FUNC => (Enum, vec![e(st.color.alpha_func.gl())]),
            GL_ALPHA_TEST_REF => (Normalized, vec![st.color.alpha_ref as f64]),
            GL_BLEND_DST => (Enum, vec![e(st.color.blend_dst.gl())]),
            GL_STENCIL_CLEAR_VALUE => (Int, vec![st.stencil.clear as f64]),
            GL_STENCIL_FUNC => (Enum, vec![e(st.stencil.func.gl())]),
            GL_STENCIL_REF => (Int, vec![st.stencil.reference as f64]),
            GL_STENCIL_VALUE_MASK => (Int, vec![st.stencil.value_mask as f64]),
            GL_STENCIL_WRITEMASK => (Int, vec![st.stencil.write_mask as f64]),
            GL_STENCIL_FAIL => (Enum, vec![e(st.stencil.ops[0].gl())]),
            GL_STENCIL_PASS_DEPTH_FAIL => (Enum, vec![e(st.stencil.ops[1].gl())]),
            GL_STENCIL_PASS_DEPTH_PASS => (Enum, vec![e(st.stencil.ops[2].gl())]),
            GL_SCISSOR_BOX => {
                let s = &st.scissor;
                (Int, vec![s.x as f64, s.y as f64, s.w as f64, s.h as f64])
            }
            GL_PERSPECTIVE_CORRECTION_HINT => (Enum, vec![hint(st.hints.perspective_correction)]),
            GL_POINT_SMOOTH_HINT => (Enum, vec![hint(st.hints.point_smooth)]),
            GL_LINE_SMOOTH_HINT => (Enum, vec![hint(st.hints.line_smooth)]),
            GL_POLYGON_SMOOTH_HINT => (Enum, vec![hint(st.hints.polygon_smooth)]),
            GL_FOG_HINT => (Enum, vec![hint(st.hints.fog)]),
            GL_GENERATE_MIPMAP_HINT => (Enum, vec![hint(st.hints.generate_mipmap)]),
            GL_TEXTURE_COMPRESSION_HINT => (Enum, vec![hint(st.hints.texture_compression)]),
            GL_RED_BITS | GL_GREEN_BITS | GL_BLUE_BITS => (Int, vec![8.0]),
            GL_ALPHA_BITS => (Int, vec![self.alpha_bits as f64]),
            GL_DEPTH_BITS => (Int, vec![self.fb.depth_bits as f64]),
            GL_STENCIL_BITS => (Int, vec![self.fb.stencil_bits as f64]),
            GL_ACCUM_RED_BITS | GL_ACCUM_GREEN_BITS | GL_ACCUM_BLUE_BITS | GL_ACCUM_ALPHA_BITS => {
                (Int, vec![self.accum.bits() as f64])
            }
            GL_ACCUM_CLEAR_VALUE => (Normalized, f4(st.accum_clear)),
            // The current raster position (table 6.5).
            GL_CURRENT_RASTER_POSITION => (Float, f4(st.raster_pos.pos)),
            GL_CURRENT_RASTER_DISTANCE => (Float, vec![st.raster_pos.distance as f64]),
            GL_CURRENT_RASTER_COLOR => (Normalized, f4(st.raster_pos.color)),
            GL_CURRENT_RASTER_INDEX => (Float, vec![st.raster_pos.index as f64]),
            GL_CURRENT_RASTER_TEXTURE_COORDS => {
                (Float, f4(st.raster_pos.texcoord[st.texture.active]))
            }
            GL_CURRENT_RASTER_POSITION_VALID => (Bool, vec![b(st.raster_pos.valid)]),
            GL_ZOOM_X => (Float, vec![st.pixel_rect.zoom[0] as f64]),
            GL_ZOOM_Y => (Float, vec![st.pixel_rect.zoom[1] as f64]),
            GL_INDEX_BITS | GL_AUX_BUFFERS => (Int, vec![0.0]),
            // Table 6.20: all ones (glIndexMask is not implemented, and
            // colour-index mode does not exist here), as Mesa returns.
            GL_SUBPIXEL_BITS => (Int, vec![8.0]),
            GL_RGBA_MODE => (Bool, vec![1.0]),
            GL_INDEX_MODE | GL_DOUBLEBUFFER | GL_STEREO => (Bool, vec![0.0]),
            GL_DRAW_BUFFER => (Enum, vec![e(st.pixel_rect.draw_buffer)]),
            GL_READ_BUFFER => (Enum, vec![e(st.pixel_rect.read_buffer)]),
            _ => return self.get_lines_points(pname).ok_or(Error::InvalidEnum),
        })
    }

    /// glGetBooleanv: non-zero is true.
    pub fn get_booleans(&self, pname: u32) -> GlResult<Vec<bool>> {
        let (_, v) = self.get(pname)?;
        Ok(v.iter().map(|&x| x != 0.0).collect())
    }

    /// glGetIntegerv: floats round to nearest; normalized values map
    /// [-1,1] linearly onto the integer range (GL 1.5 §6.1.2).
    pub fn get_integers(&self, pname: u32) -> GlResult<Vec<i32>> {
        let (k, v) = self.get(pname)?;
        Ok(v.iter()
            .map(|&x| crate::api::convert::to_int(x, k == GetKind::Normalized))
            .collect())
    }

    /// glGetFloatv.
    pub fn get_floats(&self, pname: u32) -> GlResult<Vec<f32>> {
        Ok(self.get(pname)?.1.iter().map(|&x| x as f32).collect())
    }

    /// glGetDoublev.
    pub fn get_doubles(&self, pname: u32) -> GlResult<Vec<f64>> {
        Ok(self.get(pname)?.1)
    }

    /// Number of values glGet returns for `pname` (for the C ABI's buffers).
    pub fn get_count(&self, pname: u32) -> Option<usize> {
        self.get(pname).ok().map(|(_, v)| v.len())
    }

    /// The matrix stack depth for `mode` (1 = only the current matrix).
    pub fn matrix_stack_depth(&self, mode: MatrixMode) -> usize {
        let t = &self.st.transform;
        match mode {
            MatrixMode::Modelview => t.modelview.stack.len(),
            MatrixMode::Projection => t.projection.stack.len(),
            MatrixMode::Texture => t.texture[self.st.texture.active].stack.len(),
        }
    }
}

fn pixel_store_get(
    pack: &PixelStore,
    unpack: &PixelStore,
    pname: u32,
) -> Option<(GetKind, Vec<f64>)> {
    use GetKind::*;
    let one = |ps: &PixelStore, which: u32| -> (GetKind, Vec<f64>) {
        match which {
            0 => (Bool, vec![ps.swap_bytes as u8 as f64]),
            1 => (Bool, vec![ps.lsb_first as u8 as f64]),
            2 => (Int, vec![ps.row_length as f64]),
            3 => (Int, vec![ps.image_height as f64]),
            4 => (Int, vec![ps.skip_rows as f64]),
            5 => (Int, vec![ps.skip_pixels as f64]),
            6 => (Int, vec![ps.skip_images as f64]),
            _ => (Int, vec![ps.alignment as f64]),
        }
    };
    let packs = [
        GL_PACK_SWAP_BYTES,
        GL_PACK_LSB_FIRST,
        GL_PACK_ROW_LENGTH,
        GL_PACK_IMAGE_HEIGHT,
        GL_PACK_SKIP_ROWS,
        GL_PACK_SKIP_PIXELS,
        GL_PACK_SKIP_IMAGES,
        GL_PACK_ALIGNMENT,
    ];
    let unpacks = [
        GL_UNPACK_SWAP_BYTES,
        GL_UNPACK_LSB_FIRST,
        GL_UNPACK_ROW_LENGTH,
        GL_UNPACK_IMAGE_HEIGHT,
        GL_UNPACK_SKIP_ROWS,
        GL_UNPACK_SKIP_PIXELS,
        GL_UNPACK_SKIP_IMAGES,
        GL_UNPACK_ALIGNMENT,
    ];
    if let Some(i) = packs.iter().position(|&p| p == pname) {
        return Some(one(pack, i as u32));
    }
    unpacks
        .iter()
        .position(|&p| p == pname)
        .map(|i| one(unpack, i as u32))
}
