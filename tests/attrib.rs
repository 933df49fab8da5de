//! The attribute stacks (GL 1.5 §6.1.14): glPopAttrib restores exactly the
//! groups its glPushAttrib named, glPopClientAttrib the client groups;
//! depth limits and errors; glPushAttrib/glPopAttrib are compiled into
//! display lists, the client calls are not.

mod common;

use common::{assert_same_state, ctx, snapshot};
use softgl::gl::*;
use softgl::*;

/// Changes state in every server group (but no matrix and no pixel store).
fn mutate(gl: &mut Context) {
    gl.color(0.1, 0.2, 0.3, 0.4); // current
    gl.normal(0.0, 1.0, 0.0);
    gl.tex_coord(0.5, 0.25, 0.0, 1.0);
    gl.point_size(3.0).unwrap(); // point
    gl.cull_face(Face::Front).unwrap(); // polygon
    gl.front_face(FrontFace::Cw).unwrap();
    gl.polygon_offset(2.0, 1.0).unwrap();
    gl.enable(Cap::CullFace).unwrap();
    gl.enable(Cap::PolygonOffset(0)).unwrap();
    gl.shade_model(ShadeModel::Flat).unwrap(); // lighting
    gl.enable(Cap::Lighting).unwrap();
    gl.enable(Cap::Light(3)).unwrap();
    gl.light(Light(3), LightParam::Diffuse, &[0.5, 0.5, 0.0, 1.0])
        .unwrap();
    gl.light_model(LightModelParam::TwoSide, &[1.0]).unwrap();
    gl.fog(GL_FOG_DENSITY, &[0.25]).unwrap(); // fog
    gl.enable(Cap::Fog).unwrap();
    gl.depth_func(CompareFunc::Greater).unwrap(); // depth buffer
    gl.depth_mask(false).unwrap();
    gl.clear_depth(0.5).unwrap();
    gl.enable(Cap::DepthTest).unwrap();
    gl.stencil_func(CompareFunc::Equal, 3, 0x0f).unwrap(); // stencil
    gl.clear_stencil(7).unwrap();
    gl.enable(Cap::StencilTest).unwrap();
    gl.viewport(1, 2, 30, 40).unwrap(); // viewport
    gl.depth_range(0.25, 0.75).unwrap();
    gl.matrix_mode(MatrixMode::Projection).unwrap(); // transform
    gl.enable(Cap::Normalize).unwrap();
    gl.alpha_func(CompareFunc::Less, 0.5).unwrap(); // colour buffer
    gl.blend_func(BlendFactor::SrcAlpha, BlendFactor::One)
        .unwrap();
    gl.clear_color(0.5, 0.0, 1.0, 0.0);
    gl.color_mask(false, true, false, true).unwrap();
    gl.enable(Cap::Blend).unwrap();
    gl.enable(Cap::AlphaTest).unwrap();
    gl.disable(Cap::Dither).unwrap();
    gl.hint(HintTarget::Fog, HintMode::Nicest).unwrap(); // hint
    gl.scissor(3, 4, 5, 6).unwrap(); // scissor
    gl.enable(Cap::ScissorTest).unwrap();
    gl.pixel_transfer(GL_RED_SCALE, 2.0).unwrap(); // pixel mode
    gl.active_texture(GL_TEXTURE1).unwrap(); // texture
    gl.enable(Cap::Texture(TexTarget::T2D)).unwrap();
    gl.bind_texture(TexTarget::T2D, 9).unwrap();
    gl.tex_env(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &[GL_DECAL as f32])
        .unwrap();
    gl.list_base(40).unwrap(); // list
    gl.polygon_mode(Face::Back, PolygonMode::Line).unwrap(); // polygon
    gl.enable(Cap::PolygonStipple).unwrap();
    gl.polygon_stipple(&[0x55; 128]).unwrap(); // polygon stipple
    gl.clip_plane(GL_CLIP_PLANE2, [1.0, 0.0, 0.0, 0.5]).unwrap(); // transform
    gl.enable(Cap::ClipPlane(2)).unwrap();
    gl.sample_coverage(1.5, true).unwrap(); // multisample
    gl.disable(Cap::Multisample).unwrap();
    gl.enable(Cap::SampleCoverage).unwrap();
}

#[test]
fn pop_all_attrib_bits_restores_every_group() {
    let mut gl = ctx(16, 16);
    let before = snapshot(&gl);
    gl.push_attrib(GL_ALL_ATTRIB_BITS).unwrap();
    assert_eq!(gl.get_integers(GL_ATTRIB_STACK_DEPTH).unwrap(), vec![1]);
    mutate(&mut gl);
    assert_ne!(snapshot(&gl), before, "mutate changes queried state");
    gl.pop_attrib().unwrap();
    assert_eq!(gl.get_error(), None);
    assert_same_state(&before, &snapshot(&gl), "glPopAttrib(GL_ALL_ATTRIB_BITS)");
    assert_eq!(gl.get_integers(GL_LIST_BASE).unwrap(), vec![0]);
    assert_eq!(
        gl.get_integers(GL_ACTIVE_TEXTURE).unwrap(),
        vec![GL_TEXTURE0 as i32]
    );
    assert_eq!(gl.get_integers(GL_TEXTURE_BINDING_2D).unwrap(), vec![0]);
    gl.active_texture(GL_TEXTURE1).unwrap();
    assert!(!gl.is_enabled(Cap::Texture(TexTarget::T2D)));
    assert_eq!(gl.get_integers(GL_TEXTURE_BINDING_2D).unwrap(), vec![0]);
    assert_eq!(gl.get_clip_plane(GL_CLIP_PLANE2).unwrap(), [0.0; 4]);
    assert!(!gl.is_enabled(Cap::ClipPlane(2)));
    let mut pat = [0u8; 128];
    gl.get_polygon_stipple(&mut pat).unwrap();
    assert_eq!(pat, [0xff; 128]);
}

#[test]
fn the_stipple_pattern_is_its_own_group() {
    let mut gl = ctx(16, 16);
    gl.push_attrib(GL_POLYGON_BIT).unwrap();
    gl.polygon_stipple(&[0x0f; 128]).unwrap();
    gl.enable(Cap::PolygonStipple).unwrap();
    gl.pop_attrib().unwrap();
    assert!(!gl.is_enabled(Cap::PolygonStipple));
    let mut pat = [0u8; 128];
    gl.get_polygon_stipple(&mut pat).unwrap();
    assert_eq!(pat, [0x0f; 128], "GL_POLYGON_BIT leaves the pattern");
    gl.push_attrib(GL_POLYGON_STIPPLE_BIT).unwrap();
    gl.polygon_stipple(&[0xf0; 128]).unwrap();
    gl.pop_attrib().unwrap();
    gl.get_polygon_stipple(&mut pat).unwrap();
    assert_eq!(pat, [0x0f; 128]);
}

#[test]
fn a_pop_restores_only_the_pushed_groups() {
    let mut gl = ctx(16, 16);
    gl.push_attrib(GL_LIGHTING_BIT | GL_SCISSOR_BIT).unwrap();
    gl.enable(Cap::Lighting).unwrap();
    gl.shade_model(ShadeModel::Flat).unwrap();
    gl.enable(Cap::ScissorTest).unwrap();
    gl.scissor(1, 1, 2, 2).unwrap();
    gl.enable(Cap::DepthTest).unwrap();
    gl.depth_func(CompareFunc::Always).unwrap();
    gl.color(0.0, 1.0, 0.0, 1.0);
    gl.pop_attrib().unwrap();
    assert!(!gl.is_enabled(Cap::Lighting));
    assert_eq!(
        gl.get_integers(GL_SHADE_MODEL).unwrap(),
        vec![GL_SMOOTH as i32]
    );
    assert!(!gl.is_enabled(Cap::ScissorTest));
    assert_eq!(gl.get_integers(GL_SCISSOR_BOX).unwrap(), vec![0, 0, 16, 16]);
    // Not pushed: stays as set.
    assert!(gl.is_enabled(Cap::DepthTest));
    assert_eq!(
        gl.get_integers(GL_DEPTH_FUNC).unwrap(),
        vec![GL_ALWAYS as i32]
    );
    assert_eq!(gl.current_color(), [0.0, 1.0, 0.0, 1.0]);

    // GL_ENABLE_BIT alone: the enables, not the values they guard.
    gl.push_attrib(GL_ENABLE_BIT).unwrap();
    gl.disable(Cap::DepthTest).unwrap();
    gl.enable(Cap::Light(5)).unwrap();
    gl.depth_func(CompareFunc::Less).unwrap();
    gl.pop_attrib().unwrap();
    assert!(gl.is_enabled(Cap::DepthTest) && !gl.is_enabled(Cap::Light(5)));
    assert_eq!(
        gl.get_integers(GL_DEPTH_FUNC).unwrap(),
        vec![GL_LESS as i32]
    );
}

#[test]
fn texture_bit_restores_the_bound_objects_parameters() {
    let mut gl = ctx(16, 16);
    gl.bind_texture(TexTarget::T2D, 4).unwrap();
    gl.push_attrib(GL_TEXTURE_BIT).unwrap();
    gl.tex_parameter(TexTarget::T2D, GL_TEXTURE_MIN_FILTER, &[GL_NEAREST as f32])
        .unwrap();
    gl.bind_texture(TexTarget::T2D, 5).unwrap();
    gl.pop_attrib().unwrap();
    assert_eq!(gl.get_integers(GL_TEXTURE_BINDING_2D).unwrap(), vec![4]);
    let (_, v) = gl
        .get_tex_parameter(TexTarget::T2D, GL_TEXTURE_MIN_FILTER)
        .unwrap();
    assert_eq!(v, vec![GL_NEAREST_MIPMAP_LINEAR as f64]);
}

#[test]
fn restoring_color_material_tracks_the_current_colour_again() {
    let mut gl = ctx(16, 16);
    gl.enable(Cap::ColorMaterial).unwrap();
    gl.push_attrib(GL_ENABLE_BIT).unwrap();
    gl.disable(Cap::ColorMaterial).unwrap();
    gl.color(0.0, 0.0, 1.0, 1.0);
    gl.material(Face::Front, MaterialParam::Diffuse, &[1.0, 0.0, 0.0, 1.0])
        .unwrap();
    gl.pop_attrib().unwrap();
    assert!(gl.is_enabled(Cap::ColorMaterial));
    // Re-enabled through glEnable: the material tracks the current colour
    // again, as glEnable(GL_COLOR_MATERIAL) does (§2.14.3).
    assert_eq!(
        gl.get_material(Face::Front, MaterialParam::Diffuse)
            .unwrap(),
        vec![0.0, 0.0, 1.0, 1.0]
    );
}

#[test]
fn multisample_state_exists_without_a_multisample_buffer() {
    let mut gl = ctx(16, 16);
    assert!(gl.is_enabled(Cap::Multisample), "initially on (table 6.14)");
    assert_eq!(gl.get_integers(GL_SAMPLE_BUFFERS).unwrap(), vec![0]);
    assert_eq!(gl.get_integers(GL_SAMPLES).unwrap(), vec![0]);
    gl.push_attrib(GL_MULTISAMPLE_BIT).unwrap();
    gl.sample_coverage(-2.0, true).unwrap();
    assert_eq!(gl.get_floats(GL_SAMPLE_COVERAGE_VALUE).unwrap(), vec![0.0]);
    assert_eq!(
        gl.get_booleans(GL_SAMPLE_COVERAGE_INVERT).unwrap(),
        vec![true]
    );
    gl.enable(Cap::SampleAlphaToOne).unwrap();
    gl.pop_attrib().unwrap();
    assert_eq!(gl.get_floats(GL_SAMPLE_COVERAGE_VALUE).unwrap(), vec![1.0]);
    assert!(!gl.is_enabled(Cap::SampleAlphaToOne));
    gl.begin(Primitive::Points).unwrap();
    assert_eq!(gl.sample_coverage(0.5, false), Err(Error::InvalidOperation));
    gl.end().unwrap();
}

#[test]
fn stack_limits_and_errors() {
    let mut gl = ctx(16, 16);
    assert_eq!(gl.pop_attrib(), Err(Error::StackUnderflow));
    assert_eq!(
        gl.get_integers(GL_MAX_ATTRIB_STACK_DEPTH).unwrap(),
        vec![16]
    );
    for _ in 0..16 {
        gl.push_attrib(GL_CURRENT_BIT).unwrap();
    }
    assert_eq!(gl.push_attrib(GL_CURRENT_BIT), Err(Error::StackOverflow));
    assert_eq!(gl.get_integers(GL_ATTRIB_STACK_DEPTH).unwrap(), vec![16]);
    gl.begin(Primitive::Points).unwrap();
    assert_eq!(gl.pop_attrib(), Err(Error::InvalidOperation));
    assert_eq!(gl.push_client_attrib(0), Err(Error::InvalidOperation));
    gl.end().unwrap();
    assert_eq!(gl.pop_client_attrib(), Err(Error::StackUnderflow));
    for _ in 0..16 {
        gl.push_client_attrib(GL_CLIENT_ALL_ATTRIB_BITS).unwrap();
    }
    assert_eq!(
        gl.push_client_attrib(GL_CLIENT_PIXEL_STORE_BIT),
        Err(Error::StackOverflow)
    );
    assert_eq!(
        gl.get_integers(GL_CLIENT_ATTRIB_STACK_DEPTH).unwrap(),
        vec![16]
    );
}

#[test]
fn client_attrib_restores_the_pixel_store() {
    let mut gl = ctx(16, 16);
    gl.push_client_attrib(GL_CLIENT_PIXEL_STORE_BIT).unwrap();
    gl.pixel_store(GL_UNPACK_ALIGNMENT, 1.0).unwrap();
    gl.pixel_store(GL_PACK_ROW_LENGTH, 9.0).unwrap();
    gl.pop_client_attrib().unwrap();
    assert_eq!(gl.get_integers(GL_UNPACK_ALIGNMENT).unwrap(), vec![4]);
    assert_eq!(gl.get_integers(GL_PACK_ROW_LENGTH).unwrap(), vec![0]);
    // A vertex-array push leaves the pixel store alone.
    gl.push_client_attrib(GL_CLIENT_VERTEX_ARRAY_BIT).unwrap();
    gl.pixel_store(GL_UNPACK_ALIGNMENT, 2.0).unwrap();
    gl.pop_client_attrib().unwrap();
    assert_eq!(gl.get_integers(GL_UNPACK_ALIGNMENT).unwrap(), vec![2]);
}

#[test]
fn push_and_pop_attrib_are_compiled_client_pushes_are_not() {
    let mut gl = ctx(16, 16);
    gl.new_list(1, ListMode::Compile).unwrap();
    gl.push_attrib(GL_DEPTH_BUFFER_BIT).unwrap();
    gl.depth_func(CompareFunc::Never).unwrap();
    gl.pop_attrib().unwrap();
    gl.push_client_attrib(GL_CLIENT_PIXEL_STORE_BIT).unwrap();
    gl.end_list().unwrap();
    assert_eq!(gl.get_integers(GL_ATTRIB_STACK_DEPTH).unwrap(), vec![0]);
    assert_eq!(
        gl.get_integers(GL_CLIENT_ATTRIB_STACK_DEPTH).unwrap(),
        vec![1]
    );
    gl.depth_func(CompareFunc::Equal).unwrap();
    gl.call_list(1).unwrap();
    assert_eq!(
        gl.get_integers(GL_DEPTH_FUNC).unwrap(),
        vec![GL_EQUAL as i32]
    );
    assert_eq!(gl.get_error(), None);
}
