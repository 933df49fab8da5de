//! glMultiTexCoord{1,2,3,4}{s,i,f,d}[v] (GL 1.3, §2.7): the current
//! texture coordinates of unit `target` (GL_TEXTUREi). Legal between
//! glBegin and glEnd; GL_INVALID_ENUM for a unit beyond the last.
#![allow(non_snake_case)]
// Every variant converts the same way; for the `f` variants the cast is a no-op.
#![allow(clippy::unnecessary_cast)]

use crate::boundary::run;
use crate::types::*;

#[inline]
fn multi(target: GLenum, s: f32, t: f32, r: f32, q: f32) {
    run(|c| c.multi_tex_coord(target, s, t, r, q))
}

#[no_mangle]
pub extern "C" fn glMultiTexCoord1s(target: GLenum, s: GLshort) {
    multi(target, s as f32, 0.0, 0.0, 1.0)
}

/// # Safety
/// `v` is NULL or points to 1 values.
#[no_mangle]
pub unsafe extern "C" fn glMultiTexCoord1sv(target: GLenum, v: *const GLshort) {
    if v.is_null() {
        return;
    }
    // SAFETY: non-NULL; the C caller passes 1 values.
    let v = unsafe { std::ptr::read_unaligned(v as *const [GLshort; 1]) };
    multi(target, v[0] as f32, 0.0, 0.0, 1.0)
}

#[no_mangle]
pub extern "C" fn glMultiTexCoord1i(target: GLenum, s: GLint) {
    multi(target, s as f32, 0.0, 0.0, 1.0)
}

/// # Safety
/// `v` is NULL or points to 1 values.
#[no_mangle]
pub unsafe extern "C" fn glMultiTexCoord1iv(target: GLenum, v: *const GLint) {
    if v.is_null() {
        return;
    }
    // SAFETY: non-NULL; the C caller passes 1 values.
    let v = unsafe { std::ptr::read_unaligned(v as *const [GLint; 1]) };
    multi(target, v[0] as f32, 0.0, 0.0, 1.0)
}

#[no_mangle]
pub extern "C" fn glMultiTexCoord1f(target: GLenum, s: GLfloat) {
    multi(target, s as f32, 0.0, 0.0, 1.0)
}

/// # Safety
/// `v` is NULL or points to 1 values.
#[no_mangle]
pub unsafe extern "C" fn glMultiTexCoord1fv(target: GLenum, v: *const GLfloat) {
    if v.is_null() {
        return;
    }
    // SAFETY: non-NULL; the C caller passes 1 values.
    let v = unsafe { std::ptr::read_unaligned(v as *const [GLfloat; 1]) };
    multi(target, v[0] as f32, 0.0, 0.0, 1.0)
}

#[no_mangle]
pub extern "C" fn glMultiTexCoord1d(target: GLenum, s: GLdouble) {
    multi(target, s as f32, 0.0, 0.0, 1.0)
}

/// # Safety
/// `v` is NULL or points to 1 values.
#[no_mangle]
pub unsafe extern "C" fn glMultiTexCoord1dv(target: GLenum, v: *const GLdouble) {
    if v.is_null() {
        return;
    }
    // SAFETY: non-NULL; the C caller passes 1 values.
    let v = unsafe { std::ptr::read_unaligned(v as *const [GLdouble; 1]) };
    multi(target, v[0] as f32, 0.0, 0.0, 1.0)
}

#[no_mangle]
pub extern "C" fn glMultiTexCoord2s(target: GLenum, s: GLshort, t: GLshort) {
    multi(target, s as f32, t as f32, 0.0, 1.0)
}

/// # Safety
/// `v` is NULL or points to 2 values.
#[no_mangle]
pub unsafe extern "C" fn glMultiTexCoord2sv(target: GLenum, v: *const GLshort) {
    if v.is_null() {
        return;
    }
    // SAFETY: non-NULL; the C caller passes 2 values.
    let v = unsafe { std::ptr::read_unaligned(v as *const [GLshort; 2]) };
    multi(target, v[0] as f32, v[1] as f32, 0.0, 1.0)
}

#[no_mangle]
pub extern "C" fn glMultiTexCoord2i(target: GLenum, s: GLint, t: GLint) {
    multi(target, s as f32, t as f32, 0.0, 1.0)
}

/// # Safety
/// `v` is NULL or points to 2 values.
#[no_mangle]
pub unsafe extern "C" fn glMultiTexCoord2iv(target: GLenum, v: *const GLint) {
    if v.is_null() {
        return;
    }
    // SAFETY: non-NULL; the C caller passes 2 values.
    let v = unsafe { std::ptr::read_unaligned(v as *const [GLint; 2]) };
    multi(target, v[0] as f32, v[1] as f32, 0.0, 1.0)
}

#[no_mangle]
pub extern "C" fn glMultiTexCoord2f(target: GLenum, s: GLfloat, t: GLfloat) {
    multi(target, s as f32, t as f32, 0.0, 1.0)
}

/// # Safety
/// `v` is NULL or points to 2 values.
#[no_mangle]
pub unsafe extern "C" fn glMultiTexCoord2fv(target: GLenum, v: *const GLfloat) {
    if v.is_null() {
        return;
    }
    // SAFETY: non-NULL; the C caller passes 2 values.
    let v = unsafe { std::ptr::read_unaligned(v as *const [GLfloat; 2]) };
    multi(target, v[0] as f32, v[1] as f32, 0.0, 1.0)
}

#[no_mangle]
pub extern "C" fn glMultiTexCoord2d(target: GLenum, s: GLdouble, t: GLdouble) {
    multi(target, s as f32, t as f32, 0.0, 1.0)
}

/// # Safety
/// `v` is NULL or points to 2 values.
#[no_mangle]
pub unsafe extern "C" fn glMultiTexCoord2dv(target: GLenum, v: *const GLdouble) {
    if v.is_null() {
        return;
    }
    // SAFETY: non-NULL; the C caller passes 2 values.
    let v = unsafe { std::ptr::read_unaligned(v as *const [GLdouble; 2]) };
    multi(target, v[0] as f32, v[1] as f32, 0.0, 1.0)
}

#[no_mangle]
pub extern "C" fn glMultiTexCoord3s(target: GLenum, s: GLshort, t: GLshort, r: GLshort) {
    multi(target, s as f32, t as f32, r as f32, 1.0)
}

/// # Safety
/// `v` is NULL or points to 3 values.
#[no_mangle]
pub unsafe extern "C" fn glMultiTexCoord3sv(target: GLenum, v: *const GLshort) {
    if v.is_null() {
        return;
    }
    // SAFETY: non-NULL; the C caller passes 3 values.
    let v = unsafe { std::ptr::read_unaligned(v as *const [GLshort; 3]) };
    multi(target, v[0] as f32, v[1] as f32, v[2] as f32, 1.0)
}

#[no_mangle]
pub extern "C" fn glMultiTexCoord3i(target: GLenum, s: GLint, t: GLint, r: GLint) {
    multi(target, s as f32, t as f32, r as f32, 1.0)
}

/// # Safety
/// `v` is NULL or points to 3 values.
#[no_mangle]
pub unsafe extern "C" fn glMultiTexCoord3iv(target: GLenum, v: *const GLint) {
    if v.is_null() {
        return;
    }
    // SAFETY: non-NULL; the C caller passes 3 values.
    let v = unsafe { std::ptr::read_unaligned(v as *const [GLint; 3]) };
    multi(target, v[0] as f32, v[1] as f32, v[2] as f32, 1.0)
}

#[no_mangle]
pub extern "C" fn glMultiTexCoord3f(target: GLenum, s: GLfloat, t: GLfloat, r: GLfloat) {
    multi(target, s as f32, t as f32, r as f32, 1.0)
}

/// # Safety
/// `v` is NULL or points to 3 values.
#[no_mangle]
pub unsafe extern "C" fn glMultiTexCoord3fv(target: GLenum, v: *const GLfloat) {
    if v.is_null() {
        return;
    }
    // SAFETY: non-NULL; the C caller passes 3 values.
    let v = unsafe { std::ptr::read_unaligned(v as *const [GLfloat; 3]) };
    multi(target, v[0] as f32, v[1] as f32, v[2] as f32, 1.0)
}

#[no_mangle]
pub extern "C" fn glMultiTexCoord3d(target: GLenum, s: GLdouble, t: GLdouble, r: GLdouble) {
    multi(target, s as f32, t as f32, r as f32, 1.0)
}

/// # Safety
/// `v` is NULL or points to 3 values.
#[no_mangle]
pub unsafe extern "C" fn glMultiTexCoord3dv(target: GLenum, v: *const GLdouble) {
    if v.is_null() {
        return;
    }
    // SAFETY: non-NULL; the C caller passes 3 values.
    let v = unsafe { std::ptr::read_unaligned(v as *const [GLdouble; 3]) };
    multi(target, v[0] as f32, v[1] as f32, v[2] as f32, 1.0)
}

#[no_mangle]
pub extern "C" fn glMultiTexCoord4s(
    target: GLenum,
    s: GLshort,
    t: GLshort,
    r: GLshort,
    q: GLshort,
) {
    multi(target, s as f32, t as f32, r as f32, q as f32)
}

/// # Safety
/// `v` is NULL or points to 4 values.
#[no_mangle]
pub unsafe extern "C" fn glMultiTexCoord4sv(target: GLenum, v: *const GLshort) {
    if v.is_null() {
        return;
    }
    // SAFETY: non-NULL; the C caller passes 4 values.
    let v = unsafe { std::ptr::read_unaligned(v as *const [GLshort; 4]) };
    multi(target, v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32)
}

#[no_mangle]
pub extern "C" fn glMultiTexCoord4i(target: GLenum, s: GLint, t: GLint, r: GLint, q: GLint) {
    multi(target, s as f32, t as f32, r as f32, q as f32)
}

/// # Safety
/// `v` is NULL or points to 4 values.
#[no_mangle]
pub unsafe extern "C" fn glMultiTexCoord4iv(target: GLenum, v: *const GLint) {
    if v.is_null() {
        return;
    }
    // SAFETY: non-NULL; the C caller passes 4 values.
    let v = unsafe { std::ptr::read_unaligned(v as *const [GLint; 4]) };
    multi(target, v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32)
}

#[no_mangle]
pub extern "C" fn glMultiTexCoord4f(
    target: GLenum,
    s: GLfloat,
    t: GLfloat,
    r: GLfloat,
    q: GLfloat,
) {
    multi(target, s as f32, t as f32, r as f32, q as f32)
}

/// # Safety
/// `v` is NULL or points to 4 values.
#[no_mangle]
pub unsafe extern "C" fn glMultiTexCoord4fv(target: GLenum, v: *const GLfloat) {
    if v.is_null() {
        return;
    }
    // SAFETY: non-NULL; the C caller passes 4 values.
    let v = unsafe { std::ptr::read_unaligned(v as *const [GLfloat; 4]) };
    multi(target, v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32)
}

#[no_mangle]
pub extern "C" fn glMultiTexCoord4d(
    target: GLenum,
    s: GLdouble,
    t: GLdouble,
    r: GLdouble,
    q: GLdouble,
) {
    multi(target, s as f32, t as f32, r as f32, q as f32)
}

/// # Safety
/// `v` is NULL or points to 4 values.
#[no_mangle]
pub unsafe extern "C" fn glMultiTexCoord4dv(target: GLenum, v: *const GLdouble) {
    if v.is_null() {
        return;
    }
    // SAFETY: non-NULL; the C caller passes 4 values.
    let v = unsafe { std::ptr::read_unaligned(v as *const [GLdouble; 4]) };
    multi(target, v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32)
}
