//! gl* entry points of texture objects and parameters (GL 1.5 §3.8.4,
//! §3.8.12, §2.7): thin wrappers over the core.
#![allow(non_snake_case)]

use crate::boundary::{
    query_into, read_vec as read, run_now, run_outside, run_outside_now, run_ret, slice_mut,
};
use crate::types::*;
use sgl::gl::*;
use sgl::*;

/// # Safety
/// `textures` is NULL or has room for `n` names.
#[no_mangle]
pub unsafe extern "C" fn glGenTextures(n: GLsizei, textures: *mut GLuint) {
    run_now(|c| {
        let names = c.gen_textures(n)?;
        // SAFETY: caller contract.
        if let Some(out) = unsafe { slice_mut(textures, names.len()) } {
            out.copy_from_slice(&names);
        }
        Ok(())
    })
}

/// # Safety
/// `textures` is NULL or holds `n` names.
#[no_mangle]
pub unsafe extern "C" fn glDeleteTextures(n: GLsizei, textures: *const GLuint) {
    run_outside_now(|c| {
        if n < 0 {
            return Err(Error::InvalidValue);
        }
        // SAFETY: caller contract.
        match unsafe { read(textures, n as usize) } {
            Some(v) => c.delete_textures(&v),
            None => Ok(()),
        }
    })
}

#[no_mangle]
pub extern "C" fn glBindTexture(target: GLenum, texture: GLuint) {
    run_outside(|c| c.bind_texture(TexTarget::try_from(target)?, texture))
}

#[no_mangle]
pub extern "C" fn glIsTexture(texture: GLuint) -> GLboolean {
    run_ret(GL_FALSE as GLboolean, |c| {
        Ok(c.is_texture(texture)? as GLboolean)
    })
}

/// # Safety
/// `textures` and `priorities` are NULL or hold `n` values each.
#[no_mangle]
pub unsafe extern "C" fn glPrioritizeTextures(
    n: GLsizei,
    textures: *const GLuint,
    priorities: *const GLclampf,
) {
    run_outside(|c| {
        if n < 0 {
            return Err(Error::InvalidValue);
        }
        // SAFETY: caller contract.
        let (t, p) = unsafe { (read(textures, n as usize), read(priorities, n as usize)) };
        match (t, p) {
            (Some(t), Some(p)) => c.prioritize_textures(&t, &p),
            _ => Ok(()),
        }
    })
}

/// # Safety
/// `textures` holds `n` names and `residences` has room for `n` booleans
/// (either may be NULL: nothing is read or written).
#[no_mangle]
pub unsafe extern "C" fn glAreTexturesResident(
    n: GLsizei,
    textures: *const GLuint,
    residences: *mut GLboolean,
) -> GLboolean {
    run_ret(GL_FALSE as GLboolean, |c| {
        if c.in_begin_end() {
            return Err(Error::InvalidOperation);
        }
        if n < 0 {
            return Err(Error::InvalidValue);
        }
        // SAFETY: caller contract.
        let names = unsafe { read(textures, n as usize) }.unwrap_or_default();
        // All resident: GL_TRUE, and `residences` is left alone (as the
        // reference page allows).
        let _ = residences;
        Ok(c.are_textures_resident(&names)? as GLboolean)
    })
}

fn tex_param(target: GLenum, pname: GLenum, v: &[f32]) {
    run_outside(|c| {
        let t = TexTarget::try_from(target)?;
        if pname == GL_TEXTURE_BORDER_COLOR && v.len() < 4 {
            return Err(Error::InvalidEnum);
        }
        c.tex_parameter(t, pname, v)
    })
}

#[no_mangle]
pub extern "C" fn glTexParameterf(target: GLenum, pname: GLenum, param: GLfloat) {
    tex_param(target, pname, &[param])
}

#[no_mangle]
pub extern "C" fn glTexParameteri(target: GLenum, pname: GLenum, param: GLint) {
    tex_param(target, pname, &[param as f32])
}

fn param_count(pname: GLenum) -> usize {
    if pname == GL_TEXTURE_BORDER_COLOR {
        4
    } else {
        1
    }
}

/// # Safety
/// `params` is NULL or holds the values of `pname`.
#[no_mangle]
pub unsafe extern "C" fn glTexParameterfv(target: GLenum, pname: GLenum, params: *const GLfloat) {
    // SAFETY: caller contract.
    if let Some(v) = unsafe { read(params, param_count(pname)) } {
        tex_param(target, pname, &v)
    }
}

/// # Safety
/// `params` is NULL or holds the values of `pname`.
#[no_mangle]
pub unsafe extern "C" fn glTexParameteriv(target: GLenum, pname: GLenum, params: *const GLint) {
    // SAFETY: caller contract.
    if let Some(v) = unsafe { read(params, param_count(pname)) } {
        // Table 2.9 for the integer border colour; the rest directly.
        let f: Vec<f32> = if pname == GL_TEXTURE_BORDER_COLOR {
            v.iter().map(|&x| convert::int(x)).collect()
        } else {
            v.iter().map(|&x| x as f32).collect()
        };
        tex_param(target, pname, &f)
    }
}

/// A query whose values carry their conversion kind, each written with
/// `conv`.
///
/// # Safety
/// `out` is NULL or has room for every value.
unsafe fn query_kind_into<T>(
    out: *mut T,
    q: impl FnOnce(&mut Context) -> Result<(GetKind, Vec<f64>), Error>,
    conv: impl Fn(GetKind, f64) -> T,
) {
    let q = |c: &mut Context| {
        let (k, v) = q(c)?;
        Ok(v.into_iter().map(|x| (k, x)).collect())
    };
    // SAFETY: forwarded caller contract.
    unsafe { query_into(out, q, |(k, x)| conv(k, x)) }
}

/// A glGetTexParameter query, each value converted by `conv`.
///
/// # Safety
/// `out` is NULL or has room for every value.
unsafe fn get_param<T>(
    target: GLenum,
    pname: GLenum,
    out: *mut T,
    conv: impl Fn(GetKind, f64) -> T,
) {
    let q = |c: &mut Context| c.get_tex_parameter(TexTarget::try_from(target)?, pname);
    // SAFETY: forwarded caller contract.
    unsafe { query_kind_into(out, q, conv) }
}

/// # Safety
/// `params` is NULL or has room for the values of `pname`.
#[no_mangle]
pub unsafe extern "C" fn glGetTexParameterfv(target: GLenum, pname: GLenum, params: *mut GLfloat) {
    // SAFETY: forwarded caller contract.
    unsafe { get_param(target, pname, params, |_, x| x as f32) }
}

/// # Safety
/// `params` is NULL or has room for the values of `pname`.
#[no_mangle]
pub unsafe extern "C" fn glGetTexParameteriv(target: GLenum, pname: GLenum, params: *mut GLint) {
    // SAFETY: forwarded caller contract.
    unsafe {
        get_param(target, pname, params, |k, x| {
            convert::to_int(x, k == GetKind::Normalized)
        })
    }
}

#[no_mangle]
pub extern "C" fn glActiveTexture(texture: GLenum) {
    run_outside(|c| c.active_texture(texture))
}

#[no_mangle]
pub extern "C" fn glClientActiveTexture(texture: GLenum) {
    run_now(|c| c.client_active_texture(texture))
}

// ---- glTexEnv, glTexGen ----

fn env_count(pname: GLenum) -> usize {
    if pname == GL_TEXTURE_ENV_COLOR {
        4
    } else {
        1
    }
}

fn tex_env(target: GLenum, pname: GLenum, v: &[f32]) {
    run_outside(|c| {
        if v.len() < env_count(pname) {
            return Err(Error::InvalidEnum);
        }
        c.tex_env(target, pname, v)
    })
}

#[no_mangle]
pub extern "C" fn glTexEnvf(target: GLenum, pname: GLenum, param: GLfloat) {
    tex_env(target, pname, &[param])
}

#[no_mangle]
pub extern "C" fn glTexEnvi(target: GLenum, pname: GLenum, param: GLint) {
    tex_env(target, pname, &[param as f32])
}

/// # Safety
/// `params` is NULL or holds the values of `pname`.
#[no_mangle]
pub unsafe extern "C" fn glTexEnvfv(target: GLenum, pname: GLenum, params: *const GLfloat) {
    // SAFETY: caller contract.
    if let Some(v) = unsafe { read(params, env_count(pname)) } {
        tex_env(target, pname, &v)
    }
}

/// # Safety
/// `params` is NULL or holds the values of `pname`.
#[no_mangle]
pub unsafe extern "C" fn glTexEnviv(target: GLenum, pname: GLenum, params: *const GLint) {
    // SAFETY: caller contract.
    if let Some(v) = unsafe { read(params, env_count(pname)) } {
        let f: Vec<f32> = if pname == GL_TEXTURE_ENV_COLOR {
            v.iter().map(|&x| convert::int(x)).collect()
        } else {
            v.iter().map(|&x| x as f32).collect()
        };
        tex_env(target, pname, &f)
    }
}

/// A glGetTexEnv query, each value converted by `conv`.
///
/// # Safety
/// `out` is NULL or has room for every value.
unsafe fn get_env<T>(target: GLenum, pname: GLenum, out: *mut T, conv: impl Fn(GetKind, f64) -> T) {
    // SAFETY: forwarded caller contract.
    unsafe { query_kind_into(out, |c| c.get_tex_env(target, pname), conv) }
}

/// # Safety
/// `params` is NULL or has room for the values of `pname`.
#[no_mangle]
pub unsafe extern "C" fn glGetTexEnvfv(target: GLenum, pname: GLenum, params: *mut GLfloat) {
    // SAFETY: forwarded caller contract.
    unsafe { get_env(target, pname, params, |_, x| x as f32) }
}

/// # Safety
/// `params` is NULL or has room for the values of `pname`.
#[no_mangle]
pub unsafe extern "C" fn glGetTexEnviv(target: GLenum, pname: GLenum, params: *mut GLint) {
    // SAFETY: forwarded caller contract.
    unsafe {
        get_env(target, pname, params, |k, x| {
            convert::to_int(x, k == GetKind::Normalized)
        })
    }
}

fn gen_count(pname: GLenum) -> usize {
    if pname == GL_OBJECT_PLANE || pname == GL_EYE_PLANE {
        4
    } else {
        1
    }
}

fn tex_gen(coord: GLenum, pname: GLenum, v: &[f64]) {
    run_outside(|c| {
        if v.len() < gen_count(pname) {
            return Err(Error::InvalidEnum);
        }
        c.tex_gen(coord, pname, v)
    })
}

#[no_mangle]
pub extern "C" fn glTexGeni(coord: GLenum, pname: GLenum, param: GLint) {
    tex_gen(coord, pname, &[param as f64])
}

#[no_mangle]
pub extern "C" fn glTexGenf(coord: GLenum, pname: GLenum, param: GLfloat) {
    tex_gen(coord, pname, &[param as f64])
}

#[no_mangle]
pub extern "C" fn glTexGend(coord: GLenum, pname: GLenum, param: GLdouble) {
    tex_gen(coord, pname, &[param])
}

/// # Safety
/// `params` is NULL or holds the values of `pname`.
#[no_mangle]
pub unsafe extern "C" fn glTexGeniv(coord: GLenum, pname: GLenum, params: *const GLint) {
    // SAFETY: caller contract.
    if let Some(v) = unsafe { read(params, gen_count(pname)) } {
        tex_gen(
            coord,
            pname,
            &v.iter().map(|&x| x as f64).collect::<Vec<_>>(),
        )
    }
}

/// # Safety
/// `params` is NULL or holds the values of `pname`.
#[no_mangle]
pub unsafe extern "C" fn glTexGenfv(coord: GLenum, pname: GLenum, params: *const GLfloat) {
    // SAFETY: caller contract.
    if let Some(v) = unsafe { read(params, gen_count(pname)) } {
        tex_gen(
            coord,
            pname,
            &v.iter().map(|&x| x as f64).collect::<Vec<_>>(),
        )
    }
}

/// # Safety
/// `params` is NULL or holds the values of `pname`.
#[no_mangle]
pub unsafe extern "C" fn glTexGendv(coord: GLenum, pname: GLenum, params: *const GLdouble) {
    // SAFETY: caller contract.
    if let Some(v) = unsafe { read(params, gen_count(pname)) } {
        tex_gen(coord, pname, &v)
    }
}

/// A glGetTexGen query, each value converted by `conv`.
///
/// # Safety
/// `out` is NULL or has room for every value.
unsafe fn get_gen<T>(coord: GLenum, pname: GLenum, out: *mut T, conv: impl Fn(f64) -> T) {
    // SAFETY: forwarded caller contract.
    unsafe { query_into(out, |c| c.get_tex_gen(coord, pname), conv) }
}

/// # Safety
/// `params` is NULL or has room for the values of `pname`.
#[no_mangle]
pub unsafe extern "C" fn glGetTexGeniv(coord: GLenum, pname: GLenum, params: *mut GLint) {
    // SAFETY: forwarded caller contract.
    unsafe { get_gen(coord, pname, params, |x| convert::to_int(x, false)) }
}

/// # Safety
/// `params` is NULL or has room for the values of `pname`.
#[no_mangle]
pub unsafe extern "C" fn glGetTexGenfv(coord: GLenum, pname: GLenum, params: *mut GLfloat) {
    // SAFETY: forwarded caller contract.
    unsafe { get_gen(coord, pname, params, |x| x as f32) }
}

/// # Safety
/// `params` is NULL or has room for the values of `pname`.
#[no_mangle]
pub unsafe extern "C" fn glGetTexGendv(coord: GLenum, pname: GLenum, params: *mut GLdouble) {
    // SAFETY: forwarded caller contract.
    unsafe { get_gen(coord, pname, params, |x| x) }
}
