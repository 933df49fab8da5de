//! Helpers shared by the integration tests: contexts, a snapshot of all
//! queryable state (to check that an erroring command changed nothing), and
//! drawing shortcuts.
#![allow(dead_code)]

use softgl::gl::*;
use softgl::Context;

/// A single-threaded context with depth and stencil buffers.
pub fn ctx(w: u32, h: u32) -> Context {
    Context::builder(w, h)
        .depth_bits(24)
        .stencil_bits(8)
        .threads(1)
        .build()
        .expect("building a context")
}

/// Every pname softgl's glGet answers (GL 1.5 tables 6.5–6.31, the part
/// softgl implements).
pub const PNAMES: &[u32] = &[
    GL_CURRENT_COLOR,
    GL_CURRENT_NORMAL,
    GL_CURRENT_TEXTURE_COORDS,
    GL_CURRENT_INDEX,
    GL_EDGE_FLAG,
    GL_MATRIX_MODE,
    GL_MODELVIEW_MATRIX,
    GL_PROJECTION_MATRIX,
    GL_TEXTURE_MATRIX,
    GL_TRANSPOSE_MODELVIEW_MATRIX,
    GL_TRANSPOSE_PROJECTION_MATRIX,
    GL_TRANSPOSE_TEXTURE_MATRIX,
    GL_MODELVIEW_STACK_DEPTH,
    GL_PROJECTION_STACK_DEPTH,
    GL_TEXTURE_STACK_DEPTH,
    GL_MAX_MODELVIEW_STACK_DEPTH,
    GL_MAX_PROJECTION_STACK_DEPTH,
    GL_MAX_TEXTURE_STACK_DEPTH,
    GL_VIEWPORT,
    GL_DEPTH_RANGE,
    GL_MAX_VIEWPORT_DIMS,
    GL_CULL_FACE_MODE,
    GL_FRONT_FACE,
    GL_SHADE_MODEL,
    GL_POLYGON_MODE,
    GL_MAX_CLIP_PLANES,
    GL_POLYGON_STIPPLE,
    GL_POLYGON_SMOOTH,
    GL_CLIP_PLANE0,
    GL_DEPTH_FUNC,
    GL_DEPTH_WRITEMASK,
    GL_DEPTH_CLEAR_VALUE,
    GL_COLOR_CLEAR_VALUE,
    GL_COLOR_WRITEMASK,
    GL_INDEX_CLEAR_VALUE,
    GL_BLEND_SRC,
    GL_BLEND_DST,
    GL_STENCIL_CLEAR_VALUE,
    GL_SCISSOR_BOX,
    GL_PERSPECTIVE_CORRECTION_HINT,
    GL_POINT_SMOOTH_HINT,
    GL_LINE_SMOOTH_HINT,
    GL_POLYGON_SMOOTH_HINT,
    GL_FOG_HINT,
    GL_GENERATE_MIPMAP_HINT,
    GL_TEXTURE_COMPRESSION_HINT,
    GL_POINT_SIZE,
    GL_LINE_WIDTH,
    GL_POINT_SMOOTH,
    GL_POINT_SIZE_MIN,
    GL_POINT_SIZE_MAX,
    GL_POINT_FADE_THRESHOLD_SIZE,
    GL_POINT_DISTANCE_ATTENUATION,
    GL_LINE_SMOOTH,
    GL_LINE_STIPPLE,
    GL_LINE_STIPPLE_PATTERN,
    GL_LINE_STIPPLE_REPEAT,
    GL_DEPTH_BITS,
    GL_STENCIL_BITS,
    GL_DEPTH_TEST,
    GL_CULL_FACE,
    GL_SCISSOR_TEST,
    GL_BLEND,
    GL_DITHER,
    GL_PACK_SWAP_BYTES,
    GL_PACK_LSB_FIRST,
    GL_PACK_ROW_LENGTH,
    GL_PACK_IMAGE_HEIGHT,
    GL_PACK_SKIP_ROWS,
    GL_PACK_SKIP_PIXELS,
    GL_PACK_SKIP_IMAGES,
    GL_PACK_ALIGNMENT,
    GL_UNPACK_SWAP_BYTES,
    GL_UNPACK_LSB_FIRST,
    GL_UNPACK_ROW_LENGTH,
    GL_UNPACK_IMAGE_HEIGHT,
    GL_UNPACK_SKIP_ROWS,
    GL_UNPACK_SKIP_PIXELS,
    GL_UNPACK_SKIP_IMAGES,
    GL_UNPACK_ALIGNMENT,
    GL_LIGHTING,
    GL_LIGHT0,
    GL_LIGHT7,
    GL_COLOR_MATERIAL,
    GL_NORMALIZE,
    GL_RESCALE_NORMAL,
    GL_LIGHT_MODEL_AMBIENT,
    GL_LIGHT_MODEL_LOCAL_VIEWER,
    GL_LIGHT_MODEL_TWO_SIDE,
    GL_LIGHT_MODEL_COLOR_CONTROL,
    GL_COLOR_MATERIAL_FACE,
    GL_COLOR_MATERIAL_PARAMETER,
    GL_MAX_LIGHTS,
    GL_TEXTURE_1D,
    GL_TEXTURE_2D,
    GL_TEXTURE_3D,
    GL_TEXTURE_CUBE_MAP,
    GL_TEXTURE_GEN_S,
    GL_TEXTURE_GEN_Q,
    GL_ACTIVE_TEXTURE,
    GL_CLIENT_ACTIVE_TEXTURE,
    GL_TEXTURE_BINDING_1D,
    GL_TEXTURE_BINDING_2D,
    GL_TEXTURE_BINDING_3D,
    GL_TEXTURE_BINDING_CUBE_MAP,
    GL_MAX_TEXTURE_UNITS,
    GL_MAX_TEXTURE_SIZE,
    GL_MAX_3D_TEXTURE_SIZE,
    GL_MAX_CUBE_MAP_TEXTURE_SIZE,
    GL_MAX_TEXTURE_LOD_BIAS,
    GL_FOG,
    GL_FOG_MODE,
    GL_FOG_DENSITY,
    GL_FOG_START,
    GL_FOG_END,
    GL_FOG_INDEX,
    GL_FOG_COLOR,
    GL_FOG_COORD_SRC,
    GL_CURRENT_FOG_COORD,
    GL_RED_SCALE,
    GL_DEPTH_BIAS,
    GL_MAP_COLOR,
    GL_INDEX_SHIFT,
    GL_PIXEL_MAP_R_TO_R_SIZE,
    GL_STENCIL_TEST,
    GL_STENCIL_FUNC,
    GL_STENCIL_REF,
    GL_STENCIL_VALUE_MASK,
    GL_STENCIL_WRITEMASK,
    GL_STENCIL_FAIL,
    GL_STENCIL_PASS_DEPTH_FAIL,
    GL_STENCIL_PASS_DEPTH_PASS,
    GL_ALPHA_TEST,
    GL_ALPHA_TEST_FUNC,
    GL_ALPHA_TEST_REF,
    GL_BLEND_COLOR,
    GL_BLEND_EQUATION,
    GL_BLEND_SRC_ALPHA,
    GL_LOGIC_OP_MODE,
    GL_COLOR_LOGIC_OP,
    GL_POLYGON_OFFSET_FILL,
    GL_POLYGON_OFFSET_FACTOR,
    GL_POLYGON_OFFSET_UNITS,
    GL_MAP1_GRID_DOMAIN,
    GL_MAP1_GRID_SEGMENTS,
    GL_MAP2_GRID_DOMAIN,
    GL_MAP2_GRID_SEGMENTS,
    GL_MAX_EVAL_ORDER,
    GL_AUTO_NORMAL,
    GL_MAP1_VERTEX_3,
    GL_MAP2_COLOR_4,
    GL_MULTISAMPLE,
    GL_SAMPLE_COVERAGE,
    GL_SAMPLE_COVERAGE_VALUE,
    GL_SAMPLE_COVERAGE_INVERT,
    GL_SAMPLE_BUFFERS,
    // Selection and feedback (tables 6.31, 6.32).
    GL_RENDER_MODE,
    GL_NAME_STACK_DEPTH,
    GL_MAX_NAME_STACK_DEPTH,
    GL_SELECTION_BUFFER_SIZE,
    GL_FEEDBACK_BUFFER_SIZE,
    GL_FEEDBACK_BUFFER_TYPE,
];

/// All queryable state, plus the open-primitive flag. Must be taken
/// outside glBegin/glEnd (glGet is illegal inside).
#[derive(Clone, Debug, PartialEq)]
pub struct Snapshot {
    pub values: Vec<(u32, Vec<f64>)>,
    pub in_begin: bool,
}

pub fn snapshot(gl: &Context) -> Snapshot {
    Snapshot {
        values: PNAMES
            .iter()
            .map(|&p| {
                let v = gl
                    .get_doubles(p)
                    .unwrap_or_else(|e| panic!("glGetDoublev({p:#06x}) failed: {e}"));
                (p, v)
            })
            .collect(),
        in_begin: gl.in_begin_end(),
    }
}

/// Panics naming the first pname whose value differs.
#[track_caller]
pub fn assert_same_state(before: &Snapshot, after: &Snapshot, what: &str) {
    assert_eq!(
        before.in_begin, after.in_begin,
        "{what}: begin/end state changed"
    );
    for ((p, a), (_, b)) in before.values.iter().zip(&after.values) {
        assert_eq!(a, b, "{what}: state {p:#06x} changed");
    }
}

/// Sets up glOrtho(0, w, 0, h, -1, 1) so that object coordinates are GL
/// window coordinates (y up).
pub fn window_coords(gl: &mut Context) {
    let (w, h) = (gl.width() as f64, gl.height() as f64);
    gl.matrix_mode(softgl::MatrixMode::Projection).unwrap();
    gl.load_identity().unwrap();
    gl.ortho(0.0, w, 0.0, h, -1.0, 1.0).unwrap();
    gl.matrix_mode(softgl::MatrixMode::Modelview).unwrap();
    gl.load_identity().unwrap();
}

/// The RGBA of GL window pixel (x, y) (y up) of `img` (top row first).
pub fn px(img: &image::RgbaImage, x: u32, y: u32) -> [u8; 4] {
    img.get_pixel(x, img.height() - 1 - y).0
}

/// A tiny deterministic PRNG (xorshift64*), so that scenes are reproducible.
pub struct Rng(pub u64);

impl Rng {
    pub fn next_u64(&mut self) -> u64 {
        let mut x = self.0;
        x ^= x >> 12;
        x ^= x << 25;
        x ^= x >> 27;
        self.0 = x;
        x.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    /// Uniform in [lo, hi).
    pub fn f(&mut self, lo: f32, hi: f32) -> f32 {
        let u = (self.next_u64() >> 40) as f32 / (1u64 << 24) as f32;
        lo + (hi - lo) * u
    }
}
