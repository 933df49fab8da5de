//! gl* entry points of polygon rasterization (GL 1.5 §3.5) and user clip
//! planes (§2.12): glPolygonMode, glEdgeFlag[v], glPolygonStipple,
//! glGetPolygonStipple, glClipPlane, glGetClipPlane.
#![allow(non_snake_case)]

use crate::boundary::{read_vec, run_outside, run_outside_now, slice_mut, with_ctx};
use crate::types::*;
use sgl::*;

#[no_mangle]
pub extern "C" fn glPolygonMode(face: GLenum, mode: GLenum) {
    run_outside(|c| c.polygon_mode(Face::try_from(face)?, PolygonMode::try_from(mode)?))
}

/// glEdgeFlag: legal between glBegin and glEnd (§2.6.3).
#[no_mangle]
pub extern "C" fn glEdgeFlag(flag: GLboolean) {
    with_ctx((), |c| c.edge_flag(flag != 0))
}

/// # Safety
/// `flag` is NULL (ignored) or points to one GLboolean.
#[no_mangle]
pub unsafe extern "C" fn glEdgeFlagv(flag: *const GLboolean) {
    // SAFETY: the caller passes one value or NULL.
    if let Some(f) = unsafe { read_vec(flag, 1) } {
        with_ctx((), |c| c.edge_flag(f[0] != 0))
    }
}

/// # Safety
/// `mask` is NULL (ignored, as in Mesa) or holds the 32×32 bitmap the
/// unpack parameters describe.
#[no_mangle]
pub unsafe extern "C" fn glPolygonStipple(mask: *const GLubyte) {
    run_outside(|c| {
        let n = c.polygon_stipple_bytes(false);
        // SAFETY: the caller passes the n bytes the unpack parameters span.
        match unsafe { read_vec(mask, n) } {
            Some(p) => c.polygon_stipple(&p),
            None => Ok(()),
        }
    })
}

/// # Safety
/// `mask` is NULL (ignored) or has room for the bitmap the pack
/// parameters describe.
#[no_mangle]
pub unsafe extern "C" fn glGetPolygonStipple(mask: *mut GLubyte) {
    run_outside_now(|c| {
        let n = c.polygon_stipple_bytes(true);
        // SAFETY: the caller provides room for n bytes.
        match unsafe { slice_mut(mask, n) } {
            Some(out) => c.get_polygon_stipple(out),
            None => Ok(()),
        }
    })
}

/// # Safety
/// `equation` is NULL (ignored) or points to 4 GLdoubles.
#[no_mangle]
pub unsafe extern "C" fn glClipPlane(plane: GLenum, equation: *const GLdouble) {
    run_outside(|c| {
        // SAFETY: the caller passes 4 values or NULL.
        match unsafe { read_vec(equation, 4) } {
            Some(e) => c.clip_plane(plane, [e[0], e[1], e[2], e[3]]),
            // The plane is still checked.
            None => c.get_clip_plane(plane).map(|_| ()),
        }
    })
}

/// # Safety
/// `equation` is NULL (ignored) or has room for 4 GLdoubles.
#[no_mangle]
pub unsafe extern "C" fn glGetClipPlane(plane: GLenum, equation: *mut GLdouble) {
    run_outside_now(|c| {
        let e = c.get_clip_plane(plane)?;
        // SAFETY: the caller provides room for 4 values.
        if let Some(out) = unsafe { slice_mut(equation, 4) } {
            out.copy_from_slice(&e);
        }
        Ok(())
    })
}
