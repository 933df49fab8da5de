//! Selection (GL 1.5 §5.2): the name stack, the hit flag with its depth
//! range, and the hit records of the selection array.
//!
//! The records are kept here and handed to the caller by glRenderMode
//! ("values are not guaranteed to be written into the selection array
//! until RenderMode is called"); the C layer copies them into the caller's
//! array then.

/// GL_MAX_NAME_STACK_DEPTH (Mesa's value; the spec asks for at least 64).
pub const MAX_NAME_STACK_DEPTH: usize = 64;

/// Selection state: the selection array's size and address, the name
/// stack, and the hit since the last record.
#[derive(Clone, Debug, Default)]
pub struct Selection {
    /// The size given to glSelectBuffer; None before the first call.
    pub size: Option<usize>,
    /// The address given to glSelectBuffer (GL_SELECTION_BUFFER_POINTER);
    /// opaque to the core, only the C layer writes through it.
    pub pointer: usize,
    /// The values written since selection mode was entered (≤ `size`).
    values: Vec<u32>,
    /// The values that would have been written: more than `size` means
    /// the overflow flag is set.
    count: usize,
    hits: i32,
    names: Vec<u32>,
    hit: Option<(f32, f32)>,
}

impl Selection {
    /// glSelectBuffer's effect (validated by the caller).
    pub fn set_buffer(&mut self, size: usize, pointer: usize) {
        *self = Selection {
            size: Some(size),
            pointer,
            ..Default::default()
        };
    }

    pub fn depth(&self) -> usize {
        self.names.len()
    }

    pub fn names(&self) -> &[u32] {
        &self.names
    }

    /// A primitive (or raster position) that hit, with the window z of
    /// one of its post-clipping vertices.
    pub fn hit(&mut self, z: f32) {
        self.hit = Some(match self.hit {
            None => (z, z),
            Some((lo, hi)) => (lo.min(z), hi.max(z)),
        });
    }

    fn write(&mut self, v: u32) {
        if self.count < self.size.unwrap_or(0) {
            self.values.push(v);
        }
        self.count += 1;
    }

    /// Writes the hit record if there was a hit since the last one
    /// (§5.2: on every name stack command and glRenderMode), as much of
    /// it as fits.
    pub fn flush_hit(&mut self) {
        let Some((lo, hi)) = self.hit.take() else {
            return;
        };
        self.write(self.names.len() as u32);
        self.write(depth_value(lo));
        self.write(depth_value(hi));
        for i in 0..self.names.len() {
            self.write(self.names[i]);
        }
        self.hits += 1;
    }

    /// glInitNames.
    pub fn init_names(&mut self) {
        self.flush_hit();
        self.names.clear();
    }

    /// glLoadName, validated: the stack is not empty.
    pub fn load_name(&mut self, name: u32) {
        self.flush_hit();
        if let Some(top) = self.names.last_mut() {
            *top = name;
        }
    }

    /// glPushName, validated: the stack is not full.
    pub fn push_name(&mut self, name: u32) {
        self.flush_hit();
        self.names.push(name);
    }

    /// glPopName, validated: the stack is not empty.
    pub fn pop_name(&mut self) {
        self.flush_hit();
        self.names.pop();
    }

    /// glRenderMode while selecting: the last record, then the number of
    /// records (−1 after an overflow) and the values; the array pointer,
    /// the overflow flag and the name stack are reset.
    pub fn finish(&mut self) -> (i32, Vec<u32>) {
        self.flush_hit();
        let n = if self.count > self.size.unwrap_or(0) {
            -1
        } else {
            self.hits
        };
        self.count = 0;
        self.hits = 0;
        self.names.clear();
        (n, std::mem::take(&mut self.values))
    }
}

/// A depth value of a hit record: z in [0, 1] times 2³² − 1, rounded to
/// the nearest unsigned integer (GL 1.5 §5.2). (Mesa 22.3 truncates a float
/// product with 2³² instead, one more for z > 0.5 and 0 for z = 1.)
pub fn depth_value(z: f32) -> u32 {
    let z = if z.is_nan() { 0.0 } else { z.clamp(0.0, 1.0) };
    (z as f64 * 4294967295.0).round() as u32
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn depth_values_span_the_unsigned_range() {
        assert_eq!(depth_value(0.0), 0);
        assert_eq!(depth_value(1.0), u32::MAX);
        assert_eq!(depth_value(0.5), 2147483648);
        assert_eq!(depth_value(0.25), 1073741824);
    }

    #[test]
    fn records_are_written_in_order_and_truncated_on_overflow() {
        let mut s = Selection::default();
        s.set_buffer(6, 0);
        s.push_name(7);
        s.hit(0.5);
        s.hit(0.25);
        s.push_name(9);
        // Names [7], z 0.25..0.5.
        s.hit(0.0);
        let (n, v) = s.finish();
        assert_eq!(n, -1);
        assert_eq!(v, vec![1, 1073741824, 2147483648, 7, 2, 0]);
        assert_eq!(s.depth(), 0);
        // The next session starts at the beginning of the array.
        s.hit(1.0);
        let (n, v) = s.finish();
        assert_eq!((n, v), (1, vec![0, u32::MAX, u32::MAX]));
    }
}
