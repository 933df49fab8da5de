//! gl* entry points of lighting (GL 1.5 §2.14): glLight, glLightModel,
//! glMaterial, glColorMaterial and their queries. Integer colours map to
//! [-1, 1] as the reference pages say (GL 1.5 table 2.9); other integer
//! parameters convert directly.
#![allow(non_snake_case)]

use crate::boundary::{query_into, read_vec as read, run, run_outside};
use crate::types::*;
use sgl::convert;
use sgl::*;

/// Integer parameters: colours through table 2.9, the rest directly.
fn ints(v: &[GLint], color: bool) -> Vec<f32> {
    v.iter()
        .map(|&x| if color { convert::int(x) } else { x as f32 })
        .collect()
}

// ---- glLight ----

fn light_scalar(light: GLenum, pname: GLenum, v: f32) {
    run_outside(|c| {
        let (l, p) = (Light::try_from(light)?, LightParam::try_from(pname)?);
        if p.count() != 1 {
            return Err(Error::InvalidEnum);
        }
        c.light(l, p, &[v])
    })
}

#[no_mangle]
pub extern "C" fn glLightf(light: GLenum, pname: GLenum, param: GLfloat) {
    light_scalar(light, pname, param)
}

#[no_mangle]
pub extern "C" fn glLighti(light: GLenum, pname: GLenum, param: GLint) {
    light_scalar(light, pname, param as f32)
}

/// # Safety
/// `params` is NULL or holds the values `pname` takes.
#[no_mangle]
pub unsafe extern "C" fn glLightfv(light: GLenum, pname: GLenum, params: *const GLfloat) {
    run_outside(|c| {
        let (l, p) = (Light::try_from(light)?, LightParam::try_from(pname)?);
        // SAFETY: caller contract.
        match unsafe { read(params, p.count()) } {
            Some(v) => c.light(l, p, &v),
            None => Ok(()),
        }
    })
}

/// # Safety
/// `params` is NULL or holds the values `pname` takes.
#[no_mangle]
pub unsafe extern "C" fn glLightiv(light: GLenum, pname: GLenum, params: *const GLint) {
    run_outside(|c| {
        let (l, p) = (Light::try_from(light)?, LightParam::try_from(pname)?);
        // SAFETY: caller contract.
        match unsafe { read(params, p.count()) } {
            Some(v) => c.light(l, p, &ints(&v, p.is_color())),
            None => Ok(()),
        }
    })
}

/// # Safety
/// `params` is NULL or has room for the values of `pname`.
#[no_mangle]
pub unsafe extern "C" fn glGetLightfv(light: GLenum, pname: GLenum, params: *mut GLfloat) {
    let q = |c: &mut Context| c.get_light(Light::try_from(light)?, LightParam::try_from(pname)?);
    // SAFETY: forwarded caller contract.
    unsafe { query_into(params, q, |x| x) }
}

/// # Safety
/// `params` is NULL or has room for the values of `pname`.
#[no_mangle]
pub unsafe extern "C" fn glGetLightiv(light: GLenum, pname: GLenum, params: *mut GLint) {
    let color = LightParam::try_from(pname).is_ok_and(|p| p.is_color());
    let q = |c: &mut Context| c.get_light(Light::try_from(light)?, LightParam::try_from(pname)?);
    // SAFETY: forwarded caller contract.
    unsafe { query_into(params, q, |x| convert::to_int(x as f64, color)) }
}

// ---- glLightModel ----

fn model_count(p: LightModelParam) -> usize {
    if p == LightModelParam::Ambient {
        4
    } else {
        1
    }
}

fn light_model_scalar(pname: GLenum, v: f32) {
    run_outside(|c| {
        let p = LightModelParam::try_from(pname)?;
        if model_count(p) != 1 {
            return Err(Error::InvalidEnum);
        }
        c.light_model(p, &[v])
    })
}

#[no_mangle]
pub extern "C" fn glLightModelf(pname: GLenum, param: GLfloat) {
    light_model_scalar(pname, param)
}

#[no_mangle]
pub extern "C" fn glLightModeli(pname: GLenum, param: GLint) {
    light_model_scalar(pname, param as f32)
}

/// # Safety
/// `params` is NULL or holds the values `pname` takes.
#[no_mangle]
pub unsafe extern "C" fn glLightModelfv(pname: GLenum, params: *const GLfloat) {
    run_outside(|c| {
        let p = LightModelParam::try_from(pname)?;
        // SAFETY: caller contract.
        match unsafe { read(params, model_count(p)) } {
            Some(v) => c.light_model(p, &v),
            None => Ok(()),
        }
    })
}

/// # Safety
/// `params` is NULL or holds the values `pname` takes.
#[no_mangle]
pub unsafe extern "C" fn glLightModeliv(pname: GLenum, params: *const GLint) {
    run_outside(|c| {
        let p = LightModelParam::try_from(pname)?;
        // SAFETY: caller contract.
        match unsafe { read(params, model_count(p)) } {
            Some(v) => c.light_model(p, &ints(&v, p == LightModelParam::Ambient)),
            None => Ok(()),
        }
    })
}

// ---- glMaterial (legal between glBegin and glEnd) ----

fn material_scalar(face: GLenum, pname: GLenum, v: f32) {
    run(|c| {
        let (f, p) = (Face::try_from(face)?, MaterialParam::try_from(pname)?);
        if p != MaterialParam::Shininess {
            return Err(Error::InvalidEnum);
        }
        c.material(f, p, &[v])
    })
}

#[no_mangle]
pub extern "C" fn glMaterialf(face: GLenum, pname: GLenum, param: GLfloat) {
    material_scalar(face, pname, param)
}

#[no_mangle]
pub extern "C" fn glMateriali(face: GLenum, pname: GLenum, param: GLint) {
    material_scalar(face, pname, param as f32)
}

/// # Safety
/// `params` is NULL or holds the values `pname` takes.
#[no_mangle]
pub unsafe extern "C" fn glMaterialfv(face: GLenum, pname: GLenum, params: *const GLfloat) {
    run(|c| {
        let (f, p) = (Face::try_from(face)?, MaterialParam::try_from(pname)?);
        // SAFETY: caller contract.
        match unsafe { read(params, p.count()) } {
            Some(v) => c.material(f, p, &v),
            None => Ok(()),
        }
    })
}

/// # Safety
/// `params` is NULL or holds the values `pname` takes.
#[no_mangle]
pub unsafe extern "C" fn glMaterialiv(face: GLenum, pname: GLenum, params: *const GLint) {
    run(|c| {
        let (f, p) = (Face::try_from(face)?, MaterialParam::try_from(pname)?);
        // SAFETY: caller contract.
        match unsafe { read(params, p.count()) } {
            Some(v) => c.material(f, p, &ints(&v, p.is_color())),
            None => Ok(()),
        }
    })
}

/// # Safety
/// `params` is NULL or has room for the values of `pname`.
#[no_mangle]
pub unsafe extern "C" fn glGetMaterialfv(face: GLenum, pname: GLenum, params: *mut GLfloat) {
    let q =
        |c: &mut Context| c.get_material(Face::try_from(face)?, MaterialParam::try_from(pname)?);
    // SAFETY: forwarded caller contract.
    unsafe { query_into(params, q, |x| x) }
}

/// # Safety
/// `params` is NULL or has room for the values of `pname`.
#[no_mangle]
pub unsafe extern "C" fn glGetMaterialiv(face: GLenum, pname: GLenum, params: *mut GLint) {
    let color = MaterialParam::try_from(pname).is_ok_and(|p| p.is_color());
    let q =
        |c: &mut Context| c.get_material(Face::try_from(face)?, MaterialParam::try_from(pname)?);
    // SAFETY: forwarded caller contract.
    unsafe { query_into(params, q, |x| convert::to_int(x as f64, color)) }
}

#[no_mangle]
pub extern "C" fn glColorMaterial(face: GLenum, mode: GLenum) {
    run_outside(|c| c.color_material(Face::try_from(face)?, ColorMaterialMode::try_from(mode)?))
}
