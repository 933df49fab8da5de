//! Display lists (GL 1.5 §5.4) through the Rust API: a list replays exactly
//! what the immediate calls draw, GL_COMPILE does not execute,
//! GL_COMPILE_AND_EXECUTE does both, errors of compiled commands are raised
//! when the list executes, the §5.4 commands execute immediately, pointed-to
//! data and the pixel store are captured at compile time, nesting stops at
//! GL_MAX_LIST_NESTING, and lists are shared by a share group.

mod common;

use common::ctx;
use softgl::gl::*;
use softgl::*;

/// A small lit, textured-free scene: state changes, matrices, a glRect and
/// smooth triangles (everything a list records except images).
fn scene(gl: &mut Context) {
    gl.matrix_mode(MatrixMode::Projection).unwrap();
    gl.load_identity().unwrap();
    gl.ortho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0).unwrap();
    gl.matrix_mode(MatrixMode::Modelview).unwrap();
    gl.load_identity().unwrap();
    gl.enable(Cap::DepthTest).unwrap();
    gl.push_matrix().unwrap();
    gl.rotate(30.0, 0.0, 0.0, 1.0).unwrap();
    gl.color(0.2, 0.4, 0.9, 1.0);
    gl.rect(-0.5, -0.5, 0.5, 0.5).unwrap();
    gl.pop_matrix().unwrap();
    gl.begin(Primitive::Triangles).unwrap();
    gl.color(1.0, 0.0, 0.0, 1.0);
    gl.vertex(-0.9, -0.9, 0.5, 1.0);
    gl.color(0.0, 1.0, 0.0, 1.0);
    gl.vertex(0.9, -0.8, -0.5, 1.0);
    gl.color(0.0, 0.0, 1.0, 1.0);
    gl.vertex(0.1, 0.9, 0.0, 1.0);
    gl.end().unwrap();
}

fn fresh() -> Context {
    let mut gl = ctx(48, 48);
    gl.clear_color(0.1, 0.1, 0.1, 1.0);
    gl.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT).unwrap();
    gl
}

#[test]
fn a_compiled_list_draws_what_the_immediate_calls_draw() {
    let mut imm = fresh();
    scene(&mut imm);
    let want = imm.read_image();

    let mut gl = fresh();
    gl.new_list(5, ListMode::Compile).unwrap();
    scene(&mut gl);
    gl.end_list().unwrap();
    let untouched = gl.read_image();
    assert!(
        untouched.pixels().all(|p| p.0 == [26, 26, 26, 255]),
        "GL_COMPILE must not execute"
    );
    assert_eq!(gl.matrix_stack_depth(MatrixMode::Modelview), 1);
    assert!(!gl.is_enabled(Cap::DepthTest), "GL_COMPILE changed state");
    gl.call_list(5).unwrap();
    assert_eq!(gl.get_error(), None);
    assert_eq!(gl.read_image(), want);

    let mut ce = fresh();
    ce.new_list(7, ListMode::CompileAndExecute).unwrap();
    scene(&mut ce);
    ce.end_list().unwrap();
    assert_eq!(ce.read_image(), want, "GL_COMPILE_AND_EXECUTE executes");
    ce.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT).unwrap();
    ce.call_list(7).unwrap();
    assert_eq!(ce.read_image(), want, "…and records");
}

#[test]
fn the_list_is_defined_at_end_list_and_state_queries_follow_it() {
    let mut gl = fresh();
    assert_eq!(gl.get_integers(GL_LIST_INDEX).unwrap(), vec![0]);
    assert_eq!(gl.get_integers(GL_LIST_MODE).unwrap(), vec![0]);
    assert_eq!(gl.get_integers(GL_MAX_LIST_NESTING).unwrap(), vec![64]);
    gl.new_list(3, ListMode::CompileAndExecute).unwrap();
    assert_eq!(gl.get_integers(GL_LIST_INDEX).unwrap(), vec![3]);
    assert_eq!(
        gl.get_integers(GL_LIST_MODE).unwrap(),
        vec![GL_COMPILE_AND_EXECUTE as i32]
    );
    assert!(!gl.is_list(3).unwrap(), "not defined before glEndList");
    assert_eq!(
        gl.new_list(4, ListMode::Compile),
        Err(Error::InvalidOperation)
    );
    gl.end_list().unwrap();
    assert!(gl.is_list(3).unwrap());
    assert_eq!(gl.end_list(), Err(Error::InvalidOperation));
    assert_eq!(gl.new_list(0, ListMode::Compile), Err(Error::InvalidValue));
    assert_eq!(gl.call_list(0), Err(Error::InvalidValue));
    assert_eq!(gl.gen_lists(-1), Err(Error::InvalidValue));
    assert_eq!(gl.delete_lists(1, -1), Err(Error::InvalidValue));
    // Calling a name without a list does nothing.
    gl.call_list(999).unwrap();
    assert_eq!(gl.get_error(), None);
}

#[test]
fn errors_of_compiled_commands_are_raised_when_the_list_executes() {
    let mut gl = fresh();
    gl.new_list(1, ListMode::Compile).unwrap();
    gl.viewport(0, 0, -1, 4).unwrap();
    gl.end_list().unwrap();
    assert_eq!(gl.get_error(), None, "not at compile time");
    gl.call_list(1).unwrap();
    assert_eq!(gl.get_error(), Some(Error::InvalidValue));
    // A decode error the C layer reports for a compiled command.
    gl.new_list(2, ListMode::Compile).unwrap();
    gl.command_error(Error::InvalidEnum);
    gl.end_list().unwrap();
    assert_eq!(gl.get_error(), None);
    gl.call_list(2).unwrap();
    assert_eq!(gl.get_error(), Some(Error::InvalidEnum));
    // Under GL_COMPILE_AND_EXECUTE the error is raised now, and again later.
    gl.new_list(3, ListMode::CompileAndExecute).unwrap();
    assert_eq!(gl.scissor(0, 0, 2, -2), Ok(()));
    gl.end_list().unwrap();
    assert_eq!(gl.get_error(), Some(Error::InvalidValue));
    gl.call_list(3).unwrap();
    assert_eq!(gl.get_error(), Some(Error::InvalidValue));
}

#[test]
fn section_5_4_commands_execute_immediately_while_compiling() {
    let mut gl = fresh();
    gl.new_list(1, ListMode::Compile).unwrap();
    let names = gl.gen_textures(2).unwrap();
    assert_eq!(names.len(), 2);
    assert_eq!(gl.gen_textures(-1), Err(Error::InvalidValue), "raised now");
    gl.pixel_store(GL_UNPACK_ALIGNMENT, 1.0).unwrap();
    let l = gl.gen_lists(2).unwrap();
    assert!(gl.is_list(l).unwrap());
    gl.end_list().unwrap();
    assert_eq!(gl.get_integers(GL_UNPACK_ALIGNMENT).unwrap(), vec![1]);
    assert!(gl.is_list(1).unwrap());
}

#[test]
fn nesting_stops_at_max_list_nesting() {
    let mut gl = fresh();
    // List 1 translates by 1 and calls itself: 64 levels run.
    gl.new_list(1, ListMode::Compile).unwrap();
    gl.translate(1.0, 0.0, 0.0).unwrap();
    gl.call_list(1).unwrap();
    gl.end_list().unwrap();
    gl.call_list(1).unwrap();
    let m = gl.matrix(MatrixMode::Modelview);
    assert_eq!(m[12], 64.0);
    assert_eq!(gl.get_error(), None);
}

#[test]
fn call_lists_adds_the_base_current_at_execution() {
    let mut gl = fresh();
    for (n, dx) in [(10u32, 1.0f32), (11, 10.0), (12, 100.0)] {
        gl.new_list(n, ListMode::Compile).unwrap();
        gl.translate(dx, 0.0, 0.0).unwrap();
        gl.end_list().unwrap();
    }
    gl.new_list(20, ListMode::Compile).unwrap();
    gl.list_base(10).unwrap();
    gl.call_lists(&[0, 2, 2, 7]).unwrap(); // 10, 12, 12, 17 (no list)
    gl.end_list().unwrap();
    assert_eq!(gl.get_integers(GL_LIST_BASE).unwrap(), vec![0], "compiled");
    gl.call_list(20).unwrap();
    assert_eq!(gl.matrix(MatrixMode::Modelview)[12], 201.0);
    assert_eq!(gl.get_integers(GL_LIST_BASE).unwrap(), vec![10]);
    gl.load_identity().unwrap();
    gl.list_base(11).unwrap();
    gl.call_lists(&[0, 1]).unwrap();
    assert_eq!(gl.matrix(MatrixMode::Modelview)[12], 110.0);
}

#[test]
fn images_are_captured_with_the_pixel_store_of_compile_time() {
    // A 2×2 RGB image with 1-byte alignment, then the store and the client
    // memory change before the list runs: the texture still gets the
    // compile-time texels.
    let mut gl = fresh();
    let mut bytes = vec![255u8, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255];
    gl.pixel_store(GL_UNPACK_ALIGNMENT, 1.0).unwrap();
    gl.new_list(1, ListMode::Compile).unwrap();
    let p = PixelData {
        format: PixelFormat::Rgb,
        ty: PixelType::UnsignedByte,
        data: Some(&bytes),
    };
    gl.tex_image(
        ImageTarget::Tex(TexTarget::T2D, 0),
        0,
        GL_RGBA8 as i32,
        [2, 2, 1],
        0,
        &p,
    )
    .unwrap();
    gl.end_list().unwrap();
    bytes.iter_mut().for_each(|b| *b = 7);
    gl.pixel_store(GL_UNPACK_ALIGNMENT, 8.0).unwrap();
    gl.call_list(1).unwrap();
    assert_eq!(gl.get_error(), None);
    let mut out = vec![0u8; 16];
    gl.get_tex_image(
        ImageTarget::Tex(TexTarget::T2D, 0),
        0,
        PixelFormat::Rgba,
        PixelType::UnsignedByte,
        &mut out,
    )
    .unwrap();
    assert_eq!(
        out,
        [255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255]
    );
    assert_eq!(gl.get_integers(GL_UNPACK_ALIGNMENT).unwrap(), vec![8]);
}

#[test]
fn lists_are_shared_by_a_share_group() {
    let mut a = fresh();
    let mut b = Context::builder(8, 8)
        .threads(1)
        .share_with(&a)
        .build()
        .unwrap();
    let l = a.gen_lists(1).unwrap();
    a.new_list(l, ListMode::Compile).unwrap();
    a.translate(3.0, 0.0, 0.0).unwrap();
    a.end_list().unwrap();
    assert!(b.is_list(l).unwrap());
    b.call_list(l).unwrap();
    assert_eq!(b.matrix(MatrixMode::Modelview)[12], 3.0);
    b.delete_lists(l, 1).unwrap();
    assert!(!a.is_list(l).unwrap());
    let mut c = Context::builder(8, 8).threads(1).build().unwrap();
    assert_eq!(c.gen_lists(1).unwrap(), 1, "a new group starts empty");
}
