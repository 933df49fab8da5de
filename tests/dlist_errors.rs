//! Errors of compiled commands arise when the list executes (GL 1.5 §5.4)
//! and are the errors the direct call raises at that point.
//! (Found by harness/c-tests/dlist_fuzz.c.)

use softgl::*;

fn ctx() -> Context {
    Context::builder(8, 8).threads(1).build().unwrap()
}

/// glBlendFunc(bad, …) between glBegin and glEnd is GL_INVALID_OPERATION
/// directly (the begin/end check comes first); replayed from a list inside
/// an open glBegin it must be the same, not the GL_INVALID_ENUM found when
/// the arguments were decoded at compile time.
#[test]
fn a_decode_error_replayed_inside_begin_end_is_invalid_operation() {
    let mut gl = ctx();
    gl.new_list(1, ListMode::Compile).unwrap();
    gl.command_error_outside(Error::InvalidEnum);
    gl.end_list().unwrap();
    assert_eq!(gl.get_error(), None, "nothing is raised at compile time");
    gl.begin(Primitive::Triangles).unwrap();
    gl.call_list(1).unwrap();
    gl.end().unwrap();
    assert_eq!(gl.get_error(), Some(Error::InvalidOperation));
    // Outside glBegin/glEnd the decode error itself.
    gl.call_list(1).unwrap();
    assert_eq!(gl.get_error(), Some(Error::InvalidEnum));
}

/// A command allowed inside glBegin/glEnd keeps its own error there.
#[test]
fn other_decode_errors_replay_unchanged() {
    let mut gl = ctx();
    gl.new_list(1, ListMode::Compile).unwrap();
    gl.command_error(Error::InvalidEnum);
    gl.end_list().unwrap();
    gl.begin(Primitive::Points).unwrap();
    gl.call_list(1).unwrap();
    gl.end().unwrap();
    assert_eq!(gl.get_error(), Some(Error::InvalidEnum));
}

/// Under GL_COMPILE_AND_EXECUTE the error is raised now and again on replay.
#[test]
fn compile_and_execute_raises_the_error_now() {
    let mut gl = ctx();
    gl.new_list(2, ListMode::CompileAndExecute).unwrap();
    gl.command_error_outside(Error::InvalidValue);
    gl.end_list().unwrap();
    assert_eq!(gl.get_error(), Some(Error::InvalidValue));
    gl.call_list(2).unwrap();
    assert_eq!(gl.get_error(), Some(Error::InvalidValue));
}
