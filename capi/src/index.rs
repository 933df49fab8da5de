//! glIndex* and glIndexMask (state only in an RGBA context, §2.7).
#![allow(non_snake_case)]
// Every variant converts the same way; for the `f` variant the cast is a no-op.
#![allow(clippy::unnecessary_cast)]

use crate::boundary::{run_outside, with_ctx};
use crate::types::*;

#[inline]
fn index(c: f32) {
    with_ctx((), |g| g.index(c))
}

/// Reads one value; None for NULL.
///
/// # Safety
/// `p` is NULL or points to a readable value.
#[inline]
unsafe fn one<T: Copy>(p: *const T) -> Option<T> {
    // SAFETY: caller's contract; NULL checked.
    (!p.is_null()).then(|| unsafe { std::ptr::read_unaligned(p) })
}

#[no_mangle]
pub extern "C" fn glIndexs(c: GLshort) {
    index(c as f32)
}

#[no_mangle]
pub extern "C" fn glIndexi(c: GLint) {
    index(c as f32)
}

#[no_mangle]
pub extern "C" fn glIndexf(c: GLfloat) {
    index(c as f32)
}

#[no_mangle]
pub extern "C" fn glIndexd(c: GLdouble) {
    index(c as f32)
}

#[no_mangle]
pub extern "C" fn glIndexub(c: GLubyte) {
    index(c as f32)
}

/// # Safety
/// `c` is NULL or points to a value.
#[no_mangle]
pub unsafe extern "C" fn glIndexsv(c: *const GLshort) {
    // SAFETY: forwarded caller contract.
    if let Some(v) = unsafe { one(c) } {
        index(v as f32)
    }
}

/// # Safety
/// `c` is NULL or points to a value.
#[no_mangle]
pub unsafe extern "C" fn glIndexiv(c: *const GLint) {
    // SAFETY: forwarded caller contract.
    if let Some(v) = unsafe { one(c) } {
        index(v as f32)
    }
}

/// # Safety
/// `c` is NULL or points to a value.
#[no_mangle]
pub unsafe extern "C" fn glIndexfv(c: *const GLfloat) {
    // SAFETY: forwarded caller contract.
    if let Some(v) = unsafe { one(c) } {
        index(v as f32)
    }
}

/// # Safety
/// `c` is NULL or points to a value.
#[no_mangle]
pub unsafe extern "C" fn glIndexdv(c: *const GLdouble) {
    // SAFETY: forwarded caller contract.
    if let Some(v) = unsafe { one(c) } {
        index(v as f32)
    }
}

/// # Safety
/// `c` is NULL or points to a value.
#[no_mangle]
pub unsafe extern "C" fn glIndexubv(c: *const GLubyte) {
    // SAFETY: forwarded caller contract.
    if let Some(v) = unsafe { one(c) } {
        index(v as f32)
    }
}

#[no_mangle]
pub extern "C" fn glIndexMask(mask: GLuint) {
    run_outside(|c| c.index_mask(mask))
}
