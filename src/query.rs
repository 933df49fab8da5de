//! Occlusion query objects (GL 1.5 §4.1.7, §6.1.12): names, results, and
//! the samples-passed counter that queued draws add to.

use std::collections::BTreeMap;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;

/// GL_QUERY_COUNTER_BITS (as llvmpipe reports).
pub const COUNTER_BITS: i32 = 64;

/// The samples-passed counter of one BeginQuery/EndQuery pair, shared with
/// the fragment state of the draws issued while it is active; tiles add
/// the fragments that pass to it. Equal only to itself.
#[derive(Clone, Debug, Default)]
pub struct SampleCounter(Arc<AtomicU64>);

impl SampleCounter {
    /// Adds `n` passed samples (saturating, as §4.1.7 recommends).
    #[inline]
    pub fn add(&self, n: u64) {
        // Relaxed: the total is read only after the rasterizer's threads
        // have been joined (a flush), which orders every addition before it.
        let old = self.0.fetch_add(n, Ordering::Relaxed);
        if old.checked_add(n).is_none() {
            self.0.store(u64::MAX, Ordering::Relaxed);
        }
    }

    /// The count so far.
    pub fn get(&self) -> u64 {
        self.0.load(Ordering::Relaxed)
    }
}

impl PartialEq for SampleCounter {
    fn eq(&self, other: &Self) -> bool {
        Arc::ptr_eq(&self.0, &other.0)
    }
}

/// Query names and objects, and the active occlusion query.
#[derive(Debug, Default)]
pub struct Queries {
    /// Names in use: `None` for a name from glGenQueries that no
    /// glBeginQuery has used yet (not yet a query object), else the
    /// counter of its last query.
    names: BTreeMap<u32, Option<SampleCounter>>,
    /// The active GL_SAMPLES_PASSED query: its name and counter.
    pub active: Option<(u32, SampleCounter)>,
}

impl Queries {
    /// `n` unused names, marked used (glGenQueries).
    pub fn gen(&mut self, n: usize) -> Option<Vec<u32>> {
        // Names are 1..=u32::MAX.
        if n > u32::MAX as usize - self.names.len() {
            return None;
        }
        let mut out = Vec::new();
        out.try_reserve_exact(n).ok()?;
        let mut next = self
            .names
            .keys()
            .next_back()
            .map_or(1, |&k| k.wrapping_add(1));
        while out.len() < n {
            if next == 0 {
                next = 1;
            }
            if !self.names.contains_key(&next) {
                out.push(next);
            }
            next = next.wrapping_add(1);
        }
        for &id in &out {
            self.names.insert(id, None);
        }
        Some(out)
    }

    /// glDeleteQueries of one name; unused names and 0 are ignored. An
    /// active query ends (as in Mesa).
    pub fn delete(&mut self, id: u32) {
        if self.names.remove(&id).is_some() && self.active.as_ref().is_some_and(|a| a.0 == id) {
            self.active = None;
        }
    }

    /// Whether `id` names a query object (one glBeginQuery has used).
    pub fn is_query(&self, id: u32) -> bool {
        matches!(self.names.get(&id), Some(Some(_)))
    }

    /// Starts query `id` with a zero count; the caller has validated it.
    pub fn begin(&mut self, id: u32) {
        let c = SampleCounter::default();
        self.names.insert(id, Some(c.clone()));
        self.active = Some((id, c));
    }

    /// The counter of query object `id`, if it is one.
    pub fn counter(&self, id: u32) -> Option<&SampleCounter> {
        self.names.get(&id).and_then(|c| c.as_ref())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_and_objects() {
        let mut q = Queries::default();
        assert_eq!(q.gen(3), Some(vec![1, 2, 3]));
        assert!(!q.is_query(1), "a generated name is not an object yet");
        q.begin(2);
        assert!(q.is_query(2));
        q.counter(2).unwrap().add(5);
        assert_eq!(q.counter(2).unwrap().get(), 5);
        q.delete(2);
        assert!(q.active.is_none() && !q.is_query(2));
        assert_eq!(q.gen(2), Some(vec![4, 5]));
        q.begin(100);
        assert_eq!(q.gen(1), Some(vec![101]));
    }

    #[test]
    fn counter_saturates() {
        let c = SampleCounter::default();
        c.add(u64::MAX - 1);
        c.add(5);
        assert_eq!(c.get(), u64::MAX);
        assert!(c != SampleCounter::default() && c == c.clone());
    }
}
