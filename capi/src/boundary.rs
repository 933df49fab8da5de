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

/// The current context of the thread that owns the [`cache`], read without
/// the thread-local: in the shared library `CURRENT` is a general-dynamic
/// thread-local, so every read is a `__tls_get_addr` call, a measurable
/// part of a glVertex or glColor call.
#[cfg(all(target_arch = "x86_64", target_os = "linux"))]
mod cache {
    use super::OsmesaContext;
    use std::sync::atomic::{AtomicPtr, AtomicUsize, Ordering};

    /// The thread pointer of the owning thread, 0 when no thread owns the
    /// cache. Only the owner writes [`CTX`], and only the owner reads it
    /// (a thread reads it after seeing its own thread pointer here), so
    /// `CTX` is never read across threads.
    static OWNER: AtomicUsize = AtomicUsize::new(0);
    /// The owner's current context (what its `CURRENT` holds).
    static CTX: AtomicPtr<OsmesaContext> = AtomicPtr::new(std::ptr::null_mut());

    thread_local! {
        /// Releases the cache when its owner thread exits, before the
        /// thread's thread pointer can be reused by a new thread.
        static RELEASE: Release = const { Release };
    }

    struct Release;

    impl Drop for Release {
        fn drop(&mut self) {
            let _ =
                OWNER.compare_exchange(thread_pointer(), 0, Ordering::AcqRel, Ordering::Relaxed);
        }
    }

    /// This thread's thread pointer (%fs:0 holds the address of the
    /// thread control block itself in the x86-64 TLS ABI): distinct for
    /// all live threads.
    #[inline(always)]
    fn thread_pointer() -> usize {
        let tp: usize;
        // SAFETY: reads the thread pointer's self-reference at %fs:0,
        // which the x86-64 TLS ABI guarantees for every thread.
        unsafe {
            std::arch::asm!("mov {}, fs:0", out(reg) tp, options(nostack, readonly, preserves_flags, pure))
        };
        tp
    }

    /// The current context when this thread owns the cache.
    #[inline(always)]
    pub(super) fn get() -> Option<*mut OsmesaContext> {
        if OWNER.load(Ordering::Relaxed) == thread_pointer() {
            Some(CTX.load(Ordering::Relaxed))
        } else {
            None
        }
    }

    /// Keeps the cache equal to this thread's `CURRENT` (`p`) when it owns
    /// it, takes it when it is free and `p` is a context, and gives it up
    /// when `p` is NULL.
    pub(super) fn set(p: *mut OsmesaContext) {
        let me = thread_pointer();
        let owner = OWNER.load(Ordering::Acquire);
        if owner == me {
            if p.is_null() {
                OWNER.store(0, Ordering::Release);
            } else {
                CTX.store(p, Ordering::Relaxed);
            }
        } else if owner == 0 && !p.is_null() {
            // The release at thread exit must be registered before the
            // cache is taken (not possible while this thread is exiting).
            if RELEASE.try_with(|_| ()).is_err() {
                return;
            }
            // Claimed first: until then another thread may own and write CTX.
            if OWNER
                .compare_exchange(0, me, Ordering::AcqRel, Ordering::Relaxed)
                .is_ok()
            {
                CTX.store(p, Ordering::Relaxed);
            }
        }
    }
}

#[inline(always)]
pub(crate) fn current_ptr() -> *mut OsmesaContext {
    #[cfg(all(target_arch = "x86_64", target_os = "linux"))]
    if let Some(p) = cache::get() {
        return p;
    }
    CURRENT.with(|c| c.get())
}

pub(crate) fn set_current(p: *mut OsmesaContext) {
    CURRENT.with(|c| c.set(p));
    #[cfg(all(target_arch = "x86_64", target_os = "linux"))]
    cache::set(p)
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
/// panic — the core's `*_fast` methods. When there is no context or `fast`
/// declines (returns false, having done nothing), `slow` runs: the full
/// command through [`with_ctx`], kept out of line (`#[cold]`, see
/// `immediate.rs`) so that the fast path keeps its arguments in registers.
#[inline(always)]
pub(crate) fn with_ctx_fast(fast: impl FnOnce(&mut Context) -> bool, slow: impl FnOnce()) {
    let p = current_ptr();
    if !p.is_null() {
        // SAFETY: as in `with_ctx`.
        let osm = unsafe { &mut *p };
        if let Some(ctx) = osm.gl.as_mut() {
            if fast(ctx) {
                return;
            }
        }
    }
    slow()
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
