//! gl* entry points of selection and feedback (GL 1.5 §5.2, §5.3):
//! glRenderMode, glSelectBuffer, the name stack, glFeedbackBuffer,
//! glPassThrough, and glGetPointerv for the two arrays.
//!
//! The core keeps the values written in a mode; glRenderMode copies them
//! into the caller's array when the mode is left (§5.2: "values are not
//! guaranteed to be written into the selection array until RenderMode is
//! called").
#![allow(non_snake_case)]

use crate::boundary::{run, run_outside_now, run_ret};
use crate::types::*;
use sgl::*;

#[no_mangle]
pub extern "C" fn glRenderMode(mode: GLenum) -> GLint {
    run_ret(0, |c| {
        if c.in_begin_end() {
            return Err(Error::InvalidOperation);
        }
        let r = c.render_mode(RenderMode::try_from(mode)?)?;
        match r.values {
            ModeValues::None => {}
            ModeValues::Select { pointer, values } => {
                // SAFETY: `pointer` came from glSelectBuffer with room for at
                // least `size` values, and the core keeps at most `size`.
                unsafe { write_values(pointer as *mut GLuint, &values) }
            }
            ModeValues::Feedback { pointer, values } => {
                // SAFETY: as above, from glFeedbackBuffer.
                unsafe { write_values(pointer as *mut GLfloat, &values) }
            }
        }
        Ok(r.count)
    })
}

/// Copies `values` to the caller's array.
///
/// # Safety
/// `p` is NULL only when `values` is empty, and has room for them.
unsafe fn write_values<T: Copy>(p: *mut T, values: &[T]) {
    if !p.is_null() && !values.is_empty() {
        // SAFETY: caller's contract.
        unsafe { std::ptr::copy_nonoverlapping(values.as_ptr(), p, values.len()) }
    }
}

#[no_mangle]
pub extern "C" fn glSelectBuffer(size: GLsizei, buffer: *mut GLuint) {
    run_outside_now(|c| {
        // A NULL array with room for values could not be written: reject
        // it as Mesa's glFeedbackBuffer does (GL_INVALID_VALUE).
        if size > 0 && buffer.is_null() && c.current_render_mode() != RenderMode::Select {
            return Err(Error::InvalidValue);
        }
        c.select_buffer(size, buffer as usize)
    })
}

#[no_mangle]
pub extern "C" fn glFeedbackBuffer(size: GLsizei, type_: GLenum, buffer: *mut GLfloat) {
    run_outside_now(|c| {
        // Mesa's order: the mode, the size, a NULL array (as for
        // glSelectBuffer), then the type.
        if c.current_render_mode() == RenderMode::Feedback {
            return Err(Error::InvalidOperation);
        }
        if size < 0 || (size > 0 && buffer.is_null()) {
            return Err(Error::InvalidValue);
        }
        c.feedback_buffer(size, FeedbackType::try_from(type_)?, buffer as usize)
    })
}

#[no_mangle]
pub extern "C" fn glInitNames() {
    run(|c| c.init_names())
}

#[no_mangle]
pub extern "C" fn glLoadName(name: GLuint) {
    run(|c| c.load_name(name))
}

#[no_mangle]
pub extern "C" fn glPushName(name: GLuint) {
    run(|c| c.push_name(name))
}

#[no_mangle]
pub extern "C" fn glPopName() {
    run(|c| c.pop_name())
}

#[no_mangle]
pub extern "C" fn glPassThrough(token: GLfloat) {
    run(|c| c.pass_through(token))
}

/// glGetPointerv: GL_SELECTION_BUFFER_POINTER,
/// GL_FEEDBACK_BUFFER_POINTER and the vertex array pointers; other pnames
/// are GL_INVALID_ENUM.
///
/// # Safety
/// `params` is NULL or points to a writable pointer.
#[no_mangle]
pub unsafe extern "C" fn glGetPointerv(pname: GLenum, params: *mut *mut GLvoid) {
    run_outside_now(|c| {
        let p = c.get_pointer(pname)?;
        if !params.is_null() {
            // SAFETY: non-NULL, and the caller promises a writable pointer.
            unsafe { *params = p as *mut GLvoid };
        }
        Ok(())
    })
}
