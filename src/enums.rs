//! GLenum → typed Rust enums. Decoding an unknown value gives
//! `Error::InvalidEnum`; the core never handles a raw GLenum past this point.

use crate::error::Error;
use crate::gl::*;

macro_rules! gl_enum {
    ($(#[$m:meta])* $name:ident { $($(#[$vm:meta])* $v:ident = $c:ident),+ $(,)? }) => {
        $(#[$m])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
        pub enum $name { $($(#[$vm])* $v),+ }
        impl TryFrom<u32> for $name {
            type Error = Error;
            fn try_from(v: u32) -> Result<Self, Error> {
                match v { $($c => Ok($name::$v),)+ _ => Err(Error::InvalidEnum) }
            }
        }
        impl $name {
            /// The GLenum value.
            pub fn gl(self) -> u32 { match self { $($name::$v => $c),+ } }
        }
    };
}
/// Modules with enums of their own (buffer.rs, array.rs) use it too.
pub(crate) use gl_enum;

gl_enum!(
    /// glBegin modes (GL 1.5 §2.6.1).
    Primitive {
        Points = GL_POINTS, Lines = GL_LINES, LineLoop = GL_LINE_LOOP, LineStrip = GL_LINE_STRIP,
        Triangles = GL_TRIANGLES, TriangleStrip = GL_TRIANGLE_STRIP, TriangleFan = GL_TRIANGLE_FAN,
        Quads = GL_QUADS, QuadStrip = GL_QUAD_STRIP, Polygon = GL_POLYGON,
    }
);

gl_enum!(
    /// glMatrixMode (GL 1.5 §2.11.2). GL_COLOR belongs to the imaging subset, which softgl lacks.
    MatrixMode { Modelview = GL_MODELVIEW, Projection = GL_PROJECTION, Texture = GL_TEXTURE }
);

gl_enum!(
    /// Comparison functions of the depth, alpha and stencil tests.
    CompareFunc {
        Never = GL_NEVER, Less = GL_LESS, Equal = GL_EQUAL, Lequal = GL_LEQUAL,
        Greater = GL_GREATER, Notequal = GL_NOTEQUAL, Gequal = GL_GEQUAL, Always = GL_ALWAYS,
    }
);

impl CompareFunc {
    #[inline]
    pub(crate) fn test<T: PartialOrd>(self, incoming: T, stored: T) -> bool {
        match self {
            CompareFunc::Never => false,
            CompareFunc::Less => incoming < stored,
            CompareFunc::Equal => incoming == stored,
            CompareFunc::Lequal => incoming <= stored,
            CompareFunc::Greater => incoming > stored,
            CompareFunc::Notequal => incoming != stored,
            CompareFunc::Gequal => incoming >= stored,
            CompareFunc::Always => true,
        }
    }
}

gl_enum!(
    /// A face selector (glCullFace, glMaterial, glPolygonMode).
    Face { Front = GL_FRONT, Back = GL_BACK, FrontAndBack = GL_FRONT_AND_BACK }
);

gl_enum!(
    /// glPolygonMode rasterization modes (GL 1.5 §3.5.4).
    PolygonMode { Point = GL_POINT, Line = GL_LINE, Fill = GL_FILL }
);

gl_enum!(
    /// glFrontFace.
    FrontFace { Cw = GL_CW, Ccw = GL_CCW }
);

gl_enum!(
    /// glShadeModel.
    ShadeModel { Flat = GL_FLAT, Smooth = GL_SMOOTH }
);

gl_enum!(
    /// Blend factors (GL 1.5 §4.1.8, table 4.2). The constant-colour factors
    /// decode, and glBlendFunc rejects them until glBlendColor exists.
    BlendFactor {
        Zero = GL_ZERO, One = GL_ONE, SrcColor = GL_SRC_COLOR, OneMinusSrcColor = GL_ONE_MINUS_SRC_COLOR,
        DstColor = GL_DST_COLOR, OneMinusDstColor = GL_ONE_MINUS_DST_COLOR,
        SrcAlpha = GL_SRC_ALPHA, OneMinusSrcAlpha = GL_ONE_MINUS_SRC_ALPHA,
        DstAlpha = GL_DST_ALPHA, OneMinusDstAlpha = GL_ONE_MINUS_DST_ALPHA,
        SrcAlphaSaturate = GL_SRC_ALPHA_SATURATE,
        ConstantColor = GL_CONSTANT_COLOR, OneMinusConstantColor = GL_ONE_MINUS_CONSTANT_COLOR,
        ConstantAlpha = GL_CONSTANT_ALPHA, OneMinusConstantAlpha = GL_ONE_MINUS_CONSTANT_ALPHA,
    }
);

gl_enum!(
    /// glHint targets.
    HintTarget {
        PerspectiveCorrection = GL_PERSPECTIVE_CORRECTION_HINT, PointSmooth = GL_POINT_SMOOTH_HINT,
        LineSmooth = GL_LINE_SMOOTH_HINT, PolygonSmooth = GL_POLYGON_SMOOTH_HINT, Fog = GL_FOG_HINT,
        GenerateMipmap = GL_GENERATE_MIPMAP_HINT, TextureCompression = GL_TEXTURE_COMPRESSION_HINT,
    }
);

gl_enum!(
    /// glHint modes.
    HintMode { DontCare = GL_DONT_CARE, Fastest = GL_FASTEST, Nicest = GL_NICEST }
);

gl_enum!(
    /// Client pixel formats (GL 1.5 table 3.6).
    PixelFormat {
        ColorIndex = GL_COLOR_INDEX, StencilIndex = GL_STENCIL_INDEX, DepthComponent = GL_DEPTH_COMPONENT,
        Red = GL_RED, Green = GL_GREEN, Blue = GL_BLUE, Alpha = GL_ALPHA, Rgb = GL_RGB, Rgba = GL_RGBA,
        Bgr = GL_BGR, Bgra = GL_BGRA, Luminance = GL_LUMINANCE, LuminanceAlpha = GL_LUMINANCE_ALPHA,
    }
);

gl_enum!(
    /// Client pixel types (GL 1.5 table 3.5), packed types included.
    PixelType {
        UnsignedByte = GL_UNSIGNED_BYTE, Byte = GL_BYTE, Bitmap = GL_BITMAP,
        UnsignedShort = GL_UNSIGNED_SHORT, Short = GL_SHORT, UnsignedInt = GL_UNSIGNED_INT,
        Int = GL_INT, Float = GL_FLOAT,
        UnsignedByte332 = GL_UNSIGNED_BYTE_3_3_2, UnsignedByte233Rev = GL_UNSIGNED_BYTE_2_3_3_REV,
        UnsignedShort565 = GL_UNSIGNED_SHORT_5_6_5, UnsignedShort565Rev = GL_UNSIGNED_SHORT_5_6_5_REV,
        UnsignedShort4444 = GL_UNSIGNED_SHORT_4_4_4_4, UnsignedShort4444Rev = GL_UNSIGNED_SHORT_4_4_4_4_REV,
        UnsignedShort5551 = GL_UNSIGNED_SHORT_5_5_5_1, UnsignedShort1555Rev = GL_UNSIGNED_SHORT_1_5_5_5_REV,
        UnsignedInt8888 = GL_UNSIGNED_INT_8_8_8_8, UnsignedInt8888Rev = GL_UNSIGNED_INT_8_8_8_8_REV,
        UnsignedInt1010102 = GL_UNSIGNED_INT_10_10_10_2, UnsignedInt2101010Rev = GL_UNSIGNED_INT_2_10_10_10_REV,
    }
);

gl_enum!(
    /// glGetString names.
    StringName { Vendor = GL_VENDOR, Renderer = GL_RENDERER, Version = GL_VERSION, Extensions = GL_EXTENSIONS }
);

/// Capabilities of glEnable/glDisable/glIsEnabled that softgl implements.
/// Other valid GL 1.5 capabilities are recognised by
/// [`Cap::is_known_unimplemented`] and answered with GL_INVALID_OPERATION.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Cap {
    DepthTest,
    CullFace,
    ScissorTest,
    Blend,
    Dither,
    /// GL_COLOR_SUM (§3.9).
    ColorSum,
    Lighting,
    /// GL_LIGHTi, i < GL_MAX_LIGHTS.
    Light(u8),
    ColorMaterial,
    Normalize,
    RescaleNormal,
    /// GL_TEXTURE_1D/2D/3D/CUBE_MAP of the active texture unit.
    Texture(crate::texture::object::TexTarget),
    /// GL_TEXTURE_GEN_S/T/R/Q (0..4) of the active texture unit.
    TexGen(u8),
    Fog,
    AlphaTest,
    ColorLogicOp,
    IndexLogicOp,
    /// GL_POLYGON_OFFSET_FILL, _LINE, _POINT (0, 1, 2).
    PolygonOffset(u8),
    StencilTest,
    /// GL_MAP1_* and GL_MAP2_* (§5.1).
    Map(crate::eval::MapTarget),
    /// GL_AUTO_NORMAL.
    AutoNormal,
    /// GL_CLIP_PLANEi, i < GL_MAX_CLIP_PLANES.
    ClipPlane(u8),
    PolygonStipple,
    PolygonSmooth,
    /// GL_MULTISAMPLE, GL_SAMPLE_ALPHA_TO_COVERAGE, GL_SAMPLE_ALPHA_TO_ONE,
    /// GL_SAMPLE_COVERAGE (§3.2.1, §4.1.3): state only, as the OSMesa
    /// buffer has no multisample buffer (GL_SAMPLE_BUFFERS is 0).
    Multisample,
    SampleAlphaToCoverage,
    SampleAlphaToOne,
    SampleCoverage,
    LineSmooth,
    LineStipple,
    PointSmooth,
}

impl TryFrom<u32> for Cap {
    type Error = Error;
    fn try_from(v: u32) -> Result<Self, Error> {
        Ok(match v {
            GL_DEPTH_TEST => Cap::DepthTest,
            GL_CULL_FACE => Cap::CullFace,
            GL_SCISSOR_TEST => Cap::ScissorTest,
            GL_BLEND => Cap::Blend,
            GL_DITHER => Cap::Dither,
            GL_COLOR_SUM => Cap::ColorSum,
            GL_LIGHTING => Cap::Lighting,
            GL_LIGHT0..=GL_LIGHT7 => Cap::Light((v - GL_LIGHT0) as u8),
            GL_COLOR_MATERIAL => Cap::ColorMaterial,
            GL_NORMALIZE => Cap::Normalize,
            GL_RESCALE_NORMAL => Cap::RescaleNormal,
            GL_TEXTURE_1D | GL_TEXTURE_2D | GL_TEXTURE_3D | GL_TEXTURE_CUBE_MAP => {
                Cap::Texture(crate::texture::object::TexTarget::try_from(v)?)
            }
            GL_FOG => Cap::Fog,
            GL_ALPHA_TEST => Cap::AlphaTest,
            GL_COLOR_LOGIC_OP => Cap::ColorLogicOp,
            GL_STENCIL_TEST => Cap::StencilTest,
            GL_INDEX_LOGIC_OP => Cap::IndexLogicOp,
            GL_POLYGON_OFFSET_FILL => Cap::PolygonOffset(0),
            GL_POLYGON_OFFSET_LINE => Cap::PolygonOffset(1),
            GL_POLYGON_OFFSET_POINT => Cap::PolygonOffset(2),
            GL_TEXTURE_GEN_S => Cap::TexGen(0),
            GL_TEXTURE_GEN_T => Cap::TexGen(1),
            GL_TEXTURE_GEN_R => Cap::TexGen(2),
            GL_TEXTURE_GEN_Q => Cap::TexGen(3),
            GL_MAP1_COLOR_4..=GL_MAP1_VERTEX_4 | GL_MAP2_COLOR_4..=GL_MAP2_VERTEX_4 => {
                Cap::Map(crate::eval::MapTarget::try_from(v)?)
            }
            GL_AUTO_NORMAL => Cap::AutoNormal,
            _ if (GL_CLIP_PLANE0..GL_CLIP_PLANE0 + crate::clip_planes::MAX_CLIP_PLANES as u32)
                .contains(&v) =>
            {
                Cap::ClipPlane((v - GL_CLIP_PLANE0) as u8)
            }
            GL_POLYGON_STIPPLE => Cap::PolygonStipple,
            GL_POLYGON_SMOOTH => Cap::PolygonSmooth,
            GL_MULTISAMPLE => Cap::Multisample,
            GL_SAMPLE_ALPHA_TO_COVERAGE => Cap::SampleAlphaToCoverage,
            GL_SAMPLE_ALPHA_TO_ONE => Cap::SampleAlphaToOne,
            GL_SAMPLE_COVERAGE => Cap::SampleCoverage,
            GL_LINE_SMOOTH => Cap::LineSmooth,
            GL_LINE_STIPPLE => Cap::LineStipple,
            GL_POINT_SMOOTH => Cap::PointSmooth,
            _ if Cap::is_known_unimplemented(v) => return Err(Error::InvalidOperation),
            _ => return Err(Error::InvalidEnum),
        })
    }
}

impl Cap {
    /// The GLenum of the capability.
    pub fn gl(self) -> u32 {
        match self {
            Cap::DepthTest => GL_DEPTH_TEST,
            Cap::CullFace => GL_CULL_FACE,
            Cap::ScissorTest => GL_SCISSOR_TEST,
            Cap::Blend => GL_BLEND,
            Cap::Dither => GL_DITHER,
            Cap::ColorSum => GL_COLOR_SUM,
            Cap::Lighting => GL_LIGHTING,
            Cap::Light(i) => GL_LIGHT0 + i as u32,
            Cap::ColorMaterial => GL_COLOR_MATERIAL,
            Cap::Normalize => GL_NORMALIZE,
            Cap::RescaleNormal => GL_RESCALE_NORMAL,
            Cap::Texture(t) => t.gl(),
            Cap::TexGen(i) => GL_TEXTURE_GEN_S + i as u32,
            Cap::Fog => GL_FOG,
            Cap::AlphaTest => GL_ALPHA_TEST,
            Cap::ColorLogicOp => GL_COLOR_LOGIC_OP,
            Cap::StencilTest => GL_STENCIL_TEST,
            Cap::IndexLogicOp => GL_INDEX_LOGIC_OP,
            Cap::Map(t) => t.gl(),
            Cap::AutoNormal => GL_AUTO_NORMAL,
            Cap::PolygonOffset(i) => [
                GL_POLYGON_OFFSET_FILL,
                GL_POLYGON_OFFSET_LINE,
                GL_POLYGON_OFFSET_POINT,
            ][i as usize % 3],
            Cap::ClipPlane(i) => GL_CLIP_PLANE0 + i as u32,
            Cap::PolygonStipple => GL_POLYGON_STIPPLE,
            Cap::PolygonSmooth => GL_POLYGON_SMOOTH,
            Cap::Multisample => GL_MULTISAMPLE,
            Cap::SampleAlphaToCoverage => GL_SAMPLE_ALPHA_TO_COVERAGE,
            Cap::SampleAlphaToOne => GL_SAMPLE_ALPHA_TO_ONE,
            Cap::SampleCoverage => GL_SAMPLE_COVERAGE,
            Cap::LineSmooth => GL_LINE_SMOOTH,
            Cap::LineStipple => GL_LINE_STIPPLE,
            Cap::PointSmooth => GL_POINT_SMOOTH,
        }
    }

    /// A GL 1.5 capability that softgl does not implement yet: enabling it
    /// would silently do nothing, so it is refused with GL_INVALID_OPERATION.
    /// None is left (GL_COLOR_SUM was the last).
    pub fn is_known_unimplemented(v: u32) -> bool {
        let _ = v;
        false
    }
}

gl_enum!(
    /// The material parameter(s) glColorMaterial makes track the current colour.
    ColorMaterialMode {
        Emission = GL_EMISSION, Ambient = GL_AMBIENT, Diffuse = GL_DIFFUSE,
        Specular = GL_SPECULAR, AmbientAndDiffuse = GL_AMBIENT_AND_DIFFUSE,
    }
);

/// A light source, `GL_LIGHT0 + i` (i < GL_MAX_LIGHTS).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Light(pub u8);

impl TryFrom<u32> for Light {
    type Error = Error;
    fn try_from(v: u32) -> Result<Self, Error> {
        match v {
            GL_LIGHT0..=GL_LIGHT7 => Ok(Light((v - GL_LIGHT0) as u8)),
            _ => Err(Error::InvalidEnum),
        }
    }
}

impl Light {
    pub fn gl(self) -> u32 {
        GL_LIGHT0 + self.0 as u32
    }
}

gl_enum!(
    /// glLight parameters.
    LightParam {
        Ambient = GL_AMBIENT, Diffuse = GL_DIFFUSE, Specular = GL_SPECULAR, Position = GL_POSITION,
        SpotDirection = GL_SPOT_DIRECTION, SpotExponent = GL_SPOT_EXPONENT, SpotCutoff = GL_SPOT_CUTOFF,
        ConstantAttenuation = GL_CONSTANT_ATTENUATION, LinearAttenuation = GL_LINEAR_ATTENUATION,
        QuadraticAttenuation = GL_QUADRATIC_ATTENUATION,
    }
);

impl LightParam {
    /// Values the parameter takes; the single-valued ones are the only
    /// ones glLightf/glLighti accept.
    pub fn count(self) -> usize {
        match self {
            LightParam::Ambient
            | LightParam::Diffuse
            | LightParam::Specular
            | LightParam::Position => 4,
            LightParam::SpotDirection => 3,
            _ => 1,
        }
    }
    /// Colours, whose integer forms map to [-1, 1] (glLight reference page).
    pub fn is_color(self) -> bool {
        matches!(
            self,
            LightParam::Ambient | LightParam::Diffuse | LightParam::Specular
        )
    }
}

gl_enum!(
    /// glMaterial parameters.
    MaterialParam {
        Ambient = GL_AMBIENT, Diffuse = GL_DIFFUSE, Specular = GL_SPECULAR, Emission = GL_EMISSION,
        Shininess = GL_SHININESS, AmbientAndDiffuse = GL_AMBIENT_AND_DIFFUSE,
        ColorIndexes = GL_COLOR_INDEXES,
    }
);

impl MaterialParam {
    pub fn count(self) -> usize {
        match self {
            MaterialParam::Shininess => 1,
            MaterialParam::ColorIndexes => 3,
            _ => 4,
        }
    }
    pub fn is_color(self) -> bool {
        !matches!(self, MaterialParam::Shininess | MaterialParam::ColorIndexes)
    }
}

gl_enum!(
    /// glLightModel parameters.
    LightModelParam {
        Ambient = GL_LIGHT_MODEL_AMBIENT, LocalViewer = GL_LIGHT_MODEL_LOCAL_VIEWER,
        TwoSide = GL_LIGHT_MODEL_TWO_SIDE, ColorControl = GL_LIGHT_MODEL_COLOR_CONTROL,
    }
);

gl_enum!(
    /// glRenderMode (GL 1.5 §5.2, §5.3).
    RenderMode { Render = GL_RENDER, Select = GL_SELECT, Feedback = GL_FEEDBACK }
);

gl_enum!(
    /// glFeedbackBuffer types: what each fed-back vertex holds (GL 1.5 table 5.2).
    FeedbackType {
        D2 = GL_2D, D3 = GL_3D, D3Color = GL_3D_COLOR, D3ColorTexture = GL_3D_COLOR_TEXTURE,
        D4ColorTexture = GL_4D_COLOR_TEXTURE,
    }
);
