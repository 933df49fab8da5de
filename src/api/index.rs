//! The colour-index calls of an RGBA-only implementation (GL 1.5 §2.7,
//! §4.2.2): glIndex sets the current index and glIndexMask the index write
//! mask; both are state only, queryable, saved by glPushAttrib and
//! compiled into display lists, since no colour-index buffer exists.

use crate::context::Context;
use crate::dlist::compile;
use crate::error::GlResult;

impl Context {
    /// glIndex{sifd ub}[v]: the current colour index (integer forms convert
    /// to float unchanged). Legal between glBegin and glEnd.
    pub fn index(&mut self, c: f32) {
        compile!(self, |g| g.index(c));
        self.st.current.index = c;
    }

    /// glIndexMask.
    pub fn index_mask(&mut self, mask: u32) -> GlResult {
        compile!(self, |c| c.index_mask(mask));
        self.outside_begin_end()?;
        self.st.color.index_mask = mask;
        Ok(())
    }
}
