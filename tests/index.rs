//! The colour-index calls in an RGBA context (GL 1.5 §2.7, §4.2.2): state
//! only, with the values Mesa 22.3.6 reports (measured: initial index 1,
//! write mask all ones, glGetIntegerv rounds the index).

mod common;

use common::ctx;
use softgl::gl::*;
use softgl::*;

#[test]
fn index_and_index_mask_are_state() {
    let mut gl = ctx(8, 8);
    assert_eq!(gl.get_floats(GL_CURRENT_INDEX).unwrap(), vec![1.0]);
    assert_eq!(gl.get_integers(GL_INDEX_WRITEMASK).unwrap(), vec![-1]);
    gl.index(2.75);
    assert_eq!(gl.get_doubles(GL_CURRENT_INDEX).unwrap(), vec![2.75]);
    assert_eq!(gl.get_integers(GL_CURRENT_INDEX).unwrap(), vec![3]);
    gl.index_mask(0x0f0f).unwrap();
    assert_eq!(gl.get_integers(GL_INDEX_WRITEMASK).unwrap(), vec![0x0f0f]);
    // glIndex is legal inside glBegin/glEnd, glIndexMask is not.
    gl.begin(Primitive::Points).unwrap();
    gl.index(5.0);
    assert_eq!(gl.index_mask(1), Err(Error::InvalidOperation));
    gl.end().unwrap();
    assert_eq!(gl.get_floats(GL_CURRENT_INDEX).unwrap(), vec![5.0]);
    assert_eq!(gl.get_integers(GL_INDEX_WRITEMASK).unwrap(), vec![0x0f0f]);
}

#[test]
fn index_state_is_saved_and_compiled() {
    let mut gl = ctx(8, 8);
    gl.push_attrib(GL_CURRENT_BIT | GL_COLOR_BUFFER_BIT)
        .unwrap();
    gl.index(9.0);
    gl.index_mask(3).unwrap();
    gl.pop_attrib().unwrap();
    assert_eq!(gl.get_floats(GL_CURRENT_INDEX).unwrap(), vec![1.0]);
    assert_eq!(gl.get_integers(GL_INDEX_WRITEMASK).unwrap(), vec![-1]);
    gl.new_list(1, ListMode::Compile).unwrap();
    gl.index(4.0);
    gl.index_mask(6).unwrap();
    gl.end_list().unwrap();
    assert_eq!(gl.get_floats(GL_CURRENT_INDEX).unwrap(), vec![1.0]);
    gl.call_list(1).unwrap();
    assert_eq!(gl.get_floats(GL_CURRENT_INDEX).unwrap(), vec![4.0]);
    assert_eq!(gl.get_integers(GL_INDEX_WRITEMASK).unwrap(), vec![6]);
}
