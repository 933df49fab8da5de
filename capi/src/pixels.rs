//! gl* entry points of the raster position and pixel rectangles (GL 1.5
//! §2.13, §3.6–3.7, §4.2.1, §4.2.4, §4.3): every glRasterPos and
//! glWindowPos variant, glDrawPixels, glCopyPixels, glBitmap,
//! glPixelZoom, glDrawBuffer, glReadBuffer, glAccum and glClearAccum.
#![allow(non_snake_case)]
// Every variant converts the same way; for the `f` variants the cast is a no-op.
#![allow(clippy::unnecessary_cast)]

use crate::boundary::{run, run_outside};
use crate::types::*;
use sgl::*;

#[inline]
fn raster_pos(x: f32, y: f32, z: f32, w: f32) {
    run(|c| c.raster_pos(x, y, z, w))
}

#[inline]
fn window_pos(x: f32, y: f32, z: f32) {
    run(|c| c.window_pos(x, y, z))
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
pub extern "C" fn glRasterPos2s(x: GLshort, y: GLshort) {
    raster_pos(x as f32, y as f32, 0.0, 1.0)
}

/// # Safety
/// `v` is NULL or points to 2 values.
#[no_mangle]
pub unsafe extern "C" fn glRasterPos2sv(v: *const GLshort) {
    // SAFETY: C caller passes 2 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLshort, 2>(v) } {
        raster_pos(v[0] as f32, v[1] as f32, 0.0, 1.0)
    }
}

#[no_mangle]
pub extern "C" fn glRasterPos2i(x: GLint, y: GLint) {
    raster_pos(x as f32, y as f32, 0.0, 1.0)
}

/// # Safety
/// `v` is NULL or points to 2 values.
#[no_mangle]
pub unsafe extern "C" fn glRasterPos2iv(v: *const GLint) {
    // SAFETY: C caller passes 2 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLint, 2>(v) } {
        raster_pos(v[0] as f32, v[1] as f32, 0.0, 1.0)
    }
}

#[no_mangle]
pub extern "C" fn glRasterPos2f(x: GLfloat, y: GLfloat) {
    raster_pos(x as f32, y as f32, 0.0, 1.0)
}

/// # Safety
/// `v` is NULL or points to 2 values.
#[no_mangle]
pub unsafe extern "C" fn glRasterPos2fv(v: *const GLfloat) {
    // SAFETY: C caller passes 2 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLfloat, 2>(v) } {
        raster_pos(v[0] as f32, v[1] as f32, 0.0, 1.0)
    }
}

#[no_mangle]
pub extern "C" fn glRasterPos2d(x: GLdouble, y: GLdouble) {
    raster_pos(x as f32, y as f32, 0.0, 1.0)
}

/// # Safety
/// `v` is NULL or points to 2 values.
#[no_mangle]
pub unsafe extern "C" fn glRasterPos2dv(v: *const GLdouble) {
    // SAFETY: C caller passes 2 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLdouble, 2>(v) } {
        raster_pos(v[0] as f32, v[1] as f32, 0.0, 1.0)
    }
}

#[no_mangle]
pub extern "C" fn glRasterPos3s(x: GLshort, y: GLshort, z: GLshort) {
    raster_pos(x as f32, y as f32, z as f32, 1.0)
}

/// # Safety
/// `v` is NULL or points to 3 values.
#[no_mangle]
pub unsafe extern "C" fn glRasterPos3sv(v: *const GLshort) {
    // SAFETY: C caller passes 3 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLshort, 3>(v) } {
        raster_pos(v[0] as f32, v[1] as f32, v[2] as f32, 1.0)
    }
}

#[no_mangle]
pub extern "C" fn glRasterPos3i(x: GLint, y: GLint, z: GLint) {
    raster_pos(x as f32, y as f32, z as f32, 1.0)
}

/// # Safety
/// `v` is NULL or points to 3 values.
#[no_mangle]
pub unsafe extern "C" fn glRasterPos3iv(v: *const GLint) {
    // SAFETY: C caller passes 3 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLint, 3>(v) } {
        raster_pos(v[0] as f32, v[1] as f32, v[2] as f32, 1.0)
    }
}

#[no_mangle]
pub extern "C" fn glRasterPos3f(x: GLfloat, y: GLfloat, z: GLfloat) {
    raster_pos(x as f32, y as f32, z as f32, 1.0)
}

/// # Safety
/// `v` is NULL or points to 3 values.
#[no_mangle]
pub unsafe extern "C" fn glRasterPos3fv(v: *const GLfloat) {
    // SAFETY: C caller passes 3 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLfloat, 3>(v) } {
        raster_pos(v[0] as f32, v[1] as f32, v[2] as f32, 1.0)
    }
}

#[no_mangle]
pub extern "C" fn glRasterPos3d(x: GLdouble, y: GLdouble, z: GLdouble) {
    raster_pos(x as f32, y as f32, z as f32, 1.0)
}

/// # Safety
/// `v` is NULL or points to 3 values.
#[no_mangle]
pub unsafe extern "C" fn glRasterPos3dv(v: *const GLdouble) {
    // SAFETY: C caller passes 3 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLdouble, 3>(v) } {
        raster_pos(v[0] as f32, v[1] as f32, v[2] as f32, 1.0)
    }
}

#[no_mangle]
pub extern "C" fn glRasterPos4s(x: GLshort, y: GLshort, z: GLshort, w: GLshort) {
    raster_pos(x as f32, y as f32, z as f32, w as f32)
}

/// # Safety
/// `v` is NULL or points to 4 values.
#[no_mangle]
pub unsafe extern "C" fn glRasterPos4sv(v: *const GLshort) {
    // SAFETY: C caller passes 4 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLshort, 4>(v) } {
        raster_pos(v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32)
    }
}

#[no_mangle]
pub extern "C" fn glRasterPos4i(x: GLint, y: GLint, z: GLint, w: GLint) {
    raster_pos(x as f32, y as f32, z as f32, w as f32)
}

/// # Safety
/// `v` is NULL or points to 4 values.
#[no_mangle]
pub unsafe extern "C" fn glRasterPos4iv(v: *const GLint) {
    // SAFETY: C caller passes 4 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLint, 4>(v) } {
        raster_pos(v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32)
    }
}

#[no_mangle]
pub extern "C" fn glRasterPos4f(x: GLfloat, y: GLfloat, z: GLfloat, w: GLfloat) {
    raster_pos(x as f32, y as f32, z as f32, w as f32)
}

/// # Safety
/// `v` is NULL or points to 4 values.
#[no_mangle]
pub unsafe extern "C" fn glRasterPos4fv(v: *const GLfloat) {
    // SAFETY: C caller passes 4 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLfloat, 4>(v) } {
        raster_pos(v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32)
    }
}

#[no_mangle]
pub extern "C" fn glRasterPos4d(x: GLdouble, y: GLdouble, z: GLdouble, w: GLdouble) {
    raster_pos(x as f32, y as f32, z as f32, w as f32)
}

/// # Safety
/// `v` is NULL or points to 4 values.
#[no_mangle]
pub unsafe extern "C" fn glRasterPos4dv(v: *const GLdouble) {
    // SAFETY: C caller passes 4 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLdouble, 4>(v) } {
        raster_pos(v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32)
    }
}

#[no_mangle]
pub extern "C" fn glWindowPos2s(x: GLshort, y: GLshort) {
    window_pos(x as f32, y as f32, 0.0)
}

/// # Safety
/// `v` is NULL or points to 2 values.
#[no_mangle]
pub unsafe extern "C" fn glWindowPos2sv(v: *const GLshort) {
    // SAFETY: C caller passes 2 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLshort, 2>(v) } {
        window_pos(v[0] as f32, v[1] as f32, 0.0)
    }
}

#[no_mangle]
pub extern "C" fn glWindowPos2i(x: GLint, y: GLint) {
    window_pos(x as f32, y as f32, 0.0)
}

/// # Safety
/// `v` is NULL or points to 2 values.
#[no_mangle]
pub unsafe extern "C" fn glWindowPos2iv(v: *const GLint) {
    // SAFETY: C caller passes 2 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLint, 2>(v) } {
        window_pos(v[0] as f32, v[1] as f32, 0.0)
    }
}

#[no_mangle]
pub extern "C" fn glWindowPos2f(x: GLfloat, y: GLfloat) {
    window_pos(x as f32, y as f32, 0.0)
}

/// # Safety
/// `v` is NULL or points to 2 values.
#[no_mangle]
pub unsafe extern "C" fn glWindowPos2fv(v: *const GLfloat) {
    // SAFETY: C caller passes 2 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLfloat, 2>(v) } {
        window_pos(v[0] as f32, v[1] as f32, 0.0)
    }
}

#[no_mangle]
pub extern "C" fn glWindowPos2d(x: GLdouble, y: GLdouble) {
    window_pos(x as f32, y as f32, 0.0)
}

/// # Safety
/// `v` is NULL or points to 2 values.
#[no_mangle]
pub unsafe extern "C" fn glWindowPos2dv(v: *const GLdouble) {
    // SAFETY: C caller passes 2 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLdouble, 2>(v) } {
        window_pos(v[0] as f32, v[1] as f32, 0.0)
    }
}

#[no_mangle]
pub extern "C" fn glWindowPos3s(x: GLshort, y: GLshort, z: GLshort) {
    window_pos(x as f32, y as f32, z as f32)
}

/// # Safety
/// `v` is NULL or points to 3 values.
#[no_mangle]
pub unsafe extern "C" fn glWindowPos3sv(v: *const GLshort) {
    // SAFETY: C caller passes 3 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLshort, 3>(v) } {
        window_pos(v[0] as f32, v[1] as f32, v[2] as f32)
    }
}

#[no_mangle]
pub extern "C" fn glWindowPos3i(x: GLint, y: GLint, z: GLint) {
    window_pos(x as f32, y as f32, z as f32)
}

/// # Safety
/// `v` is NULL or points to 3 values.
#[no_mangle]
pub unsafe extern "C" fn glWindowPos3iv(v: *const GLint) {
    // SAFETY: C caller passes 3 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLint, 3>(v) } {
        window_pos(v[0] as f32, v[1] as f32, v[2] as f32)
    }
}

#[no_mangle]
pub extern "C" fn glWindowPos3f(x: GLfloat, y: GLfloat, z: GLfloat) {
    window_pos(x as f32, y as f32, z as f32)
}

/// # Safety
/// `v` is NULL or points to 3 values.
#[no_mangle]
pub unsafe extern "C" fn glWindowPos3fv(v: *const GLfloat) {
    // SAFETY: C caller passes 3 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLfloat, 3>(v) } {
        window_pos(v[0] as f32, v[1] as f32, v[2] as f32)
    }
}

#[no_mangle]
pub extern "C" fn glWindowPos3d(x: GLdouble, y: GLdouble, z: GLdouble) {
    window_pos(x as f32, y as f32, z as f32)
}

/// # Safety
/// `v` is NULL or points to 3 values.
#[no_mangle]
pub unsafe extern "C" fn glWindowPos3dv(v: *const GLdouble) {
    // SAFETY: C caller passes 3 values (or NULL, ignored).
    if let Some(v) = unsafe { arr::<GLdouble, 3>(v) } {
        window_pos(v[0] as f32, v[1] as f32, v[2] as f32)
    }
}

// ---- pixel rectangles, §3.6, §4.3 ----

/// # Safety
/// `pixels` is NULL or holds the image the unpack parameters describe.
#[no_mangle]
pub unsafe extern "C" fn glDrawPixels(
    w: GLsizei,
    h: GLsizei,
    format: GLenum,
    ty: GLenum,
    pixels: *const GLvoid,
) {
    run_outside(|c| {
        // Mesa's order: the size, then the format and type.
        if w < 0 || h < 0 {
            return Err(Error::InvalidValue);
        }
        let (f, t) = decode_format_type(format, ty)?;
        let n = c.draw_pixels_size(w, h, f, t);
        if pixels.is_null() {
            // Still validate; then draw nothing.
            return c.draw_pixels(w.min(0), h.min(0), f, t, &[]);
        }
        // SAFETY: the C caller passes an image of n bytes.
        let data = unsafe { std::slice::from_raw_parts(pixels as *const u8, n) };
        c.draw_pixels(w, h, f, t, data)
    })
}

#[no_mangle]
pub extern "C" fn glCopyPixels(x: GLint, y: GLint, w: GLsizei, h: GLsizei, ty: GLenum) {
    run_outside(|c| c.copy_pixels(x, y, w, h, ty))
}

/// # Safety
/// `bitmap` is NULL or holds the bitmap the unpack parameters describe.
#[no_mangle]
pub unsafe extern "C" fn glBitmap(
    w: GLsizei,
    h: GLsizei,
    xorig: GLfloat,
    yorig: GLfloat,
    xmove: GLfloat,
    ymove: GLfloat,
    bitmap: *const GLubyte,
) {
    run_outside(|c| {
        let n = c.draw_pixels_size(w, h, PixelFormat::ColorIndex, PixelType::Bitmap);
        let data = if bitmap.is_null() || n == 0 {
            None
        } else {
            // SAFETY: the C caller passes a bitmap of n bytes.
            Some(unsafe { std::slice::from_raw_parts(bitmap, n) })
        };
        c.bitmap(w, h, xorig, yorig, xmove, ymove, data)
    })
}

#[no_mangle]
pub extern "C" fn glPixelZoom(xfactor: GLfloat, yfactor: GLfloat) {
    run_outside(|c| c.pixel_zoom(xfactor, yfactor))
}

#[no_mangle]
pub extern "C" fn glDrawBuffer(buf: GLenum) {
    run_outside(|c| c.draw_buffer(buf))
}

#[no_mangle]
pub extern "C" fn glReadBuffer(src: GLenum) {
    run_outside(|c| c.read_buffer(src))
}

// ---- the accumulation buffer, §4.2.4 ----

#[no_mangle]
pub extern "C" fn glAccum(op: GLenum, value: GLfloat) {
    run_outside(|c| c.accum(AccumOp::try_from(op)?, value))
}

#[no_mangle]
pub extern "C" fn glClearAccum(red: GLfloat, green: GLfloat, blue: GLfloat, alpha: GLfloat) {
    run_outside(|c| c.clear_accum(red, green, blue, alpha))
}
