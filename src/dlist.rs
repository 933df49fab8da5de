//! Display lists (GL 1.5 §5.4): the list namespace (shared by the contexts
//! of a share group), the list being built, and replay.
//!
//! A list is a sequence of [`Item`]s. The attribute calls that fill
//! glBegin/glEnd (vertex, colour, normal, texture coordinate) are stored as
//! plain values; every other compiled command is stored as a closure that
//! calls the same `Context` method with the arguments it was given, its
//! pointed-to data copied at compile time (§5.4: "pointers … are
//! dereferenced when the command is issued"). Replay therefore goes through
//! exactly the code an immediate call does, errors included: a compiled
//! command's errors are raised when the list is executed.
//!
//! Each compiled command starts with [`compile!`]: while a list is being
//! built it records the command and returns (GL_COMPILE) or records it and
//! runs it once (GL_COMPILE_AND_EXECUTE). While a recorded command runs, or a
//! list replays, recording is suppressed, so commands built from other
//! commands (glRect → glBegin …) are recorded once, as themselves, and
//! glCallList inside a list under construction is recorded as the call.
//! Commands the spec executes immediately (§5.4's list: glGen*, glDelete*,
//! client state, glPixelStore, glReadPixels, glFlush, glFinish, glGet*,
//! glIs* …) simply have no `compile!`.

use std::collections::BTreeMap;
use std::sync::Arc;

use parking_lot::Mutex;

use crate::context::Context;
use crate::error::{Error, GlResult};

/// GL_MAX_LIST_NESTING: deeper glCallList calls are ignored (§5.4).
pub const MAX_LIST_NESTING: u32 = 64;

/// A compiled command other than an attribute call.
pub type Op = Arc<dyn Fn(&mut Context) -> GlResult + Send + Sync>;

/// One compiled command.
#[derive(Clone)]
pub(crate) enum Item {
    Vertex([f32; 4]),
    Color([f32; 4]),
    Normal([f32; 3]),
    TexCoord([f32; 4]),
    /// An error found while the command was decoded at compile time
    /// (e.g. a bad enum): raised when the list executes.
    Error(Error),
    /// The same for a command that is illegal between glBegin and glEnd:
    /// GL_INVALID_OPERATION if a glBegin is open when the list executes
    /// (the check a direct call makes first), else the decode error.
    ErrorOutside(Error),
    Op(Op),
}

/// A defined display list.
#[derive(Default)]
pub struct DisplayList {
    items: Vec<Item>,
}

/// The display-list names in use and their lists.
#[derive(Default)]
pub struct Lists {
    lists: BTreeMap<u32, Arc<DisplayList>>,
}

/// A list namespace as contexts hold it.
pub type SharedLists = Arc<Mutex<Lists>>;

impl Lists {
    pub fn new_shared() -> SharedLists {
        Arc::new(Mutex::new(Lists::default()))
    }

    /// glGenLists: the first of `range` consecutive unused names, each now
    /// holding an empty list; 0 if there is no such block (§5.4).
    pub fn gen(&mut self, range: u32) -> u32 {
        if range == 0 {
            return 0;
        }
        // Past the largest name in use when that fits (as Mesa does), else
        // the first gap that is wide enough.
        let last = self.lists.keys().next_back().copied().unwrap_or(0);
        let start = match last.checked_add(1) {
            Some(s) if s.checked_add(range - 1).is_some() => Some(s),
            _ => {
                let mut candidate = 1u32;
                let mut found = None;
                for &k in self.lists.keys() {
                    if k >= candidate && k - candidate >= range {
                        found = Some(candidate);
                        break;
                    }
                    candidate = k.saturating_add(1);
                }
                found
            }
        };
        let Some(start) = start else { return 0 };
        for n in start..=start + (range - 1) {
            self.lists.insert(n, Arc::default());
        }
        start
    }

    /// glDeleteLists.
    pub fn delete(&mut self, first: u32, range: u32) {
        if range == 0 {
            return;
        }
        let last = first.saturating_add(range - 1);
        let doomed: Vec<u32> = self.lists.range(first..=last).map(|(&k, _)| k).collect();
        for k in doomed {
            self.lists.remove(&k);
        }
    }

    pub fn is_list(&self, n: u32) -> bool {
        self.lists.contains_key(&n)
    }

    pub fn get(&self, n: u32) -> Option<Arc<DisplayList>> {
        self.lists.get(&n).cloned()
    }

    fn define(&mut self, n: u32, list: DisplayList) {
        self.lists.insert(n, Arc::new(list));
    }
}

/// glNewList's mode.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ListMode {
    Compile,
    CompileAndExecute,
}

impl ListMode {
    pub fn gl(self) -> u32 {
        match self {
            ListMode::Compile => crate::gl::GL_COMPILE,
            ListMode::CompileAndExecute => crate::gl::GL_COMPILE_AND_EXECUTE,
        }
    }
}

impl TryFrom<u32> for ListMode {
    type Error = Error;
    fn try_from(v: u32) -> Result<Self, Error> {
        match v {
            crate::gl::GL_COMPILE => Ok(ListMode::Compile),
            crate::gl::GL_COMPILE_AND_EXECUTE => Ok(ListMode::CompileAndExecute),
            _ => Err(Error::InvalidEnum),
        }
    }
}

/// The list under construction.
struct Building {
    name: u32,
    mode: ListMode,
    items: Vec<Item>,
}

/// A context's display-list state.
pub(crate) struct ListState {
    pub(crate) ns: SharedLists,
    building: Option<Building>,
    /// > 0 while a recorded command runs or a list replays: nothing records.
    suppress: u32,
    /// Current glCallList nesting.
    depth: u32,
    /// glListBase.
    pub(crate) base: u32,
}

impl ListState {
    /// Whether a display list is replaying now.
    pub(crate) fn replaying(&self) -> bool {
        self.depth > 0
    }

    pub(crate) fn new(ns: SharedLists) -> Self {
        ListState {
            ns,
            building: None,
            suppress: 0,
            depth: 0,
            base: 0,
        }
    }

    /// Whether a command issued now is to be recorded.
    #[inline]
    pub(crate) fn compiling(&self) -> bool {
        self.building.is_some() && self.suppress == 0
    }

    /// Whether a list is being built (whether or not recording is
    /// suppressed this moment, as while GL_COMPILE_AND_EXECUTE runs a
    /// command).
    #[inline]
    pub(crate) fn building(&self) -> bool {
        self.building.is_some()
    }

    /// Records `item`; true when the command is also to be executed now
    /// (GL_COMPILE_AND_EXECUTE).
    pub(crate) fn push(&mut self, item: Item) -> bool {
        match &mut self.building {
            Some(b) => {
                b.items.push(item);
                b.mode == ListMode::CompileAndExecute
            }
            None => true,
        }
    }

    /// GL_LIST_INDEX and GL_LIST_MODE (0 and 0 when no list is being built).
    pub(crate) fn index_and_mode(&self) -> (u32, u32) {
        self.building
            .as_ref()
            .map_or((0, 0), |b| (b.name, b.mode.gl()))
    }
}

/// How a command's return value is rebuilt from the result of a recorded
/// command: commands that return `()` drop it.
pub trait Outcome {
    fn from_result(r: GlResult) -> Self;
}

impl Outcome for () {
    fn from_result(_: GlResult) {}
}

impl Outcome for GlResult {
    fn from_result(r: GlResult) -> Self {
        r
    }
}

/// A command's return value as a result (what replay records as an error).
pub trait IntoResult {
    fn into_result(self) -> GlResult;
}

impl IntoResult for () {
    fn into_result(self) -> GlResult {
        Ok(())
    }
}

impl IntoResult for GlResult {
    fn into_result(self) -> GlResult {
        self
    }
}

/// First statement of every compiled command (see the module docs):
/// `compile!(self, |c| c.method(a, b));` with the arguments captured by
/// value, or `compile!(self, [v = v.to_vec()], |c| c.method(&v));` to give
/// pointed-to data an owned copy first.
macro_rules! compile {
    ($ctx:ident, [$($cap:ident = $val:expr),* $(,)?], |$c:ident| $call:expr) => {
        if $ctx.dl.compiling() {
            $(let $cap = $val;)*
            let op: $crate::dlist::Op = ::std::sync::Arc::new(
                move |$c: &mut $crate::context::Context| {
                    $crate::dlist::IntoResult::into_result($call)
                },
            );
            return $crate::dlist::Outcome::from_result($ctx.dl_record(op));
        }
    };
    ($ctx:ident, |$c:ident| $call:expr) => {
        compile!($ctx, [], |$c| $call)
    };
}
pub(crate) use compile;

impl Context {
    /// Records `op` in the list being built, running it now as well under
    /// GL_COMPILE_AND_EXECUTE (its error then goes to the error flag, as an
    /// executed command's would).
    pub(crate) fn dl_record(&mut self, op: Op) -> GlResult {
        if self.dl.push(Item::Op(op.clone())) {
            self.dl.suppress += 1;
            let r = op(self);
            self.dl.suppress -= 1;
            if let Err(e) = r {
                self.record_error(e);
            }
        }
        Ok(())
    }

    /// Runs `f` with `unpack` as the unpack pixel store: a compiled image
    /// command reads its copied data as the store of compile time did.
    pub(crate) fn with_unpack<R>(
        &mut self,
        unpack: crate::state::PixelStore,
        f: impl FnOnce(&mut Context) -> R,
    ) -> R {
        let saved = std::mem::replace(&mut self.st.unpack, unpack);
        let r = f(self);
        self.st.unpack = saved;
        r
    }

    /// Records an attribute call; true when it is to be executed now too.
    #[inline]
    pub(crate) fn dl_attr(&mut self, item: Item) -> bool {
        self.dl.push(item)
    }

    /// An error found while decoding a compiled command's arguments (the C
    /// layer's enum checks): raised when the list executes if a list is
    /// being built (and now as well under GL_COMPILE_AND_EXECUTE), else now.
    pub fn command_error(&mut self, e: Error) {
        self.compiled_error(Item::Error(e), e)
    }

    /// [`Context::command_error`] for a command that is illegal between
    /// glBegin and glEnd: replayed inside an open glBegin it is
    /// GL_INVALID_OPERATION, as the direct call is.
    pub fn command_error_outside(&mut self, e: Error) {
        self.compiled_error(Item::ErrorOutside(e), e)
    }

    fn compiled_error(&mut self, item: Item, e: Error) {
        if self.dl.compiling() {
            if self.dl.push(item) {
                self.record_error(e);
            }
        } else {
            self.record_error(e);
        }
    }

    /// glNewList (§5.4).
    pub fn new_list(&mut self, name: u32, mode: ListMode) -> GlResult {
        self.outside_begin_end()?;
        if name == 0 {
            return Err(Error::InvalidValue);
        }
        if self.dl.building.is_some() {
            return Err(Error::InvalidOperation);
        }
        self.dl.building = Some(Building {
            name,
            mode,
            items: Vec::new(),
        });
        Ok(())
    }

    /// glNewList with an undecoded `mode`, Mesa's order: begin/end, a list
    /// already being defined (GL_INVALID_OPERATION), name 0
    /// (GL_INVALID_VALUE), then the mode (GL_INVALID_ENUM). §5.4 names the
    /// errors but no order.
    pub fn new_list_enum(&mut self, name: u32, mode: u32) -> GlResult {
        self.outside_begin_end()?;
        if self.dl.building.is_some() {
            return Err(Error::InvalidOperation);
        }
        if name == 0 {
            return Err(Error::InvalidValue);
        }
        self.new_list(name, ListMode::try_from(mode)?)
    }

    /// glEndList: the list is defined under its name only now (§5.4).
    pub fn end_list(&mut self) -> GlResult {
        self.outside_begin_end()?;
        let Some(b) = self.dl.building.take() else {
            return Err(Error::InvalidOperation);
        };
        self.dl
            .ns
            .lock()
            .define(b.name, DisplayList { items: b.items });
        Ok(())
    }

    /// glGenLists.
    pub fn gen_lists(&mut self, range: i32) -> GlResult<u32> {
        self.outside_begin_end()?;
        if range < 0 {
            return Err(Error::InvalidValue);
        }
        Ok(self.dl.ns.lock().gen(range as u32))
    }

    /// glDeleteLists.
    pub fn delete_lists(&mut self, first: u32, range: i32) -> GlResult {
        self.outside_begin_end()?;
        if range < 0 {
            return Err(Error::InvalidValue);
        }
        self.dl.ns.lock().delete(first, range as u32);
        Ok(())
    }

    /// glIsList.
    pub fn is_list(&self, name: u32) -> GlResult<bool> {
        self.outside_begin_end()?;
        Ok(self.dl.ns.lock().is_list(name))
    }

    /// glListBase.
    pub fn list_base(&mut self, base: u32) -> GlResult {
        compile!(self, |c| c.list_base(base));
        self.outside_begin_end()?;
        self.dl.base = base;
        Ok(())
    }

    /// glCallList: legal between glBegin and glEnd (§2.6.3). A name
    /// without a list does nothing.
    pub fn call_list(&mut self, name: u32) -> GlResult {
        compile!(self, |c| c.call_list(name));
        if name == 0 {
            return Err(Error::InvalidValue);
        }
        self.execute_list(name);
        Ok(())
    }

    /// glCallLists with its offsets already decoded from the client array
    /// (§5.4): each list `base + offset` in order, the base being the one
    /// current when the command executes.
    pub fn call_lists(&mut self, offsets: &[u32]) -> GlResult {
        compile!(self, [offsets = offsets.to_vec()], |c| c
            .call_lists(&offsets));
        for &o in offsets {
            let base = self.dl.base;
            self.execute_list(base.wrapping_add(o));
        }
        Ok(())
    }

    /// Replays list `name`: every command as if issued now, errors
    /// included. Beyond GL_MAX_LIST_NESTING nothing happens.
    fn execute_list(&mut self, name: u32) {
        if self.dl.depth >= MAX_LIST_NESTING {
            return;
        }
        let Some(list) = self.dl.ns.lock().get(name) else {
            return;
        };
        self.dl.depth += 1;
        self.dl.suppress += 1;
        for item in &list.items {
            match item {
                Item::Vertex([x, y, z, w]) => self.vertex(*x, *y, *z, *w),
                Item::Color([r, g, b, a]) => self.color(*r, *g, *b, *a),
                Item::Normal([x, y, z]) => self.normal(*x, *y, *z),
                Item::TexCoord([s, t, r, q]) => self.tex_coord(*s, *t, *r, *q),
                Item::Error(e) => self.record_error(*e),
                Item::ErrorOutside(e) => {
                    let e = if self.in_begin_end() {
                        Error::InvalidOperation
                    } else {
                        *e
                    };
                    self.record_error(e)
                }
                Item::Op(op) => {
                    if let Err(e) = op(self) {
                        self.record_error(e);
                    }
                }
            }
        }
        self.dl.suppress -= 1;
        self.dl.depth -= 1;
    }

    /// The current list-related glGet values: (GL_LIST_BASE,
    /// GL_LIST_INDEX, GL_LIST_MODE).
    pub(crate) fn list_state(&self) -> (u32, u32, u32) {
        let (i, m) = self.dl.index_and_mode();
        (self.dl.base, i, m)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gen_lists_takes_names_past_the_largest_and_fills_gaps_at_the_top() {
        let mut l = Lists::default();
        assert_eq!(l.gen(3), 1);
        assert!(l.is_list(1) && l.is_list(3) && !l.is_list(4));
        assert_eq!(l.gen(2), 4);
        l.delete(2, 2);
        assert!(!l.is_list(2) && !l.is_list(3) && l.is_list(4));
        assert_eq!(l.gen(1), 6);
        assert_eq!(l.gen(0), 0);
        l.define(u32::MAX, DisplayList::default());
        // No room above u32::MAX: the first gap wide enough (2..=3).
        assert_eq!(l.gen(2), 2);
        assert_eq!(l.gen(1), 7);
    }

    #[test]
    fn delete_ignores_unused_names_and_range_ends_at_u32_max() {
        let mut l = Lists::default();
        l.define(u32::MAX, DisplayList::default());
        l.define(5, DisplayList::default());
        l.delete(u32::MAX - 1, 10);
        assert!(!l.is_list(u32::MAX) && l.is_list(5));
        l.delete(5, 0);
        assert!(l.is_list(5));
    }
}
