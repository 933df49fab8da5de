//! Buffer object commands (GL 1.5 §2.9): names, bindings, data, mapping
//! and queries. The objects themselves are in `src/buffer.rs`.

use std::sync::Arc;

use crate::buffer::{Binding, BufferAccess, BufferObject, BufferParam, BufferTarget, BufferUsage};
use crate::context::Context;
use crate::error::{Error, GlResult};
use crate::gl::*;

impl Context {
    fn binding(&self, target: BufferTarget) -> &Binding {
        match target {
            BufferTarget::Array => &self.arrays.array_buffer,
            BufferTarget::ElementArray => &self.arrays.element_buffer,
        }
    }

    /// The object bound to `target`; GL_INVALID_OPERATION for name 0.
    fn bound(&self, target: BufferTarget) -> GlResult<Arc<BufferObject>> {
        self.binding(target).clone().ok_or(Error::InvalidOperation)
    }

    /// GL_INVALID_OPERATION when no buffer object is bound to `target`.
    /// The C entry points check this before their other arguments (the
    /// spec gives no order; Mesa looks the buffer up first).
    pub fn require_bound_buffer(&self, target: BufferTarget) -> GlResult {
        self.bound(target).map(|_| ())
    }

    /// glGenBuffers: GL_INVALID_VALUE for a negative n.
    pub fn gen_buffers(&mut self, n: i32) -> GlResult<Vec<u32>> {
        self.outside_begin_end()?;
        if n < 0 {
            return Err(Error::InvalidValue);
        }
        Ok(self.buf_ns.lock().gen(n as usize))
    }

    /// glBindBuffer: binds `name` (0: none), creating the object at its
    /// first binding.
    pub fn bind_buffer(&mut self, target: BufferTarget, name: u32) -> GlResult {
        self.outside_begin_end()?;
        let obj = (name != 0).then(|| self.buf_ns.lock().bind(name));
        match target {
            BufferTarget::Array => self.arrays.array_buffer = obj,
            BufferTarget::ElementArray => self.arrays.element_buffer = obj,
        }
        Ok(())
    }

    /// glDeleteBuffers: deletes the named objects and resets every binding
    /// of them in this context to 0, the arrays' included (§2.9). Unknown
    /// names and 0 are ignored.
    pub fn delete_buffers(&mut self, names: &[u32]) -> GlResult {
        self.outside_begin_end()?;
        let mut ns = self.buf_ns.lock();
        for &name in names.iter().filter(|&&n| n != 0) {
            if let Some(obj) = ns.delete(name) {
                let is = |b: &Binding| b.as_ref().is_some_and(|o| Arc::ptr_eq(o, &obj));
                let a = &mut self.arrays;
                if is(&a.array_buffer) {
                    a.array_buffer = None;
                }
                if is(&a.element_buffer) {
                    a.element_buffer = None;
                }
                for arr in a.all_mut() {
                    if is(&arr.buffer) {
                        arr.buffer = None;
                    }
                }
            }
        }
        Ok(())
    }

    /// glIsBuffer.
    pub fn is_buffer(&self, name: u32) -> GlResult<bool> {
        self.outside_begin_end()?;
        Ok(name != 0 && self.buf_ns.lock().is_buffer(name))
    }

    /// glBufferData: `size` bytes, from `data` when given (which must hold
    /// them: GL_INVALID_VALUE otherwise). GL_INVALID_VALUE for a negative
    /// size, GL_OUT_OF_MEMORY when the store cannot be allocated.
    pub fn buffer_data(
        &mut self,
        target: BufferTarget,
        size: isize,
        data: Option<&[u8]>,
        usage: BufferUsage,
    ) -> GlResult {
        self.outside_begin_end()?;
        if size < 0 || data.is_some_and(|d| d.len() < size as usize) {
            return Err(Error::InvalidValue);
        }
        self.bound(target)?.set_data(size as usize, data, usage)
    }

    /// glBufferSubData: GL_INVALID_VALUE for a negative offset or a range
    /// past the store, GL_INVALID_OPERATION while mapped.
    pub fn buffer_sub_data(
        &mut self,
        target: BufferTarget,
        offset: isize,
        data: &[u8],
    ) -> GlResult {
        self.outside_begin_end()?;
        if offset < 0 {
            return Err(Error::InvalidValue);
        }
        self.bound(target)?.sub_data(offset as usize, data)
    }

    /// glGetBufferSubData: the same errors as glBufferSubData.
    pub fn get_buffer_sub_data(
        &self,
        target: BufferTarget,
        offset: isize,
        size: isize,
    ) -> GlResult<Vec<u8>> {
        self.outside_begin_end()?;
        if offset < 0 || size < 0 {
            return Err(Error::InvalidValue);
        }
        self.bound(target)?
            .get_sub_data(offset as usize, size as usize)
    }

    /// glMapBuffer: the address of the whole store (a copy of it for
    /// GL_READ_ONLY, so writes through that pointer are discarded).
    /// GL_INVALID_OPERATION when already mapped or no buffer is bound.
    ///
    /// The pointer is valid until glUnmapBuffer, glBufferData or
    /// glDeleteBuffers; writing through it is the caller's (unsafe)
    /// business. Rust callers can use [`Context::with_mapped_buffer`].
    pub fn map_buffer(&mut self, target: BufferTarget, access: BufferAccess) -> GlResult<*mut u8> {
        self.outside_begin_end()?;
        self.bound(target)?.map(access)
    }

    /// glUnmapBuffer: GL_INVALID_OPERATION when not mapped.
    pub fn unmap_buffer(&mut self, target: BufferTarget) -> GlResult<bool> {
        self.outside_begin_end()?;
        self.bound(target)?.unmap()
    }

    /// Runs `f` on the bytes of the mapping of the buffer bound to
    /// `target` (the safe way to use a mapping from Rust).
    /// GL_INVALID_OPERATION when it is not mapped.
    pub fn with_mapped_buffer<R>(
        &mut self,
        target: BufferTarget,
        f: impl FnOnce(&mut [u8]) -> R,
    ) -> GlResult<R> {
        let b = self.bound(target)?;
        let mut s = b.store.write();
        let bytes = s.mapped_bytes().ok_or(Error::InvalidOperation)?;
        Ok(f(bytes))
    }

    /// glGetBufferParameteriv.
    pub fn get_buffer_parameter(&self, target: BufferTarget, p: BufferParam) -> GlResult<i32> {
        self.outside_begin_end()?;
        Ok(self.bound(target)?.param(p))
    }

    /// glGetBufferPointerv(GL_BUFFER_MAP_POINTER): the mapping's address,
    /// or NULL. GL_INVALID_ENUM for another pname.
    pub fn get_buffer_pointer(&self, target: BufferTarget, pname: u32) -> GlResult<*mut u8> {
        self.outside_begin_end()?;
        if pname != GL_BUFFER_MAP_POINTER {
            return Err(Error::InvalidEnum);
        }
        Ok(self.bound(target)?.store.write().map_pointer())
    }
}
