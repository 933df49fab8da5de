//! Name allocation shared by the object namespaces that reserve names
//! before the objects exist (glGenTextures §3.8.12, glGenBuffers §2.9).

use std::collections::hash_map::{Entry, HashMap};

/// `n` names not in `objects`, from `*next` upward (0 is never a name),
/// each reserved as `None` (a name without an object yet).
pub(crate) fn reserve<T>(
    objects: &mut HashMap<u32, Option<T>>,
    next: &mut u32,
    n: usize,
) -> Vec<u32> {
    let mut out = Vec::with_capacity(n);
    while out.len() < n {
        let name = (*next).max(1);
        *next = name.wrapping_add(1);
        if let Entry::Vacant(e) = objects.entry(name) {
            e.insert(None);
            out.push(name);
        }
    }
    out
}
