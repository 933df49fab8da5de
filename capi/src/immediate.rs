//! Immediate-mode entry points (GL 1.5 §2.7): every glVertex, glColor,
//! glNormal, glTexCoord and glRect variant, each a thin conversion to the
//! core's float command.
#![allow(non_snake_case)]
// Every variant converts the same way; for the `f` variants the cast is a no-op.
#![allow(clippy::unnecessary_cast)]

use crate::boundary::{run, with_ctx, with_ctx_fast};
use crate::types::*;
use sgl::convert;

#[inline(always)]
fn vertex(x: f32, y: f32, z: f32, w: f32) {
    with_ctx_fast(|c| c.vertex_fast(x, y, z, w), || vertex_slow(x, y, z, w))
}

// The full commands, out of line: see `with_ctx_fast`.
#[cold]
#[inline(never)]
fn vertex_slow(x: f32, y: f32, z: f32, w: f32) {
    with_ctx((), |c| c.vertex(x, y, z, w))
}

#[inline(always)]
fn color(r: f32, g: f32, b: f32, a: f32) {
    with_ctx_fast(|c| c.color_fast(r, g, b, a), || color_slow(r, g, b, a))
}

#[cold]
#[inline(never)]
fn color_slow(r: f32, g: f32, b: f32, a: f32) {
    with_ctx((), |c| c.color(r, g, b, a))
}

#[inline(always)]
fn normal(x: f32, y: f32, z: f32) {
    with_ctx_fast(|c| c.normal_fast(x, y, z), || normal_slow(x, y, z))
}

#[cold]
#[inline(never)]
fn normal_slow(x: f32, y: f32, z: f32) {
    with_ctx((), |c| c.normal(x, y, z))
}

#[inline(always)]
fn tex_coord(s: f32, t: f32, r: f32, q: f32) {
    with_ctx((), |c| c.tex_coord(s, t, r, q))
}

/// Reads `N` values from a C array; None for NULL.
///
/// # Safety
/// `p` must be NULL or point to `N` readable values.
#[inline]
unsafe fn arr<T: Copy, const N: usize>(p: *const T) -> Option<[T; N]> {
    if p.is_null() {
        None
    } else {
        // SAFETY: caller's contract.
        Some(unsafe { std::ptr::read_unaligned(p as *const [T; N]) })
    }
}

#[no_mangle]
pub extern "C" fn glVertex2s(x: GLshort, y: GLshort) {
    vertex(x as f32, y as f32, 0.0, 1.0)
}

/// # Safety
/// `v` is NULL or points to 2 values.
#[no_mangle]
pub unsafe extern "C" fn glVertex2sv(v: *const GLshort) {
    // SAFETY: C caller passes 2 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLshort, 2>(v) } {
        vertex(v[0] as f32, v[1] as f32, 0.0, 1.0)
    }
}

#[no_mangle]
pub extern "C" fn glVertex2i(x: GLint, y: GLint) {
    vertex(x as f32, y as f32, 0.0, 1.0)
}

/// # Safety
/// `v` is NULL or points to 2 values.
#[no_mangle]
pub unsafe extern "C" fn glVertex2iv(v: *const GLint) {
    // SAFETY: C caller passes 2 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLint, 2>(v) } {
        vertex(v[0] as f32, v[1] as f32, 0.0, 1.0)
    }
}

#[no_mangle]
pub extern "C" fn glVertex2f(x: GLfloat, y: GLfloat) {
    vertex(x as f32, y as f32, 0.0, 1.0)
}

/// # Safety
/// `v` is NULL or points to 2 values.
#[no_mangle]
pub unsafe extern "C" fn glVertex2fv(v: *const GLfloat) {
    // SAFETY: C caller passes 2 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLfloat, 2>(v) } {
        vertex(v[0] as f32, v[1] as f32, 0.0, 1.0)
    }
}

#[no_mangle]
pub extern "C" fn glVertex2d(x: GLdouble, y: GLdouble) {
    vertex(x as f32, y as f32, 0.0, 1.0)
}

/// # Safety
/// `v` is NULL or points to 2 values.
#[no_mangle]
pub unsafe extern "C" fn glVertex2dv(v: *const GLdouble) {
    // SAFETY: C caller passes 2 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLdouble, 2>(v) } {
        vertex(v[0] as f32, v[1] as f32, 0.0, 1.0)
    }
}

#[no_mangle]
pub extern "C" fn glVertex3s(x: GLshort, y: GLshort, z: GLshort) {
    vertex(x as f32, y as f32, z as f32, 1.0)
}

/// # Safety
/// `v` is NULL or points to 3 values.
#[no_mangle]
pub unsafe extern "C" fn glVertex3sv(v: *const GLshort) {
    // SAFETY: C caller passes 3 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLshort, 3>(v) } {
        vertex(v[0] as f32, v[1] as f32, v[2] as f32, 1.0)
    }
}

#[no_mangle]
pub extern "C" fn glVertex3i(x: GLint, y: GLint, z: GLint) {
    vertex(x as f32, y as f32, z as f32, 1.0)
}

/// # Safety
/// `v` is NULL or points to 3 values.
#[no_mangle]
pub unsafe extern "C" fn glVertex3iv(v: *const GLint) {
    // SAFETY: C caller passes 3 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLint, 3>(v) } {
        vertex(v[0] as f32, v[1] as f32, v[2] as f32, 1.0)
    }
}

#[no_mangle]
pub extern "C" fn glVertex3f(x: GLfloat, y: GLfloat, z: GLfloat) {
    vertex(x as f32, y as f32, z as f32, 1.0)
}

/// # Safety
/// `v` is NULL or points to 3 values.
#[no_mangle]
pub unsafe extern "C" fn glVertex3fv(v: *const GLfloat) {
    // SAFETY: C caller passes 3 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLfloat, 3>(v) } {
        vertex(v[0] as f32, v[1] as f32, v[2] as f32, 1.0)
    }
}

#[no_mangle]
pub extern "C" fn glVertex3d(x: GLdouble, y: GLdouble, z: GLdouble) {
    vertex(x as f32, y as f32, z as f32, 1.0)
}

/// # Safety
/// `v` is NULL or points to 3 values.
#[no_mangle]
pub unsafe extern "C" fn glVertex3dv(v: *const GLdouble) {
    // SAFETY: C caller passes 3 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLdouble, 3>(v) } {
        vertex(v[0] as f32, v[1] as f32, v[2] as f32, 1.0)
    }
}

#[no_mangle]
pub extern "C" fn glVertex4s(x: GLshort, y: GLshort, z: GLshort, w: GLshort) {
    vertex(x as f32, y as f32, z as f32, w as f32)
}

/// # Safety
/// `v` is NULL or points to 4 values.
#[no_mangle]
pub unsafe extern "C" fn glVertex4sv(v: *const GLshort) {
    // SAFETY: C caller passes 4 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLshort, 4>(v) } {
        vertex(v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32)
    }
}

#[no_mangle]
pub extern "C" fn glVertex4i(x: GLint, y: GLint, z: GLint, w: GLint) {
    vertex(x as f32, y as f32, z as f32, w as f32)
}

/// # Safety
/// `v` is NULL or points to 4 values.
#[no_mangle]
pub unsafe extern "C" fn glVertex4iv(v: *const GLint) {
    // SAFETY: C caller passes 4 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLint, 4>(v) } {
        vertex(v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32)
    }
}

#[no_mangle]
pub extern "C" fn glVertex4f(x: GLfloat, y: GLfloat, z: GLfloat, w: GLfloat) {
    vertex(x as f32, y as f32, z as f32, w as f32)
}

/// # Safety
/// `v` is NULL or points to 4 values.
#[no_mangle]
pub unsafe extern "C" fn glVertex4fv(v: *const GLfloat) {
    // SAFETY: C caller passes 4 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLfloat, 4>(v) } {
        vertex(v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32)
    }
}

#[no_mangle]
pub extern "C" fn glVertex4d(x: GLdouble, y: GLdouble, z: GLdouble, w: GLdouble) {
    vertex(x as f32, y as f32, z as f32, w as f32)
}

/// # Safety
/// `v` is NULL or points to 4 values.
#[no_mangle]
pub unsafe extern "C" fn glVertex4dv(v: *const GLdouble) {
    // SAFETY: C caller passes 4 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLdouble, 4>(v) } {
        vertex(v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32)
    }
}

#[no_mangle]
pub extern "C" fn glColor3b(r: GLbyte, g: GLbyte, b: GLbyte) {
    color(convert::byte(r), convert::byte(g), convert::byte(b), 1.0)
}

/// # Safety
/// `v` is NULL or points to 3 values.
#[no_mangle]
pub unsafe extern "C" fn glColor3bv(v: *const GLbyte) {
    // SAFETY: C caller passes 3 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLbyte, 3>(v) } {
        color(
            convert::byte(v[0]),
            convert::byte(v[1]),
            convert::byte(v[2]),
            1.0,
        )
    }
}

#[no_mangle]
pub extern "C" fn glColor3s(r: GLshort, g: GLshort, b: GLshort) {
    color(convert::short(r), convert::short(g), convert::short(b), 1.0)
}

/// # Safety
/// `v` is NULL or points to 3 values.
#[no_mangle]
pub unsafe extern "C" fn glColor3sv(v: *const GLshort) {
    // SAFETY: C caller passes 3 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLshort, 3>(v) } {
        color(
            convert::short(v[0]),
            convert::short(v[1]),
            convert::short(v[2]),
            1.0,
        )
    }
}

#[no_mangle]
pub extern "C" fn glColor3i(r: GLint, g: GLint, b: GLint) {
    color(convert::int(r), convert::int(g), convert::int(b), 1.0)
}

/// # Safety
/// `v` is NULL or points to 3 values.
#[no_mangle]
pub unsafe extern "C" fn glColor3iv(v: *const GLint) {
    // SAFETY: C caller passes 3 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLint, 3>(v) } {
        color(
            convert::int(v[0]),
            convert::int(v[1]),
            convert::int(v[2]),
            1.0,
        )
    }
}

#[no_mangle]
pub extern "C" fn glColor3f(r: GLfloat, g: GLfloat, b: GLfloat) {
    color(r as f32, g as f32, b as f32, 1.0)
}

/// # Safety
/// `v` is NULL or points to 3 values.
#[no_mangle]
pub unsafe extern "C" fn glColor3fv(v: *const GLfloat) {
    // SAFETY: C caller passes 3 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLfloat, 3>(v) } {
        color(v[0] as f32, v[1] as f32, v[2] as f32, 1.0)
    }
}

#[no_mangle]
pub extern "C" fn glColor3d(r: GLdouble, g: GLdouble, b: GLdouble) {
    color(r as f32, g as f32, b as f32, 1.0)
}

/// # Safety
/// `v` is NULL or points to 3 values.
#[no_mangle]
pub unsafe extern "C" fn glColor3dv(v: *const GLdouble) {
    // SAFETY: C caller passes 3 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLdouble, 3>(v) } {
        color(v[0] as f32, v[1] as f32, v[2] as f32, 1.0)
    }
}

#[no_mangle]
pub extern "C" fn glColor3ub(r: GLubyte, g: GLubyte, b: GLubyte) {
    color(convert::ubyte(r), convert::ubyte(g), convert::ubyte(b), 1.0)
}

/// # Safety
/// `v` is NULL or points to 3 values.
#[no_mangle]
pub unsafe extern "C" fn glColor3ubv(v: *const GLubyte) {
    // SAFETY: C caller passes 3 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLubyte, 3>(v) } {
        color(
            convert::ubyte(v[0]),
            convert::ubyte(v[1]),
            convert::ubyte(v[2]),
            1.0,
        )
    }
}

#[no_mangle]
pub extern "C" fn glColor3us(r: GLushort, g: GLushort, b: GLushort) {
    color(
        convert::ushort(r),
        convert::ushort(g),
        convert::ushort(b),
        1.0,
    )
}

/// # Safety
/// `v` is NULL or points to 3 values.
#[no_mangle]
pub unsafe extern "C" fn glColor3usv(v: *const GLushort) {
    // SAFETY: C caller passes 3 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLushort, 3>(v) } {
        color(
            convert::ushort(v[0]),
            convert::ushort(v[1]),
            convert::ushort(v[2]),
            1.0,
        )
    }
}

#[no_mangle]
pub extern "C" fn glColor3ui(r: GLuint, g: GLuint, b: GLuint) {
    color(convert::uint(r), convert::uint(g), convert::uint(b), 1.0)
}

/// # Safety
/// `v` is NULL or points to 3 values.
#[no_mangle]
pub unsafe extern "C" fn glColor3uiv(v: *const GLuint) {
    // SAFETY: C caller passes 3 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLuint, 3>(v) } {
        color(
            convert::uint(v[0]),
            convert::uint(v[1]),
            convert::uint(v[2]),
            1.0,
        )
    }
}

#[no_mangle]
pub extern "C" fn glColor4b(r: GLbyte, g: GLbyte, b: GLbyte, a: GLbyte) {
    color(
        convert::byte(r),
        convert::byte(g),
        convert::byte(b),
        convert::byte(a),
    )
}

/// # Safety
/// `v` is NULL or points to 4 values.
#[no_mangle]
pub unsafe extern "C" fn glColor4bv(v: *const GLbyte) {
    // SAFETY: C caller passes 4 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLbyte, 4>(v) } {
        color(
            convert::byte(v[0]),
            convert::byte(v[1]),
            convert::byte(v[2]),
            convert::byte(v[3]),
        )
    }
}

#[no_mangle]
pub extern "C" fn glColor4s(r: GLshort, g: GLshort, b: GLshort, a: GLshort) {
    color(
        convert::short(r),
        convert::short(g),
        convert::short(b),
        convert::short(a),
    )
}

/// # Safety
/// `v` is NULL or points to 4 values.
#[no_mangle]
pub unsafe extern "C" fn glColor4sv(v: *const GLshort) {
    // SAFETY: C caller passes 4 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLshort, 4>(v) } {
        color(
            convert::short(v[0]),
            convert::short(v[1]),
            convert::short(v[2]),
            convert::short(v[3]),
        )
    }
}

#[no_mangle]
pub extern "C" fn glColor4i(r: GLint, g: GLint, b: GLint, a: GLint) {
    color(
        convert::int(r),
        convert::int(g),
        convert::int(b),
        convert::int(a),
    )
}

/// # Safety
/// `v` is NULL or points to 4 values.
#[no_mangle]
pub unsafe extern "C" fn glColor4iv(v: *const GLint) {
    // SAFETY: C caller passes 4 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLint, 4>(v) } {
        color(
            convert::int(v[0]),
            convert::int(v[1]),
            convert::int(v[2]),
            convert::int(v[3]),
        )
    }
}

#[no_mangle]
pub extern "C" fn glColor4f(r: GLfloat, g: GLfloat, b: GLfloat, a: GLfloat) {
    color(r as f32, g as f32, b as f32, a as f32)
}

/// # Safety
/// `v` is NULL or points to 4 values.
#[no_mangle]
pub unsafe extern "C" fn glColor4fv(v: *const GLfloat) {
    // SAFETY: C caller passes 4 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLfloat, 4>(v) } {
        color(v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32)
    }
}

#[no_mangle]
pub extern "C" fn glColor4d(r: GLdouble, g: GLdouble, b: GLdouble, a: GLdouble) {
    color(r as f32, g as f32, b as f32, a as f32)
}

/// # Safety
/// `v` is NULL or points to 4 values.
#[no_mangle]
pub unsafe extern "C" fn glColor4dv(v: *const GLdouble) {
    // SAFETY: C caller passes 4 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLdouble, 4>(v) } {
        color(v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32)
    }
}

#[no_mangle]
pub extern "C" fn glColor4ub(r: GLubyte, g: GLubyte, b: GLubyte, a: GLubyte) {
    color(
        convert::ubyte(r),
        convert::ubyte(g),
        convert::ubyte(b),
        convert::ubyte(a),
    )
}

/// # Safety
/// `v` is NULL or points to 4 values.
#[no_mangle]
pub unsafe extern "C" fn glColor4ubv(v: *const GLubyte) {
    // SAFETY: C caller passes 4 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLubyte, 4>(v) } {
        color(
            convert::ubyte(v[0]),
            convert::ubyte(v[1]),
            convert::ubyte(v[2]),
            convert::ubyte(v[3]),
        )
    }
}

#[no_mangle]
pub extern "C" fn glColor4us(r: GLushort, g: GLushort, b: GLushort, a: GLushort) {
    color(
        convert::ushort(r),
        convert::ushort(g),
        convert::ushort(b),
        convert::ushort(a),
    )
}

/// # Safety
/// `v` is NULL or points to 4 values.
#[no_mangle]
pub unsafe extern "C" fn glColor4usv(v: *const GLushort) {
    // SAFETY: C caller passes 4 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLushort, 4>(v) } {
        color(
            convert::ushort(v[0]),
            convert::ushort(v[1]),
            convert::ushort(v[2]),
            convert::ushort(v[3]),
        )
    }
}

#[no_mangle]
pub extern "C" fn glColor4ui(r: GLuint, g: GLuint, b: GLuint, a: GLuint) {
    color(
        convert::uint(r),
        convert::uint(g),
        convert::uint(b),
        convert::uint(a),
    )
}

/// # Safety
/// `v` is NULL or points to 4 values.
#[no_mangle]
pub unsafe extern "C" fn glColor4uiv(v: *const GLuint) {
    // SAFETY: C caller passes 4 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLuint, 4>(v) } {
        color(
            convert::uint(v[0]),
            convert::uint(v[1]),
            convert::uint(v[2]),
            convert::uint(v[3]),
        )
    }
}

#[no_mangle]
pub extern "C" fn glNormal3b(nx: GLbyte, ny: GLbyte, nz: GLbyte) {
    normal(convert::byte(nx), convert::byte(ny), convert::byte(nz))
}

/// # Safety
/// `v` is NULL or points to 3 values.
#[no_mangle]
pub unsafe extern "C" fn glNormal3bv(v: *const GLbyte) {
    // SAFETY: C caller passes 3 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLbyte, 3>(v) } {
        normal(
            convert::byte(v[0]),
            convert::byte(v[1]),
            convert::byte(v[2]),
        )
    }
}

#[no_mangle]
pub extern "C" fn glNormal3d(nx: GLdouble, ny: GLdouble, nz: GLdouble) {
    normal(nx as f32, ny as f32, nz as f32)
}

/// # Safety
/// `v` is NULL or points to 3 values.
#[no_mangle]
pub unsafe extern "C" fn glNormal3dv(v: *const GLdouble) {
    // SAFETY: C caller passes 3 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLdouble, 3>(v) } {
        normal(v[0] as f32, v[1] as f32, v[2] as f32)
    }
}

#[no_mangle]
pub extern "C" fn glNormal3f(nx: GLfloat, ny: GLfloat, nz: GLfloat) {
    normal(nx as f32, ny as f32, nz as f32)
}

/// # Safety
/// `v` is NULL or points to 3 values.
#[no_mangle]
pub unsafe extern "C" fn glNormal3fv(v: *const GLfloat) {
    // SAFETY: C caller passes 3 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLfloat, 3>(v) } {
        normal(v[0] as f32, v[1] as f32, v[2] as f32)
    }
}

#[no_mangle]
pub extern "C" fn glNormal3i(nx: GLint, ny: GLint, nz: GLint) {
    normal(convert::int(nx), convert::int(ny), convert::int(nz))
}

/// # Safety
/// `v` is NULL or points to 3 values.
#[no_mangle]
pub unsafe extern "C" fn glNormal3iv(v: *const GLint) {
    // SAFETY: C caller passes 3 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLint, 3>(v) } {
        normal(convert::int(v[0]), convert::int(v[1]), convert::int(v[2]))
    }
}

#[no_mangle]
pub extern "C" fn glNormal3s(nx: GLshort, ny: GLshort, nz: GLshort) {
    normal(convert::short(nx), convert::short(ny), convert::short(nz))
}

/// # Safety
/// `v` is NULL or points to 3 values.
#[no_mangle]
pub unsafe extern "C" fn glNormal3sv(v: *const GLshort) {
    // SAFETY: C caller passes 3 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLshort, 3>(v) } {
        normal(
            convert::short(v[0]),
            convert::short(v[1]),
            convert::short(v[2]),
        )
    }
}

#[no_mangle]
pub extern "C" fn glTexCoord1s(s: GLshort) {
    tex_coord(s as f32, 0.0, 0.0, 1.0)
}

/// # Safety
/// `v` is NULL or points to 1 values.
#[no_mangle]
pub unsafe extern "C" fn glTexCoord1sv(v: *const GLshort) {
    // SAFETY: C caller passes 1 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLshort, 1>(v) } {
        tex_coord(v[0] as f32, 0.0, 0.0, 1.0)
    }
}

#[no_mangle]
pub extern "C" fn glTexCoord1i(s: GLint) {
    tex_coord(s as f32, 0.0, 0.0, 1.0)
}

/// # Safety
/// `v` is NULL or points to 1 values.
#[no_mangle]
pub unsafe extern "C" fn glTexCoord1iv(v: *const GLint) {
    // SAFETY: C caller passes 1 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLint, 1>(v) } {
        tex_coord(v[0] as f32, 0.0, 0.0, 1.0)
    }
}

#[no_mangle]
pub extern "C" fn glTexCoord1f(s: GLfloat) {
    tex_coord(s as f32, 0.0, 0.0, 1.0)
}

/// # Safety
/// `v` is NULL or points to 1 values.
#[no_mangle]
pub unsafe extern "C" fn glTexCoord1fv(v: *const GLfloat) {
    // SAFETY: C caller passes 1 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLfloat, 1>(v) } {
        tex_coord(v[0] as f32, 0.0, 0.0, 1.0)
    }
}

#[no_mangle]
pub extern "C" fn glTexCoord1d(s: GLdouble) {
    tex_coord(s as f32, 0.0, 0.0, 1.0)
}

/// # Safety
/// `v` is NULL or points to 1 values.
#[no_mangle]
pub unsafe extern "C" fn glTexCoord1dv(v: *const GLdouble) {
    // SAFETY: C caller passes 1 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLdouble, 1>(v) } {
        tex_coord(v[0] as f32, 0.0, 0.0, 1.0)
    }
}

#[no_mangle]
pub extern "C" fn glTexCoord2s(s: GLshort, t: GLshort) {
    tex_coord(s as f32, t as f32, 0.0, 1.0)
}

/// # Safety
/// `v` is NULL or points to 2 values.
#[no_mangle]
pub unsafe extern "C" fn glTexCoord2sv(v: *const GLshort) {
    // SAFETY: C caller passes 2 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLshort, 2>(v) } {
        tex_coord(v[0] as f32, v[1] as f32, 0.0, 1.0)
    }
}

#[no_mangle]
pub extern "C" fn glTexCoord2i(s: GLint, t: GLint) {
    tex_coord(s as f32, t as f32, 0.0, 1.0)
}

/// # Safety
/// `v` is NULL or points to 2 values.
#[no_mangle]
pub unsafe extern "C" fn glTexCoord2iv(v: *const GLint) {
    // SAFETY: C caller passes 2 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLint, 2>(v) } {
        tex_coord(v[0] as f32, v[1] as f32, 0.0, 1.0)
    }
}

#[no_mangle]
pub extern "C" fn glTexCoord2f(s: GLfloat, t: GLfloat) {
    tex_coord(s as f32, t as f32, 0.0, 1.0)
}

/// # Safety
/// `v` is NULL or points to 2 values.
#[no_mangle]
pub unsafe extern "C" fn glTexCoord2fv(v: *const GLfloat) {
    // SAFETY: C caller passes 2 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLfloat, 2>(v) } {
        tex_coord(v[0] as f32, v[1] as f32, 0.0, 1.0)
    }
}

#[no_mangle]
pub extern "C" fn glTexCoord2d(s: GLdouble, t: GLdouble) {
    tex_coord(s as f32, t as f32, 0.0, 1.0)
}

/// # Safety
/// `v` is NULL or points to 2 values.
#[no_mangle]
pub unsafe extern "C" fn glTexCoord2dv(v: *const GLdouble) {
    // SAFETY: C caller passes 2 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLdouble, 2>(v) } {
        tex_coord(v[0] as f32, v[1] as f32, 0.0, 1.0)
    }
}

#[no_mangle]
pub extern "C" fn glTexCoord3s(s: GLshort, t: GLshort, r: GLshort) {
    tex_coord(s as f32, t as f32, r as f32, 1.0)
}

/// # Safety
/// `v` is NULL or points to 3 values.
#[no_mangle]
pub unsafe extern "C" fn glTexCoord3sv(v: *const GLshort) {
    // SAFETY: C caller passes 3 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLshort, 3>(v) } {
        tex_coord(v[0] as f32, v[1] as f32, v[2] as f32, 1.0)
    }
}

#[no_mangle]
pub extern "C" fn glTexCoord3i(s: GLint, t: GLint, r: GLint) {
    tex_coord(s as f32, t as f32, r as f32, 1.0)
}

/// # Safety
/// `v` is NULL or points to 3 values.
#[no_mangle]
pub unsafe extern "C" fn glTexCoord3iv(v: *const GLint) {
    // SAFETY: C caller passes 3 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLint, 3>(v) } {
        tex_coord(v[0] as f32, v[1] as f32, v[2] as f32, 1.0)
    }
}

#[no_mangle]
pub extern "C" fn glTexCoord3f(s: GLfloat, t: GLfloat, r: GLfloat) {
    tex_coord(s as f32, t as f32, r as f32, 1.0)
}

/// # Safety
/// `v` is NULL or points to 3 values.
#[no_mangle]
pub unsafe extern "C" fn glTexCoord3fv(v: *const GLfloat) {
    // SAFETY: C caller passes 3 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLfloat, 3>(v) } {
        tex_coord(v[0] as f32, v[1] as f32, v[2] as f32, 1.0)
    }
}

#[no_mangle]
pub extern "C" fn glTexCoord3d(s: GLdouble, t: GLdouble, r: GLdouble) {
    tex_coord(s as f32, t as f32, r as f32, 1.0)
}

/// # Safety
/// `v` is NULL or points to 3 values.
#[no_mangle]
pub unsafe extern "C" fn glTexCoord3dv(v: *const GLdouble) {
    // SAFETY: C caller passes 3 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLdouble, 3>(v) } {
        tex_coord(v[0] as f32, v[1] as f32, v[2] as f32, 1.0)
    }
}

#[no_mangle]
pub extern "C" fn glTexCoord4s(s: GLshort, t: GLshort, r: GLshort, q: GLshort) {
    tex_coord(s as f32, t as f32, r as f32, q as f32)
}

/// # Safety
/// `v` is NULL or points to 4 values.
#[no_mangle]
pub unsafe extern "C" fn glTexCoord4sv(v: *const GLshort) {
    // SAFETY: C caller passes 4 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLshort, 4>(v) } {
        tex_coord(v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32)
    }
}

#[no_mangle]
pub extern "C" fn glTexCoord4i(s: GLint, t: GLint, r: GLint, q: GLint) {
    tex_coord(s as f32, t as f32, r as f32, q as f32)
}

/// # Safety
/// `v` is NULL or points to 4 values.
#[no_mangle]
pub unsafe extern "C" fn glTexCoord4iv(v: *const GLint) {
    // SAFETY: C caller passes 4 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLint, 4>(v) } {
        tex_coord(v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32)
    }
}

#[no_mangle]
pub extern "C" fn glTexCoord4f(s: GLfloat, t: GLfloat, r: GLfloat, q: GLfloat) {
    tex_coord(s as f32, t as f32, r as f32, q as f32)
}

/// # Safety
/// `v` is NULL or points to 4 values.
#[no_mangle]
pub unsafe extern "C" fn glTexCoord4fv(v: *const GLfloat) {
    // SAFETY: C caller passes 4 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLfloat, 4>(v) } {
        tex_coord(v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32)
    }
}

#[no_mangle]
pub extern "C" fn glTexCoord4d(s: GLdouble, t: GLdouble, r: GLdouble, q: GLdouble) {
    tex_coord(s as f32, t as f32, r as f32, q as f32)
}

/// # Safety
/// `v` is NULL or points to 4 values.
#[no_mangle]
pub unsafe extern "C" fn glTexCoord4dv(v: *const GLdouble) {
    // SAFETY: C caller passes 4 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLdouble, 4>(v) } {
        tex_coord(v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32)
    }
}

#[no_mangle]
pub extern "C" fn glRects(x1: GLshort, y1: GLshort, x2: GLshort, y2: GLshort) {
    run(|c| c.rect(x1 as f32, y1 as f32, x2 as f32, y2 as f32))
}

/// # Safety
/// `v1` and `v2` are NULL or point to 2 values each.
#[no_mangle]
pub unsafe extern "C" fn glRectsv(v1: *const GLshort, v2: *const GLshort) {
    // SAFETY: C caller passes 2 values each (or NULL, ignored).
    if let (Some(a), Some(b)) = unsafe { (arr::<GLshort, 2>(v1), arr::<GLshort, 2>(v2)) } {
        run(|c| c.rect(a[0] as f32, a[1] as f32, b[0] as f32, b[1] as f32))
    }
}

#[no_mangle]
pub extern "C" fn glRecti(x1: GLint, y1: GLint, x2: GLint, y2: GLint) {
    run(|c| c.rect(x1 as f32, y1 as f32, x2 as f32, y2 as f32))
}

/// # Safety
/// `v1` and `v2` are NULL or point to 2 values each.
#[no_mangle]
pub unsafe extern "C" fn glRectiv(v1: *const GLint, v2: *const GLint) {
    // SAFETY: C caller passes 2 values each (or NULL, ignored).
    if let (Some(a), Some(b)) = unsafe { (arr::<GLint, 2>(v1), arr::<GLint, 2>(v2)) } {
        run(|c| c.rect(a[0] as f32, a[1] as f32, b[0] as f32, b[1] as f32))
    }
}

#[no_mangle]
pub extern "C" fn glRectf(x1: GLfloat, y1: GLfloat, x2: GLfloat, y2: GLfloat) {
    run(|c| c.rect(x1 as f32, y1 as f32, x2 as f32, y2 as f32))
}

/// # Safety
/// `v1` and `v2` are NULL or point to 2 values each.
#[no_mangle]
pub unsafe extern "C" fn glRectfv(v1: *const GLfloat, v2: *const GLfloat) {
    // SAFETY: C caller passes 2 values each (or NULL, ignored).
    if let (Some(a), Some(b)) = unsafe { (arr::<GLfloat, 2>(v1), arr::<GLfloat, 2>(v2)) } {
        run(|c| c.rect(a[0] as f32, a[1] as f32, b[0] as f32, b[1] as f32))
    }
}

#[no_mangle]
pub extern "C" fn glRectd(x1: GLdouble, y1: GLdouble, x2: GLdouble, y2: GLdouble) {
    run(|c| c.rect(x1 as f32, y1 as f32, x2 as f32, y2 as f32))
}

/// # Safety
/// `v1` and `v2` are NULL or point to 2 values each.
#[no_mangle]
pub unsafe extern "C" fn glRectdv(v1: *const GLdouble, v2: *const GLdouble) {
    // SAFETY: C caller passes 2 values each (or NULL, ignored).
    if let (Some(a), Some(b)) = unsafe { (arr::<GLdouble, 2>(v1), arr::<GLdouble, 2>(v2)) } {
        run(|c| c.rect(a[0] as f32, a[1] as f32, b[0] as f32, b[1] as f32))
    }
}
