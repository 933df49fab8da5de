//! Vertex array entry points (GL 1.5 §2.8) and glSecondaryColor (§2.7).
//!
//! Client array pointers become [`CMemory`] views: the core asks a view for
//! exactly the bytes a draw's index range covers, at draw time, and only
//! then is the C memory read (see src/array.rs). Index lists of the draws
//! are copied into owned vectors here, since their length is known.
#![allow(non_snake_case)]
// Every variant converts the same way; for the `f` variants the cast is a no-op.
#![allow(clippy::unnecessary_cast)]

use std::ops::Range;
use std::sync::Arc;

use crate::boundary::{run, run_outside, run_outside_now, with_ctx};
use crate::types::*;
use sgl::*;

/// A C array pointer. Reads are bounded by the range the core asks for,
/// which is the span of the elements a draw names.
#[derive(Debug)]
struct CMemory(*const u8);

// SAFETY: the view only reads, and only during a GL call made by the
// thread the caller issues it from; GL makes the caller keep the memory
// alive and unchanged while it is in use as an array.
unsafe impl Send for CMemory {}
// SAFETY: as above; it has no interior state.
unsafe impl Sync for CMemory {}

impl ClientMemory for CMemory {
    fn bytes(&self, range: Range<usize>) -> Option<&[u8]> {
        let len = range.end.checked_sub(range.start)?;
        let start = (self.0 as usize).checked_add(range.start)?;
        if start.checked_add(len)? > isize::MAX as usize {
            return None;
        }
        // SAFETY: the GL's contract for client arrays (§2.8): the memory
        // at the pointer holds every element a draw names, laid out by the
        // array's size, type and stride; `range` is the span from the
        // first byte of the lowest named element to the last byte of the
        // highest one, so it lies within that memory. Byte slices need no
        // alignment.
        Some(unsafe { std::slice::from_raw_parts(self.0.wrapping_add(range.start), len) })
    }
    fn address(&self) -> usize {
        self.0 as usize
    }
}

/// The pointer argument of a glXPointer call.
fn pointer(p: *const GLvoid) -> ArrayPointer {
    if p.is_null() {
        ArrayPointer::Offset(0)
    } else {
        ArrayPointer::Memory(Arc::new(CMemory(p as *const u8)))
    }
}

#[no_mangle]
pub extern "C" fn glEnableClientState(array: GLenum) {
    run_outside_now(|c| c.enable_client_state(ClientArray::try_from(array)?))
}

#[no_mangle]
pub extern "C" fn glDisableClientState(array: GLenum) {
    run_outside_now(|c| c.disable_client_state(ClientArray::try_from(array)?))
}

/// Decodes a pointer call's type after its stride: a negative stride is
/// GL_INVALID_VALUE before a bad type is GL_INVALID_ENUM (§2.8 gives no
/// order; Mesa's).
fn arr_type(ty: GLenum, stride: GLsizei) -> Result<ArrayType, Error> {
    if stride < 0 {
        return Err(Error::InvalidValue);
    }
    ArrayType::try_from(ty)
}

#[no_mangle]
pub extern "C" fn glVertexPointer(size: GLint, ty: GLenum, stride: GLsizei, p: *const GLvoid) {
    run_outside_now(|c| c.vertex_pointer(size, arr_type(ty, stride)?, stride, pointer(p)))
}

#[no_mangle]
pub extern "C" fn glNormalPointer(ty: GLenum, stride: GLsizei, p: *const GLvoid) {
    run_outside_now(|c| c.normal_pointer(arr_type(ty, stride)?, stride, pointer(p)))
}

#[no_mangle]
pub extern "C" fn glColorPointer(size: GLint, ty: GLenum, stride: GLsizei, p: *const GLvoid) {
    run_outside_now(|c| c.color_pointer(size, arr_type(ty, stride)?, stride, pointer(p)))
}

#[no_mangle]
pub extern "C" fn glSecondaryColorPointer(
    size: GLint,
    ty: GLenum,
    stride: GLsizei,
    p: *const GLvoid,
) {
    run_outside_now(|c| c.secondary_color_pointer(size, arr_type(ty, stride)?, stride, pointer(p)))
}

#[no_mangle]
pub extern "C" fn glIndexPointer(ty: GLenum, stride: GLsizei, p: *const GLvoid) {
    run_outside_now(|c| c.index_pointer(arr_type(ty, stride)?, stride, pointer(p)))
}

#[no_mangle]
pub extern "C" fn glFogCoordPointer(ty: GLenum, stride: GLsizei, p: *const GLvoid) {
    run_outside_now(|c| c.fog_coord_pointer(arr_type(ty, stride)?, stride, pointer(p)))
}

#[no_mangle]
pub extern "C" fn glTexCoordPointer(size: GLint, ty: GLenum, stride: GLsizei, p: *const GLvoid) {
    run_outside_now(|c| c.tex_coord_pointer(size, arr_type(ty, stride)?, stride, pointer(p)))
}

#[no_mangle]
pub extern "C" fn glEdgeFlagPointer(stride: GLsizei, p: *const GLvoid) {
    run_outside_now(|c| c.edge_flag_pointer(stride, pointer(p)))
}

#[no_mangle]
pub extern "C" fn glInterleavedArrays(format: GLenum, stride: GLsizei, p: *const GLvoid) {
    run_outside_now(|c| {
        if stride < 0 {
            return Err(Error::InvalidValue);
        }
        c.interleaved_arrays(InterleavedFormat::try_from(format)?, stride, pointer(p))
    })
}

#[no_mangle]
pub extern "C" fn glArrayElement(i: GLint) {
    run(|c| c.array_element(i))
}

#[no_mangle]
pub extern "C" fn glDrawArrays(mode: GLenum, first: GLint, count: GLsizei) {
    run_outside(|c| {
        // A negative count before a bad mode (§2.8 gives no order; Mesa's).
        if count < 0 {
            return Err(Error::InvalidValue);
        }
        c.draw_arrays(Primitive::try_from(mode)?, first, count)
    })
}

/// Reads `count` indices of `ty` at `p` (client memory) into u32s.
///
/// # Safety
/// `p` is NULL or holds `count` indices of `ty`.
unsafe fn client_indices(ty: IndexType, count: usize, p: *const GLvoid) -> Option<Vec<u32>> {
    if p.is_null() {
        return None;
    }
    let n = ty.bytes();
    let len = count.checked_mul(n)?;
    if len > isize::MAX as usize {
        return None;
    }
    // SAFETY: caller contract; a byte slice needs no alignment.
    let b = unsafe { std::slice::from_raw_parts(p as *const u8, len) };
    Some(match ty {
        IndexType::UnsignedByte => b.iter().map(|&i| i as u32).collect(),
        IndexType::UnsignedShort => b
            .chunks_exact(2)
            .map(|c| u16::from_ne_bytes([c[0], c[1]]) as u32)
            .collect(),
        IndexType::UnsignedInt => b
            .chunks_exact(4)
            .map(|c| u32::from_ne_bytes([c[0], c[1], c[2], c[3]]))
            .collect(),
    })
}

/// The indices of a glDrawElements-style call: an offset into the
/// element buffer when one is bound (§2.9.2), else a copy of the client
/// list (None for a NULL list: nothing to draw).
///
/// # Safety
/// Without an element buffer, `p` is NULL or holds `count` indices.
unsafe fn indices(
    c: &Context,
    ty: IndexType,
    count: usize,
    p: *const GLvoid,
) -> Option<Result<Vec<u32>, Error>> {
    if c.element_buffer_bound() {
        return Some(c.element_indices(Elements::Buffer {
            ty,
            count,
            offset: p as usize,
        }));
    }
    // SAFETY: forwarded caller contract.
    unsafe { client_indices(ty, count, p) }.map(Ok)
}

/// # Safety
/// `p` is an element-buffer offset, or NULL, or holds `count` indices.
#[no_mangle]
pub unsafe extern "C" fn glDrawElements(
    mode: GLenum,
    count: GLsizei,
    ty: GLenum,
    p: *const GLvoid,
) {
    run_outside(|c| {
        // The count, then the mode, then the type (Mesa's order).
        if count < 0 {
            return Err(Error::InvalidValue);
        }
        let mode = Primitive::try_from(mode)?;
        let ty = IndexType::try_from(ty)?;
        c.check_draw_unmapped()?;
        // SAFETY: forwarded caller contract.
        match unsafe { indices(c, ty, count as usize, p) } {
            Some(idx) => c.draw_elements(mode, Elements::U32(&idx?)),
            None => Ok(()),
        }
    })
}

/// # Safety
/// As glDrawElements.
#[no_mangle]
pub unsafe extern "C" fn glDrawRangeElements(
    mode: GLenum,
    start: GLuint,
    end: GLuint,
    count: GLsizei,
    ty: GLenum,
    p: *const GLvoid,
) {
    run_outside(|c| {
        if count < 0 || end < start {
            return Err(Error::InvalidValue);
        }
        let mode = Primitive::try_from(mode)?;
        let ty = IndexType::try_from(ty)?;
        c.check_draw_unmapped()?;
        // SAFETY: forwarded caller contract.
        match unsafe { indices(c, ty, count as usize, p) } {
            Some(idx) => c.draw_range_elements(mode, start, end, Elements::U32(&idx?)),
            None => Ok(()),
        }
    })
}

/// # Safety
/// `first` and `count` are NULL or hold `primcount` values.
#[no_mangle]
pub unsafe extern "C" fn glMultiDrawArrays(
    mode: GLenum,
    first: *const GLint,
    count: *const GLsizei,
    primcount: GLsizei,
) {
    run_outside(|c| {
        if primcount < 0 {
            return Err(Error::InvalidValue);
        }
        let mode = Primitive::try_from(mode)?;
        let n = primcount as usize;
        // SAFETY: caller contract.
        let (Some(f), Some(k)) = (unsafe { crate::boundary::read_vec(first, n) }, unsafe {
            crate::boundary::read_vec(count, n)
        }) else {
            return Ok(());
        };
        c.multi_draw_arrays(mode, &f, &k)
    })
}

/// # Safety
/// `count` and `p` are NULL or hold `primcount` values; each `p[i]` is as
/// glDrawElements' indices with `count[i]`.
#[no_mangle]
pub unsafe extern "C" fn glMultiDrawElements(
    mode: GLenum,
    count: *const GLsizei,
    ty: GLenum,
    p: *const *const GLvoid,
    primcount: GLsizei,
) {
    run_outside(|c| {
        if primcount < 0 {
            return Err(Error::InvalidValue);
        }
        let mode = Primitive::try_from(mode)?;
        let n = primcount as usize;
        // SAFETY: caller contract.
        let Some(k) = (unsafe { crate::boundary::read_vec(count, n) }) else {
            return Ok(());
        };
        if k.iter().any(|&x| x < 0) {
            return Err(Error::InvalidValue);
        }
        let ty = IndexType::try_from(ty)?;
        // SAFETY: caller contract.
        let Some(ptrs) = (unsafe { crate::boundary::read_vec(p, n) }) else {
            return Ok(());
        };
        c.check_draw_unmapped()?;
        let mut lists = Vec::with_capacity(n);
        for (&kc, &pi) in k.iter().zip(&ptrs) {
            // SAFETY: forwarded caller contract.
            if let Some(idx) = unsafe { indices(c, ty, kc as usize, pi) } {
                lists.push(idx?);
            }
        }
        let e: Vec<Elements> = lists.iter().map(|l| Elements::U32(l)).collect();
        c.multi_draw_elements(mode, &e)
    })
}

// ---- glSecondaryColor3 (§2.7, conversions of table 2.9) ----

#[inline]
fn sec(r: f32, g: f32, b: f32) {
    with_ctx((), |c| c.secondary_color(r, g, b))
}

/// Reads 3 values from a C array; None for NULL.
///
/// # Safety
/// `p` must be NULL or point to 3 readable values.
#[inline]
unsafe fn arr3<T: Copy>(p: *const T) -> Option<[T; 3]> {
    if p.is_null() {
        None
    } else {
        // SAFETY: caller's contract.
        Some(unsafe { std::ptr::read_unaligned(p as *const [T; 3]) })
    }
}

#[no_mangle]
pub extern "C" fn glSecondaryColor3b(r: GLbyte, g: GLbyte, b: GLbyte) {
    sec(convert::byte(r), convert::byte(g), convert::byte(b))
}

/// # Safety
/// `v` is NULL or points to 3 values.
#[no_mangle]
pub unsafe extern "C" fn glSecondaryColor3bv(v: *const GLbyte) {
    // SAFETY: C caller passes 3 values (or NULL, ignored).
    if let Some(v) = unsafe { arr3(v) } {
        sec(
            convert::byte(v[0]),
            convert::byte(v[1]),
            convert::byte(v[2]),
        )
    }
}

#[no_mangle]
pub extern "C" fn glSecondaryColor3s(r: GLshort, g: GLshort, b: GLshort) {
    sec(convert::short(r), convert::short(g), convert::short(b))
}

/// # Safety
/// `v` is NULL or points to 3 values.
#[no_mangle]
pub unsafe extern "C" fn glSecondaryColor3sv(v: *const GLshort) {
    // SAFETY: C caller passes 3 values (or NULL, ignored).
    if let Some(v) = unsafe { arr3(v) } {
        sec(
            convert::short(v[0]),
            convert::short(v[1]),
            convert::short(v[2]),
        )
    }
}

#[no_mangle]
pub extern "C" fn glSecondaryColor3i(r: GLint, g: GLint, b: GLint) {
    sec(convert::int(r), convert::int(g), convert::int(b))
}

/// # Safety
/// `v` is NULL or points to 3 values.
#[no_mangle]
pub unsafe extern "C" fn glSecondaryColor3iv(v: *const GLint) {
    // SAFETY: C caller passes 3 values (or NULL, ignored).
    if let Some(v) = unsafe { arr3(v) } {
        sec(convert::int(v[0]), convert::int(v[1]), convert::int(v[2]))
    }
}

#[no_mangle]
pub extern "C" fn glSecondaryColor3f(r: GLfloat, g: GLfloat, b: GLfloat) {
    sec(r as f32, g as f32, b as f32)
}

/// # Safety
/// `v` is NULL or points to 3 values.
#[no_mangle]
pub unsafe extern "C" fn glSecondaryColor3fv(v: *const GLfloat) {
    // SAFETY: C caller passes 3 values (or NULL, ignored).
    if let Some(v) = unsafe { arr3(v) } {
        sec(v[0] as f32, v[1] as f32, v[2] as f32)
    }
}

#[no_mangle]
pub extern "C" fn glSecondaryColor3d(r: GLdouble, g: GLdouble, b: GLdouble) {
    sec(r as f32, g as f32, b as f32)
}

/// # Safety
/// `v` is NULL or points to 3 values.
#[no_mangle]
pub unsafe extern "C" fn glSecondaryColor3dv(v: *const GLdouble) {
    // SAFETY: C caller passes 3 values (or NULL, ignored).
    if let Some(v) = unsafe { arr3(v) } {
        sec(v[0] as f32, v[1] as f32, v[2] as f32)
    }
}

#[no_mangle]
pub extern "C" fn glSecondaryColor3ub(r: GLubyte, g: GLubyte, b: GLubyte) {
    sec(convert::ubyte(r), convert::ubyte(g), convert::ubyte(b))
}

/// # Safety
/// `v` is NULL or points to 3 values.
#[no_mangle]
pub unsafe extern "C" fn glSecondaryColor3ubv(v: *const GLubyte) {
    // SAFETY: C caller passes 3 values (or NULL, ignored).
    if let Some(v) = unsafe { arr3(v) } {
        sec(
            convert::ubyte(v[0]),
            convert::ubyte(v[1]),
            convert::ubyte(v[2]),
        )
    }
}

#[no_mangle]
pub extern "C" fn glSecondaryColor3us(r: GLushort, g: GLushort, b: GLushort) {
    sec(convert::ushort(r), convert::ushort(g), convert::ushort(b))
}

/// # Safety
/// `v` is NULL or points to 3 values.
#[no_mangle]
pub unsafe extern "C" fn glSecondaryColor3usv(v: *const GLushort) {
    // SAFETY: C caller passes 3 values (or NULL, ignored).
    if let Some(v) = unsafe { arr3(v) } {
        sec(
            convert::ushort(v[0]),
            convert::ushort(v[1]),
            convert::ushort(v[2]),
        )
    }
}

#[no_mangle]
pub extern "C" fn glSecondaryColor3ui(r: GLuint, g: GLuint, b: GLuint) {
    sec(convert::uint(r), convert::uint(g), convert::uint(b))
}

/// # Safety
/// `v` is NULL or points to 3 values.
#[no_mangle]
pub unsafe extern "C" fn glSecondaryColor3uiv(v: *const GLuint) {
    // SAFETY: C caller passes 3 values (or NULL, ignored).
    if let Some(v) = unsafe { arr3(v) } {
        sec(
            convert::uint(v[0]),
            convert::uint(v[1]),
            convert::uint(v[2]),
        )
    }
}
