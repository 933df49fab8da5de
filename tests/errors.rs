//! Every error of every implemented command, as its reference page
//! (`shared/spec/refpages/<call>.txt`, *Errors*) and GL 1.5 §2.5 state it,
//! through the Rust API; and that the erroring command changed nothing
//! (GL 1.5 §2.5: "the command generating the error is ignored so that it has
//! no effect on GL state or framebuffer contents").
//!
//! Enum arguments are typed in the Rust API, so bad GLenums are tested on
//! the `TryFrom<u32>` decoders the C ABI uses.

mod common;

use common::{assert_same_state, ctx, snapshot, window_coords};
use softgl::gl::*;
use softgl::*;

/// Valid GL 1.5 capabilities softgl does not implement yet (empty when all
/// are): glEnable refuses them, queries report them disabled.
const UNIMPLEMENTED_CAPS: &[u32] = &[];

/// Values that are no GLenum of any decoder here.
const JUNK: &[u32] = &[0xFFFF_FFFF, 0x7FFF_FFFF, 0xDEAD, 0x1234_5678];

#[track_caller]
fn decodes_as_invalid_enum<T: TryFrom<u32, Error = Error> + std::fmt::Debug>(v: u32) {
    let r = T::try_from(v);
    assert_eq!(
        r.as_ref().err(),
        Some(&Error::InvalidEnum),
        "{}::try_from({v:#x}) = {r:?}, want InvalidEnum",
        std::any::type_name::<T>()
    );
}

// ---------------------------------------------------------------- enum decoding

#[test]
fn enum_decoders_accept_exactly_the_spec_values() {
    // glBegin: the ten modes 0..=9 (refpage glBegin); 10 is not one.
    for v in GL_POINTS..=GL_POLYGON {
        assert_eq!(Primitive::try_from(v).unwrap().gl(), v);
    }
    decodes_as_invalid_enum::<Primitive>(GL_POLYGON + 1);
    decodes_as_invalid_enum::<Primitive>(GL_TRIANGLES + 0x100);

    // glDepthFunc: GL_NEVER..=GL_ALWAYS (0x0200..=0x0207).
    for v in GL_NEVER..=GL_ALWAYS {
        assert_eq!(CompareFunc::try_from(v).unwrap().gl(), v);
    }
    decodes_as_invalid_enum::<CompareFunc>(GL_NEVER - 1);
    decodes_as_invalid_enum::<CompareFunc>(GL_ALWAYS + 1);
    decodes_as_invalid_enum::<CompareFunc>(GL_LESS & 0xff);

    // glMatrixMode: GL_COLOR belongs to the imaging subset softgl lacks.
    for v in [GL_MODELVIEW, GL_PROJECTION, GL_TEXTURE] {
        assert_eq!(MatrixMode::try_from(v).unwrap().gl(), v);
    }
    decodes_as_invalid_enum::<MatrixMode>(GL_COLOR);
    decodes_as_invalid_enum::<MatrixMode>(GL_MODELVIEW_MATRIX);

    for v in [GL_FRONT, GL_BACK, GL_FRONT_AND_BACK] {
        assert_eq!(Face::try_from(v).unwrap().gl(), v);
    }
    // glCullFace takes no GL_LEFT/GL_RIGHT (those are draw buffers).
    decodes_as_invalid_enum::<Face>(GL_LEFT);
    decodes_as_invalid_enum::<Face>(GL_FRONT_LEFT);

    for v in [GL_CW, GL_CCW] {
        assert_eq!(FrontFace::try_from(v).unwrap().gl(), v);
    }
    decodes_as_invalid_enum::<FrontFace>(GL_CW - 1);
    decodes_as_invalid_enum::<FrontFace>(GL_CCW + 1);

    for v in [GL_FLAT, GL_SMOOTH] {
        assert_eq!(ShadeModel::try_from(v).unwrap().gl(), v);
    }
    decodes_as_invalid_enum::<ShadeModel>(GL_FLAT - 1);
    decodes_as_invalid_enum::<ShadeModel>(GL_SMOOTH + 1);

    // Blend factors of GL 1.5 table 4.2 (with the GL 1.4 constant factors).
    let factors = [
        GL_ZERO,
        GL_ONE,
        GL_SRC_COLOR,
        GL_ONE_MINUS_SRC_COLOR,
        GL_DST_COLOR,
        GL_ONE_MINUS_DST_COLOR,
        GL_SRC_ALPHA,
        GL_ONE_MINUS_SRC_ALPHA,
        GL_DST_ALPHA,
        GL_ONE_MINUS_DST_ALPHA,
        GL_SRC_ALPHA_SATURATE,
        GL_CONSTANT_COLOR,
        GL_ONE_MINUS_CONSTANT_COLOR,
        GL_CONSTANT_ALPHA,
        GL_ONE_MINUS_CONSTANT_ALPHA,
    ];
    for v in factors {
        assert_eq!(BlendFactor::try_from(v).unwrap().gl(), v);
    }
    decodes_as_invalid_enum::<BlendFactor>(2);
    decodes_as_invalid_enum::<BlendFactor>(GL_SRC_ALPHA_SATURATE + 1);
    decodes_as_invalid_enum::<BlendFactor>(GL_ONE_MINUS_CONSTANT_ALPHA + 1);

    let targets = [
        GL_PERSPECTIVE_CORRECTION_HINT,
        GL_POINT_SMOOTH_HINT,
        GL_LINE_SMOOTH_HINT,
        GL_POLYGON_SMOOTH_HINT,
        GL_FOG_HINT,
        GL_GENERATE_MIPMAP_HINT,
        GL_TEXTURE_COMPRESSION_HINT,
    ];
    for v in targets {
        assert_eq!(HintTarget::try_from(v).unwrap().gl(), v);
    }
    decodes_as_invalid_enum::<HintTarget>(GL_FASTEST);
    decodes_as_invalid_enum::<HintTarget>(GL_PERSPECTIVE_CORRECTION_HINT - 1);
    for v in [GL_DONT_CARE, GL_FASTEST, GL_NICEST] {
        assert_eq!(HintMode::try_from(v).unwrap().gl(), v);
    }
    decodes_as_invalid_enum::<HintMode>(GL_NICEST + 1);
    decodes_as_invalid_enum::<HintMode>(GL_FOG_HINT);

    for v in [GL_VENDOR, GL_RENDERER, GL_VERSION, GL_EXTENSIONS] {
        assert_eq!(StringName::try_from(v).unwrap().gl(), v);
    }
    decodes_as_invalid_enum::<StringName>(GL_EXTENSIONS + 1);
    decodes_as_invalid_enum::<StringName>(GL_VENDOR - 1);

    // glReadPixels formats (table 3.6) and types (table 3.5).
    let formats = [
        GL_COLOR_INDEX,
        GL_STENCIL_INDEX,
        GL_DEPTH_COMPONENT,
        GL_RED,
        GL_GREEN,
        GL_BLUE,
        GL_ALPHA,
        GL_RGB,
        GL_RGBA,
        GL_BGR,
        GL_BGRA,
        GL_LUMINANCE,
        GL_LUMINANCE_ALPHA,
    ];
    for v in formats {
        assert_eq!(PixelFormat::try_from(v).unwrap().gl(), v);
    }
    // GL_RGBA8 is an internal format, not a client pixel format.
    decodes_as_invalid_enum::<PixelFormat>(GL_RGBA8);
    decodes_as_invalid_enum::<PixelFormat>(GL_UNSIGNED_BYTE);
    let types = [
        GL_UNSIGNED_BYTE,
        GL_BYTE,
        GL_BITMAP,
        GL_UNSIGNED_SHORT,
        GL_SHORT,
        GL_UNSIGNED_INT,
        GL_INT,
        GL_FLOAT,
        GL_UNSIGNED_BYTE_3_3_2,
        GL_UNSIGNED_BYTE_2_3_3_REV,
        GL_UNSIGNED_SHORT_5_6_5,
        GL_UNSIGNED_SHORT_5_6_5_REV,
        GL_UNSIGNED_SHORT_4_4_4_4,
        GL_UNSIGNED_SHORT_4_4_4_4_REV,
        GL_UNSIGNED_SHORT_5_5_5_1,
        GL_UNSIGNED_SHORT_1_5_5_5_REV,
        GL_UNSIGNED_INT_8_8_8_8,
        GL_UNSIGNED_INT_8_8_8_8_REV,
        GL_UNSIGNED_INT_10_10_10_2,
        GL_UNSIGNED_INT_2_10_10_10_REV,
    ];
    for v in types {
        assert_eq!(PixelType::try_from(v).unwrap().gl(), v);
    }
    // GL_DOUBLE is no pixel type (GL 1.5 table 3.5); 2_BYTES is a list type.
    decodes_as_invalid_enum::<PixelType>(GL_DOUBLE);
    decodes_as_invalid_enum::<PixelType>(GL_2_BYTES);
    decodes_as_invalid_enum::<PixelType>(GL_RGBA);

    for &j in JUNK {
        decodes_as_invalid_enum::<Primitive>(j);
        decodes_as_invalid_enum::<CompareFunc>(j);
        decodes_as_invalid_enum::<MatrixMode>(j);
        decodes_as_invalid_enum::<Face>(j);
        decodes_as_invalid_enum::<FrontFace>(j);
        decodes_as_invalid_enum::<ShadeModel>(j);
        decodes_as_invalid_enum::<BlendFactor>(j);
        decodes_as_invalid_enum::<HintTarget>(j);
        decodes_as_invalid_enum::<HintMode>(j);
        decodes_as_invalid_enum::<StringName>(j);
        decodes_as_invalid_enum::<PixelFormat>(j);
        decodes_as_invalid_enum::<PixelType>(j);
        decodes_as_invalid_enum::<Cap>(j);
    }
}

#[test]
fn cap_decoding_distinguishes_unknown_from_unimplemented() {
    let implemented = [
        (GL_DEPTH_TEST, Cap::DepthTest),
        (GL_CULL_FACE, Cap::CullFace),
        (GL_SCISSOR_TEST, Cap::ScissorTest),
        (GL_BLEND, Cap::Blend),
        (GL_DITHER, Cap::Dither),
        (GL_LIGHTING, Cap::Lighting),
        (GL_LIGHT0, Cap::Light(0)),
        (GL_LIGHT7, Cap::Light(7)),
        (GL_COLOR_MATERIAL, Cap::ColorMaterial),
        (GL_NORMALIZE, Cap::Normalize),
        (GL_RESCALE_NORMAL, Cap::RescaleNormal),
        (GL_TEXTURE_2D, Cap::Texture(TexTarget::T2D)),
        (GL_TEXTURE_CUBE_MAP, Cap::Texture(TexTarget::CubeMap)),
        (GL_TEXTURE_GEN_Q, Cap::TexGen(3)),
        (GL_FOG, Cap::Fog),
        (GL_ALPHA_TEST, Cap::AlphaTest),
        (GL_COLOR_LOGIC_OP, Cap::ColorLogicOp),
        (GL_POLYGON_OFFSET_FILL, Cap::PolygonOffset(0)),
        (GL_POLYGON_OFFSET_POINT, Cap::PolygonOffset(2)),
        (GL_STENCIL_TEST, Cap::StencilTest),
        (GL_CLIP_PLANE0, Cap::ClipPlane(0)),
        (GL_CLIP_PLANE0 + 7, Cap::ClipPlane(7)),
        (GL_POLYGON_STIPPLE, Cap::PolygonStipple),
        (GL_POLYGON_SMOOTH, Cap::PolygonSmooth),
        (GL_LINE_SMOOTH, Cap::LineSmooth),
        (GL_LINE_STIPPLE, Cap::LineStipple),
        (GL_POINT_SMOOTH, Cap::PointSmooth),
        (GL_AUTO_NORMAL, Cap::AutoNormal),
        (GL_MAP1_COLOR_4, Cap::Map(MapTarget::Map1(MapKind::Color4))),
        (
            GL_MAP2_VERTEX_4,
            Cap::Map(MapTarget::Map2(MapKind::Vertex4)),
        ),
    ];
    for (v, c) in implemented {
        assert_eq!(Cap::try_from(v), Ok(c));
    }
    // Valid GL 1.5 capabilities softgl lacks: refused, not silently ignored.
    for &v in UNIMPLEMENTED_CAPS {
        assert!(Cap::is_known_unimplemented(v), "{v:#x}");
        assert_eq!(Cap::try_from(v), Err(Error::InvalidOperation), "{v:#x}");
    }
    // Not capabilities at all (refpage glEnable: GL_INVALID_ENUM).
    // GL_MAX_CLIP_PLANES is 8 (as in Mesa).
    for v in [GL_LIGHT7 + 1, GL_CLIP_PLANE0 + 8, GL_DEPTH_FUNC, GL_RGBA, 0] {
        assert!(!Cap::is_known_unimplemented(v), "{v:#x}");
        decodes_as_invalid_enum::<Cap>(v);
    }
}

#[test]
fn error_codes_are_the_gl_values() {
    let all = [
        (Error::InvalidEnum, GL_INVALID_ENUM, "GL_INVALID_ENUM"),
        (Error::InvalidValue, GL_INVALID_VALUE, "GL_INVALID_VALUE"),
        (
            Error::InvalidOperation,
            GL_INVALID_OPERATION,
            "GL_INVALID_OPERATION",
        ),
        (Error::StackOverflow, GL_STACK_OVERFLOW, "GL_STACK_OVERFLOW"),
        (
            Error::StackUnderflow,
            GL_STACK_UNDERFLOW,
            "GL_STACK_UNDERFLOW",
        ),
        (Error::OutOfMemory, GL_OUT_OF_MEMORY, "GL_OUT_OF_MEMORY"),
    ];
    for (e, code, name) in all {
        assert_eq!(e.code(), code);
        assert_eq!(e.to_string(), name);
    }
    // GL 1.5 table 2.3.
    assert_eq!(
        [
            GL_INVALID_ENUM,
            GL_INVALID_VALUE,
            GL_INVALID_OPERATION,
            GL_STACK_OVERFLOW,
            GL_STACK_UNDERFLOW,
            GL_OUT_OF_MEMORY
        ],
        [0x0500, 0x0501, 0x0502, 0x0503, 0x0504, 0x0505]
    );
}

// ---------------------------------------------------------------- glGetError

#[test]
fn get_error_keeps_the_first_error_until_read() {
    let mut gl = ctx(8, 8);
    assert_eq!(gl.get_error(), None, "a new context has no error");
    gl.record_error(Error::InvalidValue);
    gl.record_error(Error::InvalidEnum);
    gl.record_error(Error::StackOverflow);
    assert_eq!(
        gl.get_error(),
        Some(Error::InvalidValue),
        "first one sticks"
    );
    assert_eq!(gl.get_error(), None, "glGetError clears the flag");
    gl.record_error(Error::OutOfMemory);
    assert_eq!(gl.get_error(), Some(Error::OutOfMemory));
    assert_eq!(gl.get_error(), None);
}

#[test]
fn clear_color_between_begin_end_records_invalid_operation() {
    // glClearColor has no Result in the Rust API: its only error goes to the
    // sticky flag.
    let mut gl = ctx(8, 8);
    gl.clear_color(0.25, 0.5, 0.75, 1.0);
    let before = snapshot(&gl);
    gl.begin(Primitive::Triangles).unwrap();
    gl.clear_color(1.0, 0.0, 0.0, 0.0);
    gl.end().unwrap();
    assert_eq!(gl.get_error(), Some(Error::InvalidOperation));
    assert_eq!(gl.get_error(), None);
    assert_same_state(&before, &snapshot(&gl), "glClearColor inside begin/end");
    assert_eq!(
        gl.get_floats(GL_COLOR_CLEAR_VALUE).unwrap(),
        vec![0.25, 0.5, 0.75, 1.0]
    );
}

// ---------------------------------------------------------------- glBegin/glEnd

#[test]
fn begin_end_nesting_errors() {
    let mut gl = ctx(16, 16);
    assert_eq!(
        gl.end(),
        Err(Error::InvalidOperation),
        "glEnd without glBegin"
    );
    assert!(!gl.in_begin_end());
    gl.begin(Primitive::Points).unwrap();
    assert!(gl.in_begin_end());
    assert_eq!(gl.begin(Primitive::Lines), Err(Error::InvalidOperation));
    assert!(
        gl.in_begin_end(),
        "the failed glBegin left the first one open"
    );
    gl.end().unwrap();
    assert!(!gl.in_begin_end());
    assert_eq!(gl.end(), Err(Error::InvalidOperation));
}

#[test]
fn failed_begin_inside_begin_keeps_the_open_primitive() {
    // glBegin(TRIANGLES), v0, glBegin(POINTS) (error), v1, v2, glEnd: the
    // vertices still make one triangle with the first mode.
    let mut gl = ctx(16, 16);
    window_coords(&mut gl);
    gl.clear(GL_COLOR_BUFFER_BIT).unwrap();
    gl.color(1.0, 1.0, 1.0, 1.0);
    gl.begin(Primitive::Triangles).unwrap();
    gl.vertex(0.0, 0.0, 0.0, 1.0);
    assert_eq!(gl.begin(Primitive::Points), Err(Error::InvalidOperation));
    gl.vertex(16.0, 0.0, 0.0, 1.0);
    gl.vertex(0.0, 16.0, 0.0, 1.0);
    gl.end().unwrap();
    let img = gl.read_image();
    // (5,5) is deep inside the triangle and no vertex: only a triangle covers it.
    assert_eq!(common::px(&img, 5, 5), [255, 255, 255, 255]);
    assert_eq!(common::px(&img, 14, 14), [0, 0, 0, 0]);
}

// ---------------------------------------------------------------- queries

#[test]
fn get_string_errors() {
    let mut gl = ctx(4, 4);
    let v = gl.get_string(StringName::Version).unwrap();
    assert!(v.starts_with("1.5"), "GL_VERSION {v:?} must start with 1.5");
    for n in [
        StringName::Vendor,
        StringName::Renderer,
        StringName::Extensions,
    ] {
        let s = gl.get_string(n).unwrap();
        assert!(s.ends_with('\0'), "{n:?} has its C terminator");
    }
    gl.begin(Primitive::Points).unwrap();
    for n in [
        StringName::Vendor,
        StringName::Renderer,
        StringName::Version,
        StringName::Extensions,
    ] {
        assert_eq!(gl.get_string(n), Err(Error::InvalidOperation));
    }
    gl.end().unwrap();
}

#[test]
fn get_errors() {
    let mut gl = ctx(4, 4);
    let bad = [0u32, 0xFFFF, GL_RGBA, GL_TRIANGLES + 0x7000, 0xDEAD_BEEF];
    for p in bad {
        assert_eq!(gl.get_booleans(p), Err(Error::InvalidEnum), "{p:#x}");
        assert_eq!(gl.get_integers(p), Err(Error::InvalidEnum), "{p:#x}");
        assert_eq!(gl.get_floats(p), Err(Error::InvalidEnum), "{p:#x}");
        assert_eq!(gl.get_doubles(p), Err(Error::InvalidEnum), "{p:#x}");
        assert_eq!(gl.is_enabled_raw(p), Err(Error::InvalidEnum), "{p:#x}");
        assert_eq!(gl.get_count(p), None);
    }
    // Every pname of the snapshot list answers outside begin/end...
    for &p in common::PNAMES {
        assert!(gl.get_doubles(p).is_ok(), "{p:#x}");
    }
    // ...and none inside.
    gl.begin(Primitive::Lines).unwrap();
    for &p in common::PNAMES {
        assert_eq!(gl.get_booleans(p), Err(Error::InvalidOperation), "{p:#x}");
        assert_eq!(gl.get_integers(p), Err(Error::InvalidOperation), "{p:#x}");
        assert_eq!(gl.get_floats(p), Err(Error::InvalidOperation), "{p:#x}");
        assert_eq!(gl.get_doubles(p), Err(Error::InvalidOperation), "{p:#x}");
    }
    assert_eq!(
        gl.is_enabled_raw(GL_DEPTH_TEST),
        Err(Error::InvalidOperation)
    );
    assert_eq!(gl.is_enabled_raw(0xFFFF), Err(Error::InvalidOperation));
    gl.end().unwrap();
}

#[test]
fn unimplemented_capabilities_query_as_disabled() {
    // GL 1.5 §6.2: state for which IsEnabled is the query command can also be
    // obtained with GetBooleanv/Integerv/Floatv/Doublev. softgl cannot
    // enable these, so both queries answer false.
    let gl = ctx(4, 4);
    for &cap in UNIMPLEMENTED_CAPS {
        assert_eq!(gl.is_enabled_raw(cap), Ok(false), "glIsEnabled({cap:#x})");
        assert_eq!(
            gl.get_booleans(cap),
            Ok(vec![false]),
            "glGetBooleanv({cap:#x})"
        );
        assert_eq!(gl.get_integers(cap), Ok(vec![0]), "glGetIntegerv({cap:#x})");
    }
}

// ---------------------------------------------------------------- glEnable/glDisable

#[test]
fn enable_disable_errors_leave_state_unchanged() {
    let mut gl = ctx(4, 4);
    for cap in [
        Cap::DepthTest,
        Cap::CullFace,
        Cap::ScissorTest,
        Cap::Blend,
        Cap::Dither,
        Cap::Lighting,
        Cap::Light(0),
        Cap::Light(7),
        Cap::ColorMaterial,
        Cap::Normalize,
        Cap::RescaleNormal,
    ] {
        assert_eq!(Cap::try_from(cap.gl()), Ok(cap));
        gl.enable(cap).unwrap();
        assert!(gl.is_enabled(cap));
        assert_eq!(gl.get_booleans(cap.gl()).unwrap(), vec![true]);
        let before = snapshot(&gl);
        gl.begin(Primitive::Points).unwrap();
        assert_eq!(gl.disable(cap), Err(Error::InvalidOperation));
        assert_eq!(gl.enable(cap), Err(Error::InvalidOperation));
        gl.end().unwrap();
        assert_same_state(&before, &snapshot(&gl), "glDisable inside begin/end");
        gl.disable(cap).unwrap();
        assert!(!gl.is_enabled(cap));
        let before = snapshot(&gl);
        gl.begin(Primitive::Points).unwrap();
        assert_eq!(gl.enable(cap), Err(Error::InvalidOperation));
        gl.end().unwrap();
        assert_same_state(&before, &snapshot(&gl), "glEnable inside begin/end");
    }
}

// ---------------------------------------------------------------- glHint

#[test]
fn hint_errors() {
    let mut gl = ctx(4, 4);
    gl.hint(HintTarget::Fog, HintMode::Nicest).unwrap();
    assert_eq!(
        gl.get_integers(GL_FOG_HINT).unwrap(),
        vec![GL_NICEST as i32]
    );
    gl.hint(HintTarget::PerspectiveCorrection, HintMode::Fastest)
        .unwrap();
    assert_eq!(
        gl.get_integers(GL_PERSPECTIVE_CORRECTION_HINT).unwrap(),
        vec![GL_FASTEST as i32]
    );
    let before = snapshot(&gl);
    gl.begin(Primitive::Points).unwrap();
    assert_eq!(
        gl.hint(HintTarget::Fog, HintMode::DontCare),
        Err(Error::InvalidOperation)
    );
    assert_eq!(
        gl.hint(HintTarget::LineSmooth, HintMode::Nicest),
        Err(Error::InvalidOperation)
    );
    gl.end().unwrap();
    assert_same_state(&before, &snapshot(&gl), "glHint inside begin/end");
}

// ---------------------------------------------------------------- glClear*

/// Fills the framebuffer with a recognisable colour/depth/stencil.
fn fill(gl: &mut Context) {
    gl.clear_color(0.2, 0.4, 0.6, 0.8);
    gl.clear_depth(0.25).unwrap();
    gl.clear_stencil(0x5A).unwrap();
    gl.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
        .unwrap();
    // Different clear values, so that a wrongly executed clear shows.
    gl.clear_color(1.0, 0.0, 1.0, 0.0);
    gl.clear_depth(0.75).unwrap();
    gl.clear_stencil(0x11).unwrap();
}

fn framebuffer(gl: &mut Context) -> (Vec<u8>, Vec<u32>, Vec<u8>) {
    let img = gl.read_image().into_raw();
    let depth = gl.depth_buffer();
    let (w, h) = (gl.width() as i32, gl.height() as i32);
    let mut st = vec![0u8; (w * h) as usize];
    gl.pixel_store(GL_PACK_ALIGNMENT, 1.0).unwrap();
    gl.read_pixels(
        0,
        0,
        w,
        h,
        PixelFormat::StencilIndex,
        PixelType::UnsignedByte,
        &mut st,
    )
    .unwrap();
    gl.pixel_store(GL_PACK_ALIGNMENT, 4.0).unwrap();
    (img, depth, st)
}

#[test]
fn clear_with_undefined_bits_is_invalid_value_and_clears_nothing() {
    let mut gl = ctx(7, 5);
    fill(&mut gl);
    let fb = framebuffer(&mut gl);
    assert_eq!(&fb.0[..4], &[51, 102, 153, 204]);
    let before = snapshot(&gl);
    let all = GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT;
    for bad in [
        0x0000_0001,
        0x0000_0002,
        0x0000_0800, // between GL_STENCIL_BUFFER_BIT and GL_COLOR_BUFFER_BIT
        GL_CURRENT_BIT,
        GL_COLOR_BUFFER_BIT | 0x8000_0000,
        all | 0x0001_0000,
        0xFFFF_FFFF,
    ] {
        assert_eq!(gl.clear(bad), Err(Error::InvalidValue), "mask {bad:#x}");
    }
    assert_same_state(&before, &snapshot(&gl), "bad glClear");
    assert_eq!(
        framebuffer(&mut gl),
        fb,
        "a bad glClear changed the buffers"
    );
    // GL_ACCUM_BUFFER_BIT is one of the four defined bits: no error even
    // without an accumulation buffer, and the other buffers are untouched.
    assert_eq!(gl.clear(GL_ACCUM_BUFFER_BIT), Ok(()));
    assert_eq!(gl.clear(0), Ok(()));
    assert_eq!(framebuffer(&mut gl), fb);
}

#[test]
fn clear_family_between_begin_end() {
    let mut gl = ctx(6, 6);
    fill(&mut gl);
    let fb = framebuffer(&mut gl);
    let before = snapshot(&gl);
    gl.begin(Primitive::Triangles).unwrap();
    assert_eq!(
        gl.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT),
        Err(Error::InvalidOperation)
    );
    // Inside begin/end the begin/end error wins over the bad mask.
    assert_eq!(gl.clear(0xFFFF_FFFF), Err(Error::InvalidOperation));
    assert_eq!(gl.clear_depth(0.0), Err(Error::InvalidOperation));
    assert_eq!(gl.clear_stencil(3), Err(Error::InvalidOperation));
    assert_eq!(gl.clear_index(7.0), Err(Error::InvalidOperation));
    gl.clear_color(0.0, 1.0, 0.0, 1.0);
    gl.end().unwrap();
    assert_eq!(gl.get_error(), Some(Error::InvalidOperation));
    assert_same_state(&before, &snapshot(&gl), "glClear* inside begin/end");
    assert_eq!(framebuffer(&mut gl), fb);
}

#[test]
fn clear_values_are_clamped_not_errors() {
    // refpages glClearColor/glClearDepth: clamped to [0,1], no error.
    let mut gl = ctx(2, 2);
    gl.clear_color(-1.0, 2.0, 0.5, 1e30);
    assert_eq!(gl.get_error(), None);
    assert_eq!(
        gl.get_floats(GL_COLOR_CLEAR_VALUE).unwrap(),
        vec![0.0, 1.0, 0.5, 1.0]
    );
    gl.clear_depth(-3.0).unwrap();
    assert_eq!(gl.get_doubles(GL_DEPTH_CLEAR_VALUE).unwrap(), vec![0.0]);
    gl.clear_depth(7.0).unwrap();
    assert_eq!(gl.get_doubles(GL_DEPTH_CLEAR_VALUE).unwrap(), vec![1.0]);
    gl.clear_stencil(-1).unwrap();
    gl.clear_index(2.5).unwrap();
    assert_eq!(gl.get_floats(GL_INDEX_CLEAR_VALUE).unwrap(), vec![2.5]);
}

// ---------------------------------------------------------------- viewport, depth, scissor

#[test]
fn viewport_errors() {
    let mut gl = ctx(32, 16);
    assert_eq!(gl.get_integers(GL_VIEWPORT).unwrap(), vec![0, 0, 32, 16]);
    gl.viewport(-1, -2, 10, 11).unwrap(); // negative origins are fine
    let before = snapshot(&gl);
    for (w, h) in [(-1, 5), (5, -1), (-1, -1), (i32::MIN, 0), (0, i32::MIN)] {
        assert_eq!(gl.viewport(0, 0, w, h), Err(Error::InvalidValue), "{w}x{h}");
    }
    gl.begin(Primitive::Points).unwrap();
    assert_eq!(gl.viewport(1, 1, 2, 2), Err(Error::InvalidOperation));
    assert_eq!(gl.viewport(1, 1, -2, 2), Err(Error::InvalidOperation));
    gl.end().unwrap();
    assert_same_state(&before, &snapshot(&gl), "bad glViewport");
    assert_eq!(gl.get_integers(GL_VIEWPORT).unwrap(), vec![-1, -2, 10, 11]);
    // Zero size is legal; larger than GL_MAX_VIEWPORT_DIMS is clamped (§2.11.1).
    gl.viewport(3, 4, 0, 0).unwrap();
    assert_eq!(gl.get_integers(GL_VIEWPORT).unwrap(), vec![3, 4, 0, 0]);
    let max = gl.get_integers(GL_MAX_VIEWPORT_DIMS).unwrap();
    assert_eq!(max, vec![16384, 16384]);
    gl.viewport(0, 0, i32::MAX, 1 << 20).unwrap();
    assert_eq!(
        gl.get_integers(GL_VIEWPORT).unwrap(),
        vec![0, 0, 16384, 16384]
    );
}

#[test]
fn depth_range_errors() {
    let mut gl = ctx(4, 4);
    gl.depth_range(0.25, 0.75).unwrap();
    let before = snapshot(&gl);
    gl.begin(Primitive::Points).unwrap();
    assert_eq!(gl.depth_range(0.0, 1.0), Err(Error::InvalidOperation));
    gl.end().unwrap();
    assert_same_state(&before, &snapshot(&gl), "glDepthRange inside begin/end");
    // Clamped, and near > far is legal.
    gl.depth_range(2.0, -1.0).unwrap();
    assert_eq!(gl.get_doubles(GL_DEPTH_RANGE).unwrap(), vec![1.0, 0.0]);
}

#[test]
fn depth_func_and_mask_errors() {
    let mut gl = ctx(4, 4);
    for f in GL_NEVER..=GL_ALWAYS {
        gl.depth_func(CompareFunc::try_from(f).unwrap()).unwrap();
        assert_eq!(gl.get_integers(GL_DEPTH_FUNC).unwrap(), vec![f as i32]);
    }
    gl.depth_func(CompareFunc::Gequal).unwrap();
    gl.depth_mask(false).unwrap();
    let before = snapshot(&gl);
    gl.begin(Primitive::Points).unwrap();
    assert_eq!(
        gl.depth_func(CompareFunc::Less),
        Err(Error::InvalidOperation)
    );
    assert_eq!(gl.depth_mask(true), Err(Error::InvalidOperation));
    gl.end().unwrap();
    assert_same_state(&before, &snapshot(&gl), "glDepthFunc/Mask inside begin/end");
    assert_eq!(gl.get_booleans(GL_DEPTH_WRITEMASK).unwrap(), vec![false]);
}

#[test]
fn color_mask_errors() {
    let mut gl = ctx(4, 4);
    gl.color_mask(true, false, true, false).unwrap();
    let before = snapshot(&gl);
    gl.begin(Primitive::Points).unwrap();
    assert_eq!(
        gl.color_mask(false, true, false, true),
        Err(Error::InvalidOperation)
    );
    gl.end().unwrap();
    assert_same_state(&before, &snapshot(&gl), "glColorMask inside begin/end");
    assert_eq!(
        gl.get_booleans(GL_COLOR_WRITEMASK).unwrap(),
        vec![true, false, true, false]
    );
}

#[test]
fn scissor_errors() {
    let mut gl = ctx(20, 10);
    assert_eq!(gl.get_integers(GL_SCISSOR_BOX).unwrap(), vec![0, 0, 20, 10]);
    gl.scissor(-5, -6, 7, 8).unwrap();
    let before = snapshot(&gl);
    for (w, h) in [(-1, 0), (0, -1), (-3, -3), (i32::MIN, 4)] {
        assert_eq!(gl.scissor(1, 1, w, h), Err(Error::InvalidValue), "{w}x{h}");
    }
    gl.begin(Primitive::Points).unwrap();
    assert_eq!(gl.scissor(1, 1, 1, 1), Err(Error::InvalidOperation));
    gl.end().unwrap();
    assert_same_state(&before, &snapshot(&gl), "bad glScissor");
    assert_eq!(gl.get_integers(GL_SCISSOR_BOX).unwrap(), vec![-5, -6, 7, 8]);
}

// ---------------------------------------------------------------- matrices

fn stack_depth_pname(m: MatrixMode) -> (u32, u32, usize) {
    match m {
        MatrixMode::Modelview => (GL_MODELVIEW_STACK_DEPTH, GL_MAX_MODELVIEW_STACK_DEPTH, 32),
        MatrixMode::Projection => (GL_PROJECTION_STACK_DEPTH, GL_MAX_PROJECTION_STACK_DEPTH, 32),
        MatrixMode::Texture => (GL_TEXTURE_STACK_DEPTH, GL_MAX_TEXTURE_STACK_DEPTH, 10),
    }
}

#[test]
fn push_matrix_overflows_at_the_stack_limit() {
    // Mesa's limits: modelview 32, projection 32, texture 10 (GL 1.5 table
    // 6.31 requires at least 32, 2 and 2).
    for mode in [
        MatrixMode::Modelview,
        MatrixMode::Projection,
        MatrixMode::Texture,
    ] {
        let mut gl = ctx(4, 4);
        let (depth_p, max_p, max) = stack_depth_pname(mode);
        assert_eq!(gl.get_integers(max_p).unwrap(), vec![max as i32]);
        gl.matrix_mode(mode).unwrap();
        for i in 1..max {
            assert_eq!(gl.matrix_stack_depth(mode), i);
            gl.translate(i as f32, 0.0, 0.0).unwrap();
            gl.push_matrix()
                .unwrap_or_else(|e| panic!("{mode:?}: push {i} failed: {e}"));
        }
        assert_eq!(gl.matrix_stack_depth(mode), max);
        assert_eq!(gl.get_integers(depth_p).unwrap(), vec![max as i32]);
        gl.scale(2.0, 3.0, 4.0).unwrap();
        let top = gl.matrix(mode);
        let before = snapshot(&gl);
        assert_eq!(gl.push_matrix(), Err(Error::StackOverflow), "{mode:?}");
        assert_eq!(gl.push_matrix(), Err(Error::StackOverflow), "{mode:?}");
        assert_same_state(&before, &snapshot(&gl), "overflowing glPushMatrix");
        assert_eq!(gl.matrix(mode), top);
        // The stack still pops back to what was pushed.
        gl.pop_matrix().unwrap();
        let mut expect = [0.0f32; 16];
        expect[0] = 1.0;
        expect[5] = 1.0;
        expect[10] = 1.0;
        expect[15] = 1.0;
        expect[12] = (1..max).map(|i| i as f32).sum();
        assert_eq!(gl.matrix(mode), expect, "{mode:?} after one pop");
        // Other stacks are unaffected.
        for other in [
            MatrixMode::Modelview,
            MatrixMode::Projection,
            MatrixMode::Texture,
        ] {
            if other != mode {
                assert_eq!(gl.matrix_stack_depth(other), 1);
            }
        }
    }
}

#[test]
fn pop_matrix_underflows_with_one_matrix() {
    for mode in [
        MatrixMode::Modelview,
        MatrixMode::Projection,
        MatrixMode::Texture,
    ] {
        let mut gl = ctx(4, 4);
        gl.matrix_mode(mode).unwrap();
        gl.rotate(30.0, 1.0, 2.0, 3.0).unwrap();
        let before = snapshot(&gl);
        assert_eq!(gl.pop_matrix(), Err(Error::StackUnderflow), "{mode:?}");
        assert_same_state(&before, &snapshot(&gl), "underflowing glPopMatrix");
        gl.push_matrix().unwrap();
        gl.pop_matrix().unwrap();
        assert_eq!(gl.pop_matrix(), Err(Error::StackUnderflow));
        assert_same_state(&before, &snapshot(&gl), "push, pop, bad pop");
    }
}

#[test]
fn matrix_commands_between_begin_end() {
    let mut gl = ctx(4, 4);
    gl.matrix_mode(MatrixMode::Projection).unwrap();
    gl.frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0).unwrap();
    gl.push_matrix().unwrap();
    gl.matrix_mode(MatrixMode::Modelview).unwrap();
    gl.translate(1.0, 2.0, 3.0).unwrap();
    gl.push_matrix().unwrap();
    let before = snapshot(&gl);
    let m = [2.0f32; 16];
    let md = [3.0f64; 16];
    gl.begin(Primitive::Triangles).unwrap();
    type Cmd = fn(&mut Context, &[f32; 16], &[f64; 16]) -> GlResult;
    let cmds: &[(&str, Cmd)] = &[
        ("glMatrixMode", |g, _, _| g.matrix_mode(MatrixMode::Texture)),
        ("glLoadIdentity", |g, _, _| g.load_identity()),
        ("glLoadMatrixf", |g, m, _| g.load_matrix(m)),
        ("glLoadMatrixd", |g, _, d| g.load_matrix_d(d)),
        ("glMultMatrixf", |g, m, _| g.mult_matrix(m)),
        ("glMultMatrixd", |g, _, d| g.mult_matrix_d(d)),
        ("glLoadTransposeMatrixf", |g, m, _| {
            g.load_transpose_matrix(m)
        }),
        ("glLoadTransposeMatrixd", |g, _, d| {
            g.load_transpose_matrix_d(d)
        }),
        ("glMultTransposeMatrixf", |g, m, _| {
            g.mult_transpose_matrix(m)
        }),
        ("glMultTransposeMatrixd", |g, _, d| {
            g.mult_transpose_matrix_d(d)
        }),
        ("glPushMatrix", |g, _, _| g.push_matrix()),
        ("glPopMatrix", |g, _, _| g.pop_matrix()),
        ("glTranslatef", |g, _, _| g.translate(1.0, 1.0, 1.0)),
        ("glRotatef", |g, _, _| g.rotate(45.0, 0.0, 0.0, 1.0)),
        ("glScalef", |g, _, _| g.scale(2.0, 2.0, 2.0)),
        ("glFrustum", |g, _, _| {
            g.frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 2.0)
        }),
        ("glOrtho", |g, _, _| g.ortho(-1.0, 1.0, -1.0, 1.0, 1.0, 2.0)),
        // Invalid values too: the begin/end error is the one reported.
        ("bad glFrustum", |g, _, _| {
            g.frustum(0.0, 0.0, 0.0, 0.0, -1.0, -1.0)
        }),
        ("bad glOrtho", |g, _, _| {
            g.ortho(1.0, 1.0, 1.0, 1.0, 1.0, 1.0)
        }),
    ];
    for (name, f) in cmds {
        assert_eq!(f(&mut gl, &m, &md), Err(Error::InvalidOperation), "{name}");
    }
    assert_eq!(gl.current_matrix_mode(), MatrixMode::Modelview);
    gl.end().unwrap();
    assert_same_state(&before, &snapshot(&gl), "matrix commands inside begin/end");
    assert_eq!(gl.matrix_stack_depth(MatrixMode::Modelview), 2);
    assert_eq!(gl.matrix_stack_depth(MatrixMode::Projection), 2);
}

#[test]
fn frustum_and_ortho_invalid_values() {
    let mut gl = ctx(4, 4);
    gl.matrix_mode(MatrixMode::Projection).unwrap();
    gl.translate(0.5, 0.25, 0.0).unwrap();
    let before = snapshot(&gl);
    // refpage glFrustum: near or far not positive, left = right,
    // bottom = top, near = far.
    let bad_frustum: &[[f64; 6]] = &[
        [-1.0, 1.0, -1.0, 1.0, 0.0, 10.0],
        [-1.0, 1.0, -1.0, 1.0, -1.0, 10.0],
        [-1.0, 1.0, -1.0, 1.0, 1.0, 0.0],
        [-1.0, 1.0, -1.0, 1.0, 1.0, -10.0],
        [-0.0, -0.0, -1.0, 1.0, 1.0, 10.0],
        [1.0, 1.0, -1.0, 1.0, 1.0, 10.0],
        [-1.0, 1.0, 2.0, 2.0, 1.0, 10.0],
        [-1.0, 1.0, -1.0, 1.0, 3.0, 3.0],
        [-1.0, 1.0, -1.0, 1.0, -0.0, 10.0],
    ];
    for a in bad_frustum {
        assert_eq!(
            gl.frustum(a[0], a[1], a[2], a[3], a[4], a[5]),
            Err(Error::InvalidValue),
            "glFrustum{a:?}"
        );
    }
    // refpage glOrtho: left = right, bottom = top, near = far (negative
    // near/far are legal).
    let bad_ortho: &[[f64; 6]] = &[
        [2.0, 2.0, -1.0, 1.0, -1.0, 1.0],
        [-1.0, 1.0, 5.0, 5.0, -1.0, 1.0],
        [-1.0, 1.0, -1.0, 1.0, 0.5, 0.5],
        [0.0, -0.0, 0.0, -0.0, 0.0, -0.0],
    ];
    for a in bad_ortho {
        assert_eq!(
            gl.ortho(a[0], a[1], a[2], a[3], a[4], a[5]),
            Err(Error::InvalidValue),
            "glOrtho{a:?}"
        );
    }
    assert_same_state(&before, &snapshot(&gl), "bad glFrustum/glOrtho");
    // Legal corner cases: right < left, far < near, negative ortho planes.
    gl.frustum(1.0, -1.0, 1.0, -1.0, 2.0, 1.0).unwrap();
    gl.ortho(1.0, -1.0, -2.0, -3.0, -5.0, -4.0).unwrap();
}

// ---------------------------------------------------------------- polygon state, blending

#[test]
fn shade_front_cull_errors() {
    let mut gl = ctx(4, 4);
    gl.shade_model(ShadeModel::Flat).unwrap();
    gl.front_face(FrontFace::Cw).unwrap();
    gl.cull_face(Face::FrontAndBack).unwrap();
    assert_eq!(
        gl.get_integers(GL_SHADE_MODEL).unwrap(),
        vec![GL_FLAT as i32]
    );
    assert_eq!(gl.get_integers(GL_FRONT_FACE).unwrap(), vec![GL_CW as i32]);
    assert_eq!(
        gl.get_integers(GL_CULL_FACE_MODE).unwrap(),
        vec![GL_FRONT_AND_BACK as i32]
    );
    let before = snapshot(&gl);
    gl.begin(Primitive::Quads).unwrap();
    assert_eq!(
        gl.shade_model(ShadeModel::Smooth),
        Err(Error::InvalidOperation)
    );
    assert_eq!(gl.front_face(FrontFace::Ccw), Err(Error::InvalidOperation));
    assert_eq!(gl.cull_face(Face::Back), Err(Error::InvalidOperation));
    gl.end().unwrap();
    assert_same_state(&before, &snapshot(&gl), "polygon state inside begin/end");
}

#[test]
fn blend_func_errors() {
    use BlendFactor::*;
    let mut gl = ctx(4, 4);
    gl.blend_func(SrcAlpha, OneMinusSrcAlpha).unwrap();
    let before = snapshot(&gl);
    // GL 1.5 §4.1.8 table 4.2: SRC_ALPHA_SATURATE is a source factor only.
    assert_eq!(
        gl.blend_func(One, SrcAlphaSaturate),
        Err(Error::InvalidEnum)
    );
    assert_eq!(
        gl.blend_func_separate(One, Zero, One, SrcAlphaSaturate),
        Err(Error::InvalidEnum)
    );
    assert_eq!(gl.blend_equation(GL_BLEND), Err(Error::InvalidEnum));
    gl.begin(Primitive::Points).unwrap();
    assert_eq!(
        gl.blend_color(1.0, 1.0, 1.0, 1.0),
        Err(Error::InvalidOperation)
    );
    assert_eq!(gl.blend_equation(GL_MIN), Err(Error::InvalidOperation));
    assert_eq!(gl.blend_func(One, One), Err(Error::InvalidOperation));
    gl.end().unwrap();
    assert_same_state(&before, &snapshot(&gl), "bad glBlendFunc");
    // GL 1.4+: SRC_COLOR as a source and DST_COLOR as a destination are legal.
    gl.blend_func(SrcColor, DstColor).unwrap();
    // GL 1.4: the constant factors (with glBlendColor).
    gl.blend_func(ConstantColor, OneMinusConstantAlpha).unwrap();
    gl.blend_func(SrcAlphaSaturate, OneMinusSrcColor).unwrap();
    assert_eq!(
        gl.get_integers(GL_BLEND_SRC).unwrap(),
        vec![GL_SRC_ALPHA_SATURATE as i32]
    );
    assert_eq!(
        gl.get_integers(GL_BLEND_DST).unwrap(),
        vec![GL_ONE_MINUS_SRC_COLOR as i32]
    );
}

// ---------------------------------------------------------------- glRect, glFlush, glFinish

#[test]
fn rect_flush_finish_between_begin_end() {
    let mut gl = ctx(16, 16);
    window_coords(&mut gl);
    gl.clear(GL_COLOR_BUFFER_BIT).unwrap();
    gl.color(0.0, 1.0, 0.0, 1.0);
    gl.begin(Primitive::Triangles).unwrap();
    gl.vertex(0.0, 0.0, 0.0, 1.0);
    assert_eq!(gl.rect(8.0, 8.0, 16.0, 16.0), Err(Error::InvalidOperation));
    assert!(gl.in_begin_end(), "glRect must not end the open primitive");
    assert_eq!(gl.flush(), Err(Error::InvalidOperation));
    assert_eq!(gl.finish(), Err(Error::InvalidOperation));
    gl.vertex(8.0, 0.0, 0.0, 1.0);
    gl.vertex(0.0, 8.0, 0.0, 1.0);
    gl.end().unwrap();
    let img = gl.read_image();
    assert_eq!(common::px(&img, 2, 2), [0, 255, 0, 255], "the triangle");
    assert_eq!(
        common::px(&img, 12, 12),
        [0, 0, 0, 0],
        "the rejected glRect drew nothing"
    );
    // And a legal glRect does draw.
    gl.rect(8.0, 8.0, 16.0, 16.0).unwrap();
    gl.finish().unwrap();
    assert_eq!(common::px(&gl.read_image(), 12, 12), [0, 255, 0, 255]);
}

// ---------------------------------------------------------------- glPixelStore

#[test]
fn pixel_store_errors() {
    let mut gl = ctx(4, 4);
    for bad in [
        0u32,
        GL_PACK_ALIGNMENT + 0x100,
        GL_RGBA,
        GL_MAP_COLOR,
        GL_INDEX_SHIFT,
    ] {
        assert_eq!(
            gl.pixel_store(bad, 1.0),
            Err(Error::InvalidEnum),
            "{bad:#x}"
        );
    }
    let ints = [
        GL_PACK_ROW_LENGTH,
        GL_PACK_SKIP_ROWS,
        GL_PACK_SKIP_PIXELS,
        GL_PACK_IMAGE_HEIGHT,
        GL_PACK_SKIP_IMAGES,
        GL_UNPACK_ROW_LENGTH,
        GL_UNPACK_SKIP_ROWS,
        GL_UNPACK_SKIP_PIXELS,
        GL_UNPACK_IMAGE_HEIGHT,
        GL_UNPACK_SKIP_IMAGES,
    ];
    for (i, &p) in ints.iter().enumerate() {
        gl.pixel_store(p, (i + 1) as f64).unwrap();
    }
    gl.pixel_store(GL_PACK_ALIGNMENT, 2.0).unwrap();
    gl.pixel_store(GL_UNPACK_ALIGNMENT, 8.0).unwrap();
    gl.pixel_store(GL_PACK_SWAP_BYTES, 1.0).unwrap();
    let before = snapshot(&gl);
    // refpage glPixelStore: negative row length, pixel skip or row skip.
    for &p in &ints {
        assert_eq!(gl.pixel_store(p, -1.0), Err(Error::InvalidValue), "{p:#x}");
        assert_eq!(gl.pixel_store(p, -1e9), Err(Error::InvalidValue), "{p:#x}");
    }
    // An alignment other than 1, 2, 4 or 8.
    for p in [GL_PACK_ALIGNMENT, GL_UNPACK_ALIGNMENT] {
        for a in [0.0, 3.0, 5.0, 6.0, 7.0, 16.0, -1.0, -4.0, 1024.0] {
            assert_eq!(
                gl.pixel_store(p, a),
                Err(Error::InvalidValue),
                "{p:#x} = {a}"
            );
        }
    }
    gl.begin(Primitive::Points).unwrap();
    assert_eq!(
        gl.pixel_store(GL_PACK_ALIGNMENT, 1.0),
        Err(Error::InvalidOperation)
    );
    assert_eq!(
        gl.pixel_store(GL_PACK_ROW_LENGTH, 0.0),
        Err(Error::InvalidOperation)
    );
    gl.end().unwrap();
    assert_same_state(&before, &snapshot(&gl), "bad glPixelStore");
    assert_eq!(gl.get_integers(GL_PACK_ALIGNMENT).unwrap(), vec![2]);
    assert_eq!(gl.get_integers(GL_UNPACK_ALIGNMENT).unwrap(), vec![8]);
    assert_eq!(gl.get_integers(GL_PACK_ROW_LENGTH).unwrap(), vec![1]);
    // glPixelStoref: integer parameters are rounded to the nearest integer
    // (GL 1.5 §3.6.1), so 2.6 is 3 and an alignment of 3.9 is 4.
    gl.pixel_store(GL_PACK_ROW_LENGTH, 2.6).unwrap();
    assert_eq!(gl.get_integers(GL_PACK_ROW_LENGTH).unwrap(), vec![3]);
    gl.pixel_store(GL_PACK_ALIGNMENT, 3.9).unwrap();
    assert_eq!(gl.get_integers(GL_PACK_ALIGNMENT).unwrap(), vec![4]);
    // A boolean parameter is true for any non-zero value.
    gl.pixel_store(GL_UNPACK_LSB_FIRST, 0.25).unwrap();
    assert_eq!(gl.get_booleans(GL_UNPACK_LSB_FIRST).unwrap(), vec![true]);
    gl.pixel_store(GL_UNPACK_LSB_FIRST, 0.0).unwrap();
    assert_eq!(gl.get_booleans(GL_UNPACK_LSB_FIRST).unwrap(), vec![false]);
}

// ---------------------------------------------------------------- glReadPixels

const SENTINEL: u8 = 0xA5;

#[test]
fn read_pixels_errors_write_nothing() {
    let mut gl = ctx(8, 8);
    fill(&mut gl);
    let before = snapshot(&gl);
    let mut buf = vec![SENTINEL; 4096];
    let mut read = |gl: &mut Context, w: i32, h: i32, f: PixelFormat, t: PixelType| {
        buf.fill(SENTINEL);
        let r = gl.read_pixels(0, 0, w, h, f, t, &mut buf);
        assert!(
            buf.iter().all(|&b| b == SENTINEL) || r.is_ok(),
            "erroring glReadPixels({w}, {h}, {f:?}, {t:?}) wrote to the buffer"
        );
        r
    };
    use PixelFormat as F;
    use PixelType as T;
    // Negative width or height: GL_INVALID_VALUE.
    for (w, h) in [(-1, 1), (1, -1), (-5, -5), (i32::MIN, 2)] {
        assert_eq!(
            read(&mut gl, w, h, F::Rgba, T::UnsignedByte),
            Err(Error::InvalidValue),
            "{w}x{h}"
        );
    }
    // GL_BITMAP with a format other than COLOR_INDEX/STENCIL_INDEX: GL_INVALID_ENUM.
    for f in [
        F::Rgba,
        F::Rgb,
        F::DepthComponent,
        F::Luminance,
        F::Alpha,
        F::Bgra,
    ] {
        assert_eq!(
            read(&mut gl, 2, 2, f, T::Bitmap),
            Err(Error::InvalidEnum),
            "{f:?}/BITMAP"
        );
    }
    // COLOR_INDEX from an RGBA colour buffer: GL_INVALID_OPERATION.
    for t in [T::UnsignedByte, T::Float, T::Bitmap, T::Int] {
        assert_eq!(
            read(&mut gl, 2, 2, F::ColorIndex, t),
            Err(Error::InvalidOperation),
            "COLOR_INDEX/{t:?}"
        );
    }
    // Packed 3-component types need GL_RGB; 4-component need RGBA or BGRA.
    let packed3 = [
        T::UnsignedByte332,
        T::UnsignedByte233Rev,
        T::UnsignedShort565,
        T::UnsignedShort565Rev,
    ];
    let packed4 = [
        T::UnsignedShort4444,
        T::UnsignedShort4444Rev,
        T::UnsignedShort5551,
        T::UnsignedShort1555Rev,
        T::UnsignedInt8888,
        T::UnsignedInt8888Rev,
        T::UnsignedInt1010102,
        T::UnsignedInt2101010Rev,
    ];
    let all_formats = [
        F::StencilIndex,
        F::DepthComponent,
        F::Red,
        F::Green,
        F::Blue,
        F::Alpha,
        F::Rgb,
        F::Rgba,
        F::Bgr,
        F::Bgra,
        F::Luminance,
        F::LuminanceAlpha,
    ];
    for t in packed3 {
        for f in all_formats {
            let r = read(&mut gl, 2, 2, f, t);
            if f == F::Rgb {
                assert_eq!(r, Ok(()), "{f:?}/{t:?}");
            } else {
                assert_eq!(r, Err(Error::InvalidOperation), "{f:?}/{t:?}");
            }
        }
    }
    for t in packed4 {
        for f in all_formats {
            let r = read(&mut gl, 2, 2, f, t);
            if f == F::Rgba || f == F::Bgra {
                assert_eq!(r, Ok(()), "{f:?}/{t:?}");
            } else {
                assert_eq!(r, Err(Error::InvalidOperation), "{f:?}/{t:?}");
            }
        }
    }
    // Between glBegin and glEnd: GL_INVALID_OPERATION, even for otherwise
    // bad arguments.
    gl.begin(Primitive::Points).unwrap();
    assert_eq!(
        read(&mut gl, 2, 2, F::Rgba, T::UnsignedByte),
        Err(Error::InvalidOperation)
    );
    assert_eq!(
        read(&mut gl, -2, 2, F::Rgba, T::UnsignedByte),
        Err(Error::InvalidOperation)
    );
    gl.end().unwrap();
    assert_same_state(&before, &snapshot(&gl), "bad glReadPixels");
    // A zero-sized read is legal and writes nothing.
    assert_eq!(read(&mut gl, 0, 0, F::Rgba, T::UnsignedByte), Ok(()));
    assert!(buf.iter().all(|&b| b == SENTINEL));
}

#[test]
fn read_pixels_needs_the_buffers_it_reads() {
    // refpage glReadPixels: DEPTH_COMPONENT without a depth buffer and
    // STENCIL_INDEX without a stencil buffer are GL_INVALID_OPERATION.
    let mut none = Context::builder(6, 6)
        .depth_bits(0)
        .stencil_bits(0)
        .threads(1)
        .build()
        .unwrap();
    assert_eq!(none.get_integers(GL_DEPTH_BITS).unwrap(), vec![0]);
    assert_eq!(none.get_integers(GL_STENCIL_BITS).unwrap(), vec![0]);
    let mut buf = vec![SENTINEL; 256];
    for t in [
        PixelType::UnsignedInt,
        PixelType::Float,
        PixelType::UnsignedShort,
    ] {
        assert_eq!(
            none.read_pixels(0, 0, 2, 2, PixelFormat::DepthComponent, t, &mut buf),
            Err(Error::InvalidOperation),
            "depth {t:?}"
        );
        assert_eq!(
            none.read_pixels(0, 0, 2, 2, PixelFormat::StencilIndex, t, &mut buf),
            Err(Error::InvalidOperation),
            "stencil {t:?}"
        );
    }
    assert!(buf.iter().all(|&b| b == SENTINEL));
    assert!(none.depth_buffer().is_empty());
    // Colour reads still work.
    none.read_pixels(
        0,
        0,
        2,
        2,
        PixelFormat::Rgba,
        PixelType::UnsignedByte,
        &mut buf,
    )
    .unwrap();

    // Depth without stencil, stencil without depth.
    let mut depth_only = Context::builder(4, 4)
        .depth_bits(24)
        .stencil_bits(0)
        .threads(1)
        .build()
        .unwrap();
    assert_eq!(
        depth_only.read_pixels(
            0,
            0,
            1,
            1,
            PixelFormat::StencilIndex,
            PixelType::UnsignedByte,
            &mut buf
        ),
        Err(Error::InvalidOperation)
    );
    depth_only
        .read_pixels(
            0,
            0,
            1,
            1,
            PixelFormat::DepthComponent,
            PixelType::UnsignedInt,
            &mut buf,
        )
        .unwrap();
    let mut stencil_only = Context::builder(4, 4)
        .depth_bits(0)
        .stencil_bits(8)
        .threads(1)
        .build()
        .unwrap();
    assert_eq!(
        stencil_only.read_pixels(
            0,
            0,
            1,
            1,
            PixelFormat::DepthComponent,
            PixelType::Float,
            &mut buf
        ),
        Err(Error::InvalidOperation)
    );
    stencil_only
        .read_pixels(
            0,
            0,
            1,
            1,
            PixelFormat::StencilIndex,
            PixelType::UnsignedByte,
            &mut buf,
        )
        .unwrap();
}

#[test]
fn read_pixels_destination_too_small() {
    // The Rust API's own check: `out` must hold read_pixels_size() bytes.
    let mut gl = ctx(8, 8);
    fill(&mut gl);
    use PixelFormat as F;
    use PixelType as T;
    // 3×2 RGB bytes, alignment 4: rows of 9 bytes padded to 12; 12 + 9 = 21.
    assert_eq!(gl.read_pixels_size(3, 2, F::Rgb, T::UnsignedByte), 21);
    let mut small = vec![SENTINEL; 20];
    assert_eq!(
        gl.read_pixels(0, 0, 3, 2, F::Rgb, T::UnsignedByte, &mut small),
        Err(Error::InvalidOperation)
    );
    assert!(small.iter().all(|&b| b == SENTINEL));
    let mut ok = vec![SENTINEL; 21];
    gl.read_pixels(0, 0, 3, 2, F::Rgb, T::UnsignedByte, &mut ok)
        .unwrap();
    // Pack parameters grow the requirement: skip 1 row and 2 pixels, rows of 5.
    gl.pixel_store(GL_PACK_ROW_LENGTH, 5.0).unwrap();
    gl.pixel_store(GL_PACK_SKIP_ROWS, 1.0).unwrap();
    gl.pixel_store(GL_PACK_SKIP_PIXELS, 2.0).unwrap();
    // stride = 15 → 16; offset = 16 + 6; size = 22 + 16 + 9 = 47.
    assert_eq!(gl.read_pixels_size(3, 2, F::Rgb, T::UnsignedByte), 47);
    assert_eq!(
        gl.read_pixels(0, 0, 3, 2, F::Rgb, T::UnsignedByte, &mut ok),
        Err(Error::InvalidOperation)
    );
    let mut big = vec![SENTINEL; 46];
    assert_eq!(
        gl.read_pixels(0, 0, 3, 2, F::Rgb, T::UnsignedByte, &mut big),
        Err(Error::InvalidOperation)
    );
    assert!(big.iter().all(|&b| b == SENTINEL));
    big.push(SENTINEL);
    gl.read_pixels(0, 0, 3, 2, F::Rgb, T::UnsignedByte, &mut big)
        .unwrap();
    // Zero-sized requests need nothing and are legal; negative ones are not.
    assert_eq!(gl.read_pixels_size(0, 5, F::Rgba, T::Float), 0);
    assert_eq!(
        gl.read_pixels(0, 0, 0, 5, F::Rgba, T::Float, &mut []),
        Ok(())
    );
    assert_eq!(
        gl.read_pixels(0, 0, -1, 5, F::Rgba, T::Float, &mut []),
        Err(Error::InvalidValue)
    );
}

// ---------------------------------------------------------------- everything between begin/end

#[test]
fn every_state_command_between_begin_end_is_invalid_operation() {
    // refpage glBegin: only glVertex, glColor, glNormal, glTexCoord (and
    // others softgl lacks) are allowed between glBegin and glEnd. Each other
    // command fails and changes nothing; the open primitive survives.
    type Cmd = fn(&mut Context) -> GlResult;
    let cmds: &[(&str, Cmd)] = &[
        ("glBegin", |g| g.begin(Primitive::Points)),
        ("glEnable", |g| g.enable(Cap::Blend)),
        ("glDisable", |g| g.disable(Cap::Dither)),
        ("glHint", |g| g.hint(HintTarget::Fog, HintMode::Fastest)),
        ("glClear", |g| g.clear(GL_COLOR_BUFFER_BIT)),
        ("glClearDepth", |g| g.clear_depth(0.5)),
        ("glClearStencil", |g| g.clear_stencil(1)),
        ("glClearIndex", |g| g.clear_index(1.0)),
        ("glViewport", |g| g.viewport(1, 2, 3, 4)),
        ("glDepthRange", |g| g.depth_range(0.5, 0.6)),
        ("glDepthFunc", |g| g.depth_func(CompareFunc::Never)),
        ("glDepthMask", |g| g.depth_mask(false)),
        ("glColorMask", |g| g.color_mask(false, false, false, false)),
        ("glScissor", |g| g.scissor(1, 1, 1, 1)),
        ("glMatrixMode", |g| g.matrix_mode(MatrixMode::Projection)),
        ("glLoadIdentity", |g| g.load_identity()),
        ("glPushMatrix", |g| g.push_matrix()),
        ("glPopMatrix", |g| g.pop_matrix()),
        ("glTranslatef", |g| g.translate(1.0, 0.0, 0.0)),
        ("glRotatef", |g| g.rotate(10.0, 1.0, 0.0, 0.0)),
        ("glScalef", |g| g.scale(1.0, 2.0, 1.0)),
        ("glFrustum", |g| g.frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 3.0)),
        ("glOrtho", |g| g.ortho(-1.0, 1.0, -1.0, 1.0, 1.0, 3.0)),
        ("glShadeModel", |g| g.shade_model(ShadeModel::Flat)),
        ("glFrontFace", |g| g.front_face(FrontFace::Cw)),
        ("glCullFace", |g| g.cull_face(Face::Front)),
        ("glBlendFunc", |g| {
            g.blend_func(BlendFactor::One, BlendFactor::One)
        }),
        ("glRectf", |g| g.rect(0.0, 0.0, 1.0, 1.0)),
        ("glFlush", |g| g.flush()),
        ("glFinish", |g| g.finish()),
        ("glPixelStore", |g| g.pixel_store(GL_PACK_ALIGNMENT, 1.0)),
        ("glReadPixels", |g| {
            let mut b = [0u8; 16];
            g.read_pixels(
                0,
                0,
                1,
                1,
                PixelFormat::Rgba,
                PixelType::UnsignedByte,
                &mut b,
            )
        }),
        ("glGetString", |g| {
            g.get_string(StringName::Vendor).map(drop)
        }),
        ("glGetIntegerv", |g| g.get_integers(GL_VIEWPORT).map(drop)),
        ("glGetBooleanv", |g| g.get_booleans(GL_BLEND).map(drop)),
        ("glGetFloatv", |g| g.get_floats(GL_CURRENT_COLOR).map(drop)),
        ("glGetDoublev", |g| g.get_doubles(GL_DEPTH_RANGE).map(drop)),
        ("glIsEnabled", |g| g.is_enabled_raw(GL_BLEND).map(drop)),
    ];
    let mut gl = ctx(16, 16);
    window_coords(&mut gl);
    gl.clear_color(0.0, 0.0, 1.0, 1.0);
    gl.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT).unwrap();
    let before = snapshot(&gl);
    let img_before = gl.read_image();
    gl.color(1.0, 0.0, 0.0, 1.0);
    gl.begin(Primitive::Triangles).unwrap();
    gl.vertex(0.0, 0.0, 0.0, 1.0);
    for (name, f) in cmds {
        assert_eq!(f(&mut gl), Err(Error::InvalidOperation), "{name}");
        assert!(gl.in_begin_end(), "{name} ended the primitive");
    }
    // The allowed ones do not error and the primitive completes.
    gl.normal(0.0, 1.0, 0.0);
    gl.tex_coord(0.5, 0.5, 0.0, 1.0);
    gl.color(1.0, 0.0, 0.0, 1.0);
    gl.vertex(4.0, 0.0, 0.0, 1.0);
    gl.vertex(0.0, 4.0, 0.0, 1.0);
    gl.end().unwrap();
    assert_eq!(
        gl.get_error(),
        None,
        "Rust API errors are returned, not recorded"
    );
    let after = snapshot(&gl);
    // Only the current values set by the allowed commands changed.
    let changed: Vec<u32> = before
        .values
        .iter()
        .zip(&after.values)
        .filter(|(a, b)| a != b)
        .map(|(a, _)| a.0)
        .collect();
    assert_eq!(
        changed,
        vec![
            GL_CURRENT_COLOR,
            GL_CURRENT_NORMAL,
            GL_CURRENT_TEXTURE_COORDS
        ]
    );
    // The image: the 4-pixel triangle only (no clear, no glRect).
    let img = gl.read_image();
    for y in 0..16 {
        for x in 0..16 {
            let inside = x + y < 3; // centres with (x+.5)+(y+.5) < 4
            let want = if inside {
                [255, 0, 0, 255]
            } else {
                common::px(&img_before, x, y)
            };
            assert_eq!(common::px(&img, x, y), want, "pixel ({x},{y})");
        }
    }
}

// ---------------------------------------------------------------- lighting

#[test]
fn lighting_enum_decoders() {
    for i in 0..8 {
        assert_eq!(Light::try_from(GL_LIGHT0 + i).unwrap().gl(), GL_LIGHT0 + i);
    }
    decodes_as_invalid_enum::<Light>(GL_LIGHT7 + 1);
    decodes_as_invalid_enum::<Light>(GL_LIGHTING);
    decodes_as_invalid_enum::<LightParam>(GL_SHININESS);
    decodes_as_invalid_enum::<LightParam>(GL_EMISSION);
    decodes_as_invalid_enum::<MaterialParam>(GL_POSITION);
    decodes_as_invalid_enum::<MaterialParam>(GL_SPOT_CUTOFF);
    decodes_as_invalid_enum::<ColorMaterialMode>(GL_SHININESS);
    decodes_as_invalid_enum::<ColorMaterialMode>(GL_COLOR_INDEXES);
    decodes_as_invalid_enum::<LightModelParam>(GL_AMBIENT);
    for &j in JUNK {
        decodes_as_invalid_enum::<LightParam>(j);
        decodes_as_invalid_enum::<MaterialParam>(j);
        decodes_as_invalid_enum::<LightModelParam>(j);
    }
}

#[test]
fn light_value_errors_leave_state_unchanged() {
    let mut gl = ctx(4, 4);
    let before = snapshot(&gl);
    let l = Light(0);
    let bad: &[(LightParam, f32)] = &[
        (LightParam::SpotExponent, -0.5),
        (LightParam::SpotExponent, 128.01),
        (LightParam::SpotExponent, f32::NAN),
        (LightParam::SpotCutoff, 90.5),
        (LightParam::SpotCutoff, -1.0),
        (LightParam::SpotCutoff, 179.0),
        (LightParam::ConstantAttenuation, -1.0),
        (LightParam::LinearAttenuation, -0.01),
        (LightParam::QuadraticAttenuation, f32::NAN),
    ];
    for &(p, v) in bad {
        assert_eq!(gl.light(l, p, &[v]), Err(Error::InvalidValue), "{p:?} {v}");
    }
    assert_eq!(
        gl.light(Light(8), LightParam::Diffuse, &[0.0; 4]),
        Err(Error::InvalidEnum)
    );
    // Too few values through the Rust API.
    assert_eq!(
        gl.light(l, LightParam::Position, &[1.0, 2.0]),
        Err(Error::InvalidValue)
    );
    assert_eq!(
        gl.material(Face::Front, MaterialParam::Shininess, &[128.5]),
        Err(Error::InvalidValue)
    );
    assert_eq!(
        gl.material(Face::Back, MaterialParam::Shininess, &[-1.0]),
        Err(Error::InvalidValue)
    );
    assert_eq!(
        gl.get_material(Face::FrontAndBack, MaterialParam::Diffuse),
        Err(Error::InvalidEnum)
    );
    assert_eq!(
        gl.get_material(Face::Front, MaterialParam::AmbientAndDiffuse),
        Err(Error::InvalidEnum)
    );
    assert_eq!(
        gl.light_model(LightModelParam::ColorControl, &[GL_FRONT as f32]),
        Err(Error::InvalidEnum)
    );
    assert_same_state(&before, &snapshot(&gl), "erroring lighting calls");
    assert_eq!(
        gl.get_light(l, LightParam::SpotCutoff).unwrap(),
        vec![180.0]
    );
    assert_eq!(
        gl.get_light(l, LightParam::ConstantAttenuation).unwrap(),
        vec![1.0]
    );
    // The limits themselves are accepted.
    gl.light(l, LightParam::SpotExponent, &[128.0]).unwrap();
    gl.light(l, LightParam::SpotCutoff, &[90.0]).unwrap();
    gl.light(l, LightParam::SpotCutoff, &[180.0]).unwrap();
    gl.material(Face::FrontAndBack, MaterialParam::Shininess, &[128.0])
        .unwrap();
}

#[test]
fn lighting_inside_begin_end() {
    let mut gl = ctx(4, 4);
    gl.begin(Primitive::Triangles).unwrap();
    let l = Light(1);
    assert_eq!(
        gl.light(l, LightParam::Diffuse, &[1.0; 4]),
        Err(Error::InvalidOperation)
    );
    assert_eq!(
        gl.light_model(LightModelParam::TwoSide, &[1.0]),
        Err(Error::InvalidOperation)
    );
    assert_eq!(
        gl.color_material(Face::Front, ColorMaterialMode::Diffuse),
        Err(Error::InvalidOperation)
    );
    assert_eq!(
        gl.get_light(l, LightParam::Diffuse),
        Err(Error::InvalidOperation)
    );
    assert_eq!(
        gl.get_material(Face::Front, MaterialParam::Diffuse),
        Err(Error::InvalidOperation)
    );
    assert_eq!(gl.enable(Cap::Lighting), Err(Error::InvalidOperation));
    // glMaterial is legal here (GL 1.5 §2.6.3).
    gl.material(Face::Front, MaterialParam::Diffuse, &[0.5, 0.25, 1.0, 1.0])
        .unwrap();
    gl.end().unwrap();
    assert_eq!(
        gl.get_material(Face::Front, MaterialParam::Diffuse)
            .unwrap(),
        vec![0.5, 0.25, 1.0, 1.0]
    );
    assert_eq!(
        gl.get_material(Face::Back, MaterialParam::Diffuse).unwrap(),
        vec![0.8, 0.8, 0.8, 1.0]
    );
}

// ---------------------------------------------------------------- texturing

#[test]
fn texture_errors_leave_state_unchanged() {
    let mut gl = ctx(4, 4);
    let before = snapshot(&gl);
    let t2 = TexTarget::T2D;
    let bad_params: &[(u32, f32, Error)] = &[
        (GL_TEXTURE_MIN_FILTER, GL_REPEAT as f32, Error::InvalidEnum),
        (
            GL_TEXTURE_MAG_FILTER,
            GL_NEAREST_MIPMAP_NEAREST as f32,
            Error::InvalidEnum,
        ),
        (GL_TEXTURE_WRAP_S, GL_LINEAR as f32, Error::InvalidEnum),
        (GL_TEXTURE_WRAP_R, 0.5, Error::InvalidEnum),
        (GL_TEXTURE_BASE_LEVEL, -1.0, Error::InvalidValue),
        (GL_TEXTURE_MAX_LEVEL, -0.5, Error::InvalidValue),
        (GL_TEXTURE_COMPARE_FUNC, GL_FRONT as f32, Error::InvalidEnum),
        (GL_DEPTH_TEXTURE_MODE, GL_RGB as f32, Error::InvalidEnum),
        (GL_TEXTURE_ENV_MODE, GL_MODULATE as f32, Error::InvalidEnum),
    ];
    for &(p, v, e) in bad_params {
        assert_eq!(gl.tex_parameter(t2, p, &[v]), Err(e), "{p:#x} {v}");
    }
    let px = [0u8; 64];
    let p = PixelData {
        format: PixelFormat::Rgba,
        ty: PixelType::UnsignedByte,
        data: Some(&px),
    };
    let img = ImageTarget::Tex(t2, 0);
    assert_eq!(
        gl.tex_image(img, -1, GL_RGBA as i32, [2, 2, 1], 0, &p),
        Err(Error::InvalidValue)
    );
    assert_eq!(
        gl.tex_image(img, 0, GL_RGBA as i32, [2, 2, 1], 2, &p),
        Err(Error::InvalidValue)
    );
    assert_eq!(
        gl.tex_image(img, 0, 5, [2, 2, 1], 0, &p),
        Err(Error::InvalidValue)
    );
    assert_eq!(
        gl.tex_image(img, 0, GL_RGBA as i32, [-2, 2, 1], 0, &p),
        Err(Error::InvalidValue)
    );
    let cube = ImageTarget::Tex(TexTarget::CubeMap, 3);
    assert_eq!(
        gl.tex_image(cube, 0, GL_RGBA as i32, [4, 2, 1], 0, &p),
        Err(Error::InvalidValue)
    );
    let sub = gl.tex_sub_image(img, 0, [0, 0, 0], [1, 1, 1], &p);
    assert_eq!(
        sub,
        Err(Error::InvalidOperation),
        "sub-image of an undefined level"
    );
    assert_eq!(
        gl.tex_env(GL_TEXTURE_ENV, GL_RGB_SCALE, &[3.0]),
        Err(Error::InvalidValue)
    );
    assert_eq!(
        gl.tex_env(GL_TEXTURE_2D, GL_TEXTURE_ENV_MODE, &[GL_ADD as f32]),
        Err(Error::InvalidEnum)
    );
    assert_eq!(
        gl.tex_gen(GL_R, GL_TEXTURE_GEN_MODE, &[GL_SPHERE_MAP as f64]),
        Err(Error::InvalidEnum)
    );
    assert_eq!(gl.active_texture(GL_TEXTURE0 + 4), Err(Error::InvalidEnum));
    assert_eq!(gl.gen_textures(-1), Err(Error::InvalidValue));
    assert_same_state(&before, &snapshot(&gl), "erroring texture calls");
    assert_eq!(
        gl.get_tex_level_parameter(img, 0, GL_TEXTURE_WIDTH)
            .unwrap()
            .1,
        vec![0.0]
    );
    // Between glBegin and glEnd.
    gl.begin(Primitive::Points).unwrap();
    assert_eq!(gl.bind_texture(t2, 1), Err(Error::InvalidOperation));
    assert_eq!(
        gl.tex_parameter(t2, GL_TEXTURE_MIN_FILTER, &[GL_LINEAR as f32]),
        Err(Error::InvalidOperation)
    );
    assert_eq!(
        gl.tex_image(img, 0, GL_RGBA as i32, [2, 2, 1], 0, &p),
        Err(Error::InvalidOperation)
    );
    assert_eq!(
        gl.tex_env(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &[GL_ADD as f32]),
        Err(Error::InvalidOperation)
    );
    // glMultiTexCoord is legal there.
    gl.multi_tex_coord(GL_TEXTURE1, 0.5, 0.25, 0.0, 1.0)
        .unwrap();
    gl.end().unwrap();
    assert_same_state(&before, &snapshot(&gl), "texture calls inside begin/end");
}

// ---------------------------------------------------------------- fog

#[test]
fn fog_errors_leave_state_unchanged() {
    let mut gl = ctx(4, 4);
    let before = snapshot(&gl);
    assert_eq!(gl.fog(GL_FOG_DENSITY, &[-1.0]), Err(Error::InvalidValue));
    assert_eq!(
        gl.fog(GL_FOG_MODE, &[GL_LINEAR_MIPMAP_LINEAR as f32]),
        Err(Error::InvalidEnum)
    );
    assert_eq!(
        gl.fog(GL_FOG_COORD_SRC, &[GL_EXP as f32]),
        Err(Error::InvalidEnum)
    );
    assert_eq!(gl.fog(GL_TEXTURE_2D, &[1.0]), Err(Error::InvalidEnum));
    assert_eq!(gl.fog(GL_FOG_COLOR, &[1.0, 1.0]), Err(Error::InvalidValue));
    gl.begin(Primitive::Points).unwrap();
    assert_eq!(gl.fog(GL_FOG_START, &[2.0]), Err(Error::InvalidOperation));
    gl.end().unwrap();
    assert_same_state(&before, &snapshot(&gl), "erroring glFog");
    gl.fog(GL_FOG_COLOR, &[2.0, -1.0, 0.5, 1.0]).unwrap();
    assert_eq!(
        gl.get_floats(GL_FOG_COLOR).unwrap(),
        vec![1.0, 0.0, 0.5, 1.0]
    );
}

// ---------------------------------------------------------------- stencil

#[test]
fn stencil_errors_leave_state_unchanged() {
    let mut gl = ctx(4, 4);
    let before = snapshot(&gl);
    assert_eq!(
        gl.stencil_op(GL_KEEP, GL_INCR, 0x1234),
        Err(Error::InvalidEnum)
    );
    assert_eq!(
        gl.stencil_op(GL_ADD, GL_KEEP, GL_KEEP),
        Err(Error::InvalidEnum)
    );
    gl.begin(Primitive::Points).unwrap();
    assert_eq!(gl.stencil_mask(0), Err(Error::InvalidOperation));
    assert_eq!(
        gl.stencil_func(CompareFunc::Less, 1, 1),
        Err(Error::InvalidOperation)
    );
    gl.end().unwrap();
    assert_same_state(&before, &snapshot(&gl), "erroring stencil calls");
    // The reference is clamped to the 8-bit buffer (as Mesa reports it).
    gl.stencil_func(CompareFunc::Equal, 300, 0x1F3).unwrap();
    assert_eq!(gl.get_integers(GL_STENCIL_REF).unwrap(), vec![255]);
    assert_eq!(gl.get_integers(GL_STENCIL_VALUE_MASK).unwrap(), vec![0x1F3]);
}

#[test]
fn point_size_errors() {
    let mut gl = ctx(4, 4);
    for bad in [0.0, -1.0, f32::NAN] {
        assert_eq!(gl.point_size(bad), Err(Error::InvalidValue), "{bad}");
    }
    gl.begin(Primitive::Points).unwrap();
    assert_eq!(gl.point_size(2.0), Err(Error::InvalidOperation));
    gl.end().unwrap();
    assert_eq!(gl.get_floats(GL_POINT_SIZE).unwrap(), vec![1.0]);
    gl.point_size(3.5).unwrap();
    assert_eq!(gl.get_floats(GL_POINT_SIZE).unwrap(), vec![3.5]);
}
