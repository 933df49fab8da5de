//! gl* entry points of evaluators (GL 1.5 §5.1): glMap1/2, glGetMap,
//! glEvalCoord, glMapGrid, glEvalMesh, glEvalPoint. The double forms
//! convert to float, as Mesa does.
#![allow(non_snake_case)]

use crate::boundary::{query_into, read_vec, run_outside, with_ctx};
use crate::types::*;
use sgl::*;

/// Decodes a glMap1 (`two` false) or glMap2 target. A map target of the
/// other dimension is GL_INVALID_ENUM only after the strides (`strides`,
/// GL_INVALID_VALUE when below k) and the active texture unit
/// (GL_INVALID_OPERATION): Mesa's order.
fn kind_of(c: &Context, target: GLenum, two: bool, strides: &[GLint]) -> Result<MapKind, Error> {
    match (MapTarget::try_from(target)?, two) {
        (MapTarget::Map1(k), false) | (MapTarget::Map2(k), true) => Ok(k),
        (MapTarget::Map1(k) | MapTarget::Map2(k), _) => {
            if strides.iter().any(|&s| s < k.k() as GLint) {
                return Err(Error::InvalidValue);
            }
            c.check_eval_unit()?;
            Err(Error::InvalidEnum)
        }
    }
}

/// Whether an order and stride pass glMap's checks, so that the control
/// points may be read.
fn readable(k: usize, stride: GLint, order: GLint) -> bool {
    (1..=MAX_EVAL_ORDER).contains(&order) && stride >= k as GLint
}

/// The k values of each control point R_ij at `p[i·ustride + j·vstride]`,
/// packed u-major (stride k in v, k·vorder in u). None for NULL.
///
/// # Safety
/// `p` is NULL or addresses every control point the orders and strides
/// describe; orders and strides passed [`readable`].
unsafe fn gather<T: Copy>(
    p: *const T,
    k: usize,
    (ustride, uorder): (GLint, GLint),
    (vstride, vorder): (GLint, GLint),
) -> Option<Vec<T>> {
    if p.is_null() {
        return None;
    }
    let mut out = Vec::with_capacity(uorder as usize * vorder as usize * k);
    for i in 0..uorder as usize {
        for j in 0..vorder as usize {
            let at = i * ustride as usize + j * vstride as usize;
            // SAFETY: caller contract: point (i, j) is inside the array.
            out.extend(unsafe { read_vec(p.add(at), k) }?);
        }
    }
    Some(out)
}

/// What glMap checks before it decodes the target (§5.1 names the errors
/// but no order; Mesa's order): equal domain ends, then orders outside
/// 1..=GL_MAX_EVAL_ORDER, both GL_INVALID_VALUE. Domains compare as the
/// floats the maps keep.
fn check_domains(domains: &[(f32, f32)], orders: &[GLint]) -> Result<(), Error> {
    let bad_domain = domains.iter().any(|&(a, b)| a == b);
    let bad_order = orders.iter().any(|o| !(1..=MAX_EVAL_ORDER).contains(o));
    if bad_domain || bad_order {
        Err(Error::InvalidValue)
    } else {
        Ok(())
    }
}

/// glMap1 of either type: `pre` ([`check_domains`]) first, then the
/// target; invalid strides reach the core with no points (it reports
/// them); valid ones are packed first.
///
/// # Safety
/// As [`gather`].
unsafe fn map1<T: Copy>(
    target: GLenum,
    pre: Result<(), Error>,
    stride: GLint,
    order: GLint,
    points: *const T,
    f: impl FnOnce(&mut Context, MapKind, GLint, &[T]) -> Result<(), Error>,
) {
    run_outside(|c| {
        pre?;
        let kind = kind_of(c, target, false, &[stride])?;
        let k = kind.k();
        if !readable(k, stride, order) {
            return f(c, kind, stride, &[]);
        }
        // SAFETY: forwarded caller contract; the orders and strides are valid.
        let v = unsafe { gather(points, k, (stride, order), (0, 1)) };
        let v = v.ok_or(Error::InvalidValue)?;
        f(c, kind, k as GLint, &v)
    })
}

/// # Safety
/// `points` is NULL or holds `order` control points `stride` floats apart.
#[no_mangle]
pub unsafe extern "C" fn glMap1f(
    target: GLenum,
    u1: GLfloat,
    u2: GLfloat,
    stride: GLint,
    order: GLint,
    points: *const GLfloat,
) {
    // SAFETY: forwarded caller contract.
    unsafe {
        let pre = check_domains(&[(u1, u2)], &[order]);
        map1(target, pre, stride, order, points, |c, k, s, p| {
            c.map1f(k, u1, u2, s, order, p)
        })
    }
}

/// # Safety
/// `points` is NULL or holds `order` control points `stride` doubles apart.
#[no_mangle]
pub unsafe extern "C" fn glMap1d(
    target: GLenum,
    u1: GLdouble,
    u2: GLdouble,
    stride: GLint,
    order: GLint,
    points: *const GLdouble,
) {
    // SAFETY: forwarded caller contract.
    unsafe {
        let pre = check_domains(&[(u1 as f32, u2 as f32)], &[order]);
        map1(target, pre, stride, order, points, |c, k, s, p| {
            c.map1d(k, u1, u2, s, order, p)
        })
    }
}

/// The packed glMap2 arguments handed to the core: kind, u and v (stride,
/// order) and the points.
type Map2Call<'a, T> = (MapKind, (GLint, GLint), (GLint, GLint), &'a [T]);

/// glMap2 of either type, as [`map1`].
///
/// # Safety
/// As [`gather`].
unsafe fn map2<T: Copy>(
    target: GLenum,
    pre: Result<(), Error>,
    u: (GLint, GLint),
    v: (GLint, GLint),
    points: *const T,
    f: impl FnOnce(&mut Context, Map2Call<T>) -> Result<(), Error>,
) {
    run_outside(|c| {
        pre?;
        let kind = kind_of(c, target, true, &[u.0, v.0])?;
        let k = kind.k();
        if !readable(k, u.0, u.1) || !readable(k, v.0, v.1) {
            return f(c, (kind, u, v, &[]));
        }
        // SAFETY: forwarded caller contract; the orders and strides are valid.
        let pts = unsafe { gather(points, k, u, v) }.ok_or(Error::InvalidValue)?;
        let ki = k as GLint;
        f(c, (kind, (ki * v.1, u.1), (ki, v.1), &pts))
    })
}

/// # Safety
/// `points` is NULL or holds the uorder × vorder control points.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn glMap2f(
    target: GLenum,
    u1: GLfloat,
    u2: GLfloat,
    ustride: GLint,
    uorder: GLint,
    v1: GLfloat,
    v2: GLfloat,
    vstride: GLint,
    vorder: GLint,
    points: *const GLfloat,
) {
    let (u, v) = ((ustride, uorder), (vstride, vorder));
    // SAFETY: forwarded caller contract.
    unsafe {
        let pre = check_domains(&[(u1, u2), (v1, v2)], &[uorder, vorder]);
        map2(target, pre, u, v, points, |c, (k, u, v, p)| {
            c.map2f(k, u1, u2, u.0, u.1, v1, v2, v.0, v.1, p)
        })
    }
}

/// # Safety
/// `points` is NULL or holds the uorder × vorder control points.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn glMap2d(
    target: GLenum,
    u1: GLdouble,
    u2: GLdouble,
    ustride: GLint,
    uorder: GLint,
    v1: GLdouble,
    v2: GLdouble,
    vstride: GLint,
    vorder: GLint,
    points: *const GLdouble,
) {
    let (u, v) = ((ustride, uorder), (vstride, vorder));
    // SAFETY: forwarded caller contract.
    unsafe {
        let domains = [(u1 as f32, u2 as f32), (v1 as f32, v2 as f32)];
        let pre = check_domains(&domains, &[uorder, vorder]);
        map2(target, pre, u, v, points, |c, (k, u, v, p)| {
            c.map2d(k, u1, u2, u.0, u.1, v1, v2, v.0, v.1, p)
        })
    }
}

/// # Safety
/// `out` is NULL or has room for every value glGetMap returns.
unsafe fn get_map<T>(target: GLenum, query: GLenum, out: *mut T, conv: impl Fn(f32) -> T) {
    // SAFETY: forwarded caller contract.
    unsafe {
        query_into(
            out,
            |c| c.get_map(MapTarget::try_from(target)?, MapQuery::try_from(query)?),
            conv,
        )
    }
}

/// # Safety
/// `v` is NULL or has room for the values (GL_COEFF: order × k).
#[no_mangle]
pub unsafe extern "C" fn glGetMapfv(target: GLenum, query: GLenum, v: *mut GLfloat) {
    // SAFETY: forwarded caller contract.
    unsafe { get_map(target, query, v, |x| x) }
}

/// # Safety
/// As [`glGetMapfv`].
#[no_mangle]
pub unsafe extern "C" fn glGetMapdv(target: GLenum, query: GLenum, v: *mut GLdouble) {
    // SAFETY: forwarded caller contract.
    unsafe { get_map(target, query, v, |x| x as f64) }
}

/// Integers round to nearest, halves away from zero (Mesa's IROUND).
///
/// # Safety
/// As [`glGetMapfv`].
#[no_mangle]
pub unsafe extern "C" fn glGetMapiv(target: GLenum, query: GLenum, v: *mut GLint) {
    // SAFETY: forwarded caller contract.
    unsafe { get_map(target, query, v, |x| x.round() as GLint) }
}

// ---- glEvalCoord: legal inside glBegin/glEnd, no errors ----

#[no_mangle]
pub extern "C" fn glEvalCoord1f(u: GLfloat) {
    with_ctx((), |c| c.eval_coord1(u))
}

#[no_mangle]
pub extern "C" fn glEvalCoord1d(u: GLdouble) {
    with_ctx((), |c| c.eval_coord1(u as f32))
}

/// # Safety
/// `u` is NULL or points to one value.
#[no_mangle]
pub unsafe extern "C" fn glEvalCoord1fv(u: *const GLfloat) {
    // SAFETY: caller contract.
    if let Some(v) = unsafe { read_vec(u, 1) } {
        glEvalCoord1f(v[0])
    }
}

/// # Safety
/// `u` is NULL or points to one value.
#[no_mangle]
pub unsafe extern "C" fn glEvalCoord1dv(u: *const GLdouble) {
    // SAFETY: caller contract.
    if let Some(v) = unsafe { read_vec(u, 1) } {
        glEvalCoord1d(v[0])
    }
}

#[no_mangle]
pub extern "C" fn glEvalCoord2f(u: GLfloat, v: GLfloat) {
    with_ctx((), |c| c.eval_coord2(u, v))
}

#[no_mangle]
pub extern "C" fn glEvalCoord2d(u: GLdouble, v: GLdouble) {
    with_ctx((), |c| c.eval_coord2(u as f32, v as f32))
}

/// # Safety
/// `u` is NULL or points to two values.
#[no_mangle]
pub unsafe extern "C" fn glEvalCoord2fv(u: *const GLfloat) {
    // SAFETY: caller contract.
    if let Some(v) = unsafe { read_vec(u, 2) } {
        glEvalCoord2f(v[0], v[1])
    }
}

/// # Safety
/// `u` is NULL or points to two values.
#[no_mangle]
pub unsafe extern "C" fn glEvalCoord2dv(u: *const GLdouble) {
    // SAFETY: caller contract.
    if let Some(v) = unsafe { read_vec(u, 2) } {
        glEvalCoord2d(v[0], v[1])
    }
}

// ---- grids ----

#[no_mangle]
pub extern "C" fn glMapGrid1f(un: GLint, u1: GLfloat, u2: GLfloat) {
    run_outside(|c| c.map_grid1(un, u1, u2))
}

#[no_mangle]
pub extern "C" fn glMapGrid1d(un: GLint, u1: GLdouble, u2: GLdouble) {
    run_outside(|c| c.map_grid1(un, u1 as f32, u2 as f32))
}

#[no_mangle]
pub extern "C" fn glMapGrid2f(
    un: GLint,
    u1: GLfloat,
    u2: GLfloat,
    vn: GLint,
    v1: GLfloat,
    v2: GLfloat,
) {
    run_outside(|c| c.map_grid2(un, u1, u2, vn, v1, v2))
}

#[no_mangle]
pub extern "C" fn glMapGrid2d(
    un: GLint,
    u1: GLdouble,
    u2: GLdouble,
    vn: GLint,
    v1: GLdouble,
    v2: GLdouble,
) {
    run_outside(|c| c.map_grid2(un, u1 as f32, u2 as f32, vn, v1 as f32, v2 as f32))
}

#[no_mangle]
pub extern "C" fn glEvalMesh1(mode: GLenum, i1: GLint, i2: GLint) {
    run_outside(|c| c.eval_mesh1(MeshMode::try_from(mode)?, i1, i2))
}

#[no_mangle]
pub extern "C" fn glEvalMesh2(mode: GLenum, i1: GLint, i2: GLint, j1: GLint, j2: GLint) {
    run_outside(|c| c.eval_mesh2(MeshMode::try_from(mode)?, i1, i2, j1, j2))
}

#[no_mangle]
pub extern "C" fn glEvalPoint1(i: GLint) {
    with_ctx((), |c| c.eval_point1(i))
}

#[no_mangle]
pub extern "C" fn glEvalPoint2(i: GLint, j: GLint) {
    with_ctx((), |c| c.eval_point2(i, j))
}
