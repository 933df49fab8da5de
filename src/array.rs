//! Vertex arrays (GL 1.5 §2.8, §2.9.1): the client array state of a
//! context and the gatherer that turns array elements into a vertex batch.
//!
//! # Where array data lives, and why this is safe
//!
//! A GL array is a pointer, a size, a type and a stride; the GL reads it
//! only when a draw dereferences it, and only the elements the draw names.
//! The core never holds a raw pointer. An array's data is one of:
//!
//! * a buffer object (§2.9.1): the array recorded the ARRAY_BUFFER binding
//!   at glXPointer time and its pointer is an offset into that store;
//! * client memory, as an `Arc<dyn ClientMemory>`: something that can hand
//!   out a byte range on request and says `None` when the range is not
//!   there. Rust callers pass owned bytes (`Vec<u8>`, see
//!   [`ArrayPointer::bytes`]), so every read is bounds-checked. The C
//!   layer wraps the caller's pointer in a view constructed with `unsafe`
//!   (capi/src/arrays.rs), whose contract is the GL's own: the memory
//!   holds every element a later draw names.
//!
//! At draw time [`gather`] computes the smallest and largest index the draw
//! uses and asks each enabled array for exactly the bytes from element
//! `min` to the end of element `max`; nothing outside that range is read.
//! An array whose bytes cannot be had (a Rust buffer too short, a store
//! smaller than the offset asks for, a NULL pointer) makes the draw fail
//! with GL_INVALID_OPERATION instead of reading out of bounds.
//!
//! Gathering writes straight into a [`Batch`] (the pipeline's `Vertex`
//! list plus per-unit texture coordinates, fog coordinates and secondary
//! colours) with one monomorphized loop per array and component type; the
//! draw then goes through `Context::draw_vertices` like glEnd's batch.
//! Display-list compilation gathers a batch at compile time and draws it
//! at replay (`Context::gather_arrays`, `Context::draw_batch`).

use std::fmt;
use std::ops::Range;
use std::sync::Arc;

use crate::buffer::{Binding, BufferObject, Store};
use crate::error::{Error, GlResult};
use crate::gl::*;
use crate::state::Current;
use crate::texture::MAX_UNITS;
use crate::tnl::Vertex;

/// GL_MAX_ELEMENTS_VERTICES and GL_MAX_ELEMENTS_INDICES (recommendations
/// only, §2.8; Mesa 22 reports 3000 for both).
pub const MAX_ELEMENTS_VERTICES: i32 = 3000;
pub const MAX_ELEMENTS_INDICES: i32 = 3000;

/// Client memory an array points into.
pub trait ClientMemory: Send + Sync + fmt::Debug {
    /// The bytes at `range`, or None when the memory does not cover it.
    fn bytes(&self, range: Range<usize>) -> Option<&[u8]>;
    /// The address of byte 0, as glGetPointerv reports it.
    fn address(&self) -> usize;
}

impl ClientMemory for Vec<u8> {
    fn bytes(&self, range: Range<usize>) -> Option<&[u8]> {
        self.get(range)
    }
    fn address(&self) -> usize {
        self.as_ptr() as usize
    }
}

/// The pointer argument of the glXPointer commands.
#[derive(Clone, Debug)]
pub enum ArrayPointer {
    /// A plain pointer value: the offset into the buffer bound to
    /// GL_ARRAY_BUFFER; with no buffer bound, an address with no memory
    /// behind it (`Offset(0)` is the NULL pointer).
    Offset(usize),
    /// Client memory. With a buffer bound its address is the offset, as
    /// for a C pointer (§2.9.1).
    Memory(Arc<dyn ClientMemory>),
}

impl ArrayPointer {
    /// Client memory holding `data`.
    pub fn bytes(data: Vec<u8>) -> Self {
        ArrayPointer::Memory(Arc::new(data))
    }
    /// Client memory holding `data` as native-endian floats.
    pub fn floats(data: &[f32]) -> Self {
        Self::bytes(data.iter().flat_map(|f| f.to_ne_bytes()).collect())
    }
    /// The pointer value.
    pub fn address(&self) -> usize {
        match self {
            ArrayPointer::Offset(o) => *o,
            ArrayPointer::Memory(m) => m.address(),
        }
    }
}

crate::enums::gl_enum!(
    /// Component types of arrays (table 2.4).
    ArrayType {
        Byte = GL_BYTE, UnsignedByte = GL_UNSIGNED_BYTE, Short = GL_SHORT,
        UnsignedShort = GL_UNSIGNED_SHORT, Int = GL_INT, UnsignedInt = GL_UNSIGNED_INT,
        Float = GL_FLOAT, Double = GL_DOUBLE,
    }
);

impl ArrayType {
    /// Bytes per component.
    pub fn bytes(self) -> usize {
        match self {
            ArrayType::Byte | ArrayType::UnsignedByte => 1,
            ArrayType::Short | ArrayType::UnsignedShort => 2,
            ArrayType::Int | ArrayType::UnsignedInt | ArrayType::Float => 4,
            ArrayType::Double => 8,
        }
    }
}

crate::enums::gl_enum!(
    /// The arrays of glEnableClientState (§2.8).
    ClientArray {
        Vertex = GL_VERTEX_ARRAY, Normal = GL_NORMAL_ARRAY, Color = GL_COLOR_ARRAY,
        SecondaryColor = GL_SECONDARY_COLOR_ARRAY, Index = GL_INDEX_ARRAY,
        FogCoord = GL_FOG_COORD_ARRAY, TexCoord = GL_TEXTURE_COORD_ARRAY,
        EdgeFlag = GL_EDGE_FLAG_ARRAY,
    }
);

impl ClientArray {
    /// The sizes and types each array accepts (table 2.4); the edge flag
    /// array's boolean is stored as UNSIGNED_BYTE.
    pub fn allows(self, size: i32, ty: ArrayType) -> GlResult {
        use ArrayType::*;
        let (sizes, types): (&[i32], &[ArrayType]) = match self {
            ClientArray::Vertex => (&[2, 3, 4], &[Short, Int, Float, Double]),
            ClientArray::Normal => (&[3], &[Byte, Short, Int, Float, Double]),
            ClientArray::Color => (
                &[3, 4],
                &[
                    Byte,
                    UnsignedByte,
                    Short,
                    UnsignedShort,
                    Int,
                    UnsignedInt,
                    Float,
                    Double,
                ],
            ),
            ClientArray::SecondaryColor => (
                &[3],
                &[
                    Byte,
                    UnsignedByte,
                    Short,
                    UnsignedShort,
                    Int,
                    UnsignedInt,
                    Float,
                    Double,
                ],
            ),
            ClientArray::Index => (&[1], &[UnsignedByte, Short, Int, Float, Double]),
            ClientArray::FogCoord => (&[1], &[Float, Double]),
            ClientArray::TexCoord => (&[1, 2, 3, 4], &[Short, Int, Float, Double]),
            ClientArray::EdgeFlag => (&[1], &[UnsignedByte]),
        };
        // The type before the size (§2.8 gives no order; Mesa's).
        if !types.contains(&ty) {
            return Err(Error::InvalidEnum);
        }
        if !sizes.contains(&size) {
            return Err(Error::InvalidValue);
        }
        Ok(())
    }
}

crate::enums::gl_enum!(
    /// Index types of glDrawElements.
    IndexType { UnsignedByte = GL_UNSIGNED_BYTE, UnsignedShort = GL_UNSIGNED_SHORT, UnsignedInt = GL_UNSIGNED_INT }
);

impl IndexType {
    pub fn bytes(self) -> usize {
        match self {
            IndexType::UnsignedByte => 1,
            IndexType::UnsignedShort => 2,
            IndexType::UnsignedInt => 4,
        }
    }
}

crate::enums::gl_enum!(
    /// The 14 formats of glInterleavedArrays (table 2.5).
    InterleavedFormat {
        V2f = GL_V2F, V3f = GL_V3F, C4ubV2f = GL_C4UB_V2F, C4ubV3f = GL_C4UB_V3F,
        C3fV3f = GL_C3F_V3F, N3fV3f = GL_N3F_V3F, C4fN3fV3f = GL_C4F_N3F_V3F,
        T2fV3f = GL_T2F_V3F, T4fV4f = GL_T4F_V4F, T2fC4ubV3f = GL_T2F_C4UB_V3F,
        T2fC3fV3f = GL_T2F_C3F_V3F, T2fN3fV3f = GL_T2F_N3F_V3F,
        T2fC4fN3fV3f = GL_T2F_C4F_N3F_V3F, T4fC4fN3fV4f = GL_T4F_C4F_N3F_V4F,
    }
);

/// One row of table 2.5: texture coordinate size, colour (size, type),
/// normal, vertex size, the colour/normal/vertex offsets and the stride,
/// in bytes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct InterleavedLayout {
    pub tex: Option<i32>,
    pub color: Option<(i32, ArrayType)>,
    pub normal: bool,
    pub vertex: i32,
    pub pc: usize,
    pub pn: usize,
    pub pv: usize,
    pub s: usize,
}

impl InterleavedFormat {
    pub fn layout(self) -> InterleavedLayout {
        use ArrayType::{Float, UnsignedByte as Ub};
        use InterleavedFormat::*;
        const F: usize = 4;
        // c: 4 ubytes rounded up to a multiple of f.
        const C: usize = 4;
        let l = |tex, color, normal, vertex, pc, pn, pv, s| InterleavedLayout {
            tex,
            color,
            normal,
            vertex,
            pc,
            pn,
            pv,
            s,
        };
        match self {
            V2f => l(None, None, false, 2, 0, 0, 0, 2 * F),
            V3f => l(None, None, false, 3, 0, 0, 0, 3 * F),
            C4ubV2f => l(None, Some((4, Ub)), false, 2, 0, 0, C, C + 2 * F),
            C4ubV3f => l(None, Some((4, Ub)), false, 3, 0, 0, C, C + 3 * F),
            C3fV3f => l(None, Some((3, Float)), false, 3, 0, 0, 3 * F, 6 * F),
            N3fV3f => l(None, None, true, 3, 0, 0, 3 * F, 6 * F),
            C4fN3fV3f => l(None, Some((4, Float)), true, 3, 0, 4 * F, 7 * F, 10 * F),
            T2fV3f => l(Some(2), None, false, 3, 0, 0, 2 * F, 5 * F),
            T4fV4f => l(Some(4), None, false, 4, 0, 0, 4 * F, 8 * F),
            T2fC4ubV3f => l(
                Some(2),
                Some((4, Ub)),
                false,
                3,
                2 * F,
                0,
                C + 2 * F,
                C + 5 * F,
            ),
            T2fC3fV3f => l(Some(2), Some((3, Float)), false, 3, 2 * F, 0, 5 * F, 8 * F),
            T2fN3fV3f => l(Some(2), None, true, 3, 0, 2 * F, 5 * F, 8 * F),
            T2fC4fN3fV3f => l(
                Some(2),
                Some((4, Float)),
                true,
                3,
                2 * F,
                6 * F,
                9 * F,
                12 * F,
            ),
            T4fC4fN3fV4f => l(
                Some(4),
                Some((4, Float)),
                true,
                4,
                4 * F,
                8 * F,
                11 * F,
                15 * F,
            ),
        }
    }
}

/// The state of one array (table 6.6–6.8).
#[derive(Clone, Debug)]
pub struct ArrayState {
    pub enabled: bool,
    pub size: i32,
    pub ty: ArrayType,
    /// The stride as given (0: tightly packed).
    pub stride: i32,
    /// The pointer, plus the byte offset glInterleavedArrays adds.
    pub pointer: ArrayPointer,
    pub offset: usize,
    /// GL_*_ARRAY_BUFFER_BINDING: ARRAY_BUFFER when the pointer was set.
    pub buffer: Binding,
}

impl ArrayState {
    fn new(size: i32, ty: ArrayType) -> Self {
        ArrayState {
            enabled: false,
            size,
            ty,
            stride: 0,
            pointer: ArrayPointer::Offset(0),
            offset: 0,
            buffer: None,
        }
    }

    /// Bytes of one element.
    pub fn elem_bytes(&self) -> usize {
        self.size as usize * self.ty.bytes()
    }

    /// The distance between elements (§2.8: stride 0 packs them).
    pub fn eff_stride(&self) -> usize {
        if self.stride == 0 {
            self.elem_bytes()
        } else {
            self.stride as usize
        }
    }

    /// The pointer value glGetPointerv reports.
    pub fn pointer_value(&self) -> usize {
        self.pointer.address().wrapping_add(self.offset)
    }
}

/// The vertex array client state of a context (§2.8, tables 6.6–6.8),
/// with the buffer bindings of §2.9.
#[derive(Clone, Debug)]
pub struct ClientArrays {
    pub vertex: ArrayState,
    pub normal: ArrayState,
    pub color: ArrayState,
    pub secondary: ArrayState,
    pub index: ArrayState,
    pub fog: ArrayState,
    pub edge_flag: ArrayState,
    /// One texture coordinate array per unit (glClientActiveTexture).
    pub tex: [ArrayState; MAX_UNITS],
    pub array_buffer: Binding,
    pub element_buffer: Binding,
}

impl Default for ClientArrays {
    fn default() -> Self {
        use ArrayType::*;
        // Initial sizes as Mesa reports them (4; secondary colour 3).
        ClientArrays {
            vertex: ArrayState::new(4, Float),
            normal: ArrayState::new(3, Float),
            color: ArrayState::new(4, Float),
            secondary: ArrayState::new(3, Float),
            index: ArrayState::new(1, Float),
            fog: ArrayState::new(1, Float),
            edge_flag: ArrayState::new(1, UnsignedByte),
            tex: std::array::from_fn(|_| ArrayState::new(4, Float)),
            array_buffer: None,
            element_buffer: None,
        }
    }
}

impl ClientArrays {
    /// The array `which` (texture coordinates: of `unit`).
    pub fn get(&self, which: ClientArray, unit: usize) -> &ArrayState {
        match which {
            ClientArray::Vertex => &self.vertex,
            ClientArray::Normal => &self.normal,
            ClientArray::Color => &self.color,
            ClientArray::SecondaryColor => &self.secondary,
            ClientArray::Index => &self.index,
            ClientArray::FogCoord => &self.fog,
            ClientArray::TexCoord => &self.tex[unit],
            ClientArray::EdgeFlag => &self.edge_flag,
        }
    }

    pub fn get_mut(&mut self, which: ClientArray, unit: usize) -> &mut ArrayState {
        match which {
            ClientArray::Vertex => &mut self.vertex,
            ClientArray::Normal => &mut self.normal,
            ClientArray::Color => &mut self.color,
            ClientArray::SecondaryColor => &mut self.secondary,
            ClientArray::Index => &mut self.index,
            ClientArray::FogCoord => &mut self.fog,
            ClientArray::TexCoord => &mut self.tex[unit],
            ClientArray::EdgeFlag => &mut self.edge_flag,
        }
    }

    /// Every array with its buffer binding, for glDeleteBuffers.
    pub fn all_mut(&mut self) -> impl Iterator<Item = &mut ArrayState> {
        [
            &mut self.vertex,
            &mut self.normal,
            &mut self.color,
            &mut self.secondary,
            &mut self.index,
            &mut self.fog,
            &mut self.edge_flag,
        ]
        .into_iter()
        .chain(self.tex.iter_mut())
    }

    /// The arrays a draw reads: enabled, and used by the pipeline (the
    /// colour index array has no effect in RGBA mode).
    fn sourced(&self) -> impl Iterator<Item = &ArrayState> {
        [
            &self.vertex,
            &self.normal,
            &self.color,
            &self.secondary,
            &self.fog,
            &self.edge_flag,
        ]
        .into_iter()
        .chain(self.tex.iter())
        .filter(|a| a.enabled)
    }

    /// GL_INVALID_OPERATION when an enabled array sources a mapped
    /// buffer (§2.9.1).
    pub fn check_unmapped(&self) -> GlResult {
        for a in self.sourced() {
            if a.buffer.as_ref().is_some_and(|b| b.is_mapped()) {
                return Err(Error::InvalidOperation);
            }
        }
        Ok(())
    }
}

/// The elements a draw uses: a run (glDrawArrays) or a list of indices.
#[derive(Clone, Copy, Debug)]
pub enum Indices<'a> {
    Range { first: usize, count: usize },
    List(&'a [u32]),
}

impl Indices<'_> {
    pub fn len(&self) -> usize {
        match self {
            Indices::Range { count, .. } => *count,
            Indices::List(l) => l.len(),
        }
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The smallest and largest index (None when empty).
    fn bounds(&self) -> Option<(usize, usize)> {
        match *self {
            Indices::Range { first, count } => {
                (count > 0).then(|| (first, first.saturating_add(count - 1)))
            }
            Indices::List(l) => {
                let lo = *l.iter().min()?;
                let hi = *l.iter().max()?;
                Some((lo as usize, hi as usize))
            }
        }
    }
}

/// Which attributes a gather produces beyond position, colour and normal.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct GatherMask {
    /// Bit u: texture coordinates of unit u (when its array is enabled).
    pub tex_units: u8,
    pub fog: bool,
    pub secondary: bool,
    pub edge_flags: bool,
}

impl GatherMask {
    /// Every attribute (display-list compilation).
    pub const ALL: GatherMask = GatherMask {
        tex_units: (1 << MAX_UNITS) - 1,
        fog: true,
        secondary: true,
        edge_flags: true,
    };
}

/// Which attributes of a [`Batch`] came from enabled arrays. The others
/// take their current values when the batch is drawn (§2.8: a disabled
/// array issues no attribute command), which matters when a display list
/// draws a batch gathered at compile time.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Sourced {
    pub color: bool,
    pub normal: bool,
    /// Bit u: texture coordinates of unit u.
    pub tex_units: u8,
    pub fog: bool,
    pub secondary: bool,
    pub edge_flags: bool,
}

/// Vertices gathered from arrays, owned, in the pipeline's layout.
/// Attributes whose array is disabled are empty (colour and normal: the
/// current values at gather time fill `verts`); see [`Sourced`].
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Batch {
    pub verts: Vec<Vertex>,
    /// Per unit (empty for units not from an array).
    pub tex: [Vec<[f32; 4]>; MAX_UNITS],
    pub fog: Vec<f32>,
    pub secondary: Vec<[f32; 3]>,
    /// The per-vertex edge flags (§2.6.2) from the edge flag array, when
    /// enabled and the mask asks for them (else the current flag applies).
    /// Polygon mode LINE/POINT consumes them; fill ignores them.
    pub edge_flags: Vec<bool>,
    pub from_arrays: Sourced,
    /// Empty: draw `verts` in order. Else draw `verts[e]` for each `e`
    /// (a glDrawElements batch: each distinct vertex is gathered, lit and
    /// transformed once).
    pub elements: Vec<u32>,
}

impl Batch {
    /// Number of vertices the batch draws.
    pub fn draw_count(&self) -> usize {
        if self.elements.is_empty() {
            self.verts.len()
        } else {
            self.elements.len()
        }
    }

    pub fn clear(&mut self) {
        self.from_arrays = Sourced::default();
        self.elements.clear();
        self.verts.clear();
        for t in &mut self.tex {
            t.clear();
        }
        self.fog.clear();
        self.secondary.clear();
        self.edge_flags.clear();
    }
}

/// The bytes of one array for elements `lo..=hi`, and how to find an
/// element in them.
struct View<'a> {
    bytes: &'a [u8],
    stride: usize,
    lo: usize,
    size: usize,
    ty: ArrayType,
}

/// The buffer stores a draw reads, locked for reading for its duration.
struct Locked<'a> {
    guards: Vec<(
        &'a Arc<BufferObject>,
        parking_lot::RwLockReadGuard<'a, Store>,
    )>,
}

impl<'a> Locked<'a> {
    fn new(arrays: impl Iterator<Item = &'a ArrayState>) -> GlResult<Self> {
        let mut guards: Vec<(
            &'a Arc<BufferObject>,
            parking_lot::RwLockReadGuard<'a, Store>,
        )> = Vec::new();
        for a in arrays {
            if let Some(b) = &a.buffer {
                if !guards.iter().any(|(g, _)| Arc::ptr_eq(g, b)) {
                    let s = b.store.read_recursive();
                    if s.mapped {
                        return Err(Error::InvalidOperation);
                    }
                    guards.push((b, s));
                }
            }
        }
        Ok(Locked { guards })
    }

    fn store(&self, b: &Arc<BufferObject>) -> &[u8] {
        self.guards
            .iter()
            .find(|(g, _)| Arc::ptr_eq(g, b))
            .map_or(&[][..], |(_, s)| &s.data[..])
    }
}

/// The view of `a` covering elements `lo..=hi`; GL_INVALID_OPERATION when
/// its memory does not hold them.
fn view<'a>(a: &'a ArrayState, locked: &'a Locked<'a>, lo: usize, hi: usize) -> GlResult<View<'a>> {
    let stride = a.eff_stride();
    let elem = a.elem_bytes();
    let bad = Error::InvalidOperation;
    let span = |base: usize| -> Option<Range<usize>> {
        let start = base.checked_add(lo.checked_mul(stride)?)?;
        let end = base
            .checked_add(hi.checked_mul(stride)?)?
            .checked_add(elem)?;
        Some(start..end)
    };
    let bytes = match &a.buffer {
        Some(b) => {
            let r = span(a.pointer_value()).ok_or(bad)?;
            locked.store(b).get(r).ok_or(bad)?
        }
        None => match &a.pointer {
            ArrayPointer::Memory(m) => m.bytes(span(a.offset).ok_or(bad)?).ok_or(bad)?,
            ArrayPointer::Offset(_) => return Err(bad),
        },
    };
    Ok(View {
        bytes,
        stride,
        lo,
        size: a.size as usize,
        ty: a.ty,
    })
}

fn opt_view<'v>(
    a: &'v ArrayState,
    locked: &'v Locked<'v>,
    lo: usize,
    hi: usize,
) -> GlResult<Option<View<'v>>> {
    if a.enabled {
        Ok(Some(view(a, locked, lo, hi)?))
    } else {
        Ok(None)
    }
}

/// A component type of table 2.4.
trait Comp: Copy {
    const N: usize;
    fn read(b: &[u8]) -> Self;
    fn float(self) -> f32;
    /// Table 2.9's conversion to [0,1] or [-1,1].
    fn norm(self) -> f32;
}

macro_rules! comp {
    ($t:ty, $n:expr, $norm:expr) => {
        impl Comp for $t {
            const N: usize = $n;
            #[inline(always)]
            fn read(b: &[u8]) -> Self {
                let mut a = [0u8; $n];
                a.copy_from_slice(&b[..$n]);
                <$t>::from_ne_bytes(a)
            }
            #[inline(always)]
            fn float(self) -> f32 {
                self as f32
            }
            #[inline(always)]
            fn norm(self) -> f32 {
                #[allow(clippy::redundant_closure_call)]
                ($norm)(self)
            }
        }
    };
}

use crate::api::convert;
comp!(i8, 1, convert::byte);
comp!(u8, 1, convert::ubyte);
comp!(i16, 2, convert::short);
comp!(u16, 2, convert::ushort);
comp!(i32, 4, convert::int);
comp!(u32, 4, convert::uint);
comp!(f32, 4, |x: f32| x);
comp!(f64, 8, |x: f64| x as f32);

/// Reads element `i` of `v` for each index, as (s, t, r, q)-style vectors
/// whose missing components are (0, 0, 0, 1), and hands them to `put`
/// with the output position.
#[inline(always)]
fn fetch_typed<T: Comp>(v: &View, idx: &Indices, norm: bool, mut put: impl FnMut(usize, [f32; 4])) {
    // One loop per kind of index list, each a plain counted loop.
    match *idx {
        Indices::Range { first, count } => {
            for k in 0..count {
                put(k, element::<T>(v, first + k, norm));
            }
        }
        Indices::List(l) => {
            for (k, &i) in l.iter().enumerate() {
                put(k, element::<T>(v, i as usize, norm));
            }
        }
    }
}

/// Element `i` of `v` as a vector whose missing components are (0, 0, 0, 1).
#[inline(always)]
fn element<T: Comp>(v: &View, i: usize, norm: bool) -> [f32; 4] {
    let n = v.size.min(4);
    let o = (i - v.lo) * v.stride;
    let e = &v.bytes[o..o + n * T::N];
    let mut c = [0.0, 0.0, 0.0, 1.0];
    for (j, cj) in c.iter_mut().enumerate().take(n) {
        let x = T::read(&e[j * T::N..]);
        *cj = if norm { x.norm() } else { x.float() };
    }
    c
}

/// [`element`] of an array of `S` components: one bounds check per
/// element instead of one per component and a counted loop (the same
/// reads and conversions).
#[inline(always)]
fn element_n<T: Comp, const S: usize>(v: &View, i: usize, norm: bool) -> [f32; 4] {
    let o = (i - v.lo) * v.stride;
    let e = &v.bytes[o..o + S * T::N];
    let mut c = [0.0, 0.0, 0.0, 1.0];
    for (j, cj) in c.iter_mut().enumerate().take(S) {
        let x = T::read(&e[j * T::N..]);
        *cj = if norm { x.norm() } else { x.float() };
    }
    c
}

/// [`fetch_typed`] of an array of `S` components.
#[inline(always)]
fn fetch_n<T: Comp, const S: usize>(
    v: &View,
    idx: &Indices,
    norm: bool,
    mut put: impl FnMut(usize, [f32; 4]),
) {
    match *idx {
        Indices::Range { first, count } => {
            for k in 0..count {
                put(k, element_n::<T, S>(v, first + k, norm));
            }
        }
        Indices::List(l) => {
            for (k, &i) in l.iter().enumerate() {
                put(k, element_n::<T, S>(v, i as usize, norm));
            }
        }
    }
}

fn fetch(v: &View, idx: &Indices, norm: bool, put: impl FnMut(usize, [f32; 4])) {
    // Float arrays of 2, 3 or 4 components (the usual vertex, colour and
    // normal arrays) take loops of a constant size.
    match (v.ty, v.size) {
        (ArrayType::Float, 2) => return fetch_n::<f32, 2>(v, idx, norm, put),
        (ArrayType::Float, 3) => return fetch_n::<f32, 3>(v, idx, norm, put),
        (ArrayType::Float, 4) => return fetch_n::<f32, 4>(v, idx, norm, put),
        _ => {}
    }
    match v.ty {
        ArrayType::Byte => fetch_typed::<i8>(v, idx, norm, put),
        ArrayType::UnsignedByte => fetch_typed::<u8>(v, idx, norm, put),
        ArrayType::Short => fetch_typed::<i16>(v, idx, norm, put),
        ArrayType::UnsignedShort => fetch_typed::<u16>(v, idx, norm, put),
        ArrayType::Int => fetch_typed::<i32>(v, idx, norm, put),
        ArrayType::UnsignedInt => fetch_typed::<u32>(v, idx, norm, put),
        ArrayType::Float => fetch_typed::<f32>(v, idx, norm, put),
        ArrayType::Double => fetch_typed::<f64>(v, idx, norm, put),
    }
}

/// Gathers the elements `idx` of the enabled arrays into `out` (cleared
/// first): the vertex array's positions, and for every other attribute
/// its array when enabled, else the current value (§2.8: as if the
/// immediate-mode commands were called per element). Nothing is gathered
/// when the vertex array is disabled (no vertices are specified).
/// GL_INVALID_OPERATION when an array sources a mapped buffer or memory
/// that does not hold the elements; `out` is then empty.
pub fn gather(
    arrays: &ClientArrays,
    current: &Current,
    idx: Indices,
    mask: GatherMask,
    out: &mut Batch,
) -> GlResult {
    if !arrays.vertex.enabled {
        out.clear();
        return arrays.check_unmapped();
    }
    gather_attrs(arrays, current, idx, mask, out)
}

/// [`gather`] without the vertex array rule: with the vertex array
/// disabled the positions are (0, 0, 0, 1) and the other attributes are
/// still gathered (glArrayElement sets them current).
pub fn gather_attrs(
    arrays: &ClientArrays,
    current: &Current,
    idx: Indices,
    mask: GatherMask,
    out: &mut Batch,
) -> GlResult {
    out.clear();
    let locked = Locked::new(arrays.sourced())?;
    let Some((lo, hi)) = idx.bounds() else {
        return Ok(());
    };
    // Indices that name a dense range: gather the range once and draw it
    // through the indices, so that shared vertices are processed once.
    let idx = match idx {
        Indices::List(l) if hi - lo < 2 * l.len() => {
            out.elements.extend(l.iter().map(|&i| i - lo as u32));
            Indices::Range {
                first: lo,
                count: hi - lo + 1,
            }
        }
        other => other,
    };
    let vv = |a| opt_view(a, &locked, lo, hi);
    // Resolve every view before writing anything.
    let pos = vv(&arrays.vertex)?;
    let color = vv(&arrays.color)?;
    let normal = vv(&arrays.normal)?;
    let fog = if mask.fog { vv(&arrays.fog)? } else { None };
    let sec = if mask.secondary {
        vv(&arrays.secondary)?
    } else {
        None
    };
    let edge = if mask.edge_flags {
        vv(&arrays.edge_flag)?
    } else {
        None
    };
    let mut tex: [Option<View>; MAX_UNITS] = Default::default();
    for (u, t) in tex.iter_mut().enumerate() {
        if mask.tex_units & (1 << u) != 0 {
            *t = vv(&arrays.tex[u])?;
        }
    }

    let n = idx.len();
    out.verts.resize(
        n,
        Vertex {
            obj: [0.0, 0.0, 0.0, 1.0],
            color: current.color,
            normal: current.normal,
        },
    );
    let verts = &mut out.verts;
    if let Some(v) = &pos {
        fetch(v, &idx, false, |k, c| verts[k].obj = c);
    }
    if let Some(v) = &color {
        fetch(v, &idx, true, |k, c| verts[k].color = c);
    }
    if let Some(v) = &normal {
        fetch(v, &idx, true, |k, c| {
            verts[k].normal = [c[0], c[1], c[2]];
        });
    }
    for (u, t) in tex.iter().enumerate() {
        if mask.tex_units & (1 << u) == 0 {
            continue;
        }
        let dst = &mut out.tex[u];
        if let Some(v) = t {
            dst.resize(n, [0.0; 4]);
            fetch(v, &idx, false, |k, c| dst[k] = c);
            out.from_arrays.tex_units |= 1 << u;
        }
    }
    if let Some(v) = &fog {
        out.fog.resize(n, 0.0);
        let dst = &mut out.fog;
        fetch(v, &idx, false, |k, c| dst[k] = c[0]);
    }
    if let Some(v) = &sec {
        out.secondary.resize(n, [0.0; 3]);
        let dst = &mut out.secondary;
        fetch(v, &idx, true, |k, c| dst[k] = [c[0], c[1], c[2]]);
    }
    if let Some(v) = &edge {
        out.edge_flags.resize(n, true);
        let dst = &mut out.edge_flags;
        fetch(v, &idx, false, |k, c| dst[k] = c[0] != 0.0);
    }
    out.from_arrays.color = color.is_some();
    out.from_arrays.normal = normal.is_some();
    out.from_arrays.fog = fog.is_some();
    out.from_arrays.secondary = sec.is_some();
    out.from_arrays.edge_flags = edge.is_some();
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn floats(v: &[f32]) -> ArrayPointer {
        ArrayPointer::floats(v)
    }

    #[test]
    fn gathers_strided_and_converted() {
        let mut a = ClientArrays::default();
        a.vertex.enabled = true;
        a.vertex.size = 2;
        a.vertex.stride = 12;
        a.vertex.pointer = floats(&[1.0, 2.0, 9.0, 3.0, 4.0, 9.0, 5.0, 6.0, 9.0]);
        a.color.enabled = true;
        a.color.size = 3;
        a.color.ty = ArrayType::UnsignedByte;
        a.color.pointer = ArrayPointer::bytes(vec![255, 0, 51, 0, 255, 102, 1, 2, 3]);
        let mut b = Batch::default();
        let cur = Current {
            secondary_color: [0.5, 0.5, 0.5, 1.0],
            ..Default::default()
        };
        let mask = GatherMask {
            tex_units: 1,
            fog: false,
            secondary: true,
            edge_flags: false,
        };
        gather(&a, &cur, Indices::List(&[2, 0]), mask, &mut b).unwrap();
        // A dense list: elements 0..=2 gathered once, drawn through indices.
        assert_eq!(b.elements, vec![2, 0]);
        assert_eq!(b.draw_count(), 2);
        assert_eq!(b.verts[2].obj, [5.0, 6.0, 0.0, 1.0]);
        assert_eq!(b.verts[0].obj, [1.0, 2.0, 0.0, 1.0]);
        assert_eq!(b.verts[0].color, [1.0, 0.0, 0.2, 1.0]);
        assert_eq!(
            b.verts[2].color,
            [1.0 / 255.0, 2.0 / 255.0, 3.0 / 255.0, 1.0]
        );
        // Disabled arrays gather nothing: their current values apply.
        assert!(b.tex[0].is_empty() && b.secondary.is_empty());
        assert_eq!(
            b.from_arrays,
            Sourced {
                color: true,
                ..Default::default()
            }
        );
        // A sparse list is gathered per index.
        gather(&a, &cur, Indices::List(&[2, 2]), mask, &mut b).unwrap();
        assert_eq!(b.elements, vec![0, 0]);
        a.vertex.pointer = floats(&[0.0; 3 * 100]);
        a.color.enabled = false;
        gather(&a, &cur, Indices::List(&[0, 99]), mask, &mut b).unwrap();
        assert!(b.elements.is_empty());
        assert_eq!(b.verts.len(), 2);
        assert_eq!(b.verts[1].color, cur.color);
        // An index past the end of the client memory is refused.
        assert_eq!(
            gather(&a, &cur, Indices::List(&[100]), mask, &mut b),
            Err(Error::InvalidOperation)
        );
        assert!(b.verts.is_empty());
    }

    #[test]
    fn allowed_sizes_and_types() {
        assert_eq!(
            ClientArray::Vertex.allows(1, ArrayType::Float),
            Err(Error::InvalidValue)
        );
        assert_eq!(
            ClientArray::Vertex.allows(3, ArrayType::UnsignedByte),
            Err(Error::InvalidEnum)
        );
        assert_eq!(ClientArray::Color.allows(4, ArrayType::UnsignedInt), Ok(()));
        assert_eq!(
            ClientArray::FogCoord.allows(1, ArrayType::Int),
            Err(Error::InvalidEnum)
        );
    }

    #[test]
    fn interleaved_table() {
        let l = InterleavedFormat::T4fC4fN3fV4f.layout();
        assert_eq!((l.pc, l.pn, l.pv, l.s), (16, 32, 44, 60));
        let l = InterleavedFormat::T2fC4ubV3f.layout();
        assert_eq!((l.pc, l.pv, l.s), (8, 12, 24));
    }
}
