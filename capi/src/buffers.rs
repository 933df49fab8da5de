//! Buffer object entry points (GL 1.5 §2.9): thin decoders over the
//! core's buffer commands. None is compiled into display lists (§5.4):
//! each executes, and raises its errors, immediately.
#![allow(non_snake_case)]

use crate::boundary::{read_vec, run_now, run_outside_now, run_ret, slice_mut};
use crate::types::*;
use sgl::gl::*;
use sgl::*;

/// # Safety
/// `buffers` is NULL or has room for `n` names.
#[no_mangle]
pub unsafe extern "C" fn glGenBuffers(n: GLsizei, buffers: *mut GLuint) {
    run_now(|c| {
        let names = c.gen_buffers(n)?;
        // SAFETY: caller contract.
        if let Some(out) = unsafe { slice_mut(buffers, names.len()) } {
            out.copy_from_slice(&names);
        }
        Ok(())
    })
}

/// # Safety
/// `buffers` is NULL or holds `n` names.
#[no_mangle]
pub unsafe extern "C" fn glDeleteBuffers(n: GLsizei, buffers: *const GLuint) {
    run_outside_now(|c| {
        if n < 0 {
            return Err(Error::InvalidValue);
        }
        // SAFETY: caller contract.
        match unsafe { read_vec(buffers, n as usize) } {
            Some(v) => c.delete_buffers(&v),
            None => Ok(()),
        }
    })
}

#[no_mangle]
pub extern "C" fn glBindBuffer(target: GLenum, buffer: GLuint) {
    run_outside_now(|c| c.bind_buffer(BufferTarget::try_from(target)?, buffer))
}

#[no_mangle]
pub extern "C" fn glIsBuffer(buffer: GLuint) -> GLboolean {
    run_ret(GL_FALSE as GLboolean, |c| {
        Ok(c.is_buffer(buffer)? as GLboolean)
    })
}

/// # Safety
/// `data` is NULL or holds `size` bytes.
#[no_mangle]
pub unsafe extern "C" fn glBufferData(
    target: GLenum,
    size: GLsizeiptr,
    data: *const GLvoid,
    usage: GLenum,
) {
    run_outside_now(|c| {
        let target = BufferTarget::try_from(target)?;
        // Mesa's order: the bound buffer, the size, then the usage.
        c.require_bound_buffer(target)?;
        if size < 0 {
            return Err(Error::InvalidValue);
        }
        let usage = BufferUsage::try_from(usage)?;
        // SAFETY: caller contract (size is non-negative).
        let bytes = unsafe { read_vec(data as *const u8, size as usize) };
        c.buffer_data(target, size, bytes.as_deref(), usage)
    })
}

/// # Safety
/// `data` is NULL or holds `size` bytes.
#[no_mangle]
pub unsafe extern "C" fn glBufferSubData(
    target: GLenum,
    offset: GLintptr,
    size: GLsizeiptr,
    data: *const GLvoid,
) {
    run_outside_now(|c| {
        let target = BufferTarget::try_from(target)?;
        c.require_bound_buffer(target)?;
        if offset < 0 || size < 0 {
            return Err(Error::InvalidValue);
        }
        // SAFETY: caller contract (size is non-negative).
        match unsafe { read_vec(data as *const u8, size as usize) } {
            Some(v) => c.buffer_sub_data(target, offset, &v),
            None => Ok(()),
        }
    })
}

/// # Safety
/// `data` is NULL or has room for `size` bytes.
#[no_mangle]
pub unsafe extern "C" fn glGetBufferSubData(
    target: GLenum,
    offset: GLintptr,
    size: GLsizeiptr,
    data: *mut GLvoid,
) {
    run_outside_now(|c| {
        let target = BufferTarget::try_from(target)?;
        c.require_bound_buffer(target)?;
        let v = c.get_buffer_sub_data(target, offset, size)?;
        // SAFETY: caller contract.
        if let Some(out) = unsafe { slice_mut(data as *mut u8, v.len()) } {
            out.copy_from_slice(&v);
        }
        Ok(())
    })
}

#[no_mangle]
pub extern "C" fn glMapBuffer(target: GLenum, access: GLenum) -> *mut GLvoid {
    run_ret(std::ptr::null_mut(), |c| {
        if c.in_begin_end() {
            return Err(Error::InvalidOperation);
        }
        let target = BufferTarget::try_from(target)?;
        let access = BufferAccess::try_from(access)?;
        Ok(c.map_buffer(target, access)? as *mut GLvoid)
    })
}

#[no_mangle]
pub extern "C" fn glUnmapBuffer(target: GLenum) -> GLboolean {
    run_ret(GL_FALSE as GLboolean, |c| {
        if c.in_begin_end() {
            return Err(Error::InvalidOperation);
        }
        Ok(c.unmap_buffer(BufferTarget::try_from(target)?)? as GLboolean)
    })
}

/// # Safety
/// `params` is NULL or has room for one value.
#[no_mangle]
pub unsafe extern "C" fn glGetBufferParameteriv(target: GLenum, pname: GLenum, params: *mut GLint) {
    run_outside_now(|c| {
        let target = BufferTarget::try_from(target)?;
        c.require_bound_buffer(target)?;
        let v = c.get_buffer_parameter(target, BufferParam::try_from(pname)?)?;
        // SAFETY: caller contract.
        if let Some(out) = unsafe { slice_mut(params, 1) } {
            out[0] = v;
        }
        Ok(())
    })
}

/// # Safety
/// `params` is NULL or has room for one pointer.
#[no_mangle]
pub unsafe extern "C" fn glGetBufferPointerv(
    target: GLenum,
    pname: GLenum,
    params: *mut *mut GLvoid,
) {
    run_outside_now(|c| {
        let target = BufferTarget::try_from(target)?;
        let p = c.get_buffer_pointer(target, pname)?;
        if !params.is_null() {
            // SAFETY: caller contract; the write needs no alignment.
            unsafe { params.write_unaligned(p as *mut GLvoid) };
        }
        Ok(())
    })
}
