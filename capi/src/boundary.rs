//! The FFI boundary: the thread-local current context, and the wrapper every
//! gl* entry point goes through. No panic crosses this line: a panic inside
//! softgl is caught, recorded as GL_INVALID_OPERATION (the context may be in
//! an unknown state, but the host process lives) and a default is returned.

use std::cell::Cell;
use std::panic::{catch_unwind, AssertUnwindSafe};

use crate::osmesa::OsmesaContext;
use sgl::{Context, Error};

thread_local! {
    /// The context current on this thread (OSMesa semantics: one per thread).
    static CURRENT: Cell<*mut OsmesaContext> = const { Cell::new(std::ptr::null_mut()) };
}

#[inline(always)]
pub(crate) fn current_ptr() -> *mut OsmesaContext {
    CURRENT.with(|c| c.get())
}

pub(crate) fn set_current(p: *mut OsmesaContext) {
    CURRENT.with(|c| c.set(p))
}

/// Runs `f` on the current GL context. With no current context nothing
/// happens and `default` is returned (GL: commands without a context have
/// no effect). Always inlined: the immediate-mode entry points are called
/// per vertex.
#[inline(always)]
pub(crate) fn with_ctx<R>(default: R, f: impl FnOnce(&mut Context) -> R) -> R {
    let p = current_ptr();
    if p.is_null() {
        return default;
    }
    // SAFETY: `p` was set by OSMesaMakeCurrent on this thread from a live
    // context; OSMesaDestroyContext clears it before freeing. GL calls do not
    // nest, so this is the only live reference.
    let osm = unsafe { &mut *p };
    let Some(ctx) = osm.gl.as_mut() else {
        return default;
    };
    guarded(ctx, default, f)
}

/// Runs `f` on `ctx` with a caught panic recorded as GL_INVALID_OPERATION.
#[inline(always)]
fn guarded<R>(ctx: &mut Context, default: R, f: impl FnOnce(&mut Context) -> R) -> R {
    match catch_unwind(AssertUnwindSafe(|| f(ctx))) {
        Ok(r) => r,
        Err(_) => {
            ctx.record_error(Error::InvalidOperation);
            default
        }
    }
}

/// For the per-vertex calls (glVertex, glColor, glNormal): `fast` runs
/// first, outside `catch_unwind` (whose closure call is a measurable part
/// of a per-vertex call), and must therefore be a function that cannot
/// panic — the core's `*_fast` methods. When it declines (returns false),
/// `f`, the full command, runs as [`with_ctx`] would run it.
#[inline(always)]
pub(crate) fn with_ctx_fast(fast: impl FnOnce(&mut Context) -> bool, f: impl FnOnce(&mut Context)) {
    let p = current_ptr();
    if p.is_null() {
        return;
    }
    // SAFETY: as in `with_ctx`.
    let osm = unsafe { &mut *p };
    let Some(ctx) = osm.gl.as_mut() else {
        return;
    };
    if !fast(ctx) {
        guarded(ctx, (), f)
    }
}

/// Runs a command that display lists compile (GL 1.5 §5.4). While a list
/// is being built the core records the command itself, so an error that
/// reaches here came from decoding its arguments (a bad enum): it is
/// compiled too and raised when the list executes ([`Context::command_error`]).
#[inline]
pub(crate) fn run(f: impl FnOnce(&mut Context) -> Result<(), Error>) {
    with_ctx((), |c| {
        if let Err(e) = f(c) {
            c.command_error(e)
        }
    })
}

/// Runs a command that is executed immediately even while a display list
/// is being built (§5.4: glGen*, glDelete*, glGet*, glIs*, client state,
/// glPixelStore, glReadPixels, glFlush, glFinish …): its error is raised now.
#[inline]
pub(crate) fn run_now(f: impl FnOnce(&mut Context) -> Result<(), Error>) {
    with_ctx((), |c| {
        if let Err(e) = f(c) {
            c.record_error(e)
        }
    })
}

/// Checks for an open glBegin first (as Mesa does, before any enum is
/// decoded). While a display list is being built in GL_COMPILE mode no
/// glBegin is open, so nothing is rejected at compile time.
#[inline]
fn outside(
    c: &mut Context,
    f: impl FnOnce(&mut Context) -> Result<(), Error>,
) -> Result<(), Error> {
    if c.in_begin_end() {
        return Err(Error::InvalidOperation);
    }
    f(c)
}

/// [`run`] for a command that is illegal between glBegin and glEnd.
#[inline]
pub(crate) fn run_outside(f: impl FnOnce(&mut Context) -> Result<(), Error>) {
    with_ctx((), |c| {
        if let Err(e) = outside(c, f) {
            c.command_error_outside(e)
        }
    })
}

/// [`run_now`] for a command that is illegal between glBegin and glEnd.
#[inline]
pub(crate) fn run_outside_now(f: impl FnOnce(&mut Context) -> Result<(), Error>) {
    run_now(|c| outside(c, f))
}

/// Like [`run`] for commands that return a value; `default` on error.
#[inline]
pub(crate) fn run_ret<R: Copy>(default: R, f: impl FnOnce(&mut Context) -> Result<R, Error>) -> R {
    with_ctx(default, |c| match f(c) {
        Ok(v) => v,
        Err(e) => {
            c.record_error(e);
            default
        }
    })
}

/// What every not-yet-implemented entry point does: GL_INVALID_OPERATION
/// (never a silent success). The README's feature table lists these.
#[cold]
pub(crate) fn missing() {
    with_ctx((), |c| c.record_error(Error::InvalidOperation))
}

/// Builds a mutable slice from a C pointer; NULL gives None.
///
/// # Safety
/// `p` must be NULL or point to `n` writable `T`s.
#[inline]
pub(crate) unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if p.is_null() {
        None
    } else {
        // SAFETY: caller's contract.
        Some(unsafe { std::slice::from_raw_parts_mut(p, n) })
    }
}

/// Reads `n` values from a C array; None for NULL.
///
/// # Safety
/// `p` is NULL or points to at least `n` readable values.
pub(crate) unsafe fn read_vec<T: Copy>(p: *const T, n: usize) -> Option<Vec<T>> {
    if p.is_null() {
        None
    } else {
        // SAFETY: non-NULL, and the caller promises n readable values.
        Some(unsafe { std::slice::from_raw_parts(p, n) }.to_vec())
    }
}

/// Runs query `q` (illegal between glBegin and glEnd, which is checked
/// first) and writes its values to `out`, each converted by `conv`.
///
/// # Safety
/// `out` is NULL or has room for every value the query returns.
pub(crate) unsafe fn query_into<T, S>(
    out: *mut T,
    q: impl FnOnce(&mut Context) -> Result<Vec<S>, Error>,
    conv: impl Fn(S) -> T,
) {
    run_now(|c| {
        if c.in_begin_end() {
            return Err(Error::InvalidOperation);
        }
        let v = q(c)?;
        // SAFETY: forwarded caller contract.
        if let Some(o) = unsafe { slice_mut(out, v.len()) } {
            for (d, s) in o.iter_mut().zip(v) {
                *d = conv(s);
            }
        }
        Ok(())
    })
}
