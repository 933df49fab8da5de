//! gl* entry points of texture images (GL 1.5 §3.8.1–3.8.3, §6.1.4):
//! glTexImage*, glTexSubImage*, glCopyTex*, glGetTexImage,
//! glGetTexLevelParameter, and the compressed-image calls.
#![allow(non_snake_case)]
#![allow(clippy::too_many_arguments)]

use crate::boundary::{query_into, run, run_now, run_outside, run_outside_now, slice_mut};
use crate::types::*;
use sgl::*;

/// The client image of a texture command: `format` and `type` decoded,
/// `pixels` as the bytes the unpack parameters say an image of `size`
/// takes (None for NULL).
///
/// # Safety
/// `pixels` is NULL or holds that many bytes.
unsafe fn client_image<'a>(
    c: &Context,
    format: GLenum,
    ty: GLenum,
    size: [GLsizei; 3],
    dims: usize,
    pixels: *const GLvoid,
) -> Result<PixelData<'a>, Error> {
    let (format, ty) = decode_format_type(format, ty)?;
    let data = if pixels.is_null() {
        None
    } else {
        let n = c.tex_data_size(format, ty, size, dims);
        // SAFETY: the C caller passes an image of n bytes.
        Some(unsafe { std::slice::from_raw_parts(pixels as *const u8, n) })
    };
    Ok(PixelData { format, ty, data })
}

/// glTexImage1D/2D/3D: decodes, finds the client data's size, calls the core.
///
/// # Safety
/// `pixels` is NULL or holds the image the unpack parameters describe.
unsafe fn tex_image(
    dims: usize,
    target: GLenum,
    level: GLint,
    internal: GLint,
    size: [GLsizei; 3],
    border: GLint,
    format: GLenum,
    ty: GLenum,
    pixels: *const GLvoid,
) {
    run_outside(|c| {
        let t = ImageTarget::decode(target, dims)?;
        // The level, border and sizes before the format (Mesa's order).
        c.tex_image_precheck(t, level, size, border)?;
        // SAFETY: forwarded caller contract.
        let p = unsafe { client_image(c, format, ty, size, dims, pixels) }?;
        c.tex_image(t, level, internal, size, border, &p)
    })
}

/// # Safety
/// `pixels` is NULL or holds the image.
#[no_mangle]
pub unsafe extern "C" fn glTexImage1D(
    target: GLenum,
    level: GLint,
    internalformat: GLint,
    width: GLsizei,
    border: GLint,
    format: GLenum,
    ty: GLenum,
    pixels: *const GLvoid,
) {
    // SAFETY: forwarded caller contract.
    unsafe {
        tex_image(
            1,
            target,
            level,
            internalformat,
            [width, 1, 1],
            border,
            format,
            ty,
            pixels,
        )
    }
}

/// # Safety
/// `pixels` is NULL or holds the image.
#[no_mangle]
pub unsafe extern "C" fn glTexImage2D(
    target: GLenum,
    level: GLint,
    internalformat: GLint,
    width: GLsizei,
    height: GLsizei,
    border: GLint,
    format: GLenum,
    ty: GLenum,
    pixels: *const GLvoid,
) {
    // SAFETY: forwarded caller contract.
    unsafe {
        tex_image(
            2,
            target,
            level,
            internalformat,
            [width, height, 1],
            border,
            format,
            ty,
            pixels,
        )
    }
}

/// # Safety
/// `pixels` is NULL or holds the image.
#[no_mangle]
pub unsafe extern "C" fn glTexImage3D(
    target: GLenum,
    level: GLint,
    internalformat: GLint,
    width: GLsizei,
    height: GLsizei,
    depth: GLsizei,
    border: GLint,
    format: GLenum,
    ty: GLenum,
    pixels: *const GLvoid,
) {
    // SAFETY: forwarded caller contract.
    unsafe {
        tex_image(
            3,
            target,
            level,
            internalformat,
            [width, height, depth],
            border,
            format,
            ty,
            pixels,
        )
    }
}

/// # Safety
/// `pixels` is NULL or holds the image.
unsafe fn tex_sub_image(
    dims: usize,
    target: GLenum,
    level: GLint,
    offset: [GLint; 3],
    size: [GLsizei; 3],
    format: GLenum,
    ty: GLenum,
    pixels: *const GLvoid,
) {
    run_outside(|c| {
        let t = ImageTarget::decode(target, dims)?;
        // The level, sizes and the image before the format (Mesa's order).
        c.tex_sub_image_precheck(t, level, size)?;
        // SAFETY: forwarded caller contract.
        let p = unsafe { client_image(c, format, ty, size, dims, pixels) }?;
        // NULL: nothing to read; validate only (GL leaves it undefined).
        let size = if p.data.is_some() { size } else { [0; 3] };
        c.tex_sub_image(t, level, offset, size, &p)
    })
}

/// # Safety
/// `pixels` is NULL or holds the image.
#[no_mangle]
pub unsafe extern "C" fn glTexSubImage1D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    width: GLsizei,
    format: GLenum,
    ty: GLenum,
    pixels: *const GLvoid,
) {
    // SAFETY: forwarded caller contract.
    unsafe {
        tex_sub_image(
            1,
            target,
            level,
            [xoffset, 0, 0],
            [width, 1, 1],
            format,
            ty,
            pixels,
        )
    }
}

/// # Safety
/// `pixels` is NULL or holds the image.
#[no_mangle]
pub unsafe extern "C" fn glTexSubImage2D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    yoffset: GLint,
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    ty: GLenum,
    pixels: *const GLvoid,
) {
    // SAFETY: forwarded caller contract.
    unsafe {
        tex_sub_image(
            2,
            target,
            level,
            [xoffset, yoffset, 0],
            [width, height, 1],
            format,
            ty,
            pixels,
        )
    }
}

/// # Safety
/// `pixels` is NULL or holds the image.
#[no_mangle]
pub unsafe extern "C" fn glTexSubImage3D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    yoffset: GLint,
    zoffset: GLint,
    width: GLsizei,
    height: GLsizei,
    depth: GLsizei,
    format: GLenum,
    ty: GLenum,
    pixels: *const GLvoid,
) {
    // SAFETY: forwarded caller contract.
    unsafe {
        tex_sub_image(
            3,
            target,
            level,
            [xoffset, yoffset, zoffset],
            [width, height, depth],
            format,
            ty,
            pixels,
        )
    }
}

#[no_mangle]
pub extern "C" fn glCopyTexImage1D(
    target: GLenum,
    level: GLint,
    internalformat: GLenum,
    x: GLint,
    y: GLint,
    width: GLsizei,
    border: GLint,
) {
    run_outside(|c| {
        let t = ImageTarget::decode(target, 1)?;
        c.copy_tex_image(t, level, internalformat as i32, x, y, width, 1, border)
    })
}

#[no_mangle]
pub extern "C" fn glCopyTexImage2D(
    target: GLenum,
    level: GLint,
    internalformat: GLenum,
    x: GLint,
    y: GLint,
    width: GLsizei,
    height: GLsizei,
    border: GLint,
) {
    run_outside(|c| {
        let t = ImageTarget::decode(target, 2)?;
        c.copy_tex_image(t, level, internalformat as i32, x, y, width, height, border)
    })
}

#[no_mangle]
pub extern "C" fn glCopyTexSubImage1D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    x: GLint,
    y: GLint,
    width: GLsizei,
) {
    run_outside(|c| {
        let t = ImageTarget::decode(target, 1)?;
        c.copy_tex_sub_image(t, level, [xoffset, 0, 0], x, y, width, 1)
    })
}

#[no_mangle]
pub extern "C" fn glCopyTexSubImage2D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    yoffset: GLint,
    x: GLint,
    y: GLint,
    width: GLsizei,
    height: GLsizei,
) {
    run_outside(|c| {
        let t = ImageTarget::decode(target, 2)?;
        c.copy_tex_sub_image(t, level, [xoffset, yoffset, 0], x, y, width, height)
    })
}

#[no_mangle]
pub extern "C" fn glCopyTexSubImage3D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    yoffset: GLint,
    zoffset: GLint,
    x: GLint,
    y: GLint,
    width: GLsizei,
    height: GLsizei,
) {
    run_outside(|c| {
        let t = ImageTarget::decode(target, 3)?;
        c.copy_tex_sub_image(t, level, [xoffset, yoffset, zoffset], x, y, width, height)
    })
}

/// The target of a query on any dimensionality.
fn any_target(target: GLenum) -> Result<ImageTarget, Error> {
    ImageTarget::decode(target, 2)
        .or_else(|_| ImageTarget::decode(target, 1))
        .or_else(|_| ImageTarget::decode(target, 3))
}

/// # Safety
/// `pixels` is NULL or has room for the packed image.
#[no_mangle]
pub unsafe extern "C" fn glGetTexImage(
    target: GLenum,
    level: GLint,
    format: GLenum,
    ty: GLenum,
    pixels: *mut GLvoid,
) {
    run_outside_now(|c| {
        let t = any_target(target)?;
        // The level before the format and type (Mesa's order).
        if let ImageTarget::Proxy(_) = t {
            return Err(Error::InvalidEnum);
        }
        c.tex_level_precheck(t, level)?;
        let (f, ty) = decode_format_type(format, ty)?;
        let n = c.tex_image_size(t, level, f, ty);
        // SAFETY: the caller provides room for the image.
        match unsafe { slice_mut(pixels as *mut u8, n) } {
            Some(out) => c.get_tex_image(t, level, f, ty, out),
            None => c.get_tex_image(t, level, f, ty, &mut []).or(Ok(())),
        }
    })
}

/// # Safety
/// `out` is NULL or has room for the value.
unsafe fn level_param<T>(
    target: GLenum,
    level: GLint,
    pname: GLenum,
    out: *mut T,
    conv: impl Fn(f64) -> T,
) {
    let q = |c: &mut Context| {
        Ok(
            c.get_tex_level_parameter(any_target(target)?, level, pname)?
                .1,
        )
    };
    // SAFETY: forwarded caller contract.
    unsafe { query_into(out, q, conv) }
}

/// # Safety
/// `params` is NULL or has room for the value.
#[no_mangle]
pub unsafe extern "C" fn glGetTexLevelParameterfv(
    target: GLenum,
    level: GLint,
    pname: GLenum,
    params: *mut GLfloat,
) {
    // SAFETY: forwarded caller contract.
    unsafe { level_param(target, level, pname, params, |x| x as f32) }
}

/// # Safety
/// `params` is NULL or has room for the value.
#[no_mangle]
pub unsafe extern "C" fn glGetTexLevelParameteriv(
    target: GLenum,
    level: GLint,
    pname: GLenum,
    params: *mut GLint,
) {
    // SAFETY: forwarded caller contract.
    unsafe { level_param(target, level, pname, params, |x| x as i32) }
}

// ---- compressed images: no compressed format exists ----

#[no_mangle]
pub extern "C" fn glCompressedTexImage1D(
    target: GLenum,
    _level: GLint,
    _internalformat: GLenum,
    _width: GLsizei,
    _border: GLint,
    _image_size: GLsizei,
    _data: *const GLvoid,
) {
    run(|c| c.compressed_tex_image(target, 1))
}

#[no_mangle]
pub extern "C" fn glCompressedTexImage2D(
    target: GLenum,
    _level: GLint,
    _internalformat: GLenum,
    _width: GLsizei,
    _height: GLsizei,
    _border: GLint,
    _image_size: GLsizei,
    _data: *const GLvoid,
) {
    run(|c| c.compressed_tex_image(target, 2))
}

#[no_mangle]
pub extern "C" fn glCompressedTexImage3D(
    target: GLenum,
    _level: GLint,
    _internalformat: GLenum,
    _width: GLsizei,
    _height: GLsizei,
    _depth: GLsizei,
    _border: GLint,
    _image_size: GLsizei,
    _data: *const GLvoid,
) {
    run(|c| c.compressed_tex_image(target, 3))
}

#[no_mangle]
pub extern "C" fn glCompressedTexSubImage1D(
    target: GLenum,
    _level: GLint,
    _xoffset: GLint,
    _width: GLsizei,
    _format: GLenum,
    _image_size: GLsizei,
    _data: *const GLvoid,
) {
    run(|c| c.compressed_tex_image(target, 1))
}

#[no_mangle]
pub extern "C" fn glCompressedTexSubImage2D(
    target: GLenum,
    _level: GLint,
    _xoffset: GLint,
    _yoffset: GLint,
    _width: GLsizei,
    _height: GLsizei,
    _format: GLenum,
    _image_size: GLsizei,
    _data: *const GLvoid,
) {
    run(|c| c.compressed_tex_image(target, 2))
}

#[no_mangle]
pub extern "C" fn glCompressedTexSubImage3D(
    target: GLenum,
    _level: GLint,
    _xoffset: GLint,
    _yoffset: GLint,
    _zoffset: GLint,
    _width: GLsizei,
    _height: GLsizei,
    _depth: GLsizei,
    _format: GLenum,
    _image_size: GLsizei,
    _data: *const GLvoid,
) {
    run(|c| c.compressed_tex_image(target, 3))
}

#[no_mangle]
pub extern "C" fn glGetCompressedTexImage(target: GLenum, level: GLint, _img: *mut GLvoid) {
    run_now(|c| c.get_compressed_tex_image(target, level))
}
