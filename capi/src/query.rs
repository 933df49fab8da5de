//! gl* entry points of occlusion queries (GL 1.5 §4.1.7, §6.1.12).
#![allow(non_snake_case)]

use crate::boundary::{query_into, read_vec, run_outside, run_outside_now, run_ret, slice_mut};
use crate::types::*;
use sgl::*;

/// # Safety
/// `ids` is NULL or has room for `n` names.
#[no_mangle]
pub unsafe extern "C" fn glGenQueries(n: GLsizei, ids: *mut GLuint) {
    run_outside_now(|c| {
        if n < 0 {
            return Err(Error::InvalidValue);
        }
        if ids.is_null() {
            return Ok(());
        }
        let names = c.gen_queries(n as usize)?;
        // SAFETY: non-NULL, and the caller promises room for n names.
        if let Some(out) = unsafe { slice_mut(ids, names.len()) } {
            out.copy_from_slice(&names);
        }
        Ok(())
    })
}

/// # Safety
/// `ids` is NULL or holds `n` names.
#[no_mangle]
pub unsafe extern "C" fn glDeleteQueries(n: GLsizei, ids: *const GLuint) {
    run_outside_now(|c| {
        if n < 0 {
            return Err(Error::InvalidValue);
        }
        // SAFETY: caller contract.
        match unsafe { read_vec(ids, n as usize) } {
            Some(v) => c.delete_queries(&v),
            None => Ok(()),
        }
    })
}

#[no_mangle]
pub extern "C" fn glIsQuery(id: GLuint) -> GLboolean {
    run_ret(0, |c| Ok(c.is_query(id)? as GLboolean))
}

#[no_mangle]
pub extern "C" fn glBeginQuery(target: GLenum, id: GLuint) {
    run_outside(|c| c.begin_query(QueryTarget::try_from(target)?, id))
}

#[no_mangle]
pub extern "C" fn glEndQuery(target: GLenum) {
    run_outside(|c| c.end_query(QueryTarget::try_from(target)?))
}

/// # Safety
/// `params` is NULL or has room for one value.
#[no_mangle]
pub unsafe extern "C" fn glGetQueryiv(target: GLenum, pname: GLenum, params: *mut GLint) {
    // SAFETY: forwarded caller contract.
    unsafe {
        query_into(
            params,
            |c| {
                let (t, p) = (QueryTarget::try_from(target)?, QueryParam::try_from(pname)?);
                Ok(vec![c.get_query(t, p)?])
            },
            |x| x,
        )
    }
}

/// # Safety
/// `params` is NULL or has room for one value.
unsafe fn get_object<T>(id: GLuint, pname: GLenum, params: *mut T, conv: impl Fn(u64) -> T) {
    // SAFETY: forwarded caller contract.
    unsafe {
        query_into(
            params,
            |c| Ok(vec![c.get_query_object_enum(id, pname)?]),
            conv,
        )
    }
}

/// A count above GL_INT's range reads as its largest value (as in Mesa).
///
/// # Safety
/// `params` is NULL or has room for one value.
#[no_mangle]
pub unsafe extern "C" fn glGetQueryObjectiv(id: GLuint, pname: GLenum, params: *mut GLint) {
    // SAFETY: forwarded caller contract.
    unsafe { get_object(id, pname, params, |x| x.min(i32::MAX as u64) as GLint) }
}

/// # Safety
/// `params` is NULL or has room for one value.
#[no_mangle]
pub unsafe extern "C" fn glGetQueryObjectuiv(id: GLuint, pname: GLenum, params: *mut GLuint) {
    // SAFETY: forwarded caller contract.
    unsafe { get_object(id, pname, params, |x| x.min(u32::MAX as u64) as GLuint) }
}
