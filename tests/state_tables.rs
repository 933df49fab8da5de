//! The GL 1.5 state tables (§6.2, tables 6.5–6.31) walked entry by entry:
//! every pname glGet accepts, its type and its initial value, queried
//! through glGetBooleanv/Integerv/Floatv/Doublev with the conversions of
//! §6.1.2, every capability through glIsEnabled, and
//! glPushAttrib(GL_ALL_ATTRIB_BITS)/glPopAttrib (and glPushClientAttrib)
//! restoring every entry that belongs to an attribute group.
//!
//! The initial values are the spec's; for implementation-dependent values
//! (tables 6.28–6.31: GL_MAX_*, ranges, granularities, bits) they are what
//! Mesa 22.3.6's libOSMesa returns for a 64×64 RGBA context with 24 depth,
//! 8 stencil and 16 accumulation bits (measured with a C program printing
//! glGetDoublev of each pname), except where noted: softgl has 4 texture
//! units (Mesa 8) and no compressed texture formats (Mesa lists 12). Mesa's
//! limits beyond the spec's minimum: GL_MAX_CLIP_PLANES 8, GL_MAX_EVAL_ORDER
//! 30, GL_MAX_TEXTURE_STACK_DEPTH 10, GL_SUBPIXEL_BITS 8, point sizes and
//! line widths 1..255 with granularity 0.1.
//!
//! The imaging subset (§3.6.2: colour tables, convolution, colour matrix,
//! histogram, minmax) is optional; neither Mesa nor softgl has it, and both
//! answer its pnames with GL_INVALID_ENUM ([`IMAGING`]).

use softgl::gl::*;
use softgl::*;

/// How the value converts between the four glGet types (§6.1.2).
#[derive(Clone, Copy, Debug, PartialEq)]
enum Ty {
    Bool,
    Int,
    Enum,
    Float,
    /// Colours, normals, depth range, depth clear value, alpha reference:
    /// glGetIntegerv maps [-1, 1] linearly onto the integer range.
    Norm,
}
use Ty::*;

/// The attribute group an entry belongs to (table 6.2); NONE for none.
const NONE: u32 = 0;
/// Client groups (glPushClientAttrib).
const CLIENT_PIXEL_STORE: u32 = 1 << 30;
const CLIENT_VERTEX_ARRAY: u32 = 1 << 31;

struct Entry {
    pname: u32,
    name: &'static str,
    ty: Ty,
    /// Listed with glIsEnabled as its query.
    cap: bool,
    initial: &'static [f64],
    group: u32,
}

macro_rules! e {
    ($p:ident, $ty:ident, $cap:expr, $init:expr, $group:ident) => {
        Entry {
            pname: $p,
            name: stringify!($p),
            ty: $ty,
            cap: $cap,
            initial: $init,
            group: $group,
        }
    };
}

/// Tables 6.5 and 6.9–6.32 (minus the vertex-array entries, [`ARRAYS`]).
#[rustfmt::skip]
const TABLE: &[Entry] = &[
    e!(GL_CURRENT_COLOR, Norm, false, &[1.0, 1.0, 1.0, 1.0], GL_CURRENT_BIT),
    e!(GL_CURRENT_INDEX, Float, false, &[1.0], GL_CURRENT_BIT),
    e!(GL_CURRENT_TEXTURE_COORDS, Float, false, &[0.0, 0.0, 0.0, 1.0], GL_CURRENT_BIT),
    e!(GL_CURRENT_NORMAL, Norm, false, &[0.0, 0.0, 1.0], GL_CURRENT_BIT),
    e!(GL_CURRENT_FOG_COORD, Float, false, &[0.0], GL_CURRENT_BIT),
    e!(GL_CURRENT_RASTER_POSITION, Float, false, &[0.0, 0.0, 0.0, 1.0], GL_CURRENT_BIT),
    e!(GL_CURRENT_RASTER_DISTANCE, Float, false, &[0.0], GL_CURRENT_BIT),
    e!(GL_CURRENT_RASTER_COLOR, Norm, false, &[1.0, 1.0, 1.0, 1.0], GL_CURRENT_BIT),
    e!(GL_CURRENT_RASTER_INDEX, Float, false, &[1.0], GL_CURRENT_BIT),
    e!(GL_CURRENT_RASTER_TEXTURE_COORDS, Float, false, &[0.0, 0.0, 0.0, 1.0], GL_CURRENT_BIT),
    e!(GL_CURRENT_RASTER_POSITION_VALID, Bool, false, &[1.0], GL_CURRENT_BIT),
    e!(GL_EDGE_FLAG, Bool, false, &[1.0], GL_CURRENT_BIT),
    e!(GL_CLIENT_ACTIVE_TEXTURE, Enum, false, &[33984.0], CLIENT_VERTEX_ARRAY),
    e!(GL_MODELVIEW_MATRIX, Float, false, &[1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0], NONE),
    e!(GL_PROJECTION_MATRIX, Float, false, &[1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0], NONE),
    e!(GL_TEXTURE_MATRIX, Float, false, &[1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0], NONE),
    e!(GL_VIEWPORT, Int, false, &[0.0, 0.0, 64.0, 64.0], GL_VIEWPORT_BIT),
    e!(GL_DEPTH_RANGE, Norm, false, &[0.0, 1.0], GL_VIEWPORT_BIT),
    e!(GL_MODELVIEW_STACK_DEPTH, Int, false, &[1.0], NONE),
    e!(GL_PROJECTION_STACK_DEPTH, Int, false, &[1.0], NONE),
    e!(GL_TEXTURE_STACK_DEPTH, Int, false, &[1.0], NONE),
    e!(GL_MATRIX_MODE, Enum, false, &[5888.0], GL_TRANSFORM_BIT),
    e!(GL_NORMALIZE, Bool, true, &[0.0], GL_TRANSFORM_BIT),
    e!(GL_RESCALE_NORMAL, Bool, true, &[0.0], GL_TRANSFORM_BIT),
    e!(GL_CLIP_PLANE0, Bool, true, &[0.0], GL_TRANSFORM_BIT),
    e!(GL_CLIP_PLANE1, Bool, true, &[0.0], GL_TRANSFORM_BIT),
    e!(GL_CLIP_PLANE2, Bool, true, &[0.0], GL_TRANSFORM_BIT),
    e!(GL_CLIP_PLANE3, Bool, true, &[0.0], GL_TRANSFORM_BIT),
    e!(GL_CLIP_PLANE4, Bool, true, &[0.0], GL_TRANSFORM_BIT),
    e!(GL_CLIP_PLANE5, Bool, true, &[0.0], GL_TRANSFORM_BIT),
    e!(GL_FOG_COLOR, Norm, false, &[0.0, 0.0, 0.0, 0.0], GL_FOG_BIT),
    e!(GL_FOG_INDEX, Float, false, &[0.0], GL_FOG_BIT),
    e!(GL_FOG_DENSITY, Float, false, &[1.0], GL_FOG_BIT),
    e!(GL_FOG_START, Float, false, &[0.0], GL_FOG_BIT),
    e!(GL_FOG_END, Float, false, &[1.0], GL_FOG_BIT),
    e!(GL_FOG_MODE, Enum, false, &[2048.0], GL_FOG_BIT),
    e!(GL_FOG, Bool, true, &[0.0], GL_FOG_BIT),
    e!(GL_FOG_COORD_SRC, Enum, false, &[33874.0], GL_FOG_BIT),
    e!(GL_COLOR_SUM, Bool, true, &[0.0], GL_FOG_BIT),
    e!(GL_SHADE_MODEL, Int, false, &[7425.0], GL_LIGHTING_BIT),
    e!(GL_LIGHTING, Bool, true, &[0.0], GL_LIGHTING_BIT),
    e!(GL_COLOR_MATERIAL, Bool, true, &[0.0], GL_LIGHTING_BIT),
    e!(GL_COLOR_MATERIAL_PARAMETER, Enum, false, &[5634.0], GL_LIGHTING_BIT),
    e!(GL_COLOR_MATERIAL_FACE, Enum, false, &[1032.0], GL_LIGHTING_BIT),
    e!(GL_LIGHT_MODEL_AMBIENT, Norm, false, &[0.200000003, 0.200000003, 0.200000003, 1.0], GL_LIGHTING_BIT),
    e!(GL_LIGHT_MODEL_LOCAL_VIEWER, Bool, false, &[0.0], GL_LIGHTING_BIT),
    e!(GL_LIGHT_MODEL_TWO_SIDE, Bool, false, &[0.0], GL_LIGHTING_BIT),
    e!(GL_LIGHT_MODEL_COLOR_CONTROL, Enum, false, &[33273.0], GL_LIGHTING_BIT),
    e!(GL_LIGHT0, Bool, true, &[0.0], GL_LIGHTING_BIT),
    e!(GL_LIGHT1, Bool, true, &[0.0], GL_LIGHTING_BIT),
    e!(GL_LIGHT2, Bool, true, &[0.0], GL_LIGHTING_BIT),
    e!(GL_LIGHT3, Bool, true, &[0.0], GL_LIGHTING_BIT),
    e!(GL_LIGHT4, Bool, true, &[0.0], GL_LIGHTING_BIT),
    e!(GL_LIGHT5, Bool, true, &[0.0], GL_LIGHTING_BIT),
    e!(GL_LIGHT6, Bool, true, &[0.0], GL_LIGHTING_BIT),
    e!(GL_LIGHT7, Bool, true, &[0.0], GL_LIGHTING_BIT),
    e!(GL_POINT_SIZE, Float, false, &[1.0], GL_POINT_BIT),
    e!(GL_POINT_SMOOTH, Bool, true, &[0.0], GL_POINT_BIT),
    e!(GL_POINT_SIZE_MIN, Float, false, &[0.0], GL_POINT_BIT),
    e!(GL_POINT_SIZE_MAX, Float, false, &[255.0], GL_POINT_BIT),
    e!(GL_POINT_FADE_THRESHOLD_SIZE, Float, false, &[1.0], GL_POINT_BIT),
    e!(GL_POINT_DISTANCE_ATTENUATION, Float, false, &[1.0, 0.0, 0.0], GL_POINT_BIT),
    e!(GL_LINE_WIDTH, Float, false, &[1.0], GL_LINE_BIT),
    e!(GL_LINE_SMOOTH, Bool, true, &[0.0], GL_LINE_BIT),
    e!(GL_LINE_STIPPLE_PATTERN, Int, false, &[65535.0], GL_LINE_BIT),
    e!(GL_LINE_STIPPLE_REPEAT, Int, false, &[1.0], GL_LINE_BIT),
    e!(GL_LINE_STIPPLE, Bool, true, &[0.0], GL_LINE_BIT),
    e!(GL_CULL_FACE, Bool, true, &[0.0], GL_POLYGON_BIT),
    e!(GL_CULL_FACE_MODE, Enum, false, &[1029.0], GL_POLYGON_BIT),
    e!(GL_FRONT_FACE, Enum, false, &[2305.0], GL_POLYGON_BIT),
    e!(GL_POLYGON_SMOOTH, Bool, true, &[0.0], GL_POLYGON_BIT),
    e!(GL_POLYGON_MODE, Enum, false, &[6914.0, 6914.0], GL_POLYGON_BIT),
    e!(GL_POLYGON_OFFSET_FACTOR, Float, false, &[0.0], GL_POLYGON_BIT),
    e!(GL_POLYGON_OFFSET_UNITS, Float, false, &[0.0], GL_POLYGON_BIT),
    e!(GL_POLYGON_OFFSET_POINT, Bool, true, &[0.0], GL_POLYGON_BIT),
    e!(GL_POLYGON_OFFSET_LINE, Bool, true, &[0.0], GL_POLYGON_BIT),
    e!(GL_POLYGON_OFFSET_FILL, Bool, true, &[0.0], GL_POLYGON_BIT),
    e!(GL_POLYGON_STIPPLE, Bool, true, &[0.0], GL_POLYGON_BIT),
    e!(GL_MULTISAMPLE, Bool, true, &[1.0], GL_MULTISAMPLE_BIT),
    e!(GL_SAMPLE_ALPHA_TO_COVERAGE, Bool, true, &[0.0], GL_MULTISAMPLE_BIT),
    e!(GL_SAMPLE_ALPHA_TO_ONE, Bool, true, &[0.0], GL_MULTISAMPLE_BIT),
    e!(GL_SAMPLE_COVERAGE, Bool, true, &[0.0], GL_MULTISAMPLE_BIT),
    e!(GL_SAMPLE_COVERAGE_VALUE, Float, false, &[1.0], GL_MULTISAMPLE_BIT),
    e!(GL_SAMPLE_COVERAGE_INVERT, Bool, false, &[0.0], GL_MULTISAMPLE_BIT),
    e!(GL_TEXTURE_1D, Bool, true, &[0.0], GL_TEXTURE_BIT),
    e!(GL_TEXTURE_2D, Bool, true, &[0.0], GL_TEXTURE_BIT),
    e!(GL_TEXTURE_3D, Bool, true, &[0.0], GL_TEXTURE_BIT),
    e!(GL_TEXTURE_CUBE_MAP, Bool, true, &[0.0], GL_TEXTURE_BIT),
    e!(GL_TEXTURE_BINDING_1D, Int, false, &[0.0], GL_TEXTURE_BIT),
    e!(GL_TEXTURE_BINDING_2D, Int, false, &[0.0], GL_TEXTURE_BIT),
    e!(GL_TEXTURE_BINDING_3D, Int, false, &[0.0], GL_TEXTURE_BIT),
    e!(GL_TEXTURE_BINDING_CUBE_MAP, Int, false, &[0.0], GL_TEXTURE_BIT),
    e!(GL_ACTIVE_TEXTURE, Enum, false, &[33984.0], GL_TEXTURE_BIT),
    e!(GL_TEXTURE_GEN_S, Bool, true, &[0.0], GL_TEXTURE_BIT),
    e!(GL_TEXTURE_GEN_T, Bool, true, &[0.0], GL_TEXTURE_BIT),
    e!(GL_TEXTURE_GEN_R, Bool, true, &[0.0], GL_TEXTURE_BIT),
    e!(GL_TEXTURE_GEN_Q, Bool, true, &[0.0], GL_TEXTURE_BIT),
    e!(GL_SCISSOR_TEST, Bool, true, &[0.0], GL_SCISSOR_BIT),
    e!(GL_SCISSOR_BOX, Int, false, &[0.0, 0.0, 64.0, 64.0], GL_SCISSOR_BIT),
    e!(GL_ALPHA_TEST, Bool, true, &[0.0], GL_COLOR_BUFFER_BIT),
    e!(GL_ALPHA_TEST_FUNC, Enum, false, &[519.0], GL_COLOR_BUFFER_BIT),
    e!(GL_ALPHA_TEST_REF, Norm, false, &[0.0], GL_COLOR_BUFFER_BIT),
    e!(GL_STENCIL_TEST, Bool, true, &[0.0], GL_STENCIL_BUFFER_BIT),
    e!(GL_STENCIL_FUNC, Enum, false, &[519.0], GL_STENCIL_BUFFER_BIT),
    e!(GL_STENCIL_VALUE_MASK, Int, false, &[255.0], GL_STENCIL_BUFFER_BIT),
    e!(GL_STENCIL_REF, Int, false, &[0.0], GL_STENCIL_BUFFER_BIT),
    e!(GL_STENCIL_FAIL, Enum, false, &[7680.0], GL_STENCIL_BUFFER_BIT),
    e!(GL_STENCIL_PASS_DEPTH_FAIL, Enum, false, &[7680.0], GL_STENCIL_BUFFER_BIT),
    e!(GL_STENCIL_PASS_DEPTH_PASS, Enum, false, &[7680.0], GL_STENCIL_BUFFER_BIT),
    e!(GL_DEPTH_TEST, Bool, true, &[0.0], GL_DEPTH_BUFFER_BIT),
    e!(GL_DEPTH_FUNC, Enum, false, &[513.0], GL_DEPTH_BUFFER_BIT),
    e!(GL_BLEND, Bool, true, &[0.0], GL_COLOR_BUFFER_BIT),
    e!(GL_BLEND_SRC_RGB, Enum, false, &[1.0], GL_COLOR_BUFFER_BIT),
    e!(GL_BLEND_SRC_ALPHA, Enum, false, &[1.0], GL_COLOR_BUFFER_BIT),
    e!(GL_BLEND_DST_RGB, Enum, false, &[0.0], GL_COLOR_BUFFER_BIT),
    e!(GL_BLEND_DST_ALPHA, Enum, false, &[0.0], GL_COLOR_BUFFER_BIT),
    e!(GL_BLEND_EQUATION, Enum, false, &[32774.0], GL_COLOR_BUFFER_BIT),
    e!(GL_BLEND_COLOR, Norm, false, &[0.0, 0.0, 0.0, 0.0], GL_COLOR_BUFFER_BIT),
    e!(GL_DITHER, Bool, true, &[1.0], GL_COLOR_BUFFER_BIT),
    e!(GL_COLOR_LOGIC_OP, Bool, true, &[0.0], GL_COLOR_BUFFER_BIT),
    e!(GL_LOGIC_OP_MODE, Enum, false, &[5379.0], GL_COLOR_BUFFER_BIT),
    e!(GL_DRAW_BUFFER, Enum, false, &[1028.0], GL_COLOR_BUFFER_BIT),
    e!(GL_INDEX_WRITEMASK, Int, false, &[-1.0], GL_COLOR_BUFFER_BIT),
    e!(GL_COLOR_WRITEMASK, Bool, false, &[1.0, 1.0, 1.0, 1.0], GL_COLOR_BUFFER_BIT),
    e!(GL_DEPTH_WRITEMASK, Bool, false, &[1.0], GL_DEPTH_BUFFER_BIT),
    e!(GL_STENCIL_WRITEMASK, Int, false, &[255.0], GL_STENCIL_BUFFER_BIT),
    e!(GL_COLOR_CLEAR_VALUE, Norm, false, &[0.0, 0.0, 0.0, 0.0], GL_COLOR_BUFFER_BIT),
    e!(GL_INDEX_CLEAR_VALUE, Float, false, &[0.0], GL_COLOR_BUFFER_BIT),
    e!(GL_DEPTH_CLEAR_VALUE, Norm, false, &[1.0], GL_DEPTH_BUFFER_BIT),
    e!(GL_STENCIL_CLEAR_VALUE, Int, false, &[0.0], GL_STENCIL_BUFFER_BIT),
    e!(GL_ACCUM_CLEAR_VALUE, Norm, false, &[0.0, 0.0, 0.0, 0.0], GL_ACCUM_BUFFER_BIT),
    e!(GL_UNPACK_SWAP_BYTES, Bool, false, &[0.0], CLIENT_PIXEL_STORE),
    e!(GL_UNPACK_LSB_FIRST, Bool, false, &[0.0], CLIENT_PIXEL_STORE),
    e!(GL_UNPACK_IMAGE_HEIGHT, Int, false, &[0.0], CLIENT_PIXEL_STORE),
    e!(GL_UNPACK_SKIP_IMAGES, Int, false, &[0.0], CLIENT_PIXEL_STORE),
    e!(GL_UNPACK_ROW_LENGTH, Int, false, &[0.0], CLIENT_PIXEL_STORE),
    e!(GL_UNPACK_SKIP_ROWS, Int, false, &[0.0], CLIENT_PIXEL_STORE),
    e!(GL_UNPACK_SKIP_PIXELS, Int, false, &[0.0], CLIENT_PIXEL_STORE),
    e!(GL_UNPACK_ALIGNMENT, Int, false, &[4.0], CLIENT_PIXEL_STORE),
    e!(GL_PACK_SWAP_BYTES, Bool, false, &[0.0], CLIENT_PIXEL_STORE),
    e!(GL_PACK_LSB_FIRST, Bool, false, &[0.0], CLIENT_PIXEL_STORE),
    e!(GL_PACK_IMAGE_HEIGHT, Int, false, &[0.0], CLIENT_PIXEL_STORE),
    e!(GL_PACK_SKIP_IMAGES, Int, false, &[0.0], CLIENT_PIXEL_STORE),
    e!(GL_PACK_ROW_LENGTH, Int, false, &[0.0], CLIENT_PIXEL_STORE),
    e!(GL_PACK_SKIP_ROWS, Int, false, &[0.0], CLIENT_PIXEL_STORE),
    e!(GL_PACK_SKIP_PIXELS, Int, false, &[0.0], CLIENT_PIXEL_STORE),
    e!(GL_PACK_ALIGNMENT, Int, false, &[4.0], CLIENT_PIXEL_STORE),
    e!(GL_MAP_COLOR, Bool, false, &[0.0], GL_PIXEL_MODE_BIT),
    e!(GL_MAP_STENCIL, Bool, false, &[0.0], GL_PIXEL_MODE_BIT),
    e!(GL_INDEX_SHIFT, Int, false, &[0.0], GL_PIXEL_MODE_BIT),
    e!(GL_INDEX_OFFSET, Int, false, &[0.0], GL_PIXEL_MODE_BIT),
    e!(GL_ZOOM_X, Float, false, &[1.0], GL_PIXEL_MODE_BIT),
    e!(GL_ZOOM_Y, Float, false, &[1.0], GL_PIXEL_MODE_BIT),
    e!(GL_READ_BUFFER, Enum, false, &[1028.0], GL_PIXEL_MODE_BIT),
    e!(GL_MAP1_VERTEX_3, Bool, true, &[0.0], GL_EVAL_BIT),
    e!(GL_MAP1_VERTEX_4, Bool, true, &[0.0], GL_EVAL_BIT),
    e!(GL_MAP1_INDEX, Bool, true, &[0.0], GL_EVAL_BIT),
    e!(GL_MAP1_COLOR_4, Bool, true, &[0.0], GL_EVAL_BIT),
    e!(GL_MAP1_NORMAL, Bool, true, &[0.0], GL_EVAL_BIT),
    e!(GL_MAP1_TEXTURE_COORD_1, Bool, true, &[0.0], GL_EVAL_BIT),
    e!(GL_MAP1_TEXTURE_COORD_2, Bool, true, &[0.0], GL_EVAL_BIT),
    e!(GL_MAP1_TEXTURE_COORD_3, Bool, true, &[0.0], GL_EVAL_BIT),
    e!(GL_MAP1_TEXTURE_COORD_4, Bool, true, &[0.0], GL_EVAL_BIT),
    e!(GL_MAP2_VERTEX_3, Bool, true, &[0.0], GL_EVAL_BIT),
    e!(GL_MAP2_VERTEX_4, Bool, true, &[0.0], GL_EVAL_BIT),
    e!(GL_MAP2_INDEX, Bool, true, &[0.0], GL_EVAL_BIT),
    e!(GL_MAP2_COLOR_4, Bool, true, &[0.0], GL_EVAL_BIT),
    e!(GL_MAP2_NORMAL, Bool, true, &[0.0], GL_EVAL_BIT),
    e!(GL_MAP2_TEXTURE_COORD_1, Bool, true, &[0.0], GL_EVAL_BIT),
    e!(GL_MAP2_TEXTURE_COORD_2, Bool, true, &[0.0], GL_EVAL_BIT),
    e!(GL_MAP2_TEXTURE_COORD_3, Bool, true, &[0.0], GL_EVAL_BIT),
    e!(GL_MAP2_TEXTURE_COORD_4, Bool, true, &[0.0], GL_EVAL_BIT),
    e!(GL_MAP1_GRID_DOMAIN, Float, false, &[0.0, 1.0], GL_EVAL_BIT),
    e!(GL_MAP2_GRID_DOMAIN, Float, false, &[0.0, 1.0, 0.0, 1.0], GL_EVAL_BIT),
    e!(GL_MAP1_GRID_SEGMENTS, Int, false, &[1.0], GL_EVAL_BIT),
    e!(GL_MAP2_GRID_SEGMENTS, Int, false, &[1.0, 1.0], GL_EVAL_BIT),
    e!(GL_AUTO_NORMAL, Bool, true, &[0.0], GL_EVAL_BIT),
    e!(GL_PERSPECTIVE_CORRECTION_HINT, Enum, false, &[4352.0], GL_HINT_BIT),
    e!(GL_POINT_SMOOTH_HINT, Enum, false, &[4352.0], GL_HINT_BIT),
    e!(GL_LINE_SMOOTH_HINT, Enum, false, &[4352.0], GL_HINT_BIT),
    e!(GL_POLYGON_SMOOTH_HINT, Enum, false, &[4352.0], GL_HINT_BIT),
    e!(GL_FOG_HINT, Enum, false, &[4352.0], GL_HINT_BIT),
    e!(GL_GENERATE_MIPMAP_HINT, Enum, false, &[4352.0], GL_HINT_BIT),
    e!(GL_TEXTURE_COMPRESSION_HINT, Enum, false, &[4352.0], GL_HINT_BIT),
    e!(GL_MAX_LIGHTS, Int, false, &[8.0], NONE),
    e!(GL_MAX_CLIP_PLANES, Int, false, &[8.0], NONE),
    e!(GL_MAX_MODELVIEW_STACK_DEPTH, Int, false, &[32.0], NONE),
    e!(GL_MAX_PROJECTION_STACK_DEPTH, Int, false, &[32.0], NONE),
    e!(GL_MAX_TEXTURE_STACK_DEPTH, Int, false, &[10.0], NONE),
    e!(GL_SUBPIXEL_BITS, Int, false, &[8.0], NONE),
    e!(GL_MAX_3D_TEXTURE_SIZE, Int, false, &[2048.0], NONE),
    e!(GL_MAX_TEXTURE_SIZE, Int, false, &[16384.0], NONE),
    e!(GL_MAX_TEXTURE_LOD_BIAS, Float, false, &[16.0], NONE),
    e!(GL_MAX_CUBE_MAP_TEXTURE_SIZE, Int, false, &[16384.0], NONE),
    e!(GL_MAX_PIXEL_MAP_TABLE, Int, false, &[256.0], NONE),
    e!(GL_MAX_NAME_STACK_DEPTH, Int, false, &[64.0], NONE),
    e!(GL_MAX_LIST_NESTING, Int, false, &[64.0], NONE),
    e!(GL_MAX_EVAL_ORDER, Int, false, &[30.0], NONE),
    e!(GL_MAX_VIEWPORT_DIMS, Int, false, &[16384.0, 16384.0], NONE),
    e!(GL_MAX_ATTRIB_STACK_DEPTH, Int, false, &[16.0], NONE),
    e!(GL_MAX_CLIENT_ATTRIB_STACK_DEPTH, Int, false, &[16.0], NONE),
    e!(GL_AUX_BUFFERS, Int, false, &[0.0], NONE),
    e!(GL_RGBA_MODE, Bool, false, &[1.0], NONE),
    e!(GL_INDEX_MODE, Bool, false, &[0.0], NONE),
    e!(GL_DOUBLEBUFFER, Bool, false, &[0.0], NONE),
    e!(GL_STEREO, Bool, false, &[0.0], NONE),
    e!(GL_ALIASED_POINT_SIZE_RANGE, Float, false, &[1.0, 255.0], NONE),
    e!(GL_SMOOTH_POINT_SIZE_RANGE, Float, false, &[1.0, 255.0], NONE),
    e!(GL_SMOOTH_POINT_SIZE_GRANULARITY, Float, false, &[0.100000001], NONE),
    e!(GL_ALIASED_LINE_WIDTH_RANGE, Float, false, &[1.0, 255.0], NONE),
    e!(GL_SMOOTH_LINE_WIDTH_RANGE, Float, false, &[1.0, 255.0], NONE),
    e!(GL_SMOOTH_LINE_WIDTH_GRANULARITY, Float, false, &[0.100000001], NONE),
    e!(GL_MAX_TEXTURE_UNITS, Int, false, &[4.0], NONE), // softgl's limit; Mesa: 8.0
    e!(GL_SAMPLE_BUFFERS, Int, false, &[0.0], NONE),
    e!(GL_SAMPLES, Int, false, &[0.0], NONE),
    e!(GL_COMPRESSED_TEXTURE_FORMATS, Int, false, &[], NONE), // softgl's limit; Mesa: 12 formats
    e!(GL_NUM_COMPRESSED_TEXTURE_FORMATS, Int, false, &[0.0], NONE), // softgl's limit; Mesa: 12.0
    e!(GL_DEPTH_BITS, Int, false, &[24.0], NONE),
    e!(GL_STENCIL_BITS, Int, false, &[8.0], NONE),
    e!(GL_ACCUM_RED_BITS, Int, false, &[16.0], NONE),
    e!(GL_ACCUM_GREEN_BITS, Int, false, &[16.0], NONE),
    e!(GL_ACCUM_BLUE_BITS, Int, false, &[16.0], NONE),
    e!(GL_ACCUM_ALPHA_BITS, Int, false, &[16.0], NONE),
    e!(GL_LIST_BASE, Int, false, &[0.0], GL_LIST_BIT),
    e!(GL_LIST_INDEX, Int, false, &[0.0], NONE),
    e!(GL_LIST_MODE, Int, false, &[0.0], NONE),
    e!(GL_ATTRIB_STACK_DEPTH, Int, false, &[0.0], NONE),
    e!(GL_CLIENT_ATTRIB_STACK_DEPTH, Int, false, &[0.0], NONE),
    e!(GL_NAME_STACK_DEPTH, Int, false, &[0.0], NONE),
    e!(GL_RENDER_MODE, Enum, false, &[7168.0], NONE),
    e!(GL_SELECTION_BUFFER_SIZE, Int, false, &[0.0], NONE),
    e!(GL_FEEDBACK_BUFFER_SIZE, Int, false, &[0.0], NONE),
    e!(GL_FEEDBACK_BUFFER_TYPE, Enum, false, &[1536.0], NONE),
    e!(GL_BLEND_SRC, Enum, false, &[1.0], GL_COLOR_BUFFER_BIT),
    e!(GL_BLEND_DST, Enum, false, &[0.0], GL_COLOR_BUFFER_BIT),
    e!(GL_POINT_SIZE_RANGE, Float, false, &[1.0, 255.0], NONE),
    e!(GL_POINT_SIZE_GRANULARITY, Float, false, &[0.100000001], NONE),
    e!(GL_LINE_WIDTH_RANGE, Float, false, &[1.0, 255.0], NONE),
    e!(GL_LINE_WIDTH_GRANULARITY, Float, false, &[0.100000001], NONE),
    e!(GL_TRANSPOSE_MODELVIEW_MATRIX, Float, false, &[1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0], NONE),
    e!(GL_TRANSPOSE_PROJECTION_MATRIX, Float, false, &[1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0], NONE),
    e!(GL_TRANSPOSE_TEXTURE_MATRIX, Float, false, &[1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0], NONE),
    e!(GL_INDEX_BITS, Int, false, &[0.0], NONE),
    e!(GL_RED_BITS, Int, false, &[8.0], NONE),
    e!(GL_GREEN_BITS, Int, false, &[8.0], NONE),
    e!(GL_BLUE_BITS, Int, false, &[8.0], NONE),
    e!(GL_ALPHA_BITS, Int, false, &[8.0], NONE),
];

/// Tables 6.5–6.8's vertex-array and buffer-object state, the current
/// secondary colour and table 6.30's GL_MAX_ELEMENTS_*: added with vertex
/// arrays (values from Mesa). Switch them on by setting [`WITH_ARRAYS`].
#[rustfmt::skip]
const ARRAYS: &[Entry] = &[
    e!(GL_CURRENT_SECONDARY_COLOR, Norm, false, &[0.0, 0.0, 0.0, 1.0], GL_CURRENT_BIT),
    e!(GL_VERTEX_ARRAY, Bool, true, &[0.0], CLIENT_VERTEX_ARRAY),
    e!(GL_VERTEX_ARRAY_SIZE, Int, false, &[4.0], CLIENT_VERTEX_ARRAY),
    e!(GL_VERTEX_ARRAY_TYPE, Enum, false, &[5126.0], CLIENT_VERTEX_ARRAY),
    e!(GL_VERTEX_ARRAY_STRIDE, Int, false, &[0.0], CLIENT_VERTEX_ARRAY),
    e!(GL_NORMAL_ARRAY, Bool, true, &[0.0], CLIENT_VERTEX_ARRAY),
    e!(GL_NORMAL_ARRAY_TYPE, Enum, false, &[5126.0], CLIENT_VERTEX_ARRAY),
    e!(GL_NORMAL_ARRAY_STRIDE, Int, false, &[0.0], CLIENT_VERTEX_ARRAY),
    e!(GL_FOG_COORD_ARRAY, Bool, true, &[0.0], CLIENT_VERTEX_ARRAY),
    e!(GL_FOG_COORD_ARRAY_TYPE, Enum, false, &[5126.0], CLIENT_VERTEX_ARRAY),
    e!(GL_FOG_COORD_ARRAY_STRIDE, Int, false, &[0.0], CLIENT_VERTEX_ARRAY),
    e!(GL_COLOR_ARRAY, Bool, true, &[0.0], CLIENT_VERTEX_ARRAY),
    e!(GL_COLOR_ARRAY_SIZE, Int, false, &[4.0], CLIENT_VERTEX_ARRAY),
    e!(GL_COLOR_ARRAY_TYPE, Enum, false, &[5126.0], CLIENT_VERTEX_ARRAY),
    e!(GL_COLOR_ARRAY_STRIDE, Int, false, &[0.0], CLIENT_VERTEX_ARRAY),
    e!(GL_SECONDARY_COLOR_ARRAY, Bool, true, &[0.0], CLIENT_VERTEX_ARRAY),
    e!(GL_SECONDARY_COLOR_ARRAY_SIZE, Int, false, &[3.0], CLIENT_VERTEX_ARRAY),
    e!(GL_SECONDARY_COLOR_ARRAY_TYPE, Enum, false, &[5126.0], CLIENT_VERTEX_ARRAY),
    e!(GL_SECONDARY_COLOR_ARRAY_STRIDE, Int, false, &[0.0], CLIENT_VERTEX_ARRAY),
    e!(GL_INDEX_ARRAY, Bool, true, &[0.0], CLIENT_VERTEX_ARRAY),
    e!(GL_INDEX_ARRAY_TYPE, Enum, false, &[5126.0], CLIENT_VERTEX_ARRAY),
    e!(GL_INDEX_ARRAY_STRIDE, Int, false, &[0.0], CLIENT_VERTEX_ARRAY),
    e!(GL_TEXTURE_COORD_ARRAY, Bool, true, &[0.0], CLIENT_VERTEX_ARRAY),
    e!(GL_TEXTURE_COORD_ARRAY_SIZE, Int, false, &[4.0], CLIENT_VERTEX_ARRAY),
    e!(GL_TEXTURE_COORD_ARRAY_TYPE, Enum, false, &[5126.0], CLIENT_VERTEX_ARRAY),
    e!(GL_TEXTURE_COORD_ARRAY_STRIDE, Int, false, &[0.0], CLIENT_VERTEX_ARRAY),
    e!(GL_EDGE_FLAG_ARRAY, Bool, true, &[0.0], CLIENT_VERTEX_ARRAY),
    e!(GL_EDGE_FLAG_ARRAY_STRIDE, Int, false, &[0.0], CLIENT_VERTEX_ARRAY),
    e!(GL_ARRAY_BUFFER_BINDING, Int, false, &[0.0], CLIENT_VERTEX_ARRAY),
    e!(GL_VERTEX_ARRAY_BUFFER_BINDING, Int, false, &[0.0], CLIENT_VERTEX_ARRAY),
    e!(GL_NORMAL_ARRAY_BUFFER_BINDING, Int, false, &[0.0], CLIENT_VERTEX_ARRAY),
    e!(GL_COLOR_ARRAY_BUFFER_BINDING, Int, false, &[0.0], CLIENT_VERTEX_ARRAY),
    e!(GL_INDEX_ARRAY_BUFFER_BINDING, Int, false, &[0.0], CLIENT_VERTEX_ARRAY),
    e!(GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING, Int, false, &[0.0], CLIENT_VERTEX_ARRAY),
    e!(GL_EDGE_FLAG_ARRAY_BUFFER_BINDING, Int, false, &[0.0], CLIENT_VERTEX_ARRAY),
    e!(GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING, Int, false, &[0.0], CLIENT_VERTEX_ARRAY),
    e!(GL_FOG_COORD_ARRAY_BUFFER_BINDING, Int, false, &[0.0], CLIENT_VERTEX_ARRAY),
    e!(GL_ELEMENT_ARRAY_BUFFER_BINDING, Int, false, &[0.0], CLIENT_VERTEX_ARRAY),
    e!(GL_MAX_ELEMENTS_INDICES, Int, false, &[3000.0], NONE),
    e!(GL_MAX_ELEMENTS_VERTICES, Int, false, &[3000.0], NONE),
];

/// Whether the [`ARRAYS`] entries are checked too (on once vertex arrays,
/// buffer objects and secondary colour are implemented).
const WITH_ARRAYS: bool = true;

/// The imaging subset's pnames: GL_INVALID_ENUM on both implementations.
const IMAGING: &[u32] = &[
    GL_COLOR_MATRIX,
    GL_COLOR_MATRIX_STACK_DEPTH,
    GL_COLOR_TABLE,
    GL_POST_CONVOLUTION_COLOR_TABLE,
    GL_POST_COLOR_MATRIX_COLOR_TABLE,
    GL_CONVOLUTION_1D,
    GL_CONVOLUTION_2D,
    GL_SEPARABLE_2D,
    GL_POST_CONVOLUTION_RED_SCALE,
    GL_POST_CONVOLUTION_GREEN_SCALE,
    GL_POST_CONVOLUTION_BLUE_SCALE,
    GL_POST_CONVOLUTION_ALPHA_SCALE,
    GL_POST_CONVOLUTION_RED_BIAS,
    GL_POST_CONVOLUTION_GREEN_BIAS,
    GL_POST_CONVOLUTION_BLUE_BIAS,
    GL_POST_CONVOLUTION_ALPHA_BIAS,
    GL_POST_COLOR_MATRIX_RED_SCALE,
    GL_POST_COLOR_MATRIX_GREEN_SCALE,
    GL_POST_COLOR_MATRIX_BLUE_SCALE,
    GL_POST_COLOR_MATRIX_ALPHA_SCALE,
    GL_POST_COLOR_MATRIX_RED_BIAS,
    GL_POST_COLOR_MATRIX_GREEN_BIAS,
    GL_POST_COLOR_MATRIX_BLUE_BIAS,
    GL_POST_COLOR_MATRIX_ALPHA_BIAS,
    GL_HISTOGRAM,
    GL_MINMAX,
    GL_MAX_COLOR_MATRIX_STACK_DEPTH,
    GL_TRANSPOSE_COLOR_MATRIX,
];

fn entries() -> impl Iterator<Item = &'static Entry> {
    TABLE.iter().chain(ARRAYS.iter().filter(|_| WITH_ARRAYS))
}

/// The context the initial values were measured on.
fn ctx() -> Context {
    Context::builder(64, 64)
        .depth_bits(24)
        .stencil_bits(8)
        .accum_bits(16)
        .threads(1)
        .build()
        .expect("building a context")
}

/// glGetIntegerv's value for `v` of type `ty` (§6.1.2): floats round to
/// the nearest integer, normalized values map 1.0 to the most positive and
/// -1.0 to the most negative integer.
fn want_int(ty: Ty, v: f64) -> (i64, i64) {
    match ty {
        Norm => {
            let x = v * 2147483647.5 - 0.5;
            let x = x.clamp(-2147483648.0, 2147483647.0);
            // Exact at 0 and ±1; one step of rounding freedom between.
            (x.floor() as i64 - 1, x.ceil() as i64 + 1)
        }
        Bool | Int | Enum | Float => {
            let r = v.round() as i64;
            (r, r)
        }
    }
}

#[test]
fn every_pname_has_its_initial_value_in_all_four_types() {
    let mut gl = ctx();
    let mut bad = Vec::new();
    for e in entries() {
        let d = match gl.get_doubles(e.pname) {
            Ok(d) => d,
            Err(err) => {
                bad.push(format!("{}: glGetDoublev fails with {err}", e.name));
                continue;
            }
        };
        // Mesa's values were printed to 9 digits: compare in single
        // precision (softgl and Mesa keep these as floats).
        let as_f32 = |v: &[f64]| v.iter().map(|&x| x as f32).collect::<Vec<_>>();
        if as_f32(&d) != as_f32(e.initial) {
            bad.push(format!(
                "{}: glGetDoublev = {d:?}, want {:?}",
                e.name, e.initial
            ));
            continue;
        }
        let f = gl.get_floats(e.pname).unwrap();
        let want_f: Vec<f32> = e.initial.iter().map(|&x| x as f32).collect();
        if f != want_f {
            bad.push(format!("{}: glGetFloatv = {f:?}, want {want_f:?}", e.name));
        }
        let b = gl.get_booleans(e.pname).unwrap();
        let want_b: Vec<bool> = e.initial.iter().map(|&x| x != 0.0).collect();
        if b != want_b {
            bad.push(format!(
                "{}: glGetBooleanv = {b:?}, want {want_b:?}",
                e.name
            ));
        }
        let i = gl.get_integers(e.pname).unwrap();
        let ok = i.len() == e.initial.len()
            && i.iter().zip(e.initial).all(|(&got, &v)| {
                let (lo, hi) = want_int(e.ty, v);
                let got = got as i64;
                if e.ty == Norm && (v == 0.0 || v == 1.0) {
                    got == if v == 0.0 { 0 } else { i32::MAX as i64 }
                } else {
                    (lo..=hi).contains(&got)
                }
            });
        if !ok {
            bad.push(format!(
                "{}: glGetIntegerv = {i:?} for {:?}",
                e.name, e.initial
            ));
        }
        if e.ty == Bool && !e.initial.iter().all(|&x| x == 0.0 || x == 1.0) {
            bad.push(format!("{}: a boolean that is neither 0 nor 1", e.name));
        }
        if gl.get_count(e.pname) != Some(e.initial.len()) {
            bad.push(format!("{}: get_count disagrees", e.name));
        }
    }
    assert_eq!(gl.get_error(), None);
    assert!(
        bad.is_empty(),
        "{} wrong entries:\n{}",
        bad.len(),
        bad.join("\n")
    );
}

#[test]
fn the_table_has_every_state_table_entry() {
    // Tables 6.5–6.32 have this many glGet/glIsEnabled pnames (aliases
    // such as GL_BLEND_SRC and GL_POINT_SIZE_RANGE included) outside the
    // imaging subset.
    assert_eq!(TABLE.len(), 247);
    assert_eq!(ARRAYS.len(), 40);
    let mut seen = std::collections::HashSet::new();
    for e in TABLE.iter().chain(ARRAYS) {
        assert!(
            seen.insert(e.pname)
                || e.name.contains("_RANGE")
                || e.name.contains("GRANULARITY")
                || e.name.starts_with("GL_BLEND_"),
            "{} listed twice",
            e.name
        );
    }
}

#[test]
fn is_enabled_answers_every_capability() {
    let gl = ctx();
    let mut n = 0;
    for e in entries().filter(|e| e.cap) {
        let on = gl.is_enabled_raw(e.pname);
        assert_eq!(on, Ok(e.initial == [1.0]), "glIsEnabled({})", e.name);
        n += 1;
    }
    // Only dithering and multisampling start enabled (§4.1.9, §3.2.1).
    assert!(gl.is_enabled_raw(GL_DITHER).unwrap());
    assert!(gl.is_enabled_raw(GL_MULTISAMPLE).unwrap());
    assert!(n >= 60, "{n} capabilities");
    // A pname that is not a capability is GL_INVALID_ENUM.
    assert_eq!(gl.is_enabled_raw(GL_CURRENT_COLOR), Err(Error::InvalidEnum));
}

#[test]
fn the_imaging_subset_is_absent() {
    let gl = ctx();
    for &p in IMAGING {
        assert_eq!(gl.get_doubles(p), Err(Error::InvalidEnum), "{p:#06x}");
    }
}

/// glEnable(cap), for the capabilities softgl implements (the others,
/// GL_COLOR_SUM until secondary colour lands, are GL_INVALID_OPERATION).
fn on(gl: &mut Context, cap: u32) {
    match Cap::try_from(cap) {
        Ok(c) => gl.enable(c).unwrap(),
        Err(e) => {
            assert_eq!(e, Error::InvalidOperation, "{cap:#06x}");
            eprintln!("capability {cap:#06x} not implemented");
        }
    }
}

/// Changes state of every server attribute group and the pixel store
/// (matrices excluded: no group holds them).
fn mutate(gl: &mut Context) {
    gl.color(0.1, 0.2, 0.3, 0.4); // current
    gl.normal(0.0, 1.0, 0.0);
    gl.tex_coord(0.5, 0.25, 0.0, 1.0);
    gl.edge_flag(false);
    gl.fog_coord(0.5);
    gl.raster_pos(0.5, 0.25, 0.0, 1.0).unwrap();
    gl.point_size(3.0).unwrap(); // point
    gl.point_parameter(PointParam::SizeMin, 2.0).unwrap();
    gl.point_parameter(PointParam::SizeMax, 9.0).unwrap();
    gl.point_parameter(PointParam::FadeThresholdSize, 0.5)
        .unwrap();
    gl.point_parameter_v(PointParam::DistanceAttenuation, &[1.0, 0.5, 0.25])
        .unwrap();
    on(gl, GL_POINT_SMOOTH);
    gl.line_width(2.5).unwrap(); // line
    gl.line_stipple(3, 0x0f0f).unwrap();
    on(gl, GL_LINE_STIPPLE);
    on(gl, GL_LINE_SMOOTH);
    gl.cull_face(Face::Front).unwrap(); // polygon
    gl.front_face(FrontFace::Cw).unwrap();
    gl.polygon_offset(2.0, 1.0).unwrap();
    gl.polygon_mode(Face::Front, PolygonMode::Point).unwrap();
    gl.polygon_mode(Face::Back, PolygonMode::Line).unwrap();
    for c in [GL_CULL_FACE, GL_POLYGON_OFFSET_FILL, GL_POLYGON_OFFSET_LINE] {
        on(gl, c);
    }
    on(gl, GL_POLYGON_OFFSET_POINT);
    on(gl, GL_POLYGON_SMOOTH);
    on(gl, GL_POLYGON_STIPPLE);
    gl.shade_model(ShadeModel::Flat).unwrap(); // lighting
    on(gl, GL_LIGHTING);
    for l in GL_LIGHT0..=GL_LIGHT7 {
        on(gl, l);
    }
    gl.light_model(
        LightModelParam::ColorControl,
        &[GL_SEPARATE_SPECULAR_COLOR as f32],
    )
    .unwrap();
    on(gl, GL_COLOR_MATERIAL);
    gl.color_material(Face::Back, ColorMaterialMode::Specular)
        .unwrap();
    gl.light_model(LightModelParam::TwoSide, &[1.0]).unwrap();
    gl.light_model(LightModelParam::LocalViewer, &[1.0])
        .unwrap();
    gl.light_model(LightModelParam::Ambient, &[0.5, 0.4, 0.3, 0.2])
        .unwrap();
    gl.fog(GL_FOG_DENSITY, &[0.25]).unwrap(); // fog
    gl.fog(GL_FOG_START, &[0.5]).unwrap();
    gl.fog(GL_FOG_END, &[0.75]).unwrap();
    gl.fog(GL_FOG_INDEX, &[3.0]).unwrap();
    gl.fog(GL_FOG_MODE, &[GL_LINEAR as f32]).unwrap();
    gl.fog(GL_FOG_COLOR, &[0.5, 0.25, 0.125, 1.0]).unwrap();
    gl.fog(GL_FOG_COORD_SRC, &[GL_FOG_COORD as f32]).unwrap();
    on(gl, GL_FOG);
    on(gl, GL_COLOR_SUM);
    gl.depth_func(CompareFunc::Greater).unwrap(); // depth buffer
    gl.depth_mask(false).unwrap();
    gl.clear_depth(0.5).unwrap();
    on(gl, GL_DEPTH_TEST);
    gl.stencil_func(CompareFunc::Equal, 3, 0x0f).unwrap(); // stencil
    gl.stencil_op(GL_INCR, GL_DECR, GL_INVERT).unwrap();
    gl.clear_stencil(7).unwrap();
    gl.stencil_mask(0x3c).unwrap();
    on(gl, GL_STENCIL_TEST);
    gl.viewport(1, 2, 30, 40).unwrap(); // viewport
    gl.depth_range(0.25, 0.75).unwrap();
    gl.matrix_mode(MatrixMode::Projection).unwrap(); // transform
    on(gl, GL_NORMALIZE);
    on(gl, GL_RESCALE_NORMAL);
    gl.clip_plane(GL_CLIP_PLANE2, [1.0, 0.0, 0.0, 0.5]).unwrap();
    for p in GL_CLIP_PLANE0..=GL_CLIP_PLANE5 {
        on(gl, p);
    }
    gl.alpha_func(CompareFunc::Less, 0.5).unwrap(); // colour buffer
    gl.blend_func_separate(
        BlendFactor::SrcAlpha,
        BlendFactor::One,
        BlendFactor::DstColor,
        BlendFactor::One,
    )
    .unwrap();
    gl.blend_equation(GL_MAX).unwrap();
    gl.blend_color(0.25, 0.5, 0.75, 1.0).unwrap();
    gl.logic_op(GL_XOR).unwrap();
    gl.clear_color(0.5, 0.0, 1.0, 0.0);
    gl.clear_index(5.0).unwrap();
    gl.color_mask(false, true, false, true).unwrap();
    gl.draw_buffer(GL_FRONT).unwrap();
    for c in [GL_BLEND, GL_ALPHA_TEST, GL_COLOR_LOGIC_OP] {
        on(gl, c);
    }
    gl.disable(Cap::Dither).unwrap();
    gl.clear_accum(0.5, 0.25, -0.5, 1.0).unwrap(); // accumulation buffer
    for t in [
        HintTarget::Fog,
        HintTarget::PerspectiveCorrection,
        HintTarget::PointSmooth,
        HintTarget::LineSmooth,
        HintTarget::PolygonSmooth,
        HintTarget::GenerateMipmap,
        HintTarget::TextureCompression,
    ] {
        gl.hint(t, HintMode::Nicest).unwrap(); // hint
    }
    gl.scissor(3, 4, 5, 6).unwrap(); // scissor
    on(gl, GL_SCISSOR_TEST);
    gl.pixel_transfer(GL_RED_SCALE, 2.0).unwrap(); // pixel mode
    gl.pixel_transfer(GL_MAP_COLOR, 1.0).unwrap();
    gl.pixel_transfer(GL_INDEX_SHIFT, 2.0).unwrap();
    gl.pixel_transfer(GL_INDEX_OFFSET, -3.0).unwrap();
    gl.pixel_transfer(GL_MAP_STENCIL, 1.0).unwrap();
    gl.pixel_zoom(2.0, -3.0).unwrap();
    gl.read_buffer(GL_FRONT).unwrap();
    gl.map_grid1(5, 0.5, 2.0).unwrap(); // eval
    gl.map_grid2(3, 0.0, 0.5, 7, 0.25, 1.0).unwrap();
    on(gl, GL_AUTO_NORMAL);
    for m in (GL_MAP1_COLOR_4..=GL_MAP1_VERTEX_4).chain(GL_MAP2_COLOR_4..=GL_MAP2_VERTEX_4) {
        on(gl, m);
    }
    gl.sample_coverage(0.5, true).unwrap(); // multisample
    gl.disable(Cap::Multisample).unwrap();
    on(gl, GL_SAMPLE_COVERAGE);
    on(gl, GL_SAMPLE_ALPHA_TO_ONE);
    on(gl, GL_SAMPLE_ALPHA_TO_COVERAGE);
    gl.list_base(40).unwrap(); // list
    gl.active_texture(GL_TEXTURE1).unwrap(); // texture
    on(gl, GL_TEXTURE_2D);
    for c in [
        GL_TEXTURE_1D,
        GL_TEXTURE_3D,
        GL_TEXTURE_CUBE_MAP,
        GL_TEXTURE_GEN_S,
        GL_TEXTURE_GEN_T,
        GL_TEXTURE_GEN_R,
        GL_TEXTURE_GEN_Q,
    ] {
        on(gl, c);
    }
    gl.bind_texture(TexTarget::T1D, 5).unwrap();
    gl.bind_texture(TexTarget::T3D, 6).unwrap();
    gl.bind_texture(TexTarget::T2D, 9).unwrap();
    gl.bind_texture(TexTarget::CubeMap, 4).unwrap();
    for (p, v) in [
        (GL_UNPACK_ALIGNMENT, 2.0),
        (GL_UNPACK_ROW_LENGTH, 7.0),
        (GL_UNPACK_SWAP_BYTES, 1.0),
        (GL_PACK_SKIP_ROWS, 3.0),
        (GL_PACK_LSB_FIRST, 1.0),
        (GL_PACK_IMAGE_HEIGHT, 4.0),
        (GL_UNPACK_LSB_FIRST, 1.0),
        (GL_UNPACK_IMAGE_HEIGHT, 2.0),
        (GL_UNPACK_SKIP_IMAGES, 1.0),
        (GL_UNPACK_SKIP_ROWS, 2.0),
        (GL_UNPACK_SKIP_PIXELS, 3.0),
        (GL_PACK_SWAP_BYTES, 1.0),
        (GL_PACK_SKIP_IMAGES, 1.0),
        (GL_PACK_ROW_LENGTH, 9.0),
        (GL_PACK_SKIP_PIXELS, 2.0),
        (GL_PACK_ALIGNMENT, 8.0),
    ] {
        gl.pixel_store(p, v).unwrap(); // pixel store (client)
    }
}

#[test]
fn pop_attrib_restores_every_grouped_entry() {
    let mut gl = ctx();
    let snap = |gl: &Context| -> Vec<Vec<f64>> {
        TABLE
            .iter()
            .map(|e| gl.get_doubles(e.pname).unwrap())
            .collect()
    };
    let before = snap(&gl);
    gl.push_attrib(GL_ALL_ATTRIB_BITS).unwrap();
    gl.push_client_attrib(GL_CLIENT_ALL_ATTRIB_BITS).unwrap();
    mutate(&mut gl);
    assert_eq!(gl.get_error(), None, "mutate is all valid calls");
    let changed = snap(&gl);
    gl.pop_client_attrib().unwrap();
    gl.pop_attrib().unwrap();
    let after = snap(&gl);
    let mut unchanged = Vec::new();
    let mut not_restored = Vec::new();
    for (i, e) in TABLE.iter().enumerate() {
        if e.group == NONE || e.group == CLIENT_VERTEX_ARRAY {
            continue;
        }
        if changed[i] == before[i] {
            unchanged.push(e.name);
        } else if after[i] != before[i] {
            not_restored.push(format!("{}: {:?} → {:?}", e.name, changed[i], after[i]));
        }
    }
    assert!(
        not_restored.is_empty(),
        "not restored by glPopAttrib/glPopClientAttrib:\n{}",
        not_restored.join("\n")
    );
    // mutate() changes 172 of the 180 grouped entries; it leaves alone the
    // colour-index state (no colour-index mode), GL_COLOR_SUM (not yet
    // implemented), the raster texture coordinates and validity, and the
    // draw/read buffers (GL_FRONT is the only buffer).
    let grouped = TABLE
        .iter()
        .filter(|e| e.group != NONE && e.group != CLIENT_VERTEX_ARRAY)
        .count();
    assert!(
        grouped - unchanged.len() >= 172,
        "only {} of {grouped} grouped entries changed; unchanged: {unchanged:?}",
        grouped - unchanged.len()
    );
}

/// GL 1.5 §2.7: glTexCoord sets unit 0's coordinates, and a get of
/// GL_CURRENT_TEXTURE_COORDS returns the set of the active texture unit
/// (as Mesa does).
#[test]
fn current_texture_coords_are_the_active_units() {
    let mut gl = ctx();
    gl.tex_coord(1.0, 2.0, 3.0, 4.0);
    gl.multi_tex_coord(GL_TEXTURE1, 5.0, 6.0, 7.0, 8.0).unwrap();
    assert_eq!(
        gl.get_floats(GL_CURRENT_TEXTURE_COORDS).unwrap(),
        [1.0, 2.0, 3.0, 4.0]
    );
    gl.active_texture(GL_TEXTURE1).unwrap();
    assert_eq!(
        gl.get_floats(GL_CURRENT_TEXTURE_COORDS).unwrap(),
        [5.0, 6.0, 7.0, 8.0]
    );
    gl.tex_coord(0.5, 0.5, 0.0, 1.0);
    assert_eq!(
        gl.get_floats(GL_CURRENT_TEXTURE_COORDS).unwrap(),
        [5.0, 6.0, 7.0, 8.0]
    );
    gl.active_texture(GL_TEXTURE2).unwrap();
    assert_eq!(
        gl.get_floats(GL_CURRENT_TEXTURE_COORDS).unwrap(),
        [0.0, 0.0, 0.0, 1.0]
    );
}
