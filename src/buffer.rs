//! Buffer objects (GL 1.5 §2.9): names, data stores, mapping, and the
//! namespace that contexts created with a share list have in common.
//!
//! An object is an `Arc<BufferObject>`; its store sits behind a read-write
//! lock so that a draw can read several arrays of one buffer at once (read
//! guards taken recursively) while glBufferSubData of another context
//! sharing it waits. Bindings (ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER, each
//! vertex array's buffer binding) hold the `Arc`, so an object deleted in
//! one context stays alive for another context that still has it bound
//! (§2.9: "bindings to that buffer in other contexts … are not affected").

use std::collections::HashMap;
use std::sync::Arc;

use parking_lot::{Mutex, RwLock};

use crate::error::{Error, GlResult};
use crate::gl::*;

crate::enums::gl_enum!(
    /// The targets of glBindBuffer (GL 1.5 §2.9).
    BufferTarget { Array = GL_ARRAY_BUFFER, ElementArray = GL_ELEMENT_ARRAY_BUFFER }
);

crate::enums::gl_enum!(
    /// glBufferData usage hints (§2.9); they do not change behaviour.
    BufferUsage {
        StreamDraw = GL_STREAM_DRAW, StreamRead = GL_STREAM_READ, StreamCopy = GL_STREAM_COPY,
        StaticDraw = GL_STATIC_DRAW, StaticRead = GL_STATIC_READ, StaticCopy = GL_STATIC_COPY,
        DynamicDraw = GL_DYNAMIC_DRAW, DynamicRead = GL_DYNAMIC_READ, DynamicCopy = GL_DYNAMIC_COPY,
    }
);

crate::enums::gl_enum!(
    /// glMapBuffer access modes.
    BufferAccess { ReadOnly = GL_READ_ONLY, WriteOnly = GL_WRITE_ONLY, ReadWrite = GL_READ_WRITE }
);

crate::enums::gl_enum!(
    /// glGetBufferParameteriv parameters (table 2.6).
    BufferParam {
        Size = GL_BUFFER_SIZE, Usage = GL_BUFFER_USAGE, Access = GL_BUFFER_ACCESS,
        Mapped = GL_BUFFER_MAPPED,
    }
);

/// The data store and state of one buffer object (tables 2.6–2.8).
#[derive(Debug)]
pub struct Store {
    pub data: Vec<u8>,
    pub usage: BufferUsage,
    pub access: BufferAccess,
    /// Set while mapped. A READ_ONLY mapping hands out a copy of the data
    /// (`shadow`), so writes through it cannot reach the store: the access
    /// mode is enforced (§2.9 leaves such writes undefined).
    pub mapped: bool,
    shadow: Option<Vec<u8>>,
}

impl Store {
    fn new() -> Self {
        Store {
            data: Vec::new(),
            usage: BufferUsage::StaticDraw,
            access: BufferAccess::ReadWrite,
            mapped: false,
            shadow: None,
        }
    }

    /// The address glMapBuffer returned, or 0 when unmapped.
    pub fn map_pointer(&mut self) -> *mut u8 {
        if !self.mapped {
            return std::ptr::null_mut();
        }
        match &mut self.shadow {
            Some(s) => s.as_mut_ptr(),
            None => self.data.as_mut_ptr(),
        }
    }

    /// The bytes the mapping exposes (the shadow copy for READ_ONLY).
    pub fn mapped_bytes(&mut self) -> Option<&mut [u8]> {
        if !self.mapped {
            return None;
        }
        Some(match &mut self.shadow {
            Some(s) => &mut s[..],
            None => &mut self.data[..],
        })
    }

    fn unmap(&mut self) {
        self.mapped = false;
        self.shadow = None;
    }
}

/// A buffer object: its name and its store.
#[derive(Debug)]
pub struct BufferObject {
    pub name: u32,
    pub store: RwLock<Store>,
}

impl BufferObject {
    /// Whether the store is mapped (sourcing data from it is then
    /// GL_INVALID_OPERATION, §2.9.1).
    pub fn is_mapped(&self) -> bool {
        self.store.read_recursive().mapped
    }

    /// glBufferData: replaces the store with `size` bytes, `data` copied
    /// in (zeros without data), unmapping it (§2.9, table 2.7).
    pub fn set_data(&self, size: usize, data: Option<&[u8]>, usage: BufferUsage) -> GlResult {
        let mut v = Vec::new();
        v.try_reserve_exact(size).map_err(|_| Error::OutOfMemory)?;
        match data {
            Some(d) => {
                v.extend_from_slice(&d[..size.min(d.len())]);
                v.resize(size, 0);
            }
            None => v.resize(size, 0),
        }
        let mut s = self.store.write();
        s.unmap();
        s.data = v;
        s.usage = usage;
        s.access = BufferAccess::ReadWrite;
        Ok(())
    }

    /// glBufferSubData: GL_INVALID_VALUE outside the store,
    /// GL_INVALID_OPERATION while mapped.
    pub fn sub_data(&self, offset: usize, data: &[u8]) -> GlResult {
        let mut s = self.store.write();
        let end = offset.checked_add(data.len()).ok_or(Error::InvalidValue)?;
        if end > s.data.len() {
            return Err(Error::InvalidValue);
        }
        if s.mapped {
            return Err(Error::InvalidOperation);
        }
        s.data[offset..end].copy_from_slice(data);
        Ok(())
    }

    /// glGetBufferSubData: the same errors as glBufferSubData.
    pub fn get_sub_data(&self, offset: usize, size: usize) -> GlResult<Vec<u8>> {
        let s = self.store.read_recursive();
        let end = offset.checked_add(size).ok_or(Error::InvalidValue)?;
        if end > s.data.len() {
            return Err(Error::InvalidValue);
        }
        if s.mapped {
            return Err(Error::InvalidOperation);
        }
        Ok(s.data[offset..end].to_vec())
    }

    /// glMapBuffer: GL_INVALID_OPERATION when already mapped; the address
    /// of the mapping (never NULL, also for an empty store).
    pub fn map(&self, access: BufferAccess) -> GlResult<*mut u8> {
        let mut s = self.store.write();
        if s.mapped {
            return Err(Error::InvalidOperation);
        }
        if access == BufferAccess::ReadOnly {
            let mut copy = Vec::new();
            copy.try_reserve_exact(s.data.len().max(1))
                .map_err(|_| Error::OutOfMemory)?;
            copy.extend_from_slice(&s.data);
            s.shadow = Some(copy);
        }
        s.mapped = true;
        s.access = access;
        let p = s.map_pointer();
        // An empty Vec's pointer is dangling but non-null: a valid
        // zero-length mapping.
        Ok(p)
    }

    /// glUnmapBuffer: GL_INVALID_OPERATION when not mapped; TRUE (the
    /// store cannot be corrupted here).
    pub fn unmap(&self) -> GlResult<bool> {
        let mut s = self.store.write();
        if !s.mapped {
            return Err(Error::InvalidOperation);
        }
        s.unmap();
        Ok(true)
    }

    /// glGetBufferParameteriv.
    pub fn param(&self, p: BufferParam) -> i32 {
        let s = self.store.read_recursive();
        match p {
            BufferParam::Size => s.data.len().min(i32::MAX as usize) as i32,
            BufferParam::Usage => s.usage.gl() as i32,
            BufferParam::Access => s.access.gl() as i32,
            BufferParam::Mapped => s.mapped as i32,
        }
    }
}

/// Buffer names and objects; a reserved name that was never bound maps
/// to None (§2.9: names from glGenBuffers become objects when first bound).
#[derive(Debug)]
pub struct BufferNamespace {
    objects: HashMap<u32, Option<Arc<BufferObject>>>,
    next: u32,
}

/// A buffer namespace as contexts hold it.
pub type SharedBuffers = Arc<Mutex<BufferNamespace>>;

impl BufferNamespace {
    pub fn new_shared() -> SharedBuffers {
        Arc::new(Mutex::new(BufferNamespace {
            objects: HashMap::new(),
            next: 1,
        }))
    }

    /// glGenBuffers: `n` names unused so far.
    pub fn gen(&mut self, n: usize) -> Vec<u32> {
        crate::names::reserve(&mut self.objects, &mut self.next, n)
    }

    /// glIsBuffer: a name that names an object.
    pub fn is_buffer(&self, name: u32) -> bool {
        matches!(self.objects.get(&name), Some(Some(_)))
    }

    /// The object of `name`, created if the name is unused or only
    /// reserved (glBindBuffer, §2.9).
    pub fn bind(&mut self, name: u32) -> Arc<BufferObject> {
        let slot = self.objects.entry(name).or_insert(None);
        slot.get_or_insert_with(|| {
            Arc::new(BufferObject {
                name,
                store: RwLock::new(Store::new()),
            })
        })
        .clone()
    }

    /// glDeleteBuffers for one name; returns the object it named. A
    /// mapped object is unmapped (not an error, §2.9).
    pub fn delete(&mut self, name: u32) -> Option<Arc<BufferObject>> {
        let obj = self.objects.remove(&name)??;
        obj.store.write().unmap();
        Some(obj)
    }
}

/// One per-context buffer binding point.
pub type Binding = Option<Arc<BufferObject>>;

/// The name of a binding (0 for none).
pub fn binding_name(b: &Binding) -> u32 {
    b.as_ref().map_or(0, |o| o.name)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gen_bind_delete() {
        let ns = BufferNamespace::new_shared();
        let mut ns = ns.lock();
        assert_eq!(ns.gen(2), vec![1, 2]);
        assert!(!ns.is_buffer(1));
        let b = ns.bind(1);
        assert!(ns.is_buffer(1));
        assert!(Arc::ptr_eq(&b, &ns.bind(1)));
        assert_eq!(ns.gen(1), vec![3]);
        assert!(ns.delete(1).is_some());
        assert!(!ns.is_buffer(1));
        assert!(ns.delete(2).is_none());
    }

    #[test]
    fn data_sub_data_map() {
        let ns = BufferNamespace::new_shared();
        let b = ns.lock().bind(5);
        b.set_data(4, Some(&[1, 2, 3, 4]), BufferUsage::DynamicDraw)
            .unwrap();
        assert_eq!(b.sub_data(3, &[9, 9]), Err(Error::InvalidValue));
        b.sub_data(2, &[7]).unwrap();
        assert_eq!(b.get_sub_data(0, 4).unwrap(), vec![1, 2, 7, 4]);
        let p = b.map(BufferAccess::ReadOnly).unwrap();
        assert!(!p.is_null());
        assert_eq!(b.map(BufferAccess::ReadOnly), Err(Error::InvalidOperation));
        assert_eq!(b.sub_data(0, &[0]), Err(Error::InvalidOperation));
        // A READ_ONLY mapping is a copy: writes to it are discarded.
        b.store.write().mapped_bytes().unwrap()[0] = 42;
        assert_eq!(b.param(BufferParam::Mapped), 1);
        assert_eq!(b.param(BufferParam::Access), GL_READ_ONLY as i32);
        assert_eq!(b.unmap(), Ok(true));
        assert_eq!(b.unmap(), Err(Error::InvalidOperation));
        assert_eq!(b.get_sub_data(0, 1).unwrap(), vec![1]);
        b.map(BufferAccess::WriteOnly).unwrap();
        b.store.write().mapped_bytes().unwrap()[0] = 42;
        b.unmap().unwrap();
        assert_eq!(b.get_sub_data(0, 1).unwrap(), vec![42]);
        // glBufferData unmaps and resets the access.
        b.map(BufferAccess::WriteOnly).unwrap();
        b.set_data(2, None, BufferUsage::StreamRead).unwrap();
        assert_eq!(b.param(BufferParam::Mapped), 0);
        assert_eq!(b.param(BufferParam::Access), GL_READ_WRITE as i32);
        assert_eq!(b.param(BufferParam::Size), 2);
        assert_eq!(b.param(BufferParam::Usage), GL_STREAM_READ as i32);
    }
}
