//! Vertex array commands (GL 1.5 §2.8): the glXPointer calls, client
//! state enables, glInterleavedArrays, glArrayElement and the draws, and
//! the gather/draw pair display lists reuse. See `src/array.rs` for how
//! array memory is read safely.

use crate::array::{
    gather, ArrayPointer, ArrayType, Batch, ClientArray, GatherMask, IndexType, Indices,
    InterleavedFormat,
};
use crate::context::{Context, CHUNK_VERTS};
use crate::dlist::{compile, Op};
use crate::enums::Primitive;
use crate::error::{Error, GlResult};
use crate::gl::*;

/// The indices of glDrawElements and friends.
#[derive(Clone, Copy, Debug)]
pub enum Elements<'a> {
    /// Indices in client memory.
    U8(&'a [u8]),
    U16(&'a [u16]),
    U32(&'a [u32]),
    /// `count` indices of `ty` at byte `offset` of the buffer bound to
    /// GL_ELEMENT_ARRAY_BUFFER (§2.9.2).
    Buffer {
        ty: IndexType,
        count: usize,
        offset: usize,
    },
}

impl Elements<'_> {
    pub fn len(&self) -> usize {
        match self {
            Elements::U8(v) => v.len(),
            Elements::U16(v) => v.len(),
            Elements::U32(v) => v.len(),
            Elements::Buffer { count, .. } => *count,
        }
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// The values glArrayElement issues, one per enabled array.
#[derive(Clone, Copy, Debug)]
struct ElementValues {
    color: Option<[f32; 4]>,
    normal: Option<[f32; 3]>,
    tex: [Option<[f32; 4]>; crate::texture::MAX_UNITS],
    fog: Option<f32>,
    secondary: Option<[f32; 3]>,
    edge_flag: Option<bool>,
    vertex: Option<[f32; 4]>,
}

impl Context {
    /// glEnableClientState / glDisableClientState (the texture coordinate
    /// array of the client active unit). GL_INVALID_OPERATION between
    /// glBegin and glEnd (the refpage allows it; Mesa does it).
    pub fn set_client_state(&mut self, array: ClientArray, on: bool) -> GlResult {
        self.outside_begin_end()?;
        let u = self.st.texture.client_active;
        self.arrays.get_mut(array, u).enabled = on;
        Ok(())
    }

    /// glEnableClientState.
    pub fn enable_client_state(&mut self, array: ClientArray) -> GlResult {
        self.set_client_state(array, true)
    }

    /// glDisableClientState.
    pub fn disable_client_state(&mut self, array: ClientArray) -> GlResult {
        self.set_client_state(array, false)
    }

    /// Whether `array` is enabled (glIsEnabled; texture coordinates of the
    /// client active unit).
    pub fn is_client_state_enabled(&self, array: ClientArray) -> bool {
        self.arrays
            .get(array, self.st.texture.client_active)
            .enabled
    }

    /// The common part of the glXPointer commands: GL_INVALID_VALUE for a
    /// size table 2.4 does not allow or a negative stride,
    /// GL_INVALID_ENUM for a type it does not allow. The array records
    /// the current ARRAY_BUFFER binding (§2.9.1). GL_INVALID_OPERATION
    /// between glBegin and glEnd (§2.6.3 does not allow it; as Mesa).
    pub fn array_pointer(
        &mut self,
        array: ClientArray,
        size: i32,
        ty: ArrayType,
        stride: i32,
        pointer: ArrayPointer,
    ) -> GlResult {
        self.outside_begin_end()?;
        if stride < 0 {
            return Err(Error::InvalidValue);
        }
        array.allows(size, ty)?;
        let buffer = self.arrays.array_buffer.clone();
        let u = self.st.texture.client_active;
        let a = self.arrays.get_mut(array, u);
        a.size = size;
        a.ty = ty;
        a.stride = stride;
        a.pointer = pointer;
        a.offset = 0;
        a.buffer = buffer;
        Ok(())
    }

    /// glVertexPointer.
    pub fn vertex_pointer(
        &mut self,
        size: i32,
        ty: ArrayType,
        stride: i32,
        p: ArrayPointer,
    ) -> GlResult {
        self.array_pointer(ClientArray::Vertex, size, ty, stride, p)
    }

    /// glNormalPointer.
    pub fn normal_pointer(&mut self, ty: ArrayType, stride: i32, p: ArrayPointer) -> GlResult {
        self.array_pointer(ClientArray::Normal, 3, ty, stride, p)
    }

    /// glColorPointer.
    pub fn color_pointer(
        &mut self,
        size: i32,
        ty: ArrayType,
        stride: i32,
        p: ArrayPointer,
    ) -> GlResult {
        self.array_pointer(ClientArray::Color, size, ty, stride, p)
    }

    /// glSecondaryColorPointer.
    pub fn secondary_color_pointer(
        &mut self,
        size: i32,
        ty: ArrayType,
        stride: i32,
        p: ArrayPointer,
    ) -> GlResult {
        self.array_pointer(ClientArray::SecondaryColor, size, ty, stride, p)
    }

    /// glIndexPointer (recorded; colour index mode does not exist).
    pub fn index_pointer(&mut self, ty: ArrayType, stride: i32, p: ArrayPointer) -> GlResult {
        self.array_pointer(ClientArray::Index, 1, ty, stride, p)
    }

    /// glFogCoordPointer.
    pub fn fog_coord_pointer(&mut self, ty: ArrayType, stride: i32, p: ArrayPointer) -> GlResult {
        self.array_pointer(ClientArray::FogCoord, 1, ty, stride, p)
    }

    /// glTexCoordPointer: the array of the client active unit.
    pub fn tex_coord_pointer(
        &mut self,
        size: i32,
        ty: ArrayType,
        stride: i32,
        p: ArrayPointer,
    ) -> GlResult {
        self.array_pointer(ClientArray::TexCoord, size, ty, stride, p)
    }

    /// glEdgeFlagPointer.
    pub fn edge_flag_pointer(&mut self, stride: i32, p: ArrayPointer) -> GlResult {
        self.array_pointer(ClientArray::EdgeFlag, 1, ArrayType::UnsignedByte, stride, p)
    }

    /// glInterleavedArrays (§2.8, table 2.5): GL_INVALID_VALUE for a
    /// negative stride.
    pub fn interleaved_arrays(
        &mut self,
        format: InterleavedFormat,
        stride: i32,
        p: ArrayPointer,
    ) -> GlResult {
        self.outside_begin_end()?;
        if stride < 0 {
            return Err(Error::InvalidValue);
        }
        let l = format.layout();
        let str = if stride == 0 { l.s as i32 } else { stride };
        for a in [
            ClientArray::EdgeFlag,
            ClientArray::Index,
            ClientArray::SecondaryColor,
            ClientArray::FogCoord,
        ] {
            self.set_client_state(a, false)?;
        }
        // Each sub-array is `p` plus its offset; validation cannot fail
        // below (the table's sizes and types are allowed).
        let set = |c: &mut Self, array, size, ty, off: usize| {
            c.set_client_state(array, true)?;
            c.array_pointer(array, size, ty, str, p.clone())?;
            let u = c.st.texture.client_active;
            c.arrays.get_mut(array, u).offset = off;
            Ok::<(), Error>(())
        };
        match l.tex {
            Some(st) => set(self, ClientArray::TexCoord, st, ArrayType::Float, 0)?,
            None => self.set_client_state(ClientArray::TexCoord, false)?,
        }
        match l.color {
            Some((sc, tc)) => set(self, ClientArray::Color, sc, tc, l.pc)?,
            None => self.set_client_state(ClientArray::Color, false)?,
        }
        if l.normal {
            set(self, ClientArray::Normal, 3, ArrayType::Float, l.pn)?;
        } else {
            self.set_client_state(ClientArray::Normal, false)?;
        }
        set(self, ClientArray::Vertex, l.vertex, ArrayType::Float, l.pv)
    }

    /// glGetPointerv for the array pointers (selection and feedback buffer
    /// pointers are answered by their own module before this).
    pub fn get_array_pointer(&self, pname: u32) -> GlResult<usize> {
        let a = &self.arrays;
        let u = self.st.texture.client_active;
        Ok(match pname {
            GL_VERTEX_ARRAY_POINTER => a.vertex.pointer_value(),
            GL_NORMAL_ARRAY_POINTER => a.normal.pointer_value(),
            GL_COLOR_ARRAY_POINTER => a.color.pointer_value(),
            GL_SECONDARY_COLOR_ARRAY_POINTER => a.secondary.pointer_value(),
            GL_INDEX_ARRAY_POINTER => a.index.pointer_value(),
            GL_FOG_COORD_ARRAY_POINTER => a.fog.pointer_value(),
            GL_TEXTURE_COORD_ARRAY_POINTER => a.tex[u].pointer_value(),
            GL_EDGE_FLAG_ARRAY_POINTER => a.edge_flag.pointer_value(),
            _ => return Err(Error::InvalidEnum),
        })
    }

    /// Whether a polygon mode is LINE or POINT (edge flags then matter).
    fn unfilled(&self) -> bool {
        self.st.polygon.mode != [crate::enums::PolygonMode::Fill; 2]
    }

    /// What a draw gathers now: the textured units, fog coordinates when
    /// fog uses them, secondary colours when the colour sum adds them.
    fn gather_mask(&self) -> GatherMask {
        GatherMask {
            tex_units: self.textured_units() | self.feedback_units(),
            fog: self.st.fog.enabled && self.st.fog.coord_src,
            secondary: !self.st.light.enabled && self.st.enables.color_sum,
            edge_flags: self.unfilled(),
        }
    }

    /// Gathers elements `idx` of the enabled arrays into `out` (display
    /// lists use this at compile time with [`GatherMask::ALL`]).
    /// GL_INVALID_OPERATION when an array sources a mapped buffer or
    /// memory that does not hold the elements.
    pub fn gather_arrays(&self, idx: Indices, mask: GatherMask, out: &mut Batch) -> GlResult {
        gather(&self.arrays, &self.st.current, idx, mask, out)
    }

    /// Elements `idx` gathered now, every attribute (display-list
    /// compilation: §5.4 dereferences array data when a command is
    /// compiled).
    fn gather_now(&self, idx: Indices) -> GlResult<Batch> {
        let mut b = Batch::default();
        self.check_draw_unmapped()?;
        self.gather_arrays(idx, GatherMask::ALL, &mut b)?;
        Ok(b)
    }

    /// Records the draw of a batch gathered at compile time; an error found
    /// then is raised when the list executes (as a compiled command's is).
    fn compile_batch(&mut self, mode: Primitive, batch: GlResult<Batch>) -> GlResult {
        let op: Op = std::sync::Arc::new(move |c: &mut Context| match &batch {
            Ok(b) => c.draw_batch(mode, b),
            Err(e) => Err(*e),
        });
        self.dl_record(op)
    }

    /// Draws a gathered batch as `mode`: the batch's vertices go through
    /// the same pipeline as glBegin/glEnd's. Attributes not from arrays
    /// (`batch.from_arrays`) take their current values now.
    pub fn draw_batch(&mut self, mode: Primitive, batch: &Batch) -> GlResult {
        self.outside_begin_end()?;
        let n = batch.verts.len();
        if n == 0 {
            return Ok(());
        }
        let src = batch.from_arrays;
        let cur = &self.st.current;
        // Colour and normal are in the vertices: replace stale ones (a
        // batch gathered earlier, under another current value).
        let (c, nrm) = (cur.color, cur.normal);
        let stale = |v: &crate::tnl::Vertex| {
            (!src.color && v.color != c) || (!src.normal && v.normal != nrm)
        };
        let mut verts = std::mem::take(&mut self.verts);
        verts.clear();
        let draw_verts: &[crate::tnl::Vertex] = if batch.verts.first().is_some_and(stale) {
            verts.extend(batch.verts.iter().map(|v| crate::tnl::Vertex {
                obj: v.obj,
                color: if src.color { v.color } else { c },
                normal: if src.normal { v.normal } else { nrm },
            }));
            &verts
        } else {
            &batch.verts
        };
        self.tex_capture = self.textured_units() | self.feedback_units();
        self.mat_runs.clear();
        let mut m = self.tex_capture;
        while m != 0 {
            let u = m.trailing_zeros() as usize;
            m &= m - 1;
            let dst = &mut self.tex_verts[u];
            dst.clear();
            if src.tex_units & (1 << u) != 0 && batch.tex[u].len() == n {
                dst.extend_from_slice(&batch.tex[u]);
            } else {
                dst.resize(n, cur.texcoord[u]);
            }
        }
        self.fog_verts.clear();
        if self.st.fog.enabled && self.st.fog.coord_src {
            if src.fog && batch.fog.len() == n {
                self.fog_verts.extend_from_slice(&batch.fog);
            } else {
                self.fog_verts.resize(n, cur.fog_coord);
            }
        }
        self.sec_verts.clear();
        if !self.st.light.enabled && self.st.enables.color_sum {
            if src.secondary && batch.secondary.len() == n {
                self.sec_verts.extend_from_slice(&batch.secondary);
            } else {
                let s = cur.secondary_color;
                self.sec_verts.resize(n, [s[0], s[1], s[2]]);
            }
        }
        // Edge flags (§2.6.2) for polygon mode LINE/POINT.
        self.edge_flag_capture = self.unfilled();
        self.edge_flag_verts.clear();
        if self.edge_flag_capture {
            if src.edge_flags && batch.edge_flags.len() == n {
                self.edge_flag_verts.extend_from_slice(&batch.edge_flags);
            } else {
                self.edge_flag_verts.resize(n, self.st.current.edge_flag);
            }
        }
        let elements = (!batch.elements.is_empty()).then_some(&batch.elements[..]);
        self.draw_indexed(mode, draw_verts, elements);
        self.verts = verts;
        self.tex_capture = 0;
        self.edge_flag_capture = false;
        Ok(())
    }

    /// Gathers `idx` with the current state's mask and draws it.
    fn draw_indices(&mut self, mode: Primitive, idx: Indices) -> GlResult {
        if let (
            Primitive::Triangles | Primitive::Lines | Primitive::Points,
            Indices::Range { first, count },
        ) = (mode, &idx)
        {
            let (first, count) = (*first, *count);
            if count > CHUNK_VERTS {
                // Independent primitives, a chunk of whole ones at a time:
                // gathered, lit and transformed vertices stay in the cache
                // (1M triangles gathered at once were 130 MB, streamed
                // through memory at every stage). The same primitives in
                // the same order.
                let end = first + count;
                // An error is the whole draw's, before anything is drawn:
                // a range fails only by its last element (`array::view`).
                let mut probe = std::mem::take(&mut self.batch);
                let last = Indices::Range {
                    first: end - 1,
                    count: 1,
                };
                let r = gather(
                    &self.arrays,
                    &self.st.current,
                    last,
                    self.gather_mask(),
                    &mut probe,
                );
                self.batch = probe;
                r?;
                for start in (first..end).step_by(CHUNK_VERTS) {
                    let count = CHUNK_VERTS.min(end - start);
                    self.draw_indices(
                        mode,
                        Indices::Range {
                            first: start,
                            count,
                        },
                    )?;
                }
                return Ok(());
            }
        }
        let mut batch = std::mem::take(&mut self.batch);
        let mask = self.gather_mask();
        self.drawing_elements = matches!(idx, Indices::List(_));
        let r = gather(&self.arrays, &self.st.current, idx, mask, &mut batch)
            .and_then(|_| self.draw_batch(mode, &batch));
        self.drawing_elements = false;
        self.batch = batch;
        r
    }

    /// glDrawArrays: elements `first..first+count` (§2.8).
    /// GL_INVALID_VALUE for a negative count, and for a negative first
    /// (the error §2.8 recommends; Mesa draws without one).
    pub fn draw_arrays(&mut self, mode: Primitive, first: i32, count: i32) -> GlResult {
        let range = if count < 0 || first < 0 {
            Err(Error::InvalidValue)
        } else {
            Ok(Indices::Range {
                first: first as usize,
                count: count as usize,
            })
        };
        if self.dl.compiling() {
            let b = range.and_then(|idx| self.gather_now(idx));
            return self.compile_batch(mode, b);
        }
        self.outside_begin_end()?;
        range?;
        self.arrays.check_unmapped()?;
        self.draw_indices(
            mode,
            Indices::Range {
                first: first as usize,
                count: count as usize,
            },
        )
    }

    /// glMultiDrawArrays: GL_INVALID_VALUE for a negative count or first.
    pub fn multi_draw_arrays(&mut self, mode: Primitive, first: &[i32], count: &[i32]) -> GlResult {
        let valid = first.len() == count.len() && count.iter().chain(first).all(|&c| c >= 0);
        if self.dl.compiling() && !valid {
            return self.compile_batch(mode, Err(Error::InvalidValue));
        }
        if !self.dl.compiling() {
            self.outside_begin_end()?;
            if !valid {
                return Err(Error::InvalidValue);
            }
            self.arrays.check_unmapped()?;
        }
        for (&f, &c) in first.iter().zip(count) {
            if c > 0 {
                self.draw_arrays(mode, f, c)?;
            }
        }
        Ok(())
    }

    /// The indices of `e` as u32s (from the element buffer for
    /// `Elements::Buffer`); GL_INVALID_OPERATION when that buffer is
    /// missing, mapped or too small.
    pub fn element_indices(&self, e: Elements) -> GlResult<Vec<u32>> {
        Ok(match e {
            Elements::U8(v) => v.iter().map(|&i| i as u32).collect(),
            Elements::U16(v) => v.iter().map(|&i| i as u32).collect(),
            Elements::U32(v) => v.to_vec(),
            Elements::Buffer { ty, count, offset } => {
                let b = self
                    .arrays
                    .element_buffer
                    .as_ref()
                    .ok_or(Error::InvalidOperation)?;
                let s = b.store.read_recursive();
                if s.mapped {
                    return Err(Error::InvalidOperation);
                }
                let n = ty.bytes();
                let end = count
                    .checked_mul(n)
                    .and_then(|l| l.checked_add(offset))
                    .ok_or(Error::InvalidOperation)?;
                let bytes = s.data.get(offset..end).ok_or(Error::InvalidOperation)?;
                match ty {
                    IndexType::UnsignedByte => bytes.iter().map(|&i| i as u32).collect(),
                    IndexType::UnsignedShort => bytes
                        .chunks_exact(2)
                        .map(|c| u16::from_ne_bytes([c[0], c[1]]) as u32)
                        .collect(),
                    IndexType::UnsignedInt => bytes
                        .chunks_exact(4)
                        .map(|c| u32::from_ne_bytes([c[0], c[1], c[2], c[3]]))
                        .collect(),
                }
            }
        })
    }

    /// glDrawElements (§2.8, indices from the element buffer: §2.9.2).
    pub fn draw_elements(&mut self, mode: Primitive, e: Elements) -> GlResult {
        if self.dl.compiling() {
            let b = self
                .element_indices(e)
                .and_then(|idx| self.gather_now(Indices::List(&idx)));
            return self.compile_batch(mode, b);
        }
        self.outside_begin_end()?;
        self.arrays.check_unmapped()?;
        let idx = self.element_indices(e)?;
        self.draw_indices(mode, Indices::List(&idx))
    }

    /// glDrawRangeElements: GL_INVALID_VALUE when end < start. Indices
    /// outside [start, end] are drawn (the spec lets implementations not
    /// check; reads stay within the arrays either way).
    pub fn draw_range_elements(
        &mut self,
        mode: Primitive,
        start: u32,
        end: u32,
        e: Elements,
    ) -> GlResult {
        if self.dl.compiling() && end < start {
            return self.compile_batch(mode, Err(Error::InvalidValue));
        }
        if !self.dl.compiling() {
            self.outside_begin_end()?;
            if end < start {
                return Err(Error::InvalidValue);
            }
        }
        self.draw_elements(mode, e)
    }

    /// glMultiDrawElements.
    pub fn multi_draw_elements(&mut self, mode: Primitive, lists: &[Elements]) -> GlResult {
        if self.dl.compiling() {
            for &e in lists.iter().filter(|e| !e.is_empty()) {
                self.draw_elements(mode, e)?;
            }
            return Ok(());
        }
        self.outside_begin_end()?;
        self.arrays.check_unmapped()?;
        let all = lists
            .iter()
            .map(|&e| self.element_indices(e))
            .collect::<GlResult<Vec<_>>>()?;
        for idx in all.iter().filter(|i| !i.is_empty()) {
            self.draw_indices(mode, Indices::List(idx))?;
        }
        Ok(())
    }

    /// glArrayElement(i): as if each enabled array's attribute command
    /// were called with element i, glVertex last (§2.8). Outside
    /// glBegin/glEnd the attributes still become current (as in Mesa).
    /// GL_INVALID_VALUE for a negative i (the error §2.8 recommends).
    /// In a display list, the element is read at compile time and its
    /// attribute calls are what the list replays.
    pub fn array_element(&mut self, i: i32) -> GlResult {
        let values = self.element_values(i);
        if self.dl.compiling() {
            let op: Op = std::sync::Arc::new(move |c: &mut Context| {
                c.apply_element(values?);
                Ok(())
            });
            return self.dl_record(op);
        }
        self.apply_element(values?);
        Ok(())
    }

    /// The attribute values of element `i` of the enabled arrays.
    fn element_values(&mut self, i: i32) -> GlResult<ElementValues> {
        if i < 0 {
            return Err(Error::InvalidValue);
        }
        let a = &self.arrays;
        let mut tex_units = 0u8;
        for (u, t) in a.tex.iter().enumerate() {
            if t.enabled {
                tex_units |= 1 << u;
            }
        }
        let mask = GatherMask {
            tex_units,
            fog: a.fog.enabled,
            secondary: a.secondary.enabled,
            edge_flags: a.edge_flag.enabled,
        };
        let mut b = std::mem::take(&mut self.batch);
        let idx = [i as u32];
        let a = &self.arrays;
        let r = crate::array::gather_attrs(a, &self.st.current, Indices::List(&idx), mask, &mut b)
            .map(|()| {
                let v = b.verts[0];
                ElementValues {
                    color: a.color.enabled.then_some(v.color),
                    normal: a.normal.enabled.then_some(v.normal),
                    tex: std::array::from_fn(|u| b.tex[u].first().copied()),
                    fog: b.fog.first().copied(),
                    secondary: b.secondary.first().copied(),
                    edge_flag: b.edge_flags.first().copied(),
                    vertex: a.vertex.enabled.then_some(v.obj),
                }
            });
        self.batch = b;
        r
    }

    /// glArrayElement's attribute calls: colour through glColor (for
    /// colour material), then the vertex.
    fn apply_element(&mut self, v: ElementValues) {
        if let Some(c) = v.color {
            self.color(c[0], c[1], c[2], c[3]);
        }
        if let Some(n) = v.normal {
            self.st.current.normal = n;
        }
        for (u, t) in v.tex.iter().enumerate() {
            if let Some(t) = t {
                self.st.current.texcoord[u] = *t;
            }
        }
        if let Some(f) = v.fog {
            self.st.current.fog_coord = f;
        }
        if let Some(s) = v.secondary {
            self.st.current.secondary_color = [s[0], s[1], s[2], 1.0];
        }
        if let Some(e) = v.edge_flag {
            self.st.current.edge_flag = e;
        }
        if let Some(o) = v.vertex {
            self.vertex(o[0], o[1], o[2], o[3]);
        }
    }

    /// glSecondaryColor3f: the current secondary colour (§2.7). Legal
    /// between glBegin and glEnd.
    pub fn secondary_color(&mut self, r: f32, g: f32, b: f32) {
        compile!(self, |c| c.secondary_color(r, g, b));
        self.st.current.secondary_color = [r, g, b, 1.0];
    }
}

impl Context {
    /// glGet of the vertex array and buffer binding state (tables 6.6–6.8)
    /// and GL_CURRENT_SECONDARY_COLOR; None for other pnames.
    pub(crate) fn get_array_state(&self, pname: u32) -> Option<(crate::api::GetKind, Vec<f64>)> {
        use crate::api::GetKind::*;
        use crate::buffer::binding_name;
        let a = &self.arrays;
        let u = self.st.texture.client_active;
        if let Ok(which) = ClientArray::try_from(pname) {
            return Some((Bool, vec![self.is_client_state_enabled(which) as u8 as f64]));
        }
        let int = |v: i32| Some((Int, vec![v as f64]));
        let ty = |t: ArrayType| Some((Enum, vec![t.gl() as f64]));
        let bind = |b: &crate::buffer::Binding| Some((Int, vec![binding_name(b) as f64]));
        match pname {
            GL_VERTEX_ARRAY_SIZE => int(a.vertex.size),
            GL_VERTEX_ARRAY_TYPE => ty(a.vertex.ty),
            GL_VERTEX_ARRAY_STRIDE => int(a.vertex.stride),
            GL_NORMAL_ARRAY_TYPE => ty(a.normal.ty),
            GL_NORMAL_ARRAY_STRIDE => int(a.normal.stride),
            GL_COLOR_ARRAY_SIZE => int(a.color.size),
            GL_COLOR_ARRAY_TYPE => ty(a.color.ty),
            GL_COLOR_ARRAY_STRIDE => int(a.color.stride),
            GL_SECONDARY_COLOR_ARRAY_SIZE => int(a.secondary.size),
            GL_SECONDARY_COLOR_ARRAY_TYPE => ty(a.secondary.ty),
            GL_SECONDARY_COLOR_ARRAY_STRIDE => int(a.secondary.stride),
            GL_INDEX_ARRAY_TYPE => ty(a.index.ty),
            GL_INDEX_ARRAY_STRIDE => int(a.index.stride),
            GL_FOG_COORD_ARRAY_TYPE => ty(a.fog.ty),
            GL_FOG_COORD_ARRAY_STRIDE => int(a.fog.stride),
            GL_TEXTURE_COORD_ARRAY_SIZE => int(a.tex[u].size),
            GL_TEXTURE_COORD_ARRAY_TYPE => ty(a.tex[u].ty),
            GL_TEXTURE_COORD_ARRAY_STRIDE => int(a.tex[u].stride),
            GL_EDGE_FLAG_ARRAY_STRIDE => int(a.edge_flag.stride),
            GL_ARRAY_BUFFER_BINDING => bind(&a.array_buffer),
            GL_ELEMENT_ARRAY_BUFFER_BINDING => bind(&a.element_buffer),
            GL_VERTEX_ARRAY_BUFFER_BINDING => bind(&a.vertex.buffer),
            GL_NORMAL_ARRAY_BUFFER_BINDING => bind(&a.normal.buffer),
            GL_COLOR_ARRAY_BUFFER_BINDING => bind(&a.color.buffer),
            GL_INDEX_ARRAY_BUFFER_BINDING => bind(&a.index.buffer),
            GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING => bind(&a.tex[u].buffer),
            GL_EDGE_FLAG_ARRAY_BUFFER_BINDING => bind(&a.edge_flag.buffer),
            GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING => bind(&a.secondary.buffer),
            GL_FOG_COORD_ARRAY_BUFFER_BINDING => bind(&a.fog.buffer),
            GL_MAX_ELEMENTS_VERTICES => int(crate::array::MAX_ELEMENTS_VERTICES),
            GL_MAX_ELEMENTS_INDICES => int(crate::array::MAX_ELEMENTS_INDICES),
            GL_CURRENT_SECONDARY_COLOR => Some((
                Normalized,
                self.st
                    .current
                    .secondary_color
                    .iter()
                    .map(|&x| x as f64)
                    .collect(),
            )),
            _ => None,
        }
    }
}

impl Context {
    /// glGetPointerv (§6.1.11): the selection and feedback buffers and
    /// the array pointers.
    pub fn get_pointer(&self, pname: u32) -> GlResult<usize> {
        self.outside_begin_end()?;
        match self.render_mode_pointer(pname) {
            Some(p) => Ok(p),
            None => self.get_array_pointer(pname),
        }
    }

    /// Whether a buffer is bound to GL_ELEMENT_ARRAY_BUFFER (the C layer
    /// then reads the indices argument as an offset, §2.9.2).
    pub fn element_buffer_bound(&self) -> bool {
        self.arrays.element_buffer.is_some()
    }

    /// GL_INVALID_OPERATION when an enabled array or the element array
    /// sources a mapped buffer (§2.9.1).
    pub fn check_draw_unmapped(&self) -> GlResult {
        self.arrays.check_unmapped()?;
        if self
            .arrays
            .element_buffer
            .as_ref()
            .is_some_and(|b| b.is_mapped())
        {
            return Err(Error::InvalidOperation);
        }
        Ok(())
    }
}
