//! The texture object namespace (GL 1.5 §3.8.12), shared between contexts
//! created with a share list: names reserved by glGenTextures, objects
//! created at their first glBindTexture, deleted by glDeleteTextures.

use std::collections::HashMap;
use std::sync::Arc;

use parking_lot::Mutex;

use super::object::TexObject;

/// Names and objects. A reserved name that was never bound maps to None.
#[derive(Default, Debug)]
pub struct Namespace {
    objects: HashMap<u32, Option<Arc<TexObject>>>,
    /// Next candidate for glGenTextures.
    next: u32,
}

/// A namespace as contexts hold it.
pub type SharedNamespace = Arc<Mutex<Namespace>>;

impl Namespace {
    pub fn new_shared() -> SharedNamespace {
        Arc::new(Mutex::new(Namespace {
            objects: HashMap::new(),
            next: 1,
        }))
    }

    /// glGenTextures: `n` names unused so far (reserved, not yet objects).
    pub fn gen(&mut self, n: usize) -> Vec<u32> {
        crate::names::reserve(&mut self.objects, &mut self.next, n)
    }

    /// glIsTexture: a name that names an object (bound at least once).
    pub fn is_texture(&self, name: u32) -> bool {
        matches!(self.objects.get(&name), Some(Some(_)))
    }

    pub fn get(&self, name: u32) -> Option<&Arc<TexObject>> {
        self.objects.get(&name)?.as_ref()
    }

    pub fn get_mut(&mut self, name: u32) -> Option<&mut Arc<TexObject>> {
        self.objects.get_mut(&name)?.as_mut()
    }

    /// Makes `name` an object of `obj`'s target (glBindTexture of an
    /// unused or reserved name).
    pub fn insert(&mut self, name: u32, obj: TexObject) {
        self.objects.insert(name, Some(Arc::new(obj)));
    }

    /// glDeleteTextures for one name: frees it (unknown names are ignored).
    pub fn delete(&mut self, name: u32) {
        self.objects.remove(&name);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::texture::object::TexTarget;

    #[test]
    fn gen_bind_delete() {
        let ns = Namespace::new_shared();
        let mut ns = ns.lock();
        let a = ns.gen(3);
        assert_eq!(a, vec![1, 2, 3]);
        assert!(!ns.is_texture(1), "reserved, not yet an object");
        ns.insert(7, TexObject::new(TexTarget::T2D));
        assert!(ns.is_texture(7));
        assert_eq!(ns.gen(5), vec![4, 5, 6, 8, 9], "names in use are skipped");
        ns.delete(7);
        assert!(!ns.is_texture(7));
        ns.delete(12345);
    }
}
