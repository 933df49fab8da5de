//! gl* entry points of the state machine: begin/end, enables, matrices,
//! viewport, depth, colour, clear, queries, pixel store and readback.
//! Each is a one-liner: decode, call the core, record its error.
#![allow(non_snake_case)]

use std::ffi::c_char;

use crate::boundary::{run, run_now, run_outside, run_outside_now, run_ret, slice_mut, with_ctx};
use crate::types::*;
use sgl::gl::*;
use sgl::*;

#[inline]
fn b(v: GLboolean) -> bool {
    v != 0
}

// ---- begin/end, §2.6 ----

#[no_mangle]
pub extern "C" fn glBegin(mode: GLenum) {
    run_outside(|c| c.begin(Primitive::try_from(mode)?))
}

#[no_mangle]
pub extern "C" fn glEnd() {
    run(|c| c.end())
}

// ---- errors and strings, §2.5, §6.1.11 ----

#[no_mangle]
pub extern "C" fn glGetError() -> GLenum {
    with_ctx(GL_NO_ERROR, |c| {
        if c.in_begin_end() {
            c.record_error(Error::InvalidOperation);
            return GL_NO_ERROR;
        }
        c.get_error().map_or(GL_NO_ERROR, |e| e.code())
    })
}

#[no_mangle]
pub extern "C" fn glGetString(name: GLenum) -> *const GLubyte {
    run_ret(std::ptr::null(), |c| {
        if c.in_begin_end() {
            return Err(Error::InvalidOperation);
        }
        Ok(c.get_string(StringName::try_from(name)?)?.as_ptr() as *const c_char as *const GLubyte)
    })
}

// ---- enables, hints ----

#[no_mangle]
pub extern "C" fn glEnable(cap: GLenum) {
    run_outside(|c| c.enable(Cap::try_from(cap)?))
}

#[no_mangle]
pub extern "C" fn glDisable(cap: GLenum) {
    run_outside(|c| c.disable(Cap::try_from(cap)?))
}

#[no_mangle]
pub extern "C" fn glIsEnabled(cap: GLenum) -> GLboolean {
    run_ret(GL_FALSE as GLboolean, |c| {
        Ok(c.is_enabled_raw(cap)? as GLboolean)
    })
}

#[no_mangle]
pub extern "C" fn glHint(target: GLenum, mode: GLenum) {
    run_outside(|c| c.hint(HintTarget::try_from(target)?, HintMode::try_from(mode)?))
}

// ---- matrices, §2.11.2 ----

#[no_mangle]
pub extern "C" fn glMatrixMode(mode: GLenum) {
    run_outside(|c| c.matrix_mode(MatrixMode::try_from(mode)?))
}

#[no_mangle]
pub extern "C" fn glLoadIdentity() {
    run(|c| c.load_identity())
}

/// Reads a 4×4 matrix from C.
///
/// # Safety
/// `m` is NULL or points to 16 values.
unsafe fn mat<T: Copy>(m: *const T) -> Option<[T; 16]> {
    if m.is_null() {
        None
    } else {
        // SAFETY: caller's contract.
        Some(unsafe { std::ptr::read_unaligned(m as *const [T; 16]) })
    }
}

/// # Safety
/// `m` is NULL (ignored) or points to 16 values.
#[no_mangle]
pub unsafe extern "C" fn glLoadMatrixf(m: *const GLfloat) {
    // SAFETY: the C caller passes 16 values or NULL.
    if let Some(m) = unsafe { mat(m) } {
        run(|c| c.load_matrix(&m))
    }
}

/// # Safety
/// `m` is NULL (ignored) or points to 16 values.
#[no_mangle]
pub unsafe extern "C" fn glLoadMatrixd(m: *const GLdouble) {
    // SAFETY: the C caller passes 16 values or NULL.
    if let Some(m) = unsafe { mat(m) } {
        run(|c| c.load_matrix_d(&m))
    }
}

/// # Safety
/// `m` is NULL (ignored) or points to 16 values.
#[no_mangle]
pub unsafe extern "C" fn glMultMatrixf(m: *const GLfloat) {
    // SAFETY: the C caller passes 16 values or NULL.
    if let Some(m) = unsafe { mat(m) } {
        run(|c| c.mult_matrix(&m))
    }
}

/// # Safety
/// `m` is NULL (ignored) or points to 16 values.
#[no_mangle]
pub unsafe extern "C" fn glMultMatrixd(m: *const GLdouble) {
    // SAFETY: the C caller passes 16 values or NULL.
    if let Some(m) = unsafe { mat(m) } {
        run(|c| c.mult_matrix_d(&m))
    }
}

/// # Safety
/// `m` is NULL (ignored) or points to 16 values.
#[no_mangle]
pub unsafe extern "C" fn glLoadTransposeMatrixf(m: *const GLfloat) {
    // SAFETY: the C caller passes 16 values or NULL.
    if let Some(m) = unsafe { mat(m) } {
        run(|c| c.load_transpose_matrix(&m))
    }
}

/// # Safety
/// `m` is NULL (ignored) or points to 16 values.
#[no_mangle]
pub unsafe extern "C" fn glLoadTransposeMatrixd(m: *const GLdouble) {
    // SAFETY: the C caller passes 16 values or NULL.
    if let Some(m) = unsafe { mat(m) } {
        run(|c| c.load_transpose_matrix_d(&m))
    }
}

/// # Safety
/// `m` is NULL (ignored) or points to 16 values.
#[no_mangle]
pub unsafe extern "C" fn glMultTransposeMatrixf(m: *const GLfloat) {
    // SAFETY: the C caller passes 16 values or NULL.
    if let Some(m) = unsafe { mat(m) } {
        run(|c| c.mult_transpose_matrix(&m))
    }
}

/// # Safety
/// `m` is NULL (ignored) or points to 16 values.
#[no_mangle]
pub unsafe extern "C" fn glMultTransposeMatrixd(m: *const GLdouble) {
    // SAFETY: the C caller passes 16 values or NULL.
    if let Some(m) = unsafe { mat(m) } {
        run(|c| c.mult_transpose_matrix_d(&m))
    }
}

#[no_mangle]
pub extern "C" fn glPushMatrix() {
    run(|c| c.push_matrix())
}

#[no_mangle]
pub extern "C" fn glPopMatrix() {
    run(|c| c.pop_matrix())
}

#[no_mangle]
pub extern "C" fn glTranslatef(x: GLfloat, y: GLfloat, z: GLfloat) {
    run(|c| c.translate(x, y, z))
}

#[no_mangle]
pub extern "C" fn glTranslated(x: GLdouble, y: GLdouble, z: GLdouble) {
    run(|c| c.translate(x as f32, y as f32, z as f32))
}

#[no_mangle]
pub extern "C" fn glRotatef(angle: GLfloat, x: GLfloat, y: GLfloat, z: GLfloat) {
    run(|c| c.rotate(angle, x, y, z))
}

#[no_mangle]
pub extern "C" fn glRotated(angle: GLdouble, x: GLdouble, y: GLdouble, z: GLdouble) {
    run(|c| c.rotate(angle as f32, x as f32, y as f32, z as f32))
}

#[no_mangle]
pub extern "C" fn glScalef(x: GLfloat, y: GLfloat, z: GLfloat) {
    run(|c| c.scale(x, y, z))
}

#[no_mangle]
pub extern "C" fn glScaled(x: GLdouble, y: GLdouble, z: GLdouble) {
    run(|c| c.scale(x as f32, y as f32, z as f32))
}

#[no_mangle]
pub extern "C" fn glFrustum(
    l: GLdouble,
    r: GLdouble,
    bt: GLdouble,
    t: GLdouble,
    n: GLdouble,
    f: GLdouble,
) {
    run(|c| c.frustum(l, r, bt, t, n, f))
}

#[no_mangle]
pub extern "C" fn glOrtho(
    l: GLdouble,
    r: GLdouble,
    bt: GLdouble,
    t: GLdouble,
    n: GLdouble,
    f: GLdouble,
) {
    run(|c| c.ortho(l, r, bt, t, n, f))
}

// ---- viewport, depth, colour buffer, rasterization state ----

#[no_mangle]
pub extern "C" fn glViewport(x: GLint, y: GLint, w: GLsizei, h: GLsizei) {
    run(|c| c.viewport(x, y, w, h))
}

#[no_mangle]
pub extern "C" fn glDepthRange(n: GLclampd, f: GLclampd) {
    run(|c| c.depth_range(n, f))
}

#[no_mangle]
pub extern "C" fn glDepthFunc(func: GLenum) {
    run_outside(|c| c.depth_func(CompareFunc::try_from(func)?))
}

#[no_mangle]
pub extern "C" fn glDepthMask(flag: GLboolean) {
    run(|c| c.depth_mask(b(flag)))
}

#[no_mangle]
pub extern "C" fn glColorMask(r: GLboolean, g: GLboolean, bl: GLboolean, a: GLboolean) {
    run(|c| c.color_mask(b(r), b(g), b(bl), b(a)))
}

#[no_mangle]
pub extern "C" fn glScissor(x: GLint, y: GLint, w: GLsizei, h: GLsizei) {
    run(|c| c.scissor(x, y, w, h))
}

#[no_mangle]
pub extern "C" fn glCullFace(mode: GLenum) {
    run_outside(|c| c.cull_face(Face::try_from(mode)?))
}

#[no_mangle]
pub extern "C" fn glFrontFace(mode: GLenum) {
    run_outside(|c| c.front_face(FrontFace::try_from(mode)?))
}

#[no_mangle]
pub extern "C" fn glShadeModel(mode: GLenum) {
    run_outside(|c| c.shade_model(ShadeModel::try_from(mode)?))
}

#[no_mangle]
pub extern "C" fn glBlendFunc(sfactor: GLenum, dfactor: GLenum) {
    run_outside(|c| {
        c.blend_func(
            BlendFactor::try_from(sfactor)?,
            BlendFactor::try_from(dfactor)?,
        )
    })
}

// ---- clear, §4.2.3 ----

#[no_mangle]
pub extern "C" fn glClear(mask: GLbitfield) {
    run(|c| c.clear(mask))
}

#[no_mangle]
pub extern "C" fn glClearColor(r: GLclampf, g: GLclampf, bl: GLclampf, a: GLclampf) {
    with_ctx((), |c| c.clear_color(r, g, bl, a))
}

#[no_mangle]
pub extern "C" fn glClearDepth(depth: GLclampd) {
    run(|c| c.clear_depth(depth))
}

#[no_mangle]
pub extern "C" fn glClearStencil(s: GLint) {
    run(|c| c.clear_stencil(s))
}

#[no_mangle]
pub extern "C" fn glClearIndex(cidx: GLfloat) {
    run(|c| c.clear_index(cidx))
}

#[no_mangle]
pub extern "C" fn glFlush() {
    run_now(|c| c.flush());
    crate::osmesa::publish_current();
}

#[no_mangle]
pub extern "C" fn glFinish() {
    run_now(|c| c.finish());
    crate::osmesa::publish_current();
}

// ---- queries, §6.1 ----

/// Writes the values of `pname` to `out` converted by `conv`.
///
/// # Safety
/// `out` is NULL or has room for every value of `pname`.
unsafe fn get_into<T>(
    pname: GLenum,
    out: *mut T,
    conv: impl Fn(&Context, u32) -> Result<Vec<T>, Error>,
) {
    run_now(|c| {
        let v = conv(c, pname)?;
        // SAFETY: the caller promises room for all values of pname.
        if let Some(o) = unsafe { slice_mut(out, v.len()) } {
            for (d, s) in o.iter_mut().zip(v) {
                *d = s;
            }
        }
        Ok(())
    })
}

/// # Safety
/// `data` is NULL or has room for every value of `pname`.
#[no_mangle]
pub unsafe extern "C" fn glGetBooleanv(pname: GLenum, data: *mut GLboolean) {
    // SAFETY: forwarded caller contract.
    unsafe {
        get_into(pname, data, |c, p| {
            Ok(c.get_booleans(p)?
                .into_iter()
                .map(|x| x as GLboolean)
                .collect())
        })
    }
}

/// # Safety
/// `data` is NULL or has room for every value of `pname`.
#[no_mangle]
pub unsafe extern "C" fn glGetIntegerv(pname: GLenum, data: *mut GLint) {
    // SAFETY: forwarded caller contract.
    unsafe { get_into(pname, data, |c, p| c.get_integers(p)) }
}

/// # Safety
/// `data` is NULL or has room for every value of `pname`.
#[no_mangle]
pub unsafe extern "C" fn glGetFloatv(pname: GLenum, data: *mut GLfloat) {
    // SAFETY: forwarded caller contract.
    unsafe { get_into(pname, data, |c, p| c.get_floats(p)) }
}

/// # Safety
/// `data` is NULL or has room for every value of `pname`.
#[no_mangle]
pub unsafe extern "C" fn glGetDoublev(pname: GLenum, data: *mut GLdouble) {
    // SAFETY: forwarded caller contract.
    unsafe { get_into(pname, data, |c, p| c.get_doubles(p)) }
}

// ---- pixels, §3.6.1, §4.3.2 ----

#[no_mangle]
pub extern "C" fn glPixelStorei(pname: GLenum, param: GLint) {
    run_now(|c| c.pixel_store(pname, param as f64))
}

#[no_mangle]
pub extern "C" fn glPixelStoref(pname: GLenum, param: GLfloat) {
    run_now(|c| c.pixel_store(pname, param as f64))
}

/// # Safety
/// `pixels` is NULL or holds the image the pack parameters describe.
#[no_mangle]
pub unsafe extern "C" fn glReadPixels(
    x: GLint,
    y: GLint,
    w: GLsizei,
    h: GLsizei,
    format: GLenum,
    ty: GLenum,
    pixels: *mut GLvoid,
) {
    run_outside_now(|c| {
        // Mesa's order: the size, then the format and type.
        if w < 0 || h < 0 {
            return Err(Error::InvalidValue);
        }
        let (f, t) = decode_format_type(format, ty)?;
        let n = c.read_pixels_size(w, h, f, t);
        // SAFETY: the C caller provides a buffer for this image.
        match unsafe { slice_mut(pixels as *mut u8, n) } {
            Some(out) => c.read_pixels(x, y, w, h, f, t, out),
            // NULL: still validate (an empty read reports every argument
            // error), then write nothing.
            None => c.read_pixels(x, y, w.min(0), h.min(0), f, t, &mut []),
        }
    })
}

// ---- pixel transfer and pixel maps, §3.6.3, §3.6.5 ----

#[no_mangle]
pub extern "C" fn glPixelTransferf(pname: GLenum, param: GLfloat) {
    run_outside(|c| c.pixel_transfer(pname, param))
}

#[no_mangle]
pub extern "C" fn glPixelTransferi(pname: GLenum, param: GLint) {
    run_outside(|c| c.pixel_transfer(pname, param as f32))
}

/// Reads `n` map entries, converted; GL_INVALID_VALUE for a negative size.
///
/// # Safety
/// `values` is NULL or holds `size` entries.
unsafe fn pixel_map<T: Copy>(
    map: GLenum,
    size: GLsizei,
    values: *const T,
    conv: impl Fn(T, bool) -> f32,
) {
    run_outside(|c| {
        // The size before the map (§3.6.3 gives no order; Mesa's).
        if !(1..=sgl::MAX_PIXEL_MAP as GLsizei).contains(&size) {
            return Err(Error::InvalidValue);
        }
        let i = sgl::pixel_map_index(map)?;
        if values.is_null() {
            return Ok(());
        }
        // SAFETY: caller contract: `size` readable entries.
        let v = unsafe { std::slice::from_raw_parts(values, size as usize) };
        let color = sgl::pixel_map_is_color(i);
        let f: Vec<f32> = v.iter().map(|&x| conv(x, color)).collect();
        c.pixel_map(map, &f)
    })
}

/// # Safety
/// `values` is NULL or holds `mapsize` entries.
#[no_mangle]
pub unsafe extern "C" fn glPixelMapfv(map: GLenum, mapsize: GLsizei, values: *const GLfloat) {
    // SAFETY: forwarded caller contract.
    unsafe { pixel_map(map, mapsize, values, |x, _| x) }
}

/// # Safety
/// `values` is NULL or holds `mapsize` entries.
#[no_mangle]
pub unsafe extern "C" fn glPixelMapuiv(map: GLenum, mapsize: GLsizei, values: *const GLuint) {
    // SAFETY: forwarded caller contract.
    unsafe {
        pixel_map(map, mapsize, values, |x, color| {
            if color {
                convert::uint(x)
            } else {
                x as f32
            }
        })
    }
}

/// # Safety
/// `values` is NULL or holds `mapsize` entries.
#[no_mangle]
pub unsafe extern "C" fn glPixelMapusv(map: GLenum, mapsize: GLsizei, values: *const GLushort) {
    // SAFETY: forwarded caller contract.
    unsafe {
        pixel_map(map, mapsize, values, |x, color| {
            if color {
                convert::ushort(x)
            } else {
                x as f32
            }
        })
    }
}

/// # Safety
/// `values` is NULL or has room for the map's entries.
unsafe fn get_pixel_map<T>(map: GLenum, values: *mut T, conv: impl Fn(f32, bool) -> T) {
    let color = sgl::pixel_map_index(map).is_ok_and(sgl::pixel_map_is_color);
    // SAFETY: forwarded caller contract.
    unsafe { crate::boundary::query_into(values, |c| c.get_pixel_map(map), |x| conv(x, color)) }
}

/// # Safety
/// `values` is NULL or has room for the map's entries.
#[no_mangle]
pub unsafe extern "C" fn glGetPixelMapfv(map: GLenum, values: *mut GLfloat) {
    // SAFETY: forwarded caller contract.
    unsafe { get_pixel_map(map, values, |x, _| x) }
}

/// # Safety
/// `values` is NULL or has room for the map's entries.
#[no_mangle]
pub unsafe extern "C" fn glGetPixelMapuiv(map: GLenum, values: *mut GLuint) {
    // SAFETY: forwarded caller contract.
    unsafe {
        get_pixel_map(map, values, |x, color| {
            if color {
                (x.clamp(0.0, 1.0) as f64 * 4_294_967_295.0).round() as u32
            } else {
                x.max(0.0) as u32
            }
        })
    }
}

/// # Safety
/// `values` is NULL or has room for the map's entries.
#[no_mangle]
pub unsafe extern "C" fn glGetPixelMapusv(map: GLenum, values: *mut GLushort) {
    // SAFETY: forwarded caller contract.
    unsafe {
        get_pixel_map(map, values, |x, color| {
            if color {
                (x.clamp(0.0, 1.0) * 65535.0).round() as u16
            } else {
                x.clamp(0.0, 65535.0) as u16
            }
        })
    }
}

// ---- fog, §3.10 ----

fn fog(pname: GLenum, v: &[f32]) {
    run_outside(|c| {
        if pname == GL_FOG_COLOR && v.len() < 4 {
            // The scalar forms take no colour.
            return Err(Error::InvalidEnum);
        }
        c.fog(pname, v)
    })
}

fn fog_count(pname: GLenum) -> usize {
    if pname == GL_FOG_COLOR {
        4
    } else {
        1
    }
}

#[no_mangle]
pub extern "C" fn glFogf(pname: GLenum, param: GLfloat) {
    fog(pname, &[param])
}

#[no_mangle]
pub extern "C" fn glFogi(pname: GLenum, param: GLint) {
    fog(pname, &[param as f32])
}

/// # Safety
/// `params` is NULL or holds the values of `pname`.
#[no_mangle]
pub unsafe extern "C" fn glFogfv(pname: GLenum, params: *const GLfloat) {
    // SAFETY: caller contract.
    if let Some(v) = unsafe { crate::boundary::read_vec(params, fog_count(pname)) } {
        fog(pname, &v)
    }
}

/// # Safety
/// `params` is NULL or holds the values of `pname`.
#[no_mangle]
pub unsafe extern "C" fn glFogiv(pname: GLenum, params: *const GLint) {
    // SAFETY: caller contract.
    if let Some(v) = unsafe { crate::boundary::read_vec(params, fog_count(pname)) } {
        // Table 2.9 (signed) for the colour; the rest directly.
        let f: Vec<f32> = if pname == GL_FOG_COLOR {
            v.iter().map(|&x| convert::int(x)).collect()
        } else {
            v.iter().map(|&x| x as f32).collect()
        };
        fog(pname, &f)
    }
}

#[no_mangle]
pub extern "C" fn glFogCoordf(coord: GLfloat) {
    with_ctx((), |c| c.fog_coord(coord))
}

#[no_mangle]
pub extern "C" fn glFogCoordd(coord: GLdouble) {
    with_ctx((), |c| c.fog_coord(coord as f32))
}

/// # Safety
/// `coord` is NULL or points to one value.
#[no_mangle]
pub unsafe extern "C" fn glFogCoordfv(coord: *const GLfloat) {
    if !coord.is_null() {
        // SAFETY: non-NULL, one value (caller contract).
        let v = unsafe { *coord };
        with_ctx((), |c| c.fog_coord(v))
    }
}

/// # Safety
/// `coord` is NULL or points to one value.
#[no_mangle]
pub unsafe extern "C" fn glFogCoorddv(coord: *const GLdouble) {
    if !coord.is_null() {
        // SAFETY: non-NULL, one value (caller contract).
        let v = unsafe { *coord };
        with_ctx((), |c| c.fog_coord(v as f32))
    }
}

#[no_mangle]
pub extern "C" fn glAlphaFunc(func: GLenum, reference: GLclampf) {
    run_outside(|c| c.alpha_func(CompareFunc::try_from(func)?, reference))
}

#[no_mangle]
pub extern "C" fn glBlendFuncSeparate(
    sfactor_rgb: GLenum,
    dfactor_rgb: GLenum,
    sfactor_alpha: GLenum,
    dfactor_alpha: GLenum,
) {
    run_outside(|c| {
        c.blend_func_separate(
            BlendFactor::try_from(sfactor_rgb)?,
            BlendFactor::try_from(dfactor_rgb)?,
            BlendFactor::try_from(sfactor_alpha)?,
            BlendFactor::try_from(dfactor_alpha)?,
        )
    })
}

#[no_mangle]
pub extern "C" fn glBlendEquation(mode: GLenum) {
    run_outside(|c| c.blend_equation(mode))
}

#[no_mangle]
pub extern "C" fn glBlendColor(r: GLclampf, g: GLclampf, b: GLclampf, a: GLclampf) {
    run_outside(|c| c.blend_color(r, g, b, a))
}

#[no_mangle]
pub extern "C" fn glLogicOp(opcode: GLenum) {
    run_outside(|c| c.logic_op(opcode))
}

#[no_mangle]
pub extern "C" fn glPolygonOffset(factor: GLfloat, units: GLfloat) {
    run_outside(|c| c.polygon_offset(factor, units))
}

// ---- stencil, §4.1.5 ----

#[no_mangle]
pub extern "C" fn glStencilFunc(func: GLenum, reference: GLint, mask: GLuint) {
    run_outside(|c| c.stencil_func(CompareFunc::try_from(func)?, reference, mask))
}

#[no_mangle]
pub extern "C" fn glStencilOp(sfail: GLenum, dpfail: GLenum, dppass: GLenum) {
    run_outside(|c| c.stencil_op(sfail, dpfail, dppass))
}

#[no_mangle]
pub extern "C" fn glStencilMask(mask: GLuint) {
    run_outside(|c| c.stencil_mask(mask))
}

#[no_mangle]
pub extern "C" fn glPointSize(size: GLfloat) {
    run_outside(|c| c.point_size(size))
}

#[no_mangle]
pub extern "C" fn glSampleCoverage(value: GLclampf, invert: GLboolean) {
    run_outside(|c| c.sample_coverage(value, invert != 0))
}
