//! glLineWidth, glLineStipple and every glPointParameter variant.

use crate::boundary::{read_vec as read, run_outside};
use crate::types::*;
use sgl::PointParam;

#[no_mangle]
pub extern "C" fn glLineWidth(width: GLfloat) {
    run_outside(|c| c.line_width(width))
}

#[no_mangle]
pub extern "C" fn glLineStipple(factor: GLint, pattern: GLushort) {
    run_outside(|c| c.line_stipple(factor, pattern))
}

#[no_mangle]
pub extern "C" fn glPointParameterf(pname: GLenum, param: GLfloat) {
    run_outside(|c| c.point_parameter(PointParam::try_from(pname)?, param))
}

#[no_mangle]
pub extern "C" fn glPointParameteri(pname: GLenum, param: GLint) {
    run_outside(|c| c.point_parameter(PointParam::try_from(pname)?, param as f32))
}

/// # Safety
/// `params` is NULL or holds the values `pname` takes (3 for
/// GL_POINT_DISTANCE_ATTENUATION, else 1).
#[no_mangle]
pub unsafe extern "C" fn glPointParameterfv(pname: GLenum, params: *const GLfloat) {
    run_outside(|c| {
        let p = PointParam::try_from(pname)?;
        // SAFETY: caller contract.
        match unsafe { read(params, p.count()) } {
            Some(v) => c.point_parameter_v(p, &v),
            None => Ok(()),
        }
    })
}

/// # Safety
/// As [`glPointParameterfv`].
#[no_mangle]
pub unsafe extern "C" fn glPointParameteriv(pname: GLenum, params: *const GLint) {
    run_outside(|c| {
        let p = PointParam::try_from(pname)?;
        // SAFETY: caller contract.
        match unsafe { read(params, p.count()) } {
            Some(v) => {
                let f: Vec<f32> = v.iter().map(|&i| i as f32).collect();
                c.point_parameter_v(p, &f)
            }
            None => Ok(()),
        }
    })
}
