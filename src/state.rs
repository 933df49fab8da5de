//! GL state, grouped as the spec's attribute groups (GL 1.5 §6.2, tables
//! 6.5–6.31). Only state that softgl implements lives here; every field is
//! reachable through glGet.

use crate::enums::*;
use crate::math::Mat4;

/// Maximum depth of the modelview stack (GL_MAX_MODELVIEW_STACK_DEPTH, Mesa: 32).
pub const MAX_MODELVIEW_DEPTH: usize = 32;
/// GL_MAX_PROJECTION_STACK_DEPTH (Mesa: 32).
pub const MAX_PROJECTION_DEPTH: usize = 32;
/// GL_MAX_TEXTURE_STACK_DEPTH (Mesa: 10).
pub const MAX_TEXTURE_DEPTH: usize = 10;
/// GL_MAX_TEXTURE_UNITS: 4 (GL 1.5 requires 2; llvmpipe offers 8). Each
/// unit's coordinates are interpolated attributes of every primitive.
pub const MAX_TEXTURE_UNITS: usize = crate::raster::setup::TEX_UNITS;
/// GL_MAX_VIEWPORT_DIMS (as Mesa 22 llvmpipe reports).
pub const MAX_VIEWPORT_DIM: i32 = 16384;

/// Current values (the "current" group, table 6.5).
#[derive(Clone, Debug)]
pub struct Current {
    pub color: [f32; 4],
    pub normal: [f32; 3],
    pub texcoord: [[f32; 4]; MAX_TEXTURE_UNITS],
    pub index: f32,
    pub edge_flag: bool,
    /// The current fog coordinate (GL 1.4, §2.7).
    pub fog_coord: f32,
    /// The current secondary colour (§2.7; alpha is always 1).
    pub secondary_color: [f32; 4],
}

impl Default for Current {
    fn default() -> Self {
        Current {
            color: [1.0; 4],
            normal: [0.0, 0.0, 1.0],
            texcoord: [[0.0, 0.0, 0.0, 1.0]; MAX_TEXTURE_UNITS],
            index: 1.0,
            edge_flag: true,
            fog_coord: 0.0,
            secondary_color: [0.0, 0.0, 0.0, 1.0],
        }
    }
}

/// A matrix stack (GL 1.5 §2.11.2). `stack.last()` is the current matrix.
#[derive(Clone, Debug)]
pub struct MatrixStack {
    pub stack: Vec<Mat4>,
    pub max: usize,
}

impl MatrixStack {
    pub fn new(max: usize) -> Self {
        MatrixStack {
            stack: vec![Mat4::IDENTITY],
            max,
        }
    }
    #[inline]
    pub fn top(&self) -> &Mat4 {
        self.stack.last().expect("matrix stack never empty")
    }
    #[inline]
    pub fn top_mut(&mut self) -> &mut Mat4 {
        self.stack.last_mut().expect("matrix stack never empty")
    }
}

/// The transform group (table 6.7), plus the stacks themselves.
#[derive(Clone, Debug)]
pub struct Transform {
    pub mode: MatrixMode,
    pub modelview: MatrixStack,
    pub projection: MatrixStack,
    /// One texture matrix stack per unit (the active unit's is current:
    /// `State::texture.active`).
    pub texture: Vec<MatrixStack>,
    /// User clip planes (§2.12).
    pub clip: crate::clip_planes::ClipPlanes,
}

impl Default for Transform {
    fn default() -> Self {
        Transform {
            mode: MatrixMode::Modelview,
            modelview: MatrixStack::new(MAX_MODELVIEW_DEPTH),
            projection: MatrixStack::new(MAX_PROJECTION_DEPTH),
            texture: (0..MAX_TEXTURE_UNITS)
                .map(|_| MatrixStack::new(MAX_TEXTURE_DEPTH))
                .collect(),
            clip: Default::default(),
        }
    }
}

/// Viewport and depth range (the viewport group, table 6.8).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Viewport {
    pub x: i32,
    pub y: i32,
    pub w: i32,
    pub h: i32,
    pub near: f64,
    pub far: f64,
}

/// Enables that softgl implements (table 6.x "enable" group).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Enables {
    pub alpha_test: bool,
    pub depth_test: bool,
    pub cull_face: bool,
    pub scissor_test: bool,
    pub blend: bool,
    pub dither: bool,
    /// GL_COLOR_SUM (§3.9).
    pub color_sum: bool,
}

impl Default for Enables {
    fn default() -> Self {
        Enables {
            alpha_test: false,
            depth_test: false,
            cull_face: false,
            scissor_test: false,
            blend: false,
            dither: true,
            color_sum: false,
        }
    }
}

/// Polygon group (table 6.12) and shading.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Polygon {
    pub cull_face: Face,
    pub front_face: FrontFace,
    pub shade_model: ShadeModel,
    /// glPolygonOffset factor and units, and the FILL/LINE/POINT enables.
    pub offset_factor: f32,
    pub offset_units: f32,
    pub offset: [bool; 3],
    /// glPolygonMode of front and back faces (§3.5.4).
    pub mode: [PolygonMode; 2],
    /// GL_POLYGON_SMOOTH (state only: llvmpipe draws such polygons aliased).
    pub smooth: bool,
    /// GL_POLYGON_STIPPLE and the pattern (table 6.13, polygon stipple).
    pub stipple: crate::raster::stipple::Stipple,
}

impl Default for Polygon {
    fn default() -> Self {
        Polygon {
            cull_face: Face::Back,
            front_face: FrontFace::Ccw,
            shade_model: ShadeModel::Smooth,
            offset_factor: 0.0,
            offset_units: 0.0,
            offset: [false; 3],
            mode: [PolygonMode::Fill; 2],
            smooth: false,
            stipple: Default::default(),
        }
    }
}

/// Depth buffer group (table 6.21, depth part).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Depth {
    pub func: CompareFunc,
    pub mask: bool,
    pub clear: f64,
}

impl Default for Depth {
    fn default() -> Self {
        Depth {
            func: CompareFunc::Less,
            mask: true,
            clear: 1.0,
        }
    }
}

/// Color-buffer group (table 6.21, colour part).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ColorBuffer {
    /// GL_COLOR_LOGIC_OP and GL_INDEX_LOGIC_OP enables, glLogicOp.
    pub logic_op_enabled: bool,
    pub index_logic_op_enabled: bool,
    pub logic_op: crate::raster::fragment::LogicOp,
    pub clear: [f32; 4],
    pub clear_index: f32,
    /// glIndexMask (state only: no colour-index buffer).
    pub index_mask: u32,
    pub mask: [bool; 4],
    pub blend_src: BlendFactor,
    pub blend_dst: BlendFactor,
    /// glBlendFuncSeparate's alpha factors (glBlendFunc sets both pairs).
    pub blend_src_alpha: BlendFactor,
    pub blend_dst_alpha: BlendFactor,
    pub blend_eq: crate::raster::fragment::BlendEq,
    /// glBlendColor, clamped to [0,1].
    pub blend_color: [f32; 4],
    /// glAlphaFunc (the reference clamped to [0,1]).
    pub alpha_func: CompareFunc,
    pub alpha_ref: f32,
}

impl Default for ColorBuffer {
    fn default() -> Self {
        ColorBuffer {
            logic_op_enabled: false,
            index_logic_op_enabled: false,
            logic_op: crate::raster::fragment::LogicOp::Copy,
            clear: [0.0; 4],
            clear_index: 0.0,
            index_mask: !0,
            mask: [true; 4],
            blend_src: BlendFactor::One,
            blend_dst: BlendFactor::Zero,
            blend_src_alpha: BlendFactor::One,
            blend_dst_alpha: BlendFactor::Zero,
            blend_eq: crate::raster::fragment::BlendEq::Add,
            blend_color: [0.0; 4],
            alpha_func: CompareFunc::Always,
            alpha_ref: 0.0,
        }
    }
}

/// The stencil group (table 6.21, stencil part).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Stencil {
    pub clear: i32,
    pub enabled: bool,
    pub func: CompareFunc,
    pub reference: i32,
    pub value_mask: u32,
    pub write_mask: u32,
    /// Stencil fail, depth fail, depth pass.
    pub ops: [crate::raster::fragment::StencilOp; 3],
}

impl Default for Stencil {
    fn default() -> Self {
        use crate::raster::fragment::StencilOp::Keep;
        Stencil {
            clear: 0,
            enabled: false,
            func: CompareFunc::Always,
            reference: 0,
            // All ones of the 8-bit buffer, as Mesa reports them.
            value_mask: 0xff,
            write_mask: 0xff,
            ops: [Keep; 3],
        }
    }
}

/// Scissor box.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Scissor {
    pub x: i32,
    pub y: i32,
    pub w: i32,
    pub h: i32,
}

/// Hints (table 6.30).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Hints {
    pub perspective_correction: HintMode,
    pub point_smooth: HintMode,
    pub line_smooth: HintMode,
    pub polygon_smooth: HintMode,
    pub fog: HintMode,
    pub generate_mipmap: HintMode,
    pub texture_compression: HintMode,
}

impl Default for Hints {
    fn default() -> Self {
        let d = HintMode::DontCare;
        Hints {
            perspective_correction: d,
            point_smooth: d,
            line_smooth: d,
            polygon_smooth: d,
            fog: d,
            generate_mipmap: d,
            texture_compression: d,
        }
    }
}

/// glPixelStore parameters for one direction (pack or unpack), table 6.16.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PixelStore {
    pub swap_bytes: bool,
    pub lsb_first: bool,
    pub row_length: i32,
    pub image_height: i32,
    pub skip_rows: i32,
    pub skip_pixels: i32,
    pub skip_images: i32,
    pub alignment: i32,
}

impl Default for PixelStore {
    fn default() -> Self {
        PixelStore {
            swap_bytes: false,
            lsb_first: false,
            row_length: 0,
            image_height: 0,
            skip_rows: 0,
            skip_pixels: 0,
            skip_images: 0,
            alignment: 4,
        }
    }
}

/// Point and line rasterization state (tables 6.11, 6.12).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Raster {
    pub point_size: f32,
    pub point_smooth: bool,
    /// glPointParameter.
    pub point: crate::raster::points::PointParams,
    pub line_width: f32,
    pub line_smooth: bool,
    pub line_stipple: bool,
    /// glLineStipple: repeat factor (clamped to 1..=256) and pattern.
    pub stipple_factor: u16,
    pub stipple_pattern: u16,
}

impl Default for Raster {
    fn default() -> Self {
        Raster {
            point_size: 1.0,
            point_smooth: false,
            point: Default::default(),
            line_width: 1.0,
            line_smooth: false,
            line_stipple: false,
            stipple_factor: 1,
            stipple_pattern: 0xFFFF,
        }
    }
}

/// The multisample group (table 6.14). There is never a multisample
/// buffer, so this is state only (§3.2.1).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Multisample {
    pub enabled: bool,
    pub alpha_to_coverage: bool,
    pub alpha_to_one: bool,
    pub coverage: bool,
    pub coverage_value: f32,
    pub coverage_invert: bool,
}

impl Default for Multisample {
    fn default() -> Self {
        Multisample {
            enabled: true,
            alpha_to_coverage: false,
            alpha_to_one: false,
            coverage: false,
            coverage_value: 1.0,
            coverage_invert: false,
        }
    }
}

/// All GL state of a context.
#[derive(Clone, Debug)]
pub struct State {
    pub current: Current,
    pub transform: Transform,
    pub viewport: Viewport,
    pub enables: Enables,
    pub polygon: Polygon,
    pub depth: Depth,
    pub color: ColorBuffer,
    pub stencil: Stencil,
    pub scissor: Scissor,
    pub hints: Hints,
    pub pack: PixelStore,
    pub unpack: PixelStore,
    pub raster: Raster,
    pub light: crate::light::Lighting,
    pub texture: crate::texture::Texturing,
    pub transfer: crate::pixel::transfer::PixelTransfer,
    pub fog: Fog,
    /// Evaluator maps, grids and enables (GL 1.5 §5.1).
    pub eval: crate::eval::EvalState,
    pub multisample: Multisample,
    /// The current raster position (§2.13).
    pub raster_pos: crate::api::RasterPos,
    /// glPixelZoom, glDrawBuffer, glReadBuffer.
    pub pixel_rect: crate::api::PixelRect,
    /// GL_ACCUM_CLEAR_VALUE.
    pub accum_clear: [f32; 4],
}

/// The fog group (table 6.13).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fog {
    pub enabled: bool,
    /// Mode, density, start, end and colour, as fragments use them.
    pub params: crate::raster::fragment::Fog,
    pub index: f32,
    /// GL_FOG_COORD_SRC is GL_FOG_COORD (else GL_FRAGMENT_DEPTH).
    pub coord_src: bool,
}

impl Default for Fog {
    fn default() -> Self {
        Fog {
            enabled: false,
            params: crate::raster::fragment::Fog {
                mode: crate::raster::fragment::FogMode::Exp,
                density: 1.0,
                start: 0.0,
                end: 1.0,
                color: [0.0; 4],
            },
            index: 0.0,
            coord_src: false,
        }
    }
}

impl State {
    pub fn new(width: i32, height: i32) -> Self {
        State {
            current: Current::default(),
            transform: Transform::default(),
            viewport: Viewport {
                x: 0,
                y: 0,
                w: width,
                h: height,
                near: 0.0,
                far: 1.0,
            },
            enables: Enables::default(),
            polygon: Polygon::default(),
            depth: Depth::default(),
            color: ColorBuffer::default(),
            stencil: Stencil::default(),
            scissor: Scissor {
                x: 0,
                y: 0,
                w: width,
                h: height,
            },
            hints: Hints::default(),
            pack: PixelStore::default(),
            unpack: PixelStore::default(),
            raster: Raster::default(),
            light: crate::light::Lighting::default(),
            texture: crate::texture::Texturing::default(),
            transfer: Default::default(),
            fog: Fog::default(),
            eval: Default::default(),
            multisample: Multisample::default(),
            raster_pos: Default::default(),
            pixel_rect: Default::default(),
            accum_clear: [0.0; 4],
        }
    }
}
