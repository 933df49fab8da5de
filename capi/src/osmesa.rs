//! The OSMesa context API (Mesa's `osmesa.h`), over softgl contexts.
//! Rendering goes to softgl's own buffers and is copied into the caller's
//! buffer at glFlush/glFinish (and when the context stops being current),
//! which is when OSMesa promises the image is there.
#![allow(non_snake_case)]

use std::ffi::{c_char, c_void, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};

use crate::boundary::{current_ptr, set_current};
use crate::types::*;
use sgl::gl::*;
use sgl::{BufferChannel, BufferFormat, Context, ShareGroup};

pub const OSMESA_BGRA: GLenum = 0x1;
pub const OSMESA_ARGB: GLenum = 0x2;
pub const OSMESA_BGR: GLenum = 0x4;
pub const OSMESA_RGB_565: GLenum = 0x5;
pub const OSMESA_ROW_LENGTH: GLint = 0x10;
pub const OSMESA_Y_UP: GLint = 0x11;
pub const OSMESA_WIDTH: GLint = 0x20;
pub const OSMESA_HEIGHT: GLint = 0x21;
pub const OSMESA_FORMAT: GLint = 0x22;
pub const OSMESA_TYPE: GLint = 0x23;
pub const OSMESA_MAX_WIDTH: GLint = 0x24;
pub const OSMESA_MAX_HEIGHT: GLint = 0x25;
pub const OSMESA_DEPTH_BITS: i32 = 0x30;
pub const OSMESA_STENCIL_BITS: i32 = 0x31;
pub const OSMESA_ACCUM_BITS: i32 = 0x32;
pub const OSMESA_PROFILE: i32 = 0x33;
pub const OSMESA_CORE_PROFILE: i32 = 0x34;
pub const OSMESA_COMPAT_PROFILE: i32 = 0x35;
pub const OSMESA_CONTEXT_MAJOR_VERSION: i32 = 0x36;
pub const OSMESA_CONTEXT_MINOR_VERSION: i32 = 0x37;

/// What an `OSMesaContext` handle points to.
pub struct OsmesaContext {
    /// The GL context, created at the first OSMesaMakeCurrent (when the size is known).
    pub gl: Option<Context>,
    format: BufferFormat,
    gl_format: GLenum,
    depth_bits: u32,
    stencil_bits: u32,
    accum_bits: u32,
    buffer: *mut u8,
    buf_type: GLenum,
    width: i32,
    height: i32,
    row_length: i32,
    y_up: bool,
    /// Backing store handed out by OSMesaGetDepthBuffer.
    depth_copy: Vec<u32>,
    /// Texture objects and display lists, shared with the `sharelist`
    /// context given at creation.
    share: ShareGroup,
}

impl OsmesaContext {
    fn row_pixels(&self) -> usize {
        if self.row_length > 0 {
            self.row_length as usize
        } else {
            self.width as usize
        }
    }

    /// The buffer's channel type (OSMesaMakeCurrent's `type`).
    fn channel(&self) -> BufferChannel {
        match self.buf_type {
            GL_UNSIGNED_SHORT => BufferChannel::U16,
            GL_FLOAT => BufferChannel::F32,
            _ => BufferChannel::U8,
        }
    }

    fn buffer_len(&self) -> usize {
        let rows = self.height.max(0) as usize;
        let rp = self.row_pixels();
        let bpp = self.format.bytes_per_pixel() * self.channel().bytes();
        if rows == 0 {
            0
        } else {
            (rows - 1) * rp * bpp + self.width as usize * bpp
        }
    }

    /// The caller's buffer as a byte slice, with its layout, and the GL
    /// context; None while no buffer is bound.
    #[allow(clippy::type_complexity)]
    fn bound(
        &mut self,
    ) -> Option<(
        &mut Context,
        &mut [u8],
        BufferFormat,
        BufferChannel,
        usize,
        bool,
    )> {
        if self.buffer.is_null() {
            return None;
        }
        let (len, fmt, ch) = (self.buffer_len(), self.format, self.channel());
        let (rp, y_up) = (self.row_pixels(), self.y_up);
        let gl = self.gl.as_mut()?;
        // SAFETY: OSMesaMakeCurrent's caller promised a buffer of
        // width × height pixels (rows of row_length) in this format, valid
        // while it is bound.
        let buf = unsafe { std::slice::from_raw_parts_mut(self.buffer, len) };
        Some((gl, buf, fmt, ch, rp, y_up))
    }

    /// Copies the rendered image into the caller's buffer.
    pub(crate) fn publish(&mut self) {
        if let Some((gl, buf, fmt, ch, rp, y_up)) = self.bound() {
            gl.copy_color_out_channels(buf, fmt, ch, rp, y_up);
        }
    }

    /// Loads the caller's buffer into the colour buffer.
    fn import(&mut self) {
        if let Some((gl, buf, fmt, ch, rp, y_up)) = self.bound() {
            gl.copy_color_in_channels(buf, fmt, ch, rp, y_up);
        }
    }
}

/// Publishes the current context's image (called after glFlush/glFinish).
pub(crate) fn publish_current() {
    let p = current_ptr();
    if !p.is_null() {
        // SAFETY: the current pointer is live (see boundary::with_ctx).
        unsafe { (*p).publish() }
    }
}

fn guard<R>(default: R, f: impl FnOnce() -> R) -> R {
    catch_unwind(AssertUnwindSafe(f)).unwrap_or(default)
}

/// The share group of a new context: its `sharelist`'s, or a new one.
///
/// # Safety
/// `share` is NULL or a live context from OSMesaCreateContext*.
unsafe fn namespace_of(share: *mut OsmesaContext) -> ShareGroup {
    if share.is_null() {
        ShareGroup::new()
    } else {
        // SAFETY: caller contract.
        unsafe { (*share).share.clone() }
    }
}

fn create(
    format: GLenum,
    depth: GLint,
    stencil: GLint,
    accum: GLint,
    share: ShareGroup,
) -> *mut OsmesaContext {
    let fmt = match format {
        GL_RGBA => BufferFormat::Rgba,
        OSMESA_BGRA => BufferFormat::Bgra,
        OSMESA_ARGB => BufferFormat::Argb,
        GL_RGB => BufferFormat::Rgb,
        OSMESA_BGR => BufferFormat::Bgr,
        OSMESA_RGB_565 => BufferFormat::Rgb565,
        // OSMESA_COLOR_INDEX is not supported (nor by Mesa's gallium OSMesa).
        _ => return std::ptr::null_mut(),
    };
    if !(0..=32).contains(&depth) || !(0..=8).contains(&stencil) || !(0..=16).contains(&accum) {
        return std::ptr::null_mut();
    }
    Box::into_raw(Box::new(OsmesaContext {
        gl: None,
        format: fmt,
        gl_format: format,
        depth_bits: depth as u32,
        stencil_bits: stencil as u32,
        accum_bits: accum as u32,
        buffer: std::ptr::null_mut(),
        buf_type: 0,
        width: 0,
        height: 0,
        row_length: 0,
        y_up: true,
        depth_copy: Vec::new(),
        share,
    }))
}

/// OSMesaCreateContext(format, sharelist): depth 16, stencil 8 as Mesa does.
///
/// # Safety
/// `sharelist` is NULL or a live context.
#[no_mangle]
pub unsafe extern "C" fn OSMesaCreateContext(
    format: GLenum,
    sharelist: *mut OsmesaContext,
) -> *mut OsmesaContext {
    // SAFETY: forwarded caller contract.
    guard(std::ptr::null_mut(), || {
        create(format, 16, 8, 0, unsafe { namespace_of(sharelist) })
    })
}

/// OSMesaCreateContextExt.
///
/// # Safety
/// `sharelist` is NULL or a live context.
#[no_mangle]
pub unsafe extern "C" fn OSMesaCreateContextExt(
    format: GLenum,
    depth_bits: GLint,
    stencil_bits: GLint,
    accum_bits: GLint,
    sharelist: *mut OsmesaContext,
) -> *mut OsmesaContext {
    guard(std::ptr::null_mut(), || {
        // SAFETY: forwarded caller contract.
        let ns = unsafe { namespace_of(sharelist) };
        create(format, depth_bits, stencil_bits, accum_bits, ns)
    })
}

/// OSMesaCreateContextAttribs: a zero-terminated list of (attribute, value).
///
/// # Safety
/// `attribs` is NULL or a zero-terminated attribute list.
#[no_mangle]
pub unsafe extern "C" fn OSMesaCreateContextAttribs(
    attribs: *const i32,
    sharelist: *mut OsmesaContext,
) -> *mut OsmesaContext {
    guard(std::ptr::null_mut(), || {
        let (mut format, mut depth, mut stencil, mut accum) = (GL_RGBA, 24, 8, 0);
        let (mut major, mut minor) = (1, 0);
        if !attribs.is_null() {
            let mut i = 0usize;
            loop {
                // SAFETY: the list is zero-terminated (caller's contract);
                // we stop at the terminator and never read past it.
                let a = unsafe { *attribs.add(i) };
                if a == 0 {
                    break;
                }
                // SAFETY: every attribute is followed by its value.
                let v = unsafe { *attribs.add(i + 1) };
                match a {
                    0x22 => format = v as GLenum,
                    OSMESA_DEPTH_BITS => depth = v,
                    OSMESA_STENCIL_BITS => stencil = v,
                    OSMESA_ACCUM_BITS => accum = v,
                    OSMESA_PROFILE => {
                        if v != OSMESA_COMPAT_PROFILE && v != OSMESA_CORE_PROFILE {
                            return std::ptr::null_mut();
                        }
                        if v == OSMESA_CORE_PROFILE {
                            // softgl is a GL 1.5 (compatibility) implementation.
                            return std::ptr::null_mut();
                        }
                    }
                    OSMESA_CONTEXT_MAJOR_VERSION => major = v,
                    OSMESA_CONTEXT_MINOR_VERSION => minor = v,
                    _ => return std::ptr::null_mut(),
                }
                i += 2;
                if i > 1024 {
                    return std::ptr::null_mut();
                }
            }
        }
        if (major, minor) > (1, 5) {
            return std::ptr::null_mut();
        }
        // SAFETY: forwarded caller contract.
        create(format, depth, stencil, accum, unsafe {
            namespace_of(sharelist)
        })
    })
}

/// OSMesaDestroyContext: unbinds it first if it is current on this thread.
///
/// # Safety
/// `ctx` is NULL or a context from OSMesaCreateContext* not yet destroyed.
#[no_mangle]
pub unsafe extern "C" fn OSMesaDestroyContext(ctx: *mut OsmesaContext) {
    if ctx.is_null() {
        return;
    }
    guard((), || {
        if current_ptr() == ctx {
            // SAFETY: ctx is live until the Box below is dropped.
            unsafe { (*ctx).publish() };
            set_current(std::ptr::null_mut());
        }
        // SAFETY: ctx came from Box::into_raw in `create`.
        drop(unsafe { Box::from_raw(ctx) });
    })
}

/// OSMesaMakeCurrent: binds `ctx` and the caller's `buffer` of
/// `width × height` pixels of `type` to this thread. NULL ctx unbinds.
///
/// # Safety
/// `ctx` is NULL or live; `buffer` holds width × height pixels of the
/// context's format and stays valid while bound.
#[no_mangle]
pub unsafe extern "C" fn OSMesaMakeCurrent(
    ctx: *mut OsmesaContext,
    buffer: *mut c_void,
    ty: GLenum,
    width: GLsizei,
    height: GLsizei,
) -> GLboolean {
    guard(GL_FALSE as GLboolean, || {
        let old = current_ptr();
        if ctx.is_null() {
            if !old.is_null() {
                // SAFETY: the current pointer is live.
                unsafe { (*old).publish() };
            }
            set_current(std::ptr::null_mut());
            return GL_TRUE as GLboolean;
        }
        // SAFETY: caller's contract: ctx is live.
        let c = unsafe { &mut *ctx };
        let ty_ok = match c.format {
            BufferFormat::Rgb565 => ty == GL_UNSIGNED_SHORT_5_6_5 || ty == GL_UNSIGNED_BYTE,
            // 16-bit and float channels, as Mesa's OSMesa takes them
            // (rendered at 8 bits: see `BufferChannel`).
            _ => matches!(ty, GL_UNSIGNED_BYTE | GL_UNSIGNED_SHORT | GL_FLOAT),
        };
        if buffer.is_null()
            || !ty_ok
            || !(1..=16384).contains(&width)
            || !(1..=16384).contains(&height)
        {
            return GL_FALSE as GLboolean;
        }
        if !old.is_null() && old != ctx {
            // SAFETY: the current pointer is live.
            unsafe { (*old).publish() };
        }
        let first = c.gl.is_none();
        match c.gl.as_mut() {
            None => {
                let built = Context::builder(width as u32, height as u32)
                    .depth_bits(c.depth_bits)
                    .stencil_bits(c.stencil_bits)
                    .accum_bits(c.accum_bits)
                    // OSMESA_RGB, BGR and RGB_565 buffers have no alpha.
                    .alpha_bits(match c.format {
                        BufferFormat::Rgb | BufferFormat::Bgr | BufferFormat::Rgb565 => 0,
                        _ => 8,
                    })
                    .share_group(&c.share)
                    .build();
                match built {
                    Ok(g) => c.gl = Some(g),
                    Err(_) => return GL_FALSE as GLboolean,
                }
            }
            Some(g) => {
                if g.resize(width as u32, height as u32).is_err() {
                    return GL_FALSE as GLboolean;
                }
            }
        }
        c.buffer = buffer as *mut u8;
        c.buf_type = ty;
        c.width = width;
        c.height = height;
        set_current(ctx);
        if !first {
            // Drawing continues on what the caller's buffer holds.
            c.import();
        }
        GL_TRUE as GLboolean
    })
}

/// OSMesaGetCurrentContext.
#[no_mangle]
pub extern "C" fn OSMesaGetCurrentContext() -> *mut OsmesaContext {
    current_ptr()
}

/// OSMesaPixelStore: OSMESA_ROW_LENGTH (≥ 0) and OSMESA_Y_UP.
#[no_mangle]
pub extern "C" fn OSMesaPixelStore(pname: GLint, value: GLint) {
    guard((), || {
        let p = current_ptr();
        if p.is_null() {
            return;
        }
        // SAFETY: the current pointer is live.
        let c = unsafe { &mut *p };
        match pname {
            OSMESA_ROW_LENGTH => {
                if value >= 0 {
                    c.row_length = value;
                } else if let Some(g) = c.gl.as_mut() {
                    g.record_error(sgl::Error::InvalidValue);
                }
            }
            OSMESA_Y_UP => c.y_up = value != 0,
            _ => {
                if let Some(g) = c.gl.as_mut() {
                    g.record_error(sgl::Error::InvalidEnum);
                }
            }
        }
    })
}

/// OSMesaGetIntegerv.
///
/// # Safety
/// `value` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn OSMesaGetIntegerv(pname: GLint, value: *mut GLint) {
    if value.is_null() {
        return;
    }
    guard((), || {
        let p = current_ptr();
        let v = if p.is_null() {
            match pname {
                OSMESA_MAX_WIDTH | OSMESA_MAX_HEIGHT => Some(16384),
                _ => None,
            }
        } else {
            // SAFETY: the current pointer is live.
            let c = unsafe { &*p };
            match pname {
                OSMESA_WIDTH => Some(c.width),
                OSMESA_HEIGHT => Some(c.height),
                OSMESA_FORMAT => Some(c.gl_format as GLint),
                OSMESA_TYPE => Some(c.buf_type as GLint),
                OSMESA_ROW_LENGTH => Some(c.row_length),
                OSMESA_Y_UP => Some(c.y_up as GLint),
                OSMESA_MAX_WIDTH | OSMESA_MAX_HEIGHT => Some(16384),
                // GL 1.5 compatibility context.
                OSMESA_CONTEXT_MAJOR_VERSION => Some(1),
                OSMESA_CONTEXT_MINOR_VERSION => Some(5),
                _ => None,
            }
        };
        match v {
            // SAFETY: checked non-NULL above.
            Some(v) => unsafe { *value = v },
            None => {
                if !p.is_null() {
                    // SAFETY: the current pointer is live.
                    if let Some(g) = unsafe { (*p).gl.as_mut() } {
                        g.record_error(sgl::Error::InvalidEnum);
                    }
                }
            }
        }
    })
}

/// OSMesaGetDepthBuffer: a snapshot of the depth buffer, 4 bytes per value
/// with the depth in the low 24 bits, bottom row first (as Mesa reports).
/// Writes to it do not reach softgl's depth buffer.
///
/// # Safety
/// The out-pointers are NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn OSMesaGetDepthBuffer(
    ctx: *mut OsmesaContext,
    width: *mut GLint,
    height: *mut GLint,
    bytes_per_value: *mut GLint,
    buffer: *mut *mut c_void,
) -> GLboolean {
    guard(GL_FALSE as GLboolean, || {
        let put = |p: *mut GLint, v: GLint| {
            if !p.is_null() {
                // SAFETY: caller's contract.
                unsafe { *p = v }
            }
        };
        let fail = || {
            put(width, 0);
            put(height, 0);
            put(bytes_per_value, 0);
            if !buffer.is_null() {
                // SAFETY: caller's contract.
                unsafe { *buffer = std::ptr::null_mut() }
            }
            GL_FALSE as GLboolean
        };
        if ctx.is_null() {
            return fail();
        }
        // SAFETY: caller's contract: ctx is live.
        let c = unsafe { &mut *ctx };
        let Some(g) = c.gl.as_mut() else {
            return fail();
        };
        let d = g.depth_buffer();
        if d.is_empty() {
            return fail();
        }
        c.depth_copy = d;
        put(width, c.width);
        put(height, c.height);
        put(bytes_per_value, 4);
        if !buffer.is_null() {
            // SAFETY: caller's contract.
            unsafe { *buffer = c.depth_copy.as_mut_ptr() as *mut c_void }
        }
        GL_TRUE as GLboolean
    })
}

/// OSMesaGetColorBuffer: the caller's buffer, with the image published into it.
///
/// # Safety
/// The out-pointers are NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn OSMesaGetColorBuffer(
    ctx: *mut OsmesaContext,
    width: *mut GLint,
    height: *mut GLint,
    format: *mut GLint,
    buffer: *mut *mut c_void,
) -> GLboolean {
    guard(GL_FALSE as GLboolean, || {
        let put = |p: *mut GLint, v: GLint| {
            if !p.is_null() {
                // SAFETY: caller's contract.
                unsafe { *p = v }
            }
        };
        if ctx.is_null() {
            return GL_FALSE as GLboolean;
        }
        // SAFETY: caller's contract: ctx is live.
        let c = unsafe { &mut *ctx };
        if c.buffer.is_null() {
            put(width, 0);
            put(height, 0);
            put(format, 0);
            if !buffer.is_null() {
                // SAFETY: caller's contract.
                unsafe { *buffer = std::ptr::null_mut() }
            }
            return GL_FALSE as GLboolean;
        }
        c.publish();
        put(width, c.width);
        put(height, c.height);
        put(format, c.gl_format as GLint);
        if !buffer.is_null() {
            // SAFETY: caller's contract.
            unsafe { *buffer = c.buffer as *mut c_void }
        }
        GL_TRUE as GLboolean
    })
}

/// OSMesaGetProcAddress: any exported gl* or OSMesa* function by name.
///
/// # Safety
/// `name` is NULL or a NUL-terminated string.
#[no_mangle]
pub unsafe extern "C" fn OSMesaGetProcAddress(name: *const c_char) -> *mut c_void {
    if name.is_null() {
        return std::ptr::null_mut();
    }
    guard(std::ptr::null_mut(), || {
        // SAFETY: caller's contract.
        let n = unsafe { CStr::from_ptr(name) };
        let b = n.to_bytes();
        if !(b.starts_with(b"gl") || b.starts_with(b"OSMesa")) {
            return std::ptr::null_mut();
        }
        // Look the name up in softgl's own library first, so that another GL
        // library loaded in the process never answers for us.
        let own = own_handle();
        // SAFETY: dlsym with a valid handle (or RTLD_DEFAULT) and C string.
        let p = unsafe { libc::dlsym(own, name) };
        if p.is_null() {
            // SAFETY: as above.
            unsafe { libc::dlsym(libc::RTLD_DEFAULT, name) }
        } else {
            p
        }
    })
}

/// OSMesaColorClamp: softgl's colour buffers are 8-bit unsigned, so
/// colours are always clamped; the call is accepted for compatibility.
#[no_mangle]
pub extern "C" fn OSMesaColorClamp(_enable: GLboolean) {}

/// OSMesaPostprocess: Mesa's post-processing filters are not supported.
///
/// # Safety
/// Pointers are not dereferenced.
#[no_mangle]
pub unsafe extern "C" fn OSMesaPostprocess(
    _ctx: *mut OsmesaContext,
    _filter: *const c_char,
    _enable_value: u32,
) {
}

/// The dlopen handle of the shared object this code lives in
/// (RTLD_DEFAULT when linked statically into the program).
fn own_handle() -> *mut c_void {
    // SAFETY: Dl_info is plain data; all-zero is a valid value.
    let mut info: libc::Dl_info = unsafe { std::mem::zeroed() };
    // SAFETY: dladdr only reads the address; `info` is a valid out-pointer.
    let ok = unsafe { libc::dladdr(OSMesaGetProcAddress as *const c_void, &mut info) };
    if ok == 0 || info.dli_fname.is_null() {
        return libc::RTLD_DEFAULT;
    }
    // SAFETY: dli_fname is a C string owned by the loader; RTLD_NOLOAD only
    // returns an object that is already loaded (adding a reference).
    let h = unsafe { libc::dlopen(info.dli_fname, libc::RTLD_LAZY | libc::RTLD_NOLOAD) };
    if h.is_null() {
        libc::RTLD_DEFAULT
    } else {
        h
    }
}
