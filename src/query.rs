//! Occlusion query objects (GL 1.5 §4.1.7, §6.1.12): names, results, and
//! the samples-passed counter that queued draws add to.

use std::collections::BTreeMap;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;

/// GL_QUERY_COUNTER_BITS (as llvmpipe reports).
pub const COUNTER_BITS: i32 = 64;

/// Slots of a counter: fragments of different tiles mostly land in
/// different slots (cache lines), so the rasterizer's threads, which own
/// whole tiles, rarely contend for one.
const SLOTS: usize = 16;

#[derive(Debug, Default)]
#[repr(align(64))]
struct Slot(AtomicU64);

/// The samples-passed counter of one BeginQuery/EndQuery pair, shared with
/// the fragment state of the draws issued while it is active; tiles add
/// the fragments that pass to it. Equal only to itself.
#[derive(Clone, Debug, Default)]
pub struct SampleCounter(Arc<[Slot; SLOTS]>);

impl SampleCounter {
    /// Adds `n` passed samples of the tile whose colour buffer is `tile`:
    /// the buffer's address picks the slot (a Fibonacci hash of it).
    /// (A u64 cannot overflow in practice: at 10^10 fragments a second it
    /// takes 58 years.)
    #[inline]
    pub fn add(&self, n: u64, tile: &[u32]) {
        let h = (tile.as_ptr() as usize as u64 >> 6).wrapping_mul(0x9E37_79B9_7F4A_7C15);
        let i = (h >> 60) as usize % SLOTS;
        // Relaxed: the total is read only after the rasterizer's threads
        // have been joined (a flush), which orders every addition before it.
        self.0[i].0.fetch_add(n, Ordering::Relaxed);
    }

    /// The count so far (saturating at 2^64 − 1, as §4.1.7 recommends).
    pub fn get(&self) -> u64 {
        self.0
            .iter()
            .fold(0u64, |t, s| t.saturating_add(s.0.load(Ordering::Relaxed)))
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
        q.counter(2).unwrap().add(5, &[0]);
        assert_eq!(q.counter(2).unwrap().get(), 5);
        q.delete(2);
        assert!(q.active.is_none() && !q.is_query(2));
        assert_eq!(q.gen(2), Some(vec![4, 5]));
        q.begin(100);
        assert_eq!(q.gen(1), Some(vec![101]));
    }

    #[test]
    fn counter_sums_threads_and_saturates() {
        let c = SampleCounter::default();
        std::thread::scope(|s| {
            for _ in 0..20 {
                s.spawn(|| {
                    let tile = vec![0u32; 64];
                    (0..1000).for_each(|_| c.add(1, &tile))
                });
            }
        });
        assert_eq!(c.get(), 20_000);
        // The slots' sum saturates.
        let big = SampleCounter::default();
        big.0[0].0.store(u64::MAX - 1, Ordering::Relaxed);
        big.0[3].0.store(5, Ordering::Relaxed);
        assert_eq!(big.get(), u64::MAX);
        assert!(c != SampleCounter::default() && c == c.clone());
    }
}
